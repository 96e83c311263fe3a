// Shared test helpers: a device on the selected (or a given) backend, or
// GTEST_SKIP() with the reason printed.
#pragma once

#include <gtest/gtest.h>

#include <d3d8.h>
#include <headless.h>

#include <string>

namespace d3dx_compat_test {

inline D3DPRESENT_PARAMETERS default_present_parameters(UINT w = 64, UINT h = 64, bool depth = true,
                                                        D3DFORMAT depth_format = D3DFMT_D24S8)
{
    D3DPRESENT_PARAMETERS pp = {};
    pp.BackBufferWidth = w;
    pp.BackBufferHeight = h;
    pp.BackBufferFormat = D3DFMT_X8R8G8B8;
    pp.BackBufferCount = 1;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.Windowed = TRUE;
    pp.EnableAutoDepthStencil = depth ? TRUE : FALSE;
    pp.AutoDepthStencilFormat = depth_format;
    return pp;
}

inline ULONG refcount(IUnknown *object)
{
    object->AddRef();
    return object->Release();
}

// Fixture: d3d_ and device_ ready, or the test is skipped with the reason.
class DeviceTest : public ::testing::Test {
protected:
    void SetUp() override { create(default_present_parameters()); }
    void create(D3DPRESENT_PARAMETERS pp)
    {
        d3d_ = Direct3DCreate8(D3D_SDK_VERSION);
        ASSERT_NE(d3d_, nullptr);
        const HRESULT hr = d3d_->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr,
                                              D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &device_);
        if (FAILED(hr)) {
            const std::string why = D3DXCompatGetLastError();
            d3d_->Release();
            d3d_ = nullptr;
            GTEST_SKIP() << "no D3D8 device on this machine: " << why;
        }
    }
    void TearDown() override
    {
        if (device_) {
            EXPECT_EQ(device_->Release(), 0u) << "the test leaked references on the device";
        }
        if (d3d_) {
            EXPECT_EQ(d3d_->Release(), 0u);
        }
    }

    // Reads one pixel of any colour surface (A8R8G8B8/X8R8G8B8) as 0xAARRGGBB via
    // CopyRects into an image surface, the D3D8 way.
    DWORD read_pixel(IDirect3DSurface8 *surface, LONG x, LONG y)
    {
        D3DSURFACE_DESC d;
        surface->GetDesc(&d);
        IDirect3DSurface8 *image = nullptr;
        EXPECT_EQ(device_->CreateImageSurface(d.Width, d.Height, d.Format, &image), D3D_OK);
        if (!image) return 0;
        EXPECT_EQ(device_->CopyRects(surface, nullptr, 0, image, nullptr), D3D_OK);
        D3DLOCKED_RECT lr;
        DWORD value = 0;
        if (image->LockRect(&lr, nullptr, D3DLOCK_READONLY) == D3D_OK) {
            value = reinterpret_cast<const DWORD *>(static_cast<const BYTE *>(lr.pBits) + y * lr.Pitch)[x];
            image->UnlockRect();
        }
        image->Release();
        return value;
    }
    DWORD read_back_buffer(LONG x, LONG y)
    {
        IDirect3DSurface8 *bb = nullptr;
        EXPECT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
        const DWORD v = read_pixel(bb, x, y);
        bb->Release();
        return v;
    }

    IDirect3D8 *d3d_ = nullptr;
    IDirect3DDevice8 *device_ = nullptr;
};

} // namespace d3dx_compat_test
