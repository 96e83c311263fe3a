// scene.cpp - the default room and the OBJ/MTL loader (see scene.h).
#include "scene.h"

#include "mirror_camera.h"
#include "multi_mirror.h"
#include "scene_detail.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <map>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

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

std::string num(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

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

// ---- the strict pre-scan of the OBJ/MTL text ----
// tinyobjloader reads numbers leniently ("nan" -> 0, "1.5x" -> 1.5), indices
// with atoi (4294967301 -> 5) and face sizes into 8 bits; this scan refuses
// what it would get wrong, with the line number. Lines split as tinyobjloader's
// safeGetline does ("\n", "\r\n", "\r"), so the numbers match.

// Splits `text` into lines; calls fn(line_number, line) until it returns false.
template <typename Fn> bool for_each_line(const std::string &text, Fn fn)
{
    size_t line_no = 0, i = 0;
    while (i < text.size()) {
        size_t end = text.find_first_of("\r\n", i);
        if (end == std::string::npos) end = text.size();
        ++line_no;
        if (!fn(line_no, text.substr(i, end - i))) return false;
        i = end;
        if (i < text.size() && text[i] == '\r') ++i, i += i < text.size() && text[i] == '\n';
        else if (i < text.size()) ++i;
    }
    return true;
}

// The line's whitespace-separated tokens up to a '#' comment.
std::vector<std::string> tokens_of(const std::string &line)
{
    std::vector<std::string> out;
    size_t i = 0;
    while (true) {
        i = line.find_first_not_of(" \t", i);
        if (i == std::string::npos || line[i] == '#') break;
        size_t end = line.find_first_of(" \t#", i);
        if (end == std::string::npos) end = line.size();
        out.push_back(line.substr(i, end - i));
        i = end;
    }
    return out;
}

// A plain decimal: [+-](digits[.digits] | .digits)[(e|E)[+-]digits], finite as a
// double (an underflow to 0 is a number).
bool strict_number(const std::string &t, double *out)
{
    size_t i = 0, digits = 0;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i, ++digits;
    if (i < t.size() && t[i] == '.') {
        ++i;
        while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
        size_t e = 0;
        while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i, ++e;
        if (e == 0) return false;
    }
    if (i != t.size()) return false;
    errno = 0;
    const double v = std::strtod(t.c_str(), nullptr);
    if (!std::isfinite(v)) return false;
    if (out) *out = v;
    return true;
}

// [+-]digits, at most 18 of them.
bool strict_integer(const std::string &t, long long *out)
{
    size_t i = t.size() > 0 && (t[0] == '+' || t[0] == '-') ? 1 : 0;
    if (i == t.size() || t.size() - i > 18) return false;
    for (size_t k = i; k < t.size(); ++k)
        if (t[k] < '0' || t[k] > '9') return false;
    *out = std::strtoll(t.c_str(), nullptr, 10);
    return true;
}

struct ObjScan {
    std::vector<size_t> face_lines;       // the line of each face, in file order
    std::map<std::string, size_t> mtllib; // mtllib file name -> its first line
};

bool scan_obj_text(const std::string &text, ObjScan *scan, std::string *error)
{
    if (text.find('\0') != std::string::npos) {
        size_t line = 1 + size_t(std::count(text.begin(), text.begin() + text.find('\0'), '\n'));
        *error = "line " + std::to_string(line) + ": a NUL byte (not an OBJ text file)";
        return false;
    }
    // Pass 1: the file's counts (positive face indices may refer forward).
    size_t total[3] = {0, 0, 0}; // v, vt, vn
    for_each_line(text, [&](size_t, const std::string &line) {
        std::vector<std::string> t = tokens_of(line);
        if (t.empty()) return true;
        if (t[0] == "v") ++total[0];
        else if (t[0] == "vt") ++total[1];
        else if (t[0] == "vn") ++total[2];
        return true;
    });
    size_t so_far[3] = {0, 0, 0};
    static const char *const kind_name[3] = {"vertex", "texture coordinate", "normal"};
    return for_each_line(text, [&](size_t line_no, const std::string &line) {
        auto bad = [&](const std::string &why) {
            *error = "line " + std::to_string(line_no) + ": " + why;
            return false;
        };
        const std::vector<std::string> t = tokens_of(line);
        if (t.empty()) return true;
        const std::string &key = t[0];
        if (key == "v" || key == "vt" || key == "vn") {
            const size_t n = t.size() - 1;
            const size_t lo = key == "vt" ? 1 : 3, hi = key == "v" ? 7 : 3;
            if (n < lo || n > hi)
                return bad("'" + key + "' wants " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " +
                                                                                         std::to_string(hi)) +
                           " numbers, got " + std::to_string(n));
            for (size_t k = 1; k < t.size(); ++k)
                if (!strict_number(t[k], nullptr))
                    return bad("'" + t[k] + "' is not a finite number (in '" + key + "')");
            ++so_far[key == "v" ? 0 : key == "vt" ? 1 : 2];
            return true;
        }
        if (key == "mtllib") {
            for (size_t k = 1; k < t.size(); ++k) scan->mtllib.emplace(t[k], line_no);
            return true;
        }
        if (key != "f") return true;
        const size_t n = t.size() - 1;
        if (n < 3) return bad("a face with " + std::to_string(n) + " vertices (at least 3)");
        if (n > kMaxFaceVertices)
            return bad("a face with " + std::to_string(n) + " vertices (at most " + std::to_string(kMaxFaceVertices) +
                       "; split it, e.g. into triangles)");
        for (size_t k = 1; k < t.size(); ++k) {
            // i, i/j, i//k, i/j/k
            std::vector<std::string> part;
            size_t start = 0;
            while (true) {
                size_t slash = t[k].find('/', start);
                part.push_back(t[k].substr(start, slash == std::string::npos ? std::string::npos : slash - start));
                if (slash == std::string::npos) break;
                start = slash + 1;
            }
            if (part.size() > 3 || (part.size() == 3 && part[2].empty()) || part[0].empty() ||
                (part.size() == 2 && part[1].empty()))
                return bad("face vertex '" + t[k] + "' is not i, i/j, i//k or i/j/k");
            for (size_t c = 0; c < part.size(); ++c) {
                if (part[c].empty()) continue; // i//k
                const int kind = c == 0 ? 0 : c == 1 ? 1 : 2;
                long long idx = 0;
                if (!strict_integer(part[c], &idx))
                    return bad("face " + std::string(kind_name[kind]) + " index '" + part[c] + "' is not an integer");
                if (idx == 0) return bad("face " + std::string(kind_name[kind]) + " index 0 (OBJ counts from 1)");
                if (idx > 0 && (unsigned long long)idx > total[kind])
                    return bad("face " + std::string(kind_name[kind]) + " index " + part[c] + " is out of range (" +
                               std::to_string(total[kind]) + " in the file)");
                if (idx < 0 && (unsigned long long)(-idx) > so_far[kind])
                    return bad("face " + std::string(kind_name[kind]) + " index " + part[c] + " is out of range (" +
                               std::to_string(so_far[kind]) + " so far)");
            }
        }
        scan->face_lines.push_back(line_no);
        return true;
    });
}

// Ka / Kd / Ke of an MTL: finite numbers (tinyobjloader reads "nan" as 0).
bool scan_mtl_text(const std::string &text, std::string *error)
{
    if (text.find('\0') != std::string::npos) {
        *error = "a NUL byte (not an MTL text file)";
        return false;
    }
    return for_each_line(text, [&](size_t line_no, const std::string &line) {
        const std::vector<std::string> t = tokens_of(line);
        if (t.empty() || (t[0] != "Ka" && t[0] != "Kd" && t[0] != "Ke")) return true;
        for (size_t k = 1; k < t.size(); ++k)
            if (!strict_number(t[k], nullptr)) {
                *error = "line " + std::to_string(line_no) + ": '" + t[k] + "' is not a finite number (in '" + t[0] + "')";
                return false;
            }
        return true;
    });
}

// tinyobjloader's mtllib hook: each MTL through read_mtl and scan_mtl_text; the
// first refusal is kept (tinyobjloader only warns) and fails the load.
class CheckedMtlReader : public tinyobj::MaterialReader {
public:
    CheckedMtlReader(const std::string &dir, const MtlReader &read, const ObjScan &scan)
        : dir_(dir), read_(read), scan_(scan)
    {
    }
    bool operator()(const std::string &name, std::vector<tinyobj::material_t> *materials,
                    std::map<std::string, int> *material_map, std::string *warn, std::string *err) override
    {
        if (!error_.empty()) return false;
        const std::string path = !name.empty() && name[0] == '/' ? name : dir_ + name;
        auto it = scan_.mtllib.find(name);
        const std::string where = "mtllib '" + name + "'" +
                                  (it == scan_.mtllib.end() ? std::string() : " (line " + std::to_string(it->second) + ")");
        std::string text, why;
        if (!read_ || !read_(path, &text, &why)) {
            error_ = where + ": " + (why.empty() ? path + ": cannot read it" : why);
            return false;
        }
        if (!scan_mtl_text(text, &why)) {
            error_ = where + ": " + path + ": " + why;
            return false;
        }
        std::istringstream in(text);
        tinyobj::LoadMtl(material_map, materials, &in, warn, err);
        return true;
    }
    const std::string &error() const { return error_; }

private:
    std::string dir_;
    const MtlReader &read_;
    const ObjScan &scan_;
    std::string error_;
};

// ---- polygons ----
// A polygon's vertices projected onto its plane (Newell normal), as doubles.
struct Polygon2 {
    std::vector<double> x, y;
};
Polygon2 project(const std::vector<D3DXVECTOR3> &p, const Vec3d &n)
{
    // Any basis (ex, ey) of the plane with ex x ey = n.
    Vec3d a = std::fabs(n.x) < 0.6 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
    auto cr = [](const Vec3d &u, const Vec3d &v) {
        return Vec3d{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
    };
    Vec3d ex = cr(a, n);
    const double l = std::sqrt(ex.x * ex.x + ex.y * ex.y + ex.z * ex.z);
    ex = Vec3d{ex.x / l, ex.y / l, ex.z / l};
    const Vec3d ey = cr(n, ex);
    Polygon2 out;
    for (const D3DXVECTOR3 &q : p) {
        const double dx = double(q.x) - p[0].x, dy = double(q.y) - p[0].y, dz = double(q.z) - p[0].z;
        out.x.push_back(dx * ex.x + dy * ex.y + dz * ex.z);
        out.y.push_back(dx * ey.x + dy * ey.y + dz * ey.z);
    }
    return out;
}

// Convex (and simple): every turn has the same sign (or is straight), and the
// turns add up to one full revolution. Repeated consecutive vertices are skipped.
bool is_convex(const Polygon2 &p)
{
    std::vector<size_t> v; // without repeats
    for (size_t i = 0; i < p.x.size(); ++i) {
        const size_t j = v.empty() ? i : v.back();
        if (v.empty() || p.x[i] != p.x[j] || p.y[i] != p.y[j]) v.push_back(i);
    }
    while (v.size() > 1 && p.x[v.front()] == p.x[v.back()] && p.y[v.front()] == p.y[v.back()]) v.pop_back();
    const size_t n = v.size();
    if (n < 3) return false;
    double total = 0, positive = 0, negative = 0;
    for (size_t i = 0; i < n; ++i) {
        const size_t a = v[i], b = v[(i + 1) % n], c = v[(i + 2) % n];
        const double e1x = p.x[b] - p.x[a], e1y = p.y[b] - p.y[a], e2x = p.x[c] - p.x[b], e2y = p.y[c] - p.y[b];
        const double cross = e1x * e2y - e1y * e2x, dot = e1x * e2x + e1y * e2y;
        const double turn = std::atan2(cross, dot);
        total += turn;
        const double scale = std::hypot(e1x, e1y) * std::hypot(e2x, e2y);
        if (cross > 1e-9 * scale) positive += 1;
        if (cross < -1e-9 * scale) negative += 1;
        if (cross <= 1e-9 * scale && cross >= -1e-9 * scale && dot < 0) return false; // a spike back
    }
    if (positive > 0 && negative > 0) return false;
    return std::fabs(std::fabs(total) - 2 * M_PI) < 1e-6;
}

double signed_area(const Polygon2 &p, const std::vector<size_t> &v)
{
    double a = 0;
    for (size_t i = 0; i < v.size(); ++i) {
        const size_t j = v[(i + 1) % v.size()];
        a += p.x[v[i]] * p.y[j] - p.x[j] * p.y[v[i]];
    }
    return a / 2;
}

// Ear clipping of a simple polygon: triangles (indices into p) in the polygon's
// own winding. false when no ear is left (self-intersecting).
bool ear_clip(const Polygon2 &p, std::vector<uint32_t> *tris)
{
    std::vector<size_t> v;
    for (size_t i = 0; i < p.x.size(); ++i) v.push_back(i);
    const double s = signed_area(p, v) < 0 ? -1 : 1;
    auto cross = [&p](size_t a, size_t b, size_t c) {
        return (p.x[b] - p.x[a]) * (p.y[c] - p.y[a]) - (p.y[b] - p.y[a]) * (p.x[c] - p.x[a]);
    };
    double extent = 0;
    for (size_t i = 0; i < p.x.size(); ++i) extent = std::max({extent, std::fabs(p.x[i]), std::fabs(p.y[i])});
    const double eps = 1e-12 * extent * extent;
    while (v.size() > 3) {
        const size_t n = v.size();
        bool clipped = false;
        for (size_t i = 0; i < n && !clipped; ++i) {
            const size_t a = v[(i + n - 1) % n], b = v[i], c = v[(i + 1) % n];
            if (s * cross(a, b, c) <= eps) continue; // reflex or straight
            bool empty = true;
            for (size_t k = 0; k < n && empty; ++k) {
                const size_t q = v[k];
                if (q == a || q == b || q == c) continue;
                if ((p.x[q] == p.x[a] && p.y[q] == p.y[a]) || (p.x[q] == p.x[b] && p.y[q] == p.y[b]) ||
                    (p.x[q] == p.x[c] && p.y[q] == p.y[c]))
                    continue;
                empty = !(s * cross(a, b, q) >= -eps && s * cross(b, c, q) >= -eps && s * cross(c, a, q) >= -eps);
            }
            if (!empty) continue;
            tris->insert(tris->end(), {uint32_t(a), uint32_t(b), uint32_t(c)});
            v.erase(v.begin() + long(i));
            clipped = true;
        }
        for (size_t i = 0; i < n && !clipped; ++i) { // a straight vertex: drop it (no area)
            const size_t a = v[(i + n - 1) % n], b = v[i], c = v[(i + 1) % n];
            if (std::fabs(cross(a, b, c)) <= eps) v.erase(v.begin() + long(i)), clipped = true;
        }
        if (!clipped) return false;
    }
    tris->insert(tris->end(), {uint32_t(v[0]), uint32_t(v[1]), uint32_t(v[2])});
    return true;
}

SceneLoad load_obj_scene_impl(const std::string &path, const std::string &text, const MtlReader &read_mtl)
{
    ObjScan scan;
    std::string why;
    if (!scan_obj_text(text, &scan, &why)) return fail(path, why);
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    const std::string dir = directory_of(path);
    CheckedMtlReader mtl_reader(dir, read_mtl, scan);
    std::istringstream in(text);
    bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &mtl_reader, /*triangulate=*/false);
    if (!mtl_reader.error().empty()) return fail(path, "MTL problem: " + mtl_reader.error());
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
    std::vector<std::string> mirror_face_lines; // "line N: " of each
    size_t mirror_shapes = 0;
    std::map<std::pair<size_t, int>, size_t> mesh_of; // (shape, material) -> mesh index
    // tinyobjloader keeps every face (the scan refused those under 3 vertices) in
    // file order across the shapes: face k is on scan.face_lines[k].
    size_t face_number = 0;
    auto face_where = [&scan](size_t k) {
        return k < scan.face_lines.size() ? "line " + std::to_string(scan.face_lines[k]) + ": " : std::string();
    };
    // Scene::mirror: the objects/groups named 'mirror'; in a file without one,
    // those of the first name that is_extra_mirror_name (mirror.NNN, mirror_*).
    // The other named mirrors stay meshes, for scene_mirrors().
    std::string promoted;
    if (std::none_of(shapes.begin(), shapes.end(), [](const tinyobj::shape_t &sh) { return is_mirror_name(sh.name); }))
        for (const tinyobj::shape_t &sh : shapes)
            if (is_extra_mirror_name(sh.name)) {
                promoted = sh.name;
                break;
            }
    if (!promoted.empty()) scene.mirror_name = promoted;
    for (size_t si = 0; si < shapes.size(); ++si) {
        const tinyobj::shape_t &shape = shapes[si];
        const tinyobj::mesh_t &mesh = shape.mesh;
        const bool is_mirror = is_mirror_name(shape.name) || (!promoted.empty() && shape.name == promoted);
        if (is_mirror) ++mirror_shapes;
        size_t offset = 0;
        for (size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
            const size_t count = mesh.num_face_vertices[f];
            const std::string where = face_where(face_number++);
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
                mirror_face_lines.push_back(where);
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
            // Convex faces as a fan; concave ones ear-clipped in their plane (a fan
            // would fill the notch).
            PolygonPlane face_plane = p.size() > 3 ? polygon_plane(p) : PolygonPlane();
            const Polygon2 flat = face_plane.valid ? project(p, face_plane.normal) : Polygon2();
            std::vector<uint32_t> tris;
            const bool convex = !face_plane.valid || is_convex(flat);
            if (convex) {
                for (uint32_t k = 1; k + 1 < idx.size(); ++k) tris.insert(tris.end(), {0, k, k + 1});
            } else if (!ear_clip(flat, &tris)) {
                return fail(path, where + "a self-intersecting face in '" + shape.name + "' (no triangulation)");
            }
            D3DXVECTOR3 face_n = cross(p[1] - p[0], p[2] - p[0]);
            for (size_t k = 2; k < p.size() && D3DXVec3LengthSq(&face_n) == 0; ++k) face_n = cross(p[1] - p[0], p[k] - p[0]);
            // A concave face's first corner may be a reflex one: its (Newell) plane normal.
            face_n = convex ? unit(face_n) : to_d3dx(face_plane.normal);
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
            for (uint32_t t : tris) m.indices.push_back(base + t);
        }
    }
    if (mirror_shapes == 0 || mirror_faces.empty()) return fail(path, "no object or group named 'mirror', 'mirror.NNN' or 'mirror_*'");
    D3DXVECTOR3 lo(1e30f, 1e30f, 1e30f), hi(-1e30f, -1e30f, -1e30f);
    for (size_t i = 0; i < nv; ++i) {
        D3DXVECTOR3 p = position(int(i));
        D3DXVec3Minimize(&lo, &lo, &p);
        D3DXVec3Maximize(&hi, &hi, &p);
    }
    return detail::finish_mirror_scene(path, std::move(scene), mirror_faces, mirror_face_lines, lo, hi);
}

} // namespace

SceneLoad detail::finish_mirror_scene(const std::string &path, Scene scene,
                                      const std::vector<std::vector<D3DXVECTOR3>> &mirror_faces,
                                      const std::vector<std::string> &mirror_face_lines, const D3DXVECTOR3 &lo,
                                      const D3DXVECTOR3 &hi)
{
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
        // The hull is the mirror only if the faces tile it: an L of triangles has
        // less area than its hull (the hull would fill the notch), overlapping faces more.
        double faces_area = 0;
        for (const auto &f : mirror_faces) faces_area += polygon_plane(f).area;
        if (plane.valid && std::fabs(faces_area - plane.area) > 1e-5 * plane.area)
            return fail(path, "the triangulated 'mirror' is not convex or its faces overlap (faces' area " +
                                  num(faces_area) + ", their convex outline's " + num(plane.area) + ")");
    } else {
        scene.mirror = mirror_faces[0];
    }
    const std::string mirror_where = mirror_faces.size() == 1 ? mirror_face_lines[0] : std::string();
    start_at_left_to_right(&scene.mirror);
    if (!plane.valid)
        return fail(path, mirror_where + "the 'mirror' polygon is degenerate (fewer than 3 non-collinear vertices)");
    if (!plane.planar)
        return fail(path, mirror_where + "the 'mirror' polygon is not planar (a vertex " +
                              std::to_string(plane.planarity_error) + " off its plane)");
    // The mirror is drawn as a fan and reflects as one plane region: concave or
    // self-intersecting outlines would be filled in by both methods alike.
    if (!is_convex(project(scene.mirror, plane.normal)))
        return fail(path, mirror_where + "the 'mirror' polygon is not convex (or crosses itself): both methods "
                                         "would draw it as a fan that fills the notch; give a convex polygon");
    double reach = 0;
    for (const D3DXVECTOR3 &p : scene.mirror) reach = std::max({reach, std::fabs(double(p.x)), std::fabs(double(p.y)), std::fabs(double(p.z))});
    if (plane.size < kMinMirrorSize)
        return fail(path, mirror_where + "mirror too small (size " + num(plane.size) + ", at least " + num(kMinMirrorSize) + ")");
    if (plane.size < kMinMirrorRelativeSize * reach)
        return fail(path, mirror_where + "mirror too small for its distance from the origin (size " +
                              num(plane.size) + " at " + num(reach) +
                              "; float coordinates need a size of at least 1e-6 x that distance)");
    // Camera and light from the bounds: look at the mirror along its normal.
    D3DXVECTOR3 centre(0, 0, 0);
    for (const D3DXVECTOR3 &p : scene.mirror) centre += p / float(scene.mirror.size());
    scene.at = centre;
    // Along the normal; within 30 degrees of horizontal tilted toward -z so that
    // world up (--up's default) is not the view direction.
    D3DXVECTOR3 view_back = to_d3dx(plane.normal);
    if (std::fabs(plane.normal.y) > 0.866) view_back = unit(view_back + D3DXVECTOR3(0, 0, -0.75f));
    scene.eye = centre + float(2 * plane.size) * view_back;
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

const std::vector<std::string> &builtin_scene_names()
{
    static const std::vector<std::string> names = {":room", ":floor-mirror", ":tilted-mirror", ":two-mirrors",
                                                   ":periscope"};
    return names;
}

bool builtin_scene(const std::string &name, Scene *out)
{
    if (name == ":room") *out = default_scene();
    else if (name == ":floor-mirror") *out = floor_mirror_scene();
    else if (name == ":tilted-mirror") *out = tilted_mirror_scene();
    else if (name == ":two-mirrors") *out = two_mirrors_scene();   // multi_mirror.h
    else if (name == ":periscope") *out = periscope_scene();
    else return false;
    return true;
}

bool read_regular_file(const std::string &path, uint64_t limit, std::string *text, std::string *error)
{
    text->clear();
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        *error = path + ": cannot open the file (" + std::strerror(errno) + ")";
        return false;
    }
    struct FdCloser {
        int fd;
        ~FdCloser() { ::close(fd); }
    } closer{fd};
    struct stat st;
    if (::fstat(fd, &st) != 0) {
        *error = path + ": cannot stat the file (" + std::strerror(errno) + ")";
        return false;
    }
    if (!S_ISREG(st.st_mode)) {
        *error = path + ": not a regular file (" + file_kind(st.st_mode) + ")";
        return false;
    }
    if (uint64_t(st.st_size) > limit) {
        *error = path + ": " + std::to_string(uint64_t(st.st_size)) + " bytes, larger than the limit of " +
                 std::to_string(limit);
        return false;
    }
    // Never more than limit + 1 bytes, whatever the file does meanwhile.
    text->resize(size_t(st.st_size) + 1);
    size_t got = 0;
    while (true) {
        if (got == text->size()) {
            if (got > limit) {
                *error = path + ": grew beyond the limit of " + std::to_string(limit) + " bytes while read";
                text->clear();
                return false;
            }
            text->resize(std::min<uint64_t>(limit + 1, uint64_t(got) * 2 + 4096));
        }
        const ssize_t n = ::read(fd, &(*text)[got], text->size() - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            *error = path + ": cannot read the file (" + std::strerror(errno) + ")";
            text->clear();
            return false;
        }
        if (n == 0) break;
        got += size_t(n);
    }
    text->resize(got);
    return true;
}

SceneLoad load_obj_scene_text(const std::string &path, const std::string &obj_text, const MtlReader &read_mtl)
{
    try {
        return load_obj_scene_impl(path, obj_text, read_mtl);
    } catch (const std::exception &e) {
        return fail(path, std::string("internal error: ") + e.what());
    } catch (...) {
        return fail(path, "internal error");
    }
}

SceneLoad load_obj_scene(const std::string &path)
{
    try {
        std::string text, why;
        if (!read_regular_file(path, kMaxSceneFileBytes, &text, &why)) {
            SceneLoad r;
            r.error = "load_obj_scene(): " + why;
            return r;
        }
        const MtlReader read_mtl = [](const std::string &mtl, std::string *out, std::string *error) {
            return read_regular_file(mtl, kMaxSceneFileBytes, out, error);
        };
        return load_obj_scene_impl(path, text, read_mtl);
    } catch (const std::exception &e) {
        return fail(path, std::string("internal error: ") + e.what());
    } catch (...) {
        return fail(path, "internal error");
    }
}

const char *file_kind(mode_t mode)
{
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "an unknown kind of file";
}

} // namespace vcp
