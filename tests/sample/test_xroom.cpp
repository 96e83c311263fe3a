// The default room from room.x against the room from room.obj, rendered on the
// real device at the room's test poses (those of test_render.cpp), both
// methods: every pixel the same (the loaders give the same floats, see
// test_scene_x.cpp; the same floats draw the same picture). A dropped frame
// transform in the .x must fail the same comparison. Skipped with the reason
// when the device cannot draw.
#include "app.h"
#include "drawing_available.h"
#include "image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace {

const std::string kDir = VCP_ROOM_DATA_DIR;
const UINT kW = 320, kH = 240;

std::string slurp(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

struct Pose {
    const char *name;
    D3DXVECTOR3 eye, at, up;
};
// test_render.cpp's room poses.
const Pose kPoses[] = {
    {"figure11", {0.8f, 1.7f, -2.5f}, {0, 1.2f, 5}, {0, 1, 0}},
    {"figure12_floor", {-1.0f, 1.2f, 1.0f}, {0.2f, 0.6f, 5}, {0, 1, 0}},
    {"elevated", {0.5f, 2.9f, -1}, {0, 0.8f, 5}, {0, 1, 0}},
    {"close", {0.3f, 1.3f, 4.2f}, {0, 1.2f, 5.2f}, {0, 1, 0}},
    {"far", {-0.5f, 1.6f, -4.8f}, {0, 1.2f, 5}, {0, 1, 0}},
    {"grazing80", {0.8f * 5.67f, 1.5f, 5.2f - 0.8f}, {0, 1.25f, 5.2f}, {0, 1, 0}},
    {"rolled25", {0.8f, 1.7f, -2.5f}, {0, 1.2f, 5}, {std::sin(0.436f), std::cos(0.436f), 0}},
};

std::unique_ptr<vcp::MirrorApp> app_of(const vcp::SceneLoad &load)
{
    EXPECT_TRUE(load.ok) << load.error;
    if (!load.ok) return nullptr;
    std::unique_ptr<vcp::MirrorApp> app(new vcp::MirrorApp(load.scene));
    if (!app->create("", kW, kH)) {
        ADD_FAILURE() << "MirrorApp::create: " << app->error();
        return nullptr;
    }
    return app;
}

bool render(vcp::MirrorApp *app, const Pose &p, vcp::Method method, vcp::Image *out)
{
    vcp::ViewSettings v;
    v.eye = p.eye;
    v.at = p.at;
    v.up = p.up;
    v.width = kW;
    v.height = kH;
    v.method = method;
    vcp::FrameStats stats;
    return app->render_view(v, &stats) && app->read_back_buffer(out);
}

size_t differing_pixels(const vcp::Image &a, const vcp::Image &b)
{
    if (a.width != b.width || a.height != b.height) return size_t(-1);
    size_t n = 0;
    for (size_t i = 0; i < a.argb.size(); ++i) n += (a.argb[i] & 0xFFFFFF) != (b.argb[i] & 0xFFFFFF);
    return n;
}

#define SKIP_WITHOUT_DRAWING()                                                                                         \
    do {                                                                                                               \
        const std::string why = vcp_test::drawing_unavailable_reason();                                              \
        if (!why.empty()) GTEST_SKIP() << why;                                                                         \
    } while (0)

// Bound: 0 differing pixels at every pose, VCP and the reference method.
TEST(XRoom, RoomFromXRendersAsRoomFromObj)
{
    SKIP_WITHOUT_DRAWING();
    std::unique_ptr<vcp::MirrorApp> obj = app_of(vcp::load_obj_scene(kDir + "/room.obj"));
    std::unique_ptr<vcp::MirrorApp> x = app_of(vcp::load_x_scene(kDir + "/room.x"));
    ASSERT_TRUE(obj && x);
    for (const Pose &p : kPoses)
        for (vcp::Method m : {vcp::Method::vcp, vcp::Method::reference}) {
            vcp::Image a, b;
            ASSERT_TRUE(render(obj.get(), p, m, &a)) << obj->error();
            ASSERT_TRUE(render(x.get(), p, m, &b)) << x->error();
            const size_t d = differing_pixels(a, b);
            std::printf("[xroom] %-15s %-9s: %zu of %u pixels differ\n", p.name,
                        m == vcp::Method::vcp ? "vcp" : "reference", d, kW * kH);
            EXPECT_EQ(d, 0u) << p.name;
        }
}

// The mutation the render comparison catches (checked): the .x with the
// room's FrameTransformMatrix (scale 2) dropped, or one object's quarter turn
// (the red box, k = 7 % 4 = 3) dropped: most of the picture, or the box, moves.
TEST(XRoom, ADroppedFrameTransformFailsTheComparison)
{
    SKIP_WITHOUT_DRAWING();
    const std::string text = slurp(kDir + "/room.x");
    const std::string identity = "1.000000,0.000000,0.000000,0.000000,0.000000,1.000000,0.000000,0.000000,0.000000,0.000000,1.000000,0.000000,0.000000,0.000000,0.000000,1.000000;;";
    struct Mutation {
        const char *what, *from;
        size_t at_least;
    } const mutations[] = {
        {"room scale", "2.000000,0.000000,0.000000,0.000000,0.000000,2.000000,0.000000,0.000000,0.000000,0.000000,2.000000,0.000000,0.000000,0.000000,0.000000,1.000000;;", kW * kH / 4},
        {"red box turn", "Frame red_box {\n  FrameTransformMatrix {\n   0.000000,0.000000,1.000000,0.000000,0.000000,1.000000,0.000000,0.000000,-1.000000,0.000000,0.000000,0.000000,0.000000,0.000000,0.000000,1.000000;;", 100},
    };
    std::unique_ptr<vcp::MirrorApp> obj = app_of(vcp::load_obj_scene(kDir + "/room.obj"));
    ASSERT_TRUE(obj);
    vcp::Image a;
    ASSERT_TRUE(render(obj.get(), kPoses[0], vcp::Method::vcp, &a)) << obj->error();
    for (const Mutation &m : mutations) {
        std::string t = text;
        const size_t at = t.find(m.from);
        ASSERT_NE(at, std::string::npos) << m.what;
        std::string to = m.from;
        to.replace(to.size() - std::string(identity).size(), identity.size(), identity);
        t.replace(at, std::string(m.from).size(), to);
        std::unique_ptr<vcp::MirrorApp> x = app_of(vcp::load_x_scene_text(kDir + "/room.x", t));
        ASSERT_TRUE(x);
        vcp::Image b;
        ASSERT_TRUE(render(x.get(), kPoses[0], vcp::Method::vcp, &b)) << x->error();
        const size_t d = differing_pixels(a, b);
        std::printf("[xroom] mutation %-12s: %zu pixels differ\n", m.what, d);
        EXPECT_GE(d, m.at_least) << m.what;
    }
}

} // namespace
