// One pixel test per bridge decision (docs/conventions.md), on each backend.
// Each would fail if its convention flipped: row order / texture origin for
// loaded and rendered textures, [0,1] clip depth, clockwise front faces,
// untransposed matrices, D3D8 pixel centres.
#include "test_device.h"

#include <d3dx8core.h>

#include "device/device8.h"
#include "internal_draw.h"

using d3dx_compat::InternalDrawOptions;
using d3dx_compat::InternalVertex;

namespace {

const DWORD kRed = 0xffff0000, kGreen = 0xff00ff00, kBlue = 0xff0000ff, kWhite = 0xffffffff, kBlack = 0xff000000;

// A full-screen quad in clip space with D3D UVs: (-1, +1) is the top-left, uv (0, 0).
void fullscreen_quad(InternalVertex out[6], float z = 0.5f, D3DCOLOR c = kWhite)
{
    const InternalVertex tl = {-1, 1, z, 1, 0, 0, c}, tr = {1, 1, z, 1, 1, 0, c}, bl = {-1, -1, z, 1, 0, 1, c},
                         br = {1, -1, z, 1, 1, 1, c};
    // Clockwise on screen (y down): tl -> tr -> bl, tr -> br -> bl.
    const InternalVertex q[6] = {tl, tr, bl, tr, br, bl};
    for (int i = 0; i < 6; ++i) out[i] = q[i];
}

} // namespace

class ConventionTest : public d3dx_compat_test::DeviceTest, public ::testing::WithParamInterface<D3DX_COMPAT_BACKEND> {
protected:
    void SetUp() override
    {
        D3DXCompatSetBackend(GetParam());
        create(d3dx_compat_test::default_present_parameters(64, 64, true, D3DFMT_D24S8));
        D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_DEFAULT);
    }
    d3dx_compat::Device8 &dev() { return *static_cast<d3dx_compat::Device8 *>(device_); }
    DWORD at(LONG x, LONG y) { return read_back_buffer(x, y) | 0xff000000u; }
    void draw(const InternalVertex *v, UINT n, const InternalDrawOptions &o = {})
    {
        ASSERT_EQ(d3dx_compat::internal_draw_triangles(dev(), v, n, o), D3D_OK);
    }
};

TEST_P(ConventionTest, ClearRectAtTheTopLeftIsRowZeroOfLockRect)
{
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, kBlack, 1.0f, 0), D3D_OK);
    const D3DRECT top_left = {0, 0, 16, 8};
    ASSERT_EQ(device_->Clear(1, &top_left, D3DCLEAR_TARGET, kRed, 1.0f, 0), D3D_OK);
    EXPECT_EQ(at(0, 0), kRed);
    EXPECT_EQ(at(15, 7), kRed);
    EXPECT_EQ(at(0, 63), kBlack) << "row 63 is the bottom row";
    EXPECT_EQ(at(0, 8), kBlack);
}

TEST_P(ConventionTest, LoadedTextureVZeroIsTheTopRow)
{
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(2, 2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(t->LockRect(0, &lr, nullptr, 0), D3D_OK);
    DWORD *row0 = static_cast<DWORD *>(lr.pBits), *row1 = reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + lr.Pitch);
    row0[0] = kRed;
    row0[1] = kGreen;
    row1[0] = kBlue;
    row1[1] = kWhite;
    t->UnlockRect(0);
    InternalVertex q[6];
    fullscreen_quad(q);
    InternalDrawOptions o;
    o.texture = t;
    draw(q, 6, o);
    EXPECT_EQ(at(16, 16), kRed) << "top-left texel at the top-left";
    EXPECT_EQ(at(48, 16), kGreen);
    EXPECT_EQ(at(16, 48), kBlue);
    EXPECT_EQ(at(48, 48), kWhite);
    EXPECT_EQ(t->Release(), 0u);
}

TEST_P(ConventionTest, RenderedTextureQuadrantsKeepTheirPlace)
{
    // Render an asymmetric pattern into a render-target texture through
    // ID3DXRenderToSurface, then sample it with D3D UVs onto the back buffer.
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(32, 32, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &t), D3D_OK);
    IDirect3DSurface8 *s = nullptr;
    t->GetSurfaceLevel(0, &s);
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 32, 32, D3DFMT_X8R8G8B8, TRUE, D3DFMT_D16, &rts), D3D_OK);
    ASSERT_EQ(rts->BeginScene(s, nullptr), D3D_OK);
    const D3DRECT q[4] = {{0, 0, 16, 16}, {16, 0, 32, 16}, {0, 16, 16, 32}, {16, 16, 32, 32}};
    const DWORD colors[4] = {kRed, kGreen, kBlue, kWhite};
    for (int i = 0; i < 4; ++i) ASSERT_EQ(device_->Clear(1, &q[i], D3DCLEAR_TARGET, colors[i], 1.0f, 0), D3D_OK);
    // And one drawn triangle covering only the top-left corner (clip-space y up).
    const InternalVertex tri[3] = {{-1, 1, 0.5f, 1, 0, 0, kBlack}, {-0.5f, 1, 0.5f, 1, 0, 0, kBlack},
                                   {-1, 0.5f, 0.5f, 1, 0, 0, kBlack}};
    draw(tri, 3);
    ASSERT_EQ(rts->EndScene(), D3D_OK);
    EXPECT_EQ(read_pixel(s, 1, 1) | 0xff000000u, kBlack) << "drawn into the top-left of the render target";
    EXPECT_EQ(read_pixel(s, 1, 30) | 0xff000000u, kBlue);
    InternalVertex quad[6];
    fullscreen_quad(quad);
    InternalDrawOptions o;
    o.texture = t;
    draw(quad, 6, o);
    EXPECT_EQ(at(2, 2), kBlack) << "the drawn corner is at the top-left";
    EXPECT_EQ(at(40, 0), kGreen) << "row 0 is covered: D3D's top-left fill rule";
    EXPECT_EQ(at(0, 40), kBlue) << "column 0 too";
    EXPECT_EQ(at(24, 24), kRed);
    EXPECT_EQ(at(48, 16), kGreen);
    EXPECT_EQ(at(16, 48), kBlue);
    EXPECT_EQ(at(48, 48), kWhite);
    s->Release();
    EXPECT_EQ(rts->Release(), 0u);
    EXPECT_EQ(t->Release(), 0u);
}

TEST_P(ConventionTest, ClipDepthIsZeroToOne)
{
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kBlack, 0.5f, 0), D3D_OK);
    InternalVertex q[6];
    InternalDrawOptions o;
    o.depth_test_less = true;
    // z = 0.25 maps to depth 0.25 < 0.5 (with GL's [-1, 1] it would be 0.625 and fail).
    fullscreen_quad(q, 0.25f, kGreen);
    draw(q, 6, o);
    EXPECT_EQ(at(32, 32), kGreen);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kBlack, 1.0f, 0), D3D_OK);
    // z < 0 is in front of the near plane in D3D: clipped (GL's [-1, 1] would draw it).
    fullscreen_quad(q, -0.25f, kRed);
    draw(q, 6);
    EXPECT_EQ(at(32, 32), kBlack);
}

TEST_P(ConventionTest, ViewportMinZMaxZMapsDepth)
{
    const D3DVIEWPORT8 vp = {0, 0, 64, 64, 0.5f, 1.0f};
    ASSERT_EQ(device_->SetViewport(&vp), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kBlack, 0.6f, 0), D3D_OK);
    InternalVertex q[6];
    InternalDrawOptions o;
    o.depth_test_less = true;
    // z = 0.25 -> depth 0.5 + 0.25 * 0.5 = 0.625 > 0.6: fails; z = 0.1 -> 0.55: passes.
    fullscreen_quad(q, 0.25f, kRed);
    draw(q, 6, o);
    EXPECT_EQ(at(32, 32), kBlack);
    fullscreen_quad(q, 0.1f, kGreen);
    draw(q, 6, o);
    EXPECT_EQ(at(32, 32), kGreen);
}

TEST_P(ConventionTest, FrontFacesAreClockwise)
{
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, kBlack, 1.0f, 0), D3D_OK);
    InternalDrawOptions o;
    o.cull_counter_clockwise = true; // D3DCULL_CCW, the D3D default
    // Left half: clockwise on screen (top-left, top-middle, bottom-left): kept.
    const InternalVertex cw[3] = {{-1, 1, 0.5f, 1, 0, 0, kGreen}, {0, 1, 0.5f, 1, 0, 0, kGreen},
                                  {-1, -1, 0.5f, 1, 0, 0, kGreen}};
    // Right half: the same winding reversed: culled.
    const InternalVertex ccw[3] = {{0.1f, 1, 0.5f, 1, 0, 0, kRed}, {0.1f, -1, 0.5f, 1, 0, 0, kRed},
                                   {1, 1, 0.5f, 1, 0, 0, kRed}};
    draw(cw, 3, o);
    draw(ccw, 3, o);
    EXPECT_EQ(at(4, 8), kGreen) << "clockwise triangle culled";
    EXPECT_EQ(at(60, 4), kBlack) << "counter-clockwise triangle drawn";
}

TEST_P(ConventionTest, MatricesUploadUntransposed)
{
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, kBlack, 1.0f, 0), D3D_OK);
    // D3D row-vector translation: row 3 = (0.5, 0, 0, 1). A quad of half-size 0.25 at the origin moves right.
    D3DMATRIX m = {{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5f, 0, 0, 1}}};
    const float h = 0.25f;
    const InternalVertex q[6] = {{-h, h, 0.5f, 1, 0, 0, kGreen},  {h, h, 0.5f, 1, 0, 0, kGreen},
                                 {-h, -h, 0.5f, 1, 0, 0, kGreen}, {h, h, 0.5f, 1, 0, 0, kGreen},
                                 {h, -h, 0.5f, 1, 0, 0, kGreen},  {-h, -h, 0.5f, 1, 0, 0, kGreen}};
    InternalDrawOptions o;
    o.transform = &m;
    draw(q, 6, o);
    EXPECT_EQ(at(48, 32), kGreen) << "ndc x 0.5 is pixel 48";
    EXPECT_EQ(at(30, 32), kBlack) << "not drawn at the origin";
}

TEST_P(ConventionTest, PixelCentresAreAtIntegerCoordinates)
{
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, kBlack, 1.0f, 0), D3D_OK);
    // D3D screen x/y from 0.3 to 2.3 covers the pixels whose integer centres are 1 and 2
    // (GL's half-integer centres would give pixels 0 and 1). No centre lies on an edge.
    auto ndc_x = [](float sx) { return sx / 32.0f - 1.0f; };
    auto ndc_y = [](float sy) { return 1.0f - sy / 32.0f; };
    const float x0 = ndc_x(0.3f), x1 = ndc_x(2.3f), y0 = ndc_y(0.3f), y1 = ndc_y(2.3f);
    const InternalVertex q[6] = {{x0, y0, 0.5f, 1, 0, 0, kGreen}, {x1, y0, 0.5f, 1, 0, 0, kGreen},
                                 {x0, y1, 0.5f, 1, 0, 0, kGreen}, {x1, y0, 0.5f, 1, 0, 0, kGreen},
                                 {x1, y1, 0.5f, 1, 0, 0, kGreen}, {x0, y1, 0.5f, 1, 0, 0, kGreen}};
    draw(q, 6);
    EXPECT_EQ(at(0, 1), kBlack);
    EXPECT_EQ(at(1, 1), kGreen);
    EXPECT_EQ(at(2, 2), kGreen);
    EXPECT_EQ(at(3, 2), kBlack);
    EXPECT_EQ(at(1, 0), kBlack);
    EXPECT_EQ(at(1, 3), kBlack);
    // Edges exactly on integer coordinates: D3D's top-left rule takes pixels 1 and 2 of [1, 3).
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, kBlack, 1.0f, 0), D3D_OK);
    {
        const float e0x = ndc_x(1.0f), e1x = ndc_x(3.0f), e0y = ndc_y(1.0f), e1y = ndc_y(3.0f);
        const InternalVertex e[6] = {{e0x, e0y, 0.5f, 1, 0, 0, kGreen}, {e1x, e0y, 0.5f, 1, 0, 0, kGreen},
                                     {e0x, e1y, 0.5f, 1, 0, 0, kGreen}, {e1x, e0y, 0.5f, 1, 0, 0, kGreen},
                                     {e1x, e1y, 0.5f, 1, 0, 0, kGreen}, {e0x, e1y, 0.5f, 1, 0, 0, kGreen}};
        draw(e, 6);
        EXPECT_EQ(at(0, 1), kBlack);
        EXPECT_EQ(at(1, 1), kGreen) << "left and top edges are inside";
        EXPECT_EQ(at(2, 2), kGreen);
        EXPECT_EQ(at(3, 2), kBlack) << "the right edge is outside";
        EXPECT_EQ(at(2, 3), kBlack) << "the bottom edge is outside";
    }
    // Without the half-pixel offset GL covers pixels 0 and 1 instead: the offset matters.
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, kBlack, 1.0f, 0), D3D_OK);
    InternalDrawOptions gl_centres;
    gl_centres.d3d_pixel_centers = false;
    draw(q, 6, gl_centres);
    EXPECT_EQ(at(0, 0), kGreen);
    EXPECT_EQ(at(2, 2), kBlack);
}

INSTANTIATE_TEST_SUITE_P(Backends, ConventionTest,
                         ::testing::Values(D3DX_COMPAT_BACKEND_OSMESA, D3DX_COMPAT_BACKEND_EGL),
                         [](const ::testing::TestParamInfo<D3DX_COMPAT_BACKEND> &i) {
                             return i.param == D3DX_COMPAT_BACKEND_EGL ? "egl" : "osmesa";
                         });
