// Messages name the function, are printed once, and
// every method outside the subset fails instead of doing nothing.
#include "test_device.h"

#include <algorithm>

#include "device/diagnostics.h"

using d3dx_compat_test::DeviceTest;

namespace {
size_t count_of(const std::string &message)
{
    const auto all = d3dx_compat::reported_messages();
    return static_cast<size_t>(std::count(all.begin(), all.end(), message));
}
} // namespace

TEST_F(DeviceTest, UnsupportedMethodMessageNamesTheMethod)
{
    d3dx_compat::clear_reported_messages();
    IDirect3DCubeTexture8 *cube = nullptr;
    EXPECT_EQ(device_->CreateCubeTexture(16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &cube), D3DERR_INVALIDCALL);
    const std::string expected =
        "d3dx_compat: IDirect3DDevice8::CreateCubeTexture: cube textures is not supported; returning D3DERR_INVALIDCALL";
    EXPECT_EQ(count_of(expected), 1u);
    testing::internal::CaptureStderr();
    EXPECT_EQ(device_->CreateCubeTexture(16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &cube), D3DERR_INVALIDCALL);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << "printed once per process";
    EXPECT_EQ(count_of(expected), 2u) << "but recorded every time";
}

TEST_F(DeviceTest, InvalidCallMessageNamesTheFunctionAndTheReason)
{
    d3dx_compat::clear_reported_messages();
    IDirect3DTexture8 *t = nullptr;
    EXPECT_EQ(device_->CreateTexture(8, 8, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &t),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(count_of("d3dx_compat: IDirect3DDevice8::CreateTexture: D3DUSAGE_RENDERTARGET requires "
                       "D3DPOOL_DEFAULT; returning D3DERR_INVALIDCALL"),
              1u);
}

TEST_F(DeviceTest, EveryMethodOutsideTheSubsetFails)
{
    // (The fixed-function methods are supported: tests/device/draw_api_test.cpp;
    // so are state blocks: tests/device/state_block_test.cpp.)
    DWORD dw = 0;
    UINT u = 0;
    IDirect3DVolumeTexture8 *vt = nullptr;
    IDirect3DSwapChain8 *sc = nullptr;
    D3DPRESENT_PARAMETERS pp = d3dx_compat_test::default_present_parameters();
    const HRESULT bad = D3DERR_INVALIDCALL;
    EXPECT_EQ(device_->CreateVolumeTexture(4, 4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &vt), bad);
    EXPECT_EQ(device_->CreateAdditionalSwapChain(&pp, &sc), bad);
    EXPECT_EQ(device_->CreatePixelShader(&dw, &dw), bad);
    EXPECT_EQ(device_->SetCurrentTexturePalette(0), bad);
    EXPECT_EQ(device_->GetCurrentTexturePalette(&u), bad);
    EXPECT_EQ(device_->DeletePatch(0), bad);
    EXPECT_FALSE(device_->ShowCursor(TRUE));
}
