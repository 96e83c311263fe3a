// Textures and surfaces: creation rules, descriptions, LockRect/UnlockRect,
// CopyRects, render-target binding, depth-stencil queries.
#include "test_device.h"

#include <cstring>
#include <vector>

using d3dx_compat_test::DeviceTest;
using d3dx_compat_test::refcount;

namespace {
const D3DFORMAT kColorFormats[] = {D3DFMT_A8R8G8B8, D3DFMT_X8R8G8B8, D3DFMT_R5G6B5, D3DFMT_A1R5G5B5};
}

TEST_F(DeviceTest, CreateTextureLevelsAndDescs)
{
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(64, 16, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t), D3D_OK);
    EXPECT_EQ(t->GetLevelCount(), 7u) << "0 = full chain: 64x16 .. 1x1";
    EXPECT_EQ(t->GetType(), D3DRTYPE_TEXTURE);
    D3DSURFACE_DESC d;
    ASSERT_EQ(t->GetLevelDesc(2, &d), D3D_OK);
    EXPECT_EQ(d.Width, 16u);
    EXPECT_EQ(d.Height, 4u);
    EXPECT_EQ(d.Format, D3DFMT_A8R8G8B8);
    EXPECT_EQ(d.Type, D3DRTYPE_SURFACE);
    EXPECT_EQ(d.Pool, D3DPOOL_MANAGED);
    EXPECT_EQ(d.Usage, 0u);
    EXPECT_EQ(d.Size, 16u * 4u * 4u);
    ASSERT_EQ(t->GetLevelDesc(6, &d), D3D_OK);
    EXPECT_EQ(d.Width, 1u);
    EXPECT_EQ(d.Height, 1u);
    EXPECT_EQ(t->GetLevelDesc(7, &d), D3DERR_INVALIDCALL);
    IDirect3DSurface8 *s = nullptr;
    EXPECT_EQ(t->GetSurfaceLevel(7, &s), D3DERR_INVALIDCALL);
    EXPECT_EQ(t->GetSurfaceLevel(0, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(t->Release(), 0u);
    for (D3DFORMAT f : kColorFormats)
        for (D3DPOOL pool : {D3DPOOL_DEFAULT, D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM}) {
            ASSERT_EQ(device_->CreateTexture(8, 8, 1, 0, f, pool, &t), D3D_OK) << f << " pool " << pool;
            EXPECT_EQ(t->Release(), 0u);
        }
}

TEST_F(DeviceTest, CreateTextureInvalidCalls)
{
    IDirect3DTexture8 *t = reinterpret_cast<IDirect3DTexture8 *>(0x1);
    EXPECT_EQ(device_->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CreateTexture(0, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t), D3DERR_INVALIDCALL);
    EXPECT_EQ(t, nullptr);
    EXPECT_EQ(device_->CreateTexture(8, 8, 5, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t), D3DERR_INVALIDCALL)
        << "more levels than 8x8 has";
    EXPECT_EQ(device_->CreateTexture(8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t),
              D3DERR_INVALIDCALL)
        << "D3D8: render targets must be in D3DPOOL_DEFAULT";
    EXPECT_EQ(device_->CreateTexture(8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &t),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, static_cast<D3DPOOL>(3), &t), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CreateTexture(8, 8, 1, 0, D3DFMT_DXT1, D3DPOOL_MANAGED, &t), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CreateTexture(8, 8, 1, 0, D3DFMT_D16, D3DPOOL_DEFAULT, &t), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CreateTexture(8, 8, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &t),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CreateTexture(1u << 20, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t), D3DERR_INVALIDCALL);
}

TEST_F(DeviceTest, LockRectRoundTripsEveryFormatAndPool)
{
    for (D3DFORMAT f : kColorFormats)
        for (D3DPOOL pool : {D3DPOOL_DEFAULT, D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM}) {
            IDirect3DTexture8 *t = nullptr;
            ASSERT_EQ(device_->CreateTexture(5, 3, 2, 0, f, pool, &t), D3D_OK);
            const UINT bpp = (f == D3DFMT_A8R8G8B8 || f == D3DFMT_X8R8G8B8) ? 4 : 2;
            D3DLOCKED_RECT lr;
            ASSERT_EQ(t->LockRect(0, &lr, nullptr, 0), D3D_OK);
            EXPECT_GE(static_cast<UINT>(lr.Pitch), 5 * bpp);
            EXPECT_EQ(lr.Pitch % 4, 0);
            for (int y = 0; y < 3; ++y)
                for (UINT i = 0; i < 5 * bpp; ++i) static_cast<BYTE *>(lr.pBits)[y * lr.Pitch + i] = BYTE(y * 40 + i);
            EXPECT_EQ(t->LockRect(0, &lr, nullptr, 0), D3DERR_INVALIDCALL) << "already locked";
            ASSERT_EQ(t->UnlockRect(0), D3D_OK);
            EXPECT_EQ(t->UnlockRect(0), D3D_OK) << "D3D8: unlocking a texture level that is not locked is a no-op";
            ASSERT_EQ(t->LockRect(0, &lr, nullptr, D3DLOCK_READONLY), D3D_OK);
            for (int y = 0; y < 3; ++y)
                for (UINT i = 0; i < 5 * bpp; ++i) {
                    BYTE expect = BYTE(y * 40 + i);
                    if (f == D3DFMT_X8R8G8B8 && i % 4 == 3) continue; // X byte: undefined
                    if (f == D3DFMT_A1R5G5B5 && i % 2 == 1) expect = BYTE(expect); // exact: 16 bits kept
                    ASSERT_EQ(static_cast<const BYTE *>(lr.pBits)[y * lr.Pitch + i], expect)
                        << "format " << f << " pool " << pool << " row " << y << " byte " << i;
                }
            ASSERT_EQ(t->UnlockRect(0), D3D_OK);
            // Sub-rectangle: pBits points at (left, top).
            RECT r = {1, 1, 3, 2};
            ASSERT_EQ(t->LockRect(0, &lr, &r, 0), D3D_OK);
            EXPECT_EQ(static_cast<const BYTE *>(lr.pBits)[0], BYTE(40 + bpp));
            ASSERT_EQ(t->UnlockRect(0), D3D_OK);
            RECT bad = {3, 0, 6, 1};
            EXPECT_EQ(t->LockRect(0, &lr, &bad, 0), D3DERR_INVALIDCALL);
            EXPECT_EQ(t->LockRect(2, &lr, nullptr, 0), D3DERR_INVALIDCALL);
            EXPECT_EQ(t->LockRect(0, nullptr, nullptr, 0), D3DERR_INVALIDCALL);
            EXPECT_EQ(t->AddDirtyRect(nullptr), D3D_OK);
            EXPECT_EQ(t->Release(), 0u);
        }
}

TEST_F(DeviceTest, RenderTargetTexturesAreNotLockable)
{
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &t), D3D_OK);
    D3DSURFACE_DESC d;
    t->GetLevelDesc(0, &d);
    EXPECT_EQ(d.Usage, static_cast<DWORD>(D3DUSAGE_RENDERTARGET));
    D3DLOCKED_RECT lr;
    EXPECT_EQ(t->LockRect(0, &lr, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(t->Release(), 0u);
}

TEST_F(DeviceTest, StandaloneSurfaces)
{
    IDirect3DSurface8 *rt = nullptr, *ds = nullptr, *img = nullptr;
    EXPECT_EQ(device_->CreateRenderTarget(16, 16, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CreateRenderTarget(16, 16, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_2_SAMPLES, FALSE, &rt),
              D3DERR_NOTAVAILABLE);
    EXPECT_EQ(device_->CreateRenderTarget(16, 16, D3DFMT_D16, D3DMULTISAMPLE_NONE, FALSE, &rt), D3DERR_INVALIDCALL);
    ASSERT_EQ(device_->CreateRenderTarget(16, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, &rt), D3D_OK);
    EXPECT_EQ(device_->CreateDepthStencilSurface(16, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, &ds),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CreateDepthStencilSurface(16, 8, D3DFMT_D32, D3DMULTISAMPLE_NONE, &ds), D3DERR_INVALIDCALL);
    ASSERT_EQ(device_->CreateDepthStencilSurface(16, 8, D3DFMT_D16, D3DMULTISAMPLE_NONE, &ds), D3D_OK);
    EXPECT_EQ(device_->CreateImageSurface(16, 8, D3DFMT_D16, &img), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CreateImageSurface(0, 8, D3DFMT_A8R8G8B8, &img), D3DERR_INVALIDCALL);
    ASSERT_EQ(device_->CreateImageSurface(16, 8, D3DFMT_A8R8G8B8, &img), D3D_OK);
    D3DSURFACE_DESC d;
    rt->GetDesc(&d);
    EXPECT_EQ(d.Usage, static_cast<DWORD>(D3DUSAGE_RENDERTARGET));
    EXPECT_EQ(d.Pool, D3DPOOL_DEFAULT);
    ds->GetDesc(&d);
    EXPECT_EQ(d.Usage, static_cast<DWORD>(D3DUSAGE_DEPTHSTENCIL));
    EXPECT_EQ(d.Format, D3DFMT_D16);
    img->GetDesc(&d);
    EXPECT_EQ(d.Pool, D3DPOOL_SYSTEMMEM);
    EXPECT_EQ(d.Usage, 0u);
    D3DLOCKED_RECT lr;
    EXPECT_EQ(rt->LockRect(&lr, nullptr, 0), D3DERR_INVALIDCALL) << "created with Lockable = FALSE";
    EXPECT_EQ(ds->LockRect(&lr, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(img->LockRect(&lr, nullptr, 0), D3D_OK);
    EXPECT_EQ(img->UnlockRect(), D3D_OK);
    // Containers: standalone surfaces answer with the device.
    void *container = nullptr;
    EXPECT_EQ(img->GetContainer(IID_IDirect3DDevice8, &container), D3D_OK);
    EXPECT_EQ(container, device_);
    device_->Release();
    EXPECT_EQ(img->GetContainer(IID_IDirect3DTexture8, &container), E_NOINTERFACE);
    IDirect3DDevice8 *dev = nullptr;
    EXPECT_EQ(img->GetDevice(&dev), D3D_OK);
    EXPECT_EQ(dev, device_);
    dev->Release();
    EXPECT_EQ(rt->Release(), 0u);
    EXPECT_EQ(ds->Release(), 0u);
    EXPECT_EQ(img->Release(), 0u);
}

TEST_F(DeviceTest, LockableRenderTargetReadsWhatClearWrote)
{
    IDirect3DSurface8 *rt = nullptr;
    ASSERT_EQ(device_->CreateRenderTarget(8, 8, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, TRUE, &rt), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(rt, nullptr), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0x80402010, 1.0f, 0), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(rt->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(static_cast<const DWORD *>(lr.pBits)[9], 0x80402010u);
    rt->UnlockRect();
    IDirect3DSurface8 *bb = nullptr;
    device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb);
    IDirect3DSurface8 *ds = nullptr;
    device_->GetDepthStencilSurface(&ds);
    EXPECT_EQ(ds, nullptr) << "SetRenderTarget(rt, NULL) unbinds the depth buffer";
    EXPECT_EQ(device_->GetDepthStencilSurface(&ds), D3DERR_NOTFOUND);
    EXPECT_EQ(device_->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 1.0f, 0), D3DERR_INVALIDCALL) << "no depth buffer";
    bb->Release();
    EXPECT_EQ(rt->Release(), 0u) << "the device's binding is not a public reference";
    // The surface is still the render target (device-internal reference).
    IDirect3DSurface8 *current = nullptr;
    ASSERT_EQ(device_->GetRenderTarget(&current), D3D_OK);
    EXPECT_EQ(current, rt);
    EXPECT_EQ(current->Release(), 0u);
    ASSERT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    IDirect3DSurface8 *auto_ds = nullptr;
    EXPECT_EQ(device_->SetRenderTarget(bb, nullptr), D3D_OK); // frees the orphaned rt
    bb->Release();
    (void)auto_ds;
}

TEST_F(DeviceTest, SetRenderTargetRules)
{
    IDirect3DSurface8 *bb = nullptr, *ds = nullptr, *small_ds = nullptr, *img = nullptr;
    ASSERT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    ASSERT_EQ(device_->GetDepthStencilSurface(&ds), D3D_OK);
    ASSERT_EQ(device_->CreateDepthStencilSurface(16, 16, D3DFMT_D16, D3DMULTISAMPLE_NONE, &small_ds), D3D_OK);
    ASSERT_EQ(device_->CreateImageSurface(64, 64, D3DFMT_X8R8G8B8, &img), D3D_OK);
    EXPECT_EQ(device_->SetRenderTarget(img, ds), D3DERR_INVALIDCALL) << "not a render target";
    EXPECT_EQ(device_->SetRenderTarget(bb, bb), D3DERR_INVALIDCALL) << "not a depth-stencil";
    EXPECT_EQ(device_->SetRenderTarget(bb, small_ds), D3DERR_INVALIDCALL) << "depth smaller than the target";
    D3DVIEWPORT8 vp = {1, 2, 3, 4, 0.5f, 0.6f};
    ASSERT_EQ(device_->SetViewport(&vp), D3D_OK);
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(32, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &t), D3D_OK);
    IDirect3DSurface8 *level = nullptr;
    ASSERT_EQ(t->GetSurfaceLevel(0, &level), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(level, ds), D3D_OK);
    ASSERT_EQ(device_->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(vp.Width, 32u) << "D3D8: a new render target resets the viewport";
    EXPECT_EQ(vp.Height, 16u);
    EXPECT_EQ(vp.X, 0u);
    ASSERT_EQ(device_->SetRenderTarget(nullptr, ds), D3D_OK) << "D3D8: NULL keeps the render target";
    IDirect3DSurface8 *current = nullptr;
    device_->GetRenderTarget(&current);
    EXPECT_EQ(current, level);
    current->Release();
    ASSERT_EQ(device_->SetRenderTarget(bb, ds), D3D_OK);
    level->Release();
    EXPECT_EQ(t->Release(), 0u);
    EXPECT_EQ(small_ds->Release(), 0u);
    EXPECT_EQ(img->Release(), 0u);
    ds->Release();
    bb->Release();
}

TEST_F(DeviceTest, CopyRectsRules)
{
    IDirect3DSurface8 *a = nullptr, *b = nullptr, *c = nullptr, *ds = nullptr;
    ASSERT_EQ(device_->CreateImageSurface(8, 8, D3DFMT_A8R8G8B8, &a), D3D_OK);
    ASSERT_EQ(device_->CreateImageSurface(8, 8, D3DFMT_A8R8G8B8, &b), D3D_OK);
    ASSERT_EQ(device_->CreateImageSurface(8, 8, D3DFMT_R5G6B5, &c), D3D_OK);
    ASSERT_EQ(device_->GetDepthStencilSurface(&ds), D3D_OK);
    EXPECT_EQ(device_->CopyRects(nullptr, nullptr, 0, b, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CopyRects(a, nullptr, 0, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CopyRects(a, nullptr, 0, a, nullptr), D3DERR_INVALIDCALL) << "same surface";
    EXPECT_EQ(device_->CopyRects(a, nullptr, 0, c, nullptr), D3DERR_INVALIDCALL) << "format conversion";
    EXPECT_EQ(device_->CopyRects(ds, nullptr, 0, a, nullptr), D3DERR_INVALIDCALL) << "depth";
    RECT outside = {4, 4, 9, 8};
    EXPECT_EQ(device_->CopyRects(a, &outside, 1, b, nullptr), D3DERR_INVALIDCALL);
    RECT r = {0, 0, 4, 4};
    POINT p = {6, 6};
    EXPECT_EQ(device_->CopyRects(a, &r, 1, b, &p), D3DERR_INVALIDCALL) << "destination outside";
    D3DLOCKED_RECT lr;
    ASSERT_EQ(a->LockRect(&lr, nullptr, 0), D3D_OK);
    EXPECT_EQ(device_->CopyRects(a, nullptr, 0, b, nullptr), D3DERR_INVALIDCALL) << "locked";
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + y * lr.Pitch)[x] = DWORD(y * 8 + x);
    a->UnlockRect();
    RECT rects[2] = {{0, 0, 2, 2}, {5, 6, 8, 8}};
    POINT points[2] = {{6, 0}, {0, 5}};
    ASSERT_EQ(device_->CopyRects(a, rects, 2, b, points), D3D_OK);
    ASSERT_EQ(b->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    auto at = [&](int x, int y) { return reinterpret_cast<const DWORD *>(static_cast<BYTE *>(lr.pBits) + y * lr.Pitch)[x]; };
    EXPECT_EQ(at(6, 0), 0u);
    EXPECT_EQ(at(7, 1), 9u);
    EXPECT_EQ(at(0, 5), DWORD(6 * 8 + 5));
    EXPECT_EQ(at(2, 6), DWORD(7 * 8 + 7));
    b->UnlockRect();
    EXPECT_EQ(a->Release(), 0u);
    EXPECT_EQ(b->Release(), 0u);
    EXPECT_EQ(c->Release(), 0u);
    ds->Release();
}

TEST_F(DeviceTest, CopyRectsBetweenTexturesAndImages)
{
    // image -> managed texture -> render target texture -> image: GL and memory paths.
    IDirect3DSurface8 *img = nullptr, *out = nullptr, *lvl = nullptr, *rt_lvl = nullptr;
    IDirect3DTexture8 *tex = nullptr, *rt = nullptr;
    ASSERT_EQ(device_->CreateImageSurface(4, 4, D3DFMT_A8R8G8B8, &img), D3D_OK);
    ASSERT_EQ(device_->CreateImageSurface(4, 4, D3DFMT_A8R8G8B8, &out), D3D_OK);
    ASSERT_EQ(device_->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &tex), D3D_OK);
    ASSERT_EQ(device_->CreateTexture(4, 4, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &rt), D3D_OK);
    tex->GetSurfaceLevel(0, &lvl);
    rt->GetSurfaceLevel(0, &rt_lvl);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(img->LockRect(&lr, nullptr, 0), D3D_OK);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + i * lr.Pitch)[j] = 0xff000000u | DWORD(i << 8 | j);
    img->UnlockRect();
    ASSERT_EQ(device_->CopyRects(img, nullptr, 0, lvl, nullptr), D3D_OK);
    ASSERT_EQ(device_->CopyRects(lvl, nullptr, 0, rt_lvl, nullptr), D3D_OK);
    ASSERT_EQ(device_->CopyRects(rt_lvl, nullptr, 0, out, nullptr), D3D_OK);
    ASSERT_EQ(out->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(reinterpret_cast<const DWORD *>(static_cast<BYTE *>(lr.pBits) + 3 * lr.Pitch)[1], 0xff000301u);
    EXPECT_EQ(reinterpret_cast<const DWORD *>(lr.pBits)[0], 0xff000000u);
    out->UnlockRect();
    lvl->Release();
    rt_lvl->Release();
    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_EQ(rt->Release(), 0u);
    EXPECT_EQ(img->Release(), 0u);
    EXPECT_EQ(out->Release(), 0u);
}

TEST_F(DeviceTest, ClearRulesAndRects)
{
    EXPECT_EQ(device_->Clear(0, nullptr, 0x10, 0, 1.0f, 0), D3DERR_INVALIDCALL) << "unknown flag";
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0xff0000ff, 1.0f, 0),
              D3D_OK);
    EXPECT_EQ(read_back_buffer(10, 10) & 0xffffffu, 0x0000ffu);
    // Rects: D3D top-left origin; an inverted rect is ignored; rects are clipped to the viewport.
    D3DRECT rects[2] = {{0, 0, 8, 4}, {20, 20, 10, 10}};
    ASSERT_EQ(device_->Clear(2, rects, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(read_back_buffer(0, 0) & 0xffffffu, 0xff0000u);
    EXPECT_EQ(read_back_buffer(7, 3) & 0xffffffu, 0xff0000u);
    EXPECT_EQ(read_back_buffer(8, 3) & 0xffffffu, 0x0000ffu);
    EXPECT_EQ(read_back_buffer(0, 4) & 0xffffffu, 0x0000ffu);
    EXPECT_EQ(read_back_buffer(15, 15) & 0xffffffu, 0x0000ffu);
    D3DVIEWPORT8 vp = {32, 32, 16, 16, 0.0f, 1.0f};
    ASSERT_EQ(device_->SetViewport(&vp), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0), D3D_OK);
    EXPECT_EQ(read_back_buffer(31, 31) & 0xffffffu, 0x0000ffu);
    EXPECT_EQ(read_back_buffer(32, 32) & 0xffffffu, 0x00ff00u);
    EXPECT_EQ(read_back_buffer(47, 47) & 0xffffffu, 0x00ff00u);
    EXPECT_EQ(read_back_buffer(48, 47) & 0xffffffu, 0x0000ffu);
    D3DRECT big = {0, 0, 64, 64};
    ASSERT_EQ(device_->Clear(1, &big, D3DCLEAR_TARGET, 0xffffffff, 1.0f, 0), D3D_OK);
    EXPECT_EQ(read_back_buffer(0, 0) & 0xffffffu, 0xff0000u) << "rects are clipped to the viewport";
    EXPECT_EQ(read_back_buffer(40, 40) & 0xffffffu, 0xffffffu);
    EXPECT_EQ(device_->Clear(1, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK)
        << "Count with NULL rects clears the viewport";
    EXPECT_EQ(read_back_buffer(40, 40) & 0xffffffu, 0u);
}

TEST_F(DeviceTest, ClearStencilNeedsAStencilFormat)
{
    IDirect3DSurface8 *bb = nullptr, *d16 = nullptr;
    device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb);
    ASSERT_EQ(device_->CreateDepthStencilSurface(64, 64, D3DFMT_D16, D3DMULTISAMPLE_NONE, &d16), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(bb, d16), D3D_OK);
    EXPECT_EQ(device_->Clear(0, nullptr, D3DCLEAR_STENCIL, 0, 1.0f, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->Clear(0, nullptr, D3DCLEAR_ZBUFFER, 0, 0.5f, 0), D3D_OK);
    EXPECT_EQ(d16->Release(), 0u);
    bb->Release();
}

TEST_F(DeviceTest, GetFrontBufferAfterPresent)
{
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff336699, 1.0f, 0), D3D_OK);
    IDirect3DSurface8 *front = nullptr, *wrong = nullptr;
    ASSERT_EQ(device_->CreateImageSurface(64, 64, D3DFMT_A8R8G8B8, &front), D3D_OK);
    ASSERT_EQ(device_->CreateImageSurface(64, 64, D3DFMT_X8R8G8B8, &wrong), D3D_OK);
    EXPECT_EQ(device_->GetFrontBuffer(wrong), D3DERR_INVALIDCALL) << "D3D8 wants A8R8G8B8";
    EXPECT_EQ(device_->GetFrontBuffer(nullptr), D3DERR_INVALIDCALL);
    ASSERT_EQ(device_->GetFrontBuffer(front), D3D_OK);
    D3DLOCKED_RECT lr;
    front->LockRect(&lr, nullptr, D3DLOCK_READONLY);
    EXPECT_EQ(static_cast<const DWORD *>(lr.pBits)[5], 0xff000000u) << "nothing presented yet (X8: alpha reads 0xff)";
    front->UnlockRect();
    ASSERT_EQ(device_->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    ASSERT_EQ(device_->GetFrontBuffer(front), D3D_OK);
    front->LockRect(&lr, nullptr, D3DLOCK_READONLY);
    EXPECT_EQ(static_cast<const DWORD *>(lr.pBits)[5], 0xff336699u);
    front->UnlockRect();
    EXPECT_EQ(front->Release(), 0u);
    EXPECT_EQ(wrong->Release(), 0u);
}

TEST_F(DeviceTest, PrivateData)
{
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t), D3D_OK);
    const GUID g = {1, 2, 3, {4, 5, 6, 7, 8, 9, 10, 11}};
    const int value = 42;
    EXPECT_EQ(t->SetPrivateData(g, &value, sizeof value, 0), D3D_OK);
    int out = 0;
    DWORD size = 1;
    EXPECT_EQ(t->GetPrivateData(g, &out, &size), D3DERR_MOREDATA);
    EXPECT_EQ(size, sizeof value);
    EXPECT_EQ(t->GetPrivateData(g, &out, &size), D3D_OK);
    EXPECT_EQ(out, 42);
    EXPECT_EQ(t->FreePrivateData(g), D3D_OK);
    EXPECT_EQ(t->GetPrivateData(g, &out, &size), D3DERR_NOTFOUND);
    EXPECT_EQ(t->SetPriority(5), 0u);
    EXPECT_EQ(t->GetPriority(), 5u);
    EXPECT_EQ(t->SetLOD(1), 0u);
    EXPECT_EQ(t->GetLOD(), 0u) << "clamped to the last level of a 1-level texture";
    EXPECT_EQ(t->Release(), 0u);
}

TEST_F(DeviceTest, LockableBackBuffer)
{
    IDirect3DSurface8 *bb = nullptr;
    D3DLOCKED_RECT lr;
    ASSERT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    EXPECT_EQ(bb->LockRect(&lr, nullptr, 0), D3DERR_INVALIDCALL) << "no D3DPRESENTFLAG_LOCKABLE_BACKBUFFER";
    bb->Release();
    device_->Release();
    device_ = nullptr;
    d3d_->Release();
    d3d_ = nullptr;
    D3DPRESENT_PARAMETERS pp = d3dx_compat_test::default_present_parameters(16, 16, false);
    pp.Flags = D3DPRESENTFLAG_LOCKABLE_BACKBUFFER;
    create(pp);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0a0b0c, 1.0f, 0), D3D_OK);
    ASSERT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    ASSERT_EQ(bb->LockRect(&lr, nullptr, 0), D3D_OK);
    EXPECT_EQ(static_cast<DWORD *>(lr.pBits)[17] & 0xffffffu, 0x0a0b0cu);
    static_cast<DWORD *>(lr.pBits)[0] = 0xff00ff00;
    ASSERT_EQ(bb->UnlockRect(), D3D_OK);
    EXPECT_EQ(read_pixel(bb, 0, 0) & 0xffffffu, 0x00ff00u) << "UnlockRect wrote back";
    bb->Release();
}

TEST_F(DeviceTest, UpdateTextureFromSystemMemory)
{
    IDirect3DTexture8 *sys = nullptr, *def = nullptr, *managed = nullptr, *small = nullptr;
    ASSERT_EQ(device_->CreateTexture(4, 4, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &sys), D3D_OK);
    ASSERT_EQ(device_->CreateTexture(4, 4, 2, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &def), D3D_OK);
    ASSERT_EQ(device_->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &managed), D3D_OK);
    ASSERT_EQ(device_->CreateTexture(2, 2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &small), D3D_OK);
    for (UINT level = 0; level < 2; ++level) {
        D3DLOCKED_RECT lr;
        ASSERT_EQ(sys->LockRect(level, &lr, nullptr, 0), D3D_OK);
        static_cast<DWORD *>(lr.pBits)[0] = 0xff000000u | (level + 1);
        sys->UnlockRect(level);
    }
    EXPECT_EQ(device_->UpdateTexture(nullptr, def), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->UpdateTexture(managed, def), D3DERR_INVALIDCALL) << "source must be SYSTEMMEM";
    EXPECT_EQ(device_->UpdateTexture(sys, managed), D3DERR_INVALIDCALL) << "destination must be DEFAULT";
    EXPECT_EQ(device_->UpdateTexture(sys, small), D3DERR_INVALIDCALL) << "sizes differ";
    ASSERT_EQ(device_->UpdateTexture(sys, def), D3D_OK);
    for (UINT level = 0; level < 2; ++level) {
        D3DLOCKED_RECT lr;
        ASSERT_EQ(def->LockRect(level, &lr, nullptr, D3DLOCK_READONLY), D3D_OK);
        EXPECT_EQ(static_cast<const DWORD *>(lr.pBits)[0], 0xff000000u | (level + 1));
        def->UnlockRect(level);
    }
    EXPECT_EQ(sys->Release(), 0u);
    EXPECT_EQ(def->Release(), 0u);
    EXPECT_EQ(managed->Release(), 0u);
    EXPECT_EQ(small->Release(), 0u);
}
