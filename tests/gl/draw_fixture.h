// Fixture and helpers for the fixed-function drawing tests, written
// against the public D3D8 API only, as a DX8 program uses it. Wine visual-test
// style: large saturated regions, a probe at each region's centre, a small
// colour tolerance. Read-back goes GetBackBuffer -> CreateImageSurface ->
// CopyRects -> LockRect (row 0 = the top row).
//
// DOES NOT: include any device/backend header; compute expected values for the
// tests (each test states its own, worked out from D3D8's equations).
#pragma once

#include "test_device.h"

#include <d3dx8math.h>

#include <string>
#include <vector>

namespace d3dx_compat_test {

constexpr DWORD kBlack = 0xff000000, kWhite = 0xffffffff, kRed = 0xffff0000, kGreen = 0xff00ff00,
                kBlue = 0xff0000ff, kYellow = 0xffffff00, kCyan = 0xff00ffff, kMagenta = 0xffff00ff;

// Vertex layouts in D3D8 FVF memory order.
struct RhwColorVertex {  // D3DFVF_XYZRHW | D3DFVF_DIFFUSE
    float x, y, z, rhw;
    DWORD diffuse;
};
constexpr DWORD kFvfRhwColor = D3DFVF_XYZRHW | D3DFVF_DIFFUSE;
struct RhwColorTexVertex {  // D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1
    float x, y, z, rhw;
    DWORD diffuse;
    float u, v;
};
constexpr DWORD kFvfRhwColorTex = D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1;
struct ColorVertex {  // D3DFVF_XYZ | D3DFVF_DIFFUSE
    float x, y, z;
    DWORD diffuse;
};
constexpr DWORD kFvfColor = D3DFVF_XYZ | D3DFVF_DIFFUSE;
struct NormalVertex {  // D3DFVF_XYZ | D3DFVF_NORMAL
    float x, y, z, nx, ny, nz;
};
constexpr DWORD kFvfNormal = D3DFVF_XYZ | D3DFVF_NORMAL;

// "0xAARRGGBB within ±tol per channel" (alpha ignored unless compare_alpha).
::testing::AssertionResult color_near(DWORD got, DWORD want, int tol, bool compare_alpha = false);
std::string color_string(DWORD c);
inline DWORD argb(int a, int r, int g, int b)
{
    return (DWORD(a) << 24) | (DWORD(r) << 16) | (DWORD(g) << 8) | DWORD(b);
}
inline DWORD rgb(int r, int g, int b) { return argb(255, r, g, b); }
// Rounds a 0..1 channel the way an 8-bit target stores it.
int unorm8(double x);

struct Image {
    UINT width = 0, height = 0;
    std::vector<DWORD> pixels;  // row 0 = top
    DWORD at(UINT x, UINT y) const { return pixels[y * width + x]; }
};

class DrawTest : public DeviceTest {
protected:
    void SetUp() override { SetUpSize(64, 64); }
    // A device with a w x h X8R8G8B8 back buffer and D24S8, identity transforms,
    // LIGHTING FALSE (D3D8's default is TRUE), the back buffer cleared black, and
    // BeginScene called (D3D8 draws only inside a scene).
    void SetUpSize(UINT w, UINT h);
    void TearDown() override;

    // The whole back buffer (or any A8R8G8B8/X8R8G8B8 surface) in D3D row order.
    // Ends the scene before reading, as a frame would, and begins the next one.
    Image grab(IDirect3DSurface8 *surface = nullptr);
    DWORD at(LONG x, LONG y);  // one back-buffer pixel, alpha forced to 0xFF
    void pause_scene();        // EndScene / BeginScene around a read-back
    void resume_scene();

    void clear(DWORD color, float z = 1.0f, DWORD stencil = 0);
    void rs(D3DRENDERSTATETYPE state, DWORD value);
    void tss(DWORD stage, D3DTEXTURESTAGESTATETYPE state, DWORD value);
    void transform(D3DTRANSFORMSTATETYPE state, const D3DXMATRIX &m);

    // A screen rectangle [x0, x1) x [y0, y1) of pre-transformed vertices, clockwise, one colour.
    void rhw_quad(float x0, float y0, float x1, float y1, float z, DWORD color);
    // The same with texture coordinates (u0, v0) at the top-left, (u1, v1) at the bottom-right.
    void rhw_tex_quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1,
                      DWORD color = kWhite, float z = 0.5f);

    // A MANAGED A8R8G8B8 texture filled row by row (row 0 = v 0) through LockRect.
    IDirect3DTexture8 *make_texture(UINT w, UINT h, const std::vector<DWORD> &texels);
    // A w x h texture with `levels` levels, level i filled with level_colors[i].
    IDirect3DTexture8 *make_mip_texture(UINT w, UINT h, const std::vector<DWORD> &level_colors);

    UINT width_ = 64, height_ = 64;
    bool in_scene_ = false;
};

}  // namespace d3dx_compat_test

// got, want: D3DCOLOR; tol: per-channel tolerance.
#define EXPECT_COLOR_NEAR(got, want, tol) EXPECT_TRUE(::d3dx_compat_test::color_near((got), (want), (tol)))
#define EXPECT_PIXEL(x, y, want, tol) EXPECT_TRUE(::d3dx_compat_test::color_near(at((x), (y)), (want), (tol))) \
    << "at pixel (" << (x) << ", " << (y) << ")"
