// Adjacency and point representatives (ID3DXBaseMesh::GenerateAdjacency,
// ConvertPointRepsToAdjacency, ConvertAdjacencyToPointReps).
//
// Semantics (those of native D3DX, as Wine's d3dx9 mesh tests record them):
// - A point representative maps each vertex to the lowest-index vertex that
//   stands for the same point.
// - Two faces are adjacent across an edge when the edge's two vertices have
//   the same point representatives in both faces with opposite winding
//   (a->b in one face, b->a in the other); an edge whose two ends have the
//   same representative (a collapsed face) has no neighbour; 0xffffffff is
//   "no neighbour". Where several faces share an edge, the lowest-index one is
//   taken.
// - GenerateAdjacency(Epsilon): Epsilon < 0 only identical indices are the
//   same point; 0 also exactly equal positions; > 0 positions less than
//   Epsilon apart (distance, strictly less).
// - ConvertAdjacencyToPointReps propagates the lowest vertex index across
//   every shared edge, over the faces in order and then in reverse order.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "d3dx/mesh.h"
#include "device/diagnostics.h"

namespace d3dx_compat {

namespace {

uint32_t float_key(float f)
{
    if (f == 0.0f) f = 0.0f; // -0 and +0 are the same point
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

struct PosKey {
    uint32_t x, y, z;
    bool operator==(const PosKey &o) const { return x == o.x && y == o.y && z == o.z; }
};

HRESULT check_indices(const char *fn, const MeshData &m)
{
    for (DWORD i : m.indices)
        if (i >= m.num_vertices) return report_invalid_call(fn, "the index buffer has an index beyond the vertices");
    return D3D_OK;
}

} // namespace

std::vector<DWORD> point_reps_from_positions(const MeshData &m, float epsilon)
{
    std::vector<DWORD> reps(m.num_vertices);
    std::iota(reps.begin(), reps.end(), 0u);
    if (epsilon < 0.0f || std::isnan(epsilon)) return reps;
    if (epsilon == 0.0f) {
        // Sort by exact position (then index); each run's first index represents it.
        std::vector<DWORD> order;
        order.reserve(m.num_vertices);
        std::vector<PosKey> keys(m.num_vertices);
        for (DWORD v = 0; v < m.num_vertices; ++v) {
            const float *p = vertex_position(m, v);
            if (std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2])) continue;
            keys[v] = PosKey{float_key(p[0]), float_key(p[1]), float_key(p[2])};
            order.push_back(v);
        }
        std::sort(order.begin(), order.end(), [&](DWORD a, DWORD b) {
            const PosKey &ka = keys[a], &kb = keys[b];
            if (ka.x != kb.x) return ka.x < kb.x;
            if (ka.y != kb.y) return ka.y < kb.y;
            if (ka.z != kb.z) return ka.z < kb.z;
            return a < b;
        });
        for (size_t i = 0; i < order.size();) {
            size_t j = i + 1;
            while (j < order.size() && keys[order[j]] == keys[order[i]]) reps[order[j++]] = order[i];
            i = j;
        }
        return reps;
    }
    // epsilon > 0: the lowest index closer than epsilon, found in a window of x
    // (vertices with a NaN coordinate stand alone).
    std::vector<DWORD> by_x;
    by_x.reserve(m.num_vertices);
    for (DWORD v = 0; v < m.num_vertices; ++v) {
        const float *p = vertex_position(m, v);
        if (!std::isnan(p[0]) && !std::isnan(p[1]) && !std::isnan(p[2])) by_x.push_back(v);
    }
    std::stable_sort(by_x.begin(), by_x.end(),
                     [&](DWORD a, DWORD b) { return vertex_position(m, a)[0] < vertex_position(m, b)[0]; });
    const float eps2 = epsilon * epsilon;
    for (size_t k = 0; k < by_x.size(); ++k) {
        const DWORD v = by_x[k];
        const float *p = vertex_position(m, v);
        DWORD best = v;
        for (size_t j = k; j-- > 0;) {
            const float *q = vertex_position(m, by_x[j]);
            if (!(p[0] - q[0] < epsilon)) break;
            const float dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
            if (dx * dx + dy * dy + dz * dz < eps2 && by_x[j] < best) best = by_x[j];
        }
        for (size_t j = k + 1; j < by_x.size(); ++j) {
            const float *q = vertex_position(m, by_x[j]);
            if (!(q[0] - p[0] < epsilon)) break;
            const float dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
            if (dx * dx + dy * dy + dz * dz < eps2 && by_x[j] < best) best = by_x[j];
        }
        reps[v] = best;
    }
    return reps;
}

void adjacency_from_point_reps(const std::vector<DWORD> &indices, DWORD num_faces, const DWORD *point_reps,
                               DWORD *adjacency)
{
    auto rep = [&](DWORD corner) { return point_reps ? point_reps[indices[corner]] : indices[corner]; };
    // Every directed edge (a, b) with its face, sorted by (edge, face): 16
    // bytes per edge, no hash map of lists (meshes of millions of faces).
    struct Edge {
        uint64_t key;
        DWORD face;
    };
    std::vector<Edge> edges;
    edges.reserve(static_cast<size_t>(num_faces) * 3);
    for (DWORD f = 0; f < num_faces; ++f)
        for (DWORD e = 0; e < 3; ++e) {
            const DWORD a = rep(f * 3 + e), b = rep(f * 3 + (e + 1) % 3);
            if (a != b) edges.push_back(Edge{(uint64_t(a) << 32) | b, f});
        }
    std::sort(edges.begin(), edges.end(),
              [](const Edge &x, const Edge &y) { return x.key != y.key ? x.key < y.key : x.face < y.face; });
    for (DWORD f = 0; f < num_faces; ++f)
        for (DWORD e = 0; e < 3; ++e) {
            DWORD &out = adjacency[f * 3 + e];
            out = 0xffffffffu;
            const DWORD a = rep(f * 3 + e), b = rep(f * 3 + (e + 1) % 3);
            if (a == b) continue;
            const uint64_t want = (uint64_t(b) << 32) | a;
            auto it =
                std::lower_bound(edges.begin(), edges.end(), want, [](const Edge &x, uint64_t k) { return x.key < k; });
            for (; it != edges.end() && it->key == want; ++it)
                if (it->face != f) {
                    out = it->face;
                    break;
                }
        }
}

HRESULT Mesh::GenerateAdjacency(FLOAT Epsilon, DWORD *pAdjacency)
{
    static const char *const fn = "ID3DXMesh::GenerateAdjacency";
    if (!pAdjacency) return report_invalid_call(fn, "NULL pAdjacency");
    MeshData m;
    HRESULT hr = read(fn, &m);
    if (FAILED(hr)) return hr;
    hr = check_indices(fn, m);
    if (FAILED(hr)) return hr;
    const std::vector<DWORD> reps = point_reps_from_positions(m, Epsilon);
    adjacency_from_point_reps(m.indices, m.num_faces, reps.data(), pAdjacency);
    return D3D_OK;
}

HRESULT Mesh::ConvertPointRepsToAdjacency(CONST DWORD *pPRep, DWORD *pAdjacency)
{
    static const char *const fn = "ID3DXMesh::ConvertPointRepsToAdjacency";
    if (!pAdjacency) return report_invalid_call(fn, "NULL pAdjacency");
    MeshData m;
    HRESULT hr = read_mesh(fn, this, false, &m);
    if (FAILED(hr)) return hr;
    hr = check_indices(fn, m);
    if (FAILED(hr)) return hr;
    if (pPRep)
        for (DWORD v = 0; v < m.num_vertices; ++v)
            if (pPRep[v] >= m.num_vertices)
                return report_invalid_call(fn, "a point representative beyond the vertices");
    // NULL pPRep: every vertex is its own representative.
    adjacency_from_point_reps(m.indices, m.num_faces, pPRep, pAdjacency);
    return D3D_OK;
}

HRESULT Mesh::ConvertAdjacencyToPointReps(CONST DWORD *pAdjacency, DWORD *pPRep)
{
    static const char *const fn = "ID3DXMesh::ConvertAdjacencyToPointReps";
    if (!pAdjacency || !pPRep) return report_invalid_call(fn, "NULL pAdjacency or pPRep");
    MeshData m;
    HRESULT hr = read_mesh(fn, this, false, &m);
    if (FAILED(hr)) return hr;
    hr = check_indices(fn, m);
    if (FAILED(hr)) return hr;
    const DWORD nf = m.num_faces;
    for (size_t i = 0; i < size_t(nf) * 3; ++i)
        if (pAdjacency[i] != 0xffffffffu && pAdjacency[i] >= nf)
            return report_invalid_call(fn, "an adjacency entry names a face beyond the mesh");
    for (DWORD v = 0; v < m.num_vertices; ++v) pPRep[v] = v;
    std::vector<DWORD> lowest = m.indices; // per corner: the lowest index seen for its point
    auto propagate = [&](DWORD f) {
        for (DWORD e = 0; e < 3; ++e) {
            const DWORD g = pAdjacency[f * 3 + e];
            if (g == 0xffffffffu) continue;
            DWORD k = 0;
            while (k < 3 && pAdjacency[g * 3 + k] != f) ++k;
            if (k == 3) continue; // the neighbour does not point back
            // Our edge e runs e -> e+1; the neighbour's edge k runs k -> k+1 the other way.
            const DWORD pairs[2][2] = {{f * 3 + (e + 1) % 3, g * 3 + k}, {f * 3 + e, g * 3 + (k + 1) % 3}};
            for (const auto &p : pairs) {
                if (lowest[p[1]] > lowest[p[0]]) {
                    lowest[p[1]] = lowest[p[0]];
                    pPRep[m.indices[p[1]]] = lowest[p[0]];
                }
            }
        }
    };
    for (DWORD f = 0; f < nf; ++f) propagate(f);
    for (DWORD f = nf; f-- > 0;) propagate(f);
    return D3D_OK;
}

} // namespace d3dx_compat
