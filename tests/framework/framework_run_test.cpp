// framework_run_test.cpp - sdk_style_app (an SDK-style program built unchanged)
// run with the framework's flags, on OSMesa and EGL: frames written and their
// pixels, the m_fTime sequence, flags kept out of lpCmdLine, ConfirmDevice,
// missing media, failures leaving no frame files, CD3DFont glyph coverage.
#include "framework_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace fwtest;

namespace {

class FrameworkRun : public ::testing::TestWithParam<const char *>
{
protected:
    TempDir tmp;
    std::string log() const { return tmp.path + "/log.txt"; }
    std::string out() const { return tmp.path + "/frames"; }
    std::string frame(int i) const
    {
        char b[32];
        std::snprintf(b, sizeof b, "/frame_%04d.png", i);
        return out() + b;
    }

    // Runs the app on this backend; skips the test when the backend gives no device.
    RunResult run(std::vector<std::string> args, const std::string &env = "")
    {
        args.insert(args.begin(), {"--backend", GetParam()});
        RunResult r = run_app(tmp.path, args, env);
        if (r.exit_code != 0 && r.err.find("CreateDevice failed") != std::string::npos &&
            r.err.find("ConfirmDevice") == std::string::npos)
            skip_reason = r.err;
        return r;
    }
    std::string skip_reason;
};

// The framework's control flow (flags, ConfirmDevice, errors, Pause) does not
// depend on the backend: those run on OSMesa only, to keep the suite fast.
class FrameworkLogic : public FrameworkRun
{
};

#define SKIP_IF_NO_DEVICE(r)                                                                   \
    do {                                                                                       \
        if (!skip_reason.empty()) GTEST_SKIP() << GetParam() << ": no device: " << skip_reason; \
    } while (0)

// Frames 0..2 with step 0.5: the clear colour carries the frame index, the
// quad's red m_fTime * 100. Catches a wrong m_fTime (e.g. (i + 1) * S), a frame
// written before Render, or frames missing.
TEST_P(FrameworkRun, WritesEveryFrameWithItsPixels)
{
    RunResult r = run({"--frames", "3", "--fixed-step", "0.5", "--size", "32x24", "--out-dir", out(), "-log", log()});
    SKIP_IF_NO_DEVICE(r);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (int i = 0; i < 3; ++i) {
        Image img;
        ASSERT_TRUE(read_png(frame(i), &img)) << frame(i);
        ASSERT_EQ(img.width, 32u);
        ASSERT_EQ(img.height, 24u);
        const unsigned char *bg = img.at(4, 4), *quad = img.at(24, 18);
        EXPECT_EQ(bg[0], 0);
        EXPECT_EQ(bg[1], 0);
        EXPECT_EQ(bg[2], i * 16) << "frame " << i;
        EXPECT_EQ(quad[0], static_cast<int>(i * 0.5f * 100.0f)) << "frame " << i;
        EXPECT_EQ(quad[1], 255);
        EXPECT_EQ(quad[2], 0);
    }
    EXPECT_FALSE(exists(frame(3)));
    // No staging directory left behind.
    EXPECT_EQ(std::system(("test -z \"$(ls -A " + shell_quote(out()) + " | grep -v '^frame_')\"").c_str()), 0);
    const std::vector<std::string> frames = lines_starting(read_text(log()), "frame ");
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_EQ(frames[0], "frame 0 time 0.000000 elapsed 0.500000");
    EXPECT_EQ(frames[1], "frame 1 time 0.500000 elapsed 0.500000");
    EXPECT_EQ(frames[2], "frame 2 time 1.000000 elapsed 0.500000");
    EXPECT_NE(read_text(log()).find("framestats 2.00 fps (32x24x32)"), std::string::npos);
    EXPECT_NE(r.out.find("wrote 3 frames"), std::string::npos);
}

// Defaults: one frame, step 1/60, the program's m_dwCreationWidth/Height,
// the SDK's call order ending in FinalCleanup.
TEST_P(FrameworkRun, DefaultsAndCallOrder)
{
    RunResult r = run({"-log", log()});
    SKIP_IF_NO_DEVICE(r);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string l = read_text(log());
    const std::vector<std::string> frames = lines_starting(l, "frame ");
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0], "frame 0 time 0.000000 elapsed 0.016667");
    EXPECT_NE(l.find("created hw 64x48"), std::string::npos) << l;
    EXPECT_NE(l.find("stats HAL (hw vp): "), std::string::npos) << l;
    const size_t inv = l.find("invalidate"), del = l.find("delete"), fin = l.find("finalcleanup");
    ASSERT_NE(fin, std::string::npos);
    EXPECT_LT(inv, del);
    EXPECT_LT(del, fin);
}

// The framework's flags never reach lpCmdLine, in either spelling; everything
// else does, in order, and after "--" even framework-looking flags pass.
// Mutation caught: passing the framework's flags through to lpCmdLine.
TEST_P(FrameworkLogic, OwnFlagsStayOutOfLpCmdLine)
{
    RunResult r = run({"--frames=2", "-log", log(), "--fixed-step", "0.25", "extra", "--size", "16x16",
                       "--custom=1", "--out-dir", out(), "--", "--frames", "9"});
    SKIP_IF_NO_DEVICE(r);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> cmd = lines_starting(read_text(log()), "cmdline ");
    ASSERT_EQ(cmd.size(), 1u);
    EXPECT_EQ(cmd[0], "cmdline [-log " + log() + " extra --custom=1 --frames 9]");
    EXPECT_EQ(lines_starting(read_text(log()), "frame ").size(), 2u);
    EXPECT_TRUE(exists(frame(1)));
}

// ConfirmDevice rejecting hardware and mixed vertex processing: the framework
// asks in the SDK's order and creates the software one it accepted.
TEST_P(FrameworkLogic, ConfirmDeviceChoosesTheAcceptedBehaviour)
{
    RunResult r = run({"-reject-hw", "-log", log()});
    SKIP_IF_NO_DEVICE(r);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string l = read_text(log());
    const std::vector<std::string> c = lines_starting(l, "confirm ");
    ASSERT_EQ(c.size(), 3u);
    EXPECT_EQ(c[0], "confirm hw");
    EXPECT_EQ(c[1], "confirm mixed");
    EXPECT_EQ(c[2], "confirm sw");
    EXPECT_NE(l.find("created sw"), std::string::npos) << l;
    EXPECT_NE(l.find("stats HAL (sw vp)"), std::string::npos) << l;
}

// ConfirmDevice rejecting every device: a message naming it, non-zero exit,
// no device objects, no frames (and no --out-dir created).
TEST_P(FrameworkRun, ConfirmDeviceRejectingAllFails)
{
    RunResult r = run({"-reject-all", "-log", log(), "--out-dir", out(), "--frames", "2"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("SdkStyleApp: D3DAPPERR_NOCOMPATIBLEDEVICES"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("ConfirmDevice rejected every device"), std::string::npos) << r.err;
    EXPECT_EQ(read_text(log()).find("created"), std::string::npos);
    EXPECT_EQ(read_text(log()).find("finalcleanup"), std::string::npos); // OneTimeSceneInit never ran
    EXPECT_FALSE(exists(out()));
}

// A missing media file: D3DAPPERR_MEDIANOTFOUND with the file's name,
// non-zero exit although WinMain returns 0, no frames. Mutation caught:
// DisplayErrorMsg not recording the fatal error (the exit status would be 0).
TEST_P(FrameworkRun, MissingMediaFails)
{
    RunResult r = run({"-media", "no_such_texture.bmp", "--out-dir", out(), "-log", log()},
                      "D3DX_COMPAT_MEDIA_PATH=" + shell_quote(tmp.path));
    SKIP_IF_NO_DEVICE(r);
    EXPECT_EQ(r.exit_code, 1);
    // Cleaned up as the SDK's WM_CLOSE did: device objects, then FinalCleanup.
    const std::string l = read_text(log());
    EXPECT_NE(l.find("delete"), std::string::npos) << l;
    EXPECT_NE(l.find("finalcleanup"), std::string::npos) << l;
    EXPECT_NE(r.err.find("SdkStyleApp: D3DAPPERR_MEDIANOTFOUND"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'no_such_texture.bmp'"), std::string::npos) << r.err;
    EXPECT_FALSE(exists(out()));
}

// The same media file present in D3DX_COMPAT_MEDIA_PATH is found and loaded.
TEST_P(FrameworkLogic, MediaFoundInMediaPath)
{
    std::vector<unsigned char> px(8 * 8 * 4, 0xff);
    ASSERT_TRUE(write_png(tmp.path + "/tex.png", 8, 8, px));
    RunResult r = run({"-media", "tex.png", "-log", log()}, "D3DX_COMPAT_MEDIA_PATH=" + shell_quote(tmp.path));
    SKIP_IF_NO_DEVICE(r);
    EXPECT_EQ(r.exit_code, 0) << r.err;
}

// FrameMove failing at frame 1 of 3: non-zero exit, the message names it, and
// the existing frame_0000.png is untouched (all or nothing).
TEST_P(FrameworkLogic, FailingFrameWritesNothing)
{
    ASSERT_EQ(::mkdir(out().c_str(), 0777), 0);
    { std::ofstream(frame(0)) << "old"; }
    RunResult r = run({"-fail-at", "1", "--frames", "3", "--out-dir", out()});
    SKIP_IF_NO_DEVICE(r);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("FrameMove failed at frame 1"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no frame written"), std::string::npos) << r.err;
    EXPECT_EQ(read_text(frame(0)), "old");
    EXPECT_FALSE(exists(frame(1)));
    EXPECT_EQ(std::system(("test \"$(ls -A " + shell_quote(out()) + ")\" = frame_0000.png").c_str()), 0);
}

// A destination that is a directory is refused before anything renders.
TEST_P(FrameworkLogic, FrameNameThatIsADirectoryIsRefused)
{
    ASSERT_EQ(::mkdir(out().c_str(), 0777), 0);
    ASSERT_EQ(::mkdir(frame(1).c_str(), 0777), 0);
    RunResult r = run({"--frames", "2", "--out-dir", out(), "-log", log()});
    SKIP_IF_NO_DEVICE(r);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("is not a regular file"), std::string::npos) << r.err;
    EXPECT_FALSE(exists(frame(0)));
    EXPECT_TRUE(lines_starting(read_text(log()), "frame ").empty());
}

// Existing frame files: a regular one is replaced keeping its mode (0600), a
// symbolic link to a regular file is written through (the link stays, its
// target becomes the PNG), as D3DXSaveSurfaceToFile does; no staging
// directory is left. Mutations caught: dropping the chmod (mode 0644), renaming
// onto the link's own path (the link becomes a file).
TEST_P(FrameworkLogic, ExistingFramesKeepModeAndLinks)
{
    ASSERT_EQ(::mkdir(out().c_str(), 0777), 0);
    { std::ofstream(frame(0)) << "old"; }
    ASSERT_EQ(::chmod(frame(0).c_str(), 0600), 0);
    const std::string target = tmp.path + "/target.png";
    { std::ofstream(target) << "old"; }
    ASSERT_EQ(::symlink(target.c_str(), frame(1).c_str()), 0);
    RunResult r = run({"--frames", "2", "--out-dir", out()});
    SKIP_IF_NO_DEVICE(r);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    struct stat st;
    ASSERT_EQ(::stat(frame(0).c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0600u);
    Image img;
    EXPECT_TRUE(read_png(frame(0), &img));
    ASSERT_EQ(::lstat(frame(1).c_str(), &st), 0);
    EXPECT_TRUE(S_ISLNK(st.st_mode)) << "the link was replaced";
    EXPECT_TRUE(read_png(target, &img)) << "the link's target is not the PNG";
    EXPECT_EQ(std::system(("test \"$(ls -A " + shell_quote(out()) + " | tr '\\n' ' ')\" = 'frame_0000.png frame_0001.png '").c_str()), 0);
}

// PostQuitMessage ends Run after the frame: frames 0 and 1 of 5 are written.
TEST_P(FrameworkLogic, PostQuitMessageEndsTheRun)
{
    RunResult r = run({"-quit-at", "1", "--frames", "5", "--out-dir", out()});
    SKIP_IF_NO_DEVICE(r);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(exists(frame(1)));
    EXPECT_FALSE(exists(frame(2)));
}

// Pause(TRUE) in frame 1's Render: frames 2.. render and present without
// FrameMove, with time frozen.
TEST_P(FrameworkLogic, PauseFreezesTime)
{
    RunResult r = run({"-pause-at", "1", "--frames", "4", "--fixed-step", "0.5", "--out-dir", out(), "-log", log()});
    SKIP_IF_NO_DEVICE(r);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(lines_starting(read_text(log()), "frame ").size(), 2u);
    Image a, b;
    ASSERT_TRUE(read_png(frame(1), &a));
    ASSERT_TRUE(read_png(frame(3), &b));
    EXPECT_EQ(a.at(50, 40)[0], 50); // m_fTime 0.5 in frame 1 ...
    EXPECT_EQ(b.at(50, 40)[0], 50); // ... and still in frame 3
}

// A device reference left over at cleanup: D3DAPPERR_NONZEROREFCOUNT, non-zero
// exit, no frames.
TEST_P(FrameworkLogic, LeakedDeviceReferenceFails)
{
    // The program leaks the reference on purpose: LeakSanitizer must not abort it.
    RunResult r = run({"-leak", "--out-dir", out()}, "ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\"");
    SKIP_IF_NO_DEVICE(r);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("D3DAPPERR_NONZEROREFCOUNT"), std::string::npos) << r.err;
    EXPECT_FALSE(exists(frame(0)));
}

// CD3DFont draws real glyphs: an "H" (36 pt bold, white) has its ink inside
// the GetTextExtent box at (8, 8), none outside, two full-height stems and a
// crossbar: the centre column is lit only in the middle rows. A font drawn as
// solid cells, at the wrong place, or not at all fails.
TEST_P(FrameworkRun, FontDrawsGlyphCoverage)
{
    RunResult r = run({"-text", "H", "--size", "160x120", "--out-dir", out(), "-log", log()});
    SKIP_IF_NO_DEVICE(r);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> ext = lines_starting(read_text(log()), "extent ");
    ASSERT_EQ(ext.size(), 1u);
    long cx = 0, cy = 0;
    ASSERT_EQ(std::sscanf(ext[0].c_str(), "extent %ld %ld", &cx, &cy), 2);
    EXPECT_GT(cx, 20);
    EXPECT_GT(cy, 40); // 36 pt = 48 px em; the line is taller
    Image img;
    ASSERT_TRUE(read_png(frame(0), &img));
    unsigned x0 = 1000, y0 = 1000, x1 = 0, y1 = 0, brightest = 0;
    for (unsigned y = 0; y < img.height; ++y)
        for (unsigned x = 0; x < 80; ++x) { // left of the quad
            const unsigned char *p = img.at(x, y);
            if (p[0] > 128) {
                EXPECT_TRUE(x >= 8 && x < 8 + cx && y >= 8 && y < 8 + cy) << "ink outside the extent at " << x << "," << y;
                x0 = std::min(x0, x);
                y0 = std::min(y0, y);
                x1 = std::max(x1, x);
                y1 = std::max(y1, y);
            }
            brightest = std::max<unsigned>(brightest, p[0]);
            EXPECT_TRUE(p[0] == p[1] && p[1] == p[2]) << "white text on black at " << x << "," << y;
        }
    ASSERT_LT(x0, x1) << "no ink";
    EXPECT_EQ(brightest, 255u);
    const unsigned h = y1 - y0 + 1;
    EXPECT_GT(h, 30u); // cap height of a 48 px em
    auto lit = [&](unsigned x, unsigned y) { return img.at(x, y)[0] > 128; };
    unsigned stem = 0, centre = 0;
    const unsigned cxm = (x0 + x1) / 2;
    for (unsigned y = y0; y <= y1; ++y) {
        stem += lit(x0 + 2, y) && lit(x1 - 2, y);
        centre += lit(cxm, y);
    }
    EXPECT_GE(stem, h * 9 / 10) << "both stems run the full height";
    EXPECT_GT(centre, 0u) << "the crossbar";
    EXPECT_LT(centre, h * 4 / 10) << "the centre column is lit only at the crossbar";
    EXPECT_FALSE(lit(cxm, y0 + 2));
    EXPECT_FALSE(lit(cxm, y1 - 2));
}

// A red quad 2 x 2 at the origin, in a frame translated by +1 in x.
const char kQuadX[] = "xof 0302txt 0064\n"
                      "Frame Root {\n"
                      " FrameTransformMatrix { 1.0,0.0,0.0,0.0, 0.0,1.0,0.0,0.0, 0.0,0.0,1.0,0.0, 1.0,0.0,0.0,1.0;; }\n"
                      " Mesh Quad {\n"
                      "  4; -1.0;-1.0;0.0;, -1.0;1.0;0.0;, 1.0;1.0;0.0;, 1.0;-1.0;0.0;;\n"
                      "  2; 3;0,1,2;, 3;0,2,3;;\n"
                      "  MeshMaterialList { 1; 2; 0, 0;;\n"
                      "   Material { 1.0;0.0;0.0;1.0;; 0.0; 0.0;0.0;0.0;; 0.0;0.0;0.0;; }\n"
                      "  }\n"
                      " }\n"
                      "}\n";

// CD3DMesh and CD3DFile load a .x file found through the media path and draw
// it with its material: lit by white ambient light only, the quad is the
// material's red (ambient = diffuse, as the SDK sets it), and it sits where its
// frame put it: x from 0 to 2 of the 4 units across, i.e. the right half,
// rows h/4 .. 3h/4. Mutations caught: materials not set (black), subsets not
// drawn, the frame's transform lost on the way (the quad centred).
TEST_P(FrameworkRun, MeshFromXFileDrawsWithItsMaterial)
{
    { std::ofstream(tmp.path + "/quad.x") << kQuadX; }
    for (const char *how : {"-mesh", "-xfile"}) {
        TempDir o;
        RunResult r = run({how, "quad.x", "--size", "64x64", "--out-dir", o.path, "-log", log()},
                          "D3DX_COMPAT_MEDIA_PATH=" + shell_quote(tmp.path));
        SKIP_IF_NO_DEVICE(r);
        ASSERT_EQ(r.exit_code, 0) << how << ": " << r.err;
        Image img;
        ASSERT_TRUE(read_png(o.path + "/frame_0000.png", &img));
        const unsigned char *in = img.at(48, 32), *left = img.at(16, 32), *above = img.at(48, 8);
        EXPECT_EQ(in[0], 255) << how;
        EXPECT_EQ(in[1], 0) << how;
        EXPECT_EQ(in[2], 0) << how;
        EXPECT_EQ(left[0], 0) << how << ": the frame's +1 translation";
        EXPECT_EQ(above[0], 0) << how;
        EXPECT_EQ(img.at(34, 32)[0], 255) << how; // just right of x = 0
        EXPECT_EQ(img.at(30, 32)[0], 0) << how;   // just left of it
    }
    const std::string l = read_text(log());
    EXPECT_NE(l.find("mesh 2 faces"), std::string::npos) << l;
    EXPECT_NE(l.find("file mesh found 1"), std::string::npos) << l;
}

// The depth/stencil format: the SDK's order picks the smallest with the bits
// asked for (D16 by default, D24S8 for 8 stencil bits); none with them is
// D3DAPPERR_NOCOMPATIBLEDEVICES naming the bits.
TEST_P(FrameworkLogic, DepthStencilFormatFromMinimumBits)
{
    RunResult r = run({"-log", log()});
    SKIP_IF_NO_DEVICE(r);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(read_text(log()).find("depthformat 80"), std::string::npos) << read_text(log()); // D3DFMT_D16
    r = run({"-log", log(), "-min-stencil", "8"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(read_text(log()).find("depthformat 75"), std::string::npos) << read_text(log()); // D3DFMT_D24S8
    r = run({"-min-depth", "32", "-min-stencil", "8", "--out-dir", out()});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("D3DAPPERR_NOCOMPATIBLEDEVICES"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("32 depth and 8 stencil bits"), std::string::npos) << r.err;
    EXPECT_FALSE(exists(out()));
}

// A .x file that is not there: D3DAPPERR_MEDIANOTFOUND naming it.
TEST_P(FrameworkLogic, MissingMeshFileFails)
{
    RunResult r = run({"-mesh", "absent.x", "--out-dir", out()});
    SKIP_IF_NO_DEVICE(r);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("D3DAPPERR_MEDIANOTFOUND"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'absent.x'"), std::string::npos) << r.err;
    EXPECT_FALSE(exists(out()));
}

INSTANTIATE_TEST_SUITE_P(Backends, FrameworkRun, ::testing::Values("osmesa", "egl"));
INSTANTIATE_TEST_SUITE_P(OSMesa, FrameworkLogic, ::testing::Values("osmesa"));

// Bad framework flags: exit 2 and a usage line, before WinMain runs. No GL needed.
TEST(FrameworkFlags, BadFlagsExitTwoWithUsage)
{
    const std::vector<std::vector<std::string>> bad = {
        {"--frames", "-1"}, {"--frames", "0"},        {"--frames", "x"},         {"--frames"},
        {"--size", "0x0"},  {"--size", "10"},         {"--size", "10x-1"},       {"--fixed-step", "nan"},
        {"--fixed-step", "inf"}, {"--fixed-step", "-1"}, {"--fixed-step", "1s"}, {"--backend", "vulkan"},
        {"--out-dir="}};
    for (const auto &args : bad) {
        TempDir tmp;
        std::vector<std::string> a = args;
        a.push_back("-log");
        a.push_back(tmp.path + "/log.txt");
        const RunResult r = run_app(tmp.path, a);
        EXPECT_EQ(r.exit_code, 2) << args[0];
        EXPECT_NE(r.err.find("usage: sdk_style_app [--frames N]"), std::string::npos) << r.err;
        EXPECT_FALSE(exists(tmp.path + "/log.txt")) << "WinMain ran for " << args[0];
    }
}

} // namespace
