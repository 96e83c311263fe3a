// Exact D3D8 refcount semantics (as conformance suites check them on native):
// resources hold the device; implicit surfaces start at 0, never go below 0,
// hold the device while > 0 and live as long as it; a texture level's count
// is the texture's; the device's render-target binding is not a public ref.
#include "test_device.h"

using d3dx_compat_test::DeviceTest;
using d3dx_compat_test::refcount;

TEST_F(DeviceTest, ResourcesHoldTheDevice)
{
    ULONG expected = refcount(device_);
    ASSERT_EQ(expected, 1u);
    IDirect3DTexture8 *t = nullptr;
    IDirect3DSurface8 *rt = nullptr, *ds = nullptr, *img = nullptr;
    ASSERT_EQ(device_->CreateTexture(8, 8, 3, 0, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &t), D3D_OK);
    EXPECT_EQ(refcount(device_), ++expected);
    ASSERT_EQ(device_->CreateRenderTarget(8, 8, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, TRUE, &rt), D3D_OK);
    EXPECT_EQ(refcount(device_), ++expected);
    ASSERT_EQ(device_->CreateDepthStencilSurface(8, 8, D3DFMT_D16, D3DMULTISAMPLE_NONE, &ds), D3D_OK);
    EXPECT_EQ(refcount(device_), ++expected);
    ASSERT_EQ(device_->CreateImageSurface(8, 8, D3DFMT_X8R8G8B8, &img), D3D_OK);
    EXPECT_EQ(refcount(device_), ++expected);
    EXPECT_EQ(refcount(rt), 1u);
    EXPECT_EQ(refcount(ds), 1u);
    EXPECT_EQ(refcount(img), 1u);

    // GetSurfaceLevel: the device count is unchanged, the texture's and the surface's are one count.
    IDirect3DSurface8 *level = nullptr;
    ASSERT_EQ(t->GetSurfaceLevel(1, &level), D3D_OK);
    EXPECT_EQ(refcount(device_), expected);
    EXPECT_EQ(refcount(t), 2u);
    EXPECT_EQ(refcount(level), 2u);
    EXPECT_EQ(level->AddRef(), 3u);
    EXPECT_EQ(refcount(t), 3u);
    EXPECT_EQ(level->Release(), 2u);
    EXPECT_EQ(t->Release(), 1u);
    EXPECT_EQ(refcount(level), 1u);
    void *container = nullptr;
    ASSERT_EQ(level->GetContainer(IID_IDirect3DTexture8, &container), D3D_OK);
    EXPECT_EQ(container, t);
    EXPECT_EQ(refcount(t), 2u);
    t->Release();

    // The device is released first; the resources keep it alive (native order).
    EXPECT_EQ(device_->Release(), --expected);
    EXPECT_EQ(t->Release(), 0u);
    EXPECT_EQ(rt->Release(), 0u);
    EXPECT_EQ(ds->Release(), 0u);
    EXPECT_EQ(img->Release(), 0u);
    device_ = nullptr; // the last release above destroyed it
    EXPECT_EQ(refcount(d3d_), 1u) << "the device released the D3D object";
}

TEST_F(DeviceTest, ImplicitSurfacesFollowNativeRules)
{
    ULONG expected = refcount(device_);
    IDirect3DSurface8 *rt = nullptr;
    ASSERT_EQ(device_->GetRenderTarget(&rt), D3D_OK);
    EXPECT_EQ(refcount(device_), ++expected);
    EXPECT_EQ(refcount(rt), 1u);
    EXPECT_EQ(rt->AddRef(), 2u);
    EXPECT_EQ(refcount(device_), expected);
    EXPECT_EQ(rt->Release(), 1u);
    EXPECT_EQ(refcount(device_), expected);
    IDirect3DSurface8 *rt2 = nullptr;
    ASSERT_EQ(device_->GetRenderTarget(&rt2), D3D_OK);
    EXPECT_EQ(refcount(rt), 2u);
    EXPECT_EQ(rt->Release(), 1u);
    EXPECT_EQ(rt->Release(), 0u);
    EXPECT_EQ(refcount(device_), --expected);
    // Released with the device: AddRef at 0 is fine and takes the device again.
    EXPECT_EQ(rt->AddRef(), 1u);
    EXPECT_EQ(refcount(device_), ++expected);
    EXPECT_EQ(rt->Release(), 0u);
    EXPECT_EQ(refcount(device_), --expected);
    EXPECT_EQ(rt->Release(), 0u) << "never below 0";
    EXPECT_EQ(rt->Release(), 0u);
    EXPECT_EQ(rt2, rt);

    IDirect3DSurface8 *bb = nullptr;
    ASSERT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    EXPECT_EQ(bb, rt) << "render target and back buffer are identical";
    void *container = nullptr;
    ASSERT_EQ(bb->GetContainer(IID_IDirect3DDevice8, &container), D3D_OK);
    EXPECT_EQ(container, device_) << "an implicit surface's container is the device";
    device_->Release();
    EXPECT_EQ(bb->Release(), 0u);
    EXPECT_EQ(device_->GetBackBuffer(1, D3DBACKBUFFER_TYPE_MONO, &bb), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, nullptr), D3DERR_INVALIDCALL);

    IDirect3DSurface8 *ds = nullptr;
    ASSERT_EQ(device_->GetDepthStencilSurface(&ds), D3D_OK);
    EXPECT_EQ(refcount(device_), ++expected);
    EXPECT_EQ(ds->Release(), 0u);
    EXPECT_EQ(refcount(device_), --expected);
}

TEST_F(DeviceTest, BindingARenderTargetIsNotAPublicReference)
{
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &t), D3D_OK);
    IDirect3DSurface8 *level = nullptr, *bb = nullptr;
    t->GetSurfaceLevel(0, &level);
    EXPECT_EQ(refcount(t), 2u);
    ASSERT_EQ(device_->SetRenderTarget(level, nullptr), D3D_OK);
    EXPECT_EQ(refcount(t), 2u);
    device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb);
    ASSERT_EQ(device_->SetRenderTarget(bb, nullptr), D3D_OK);
    EXPECT_EQ(refcount(t), 2u);
    bb->Release();
    level->Release();
    EXPECT_EQ(t->Release(), 0u);
}
