// Texture stages through the public D3D8 API: every colour op with
// the args TEXTURE/DIFFUSE/CURRENT/TFACTOR on one and two stages, alpha ops,
// address modes, filters and mip levels, texture transforms, projective
// texturing with CAMERASPACEPOSITION, and the texture origin for loaded and
// rendered textures. Each test names the implementation mistake it catches.
#include "draw_fixture.h"

#include <algorithm>
#include <cstring>

using namespace d3dx_compat_test;

namespace {

int ch(DWORD c, int shift) { return int((c >> shift) & 0xff); }
// Per-channel helpers for expected values, as an 8-bit pipeline computes them.
DWORD modulate(DWORD a, DWORD b, double scale = 1)
{
    int out[3];
    for (int i = 0; i < 3; ++i) out[i] = unorm8(scale * ch(a, 16 - 8 * i) / 255.0 * ch(b, 16 - 8 * i) / 255.0);
    return rgb(out[0], out[1], out[2]);
}
DWORD add(DWORD a, DWORD b)
{
    int out[3];
    for (int i = 0; i < 3; ++i) out[i] = std::min(255, ch(a, 16 - 8 * i) + ch(b, 16 - 8 * i));
    return rgb(out[0], out[1], out[2]);
}

const DWORD kT = argb(0x80, 0x80, 0x40, 0xc0);  // the stage-0 texture (uniform)
const DWORD kU = argb(0xff, 0x10, 0xe0, 0x30);  // the stage-1 texture (uniform)
const DWORD kD = argb(0xff, 0x60, 0xa0, 0x40);  // vertex diffuse
const DWORD kF = argb(0xff, 0x20, 0x40, 0x80);  // D3DRS_TEXTUREFACTOR

class TextureTest : public DrawTest {
protected:
    void point_filter(DWORD stage)
    {
        tss(stage, D3DTSS_MINFILTER, D3DTEXF_POINT);
        tss(stage, D3DTSS_MAGFILTER, D3DTEXF_POINT);
    }
    void release(IDirect3DTexture8 *t)
    {
        for (DWORD s = 0; s < 2; ++s) EXPECT_EQ(device_->SetTexture(s, nullptr), D3D_OK);
        if (t) {
            EXPECT_EQ(t->Release(), 0u);
        }
    }
    void fullscreen(float u0 = 0, float v0 = 0, float u1 = 1, float v1 = 1, DWORD color = kWhite)
    {
        rhw_tex_quad(0, 0, float(width_), float(height_), u0, v0, u1, v1, color);
    }
    // Full-screen transformed quad (identity transforms), FVF XYZ | TEX1: texture
    // transforms are tested here, not on XYZRHW, whose D3D8 behaviour differs.
    void xyz_tex_quad(float u0, float v0, float u1, float v1)
    {
        struct V {
            float x, y, z, u, v;
        } q[4] = {{-1, 1, 0.5f, u0, v0}, {1, 1, 0.5f, u1, v0}, {-1, -1, 0.5f, u0, v1}, {1, -1, 0.5f, u1, v1}};
        ASSERT_EQ(device_->SetVertexShader(D3DFVF_XYZ | D3DFVF_TEX1), D3D_OK);
        ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof q[0]), D3D_OK);
    }
    // 2x2: top-left red, top-right green, bottom-left blue, bottom-right white.
    IDirect3DTexture8 *quadrant_texture() { return make_texture(2, 2, {kRed, kGreen, kBlue, kWhite}); }
};

struct StageSetup {
    DWORD op, arg1, arg2;
};
struct TexOpCase {
    const char *what;
    StageSetup s0, s1;
    bool stage1_texture;
    DWORD expected;
};

}  // namespace

// Catches: any D3DTOP (DISABLE, SELECTARG1/2, MODULATE, MODULATE2X, ADD) or
// D3DTA (TEXTURE, DIFFUSE, CURRENT, TFACTOR) mapped wrongly, arguments swapped,
// results not saturated, stage 1 not seeing stage 0's result as CURRENT, a
// DISABLEd stage 0 not ending the cascade.
TEST_F(TextureTest, ColorOpsAndArgsOnOneAndTwoStages)
{
    IDirect3DTexture8 *t0 = make_texture(2, 2, {kT, kT, kT, kT});
    IDirect3DTexture8 *t1 = make_texture(2, 2, {kU, kU, kU, kU});
    ASSERT_TRUE(t0 && t1);
    rs(D3DRS_TEXTUREFACTOR, kF);
    const StageSetup off = {D3DTOP_DISABLE, D3DTA_TEXTURE, D3DTA_CURRENT};
    const TexOpCase cases[] = {
        {"stage 0 DISABLE: diffuse", {D3DTOP_DISABLE, D3DTA_TEXTURE, D3DTA_DIFFUSE}, off, false, kD},
        {"SELECTARG1 TEXTURE", {D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_DIFFUSE}, off, false, kT},
        {"SELECTARG2 DIFFUSE", {D3DTOP_SELECTARG2, D3DTA_TEXTURE, D3DTA_DIFFUSE}, off, false, kD},
        {"SELECTARG1 TFACTOR", {D3DTOP_SELECTARG1, D3DTA_TFACTOR, D3DTA_DIFFUSE}, off, false, kF},
        {"SELECTARG1 CURRENT (stage 0: diffuse)", {D3DTOP_SELECTARG1, D3DTA_CURRENT, D3DTA_TEXTURE}, off, false, kD},
        {"MODULATE TEXTURE DIFFUSE", {D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_DIFFUSE}, off, false, modulate(kT, kD)},
        {"MODULATE2X", {D3DTOP_MODULATE2X, D3DTA_TEXTURE, D3DTA_DIFFUSE}, off, false, modulate(kT, kD, 2)},
        {"ADD (saturates)", {D3DTOP_ADD, D3DTA_TEXTURE, D3DTA_DIFFUSE}, off, false, add(kT, kD)},
        {"MODULATE TEXTURE TFACTOR", {D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_TFACTOR}, off, false, modulate(kT, kF)},
        {"stage 1 MODULATE CURRENT TFACTOR",
         {D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_DIFFUSE},
         {D3DTOP_MODULATE, D3DTA_CURRENT, D3DTA_TFACTOR},
         false,
         modulate(kT, kF)},
        {"stage 1 ADD CURRENT DIFFUSE",
         {D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_DIFFUSE},
         {D3DTOP_ADD, D3DTA_CURRENT, D3DTA_DIFFUSE},
         false,
         add(kT, kD)},
        {"stage 1 MODULATE2X TEXTURE CURRENT (own texture)",
         {D3DTOP_SELECTARG1, D3DTA_DIFFUSE, D3DTA_TEXTURE},
         {D3DTOP_MODULATE2X, D3DTA_TEXTURE, D3DTA_CURRENT},
         true,
         modulate(kU, kD, 2)},
        {"stage 1 SELECTARG2 CURRENT", {D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_DIFFUSE},
         {D3DTOP_SELECTARG2, D3DTA_TEXTURE, D3DTA_CURRENT}, true, modulate(kT, kD)},
        {"stage 0 DISABLE ends the cascade",
         {D3DTOP_DISABLE, D3DTA_TEXTURE, D3DTA_DIFFUSE},
         {D3DTOP_SELECTARG1, D3DTA_TFACTOR, D3DTA_CURRENT},
         false,
         kD},
    };
    for (const TexOpCase &c : cases) {
        SCOPED_TRACE(c.what);
        clear(kBlack);
        EXPECT_EQ(device_->SetTexture(0, t0), D3D_OK);
        EXPECT_EQ(device_->SetTexture(1, c.stage1_texture ? t1 : nullptr), D3D_OK);
        const StageSetup *st[2] = {&c.s0, &c.s1};
        for (DWORD s = 0; s < 2; ++s) {
            tss(s, D3DTSS_COLOROP, st[s]->op);
            tss(s, D3DTSS_COLORARG1, st[s]->arg1);
            tss(s, D3DTSS_COLORARG2, st[s]->arg2);
            tss(s, D3DTSS_TEXCOORDINDEX, 0);
            point_filter(s);
        }
        tss(0, D3DTSS_ALPHAOP, st[0]->op == D3DTOP_DISABLE ? D3DTOP_DISABLE : D3DTOP_SELECTARG1);
        tss(1, D3DTSS_ALPHAOP, st[1]->op == D3DTOP_DISABLE ? D3DTOP_DISABLE : D3DTOP_SELECTARG1);
        tss(1, D3DTSS_ALPHAARG1, D3DTA_CURRENT);
        fullscreen(0, 0, 1, 1, kD);
        EXPECT_PIXEL(32, 32, c.expected, 2);
    }
    release(nullptr);
    EXPECT_EQ(t0->Release(), 0u);
    EXPECT_EQ(t1->Release(), 0u);
}

// Catches: ALPHAOP/ALPHAARG ignored (the alpha reaches blending): white at alpha
// a over black with SRCALPHA/INVSRCALPHA shows a.
TEST_F(TextureTest, AlphaOps)
{
    IDirect3DTexture8 *t = make_texture(2, 2, {kT, kT, kT, kT});
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(device_->SetTexture(0, t), D3D_OK);
    rs(D3DRS_ALPHABLENDENABLE, TRUE);
    rs(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
    rs(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
    rs(D3DRS_TEXTUREFACTOR, argb(0x40, 0xff, 0xff, 0xff));
    tss(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    tss(0, D3DTSS_COLORARG1, D3DTA_TFACTOR);
    const struct {
        const char *what;
        DWORD op, arg1, arg2;
        int alpha;
    } cases[] = {
        {"SELECTARG1 TFACTOR", D3DTOP_SELECTARG1, D3DTA_TFACTOR, D3DTA_DIFFUSE, 0x40},
        {"SELECTARG1 TEXTURE", D3DTOP_SELECTARG1, D3DTA_TEXTURE, D3DTA_DIFFUSE, 0x80},
        {"SELECTARG2 DIFFUSE", D3DTOP_SELECTARG2, D3DTA_TEXTURE, D3DTA_DIFFUSE, 0xc0},
        {"MODULATE TEXTURE DIFFUSE", D3DTOP_MODULATE, D3DTA_TEXTURE, D3DTA_DIFFUSE, unorm8(0x80 / 255.0 * 0xc0 / 255.0)},
        {"ADD TEXTURE TFACTOR", D3DTOP_ADD, D3DTA_TEXTURE, D3DTA_TFACTOR, 0xc0},
    };
    for (const auto &c : cases) {
        SCOPED_TRACE(c.what);
        clear(kBlack);
        tss(0, D3DTSS_ALPHAOP, c.op);
        tss(0, D3DTSS_ALPHAARG1, c.arg1);
        tss(0, D3DTSS_ALPHAARG2, c.arg2);
        fullscreen(0, 0, 1, 1, argb(0xc0, 0, 0, 0));
        EXPECT_PIXEL(32, 32, rgb(c.alpha, c.alpha, c.alpha), 2);
    }
    release(t);
}

// Catches: ADDRESSU/ADDRESSV mapped to the wrong GL wrap mode, U and V swapped,
// BORDERCOLOR ignored. uv runs from -1 to 3 over the 64 pixels (16 pixels per
// repeat); probes sit at texel centres: u = -0.75, -0.25, ..., 2.75.
TEST_F(TextureTest, AddressModes)
{
    IDirect3DTexture8 *t = quadrant_texture();
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(device_->SetTexture(0, t), D3D_OK);
    point_filter(0);
    const DWORD border = kMagenta;
    tss(0, D3DTSS_BORDERCOLOR, border);
    // Texel index (0/1) per probe for each mode; -1 = border.
    auto texel = [](D3DTEXTUREADDRESS mode, int i) {
        static const int wrap[8] = {0, 1, 0, 1, 0, 1, 0, 1}, clamp[8] = {0, 0, 0, 1, 1, 1, 1, 1},
                         mirror[8] = {1, 0, 0, 1, 1, 0, 0, 1}, bord[8] = {-1, -1, 0, 1, -1, -1, -1, -1};
        switch (mode) {
        case D3DTADDRESS_WRAP: return wrap[i];
        case D3DTADDRESS_CLAMP: return clamp[i];
        case D3DTADDRESS_MIRROR: return mirror[i];
        default: return bord[i];
        }
    };
    const DWORD texels[2][2] = {{kRed, kGreen}, {kBlue, kWhite}};  // [row][column]
    const D3DTEXTUREADDRESS pairs[][2] = {{D3DTADDRESS_WRAP, D3DTADDRESS_WRAP},     {D3DTADDRESS_CLAMP, D3DTADDRESS_CLAMP},
                                          {D3DTADDRESS_MIRROR, D3DTADDRESS_MIRROR}, {D3DTADDRESS_BORDER, D3DTADDRESS_BORDER},
                                          {D3DTADDRESS_WRAP, D3DTADDRESS_CLAMP},    {D3DTADDRESS_MIRROR, D3DTADDRESS_BORDER}};
    for (const auto &p : pairs) {
        SCOPED_TRACE(testing::Message() << "ADDRESSU " << int(p[0]) << ", ADDRESSV " << int(p[1]));
        clear(kBlack);
        tss(0, D3DTSS_ADDRESSU, p[0]);
        tss(0, D3DTSS_ADDRESSV, p[1]);
        fullscreen(-1, -1, 3, 3);
        const Image img = grab();
        ASSERT_EQ(img.width, 64u);
        int failures = 0;
        for (int j = 0; j < 8; ++j) {
            for (int i = 0; i < 8; ++i) {
                const int tx = texel(p[0], i), ty = texel(p[1], j);
                const DWORD want = (tx < 0 || ty < 0) ? border : texels[ty][tx];
                const UINT x = 4 + 8 * i, y = 4 + 8 * j;
                const auto r = color_near(img.at(x, y), want, 0);
                if (!r && failures++ < 4) ADD_FAILURE() << "at (" << x << ", " << y << "): " << r.message();
            }
        }
        EXPECT_EQ(failures, 0);
    }
    release(t);
}

// Catches: MAGFILTER POINT/LINEAR swapped or ignored: a 2x2 checker magnified
// to 64x64 gives hard edges with POINT and the bilinear blend with LINEAR.
TEST_F(TextureTest, MagFilterPointVersusLinear)
{
    IDirect3DTexture8 *t = make_texture(2, 2, {kBlack, kWhite, kWhite, kBlack});
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(device_->SetTexture(0, t), D3D_OK);
    point_filter(0);
    fullscreen();
    EXPECT_PIXEL(30, 16, kBlack, 0) << " (POINT: u 0.47 is texel 0)";
    EXPECT_PIXEL(34, 16, kWhite, 0);
    tss(0, D3DTSS_MAGFILTER, D3DTEXF_LINEAR);
    tss(0, D3DTSS_MINFILTER, D3DTEXF_LINEAR);
    fullscreen();
    EXPECT_PIXEL(16, 16, kBlack, 1) << " (LINEAR at a texel centre)";
    // u = 30/64: 0.9375 texels, 0.4375 of the way from texel 0's centre to texel 1's.
    EXPECT_PIXEL(30, 16, rgb(112, 112, 112), 3);
    EXPECT_PIXEL(32, 32, rgb(128, 128, 128), 3) << " (the four texels' average)";
    release(t);
}

// Catches: MIPFILTER ignored (D3D8's default NONE samples level 0 only), the
// wrong level for a minified quad, or levels uploaded in the wrong order.
// 32x32 texture, level i uniform colour; quads of 32, 16, 8, 4 pixels: lod 0..3.
TEST_F(TextureTest, MipFilterSelectsTheLevel)
{
    const std::vector<DWORD> levels = {kRed, kGreen, kBlue, kWhite, kYellow, kCyan};
    IDirect3DTexture8 *t = make_mip_texture(32, 32, levels);
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(device_->SetTexture(0, t), D3D_OK);
    point_filter(0);
    auto draw_quads = [&] {
        clear(kBlack);
        rhw_tex_quad(0, 0, 32, 32, 0, 0, 1, 1);
        rhw_tex_quad(32, 0, 48, 16, 0, 0, 1, 1);
        rhw_tex_quad(32, 32, 40, 40, 0, 0, 1, 1);
        rhw_tex_quad(48, 32, 52, 36, 0, 0, 1, 1);
    };
    draw_quads();
    for (auto p : {std::make_pair(16, 16), std::make_pair(40, 8), std::make_pair(36, 36), std::make_pair(50, 34)})
        EXPECT_PIXEL(p.first, p.second, kRed, 0) << " (default MIPFILTER NONE: level 0)";
    for (DWORD filter : {DWORD(D3DTEXF_POINT), DWORD(D3DTEXF_LINEAR)}) {
        SCOPED_TRACE(testing::Message() << "MIPFILTER " << filter);
        tss(0, D3DTSS_MIPFILTER, filter);
        draw_quads();
        const int tol = filter == D3DTEXF_POINT ? 0 : 4;
        EXPECT_PIXEL(16, 16, kRed, tol) << " (lod 0)";
        EXPECT_PIXEL(40, 8, kGreen, tol) << " (lod 1)";
        EXPECT_PIXEL(36, 36, kBlue, tol) << " (lod 2)";
        EXPECT_PIXEL(50, 34, kWhite, tol) << " (lod 3)";
    }
    release(t);
}

// Catches: ANISOTROPIC refused or MAXANISOTROPY rejected (both are part of the subset).
TEST_F(TextureTest, AnisotropicFilterAccepted)
{
    IDirect3DTexture8 *t = make_mip_texture(8, 8, {kGreen, kGreen, kGreen, kGreen});
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(device_->SetTexture(0, t), D3D_OK);
    tss(0, D3DTSS_MINFILTER, D3DTEXF_ANISOTROPIC);
    tss(0, D3DTSS_MAGFILTER, D3DTEXF_ANISOTROPIC);
    tss(0, D3DTSS_MIPFILTER, D3DTEXF_LINEAR);
    tss(0, D3DTSS_MAXANISOTROPY, 4);
    DWORD v = 0;
    EXPECT_EQ(device_->GetTextureStageState(0, D3DTSS_MAXANISOTROPY, &v), D3D_OK);
    EXPECT_EQ(v, 4u);
    fullscreen();
    EXPECT_PIXEL(32, 32, kGreen, 1);
    release(t);
}

// Catches: a loaded texture's v flipped (v = 0 is the top row, LockRect row 0).
TEST_F(TextureTest, LoadedTextureVZeroIsTheTopRow)
{
    IDirect3DTexture8 *t = quadrant_texture();
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(device_->SetTexture(0, t), D3D_OK);
    point_filter(0);
    fullscreen();
    EXPECT_PIXEL(16, 16, kRed, 0);
    EXPECT_PIXEL(48, 16, kGreen, 0);
    EXPECT_PIXEL(16, 48, kBlue, 0);
    EXPECT_PIXEL(48, 48, kWhite, 0);
    // The same through the transformed path with D3D UVs.
    clear(kBlack);
    struct V {
        float x, y, z, u, v;
    } q[4] = {{-1, 1, 0.5f, 0, 0}, {1, 1, 0.5f, 1, 0}, {-1, -1, 0.5f, 0, 1}, {1, -1, 0.5f, 1, 1}};
    ASSERT_EQ(device_->SetVertexShader(D3DFVF_XYZ | D3DFVF_TEX1), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof q[0]), D3D_OK);
    EXPECT_PIXEL(16, 16, kRed, 0);
    EXPECT_PIXEL(48, 48, kWhite, 0);
    release(t);
}

// Catches: a render-target texture sampled upside down (the quadrant test):
// an asymmetric 4-quadrant pattern drawn into a render-target texture with
// SetRenderTarget, then sampled with D3D UVs onto the back buffer.
TEST_F(TextureTest, RenderedTextureQuadrantsKeepTheirPlace)
{
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(32, 32, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &t), D3D_OK);
    IDirect3DSurface8 *rt = nullptr, *bb = nullptr, *ds = nullptr;
    ASSERT_EQ(t->GetSurfaceLevel(0, &rt), D3D_OK);
    ASSERT_EQ(device_->GetRenderTarget(&bb), D3D_OK);
    ASSERT_EQ(device_->GetDepthStencilSurface(&ds), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(rt, nullptr), D3D_OK);
    rs(D3DRS_ZENABLE, D3DZB_FALSE);
    EXPECT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, kBlack, 1.0f, 0), D3D_OK);
    rhw_quad(0, 0, 16, 16, 0.5f, kRed);
    rhw_quad(16, 0, 32, 16, 0.5f, kGreen);
    rhw_quad(0, 16, 16, 32, 0.5f, kBlue);
    rhw_quad(16, 16, 32, 32, 0.5f, kWhite);
    // A transformed triangle in the top-left corner (clip-space y up), yellow.
    const ColorVertex tri[3] = {{-1, 1, 0.5f, kYellow}, {-0.5f, 1, 0.5f, kYellow}, {-1, 0.5f, 0.5f, kYellow}};
    ASSERT_EQ(device_->SetVertexShader(kFvfColor), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, tri, sizeof tri[0]), D3D_OK);
    const Image in_rt = grab(rt);
    ASSERT_EQ(in_rt.width, 32u);
    EXPECT_COLOR_NEAR(in_rt.at(1, 1), kYellow, 0) << " (the transformed triangle is at the render target's top-left)";
    EXPECT_COLOR_NEAR(in_rt.at(8, 24), kBlue, 0);
    ASSERT_EQ(device_->SetRenderTarget(bb, ds), D3D_OK);
    rs(D3DRS_ZENABLE, D3DZB_TRUE);
    EXPECT_EQ(device_->SetTexture(0, t), D3D_OK);
    point_filter(0);
    fullscreen();
    EXPECT_PIXEL(2, 2, kYellow, 0) << " (the corner triangle at the top-left)";
    EXPECT_PIXEL(24, 24, kRed, 0);
    EXPECT_PIXEL(48, 16, kGreen, 0);
    EXPECT_PIXEL(16, 48, kBlue, 0);
    EXPECT_PIXEL(48, 48, kWhite, 0);
    release(nullptr);
    rt->Release();
    bb->Release();
    ds->Release();
    EXPECT_EQ(t->Release(), 0u);
}

// Catches: a 2D coordinate taken as (u, v, 0, 1) instead of D3D's (u, v, 1, 0):
// COUNT2 with D3DTS_TEXTURE0 translating by _31 (the third row) moves u by 0.5.
TEST_F(TextureTest, TextureTransformCount2TranslatesByTheThirdRow)
{
    IDirect3DTexture8 *t = quadrant_texture();
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(device_->SetTexture(0, t), D3D_OK);
    point_filter(0);
    D3DXMATRIX m;
    D3DXMatrixIdentity(&m);
    m._31 = 0.5f;
    transform(D3DTS_TEXTURE0, m);
    D3DXMATRIX back;
    EXPECT_EQ(device_->GetTransform(D3DTS_TEXTURE0, &back), D3D_OK);
    EXPECT_EQ(back._31, 0.5f);
    tss(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT2);
    xyz_tex_quad(0.25f, 0.25f, 0.25f, 0.25f);  // uv (0.25, 0.25) everywhere
    EXPECT_PIXEL(32, 32, kGreen, 0) << " (uv (0.75, 0.25))";
    tss(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE);
    xyz_tex_quad(0.25f, 0.25f, 0.25f, 0.25f);
    EXPECT_PIXEL(32, 32, kRed, 0) << " (DISABLE: no transform)";
    release(t);
}

// Catches: projective texturing wrong in any part of the mirror's recipe:
// CAMERASPACEPOSITION not camera space, D3DTS_TEXTURE0 not applied to (x, y, z, 1),
// PROJECTED not dividing by the 4th component, or dividing per vertex (affine)
// instead of per pixel. A slanted quad (camera z from 1 at the left to 3 at the
// right) fills the screen under a 90-degree perspective; the texture matrix gives
// u = 0.25 x/z + 0.5, v = -0.25 y/z + 0.5, i.e. u = 0.25 ndc_x + 0.5. A 4x4
// texture: pixel (16, 16) -> uv (0.375, 0.375) = texel (1, 1); (40, 16) -> u
// 0.5625 = texel 2 (a per-vertex divide gives u 0.43 = texel 1 there).
TEST_F(TextureTest, ProjectiveTexturingCameraSpacePositionCount4Projected)
{
    std::vector<DWORD> texels(16);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) texels[y * 4 + x] = rgb(0x20 + 0x40 * x, 0x20 + 0x40 * y, 0x80);
    IDirect3DTexture8 *t = make_texture(4, 4, texels);
    ASSERT_NE(t, nullptr);
    D3DXMATRIX proj;
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 2, 1, 0.5f, 10);
    transform(D3DTS_PROJECTION, proj);
    D3DXMATRIX tm;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) tm.m[r][c] = 0;
    tm._11 = 0.25f;   // s = 0.25 x + 0.5 z
    tm._22 = -0.25f;  // t = -0.25 y + 0.5 z
    tm._31 = 0.5f;
    tm._32 = 0.5f;
    tm._34 = 1;  // q = z
    transform(D3DTS_TEXTURE0, tm);
    EXPECT_EQ(device_->SetTexture(0, t), D3D_OK);
    point_filter(0);
    tss(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION);
    tss(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT4 | D3DTTFF_PROJECTED);
    tss(0, D3DTSS_ADDRESSU, D3DTADDRESS_CLAMP);
    tss(0, D3DTSS_ADDRESSV, D3DTADDRESS_CLAMP);
    // Two views: identity, and a view translating z by +1 with the geometry at
    // world z - 1 (same camera-space positions; world-space coordinates would differ).
    for (float dz : {0.0f, 1.0f}) {
        SCOPED_TRACE(testing::Message() << "view translation z " << dz);
        D3DXMATRIX view;
        D3DXMatrixTranslation(&view, 0, 0, dz);
        transform(D3DTS_VIEW, view);
        clear(kBlack);
        const float z0 = 1 - dz, z1 = 3 - dz;
        const D3DVECTOR q[4] = {{-1, 1, z0}, {3, 3, z1}, {-1, -1, z0}, {3, -3, z1}};
        ASSERT_EQ(device_->SetVertexShader(D3DFVF_XYZ), D3D_OK);
        ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof q[0]), D3D_OK);
        const struct {
            int x, y, tx, ty;
        } probes[] = {{16, 16, 1, 1}, {48, 16, 2, 1}, {16, 48, 1, 2}, {48, 48, 2, 2}, {40, 16, 2, 1}, {24, 48, 1, 2}};
        for (const auto &p : probes) EXPECT_PIXEL(p.x, p.y, texels[p.ty * 4 + p.tx], 0);
    }
    release(t);
}

// Catches: COUNT3 | PROJECTED not dividing by the third component. A 2D
// coordinate is (u, v, 1, 0); with _33 = 2 the third output is q = 2, so uv
// (0.75, 0.75) samples at (0.375, 0.375): texel (0, 0).
TEST_F(TextureTest, TextureTransformCount3Projected)
{
    IDirect3DTexture8 *t = quadrant_texture();
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(device_->SetTexture(0, t), D3D_OK);
    point_filter(0);
    D3DXMATRIX m;
    D3DXMatrixIdentity(&m);
    m._33 = 2;
    transform(D3DTS_TEXTURE0, m);
    tss(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT3 | D3DTTFF_PROJECTED);
    xyz_tex_quad(0.75f, 0.75f, 0.75f, 0.75f);
    EXPECT_PIXEL(32, 32, kRed, 0);
    tss(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT3);
    xyz_tex_quad(0.75f, 0.75f, 0.75f, 0.75f);
    EXPECT_PIXEL(32, 32, kWhite, 0) << " (not projected)";
    release(t);
}

// Catches: a stage whose op reads TEXTURE with no texture bound producing black
// (or sampling another unit). docs/fixed-function.md's decision (Wine's
// is_invalid_op, what drivers show): such a stage passes CURRENT through.
TEST_F(TextureTest, StageReadingAnUnboundTexturePassesCurrent)
{
    IDirect3DTexture8 *t = make_texture(2, 2, {kT, kT, kT, kT});
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(device_->SetTexture(0, t), D3D_OK);
    tss(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    tss(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    tss(1, D3DTSS_COLOROP, D3DTOP_MODULATE);  // stage 1: no texture
    tss(1, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    tss(1, D3DTSS_COLORARG2, D3DTA_CURRENT);
    tss(1, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
    tss(1, D3DTSS_ALPHAARG1, D3DTA_CURRENT);
    fullscreen(0, 0, 1, 1, kD);
    EXPECT_PIXEL(32, 32, kT, 2);
    release(t);
}
