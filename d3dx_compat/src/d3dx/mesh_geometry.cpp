// Bounds, normals and rays (d3dx8mesh.h): D3DXComputeBoundingBox/Sphere,
// D3DXComputeNormals, D3DXIntersect(Subset), D3DXIntersectTri,
// D3DXSphereBoundProbe, D3DXBoxBoundProbe. All work on any ID3DXBaseMesh
// through its public interface.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "d3dx/mesh.h"
#include "device/diagnostics.h"

using namespace d3dx_compat;

namespace {

struct V3 {
    float x, y, z;
};
V3 load(const float *p) { return V3{p[0], p[1], p[2]}; }
V3 sub(V3 a, V3 b) { return V3{a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 cross(V3 a, V3 b) { return V3{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
float dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 normalized(V3 a)
{
    const float l = std::sqrt(dot(a, a));
    return l > 0.0f ? V3{a.x / l, a.y / l, a.z / l} : V3{0.0f, 0.0f, 0.0f};
}

// Moeller-Trumbore. u weights p1, v weights p2; dist in units of the ray direction.
bool intersect_tri(V3 p0, V3 p1, V3 p2, V3 pos, V3 dir, float *u_out, float *v_out, float *t_out)
{
    const V3 e1 = sub(p1, p0), e2 = sub(p2, p0);
    const V3 pv = cross(dir, e2);
    const float det = dot(e1, pv);
    if (det == 0.0f || !std::isfinite(det)) return false; // ray parallel to the plane
    const float inv = 1.0f / det;
    const V3 tv = sub(pos, p0);
    const float u = dot(tv, pv) * inv;
    if (!(u >= 0.0f && u <= 1.0f)) return false;
    const V3 qv = cross(tv, e1);
    const float v = dot(dir, qv) * inv;
    if (!(v >= 0.0f && u + v <= 1.0f)) return false;
    const float t = dot(e2, qv) * inv;
    if (!(t >= 0.0f)) return false; // only the positive half of the ray
    *u_out = u;
    *v_out = v;
    *t_out = t;
    return true;
}

HRESULT intersect(const char *fn, ID3DXBaseMesh *mesh, const DWORD *attrib_filter, DWORD attrib_id,
                  const D3DXVECTOR3 *pos, const D3DXVECTOR3 *dir, BOOL *hit, DWORD *face, FLOAT *u, FLOAT *v,
                  FLOAT *dist, LPD3DXBUFFER *all_hits, DWORD *count)
{
    if (!mesh || !pos || !dir) return report_invalid_call(fn, "NULL pMesh, pRayPos or pRayDir");
    MeshData m;
    HRESULT hr = read_mesh(fn, mesh, true, &m);
    if (FAILED(hr)) return hr;
    for (DWORD i : m.indices)
        if (i >= m.num_vertices) return report_invalid_call(fn, "the index buffer has an index beyond the vertices");
    const V3 p = load(&pos->x), d = load(&dir->x);
    std::vector<D3DXINTERSECTINFO> hits;
    for (DWORD f = 0; f < m.num_faces; ++f) {
        if (attrib_filter && attrib_filter[f] != attrib_id) continue;
        D3DXINTERSECTINFO info;
        if (intersect_tri(load(vertex_position(m, m.indices[f * 3])), load(vertex_position(m, m.indices[f * 3 + 1])),
                          load(vertex_position(m, m.indices[f * 3 + 2])), p, d, &info.U, &info.V, &info.Dist)) {
            info.FaceIndex = f;
            hits.push_back(info);
        }
    }
    if (all_hits) {
        *all_hits = nullptr;
        if (!hits.empty()) {
            hr = create_buffer(DWORD(hits.size() * sizeof(D3DXINTERSECTINFO)), all_hits);
            if (FAILED(hr)) return hr;
            std::memcpy((*all_hits)->GetBufferPointer(), hits.data(), hits.size() * sizeof(D3DXINTERSECTINFO));
        }
    }
    if (count) *count = DWORD(hits.size());
    if (hit) *hit = hits.empty() ? FALSE : TRUE;
    if (!hits.empty()) {
        const D3DXINTERSECTINFO *best = &hits[0];
        for (const D3DXINTERSECTINFO &h : hits)
            if (h.Dist < best->Dist) best = &h;
        if (face) *face = best->FaceIndex;
        if (u) *u = best->U;
        if (v) *v = best->V;
        if (dist) *dist = best->Dist;
    }
    return D3D_OK;
}

} // namespace

extern "C" HRESULT WINAPI D3DXComputeBoundingBox(PVOID pPointsFVF, DWORD NumVertices, DWORD FVF, D3DXVECTOR3 *pMin,
                                                 D3DXVECTOR3 *pMax)
{
    static const char *const fn = "D3DXComputeBoundingBox";
    if (!pPointsFVF || !pMin || !pMax) return report_invalid_call(fn, "NULL pPointsFVF, pMin or pMax");
    const std::string err = mesh_fvf_error(FVF);
    if (!err.empty()) return report_invalid_call(fn, err.c_str());
    if (NumVertices == 0) return report_invalid_call(fn, "NumVertices is 0");
    const UINT stride = fvf_layout(FVF).size;
    const BYTE *b = static_cast<const BYTE *>(pPointsFVF);
    float lo[3], hi[3];
    std::memcpy(lo, b, 12);
    std::memcpy(hi, b, 12);
    for (DWORD i = 1; i < NumVertices; ++i) {
        float p[3];
        std::memcpy(p, b + size_t(i) * stride, 12);
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], p[k]);
            hi[k] = std::max(hi[k], p[k]);
        }
    }
    pMin->x = lo[0], pMin->y = lo[1], pMin->z = lo[2];
    pMax->x = hi[0], pMax->y = hi[1], pMax->z = hi[2];
    return D3D_OK;
}

extern "C" HRESULT WINAPI D3DXComputeBoundingSphere(PVOID pPointsFVF, DWORD NumVertices, DWORD FVF,
                                                    D3DXVECTOR3 *pCenter, FLOAT *pRadius)
{
    static const char *const fn = "D3DXComputeBoundingSphere";
    if (!pPointsFVF || !pCenter || !pRadius) return report_invalid_call(fn, "NULL pPointsFVF, pCenter or pRadius");
    const std::string err = mesh_fvf_error(FVF);
    if (!err.empty()) return report_invalid_call(fn, err.c_str());
    if (NumVertices == 0) return report_invalid_call(fn, "NumVertices is 0");
    const UINT stride = fvf_layout(FVF).size;
    const BYTE *b = static_cast<const BYTE *>(pPointsFVF);
    // Centre: the mean of the points; radius: the farthest point from it.
    double sum[3] = {0.0, 0.0, 0.0};
    for (DWORD i = 0; i < NumVertices; ++i) {
        float p[3];
        std::memcpy(p, b + size_t(i) * stride, 12);
        for (int k = 0; k < 3; ++k) sum[k] += p[k];
    }
    const double c[3] = {sum[0] / NumVertices, sum[1] / NumVertices, sum[2] / NumVertices};
    double r2 = 0.0;
    for (DWORD i = 0; i < NumVertices; ++i) {
        float p[3];
        std::memcpy(p, b + size_t(i) * stride, 12);
        const double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
        r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
    }
    pCenter->x = float(c[0]), pCenter->y = float(c[1]), pCenter->z = float(c[2]);
    *pRadius = float(std::sqrt(r2));
    return D3D_OK;
}

// Vertex normals: the angle-weighted sum of the unit normals of the faces
// around each point, normalized. Without pAdjacency a point is one vertex
// index; with it, the vertices ConvertAdjacencyToPointReps joins (so split
// vertices on a smooth surface get the same normal). Face normals are
// cross(v1 - v0, v2 - v0): the side from which the face is clockwise.
extern "C" HRESULT WINAPI D3DXComputeNormals(LPD3DXBASEMESH pMesh, CONST DWORD *pAdjacency)
{
    static const char *const fn = "D3DXComputeNormals";
    if (!pMesh) return report_invalid_call(fn, "NULL pMesh");
    if (!(pMesh->GetFVF() & D3DFVF_NORMAL)) return report_invalid_call(fn, "the mesh's FVF has no D3DFVF_NORMAL");
    MeshData m;
    HRESULT hr = read_mesh(fn, pMesh, true, &m);
    if (FAILED(hr)) return hr;
    for (DWORD i : m.indices)
        if (i >= m.num_vertices) return report_invalid_call(fn, "the index buffer has an index beyond the vertices");
    std::vector<DWORD> reps(m.num_vertices);
    for (DWORD i = 0; i < m.num_vertices; ++i) reps[i] = i;
    if (pAdjacency) {
        hr = pMesh->ConvertAdjacencyToPointReps(pAdjacency, reps.data());
        if (FAILED(hr)) return hr;
        for (DWORD r : reps)
            if (r >= m.num_vertices) return report_invalid_call(fn, "pAdjacency gives a point beyond the vertices");
    }
    std::vector<double> acc(size_t(m.num_vertices) * 3, 0.0);
    for (DWORD f = 0; f < m.num_faces; ++f) {
        const DWORD *ix = &m.indices[size_t(f) * 3];
        const V3 p[3] = {load(vertex_position(m, ix[0])), load(vertex_position(m, ix[1])),
                         load(vertex_position(m, ix[2]))};
        const V3 n = normalized(cross(sub(p[1], p[0]), sub(p[2], p[0])));
        for (int c = 0; c < 3; ++c) {
            const V3 a = normalized(sub(p[(c + 1) % 3], p[c])), b = normalized(sub(p[(c + 2) % 3], p[c]));
            const double angle = std::acos(std::max(-1.0, std::min(1.0, double(dot(a, b)))));
            double *s = &acc[size_t(reps[ix[c]]) * 3];
            s[0] += angle * n.x;
            s[1] += angle * n.y;
            s[2] += angle * n.z;
        }
    }
    const FvfLayout l = fvf_layout(m.fvf);
    BYTE *vb = nullptr;
    hr = pMesh->LockVertexBuffer(0, &vb);
    if (FAILED(hr)) return hr;
    for (DWORD v = 0; v < m.num_vertices; ++v) {
        const double *s = &acc[size_t(reps[v]) * 3];
        const double len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
        const float n[3] = {len > 0.0 ? float(s[0] / len) : 0.0f, len > 0.0 ? float(s[1] / len) : 0.0f,
                            len > 0.0 ? float(s[2] / len) : 0.0f};
        std::memcpy(vb + size_t(v) * m.stride + l.normal, n, 12);
    }
    return pMesh->UnlockVertexBuffer();
}

extern "C" HRESULT WINAPI D3DXIntersect(LPD3DXBASEMESH pMesh, CONST D3DXVECTOR3 *pRayPos, CONST D3DXVECTOR3 *pRayDir,
                                        BOOL *pHit, DWORD *pFaceIndex, FLOAT *pU, FLOAT *pV, FLOAT *pDist,
                                        LPD3DXBUFFER *ppAllHits, DWORD *pCountOfHits)
{
    return intersect("D3DXIntersect", pMesh, nullptr, 0, pRayPos, pRayDir, pHit, pFaceIndex, pU, pV, pDist, ppAllHits,
                     pCountOfHits);
}

extern "C" HRESULT WINAPI D3DXIntersectSubset(LPD3DXBASEMESH pMesh, DWORD AttribId, CONST D3DXVECTOR3 *pRayPos,
                                              CONST D3DXVECTOR3 *pRayDir, BOOL *pHit, DWORD *pFaceIndex, FLOAT *pU,
                                              FLOAT *pV, FLOAT *pDist, LPD3DXBUFFER *ppAllHits, DWORD *pCountOfHits)
{
    static const char *const fn = "D3DXIntersectSubset";
    if (!pMesh) return report_invalid_call(fn, "NULL pMesh");
    // The attribute ids live on ID3DXMesh.
    ID3DXMesh *mesh = nullptr;
    if (FAILED(pMesh->QueryInterface(IID_ID3DXMesh, reinterpret_cast<void **>(&mesh))))
        return report_unsupported(fn, "a base mesh that is no ID3DXMesh (no attribute buffer)");
    DWORD *attrib = nullptr;
    HRESULT hr = mesh->LockAttributeBuffer(D3DLOCK_READONLY, &attrib);
    if (SUCCEEDED(hr)) {
        const std::vector<DWORD> copy(attrib, attrib + mesh->GetNumFaces());
        mesh->UnlockAttributeBuffer();
        hr = intersect(fn, pMesh, copy.data(), AttribId, pRayPos, pRayDir, pHit, pFaceIndex, pU, pV, pDist, ppAllHits,
                       pCountOfHits);
    }
    mesh->Release();
    return hr;
}

extern "C" BOOL D3DXIntersectTri(CONST D3DXVECTOR3 *p0, CONST D3DXVECTOR3 *p1, CONST D3DXVECTOR3 *p2,
                                 CONST D3DXVECTOR3 *pRayPos, CONST D3DXVECTOR3 *pRayDir, FLOAT *pU, FLOAT *pV,
                                 FLOAT *pDist)
{
    if (!p0 || !p1 || !p2 || !pRayPos || !pRayDir) return FALSE;
    float u, v, t;
    if (!intersect_tri(load(&p0->x), load(&p1->x), load(&p2->x), load(&pRayPos->x), load(&pRayDir->x), &u, &v, &t))
        return FALSE;
    if (pU) *pU = u;
    if (pV) *pV = v;
    if (pDist) *pDist = t;
    return TRUE;
}

// TRUE when the ray (its positive half) meets the sphere; touching is a miss.
extern "C" BOOL WINAPI D3DXSphereBoundProbe(CONST D3DXVECTOR3 *pCenter, FLOAT Radius, CONST D3DXVECTOR3 *pRayPosition,
                                            CONST D3DXVECTOR3 *pRayDirection)
{
    if (!pCenter || !pRayPosition || !pRayDirection) return FALSE;
    const V3 oc = sub(load(&pRayPosition->x), load(&pCenter->x)), d = load(&pRayDirection->x);
    // |oc + t d|^2 = r^2: a t^2 + b t + c = 0; the larger root must be positive.
    const float a = dot(d, d), b = 2.0f * dot(oc, d), c = dot(oc, oc) - Radius * Radius;
    const float disc = b * b - 4.0f * a * c;
    if (!(disc > 0.0f)) return FALSE;
    return std::sqrt(disc) > b ? TRUE : FALSE;
}

// TRUE when the ray (its positive half) meets the box, faces and edges included.
extern "C" BOOL WINAPI D3DXBoxBoundProbe(CONST D3DXVECTOR3 *pMin, CONST D3DXVECTOR3 *pMax,
                                         CONST D3DXVECTOR3 *pRayPosition, CONST D3DXVECTOR3 *pRayDirection)
{
    if (!pMin || !pMax || !pRayPosition || !pRayDirection) return FALSE;
    const float lo[3] = {pMin->x, pMin->y, pMin->z}, hi[3] = {pMax->x, pMax->y, pMax->z};
    const float o[3] = {pRayPosition->x, pRayPosition->y, pRayPosition->z};
    const float d[3] = {pRayDirection->x, pRayDirection->y, pRayDirection->z};
    float tmin = 0.0f, tmax = INFINITY;
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0.0f) {
            if (o[k] < lo[k] || o[k] > hi[k]) return FALSE;
            continue;
        }
        float t0 = (lo[k] - o[k]) / d[k], t1 = (hi[k] - o[k]) / d[k];
        if (t0 > t1) std::swap(t0, t1);
        tmin = std::max(tmin, t0);
        tmax = std::min(tmax, t1);
        if (tmin > tmax) return FALSE;
    }
    return TRUE;
}
