// Raster state through the public D3D8 API: culling (with a det -1
// world), depth funcs and z-write, stencil masking, user clip planes, alpha
// blending and alpha test, XYZRHW pixel exactness. Each test names the
// implementation mistake it catches.
#include "draw_fixture.h"

#include <cstring>

using namespace d3dx_compat_test;

namespace {

class RasterTest : public DrawTest {
protected:
    // Clip-space triangles (identity transforms). Left: clockwise on screen; right: counter-clockwise.
    void draw_triangles(bool left, bool right, DWORD color = kWhite)
    {
        const ColorVertex cw[3] = {{-0.9f, 0.9f, 0.5f, color}, {-0.1f, 0.9f, 0.5f, color}, {-0.9f, -0.9f, 0.5f, color}};
        const ColorVertex ccw[3] = {{0.1f, 0.9f, 0.5f, color}, {0.1f, -0.9f, 0.5f, color}, {0.9f, 0.9f, 0.5f, color}};
        ASSERT_EQ(device_->SetVertexShader(kFvfColor), D3D_OK);
        if (left) {
            ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, cw, sizeof cw[0]), D3D_OK);
        }
        if (right) {
            ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, ccw, sizeof ccw[0]), D3D_OK);
        }
    }
    // A clip-space quad x [x0, x1], y [-1, 1] at depth z.
    void clip_quad(float x0, float x1, float z, DWORD color)
    {
        const ColorVertex v[4] = {{x0, 1, z, color}, {x1, 1, z, color}, {x0, -1, z, color}, {x1, -1, z, color}};
        ASSERT_EQ(device_->SetVertexShader(kFvfColor), D3D_OK);
        ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
    }
};

}  // namespace

// Catches: front faces taken as counter-clockwise (GL's default), cull modes swapped.
TEST_F(RasterTest, CullModes)
{
    struct {
        D3DCULL mode;
        bool left, right;
    } cases[] = {{D3DCULL_NONE, true, true}, {D3DCULL_CCW, true, false}, {D3DCULL_CW, false, true}};
    for (const auto &c : cases) {
        SCOPED_TRACE(testing::Message() << "D3DRS_CULLMODE " << int(c.mode));
        clear(kBlack);
        rs(D3DRS_CULLMODE, c.mode);
        draw_triangles(true, true);
        EXPECT_PIXEL(10, 20, c.left ? kWhite : kBlack, 0) << " (clockwise triangle)";
        EXPECT_PIXEL(40, 20, c.right ? kWhite : kBlack, 0) << " (counter-clockwise triangle)";
    }
}

// Catches: D3DCULL_CCW not being the default.
TEST_F(RasterTest, DefaultCullModeIsCCW)
{
    DWORD v = 0;
    EXPECT_EQ(device_->GetRenderState(D3DRS_CULLMODE, &v), D3D_OK);
    EXPECT_EQ(v, DWORD(D3DCULL_CCW));
    draw_triangles(true, true);
    EXPECT_PIXEL(10, 20, kWhite, 0);
    EXPECT_PIXEL(40, 20, kBlack, 0);
}

// Catches: a det -1 world not flipping the projected winding (e.g. an
// implementation that "fixes" it with glFrontFace), which would break the
// usual mirror code that swaps CULLMODE while drawing reflected geometry.
TEST_F(RasterTest, ReflectedWorldFlipsWindingSoSwappedCullModeKeepsFrontFaces)
{
    D3DXMATRIX reflect;
    const D3DXPLANE x0(1, 0, 0, 0);  // x -> -x
    D3DXMatrixReflect(&reflect, &x0);
    transform(D3DTS_WORLD, reflect);
    // The clockwise (front-facing) left triangle lands mirrored at the right, counter-clockwise.
    rs(D3DRS_CULLMODE, D3DCULL_CCW);
    draw_triangles(true, false);
    EXPECT_PIXEL(54, 20, kBlack, 0) << " (reflected front face is CCW: culled by D3DCULL_CCW)";
    EXPECT_PIXEL(10, 20, kBlack, 0);
    rs(D3DRS_CULLMODE, D3DCULL_CW);  // what mirror code does for the reflected pass
    draw_triangles(true, false);
    EXPECT_PIXEL(54, 20, kWhite, 0) << " (mirrored position, drawn with the swapped cull mode)";
    EXPECT_PIXEL(10, 20, kBlack, 0);
}

// Catches: any D3DCMPFUNC mapped to the wrong GL depth func; z written with ZFUNC.
// Bands: x [0, 20) z 0.25, [22, 42) z 0.5, [44, 64) z 0.75 over a depth buffer at 0.5.
TEST_F(RasterTest, AllEightDepthFuncs)
{
    struct {
        D3DCMPFUNC func;
        bool less, equal, greater;
    } cases[] = {{D3DCMP_NEVER, false, false, false},       {D3DCMP_LESS, true, false, false},
                 {D3DCMP_EQUAL, false, true, false},        {D3DCMP_LESSEQUAL, true, true, false},
                 {D3DCMP_GREATER, false, false, true},      {D3DCMP_NOTEQUAL, true, false, true},
                 {D3DCMP_GREATEREQUAL, false, true, true},  {D3DCMP_ALWAYS, true, true, true}};
    for (const auto &c : cases) {
        SCOPED_TRACE(testing::Message() << "D3DRS_ZFUNC " << int(c.func));
        clear(kBlack, 1.0f);
        // Depth 0.5 everywhere, written by the same path that draws the bands (so EQUAL is exact).
        rs(D3DRS_ZFUNC, D3DCMP_ALWAYS);
        rhw_quad(0, 0, 64, 64, 0.5f, kBlack);
        rs(D3DRS_ZFUNC, c.func);
        rhw_quad(0, 0, 20, 64, 0.25f, kGreen);
        rhw_quad(22, 0, 42, 64, 0.5f, kGreen);
        rhw_quad(44, 0, 64, 64, 0.75f, kGreen);
        EXPECT_PIXEL(10, 32, c.less ? kGreen : kBlack, 0) << " (z 0.25 < 0.5)";
        EXPECT_PIXEL(32, 32, c.equal ? kGreen : kBlack, 0) << " (z 0.5 == 0.5)";
        EXPECT_PIXEL(54, 32, c.greater ? kGreen : kBlack, 0) << " (z 0.75 > 0.5)";
    }
}

// Catches: the default ZFUNC not LESSEQUAL; ZENABLE not on by default with an auto depth buffer.
TEST_F(RasterTest, DefaultDepthTestIsLessEqual)
{
    rhw_quad(0, 0, 64, 64, 0.5f, kRed);
    rhw_quad(0, 0, 32, 64, 0.5f, kGreen);  // equal: passes LESSEQUAL
    rhw_quad(32, 0, 64, 64, 0.75f, kBlue);  // behind: fails
    EXPECT_PIXEL(16, 32, kGreen, 0);
    EXPECT_PIXEL(48, 32, kRed, 0);
}

// Catches: ZWRITEENABLE FALSE still writing depth; ZENABLE FALSE still testing.
TEST_F(RasterTest, ZWriteAndZEnable)
{
    rs(D3DRS_ZFUNC, D3DCMP_LESS);
    rs(D3DRS_ZWRITEENABLE, FALSE);
    rhw_quad(0, 0, 32, 64, 0.2f, kRed);  // drawn, depth stays 1.0
    rs(D3DRS_ZWRITEENABLE, TRUE);
    rhw_quad(0, 0, 64, 64, 0.5f, kGreen);  // passes everywhere; writes 0.5
    EXPECT_PIXEL(16, 32, kGreen, 0) << " (the red quad did not write depth)";
    rhw_quad(0, 0, 64, 64, 0.8f, kBlue);  // behind: fails
    EXPECT_PIXEL(48, 32, kGreen, 0) << " (ZWRITEENABLE TRUE wrote 0.5)";
    rs(D3DRS_ZENABLE, D3DZB_FALSE);
    rhw_quad(32, 0, 64, 64, 0.8f, kBlue);
    EXPECT_PIXEL(48, 32, kBlue, 0) << " (ZENABLE FALSE: no depth test)";
    rs(D3DRS_ZENABLE, D3DZB_TRUE);
    rhw_quad(0, 0, 64, 64, 0.9f, kRed);
    EXPECT_PIXEL(16, 32, kGreen, 0) << " (test back on)";
}

// Catches: the stencil mask not written (STENCILPASS REPLACE, STENCILREF), the
// colour written despite COLORWRITEENABLE 0, or STENCILFUNC EQUAL not limiting.
TEST_F(RasterTest, StencilMaskThenDrawThroughIt)
{
    clear(kBlack, 1.0f, 0);
    rs(D3DRS_STENCILENABLE, TRUE);
    rs(D3DRS_STENCILFUNC, D3DCMP_ALWAYS);
    rs(D3DRS_STENCILREF, 1);
    rs(D3DRS_STENCILPASS, D3DSTENCILOP_REPLACE);
    rs(D3DRS_COLORWRITEENABLE, 0);
    rs(D3DRS_ZWRITEENABLE, FALSE);
    rhw_quad(0, 0, 32, 64, 0.5f, kRed);  // the mask: left half
    EXPECT_PIXEL(16, 32, kBlack, 0) << " (COLORWRITEENABLE 0)";
    rs(D3DRS_COLORWRITEENABLE,
       D3DCOLORWRITEENABLE_RED | D3DCOLORWRITEENABLE_GREEN | D3DCOLORWRITEENABLE_BLUE | D3DCOLORWRITEENABLE_ALPHA);
    rs(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
    rs(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
    rhw_quad(0, 0, 64, 64, 0.5f, kGreen);
    EXPECT_PIXEL(16, 32, kGreen, 0) << " (inside the mask)";
    EXPECT_PIXEL(48, 32, kBlack, 0) << " (outside the mask)";
    rs(D3DRS_STENCILFUNC, D3DCMP_NOTEQUAL);
    rhw_quad(0, 0, 64, 64, 0.5f, kBlue);
    EXPECT_PIXEL(16, 32, kGreen, 0);
    EXPECT_PIXEL(48, 32, kBlue, 0) << " (NOTEQUAL draws the complement)";
    rs(D3DRS_STENCILENABLE, FALSE);
    rhw_quad(0, 0, 64, 64, 0.5f, kWhite);
    EXPECT_PIXEL(16, 32, kWhite, 0) << " (STENCILENABLE FALSE)";
}

// Catches: STENCILZFAIL/INCRSAT mapped wrongly, STENCILMASK not applied to the comparison.
TEST_F(RasterTest, StencilOpsZFailAndReadMask)
{
    clear(kBlack, 1.0f, 0);
    rs(D3DRS_ZWRITEENABLE, TRUE);
    rhw_quad(0, 0, 64, 32, 0.1f, kBlack);  // depth 0.1 in the top half, no stencil
    rs(D3DRS_STENCILENABLE, TRUE);
    rs(D3DRS_STENCILFUNC, D3DCMP_ALWAYS);
    rs(D3DRS_ZWRITEENABLE, FALSE);
    rs(D3DRS_COLORWRITEENABLE, 0);
    rs(D3DRS_STENCILPASS, D3DSTENCILOP_INCRSAT);
    rs(D3DRS_STENCILZFAIL, D3DSTENCILOP_KEEP);
    rhw_quad(0, 32, 32, 64, 0.5f, kRed);  // bottom-left: 1
    rhw_quad(0, 32, 32, 64, 0.5f, kRed);  // bottom-left: 2
    rhw_quad(32, 32, 64, 64, 0.5f, kRed);  // bottom-right: 1
    rs(D3DRS_STENCILREF, 5);
    rs(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
    rs(D3DRS_STENCILZFAIL, D3DSTENCILOP_REPLACE);
    rhw_quad(0, 0, 64, 64, 0.5f, kRed);  // fails depth in the top half only: 5 there
    rs(D3DRS_COLORWRITEENABLE, 0xf);
    rs(D3DRS_ZENABLE, D3DZB_FALSE);
    rs(D3DRS_STENCILZFAIL, D3DSTENCILOP_KEEP);
    rs(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
    const struct {
        DWORD ref, mask, color;
    } reads[] = {{5, 0xff, kBlue}, {1, 0xff, kGreen}, {0x12, 0x0f, kRed}};  // 0x12 & 0x0f == 2
    for (const auto &r : reads) {
        rs(D3DRS_STENCILREF, r.ref);
        rs(D3DRS_STENCILMASK, r.mask);
        rhw_quad(0, 0, 64, 64, 0.5f, r.color);
    }
    EXPECT_PIXEL(16, 16, kBlue, 0) << " (ZFAIL REPLACE 5)";
    EXPECT_PIXEL(48, 16, kBlue, 0);
    EXPECT_PIXEL(16, 48, kRed, 0) << " (INCRSAT twice = 2, compared through STENCILMASK 0x0f)";
    EXPECT_PIXEL(48, 48, kGreen, 0) << " (INCRSAT once = 1)";
}

// Catches: a user clip plane not applied, applied with the wrong sign, or
// kept after CLIPPLANEENABLE 0.
TEST_F(RasterTest, ClipPlaneHalvesAQuad)
{
    const float keep_x_positive[4] = {1, 0, 0, 0};  // kept where x >= 0
    ASSERT_EQ(device_->SetClipPlane(0, keep_x_positive), D3D_OK);
    float got[4] = {};
    EXPECT_EQ(device_->GetClipPlane(0, got), D3D_OK);
    EXPECT_EQ(got[0], 1.0f);
    rs(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0);
    clip_quad(-1, 1, 0.5f, kGreen);
    EXPECT_PIXEL(16, 32, kBlack, 0) << " (x < 0: clipped)";
    EXPECT_PIXEL(48, 32, kGreen, 0);
    rs(D3DRS_CLIPPLANEENABLE, 0);
    clip_quad(-1, 1, 0.5f, kRed);
    EXPECT_PIXEL(16, 32, kRed, 0) << " (CLIPPLANEENABLE 0)";
}

// Catches: clip planes applied in camera (or clip) space instead of world space.
// View translates x by +0.5: world x in [-1.5, 0.5] fills the screen; the world
// plane x >= 0 keeps screen x in [0.5, 1] (pixels 48..63), a camera-space plane
// would keep pixels 32..63.
TEST_F(RasterTest, ClipPlaneIsInWorldSpaceUnderANonIdentityView)
{
    D3DXMATRIX view;
    D3DXMatrixTranslation(&view, 0.5f, 0, 0);
    transform(D3DTS_VIEW, view);
    const float plane[4] = {1, 0, 0, 0};
    ASSERT_EQ(device_->SetClipPlane(0, plane), D3D_OK);
    rs(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0);
    clip_quad(-1.5f, 0.5f, 0.5f, kGreen);
    EXPECT_PIXEL(16, 32, kBlack, 0);
    EXPECT_PIXEL(40, 32, kBlack, 0) << " (world x < 0 here; camera x > 0)";
    EXPECT_PIXEL(56, 32, kGreen, 0);
}

// Catches: clip planes applied in object space (before the world matrix).
TEST_F(RasterTest, ClipPlaneIsInWorldSpaceUnderANonIdentityWorld)
{
    D3DXMATRIX world;
    D3DXMatrixTranslation(&world, 0.5f, 0, 0);
    transform(D3DTS_WORLD, world);
    const float plane[4] = {1, 0, 0, 0};
    ASSERT_EQ(device_->SetClipPlane(0, plane), D3D_OK);
    rs(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0);
    clip_quad(-1.5f, 0.5f, 0.5f, kGreen);  // world [-1, 1]
    EXPECT_PIXEL(16, 32, kBlack, 0);
    EXPECT_PIXEL(40, 32, kGreen, 0) << " (world x > 0; object x < 0.5)";
    EXPECT_PIXEL(56, 32, kGreen, 0);
}

// Catches: a second plane (bit 1) ignored, or plane bits mapped to the wrong plane.
TEST_F(RasterTest, TwoClipPlanes)
{
    const float keep_right[4] = {1, 0, 0, 0}, keep_bottom[4] = {0, -1, 0, 0};
    ASSERT_EQ(device_->SetClipPlane(0, keep_right), D3D_OK);
    ASSERT_EQ(device_->SetClipPlane(1, keep_bottom), D3D_OK);
    rs(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE1);
    clip_quad(-1, 1, 0.5f, kGreen);
    EXPECT_PIXEL(16, 16, kBlack, 0);
    EXPECT_PIXEL(16, 48, kGreen, 0) << " (only plane 1: y <= 0)";
    clear(kBlack);
    rs(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0 | D3DCLIPPLANE1);
    clip_quad(-1, 1, 0.5f, kGreen);
    EXPECT_PIXEL(16, 48, kBlack, 0);
    EXPECT_PIXEL(48, 16, kBlack, 0);
    EXPECT_PIXEL(48, 48, kGreen, 0);
}

// Catches: pre-transformed (XYZRHW) vertices clipped by user planes (D3D does not).
TEST_F(RasterTest, ClipPlanesDoNotClipPretransformedVertices)
{
    const float plane[4] = {1, 0, 0, 0};
    ASSERT_EQ(device_->SetClipPlane(0, plane), D3D_OK);
    rs(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0);
    rhw_quad(0, 0, 64, 64, 0.5f, kGreen);
    EXPECT_PIXEL(16, 32, kGreen, 0);
}

// Catches: SRCALPHA/INVSRCALPHA or ONE/ONE mapped to the wrong GL factors; the
// blend not saturating.
TEST_F(RasterTest, AlphaBlendSrcAlphaInvSrcAlphaAndOneOne)
{
    tss(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
    tss(0, D3DTSS_ALPHAARG1, D3DTA_DIFFUSE);
    clear(rgb(0, 0, 0xff));
    rs(D3DRS_ALPHABLENDENABLE, TRUE);
    rs(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
    rs(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
    rhw_quad(0, 0, 32, 64, 0.5f, argb(0x80, 0xff, 0, 0));
    // 0xff * 128/255 = 128 red; 0xff * 127/255 = 127 blue.
    EXPECT_PIXEL(16, 32, rgb(128, 0, 127), 2);
    EXPECT_PIXEL(48, 32, rgb(0, 0, 0xff), 0);
    rs(D3DRS_SRCBLEND, D3DBLEND_ONE);
    rs(D3DRS_DESTBLEND, D3DBLEND_ONE);
    rhw_quad(32, 0, 64, 64, 0.5f, argb(0x10, 0x90, 0x40, 0x20));
    EXPECT_PIXEL(48, 32, rgb(0x90, 0x40, 0xff), 1) << " (blue saturates at 0xff)";
    rs(D3DRS_ALPHABLENDENABLE, FALSE);
    rhw_quad(0, 0, 64, 64, 0.5f, argb(0x10, 0x10, 0x20, 0x30));
    EXPECT_PIXEL(16, 32, rgb(0x10, 0x20, 0x30), 0) << " (blending off)";
}

// Catches: ALPHAFUNC mapped wrongly or ALPHAREF compared off by one (D3D
// compares the 8-bit alpha with ALPHAREF 0..255): bands with alpha 127, 128, 129
// against ALPHAREF 128.
TEST_F(RasterTest, AlphaTestFuncsAtTheRefBoundary)
{
    struct {
        D3DCMPFUNC func;
        bool below, equal, above;
    } cases[] = {{D3DCMP_NEVER, false, false, false},      {D3DCMP_LESS, true, false, false},
                 {D3DCMP_EQUAL, false, true, false},       {D3DCMP_LESSEQUAL, true, true, false},
                 {D3DCMP_GREATER, false, false, true},     {D3DCMP_NOTEQUAL, true, false, true},
                 {D3DCMP_GREATEREQUAL, false, true, true}, {D3DCMP_ALWAYS, true, true, true}};
    rs(D3DRS_ALPHATESTENABLE, TRUE);
    rs(D3DRS_ALPHAREF, 128);
    rs(D3DRS_ZENABLE, D3DZB_FALSE);
    for (const auto &c : cases) {
        SCOPED_TRACE(testing::Message() << "D3DRS_ALPHAFUNC " << int(c.func));
        clear(kBlack);
        rs(D3DRS_ALPHAFUNC, c.func);
        rhw_quad(0, 0, 20, 64, 0.5f, argb(127, 0, 0xff, 0));
        rhw_quad(22, 0, 42, 64, 0.5f, argb(128, 0, 0xff, 0));
        rhw_quad(44, 0, 64, 64, 0.5f, argb(129, 0, 0xff, 0));
        EXPECT_PIXEL(10, 32, c.below ? kGreen : kBlack, 0) << " (alpha 127)";
        EXPECT_PIXEL(32, 32, c.equal ? kGreen : kBlack, 0) << " (alpha 128)";
        EXPECT_PIXEL(54, 32, c.above ? kGreen : kBlack, 0) << " (alpha 129)";
    }
    rs(D3DRS_ALPHATESTENABLE, FALSE);
    rs(D3DRS_ALPHAFUNC, D3DCMP_NEVER);
    rhw_quad(0, 0, 64, 64, 0.5f, argb(0, 0xff, 0, 0));
    EXPECT_PIXEL(32, 32, kRed, 0) << " (ALPHATESTENABLE FALSE)";
}

// Catches: a half-pixel shift (GL's pixel centres) or a y flip of pre-transformed
// vertices: a rectangle from (x0, y0) to (x1, y1) covers exactly the pixels whose
// integer centres lie in [x0, x1) x [y0, y1) (D3D's top-left rule). With integer
// edges that is x0..x1-1 under either convention; quarter-pixel edges tell them
// apart without fill-rule ties: (8.25, 8.25)-(24.25, 20.25) is pixels 9..24 x
// 9..20 in D3D, 8..23 x 8..19 with GL's half-integer centres.
TEST_F(RasterTest, PretransformedQuadCoversExactlyItsPixels)
{
    const struct {
        float x0, y0, x1, y1;
        UINT px0, py0, px1, py1;  // covered pixels, inclusive
    } cases[] = {{8, 8, 24, 20, 8, 8, 23, 19}, {8.25f, 8.25f, 24.25f, 20.25f, 9, 9, 24, 20}};
    for (const auto &c : cases) {
        SCOPED_TRACE(testing::Message() << "rectangle (" << c.x0 << ", " << c.y0 << ")-(" << c.x1 << ", " << c.y1 << ")");
        clear(kBlack);
        rhw_quad(c.x0, c.y0, c.x1, c.y1, 0.5f, kWhite);
        const Image img = grab();
        ASSERT_EQ(img.width, 64u);
        int wrong = 0;
        for (UINT y = 0; y < 64; ++y) {
            for (UINT x = 0; x < 64; ++x) {
                const bool inside = x >= c.px0 && x <= c.px1 && y >= c.py0 && y <= c.py1;
                if (((img.at(x, y) & 0xffffff) == 0xffffff) != inside && wrong++ < 8) {
                    ADD_FAILURE() << "pixel (" << x << ", " << y << ") " << color_string(img.at(x, y))
                                  << ", expected " << (inside ? "covered" : "not covered");
                }
            }
        }
        EXPECT_EQ(wrong, 0);
    }
    clear(kBlack);
    rhw_quad(0, 0, 64, 64, 0.5f, kRed);
    EXPECT_PIXEL(0, 0, kRed, 0);
    EXPECT_PIXEL(63, 0, kRed, 0);
    EXPECT_PIXEL(0, 63, kRed, 0);
    EXPECT_PIXEL(63, 63, kRed, 0);
}

// Catches: the viewport's X, Y added twice (or not at all) for XYZRHW, whose
// coordinates are render-target pixels.
TEST_F(RasterTest, PretransformedIgnoresViewportOrigin)
{
    const D3DVIEWPORT8 vp = {16, 16, 32, 32, 0, 1};
    ASSERT_EQ(device_->SetViewport(&vp), D3D_OK);
    rhw_quad(20, 20, 30, 30, 0.5f, kGreen);
    EXPECT_PIXEL(25, 25, kGreen, 0);
    EXPECT_PIXEL(41, 41, kBlack, 0);
}

// Catches: transformed vertices not mapped through the viewport (X, Y, W, H).
TEST_F(RasterTest, TransformedVerticesUseTheViewport)
{
    const D3DVIEWPORT8 vp = {32, 0, 32, 32, 0, 1};  // the top-right quarter
    ASSERT_EQ(device_->SetViewport(&vp), D3D_OK);
    clip_quad(-1, 1, 0.5f, kGreen);
    EXPECT_PIXEL(48, 16, kGreen, 0);
    EXPECT_PIXEL(16, 16, kBlack, 0);
    EXPECT_PIXEL(48, 48, kBlack, 0);
}

// Catches: COLORWRITEENABLE's channel bits mapped to the wrong GL channels.
TEST_F(RasterTest, ColorWriteEnablePerChannel)
{
    rs(D3DRS_COLORWRITEENABLE, D3DCOLORWRITEENABLE_RED | D3DCOLORWRITEENABLE_BLUE);
    rhw_quad(0, 0, 64, 64, 0.5f, kWhite);
    EXPECT_PIXEL(32, 32, kMagenta, 0);
    rs(D3DRS_COLORWRITEENABLE, D3DCOLORWRITEENABLE_GREEN);
    rhw_quad(0, 0, 64, 64, 0.5f, rgb(0, 0x80, 0));
    EXPECT_PIXEL(32, 32, rgb(0xff, 0x80, 0xff), 0);
}

// Catches: MultiplyTransform multiplying in the wrong order (D3D8: the new
// matrix is pMatrix x current, so it applies first), or GetTransform not
// returning what was set. World T(0.5, 0, 0), then MultiplyTransform(S(0.5)):
// S.T maps the quad x [-1, 1] to [0, 1]; T.S would give [-0.25, 0.75].
TEST_F(RasterTest, MultiplyTransformPremultiplies)
{
    D3DXMATRIX t, s, got;
    D3DXMatrixTranslation(&t, 0.5f, 0, 0);
    D3DXMatrixScaling(&s, 0.5f, 1, 1);
    transform(D3DTS_WORLD, t);
    ASSERT_EQ(device_->MultiplyTransform(D3DTS_WORLD, &s), D3D_OK);
    ASSERT_EQ(device_->GetTransform(D3DTS_WORLD, &got), D3D_OK);
    EXPECT_FLOAT_EQ(got._11, 0.5f);
    EXPECT_FLOAT_EQ(got._41, 0.5f) << "S x T keeps T's translation";
    clip_quad(-1, 1, 0.5f, kGreen);
    EXPECT_PIXEL(28, 32, kBlack, 0) << " (ndc x -0.125: outside [0, 1])";
    EXPECT_PIXEL(60, 32, kGreen, 0) << " (ndc x 0.875)";
}

// Catches: the viewport's MinZ/MaxZ not applied to transformed vertices.
// Viewport depth 0.5..1: z 0.25 lands at 0.625 (behind a buffer cleared to 0.6),
// z 0.1 at 0.55 (in front).
TEST_F(RasterTest, ViewportMinZMaxZ)
{
    const D3DVIEWPORT8 vp = {0, 0, 64, 64, 0.5f, 1.0f};
    ASSERT_EQ(device_->SetViewport(&vp), D3D_OK);
    clear(kBlack, 0.6f);
    rs(D3DRS_ZFUNC, D3DCMP_LESS);
    clip_quad(-1, 0, 0.25f, kRed);
    clip_quad(0, 1, 0.1f, kGreen);
    EXPECT_PIXEL(16, 32, kBlack, 0) << " (depth 0.625 > 0.6)";
    EXPECT_PIXEL(48, 32, kGreen, 0) << " (depth 0.55 < 0.6)";
}

// Catches: linear vertex fog not applied or on the wrong distance (D3D8,
// FOGTABLEMODE NONE + FOGVERTEXMODE LINEAR: f = (end - z_camera)/(end - start),
// colour = f * colour + (1 - f) * FOGCOLOR). z = 0.5 with start 0, end 1: f = 0.5.
TEST_F(RasterTest, LinearVertexFog)
{
    auto dw = [](float f) {
        DWORD d;
        std::memcpy(&d, &f, sizeof d);
        return d;
    };
    rs(D3DRS_FOGENABLE, TRUE);
    rs(D3DRS_FOGCOLOR, kRed);
    rs(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR);
    rs(D3DRS_FOGSTART, dw(0.0f));
    rs(D3DRS_FOGEND, dw(1.0f));
    clip_quad(-1, 1, 0.5f, kGreen);
    EXPECT_PIXEL(32, 32, rgb(128, 128, 0), 2);
    rs(D3DRS_FOGENABLE, FALSE);
    clip_quad(-1, 1, 0.5f, kGreen);
    EXPECT_PIXEL(32, 32, kGreen, 0);
}

// Catches: render-state and texture-stage defaults that differ from D3D8's (a
// DX8 program relies on them without setting them). LIGHTING is left out: the
// fixture sets it FALSE (D3D8's default TRUE is pinned by the lighting tests).
TEST_F(RasterTest, DefaultStatesAreD3D8s)
{
    const struct {
        D3DRENDERSTATETYPE state;
        DWORD value;
    } rs_defaults[] = {
        {D3DRS_ZENABLE, D3DZB_TRUE},  // with an auto depth-stencil surface
        {D3DRS_ZWRITEENABLE, TRUE},
        {D3DRS_ZFUNC, D3DCMP_LESSEQUAL},
        {D3DRS_CULLMODE, D3DCULL_CCW},
        {D3DRS_FILLMODE, D3DFILL_SOLID},
        {D3DRS_SHADEMODE, D3DSHADE_GOURAUD},
        {D3DRS_ALPHABLENDENABLE, FALSE},
        {D3DRS_SRCBLEND, D3DBLEND_ONE},
        {D3DRS_DESTBLEND, D3DBLEND_ZERO},
        {D3DRS_ALPHATESTENABLE, FALSE},
        {D3DRS_ALPHAFUNC, D3DCMP_ALWAYS},
        {D3DRS_ALPHAREF, 0},
        {D3DRS_STENCILENABLE, FALSE},
        {D3DRS_STENCILFUNC, D3DCMP_ALWAYS},
        {D3DRS_STENCILPASS, D3DSTENCILOP_KEEP},
        {D3DRS_STENCILMASK, 0xffffffff},
        {D3DRS_STENCILWRITEMASK, 0xffffffff},
        {D3DRS_COLORWRITEENABLE, 0xf},
        {D3DRS_CLIPPLANEENABLE, 0},
        {D3DRS_SPECULARENABLE, FALSE},
        {D3DRS_LOCALVIEWER, TRUE},
        {D3DRS_NORMALIZENORMALS, FALSE},
        {D3DRS_COLORVERTEX, TRUE},
        {D3DRS_DIFFUSEMATERIALSOURCE, D3DMCS_COLOR1},
        {D3DRS_SPECULARMATERIALSOURCE, D3DMCS_COLOR2},
        {D3DRS_AMBIENTMATERIALSOURCE, D3DMCS_MATERIAL},
        {D3DRS_EMISSIVEMATERIALSOURCE, D3DMCS_MATERIAL},
        {D3DRS_AMBIENT, 0},
        {D3DRS_FOGENABLE, FALSE},
        {D3DRS_TEXTUREFACTOR, 0xffffffff},
    };
    for (const auto &d : rs_defaults) {
        DWORD v = 0xdeadbeef;
        EXPECT_EQ(device_->GetRenderState(d.state, &v), D3D_OK) << "render state " << int(d.state);
        EXPECT_EQ(v, d.value) << "render state " << int(d.state);
    }
    const struct {
        DWORD stage;
        D3DTEXTURESTAGESTATETYPE state;
        DWORD value;
    } tss_defaults[] = {
        {0, D3DTSS_COLOROP, D3DTOP_MODULATE},     {1, D3DTSS_COLOROP, D3DTOP_DISABLE},
        {0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1},   {1, D3DTSS_ALPHAOP, D3DTOP_DISABLE},
        {0, D3DTSS_COLORARG1, D3DTA_TEXTURE},     {0, D3DTSS_COLORARG2, D3DTA_CURRENT},
        {0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE},     {0, D3DTSS_ALPHAARG2, D3DTA_CURRENT},
        {0, D3DTSS_TEXCOORDINDEX, 0},             {1, D3DTSS_TEXCOORDINDEX, 1},
        {0, D3DTSS_ADDRESSU, D3DTADDRESS_WRAP},   {0, D3DTSS_ADDRESSV, D3DTADDRESS_WRAP},
        {0, D3DTSS_MAGFILTER, D3DTEXF_POINT},     {0, D3DTSS_MINFILTER, D3DTEXF_POINT},
        {0, D3DTSS_MIPFILTER, D3DTEXF_NONE},      {0, D3DTSS_MAXANISOTROPY, 1},
        {0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE},
    };
    for (const auto &d : tss_defaults) {
        DWORD v = 0xdeadbeef;
        EXPECT_EQ(device_->GetTextureStageState(d.stage, d.state, &v), D3D_OK) << "stage " << d.stage << " state " << int(d.state);
        EXPECT_EQ(v, d.value) << "stage " << d.stage << " state " << int(d.state);
    }
}

// Catches: the FVF's size used as the vertex stride instead of the stride the
// application passes (padding after each vertex).
TEST_F(RasterTest, StreamStrideLargerThanTheFvf)
{
    struct Padded {
        float x, y, z, rhw;
        DWORD c;
        DWORD pad[3];
    };
    const Padded v[4] = {{0, 0, 0.5f, 1, kGreen, {kRed, kRed, kRed}},
                         {64, 0, 0.5f, 1, kGreen, {kRed, kRed, kRed}},
                         {0, 64, 0.5f, 1, kGreen, {kRed, kRed, kRed}},
                         {64, 64, 0.5f, 1, kGreen, {kRed, kRed, kRed}}};
    ASSERT_EQ(device_->SetVertexShader(kFvfRhwColor), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
    EXPECT_PIXEL(32, 32, kGreen, 0);
    EXPECT_PIXEL(63, 63, kGreen, 0);
}

// Catches: Clear's forced write masks (D3D8 Clear ignores COLORWRITEENABLE and
// ZWRITEENABLE) left on for the next draw - the renderer's state cache not
// knowing that Clear changed them (checked: GlRenderer::clear setting the
// masks without updating the cache fails both expectations).
TEST_F(RasterTest, ClearBetweenDrawsKeepsTheWriteMasks)
{
    rs(D3DRS_COLORWRITEENABLE, 0);
    rs(D3DRS_ZWRITEENABLE, FALSE);
    rhw_quad(0, 0, 64, 64, 0.5f, kRed);  // masks sent: nothing written
    clear(kBlack, 1.0f, 0);               // forces every mask on
    rhw_quad(0, 0, 64, 64, 0.2f, kRed);
    EXPECT_PIXEL(16, 32, kBlack, 0) << " (COLORWRITEENABLE 0 after Clear)";
    rs(D3DRS_COLORWRITEENABLE, 0xf);
    rs(D3DRS_ZFUNC, D3DCMP_LESS);
    rhw_quad(0, 0, 64, 64, 0.5f, kGreen);
    EXPECT_PIXEL(16, 32, kGreen, 0) << " (ZWRITEENABLE FALSE after Clear: depth stayed 1.0)";
}
