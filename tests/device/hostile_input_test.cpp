// Hostile input to the device: sizes that overflowed 32-bit
// arithmetic, rectangles and points near 2^31, resources beyond the budget,
// and values that used to pass unchecked (NaN depth, NaN lights, unknown lock
// flags, inverted viewports). Each case names what it guards; run under ASan
// in test.sh's pass 2, where the memory-safety ones crashed before the fix.
#include "test_device.h"

#include <d3dx8core.h>
#include <headless.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "device/diagnostics.h"
#include "device/resource_limits.h"

using d3dx_compat_test::DeviceTest;

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

// The last reported message (the one-line diagnostic of the refused call).
std::string last_message()
{
    const std::vector<std::string> m = d3dx_compat::reported_messages();
    return m.empty() ? std::string() : m.back();
}

} // namespace

// Mutation caught: CopyRects' destination check back in 32-bit LONG
// (p.x + width > dw) -> D3D_OK and a heap write at x = 2^31 - 1 (SEGV / ASan).
TEST_F(DeviceTest, CopyRectsRefusesPointsAndRectsNear2To31)
{
    IDirect3DSurface8 *a = nullptr, *b = nullptr;
    ASSERT_EQ(device_->CreateImageSurface(8, 8, D3DFMT_A8R8G8B8, &a), D3D_OK);
    ASSERT_EQ(device_->CreateImageSurface(8, 8, D3DFMT_A8R8G8B8, &b), D3D_OK);
    const RECT whole = {0, 0, 8, 8};
    const LONG big = 0x7FFFFFFF, low = -0x7FFFFFFF - 1;
    const POINT points[] = {{big, big}, {big, 0}, {0, big}, {big - 7, 0}, {-1, 0}, {0, -1}, {low, low}, {1, 0}, {0, 1}};
    for (const POINT &p : points)
        EXPECT_EQ(device_->CopyRects(a, &whole, 1, b, &p), D3DERR_INVALIDCALL) << p.x << "," << p.y;
    const RECT rects[] = {{big - 1, 0, big, 8}, {0, 0, big, 8},   {low, 0, 8, 8}, {0, low, 8, 8},
                          {0, 0, 8, big},       {-1, -1, 8, 8},   {4, 4, 4, 8},   {0, 0, 9, 8}};
    const POINT origin = {0, 0};
    for (const RECT &r : rects)
        EXPECT_EQ(device_->CopyRects(a, &r, 1, b, &origin), D3DERR_INVALIDCALL)
            << r.left << "," << r.top << "," << r.right << "," << r.bottom;
    // Still copies what is valid: the last pixel to the last place.
    const RECT last = {7, 7, 8, 8};
    const POINT to = {7, 7};
    EXPECT_EQ(device_->CopyRects(a, &last, 1, b, &to), D3D_OK);
    a->Release();
    b->Release();
}

// Mutation caught: 32-bit pitch * height (d3d_pitch_from_width wraps at 2^30
// pixels of 4 bytes) -> D3D_OK with a 16-byte buffer, then CopyRects writes past it.
TEST_F(DeviceTest, SurfaceSizesThatADwordCannotDescribeAreRefused)
{
    IDirect3DSurface8 *s = reinterpret_cast<IDirect3DSurface8 *>(0x1);
    EXPECT_EQ(device_->CreateImageSurface(0x40000001u, 4, D3DFMT_A8R8G8B8, &s), D3DERR_INVALIDCALL);
    EXPECT_EQ(s, nullptr);
    EXPECT_NE(last_message().find("more than a DWORD can describe"), std::string::npos) << last_message();
    EXPECT_EQ(device_->CreateImageSurface(65536, 65536, D3DFMT_A8R8G8B8, &s), D3DERR_INVALIDCALL)
        << "Size 0 and LockRect's pBits NULL before";
    EXPECT_EQ(device_->CreateImageSurface(0xFFFFFFFFu, 0xFFFFFFFFu, D3DFMT_R5G6B5, &s), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CreateRenderTarget(0xFFFFFFFFu, 1, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, TRUE, &s),
              D3DERR_INVALIDCALL)
        << "Pitch -4 before";
    EXPECT_EQ(device_->CreateDepthStencilSurface(0xFFFFFFFFu, 1, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, &s),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(s, nullptr);
    IDirect3DTexture8 *t = nullptr;
    EXPECT_EQ(device_->CreateTexture(0x40000001u, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &t),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(t, nullptr);
}

// Mutation caught: removing the budget check -> D3D_OK for a 40 GB depth buffer
// (one run took 290 s and 9.5 GB) - here the calls must return at once, having
// allocated nothing (the refusal comes before any GL object or vector exists).
TEST_F(DeviceTest, ResourcesAboveTheBudgetAreRefusedWithoutAllocating)
{
    D3DCAPS8 caps;
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    const unsigned budget = device_->GetAvailableTextureMem();
    EXPECT_EQ(uint64_t(budget), d3dx_compat::kResourceBudgetBytes);
    IDirect3DSurface8 *s = nullptr;
    // 100000 x 100000: above GL_MAX_RENDERBUFFER_SIZE, so INVALIDCALL as CreateTexture's size rule.
    EXPECT_EQ(device_->CreateDepthStencilSurface(100000, 100000, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, &s),
              D3DERR_INVALIDCALL);
    // Within GL's limits, above the budget: out of video memory. 16384^2 x 4 = 1 GiB.
    const UINT side = std::min<UINT>(caps.MaxTextureWidth, 16384);
    if (uint64_t(side) * side * 4 > budget) {
        EXPECT_EQ(device_->CreateRenderTarget(side, side, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, &s),
                  D3DERR_OUTOFVIDEOMEMORY);
        EXPECT_NE(last_message().find("GetAvailableTextureMem"), std::string::npos) << last_message();
        EXPECT_EQ(device_->CreateDepthStencilSurface(side, side, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, &s),
                  D3DERR_OUTOFVIDEOMEMORY);
        IDirect3DTexture8 *t = nullptr;
        EXPECT_EQ(device_->CreateTexture(side, side, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t),
                  D3DERR_OUTOFVIDEOMEMORY);
        EXPECT_EQ(device_->CreateTexture(side, side, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &t), E_OUTOFMEMORY);
        EXPECT_EQ(t, nullptr);
    }
    // System memory has no GL limit: the budget alone. 16384 x 8193 x 2 > 256 MiB.
    EXPECT_EQ(device_->CreateImageSurface(16384, 8193, D3DFMT_R5G6B5, &s), E_OUTOFMEMORY);
    EXPECT_EQ(s, nullptr);
    // The mip chain counts: 8192^2 x 4 is exactly the budget for one level, over it with the chain.
    if (caps.MaxTextureWidth >= 8192) {
        IDirect3DTexture8 *t = nullptr;
        EXPECT_EQ(device_->CreateTexture(8192, 8192, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t),
                  D3DERR_OUTOFVIDEOMEMORY);
        EXPECT_EQ(t, nullptr);
    }
    // Buffers: 4 GiB - 1 and just above the budget refused, per pool's error.
    IDirect3DVertexBuffer8 *vb = nullptr;
    IDirect3DIndexBuffer8 *ib = nullptr;
    EXPECT_EQ(device_->CreateVertexBuffer(0xFFFFFFFFu, 0, 0, D3DPOOL_DEFAULT, &vb), D3DERR_OUTOFVIDEOMEMORY);
    EXPECT_EQ(device_->CreateVertexBuffer(budget + 1, 0, 0, D3DPOOL_MANAGED, &vb), D3DERR_OUTOFVIDEOMEMORY);
    EXPECT_EQ(device_->CreateVertexBuffer(budget + 1, 0, 0, D3DPOOL_SYSTEMMEM, &vb), E_OUTOFMEMORY);
    EXPECT_EQ(device_->CreateIndexBuffer(0xFFFFFFFFu, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &ib),
              D3DERR_OUTOFVIDEOMEMORY);
    EXPECT_EQ(device_->CreateIndexBuffer(0xFFFFFFF0u, 0, D3DFMT_INDEX32, D3DPOOL_SYSTEMMEM, &ib), E_OUTOFMEMORY);
    EXPECT_EQ(vb, nullptr);
    EXPECT_EQ(ib, nullptr);
    // A back buffer above the budget (and its depth-stencil) is refused by CreateDevice/Reset.
    if (uint64_t(side) * side * 4 > budget) {
        D3DPRESENT_PARAMETERS pp = d3dx_compat_test::default_present_parameters();
        pp.BackBufferWidth = pp.BackBufferHeight = side;
        EXPECT_EQ(device_->Reset(&pp), D3DERR_OUTOFVIDEOMEMORY);
    }
}

// The edge of the rules: a resource of exactly the budget is created and works
// (system memory: one 256 MiB vector, no GL copy).
// Mutation caught: an off-by-one budget (>= instead of >) refuses these.
TEST_F(DeviceTest, ResourcesAtTheBudgetAreCreated)
{
    const UINT budget = device_->GetAvailableTextureMem();
    // A 1-row image surface as wide as the budget allows (R5G6B5: 2 bytes a pixel).
    IDirect3DSurface8 *s = nullptr;
    ASSERT_EQ(device_->CreateImageSurface(budget / 2, 1, D3DFMT_R5G6B5, &s), D3D_OK);
    D3DSURFACE_DESC d;
    ASSERT_EQ(s->GetDesc(&d), D3D_OK);
    EXPECT_EQ(d.Size, budget);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(s->LockRect(&lr, nullptr, 0), D3D_OK);
    EXPECT_NE(lr.pBits, nullptr);
    EXPECT_EQ(UINT(lr.Pitch), budget);
    static_cast<unsigned char *>(lr.pBits)[budget - 1] = 1; // ASan: in bounds
    EXPECT_EQ(s->UnlockRect(), D3D_OK);
    s->Release();
}

// Mutation caught: LockRect without its Flags check -> 0xFFFFFFFF accepted.
TEST_F(DeviceTest, LockRectRefusesUnknownFlags)
{
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t), D3D_OK);
    D3DLOCKED_RECT lr;
    EXPECT_EQ(t->LockRect(0, &lr, nullptr, 0xFFFFFFFFu), D3DERR_INVALIDCALL);
    EXPECT_EQ(t->LockRect(0, &lr, nullptr, 0x1u), D3DERR_INVALIDCALL) << "bit 0 is no D3DLOCK_ flag";
    ASSERT_EQ(t->LockRect(0, &lr, nullptr, D3DLOCK_READONLY | D3DLOCK_NOSYSLOCK), D3D_OK)
        << "a refused lock must not leave the level locked";
    EXPECT_EQ(t->UnlockRect(0), D3D_OK);
    t->Release();
}

// Mutation caught: SetViewport without the depth-range check -> NaN / 2.0 /
// MinZ > MaxZ reach glDepthRangef (clamped or inverted silently).
TEST_F(DeviceTest, SetViewportRefusesDepthRangesOutsideZeroOne)
{
    D3DVIEWPORT8 before;
    ASSERT_EQ(device_->GetViewport(&before), D3D_OK);
    const float bad[][2] = {{kNaN, 1}, {0, kNaN}, {-0.5f, 1}, {0, 1.5f}, {0.75f, 0.25f}, {0, kInf}, {1, 0}};
    for (const auto &z : bad) {
        D3DVIEWPORT8 vp = {0, 0, 16, 16, z[0], z[1]};
        EXPECT_EQ(device_->SetViewport(&vp), D3DERR_INVALIDCALL) << z[0] << ".." << z[1];
    }
    D3DVIEWPORT8 now;
    ASSERT_EQ(device_->GetViewport(&now), D3D_OK);
    EXPECT_EQ(now.Width, before.Width) << "a refused viewport changed the state";
    D3DVIEWPORT8 ok = {0, 0, 16, 16, 0.5f, 0.5f};
    EXPECT_EQ(device_->SetViewport(&ok), D3D_OK) << "MinZ == MaxZ is valid";
}

// Mutation caught: Clear without the Z check -> NaN clears depth to 0 (GL's clamp).
TEST_F(DeviceTest, ClearRefusesNaNOrOutOfRangeDepth)
{
    for (float z : {kNaN, -kInf, kInf, -0.25f, 1.25f})
        EXPECT_EQ(device_->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, z, 0), D3DERR_INVALIDCALL) << z;
    EXPECT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0, kNaN, 0), D3D_OK)
        << "Z is not read without D3DCLEAR_ZBUFFER";
    EXPECT_EQ(device_->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 0.0f, 0), D3D_OK);
    EXPECT_EQ(device_->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 1.0f, 0), D3D_OK);
}

// Mutation caught: SetLight without the finiteness check -> a NaN Range, colour
// or direction is stored and lights every vertex with NaN.
TEST_F(DeviceTest, SetLightRefusesNonFiniteMembers)
{
    D3DLIGHT8 good = {};
    good.Type = D3DLIGHT_SPOT;
    good.Diffuse = {1, 1, 1, 1};
    good.Direction = {0, 0, 1};
    good.Range = 10;
    good.Attenuation0 = 1;
    good.Theta = 0.5f;
    good.Phi = 1.0f;
    good.Falloff = 1;
    ASSERT_EQ(device_->SetLight(0, &good), D3D_OK);
    float D3DLIGHT8::*members[] = {&D3DLIGHT8::Range, &D3DLIGHT8::Falloff, &D3DLIGHT8::Attenuation0,
                                   &D3DLIGHT8::Attenuation1, &D3DLIGHT8::Attenuation2, &D3DLIGHT8::Theta,
                                   &D3DLIGHT8::Phi};
    for (auto m : members)
        for (float v : {kNaN, kInf}) {
            D3DLIGHT8 l = good;
            l.*m = v;
            EXPECT_EQ(device_->SetLight(1, &l), D3DERR_INVALIDCALL);
        }
    D3DLIGHT8 l = good;
    l.Diffuse.g = kNaN;
    EXPECT_EQ(device_->SetLight(1, &l), D3DERR_INVALIDCALL);
    l = good;
    l.Position.z = -kInf;
    EXPECT_EQ(device_->SetLight(1, &l), D3DERR_INVALIDCALL);
    l = good;
    l.Direction.x = kNaN;
    EXPECT_EQ(device_->SetLight(1, &l), D3DERR_INVALIDCALL);
    l = good;
    l.Ambient.a = kNaN;
    EXPECT_EQ(device_->SetLight(0, &l), D3DERR_INVALIDCALL);
    D3DLIGHT8 stored;
    ASSERT_EQ(device_->GetLight(0, &stored), D3D_OK);
    EXPECT_EQ(stored.Ambient.a, good.Ambient.a) << "a refused light replaced the stored one";
    EXPECT_EQ(device_->GetLight(1, &stored), D3DERR_INVALIDCALL) << "a refused light was stored";
}

// Mutation caught: report_unsupported appending " is not supported" to a
// message that already says so (the fixed-function key's messages).
TEST_F(DeviceTest, UnsupportedMessagesSayItOnce)
{
    EXPECT_EQ(device_->SetRenderState(D3DRS_SHADEMODE, D3DSHADE_PHONG), D3DERR_INVALIDCALL);
    d3dx_compat::report_unsupported("Test::Call", "D3DRS_X = 1 is not supported (A, B)");
    const std::string m = last_message();
    EXPECT_EQ(m.find("not supported"), m.rfind("not supported")) << m;
    d3dx_compat::report_unsupported("Test::Call", "gamma ramps");
    EXPECT_NE(last_message().find("gamma ramps is not supported"), std::string::npos) << last_message();
}

// Mutation caught: D3DXCompatRenderToSurfaceMultiSample without the size rules
// -> a 16384^2 x 4-sample request (4 GiB of colour) goes to GL (INVALIDCALL
// there only through a GL error, after llvmpipe tried), 8192^2 x 4 allocates 1 GiB.
TEST_F(DeviceTest, MultisampledRenderToSurfaceFollowsTheSizeRules)
{
    D3DCAPS8 caps;
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    struct Case {
        UINT w, h;
        HRESULT want;
    } cases[] = {{100000, 16, D3DERR_INVALIDCALL}, {8192, 8192, D3DERR_OUTOFVIDEOMEMORY}};
    for (const Case &c : cases) {
        if (c.want == D3DERR_OUTOFVIDEOMEMORY && c.w > caps.MaxTextureWidth) continue; // then it is INVALIDCALL
        ID3DXRenderToSurface *rts = nullptr;
        ASSERT_EQ(D3DXCreateRenderToSurface(device_, c.w, c.h, D3DFMT_A8R8G8B8, TRUE, D3DFMT_D24S8, &rts), D3D_OK);
        EXPECT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_4_SAMPLES), c.want) << c.w << "x" << c.h;
        EXPECT_EQ(rts->Release(), 0u);
    }
}
