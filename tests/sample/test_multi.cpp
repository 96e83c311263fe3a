// Several mirrors and mirrors seen in mirrors (multi_mirror.h): which meshes
// are mirrors, an analytic marker seen through two mirrors (both methods),
// VCP against the stencil reference per pixel at depths 1-3, depth K against
// K + 1, facing mirrors at the deepest depth, the target pool, and one mirror
// unchanged by the depth. GL parts skip with the reason when the device
// cannot draw.
#include "app.h"
#include "app_cache.h"
#include "drawing_available.h"
#include "image.h"
#include "multi_mirror.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

using vcp::FrameStats;
using vcp::Image;
using vcp::ImageDifference;
using vcp::MirrorApp;
using vcp::ViewSettings;

namespace {

using vcp_test::drawing_unavailable_reason;

// ---- names and outlines (no GL) ----

TEST(MultiMirrorNames, MirrorNNNAndMirrorUnderscoreAreMirrors)
{
    // Mutations caught: accepting "mirror" itself (it is Scene::mirror, it
    // would be two mirrors), "mirror.abc" / "mirrors" / "mirror_" (a prefix
    // match), or ignoring the "/material" suffix the OBJ loader appends.
    EXPECT_TRUE(vcp::is_extra_mirror_name("mirror.001"));
    EXPECT_TRUE(vcp::is_extra_mirror_name("Mirror.002/silver"));
    EXPECT_TRUE(vcp::is_extra_mirror_name("mirror_left"));
    EXPECT_TRUE(vcp::is_extra_mirror_name("wall mirror_back"));
    EXPECT_FALSE(vcp::is_extra_mirror_name("mirror"));
    EXPECT_FALSE(vcp::is_extra_mirror_name("mirror.abc"));
    EXPECT_FALSE(vcp::is_extra_mirror_name("mirror."));
    EXPECT_FALSE(vcp::is_extra_mirror_name("mirror_"));
    EXPECT_FALSE(vcp::is_extra_mirror_name("mirrors"));
    EXPECT_FALSE(vcp::is_extra_mirror_name("floor/mirror_paint"));
}

TEST(MultiMirrorNames, MeshMirrorsBecomeOutlinesFacingTheirFront)
{
    const vcp::Scene s = vcp::two_mirrors_scene();
    const std::vector<vcp::SceneMirror> m = vcp::scene_mirrors(s);
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[0].name, "mirror");
    EXPECT_EQ(m[1].name, "mirror.001");
    EXPECT_TRUE(m[1].problem.empty()) << m[1].problem;
    ASSERT_EQ(m[1].polygon.size(), 4u);
    const vcp::PolygonPlane p = vcp::polygon_plane(m[1].polygon);
    // Faces +z (into the room); a reversed outline would face the wall.
    EXPECT_NEAR(p.normal.z, 1.0, 1e-9);
    EXPECT_NEAR(p.area, 3.0 * 2.5, 1e-4);
    // First edge along world up x normal = -x for a +z normal... (0,1,0) x (0,0,1) = (1,0,0).
    const D3DXVECTOR3 e = m[1].polygon[1] - m[1].polygon[0];
    EXPECT_GT(e.x, 2.9f);

    // An L of two quads is not its convex outline: refused, stays scene geometry.
    vcp::Scene l = vcp::default_scene();
    vcp::Mesh bad;
    bad.name = "mirror_l";
    const D3DXVECTOR3 q[6] = {D3DXVECTOR3(0, 0, 0), D3DXVECTOR3(2, 0, 0), D3DXVECTOR3(2, 1, 0),
                              D3DXVECTOR3(1, 1, 0), D3DXVECTOR3(1, 2, 0), D3DXVECTOR3(0, 2, 0)};
    for (const D3DXVECTOR3 &v : q) bad.vertices.push_back(vcp::Vertex{v, D3DXVECTOR3(0, 0, -1), D3DXVECTOR2(0, 0)});
    bad.indices = {0, 3, 1, 1, 3, 2, 0, 5, 3, 3, 5, 4};
    l.meshes.push_back(bad);
    const std::vector<vcp::SceneMirror> ml = vcp::scene_mirrors(l);
    ASSERT_EQ(ml.size(), 2u);
    EXPECT_FALSE(ml[1].problem.empty());
}

// The three-mirror scenes below: `mirror` plus `mirror.001` on the front wall
// facing +z and `mirror_side` on the right wall facing -x, both extra mirrors
// found with their polygons.
void expect_mirror_001_and_side(const vcp::SceneLoad &r)
{
    ASSERT_TRUE(r.ok) << r.error;
    const std::vector<vcp::SceneMirror> m = vcp::scene_mirrors(r.scene);
    ASSERT_EQ(m.size(), 3u);
    EXPECT_EQ(m[1].name, "mirror.001");
    EXPECT_EQ(m[2].name, "mirror_side");
    EXPECT_TRUE(m[1].problem.empty() && m[2].problem.empty()) << m[1].problem << " / " << m[2].problem;
    EXPECT_NEAR(vcp::polygon_plane(m[1].polygon).normal.z, 1.0, 1e-9);
    EXPECT_NEAR(vcp::polygon_plane(m[2].polygon).normal.x, -1.0, 1e-9);
}

TEST(MultiMirrorNames, AnObjSceneGetsItsNamedMirrorsFromTheLoadedMeshes)
{
    // The OBJ loader knows only "mirror"; "mirror.001" and "mirror_side"
    // arrive as ordinary meshes and scene_mirrors() finds them by name (any
    // loader that names its meshes gets the same). Mutation caught: detection
    // inside the OBJ loader only (the loaded Scene would have one mirror).
    const std::string obj = "g floor\nv -5 0 -5\nv 5 0 -5\nv 5 0 5\nf 1 3 2\n"
                            "g mirror\nv 1 0 5\nv -1 0 5\nv -1 2 5\nv 1 2 5\nf 4 5 6 7\n"
                            "g mirror.001\nv -1 0 -5\nv 1 0 -5\nv 1 2 -5\nv -1 2 -5\nf 8 9 10 11\n"
                            "g mirror_side\nv 5 0 -1\nv 5 0 1\nv 5 2 1\nv 5 2 -1\nf 12 13 14 15\n";
    const vcp::SceneLoad r = vcp::load_obj_scene_text("/scenes/three.obj", obj,
                                                      [](const std::string &, std::string *, std::string *) { return false; });
    expect_mirror_001_and_side(r);
}

// The same from a .x scene: a Frame "mirror.001" around an unnamed Mesh and a
// Mesh "mirror_side" arrive as meshes with those names (the .x loader names a
// mesh after itself or its nearest frame). Mutation caught: the .x loader
// naming meshes "meshN" instead (no extra mirror found).
TEST(MultiMirrorNames, AnXSceneGetsItsNamedMirrorsFromFramesAndMeshes)
{
    const std::string x = "xof 0302txt 0032\n"
                          "Frame floor { Mesh { 3; -5;0;-5;, 5;0;-5;, 5;0;5;; 1; 3;0,2,1;; } }\n"
                          "Frame mirror { Mesh { 4; 1;0;5;, -1;0;5;, -1;2;5;, 1;2;5;; 1; 4;0,1,2,3;; } }\n"
                          "Frame mirror.001 { Mesh { 4; -1;0;-5;, 1;0;-5;, 1;2;-5;, -1;2;-5;; 1; 4;0,1,2,3;; } }\n"
                          "Mesh mirror_side { 4; 5;0;-1;, 5;0;1;, 5;2;1;, 5;2;-1;; 1; 4;0,1,2,3;; }\n";
    const vcp::SceneLoad r = vcp::load_x_scene_text("/scenes/three.x", x);
    expect_mirror_001_and_side(r);
}

// A scene without a plain 'mirror': its first mirror.NNN / mirror_* becomes
// the primary mirror (named so in the statuses), the others stay extra
// mirrors; OBJ and .x alike. Mutation caught: no promotion (the loaders
// refuse the file: "no object or group named 'mirror'...").
TEST(MultiMirrorNames, ASceneWithOnlyNumberedOrSuffixedMirrorsPromotesTheFirst)
{
    const std::string obj = "g floor\nv -5 0 -5\nv 5 0 -5\nv 5 0 5\nf 1 3 2\n"
                            "g mirror_back\nv 1 0 5\nv -1 0 5\nv -1 2 5\nv 1 2 5\nf 4 5 6 7\n"
                            "g mirror.001\nv -1 0 -5\nv 1 0 -5\nv 1 2 -5\nv -1 2 -5\nf 8 9 10 11\n";
    const vcp::SceneLoad o = vcp::load_obj_scene_text("/scenes/two.obj", obj,
                                                      [](const std::string &, std::string *, std::string *) { return false; });
    const std::string x = "xof 0302txt 0032\n"
                          "Frame floor { Mesh { 3; -5;0;-5;, 5;0;-5;, 5;0;5;; 1; 3;0,2,1;; } }\n"
                          "Frame mirror_back { Mesh { 4; 1;0;5;, -1;0;5;, -1;2;5;, 1;2;5;; 1; 4;0,1,2,3;; } }\n"
                          "Mesh mirror.001 { 4; -1;0;-5;, 1;0;-5;, 1;2;-5;, -1;2;-5;; 1; 4;0,1,2,3;; }\n";
    const vcp::SceneLoad xs = vcp::load_x_scene_text("/scenes/two.x", x);
    for (const vcp::SceneLoad *r : {&o, &xs}) {
        ASSERT_TRUE(r->ok) << r->error;
        EXPECT_EQ(r->scene.mirror_name, "mirror_back");
        ASSERT_EQ(r->scene.mirror.size(), 4u);
        for (const D3DXVECTOR3 &v : r->scene.mirror) EXPECT_FLOAT_EQ(v.z, 5.0f); // the back mirror's polygon
        const std::vector<vcp::SceneMirror> m = vcp::scene_mirrors(r->scene);
        ASSERT_EQ(m.size(), 2u);
        EXPECT_EQ(m[0].name, "mirror_back");
        EXPECT_EQ(m[1].name, "mirror.001");
        EXPECT_TRUE(m[1].problem.empty()) << m[1].problem;
    }
    // Still nothing to promote: refused, naming the accepted names.
    const vcp::SceneLoad none = vcp::load_obj_scene_text("/scenes/none.obj", "g floor\nv 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n",
                                                         [](const std::string &, std::string *, std::string *) { return false; });
    ASSERT_FALSE(none.ok);
    EXPECT_NE(none.error.find("no object or group named 'mirror', 'mirror.NNN' or 'mirror_*'"), std::string::npos)
        << none.error;
}

// ---- rendering ----

enum class Kind { two_mirrors, periscope, room, marker };

// :two-mirrors with a small magenta emissive box between the mirrors, placed
// so that its image through the back mirror and then the front one lies well
// inside both and apart from its direct and once-reflected images.
const D3DXVECTOR3 kMarkerCentre(0.0f, 1.1f, 4.5f);
const float kMarkerHalf = 0.12f;

vcp::Scene marker_scene()
{
    vcp::Scene s = vcp::two_mirrors_scene();
    vcp::Mesh m;
    m.name = "analytic_marker";
    m.material.ambient = m.material.diffuse = vcp::Color3{0, 0, 0};
    m.material.emissive = vcp::Color3{1, 0, 1};
    // A box: 6 faces, clockwise seen from outside.
    const float h = kMarkerHalf;
    for (int axis = 0; axis < 3; ++axis)
        for (int sign = -1; sign <= 1; sign += 2) {
            D3DXVECTOR3 n(0, 0, 0), u(0, 0, 0), v(0, 0, 0);
            (&n.x)[axis] = float(sign);
            (&u.x)[(axis + 1) % 3] = 1;
            (&v.x)[(axis + 2) % 3] = 1;
            const D3DXVECTOR3 c = kMarkerCentre + n * h;
            const uint32_t base = uint32_t(m.vertices.size());
            const D3DXVECTOR3 corners[4] = {c - u * h - v * h, c + u * h - v * h, c + u * h + v * h, c - u * h + v * h};
            for (const D3DXVECTOR3 &p : corners) m.vertices.push_back(vcp::Vertex{p, n, D3DXVECTOR2(0, 0)});
            // u x v = n for this axis order: (0,1,2) counter-clockwise around +n; D3D's front is
            // clockwise seen from outside, i.e. (v1-v0)x(v2-v0) along n.
            D3DXVECTOR3 e1 = corners[1] - corners[0], e2 = corners[2] - corners[0], cr;
            D3DXVec3Cross(&cr, &e1, &e2);
            if (D3DXVec3Dot(&cr, &n) > 0)
                m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
            else
                m.indices.insert(m.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
        }
    s.meshes.push_back(m);
    return s;
}

vcp::Scene scene_of(Kind k)
{
    switch (k) {
    case Kind::periscope: return vcp::periscope_scene();
    case Kind::room: return vcp::default_scene();
    case Kind::marker: return marker_scene();
    default: return vcp::two_mirrors_scene();
    }
}

MirrorApp *app_for(Kind kind, UINT w, UINT h, std::string *why)
{
    return vcp_test::cached_app("multi", int(kind), w, h, [kind] { return scene_of(kind); }, why);
}

ViewSettings view_for(const vcp::Scene &s, UINT w, UINT h, int depth, vcp::Method method)
{
    ViewSettings v;
    v.eye = s.eye;
    v.at = s.at;
    v.fov_y_deg = s.fov_y_deg;
    v.width = w;
    v.height = h;
    v.mirror_depth = depth;
    v.method = method;
    return v;
}

bool render(MirrorApp *app, const ViewSettings &v, Image *out, FrameStats *stats = nullptr)
{
    FrameStats s;
    if (!app->render_view(v, &s)) return false;
    if (stats) *stats = s;
    return app->read_back_buffer(out);
}

Image full_mask(UINT w, UINT h)
{
    Image m;
    m.width = w;
    m.height = h;
    m.argb.assign(size_t(w) * h, 0xFFFFFFFFu);
    return m;
}

// ---- the analytic marker: independent double-precision geometry ----
struct V3 {
    double x, y, z;
};
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot3(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross3(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V3 unit3(V3 a)
{
    const double l = std::sqrt(dot3(a, a));
    return {a.x / l, a.y / l, a.z / l};
}
// The plane of three polygon corners, and p reflected in it.
V3 reflect_in(const std::vector<D3DXVECTOR3> &poly, V3 p)
{
    const V3 a{poly[0].x, poly[0].y, poly[0].z}, b{poly[1].x, poly[1].y, poly[1].z}, c{poly[2].x, poly[2].y, poly[2].z};
    const V3 n = unit3(cross3(b - a, c - a));
    const double d = dot3(p - a, n);
    return {p.x - 2 * d * n.x, p.y - 2 * d * n.y, p.z - 2 * d * n.z};
}
// D3D's LookAtLH + PerspectiveFovLH + viewport, in double: screen position
// (pixel centres at integers, D3D8).
bool project(const ViewSettings &v, V3 p, double *sx, double *sy)
{
    const V3 eye{v.eye.x, v.eye.y, v.eye.z}, at{v.at.x, v.at.y, v.at.z}, up{v.up.x, v.up.y, v.up.z};
    const V3 z = unit3(at - eye), x = unit3(cross3(up, z)), y = cross3(z, x);
    const V3 q = p - eye;
    const double cz = dot3(q, z);
    if (cz <= 0) return false;
    const double f = 1 / std::tan(v.fov_y_deg * 3.14159265358979323846 / 360);
    const double aspect = double(v.width) / v.height;
    const double nx = dot3(q, x) * f / aspect / cz, ny = dot3(q, y) * f / cz;
    *sx = (nx + 1) * 0.5 * v.width;
    *sy = (1 - ny) * 0.5 * v.height;
    return true;
}

struct Box2 {
    double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
};
// The screen bounding box of the marker's 8 corners after `chain` (the
// mirrors in the order the light meets them: first reflected, first applied).
Box2 predicted_box(const ViewSettings &v, const std::vector<std::vector<D3DXVECTOR3>> &chain)
{
    Box2 b;
    for (int c = 0; c < 8; ++c) {
        V3 p{kMarkerCentre.x + (c & 1 ? kMarkerHalf : -kMarkerHalf), kMarkerCentre.y + (c & 2 ? kMarkerHalf : -kMarkerHalf),
             kMarkerCentre.z + (c & 4 ? kMarkerHalf : -kMarkerHalf)};
        for (const auto &m : chain) p = reflect_in(m, p);
        double x, y;
        if (!project(v, p, &x, &y)) return Box2{};
        b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
    }
    return b;
}
bool magenta(uint32_t c) { return ((c >> 16) & 255) > 200 && ((c >> 8) & 255) < 80 && (c & 255) > 200; }

TEST(MultiMirror, AnalyticMarkerThroughTwoMirrorsWithinOnePixelBothMethods)
{
    // The marker's image through the back mirror A and then the front mirror
    // B (light: marker -> B -> A -> eye) lies at reflect_A(reflect_B(M)),
    // computed here in double from the mirror polygons' corners alone. Its
    // magenta pixels near there must cover that box within 1 px on every
    // side, for VCP and the reference. Mutations caught: no winding flip of
    // the virtual mirror (level 2 "behind": no image), W not composed (the
    // image at reflect_B(M)), the reflections composed in the wrong order, the
    // child's crop not intersected with the parent's (texture misplaced).
    const UINT w = 800, h = 600;
    std::string why;
    MirrorApp *app = app_for(Kind::marker, w, h, &why);
    if (!app) GTEST_SKIP() << why;
    const std::vector<vcp::SceneMirror> mirrors = app->mirrors();
    ASSERT_EQ(mirrors.size(), 2u);
    for (vcp::Method method : {vcp::Method::vcp, vcp::Method::reference}) {
        ViewSettings v = view_for(app->scene(), w, h, 2, method);
        v.fov_y_deg = 40;
        const Box2 want = predicted_box(v, {mirrors[1].polygon, mirrors[0].polygon});
        const Box2 once = predicted_box(v, {mirrors[0].polygon});
        ASSERT_LT(want.x0, want.x1);
        // The once-reflected image is far from the window searched.
        const double margin = 4;
        ASSERT_TRUE(once.x1 < want.x0 - 3 * margin || once.x0 > want.x1 + 3 * margin ||
                    once.y1 < want.y0 - 3 * margin || once.y0 > want.y1 + 3 * margin);
        Image img;
        FrameStats st;
        ASSERT_TRUE(render(app, v, &img, &st)) << app->error();
        EXPECT_GE(st.reflection_passes, 2u) << st.line();
        int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
        for (int y = int(std::floor(want.y0 - margin)); y <= int(std::ceil(want.y1 + margin)); ++y)
            for (int x = int(std::floor(want.x0 - margin)); x <= int(std::ceil(want.x1 + margin)); ++x) {
                if (x < 0 || y < 0 || x >= int(w) || y >= int(h)) continue;
                if (!magenta(img.argb[size_t(y) * w + size_t(x)])) continue;
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            }
        ASSERT_GE(x1, 0) << vcp::to_string(method) << ": no marker pixel near (" << want.x0 << ", " << want.y0 << ")";
        // Pixel centres at integers: the covered ones lie in [x0, x1] of the box.
        EXPECT_NEAR(x0, want.x0, 1.0) << vcp::to_string(method);
        EXPECT_NEAR(x1, want.x1, 1.0) << vcp::to_string(method);
        EXPECT_NEAR(y0, want.y0, 1.0) << vcp::to_string(method);
        EXPECT_NEAR(y1, want.y1, 1.0) << vcp::to_string(method);
        std::printf("%-9s marker through two mirrors: pixels [%d, %d] x [%d, %d], analytic [%.2f, %.2f] x [%.2f, %.2f]\n",
                    vcp::to_string(method), x0, x1, y0, y1, want.x0, want.x1, want.y0, want.y1);
    }
}

// Poses on both two-mirror scenes: the scene's own camera and two more.
std::vector<ViewSettings> poses(const vcp::Scene &s, UINT w, UINT h, int depth)
{
    std::vector<ViewSettings> out;
    ViewSettings v = view_for(s, w, h, depth, vcp::Method::vcp);
    out.push_back(v);
    v.eye = s.eye + D3DXVECTOR3(-0.6f, 0.3f, 0.8f);
    out.push_back(v);
    v.eye = s.eye + D3DXVECTOR3(0.5f, -0.4f, -0.5f);
    v.at = s.at + D3DXVECTOR3(0.3f, 0.2f, 0);
    out.push_back(v);
    return out;
}

TEST(MultiMirror, VcpMatchesTheReferencePerPixelAtDepths1To3)
{
    // The whole frame, every pixel: mean absolute error <= 0.25/255 and
    // >= 99.9 % of pixels within 16/255 - the single mirror's bound
    // (test_exactness.cpp). It holds at every level because the screen
    // frustum is texel-for-pixel at every level: each node's camera is the
    // real camera reflected through its chain of virtual mirrors, cropped to
    // pixels of the real screen, so a deeper texture is sampled at the texel
    // centres it was rendered at, as level 1's is; what differs is rounding
    // (camera-relative float vs world float) and rasterization ties along
    // mirror edges. Mutations caught: culling swap not composed (det of W),
    // the reference's reflections composed in the wrong order, a level's
    // stencil not restored (the parent's scene hidden), the last level
    // reflecting instead of showing the material in one method only.
    const UINT w = 320, h = 240;
    for (Kind k : {Kind::two_mirrors, Kind::periscope}) {
        std::string why;
        MirrorApp *app = app_for(k, w, h, &why);
        if (!app) GTEST_SKIP() << why;
        for (int depth = 1; depth <= 3; ++depth)
            for (const ViewSettings &pose : poses(app->scene(), w, h, depth)) {
                ViewSettings rv = pose;
                rv.method = vcp::Method::reference;
                Image a, b;
                FrameStats sa, sb;
                ASSERT_TRUE(render(app, pose, &a, &sa)) << app->error();
                ASSERT_TRUE(render(app, rv, &b, &sb)) << app->error();
                const ImageDifference d = vcp::compare_images(a, b, full_mask(w, h));
                std::printf("%-11s depth %d: %u / %u passes, MAE %.4f/255, within 16/255 %.5f, max %d\n",
                            k == Kind::periscope ? ":periscope" : ":two-mirrors", depth, sa.reflection_passes,
                            sb.reflection_passes, d.mae, d.within16, d.max_difference);
                EXPECT_EQ(sa.reflection_passes, sb.reflection_passes) << sa.line() << "\n" << sb.line();
                EXPECT_LE(d.mae, 0.25) << sa.line();
                EXPECT_GE(d.within16, 0.999) << sa.line();
            }
    }
}

// The pixels whose centre lies inside a node's virtual mirror and all its
// ancestors' (as the real camera sees them), grown by `grow` pixels.
Image level_mask(const MirrorApp &app, const ViewSettings &v, int level, double grow)
{
    Image m;
    m.width = v.width;
    m.height = v.height;
    m.argb.assign(size_t(v.width) * v.height, 0xFF000000u);
    const vcp::ReflectionTree &t = app.reflection_tree();
    for (size_t i = 0; i < t.nodes.size(); ++i) {
        if (t.nodes[i].level != level) continue;
        std::vector<std::vector<std::pair<double, double>>> polys;
        for (int n = int(i); n >= 0; n = t.nodes[size_t(n)].parent) {
            std::vector<std::pair<double, double>> p;
            for (const vcp::Vec3d &q : t.nodes[size_t(n)].virtual_mirror) {
                double x = 0, y = 0;
                if (!project(v, V3{q.x, q.y, q.z}, &x, &y)) x = y = 1e9;
                p.emplace_back(x, y);
            }
            polys.push_back(p);
        }
        for (UINT y = 0; y < v.height; ++y)
            for (UINT x = 0; x < v.width; ++x) {
                bool inside = true;
                for (const auto &p : polys) {
                    // Convex: inside (or within `grow` of) every edge, either winding.
                    double s_min = 1e30, s_max = -1e30;
                    for (size_t e = 0; e < p.size(); ++e) {
                        const auto &a = p[e], &b = p[(e + 1) % p.size()];
                        const double ex = b.first - a.first, ey = b.second - a.second, l = std::hypot(ex, ey);
                        if (l == 0) continue;
                        const double s = (ex * (double(y) - a.second) - ey * (double(x) - a.first)) / l;
                        s_min = std::min(s_min, s), s_max = std::max(s_max, s);
                    }
                    inside = inside && (s_min >= -grow || s_max <= grow);
                }
                if (inside) m.argb[size_t(y) * v.width + x] = 0xFFFFFFFFu;
            }
    }
    return m;
}

TEST(MultiMirror, DepthKAndKPlus1DifferOnlyWhereLevelKPlus1Shows)
{
    // Depth K+1 draws the level-(K+1) reflections where depth K shows the
    // mirrors' material: every pixel that differs must lie in a level-(K+1)
    // region (its virtual mirror inside all its ancestors', grown by 1.5 px
    // for rasterization), and some must differ. Mutations caught: depth
    // ignored (nothing differs), a level's pass drawn over its parent's
    // whole texture (differences outside), the last level reflecting.
    const UINT w = 320, h = 240;
    for (Kind k : {Kind::two_mirrors, Kind::periscope})
        for (vcp::Method method : {vcp::Method::vcp, vcp::Method::reference}) {
            std::string why;
            MirrorApp *app = app_for(k, w, h, &why);
            if (!app) GTEST_SKIP() << why;
            for (int depth = 0; depth <= 2; ++depth) {
                ViewSettings v = view_for(app->scene(), w, h, depth, method);
                Image a, b;
                ASSERT_TRUE(render(app, v, &a)) << app->error();
                v.mirror_depth = depth + 1;
                ASSERT_TRUE(render(app, v, &b)) << app->error();
                const Image mask = level_mask(*app, v, depth + 1, 1.5);
                size_t differ = 0, outside = 0;
                for (size_t i = 0; i < a.argb.size(); ++i) {
                    if (a.argb[i] == b.argb[i]) continue;
                    ++differ;
                    outside += (mask.argb[i] & 0xFFFFFF) == 0;
                }
                // Some differ exactly when depth + 1 has a level-(depth + 1) pass
                // (:periscope at depth 3 has none: the first mirror is not
                // visible through the second).
                bool deeper = false;
                for (const vcp::ReflectionNode &n : app->reflection_tree().nodes) deeper = deeper || n.level == depth + 1;
                EXPECT_EQ(differ > 0, deeper) << vcp::to_string(method) << " depth " << depth << ": " << differ;
                EXPECT_EQ(outside, 0u) << vcp::to_string(method) << " depth " << depth << ": " << differ << " differ";
            }
        }
}

TEST(MultiMirror, FacingMirrorsAtDepth8FinishWithBoundedPasses)
{
    // The corridor: each level shows the other mirror once, so the tree is
    // a chain - at most one pass per mirror per level (8 x 2), never the cap,
    // and at least 8 (it does reach the deepest level). Mutations caught:
    // the depth bound off by one (deepest 7 or 9), the virtual mirror's
    // winding not reversed under an odd W (level 2 "behind": the chain stops).
    const UINT w = 160, h = 120;
    std::string why;
    MirrorApp *app = app_for(Kind::two_mirrors, w, h, &why);
    if (!app) GTEST_SKIP() << why;
    for (vcp::Method method : {vcp::Method::vcp, vcp::Method::reference}) {
        ViewSettings v = view_for(app->scene(), w, h, vcp::kMaxMirrorDepth, method);
        Image img;
        FrameStats s;
        ASSERT_TRUE(render(app, v, &img, &s)) << app->error();
        EXPECT_FALSE(s.passes_capped);
        EXPECT_LE(s.reflection_passes, UINT(vcp::kMaxMirrorDepth) * 2u) << s.line();
        EXPECT_GE(s.reflection_passes, UINT(vcp::kMaxMirrorDepth)) << s.line();
        int deepest = 0;
        for (const vcp::ReflectionNode &n : app->reflection_tree().nodes) deepest = std::max(deepest, n.level);
        EXPECT_EQ(deepest, vcp::kMaxMirrorDepth);
    }
}

TEST(MultiMirror, TargetsAreReusedAcrossFramesAndStatusesPerMirror)
{
    // Mutation caught: a new target per frame (the pool grows), one status for all.
    const UINT w = 160, h = 120;
    std::string why;
    MirrorApp *app = app_for(Kind::two_mirrors, w, h, &why);
    if (!app) GTEST_SKIP() << why;
    ViewSettings v = view_for(app->scene(), w, h, 3, vcp::Method::vcp);
    Image img;
    FrameStats s;
    for (int i = 0; i < 10; ++i) ASSERT_TRUE(render(app, v, &img, &s)) << app->error(); // earlier sizes age out
    const size_t held = app->reflection_target_count();
    EXPECT_EQ(held, size_t(s.reflection_passes));
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(render(app, v, &img, &s)) << app->error();
    EXPECT_EQ(app->reflection_target_count(), held);
    EXPECT_NE(s.mirror.find("mirror: ok"), std::string::npos) << s.mirror;
    EXPECT_NE(s.mirror.find("mirror.001: skipped: mirror off screen"), std::string::npos) << s.mirror;
    EXPECT_NE(s.line().find("reflection passes"), std::string::npos);
}

TEST(MultiMirror, OneMirrorLooksTheSameAtEveryDepthFromOne)
{
    // A plane mirror cannot see itself: depth 1, 2 and 8 give one pass and the
    // same pixels on the article's room; depth 0 shows the material instead.
    const UINT w = 160, h = 120;
    std::string why;
    MirrorApp *app = app_for(Kind::room, w, h, &why);
    if (!app) GTEST_SKIP() << why;
    for (vcp::Method method : {vcp::Method::vcp, vcp::Method::reference}) {
        Image a, b, zero;
        FrameStats sa, sb;
        ASSERT_TRUE(render(app, view_for(app->scene(), w, h, 1, method), &a, &sa));
        ASSERT_TRUE(render(app, view_for(app->scene(), w, h, 8, method), &b, &sb));
        EXPECT_EQ(sa.reflection_passes, 1u);
        EXPECT_EQ(sb.reflection_passes, 1u);
        EXPECT_TRUE(a.argb == b.argb) << vcp::to_string(method);
        ASSERT_TRUE(render(app, view_for(app->scene(), w, h, 0, method), &zero));
        EXPECT_FALSE(a.argb == zero.argb) << vcp::to_string(method);
    }
}

} // namespace
