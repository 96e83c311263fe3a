// Native D3D8 rendering rules that Wine's d3d8 visual tests (which pass on
// Windows) pin down, re-expressed on the draw fixture. Each test names the Wine
// test it follows, the expectation it takes, and the mutation it catches
// (checked once by reverting the fix).
#include "conformance_util.h"
#include "draw_fixture.h"

#include <cstring>

namespace {

using namespace d3dx_compat_test;

D3DCOLORVALUE cv(float r, float g, float b, float a = 1) { return {r, g, b, a}; }

class ConformanceRenderTest : public DrawTest {
protected:
    void set_material(const D3DMATERIAL8 &m) { ASSERT_EQ(device_->SetMaterial(&m), D3D_OK); }
    // Four vertices of layout V (a triangle strip) drawn with `fvf`.
    template <typename V>
    void full_quad(DWORD fvf, V (&v)[4])
    {
        ASSERT_EQ(device_->SetVertexShader(fvf), D3D_OK);
        ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof(V)), D3D_OK);
    }
};

// Wine d3d8 visual.c test_color_vertex (and device.c's material-source rows):
// with COLORVERTEX on, each material source falls back to the material on its
// own: a source naming COLOR1 falls back when the vertex has no DIFFUSE, one
// naming COLOR2 when it has no SPECULAR; COLOR2 is honoured when only SPECULAR
// is present.
// Mutation caught: the old rule (no DIFFUSE -> every source is the material):
// the ambient from COLOR2 came out as the material's blue instead of red.
TEST_F(ConformanceRenderTest, Wine_d3d8_visual_test_color_vertex_per_colour_fallback)
{
    wine_origin("visual.c", "test_color_vertex");
    struct V {
        float x, y, z, nx, ny, nz;
        DWORD specular;
    };
    V q[4] = {{-1, -1, 0, 0, 0, -1, 0xffff0000}, {-1, 1, 0, 0, 0, -1, 0xffff0000},
              {1, -1, 0, 0, 0, -1, 0xffff0000},  {1, 1, 0, 0, 0, -1, 0xffff0000}};
    const DWORD fvf = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_SPECULAR;
    rs(D3DRS_LIGHTING, TRUE);
    rs(D3DRS_CULLMODE, D3DCULL_NONE);
    rs(D3DRS_COLORVERTEX, TRUE);
    rs(D3DRS_AMBIENT, 0xffffffff);  // no lights: colour = emissive + ambient x Ca
    D3DMATERIAL8 m = {};
    m.Ambient = cv(0, 0, 1);
    m.Emissive = cv(0, 0, 0);

    // Ambient from COLOR2, SPECULAR present (no DIFFUSE): the vertex's red.
    set_material(m);
    rs(D3DRS_AMBIENTMATERIALSOURCE, D3DMCS_COLOR2);
    rs(D3DRS_EMISSIVEMATERIALSOURCE, D3DMCS_MATERIAL);
    full_quad(fvf, q);
    EXPECT_PIXEL(32, 32, kRed, 1) << " (AMBIENTMATERIALSOURCE COLOR2 with SPECULAR only)";

    // Emissive from COLOR1 without DIFFUSE: the material's emissive (green),
    // not the default vertex diffuse (white); ambient from the material (black).
    clear(kBlack);
    m.Ambient = cv(0, 0, 0);
    m.Emissive = cv(0, 1, 0);
    set_material(m);
    rs(D3DRS_AMBIENTMATERIALSOURCE, D3DMCS_MATERIAL);
    rs(D3DRS_EMISSIVEMATERIALSOURCE, D3DMCS_COLOR1);
    full_quad(fvf, q);
    EXPECT_PIXEL(32, 32, kGreen, 1) << " (EMISSIVEMATERIALSOURCE COLOR1 without DIFFUSE)";

    // Both at once: COLOR1 (missing) falls back, COLOR2 (present) does not.
    clear(kBlack);
    m.Ambient = cv(0, 0, 1);
    m.Emissive = cv(0, 1, 0);
    set_material(m);
    rs(D3DRS_AMBIENTMATERIALSOURCE, D3DMCS_COLOR2);
    rs(D3DRS_EMISSIVEMATERIALSOURCE, D3DMCS_COLOR1);
    full_quad(fvf, q);
    EXPECT_PIXEL(32, 32, kYellow, 1) << " (emissive green from the material + ambient red from COLOR2)";
}

// Wine d3d8 visual.c lighting_test (its non-affine world matrix rows): normals
// are transformed by the inverse transpose of the whole 4x4 world-view matrix,
// not of its 3x3. World = identity 3x3, _34 = 1, _43 = 1, _44 = 2: the 4x4
// inverse's 3x3 is diag(1, 1, 2), the 3x3's inverse is the identity. A normal
// (0, 0, -1) becomes (0, 0, -2) (NORMALIZENORMALS off), so N.L = 2 against a
// directional light along +z: 2 x 0.4 = 0.8 -> 204 (the 3x3 rule gives 102).
// Positions: (x, y, 0, 1) -> (x, y, 1, 2) -> NDC (x/2, y/2, 0.5), the quad
// spans x, y in [-2, 2] to cover the target.
// Mutation caught: the 3x3 inverse transpose (the old rule): 102 instead of 204.
TEST_F(ConformanceRenderTest, Wine_d3d8_visual_lighting_test_nonaffine_world_normals)
{
    wine_origin("visual.c", "lighting_test");
    struct V {
        float x, y, z, nx, ny, nz;
    };
    V q[4] = {{-2, -2, 0, 0, 0, -1}, {-2, 2, 0, 0, 0, -1}, {2, -2, 0, 0, 0, -1}, {2, 2, 0, 0, 0, -1}};
    rs(D3DRS_LIGHTING, TRUE);
    rs(D3DRS_CULLMODE, D3DCULL_NONE);
    rs(D3DRS_NORMALIZENORMALS, FALSE);
    D3DMATERIAL8 m = {};
    m.Diffuse = cv(1, 1, 1);
    set_material(m);
    D3DLIGHT8 l = {};
    l.Type = D3DLIGHT_DIRECTIONAL;
    l.Diffuse = cv(0.4f, 0.4f, 0.4f);
    l.Direction = {0, 0, 1};
    ASSERT_EQ(device_->SetLight(0, &l), D3D_OK);
    ASSERT_EQ(device_->LightEnable(0, TRUE), D3D_OK);
    D3DXMATRIX world;
    D3DXMatrixIdentity(&world);
    world._34 = 1.0f;
    world._43 = 1.0f;
    world._44 = 2.0f;
    transform(D3DTS_WORLD, world);
    full_quad(D3DFVF_XYZ | D3DFVF_NORMAL, q);
    EXPECT_PIXEL(32, 32, rgb(204, 204, 204), 2) << " (4x4 inverse transpose: N.L = 2)";

    // An affine world (the same 3x3, no projective column) keeps N.L = 1.
    clear(kBlack);
    D3DXMatrixIdentity(&world);
    world._43 = 0.5f;
    transform(D3DTS_WORLD, world);
    V q1[4] = {{-1, -1, 0, 0, 0, -1}, {-1, 1, 0, 0, 0, -1}, {1, -1, 0, 0, 0, -1}, {1, 1, 0, 0, 0, -1}};
    full_quad(D3DFVF_XYZ | D3DFVF_NORMAL, q1);
    EXPECT_PIXEL(32, 32, rgb(102, 102, 102), 2) << " (affine: N.L = 1)";
}

}  // namespace

namespace {

using namespace d3dx_compat_test;

// Wine d3d8 visual.c z_range_test / depth_clamp_test: this device does not
// report D3DPMISCCAPS_CLIPTLVERTS, so pre-transformed (XYZRHW) vertices with a
// depth outside [0, 1] are not clipped: their depth is clamped (z 1.5 -> 1
// passes LESSEQUAL against a clear of 1; z -0.5 -> 0).
// Mutation caught: no GL_DEPTH_CLAMP for XYZRHW draws (both quads clipped away).
TEST_F(DrawTest, Wine_d3d8_visual_depth_clamp_test_xyzrhw_depth_clamped)
{
    wine_origin("visual.c", "depth_clamp_test");
    D3DCAPS8 caps = {};
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    ASSERT_EQ(caps.PrimitiveMiscCaps & D3DPMISCCAPS_CLIPTLVERTS, 0u) << "the test assumes no CLIPTLVERTS";
    rs(D3DRS_ZENABLE, D3DZB_TRUE);
    rs(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
    rhw_quad(0, 0, 32, 64, 1.5f, kGreen);
    rhw_quad(32, 0, 64, 64, -0.5f, kRed);
    EXPECT_PIXEL(16, 32, kGreen, 1) << " (z 1.5: clamped to 1, not clipped)";
    EXPECT_PIXEL(48, 32, kRed, 1) << " (z -0.5: clamped to 0, not clipped)";
    // The clamped depth was written: a quad at z 0.1 behind the z -0.5 one fails.
    rhw_quad(32, 0, 64, 64, 0.1f, kBlue);
    EXPECT_PIXEL(48, 32, kRed, 1) << " (depth 0 written for z -0.5)";
}

// Wine d3d8 visual.c zenable_test: with ZENABLE FALSE nothing is clipped by
// depth, transformed vertices included (z 2 with identity transforms lies
// beyond the far plane).
// Mutation caught: depth clamp only for XYZRHW (the transformed quad clipped).
TEST_F(DrawTest, Wine_d3d8_visual_zenable_test_no_depth_clipping_when_zenable_false)
{
    wine_origin("visual.c", "zenable_test");
    rs(D3DRS_ZENABLE, D3DZB_FALSE);
    rs(D3DRS_CULLMODE, D3DCULL_NONE);
    const ColorVertex q[4] = {{-1, -1, 2.0f, kGreen}, {-1, 1, 2.0f, kGreen}, {1, -1, 2.0f, kGreen},
                              {1, 1, 2.0f, kGreen}};
    ASSERT_EQ(device_->SetVertexShader(kFvfColor), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof q[0]), D3D_OK);
    EXPECT_PIXEL(32, 32, kGreen, 1) << " (z 2, ZENABLE FALSE: drawn)";
    // With ZENABLE TRUE the same quad is clipped (transformed vertices are).
    clear(kBlack);
    rs(D3DRS_ZENABLE, D3DZB_TRUE);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof q[0]), D3D_OK);
    EXPECT_PIXEL(32, 32, kBlack, 1) << " (z 2, ZENABLE TRUE: clipped)";
}

}  // namespace
