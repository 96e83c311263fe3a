// Resource lifetime: creating and releasing 10,000 textures, 10,000
// ID3DXRenderToSurface objects and 10,000 devices leaves the live GL object
// count and RSS (and, for devices, open file descriptors) flat.
#include "test_device.h"

#include <d3dx8core.h>

#include <dirent.h>

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

#include "backend/gl_backend.h"
#include "device/diagnostics.h"

using d3dx_compat_test::DeviceTest;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kRssIsMeaningful = false; // ASan's quarantine keeps freed memory resident
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kRssIsMeaningful = false;
#else
constexpr bool kRssIsMeaningful = true;
#endif
#else
constexpr bool kRssIsMeaningful = true;
#endif

long rss_kib()
{
    long pages_total = 0, pages_resident = 0;
    FILE *f = std::fopen("/proc/self/statm", "r");
    if (!f) return -1;
    if (std::fscanf(f, "%ld %ld", &pages_total, &pages_resident) != 2) pages_resident = -1;
    std::fclose(f);
    return pages_resident * (sysconf(_SC_PAGESIZE) / 1024);
}

long open_fds()
{
    DIR *d = opendir("/proc/self/fd");
    if (!d) return -1;
    long n = 0;
    while (const dirent *e = readdir(d))
        if (e->d_name[0] != '.') ++n;
    closedir(d);
    return n - 1; // opendir's own descriptor
}

// D3DX_COMPAT_DEVICE_LOOP=N shortens the 10,000-device loop (the ASan pass of
// scripts/test.sh sets it: a device is a GL context, slow under ASan).
int device_loop_count()
{
    const char *env = std::getenv("D3DX_COMPAT_DEVICE_LOOP");
    const int n = env ? std::atoi(env) : 0;
    return n >= 100 ? n : 10000;
}

} // namespace

TEST_F(DeviceTest, TenThousandTexturesLeaveGlObjectsAndRssFlat)
{
    using d3dx_compat::live_gl_objects_total;
    // Warm-up: allocator pools and driver caches settle.
    for (int i = 0; i < 500; ++i) {
        IDirect3DTexture8 *t = nullptr;
        ASSERT_EQ(device_->CreateTexture(16, 16, 0, i % 2 ? D3DUSAGE_RENDERTARGET : 0, D3DFMT_X8R8G8B8,
                                         D3DPOOL_DEFAULT, &t),
                  D3D_OK);
        t->Release();
    }
    const long objects = live_gl_objects_total();
    const long rss = rss_kib();
    for (int i = 0; i < 10000; ++i) {
        IDirect3DTexture8 *t = nullptr;
        const D3DPOOL pool = i % 3 == 0 ? D3DPOOL_MANAGED : i % 3 == 1 ? D3DPOOL_DEFAULT : D3DPOOL_SYSTEMMEM;
        ASSERT_EQ(device_->CreateTexture(16, 16, 0, 0, D3DFMT_A8R8G8B8, pool, &t), D3D_OK);
        IDirect3DSurface8 *s = nullptr;
        t->GetSurfaceLevel(0, &s);
        s->Release();
        ASSERT_EQ(t->Release(), 0u);
    }
    EXPECT_EQ(live_gl_objects_total(), objects);
    const long growth = rss_kib() - rss;
    std::printf("RSS growth over 10,000 textures: %ld KiB\n", growth);
    if (kRssIsMeaningful) {
        EXPECT_LT(growth, 4096) << "RSS grew by " << growth << " KiB";
    }
}

TEST_F(DeviceTest, TenThousandRenderToSurfaceObjectsLeaveGlObjectsAndRssFlat)
{
    using d3dx_compat::live_gl_objects_total;
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &t), D3D_OK);
    IDirect3DSurface8 *s = nullptr;
    t->GetSurfaceLevel(0, &s);
    auto one = [&](int i) {
        ID3DXRenderToSurface *rts = nullptr;
        ASSERT_EQ(D3DXCreateRenderToSurface(device_, 16, 16, D3DFMT_X8R8G8B8, i % 2, D3DFMT_D16, &rts), D3D_OK);
        if (i % 4 < 2) {
            ASSERT_EQ(rts->BeginScene(s, nullptr), D3D_OK);
            ASSERT_EQ(rts->EndScene(), D3D_OK);
        }
        ASSERT_EQ(rts->Release(), 0u);
    };
    for (int i = 0; i < 500; ++i) one(i);
    const long objects = live_gl_objects_total();
    const long rss = rss_kib();
    for (int i = 0; i < 10000; ++i) one(i);
    EXPECT_EQ(live_gl_objects_total(), objects);
    const long growth = rss_kib() - rss;
    std::printf("RSS growth over 10,000 ID3DXRenderToSurface: %ld KiB\n", growth);
    if (kRssIsMeaningful) {
        EXPECT_LT(growth, 4096) << "RSS grew by " << growth << " KiB";
    }
    s->Release();
    EXPECT_EQ(t->Release(), 0u);
}

TEST(DeviceLifetime, TenThousandDevicesLeaveGlObjectsRssAndFileDescriptorsFlat)
{
    // Catches: a device (its GL context, FBOs, front buffer), its texture or
    // its RTS leaking per iteration - GL objects would grow by >= 1 per device,
    // RSS by the context's allocations (well above the slack over 9,000
    // devices), descriptors by one per leaked EGL/OSMesa display or file.
    using d3dx_compat::live_gl_objects_total;
    const int total = device_loop_count();
    IDirect3D8 *d3d = Direct3DCreate8(D3D_SDK_VERSION);
    ASSERT_NE(d3d, nullptr);
    auto one = [&](int i) {
        D3DPRESENT_PARAMETERS pp = d3dx_compat_test::default_present_parameters(32, 32, i % 2 == 0);
        IDirect3DDevice8 *device = nullptr;
        const HRESULT hr =
            d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &device);
        if (i == 0 && FAILED(hr)) GTEST_SKIP() << D3DXCompatGetLastError();
        ASSERT_EQ(hr, D3D_OK) << "device " << i << ": " << D3DXCompatGetLastError();
        IDirect3DTexture8 *t = nullptr;
        ASSERT_EQ(device->CreateTexture(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &t), D3D_OK);
        ID3DXRenderToSurface *rts = nullptr;
        ASSERT_EQ(D3DXCreateRenderToSurface(device, 16, 16, D3DFMT_X8R8G8B8, i % 3 == 0, D3DFMT_D16, &rts), D3D_OK);
        IDirect3DSurface8 *s = nullptr;
        t->GetSurfaceLevel(0, &s);
        ASSERT_EQ(rts->BeginScene(s, nullptr), D3D_OK);
        ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff204080, 1.0f, 0), D3D_OK);
        ASSERT_EQ(rts->EndScene(), D3D_OK);
        s->Release();
        // Released in a varying order: the device goes last whatever the order.
        if (i % 2) {
            EXPECT_EQ(rts->Release(), 0u);
            EXPECT_EQ(t->Release(), 0u);
        } else {
            EXPECT_EQ(t->Release(), 0u);
            EXPECT_EQ(rts->Release(), 0u);
        }
        ASSERT_EQ(device->Release(), 0u);
    };
    // Warm-up: Mesa's per-process caches and the allocator settle.
    for (int i = 0; i < 50; ++i) {
        one(i);
        if (HasFatalFailure() || IsSkipped()) {
            d3d->Release();
            return;
        }
    }
    const long objects = live_gl_objects_total();
    d3dx_compat::clear_reported_messages();
    long rss_early = 0, fds_early = 0;
    const int early = total / 10;
    for (int i = 0; i < total; ++i) {
        one(i);
        if (HasFatalFailure()) break;
        if (i + 1 == early) {
            rss_early = rss_kib();
            fds_early = open_fds();
            EXPECT_EQ(live_gl_objects_total(), objects) << "after " << early << " devices";
        }
    }
    EXPECT_EQ(live_gl_objects_total(), objects);
    EXPECT_EQ(d3dx_compat::reported_messages().size(), 0u) << "every call in the loop is valid";
    EXPECT_EQ(open_fds(), fds_early) << "open file descriptors after " << early << " vs " << total << " devices";
    const long growth = rss_kib() - rss_early;
    std::printf("RSS growth from device %d to %d: %ld KiB; open fds %ld\n", early, total, growth, open_fds());
    if (kRssIsMeaningful) {
        // Slack: 4 MiB over 9,000 devices (0.45 KiB per device), the figure of
        // the texture / RTS loops. Mesa's OSMesa itself keeps ~236 bytes per
        // context created and destroyed (a bare OSMesaCreateContextAttribs /
        // OSMesaDestroyContext loop grows its heap by 425 KB over 1,800), so
        // ~2 MiB of growth is expected on OSMesa (0 on EGL); a leaked device,
        // texture or RTS adds >= 1 KiB per iteration (and GL objects, above).
        EXPECT_LT(growth, 4096) << "RSS grew by " << growth << " KiB";
    }
    EXPECT_EQ(d3d->Release(), 0u);
}

TEST(DeviceLifetime, ReleasingADeviceFreesAllItsGlObjects)
{
    const long before = d3dx_compat::live_gl_objects_total();
    IDirect3D8 *d3d = Direct3DCreate8(D3D_SDK_VERSION);
    ASSERT_NE(d3d, nullptr);
    D3DPRESENT_PARAMETERS pp = d3dx_compat_test::default_present_parameters();
    IDirect3DDevice8 *device = nullptr;
    if (FAILED(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &device))) {
        d3d->Release();
        GTEST_SKIP() << D3DXCompatGetLastError();
    }
    // An orphaned render target (public count 0, still bound) dies with the device.
    IDirect3DSurface8 *rt = nullptr;
    ASSERT_EQ(device->CreateRenderTarget(8, 8, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, &rt), D3D_OK);
    ASSERT_EQ(device->SetRenderTarget(rt, nullptr), D3D_OK);
    EXPECT_EQ(rt->Release(), 0u);
    EXPECT_GT(d3dx_compat::live_gl_objects_total(), before);
    EXPECT_EQ(device->Release(), 0u);
    EXPECT_EQ(d3dx_compat::live_gl_objects_total(), before);
    EXPECT_EQ(d3d->Release(), 0u);
}

// Two devices used alternately (same backend, or OSMesa next to EGL): every
// call makes its own context current.
static void two_devices_interleaved(D3DX_COMPAT_BACKEND first, D3DX_COMPAT_BACKEND second)
{
    IDirect3D8 *d3d = Direct3DCreate8(D3D_SDK_VERSION);
    ASSERT_NE(d3d, nullptr);
    IDirect3DDevice8 *devices[2] = {};
    const D3DX_COMPAT_BACKEND backends[2] = {first, second};
    for (IDirect3DDevice8 *&device : devices) {
        D3DXCompatSetBackend(backends[&device - devices]);
        D3DPRESENT_PARAMETERS pp = d3dx_compat_test::default_present_parameters(8, 8, false);
        if (FAILED(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &device))) {
            for (IDirect3DDevice8 *d : devices)
                if (d) d->Release();
            d3d->Release();
            D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_DEFAULT);
            GTEST_SKIP() << D3DXCompatGetLastError();
        }
    }
    D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_DEFAULT);
    // Interleave work on both: every call makes its own context current.
    IDirect3DSurface8 *images[2] = {}, *bbs[2] = {};
    const DWORD colors[2] = {0xff102030, 0xff405060};
    for (int i = 0; i < 2; ++i) ASSERT_EQ(devices[i]->CreateImageSurface(8, 8, D3DFMT_X8R8G8B8, &images[i]), D3D_OK);
    for (int i = 0; i < 2; ++i) ASSERT_EQ(devices[i]->Clear(0, nullptr, D3DCLEAR_TARGET, colors[i], 1.0f, 0), D3D_OK);
    for (int i = 0; i < 2; ++i) ASSERT_EQ(devices[i]->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bbs[i]), D3D_OK);
    for (int i = 1; i >= 0; --i) ASSERT_EQ(devices[i]->CopyRects(bbs[i], nullptr, 0, images[i], nullptr), D3D_OK);
    for (int i = 0; i < 2; ++i) {
        D3DLOCKED_RECT lr;
        ASSERT_EQ(images[i]->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK);
        EXPECT_EQ(static_cast<const DWORD *>(lr.pBits)[3] | 0xff000000u, colors[i]) << "device " << i;
        images[i]->UnlockRect();
        images[i]->Release();
        bbs[i]->Release();
    }
    EXPECT_EQ(devices[0]->Release(), 0u);
    EXPECT_EQ(devices[1]->Release(), 0u);
    EXPECT_EQ(d3d->Release(), 0u);
}

TEST(DeviceLifetime, TwoDevicesKeepTheirOwnContexts)
{
    two_devices_interleaved(D3DX_COMPAT_BACKEND_DEFAULT, D3DX_COMPAT_BACKEND_DEFAULT);
}

TEST(DeviceLifetime, OsmesaAndEglDevicesInterleave)
{
    two_devices_interleaved(D3DX_COMPAT_BACKEND_OSMESA, D3DX_COMPAT_BACKEND_EGL);
}
