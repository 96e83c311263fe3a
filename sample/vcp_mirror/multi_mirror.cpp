// multi_mirror.cpp - see multi_mirror.h.
#include "multi_mirror.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace vcp {

namespace {

D3DXVECTOR3 unit3(const D3DXVECTOR3 &v)
{
    D3DXVECTOR3 u;
    D3DXVec3Normalize(&u, &v);
    return u;
}

Vec3d sub(const Vec3d &a, const Vec3d &b) { return Vec3d{a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3d cross(const Vec3d &a, const Vec3d &b)
{
    return Vec3d{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double dot(const Vec3d &a, const Vec3d &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double len(const Vec3d &a) { return std::sqrt(dot(a, a)); }

// A w x h rectangle centred at c in the plane with unit normal n (not
// vertical), wound clockwise seen from +n, its first edge along up x n (the
// virtual camera's left-to-right, as the loader orders a mirror).
std::vector<D3DXVECTOR3> quad(const D3DXVECTOR3 &c, const D3DXVECTOR3 &n, float hw, float hh)
{
    const D3DXVECTOR3 up(0, 1, 0);
    D3DXVECTOR3 e;
    D3DXVec3Cross(&e, &up, &n);
    e = unit3(e);
    D3DXVECTOR3 v;
    D3DXVec3Cross(&v, &n, &e); // n x e = the polygon's own up
    return {c - e * hw - v * hh, c + e * hw - v * hh, c + e * hw + v * hh, c - e * hw + v * hh};
}

Mesh polygon_mesh(const std::string &name, const std::vector<D3DXVECTOR3> &polygon, Color3 diffuse)
{
    Mesh m;
    m.name = name;
    m.material.diffuse = diffuse;
    m.material.ambient = diffuse;
    const PolygonPlane p = polygon_plane(polygon);
    for (const D3DXVECTOR3 &q : polygon) m.vertices.push_back(Vertex{q, to_d3dx(p.normal), D3DXVECTOR2(0, 0)});
    for (uint32_t i = 1; i + 1 < polygon.size(); ++i) m.indices.insert(m.indices.end(), {0, i, i + 1});
    return m;
}

const Color3 kSilver{0.72f, 0.74f, 0.78f}; // the mirrors' own material (what depth 0 and the last level show)

} // namespace

bool is_extra_mirror_name(const std::string &mesh_name)
{
    std::string lower;
    for (char c : mesh_name.substr(0, mesh_name.find('/'))) lower += char(std::tolower((unsigned char)c));
    size_t start = 0;
    while (start < lower.size()) {
        size_t end = lower.find(' ', start);
        if (end == std::string::npos) end = lower.size();
        const std::string w = lower.substr(start, end - start);
        start = end + 1;
        if (w.size() > 7 && w.compare(0, 7, "mirror_") == 0) return true;
        if (w.size() > 7 && w.compare(0, 7, "mirror.") == 0 &&
            w.find_first_not_of("0123456789", 7) == std::string::npos)
            return true;
    }
    return false;
}

std::vector<SceneMirror> scene_mirrors(const Scene &scene)
{
    std::vector<SceneMirror> out;
    SceneMirror primary;
    primary.name = scene.mirror_name;
    primary.polygon = scene.mirror;
    if (scene.mirror.size() < 3) primary.problem = "no polygon";
    out.push_back(primary);
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        const Mesh &m = scene.meshes[i];
        if (!is_extra_mirror_name(m.name)) continue;
        SceneMirror s;
        s.name = m.name.substr(0, m.name.find('/'));
        s.mesh = int(i);
        // The front: the area-weighted normal of the triangles (their clockwise fronts).
        Vec3d normal{0, 0, 0};
        double area = 0;
        for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
            const Vec3d a = to_vec3d(m.vertices[m.indices[t]].position), b = to_vec3d(m.vertices[m.indices[t + 1]].position),
                        c = to_vec3d(m.vertices[m.indices[t + 2]].position);
            const Vec3d n = cross(sub(b, a), sub(c, a));
            normal = Vec3d{normal.x + n.x, normal.y + n.y, normal.z + n.z};
            area += 0.5 * len(n);
        }
        const double nl = len(normal);
        if (m.vertices.size() < 3 || !(nl > 0) || !std::isfinite(nl)) {
            s.problem = "degenerate (no area)";
            out.push_back(s);
            continue;
        }
        const Vec3d n{normal.x / nl, normal.y / nl, normal.z / nl};
        // In-plane axes: ex = up x n (the virtual camera's left-to-right), or
        // for a horizontal mirror the x axis projected into the plane.
        Vec3d ex = cross(Vec3d{0, 1, 0}, n);
        if (len(ex) < 1e-3) ex = sub(Vec3d{1, 0, 0}, Vec3d{n.x * n.x, n.x * n.y, n.x * n.z});
        const double el = len(ex);
        ex = Vec3d{ex.x / el, ex.y / el, ex.z / el};
        const Vec3d ey = cross(n, ex);
        struct P {
            double x, y;
            D3DXVECTOR3 p;
        };
        std::vector<P> v;
        for (const Vertex &q : m.vertices) {
            const Vec3d d = to_vec3d(q.position);
            v.push_back(P{dot(d, ex), dot(d, ey), q.position});
        }
        std::sort(v.begin(), v.end(), [](const P &a, const P &b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
        auto turn = [](const P &o, const P &a, const P &b) {
            return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
        };
        std::vector<P> hull(2 * v.size() + 1);
        size_t k = 0;
        for (size_t i2 = 0; i2 < v.size(); ++i2) {
            while (k >= 2 && turn(hull[k - 2], hull[k - 1], v[i2]) <= 1e-12) --k;
            hull[k++] = v[i2];
        }
        for (size_t i2 = v.size() - 1, t = k + 1; i2 > 0; --i2) {
            while (k >= t && turn(hull[k - 2], hull[k - 1], v[i2 - 1]) <= 1e-12) --k;
            hull[k++] = v[i2 - 1];
        }
        hull.resize(k > 0 ? k - 1 : 0);
        // Counter-clockwise in (ex, ey) with ex x ey = n: clockwise seen from +n in D3D's sense.
        std::vector<D3DXVECTOR3> poly;
        for (const P &p : hull) poly.push_back(p.p);
        PolygonPlane pp = polygon_plane(poly);
        if (pp.valid && dot(pp.normal, n) < 0) std::reverse(poly.begin(), poly.end()), pp = polygon_plane(poly);
        double worst = 0;
        for (const Vertex &q : m.vertices)
            worst = std::max(worst, std::fabs(dot(pp.normal, to_vec3d(q.position)) + pp.d));
        if (!pp.valid || poly.size() < 3) s.problem = "degenerate (fewer than 3 non-collinear vertices)";
        else if (!pp.planar || worst > 4 * pp.planarity_tolerance) s.problem = "not planar";
        else if (std::fabs(area - pp.area) > 1e-5 * pp.area) s.problem = "not convex, or its faces overlap";
        else {
            // First edge along ex, as the loader does for "mirror".
            size_t best = 0;
            double best_dot = -2;
            for (size_t e = 0; e < poly.size(); ++e) {
                Vec3d d = sub(to_vec3d(poly[(e + 1) % poly.size()]), to_vec3d(poly[e]));
                const double dl = len(d);
                const double c = dl > 0 ? dot(d, ex) / dl : -2;
                if (c > best_dot + 1e-9) best_dot = c, best = e;
            }
            std::rotate(poly.begin(), poly.begin() + best, poly.end());
        }
        s.polygon = poly;
        out.push_back(s);
    }
    return out;
}

Scene two_mirrors_scene()
{
    Scene s = default_scene();
    // The front wall (z = -5, behind the default camera) gets a mirror as
    // large as the back one, 2 cm proud of the wall, facing +z.
    s.meshes.push_back(polygon_mesh("mirror.001", quad(D3DXVECTOR3(0, 1.25f, -4.98f), D3DXVECTOR3(0, 0, 1), 1.5f, 1.25f),
                                    kSilver));
    s.eye = D3DXVECTOR3(0.8f, 1.7f, -2.5f);
    s.at = D3DXVECTOR3(0, 1.2f, 5);
    return s;
}

Scene periscope_scene()
{
    Scene s = default_scene();
    // The back wall's hole closed.
    s.meshes.push_back(polygon_mesh("hole_back",
                                    {D3DXVECTOR3(-1.5f, 0, 5.2f), D3DXVECTOR3(-1.5f, 2.5f, 5.2f),
                                     D3DXVECTOR3(1.5f, 2.5f, 5.2f), D3DXVECTOR3(1.5f, 0, 5.2f)},
                                    Color3{0.70f, 0.66f, 0.60f}));
    // "mirror" on the right turns the view 90 degrees to -x; "mirror.001" on
    // the left turns it back to +z: the camera looks into the far left of the room.
    const float r2 = 0.70710678f;
    s.mirror = quad(D3DXVECTOR3(1.6f, 1.3f, 0.5f), D3DXVECTOR3(-r2, 0, -r2), 0.7f, 0.6f);
    s.meshes.push_back(
        polygon_mesh("mirror.001", quad(D3DXVECTOR3(-1.6f, 1.3f, 0.5f), D3DXVECTOR3(r2, 0, r2), 0.7f, 0.6f), kSilver));
    s.eye = D3DXVECTOR3(1.6f, 1.3f, -2.5f);
    s.at = D3DXVECTOR3(1.6f, 1.3f, 0.5f);
    return s;
}

// ---- matrices ----
Mat4d mat4d_identity()
{
    Mat4d r{};
    for (int i = 0; i < 4; ++i) r.m[i][i] = 1;
    return r;
}

Mat4d mat4d_multiply(const Mat4d &a, const Mat4d &b)
{
    Mat4d r{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += a.m[i][k] * b.m[k][j];
            r.m[i][j] = s;
        }
    return r;
}

Mat4d mat4d_reflection(const Vec3d &n, double d)
{
    // p' = p - 2 (n.p + d) n
    Mat4d r = mat4d_identity();
    const double v[3] = {n.x, n.y, n.z};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) r.m[i][j] -= 2 * v[i] * v[j];
        r.m[3][i] = -2 * d * v[i];
    }
    return r;
}

Vec3d mat4d_transform(const Vec3d &p, const Mat4d &m)
{
    const double x = p.x * m.m[0][0] + p.y * m.m[1][0] + p.z * m.m[2][0] + m.m[3][0];
    const double y = p.x * m.m[0][1] + p.y * m.m[1][1] + p.z * m.m[2][1] + m.m[3][1];
    const double z = p.x * m.m[0][2] + p.y * m.m[1][2] + p.z * m.m[2][2] + m.m[3][2];
    const double w = p.x * m.m[0][3] + p.y * m.m[1][3] + p.z * m.m[2][3] + m.m[3][3];
    return Vec3d{x / w, y / w, z / w};
}

double mat4d_det3(const Mat4d &a)
{
    const auto &m = a.m;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

D3DXMATRIX mat4d_to_setup(const Mat4d &m, const Vec3d &o)
{
    Mat4d t = m;
    // T(o) m T(-o) for an affine m: rotation unchanged, translation o R + t - o.
    const double ov[3] = {o.x, o.y, o.z};
    for (int j = 0; j < 3; ++j) {
        double s = m.m[3][j] - ov[j];
        for (int k = 0; k < 3; ++k) s += ov[k] * m.m[k][j];
        t.m[3][j] = s;
    }
    D3DXMATRIX r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = float(t.m[i][j]);
    return r;
}

// ---- the tree ----
int ReflectionTree::child(int node, int mirror) const
{
    if (node < 0) {
        for (size_t i = 0; i < nodes.size() && nodes[i].level == 1; ++i)
            if (nodes[i].mirror == mirror) return int(i);
        return -1;
    }
    for (int c : nodes[size_t(node)].children)
        if (nodes[size_t(c)].mirror == mirror) return c;
    return -1;
}

bool polygon_in_pass(const std::vector<D3DXVECTOR3> &polygon, const D3DXPLANE &plane, const D3DXMATRIX &view,
                     const D3DXMATRIX &projection, double tolerance)
{
    D3DXMATRIX m;
    D3DXMatrixMultiply(&m, &view, &projection);
    bool in_front = false;
    int outside[6] = {0, 0, 0, 0, 0, 0};
    for (const D3DXVECTOR3 &p : polygon) {
        const double x = p.x, y = p.y, z = p.z;
        if (plane.a * x + plane.b * y + plane.c * z + plane.d > -tolerance) in_front = true;
        count_outside_clip_planes(m, x, y, z, outside);
    }
    if (!in_front) return false;
    for (int k = 0; k < 6; ++k)
        if (outside[k] == int(polygon.size())) return false;
    return true;
}

ReflectionTree build_reflection_tree(const std::vector<SceneMirror> &mirrors, const MirrorSetupInput &base,
                                     const D3DXMATRIX &real_view, const D3DXMATRIX &real_projection, int depth,
                                     size_t max_nodes)
{
    ReflectionTree t;
    t.depth = depth;
    const Vec3d origin = base.precision == Precision::camera_relative ? base.eye : Vec3d{};
    auto setup = [&origin](const std::vector<Vec3d> &world) {
        std::vector<D3DXVECTOR3> out;
        for (const Vec3d &p : world) out.push_back(to_d3dx(sub(p, origin)));
        return out;
    };
    auto transformed = [](const std::vector<D3DXVECTOR3> &poly, const Mat4d &w) {
        std::vector<Vec3d> out;
        for (const D3DXVECTOR3 &p : poly) out.push_back(mat4d_transform(to_vec3d(p), w));
        if (mat4d_det3(w) < 0 && out.size() >= 3) { // a reflection reverses the winding: v1 v0 v(n-1) ... v2
            std::vector<Vec3d> r{out[1], out[0]};
            for (size_t i = out.size() - 1; i >= 2; --i) r.push_back(out[i]);
            out = r;
        }
        return out;
    };
    auto make_node = [&](int mirror, int level, int parent, const Mat4d &world, const MirrorCamera &camera) {
        ReflectionNode n;
        n.mirror = mirror;
        n.level = level;
        n.parent = parent;
        n.world = world;
        n.virtual_mirror = transformed(mirrors[size_t(mirror)].polygon, world);
        n.camera = camera;
        const PolygonPlane p = polygon_plane(n.virtual_mirror);
        n.content = mat4d_multiply(world, mat4d_reflection(p.normal, p.d));
        n.footprint = mirror_footprint(setup(n.virtual_mirror), real_view, real_projection, base.width, base.height);
        return n;
    };
    const Mat4d identity = mat4d_identity();
    for (size_t i = 0; i < mirrors.size(); ++i) {
        MirrorSetupInput in = base;
        in.mirror.clear();
        for (const D3DXVECTOR3 &p : mirrors[i].polygon) in.mirror.push_back(to_vec3d(p));
        MirrorCamera c = compute_mirror_camera(in);
        if (!mirrors[i].problem.empty()) {
            c.status = MirrorStatus::degenerate_polygon;
            c.message = "mirror '" + mirrors[i].name + "': " + mirrors[i].problem;
        }
        t.direct.push_back(c);
        t.direct_footprint.push_back(
            mirror_footprint(setup(in.mirror), real_view, real_projection, base.width, base.height));
    }
    if (depth < 1) return t;
    for (size_t i = 0; i < mirrors.size(); ++i) {
        if (t.direct[i].status != MirrorStatus::ok || t.direct_footprint[i].visibility == Visibility::off_screen)
            continue;
        if (t.nodes.size() >= max_nodes) {
            t.capped = true;
            break;
        }
        t.nodes.push_back(make_node(int(i), 1, -1, identity, t.direct[i]));
    }
    for (size_t idx = 0; idx < t.nodes.size(); ++idx) {
        if (t.nodes[idx].level >= depth) continue;
        const ReflectionNode parent = t.nodes[idx];
        const MirrorCamera &pc = parent.camera;
        const double tolerance = 1e-4 * (pc.polygon.size + std::fabs(double(pc.distance.distance)));
        for (size_t m = 0; m < mirrors.size(); ++m) {
            if (int(m) == parent.mirror || !mirrors[m].problem.empty()) continue;
            // As the parent's pass draws it: world W, the parent's camera, its clip plane.
            if (!polygon_in_pass(setup(transformed(mirrors[m].polygon, parent.world)), pc.plane, pc.draw_view,
                                 pc.draw_projection, tolerance))
                continue;
            MirrorSetupInput in = base;
            in.variation = MirrorVariation{};
            in.mirror = transformed(mirrors[m].polygon, parent.content);
            MirrorCamera c = compute_mirror_camera(in);
            if (c.status != MirrorStatus::ok) continue; // its back, or edge-on, through the parent
            if (c.frustum == Frustum::screen) {          // only the parent's pixels
                ScreenRect r;
                r.x0 = std::max(c.rect.x0, pc.rect.x0);
                r.y0 = std::max(c.rect.y0, pc.rect.y0);
                r.x1 = std::min(c.rect.x1, pc.rect.x1);
                r.y1 = std::min(c.rect.y1, pc.rect.y1);
                if (!r.width() || !r.height()) continue;
                c.rect = r;
                c.projection = c.draw_projection = crop_projection(c.real_projection, r, base.width, base.height);
            }
            ReflectionNode n = make_node(int(m), parent.level + 1, int(idx), parent.content, c);
            if (n.footprint.visibility == Visibility::off_screen) continue;
            if (t.nodes.size() >= max_nodes) {
                t.capped = true;
                return t;
            }
            t.nodes[idx].children.push_back(int(t.nodes.size()));
            t.nodes.push_back(n);
        }
    }
    return t;
}

} // namespace vcp
