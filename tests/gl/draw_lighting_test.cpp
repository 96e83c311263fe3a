// Per-vertex lighting through the public D3D8 API, against values
// worked out by hand from the D3D8 SDK's lighting equations
// (docs/fixed-function.md, "Lighting"). The geometry is symmetric so that all
// four vertices of the full-screen quad get the same colour: the probe at the
// centre then equals the per-vertex value exactly (no interpolation error).
//
// Scene: identity world/view/projection; a quad at camera-space z = 0.5 with
// corners (±1, ±1, 0.5) and normal (0, 0, -1) (towards the camera).
#include "draw_fixture.h"

#include <cmath>

using namespace d3dx_compat_test;

namespace {

const double kSqrt6 = std::sqrt(6.0);
// A light at (0, 0, -1.5): every corner is at d = sqrt(1 + 1 + 4) = sqrt(6) with N.L = 2 / sqrt(6).
const double kCornerDistance = kSqrt6, kCornerNdotL = 2.0 / kSqrt6;

D3DCOLORVALUE cv(float r, float g, float b, float a = 1) { return {r, g, b, a}; }

class LightingTest : public DrawTest {
protected:
    void SetUp() override
    {
        DrawTest::SetUp();
        if (!device_) return;
        rs(D3DRS_LIGHTING, TRUE);
        material_ = {};
        material_.Diffuse = cv(1, 0, 0);
    }
    void set_material() { EXPECT_EQ(device_->SetMaterial(&material_), D3D_OK); }
    void light(DWORD index, const D3DLIGHT8 &l)
    {
        EXPECT_EQ(device_->SetLight(index, &l), D3D_OK);
        EXPECT_EQ(device_->LightEnable(index, TRUE), D3D_OK);
    }
    static D3DLIGHT8 directional(float dx, float dy, float dz, D3DCOLORVALUE diffuse = cv(1, 1, 1))
    {
        D3DLIGHT8 l = {};
        l.Type = D3DLIGHT_DIRECTIONAL;
        l.Diffuse = diffuse;
        l.Direction = {dx, dy, dz};
        return l;
    }
    static D3DLIGHT8 point_at_minus_1_5(float a0, float a1, float a2, float range)
    {
        D3DLIGHT8 l = {};
        l.Type = D3DLIGHT_POINT;
        l.Diffuse = cv(1, 1, 1);
        l.Position = {0, 0, -1.5f};
        l.Attenuation0 = a0;
        l.Attenuation1 = a1;
        l.Attenuation2 = a2;
        l.Range = range;
        return l;
    }
    // Full-screen quad; normal n for every vertex.
    void draw(float nx = 0, float ny = 0, float nz = -1)
    {
        set_material();
        const NormalVertex v[4] = {{-1, 1, 0.5f, nx, ny, nz}, {1, 1, 0.5f, nx, ny, nz}, {-1, -1, 0.5f, nx, ny, nz},
                                   {1, -1, 0.5f, nx, ny, nz}};
        ASSERT_EQ(device_->SetVertexShader(kFvfNormal), D3D_OK);
        ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
    }
    void draw_with_diffuse(DWORD color)
    {
        set_material();
        struct V {
            float x, y, z, nx, ny, nz;
            DWORD c;
        } v[4] = {{-1, 1, 0.5f, 0, 0, -1, color}, {1, 1, 0.5f, 0, 0, -1, color}, {-1, -1, 0.5f, 0, 0, -1, color},
                  {1, -1, 0.5f, 0, 0, -1, color}};
        ASSERT_EQ(device_->SetVertexShader(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE), D3D_OK);
        ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
    }
    D3DMATERIAL8 material_;
};

}  // namespace

// Catches: L taken as +Direction instead of -normalize(Direction); Direction not
// normalized (D3D8: it need not be); lights not summed.
TEST_F(LightingTest, DirectionalLightsSum)
{
    material_.Diffuse = cv(0.4f, 1, 0);
    light(0, directional(0, -1, 1));                   // L = (0, 1, -1)/sqrt2: N.L = 0.7071
    light(1, directional(0, 0, 5, cv(0.5f, 0, 0)));    // L = (0, 0, -1): N.L = 1
    draw();
    const double nl0 = 1 / std::sqrt(2.0);
    EXPECT_PIXEL(32, 32, rgb(unorm8(0.4 * (nl0 + 0.5)), unorm8(nl0), 0), 2);
    // A light pointing away from the surface (N.L < 0) adds nothing.
    clear(kBlack);
    EXPECT_EQ(device_->LightEnable(1, FALSE), D3D_OK);
    light(0, directional(0, 0, -1));
    draw();
    EXPECT_PIXEL(32, 32, kBlack, 1);
}

// Catches: attenuation 1/(a0 + a1 d + a2 d^2) computed with the wrong d or terms.
TEST_F(LightingTest, PointLightAttenuation)
{
    light(0, point_at_minus_1_5(0, 0.5f, 0, 10));
    draw();
    EXPECT_PIXEL(32, 32, rgb(unorm8(kCornerNdotL / (0.5 * kCornerDistance)), 0, 0), 2);  // 2/3 -> 170
    clear(kBlack);
    light(0, point_at_minus_1_5(1, 0, 0.25f, 10));
    draw();
    EXPECT_PIXEL(32, 32, rgb(unorm8(kCornerNdotL / (1 + 0.25 * 6)), 0, 0), 2);  // 0.327 -> 83
}

// Catches: Range ignored, or compared with d^2 / a different distance.
TEST_F(LightingTest, PointLightRange)
{
    light(0, point_at_minus_1_5(1, 0, 0, 2.4f));  // d = 2.449 > 2.4: no light
    draw();
    EXPECT_PIXEL(32, 32, kBlack, 1);
    clear(kBlack);
    light(0, point_at_minus_1_5(1, 0, 0, 2.5f));  // d < 2.5: lit
    draw();
    EXPECT_PIXEL(32, 32, rgb(unorm8(kCornerNdotL), 0, 0), 2);
}

// Catches: the spot cone (Theta, Phi are full angles: cos(Theta/2), cos(Phi/2)),
// the falloff between them, or rho computed with the wrong sign.
// rho = cos(angle between the spot axis and the light->vertex ray) = 2/sqrt6 (35.26 degrees).
TEST_F(LightingTest, SpotLightInsideBetweenOutside)
{
    const double rho = 2.0 / kSqrt6;
    const double deg = D3DX_PI / 180.0;
    struct {
        const char *what;
        float theta_deg, phi_deg;
        double spot;
    } cases[] = {
        {"inside the inner cone", 80, 100, 1.0},
        {"between the cones", 60, 80, (rho - std::cos(40 * deg)) / (std::cos(30 * deg) - std::cos(40 * deg))},
        {"outside the outer cone", 40, 60, 0.0},
    };
    for (const auto &c : cases) {
        SCOPED_TRACE(c.what);
        clear(kBlack);
        D3DLIGHT8 l = point_at_minus_1_5(1, 0, 0, 10);
        l.Type = D3DLIGHT_SPOT;
        l.Direction = {0, 0, 1};
        l.Theta = float(c.theta_deg * deg);
        l.Phi = float(c.phi_deg * deg);
        l.Falloff = 1;
        light(0, l);
        draw();
        EXPECT_PIXEL(32, 32, rgb(unorm8(kCornerNdotL * c.spot), 0, 0), 2);  // 208, 105, 0
    }
}

// Catches: the halfway vector with the wrong viewer (LOCALVIEWER TRUE: -P/|P|;
// FALSE: (0, 0, -1)), Power not applied, SPECULARENABLE ignored.
// Light (0, 0, -1) head-on. LOCALVIEWER TRUE at a corner P = (±1, ±1, 0.5):
// V + L = (∓2/3, ∓2/3, -4/3), N.H = (4/3)/sqrt(8/3) = 0.8165; ^10 = 0.1317.
TEST_F(LightingTest, SpecularLocalViewerAndPower)
{
    material_.Diffuse = cv(0, 0, 0);
    material_.Specular = cv(0, 0, 1);
    material_.Power = 10;
    D3DLIGHT8 l = directional(0, 0, 1, cv(0, 0, 0));
    l.Specular = cv(1, 1, 1);
    light(0, l);
    rs(D3DRS_SPECULARENABLE, TRUE);
    DWORD local = 0;
    EXPECT_EQ(device_->GetRenderState(D3DRS_LOCALVIEWER, &local), D3D_OK);
    EXPECT_EQ(local, DWORD(TRUE)) << "D3D8's default";
    draw();
    EXPECT_PIXEL(32, 32, rgb(0, 0, unorm8(std::pow(4.0 / 3.0 / std::sqrt(8.0 / 3.0), 10))), 2);  // 34
    clear(kBlack);
    rs(D3DRS_LOCALVIEWER, FALSE);
    draw();
    EXPECT_PIXEL(32, 32, rgb(0, 0, 255), 1) << " (H = (0, 0, -1) = N)";
    clear(kBlack);
    rs(D3DRS_SPECULARENABLE, FALSE);
    draw();
    EXPECT_PIXEL(32, 32, kBlack, 1) << " (SPECULARENABLE FALSE)";
}

// Catches: D3DRS_AMBIENT or a light's ambient term not added (Ca * (Ga + sum La)).
TEST_F(LightingTest, AmbientGlobalAndPerLight)
{
    material_.Diffuse = cv(0, 0, 0);
    material_.Ambient = cv(1, 1, 1);
    rs(D3DRS_AMBIENT, 0x00402010);
    draw();
    EXPECT_PIXEL(32, 32, rgb(0x40, 0x20, 0x10), 1) << " (no light enabled: global ambient only)";
    clear(kBlack);
    D3DLIGHT8 l = directional(0, 0, 1, cv(0, 0, 0));
    l.Ambient = cv(0, 0.25f, 0);
    light(0, l);
    draw();
    EXPECT_PIXEL(32, 32, rgb(0x40, unorm8(0x20 / 255.0 + 0.25), 0x10), 2);
}

// Catches: the emissive term missing.
TEST_F(LightingTest, Emissive)
{
    material_.Diffuse = cv(0, 0, 0);
    material_.Emissive = cv(0, 0.5f, 1);
    draw();
    EXPECT_PIXEL(32, 32, rgb(0, 128, 255), 1);
}

// Catches: COLORVERTEX / D3DRS_*MATERIALSOURCE ignored (D3D8 defaults: COLORVERTEX
// TRUE, DIFFUSEMATERIALSOURCE COLOR1: with a DIFFUSE in the FVF the vertex colour
// is the diffuse reflectance).
TEST_F(LightingTest, MaterialSources)
{
    light(0, directional(0, 0, 1));  // N.L = 1
    draw_with_diffuse(kGreen);
    EXPECT_PIXEL(32, 32, kGreen, 1) << " (default: diffuse from COLOR1)";
    clear(kBlack);
    rs(D3DRS_DIFFUSEMATERIALSOURCE, D3DMCS_MATERIAL);
    draw_with_diffuse(kGreen);
    EXPECT_PIXEL(32, 32, kRed, 1) << " (DIFFUSEMATERIALSOURCE MATERIAL)";
    clear(kBlack);
    rs(D3DRS_DIFFUSEMATERIALSOURCE, D3DMCS_COLOR1);
    rs(D3DRS_COLORVERTEX, FALSE);
    draw_with_diffuse(kGreen);
    EXPECT_PIXEL(32, 32, kRed, 1) << " (COLORVERTEX FALSE)";
    clear(kBlack);
    rs(D3DRS_COLORVERTEX, TRUE);
    rs(D3DRS_DIFFUSEMATERIALSOURCE, D3DMCS_MATERIAL);
    rs(D3DRS_EMISSIVEMATERIALSOURCE, D3DMCS_COLOR1);
    EXPECT_EQ(device_->LightEnable(0, FALSE), D3D_OK);
    draw_with_diffuse(rgb(0, 0, 0x80));
    EXPECT_PIXEL(32, 32, rgb(0, 0, 0x80), 1) << " (EMISSIVEMATERIALSOURCE COLOR1)";
    clear(kBlack);
    rs(D3DRS_EMISSIVEMATERIALSOURCE, D3DMCS_MATERIAL);
    rs(D3DRS_AMBIENTMATERIALSOURCE, D3DMCS_COLOR1);
    rs(D3DRS_AMBIENT, 0x00ffffff);
    draw_with_diffuse(rgb(0x40, 0x80, 0));
    EXPECT_PIXEL(32, 32, rgb(0x40, 0x80, 0), 1) << " (AMBIENTMATERIALSOURCE COLOR1 x AMBIENT white)";
}

// Catches: normals always normalized (D3D8 leaves them as given unless
// NORMALIZENORMALS), or never.
TEST_F(LightingTest, NormalizeNormals)
{
    material_.Diffuse = cv(1, 1, 1);
    light(0, directional(0, 0, 1, cv(0.4f, 0.4f, 0.4f)));
    draw(0, 0, -2);
    EXPECT_PIXEL(32, 32, rgb(204, 204, 204), 2) << " (|N| = 2: N.L = 2)";
    clear(kBlack);
    rs(D3DRS_NORMALIZENORMALS, TRUE);
    draw(0, 0, -2);
    EXPECT_PIXEL(32, 32, rgb(102, 102, 102), 2);
}

// Catches: normals not taken through the world matrix. World = 180 degrees about z:
// the object normal (0, -0.6, -0.8) becomes (0, 0.6, -0.8); light L = (0, 1, 0).
TEST_F(LightingTest, NormalsGoThroughTheWorldMatrix)
{
    D3DXMATRIX world;
    D3DXMatrixRotationZ(&world, D3DX_PI);
    transform(D3DTS_WORLD, world);
    material_.Diffuse = cv(1, 1, 1);
    light(0, directional(0, -1, 0));
    draw(0, -0.6f, -0.8f);
    EXPECT_PIXEL(32, 32, rgb(153, 153, 153), 2);
}

// Catches: lights used in camera space as given instead of world space taken
// through the view (D3D8). View = 180 degrees about z; world normal
// (0, 0.6, -0.8); world light L = (0, 1, 0): N.L = 0.6 in any space, but -0.6
// (black) if only the normal goes through the view.
TEST_F(LightingTest, LightsAreInWorldSpace)
{
    D3DXMATRIX view;
    D3DXMatrixRotationZ(&view, D3DX_PI);
    transform(D3DTS_VIEW, view);
    material_.Diffuse = cv(1, 1, 1);
    light(0, directional(0, -1, 0));
    draw(0, 0.6f, -0.8f);
    EXPECT_PIXEL(32, 32, rgb(153, 153, 153), 2);
    // A point light too: world (0, 0, -1.5) is camera (0, 0, -1.5) under this view.
    clear(kBlack);
    material_.Diffuse = cv(1, 0, 0);
    EXPECT_EQ(device_->LightEnable(0, FALSE), D3D_OK);
    light(1, point_at_minus_1_5(1, 0, 0, 10));
    draw();
    EXPECT_PIXEL(32, 32, rgb(unorm8(kCornerNdotL), 0, 0), 2);
}

// Catches: lighting applied with LIGHTING FALSE, or a lit vertex with no lights
// not black (only ambient 0 + emissive 0).
TEST_F(LightingTest, LightingOffPassesVertexColour)
{
    draw();
    EXPECT_PIXEL(32, 32, kBlack, 1) << " (lit, no lights, no ambient)";
    rs(D3DRS_LIGHTING, FALSE);
    draw_with_diffuse(rgb(0x20, 0x40, 0x60));
    EXPECT_PIXEL(32, 32, rgb(0x20, 0x40, 0x60), 0);
}

// Catches: SPECULARMATERIALSOURCE's default (COLOR2: the vertex specular when the
// FVF has one) ignored. LOCALVIEWER FALSE, head-on light: N.H = 1, so the
// specular is exactly the reflectance: the vertex's blue, not the material's red.
TEST_F(LightingTest, SpecularFromVertexColor2)
{
    material_.Diffuse = cv(0, 0, 0);
    material_.Specular = cv(1, 0, 0);
    material_.Power = 4;
    D3DLIGHT8 l = directional(0, 0, 1, cv(0, 0, 0));
    l.Specular = cv(1, 1, 1);
    light(0, l);
    rs(D3DRS_SPECULARENABLE, TRUE);
    rs(D3DRS_LOCALVIEWER, FALSE);
    set_material();
    struct V {
        float x, y, z, nx, ny, nz;
        DWORD diffuse, specular;
    } v[4] = {{-1, 1, 0.5f, 0, 0, -1, kBlack, kBlue}, {1, 1, 0.5f, 0, 0, -1, kBlack, kBlue},
              {-1, -1, 0.5f, 0, 0, -1, kBlack, kBlue}, {1, -1, 0.5f, 0, 0, -1, kBlack, kBlue}};
    ASSERT_EQ(device_->SetVertexShader(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_SPECULAR), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
    EXPECT_PIXEL(32, 32, kBlue, 1);
    clear(kBlack);
    rs(D3DRS_SPECULARMATERIALSOURCE, D3DMCS_MATERIAL);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
    EXPECT_PIXEL(32, 32, kRed, 1) << " (SPECULARMATERIALSOURCE MATERIAL)";
}

// Catches: normals transformed by the world matrix itself instead of its inverse
// transpose. World = scale(2, 1, 1); object normal (0.6, 0, -0.8) becomes
// (0.3, 0, -0.8) / |..| = (0.351, 0, -0.936) with NORMALIZENORMALS; light L = (0, 0, -1):
// N.L = 0.936 (the world matrix itself would give 0.555).
TEST_F(LightingTest, NormalMatrixIsTheInverseTranspose)
{
    D3DXMATRIX world;
    D3DXMatrixScaling(&world, 2, 1, 1);
    transform(D3DTS_WORLD, world);
    rs(D3DRS_NORMALIZENORMALS, TRUE);
    material_.Diffuse = cv(1, 1, 1);
    light(0, directional(0, 0, 1));
    draw(0.6f, 0, -0.8f);
    const double nl = 0.8 / std::sqrt(0.3 * 0.3 + 0.8 * 0.8);
    EXPECT_PIXEL(32, 32, rgb(unorm8(nl), unorm8(nl), unorm8(nl)), 2);
}

// Catches: a point light's Position not taken through the view matrix. View =
// translation z + 1, quad at world z -0.5 (camera 0.5), light at world z -2.5
// (camera -1.5): the same geometry as PointLightRange's lit case.
TEST_F(LightingTest, PointLightPositionGoesThroughTheView)
{
    D3DXMATRIX view;
    D3DXMatrixTranslation(&view, 0, 0, 1);
    transform(D3DTS_VIEW, view);
    D3DLIGHT8 l = point_at_minus_1_5(1, 0, 0, 10);
    l.Position = {0, 0, -2.5f};
    light(0, l);
    set_material();
    const NormalVertex v[4] = {{-1, 1, -0.5f, 0, 0, -1}, {1, 1, -0.5f, 0, 0, -1}, {-1, -1, -0.5f, 0, 0, -1},
                               {1, -1, -0.5f, 0, 0, -1}};
    ASSERT_EQ(device_->SetVertexShader(kFvfNormal), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
    EXPECT_PIXEL(32, 32, rgb(unorm8(kCornerNdotL), 0, 0), 2);
}
