// ID3DXMesh::Optimize / OptimizeInplace.
//
// What each flag does here (docs/coverage.md repeats it):
// - D3DXMESHOPT_ATTRSORT: faces stably sorted by attribute id (equal ids keep
//   their order) and an attribute table built, one range per id in ascending
//   order. Unless IGNOREVERTS, vertices are renumbered so that every range's
//   vertices are contiguous: a range takes the vertices its faces use in
//   ascending old index; a vertex already taken by an earlier range is
//   duplicated (split), as native D3DX does unless told not to split.
// - D3DXMESHOPT_VERTEXCACHE: ATTRSORT, then the faces of each range reordered
//   for a 32-entry LRU post-transform cache with Tom Forsyth's linear-speed
//   vertex cache optimisation (native's exact order is not documented, so the
//   order differs from native's; the cache miss count is what it is for), and
//   vertices numbered in the order the new faces first use them.
// - D3DXMESHOPT_STRIPREORDER: ATTRSORT, then the faces of each range walked
//   through the adjacency (first unvisited neighbour in edge order, else the
//   next unvisited face) so that consecutive faces share edges; vertices in
//   order of first use. Not native's order either.
// - D3DXMESHOPT_COMPACT: vertices no face uses are removed (faces are never
//   removed); without a sort the remaining vertices keep their order.
// - D3DXMESHOPT_IGNOREVERTS: faces only; the vertex buffer is not touched and
//   the vertex remap is the identity.
// pFaceRemap[new face] = old face; *ppVertexRemap holds, per new vertex, its
// old index (max(new, old) entries, 0xffffffff past the new count, as
// native's D3DXWeldVertices remap). pAdjacencyOut is pAdjacencyIn renumbered (generated from exactly
// equal positions when pAdjacencyIn is NULL); it may be the same array.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "d3dx/mesh.h"
#include "device/diagnostics.h"

namespace d3dx_compat {

namespace {

constexpr DWORD kNone = 0xffffffffu;

// Tom Forsyth, "Linear-Speed Vertex Cache Optimisation" (2006), with the
// constants of the article; cache of 32 entries.
void forsyth_order(const std::vector<DWORD> &indices, std::vector<DWORD> &faces, DWORD num_vertices)
{
    constexpr int kCache = 32;
    const size_t n = faces.size();
    if (n < 2) return;
    std::vector<int> valence(num_vertices, 0);
    for (DWORD f : faces)
        for (int c = 0; c < 3; ++c) ++valence[indices[f * 3 + c]];
    // Faces per vertex (only of these faces).
    std::vector<DWORD> start(num_vertices + 1, 0);
    for (DWORD v = 0; v < num_vertices; ++v) start[v + 1] = start[v] + valence[v];
    std::vector<DWORD> vfaces(start[num_vertices]);
    std::vector<DWORD> fill(start.begin(), start.end() - 1);
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) vfaces[fill[indices[faces[i] * 3 + c]]++] = DWORD(i);
    std::vector<int> remaining = valence;
    std::vector<int> cache_pos(num_vertices, -1);
    std::vector<float> vscore(num_vertices, 0.0f);
    auto score = [&](DWORD v) {
        if (remaining[v] == 0) return -1.0f;
        float s = 0.0f;
        const int p = cache_pos[v];
        if (p >= 0) {
            if (p < 3)
                s = 0.75f;
            else
                s = std::pow(1.0f - float(p - 3) / float(kCache - 3), 1.5f);
        }
        return s + 2.0f * std::pow(float(remaining[v]), -0.5f);
    };
    for (DWORD v = 0; v < num_vertices; ++v)
        if (valence[v]) vscore[v] = score(v);
    std::vector<float> fscore(n);
    std::vector<char> done(n, 0);
    for (size_t i = 0; i < n; ++i)
        fscore[i] =
            vscore[indices[faces[i] * 3]] + vscore[indices[faces[i] * 3 + 1]] + vscore[indices[faces[i] * 3 + 2]];
    std::vector<DWORD> cache, out;
    out.reserve(n);
    size_t scan = 0; // lowest face not yet emitted (fallback)
    long best = -1;
    for (size_t emitted = 0; emitted < n; ++emitted) {
        if (best < 0) {
            // No candidate from the cache: the best remaining face overall.
            float bs = -1e30f;
            while (scan < n && done[scan]) ++scan;
            for (size_t i = scan; i < n; ++i)
                if (!done[i] && fscore[i] > bs) {
                    bs = fscore[i];
                    best = long(i);
                }
        }
        const size_t f = size_t(best);
        done[f] = 1;
        out.push_back(faces[f]);
        // Update the cache: this face's vertices to the front.
        std::vector<DWORD> next;
        next.reserve(cache.size() + 3);
        for (int c = 0; c < 3; ++c) {
            const DWORD v = indices[faces[f] * 3 + c];
            --remaining[v];
            if (std::find(next.begin(), next.end(), v) == next.end()) next.push_back(v);
        }
        for (DWORD v : cache)
            if (std::find(next.begin(), next.end(), v) == next.end()) next.push_back(v);
        for (size_t i = 0; i < next.size(); ++i) cache_pos[next[i]] = i < size_t(kCache) ? int(i) : -1;
        std::vector<DWORD> evicted;
        if (next.size() > size_t(kCache)) {
            evicted.assign(next.begin() + kCache, next.end());
            next.resize(kCache);
        }
        cache.swap(next);
        // Rescore the cached and evicted vertices; pick the best face of the cache.
        for (DWORD v : cache) vscore[v] = score(v);
        for (DWORD v : evicted) vscore[v] = score(v);
        best = -1;
        float bs = -1e30f;
        for (DWORD v : cache)
            for (DWORD k = start[v]; k < start[v + 1]; ++k) {
                const DWORD g = vfaces[k];
                if (done[g]) continue;
                fscore[g] = vscore[indices[faces[g] * 3]] + vscore[indices[faces[g] * 3 + 1]] +
                            vscore[indices[faces[g] * 3 + 2]];
                if (fscore[g] > bs) {
                    bs = fscore[g];
                    best = long(g);
                }
            }
    }
    faces.swap(out);
}

// Faces of one range walked along shared edges.
void strip_order(std::vector<DWORD> &faces, const std::vector<DWORD> &adjacency, const std::vector<DWORD> &range_of,
                 DWORD range)
{
    std::vector<DWORD> out;
    out.reserve(faces.size());
    std::vector<char> visited(range_of.size(), 0);
    for (DWORD s : faces) {
        DWORD cur = s;
        while (cur != kNone && !visited[cur]) {
            visited[cur] = 1;
            out.push_back(cur);
            DWORD next = kNone;
            for (int e = 0; e < 3 && next == kNone; ++e) {
                const DWORD g = adjacency[cur * 3 + e];
                if (g != kNone && range_of[g] == range && !visited[g]) next = g;
            }
            cur = next;
        }
    }
    faces.swap(out);
}

} // namespace

HRESULT Mesh::OptimizeInplace(DWORD Flags, CONST DWORD *pAdjacencyIn, DWORD *pAdjacencyOut, DWORD *pFaceRemap,
                              LPD3DXBUFFER *ppVertexRemap)
{
    static const char *const fn = "ID3DXMesh::OptimizeInplace";
    const DWORD known = D3DXMESHOPT_COMPACT | D3DXMESHOPT_ATTRSORT | D3DXMESHOPT_VERTEXCACHE |
                        D3DXMESHOPT_STRIPREORDER | D3DXMESHOPT_IGNOREVERTS;
    if (Flags & ~known) return report_invalid_call(fn, "Flags has bits that are no D3DXMESHOPT_* value");
    if (!(Flags & (D3DXMESHOPT_COMPACT | D3DXMESHOPT_ATTRSORT | D3DXMESHOPT_VERTEXCACHE | D3DXMESHOPT_STRIPREORDER)))
        return report_invalid_call(fn, "Flags asks for no optimization");
    if ((Flags & D3DXMESHOPT_VERTEXCACHE) && (Flags & D3DXMESHOPT_STRIPREORDER))
        return report_invalid_call(fn, "D3DXMESHOPT_VERTEXCACHE and D3DXMESHOPT_STRIPREORDER are exclusive");
    if (attrib_locks_) return report_invalid_call(fn, "the attribute buffer is locked");
    if ((options_ & D3DXMESH_VB_SHARE) && !(Flags & D3DXMESHOPT_IGNOREVERTS))
        return report_invalid_call(fn, "the vertex buffer is shared (D3DXMESH_VB_SHARE): only IGNOREVERTS");
    if (ppVertexRemap) *ppVertexRemap = nullptr;

    MeshData m;
    HRESULT hr = read(fn, &m);
    if (FAILED(hr)) return hr;
    for (DWORD i : m.indices)
        if (i >= m.num_vertices) return report_invalid_call(fn, "the index buffer has an index beyond the vertices");
    const DWORD nf = m.num_faces, nv = m.num_vertices;
    const bool sort = (Flags & (D3DXMESHOPT_ATTRSORT | D3DXMESHOPT_VERTEXCACHE | D3DXMESHOPT_STRIPREORDER)) != 0;
    const bool first_use = (Flags & (D3DXMESHOPT_VERTEXCACHE | D3DXMESHOPT_STRIPREORDER)) != 0;
    const bool touch_vertices = !(Flags & D3DXMESHOPT_IGNOREVERTS);

    // Adjacency, when something needs it.
    std::vector<DWORD> adjacency;
    if ((Flags & D3DXMESHOPT_STRIPREORDER) || pAdjacencyOut) {
        adjacency.resize(size_t(nf) * 3);
        if (pAdjacencyIn) {
            std::memcpy(adjacency.data(), pAdjacencyIn, adjacency.size() * 4);
            for (DWORD a : adjacency)
                if (a != kNone && a >= nf) return report_invalid_call(fn, "pAdjacencyIn names a face beyond the mesh");
        } else {
            const std::vector<DWORD> reps = point_reps_from_positions(m, 0.0f);
            adjacency_from_point_reps(m.indices, nf, reps.data(), adjacency.data());
        }
    }

    // Face order (new -> old).
    std::vector<DWORD> order(nf);
    std::iota(order.begin(), order.end(), 0u);
    if (sort) std::stable_sort(order.begin(), order.end(), [&](DWORD a, DWORD b) { return attrib_[a] < attrib_[b]; });
    // Ranges of equal attribute ids in the new order (one range without a sort).
    std::vector<std::pair<DWORD, DWORD>> ranges; // [begin, end) in order
    for (DWORD i = 0; i < nf;) {
        DWORD j = i + 1;
        if (sort)
            while (j < nf && attrib_[order[j]] == attrib_[order[i]]) ++j;
        else
            j = nf;
        ranges.emplace_back(i, j);
        i = j;
    }
    if (first_use) {
        std::vector<DWORD> range_of;
        if (Flags & D3DXMESHOPT_STRIPREORDER) {
            range_of.resize(nf);
            for (DWORD r = 0; r < ranges.size(); ++r)
                for (DWORD i = ranges[r].first; i < ranges[r].second; ++i) range_of[order[i]] = r;
        }
        for (DWORD r = 0; r < ranges.size(); ++r) {
            std::vector<DWORD> faces(order.begin() + ranges[r].first, order.begin() + ranges[r].second);
            if (Flags & D3DXMESHOPT_VERTEXCACHE)
                forsyth_order(m.indices, faces, nv);
            else
                strip_order(faces, adjacency, range_of, r);
            std::copy(faces.begin(), faces.end(), order.begin() + ranges[r].first);
        }
    }

    // Vertex order (new -> old) and the new indices.
    std::vector<DWORD> new_indices(size_t(nf) * 3);
    std::vector<DWORD> vremap;
    if (touch_vertices && (sort || (Flags & D3DXMESHOPT_COMPACT))) {
        std::vector<char> used(nv, 0);
        std::vector<DWORD> local(nv, kNone); // old -> new within the current range
        for (const auto &r : ranges) {
            std::vector<DWORD> mine;
            for (DWORD i = r.first; i < r.second; ++i)
                for (int c = 0; c < 3; ++c) {
                    const DWORD v = m.indices[order[i] * 3 + c];
                    if (local[v] == kNone) {
                        local[v] = 0;
                        mine.push_back(v);
                    }
                }
            if (!first_use) std::sort(mine.begin(), mine.end());
            for (DWORD v : mine) {
                local[v] = DWORD(vremap.size());
                vremap.push_back(v); // a vertex of an earlier range is split: a second copy
                used[v] = 1;
            }
            for (DWORD i = r.first; i < r.second; ++i)
                for (int c = 0; c < 3; ++c) new_indices[size_t(i) * 3 + c] = local[m.indices[order[i] * 3 + c]];
            for (DWORD v : mine) local[v] = kNone;
        }
        if (!(Flags & D3DXMESHOPT_COMPACT))
            for (DWORD v = 0; v < nv; ++v)
                if (!used[v]) vremap.push_back(v); // unused vertices stay, at the end
    } else {
        vremap.resize(nv);
        std::iota(vremap.begin(), vremap.end(), 0u);
        for (DWORD i = 0; i < nf; ++i)
            for (int c = 0; c < 3; ++c) new_indices[size_t(i) * 3 + c] = m.indices[order[i] * 3 + c];
    }

    // Outputs that can fail before the mesh changes.
    ID3DXBuffer *remap_buffer = nullptr;
    if (ppVertexRemap) {
        // As native's vertex remaps (D3DXWeldVertices): at least one entry per
        // old vertex, 0xffffffff past the new count.
        const size_t entries = std::max<size_t>(vremap.size(), nv);
        hr = create_buffer(DWORD(entries * 4), &remap_buffer);
        if (FAILED(hr)) return hr;
        DWORD *out = static_cast<DWORD *>(remap_buffer->GetBufferPointer());
        std::fill(out, out + entries, kNone);
        std::memcpy(out, vremap.data(), vremap.size() * 4);
    }

    // Write the mesh.
    bool identity_vertices = vremap.size() == nv;
    for (DWORD v = 0; identity_vertices && v < vremap.size(); ++v) identity_vertices = vremap[v] == v;
    if (!identity_vertices) {
        std::vector<BYTE> vb(vremap.size() * m.stride);
        for (size_t v = 0; v < vremap.size(); ++v)
            std::memcpy(vb.data() + v * m.stride, m.vertices.data() + size_t(vremap[v]) * m.stride, m.stride);
        hr = vremap.size() == nv ? write_vertices(fn, vb.data(), vb.size())
                                 : resize_vertices(fn, DWORD(vremap.size()), vb.data());
        if (FAILED(hr)) {
            if (remap_buffer) remap_buffer->Release();
            return hr;
        }
    }
    hr = write_indices(fn, new_indices);
    if (FAILED(hr)) {
        if (remap_buffer) remap_buffer->Release();
        return hr;
    }
    std::vector<DWORD> old_attrib = attrib_;
    for (DWORD i = 0; i < nf; ++i) attrib_[i] = old_attrib[order[i]];

    table_.clear();
    if (sort) {
        for (const auto &r : ranges) {
            D3DXATTRIBUTERANGE a;
            a.AttribId = attrib_[r.first];
            a.FaceStart = r.first;
            a.FaceCount = r.second - r.first;
            DWORD lo = kNone, hi = 0;
            for (size_t i = size_t(r.first) * 3; i < size_t(r.second) * 3; ++i) {
                lo = std::min(lo, new_indices[i]);
                hi = std::max(hi, new_indices[i]);
            }
            a.VertexStart = lo;
            a.VertexCount = hi - lo + 1;
            table_.push_back(a);
        }
    }

    if (pAdjacencyOut) {
        std::vector<DWORD> old_to_new(nf);
        for (DWORD i = 0; i < nf; ++i) old_to_new[order[i]] = i;
        for (DWORD i = 0; i < nf; ++i)
            for (int e = 0; e < 3; ++e) {
                const DWORD a = adjacency[size_t(order[i]) * 3 + e];
                pAdjacencyOut[size_t(i) * 3 + e] = a == kNone ? kNone : old_to_new[a];
            }
    }
    if (pFaceRemap) std::memcpy(pFaceRemap, order.data(), order.size() * 4);
    if (ppVertexRemap) *ppVertexRemap = remap_buffer;
    return D3D_OK;
}

HRESULT Mesh::Optimize(DWORD Flags, CONST DWORD *pAdjacencyIn, DWORD *pAdjacencyOut, DWORD *pFaceRemap,
                       LPD3DXBUFFER *ppVertexRemap, LPD3DXMESH *ppOptMesh)
{
    static const char *const fn = "ID3DXMesh::Optimize";
    if (!ppOptMesh) return report_invalid_call(fn, "NULL ppOptMesh");
    *ppOptMesh = nullptr;
    // The upper byte is D3DXMESHOPT_*, the rest the new mesh's D3DXMESH_* options.
    const DWORD opt = Flags & 0xff000000u;
    const DWORD options = Flags & 0x00ffffffu & ~DWORD(D3DXMESH_VB_SHARE);
    if (Flags & D3DXMESH_VB_SHARE)
        return report_unsupported(fn, "D3DXMESHOPT_SHAREVB (an optimized mesh does not share its vertex buffer)");
    ID3DXMesh *clone_mesh = nullptr;
    HRESULT hr = CloneMeshFVF(options, fvf_, device_, &clone_mesh);
    if (FAILED(hr)) return hr;
    hr = clone_mesh->OptimizeInplace(opt, pAdjacencyIn, pAdjacencyOut, pFaceRemap, ppVertexRemap);
    if (FAILED(hr)) {
        clone_mesh->Release();
        return hr;
    }
    *ppOptMesh = clone_mesh;
    return D3D_OK;
}

} // namespace d3dx_compat
