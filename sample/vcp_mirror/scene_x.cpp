// scene_x.cpp - DirectX .x scenes (see scene.h, load_x_scene).
//
// Why the project's parser and not D3DXLoadMeshFromX: DX8's D3DXLoadMeshFromX
// merges every Mesh of the file into one ID3DXMesh, so the frame and mesh names
// that say which polygon is the mirror are gone (D3DX8 has no hierarchy loader;
// D3DXLoadMeshHierarchyFromX is D3DX9, and DX8 programs walked frames through
// IDirectXFile, which d3dx_compat does not provide). The GL-free parser that
// D3DXLoadMeshFromX runs (d3dx_compat_xfile) builds the same merged mesh and
// also says which part came from which Mesh, inside which frames, under which
// transform: the scene gets exactly D3DXLoadMeshFromX's vertices, split by
// name, and scene loading stays device-free like the OBJ path.
#include "scene.h"

#include "multi_mirror.h"
#include "scene_detail.h"

#include "xfile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <exception>
#include <map>

namespace vcp {
namespace {

namespace xf = d3dx_compat::xfile;

SceneLoad fail(const std::string &path, const std::string &what)
{
    SceneLoad r;
    r.error = "load_x_scene(): " + path + ": " + what;
    return r;
}

std::string lower(const std::string &s)
{
    std::string out;
    for (char c : s) out += char(std::tolower((unsigned char)c));
    return out;
}

bool is_mirror(const std::string &name) { return lower(name) == "mirror"; }

std::string directory_of(const std::string &path)
{
    size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

D3DXMATRIX matrix_of(const std::array<float, 16> &m)
{
    D3DXMATRIX out;
    for (int i = 0; i < 16; ++i) out.m[i / 4][i % 4] = m[size_t(i)];
    return out;
}

// A Mesh object's raw polygons (positions, file order), through its frame chain
// as D3DXLoadMeshFromX transforms vertices (D3DXVec3TransformCoord). build_mesh
// has read the same object already: the counts and indices are in range.
std::vector<std::vector<D3DXVECTOR3>> raw_polygons(const xf::Object &o, const D3DXMATRIX &m)
{
    std::vector<std::vector<D3DXVECTOR3>> out;
    const std::vector<uint32_t> &w = o.words;
    auto f32 = [&w](size_t i) {
        float f;
        std::memcpy(&f, &w[i], 4);
        return f;
    };
    size_t i = 0;
    const uint32_t nv = w.at(i++);
    std::vector<D3DXVECTOR3> pos(nv);
    for (uint32_t v = 0; v < nv; ++v, i += 3) {
        D3DXVECTOR3 p(f32(i), f32(i + 1), f32(i + 2));
        D3DXVec3TransformCoord(&pos[v], &p, &m);
    }
    const uint32_t nf = w.at(i++);
    for (uint32_t f = 0; f < nf; ++f) {
        const uint32_t n = w.at(i++);
        std::vector<D3DXVECTOR3> poly;
        for (uint32_t k = 0; k < n; ++k) poly.push_back(pos.at(w.at(i++)));
        out.push_back(poly);
    }
    return out;
}

SceneLoad load_x_scene_impl(const std::string &path, const std::string &bytes)
{
    xf::Document doc;
    xf::Status st = xf::parse_xfile(bytes.data(), bytes.size(), path, &doc);
    if (!st.ok()) return fail(path, "malformed .x file: " + st.message);
    xf::MeshData md;
    st = xf::build_mesh(doc, &md);
    if (st.code == xf::Status::NoMesh) return fail(path, "no Mesh with vertices in the file");
    if (!st.ok()) return fail(path, "malformed .x file: " + st.message);

    // Positions the float pipeline can use (as for OBJ: products stay finite).
    constexpr double kMaxCoordinate = 1e18;
    const size_t nv = md.num_vertices();
    D3DXVECTOR3 lo(1e30f, 1e30f, 1e30f), hi(-1e30f, -1e30f, -1e30f);
    for (size_t v = 0; v < nv; ++v) {
        for (int k = 0; k < 3; ++k)
            if (!(std::fabs(double(md.positions[3 * v + k])) <= kMaxCoordinate))
                return fail(path, "vertex " + std::to_string(v) +
                                      " (after its frame transforms) has a coordinate that is not finite or beyond 1e18");
        D3DXVECTOR3 p(md.positions[3 * v], md.positions[3 * v + 1], md.positions[3 * v + 2]);
        D3DXVec3Minimize(&lo, &lo, &p);
        D3DXVec3Maximize(&hi, &hi, &p);
    }
    const bool has_normals = (md.fvf & xf::kFvfNormal) != 0, has_uv = (md.fvf & xf::kFvfTex1) != 0;
    if (has_normals)
        for (float n : md.normals)
            if (!std::isfinite(n)) return fail(path, "a normal is not finite (after its frame transforms)");
    if (has_uv)
        for (float t : md.texcoords)
            if (!std::isfinite(t)) return fail(path, "a texture coordinate is not finite");

    const std::string dir = directory_of(path);
    Scene scene;
    std::vector<std::vector<D3DXVECTOR3>> mirror_faces;
    std::vector<std::string> mirror_face_lines;
    const size_t parts = md.part_first_face.size();
    // Each part's name (its Mesh's, else its nearest named Frame's) and whether
    // it is Scene::mirror: in a Frame or Mesh named 'mirror'; in a file without
    // one, the parts of the first name that is_extra_mirror_name (mirror.NNN,
    // mirror_*). The other named mirrors stay meshes, for scene_mirrors().
    std::vector<std::string> part_name(parts);
    std::vector<char> part_mirror(parts, 0);
    bool any_mirror = false;
    for (size_t p = 0; p < parts; ++p) {
        const xf::Object &obj = doc.objects[size_t(md.part_object[p])];
        const std::vector<std::string> &frames = md.part_frames[p];
        bool mirror = is_mirror(obj.name);
        for (const std::string &f : frames) mirror = mirror || is_mirror(f);
        std::string name = obj.name;
        for (size_t k = frames.size(); name.empty() && k > 0; --k) name = frames[k - 1];
        if (name.empty()) name = "mesh" + std::to_string(p);
        part_name[p] = name;
        part_mirror[p] = mirror;
        any_mirror = any_mirror || mirror;
    }
    if (!any_mirror)
        for (size_t p = 0; p < parts; ++p)
            if (is_extra_mirror_name(part_name[p])) {
                scene.mirror_name = part_name[p];
                for (size_t q = p; q < parts; ++q) part_mirror[q] = part_name[q] == part_name[p];
                break;
            }
    for (size_t p = 0; p < parts; ++p) {
        const xf::Object &obj = doc.objects[size_t(md.part_object[p])];
        const bool mirror = part_mirror[p] != 0;
        const std::string &name = part_name[p];
        const std::string where = doc.where(obj.where) + ": Mesh '" + name + "'";
        if (mirror) {
            std::vector<std::vector<D3DXVECTOR3>> polys = raw_polygons(obj, matrix_of(md.part_transform[p]));
            for (size_t f = 0; f < polys.size(); ++f) {
                mirror_faces.push_back(polys[f]);
                mirror_face_lines.push_back(where + " face " + std::to_string(f) + ": ");
            }
            continue;
        }
        const uint32_t f0 = md.part_first_face[p];
        const uint32_t f1 = p + 1 < parts ? md.part_first_face[p + 1] : uint32_t(md.num_faces());
        // One scene mesh per material, in attribute order (build_mesh sorted the
        // part's faces by attribute); vertices compacted per mesh, in first use.
        const size_t first_mesh = scene.meshes.size();
        std::map<uint32_t, size_t> mesh_of; // attribute -> this part's mesh (from first_mesh)
        std::vector<std::map<uint32_t, uint32_t>> remap; // per mesh: md vertex -> mesh vertex
        for (uint32_t f = f0; f < f1; ++f) {
            const uint32_t a = md.attributes[f];
            auto it = mesh_of.find(a);
            if (it == mesh_of.end()) {
                Mesh m;
                m.name = name;
                bool several = false;
                for (uint32_t g = f0; g < f1 && !several; ++g) several = md.attributes[g] != a;
                if (several) m.name += "/" + std::to_string(a);
                const xf::Material &mt = md.materials.at(a);
                m.material.diffuse = Color3{mt.diffuse[0], mt.diffuse[1], mt.diffuse[2]};
                m.material.ambient = m.material.diffuse;
                m.material.emissive = Color3{mt.emissive[0], mt.emissive[1], mt.emissive[2]};
                if (mt.has_texture && !mt.texture.empty())
                    m.material.texture = mt.texture[0] == '/' ? mt.texture : dir + mt.texture;
                it = mesh_of.emplace(a, scene.meshes.size() - first_mesh).first;
                scene.meshes.push_back(m);
                remap.emplace_back();
            }
            Mesh &m = scene.meshes[first_mesh + it->second];
            std::map<uint32_t, uint32_t> &index_of = remap[it->second];
            const uint32_t *tri = &md.indices[3 * size_t(f)];
            D3DXVECTOR3 corner[3];
            for (int k = 0; k < 3; ++k)
                corner[k] = D3DXVECTOR3(md.positions[3 * size_t(tri[k])], md.positions[3 * size_t(tri[k]) + 1],
                                        md.positions[3 * size_t(tri[k]) + 2]);
            // A Mesh without MeshNormals (build_mesh gives it zero normals when
            // another Mesh has them): the face's own normal on vertices of its
            // own, as for OBJ.
            D3DXVECTOR3 face_n(0, 0, 0);
            {
                D3DXVECTOR3 e1 = corner[1] - corner[0], e2 = corner[2] - corner[0];
                D3DXVec3Cross(&face_n, &e1, &e2);
                D3DXVec3Normalize(&face_n, &face_n);
            }
            for (int k = 0; k < 3; ++k) {
                const uint32_t v = tri[k];
                const D3DXVECTOR3 n = has_normals ? D3DXVECTOR3(md.normals[3 * size_t(v)], md.normals[3 * size_t(v) + 1],
                                                                md.normals[3 * size_t(v) + 2])
                                                  : D3DXVECTOR3(0, 0, 0);
                const bool flat = n.x == 0 && n.y == 0 && n.z == 0;
                if (!flat) {
                    auto found = index_of.find(v);
                    if (found != index_of.end()) {
                        m.indices.push_back(found->second);
                        continue;
                    }
                    index_of.emplace(v, uint32_t(m.vertices.size()));
                }
                Vertex out;
                out.position = corner[k];
                out.normal = flat ? face_n : n;
                out.uv = has_uv ? D3DXVECTOR2(md.texcoords[2 * size_t(v)], md.texcoords[2 * size_t(v) + 1])
                                : D3DXVECTOR2(0, 0);
                m.indices.push_back(uint32_t(m.vertices.size()));
                m.vertices.push_back(out);
            }
        }
    }
    if (mirror_faces.empty()) return fail(path, "no Frame or Mesh named 'mirror', 'mirror.NNN' or 'mirror_*'");
    SceneLoad r = detail::finish_mirror_scene(path, std::move(scene), mirror_faces, mirror_face_lines, lo, hi);
    const std::string obj_prefix = "load_obj_scene(): ";
    if (!r.ok && r.error.compare(0, obj_prefix.size(), obj_prefix) == 0)
        r.error = "load_x_scene(): " + r.error.substr(obj_prefix.size());
    return r;
}

} // namespace

SceneLoad load_x_scene_text(const std::string &path, const std::string &bytes)
{
    try {
        return load_x_scene_impl(path, bytes);
    } catch (const std::exception &e) {
        return fail(path, std::string("internal error: ") + e.what());
    } catch (...) {
        return fail(path, "internal error");
    }
}

SceneLoad load_x_scene(const std::string &path)
{
    std::string bytes, why;
    if (!read_regular_file(path, kMaxSceneFileBytes, &bytes, &why)) {
        SceneLoad r;
        r.error = "load_x_scene(): " + why;
        return r;
    }
    return load_x_scene_text(path, bytes);
}

SceneLoad load_scene_file(const std::string &path)
{
    const std::string l = lower(path);
    if (l.size() >= 2 && l.compare(l.size() - 2, 2, ".x") == 0) return load_x_scene(path);
    return load_obj_scene(path);
}

} // namespace vcp
