// IDirect3D8 and device creation: adapter queries, format checks, caps,
// CreateDevice argument checks, backend selection and failure messages.
#include "test_device.h"

#include <cstddef>
#include <cstdlib>
#include <cstring>

#include "backend/gl_backend.h"
#include "gl_version_override.h"

using d3dx_compat_test::default_present_parameters;
using d3dx_compat_test::DeviceTest;
using d3dx_compat_test::refcount;

TEST(Direct3DCreate8Test, RejectsWrongSdkVersion)
{
    EXPECT_EQ(Direct3DCreate8(D3D_SDK_VERSION + 1), nullptr);
    IDirect3D8 *d3d = Direct3DCreate8(D3D_SDK_VERSION);
    ASSERT_NE(d3d, nullptr);
    EXPECT_EQ(d3d->Release(), 0u);
}

TEST(Direct3DCreate8Test, ErrorCodesHaveSdkValues)
{
    EXPECT_EQ(static_cast<uint32_t>(D3DERR_INVALIDCALL), 0x8876086Cu);
    EXPECT_EQ(static_cast<uint32_t>(D3DERR_NOTAVAILABLE), 0x8876086Au);
    EXPECT_EQ(static_cast<uint32_t>(D3DERR_OUTOFVIDEOMEMORY), 0x8876017Cu);
    EXPECT_EQ(static_cast<uint32_t>(D3DERR_WRONGTEXTUREFORMAT), 0x88760818u);
    EXPECT_EQ(static_cast<uint32_t>(D3DERR_NOTFOUND), 0x88760866u);
    EXPECT_EQ(D3D_SDK_VERSION, 220);
    EXPECT_EQ(D3DFMT_A8R8G8B8, 21);
    EXPECT_EQ(D3DFMT_D24S8, 75);
    EXPECT_EQ(D3DRS_ZENABLE, 7);
    EXPECT_EQ(D3DRS_NORMALORDER, 173);
    EXPECT_EQ(D3DTSS_RESULTARG, 28);
    EXPECT_EQ(D3DTS_WORLD, 256);
    EXPECT_EQ(D3DCOLOR_ARGB(0x12, 0x34, 0x56, 0x78), 0x12345678u);
    EXPECT_EQ(offsetof(D3DPRESENT_PARAMETERS, hDeviceWindow), 24u);
    EXPECT_EQ(sizeof(D3DSURFACE_DESC), 32u);
    EXPECT_EQ(sizeof(D3DADAPTER_IDENTIFIER8), 1024u + 8u + 16u + 16u + 4u + 4u);
}

TEST(Direct3D8Test, AdapterQueries)
{
    IDirect3D8 *d3d = Direct3DCreate8(D3D_SDK_VERSION);
    ASSERT_NE(d3d, nullptr);
    EXPECT_EQ(d3d->GetAdapterCount(), 1u);
    D3DADAPTER_IDENTIFIER8 id;
    EXPECT_EQ(d3d->GetAdapterIdentifier(1, 0, &id), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->GetAdapterIdentifier(0, 0, nullptr), D3DERR_INVALIDCALL);
    ASSERT_EQ(d3d->GetAdapterIdentifier(0, 0, &id), D3D_OK);
    EXPECT_NE(std::strstr(id.Driver, "d3dx_compat"), nullptr);
    EXPECT_GT(std::strlen(id.Description), 0u) << "the GL renderer string";
    D3DDISPLAYMODE mode;
    EXPECT_EQ(d3d->GetAdapterModeCount(0), 1u);
    EXPECT_EQ(d3d->EnumAdapterModes(0, 1, &mode), D3DERR_INVALIDCALL);
    ASSERT_EQ(d3d->GetAdapterDisplayMode(0, &mode), D3D_OK);
    EXPECT_EQ(mode.Format, D3DFMT_X8R8G8B8);
    EXPECT_EQ(d3d->CheckDeviceType(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8, TRUE), D3D_OK);
    EXPECT_EQ(d3d->CheckDeviceType(0, D3DDEVTYPE_REF, D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8, TRUE), D3DERR_NOTAVAILABLE);
    EXPECT_EQ(d3d->CheckDeviceType(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DFMT_R5G6B5, TRUE), D3DERR_NOTAVAILABLE);
    EXPECT_EQ(d3d->GetAdapterMonitor(0), nullptr);
    EXPECT_EQ(d3d->Release(), 0u);
}

TEST(Direct3D8Test, CheckDeviceFormatCoversTheSubset)
{
    IDirect3D8 *d3d = Direct3DCreate8(D3D_SDK_VERSION);
    ASSERT_NE(d3d, nullptr);
    for (D3DFORMAT f : {D3DFMT_A8R8G8B8, D3DFMT_X8R8G8B8, D3DFMT_R5G6B5, D3DFMT_A1R5G5B5}) {
        EXPECT_EQ(d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, 0, D3DRTYPE_TEXTURE, f), D3D_OK) << f;
        EXPECT_EQ(d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DUSAGE_RENDERTARGET, D3DRTYPE_TEXTURE, f),
                  D3D_OK)
            << f;
    }
    for (D3DFORMAT f : {D3DFMT_D16, D3DFMT_D24S8, D3DFMT_D24X8, D3DFMT_D32F_LOCKABLE})
        EXPECT_EQ(d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DUSAGE_DEPTHSTENCIL, D3DRTYPE_SURFACE, f),
                  D3D_OK)
            << f;
    for (D3DFORMAT f : {D3DFMT_DXT1, D3DFMT_P8, D3DFMT_L8, D3DFMT_A4R4G4B4, D3DFMT_D32})
        EXPECT_EQ(d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, 0, D3DRTYPE_TEXTURE, f),
                  D3DERR_NOTAVAILABLE)
            << f;
    EXPECT_EQ(d3d->CheckDeviceFormat(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, 0, D3DRTYPE_CUBETEXTURE, D3DFMT_A8R8G8B8),
              D3DERR_NOTAVAILABLE);
    EXPECT_EQ(d3d->CheckDeviceMultiSampleType(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, TRUE, D3DMULTISAMPLE_NONE), D3D_OK);
    EXPECT_EQ(d3d->CheckDeviceMultiSampleType(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, TRUE, D3DMULTISAMPLE_4_SAMPLES),
              D3DERR_NOTAVAILABLE);
    EXPECT_EQ(d3d->CheckDepthStencilMatch(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, D3DFMT_X8R8G8B8, D3DFMT_D24S8), D3D_OK);
    EXPECT_EQ(d3d->Release(), 0u);
}

TEST(Direct3D8Test, CapsAreHonest)
{
    IDirect3D8 *d3d = Direct3DCreate8(D3D_SDK_VERSION);
    ASSERT_NE(d3d, nullptr);
    D3DCAPS8 caps;
    EXPECT_EQ(d3d->GetDeviceCaps(0, D3DDEVTYPE_HAL, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d->GetDeviceCaps(0, D3DDEVTYPE_REF, &caps), D3DERR_NOTAVAILABLE);
    ASSERT_EQ(d3d->GetDeviceCaps(0, D3DDEVTYPE_HAL, &caps), D3D_OK);
    EXPECT_EQ(caps.DeviceType, D3DDEVTYPE_HAL);
    EXPECT_GE(caps.MaxTextureWidth, 2048u);
    EXPECT_EQ(caps.VertexShaderVersion, 0u) << "no programmable shaders";
    EXPECT_EQ(caps.PixelShaderVersion, 0u);
    EXPECT_EQ(caps.TextureCaps & D3DPTEXTURECAPS_CUBEMAP, 0u);
    EXPECT_EQ(caps.TextureCaps & D3DPTEXTURECAPS_VOLUMEMAP, 0u);
    EXPECT_NE(caps.TextureCaps & D3DPTEXTURECAPS_MIPMAP, 0u);
    EXPECT_EQ(d3d->Release(), 0u);
}

class CreateDeviceArgs : public ::testing::Test {
protected:
    void SetUp() override
    {
        d3d_ = Direct3DCreate8(D3D_SDK_VERSION);
        ASSERT_NE(d3d_, nullptr);
    }
    void TearDown() override { EXPECT_EQ(d3d_->Release(), 0u); }
    HRESULT create(D3DPRESENT_PARAMETERS pp, DWORD flags = D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                   D3DDEVTYPE type = D3DDEVTYPE_HAL, UINT adapter = 0)
    {
        IDirect3DDevice8 *device = reinterpret_cast<IDirect3DDevice8 *>(0x1);
        const HRESULT hr = d3d_->CreateDevice(adapter, type, nullptr, flags, &pp, &device);
        if (SUCCEEDED(hr)) {
            EXPECT_EQ(device->Release(), 0u);
        } else {
            EXPECT_EQ(device, nullptr) << "D3D8 clears *ppReturnedDeviceInterface on failure";
        }
        return hr;
    }
    IDirect3D8 *d3d_ = nullptr;
};

TEST_F(CreateDeviceArgs, InvalidCalls)
{
    D3DPRESENT_PARAMETERS pp = default_present_parameters();
    EXPECT_EQ(d3d_->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, nullptr),
              D3DERR_INVALIDCALL);
    IDirect3DDevice8 *device = nullptr;
    EXPECT_EQ(d3d_->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING, nullptr, &device),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(create(pp, D3DCREATE_SOFTWARE_VERTEXPROCESSING, D3DDEVTYPE_HAL, 1), D3DERR_INVALIDCALL);
    EXPECT_EQ(create(pp, 0), D3DERR_INVALIDCALL) << "no vertex-processing flag";
    EXPECT_EQ(create(pp, D3DCREATE_SOFTWARE_VERTEXPROCESSING | D3DCREATE_HARDWARE_VERTEXPROCESSING),
              D3DERR_INVALIDCALL);
    D3DPRESENT_PARAMETERS zero = pp;
    zero.BackBufferWidth = 0;
    EXPECT_EQ(create(zero), D3DERR_INVALIDCALL) << "a zero size needs a window";
    D3DPRESENT_PARAMETERS fmt = pp;
    fmt.BackBufferFormat = D3DFMT_R5G6B5;
    EXPECT_EQ(create(fmt), D3DERR_INVALIDCALL);
    D3DPRESENT_PARAMETERS ds = pp;
    ds.AutoDepthStencilFormat = D3DFMT_D32;
    EXPECT_EQ(create(ds), D3DERR_INVALIDCALL);
    D3DPRESENT_PARAMETERS count = pp;
    count.BackBufferCount = 4;
    EXPECT_EQ(create(count), D3DERR_INVALIDCALL);
    EXPECT_EQ(create(pp, D3DCREATE_SOFTWARE_VERTEXPROCESSING, D3DDEVTYPE_REF), D3DERR_NOTAVAILABLE);
    D3DPRESENT_PARAMETERS ms = pp;
    ms.MultiSampleType = D3DMULTISAMPLE_4_SAMPLES;
    EXPECT_EQ(create(ms), D3DERR_NOTAVAILABLE);
}

TEST_F(CreateDeviceArgs, EveryDepthFormatAndBothBackBufferFormats)
{
    for (D3DFORMAT bb : {D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8})
        for (D3DFORMAT ds : {D3DFMT_D16, D3DFMT_D24S8, D3DFMT_D24X8, D3DFMT_D32F_LOCKABLE}) {
            D3DPRESENT_PARAMETERS pp = default_present_parameters(32, 16, true, ds);
            pp.BackBufferFormat = bb;
            const HRESULT hr = create(pp);
            if (hr == D3DERR_NOTAVAILABLE) GTEST_SKIP() << D3DXCompatGetLastError();
            EXPECT_EQ(hr, D3D_OK) << bb << " " << ds;
        }
}

TEST_F(CreateDeviceArgs, NoGl45GivesNotAvailableWithTheCause)
{
    // The context claims 4.4: the device needs 4.5 and says what it got.
    d3dx_compat_test::override_gl_version(4, 4);
    const HRESULT hr = create(default_present_parameters());
    d3dx_compat_test::override_gl_version(0, 0);
    EXPECT_EQ(hr, D3DERR_NOTAVAILABLE);
    const std::string why = D3DXCompatGetLastError();
    EXPECT_NE(why.find("IDirect3D8::CreateDevice"), std::string::npos) << why;
    EXPECT_NE(why.find("needs OpenGL 4.5 core, the context is '4.4 "), std::string::npos) << why;
}

TEST_F(CreateDeviceArgs, UnknownBackendGivesNotAvailableWithTheCause)
{
    const char *old = std::getenv("D3DX_COMPAT_BACKEND");
    const std::string saved = old ? old : "";
    setenv("D3DX_COMPAT_BACKEND", "vulkan", 1);
    const HRESULT hr = create(default_present_parameters());
    if (old)
        setenv("D3DX_COMPAT_BACKEND", saved.c_str(), 1);
    else
        unsetenv("D3DX_COMPAT_BACKEND");
    EXPECT_EQ(hr, D3DERR_NOTAVAILABLE);
    const std::string why = D3DXCompatGetLastError();
    EXPECT_NE(why.find("D3DX_COMPAT_BACKEND='vulkan'"), std::string::npos) << why;
}

TEST_F(CreateDeviceArgs, HeadlessApiSelectsTheBackend)
{
    EXPECT_EQ(D3DXCompatSetBackend(static_cast<D3DX_COMPAT_BACKEND>(7)), E_INVALIDARG);
    ASSERT_EQ(D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_OSMESA), S_OK);
    EXPECT_EQ(D3DXCompatGetBackend(), D3DX_COMPAT_BACKEND_OSMESA);
    EXPECT_EQ(create(default_present_parameters()), D3D_OK);
    ASSERT_EQ(D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_EGL), S_OK);
    EXPECT_EQ(D3DXCompatGetBackend(), D3DX_COMPAT_BACKEND_EGL);
    const HRESULT hr = create(default_present_parameters());
    const std::string why = D3DXCompatGetLastError();
    D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_DEFAULT);
    if (hr == D3DERR_NOTAVAILABLE) GTEST_SKIP() << "EGL unavailable here: " << why;
    EXPECT_EQ(hr, D3D_OK);
}

TEST_F(DeviceTest, DeviceHoldsTheD3DObjectAndReportsItsParameters)
{
    EXPECT_EQ(refcount(d3d_), 2u);
    IDirect3D8 *d3d = nullptr;
    ASSERT_EQ(device_->GetDirect3D(&d3d), D3D_OK);
    EXPECT_EQ(d3d, d3d_);
    EXPECT_EQ(d3d->Release(), 2u);
    D3DDEVICE_CREATION_PARAMETERS cp;
    ASSERT_EQ(device_->GetCreationParameters(&cp), D3D_OK);
    EXPECT_EQ(cp.DeviceType, D3DDEVTYPE_HAL);
    EXPECT_EQ(cp.BehaviorFlags, static_cast<DWORD>(D3DCREATE_SOFTWARE_VERTEXPROCESSING));
    D3DCAPS8 caps;
    EXPECT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    EXPECT_EQ(device_->TestCooperativeLevel(), D3D_OK);
    EXPECT_NE(std::string(D3DXCompatGetRendererString(device_)), "");
    void *p = nullptr;
    EXPECT_EQ(device_->QueryInterface(IID_IDirect3DDevice8, &p), S_OK);
    EXPECT_EQ(p, device_);
    device_->Release();
    EXPECT_EQ(device_->QueryInterface(IID_IDirect3DTexture8, &p), E_NOINTERFACE);
    EXPECT_EQ(p, nullptr);
}

TEST_F(DeviceTest, PresentCountsFrames)
{
    EXPECT_EQ(D3DXCompatGetPresentCount(device_), 0u);
    EXPECT_EQ(device_->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    EXPECT_EQ(device_->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    EXPECT_EQ(D3DXCompatGetPresentCount(device_), 2u);
    RECT r = {0, 0, 1, 1};
    EXPECT_EQ(device_->Present(&r, nullptr, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCompatGetPresentCount(device_), 2u);
}

TEST_F(DeviceTest, SceneNesting)
{
    EXPECT_EQ(device_->EndScene(), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->BeginScene(), D3D_OK);
    EXPECT_EQ(device_->BeginScene(), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->EndScene(), D3D_OK);
    EXPECT_EQ(device_->EndScene(), D3DERR_INVALIDCALL);
}

TEST_F(DeviceTest, ViewportIncludingDepthRange)
{
    D3DVIEWPORT8 vp;
    ASSERT_EQ(device_->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(vp.X, 0u);
    EXPECT_EQ(vp.Width, 64u);
    EXPECT_EQ(vp.Height, 64u);
    EXPECT_EQ(vp.MinZ, 0.0f);
    EXPECT_EQ(vp.MaxZ, 1.0f);
    const D3DVIEWPORT8 set = {8, 16, 32, 40, 0.25f, 0.75f};
    ASSERT_EQ(device_->SetViewport(&set), D3D_OK);
    ASSERT_EQ(device_->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(std::memcmp(&vp, &set, sizeof vp), 0);
    const D3DVIEWPORT8 outside = {40, 0, 32, 8, 0.0f, 1.0f};
    EXPECT_EQ(device_->SetViewport(&outside), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->SetViewport(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->GetViewport(nullptr), D3DERR_INVALIDCALL);
}
