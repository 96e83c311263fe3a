// xfile_mesh.cpp - D3DXLoadMeshFromX's semantics over a parsed .x document:
// the merged mesh of every Mesh in the file (see xfile.h, docs/xfile.md).
#include "xfile.h"

#include "d3dx8math.h"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace d3dx_compat {
namespace xfile {

Material default_material()
{
    Material m;
    m.diffuse[0] = m.diffuse[1] = m.diffuse[2] = 0.5f;
    m.specular[0] = m.specular[1] = m.specular[2] = 0.5f;
    return m;
}

namespace {

struct MeshError {
    std::string message;
};

// Bounds-checked sequential reads of an object's words.
class Cursor {
public:
    Cursor(const Document &doc, const Object &o) : doc_(doc), o_(o) {}
    uint32_t u32(const char *what)
    {
        if (i_ >= o_.words.size()) fail(std::string("data ends before ") + what);
        return o_.words[i_++];
    }
    float f32(const char *what)
    {
        const uint32_t w = u32(what);
        float f;
        std::memcpy(&f, &w, 4);
        return f;
    }
    size_t left() const { return o_.words.size() - i_; }
    [[noreturn]] void fail(const std::string &m) const
    {
        throw MeshError{doc_.source + ": " + doc_.where(o_.where) + ": " + doc_.templates[o_.tmpl].name +
                        (o_.name.empty() ? "" : " '" + o_.name + "'") + ": " + m};
    }

private:
    const Document &doc_;
    const Object &o_;
    size_t i_ = 0;
};

bool is_identity(const D3DXMATRIX &m)
{
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            if (m.m[r][c] != (r == c ? 1.0f : 0.0f)) return false;
    return true;
}

struct Part {
    uint32_t first_vertex = 0, first_face = 0;
    uint32_t num_materials = 0; // from its MeshMaterialList
    uint32_t fvf = kFvfXyz;
};

class Builder {
public:
    Builder(const Document &doc, MeshData *out) : doc_(doc), out_(*out)
    {
        uint64_t words = 0;
        for (const Object &o : doc.objects) words += o.words.size() + o.strings.size() + 1;
        // Output and visits allowed: a multiple of what the file holds, so that
        // references cannot multiply a small file into an unbounded mesh.
        out_budget_ = words * 64 + (uint64_t(1) << 20);
        visit_budget_ = doc.objects.size() * 64 + (uint64_t(1) << 20);
    }

    void run()
    {
        D3DXMATRIX identity;
        D3DXMatrixIdentity(&identity);
        for (int top : doc_.top) {
            const Guid &g = tmpl_guid(top);
            if (g == kTidMesh)
                add_mesh(top, identity);
            else if (g == kTidFrame)
                visit_frame(top, identity, 0);
        }
        finish();
    }

    std::vector<Part> parts;
    std::vector<Material> part_materials; // concatenated, per part in order
    std::vector<uint32_t> local_attr;     // per face, before offsetting

private:
    const Guid &tmpl_guid(int obj) const { return doc_.templates[doc_.objects[obj].tmpl].guid; }

    void visit_frame(int frame, const D3DXMATRIX &parent, int depth)
    {
        const Object &f = doc_.objects[frame];
        if (depth > kMaxDepth) Cursor(doc_, f).fail("frames nested deeper than " + std::to_string(kMaxDepth));
        if (visit_budget_-- == 0) Cursor(doc_, f).fail("references expand to more frames than the file can describe");
        // A frame's matrices map its space into its parent's: with D3DX's row
        // vectors, world = local * parent. A later FrameTransformMatrix in the
        // same frame applies to the children after it, as a further level.
        D3DXMATRIX current = parent;
        frames_.push_back(f.name);
        for (const Child &c : f.children) {
            if (c.object < 0) continue;
            const Guid &g = tmpl_guid(c.object);
            if (g == kTidMesh) {
                add_mesh(c.object, current);
            } else if (g == kTidFrameTransformMatrix) {
                const Object &mo = doc_.objects[c.object];
                Cursor cur(doc_, mo);
                if (mo.words.size() != 16) cur.fail("expected 16 floats");
                D3DXMATRIX local;
                for (int i = 0; i < 16; ++i) local.m[i / 4][i % 4] = cur.f32("the matrix");
                D3DXMATRIX combined;
                D3DXMatrixMultiply(&combined, &local, &current);
                current = combined;
            } else if (g == kTidFrame) {
                visit_frame(c.object, current, depth + 1);
            }
        }
        frames_.pop_back();
    }

    void spend(uint64_t n, const Object &o)
    {
        if (n > out_budget_) Cursor(doc_, o).fail("references expand to a mesh larger than the file can describe");
        out_budget_ -= n;
    }

    void add_mesh(int obj, const D3DXMATRIX &xf)
    {
        const Object &mo = doc_.objects[obj];
        Cursor cur(doc_, mo);
        const uint32_t nv = cur.u32("nVertices");
        if (static_cast<uint64_t>(nv) * 3 > cur.left())
            cur.fail("nVertices " + std::to_string(nv) + " exceeds the data");
        std::vector<float> pos(static_cast<size_t>(nv) * 3);
        for (float &v : pos) v = cur.f32("the vertices");
        const uint32_t nf = cur.u32("nFaces");
        if (nf > cur.left()) cur.fail("nFaces " + std::to_string(nf) + " exceeds the data");
        std::vector<uint32_t> corners;    // polygon corners, file order
        std::vector<uint32_t> face_sizes; // corners per polygon
        face_sizes.reserve(nf);
        for (uint32_t f = 0; f < nf; ++f) {
            const uint32_t n = cur.u32("a face");
            if (n < 3)
                cur.fail("face " + std::to_string(f) + " has " + std::to_string(n) + " vertices (at least 3 needed)");
            if (n > cur.left())
                cur.fail("face " + std::to_string(f) + " claims " + std::to_string(n) + " indices, more than the data");
            for (uint32_t k = 0; k < n; ++k) {
                const uint32_t idx = cur.u32("a face index");
                if (idx >= nv)
                    cur.fail("face " + std::to_string(f) + " uses vertex " + std::to_string(idx) + " of " +
                             std::to_string(nv));
                corners.push_back(idx);
            }
            face_sizes.push_back(n);
        }
        if (nv == 0) return; // native: a mesh without vertices is skipped
        spend(static_cast<uint64_t>(corners.size()) * 4 + nv, mo);

        Part part;
        part.fvf = kFvfXyz;
        std::vector<float> normals;          // per normal index
        std::vector<uint32_t> normal_corner; // per corner: normal index
        std::vector<float> uv;
        std::vector<uint32_t> colors;
        std::vector<uint32_t> face_material;
        std::vector<Material> mats;

        for (const Child &c : mo.children) {
            if (c.object < 0) continue;
            const Object &co = doc_.objects[c.object];
            const Guid &g = tmpl_guid(c.object);
            Cursor cc(doc_, co);
            if (g == kTidMeshNormals) {
                const uint32_t nn = cc.u32("nNormals");
                if (static_cast<uint64_t>(nn) * 3 > cc.left())
                    cc.fail("nNormals " + std::to_string(nn) + " exceeds the data");
                normals.assign(static_cast<size_t>(nn) * 3, 0.0f);
                for (uint32_t i = 0; i < nn; ++i) {
                    D3DXVECTOR3 v;
                    v.x = cc.f32("the normals");
                    v.y = cc.f32("the normals");
                    v.z = cc.f32("the normals");
                    D3DXVec3Normalize(&v, &v);
                    normals[i * 3] = v.x;
                    normals[i * 3 + 1] = v.y;
                    normals[i * 3 + 2] = v.z;
                }
                const uint32_t nfn = cc.u32("nFaceNormals");
                if (nfn != nf)
                    cc.fail("nFaceNormals " + std::to_string(nfn) + " differs from the mesh's " + std::to_string(nf) +
                            " faces");
                normal_corner.clear();
                normal_corner.reserve(corners.size());
                for (uint32_t f = 0; f < nf; ++f) {
                    const uint32_t n = cc.u32("a face normal");
                    if (n != face_sizes[f])
                        cc.fail("face " + std::to_string(f) + " has " + std::to_string(n) + " normal indices for " +
                                std::to_string(face_sizes[f]) + " vertices");
                    for (uint32_t k = 0; k < n; ++k) {
                        const uint32_t ni = cc.u32("a normal index");
                        if (ni >= nn)
                            cc.fail("face " + std::to_string(f) + " uses normal " + std::to_string(ni) + " of " +
                                    std::to_string(nn));
                        normal_corner.push_back(ni);
                    }
                }
                part.fvf |= kFvfNormal;
            } else if (g == kTidMeshTextureCoords) {
                const uint32_t n = cc.u32("nTextureCoords");
                if (n != nv)
                    cc.fail("nTextureCoords " + std::to_string(n) + " differs from the mesh's " + std::to_string(nv) +
                            " vertices");
                if (static_cast<uint64_t>(n) * 2 > cc.left()) cc.fail("nTextureCoords exceeds the data");
                uv.assign(static_cast<size_t>(n) * 2, 0.0f);
                for (float &v : uv) v = cc.f32("the texture coordinates");
                part.fvf |= kFvfTex1;
            } else if (g == kTidMeshVertexColors) {
                const uint32_t n = cc.u32("nVertexColors");
                if (static_cast<uint64_t>(n) * 5 > cc.left())
                    cc.fail("nVertexColors " + std::to_string(n) + " exceeds the data");
                colors.assign(nv, 0x00FFFFFFu); // native: unlisted vertices are white with alpha 0
                for (uint32_t i = 0; i < n; ++i) {
                    const uint32_t vi = cc.u32("a vertex color index");
                    if (vi >= nv)
                        cc.fail("vertex color " + std::to_string(i) + " is for vertex " + std::to_string(vi) + " of " +
                                std::to_string(nv));
                    float rgba[4];
                    uint32_t b[4];
                    for (int k = 0; k < 4; ++k) {
                        rgba[k] = std::min(1.0f, std::max(0.0f, cc.f32("a vertex color")));
                        b[k] = static_cast<uint32_t>(static_cast<uint8_t>(rgba[k] * 255.0f + 0.5f));
                    }
                    colors[vi] = (b[3] << 24) | (b[0] << 16) | (b[1] << 8) | b[2];
                }
                part.fvf |= kFvfDiffuse;
            } else if (g == kTidMeshMaterialList) {
                mats.clear();
                face_material.clear();
                const uint32_t nm = cc.u32("nMaterials");
                if (nm == 0) continue;
                const uint32_t nfi = cc.u32("nFaceIndexes");
                if (nfi != nf)
                    cc.fail("nFaceIndexes " + std::to_string(nfi) + " differs from the mesh's " + std::to_string(nf) +
                            " faces");
                face_material.resize(nf);
                for (uint32_t f = 0; f < nf; ++f) {
                    const uint32_t m = cc.u32("a face material");
                    if (m >= nm)
                        cc.fail("face " + std::to_string(f) + " uses material " + std::to_string(m) + " of " +
                                std::to_string(nm));
                    face_material[f] = m;
                }
                for (const Child &mc : co.children) {
                    if (mc.object < 0 || tmpl_guid(mc.object) != kTidMaterial) continue;
                    if (mats.size() >= nm)
                        cc.fail("more Material objects than its " + std::to_string(nm) + " materials");
                    mats.push_back(read_material(mc.object));
                }
                if (mats.size() != nm)
                    cc.fail(std::to_string(mats.size()) + " Material objects for " + std::to_string(nm) + " materials");
            }
        }

        // One vertex per position/normal pair (normals compared by value), in
        // order of first use; the original vertex keeps the first normal.
        const uint32_t base = static_cast<uint32_t>(out_.positions.size() / 3);
        std::vector<uint32_t> src; // per output vertex: its position index
        src.resize(nv);
        std::iota(src.begin(), src.end(), 0u);
        std::vector<float> vnormal;
        if (part.fvf & kFvfNormal) {
            const uint32_t kNone = 0xFFFFFFFFu;
            std::vector<uint32_t> normal_of(nv, kNone); // per output vertex: normal index
            std::vector<uint32_t> next_dup(nv, kNone);  // chain of duplicates per position
            for (size_t i = 0; i < corners.size(); ++i) {
                const uint32_t vi = corners[i], ni = normal_corner[i];
                if (normal_of[vi] == kNone) {
                    normal_of[vi] = ni;
                    continue;
                }
                const float *nn = &normals[static_cast<size_t>(ni) * 3];
                uint32_t d = vi;
                for (;;) {
                    const float *cn = &normals[static_cast<size_t>(normal_of[d]) * 3];
                    if (nn[0] == cn[0] && nn[1] == cn[1] && nn[2] == cn[2]) {
                        corners[i] = d;
                        break;
                    }
                    if (next_dup[d] == kNone) {
                        const uint32_t nd = static_cast<uint32_t>(src.size());
                        src.push_back(vi);
                        normal_of.push_back(ni);
                        next_dup.push_back(kNone);
                        next_dup[d] = nd;
                        corners[i] = nd;
                        break;
                    }
                    d = next_dup[d];
                }
            }
            vnormal.assign(src.size() * 3, 0.0f); // unused positions: zero normal
            for (size_t v = 0; v < src.size(); ++v)
                if (normal_of[v] != kNone)
                    std::memcpy(&vnormal[v * 3], &normals[static_cast<size_t>(normal_of[v]) * 3], 12);
        }
        const size_t out_nv = src.size();
        if (static_cast<uint64_t>(base) + out_nv > 0xFFFFFFF0ull)
            Cursor(doc_, mo).fail("more than 2^32 vertices in all");

        // Vertices (transformed).
        const bool ident = is_identity(xf);
        D3DXMATRIX normal_xf;
        if (!ident) {
            D3DXMATRIX inv;
            if (D3DXMatrixInverse(&inv, nullptr, &xf))
                D3DXMatrixTranspose(&normal_xf, &inv);
            else
                normal_xf = xf;
        }
        for (size_t v = 0; v < out_nv; ++v) {
            D3DXVECTOR3 p(pos[src[v] * 3], pos[src[v] * 3 + 1], pos[src[v] * 3 + 2]);
            if (!ident) D3DXVec3TransformCoord(&p, &p, &xf);
            out_.positions.push_back(p.x);
            out_.positions.push_back(p.y);
            out_.positions.push_back(p.z);
            D3DXVECTOR3 n(0.0f, 0.0f, 0.0f);
            if (part.fvf & kFvfNormal) {
                n = D3DXVECTOR3(vnormal[v * 3], vnormal[v * 3 + 1], vnormal[v * 3 + 2]);
                if (!ident) {
                    D3DXVec3TransformNormal(&n, &n, &normal_xf);
                    D3DXVec3Normalize(&n, &n);
                }
            }
            out_.normals.push_back(n.x);
            out_.normals.push_back(n.y);
            out_.normals.push_back(n.z);
            out_.colors.push_back((part.fvf & kFvfDiffuse) ? colors[src[v]] : 0u);
            out_.texcoords.push_back((part.fvf & kFvfTex1) ? uv[src[v] * 2] : 0.0f);
            out_.texcoords.push_back((part.fvf & kFvfTex1) ? uv[src[v] * 2 + 1] : 0.0f);
        }

        // Triangles: fans, then (with materials) stably sorted by attribute.
        std::vector<uint32_t> tris;
        std::vector<uint32_t> tri_attr;
        size_t ci = 0;
        for (uint32_t f = 0; f < nf; ++f) {
            const uint32_t n = face_sizes[f];
            for (uint32_t k = 1; k + 1 < n; ++k) {
                tris.push_back(base + corners[ci]);
                tris.push_back(base + corners[ci + k]);
                tris.push_back(base + corners[ci + k + 1]);
                tri_attr.push_back(face_material.empty() ? 0u : face_material[f]);
            }
            ci += n;
        }
        std::vector<uint32_t> order(tri_attr.size());
        std::iota(order.begin(), order.end(), 0u);
        if (!mats.empty())
            std::stable_sort(order.begin(), order.end(),
                             [&](uint32_t a, uint32_t b) { return tri_attr[a] < tri_attr[b]; });
        part.first_vertex = base;
        part.first_face = static_cast<uint32_t>(out_.indices.size() / 3);
        for (uint32_t t : order) {
            out_.indices.push_back(tris[t * 3]);
            out_.indices.push_back(tris[t * 3 + 1]);
            out_.indices.push_back(tris[t * 3 + 2]);
            local_attr.push_back(tri_attr[t]);
        }
        part.num_materials = static_cast<uint32_t>(mats.size());
        for (Material &m : mats) part_materials.push_back(std::move(m));
        parts.push_back(part);
        out_.part_object.push_back(obj);
        out_.part_frames.push_back(frames_);
        std::array<float, 16> m;
        for (int i = 0; i < 16; ++i) m[i] = xf.m[i / 4][i % 4];
        out_.part_transform.push_back(m);
    }

    Material read_material(int obj)
    {
        const Object &o = doc_.objects[obj];
        Cursor c(doc_, o);
        if (o.words.size() != 11) c.fail("expected 11 floats (faceColor, power, specularColor, emissiveColor)");
        Material m;
        for (float &v : m.diffuse) v = c.f32("faceColor");
        m.power = c.f32("power");
        for (int k = 0; k < 3; ++k) m.specular[k] = c.f32("specularColor");
        m.specular[3] = 1.0f;
        for (int k = 0; k < 3; ++k) m.emissive[k] = c.f32("emissiveColor");
        m.emissive[3] = 1.0f;
        m.ambient[3] = 1.0f; // native: Ambient (0, 0, 0, 1); the format has none
        for (const Child &ch : o.children) {
            if (ch.object < 0 || tmpl_guid(ch.object) != kTidTextureFilename) continue;
            const Object &t = doc_.objects[ch.object];
            if (t.strings.empty()) Cursor(doc_, t).fail("expected a file name");
            m.has_texture = true;
            m.texture = t.strings.front();
        }
        return m;
    }

    void finish()
    {
        uint32_t fvf = kFvfXyz;
        for (const Part &p : parts) fvf |= p.fvf;
        out_.fvf = fvf;
        if (!(fvf & kFvfNormal)) std::vector<float>().swap(out_.normals);
        if (!(fvf & kFvfDiffuse)) std::vector<uint32_t>().swap(out_.colors);
        if (!(fvf & kFvfTex1)) std::vector<float>().swap(out_.texcoords);
        bool any = false;
        for (const Part &p : parts) any = any || p.num_materials > 0;
        out_.attributes.assign(local_attr.size(), 0u);
        out_.materials.clear();
        size_t pm = 0;
        for (size_t i = 0; i < parts.size(); ++i) {
            const Part &p = parts[i];
            out_.part_first_face.push_back(p.first_face);
            out_.part_first_vertex.push_back(p.first_vertex);
            if (!any) continue; // no mesh has materials: one default material, attribute 0
            // Attribute ids continue across meshes; a mesh without materials
            // gets a default material of its own.
            const uint32_t base = static_cast<uint32_t>(out_.materials.size());
            if (p.num_materials) {
                for (uint32_t k = 0; k < p.num_materials; ++k) out_.materials.push_back(part_materials[pm++]);
            } else {
                out_.materials.push_back(default_material());
            }
            const size_t end_face = i + 1 < parts.size() ? parts[i + 1].first_face : local_attr.size();
            for (size_t f = p.first_face; f < end_face; ++f)
                out_.attributes[f] = base + (p.num_materials ? local_attr[f] : 0u);
        }
        if (out_.materials.empty()) out_.materials.push_back(default_material());
    }

    const Document &doc_;
    MeshData &out_;
    std::vector<std::string> frames_; // the frames being visited, outermost first
    uint64_t out_budget_ = 0, visit_budget_ = 0;
};

} // namespace

Status build_mesh(const Document &doc, MeshData *out)
{
    *out = MeshData();
    try {
        Builder b(doc, out);
        b.run();
    } catch (const MeshError &e) {
        *out = MeshData();
        return Status{Status::BadData, e.message};
    } catch (const std::bad_alloc &) {
        *out = MeshData();
        return Status{Status::BadData, doc.source + ": out of memory"};
    }
    if (out->positions.empty()) {
        *out = MeshData();
        return Status{Status::NoMesh, doc.source + ": the file contains no mesh with vertices"};
    }
    return Status{};
}

Status load_mesh(const void *data, size_t size, const std::string &source, MeshData *out)
{
    Document doc;
    Status st = parse_xfile(data, size, source, &doc);
    if (!st.ok()) {
        *out = MeshData();
        return st;
    }
    return build_mesh(doc, out);
}

} // namespace xfile
} // namespace d3dx_compat
