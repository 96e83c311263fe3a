// The default VCP configuration (Frustum::screen: the reflected eye with the
// real camera's image plane reflected, cropped to the mirror's pixels, one
// texel per pixel) against the reference method, per pixel, with no
// neighbourhood tolerance; the texel-for-pixel property itself (a texture of
// unique colours per texel); and the mutations each of them must catch.
// Skipped with the reason when there is no device that can draw.
#include "app.h"
#include "app_cache.h"
#include "drawing_available.h"
#include "image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <tuple>

using vcp::FrameStats;
using vcp::Image;
using vcp::ImageDifference;
using vcp::MirrorApp;
using vcp::ViewSettings;

namespace {

using vcp_test::drawing_unavailable_reason;

enum class SceneKind { room, floor, tilted, room_with_box_in_the_mirror };

// The room with a small box pushed half-way through the mirror (centre on the
// mirror plane, inside the back wall's hole): its back half lies between the
// virtual camera and the mirror, where only the clip at the mirror plane keeps
// it out of the reflection; its front half is reflected.
vcp::Scene room_with_box_in_the_mirror()
{
    vcp::Scene s = vcp::default_scene();
    for (const vcp::Mesh &m : s.meshes)
        if (m.name == "red_box") {
            vcp::Mesh box = m;
            box.name = "box_through_the_mirror";
            const D3DXVECTOR3 from(0.9f, 0.4f, 3.3f), to(0.2f, 0.9f, 5.2f); // the red box's centre -> the mirror
            for (vcp::Vertex &v : box.vertices) v.position = (v.position - from) * 0.6f + to;
            s.meshes.push_back(box);
            break;
        }
    return s;
}

vcp::Scene make_scene(SceneKind k)
{
    switch (k) {
    case SceneKind::floor: return vcp::floor_mirror_scene();
    case SceneKind::tilted: return vcp::tilted_mirror_scene();
    case SceneKind::room_with_box_in_the_mirror: return room_with_box_in_the_mirror();
    default: return vcp::default_scene();
    }
}

MirrorApp *app_for(SceneKind kind, UINT w, UINT h, std::string *why)
{
    return vcp_test::cached_app("exactness", int(kind), w, h, [kind] { return make_scene(kind); }, why);
}

struct Pose {
    const char *name;
    SceneKind scene;
    D3DXVECTOR3 eye, at, up;
};

// The nine poses of test_render.cpp (Figure 11 and 12 views, elevated, close,
// far, grazing 80 degrees, a rolled camera, a tilted mirror, a floor mirror).
std::vector<Pose> poses()
{
    const D3DXVECTOR3 centre(0, 1.25f, 5.2f), up(0, 1, 0);
    const float r80 = 0.8f;
    return {
        {"figure11", SceneKind::room, D3DXVECTOR3(0.8f, 1.7f, -2.5f), D3DXVECTOR3(0, 1.2f, 5), up},
        {"figure12_floor", SceneKind::room, D3DXVECTOR3(-1.0f, 1.2f, 1.0f), D3DXVECTOR3(0.2f, 0.6f, 5), up},
        {"elevated", SceneKind::room, D3DXVECTOR3(0.5f, 2.9f, -1), D3DXVECTOR3(0, 0.8f, 5), up},
        {"close", SceneKind::room, D3DXVECTOR3(0.3f, 1.3f, 4.2f), D3DXVECTOR3(0, 1.2f, 5.2f), up},
        {"far", SceneKind::room, D3DXVECTOR3(-0.5f, 1.6f, -4.8f), D3DXVECTOR3(0, 1.2f, 5), up},
        {"grazing80", SceneKind::room, D3DXVECTOR3(r80 * 5.67f, 1.5f, 5.2f - r80), centre, up},
        {"rolled25", SceneKind::room, D3DXVECTOR3(0.8f, 1.7f, -2.5f), D3DXVECTOR3(0, 1.2f, 5),
         D3DXVECTOR3(std::sin(0.436f), std::cos(0.436f), 0)},
        {"tilted_mirror", SceneKind::tilted, D3DXVECTOR3(-1.0f, 1.6f, -1.5f), D3DXVECTOR3(2.6f, 1.0f, 2.6f), up},
        {"floor_mirror", SceneKind::floor, D3DXVECTOR3(0.6f, 1.7f, -2.2f), D3DXVECTOR3(0, 0.3f, 2.2f), up},
    };
}

ViewSettings view_of(const Pose &p, UINT w, UINT h)
{
    ViewSettings v; // the defaults: Frustum::screen, point sampling, culling on
    v.eye = p.eye;
    v.at = p.at;
    v.up = p.up;
    v.fov_y_deg = make_scene(p.scene).fov_y_deg;
    v.width = w;
    v.height = h;
    return v;
}

struct Result {
    ImageDifference d;
    FrameStats vcp, reference;
};

bool compare_with_reference(MirrorApp *app, ViewSettings v, Result *r)
{
    Image vcp_image, ref_image, mask;
    ViewSettings rv = v;
    rv.method = vcp::Method::reference;
    rv.hooks = vcp::TestHooks{};
    v.method = vcp::Method::vcp;
    if (!app->render_view(rv, &r->reference) || !app->read_back_buffer(&ref_image)) return false;
    if (!app->render_view(v, &r->vcp) || !app->read_back_buffer(&vcp_image)) return false;
    if (!app->render_mirror_mask(v, &mask)) return false;
    r->d = vcp::compare_images(vcp_image, ref_image, mask);
    return true;
}

// The bound, per pixel: MAE <= 0.25/255 and >= 99.9 % of the mirror's pixels
// within 16/255 (max channel difference).
bool exact(const ImageDifference &d) { return d.pixels > 0 && d.mae <= 0.25 && d.within16 >= 0.999; }

std::string describe(const char *name, UINT w, UINT h, const Result &r)
{
    char b[300];
    std::snprintf(b, sizeof b,
                  "%-15s %4ux%-4u mirror %6zu px, texture %4ux%-4u, %2u draws: MAE %.4f/255, within 16/255 %.5f, "
                  "max %3d",
                  name, w, h, r.d.pixels, r.vcp.texture_size, r.vcp.texture_height, r.vcp.reflection_draw_calls,
                  r.d.mae, r.d.within16, r.d.max_difference);
    return b;
}

void check_resolution(UINT w, UINT h, bool all_poses)
{
    int checked = 0;
    for (const Pose &p : poses()) {
        if (!all_poses && std::string(p.name) != "figure11" && std::string(p.name) != "close" &&
            std::string(p.name) != "grazing80" && std::string(p.name) != "floor_mirror")
            continue;
        std::string why;
        MirrorApp *app = app_for(p.scene, w, h, &why);
        if (!app) GTEST_SKIP() << why;
        Result r;
        ASSERT_TRUE(compare_with_reference(app, view_of(p, w, h), &r)) << p.name << ": " << app->error();
        std::printf("[exact] %s\n", describe(p.name, w, h, r).c_str());
        EXPECT_EQ(r.vcp.mirror.compare(0, 2, "ok"), 0) << p.name << ": " << r.vcp.mirror;
        // one texel per pixel: the texture is the mirror's screen rectangle, never larger than the screen
        EXPECT_LE(r.vcp.texture_size, w);
        EXPECT_LE(r.vcp.texture_height, h);
        EXPECT_GT(r.d.pixels, 500u) << p.name;
        EXPECT_TRUE(exact(r.d)) << describe(p.name, w, h, r);
        ++checked;
    }
    EXPECT_GE(checked, all_poses ? 9 : 4);
}

// ---- the texel-for-pixel property ----

// Unique colour of texel (i, j): 24 bits, i in the low 12 (the rectangle is at
// most 4096 wide), j above.
uint32_t unique_colour(UINT i, UINT j) { return 0xFF000000u | ((j & 0xFFFu) << 12) | (i & 0xFFFu); }
// The gradient texture: R = 4 i + 2, G = 4 j + 2 (mod 256), B = 128: a
// bilinear sample at texel position (i + di, j + dj) reads R = 4 (i + di) + 2.
uint32_t gradient_colour(UINT i, UINT j)
{
    return 0xFF000000u | (((4 * i + 2) & 0xFFu) << 16) | (((4 * j + 2) & 0xFFu) << 8) | 0x80u;
}

IDirect3DTexture8 *make_texture(IDirect3DDevice8 *device, UINT w, UINT h, uint32_t (*colour)(UINT, UINT))
{
    IDirect3DTexture8 *t = nullptr;
    if (FAILED(device->CreateTexture(w, h, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &t))) return nullptr;
    D3DLOCKED_RECT lr;
    if (FAILED(t->LockRect(0, &lr, nullptr, 0))) {
        t->Release();
        return nullptr;
    }
    for (UINT y = 0; y < h; ++y) {
        uint32_t *row = reinterpret_cast<uint32_t *>(static_cast<BYTE *>(lr.pBits) + size_t(y) * lr.Pitch);
        for (UINT x = 0; x < w; ++x) row[x] = colour(x, y);
    }
    t->UnlockRect(0);
    return t;
}

struct TexelCheck {
    size_t pixels = 0;        // mirror pixels checked (point)
    size_t wrong_texel = 0;   // point sampling: not the texel (x - x0, y - y0)
    size_t centred = 0;       // bilinear: pixels checked away from the gradient's wrap
    size_t off_centre = 0;    // bilinear: sampled more than 1/4 texel from the texel's centre
};

int channel_distance(int a, int b) // modulo 256
{
    const int d = std::abs(a - b) & 0xFF;
    return std::min(d, 256 - d);
}

// Every mirror pixel (x, y) must show texel (x - x0, y - y0) with point
// sampling (unique colours), and with bilinear filtering of the gradient it
// must read that texel's own value within 1/4 texel (|R - (4 i + 2)| <= 1):
// it samples at the texel's centre, not at an edge where point sampling
// would pick a neighbour on any rounding.
bool check_texels(MirrorApp *app, ViewSettings v, TexelCheck *out, std::string *error)
{
    FrameStats st;
    if (!app->render_view(v, &st)) return *error = app->error(), false;
    const vcp::MirrorCamera cam = app->mirror_camera();
    if (cam.status != vcp::MirrorStatus::ok) return *error = "mirror camera: " + cam.message, false;
    const UINT w = cam.rect.width(), h = cam.rect.height();
    Image mask, point, linear;
    if (!app->render_mirror_mask(v, &mask)) return *error = app->error(), false;
    IDirect3DTexture8 *unique = make_texture(app->device(), w, h, unique_colour);
    IDirect3DTexture8 *gradient = make_texture(app->device(), w, h, gradient_colour);
    bool ok = unique && gradient;
    ViewSettings vb = v;
    vb.reflection_bilinear = true;
    ok = ok && app->render_view_with_texture(v, unique, &st) && app->read_back_buffer(&point);
    ok = ok && app->render_view_with_texture(vb, gradient, &st) && app->read_back_buffer(&linear);
    if (unique) unique->Release();
    if (gradient) gradient->Release();
    if (!ok) return *error = "textured frames: " + app->error(), false;
    for (UINT y = 0; y < mask.height; ++y)
        for (UINT x = 0; x < mask.width; ++x) {
            if (!(mask.at(x, y) & 0xFFFFFF)) continue;
            const int i = int(x) - cam.rect.x0, j = int(y) - cam.rect.y0;
            ++out->pixels;
            if (i < 0 || j < 0 || i >= int(w) || j >= int(h) || point.at(x, y) != unique_colour(UINT(i), UINT(j))) {
                ++out->wrong_texel;
                continue;
            }
            if (i % 64 == 0 || i % 64 == 63 || j % 64 == 0 || j % 64 == 63) continue; // next to the wrap
            ++out->centred;
            const uint32_t c = linear.at(x, y), e = gradient_colour(UINT(i), UINT(j));
            if (channel_distance(int(vcp::red(c)), int(vcp::red(e))) > 1 ||
                channel_distance(int(vcp::green(c)), int(vcp::green(e))) > 1)
                ++out->off_centre;
        }
    return true;
}

const char *const kTexelPoses[] = {"figure11", "grazing80", "rolled25", "tilted_mirror", "floor_mirror"};

} // namespace

// Per pixel, inside the mirror: the default against the reference at the nine
// poses, MAE <= 0.25/255 and >= 99.9 % within 16/255, at 320x240, 640x480 and
// 1024x768 (all three take ~3 s together on llvmpipe). Mutations caught (MutationsEachFailOneTest): the crop
// rectangle one pixel off, the missing clip plane; also, measured while
// writing it: the fitted frustum's default (--rt-size auto) misses it at
// every pose (MAE 0.4-1.4).
TEST(VcpMirrorExactness, DefaultMatchesTheReferencePerPixelAt640x480) { check_resolution(640, 480, true); }
TEST(VcpMirrorExactness, DefaultMatchesTheReferencePerPixelAt320x240) { check_resolution(320, 240, true); }
TEST(VcpMirrorExactness, DefaultMatchesTheReferencePerPixelAt1024x768) { check_resolution(1024, 768, true); }

// The box pushed through the mirror: its back half lies between the virtual
// camera and the mirror. The default still matches the reference (the clip
// plane removes that half); without the clip plane it does not (below).
TEST(VcpMirrorExactness, GeometryBehindTheMirrorIsClipped)
{
    std::string why;
    MirrorApp *app = app_for(SceneKind::room_with_box_in_the_mirror, 640, 480, &why);
    if (!app) GTEST_SKIP() << why;
    Pose p = poses()[0];
    p.scene = SceneKind::room_with_box_in_the_mirror;
    Result r;
    ASSERT_TRUE(compare_with_reference(app, view_of(p, 640, 480), &r)) << app->error();
    std::printf("[exact box through the mirror] %s\n", describe(p.name, 640, 480, r).c_str());
    EXPECT_TRUE(exact(r.d)) << describe(p.name, 640, 480, r);
}

// Every mirror pixel samples the texel whose centre it covers (point
// sampling of unique colours: the texel (x - x0, y - y0); bilinear filtering
// of a gradient: within 1/4 texel of its centre), at five poses.
TEST(VcpMirrorExactness, EveryMirrorPixelSamplesTheTexelWhoseCentreItCovers)
{
    for (const char *name : kTexelPoses) {
        for (const Pose &p : poses()) {
            if (name != std::string(p.name)) continue;
            std::string why, error;
            MirrorApp *app = app_for(p.scene, 640, 480, &why);
            if (!app) GTEST_SKIP() << why;
            TexelCheck c;
            ASSERT_TRUE(check_texels(app, view_of(p, 640, 480), &c, &error)) << p.name << ": " << error;
            std::printf("[texel] %-14s %zu mirror px: %zu on the wrong texel; %zu of %zu sampled off-centre\n",
                        p.name, c.pixels, c.wrong_texel, c.off_centre, c.centred);
            EXPECT_GT(c.pixels, 1000u) << p.name;
            EXPECT_GT(c.centred, c.pixels / 2) << p.name;
            EXPECT_EQ(c.wrong_texel, 0u) << p.name;
            EXPECT_EQ(c.off_centre, 0u) << p.name;
        }
    }
}

// Mutations (TestHooks, parameters of the code): each makes one of the tests
// above fail.
// - half a texel: the texture transform without D3D8's half-texel bias
//   samples every pixel at its texel's edge (the bilinear check);
// - a one-pixel crop error: the texture mapped through a crop rectangle one
//   pixel off in x (the unique-colour check, and the per-pixel bound);
// - no clip plane: the reflection pass draws the box's back half, between
//   the virtual camera and the mirror (the per-pixel bound).
TEST(VcpMirrorExactness, MutationsEachFailOneTest)
{
    std::string why, error;
    const Pose p = poses()[0]; // figure11
    MirrorApp *app = app_for(p.scene, 640, 480, &why);
    if (!app) GTEST_SKIP() << why;
    {
        ViewSettings v = view_of(p, 640, 480);
        v.hooks.no_texel_bias = true;
        TexelCheck c;
        ASSERT_TRUE(check_texels(app, v, &c, &error)) << error;
        std::printf("[mutation half texel] %zu on the wrong texel, %zu of %zu sampled off-centre\n", c.wrong_texel,
                    c.off_centre, c.centred);
        EXPECT_GT(c.off_centre + c.wrong_texel, c.pixels / 2) << "half a texel off should be caught";
    }
    {
        ViewSettings v = view_of(p, 640, 480);
        v.hooks.setup.crop_error_px = 1;
        TexelCheck c;
        ASSERT_TRUE(check_texels(app, v, &c, &error)) << error;
        std::printf("[mutation crop one pixel off] %zu of %zu on the wrong texel\n", c.wrong_texel, c.pixels);
        EXPECT_GT(c.wrong_texel, c.pixels / 2);
        Result r;
        ASSERT_TRUE(compare_with_reference(app, v, &r)) << app->error();
        std::printf("[mutation crop one pixel off] %s\n", describe(p.name, 640, 480, r).c_str());
        EXPECT_FALSE(exact(r.d));
    }
    {
        MirrorApp *box = app_for(SceneKind::room_with_box_in_the_mirror, 640, 480, &why);
        ASSERT_TRUE(box) << why;
        Pose q = p;
        q.scene = SceneKind::room_with_box_in_the_mirror;
        ViewSettings v = view_of(q, 640, 480);
        v.hooks.setup.no_clip_plane = true;
        Result r;
        ASSERT_TRUE(compare_with_reference(box, v, &r)) << box->error();
        std::printf("[mutation no clip plane] %s\n", describe(q.name, 640, 480, r).c_str());
        EXPECT_FALSE(exact(r.d));
    }
}

// Reflection-pass culling keeps the default's pixels (bit for bit) and cuts
// its draw calls; the reference method culls the same way (equal draw
// counts). Mutation caught: culling that drops a visible mesh changes pixels.
TEST(VcpMirrorExactness, CullingKeepsTheDefaultsPixelsAndMatchesTheReferences)
{
    for (const Pose &p : poses()) {
        std::string why;
        MirrorApp *app = app_for(p.scene, 640, 480, &why);
        if (!app) GTEST_SKIP() << why;
        ViewSettings on = view_of(p, 640, 480), off = on, ref = on;
        off.reflection_culling = false;
        ref.method = vcp::Method::reference;
        Image a, b;
        FrameStats sa, sb, sr;
        ASSERT_TRUE(app->render_view(on, &sa) && app->read_back_buffer(&a)) << app->error();
        ASSERT_TRUE(app->render_view(off, &sb) && app->read_back_buffer(&b)) << app->error();
        ASSERT_TRUE(app->render_view(ref, &sr)) << app->error();
        size_t differ = 0;
        for (size_t i = 0; i < a.argb.size(); ++i) differ += a.argb[i] != b.argb[i];
        std::printf("[culling] %-14s draws %u (off: %u), reference %u (its passes draw the mirror twice more)\n",
                    p.name, sa.reflection_draw_calls, sb.reflection_draw_calls, sr.reflection_draw_calls);
        EXPECT_EQ(differ, 0u) << p.name;
        EXPECT_LE(sa.reflection_draw_calls, sb.reflection_draw_calls) << p.name;
        EXPECT_EQ(sr.reflection_draw_calls, sa.reflection_draw_calls + 2) << p.name;
    }
}

// One orchestration: the frame's steps 2-10 are compute_mirror_camera of
// mirror_setup_input(scene, view), bit for bit (screen and fitted, with a
// variation too). Mutation caught: a renderer that computes or adjusts the
// camera on its own (the inline steps it used to have).
TEST(VcpMirrorExactness, TheRendererRunsComputeMirrorCamera)
{
    std::string why;
    MirrorApp *app = app_for(SceneKind::room, 640, 480, &why);
    if (!app) GTEST_SKIP() << why;
    for (int k = 0; k < 3; ++k) {
        ViewSettings v = view_of(poses()[6], 640, 480); // rolled25
        if (k > 0) v.frustum = vcp::Frustum::fitted;
        if (k == 2) v.hooks.setup.shift_projection_centre = 0.1;
        ASSERT_TRUE(app->render_view(v, nullptr)) << app->error();
        const vcp::MirrorCamera &a = app->mirror_camera();
        const vcp::MirrorCamera b = vcp::compute_mirror_camera(vcp::mirror_setup_input(app->scene(), v));
        ASSERT_EQ(a.status, vcp::MirrorStatus::ok);
        EXPECT_EQ(a.frustum, v.frustum);
        EXPECT_EQ(std::memcmp(&a.view, &b.view, sizeof a.view), 0) << k;
        EXPECT_EQ(std::memcmp(&a.projection, &b.projection, sizeof a.projection), 0) << k;
        EXPECT_EQ(std::memcmp(&a.draw_view, &b.draw_view, sizeof a.view), 0) << k;
        EXPECT_EQ(std::memcmp(&a.draw_projection, &b.draw_projection, sizeof a.projection), 0) << k;
        EXPECT_EQ(k == 2, std::memcmp(&a.draw_projection, &a.projection, sizeof a.projection) != 0) << k;
    }
}
