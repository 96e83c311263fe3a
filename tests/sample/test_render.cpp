// vcp_mirror's verification tests, on the real device: the VCP
// mirror against the independent reference method, an analytic marker, the
// article's own failure modes (mutations), the floor tiles across the mirror's
// bottom edge, golden images, and the edge cases. Skipped with the reason when
// there is no GL device or the device cannot draw yet.
#include "app.h"
#include "app_cache.h"
#include "drawing_available.h"
#include "image.h"

#include <d3dx8tex.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

using vcp::FrameStats;
using vcp::Image;
using vcp::ImageDifference;
using vcp::MirrorApp;
using vcp::ViewSettings;

namespace {

using vcp_test::drawing_unavailable_reason;

// 640x480: at 320x240 the floor's F strokes are about a pixel wide in the
// mirror and every comparison measures resampling of aliased texels.
const UINT kW = std::getenv("VCP_TEST_W") ? UINT(std::atoi(std::getenv("VCP_TEST_W"))) : 640u;
const UINT kH = kW * 3 / 4;
const UINT kGoldenW = 320, kGoldenH = 240; // golden images: small

enum class SceneKind { room, floor, tilted };

vcp::Scene make_scene(SceneKind k)
{
    switch (k) {
    case SceneKind::floor: return vcp::floor_mirror_scene();
    case SceneKind::tilted: return vcp::tilted_mirror_scene();
    default: return vcp::default_scene();
    }
}


MirrorApp *app_for(SceneKind kind, std::string *why, UINT w = kW, UINT h = kH)
{
    return vcp_test::cached_app("render", int(kind), w, h, [kind] { return make_scene(kind); }, why);
}

#define APP_OR_SKIP(var, kind)                                                                                         \
    std::string why_##var;                                                                                             \
    MirrorApp *var = app_for(kind, &why_##var);                                                                        \
    if (!var) GTEST_SKIP() << why_##var

ViewSettings view(SceneKind kind, D3DXVECTOR3 eye, D3DXVECTOR3 at, D3DXVECTOR3 up = D3DXVECTOR3(0, 1, 0))
{
    ViewSettings v;
    v.eye = eye;
    v.at = at;
    v.up = up;
    v.fov_y_deg = make_scene(kind).fov_y_deg;
    v.width = kW;
    v.height = kH;
    // These tests verify the article's fitted frustum (steps 5-10) with
    // --rt-size auto, as they always have; the default screen frustum's
    // exactness tests are test_exactness.cpp.
    v.frustum = vcp::Frustum::fitted;
    v.rt_size = 0; // --rt-size auto
    return v;
}

struct Pose {
    const char *name;
    SceneKind scene;
    ViewSettings v;
};

const D3DXVECTOR3 kMirrorCentre(0, 1.25f, 5.2f);

std::vector<Pose> poses()
{
    const float r80 = 0.8f; // grazing: 80 degrees from the normal at the mirror's centre
    std::vector<Pose> p = {
        {"figure11", SceneKind::room, view(SceneKind::room, D3DXVECTOR3(0.8f, 1.7f, -2.5f), D3DXVECTOR3(0, 1.2f, 5))},
        {"figure12_floor", SceneKind::room,
         view(SceneKind::room, D3DXVECTOR3(-1.0f, 1.2f, 1.0f), D3DXVECTOR3(0.2f, 0.6f, 5))},
        {"elevated", SceneKind::room, view(SceneKind::room, D3DXVECTOR3(0.5f, 2.9f, -1), D3DXVECTOR3(0, 0.8f, 5))},
        {"close", SceneKind::room, view(SceneKind::room, D3DXVECTOR3(0.3f, 1.3f, 4.2f), D3DXVECTOR3(0, 1.2f, 5.2f))},
        {"far", SceneKind::room, view(SceneKind::room, D3DXVECTOR3(-0.5f, 1.6f, -4.8f), D3DXVECTOR3(0, 1.2f, 5))},
        {"grazing80", SceneKind::room,
         view(SceneKind::room, D3DXVECTOR3(r80 * 5.67f, 1.5f, 5.2f - r80), kMirrorCentre)},
        {"rolled25", SceneKind::room,
         view(SceneKind::room, D3DXVECTOR3(0.8f, 1.7f, -2.5f), D3DXVECTOR3(0, 1.2f, 5),
              D3DXVECTOR3(std::sin(0.436f), std::cos(0.436f), 0))},
        {"tilted_mirror", SceneKind::tilted,
         view(SceneKind::tilted, D3DXVECTOR3(-1.0f, 1.6f, -1.5f), D3DXVECTOR3(2.6f, 1.0f, 2.6f))},
        {"floor_mirror", SceneKind::floor,
         view(SceneKind::floor, D3DXVECTOR3(0.6f, 1.7f, -2.2f), D3DXVECTOR3(0, 0.3f, 2.2f))},
    };
    return p;
}

struct PoseResult {
    ImageDifference d;  // strict, per pixel
    ImageDifference nb; // against the reference's 3x3 neighbourhood range (sub-pixel resampling forgiven)
    FrameStats vcp, reference;
    Image vcp_image, reference_image, mask;
};

bool run_pose(MirrorApp *app, ViewSettings v, PoseResult *r)
{
    v.method = vcp::Method::reference;
    if (!app->render_view(v, &r->reference) || !app->read_back_buffer(&r->reference_image)) return false;
    v.method = vcp::Method::vcp;
    if (!app->render_view(v, &r->vcp) || !app->read_back_buffer(&r->vcp_image)) return false;
    if (!app->render_mirror_mask(v, &r->mask)) return false;
    r->d = compare_images(r->vcp_image, r->reference_image, r->mask);
    r->nb = compare_images_neighbourhood(r->vcp_image, r->reference_image, r->mask, 1);
    return true;
}

std::string describe(const char *name, const PoseResult &r)
{
    char b[320];
    std::snprintf(b, sizeof b,
                  "%-16s mirror %6zu px, texture %4ux%-4u: per pixel MAE %.3f/255, within 16/255 %.4f, max %3d | 3x3: "
                  "MAE %.3f, within 16 %.4f",
                  name, r.d.pixels, r.vcp.texture_size, r.vcp.texture_height, r.d.mae, r.d.within16, r.d.max_difference,
                  r.nb.mae, r.nb.within16);
    return b;
}

// The fitted frustum's bound, per pixel: MAE <= 2/255 and >= 99 % of the pixels within
// 16/255 (max channel difference).
bool meets_issue_bound(const ImageDifference &d) { return d.pixels > 0 && d.mae <= 2.0 && d.within16 >= 0.99; }
// A looser form with a one-pixel tolerance (the reference's 3x3 range; MAE <=
// 2/255, >= 97.5 % within 16/255): the mutations of test 3 must fail even this.
bool passes(const ImageDifference &nb) { return nb.pixels > 0 && nb.mae <= 2.0 && nb.within16 >= 0.975; }

// ---- independent double-precision camera (test 2) ----
struct V3 {
    double x, y, z;
};
V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V3 unit(V3 a)
{
    const double l = std::sqrt(dot(a, a));
    return {a.x / l, a.y / l, a.z / l};
}
V3 v3(const D3DXVECTOR3 &v) { return {v.x, v.y, v.z}; }

// A left-handed look-at camera with a vertical fov; D3D pixel coordinates
// (pixel centres at integers, y down).
struct Camera {
    V3 eye, x, y, z;
    double f, aspect;
    double px(V3 p, double *sy) const
    {
        const V3 d = sub(p, eye);
        const double cz = dot(d, z);
        const double nx = dot(d, x) * f / aspect / cz, ny = dot(d, y) * f / cz;
        *sy = (1 - ny) * 0.5 * kH;
        return (nx + 1) * 0.5 * kW;
    }
};
Camera camera_of(const ViewSettings &v)
{
    Camera c;
    c.eye = v3(v.eye);
    c.z = unit(sub(v3(v.at), c.eye));
    c.x = unit(cross(v3(v.up), c.z));
    c.y = cross(c.z, c.x);
    c.f = 1 / std::tan(v.fov_y_deg * 3.14159265358979323846 / 360);
    c.aspect = double(kW) / kH;
    return c;
}

// Centroid of the convex hull of projected points (the silhouette of a convex marker).
void hull_centroid(std::vector<std::pair<double, double>> pts, double *cx, double *cy)
{
    std::sort(pts.begin(), pts.end());
    std::vector<std::pair<double, double>> h(2 * pts.size());
    size_t k = 0;
    auto turn = [](std::pair<double, double> o, std::pair<double, double> a, std::pair<double, double> b) {
        return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
    };
    for (size_t i = 0; i < pts.size(); ++i) {
        while (k >= 2 && turn(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
        h[k++] = pts[i];
    }
    for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && turn(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
        h[k++] = pts[i - 1];
    }
    h.resize(k - 1);
    double a = 0, x = 0, y = 0;
    for (size_t i = 0; i < h.size(); ++i) {
        const auto &p = h[i], &q = h[(i + 1) % h.size()];
        const double c = p.first * q.second - q.first * p.second;
        a += c;
        x += (p.first + q.first) * c;
        y += (p.second + q.second) * c;
    }
    *cx = x / (3 * a);
    *cy = y / (3 * a);
}

bool is_marker(uint32_t c) { return vcp::red(c) > 180 && vcp::green(c) > 150 && vcp::blue(c) < 100; }

// The marker's image inside the mirror vs its reflection projected in double.
struct MarkerCheck {
    double expected_x = 0, expected_y = 0, found_x = 0, found_y = 0;
    size_t pixels = 0;
    double error() const { return std::hypot(found_x - expected_x, found_y - expected_y); }
};

const ViewSettings kMarkerView =
    view(SceneKind::room, D3DXVECTOR3(1.0f, 1.6f, 0.5f), kMirrorCentre);

bool check_marker(MirrorApp *app, ViewSettings v, MarkerCheck *out, vcp::Method method = vcp::Method::vcp)
{
    v.method = method;
    FrameStats stats;
    Image image, mask;
    if (!app->render_view(v, &stats) || !app->read_back_buffer(&image) || !app->render_mirror_mask(v, &mask))
        return false;
    // The marker: the emissive mesh named "marker" (a box); its 8 corners reflected
    // about the mirror plane (double), projected, hull centroid.
    const vcp::Scene &scene = app->scene();
    const vcp::PolygonPlane plane = vcp::world_mirror_plane(scene);
    const V3 n{plane.normal.x, plane.normal.y, plane.normal.z};
    std::vector<std::pair<double, double>> projected;
    const Camera cam = camera_of(v);
    for (const vcp::Mesh &m : scene.meshes) {
        if (m.name != "marker") continue;
        for (const vcp::Vertex &vert : m.vertices) {
            V3 p = v3(vert.position);
            const double s = 2 * (dot(n, p) + plane.d);
            p = {p.x - s * n.x, p.y - s * n.y, p.z - s * n.z};
            double y;
            const double x = cam.px(p, &y);
            projected.emplace_back(x, y);
        }
    }
    if (projected.size() < 3) return false;
    hull_centroid(projected, &out->expected_x, &out->expected_y);
    double sx = 0, sy = 0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x)
            if ((mask.at(x, y) & 0xFFFFFF) && is_marker(image.at(x, y)) &&
                std::fabs(x - out->expected_x) < 16 && std::fabs(y - out->expected_y) < 16) { // not the door knob
                sx += x;
                sy += y;
                ++out->pixels;
            }
    if (out->pixels) {
        out->found_x = sx / double(out->pixels);
        out->found_y = sy / double(out->pixels);
    }
    return true;
}

} // namespace

// ---- 1. VCP against the reference at >= 8 poses ----
namespace {
void check_all_poses(const char *config, void (*configure)(ViewSettings *), bool (*bounds)(const PoseResult &))
{
    int checked = 0;
    for (const Pose &p : poses()) {
        std::string why;
        MirrorApp *app = app_for(p.scene, &why);
        if (!app) GTEST_SKIP() << why;
        PoseResult r;
        ViewSettings v = p.v;
        configure(&v);
        ASSERT_TRUE(run_pose(app, v, &r)) << p.name << ": " << app->error();
        std::printf("[pose %s] %s\n", config, describe(p.name, r).c_str());
        EXPECT_EQ(r.vcp.mirror.compare(0, 2, "ok"), 0) << p.name << ": " << r.vcp.mirror;
        EXPECT_GT(r.d.pixels, 1000u) << p.name << ": the mirror should cover a good part of the view";
        EXPECT_TRUE(bounds(r)) << config << ": " << describe(p.name, r);
        ++checked;
    }
    EXPECT_GE(checked, 8);
}
} // namespace

// The default (--rt-size auto: 4 texels per screen pixel along each texture
// axis, the scene textures' LOD biased by log2 4 in the reflection pass,
// trilinear scene textures inside the mirror, the reflection point-sampled):
// the fitted bound per pixel at all nine poses (docs/sample.md, "Results").
// Measured mutations it catches (worst pose): the previous default (the power
// of two >= the on-screen box, bilinear, anisotropic reflections: MAE 3.19,
// 90.7 % at rolled25), no LOD bias (11.5, 69 % at elevated), anisotropic
// scene textures in the mirror (6.9, 80 % at elevated), bilinear instead of
// point sampling (98.55 % at far), 1 or 2 texels per pixel (3.75, 92.8 % /
// 2.29, 97.0 %), a half-texel error in the texture transform.
TEST(VcpMirrorVerification, VcpMatchesReferenceAtNinePoses)
{
    check_all_poses(
        "default", [](ViewSettings *) {}, [](const PoseResult &r) { return meets_issue_bound(r.d); });
}

// Why the default needs each of its parts (docs/sample.md): the VCP path
// samples the scene twice - into the texture, then the texture on screen - and
// reproduces the reference's one sampling per pixel only when the texture's
// samples lie within a fraction of a pixel of the screen's (oversampling +
// point sampling) and each texel filters the scene textures as the screen
// pixel would (the LOD bias; an anisotropic footprint cannot be carried over
// that way). Without the LOD bias, or with anisotropic scene textures inside
// the mirror, or at one texel per pixel, the per-pixel bound fails at the
// views with the floor's pattern in the mirror (figure11, elevated).
// Catches: a knob that does nothing (the variant would pass).
TEST(VcpMirrorVerification, EachPartOfTheDefaultIsNeededPerPixel)
{
    struct Variant {
        const char *name;
        void (*configure)(ViewSettings *);
    };
    const Variant variants[] = {
        {"no LOD bias", [](ViewSettings *v) { v->reflection_lod_match = false; }},
        {"anisotropic scene textures in the mirror", [](ViewSettings *v) { v->reflection_anisotropy = 16; }},
        {"1 texel per pixel, bilinear", [](ViewSettings *v) {
             v->auto_oversample = 1;
             v->reflection_bilinear = true;
         }},
    };
    for (const Variant &var : variants) {
        int failing = 0;
        for (const Pose &p : poses()) {
            if (std::string(p.name) != "figure11" && std::string(p.name) != "elevated") continue;
            std::string why;
            MirrorApp *app = app_for(p.scene, &why);
            if (!app) GTEST_SKIP() << why;
            ViewSettings v = p.v;
            var.configure(&v);
            PoseResult r;
            ASSERT_TRUE(run_pose(app, v, &r)) << app->error();
            std::printf("[part %s] %s\n", var.name, describe(p.name, r).c_str());
            failing += meets_issue_bound(r.d) ? 0 : 1;
        }
        EXPECT_GE(failing, 1) << var.name << " should miss the per-pixel bound somewhere";
    }
}

// ---- 2. analytic: the marker's reflection ----
TEST(VcpMirrorVerification, MarkerReflectionLandsWithinOnePixel)
{
    APP_OR_SKIP(app, SceneKind::room);
    MarkerCheck m;
    ASSERT_TRUE(check_marker(app, kMarkerView, &m)) << app->error();
    std::printf("[marker] expected (%.2f, %.2f), found (%.2f, %.2f) over %zu px: error %.3f px\n", m.expected_x,
                m.expected_y, m.found_x, m.found_y, m.pixels, m.error());
    ASSERT_GT(m.pixels, 4u) << "the marker's reflection is not visible in the mirror";
    EXPECT_LE(m.error(), 1.0);
    MarkerCheck r;
    ASSERT_TRUE(check_marker(app, kMarkerView, &r, vcp::Method::reference)) << app->error();
    std::printf("[marker reference method] found (%.2f, %.2f) over %zu px: error %.3f px\n", r.found_x, r.found_y,
                r.pixels, r.error());
    EXPECT_LE(r.error(), 1.0);
}

// ---- 3. the article's failure modes are caught ----
TEST(VcpMirrorVerification, MutationsAreCaught)
{
    APP_OR_SKIP(app, SceneKind::room);
    struct Mutation {
        const char *name;
        vcp::TestHooks hooks;
    };
    vcp::TestHooks shifted, camera_up;
    shifted.setup.shift_projection_centre = 0.1; // Figure 10: the centre of projection off
    camera_up.setup.camera_up_in_step10 = true;  // the camera's up instead of world up
    const D3DXVECTOR3 rolled_up(std::sin(0.436f), std::cos(0.436f), 0);
    for (const Mutation &mu : {Mutation{"figure10_shifted_centre", shifted}, Mutation{"camera_up", camera_up}}) {
        // Test 1 at two poses (rolled: the camera's up differs from world up).
        for (const Pose &p : poses()) {
            if (std::string(p.name) != "figure11" && std::string(p.name) != "rolled25") continue;
            ViewSettings v = p.v;
            v.hooks = mu.hooks;
            if (mu.hooks.setup.camera_up_in_step10) v.up = rolled_up;
            PoseResult r;
            ASSERT_TRUE(run_pose(app, v, &r)) << app->error();
            std::printf("[mutation %s] %s\n", mu.name, describe(p.name, r).c_str());
            EXPECT_FALSE(passes(r.nb)) << mu.name << " should fail test 1 at " << p.name;
        }
        // Test 2.
        ViewSettings v = kMarkerView;
        v.hooks = mu.hooks;
        if (mu.hooks.setup.camera_up_in_step10) v.up = rolled_up;
        MarkerCheck m;
        ASSERT_TRUE(check_marker(app, v, &m)) << app->error();
        if (m.pixels)
            std::printf("[mutation %s] marker error %.2f px (%zu px found)\n", mu.name, m.error(), m.pixels);
        else
            std::printf("[mutation %s] marker not found within 16 px of its reflection\n", mu.name);
        EXPECT_TRUE(m.pixels == 0 || m.error() > 1.0) << mu.name << " should fail test 2";
    }
    // And the correct pipeline with a rolled camera passes the marker test.
    ViewSettings v = kMarkerView;
    v.up = rolled_up;
    MarkerCheck m;
    ASSERT_TRUE(check_marker(app, v, &m));
    std::printf("[marker rolled camera] error %.3f px\n", m.error());
    EXPECT_LE(m.error(), 1.0);
}

// ---- 4. the floor's tiles continue across the mirror's bottom edge (Figure 8's tell) ----
TEST(VcpMirrorVerification, FloorTilesContinueAcrossTheMirrorsBottomEdge)
{
    APP_OR_SKIP(app, SceneKind::room);
    ViewSettings v = view(SceneKind::room, D3DXVECTOR3(-0.6f, 1.3f, 3.0f), D3DXVECTOR3(0, 0.4f, 5.2f));
    PoseResult r;
    ASSERT_TRUE(run_pose(app, v, &r)) << app->error();
    // The bottom edge on screen, projected in double.
    const Camera cam = camera_of(v);
    double ya, yb;
    const double xa = cam.px(V3{1.5, 0, 5.2}, &ya), xb = cam.px(V3{-1.5, 0, 5.2}, &yb);
    // Per column: the rows 2..4 px above the edge (reflection) against the rows
    // 2..4 px below (real floor), in both methods.
    auto continuity = [&](const Image &img, size_t *columns, Image *band_mask) {
        size_t n = 0, continuous = 0;
        const int k_max = 4;
        for (int x = int(std::ceil(std::min(xa, xb))) + 2; x <= int(std::floor(std::max(xa, xb))) - 2; ++x) {
            if (x < 0 || x >= int(kW)) continue;
            const double t = (x - xa) / (xb - xa);
            const int edge = int(std::lround(ya + t * (yb - ya)));
            if (edge - k_max - 2 < 0 || edge + k_max + 2 >= int(kH)) continue;
            bool inside = true;
            for (int k = 2; k <= k_max; ++k) inside = inside && (r.mask.at(x, edge - k) & 0xFFFFFF);
            if (!inside) continue;
            ++n;
            int worst = 0;
            for (int k = 2; k <= k_max; ++k) {
                const uint32_t above = img.at(x, edge - k), below = img.at(x, edge + k);
                worst = std::max({worst, std::abs(vcp::red(above) - vcp::red(below)),
                                  std::abs(vcp::green(above) - vcp::green(below)),
                                  std::abs(vcp::blue(above) - vcp::blue(below))});
            }
            continuous += worst <= 48 ? 1 : 0;
            if (band_mask)
                for (int y = std::max(0, edge - 12); y < edge; ++y) band_mask->argb[size_t(y) * kW + x] = r.mask.at(x, y);
        }
        *columns = n;
        return n ? double(continuous) / double(n) : 0.0;
    };
    Image band_mask = r.mask;
    std::fill(band_mask.argb.begin(), band_mask.argb.end(), 0u);
    size_t columns = 0, ref_columns = 0;
    const double fraction = continuity(r.vcp_image, &columns, &band_mask);
    const double ref_fraction = continuity(r.reference_image, &ref_columns, nullptr);
    const ImageDifference band = compare_images_neighbourhood(r.vcp_image, r.reference_image, band_mask, 1);
    std::printf("[floor edge] %zu columns: continuous across the edge %.3f (reference %.3f); the 12 rows above the "
                "edge vs reference (3x3): MAE %.3f, within16 %.4f\n",
                columns, fraction, ref_fraction, band.mae, band.within16);
    ASSERT_GT(columns, 100u);
    EXPECT_GE(fraction, ref_fraction - 0.05);
    EXPECT_GE(fraction, 0.75);
    EXPECT_LE(band.mae, 2.0);
    EXPECT_GE(band.within16, 0.975);
}

// ---- 5. golden images ----
#ifndef VCP_GOLDEN_DIR
#error "VCP_GOLDEN_DIR must name tests/sample/golden"
#endif
namespace {
bool load_png(IDirect3DDevice8 *dev, const std::string &path, Image *out)
{
    D3DXIMAGE_INFO info;
    if (FAILED(D3DXGetImageInfoFromFileA(path.c_str(), &info))) return false;
    IDirect3DTexture8 *tex = nullptr;
    if (FAILED(D3DXCreateTextureFromFileExA(dev, path.c_str(), info.Width, info.Height, 1, 0, D3DFMT_A8R8G8B8,
                                            D3DPOOL_MANAGED, D3DX_FILTER_NONE, D3DX_FILTER_NONE, 0, nullptr, nullptr,
                                            &tex)))
        return false;
    D3DSURFACE_DESC d;
    tex->GetLevelDesc(0, &d);
    D3DLOCKED_RECT lr;
    bool ok = d.Width == info.Width && d.Height == info.Height && SUCCEEDED(tex->LockRect(0, &lr, nullptr, D3DLOCK_READONLY));
    if (ok) {
        out->width = d.Width;
        out->height = d.Height;
        out->argb.resize(size_t(d.Width) * d.Height);
        for (UINT y = 0; y < d.Height; ++y)
            for (UINT x = 0; x < d.Width; ++x)
                out->argb[size_t(y) * d.Width + x] =
                    reinterpret_cast<const uint32_t *>(static_cast<const BYTE *>(lr.pBits) + size_t(y) * lr.Pitch)[x] |
                    0xFF000000u;
        tex->UnlockRect(0);
    }
    tex->Release();
    return ok;
}
std::string read_text(const std::string &path)
{
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    std::string t = s.str();
    while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
    return t;
}
} // namespace

TEST(VcpMirrorVerification, GoldenImages)
{
    const bool update = std::getenv("VCP_MIRROR_UPDATE_GOLDEN") != nullptr;
    const std::string dir = VCP_GOLDEN_DIR;
    struct Golden {
        const char *file, *pose;
        vcp::Frustum frustum;
    };
    // The fitted frustum's three views (as before the screen frustum became
    // the default) and the same three views with the default.
    const Golden goldens[] = {{"room_figure11.png", "figure11", vcp::Frustum::fitted},
                              {"floor_mirror.png", "floor_mirror", vcp::Frustum::fitted},
                              {"grazing80.png", "grazing80", vcp::Frustum::fitted},
                              {"default_room_figure11.png", "figure11", vcp::Frustum::screen},
                              {"default_floor_mirror.png", "floor_mirror", vcp::Frustum::screen},
                              {"default_grazing80.png", "grazing80", vcp::Frustum::screen}};
    std::string renderer;
    for (const Golden &g : goldens) {
        for (const Pose &p : poses()) {
            if (std::string(p.name) != g.pose) continue;
            std::string why;
            MirrorApp *app = app_for(p.scene, &why, kGoldenW, kGoldenH);
            if (!app) GTEST_SKIP() << why;
            renderer = app->renderer();
            FrameStats stats;
            ViewSettings v = p.v;
            v.width = kGoldenW;
            v.height = kGoldenH;
            v.frustum = g.frustum;
            ASSERT_TRUE(app->render_view(v, &stats)) << app->error();
            const std::string path = dir + "/" + g.file;
            if (update) {
                ASSERT_TRUE(app->save_back_buffer(path)) << app->error();
                std::printf("[golden] wrote %s\n", path.c_str());
                continue;
            }
            Image now, golden;
            ASSERT_TRUE(app->read_back_buffer(&now));
            ASSERT_TRUE(load_png(app->device(), path, &golden)) << "cannot read " << path
                                                                 << " (VCP_MIRROR_UPDATE_GOLDEN=1 writes it)";
            const std::string stored = read_text(dir + "/renderer.txt");
            const ImageDifference d = compare_images(now, golden, Image{});
            const bool exact = stored == renderer;
            std::printf("[golden] %s: %s, MAE %.4f, max %d\n", g.file,
                        exact ? "reference renderer: exact" : "other renderer: tolerance", d.mae, d.max_difference);
            if (exact) {
                EXPECT_EQ(d.max_difference, 0) << g.file << " differs on the reference renderer " << renderer;
            } else {
                EXPECT_LE(d.mae, 2.0) << g.file << " on " << renderer << " (golden from " << stored << ")";
                EXPECT_GE(d.within16, 0.98) << g.file;
            }
        }
    }
    if (update) {
        std::ofstream(dir + "/renderer.txt") << renderer << "\n";
    }
}

// ---- the edges: defined behaviour, the per-frame line says what happened ----
TEST(VcpMirrorEdges, CameraBehindTheMirrorSkipsTheReflection)
{
    APP_OR_SKIP(app, SceneKind::room);
    for (vcp::Method m : {vcp::Method::vcp, vcp::Method::reference}) {
        ViewSettings v = view(SceneKind::room, D3DXVECTOR3(0.2f, 1.5f, 7.0f), kMirrorCentre);
        v.method = m;
        FrameStats s;
        ASSERT_TRUE(app->render_view(v, &s)) << app->error();
        EXPECT_EQ(s.mirror, "skipped: camera behind the mirror") << to_string(m);
        EXPECT_EQ(s.texture_size, 0u);
        Image img;
        ASSERT_TRUE(app->read_back_buffer(&img));
        // The mirror's dark back fills the view's centre.
        const uint32_t c = img.at(kW / 2, kH / 2);
        EXPECT_EQ(c & 0xFFFFFF, 0x2E2620u) << std::hex << c;
    }
}

TEST(VcpMirrorEdges, CameraInThePlaneSkipsTheReflection)
{
    APP_OR_SKIP(app, SceneKind::room);
    ViewSettings v = view(SceneKind::room, D3DXVECTOR3(3.0f, 1.25f, 5.2f), D3DXVECTOR3(0, 1.25f, 5.2f));
    FrameStats s;
    ASSERT_TRUE(app->render_view(v, &s)) << app->error();
    EXPECT_EQ(s.mirror, "skipped: camera in the mirror plane");
    EXPECT_TRUE(std::isfinite(s.footprint_px));
}

TEST(VcpMirrorEdges, MirrorOffScreenSkipsTheReflectionPass)
{
    APP_OR_SKIP(app, SceneKind::room);
    ViewSettings v = view(SceneKind::room, D3DXVECTOR3(0, 1.5f, 0), D3DXVECTOR3(0, 1.5f, -5)); // looking away
    FrameStats s;
    ASSERT_TRUE(app->render_view(v, &s)) << app->error();
    EXPECT_EQ(s.mirror, "skipped: mirror off screen");
    EXPECT_EQ(s.texture_size, 0u);
    EXPECT_EQ(s.footprint_px, 0.0);
    std::printf("[edge] %s\n", s.line().c_str());
}

TEST(VcpMirrorEdges, MirrorSmallerThanAPixelGetsAMinimalTexture)
{
    APP_OR_SKIP(app, SceneKind::room);
    ViewSettings v = view(SceneKind::room, D3DXVECTOR3(0, 1.25f, -3000.0f), kMirrorCentre);
    v.far_plane = 10000;
    FrameStats s;
    ASSERT_TRUE(app->render_view(v, &s)) << app->error();
    std::printf("[edge] %s\n", s.line().c_str());
    EXPECT_LT(s.footprint_px, 1.0);
    EXPECT_LE(s.texture_size, 2u);
    EXPECT_EQ(s.mirror, "ok (mirror smaller than a pixel)");
}

TEST(VcpMirrorEdges, MirrorPartlyOffScreenIsStillRight)
{
    APP_OR_SKIP(app, SceneKind::room);
    PoseResult r;
    ViewSettings v = view(SceneKind::room, D3DXVECTOR3(1.5f, 1.6f, 2.0f), D3DXVECTOR3(3.0f, 1.3f, 5.2f));
    ASSERT_TRUE(run_pose(app, v, &r)) << app->error();
    std::printf("[pose] %s\n", describe("partial", r).c_str());
    EXPECT_EQ(r.vcp.mirror, "ok (mirror partly off screen)");
    EXPECT_TRUE(meets_issue_bound(r.d)) << describe("partial", r);
}

TEST(VcpMirrorEdges, ArticleRotationMatchesTheReferenceForTheUprightMirror)
{
    APP_OR_SKIP(app, SceneKind::room);
    ViewSettings v = poses()[0].v;
    v.rotation = vcp::Rotation::article;
    PoseResult r;
    ASSERT_TRUE(run_pose(app, v, &r)) << app->error();
    std::printf("[pose] %s\n", describe("article_rotation", r).c_str());
    EXPECT_TRUE(meets_issue_bound(r.d)) << describe("article_rotation", r);
}

TEST(VcpMirrorEdges, FixedTextureSizesAreReported)
{
    APP_OR_SKIP(app, SceneKind::room);
    for (UINT n : {64u, 256u, 1024u}) {
        ViewSettings v = poses()[0].v;
        v.rt_size = n;
        PoseResult r;
        ASSERT_TRUE(run_pose(app, v, &r)) << app->error();
        EXPECT_EQ(r.vcp.texture_size, n);
        char name[32];
        std::snprintf(name, sizeof name, "rt-size %u", n);
        std::printf("[rt] %s\n", describe(name, r).c_str());
    }
}

// The accuracy table of docs/sample.md (not part of the suite: run with
// --gtest_also_run_disabled_tests --gtest_filter=*Table*): the default, each
// of its ingredients undone, the previous default, and fixed sizes.
TEST(VcpMirrorTradeOff, DISABLED_TextureSizeAndFilterTable)
{
    struct Variant {
        const char *name;
        void (*configure)(ViewSettings *);
    };
    const Variant variants[] = {
        {"default", [](ViewSettings *) {}},
        {"bilinear", [](ViewSettings *v) { v->reflection_bilinear = true; }},
        {"no-lod-match", [](ViewSettings *v) { v->reflection_lod_match = false; }},
        {"aniso16-in-mirror", [](ViewSettings *v) { v->reflection_anisotropy = 16; }},
        {"oversample1-bilinear", [](ViewSettings *v) {
             v->auto_oversample = 1;
             v->reflection_bilinear = true;
         }},
        {"oversample2", [](ViewSettings *v) { v->auto_oversample = 2; }},
        {"oversample3", [](ViewSettings *v) { v->auto_oversample = 3; }},
        {"oversample6", [](ViewSettings *v) { v->auto_oversample = 6; }},
        {"previous-default", [](ViewSettings *v) { // pow2 of the on-screen box, bilinear, aniso 16 everywhere
             v->rt_size = 1;                          // replaced below by the footprint's power of two
             v->reflection_bilinear = true;
             v->reflection_lod_match = false;
             v->reflection_anisotropy = 16;
         }},
        {"no-half-texel-bias", [](ViewSettings *v) { v->hooks.no_texel_bias = true; }},
        {"rt-256", [](ViewSettings *v) { v->rt_size = 256; }},
        {"rt-1024", [](ViewSettings *v) { v->rt_size = 1024; }},
    };
    for (const Variant &var : variants)
        for (const Pose &p : poses()) {
            std::string why;
            MirrorApp *app = app_for(p.scene, &why);
            if (!app) GTEST_SKIP() << why;
            ViewSettings v = p.v;
            var.configure(&v);
            if (v.rt_size == 1) { // the previous default: the power of two >= the mirror's clipped on-screen box
                FrameStats s;
                ViewSettings probe = p.v;
                probe.method = vcp::Method::reference;
                ASSERT_TRUE(app->render_view(probe, &s));
                const vcp::MirrorFootprint f = app->footprint();
                v.rt_size = f.suggested_texture_size;
            }
            PoseResult r;
            ASSERT_TRUE(run_pose(app, v, &r));
            // the VCP frame's wall time, read back (the GL work finished): the best of 3
            double best_ms = 1e30;
            for (int k = 0; k < 3; ++k) {
                const auto t0 = std::chrono::steady_clock::now();
                Image img;
                ASSERT_TRUE(app->render_view(v, nullptr) && app->read_back_buffer(&img));
                best_ms = std::min(best_ms,
                                   std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            }
            char name[64];
            std::snprintf(name, sizeof name, "%s %s", var.name, p.name);
            std::printf("[table] %s, frame %.2f ms\n", describe(name, r).c_str(), best_ms);
        }
}

// ---- where the per-pixel error comes from (not part of the suite) ----
namespace {
double lum(uint32_t c) { return 0.299 * vcp::red(c) + 0.587 * vcp::green(c) + 0.114 * vcp::blue(c); }
// Channel c of img bilinearly at (x, y) (pixel centres at integers), clamped.
double bilinear(const Image &img, int ch, double x, double y)
{
    x = std::max(0.0, std::min(double(img.width - 1), x));
    y = std::max(0.0, std::min(double(img.height - 1), y));
    const int x0 = std::min(int(img.width) - 2, int(x)), y0 = std::min(int(img.height) - 2, int(y));
    const double fx = x - x0, fy = y - y0;
    auto c = [&](int xx, int yy) {
        const uint32_t p = img.at(uint32_t(xx), uint32_t(yy));
        return double(ch == 0 ? vcp::red(p) : ch == 1 ? vcp::green(p) : vcp::blue(p));
    };
    return (1 - fy) * ((1 - fx) * c(x0, y0) + fx * c(x0 + 1, y0)) +
           fy * ((1 - fx) * c(x0, y0 + 1) + fx * c(x0 + 1, y0 + 1));
}
bool masked(const Image &m, int x, int y)
{
    return x >= 0 && y >= 0 && x < int(m.width) && y < int(m.height) && (m.at(uint32_t(x), uint32_t(y)) & 0xFFFFFF);
}
bool interior(const Image &m, int x, int y, int r)
{
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
            if (!masked(m, x + dx, y + dy)) return false;
    return true;
}
// MAE of a against b shifted by (dx, dy) (b sampled at x + dx, y + dy) over the mask's interior.
double shifted_mae(const Image &a, const Image &b, const Image &m, double dx, double dy, double *within16 = nullptr)
{
    double sum = 0;
    size_t n = 0, ok = 0;
    for (int y = 0; y < int(a.height); ++y)
        for (int x = 0; x < int(a.width); ++x) {
            if (!interior(m, x, y, 2)) continue;
            const uint32_t p = a.at(uint32_t(x), uint32_t(y));
            const double ch[3] = {double(vcp::red(p)), double(vcp::green(p)), double(vcp::blue(p))};
            double worst = 0;
            for (int c = 0; c < 3; ++c) {
                const double e = std::fabs(ch[c] - std::round(bilinear(b, c, x + dx, y + dy)));
                sum += e;
                worst = std::max(worst, e);
            }
            ok += worst <= 16 ? 1 : 0;
            ++n;
        }
    if (within16) *within16 = n ? double(ok) / n : 0;
    return n ? sum / (3.0 * n) : 0;
}
// Least-squares displacement d with vcp(x) ~ ref(x + d) over the pixels of a region.
void gradient_shift(const Image &v, const Image &r, const Image &m, int x0, int y0, int x1, int y1, double *dx,
                    double *dy, size_t *count)
{
    double gxx = 0, gxy = 0, gyy = 0, bx = 0, by = 0;
    size_t n = 0;
    for (int y = std::max(1, y0); y < std::min(int(v.height) - 1, y1); ++y)
        for (int x = std::max(1, x0); x < std::min(int(v.width) - 1, x1); ++x) {
            if (!interior(m, x, y, 2)) continue;
            const double gx = 0.5 * (lum(r.at(x + 1, y)) - lum(r.at(x - 1, y)));
            const double gy = 0.5 * (lum(r.at(x, y + 1)) - lum(r.at(x, y - 1)));
            const double e = lum(v.at(x, y)) - lum(r.at(x, y));
            gxx += gx * gx;
            gxy += gx * gy;
            gyy += gy * gy;
            bx += gx * e;
            by += gy * e;
            ++n;
        }
    const double det = gxx * gyy - gxy * gxy;
    *dx = det > 0 ? (gyy * bx - gxy * by) / det : 0;
    *dy = det > 0 ? (gxx * by - gxy * bx) / det : 0;
    *count = n;
}
} // namespace

// Where the per-pixel error of the default comes from, per pose (the analysis
// of docs/sample.md): (1) a systematic sub-pixel displacement - the best
// whole-picture shift of the reference (1/8 px steps) and least-squares shifts
// per block; the reference against itself moved by 1/4 and 1/2 px, for scale;
// (2) the pixels off by > 16/255 split into the mirror's border (<= 2 px),
// edges of the reference (3x3 luminance range > 32) and the rest. Run with
// --gtest_also_run_disabled_tests --gtest_filter=*ErrorAnatomy*;
// VCP_ANATOMY_DIR=DIR writes vcp / reference / error pictures and a x4 crop
// per pose (error: grey = |difference| x 8, red border, yellow edge, green rest).
TEST(VcpMirrorTradeOff, DISABLED_ErrorAnatomy)
{
    const char *dir = std::getenv("VCP_ANATOMY_DIR");
    for (const Pose &p : poses()) {
        std::string why;
        MirrorApp *app = app_for(p.scene, &why);
        if (!app) GTEST_SKIP() << why;
        PoseResult r;
        ASSERT_TRUE(run_pose(app, p.v, &r));
        // 1. a systematic displacement: brute force over 1/8 px, and least squares per 4x4 block.
        double best = 1e9, bdx = 0, bdy = 0;
        for (int iy = -6; iy <= 6; ++iy)
            for (int ix = -6; ix <= 6; ++ix) {
                const double e = shifted_mae(r.vcp_image, r.reference_image, r.mask, ix / 8.0, iy / 8.0);
                if (e < best) best = e, bdx = ix / 8.0, bdy = iy / 8.0;
            }
        double w0, wb;
        const double e0 = shifted_mae(r.vcp_image, r.reference_image, r.mask, 0, 0, &w0);
        shifted_mae(r.vcp_image, r.reference_image, r.mask, bdx, bdy, &wb);
        double gdx, gdy;
        size_t gn;
        gradient_shift(r.vcp_image, r.reference_image, r.mask, 0, 0, int(kW), int(kH), &gdx, &gdy, &gn);
        // sensitivity: the reference against itself moved by 1/4 and 1/2 px
        double wq, wh;
        const double eq = shifted_mae(r.reference_image, r.reference_image, r.mask, 0.25, 0, &wq);
        const double eh = shifted_mae(r.reference_image, r.reference_image, r.mask, 0.5, 0, &wh);
        std::printf("[anatomy %s] interior MAE %.3f w16 %.4f; best shift (%.3f, %.3f) -> MAE %.3f w16 %.4f; lsq "
                    "shift (%.3f, %.3f); ref vs ref+0.25px MAE %.3f w16 %.4f, +0.5px %.3f %.4f\n",
                    p.name, e0, w0, bdx, bdy, best, wb, gdx, gdy, eq, wq, eh, wh);
        // per-block least-squares shift over the mirror's bounding box
        int mx0 = int(kW), my0 = int(kH), mx1 = 0, my1 = 0;
        for (int y = 0; y < int(kH); ++y)
            for (int x = 0; x < int(kW); ++x)
                if (masked(r.mask, x, y)) {
                    mx0 = std::min(mx0, x), my0 = std::min(my0, y);
                    mx1 = std::max(mx1, x + 1), my1 = std::max(my1, y + 1);
                }
        std::string blocks;
        for (int by = 0; by < 3; ++by)
            for (int bx = 0; bx < 3; ++bx) {
                const int x0 = mx0 + (mx1 - mx0) * bx / 3, x1 = mx0 + (mx1 - mx0) * (bx + 1) / 3;
                const int y0 = my0 + (my1 - my0) * by / 3, y1 = my0 + (my1 - my0) * (by + 1) / 3;
                char b[64];
                gradient_shift(r.vcp_image, r.reference_image, r.mask, x0, y0, x1, y1, &gdx, &gdy, &gn);
                std::snprintf(b, sizeof b, " (%+.2f,%+.2f)#%zu", gdx, gdy, gn);
                blocks += b;
            }
        std::printf("[anatomy %s] block shifts 3x3:%s\n", p.name, blocks.c_str());
        // 3. where the pixels off by > 16 are: the mirror's border (<= 2 px), on an edge of
        //    the reference (3x3 range > 32), or elsewhere.
        size_t bad = 0, border = 0, edge = 0, flat = 0, total = 0;
        double sum_border = 0, sum_edge = 0, sum_flat = 0;
        Image err = r.vcp_image;
        for (int y = 0; y < int(kH); ++y)
            for (int x = 0; x < int(kW); ++x) {
                const uint32_t a = r.vcp_image.at(x, y), b = r.reference_image.at(x, y);
                const int d = std::max({std::abs(vcp::red(a) - vcp::red(b)), std::abs(vcp::green(a) - vcp::green(b)),
                                        std::abs(vcp::blue(a) - vcp::blue(b))});
                const double s = (std::abs(vcp::red(a) - vcp::red(b)) + std::abs(vcp::green(a) - vcp::green(b)) +
                                  std::abs(vcp::blue(a) - vcp::blue(b))) / 3.0;
                const uint32_t g = uint32_t(std::min(255, d * 8));
                err.argb[size_t(y) * kW + x] = masked(r.mask, x, y) ? 0xFF000000u | g << 16 | g << 8 | g : 0xFF000040u;
                if (!masked(r.mask, x, y)) continue;
                ++total;
                double lo = 255, hi = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int xx = std::max(0, std::min(int(kW) - 1, x + dx));
                        const int yy = std::max(0, std::min(int(kH) - 1, y + dy));
                        lo = std::min(lo, lum(r.reference_image.at(xx, yy)));
                        hi = std::max(hi, lum(r.reference_image.at(xx, yy)));
                    }
                const bool is_border = !interior(r.mask, x, y, 2), is_edge = hi - lo > 32;
                (is_border ? sum_border : is_edge ? sum_edge : sum_flat) += s;
                if (d <= 16) continue;
                ++bad;
                if (is_border) ++border;
                else if (is_edge) ++edge;
                else ++flat;
                err.argb[size_t(y) * kW + x] = is_border ? 0xFFFF0000u : is_edge ? 0xFFFFFF00u : 0xFF00FF00u;
            }
        std::printf("[anatomy %s] %zu px, %zu off by > 16: border %zu, reference edge %zu, elsewhere %zu; MAE share: "
                    "border %.3f, edge %.3f, flat %.3f (of %.3f)\n",
                    p.name, total, bad, border, edge, flat, sum_border / total, sum_edge / total, sum_flat / total,
                    r.d.mae);
        if (dir) {
            app->save_image(r.vcp_image, std::string(dir) + "/" + p.name + "_vcp.png");
            app->save_image(r.reference_image, std::string(dir) + "/" + p.name + "_ref.png");
            app->save_image(err, std::string(dir) + "/" + p.name + "_err.png");
            // a x4 crop of a 100 x 60 window at the mirror's centre-bottom: vcp | reference
            const int cw = 100, chh = 60, z = 4;
            const int cx0 = std::max(0, std::min(int(kW) - cw, (mx0 + mx1) / 2 - cw / 2));
            const int cy0 = std::max(0, std::min(int(kH) - chh, my1 - chh - 4));
            Image crop;
            crop.width = uint32_t(2 * cw * z + 4);
            crop.height = uint32_t(chh * z);
            crop.argb.assign(size_t(crop.width) * crop.height, 0xFFFF00FFu);
            for (int y = 0; y < chh * z; ++y)
                for (int x = 0; x < cw * z; ++x) {
                    crop.argb[size_t(y) * crop.width + x] = r.vcp_image.at(cx0 + x / z, cy0 + y / z);
                    crop.argb[size_t(y) * crop.width + cw * z + 4 + x] = r.reference_image.at(cx0 + x / z, cy0 + y / z);
                }
            app->save_image(crop, std::string(dir) + "/" + p.name + "_crop.png");
        }
    }
}
