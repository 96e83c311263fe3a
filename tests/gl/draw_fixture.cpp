#include "draw_fixture.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace d3dx_compat_test {

std::string color_string(DWORD c)
{
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%08x", static_cast<unsigned>(c));
    return buf;
}

int unorm8(double x)
{
    if (x < 0) x = 0;
    if (x > 1) x = 1;
    return static_cast<int>(std::floor(x * 255.0 + 0.5));
}

::testing::AssertionResult color_near(DWORD got, DWORD want, int tol, bool compare_alpha)
{
    for (int shift = 0; shift < (compare_alpha ? 32 : 24); shift += 8) {
        const int g = static_cast<int>((got >> shift) & 0xff), w = static_cast<int>((want >> shift) & 0xff);
        if (std::abs(g - w) > tol) {
            return ::testing::AssertionFailure()
                   << "got " << color_string(got) << ", want " << color_string(want) << " (±" << tol << ")";
        }
    }
    return ::testing::AssertionSuccess();
}

void DrawTest::SetUpSize(UINT w, UINT h)
{
    width_ = w;
    height_ = h;
    create(default_present_parameters(w, h, true, D3DFMT_D24S8));
    if (!device_) return;  // skipped with the reason
    D3DXMATRIX identity;
    D3DXMatrixIdentity(&identity);
    transform(D3DTS_WORLD, identity);
    transform(D3DTS_VIEW, identity);
    transform(D3DTS_PROJECTION, identity);
    rs(D3DRS_LIGHTING, FALSE);
    clear(kBlack);
    EXPECT_EQ(device_->BeginScene(), D3D_OK);
    in_scene_ = true;
}

void DrawTest::TearDown()
{
    if (device_ && in_scene_) {
        EXPECT_EQ(device_->EndScene(), D3D_OK);
    }
    in_scene_ = false;
    DeviceTest::TearDown();
}

void DrawTest::pause_scene()
{
    if (in_scene_) {
        EXPECT_EQ(device_->EndScene(), D3D_OK);
    }
}

void DrawTest::resume_scene()
{
    if (in_scene_) {
        EXPECT_EQ(device_->BeginScene(), D3D_OK);
    }
}

Image DrawTest::grab(IDirect3DSurface8 *surface)
{
    Image img;
    pause_scene();
    IDirect3DSurface8 *src = surface;
    if (!src) {
        EXPECT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &src), D3D_OK);
        if (!src) return img;
    }
    D3DSURFACE_DESC d;
    src->GetDesc(&d);
    IDirect3DSurface8 *image = nullptr;
    EXPECT_EQ(device_->CreateImageSurface(d.Width, d.Height, d.Format, &image), D3D_OK);
    if (image) {
        EXPECT_EQ(device_->CopyRects(src, nullptr, 0, image, nullptr), D3D_OK);
        D3DLOCKED_RECT lr;
        if (image->LockRect(&lr, nullptr, D3DLOCK_READONLY) == D3D_OK) {
            img.width = d.Width;
            img.height = d.Height;
            img.pixels.resize(size_t(d.Width) * d.Height);
            for (UINT y = 0; y < d.Height; ++y) {
                const DWORD *row = reinterpret_cast<const DWORD *>(static_cast<const BYTE *>(lr.pBits) + y * lr.Pitch);
                for (UINT x = 0; x < d.Width; ++x) img.pixels[y * d.Width + x] = row[x];
            }
            image->UnlockRect();
        }
        image->Release();
    }
    if (!surface) src->Release();
    resume_scene();
    return img;
}

DWORD DrawTest::at(LONG x, LONG y)
{
    pause_scene();
    const DWORD v = read_back_buffer(x, y) | 0xff000000u;
    resume_scene();
    return v;
}

void DrawTest::clear(DWORD color, float z, DWORD stencil)
{
    EXPECT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, color, z, stencil),
              D3D_OK);
}

void DrawTest::rs(D3DRENDERSTATETYPE state, DWORD value)
{
    EXPECT_EQ(device_->SetRenderState(state, value), D3D_OK) << "SetRenderState(" << int(state) << ", " << value << ")";
}

void DrawTest::tss(DWORD stage, D3DTEXTURESTAGESTATETYPE state, DWORD value)
{
    EXPECT_EQ(device_->SetTextureStageState(stage, state, value), D3D_OK)
        << "SetTextureStageState(" << stage << ", " << int(state) << ", " << value << ")";
}

void DrawTest::transform(D3DTRANSFORMSTATETYPE state, const D3DXMATRIX &m)
{
    EXPECT_EQ(device_->SetTransform(state, &m), D3D_OK) << "SetTransform(" << int(state) << ")";
}

void DrawTest::rhw_quad(float x0, float y0, float x1, float y1, float z, DWORD color)
{
    // Strip order tl, tr, bl, br: the first triangle is clockwise on screen.
    const RhwColorVertex v[4] = {{x0, y0, z, 1, color}, {x1, y0, z, 1, color}, {x0, y1, z, 1, color},
                                 {x1, y1, z, 1, color}};
    EXPECT_EQ(device_->SetVertexShader(kFvfRhwColor), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
}

void DrawTest::rhw_tex_quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1,
                            DWORD color, float z)
{
    const RhwColorTexVertex v[4] = {{x0, y0, z, 1, color, u0, v0}, {x1, y0, z, 1, color, u1, v0},
                                    {x0, y1, z, 1, color, u0, v1}, {x1, y1, z, 1, color, u1, v1}};
    EXPECT_EQ(device_->SetVertexShader(kFvfRhwColorTex), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
}

IDirect3DTexture8 *DrawTest::make_texture(UINT w, UINT h, const std::vector<DWORD> &texels)
{
    IDirect3DTexture8 *t = nullptr;
    EXPECT_EQ(device_->CreateTexture(w, h, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t), D3D_OK);
    if (!t) return nullptr;
    D3DLOCKED_RECT lr;
    EXPECT_EQ(t->LockRect(0, &lr, nullptr, 0), D3D_OK);
    for (UINT y = 0; y < h; ++y) {
        DWORD *row = reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + y * lr.Pitch);
        for (UINT x = 0; x < w; ++x) row[x] = texels[y * w + x];
    }
    t->UnlockRect(0);
    return t;
}

IDirect3DTexture8 *DrawTest::make_mip_texture(UINT w, UINT h, const std::vector<DWORD> &level_colors)
{
    IDirect3DTexture8 *t = nullptr;
    const UINT levels = static_cast<UINT>(level_colors.size());
    EXPECT_EQ(device_->CreateTexture(w, h, levels, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t), D3D_OK);
    if (!t) return nullptr;
    EXPECT_EQ(t->GetLevelCount(), levels);
    for (UINT level = 0; level < levels; ++level) {
        D3DSURFACE_DESC d;
        t->GetLevelDesc(level, &d);
        D3DLOCKED_RECT lr;
        EXPECT_EQ(t->LockRect(level, &lr, nullptr, 0), D3D_OK);
        for (UINT y = 0; y < d.Height; ++y) {
            DWORD *row = reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + y * lr.Pitch);
            for (UINT x = 0; x < d.Width; ++x) row[x] = level_colors[level];
        }
        t->UnlockRect(level);
    }
    return t;
}

}  // namespace d3dx_compat_test
