// GL tests for d3dx8tex.h: load PNG/BMP files into textures, save surfaces and
// textures, through a real headless device. Skipped, with the reason, when no
// device can be created.
#include "d3dx8tex.h"
#include "peak_rss.h"

#include "image_codec.h"
#if __has_include("headless.h")
#include "headless.h"
#define D3DX_TEX_TEST_HAVE_LAST_ERROR 1
#endif

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <malloc.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

using d3dx_compat::ImageRgba8;

ULONG ref_count(IUnknown *o)
{
    o->AddRef();
    return o->Release();
}

class D3dxTexFileGL : public ::testing::Test {
protected:
    void SetUp() override
    {
        d3d_ = Direct3DCreate8(D3D_SDK_VERSION);
        if (!d3d_) GTEST_SKIP() << "Direct3DCreate8 returned NULL";
        D3DPRESENT_PARAMETERS pp = {};
        pp.BackBufferWidth = 8;
        pp.BackBufferHeight = 4;
        pp.BackBufferFormat = D3DFMT_X8R8G8B8;
        pp.BackBufferCount = 1;
        pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
        pp.Windowed = TRUE;
        const HRESULT hr = d3d_->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr,
                                              D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev_);
        if (FAILED(hr) || !dev_) {
            std::string why = "see the message above";
#ifdef D3DX_TEX_TEST_HAVE_LAST_ERROR
            if (const char *e = D3DXCompatGetLastError()) why = e;
#endif
            GTEST_SKIP() << "no headless GL device (CreateDevice returned 0x" << std::hex << hr << "): " << why;
        }
        std::string templ = ::testing::TempDir() + "d3dx_texgl_XXXXXX";
        ASSERT_NE(::mkdtemp(&templ[0]), nullptr) << std::strerror(errno);
        dir_ = templ;
    }
    void TearDown() override
    {
        if (dev_) {
            EXPECT_EQ(dev_->Release(), 0u) << "something still holds the device";
        }
        if (d3d_) d3d_->Release();
        if (!dir_.empty()) std::system(("rm -rf '" + dir_ + "'").c_str());
    }

    // Writes a PNG (or BMP) of `img` and returns its path.
    std::string write_image(const std::string &name, const ImageRgba8 &img, bool alpha, bool bmp = false)
    {
        std::vector<uint8_t> bytes;
        EXPECT_TRUE((bmp ? d3dx_compat::encode_bmp(img, alpha, &bytes) : d3dx_compat::encode_png(img, alpha, &bytes))
                        .ok());
        const std::string path = dir_ + "/" + name;
        EXPECT_TRUE(d3dx_compat::write_file_atomic(path, bytes.data(), bytes.size()).ok());
        return path;
    }

    // Texel (x, y) of a locked level as the 32-bit D3DCOLOR (A8R8G8B8 / X8R8G8B8).
    static uint32_t texel32(const D3DLOCKED_RECT &lr, int x, int y)
    {
        uint32_t v;
        std::memcpy(&v, static_cast<const uint8_t *>(lr.pBits) + y * lr.Pitch + x * 4, 4);
        return v;
    }
    static uint16_t texel16(const D3DLOCKED_RECT &lr, int x, int y)
    {
        uint16_t v;
        std::memcpy(&v, static_cast<const uint8_t *>(lr.pBits) + y * lr.Pitch + x * 2, 2);
        return v;
    }

    static ImageRgba8 decode(const std::string &path)
    {
        ImageRgba8 img;
        d3dx_compat::ImageFileInfo info;
        const d3dx_compat::ImageStatus st = d3dx_compat::decode_image_file(path, &img, &info);
        EXPECT_TRUE(st.ok()) << st.message;
        return img;
    }
    static uint32_t argb_at(const ImageRgba8 &img, uint32_t x, uint32_t y)
    {
        const uint8_t *p = img.row(y) + x * 4;
        return D3DCOLOR_ARGB(p[3], p[0], p[1], p[2]);
    }

    static bool exists(const std::string &path)
    {
        struct stat st;
        return ::stat(path.c_str(), &st) == 0;
    }

    IDirect3D8 *d3d_ = nullptr;
    IDirect3DDevice8 *dev_ = nullptr;
    std::string dir_;
};

// 4x4: quadrants red (top-left), green (top-right), blue (bottom-left),
// half-transparent white (bottom-right).
ImageRgba8 quadrants()
{
    ImageRgba8 img;
    img.width = img.height = 4;
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 4; ++x) {
            const bool right = x >= 2, bottom = y >= 2;
            if (!right && !bottom) img.pixels.insert(img.pixels.end(), {255, 0, 0, 255});
            else if (right && !bottom) img.pixels.insert(img.pixels.end(), {0, 255, 0, 255});
            else if (!right) img.pixels.insert(img.pixels.end(), {0, 0, 255, 255});
            else img.pixels.insert(img.pixels.end(), {255, 255, 255, 128});
        }
    return img;
}

// Row 0 of the file is row 0 of level 0 (v = 0 at the top); texels are
// A8R8G8B8 words; levels 1 and 2 are 2x2 box averages.
// Mutations caught: a vertical flip, R/B swapped, mips left empty or point-sampled.
TEST_F(D3dxTexFileGL, LoadPngIntoManagedTextureWithMips)
{
    const std::string path = write_image("q.png", quadrants(), true);
    IDirect3DTexture8 *tex = nullptr;
    D3DXIMAGE_INFO info = {};
    ASSERT_EQ(D3DXCreateTextureFromFileExA(dev_, path.c_str(), D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, 0,
                                           D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, D3DX_FILTER_NONE, D3DX_FILTER_BOX, 0,
                                           &info, nullptr, &tex),
              D3D_OK);
    ASSERT_NE(tex, nullptr);
    EXPECT_EQ(info.Width, 4u);
    EXPECT_EQ(info.Height, 4u);
    EXPECT_EQ(info.Depth, 1u);
    EXPECT_EQ(info.MipLevels, 1u);
    EXPECT_EQ(info.Format, D3DFMT_A8R8G8B8);
    EXPECT_EQ(info.ResourceType, D3DRTYPE_TEXTURE);
    EXPECT_EQ(info.ImageFileFormat, D3DXIFF_PNG);
    ASSERT_EQ(tex->GetLevelCount(), 3u);

    D3DLOCKED_RECT lr;
    ASSERT_EQ(tex->LockRect(0, &lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(texel32(lr, 0, 0), 0xFFFF0000u);
    EXPECT_EQ(texel32(lr, 3, 0), 0xFF00FF00u);
    EXPECT_EQ(texel32(lr, 0, 3), 0xFF0000FFu);
    EXPECT_EQ(texel32(lr, 3, 3), 0x80FFFFFFu);
    EXPECT_EQ(static_cast<const uint8_t *>(lr.pBits)[0], 0x00);  // B,G,R,A bytes
    EXPECT_EQ(static_cast<const uint8_t *>(lr.pBits)[2], 0xFF);
    ASSERT_EQ(tex->UnlockRect(0), D3D_OK);

    D3DSURFACE_DESC desc;
    ASSERT_EQ(tex->GetLevelDesc(1, &desc), D3D_OK);
    EXPECT_EQ(desc.Width, 2u);
    ASSERT_EQ(tex->LockRect(1, &lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(texel32(lr, 0, 0), 0xFFFF0000u);  // each 2x2 quadrant is uniform
    EXPECT_EQ(texel32(lr, 1, 1), 0x80FFFFFFu);
    ASSERT_EQ(tex->UnlockRect(1), D3D_OK);
    ASSERT_EQ(tex->LockRect(2, &lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    // Each of R, G, B sums 255 + 255 over the four level-1 texels: (510 + 2) / 4 = 128;
    // A: (255 * 3 + 128 + 2) / 4 = 223.
    EXPECT_EQ(texel32(lr, 0, 0), 0xDF808080u);
    ASSERT_EQ(tex->UnlockRect(2), D3D_OK);
    EXPECT_EQ(tex->Release(), 0u);
}

// Defaults: file size, full chain, format from the file (X8R8G8B8 when opaque).
TEST_F(D3dxTexFileGL, CreateTextureFromFileDefaults)
{
    ImageRgba8 opaque = quadrants();
    for (size_t i = 3; i < opaque.pixels.size(); i += 4) opaque.pixels[i] = 255;
    const std::string path = write_image("o.png", opaque, false);
    IDirect3DTexture8 *tex = nullptr;
    ASSERT_EQ(D3DXCreateTextureFromFileA(dev_, path.c_str(), &tex), D3D_OK);
    D3DSURFACE_DESC desc;
    ASSERT_EQ(tex->GetLevelDesc(0, &desc), D3D_OK);
    EXPECT_EQ(desc.Format, D3DFMT_X8R8G8B8);
    EXPECT_EQ(desc.Width, 4u);
    EXPECT_EQ(desc.Pool, D3DPOOL_MANAGED);
    EXPECT_EQ(tex->GetLevelCount(), 3u);
    tex->Release();

    const std::string alpha = write_image("a.png", quadrants(), true);
    ASSERT_EQ(D3DXCreateTextureFromFileA(dev_, alpha.c_str(), &tex), D3D_OK);
    ASSERT_EQ(tex->GetLevelDesc(0, &desc), D3D_OK);
    EXPECT_EQ(desc.Format, D3DFMT_A8R8G8B8);
    tex->Release();
}

// Mutations caught: 5-6-5 packing with truncation or swapped fields; resizing ignored.
TEST_F(D3dxTexFileGL, LoadBmpAsR5G6B5WithPointResize)
{
    const std::string path = write_image("q.bmp", quadrants(), false, true);
    IDirect3DTexture8 *tex = nullptr;
    D3DXIMAGE_INFO info = {};
    ASSERT_EQ(D3DXCreateTextureFromFileExA(dev_, path.c_str(), 2, 2, 1, 0, D3DFMT_R5G6B5, D3DPOOL_MANAGED,
                                           D3DX_FILTER_POINT, D3DX_DEFAULT, 0, &info, nullptr, &tex),
              D3D_OK);
    EXPECT_EQ(info.ImageFileFormat, D3DXIFF_BMP);
    EXPECT_EQ(info.Format, D3DFMT_X8R8G8B8);
    ASSERT_EQ(tex->GetLevelCount(), 1u);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(tex->LockRect(0, &lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(texel16(lr, 0, 0), 0xF800u);
    EXPECT_EQ(texel16(lr, 1, 0), 0x07E0u);
    EXPECT_EQ(texel16(lr, 0, 1), 0x001Fu);
    EXPECT_EQ(texel16(lr, 1, 1), 0xFFFFu);
    tex->UnlockRect(0);
    tex->Release();
}

// D3DX8: the colour key turns matching texels into 0x00000000 and, with
// Format UNKNOWN, picks a format with alpha.
TEST_F(D3dxTexFileGL, ColorKey)
{
    ImageRgba8 img;
    img.width = 2;
    img.height = 1;
    img.pixels = {255, 0, 255, 255, 10, 20, 30, 255};
    const std::string path = write_image("k.png", img, false);
    IDirect3DTexture8 *tex = nullptr;
    ASSERT_EQ(D3DXCreateTextureFromFileExA(dev_, path.c_str(), D3DX_DEFAULT, D3DX_DEFAULT, 1, 0, D3DFMT_UNKNOWN,
                                           D3DPOOL_MANAGED, D3DX_DEFAULT, D3DX_DEFAULT, 0xFFFF00FFu, nullptr,
                                           nullptr, &tex),
              D3D_OK);
    D3DSURFACE_DESC desc;
    ASSERT_EQ(tex->GetLevelDesc(0, &desc), D3D_OK);
    EXPECT_EQ(desc.Format, D3DFMT_A8R8G8B8);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(tex->LockRect(0, &lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(texel32(lr, 0, 0), 0x00000000u);
    EXPECT_EQ(texel32(lr, 1, 0), 0xFF0A141Eu);
    tex->UnlockRect(0);
    tex->Release();
}

// Failures return the documented codes, leave *ppTexture untouched and leak nothing.
TEST_F(D3dxTexFileGL, LoadErrors)
{
    IDirect3DTexture8 *const sentinel = reinterpret_cast<IDirect3DTexture8 *>(0x1234);
    IDirect3DTexture8 *tex = sentinel;
    const ULONG refs = ref_count(dev_);
    EXPECT_EQ(D3DXCreateTextureFromFileA(dev_, (dir_ + "/missing.png").c_str(), &tex), D3DXERR_INVALIDDATA);
    EXPECT_EQ(tex, sentinel);

    const std::string junk = dir_ + "/junk.png";
    ASSERT_TRUE(d3dx_compat::write_file_atomic(junk, "\x89PNG\r\n\x1a\nnot really", 18).ok());
    EXPECT_EQ(D3DXCreateTextureFromFileA(dev_, junk.c_str(), &tex), D3DXERR_INVALIDDATA);
    EXPECT_EQ(tex, sentinel);

    const std::string good = write_image("g.png", quadrants(), true);
    EXPECT_EQ(D3DXCreateTextureFromFileA(nullptr, good.c_str(), &tex), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateTextureFromFileA(dev_, nullptr, &tex), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateTextureFromFileA(dev_, good.c_str(), nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateTextureFromFileExA(dev_, good.c_str(), 0, 0, 0, 0, D3DFMT_UNKNOWN, D3DPOOL_MANAGED, 0, 0,
                                           0, nullptr, nullptr, &tex),
              D3DERR_INVALIDCALL);  // Filter 0 is not a filter
    EXPECT_EQ(D3DXCreateTextureFromFileExA(dev_, good.c_str(), 0, 0, 0, 0, D3DFMT_UNKNOWN, D3DPOOL_MANAGED,
                                           D3DX_FILTER_BOX, 6, 0, nullptr, nullptr, &tex),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateTextureFromFileExA(dev_, good.c_str(), 0, 0, 0, 0, D3DFMT_D16, D3DPOOL_MANAGED,
                                           D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr, nullptr, &tex),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(tex, sentinel);
    EXPECT_EQ(D3DXCreateTextureFromFileW(dev_, L"x.png", &tex), E_NOTIMPL);
    EXPECT_EQ(tex, sentinel);
    EXPECT_EQ(ref_count(dev_), refs);
}

TEST_F(D3dxTexFileGL, ImageInfoFromFile)
{
    const std::string path = write_image("i.bmp", quadrants(), true, true);
    D3DXIMAGE_INFO info = {};
    ASSERT_EQ(D3DXGetImageInfoFromFileA(path.c_str(), &info), D3D_OK);
    EXPECT_EQ(info.Width, 4u);
    EXPECT_EQ(info.ImageFileFormat, D3DXIFF_BMP);
    EXPECT_EQ(info.Format, D3DFMT_A8R8G8B8);
    EXPECT_EQ(D3DXGetImageInfoFromFileA((dir_ + "/none.bmp").c_str(), &info), D3DXERR_INVALIDDATA);
    EXPECT_EQ(D3DXGetImageInfoFromFileA(path.c_str(), nullptr), D3DERR_INVALIDCALL);
}

// Save level 0 and reload it: the file holds exactly the texels (PNG and BMP).
TEST_F(D3dxTexFileGL, SaveTextureAndReload)
{
    const std::string src = write_image("s.png", quadrants(), true);
    IDirect3DTexture8 *tex = nullptr;
    ASSERT_EQ(D3DXCreateTextureFromFileA(dev_, src.c_str(), &tex), D3D_OK);
    for (D3DXIMAGE_FILEFORMAT ff : {D3DXIFF_PNG, D3DXIFF_BMP}) {
        const std::string out = dir_ + (ff == D3DXIFF_PNG ? "/out.png" : "/out.bmp");
        ASSERT_EQ(D3DXSaveTextureToFileA(out.c_str(), ff, tex, nullptr), D3D_OK);
        const ImageRgba8 back = decode(out);
        EXPECT_EQ(back.pixels, quadrants().pixels) << out;
        IDirect3DTexture8 *again = nullptr;
        ASSERT_EQ(D3DXCreateTextureFromFileA(dev_, out.c_str(), &again), D3D_OK);
        D3DLOCKED_RECT lr;
        ASSERT_EQ(again->LockRect(0, &lr, nullptr, D3DLOCK_READONLY), D3D_OK);
        EXPECT_EQ(texel32(lr, 3, 3), 0x80FFFFFFu);
        again->UnlockRect(0);
        again->Release();
    }
    // Unsupported file formats fail with INVALIDCALL and create nothing.
    const std::string jpg = dir_ + "/out.jpg";
    EXPECT_EQ(D3DXSaveTextureToFileA(jpg.c_str(), D3DXIFF_JPG, tex, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXSaveTextureToFileA(jpg.c_str(), D3DXIFF_DDS, tex, nullptr), D3DERR_INVALIDCALL);
    EXPECT_FALSE(exists(jpg));
    EXPECT_EQ(D3DXSaveTextureToFileA(nullptr, D3DXIFF_PNG, tex, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXSaveTextureToFileA(jpg.c_str(), D3DXIFF_PNG, nullptr, nullptr), D3DERR_INVALIDCALL);
    // A save into a missing directory fails and leaves nothing.
    EXPECT_EQ(D3DXSaveTextureToFileA((dir_ + "/no/dir.png").c_str(), D3DXIFF_PNG, tex, nullptr), E_FAIL);
    EXPECT_EQ(tex->Release(), 0u);
}

// The back buffer cannot be locked; the save goes through CreateImageSurface +
// CopyRects. Row 0 of the file is the top of the back buffer.
// Mutation caught: saving a GL (bottom-up) readback without flipping.
TEST_F(D3dxTexFileGL, SaveBackBufferAfterClear)
{
    ASSERT_EQ(dev_->Clear(0, nullptr, D3DCLEAR_TARGET, D3DCOLOR_XRGB(0, 0, 255), 1.0f, 0), D3D_OK);
    const D3DRECT top = {0, 0, 8, 1};
    ASSERT_EQ(dev_->Clear(1, &top, D3DCLEAR_TARGET, D3DCOLOR_XRGB(255, 0, 0), 1.0f, 0), D3D_OK);
    const D3DRECT corner = {7, 3, 8, 4};
    ASSERT_EQ(dev_->Clear(1, &corner, D3DCLEAR_TARGET, D3DCOLOR_XRGB(0, 255, 0), 1.0f, 0), D3D_OK);
    IDirect3DSurface8 *bb = nullptr;
    ASSERT_EQ(dev_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    const std::string out = dir_ + "/bb.png";
    ASSERT_EQ(D3DXSaveSurfaceToFileA(out.c_str(), D3DXIFF_PNG, bb, nullptr, nullptr), D3D_OK);
    const ImageRgba8 img = decode(out);
    ASSERT_EQ(img.width, 8u);
    ASSERT_EQ(img.height, 4u);
    EXPECT_EQ(argb_at(img, 0, 0), 0xFFFF0000u);
    EXPECT_EQ(argb_at(img, 7, 0), 0xFFFF0000u);
    EXPECT_EQ(argb_at(img, 0, 1), 0xFF0000FFu);
    EXPECT_EQ(argb_at(img, 0, 3), 0xFF0000FFu);
    EXPECT_EQ(argb_at(img, 7, 3), 0xFF00FF00u);

    // A sub-rectangle: x 6..8, y 2..4.
    const RECT r = {6, 2, 8, 4};
    const std::string part = dir_ + "/part.bmp";
    ASSERT_EQ(D3DXSaveSurfaceToFileA(part.c_str(), D3DXIFF_BMP, bb, nullptr, &r), D3D_OK);
    const ImageRgba8 p = decode(part);
    ASSERT_EQ(p.width, 2u);
    ASSERT_EQ(p.height, 2u);
    EXPECT_EQ(argb_at(p, 0, 0), 0xFF0000FFu);
    EXPECT_EQ(argb_at(p, 1, 1), 0xFF00FF00u);
    const RECT bad = {6, 2, 9, 4};
    EXPECT_EQ(D3DXSaveSurfaceToFileA(part.c_str(), D3DXIFF_BMP, bb, nullptr, &bad), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXSaveSurfaceToFileW(L"x.png", D3DXIFF_PNG, bb, nullptr, nullptr), E_NOTIMPL);
    bb->Release();
}

// A render-target texture cannot be locked: loading uploads through an image
// surface + CopyRects, saving reads back the same way.
TEST_F(D3dxTexFileGL, RenderTargetTextureRoundTrip)
{
    const std::string src = write_image("rt.png", quadrants(), true);
    IDirect3DTexture8 *tex = nullptr;
    ASSERT_EQ(D3DXCreateTextureFromFileExA(dev_, src.c_str(), D3DX_DEFAULT, D3DX_DEFAULT, 1, D3DUSAGE_RENDERTARGET,
                                           D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr,
                                           nullptr, &tex),
              D3D_OK);
    const std::string out = dir_ + "/rt_out.png";
    ASSERT_EQ(D3DXSaveTextureToFileA(out.c_str(), D3DXIFF_PNG, tex, nullptr), D3D_OK);
    EXPECT_EQ(decode(out).pixels, quadrants().pixels);
    EXPECT_EQ(tex->Release(), 0u);
}

long resident_kib()
{
    long pages = 0, resident = 0;
    if (FILE *f = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
        std::fclose(f);
    }
    return resident * (::sysconf(_SC_PAGESIZE) / 1024);
}

// Loading and releasing many textures leaves the device's reference count and
// the resident set flat (after a warm-up that lets the driver reach steady state).
TEST_F(D3dxTexFileGL, RepeatedLoadsDoNotLeak)
{
    const std::string path = write_image("r.png", quadrants(), true);
    const ULONG refs = ref_count(dev_);
    auto cycle = [&](int n) {
        for (int i = 0; i < n; ++i) {
            IDirect3DTexture8 *tex = nullptr;
            ASSERT_EQ(D3DXCreateTextureFromFileA(dev_, path.c_str(), &tex), D3D_OK);
            ASSERT_EQ(tex->Release(), 0u);
        }
    };
    cycle(200);
    const long before = resident_kib();
    cycle(2000);
    const long growth = resident_kib() - before;
    EXPECT_EQ(ref_count(dev_), refs);
#if defined(__SANITIZE_ADDRESS__)
    (void)growth;  // ASan quarantines freed memory: RSS grows by design; LSan checks leaks instead
#else
    EXPECT_LT(growth, 4096) << "RSS grew by " << growth << " KiB over 2000 load/release cycles";
#endif
}

}  // namespace

// On the real device: loading a 2048x2048 PNG (16 MiB of
// RGBA8) peaks at the decoded image + GL's texture storage (4/3 of it with the
// mip chain, which llvmpipe allocates whole) + the next level (1/4) + one 1 MiB
// band of rows: measured 2.63x with the chain, 2.0x for one level, above the
// RSS before the call. A full-size lock buffer per level (the old
// Surface8::LockRect, or upload_surface locking the whole level) adds 1x:
// measured 3.57x. Asserts < 2.8 / < 2.25 (mutation: lock the whole level in
// upload_surface -> both fail). Skipped under ASan (its allocator keeps freed memory).
TEST_F(D3dxTexFileGL, LoadPeakMemoryStaysNearTheImageAndTheTexture)
{
#ifdef D3DX_TEST_UNDER_ASAN
    GTEST_SKIP() << "AddressSanitizer quarantines freed memory: peak RSS is not the program's";
#endif
    const uint32_t n = 2048;
    ImageRgba8 img;
    img.width = img.height = n;
    img.pixels.resize(size_t(n) * n * 4);
    uint32_t x = 12345;
    for (uint8_t &b : img.pixels) b = static_cast<uint8_t>((x = x * 1103515245u + 12345u) >> 24);
    const std::string path = write_image("big.png", img, true);
    img = ImageRgba8();
    img.pixels.shrink_to_fit();
    // Every buffer of this size mmap'ed (glibc's threshold would otherwise grow
    // after a large free), so a free shows in the RSS and the GL texture counts.
    ::mallopt(M_MMAP_THRESHOLD, 1 << 20);
    const struct {
        UINT levels;
        double bound;
    } cases[] = {{0, 2.8}, {1, 2.25}};
    for (const auto &c : cases) {
        const long before = d3dx_test::reset_peak_rss_kib();
        if (before < 0) GTEST_SKIP() << "cannot reset the peak RSS through /proc/self/clear_refs";
        ASSERT_GT(before, 0);
        IDirect3DTexture8 *t = nullptr;
        ASSERT_EQ(D3DXCreateTextureFromFileExA(dev_, path.c_str(), D3DX_DEFAULT, D3DX_DEFAULT, c.levels, 0,
                                               D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, D3DX_DEFAULT, D3DX_DEFAULT, 0,
                                               nullptr, nullptr, &t),
                  D3D_OK);
        const long peak = d3dx_test::peak_rss_kib();
        EXPECT_EQ(t->GetLevelCount(), c.levels ? c.levels : 12u);
        t->Release();
        const double ratio = (peak - before) / (double(n) * n * 4 / 1024);
        std::printf("levels %u: peak RSS growth %.2f x the decoded image (%ld KiB)\n", c.levels, ratio, peak - before);
        EXPECT_LT(ratio, c.bound) << "levels " << c.levels;
    }
}
