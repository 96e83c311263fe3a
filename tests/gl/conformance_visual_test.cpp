// Wine's d3d8 visual.c tests (which pass on Windows) re-expressed on the draw
// fixture (64x64, probes at region centres; Wine's 640x480 probes map to the
// same regions), and the mirror renderer's paths Wine cannot test without
// shaders (Wine_extra_*): user clip planes, stencil masks, projected
// camera-space texture coordinates, render-to-texture round trips. Where a
// test computes its expected value from D3D8's equations instead of copying
// Wine's, the comment works it out. Each names a mutation it catches.
#include "conformance_util.h"
#include "draw_fixture.h"

#include <cstring>

namespace {

using namespace d3dx_compat_test;


class WineVisualTest : public DrawTest {
protected:
    template <typename V, size_t N>
    void draw_indexed_quad(DWORD fvf, const V (&v)[N])
    {
        static const WORD indices[] = {0, 1, 2, 2, 3, 0};
        ASSERT_EQ(device_->SetVertexShader(fvf), D3D_OK);
        ASSERT_EQ(device_->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 4, 2, indices, D3DFMT_INDEX16, v, sizeof(V)),
                  D3D_OK);
    }
    // Wine's getPixelColor(640x480 x, y) on this 64x64 target.
    DWORD wine_pixel(int x, int y) { return at(x * 64 / 640, y * 64 / 480); }
};

struct PosColor {
    float x, y, z;
    DWORD diffuse;
};
struct PosNormalColor {
    float x, y, z, nx, ny, nz;
    DWORD diffuse;
};

// Wine d3d8 visual.c lighting_test, first part: with LIGHTING on and no light
// enabled, lit quads are black (with or without normals); unlit ones keep
// their vertex colour.
// Mutation caught: lighting a vertex without normals as unlit (the upper-left
// quad turned green).
TEST_F(WineVisualTest, Wine_d3d8_visual_lighting_test_no_lights)
{
    wine_origin("visual.c", "lighting_test");
    const PosColor unlit[] = {{-1, -1, 0.1f, 0xffff0000}, {-1, 0, 0.1f, 0xffff0000}, {0, 0, 0.1f, 0xffff0000},
                              {0, -1, 0.1f, 0xffff0000}};
    const PosColor lit[] = {{-1, 0, 0.1f, 0xff00ff00}, {-1, 1, 0.1f, 0xff00ff00}, {0, 1, 0.1f, 0xff00ff00},
                            {0, 0, 0.1f, 0xff00ff00}};
    const PosNormalColor unlitn[] = {{0, -1, 0.1f, 1, 1, 1, 0xff0000ff}, {0, 0, 0.1f, 1, 1, 1, 0xff0000ff},
                                     {1, 0, 0.1f, 1, 1, 1, 0xff0000ff}, {1, -1, 0.1f, 1, 1, 1, 0xff0000ff}};
    const PosNormalColor litn[] = {{0, 0, 0.1f, 1, 1, 1, 0xffffff00}, {0, 1, 0.1f, 1, 1, 1, 0xffffff00},
                                   {1, 1, 0.1f, 1, 1, 1, 0xffffff00}, {1, 0, 0.1f, 1, 1, 1, 0xffffff00}};
    clear(kWhite, 0.0f);
    rs(D3DRS_CLIPPING, FALSE);
    rs(D3DRS_ZENABLE, FALSE);
    rs(D3DRS_CULLMODE, D3DCULL_NONE);
    rs(D3DRS_LIGHTING, FALSE);
    draw_indexed_quad(D3DFVF_XYZ | D3DFVF_DIFFUSE, unlit);
    rs(D3DRS_LIGHTING, TRUE);
    draw_indexed_quad(D3DFVF_XYZ | D3DFVF_DIFFUSE, lit);
    rs(D3DRS_LIGHTING, FALSE);
    draw_indexed_quad(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE, unlitn);
    rs(D3DRS_LIGHTING, TRUE);
    draw_indexed_quad(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE, litn);
    EXPECT_COLOR_NEAR(wine_pixel(160, 360), kRed, 0) << " unlit, no normals";
    EXPECT_COLOR_NEAR(wine_pixel(160, 120), kBlack, 0) << " lit, no normals";
    EXPECT_COLOR_NEAR(wine_pixel(480, 360), kBlue, 0) << " unlit, normals";
    EXPECT_COLOR_NEAR(wine_pixel(480, 120), kBlack, 0) << " lit, normals";
}

// Wine d3d8 visual.c lighting_test, second part: light 0 enabled without
// SetLight (D3D8's default light: white, directional along +z), the vertex
// colour as diffuse material: the identity, a singular and a rotating
// translating world matrix give the vertex blue; the non-affine world matrix
// (_34 -1, _44 0) gives black.
// Mutation caught: LightEnable of an unset light not creating the default
// light (every row black); normals through the 3x3 of a non-affine matrix.
TEST_F(WineVisualTest, Wine_d3d8_visual_lighting_test_world_matrices)
{
    wine_origin("visual.c", "lighting_test");
    const PosNormalColor nquad[] = {{-1, -1, 0, 0, 0, -1, 0xff0000ff}, {-1, 1, 0, 0, 0, -1, 0xff0000ff},
                                    {1, 1, 0, 0, 0, -1, 0xff0000ff}, {1, -1, 0, 0, 0, -1, 0xff0000ff}};
    const PosNormalColor rotated[] = {{-10, -11, 11, -1, 0, 0, 0xff0000ff}, {-10, -9, 11, -1, 0, 0, 0xff0000ff},
                                      {-10, -9, 9, -1, 0, 0, 0xff0000ff}, {-10, -11, 9, -1, 0, 0, 0xff0000ff}};
    const PosNormalColor translated[] = {{-11, -11, -10, 0, 0, -1, 0xff0000ff}, {-11, -9, -10, 0, 0, -1, 0xff0000ff},
                                         {-9, -9, -10, 0, 0, -1, 0xff0000ff}, {-9, -11, -10, 0, 0, -1, 0xff0000ff}};
    const D3DXMATRIX identity(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    const D3DXMATRIX singular(1, 0, 1, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 0, 0.5f, 1);
    const D3DXMATRIX transf(0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 10, 10, 10, 1);
    const D3DXMATRIX nonaffine(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -1, 10, 10, 10, 0);
    rs(D3DRS_CLIPPING, FALSE);
    rs(D3DRS_ZENABLE, FALSE);
    rs(D3DRS_CULLMODE, D3DCULL_NONE);
    rs(D3DRS_LIGHTING, TRUE);
    ASSERT_EQ(device_->LightEnable(0, TRUE), D3D_OK);
    const struct {
        const D3DXMATRIX *world;
        const PosNormalColor *quad;
        DWORD expected;
        const char *what;
    } rows[] = {{&identity, nquad, kBlue, "identity"},
                {&singular, nquad, kBlue, "singular world matrix"},
                {&transf, rotated, kBlue, "rotation + translation"},
                {&nonaffine, translated, kBlack, "non-affine world matrix"}};
    static const WORD indices[] = {0, 1, 2, 2, 3, 0};
    ASSERT_EQ(device_->SetVertexShader(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE), D3D_OK);
    for (const auto &r : rows) {
        clear(kWhite, 0.0f);
        transform(D3DTS_WORLD, *r.world);
        ASSERT_EQ(device_->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 4, 2, indices, D3DFMT_INDEX16, r.quad,
                                                  sizeof(PosNormalColor)),
                  D3D_OK);
        EXPECT_PIXEL(32, 32, r.expected, 1) << " (" << r.what << ")";
    }
}

// Wine d3d8 visual.c fog_test, its vertex-fog rows (the expected values worked
// out from D3D8's fog equations): FOGCOLOR green, linear vertex fog
// FOGSTART 0, FOGEND 1. An untransformed quad at eye depth 0.25 with identity
// transforms: f = (1 - 0.25) / (1 - 0) = 0.75, colour 0.75 red + 0.25 green =
// (191, 64, 0). With no fog mode, untransformed vertices take the fog factor
// from the specular alpha (0xff: no fog): red. XYZRHW vertices take it from
// the specular alpha with LINEAR vertex fog too: alpha 0x80 -> (128, 127, 0).
// Table fog (FOGTABLEMODE LINEAR/EXP/EXP2) is refused by design.
// Mutation caught: the fog factor taken as 1 - f (green-dominant first probe).
TEST_F(WineVisualTest, Wine_d3d8_visual_fog_test_vertex_fog)
{
    wine_origin("visual.c", "fog_test");
    struct V {
        float x, y, z;
        DWORD diffuse, specular;
    };
    const V quad[4] = {{-1, -1, 0.25f, kRed, 0xff000000}, {-1, 1, 0.25f, kRed, 0xff000000},
                       {1, -1, 0.25f, kRed, 0xff000000}, {1, 1, 0.25f, kRed, 0xff000000}};
    const DWORD fvf = D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_SPECULAR;
    const float start = 0.0f, end = 1.0f;
    DWORD bits;
    rs(D3DRS_CULLMODE, D3DCULL_NONE);
    rs(D3DRS_ZENABLE, FALSE);
    rs(D3DRS_FOGENABLE, TRUE);
    rs(D3DRS_FOGCOLOR, kGreen);
    std::memcpy(&bits, &start, 4);
    rs(D3DRS_FOGSTART, bits);
    std::memcpy(&bits, &end, 4);
    rs(D3DRS_FOGEND, bits);

    rs(D3DRS_FOGVERTEXMODE, D3DFOG_NONE);
    ASSERT_EQ(device_->SetVertexShader(fvf), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(V)), D3D_OK);
    EXPECT_PIXEL(32, 32, kRed, 1) << " (no fog mode, specular alpha 0xff)";

    rs(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(V)), D3D_OK);
    EXPECT_PIXEL(32, 32, rgb(191, 64, 0), 2) << " (linear vertex fog, depth 0.25)";

    struct RV {
        float x, y, z, rhw;
        DWORD diffuse, specular;
    };
    const RV rq[4] = {{0, 0, 0.5f, 1, kRed, 0x80000000}, {64, 0, 0.5f, 1, kRed, 0x80000000},
                      {0, 64, 0.5f, 1, kRed, 0x80000000}, {64, 64, 0.5f, 1, kRed, 0x80000000}};
    ASSERT_EQ(device_->SetVertexShader(D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, rq, sizeof(RV)), D3D_OK);
    EXPECT_PIXEL(32, 32, rgb(128, 127, 0), 2) << " (XYZRHW: specular alpha 0x80)";

    for (DWORD mode : {DWORD(D3DFOG_LINEAR), DWORD(D3DFOG_EXP), DWORD(D3DFOG_EXP2)}) {
        EXPECT_EQ(device_->SetRenderState(D3DRS_FOGTABLEMODE, mode), D3DERR_INVALIDCALL);
        wine_refused("FOGTABLEMODE LINEAR/EXP/EXP2: table (pixel) fog");
    }
    rs(D3DRS_FOGENABLE, FALSE);
}

// Wine d3d8 visual.c test_shademode: FLAT gives each triangle the colour of its
// first vertex (triangle n of a strip: vertex n); GOURAUD interpolates.
// Strip tl red, tr green, bl blue, br yellow: flat -> the upper-left triangle
// red, the lower-right green; gouraud -> neither pure.
// Mutation caught: GL's last-vertex provoking convention (blue / yellow).
TEST_F(WineVisualTest, Wine_d3d8_visual_test_shademode)
{
    wine_origin("visual.c", "test_shademode");
    const RhwColorVertex strip[4] = {{0, 0, 0.5f, 1, kRed}, {64, 0, 0.5f, 1, kGreen}, {0, 64, 0.5f, 1, kBlue},
                                     {64, 64, 0.5f, 1, kYellow}};
    ASSERT_EQ(device_->SetVertexShader(kFvfRhwColor), D3D_OK);
    rs(D3DRS_SHADEMODE, D3DSHADE_FLAT);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, strip, sizeof strip[0]), D3D_OK);
    EXPECT_PIXEL(12, 12, kRed, 0) << " (flat, triangle 0)";
    EXPECT_PIXEL(52, 52, kGreen, 0) << " (flat, triangle 1)";
    rs(D3DRS_SHADEMODE, D3DSHADE_GOURAUD);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, strip, sizeof strip[0]), D3D_OK);
    EXPECT_FALSE(color_near(at(12, 12), kRed, 8)) << "gouraud interpolates";
    EXPECT_FALSE(color_near(at(52, 52), kGreen, 8));
    EXPECT_EQ(device_->SetRenderState(D3DRS_SHADEMODE, 3 /* D3DSHADE_PHONG */), D3DERR_INVALIDCALL);
    wine_refused("SHADEMODE PHONG (no D3D8 driver implements it)");
}

// Wine d3d8 visual.c alpha_test: SRCALPHA / INVSRCALPHA blending, and
// DESTALPHA on render-target textures: an X8R8G8B8 target reads as alpha 1,
// an A8R8G8B8 one returns the alpha it holds (0 after a clear with alpha 0).
// Quad 0x80ff0000 over blue: (128, 0, 127).
// Mutation caught: an X8R8G8B8 target stored as RGBA8 with the cleared alpha
// (DESTALPHA gave black there).
TEST_F(WineVisualTest, Wine_d3d8_visual_alpha_test)
{
    wine_origin("visual.c", "alpha_test");
    clear(kBlue);
    rs(D3DRS_ALPHABLENDENABLE, TRUE);
    rs(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
    rs(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
    rhw_quad(0, 0, 64, 64, 0.5f, 0x80ff0000);
    EXPECT_PIXEL(32, 32, rgb(128, 0, 127), 1);

    IDirect3DSurface8 *bb = nullptr, *ds = nullptr;
    ASSERT_EQ(device_->GetRenderTarget(&bb), D3D_OK);
    ASSERT_EQ(device_->GetDepthStencilSurface(&ds), D3D_OK);
    for (D3DFORMAT fmt : {D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8}) {
        IDirect3DTexture8 *t = nullptr;
        ASSERT_EQ(device_->CreateTexture(64, 64, 1, D3DUSAGE_RENDERTARGET, fmt, D3DPOOL_DEFAULT, &t), D3D_OK);
        IDirect3DSurface8 *level = nullptr;
        ASSERT_EQ(t->GetSurfaceLevel(0, &level), D3D_OK);
        ASSERT_EQ(device_->SetRenderTarget(level, ds), D3D_OK);
        ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0x00ff0000, 1.0f, 0), D3D_OK);
        rs(D3DRS_SRCBLEND, D3DBLEND_DESTALPHA);
        rs(D3DRS_DESTBLEND, D3DBLEND_ZERO);
        rhw_quad(0, 0, 64, 64, 0.5f, kGreen);
        const DWORD want = fmt == D3DFMT_X8R8G8B8 ? kGreen : kBlack;
        pause_scene();
        EXPECT_COLOR_NEAR(read_pixel(level, 32, 32) | 0xff000000u, want, 1) << " format " << fmt;
        resume_scene();
        ASSERT_EQ(device_->SetRenderTarget(bb, ds), D3D_OK);
        level->Release();
        t->Release();
    }
    rs(D3DRS_ALPHABLENDENABLE, FALSE);
    ds->Release();
    bb->Release();
}

// Wine d3d8 visual.c texop_test, the ops this device supports (the others are
// refused and absent from the caps: WineDeviceTest...texop_test_caps_*):
// texel (0x40, 0x80, 0xc0), TFACTOR (0x33, 0x33, 0x33), ARG1 TEXTURE, ARG2
// TFACTOR. MODULATE: x * 0x33 / 255 = (13, 26, 38); 2X (26, 51, 77); 4X
// (51, 102, 154); ADD (115, 179, 243).
// Mutation caught: MODULATE4X computed as 2X (or clamped before scaling).
TEST_F(WineVisualTest, Wine_d3d8_visual_texop_test)
{
    wine_origin("visual.c", "texop_test");
    IDirect3DTexture8 *t = make_texture(1, 1, {0xff4080c0});
    ASSERT_NE(t, nullptr);
    ASSERT_EQ(device_->SetTexture(0, t), D3D_OK);
    rs(D3DRS_TEXTUREFACTOR, 0xdd333333);
    tss(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    tss(0, D3DTSS_COLORARG2, D3DTA_TFACTOR);
    const struct {
        D3DTEXTUREOP op;
        DWORD want;
    } rows[] = {{D3DTOP_SELECTARG1, rgb(0x40, 0x80, 0xc0)}, {D3DTOP_SELECTARG2, rgb(0x33, 0x33, 0x33)},
                {D3DTOP_MODULATE, rgb(13, 26, 38)},        {D3DTOP_MODULATE2X, rgb(26, 51, 77)},
                {D3DTOP_MODULATE4X, rgb(51, 102, 154)},    {D3DTOP_ADD, rgb(115, 179, 243)}};
    for (const auto &r : rows) {
        tss(0, D3DTSS_COLOROP, r.op);
        rhw_tex_quad(0, 0, 64, 64, 0, 0, 1, 1);
        EXPECT_PIXEL(32, 32, r.want, 2) << " (D3DTOP " << r.op << ")";
    }
    tss(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    ASSERT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    t->Release();
}

// Wine d3d8 visual.c zwriteenable_test: with ZWRITEENABLE FALSE a quad passes
// the depth test but leaves the depth buffer as it was. Clear z 0.5, ZFUNC
// LESS: red at z 0.1 without depth writes, then green at z 0.3 still passes.
// Mutation caught: depth writes not masked (green failed against 0.1).
TEST_F(WineVisualTest, Wine_d3d8_visual_zwriteenable_test)
{
    wine_origin("visual.c", "zwriteenable_test");
    clear(kBlack, 0.5f);
    rs(D3DRS_ZENABLE, D3DZB_TRUE);
    rs(D3DRS_ZFUNC, D3DCMP_LESS);
    rs(D3DRS_ZWRITEENABLE, FALSE);
    rhw_quad(0, 0, 64, 64, 0.1f, kRed);
    EXPECT_PIXEL(32, 32, kRed, 0);
    rs(D3DRS_ZWRITEENABLE, TRUE);
    rhw_quad(0, 0, 64, 64, 0.3f, kGreen);
    EXPECT_PIXEL(32, 32, kGreen, 0);
    rhw_quad(0, 0, 64, 64, 0.4f, kBlue);
    EXPECT_PIXEL(32, 32, kGreen, 0) << " (0.3 was written)";
}

// Wine d3d8 visual.c offscreen_test: a render-target texture drawn into, then
// sampled on the back buffer (a render-to-texture round trip: the mirror's
// path). The texture (32x32) is cleared green, a red quad covers its left
// half; drawn over the whole back buffer with POINT filtering: left half red,
// right half green. CopyRects of the level shows the same texels; the
// viewport followed the 32x32 target and returns to 64x64.
// Mutation caught: the render target's rows flipped on read (top and bottom
// swapped: a red quad drawn into the top half showed at the bottom).
TEST_F(WineVisualTest, Wine_d3d8_visual_offscreen_test)
{
    wine_origin("visual.c", "offscreen_test");
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(32, 32, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &t), D3D_OK);
    IDirect3DSurface8 *level = nullptr, *bb = nullptr, *ds = nullptr;
    ASSERT_EQ(t->GetSurfaceLevel(0, &level), D3D_OK);
    ASSERT_EQ(device_->GetRenderTarget(&bb), D3D_OK);
    ASSERT_EQ(device_->GetDepthStencilSurface(&ds), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(level, ds), D3D_OK);
    D3DVIEWPORT8 vp = {};
    ASSERT_EQ(device_->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(vp.Width, 32u);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kGreen, 1.0f, 0), D3D_OK);
    rhw_quad(0, 0, 16, 16, 0.5f, kRed);  // the top-left quarter
    ASSERT_EQ(device_->SetRenderTarget(bb, ds), D3D_OK);
    ASSERT_EQ(device_->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(vp.Width, 64u);
    pause_scene();
    EXPECT_COLOR_NEAR(read_pixel(level, 8, 8) | 0xff000000u, kRed, 0) << " level, top-left";
    EXPECT_COLOR_NEAR(read_pixel(level, 8, 24) | 0xff000000u, kGreen, 0) << " level, bottom-left";
    resume_scene();
    ASSERT_EQ(device_->SetTexture(0, t), D3D_OK);
    tss(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    tss(0, D3DTSS_MINFILTER, D3DTEXF_POINT);
    tss(0, D3DTSS_MAGFILTER, D3DTEXF_POINT);
    rhw_tex_quad(0, 0, 64, 64, 0, 0, 1, 1);
    EXPECT_PIXEL(16, 16, kRed, 0) << " (sampled top-left)";
    EXPECT_PIXEL(16, 48, kGreen, 0);
    EXPECT_PIXEL(48, 16, kGreen, 0);
    ASSERT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    tss(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    ds->Release();
    bb->Release();
    level->Release();
    t->Release();
}

// Wine d3d8 visual.c test_max_index16's question, this project's documented
// choice (Wine accepts both outcomes): Unlock uploads only the bytes locked.
// A vertex buffer of a flat-shaded strip, all green; a lock of vertex 0 only,
// whose pointer is then used to write red into vertices 0..3: triangle 0
// (colour of vertex 0) turns red, triangle 1 (vertex 1, written outside the
// locked range) stays green.
// Mutation caught: uploading the whole buffer on every Unlock (triangle 1 red):
// a change of the documented rule must be deliberate.
TEST_F(WineVisualTest, Wine_d3d8_visual_test_max_index16_partial_lock_upload)
{
    wine_origin("visual.c", "test_max_index16");
    wine_deviation("Unlock uploads only the locked range (a documented choice, Wine accepts both outcomes)");
    const RhwColorVertex strip[4] = {{0, 0, 0.5f, 1, kGreen}, {64, 0, 0.5f, 1, kGreen}, {0, 64, 0.5f, 1, kGreen},
                                     {64, 64, 0.5f, 1, kGreen}};
    IDirect3DVertexBuffer8 *vb = nullptr;
    ASSERT_EQ(device_->CreateVertexBuffer(sizeof strip, 0, kFvfRhwColor, D3DPOOL_MANAGED, &vb), D3D_OK);
    BYTE *p = nullptr;
    ASSERT_EQ(vb->Lock(0, 0, &p, 0), D3D_OK);
    std::memcpy(p, strip, sizeof strip);
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    ASSERT_EQ(vb->Lock(0, sizeof(RhwColorVertex), &p, 0), D3D_OK);
    for (int i = 0; i < 4; ++i) reinterpret_cast<RhwColorVertex *>(p)[i].diffuse = kRed;
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    rs(D3DRS_SHADEMODE, D3DSHADE_FLAT);
    ASSERT_EQ(device_->SetVertexShader(kFvfRhwColor), D3D_OK);
    ASSERT_EQ(device_->SetStreamSource(0, vb, sizeof(RhwColorVertex)), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2), D3D_OK);
    EXPECT_PIXEL(12, 12, kRed, 0) << " (vertex 0, inside the lock)";
    EXPECT_PIXEL(52, 52, kGreen, 0) << " (vertex 1, outside the lock)";
    ASSERT_EQ(device_->SetStreamSource(0, nullptr, 0), D3D_OK);
    vb->Release();
}

// ------------------------------------------------------------ mirror paths (no Wine counterpart)

// User clip planes in world space (D3D8 fixed function): plane (1, 0, 0, 0)
// keeps world x >= 0. With the view translating x by +0.5 the kept half
// starts at NDC 0.5 (pixel 48), not at pixel 32 (a plane taken in view or clip
// space). CLIPPLANEENABLE 0xffffffff: planes 1..5 are (0, 0, 0, 0) (clip
// nothing) and bits 6..31 name no plane: the same picture. CLIPPING FALSE
// turns the planes off.
// Mutation caught: the plane applied in view space (pixel 40 drawn).
TEST_F(WineVisualTest, Wine_extra_user_clip_plane_world_space)
{
    wine_origin("none", "user clip planes rendering");
    const ColorVertex q[4] = {{-1.5f, -1, 0.5f, kRed}, {-1.5f, 1, 0.5f, kRed}, {0.5f, -1, 0.5f, kRed},
                              {0.5f, 1, 0.5f, kRed}};
    D3DXMATRIX view;
    D3DXMatrixTranslation(&view, 0.5f, 0, 0);
    transform(D3DTS_VIEW, view);
    rs(D3DRS_CULLMODE, D3DCULL_NONE);
    const float plane[4] = {1, 0, 0, 0};
    ASSERT_EQ(device_->SetClipPlane(0, plane), D3D_OK);
    ASSERT_EQ(device_->SetVertexShader(kFvfColor), D3D_OK);
    for (DWORD enable : {DWORD(D3DCLIPPLANE0), 0xffffffffu}) {
        clear(kBlack);
        rs(D3DRS_CLIPPLANEENABLE, enable);
        ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof q[0]), D3D_OK);
        EXPECT_PIXEL(40, 32, kBlack, 0) << " (world x -0.25: clipped; enable 0x" << std::hex << enable << ")";
        EXPECT_PIXEL(56, 32, kRed, 0) << " (world x 0.25: kept)";
        EXPECT_PIXEL(8, 32, kBlack, 0);
    }
    clear(kBlack);
    rs(D3DRS_CLIPPING, FALSE);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof q[0]), D3D_OK);
    EXPECT_PIXEL(40, 32, kRed, 0) << " (CLIPPING FALSE)";
    rs(D3DRS_CLIPPING, TRUE);
    rs(D3DRS_CLIPPLANEENABLE, 0);
}

// Stencil masks as a planar mirror uses them: the mirror's quad writes stencil
// 1 (REPLACE, colour writes off); the reflected scene draws only where stencil
// EQUAL 1; INCRSAT / DECR then count. Left half is the mirror.
// Mutation caught: COLORWRITEENABLE 0 ignored (the mask quad visible as blue).
TEST_F(WineVisualTest, Wine_extra_stencil_mirror_mask)
{
    wine_origin("none", "stencil rendering");
    clear(kBlack, 1.0f, 0);
    rs(D3DRS_STENCILENABLE, TRUE);
    rs(D3DRS_STENCILFUNC, D3DCMP_ALWAYS);
    rs(D3DRS_STENCILREF, 1);
    rs(D3DRS_STENCILPASS, D3DSTENCILOP_REPLACE);
    rs(D3DRS_COLORWRITEENABLE, 0);
    rhw_quad(0, 0, 32, 64, 0.5f, kBlue);
    rs(D3DRS_COLORWRITEENABLE, 0xf);
    EXPECT_PIXEL(16, 32, kBlack, 0) << " (mask only)";
    rs(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
    rs(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
    rhw_quad(0, 0, 64, 64, 0.5f, kRed);
    EXPECT_PIXEL(16, 32, kRed, 0) << " (inside the mirror)";
    EXPECT_PIXEL(48, 32, kBlack, 0) << " (outside)";
    // INCRSAT everywhere: 1 -> 2 inside, 0 -> 1 outside; then EQUAL 2 draws inside only.
    rs(D3DRS_STENCILFUNC, D3DCMP_ALWAYS);
    rs(D3DRS_STENCILPASS, D3DSTENCILOP_INCRSAT);
    rs(D3DRS_COLORWRITEENABLE, 0);
    rhw_quad(0, 0, 64, 64, 0.5f, kBlue);
    rs(D3DRS_COLORWRITEENABLE, 0xf);
    rs(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
    rs(D3DRS_STENCILREF, 2);
    rs(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
    rhw_quad(0, 0, 64, 64, 0.5f, kGreen);
    EXPECT_PIXEL(16, 32, kGreen, 0);
    EXPECT_PIXEL(48, 32, kBlack, 0);
    // DECR outside wraps 1 -> 0 -> 0xff: STENCILREF 0xff with mask 0xff matches there.
    rs(D3DRS_STENCILFUNC, D3DCMP_ALWAYS);
    rs(D3DRS_STENCILPASS, D3DSTENCILOP_DECR);
    rs(D3DRS_COLORWRITEENABLE, 0);
    rhw_quad(32, 0, 64, 64, 0.5f, kBlue);
    rhw_quad(32, 0, 64, 64, 0.5f, kBlue);
    rs(D3DRS_COLORWRITEENABLE, 0xf);
    rs(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
    rs(D3DRS_STENCILREF, 0xff);
    rs(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
    rhw_quad(0, 0, 64, 64, 0.5f, kYellow);
    EXPECT_PIXEL(48, 32, kYellow, 0) << " (DECR wrapped to 0xff)";
    EXPECT_PIXEL(16, 32, kGreen, 0);
    rs(D3DRS_STENCILENABLE, FALSE);
}

// D3DTSS_TCI_CAMERASPACEPOSITION with D3DTTFF_COUNT4 | D3DTTFF_PROJECTED (the
// mirror's projective texture lookup): the texture matrix maps camera-space
// (x, y, z, 1) to (2x + 2, -2y + 2, 0, 4); divided by q = 4 that is
// (x / 2 + 0.5, 0.5 - y / 2): the 2x2 texture (red, green / blue, yellow)
// lands on the screen quadrants. The world translation (+0.25 in x, the
// quad moved back by -0.25) shows the position is taken after the world
// transform.
// Mutation caught: the divide by q skipped (u = 2x + 2 clamps: green in the
// top-left quadrant).
TEST_F(WineVisualTest, Wine_extra_projected_cameraspace_position)
{
    wine_origin("none", "D3DTTFF_PROJECTED with D3DTSS_TCI_CAMERASPACEPOSITION");
    IDirect3DTexture8 *t = make_texture(2, 2, {kRed, kGreen, kBlue, kYellow});
    ASSERT_NE(t, nullptr);
    ASSERT_EQ(device_->SetTexture(0, t), D3D_OK);
    tss(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    tss(0, D3DTSS_MINFILTER, D3DTEXF_POINT);
    tss(0, D3DTSS_MAGFILTER, D3DTEXF_POINT);
    tss(0, D3DTSS_ADDRESSU, D3DTADDRESS_CLAMP);
    tss(0, D3DTSS_ADDRESSV, D3DTADDRESS_CLAMP);
    tss(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION);
    tss(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT4 | D3DTTFF_PROJECTED);
    const D3DXMATRIX tm(2, 0, 0, 0, 0, -2, 0, 0, 0, 0, 0, 0, 2, 2, 0, 4);
    transform(D3DTS_TEXTURE0, tm);
    D3DXMATRIX world;
    D3DXMatrixTranslation(&world, 0.25f, 0, 0);
    transform(D3DTS_WORLD, world);
    rs(D3DRS_CULLMODE, D3DCULL_NONE);
    const ColorVertex q[4] = {{-1.25f, -1, 0.5f, kWhite}, {-1.25f, 1, 0.5f, kWhite}, {0.75f, -1, 0.5f, kWhite},
                              {0.75f, 1, 0.5f, kWhite}};
    ASSERT_EQ(device_->SetVertexShader(kFvfColor), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof q[0]), D3D_OK);
    EXPECT_PIXEL(16, 16, kRed, 0);
    EXPECT_PIXEL(48, 16, kGreen, 0);
    EXPECT_PIXEL(16, 48, kBlue, 0);
    EXPECT_PIXEL(48, 48, kYellow, 0);
    tss(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE);
    tss(0, D3DTSS_TEXCOORDINDEX, 0);
    tss(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    ASSERT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    t->Release();
}

// A render-to-texture round trip as the mirror frame does it: render a
// reflected picture (world scaled by -1 in x, CULLMODE following the flipped
// winding) into a render-target texture, then draw it on the back buffer with
// projective camera-space coordinates. A red quad on the world's left side
// shows on the right after the reflection; with CULL_CW on the reflected pass
// the clockwise-on-screen front face survives.
// Mutation caught: the det -1 world not flipping the winding (the reflected
// quad culled: green everywhere).
TEST_F(WineVisualTest, Wine_extra_render_to_texture_mirror_round_trip)
{
    wine_origin("none", "render-to-texture round trip");
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(64, 64, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &t), D3D_OK);
    IDirect3DSurface8 *level = nullptr, *bb = nullptr, *ds = nullptr;
    ASSERT_EQ(t->GetSurfaceLevel(0, &level), D3D_OK);
    ASSERT_EQ(device_->GetRenderTarget(&bb), D3D_OK);
    ASSERT_EQ(device_->GetDepthStencilSurface(&ds), D3D_OK);

    // Pass 1: the reflection, into the texture.
    ASSERT_EQ(device_->SetRenderTarget(level, ds), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kGreen, 1.0f, 0), D3D_OK);
    D3DXMATRIX mirror;
    D3DXMatrixScaling(&mirror, -1, 1, 1);
    transform(D3DTS_WORLD, mirror);
    rs(D3DRS_CULLMODE, D3DCULL_CCW);  // D3D8 default: back faces are counter-clockwise on screen
    // Clockwise on screen before the reflection (tl, tr, bl as a strip): the
    // reflection makes it counter-clockwise, which D3D8 culls...
    const ColorVertex q[4] = {{-1, 1, 0.5f, kRed}, {0, 1, 0.5f, kRed}, {-1, -1, 0.5f, kRed}, {0, -1, 0.5f, kRed}};
    ASSERT_EQ(device_->SetVertexShader(kFvfColor), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof q[0]), D3D_OK);
    pause_scene();
    EXPECT_COLOR_NEAR(read_pixel(level, 48, 32) | 0xff000000u, kGreen, 0) << " culled with CULL_CCW";
    resume_scene();
    // ...so the mirror pass culls the other way.
    rs(D3DRS_CULLMODE, D3DCULL_CW);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof q[0]), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(bb, ds), D3D_OK);
    rs(D3DRS_CULLMODE, D3DCULL_CCW);
    D3DXMATRIX identity;
    D3DXMatrixIdentity(&identity);
    transform(D3DTS_WORLD, identity);

    // Pass 2: the texture through projective camera-space coordinates.
    ASSERT_EQ(device_->SetTexture(0, t), D3D_OK);
    tss(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    tss(0, D3DTSS_MINFILTER, D3DTEXF_POINT);
    tss(0, D3DTSS_MAGFILTER, D3DTEXF_POINT);
    tss(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION);
    tss(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT4 | D3DTTFF_PROJECTED);
    const D3DXMATRIX tm(2, 0, 0, 0, 0, -2, 0, 0, 0, 0, 0, 0, 2, 2, 0, 4);
    transform(D3DTS_TEXTURE0, tm);
    rs(D3DRS_CULLMODE, D3DCULL_NONE);
    const ColorVertex full[4] = {{-1, -1, 0.5f, kWhite}, {-1, 1, 0.5f, kWhite}, {1, -1, 0.5f, kWhite},
                                 {1, 1, 0.5f, kWhite}};
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, full, sizeof full[0]), D3D_OK);
    EXPECT_PIXEL(48, 32, kRed, 0) << " (reflected to the right)";
    EXPECT_PIXEL(16, 32, kGreen, 0);
    tss(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE);
    tss(0, D3DTSS_TEXCOORDINDEX, 0);
    tss(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    ASSERT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    ds->Release();
    bb->Release();
    level->Release();
    t->Release();
}

// Wine d3d8 visual.c test_sanity: a Clear reads back exactly, at a corner
// pixel too (0xffff0000 at (1, 1); 0xff00ddee at the last pixel).
TEST_F(WineVisualTest, Wine_d3d8_visual_test_sanity)
{
    wine_origin("visual.c", "test_sanity");
    clear(0xffff0000);
    EXPECT_PIXEL(1, 1, kRed, 0);
    EXPECT_EQ(device_->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    clear(0xff00ddee);
    EXPECT_PIXEL(63, 63, 0xff00ddee, 0);
}

// Wine d3d8 visual.c test_texcoordindex: stage 0 samples texture 1 with
// coordinate set 1, stage 1 adds texture 2 with set 0; then a COUNT2 texture
// matrix on stage 1 (only _11 = 1) zeroes its v. Wine's FVF has three sets
// (TEX3); the first two rows need only two, drawn here with TEX2; the third
// row (TEXCOORDINDEX 2) needs TEX3, refused by design.
// Mutation caught: TEXCOORDINDEX ignored (each stage its own set: the upper
// quadrants swap).
TEST_F(WineVisualTest, Wine_d3d8_visual_test_texcoordindex)
{
    wine_origin("visual.c", "test_texcoordindex");
    IDirect3DTexture8 *t1 = make_texture(2, 2, {0xff000000, 0xff00ff00, 0xff0000ff, 0xff00ffff});
    IDirect3DTexture8 *t2 = make_texture(2, 2, {0xff000000, 0xff0000ff, 0xffff0000, 0xffff00ff});
    ASSERT_TRUE(t1 && t2);
    struct V {
        float x, y, z, u0, v0, u1, v1;
    };
    const V quad[4] = {{-1, -1, 0, 0, 1, 0, 0}, {-1, 1, 0, 0, 0, 0, 1}, {1, -1, 0, 1, 1, 1, 0}, {1, 1, 0, 1, 0, 1, 1}};
    ASSERT_EQ(device_->SetTexture(0, t1), D3D_OK);
    ASSERT_EQ(device_->SetTexture(1, t2), D3D_OK);
    tss(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    tss(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    tss(1, D3DTSS_COLOROP, D3DTOP_ADD);
    tss(1, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    tss(1, D3DTSS_COLORARG2, D3DTA_CURRENT);
    tss(2, D3DTSS_COLOROP, D3DTOP_DISABLE);
    tss(0, D3DTSS_TEXCOORDINDEX, 1);
    tss(1, D3DTSS_TEXCOORDINDEX, 0);
    rs(D3DRS_CULLMODE, D3DCULL_NONE);
    ASSERT_EQ(device_->SetVertexShader(D3DFVF_XYZ | D3DFVF_TEX2), D3D_OK);
    clear(0xffffff00);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof quad[0]), D3D_OK);
    EXPECT_COLOR_NEAR(wine_pixel(160, 120), kBlue, 2);
    EXPECT_COLOR_NEAR(wine_pixel(480, 120), kCyan, 2);
    EXPECT_COLOR_NEAR(wine_pixel(160, 360), kRed, 2);
    EXPECT_COLOR_NEAR(wine_pixel(480, 360), kWhite, 2);

    const D3DXMATRIX mat(1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
    tss(1, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2);
    transform(D3DTS_TEXTURE1, mat);
    clear(0xffffff00);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof quad[0]), D3D_OK);
    EXPECT_COLOR_NEAR(wine_pixel(160, 120), kBlue, 2);
    EXPECT_COLOR_NEAR(wine_pixel(480, 120), kCyan, 2);
    EXPECT_COLOR_NEAR(wine_pixel(160, 360), kBlack, 2);
    EXPECT_COLOR_NEAR(wine_pixel(480, 360), kCyan, 2);

    tss(1, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE);
    EXPECT_EQ(device_->SetVertexShader(D3DFVF_XYZ | D3DFVF_TEX3), D3DERR_INVALIDCALL);
    wine_refused("FVF with 3+ texture coordinate sets (TEX3..TEX8)");
    tss(0, D3DTSS_TEXCOORDINDEX, 0);
    tss(1, D3DTSS_TEXCOORDINDEX, 1);
    tss(1, D3DTSS_COLOROP, D3DTOP_DISABLE);
    tss(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    ASSERT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    ASSERT_EQ(device_->SetTexture(1, nullptr), D3D_OK);
    t1->Release();
    t2->Release();
}

// Wine d3d8 visual.c test_pointsize: point sizes other than 1 and point
// sprites are refused by design (POINTSIZE, POINTSPRITEENABLE,
// POINTSCALEENABLE accept only their defaults); a default-size point list
// draws.
TEST_F(WineVisualTest, Wine_d3d8_visual_test_pointsize)
{
    wine_origin("visual.c", "test_pointsize");
    const float two = 2.0f;
    DWORD bits;
    std::memcpy(&bits, &two, 4);
    EXPECT_EQ(device_->SetRenderState(D3DRS_POINTSIZE, bits), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->SetRenderState(D3DRS_POINTSPRITEENABLE, TRUE), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->SetRenderState(D3DRS_POINTSCALEENABLE, TRUE), D3DERR_INVALIDCALL);
    wine_refused("POINTSIZE other than 1, point sprites, point scaling");
    const RhwColorVertex p = {32.5f, 32.5f, 0.5f, 1, kGreen};
    ASSERT_EQ(device_->SetVertexShader(kFvfRhwColor), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_POINTLIST, 1, &p, sizeof p), D3D_OK);
    EXPECT_PIXEL(32, 32, kGreen, 0);
    EXPECT_PIXEL(34, 32, kBlack, 0) << " (size 1)";
}

// Wine d3d8 visual.c add_dirty_rect_test, its rows that hold on Windows and in
// Wine (UpdateTexture from a SYSTEMMEM texture, AddDirtyRect, partial locks,
// CopyRects, MANAGED uploads, ResourceManagerDiscardBytes). Deviation, as
// Wine: UpdateTexture copies whole levels (Windows copies only the dirty
// regions) and a D3DLOCK_NO_DIRTY_UPDATE lock of a MANAGED texture uploads
// at once (Windows waits for AddDirtyRect): Wine's todo_wine rows.
// Mutation caught: UpdateTexture copying only level 0's first rows, or a
// partial LockRect of a SYSTEMMEM texture writing at the wrong offset.
TEST_F(WineVisualTest, Wine_d3d8_visual_add_dirty_rect_test)
{
    wine_origin("visual.c", "add_dirty_rect_test");
    wine_deviation("UpdateTexture copies whole levels, NO_DIRTY_UPDATE does not delay a MANAGED upload (as Wine)");
    IDirect3DTexture8 *src_red = nullptr, *src_green = nullptr, *dst1 = nullptr, *dst2 = nullptr, *managed = nullptr;
    ASSERT_EQ(device_->CreateTexture(64, 64, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &src_red), D3D_OK);
    ASSERT_EQ(device_->CreateTexture(64, 64, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &src_green), D3D_OK);
    ASSERT_EQ(device_->CreateTexture(64, 64, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &dst1), D3D_OK);
    ASSERT_EQ(device_->CreateTexture(64, 64, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &dst2), D3D_OK);
    ASSERT_EQ(device_->CreateTexture(64, 64, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &managed), D3D_OK);
    auto fill = [](IDirect3DTexture8 *t, DWORD color, DWORD flags) {
        D3DLOCKED_RECT lr;
        ASSERT_EQ(t->LockRect(0, &lr, nullptr, flags), D3D_OK);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + y * lr.Pitch)[x] = color;
        ASSERT_EQ(t->UnlockRect(0), D3D_OK);
    };
    auto draw = [&](IDirect3DTexture8 *t) {
        ASSERT_EQ(device_->SetTexture(0, t), D3D_OK);
        rhw_tex_quad(0, 0, 64, 64, 0, 0, 1, 1);
    };
    tss(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    const RECT part = {16, 16, 48, 48};
    fill(src_red, 0x00ff0000, 0);
    fill(src_green, 0x0000ff00, 0);
    ASSERT_EQ(device_->UpdateTexture(src_red, dst2), D3D_OK);
    draw(dst2);
    EXPECT_PIXEL(32, 32, kRed, 1);

    ASSERT_EQ(src_green->AddDirtyRect(&part), D3D_OK);
    ASSERT_EQ(device_->UpdateTexture(src_green, dst2), D3D_OK);
    draw(dst2);
    EXPECT_PIXEL(32, 32, kGreen, 1) << " (dirty part)";
    ASSERT_EQ(src_green->AddDirtyRect(nullptr), D3D_OK);
    ASSERT_EQ(device_->UpdateTexture(src_green, dst2), D3D_OK);
    draw(dst2);
    EXPECT_PIXEL(1, 1, kGreen, 1) << " (whole texture dirty)";

    fill(src_green, 0x000000ff, D3DLOCK_READONLY);  // a READONLY lock still writes system memory
    ASSERT_EQ(src_green->AddDirtyRect(nullptr), D3D_OK);
    ASSERT_EQ(device_->UpdateTexture(src_green, dst2), D3D_OK);
    draw(dst2);
    EXPECT_PIXEL(32, 32, kBlue, 1);
    fill(src_green, 0x00ffffff, 0);
    ASSERT_EQ(device_->UpdateTexture(src_green, dst2), D3D_OK);
    draw(dst2);
    EXPECT_PIXEL(32, 32, kWhite, 1) << " (a lock marks the texture dirty)";

    D3DLOCKED_RECT lr;
    ASSERT_EQ(src_green->LockRect(0, &lr, &part, 0), D3D_OK);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + y * lr.Pitch)[x] = 0x00ff00ff;
    ASSERT_EQ(src_green->UnlockRect(0), D3D_OK);
    ASSERT_EQ(device_->UpdateTexture(src_green, dst2), D3D_OK);
    draw(dst2);
    EXPECT_PIXEL(32, 32, kMagenta, 1) << " (partial lock)";
    EXPECT_PIXEL(1, 1, kWhite, 1);

    fill(src_red, 0x00ff0000, 0);
    fill(src_green, 0x0000ff00, 0);
    ASSERT_EQ(device_->UpdateTexture(src_green, dst1), D3D_OK);
    draw(dst1);
    EXPECT_PIXEL(32, 32, kGreen, 1);
    ASSERT_EQ(device_->UpdateTexture(src_red, dst2), D3D_OK);
    IDirect3DSurface8 *sg = nullptr, *sd2 = nullptr;
    ASSERT_EQ(src_green->GetSurfaceLevel(0, &sg), D3D_OK);
    ASSERT_EQ(dst2->GetSurfaceLevel(0, &sd2), D3D_OK);
    ASSERT_EQ(device_->CopyRects(sg, nullptr, 0, sd2, nullptr), D3D_OK);
    draw(dst2);
    EXPECT_PIXEL(32, 32, kGreen, 1) << " (CopyRects ignores dirty regions)";
    sg->Release();
    sd2->Release();

    fill(managed, 0x00ff0000, 0);
    draw(managed);
    EXPECT_PIXEL(32, 32, kRed, 1);
    fill(managed, 0x0000ff00, D3DLOCK_NO_DIRTY_UPDATE);
    ASSERT_EQ(managed->AddDirtyRect(nullptr), D3D_OK);
    draw(managed);
    EXPECT_PIXEL(32, 32, kGreen, 1) << " (AddDirtyRect uploads)";
    fill(managed, 0x000000ff, D3DLOCK_NO_DIRTY_UPDATE);
    ASSERT_EQ(device_->ResourceManagerDiscardBytes(0), D3D_OK);
    draw(managed);
    EXPECT_PIXEL(32, 32, kBlue, 1) << " (ResourceManagerDiscardBytes)";

    ASSERT_EQ(src_red->LockRect(0, &lr, nullptr, 0), D3D_OK);
    EXPECT_EQ(src_red->AddDirtyRect(nullptr), D3D_OK) << "AddDirtyRect on a locked texture";
    ASSERT_EQ(src_red->UnlockRect(0), D3D_OK);
    EXPECT_EQ(managed->AddDirtyRect(nullptr), D3D_OK);
    EXPECT_EQ(managed->AddDirtyRect(nullptr), D3D_OK) << "redundant AddDirtyRect";

    ASSERT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    tss(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    for (IDirect3DTexture8 *t : {src_red, src_green, dst1, dst2, managed}) t->Release();
}

// Wine d3d8 visual.c test_specular_lighting: a 5x5 grid of vertices at z 1
// (x, y in [-1, 1], normal (0, 0, -1), identity transforms), material specular
// white, light specular white (diffuse 0), SPECULARENABLE TRUE; the probes lie
// on grid vertices (D3D's pixel centres at integer coordinates: pixel 16 of 64
// is NDC -0.5), so the values are Wine's per-vertex ones, tolerance 1. Each
// case is a corner / edge / centre triple (Wine's nine probes are symmetric).
// Worked example, point light at the eye (att2 1), non-local viewer, vertex
// (-0.5, 0.5): d 1.2247, L (0.408, -0.408, -0.816), H = normalize(L + (0, 0,
// -1)), N.H 0.953, 0.953^30 / d^2 = 0.157 -> 0x28.
// Mutations caught (each checked): LOCALVIEWER ignored (the local-viewer rows);
// specular not attenuated (point corner 0x3c, not 0x28); the range test on the
// Manhattan distance (the range-1.2 edges black); the power clamped to >= 1
// (the power-0 rows); lighting a light behind the surface (point_side lit).
TEST_F(WineVisualTest, Wine_d3d8_visual_test_specular_lighting)
{
    wine_origin("visual.c", "test_specular_lighting");
    const int side = 5;
    NormalVertex grid[side * side];
    for (int y = 0, i = 0; y < side; ++y)
        for (int x = 0; x < side; ++x, ++i)
            grid[i] = {x * 2.0f / (side - 1) - 1.0f, y * 2.0f / (side - 1) - 1.0f, 1.0f, 0.0f, 0.0f, -1.0f};
    std::vector<WORD> idx;
    for (int y = 0; y < side - 1; ++y)
        for (int x = 0; x < side - 1; ++x) {
            const WORD a = WORD(y * side + x);
            for (WORD v : {WORD(a + 1), a, WORD(a + side), WORD(a + 1), WORD(a + side), WORD(a + side + 1)})
                idx.push_back(v);
        }
    auto light = [](D3DLIGHTTYPE type, D3DVECTOR pos, float range, float falloff, float theta, float phi) {
        D3DLIGHT8 l = {};
        l.Type = type;
        l.Specular.r = l.Specular.g = l.Specular.b = 1.0f;
        l.Position = pos;
        l.Direction.z = 1.0f;
        l.Range = range;
        l.Falloff = falloff;
        l.Attenuation2 = type == D3DLIGHT_DIRECTIONAL ? 0.0f : 1.0f;
        l.Theta = theta;
        l.Phi = phi;
        if (type == D3DLIGHT_POINT) l.Direction.z = 0.0f;
        return l;
    };
    const float pi = 3.14159265358979323846f;
    const D3DLIGHT8 directional = light(D3DLIGHT_DIRECTIONAL, {0, 0, 0}, 0, 0, 0, 0);
    const D3DLIGHT8 point = light(D3DLIGHT_POINT, {0, 0, 0}, 100.0f, 0, 0, 0);
    const D3DLIGHT8 spot = light(D3DLIGHT_SPOT, {0, 0, 0}, 100.0f, 1.0f, pi / 12.0f, pi / 3.0f);
    // Wine: "the chosen range value makes the test fail when using a manhattan
    // distance metric vs the correct euclidean distance".
    const D3DLIGHT8 point_range = light(D3DLIGHT_POINT, {0, 0, 0}, 1.2f, 0, 0, 0);
    const D3DLIGHT8 point_side = light(D3DLIGHT_POINT, {-1.1f, 0.0f, 1.1f}, 100.0f, 0, 0, 0);
    const struct {
        const D3DLIGHT8 *light;
        BOOL local_viewer;
        float power;
        int corner, edge, centre;  // grey levels
        const char *what;
    } cases[] = {
        {&directional, FALSE, 30.0f, 0xff, 0xff, 0xff, "directional"},
        {&directional, TRUE, 30.0f, 0x3c, 0x71, 0xff, "directional, local viewer"},
        {&point, FALSE, 30.0f, 0x28, 0x5a, 0xff, "point"},
        {&point, TRUE, 30.0f, 0x00, 0x07, 0xff, "point, local viewer"},
        {&spot, FALSE, 30.0f, 0x00, 0x14, 0xff, "spot"},
        {&spot, TRUE, 30.0f, 0x00, 0x02, 0xff, "spot, local viewer"},
        {&point_range, FALSE, 30.0f, 0x00, 0x5a, 0xff, "point, range 1.2"},
        {&point_side, TRUE, 0.0f, 0x00, 0x00, 0x00, "point behind the surface, power 0"},
        {&directional, FALSE, 0.0f, 0xff, 0xff, 0xff, "directional, power 0"},
        {&directional, TRUE, 0.0f, 0xff, 0xff, 0xff, "directional, local viewer, power 0"},
        {&point, FALSE, 0.0f, 0xaa, 0xcc, 0xff, "point, power 0"},
        {&point, TRUE, 0.0f, 0xaa, 0xcc, 0xff, "point, local viewer, power 0"},
        {&spot, FALSE, 0.0f, 0x00, 0x2e, 0xff, "spot, power 0"},
        {&spot, TRUE, 0.0f, 0x00, 0x2e, 0xff, "spot, local viewer, power 0"},
        {&point_range, FALSE, 0.0f, 0x00, 0xcc, 0xff, "point, range 1.2, power 0"},
    };
    rs(D3DRS_LIGHTING, TRUE);
    rs(D3DRS_CLIPPING, FALSE);
    rs(D3DRS_ZENABLE, FALSE);
    rs(D3DRS_FOGENABLE, FALSE);
    ASSERT_EQ(device_->SetVertexShader(kFvfNormal), D3D_OK);
    ASSERT_EQ(device_->LightEnable(0, TRUE), D3D_OK);
    rs(D3DRS_SPECULARENABLE, TRUE);
    for (const auto &c : cases) {
        ASSERT_EQ(device_->SetLight(0, c.light), D3D_OK) << c.what;
        rs(D3DRS_LOCALVIEWER, c.local_viewer);
        D3DMATERIAL8 m = {};
        m.Specular.r = m.Specular.g = m.Specular.b = m.Specular.a = 1.0f;
        m.Power = c.power;
        ASSERT_EQ(device_->SetMaterial(&m), D3D_OK);
        clear(kGreen);
        ASSERT_EQ(device_->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, side * side, UINT(idx.size() / 3),
                                                  idx.data(), D3DFMT_INDEX16, grid, sizeof grid[0]),
                  D3D_OK)
            << c.what;
        const Image img = grab();
        for (int py : {120, 240, 360})
            for (int px : {160, 320, 480}) {
                const int kind = (px == 320) + (py == 240);  // 0 corner, 1 edge, 2 centre
                const int g = kind == 0 ? c.corner : kind == 1 ? c.edge : c.centre;
                EXPECT_COLOR_NEAR(img.at(UINT(px * 64 / 640), UINT(py * 64 / 480)), rgb(g, g, g), 1)
                    << " " << c.what << " at Wine's (" << px << ", " << py << ")";
            }
    }
}

// Wine d3d8 visual.c depth_buffer_test: one depth buffer shared by render
// targets of different sizes (Wine's 320x240, 480x360, 640x480 are 32x32,
// 48x48, 64x64 here: the same fractions of each axis). A depth clear through
// the small target clears only the part it covers (the top-left, in D3D's row
// order, as the target's own pixels), a draw through the middle one writes
// depth 0.5 into its part; back on the back buffer (cleared blue, depth 1,
// ZWRITEENABLE FALSE, LESSEQUAL) a green quad at 0.33 and a red one at 0.66
// leave blue / green / red in the three regions (tolerance 0, as Wine).
// Mutation caught (checked): the depth-stencil surface left unattached while
// the colour target has another size (the rt1 clear and the rt2 draw never
// reach the depth buffer: red where blue and green belong).
TEST_F(WineVisualTest, Wine_d3d8_visual_depth_buffer_test)
{
    wine_origin("visual.c", "depth_buffer_test");
    const ColorVertex quad1[] = {{-1, 1, 0.33f, kGreen}, {1, 1, 0.33f, kGreen}, {-1, -1, 0.33f, kGreen},
                                 {1, -1, 0.33f, kGreen}};
    const ColorVertex quad2[] = {{-1, 1, 0.5f, kMagenta}, {1, 1, 0.5f, kMagenta}, {-1, -1, 0.5f, kMagenta},
                                 {1, -1, 0.5f, kMagenta}};
    const ColorVertex quad3[] = {{-1, 1, 0.66f, kRed}, {1, 1, 0.66f, kRed}, {-1, -1, 0.66f, kRed},
                                 {1, -1, 0.66f, kRed}};
    const DWORD expected[4][4] = {{kBlue, kBlue, kGreen, kRed},
                                  {kBlue, kBlue, kGreen, kRed},
                                  {kGreen, kGreen, kGreen, kRed},
                                  {kRed, kRed, kRed, kRed}};
    const D3DVIEWPORT8 vp = {0, 0, 64, 64, 0.0f, 1.0f};
    ASSERT_EQ(device_->SetViewport(&vp), D3D_OK);
    rs(D3DRS_ZENABLE, D3DZB_TRUE);
    rs(D3DRS_ZWRITEENABLE, TRUE);
    rs(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
    ASSERT_EQ(device_->SetVertexShader(kFvfColor), D3D_OK);
    IDirect3DSurface8 *ds = nullptr, *bb = nullptr, *rt1 = nullptr, *rt2 = nullptr, *rt3 = nullptr;
    ASSERT_EQ(device_->GetDepthStencilSurface(&ds), D3D_OK);
    ASSERT_EQ(device_->GetRenderTarget(&bb), D3D_OK);
    ASSERT_EQ(device_->CreateRenderTarget(32, 32, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, &rt1), D3D_OK);
    ASSERT_EQ(device_->CreateRenderTarget(48, 48, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, &rt2), D3D_OK);
    ASSERT_EQ(device_->CreateRenderTarget(64, 64, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, &rt3), D3D_OK);

    ASSERT_EQ(device_->SetRenderTarget(rt3, ds), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kBlue, 0.0f, 0), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(bb, ds), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kBlue, 1.0f, 0), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(rt1, ds), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kWhite, 0.0f, 0), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(rt2, ds), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad2, sizeof quad2[0]), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(bb, ds), D3D_OK);
    rs(D3DRS_ZWRITEENABLE, FALSE);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad1, sizeof quad1[0]), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad3, sizeof quad3[0]), D3D_OK);
    const Image img = grab();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const int x = 80 * (2 * j + 1), y = 60 * (2 * i + 1);
            EXPECT_COLOR_NEAR(img.at(UINT(x * 64 / 640), UINT(y * 64 / 480)), expected[i][j], 0)
                << " at Wine's (" << x << ", " << y << ")";
        }
    for (IDirect3DSurface8 *s : {ds, bb, rt1, rt2, rt3}) s->Release();
}

// Wine d3d8 visual.c depth_buffer2_test: the depth buffer cleared to 1 through
// a full-size target, to 0.5 through the back buffer (green), to 0 through a
// 48x48 target; back on the back buffer a red quad at 0.66 (LESSEQUAL,
// ZWRITEENABLE FALSE) fails everywhere: depth 0 in the 48x48 part, 0.5 outside
// it. All sixteen probes green (tolerance 0).
// In this device a depth clear is a scissored glClear of the shared buffer, so
// Wine's concern (partial copies between on- and off-screen depth) does not
// arise; the test still guards the depth test across target switches.
// Mutation caught (checked): D3DCMP_LESSEQUAL translated as GL_ALWAYS (red
// everywhere); it does not catch a depth attachment dropped for targets of
// another size (depth_buffer_test does).
TEST_F(WineVisualTest, Wine_d3d8_visual_depth_buffer2_test)
{
    wine_origin("visual.c", "depth_buffer2_test");
    const ColorVertex quad[] = {{-1, 1, 0.66f, kRed}, {1, 1, 0.66f, kRed}, {-1, -1, 0.66f, kRed},
                                {1, -1, 0.66f, kRed}};
    const D3DVIEWPORT8 vp = {0, 0, 64, 64, 0.0f, 1.0f};
    ASSERT_EQ(device_->SetViewport(&vp), D3D_OK);
    rs(D3DRS_ZENABLE, D3DZB_TRUE);
    rs(D3DRS_ZWRITEENABLE, TRUE);
    rs(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
    ASSERT_EQ(device_->SetVertexShader(kFvfColor), D3D_OK);
    IDirect3DSurface8 *ds = nullptr, *bb = nullptr, *rt1 = nullptr, *rt2 = nullptr;
    ASSERT_EQ(device_->CreateRenderTarget(64, 64, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, &rt1), D3D_OK);
    ASSERT_EQ(device_->CreateRenderTarget(48, 48, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, &rt2), D3D_OK);
    ASSERT_EQ(device_->GetDepthStencilSurface(&ds), D3D_OK);
    ASSERT_EQ(device_->GetRenderTarget(&bb), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(rt1, ds), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kBlue, 1.0f, 0), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(bb, ds), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kGreen, 0.5f, 0), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(rt2, ds), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kWhite, 0.0f, 0), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(bb, ds), D3D_OK);
    rs(D3DRS_ZWRITEENABLE, FALSE);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof quad[0]), D3D_OK);
    const Image img = grab();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const int x = 80 * (2 * j + 1), y = 60 * (2 * i + 1);
            EXPECT_COLOR_NEAR(img.at(UINT(x * 64 / 640), UINT(y * 64 / 480)), kGreen, 0)
                << " at Wine's (" << x << ", " << y << ")";
        }
    for (IDirect3DSurface8 *s : {ds, bb, rt1, rt2}) s->Release();
}

// Wine d3d8 visual.c depth_clamp_test, all of it (Wine's pixel rectangles
// scaled to 64x64): with no D3DPMISCCAPS_CLIPTLVERTS, pre-transformed quads at
// z 5 and 10 are clamped to depth 1 and pass LESSEQUAL against a clear of 1,
// with CLIPPING FALSE and TRUE alike (the full-screen 0x002b7f quad, the
// 0xf9e814 band, the two small white quads); a transformed quad at z 10 is
// clipped whatever CLIPPING says (hardware vertex processing), so the centre
// keeps 0x002b7f. Wine sets the viewport's MaxZ to 7.5 and notes that
// MinZ/MaxZ are irrelevant here: this device refuses depth ranges outside
// [0, 1] (GL clamps the range itself where native maps and then clamps, so
// the pictures would differ), and the test goes on with the range [0, 1].
// Mutation caught (checked): CLIPPING FALSE turning depth clipping off for
// transformed vertices (the z-10 quad drawn over the centre: 0x14f914).
TEST_F(WineVisualTest, Wine_d3d8_visual_depth_clamp_test)
{
    wine_origin("visual.c", "depth_clamp_test");
    D3DCAPS8 caps = {};
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    ASSERT_EQ(caps.PrimitiveMiscCaps & D3DPMISCCAPS_CLIPTLVERTS, 0u) << "the test expects no CLIPTLVERTS";
    const D3DVIEWPORT8 wide = {0, 0, 64, 64, 0.0f, 7.5f};
    EXPECT_EQ(device_->SetViewport(&wide), D3DERR_INVALIDCALL);
    D3DVIEWPORT8 vp = {};
    ASSERT_EQ(device_->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(vp.MaxZ, 1.0f) << "a refused viewport changed the state";
    wine_refused("SetViewport MaxZ 7.5: depth ranges outside [0, 1] (GL clamps the range, native maps then clamps)");

    clear(kGreen, 1.0f);
    rs(D3DRS_CLIPPING, FALSE);
    rs(D3DRS_ZENABLE, D3DZB_TRUE);
    rs(D3DRS_ZWRITEENABLE, TRUE);
    rs(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
    const float sx = 64.0f / 640.0f, sy = 64.0f / 480.0f;
    auto quad = [&](float x0, float y0, float x1, float y1, float z, DWORD c) {
        rhw_quad(x0 * sx, y0 * sy, x1 * sx, y1 * sy, z, c);
    };
    quad(0, 0, 640, 480, 5.0f, 0xff002b7f);
    quad(0, 300, 640, 360, 10.0f, 0xfff9e814);
    rs(D3DRS_CLIPPING, TRUE);
    quad(112, 108, 208, 204, 5.0f, kWhite);
    quad(42, 41, 112, 108, 10.0f, kWhite);
    rs(D3DRS_CLIPPING, FALSE);
    const ColorVertex quad5[] = {{-0.5f, 0.5f, 10.0f, 0xff14f914}, {0.5f, 0.5f, 10.0f, 0xff14f914},
                                 {-0.5f, -0.5f, 10.0f, 0xff14f914}, {0.5f, -0.5f, 10.0f, 0xff14f914}};
    const ColorVertex quad6[] = {{-1.0f, 0.5f, 10.0f, 0xfff91414}, {1.0f, 0.5f, 10.0f, 0xfff91414},
                                 {-1.0f, 0.25f, 10.0f, 0xfff91414}, {1.0f, 0.25f, 10.0f, 0xfff91414}};
    ASSERT_EQ(device_->SetVertexShader(kFvfColor), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad5, sizeof quad5[0]), D3D_OK);
    rs(D3DRS_CLIPPING, TRUE);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad6, sizeof quad6[0]), D3D_OK);
    EXPECT_COLOR_NEAR(wine_pixel(75, 75), kWhite, 1) << " (z 10, CLIPPING TRUE: clamped)";
    EXPECT_COLOR_NEAR(wine_pixel(150, 150), kWhite, 1) << " (z 5, CLIPPING TRUE: clamped)";
    EXPECT_COLOR_NEAR(wine_pixel(320, 240), 0xff002b7f, 1) << " (transformed z 10: clipped)";
    EXPECT_COLOR_NEAR(wine_pixel(320, 330), 0xfff9e814, 1) << " (z 10, CLIPPING FALSE: clamped)";
    EXPECT_COLOR_NEAR(wine_pixel(320, 150), 0xff002b7f, 1) << " (transformed band at z 10, CLIPPING TRUE: clipped; a probe Wine does not have)";
}

} // namespace
