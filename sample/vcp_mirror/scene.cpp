// scene.cpp - the default room and the OBJ/MTL loader (see scene.h).
#include "scene.h"

#include "mirror_camera.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <functional>
#include <map>

namespace vcp {
namespace {

D3DXVECTOR3 unit(const D3DXVECTOR3 &v)
{
    D3DXVECTOR3 out;
    D3DXVec3Normalize(&out, &v);
    return out;
}
D3DXVECTOR3 cross(const D3DXVECTOR3 &a, const D3DXVECTOR3 &b)
{
    D3DXVECTOR3 out;
    D3DXVec3Cross(&out, &a, &b);
    return out;
}

using UvFn = std::function<D3DXVECTOR2(const D3DXVECTOR3 &, float s, float t)>;

// A grid of nu x nv quads from `origin` along eu and ev; front side eu x ev
// (clockwise as seen from there, D3D's front face).
void add_grid(Mesh *m, D3DXVECTOR3 origin, D3DXVECTOR3 eu, D3DXVECTOR3 ev, int nu, int nv, const UvFn &uv)
{
    const uint32_t base = uint32_t(m->vertices.size());
    const D3DXVECTOR3 n = unit(cross(eu, ev));
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i) {
            float s = float(i) / nu, t = float(j) / nv;
            D3DXVECTOR3 p = origin + s * eu + t * ev;
            m->vertices.push_back(Vertex{p, n, uv(p, s, t)});
        }
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            uint32_t a = base + j * (nu + 1) + i, b = a + 1, d = a + (nu + 1), c = d + 1;
            m->indices.insert(m->indices.end(), {a, b, c, a, c, d});
        }
}

D3DXVECTOR2 face_uv(const D3DXVECTOR3 &, float s, float t) { return D3DXVECTOR2(s, 1 - t); }

// Axis-aligned box rotated by `yaw` radians about y, outward faces.
void add_box(Mesh *m, D3DXVECTOR3 center, D3DXVECTOR3 half, float yaw)
{
    D3DXMATRIX r;
    D3DXMatrixRotationY(&r, yaw);
    auto rot = [&r](D3DXVECTOR3 v) {
        D3DXVECTOR3 out;
        D3DXVec3TransformNormal(&out, &v, &r);
        return out;
    };
    const D3DXVECTOR3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
    struct Face {
        D3DXVECTOR3 n, t1, t2;
        float hn, h1, h2;
    };
    const Face faces[6] = {{X, Y, Z, half.x, half.y, half.z},   {-X, Z, Y, half.x, half.z, half.y},
                           {Y, Z, X, half.y, half.z, half.x},   {-Y, X, Z, half.y, half.x, half.z},
                           {Z, X, Y, half.z, half.x, half.y},   {-Z, Y, X, half.z, half.y, half.x}};
    for (const Face &f : faces) {
        D3DXVECTOR3 o = center + rot(f.hn * f.n - f.h1 * f.t1 - f.h2 * f.t2);
        add_grid(m, o, rot(2 * f.h1 * f.t1), rot(2 * f.h2 * f.t2), 1, 1, face_uv);
    }
}

// One flat triangle facing away from `inside`.
void add_triangle(Mesh *m, D3DXVECTOR3 a, D3DXVECTOR3 b, D3DXVECTOR3 c, D3DXVECTOR3 inside)
{
    D3DXVECTOR3 n = cross(b - a, c - a), centre = (a + b + c) / 3, out = centre - inside;
    if (D3DXVec3Dot(&n, &out) < 0) std::swap(b, c), n = -n;
    n = unit(n);
    uint32_t base = uint32_t(m->vertices.size());
    m->vertices.push_back(Vertex{a, n, D3DXVECTOR2(0.5f, 0)});
    m->vertices.push_back(Vertex{b, n, D3DXVECTOR2(1, 1)});
    m->vertices.push_back(Vertex{c, n, D3DXVECTOR2(0, 1)});
    m->indices.insert(m->indices.end(), {base, base + 1, base + 2});
}

Mesh make_mesh(const std::string &name, Color3 color, Color3 emissive = Color3{0, 0, 0})
{
    Mesh m;
    m.name = name;
    m.material.ambient = color;
    m.material.diffuse = color;
    m.material.emissive = emissive;
    return m;
}

} // namespace

Texture make_floor_tile_texture(uint32_t size)
{
    Texture t;
    t.name = "floor_tiles";
    t.width = t.height = std::max<uint32_t>(size, 8);
    t.rgba.resize(size_t(t.width) * t.height * 4);
    const uint32_t cell = std::max<uint32_t>(t.width / 4, 2);
    for (uint32_t y = 0; y < t.height; ++y)
        for (uint32_t x = 0; x < t.width; ++x) {
            uint32_t cx = x / cell, cy = y / cell;
            // Position inside the cell in [0, 1), y down (v = 0 at the top).
            float u = float(x % cell) / cell, v = float(y % cell) / cell;
            bool light = (cx + cy) % 2 == 0;
            uint8_t r = light ? 225 : 70, g = light ? 215 : 80, b = light ? 190 : 110;
            // The "F": stem on the left, bar on top, a shorter bar in the middle.
            bool stem = u >= 0.30f && u < 0.42f && v >= 0.18f && v < 0.82f;
            bool top = u >= 0.30f && u < 0.74f && v >= 0.18f && v < 0.30f;
            bool mid = u >= 0.30f && u < 0.62f && v >= 0.44f && v < 0.55f;
            if (stem || top || mid) {
                r = light ? 30 : 240;
                g = light ? 40 : 235;
                b = light ? 90 : 150;
            }
            if (u + v < 0.22f) r = 220, g = 30, b = 30; // red wedge at the cell's top-left
            if (u < 0.03f || v < 0.03f) r = g = b = 40; // grout
            uint8_t *p = &t.rgba[(size_t(y) * t.width + x) * 4];
            p[0] = r;
            p[1] = g;
            p[2] = b;
            p[3] = 255;
        }
    return t;
}

Scene default_scene()
{
    Scene s;
    s.textures.push_back(make_floor_tile_texture(256));
    const float W = 5, H = 3; // room half-width (x, z) and height
    const D3DXVECTOR3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);

    Mesh floor = make_mesh("floor", Color3{1, 1, 1});
    floor.material.texture = "floor_tiles";
    // u along +x, v growing toward -z: the tiles' tops point at the mirror (+z).
    // One texture repeat per 2 m.
    add_grid(&floor, D3DXVECTOR3(-W, 0, -W), 2 * W * Z, 2 * W * X, 10, 10,
             [](const D3DXVECTOR3 &p, float, float) { return D3DXVECTOR2((p.x + 5) / 2, (5 - p.z) / 2); });
    s.meshes.push_back(floor);

    Mesh ceiling = make_mesh("ceiling", Color3{0.9f, 0.9f, 0.88f});
    add_grid(&ceiling, D3DXVECTOR3(-W, H, -W), 2 * W * X, 2 * W * Z, 5, 5, face_uv);
    s.meshes.push_back(ceiling);

    Color3 wall_color{0.78f, 0.72f, 0.62f};
    Mesh walls = make_mesh("walls", wall_color);
    add_grid(&walls, D3DXVECTOR3(-W, 0, -W), H * Y, 2 * W * Z, 3, 10, face_uv);  // left, faces +x
    add_grid(&walls, D3DXVECTOR3(W, 0, -W), 2 * W * Z, H * Y, 10, 3, face_uv);   // right, faces -x
    add_grid(&walls, D3DXVECTOR3(-W, 0, -W), 2 * W * X, H * Y, 10, 3, face_uv);  // front (behind the camera), faces +z
    s.meshes.push_back(walls);

    // The back wall z = 5, faces -z, broken by the hole the mirror fills:
    // x in [-1.5, 1.5], y in [0, 2.5].
    const float hx = 1.5f, hy = 2.5f;
    Mesh broken = make_mesh("broken_wall", Color3{0.70f, 0.66f, 0.60f});
    add_grid(&broken, D3DXVECTOR3(-W, 0, W), H * Y, (W - hx) * X, 3, 4, face_uv);
    add_grid(&broken, D3DXVECTOR3(hx, 0, W), H * Y, (W - hx) * X, 3, 4, face_uv);
    add_grid(&broken, D3DXVECTOR3(-hx, hy, W), (H - hy) * Y, 2 * hx * X, 1, 3, face_uv);
    // Rough jambs: the hole's edges are the wall's broken thickness (0.2 m).
    Mesh jambs = make_mesh("broken_wall_edges", Color3{0.55f, 0.5f, 0.45f});
    add_grid(&jambs, D3DXVECTOR3(-hx, 0, W), 0.2f * Z, hy * Y, 1, 1, face_uv);        // faces +x
    add_grid(&jambs, D3DXVECTOR3(hx, 0, W), hy * Y, 0.2f * Z, 1, 1, face_uv);         // faces -x
    add_grid(&jambs, D3DXVECTOR3(-hx, hy, W), 2 * hx * X, 0.2f * Z, 1, 1, face_uv);   // faces -y
    s.meshes.push_back(broken);
    s.meshes.push_back(jambs);

    // The mirror at the back of the hole (z = 5.2), standing on the floor, facing -z.
    // v0 -> v1 right-to-left for the viewer = left-to-right for the virtual camera.
    s.mirror = {D3DXVECTOR3(hx, 0, W + 0.2f), D3DXVECTOR3(-hx, 0, W + 0.2f), D3DXVECTOR3(-hx, hy, W + 0.2f),
                D3DXVECTOR3(hx, hy, W + 0.2f)};
    // Floor of the hole (continues the tiles to the mirror's bottom edge).
    add_grid(&s.meshes[0], D3DXVECTOR3(-hx, 0, W), 0.2f * Z, 2 * hx * X, 1, 3,
             [](const D3DXVECTOR3 &p, float, float) { return D3DXVECTOR2((p.x + 5) / 2, (5 - p.z) / 2); });

    // A door on the left wall (x = -5), slightly proud of it, with a knob.
    Mesh door = make_mesh("door", Color3{0.45f, 0.26f, 0.12f});
    add_box(&door, D3DXVECTOR3(-W + 0.03f, 1.05f, -1.6f), D3DXVECTOR3(0.03f, 1.05f, 0.5f), 0);
    s.meshes.push_back(door);
    Mesh knob = make_mesh("door_knob", Color3{0.85f, 0.75f, 0.3f});
    add_box(&knob, D3DXVECTOR3(-W + 0.09f, 1.0f, -1.25f), D3DXVECTOR3(0.03f, 0.04f, 0.04f), 0);
    s.meshes.push_back(knob);

    // Objects in front of the mirror.
    Mesh red = make_mesh("red_box", Color3{0.8f, 0.15f, 0.12f});
    add_box(&red, D3DXVECTOR3(0.9f, 0.4f, 3.3f), D3DXVECTOR3(0.4f, 0.4f, 0.4f), 0.4f);
    s.meshes.push_back(red);
    Mesh green = make_mesh("green_column", Color3{0.15f, 0.65f, 0.2f});
    add_box(&green, D3DXVECTOR3(-1.1f, 0.75f, 2.6f), D3DXVECTOR3(0.25f, 0.75f, 0.25f), 0.5f);
    s.meshes.push_back(green);
    Mesh blue = make_mesh("blue_pyramid", Color3{0.15f, 0.3f, 0.85f});
    {
        D3DXVECTOR3 c(0.1f, 0, 1.6f), apex = c + D3DXVECTOR3(0, 1.0f, 0), inside = c + D3DXVECTOR3(0, 0.3f, 0);
        D3DXVECTOR3 b[4] = {c + D3DXVECTOR3(-0.4f, 0, -0.4f), c + D3DXVECTOR3(0.4f, 0, -0.4f),
                            c + D3DXVECTOR3(0.4f, 0, 0.4f), c + D3DXVECTOR3(-0.4f, 0, 0.4f)};
        for (int i = 0; i < 4; ++i) add_triangle(&blue, b[i], b[(i + 1) % 4], apex, inside);
        add_triangle(&blue, b[0], b[1], b[2], inside);
        add_triangle(&blue, b[0], b[2], b[3], inside);
    }
    s.meshes.push_back(blue);
    Mesh marker = make_mesh("marker", Color3{0, 0, 0}, Color3{1, 0.9f, 0.1f});
    add_box(&marker, D3DXVECTOR3(-0.3f, 1.2f, 4.0f), D3DXVECTOR3(0.05f, 0.05f, 0.05f), 0);
    s.meshes.push_back(marker);

    Light light;
    light.position = D3DXVECTOR3(0, 2.8f, 0.5f);
    light.diffuse = Color3{1, 0.97f, 0.9f};
    light.range = 30;
    light.attenuation0 = 0.6f;
    light.attenuation1 = 0.08f;
    s.lights.push_back(light);
    s.ambient = Color3{0.25f, 0.25f, 0.25f};
    s.eye = D3DXVECTOR3(0.8f, 1.7f, -2.5f);
    s.at = D3DXVECTOR3(0, 1.2f, 5);
    s.fov_y_deg = 60;
    return s;
}

Mesh mirror_mesh(const Scene &scene)
{
    Mesh m = make_mesh("mirror", Color3{1, 1, 1});
    if (scene.mirror.size() < 3) return m;
    PolygonPlane plane = polygon_plane(scene.mirror);
    D3DXVECTOR3 n = to_d3dx(plane.normal);
    D3DXVECTOR3 ex = unit(scene.mirror[1] - scene.mirror[0]), ey = cross(n, ex);
    float lo_x = 1e30f, hi_x = -1e30f, lo_y = 1e30f, hi_y = -1e30f;
    for (const D3DXVECTOR3 &p : scene.mirror) {
        D3DXVECTOR3 d = p - scene.mirror[0];
        lo_x = std::min(lo_x, D3DXVec3Dot(&d, &ex));
        hi_x = std::max(hi_x, D3DXVec3Dot(&d, &ex));
        lo_y = std::min(lo_y, D3DXVec3Dot(&d, &ey));
        hi_y = std::max(hi_y, D3DXVec3Dot(&d, &ey));
    }
    for (const D3DXVECTOR3 &p : scene.mirror) {
        D3DXVECTOR3 d = p - scene.mirror[0];
        float u = (D3DXVec3Dot(&d, &ex) - lo_x) / std::max(hi_x - lo_x, 1e-30f);
        float v = (hi_y - D3DXVec3Dot(&d, &ey)) / std::max(hi_y - lo_y, 1e-30f);
        m.vertices.push_back(Vertex{p, n, D3DXVECTOR2(u, v)});
    }
    for (uint32_t i = 1; i + 1 < scene.mirror.size(); ++i) m.indices.insert(m.indices.end(), {0, i, i + 1});
    return m;
}

// ---- OBJ ----
namespace {

SceneLoad fail(const std::string &path, const std::string &what)
{
    SceneLoad r;
    r.error = "load_obj_scene(): " + path + ": " + what;
    return r;
}

std::string directory_of(const std::string &path)
{
    size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string first_line(const std::string &s)
{
    size_t nl = s.find('\n');
    return nl == std::string::npos ? s : s.substr(0, nl);
}

bool is_mirror_name(const std::string &name)
{
    std::string lower;
    for (char c : name) lower += char(std::tolower((unsigned char)c));
    // tinyobjloader joins "g a b" into "a b": accept "mirror" as one of the names.
    size_t start = 0;
    while (start <= lower.size()) {
        size_t end = lower.find(' ', start);
        if (end == std::string::npos) end = lower.size();
        if (lower.compare(start, end - start, "mirror") == 0) return true;
        start = end + 1;
    }
    return false;
}

// Convex outline of coplanar points (monotone chain in the plane), clockwise
// seen from +normal.
std::vector<D3DXVECTOR3> convex_outline(const std::vector<D3DXVECTOR3> &pts, const Vec3d &normal,
                                        const D3DXVECTOR3 &first_edge)
{
    D3DXVECTOR3 n = to_d3dx(normal), ex = unit(first_edge), ey = cross(n, ex);
    struct P {
        double x, y;
        D3DXVECTOR3 p;
    };
    std::vector<P> v;
    for (const D3DXVECTOR3 &p : pts) {
        D3DXVECTOR3 d = p - pts[0];
        v.push_back(P{D3DXVec3Dot(&d, &ex), D3DXVec3Dot(&d, &ey), p});
    }
    std::sort(v.begin(), v.end(), [](const P &a, const P &b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    auto turn = [](const P &o, const P &a, const P &b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
    std::vector<P> hull(2 * v.size());
    size_t k = 0;
    for (size_t i = 0; i < v.size(); ++i) {
        while (k >= 2 && turn(hull[k - 2], hull[k - 1], v[i]) <= 1e-12) --k;
        hull[k++] = v[i];
    }
    for (size_t i = v.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && turn(hull[k - 2], hull[k - 1], v[i - 1]) <= 1e-12) --k;
        hull[k++] = v[i - 1];
    }
    hull.resize(k > 0 ? k - 1 : 0);
    // The chain is counter-clockwise in (ex, ey); in D3D's frame with n = ex x ey
    // that is clockwise seen from +n... (ex, ey, n) right-handed algebraically:
    // a CCW turn in (ex, ey) gives a cross product along +n, as D3D's front wants.
    std::vector<D3DXVECTOR3> out;
    for (const P &p : hull) out.push_back(p.p);
    return out;
}

// Rotate the polygon's start so that its first edge runs along the virtual
// camera's left-to-right (world up x normal) as closely as possible: the
// article's rotation takes that edge as its "left-to-right" vector.
void start_at_left_to_right(std::vector<D3DXVECTOR3> *mirror)
{
    PolygonPlane plane = polygon_plane(*mirror);
    if (!plane.valid) return;
    D3DXVECTOR3 x = cross(D3DXVECTOR3(0, 1, 0), to_d3dx(plane.normal));
    if (D3DXVec3Length(&x) < 1e-3f) return; // horizontal mirror: keep the file's order
    x = unit(x);
    size_t best = 0;
    float best_dot = -2;
    for (size_t i = 0; i < mirror->size(); ++i) {
        D3DXVECTOR3 e = unit((*mirror)[(i + 1) % mirror->size()] - (*mirror)[i]);
        float d = D3DXVec3Dot(&e, &x);
        if (d > best_dot + 1e-6f) best_dot = d, best = i;
    }
    std::rotate(mirror->begin(), mirror->begin() + best, mirror->end());
}

SceneLoad load_obj_scene_impl(const std::string &path)
{
    {
        std::ifstream probe(path.c_str());
        if (!probe) return fail(path, "cannot open the file");
    }
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    const std::string dir = directory_of(path);
    bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.c_str(), dir.empty() ? "./" : dir.c_str(),
                               /*triangulate=*/false);
    if (!ok) return fail(path, "malformed OBJ: " + first_line(err.empty() ? warn : err));
    if (!err.empty()) return fail(path, "malformed OBJ: " + first_line(err));
    if (warn.find("Failed to load material file") != std::string::npos ||
        warn.find("not found in .mtl") != std::string::npos)
        return fail(path, "MTL problem: " + first_line(warn));
    if (shapes.empty()) return fail(path, "no faces");
    // Numbers the float pipeline can use: finite, and positions small enough that
    // products of two (face normals, planes) stay finite (fuzz_obj_loader found a
    // 10^97 coordinate that became inf and an inf normal).
    constexpr double kMaxCoordinate = 1e18;
    for (size_t i = 0; i < attrib.vertices.size(); ++i)
        if (!(std::fabs(double(attrib.vertices[i])) <= kMaxCoordinate))
            return fail(path, "vertex " + std::to_string(i / 3 + 1) + " has a coordinate that is not finite or beyond 1e18");
    for (size_t i = 0; i < attrib.normals.size(); ++i)
        if (!std::isfinite(double(attrib.normals[i])))
            return fail(path, "normal " + std::to_string(i / 3 + 1) + " is not finite");
    for (size_t i = 0; i < attrib.texcoords.size(); ++i)
        if (!std::isfinite(double(attrib.texcoords[i])))
            return fail(path, "texture coordinate " + std::to_string(i / 2 + 1) + " is not finite");

    const size_t nv = attrib.vertices.size() / 3, nn = attrib.normals.size() / 3, nt = attrib.texcoords.size() / 2;
    auto position = [&](int i) {
        return D3DXVECTOR3(float(attrib.vertices[3 * i]), float(attrib.vertices[3 * i + 1]),
                           float(attrib.vertices[3 * i + 2]));
    };

    Scene scene;
    std::vector<std::vector<D3DXVECTOR3>> mirror_faces;
    size_t mirror_shapes = 0;
    std::map<std::pair<size_t, int>, size_t> mesh_of; // (shape, material) -> mesh index
    for (size_t si = 0; si < shapes.size(); ++si) {
        const tinyobj::shape_t &shape = shapes[si];
        const tinyobj::mesh_t &mesh = shape.mesh;
        const bool is_mirror = is_mirror_name(shape.name);
        if (is_mirror) ++mirror_shapes;
        size_t offset = 0;
        for (size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
            const size_t count = mesh.num_face_vertices[f];
            if (count < 3) return fail(path, "a face with fewer than 3 vertices in '" + shape.name + "'");
            // OBJ's counter-clockwise front (right-handed view) and D3D's clockwise
            // front (left-handed view) are the same algebraic orientation, (v1-v0)x(v2-v0)
            // toward the viewer: positions used as they are keep the file's order.
            std::vector<tinyobj::index_t> idx(mesh.indices.begin() + offset, mesh.indices.begin() + offset + count);
            offset += count;
            for (const tinyobj::index_t &i : idx) {
                if (i.vertex_index < 0 || size_t(i.vertex_index) >= nv)
                    return fail(path, "vertex index out of range in '" + shape.name + "'");
                if (i.normal_index >= 0 && size_t(i.normal_index) >= nn)
                    return fail(path, "normal index out of range in '" + shape.name + "'");
                if (i.texcoord_index >= 0 && size_t(i.texcoord_index) >= nt)
                    return fail(path, "texture coordinate index out of range in '" + shape.name + "'");
            }
            std::vector<D3DXVECTOR3> p;
            for (const tinyobj::index_t &i : idx) p.push_back(position(i.vertex_index));
            if (is_mirror) {
                mirror_faces.push_back(p);
                continue;
            }
            int material = f < mesh.material_ids.size() ? mesh.material_ids[f] : -1;
            auto key = std::make_pair(si, material);
            auto it = mesh_of.find(key);
            if (it == mesh_of.end()) {
                Mesh m;
                m.name = shape.name.empty() ? "shape" + std::to_string(si) : shape.name;
                if (material >= 0 && size_t(material) < materials.size()) {
                    const tinyobj::material_t &mt = materials[material];
                    m.name += "/" + mt.name;
                    m.material.ambient = Color3{float(mt.ambient[0]), float(mt.ambient[1]), float(mt.ambient[2])};
                    m.material.diffuse = Color3{float(mt.diffuse[0]), float(mt.diffuse[1]), float(mt.diffuse[2])};
                    m.material.emissive = Color3{float(mt.emission[0]), float(mt.emission[1]), float(mt.emission[2])};
                    if (!mt.diffuse_texname.empty())
                        m.material.texture =
                            mt.diffuse_texname[0] == '/' ? mt.diffuse_texname : dir + mt.diffuse_texname;
                }
                it = mesh_of.emplace(key, scene.meshes.size()).first;
                scene.meshes.push_back(m);
            }
            Mesh &m = scene.meshes[it->second];
            D3DXVECTOR3 face_n = cross(p[1] - p[0], p[2] - p[0]);
            for (size_t k = 2; k < p.size() && D3DXVec3LengthSq(&face_n) == 0; ++k) face_n = cross(p[1] - p[0], p[k] - p[0]);
            face_n = unit(face_n);
            uint32_t base = uint32_t(m.vertices.size());
            for (const tinyobj::index_t &i : idx) {
                Vertex v;
                v.position = position(i.vertex_index);
                v.normal = i.normal_index >= 0
                               ? unit(D3DXVECTOR3(float(attrib.normals[3 * i.normal_index]),
                                                  float(attrib.normals[3 * i.normal_index + 1]),
                                                  float(attrib.normals[3 * i.normal_index + 2])))
                               : face_n;
                v.uv = i.texcoord_index >= 0
                           ? D3DXVECTOR2(float(attrib.texcoords[2 * i.texcoord_index]),
                                         1.0f - float(attrib.texcoords[2 * i.texcoord_index + 1]))
                           : D3DXVECTOR2(0, 0);
                m.vertices.push_back(v);
            }
            for (uint32_t k = 1; k + 1 < idx.size(); ++k) m.indices.insert(m.indices.end(), {base, base + k, base + k + 1});
        }
    }
    if (mirror_shapes == 0 || mirror_faces.empty()) return fail(path, "no object or group named 'mirror'");
    std::vector<D3DXVECTOR3> all;
    for (const auto &f : mirror_faces) all.insert(all.end(), f.begin(), f.end());
    PolygonPlane plane = polygon_plane(mirror_faces.size() == 1 ? mirror_faces[0] : all);
    if (mirror_faces.size() > 1) {
        // Several faces: all coplanar, and the outline must be convex (their hull).
        PolygonPlane first = polygon_plane(mirror_faces[0]);
        if (!first.valid) return fail(path, "the 'mirror' polygon is degenerate (zero area)");
        std::vector<Vec3d> pts;
        for (const D3DXVECTOR3 &p : all) pts.push_back(to_vec3d(p));
        double worst = 0;
        for (const Vec3d &p : pts)
            worst = std::max(worst, std::fabs(first.normal.x * p.x + first.normal.y * p.y + first.normal.z * p.z + first.d));
        if (worst > first.planarity_tolerance * 4)
            return fail(path, "the 'mirror' is not planar (a vertex " + std::to_string(worst) + " off its plane)");
        scene.mirror = convex_outline(all, first.normal, mirror_faces[0][1] - mirror_faces[0][0]);
        plane = polygon_plane(scene.mirror);
    } else {
        scene.mirror = mirror_faces[0];
    }
    start_at_left_to_right(&scene.mirror);
    if (!plane.valid) return fail(path, "the 'mirror' polygon is degenerate (fewer than 3 non-collinear vertices)");
    if (!plane.planar)
        return fail(path, "the 'mirror' polygon is not planar (a vertex " + std::to_string(plane.planarity_error) +
                              " off its plane)");
    // Camera and light from the bounds: look at the mirror along its normal.
    D3DXVECTOR3 lo(1e30f, 1e30f, 1e30f), hi(-1e30f, -1e30f, -1e30f), centre(0, 0, 0);
    for (size_t i = 0; i < nv; ++i) {
        D3DXVECTOR3 p = position(int(i));
        D3DXVec3Minimize(&lo, &lo, &p);
        D3DXVec3Maximize(&hi, &hi, &p);
    }
    for (const D3DXVECTOR3 &p : scene.mirror) centre += p / float(scene.mirror.size());
    scene.at = centre;
    scene.eye = centre + float(2 * plane.size) * to_d3dx(plane.normal);
    Light light;
    light.position = D3DXVECTOR3((lo.x + hi.x) / 2, hi.y + 0.1f * (hi.y - lo.y) + 0.01f, (lo.z + hi.z) / 2);
    D3DXVECTOR3 diag = hi - lo;
    light.range = 4 * D3DXVec3Length(&diag) + 1;
    scene.lights.push_back(light);
    SceneLoad r;
    r.ok = true;
    r.scene = std::move(scene);
    return r;
}

} // namespace

namespace {
// The hole in the back wall, closed (for the scenes whose mirror is elsewhere).
void close_the_hole(Scene *s)
{
    Mesh back = make_mesh("hole_back", Color3{0.70f, 0.66f, 0.60f});
    add_grid(&back, D3DXVECTOR3(-1.5f, 0, 5.2f), 2.5f * D3DXVECTOR3(0, 1, 0), 3.0f * D3DXVECTOR3(1, 0, 0), 1, 1,
             face_uv);
    s->meshes.push_back(back);
}
} // namespace

Scene floor_mirror_scene()
{
    Scene s = default_scene();
    close_the_hole(&s);
    // 2 x 2 m, 2 mm above the tiles, facing +y; the blue pyramid stands on it.
    const float y = 0.002f;
    s.mirror = {D3DXVECTOR3(1, y, 0.6f), D3DXVECTOR3(-1, y, 0.6f), D3DXVECTOR3(-1, y, 2.6f), D3DXVECTOR3(1, y, 2.6f)};
    s.eye = D3DXVECTOR3(0.6f, 1.7f, -2.2f);
    s.at = D3DXVECTOR3(0, 0.3f, 2.2f);
    return s;
}

Scene tilted_mirror_scene()
{
    Scene s = default_scene();
    close_the_hole(&s);
    // 1.2 x 1.6 m, centred at (2.6, 1.0, 2.6), yawed 35 degrees toward the
    // room's centre and pitched 15 degrees to face slightly upward.
    D3DXMATRIX pitch, yaw, r;
    D3DXMatrixRotationX(&pitch, D3DXToRadian(15.0f));
    D3DXMatrixRotationY(&yaw, D3DXToRadian(35.0f));
    D3DXMatrixMultiply(&r, &pitch, &yaw);
    const D3DXVECTOR3 centre(2.6f, 1.0f, 2.6f);
    const D3DXVECTOR3 local[4] = {D3DXVECTOR3(0.6f, -0.8f, 0), D3DXVECTOR3(-0.6f, -0.8f, 0),
                                  D3DXVECTOR3(-0.6f, 0.8f, 0), D3DXVECTOR3(0.6f, 0.8f, 0)};
    s.mirror.clear();
    for (const D3DXVECTOR3 &l : local) {
        D3DXVECTOR3 p;
        D3DXVec3TransformCoord(&p, &l, &r);
        s.mirror.push_back(p + centre);
    }
    s.eye = D3DXVECTOR3(-1.0f, 1.6f, -1.5f);
    s.at = centre;
    return s;
}

bool builtin_scene(const std::string &name, Scene *out)
{
    if (name == ":room") *out = default_scene();
    else if (name == ":floor-mirror") *out = floor_mirror_scene();
    else if (name == ":tilted-mirror") *out = tilted_mirror_scene();
    else return false;
    return true;
}

SceneLoad load_obj_scene(const std::string &path)
{
    try {
        return load_obj_scene_impl(path);
    } catch (const std::exception &e) {
        return fail(path, std::string("internal error: ") + e.what());
    } catch (...) {
        return fail(path, "internal error");
    }
}

} // namespace vcp
