// vcp_mirror's reflection-pass knobs (the trade-off sweep's): culling,
// depth format / reversed-Z, multisampling of the reflection target, the
// frame without a mirror, and their command-line flags. On the real device;
// skipped with the reason when it cannot draw.
#include "app.h"
#include "app_cache.h"
#include "drawing_available.h"
#include "image.h"
#include "options.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <tuple>

using vcp::DepthFormat;
using vcp::FrameStats;
using vcp::Image;
using vcp::ImageDifference;
using vcp::MirrorApp;
using vcp::ViewSettings;

namespace {

using vcp_test::drawing_unavailable_reason;

const UINT kW = 640, kH = 480; // the VCP-vs-reference bounds of test_render.cpp hold at this size
const uint32_t kClear = 0xFF101018u; // app.cpp's kClearColor (16, 16, 24)

enum class SceneKind { room, floor, tilted, room_with_box_behind };

// The room with a copy of the red box 4 m behind the mirror (outside the
// room, behind the back wall): an object that the reflection pass never shows.
vcp::Scene room_with_box_behind()
{
    vcp::Scene s = vcp::default_scene();
    for (const vcp::Mesh &m : s.meshes)
        if (m.name == "red_box") {
            vcp::Mesh behind = m;
            behind.name = "red_box_behind_the_mirror";
            for (vcp::Vertex &v : behind.vertices) v.position.z += 4.0f;
            s.meshes.push_back(behind);
            break;
        }
    return s;
}

vcp::Scene make_scene(SceneKind k)
{
    switch (k) {
    case SceneKind::floor: return vcp::floor_mirror_scene();
    case SceneKind::tilted: return vcp::tilted_mirror_scene();
    case SceneKind::room_with_box_behind: return room_with_box_behind();
    default: return vcp::default_scene();
    }
}


MirrorApp *app_for(SceneKind kind, std::string *why)
{
    return vcp_test::cached_app("knobs", int(kind), kW, kH, [kind] { return make_scene(kind); }, why);
}

ViewSettings view(SceneKind kind, D3DXVECTOR3 eye, D3DXVECTOR3 at)
{
    ViewSettings v;
    v.eye = eye;
    v.at = at;
    v.fov_y_deg = make_scene(kind).fov_y_deg;
    v.width = kW;
    v.height = kH;
    v.frustum = vcp::Frustum::fitted; // the knobs as measured on the article's frustum (docs/tradeoff.md)
    return v;
}

struct Pose {
    const char *name;
    SceneKind scene;
    ViewSettings v;
};

std::vector<Pose> poses()
{
    const D3DXVECTOR3 centre(0, 1.25f, 5.2f);
    return {
        {"figure11", SceneKind::room, view(SceneKind::room, D3DXVECTOR3(0.8f, 1.7f, -2.5f), D3DXVECTOR3(0, 1.2f, 5))},
        {"elevated", SceneKind::room, view(SceneKind::room, D3DXVECTOR3(0.5f, 2.9f, -1), D3DXVECTOR3(0, 0.8f, 5))},
        {"close", SceneKind::room, view(SceneKind::room, D3DXVECTOR3(0.3f, 1.3f, 4.2f), centre)},
        {"grazing80", SceneKind::room, view(SceneKind::room, D3DXVECTOR3(0.8f * 5.67f, 1.5f, 5.2f - 0.8f), centre)},
        {"far_left", SceneKind::room, view(SceneKind::room, D3DXVECTOR3(-3.5f, 1.6f, -4.2f), centre)},
        {"box_behind", SceneKind::room_with_box_behind,
         view(SceneKind::room_with_box_behind, D3DXVECTOR3(0.8f, 1.7f, -2.5f), D3DXVECTOR3(0, 1.2f, 5))},
        {"tilted_mirror", SceneKind::tilted,
         view(SceneKind::tilted, D3DXVECTOR3(-1.0f, 1.6f, -1.5f), D3DXVECTOR3(2.6f, 1.0f, 2.6f))},
        {"floor_mirror", SceneKind::floor,
         view(SceneKind::floor, D3DXVECTOR3(0.6f, 1.7f, -2.2f), D3DXVECTOR3(0, 0.3f, 2.2f))},
    };
}

bool render(MirrorApp *app, const ViewSettings &v, Image *img, FrameStats *st)
{
    return app->render_view(v, st) && app->read_back_buffer(img);
}

size_t differing_pixels(const Image &a, const Image &b)
{
    size_t n = 0;
    for (size_t i = 0; i < a.argb.size(); ++i) n += a.argb[i] != b.argb[i];
    return n;
}

// test_render.cpp's VCP-vs-reference bound (docs/sample.md): with a one-pixel
// tolerance MAE <= 2/255 and >= 97.5 % within 16/255; per pixel MAE <= 3.5/255
// and >= 90 % within 16/255.
bool within_reference_bound(const ImageDifference &d, const ImageDifference &nb)
{
    return nb.pixels > 0 && nb.mae <= 2.0 && nb.within16 >= 0.975 && d.mae <= 3.5 && d.within16 >= 0.90;
}

} // namespace

// Culling is conservative: the same pixels with and without it, and fewer
// draw calls when meshes lie behind the mirror or outside its frustum.
// Mutation caught: culling against the wrong side of the plane
// (TestHooks::cull_wrong_side) drops the visible objects - pixels differ.
TEST(VcpMirrorKnobs, CullingKeepsThePixelsAndCutsDrawCalls)
{
    int checked = 0, fewer = 0;
    for (const Pose &p : poses()) {
        std::string why;
        MirrorApp *app = app_for(p.scene, &why);
        if (!app) GTEST_SKIP() << why;
        ViewSettings on = p.v, off = p.v;
        on.reflection_culling = true;
        off.reflection_culling = false;
        Image a, b;
        FrameStats sa, sb;
        ASSERT_TRUE(render(app, on, &a, &sa)) << p.name << ": " << app->error();
        ASSERT_TRUE(render(app, off, &b, &sb)) << p.name << ": " << app->error();
        std::printf("[culling %s] reflection draws %u with culling, %u without (%u meshes), %zu pixels differ\n",
                    p.name, sa.reflection_draw_calls, sb.reflection_draw_calls, sb.scene_meshes,
                    differing_pixels(a, b));
        ASSERT_EQ(sa.mirror.compare(0, 2, "ok"), 0) << p.name << ": " << sa.mirror;
        EXPECT_EQ(differing_pixels(a, b), 0u) << p.name;
        EXPECT_EQ(sb.reflection_draw_calls, sb.scene_meshes) << p.name << ": without culling every mesh is drawn";
        EXPECT_LE(sa.reflection_draw_calls, sb.reflection_draw_calls) << p.name;
        EXPECT_GT(sa.reflection_draw_calls, 0u) << p.name;
        fewer += sa.reflection_draw_calls < sb.reflection_draw_calls;
        if (p.scene == SceneKind::room_with_box_behind) {
            // The extra box behind the mirror is one of the meshes culled.
            std::string why2;
            MirrorApp *room = app_for(SceneKind::room, &why2);
            ASSERT_TRUE(room) << why2;
            FrameStats sr;
            ASSERT_TRUE(room->render_view(on, &sr)) << room->error();
            EXPECT_EQ(sb.reflection_draw_calls, sr.scene_meshes + 1);
            EXPECT_EQ(sa.reflection_draw_calls, sr.reflection_draw_calls) << "the box behind the mirror is drawn";
        }
        ++checked;
    }
    EXPECT_EQ(checked, 8);
    EXPECT_GE(fewer, 4) << "culling should cut draw calls at most of these poses";

    // The mutation: keep what is behind the plane instead of what is in front.
    std::string why;
    MirrorApp *app = app_for(SceneKind::room, &why);
    ASSERT_TRUE(app) << why;
    ViewSettings v = poses()[0].v, wrong = v;
    wrong.hooks.cull_wrong_side = true;
    Image a, b;
    FrameStats sa, sb;
    ASSERT_TRUE(render(app, v, &a, &sa));
    ASSERT_TRUE(render(app, wrong, &b, &sb));
    std::printf("[culling mutation wrong side] %u draws, %zu pixels differ\n", sb.reflection_draw_calls,
                differing_pixels(a, b));
    EXPECT_GT(differing_pixels(a, b), 500u) << "culling the wrong side must drop visible objects";
}

// Every depth format, and reversed-Z, keeps the reflection within the
// VCP-vs-reference bound. Mutation caught: reversed-Z drawn with
// D3DCMP_LESSEQUAL (TestHooks::reversed_z_lessequal) passes nothing against
// the depth cleared to 0 - the mirror shows the clear colour, the bound fails.
TEST(VcpMirrorKnobs, EveryDepthFormatStaysWithinTheReferenceBound)
{
    const DepthFormat formats[] = {DepthFormat::d16, DepthFormat::d24s8, DepthFormat::d32f,
                                   DepthFormat::d32f_reversed};
    for (const Pose &p : poses()) {
        const std::string name = p.name;
        if (name != "figure11" && name != "close" && name != "floor_mirror") continue;
        std::string why;
        MirrorApp *app = app_for(p.scene, &why);
        if (!app) GTEST_SKIP() << why;
        ViewSettings rv = p.v;
        rv.method = vcp::Method::reference;
        Image ref, mask;
        FrameStats st;
        ASSERT_TRUE(render(app, rv, &ref, &st)) << app->error();
        ASSERT_TRUE(app->render_mirror_mask(p.v, &mask)) << app->error();
        Image d24;
        for (DepthFormat f : formats) {
            ViewSettings v = p.v;
            v.reflection_depth = f;
            Image img;
            ASSERT_TRUE(render(app, v, &img, &st)) << name << " " << vcp::to_string(f) << ": " << app->error();
            const ImageDifference d = vcp::compare_images(img, ref, mask);
            const ImageDifference nb = vcp::compare_images_neighbourhood(img, ref, mask, 1);
            std::printf("[depth %s %s] per pixel MAE %.3f, within16 %.4f | 3x3 MAE %.3f, within16 %.4f\n",
                        name.c_str(), vcp::to_string(f), d.mae, d.within16, nb.mae, nb.within16);
            EXPECT_TRUE(within_reference_bound(d, nb)) << name << " " << vcp::to_string(f);
            if (f == DepthFormat::d24s8) d24 = img;
            if (f == DepthFormat::d32f_reversed) {
                const ImageDifference vs24 = vcp::compare_images(img, d24, mask);
                std::printf("[depth %s] d32f-reversed vs d24s8: MAE %.4f, max %d\n", name.c_str(), vs24.mae,
                            vs24.max_difference);
                EXPECT_LE(vs24.mae, 0.5) << name << ": reversed-Z draws the same reflection";
            }
        }
        if (name == "figure11") {
            ViewSettings v = p.v;
            v.reflection_depth = DepthFormat::d32f_reversed;
            v.hooks.reversed_z_lessequal = true;
            Image img;
            ASSERT_TRUE(render(app, v, &img, &st)) << app->error();
            const ImageDifference d = vcp::compare_images(img, ref, mask);
            const ImageDifference nb = vcp::compare_images_neighbourhood(img, ref, mask, 1);
            size_t clear = 0, pixels = 0;
            for (size_t i = 0; i < img.argb.size(); ++i)
                if (mask.argb[i] & 0xFFFFFFu) {
                    ++pixels;
                    clear += img.argb[i] == kClear;
                }
            std::printf("[depth mutation reversed-Z LESSEQUAL] 3x3 MAE %.3f, %.1f %% of the mirror clear colour\n",
                        nb.mae, 100.0 * double(clear) / double(pixels));
            EXPECT_FALSE(within_reference_bound(d, nb));
            EXPECT_GT(clear, pixels * 9 / 10) << "the reflection should be empty";
        }
    }
}

namespace {
// Which pixels changed between two frames: outside the mirror, inside it,
// and inside it where the first frame is flat (its 5x5 neighbourhood spans
// <= 24/255 in every channel, i.e. no edge nearby).
struct Change {
    size_t inside = 0, flat = 0, outside = 0;
};
Change changed_pixels(const Image &plain, const Image &other, const Image &mask)
{
    Change c;
    const int W = int(plain.width), H = int(plain.height);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t i = size_t(y) * size_t(W) + size_t(x);
            if (plain.argb[i] == other.argb[i]) continue;
            if (!(mask.argb[i] & 0xFFFFFFu)) {
                ++c.outside;
                continue;
            }
            ++c.inside;
            int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const int xx = std::min(W - 1, std::max(0, x + dx)), yy = std::min(H - 1, std::max(0, y + dy));
                    const uint32_t p = plain.at(uint32_t(xx), uint32_t(yy));
                    const int ch[3] = {vcp::red(p), vcp::green(p), vcp::blue(p)};
                    for (int k = 0; k < 3; ++k) {
                        lo[k] = std::min(lo[k], ch[k]);
                        hi[k] = std::max(hi[k], ch[k]);
                    }
                }
            const int range = std::max(hi[0] - lo[0], std::max(hi[1] - lo[1], hi[2] - lo[2]));
            c.flat += range <= 24;
        }
    return c;
}
} // namespace

// 4x multisampling of the reflection target runs, stays within the bound, and
// changes only pixels at edges: nothing outside the mirror, and inside it only
// where the unmultisampled picture has an edge nearby (at most 2 % of the
// changed pixels in flat areas). Mutations caught: multisampling not applied
// (nothing changes); a texture shifted as a whole - here half a texel, the
// TestHooks::no_texel_bias frame, standing in for a resolve into the wrong
// rectangle - changes flat areas too (checked below).
TEST(VcpMirrorKnobs, Msaa4xChangesEdgePixelsOnly)
{
    std::string why;
    MirrorApp *app = app_for(SceneKind::room, &why);
    if (!app) GTEST_SKIP() << why;
    ViewSettings v = poses()[0].v, m = v, shifted = v;
    m.reflection_multisample = D3DMULTISAMPLE_4_SAMPLES;
    shifted.hooks.no_texel_bias = true;
    Image plain, msaa, shift, ref, mask;
    FrameStats st;
    ASSERT_TRUE(render(app, v, &plain, &st)) << app->error();
    if (!app->render_view(m, &st)) {
        const std::string e = app->error();
        if (e.find("0x8876086A") != std::string::npos) GTEST_SKIP() << "the device cannot multisample: " << e;
        FAIL() << e;
    }
    ASSERT_TRUE(app->read_back_buffer(&msaa));
    ASSERT_TRUE(render(app, shifted, &shift, &st));
    ViewSettings rv = v;
    rv.method = vcp::Method::reference;
    ASSERT_TRUE(render(app, rv, &ref, &st));
    ASSERT_TRUE(app->render_mirror_mask(v, &mask));
    const Change c = changed_pixels(plain, msaa, mask), cs = changed_pixels(plain, shift, mask);
    const ImageDifference d = vcp::compare_images(msaa, ref, mask);
    const ImageDifference nb = vcp::compare_images_neighbourhood(msaa, ref, mask, 1);
    std::printf("[msaa 4x] %zu of %zu mirror pixels changed (%zu in flat areas), %zu outside; vs reference: MAE "
                "%.3f, 3x3 MAE %.3f\n",
                c.inside, vcp::mask_pixels(mask), c.flat, c.outside, d.mae, nb.mae);
    std::printf("[msaa mutation: texture shifted half a texel] %zu changed, %zu in flat areas\n", cs.inside, cs.flat);
    EXPECT_GT(c.inside, 20u) << "4x multisampling should change the reflection's edges";
    EXPECT_EQ(c.outside, 0u);
    EXPECT_LE(c.flat, c.inside / 50) << "pixels away from edges changed";
    EXPECT_GT(cs.flat, cs.inside / 50) << "the edge-only criterion should reject a shifted texture";
    EXPECT_TRUE(within_reference_bound(d, nb));
}

// The frame without a mirror: no reflection pass (no draw calls, no texture),
// the same pixels as the mirror frame everywhere outside the mirror, and
// where the mirror was, the hole it sits in (the clear colour). Mutation
// caught: drawing the mirror polygon or its reflection in the no-mirror frame
// leaves mirror pixels that are not the clear colour.
TEST(VcpMirrorKnobs, NoMirrorFrameIsTheSceneWithoutTheMirror)
{
    std::string why;
    MirrorApp *app = app_for(SceneKind::room, &why);
    if (!app) GTEST_SKIP() << why;
    for (const Pose &p : poses()) {
        if (p.scene != SceneKind::room) continue;
        ViewSettings v = p.v, none = p.v;
        none.draw_mirror = false;
        Image with, without, mask;
        FrameStats sw, sn;
        ASSERT_TRUE(render(app, v, &with, &sw)) << app->error();
        ASSERT_TRUE(render(app, none, &without, &sn)) << app->error();
        ASSERT_TRUE(app->render_mirror_mask(v, &mask));
        size_t outside_diff = 0, inside = 0, inside_clear = 0;
        for (size_t i = 0; i < with.argb.size(); ++i) {
            if (mask.argb[i] & 0xFFFFFFu) {
                ++inside;
                inside_clear += without.argb[i] == kClear;
            } else {
                outside_diff += with.argb[i] != without.argb[i];
            }
        }
        std::printf("[no mirror %s] %zu of %zu mirror pixels clear colour, %zu other pixels differ, %u draws\n",
                    p.name, inside_clear, inside, outside_diff, sn.reflection_draw_calls);
        EXPECT_EQ(sn.texture_size, 0u) << p.name;
        EXPECT_EQ(sn.reflection_draw_calls, 0u) << p.name;
        EXPECT_EQ(sn.mirror, "no mirror (scene only)");
        EXPECT_GT(inside, 1000u) << p.name;
        EXPECT_EQ(inside_clear, inside) << p.name << ": the mirror's pixels should show the hole";
        EXPECT_EQ(outside_diff, 0u) << p.name << ": the scene outside the mirror should be the same";
    }
}

// The knobs' flags parse to the settings, and bad values are refused with a
// reason naming the flag (the CLI test checks exit 2 + usage).
TEST(VcpMirrorKnobs, FlagsParse)
{
    vcp::Options o;
    std::string error;
    ASSERT_TRUE(vcp::parse_options({"--reflection-culling", "off", "--reflection-msaa", "4x", "--reflection-depth",
                                    "d32f-reversed", "--no-mirror"},
                                   &o, &error))
        << error;
    EXPECT_FALSE(o.view.reflection_culling);
    EXPECT_EQ(o.view.reflection_multisample, D3DMULTISAMPLE_4_SAMPLES);
    EXPECT_EQ(o.view.reflection_depth, DepthFormat::d32f_reversed);
    EXPECT_FALSE(o.view.draw_mirror);
    vcp::Options d;
    ASSERT_TRUE(vcp::parse_options({}, &d, &error));
    EXPECT_TRUE(d.view.reflection_culling);
    EXPECT_EQ(d.view.reflection_multisample, D3DMULTISAMPLE_NONE);
    EXPECT_TRUE(d.view.draw_mirror);
    for (const char *f : {"d16", "d24s8", "d32f"}) {
        vcp::Options k;
        ASSERT_TRUE(vcp::parse_options({"--reflection-depth", f}, &k, &error)) << f;
        EXPECT_STREQ(vcp::to_string(k.view.reflection_depth), f);
    }
    const std::vector<std::vector<std::string>> bad = {
        {"--reflection-culling", "yes"}, {"--reflection-culling"},       {"--reflection-msaa", "4"},
        {"--reflection-msaa", "3x"},     {"--reflection-depth", "d24"},  {"--reflection-depth", "D16"},
        {"--no-mirror", "--metrics"},    {"--no-mirror", "--compare", "c.png"}};
    for (const auto &args : bad) {
        vcp::Options k;
        std::string e;
        EXPECT_FALSE(vcp::parse_options(args, &k, &e)) << args[0];
        EXPECT_NE(e.find(args[0] == "--no-mirror" ? "--no-mirror" : args[0]), std::string::npos) << e;
    }
}
