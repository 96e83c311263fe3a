// d3dx8tex.h functions against an in-memory fake D3D8 device (no GL): checks
// that they use only the public COM interfaces correctly - sizes from caps,
// pitch, lock vs. CreateImageSurface + CopyRects, reference counts, and that
// failures leak nothing and leave outputs untouched.
#include "d3dx8tex.h"
#include "peak_rss.h"

#include "d3d8_stubs.h"
#include "image_codec.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace {

using d3dx_compat::ImageRgba8;

int g_live = 0;  // fake objects alive

template <class Base>
struct Counted : Base {
    ULONG refs = 1;
    Counted() { ++g_live; }
    virtual ~Counted() { --g_live; }
    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID, void **) override { return E_NOINTERFACE; }
    ULONG STDMETHODCALLTYPE AddRef() override { return ++refs; }
    ULONG STDMETHODCALLTYPE Release() override
    {
        const ULONG r = --refs;
        if (r == 0) delete this;
        return r;
    }
};

UINT bpp_of(D3DFORMAT f) { return (f == D3DFMT_R5G6B5 || f == D3DFMT_A1R5G5B5) ? 2 : 4; }

struct FakeTexture;

struct FakeSurface : Counted<d3d8_stubs::StubSurface8> {
    IDirect3DDevice8 *device = nullptr;  // held (AddRef'd) only by image surfaces
    FakeTexture *container = nullptr;     // texture levels forward their refcount to it
    D3DSURFACE_DESC desc = {};
    bool lockable = true;
    bool locked = false;
    UINT pitch = 0;
    std::vector<uint8_t> bits;

    FakeSurface(IDirect3DDevice8 *dev, FakeTexture *owner, UINT w, UINT h, D3DFORMAT fmt, DWORD usage, D3DPOOL pool,
                bool can_lock)
        : device(dev), container(owner), lockable(can_lock)
    {
        desc.Format = fmt;
        desc.Type = D3DRTYPE_SURFACE;
        desc.Usage = usage;
        desc.Pool = pool;
        desc.Width = w;
        desc.Height = h;
        pitch = w * bpp_of(fmt) + 12;  // padded rows: D3DX must honour Pitch
        desc.Size = pitch * h;
        bits.assign(desc.Size, 0xCD);
        if (device && !container) device->AddRef();
    }
    ~FakeSurface() override
    {
        if (device && !container) device->Release();
    }
    ULONG STDMETHODCALLTYPE AddRef() override;
    ULONG STDMETHODCALLTYPE Release() override;
    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice8 **pp) override
    {
        device->AddRef();
        *pp = device;
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE GetDesc(D3DSURFACE_DESC *d) override
    {
        *d = desc;
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE LockRect(D3DLOCKED_RECT *lr, CONST RECT *r, DWORD) override
    {
        if (!lockable || locked) return D3DERR_INVALIDCALL;
        const LONG x = r ? r->left : 0, y = r ? r->top : 0;
        lr->Pitch = static_cast<INT>(pitch);
        lr->pBits = bits.data() + y * pitch + x * bpp_of(desc.Format);
        locked = true;
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE UnlockRect() override
    {
        if (!locked) return D3DERR_INVALIDCALL;
        locked = false;
        return D3D_OK;
    }
    uint32_t texel(UINT x, UINT y) const
    {
        uint32_t v = 0;
        std::memcpy(&v, bits.data() + y * pitch + x * bpp_of(desc.Format), bpp_of(desc.Format));
        return v;
    }
};

struct FakeTexture : Counted<d3d8_stubs::StubTexture8> {
    IDirect3DDevice8 *device;
    std::vector<FakeSurface *> levels;

    FakeTexture(IDirect3DDevice8 *dev, UINT w, UINT h, UINT count, DWORD usage, D3DFORMAT fmt, D3DPOOL pool)
        : device(dev)
    {
        device->AddRef();
        const bool lockable = !(usage & D3DUSAGE_RENDERTARGET) && pool != D3DPOOL_DEFAULT;
        for (UINT i = 0; i < count; ++i) {
            levels.push_back(new FakeSurface(dev, this, w, h, fmt, usage, pool, lockable));
            w = w > 1 ? w / 2 : 1;
            h = h > 1 ? h / 2 : 1;
        }
    }
    ~FakeTexture() override
    {
        for (FakeSurface *s : levels) delete s;
        device->Release();
    }
    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **pp) override
    {
        if (riid == IID_IDirect3DTexture8 || riid == IID_IUnknown) {
            AddRef();
            *pp = static_cast<IDirect3DTexture8 *>(this);
            return D3D_OK;
        }
        return E_NOINTERFACE;
    }
    D3DRESOURCETYPE STDMETHODCALLTYPE GetType() override { return D3DRTYPE_TEXTURE; }
    DWORD STDMETHODCALLTYPE GetLevelCount() override { return static_cast<DWORD>(levels.size()); }
    HRESULT STDMETHODCALLTYPE GetLevelDesc(UINT l, D3DSURFACE_DESC *d) override
    {
        if (l >= levels.size()) return D3DERR_INVALIDCALL;
        *d = levels[l]->desc;
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE GetSurfaceLevel(UINT l, IDirect3DSurface8 **pp) override
    {
        if (l >= levels.size()) return D3DERR_INVALIDCALL;
        AddRef();
        *pp = levels[l];
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE LockRect(UINT l, D3DLOCKED_RECT *lr, CONST RECT *r, DWORD f) override
    {
        return l < levels.size() ? levels[l]->LockRect(lr, r, f) : D3DERR_INVALIDCALL;
    }
    HRESULT STDMETHODCALLTYPE UnlockRect(UINT l) override
    {
        return l < levels.size() ? levels[l]->UnlockRect() : D3DERR_INVALIDCALL;
    }
};

ULONG FakeSurface::AddRef() { return container ? container->AddRef() : Counted::AddRef(); }
ULONG FakeSurface::Release() { return container ? container->Release() : Counted::Release(); }

struct FakeDevice : Counted<d3d8_stubs::StubDevice8> {
    D3DCAPS8 caps = {};
    bool fail_image_surface = false;
    int copy_rects_calls = 0;
    int image_surfaces_created = 0;
    UINT last_w = 0, last_h = 0, last_levels = 0;
    D3DFORMAT last_format = D3DFMT_UNKNOWN;

    FakeDevice()
    {
        caps.MaxTextureWidth = caps.MaxTextureHeight = 4096;
    }
    HRESULT STDMETHODCALLTYPE GetDeviceCaps(D3DCAPS8 *c) override
    {
        *c = caps;
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE CreateTexture(UINT w, UINT h, UINT levels, DWORD usage, D3DFORMAT fmt, D3DPOOL pool,
                                            IDirect3DTexture8 **pp) override
    {
        if (!pp || w == 0 || h == 0) return D3DERR_INVALIDCALL;
        if (fmt != D3DFMT_A8R8G8B8 && fmt != D3DFMT_X8R8G8B8 && fmt != D3DFMT_R5G6B5 && fmt != D3DFMT_A1R5G5B5)
            return D3DERR_INVALIDCALL;
        UINT full = 1;
        for (UINT m = w > h ? w : h; m > 1; m >>= 1) ++full;
        if (levels == 0 || levels > full) levels = full;
        last_w = w;
        last_h = h;
        last_levels = levels;
        last_format = fmt;
        *pp = new FakeTexture(this, w, h, levels, usage, fmt, pool);
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE CreateImageSurface(UINT w, UINT h, D3DFORMAT fmt, IDirect3DSurface8 **pp) override
    {
        if (fail_image_surface) return D3DERR_OUTOFVIDEOMEMORY;
        ++image_surfaces_created;
        *pp = new FakeSurface(this, nullptr, w, h, fmt, 0, D3DPOOL_SYSTEMMEM, true);
        return D3D_OK;
    }
    // Whole-surface copies only (what D3DX uses), same size and format.
    HRESULT STDMETHODCALLTYPE CopyRects(IDirect3DSurface8 *src, CONST RECT *rects, UINT n, IDirect3DSurface8 *dst,
                                        CONST POINT *points) override
    {
        FakeSurface *s = dynamic_cast<FakeSurface *>(src), *d = dynamic_cast<FakeSurface *>(dst);
        if (!s || !d || rects || n || points) return D3DERR_INVALIDCALL;
        if (s->desc.Width != d->desc.Width || s->desc.Height != d->desc.Height || s->desc.Format != d->desc.Format)
            return D3DERR_INVALIDCALL;
        ++copy_rects_calls;
        d->bits = s->bits;
        return D3D_OK;
    }
};

class D3dxTexFileFake : public ::testing::Test {
protected:
    void SetUp() override
    {
        live_at_start_ = g_live;
        dev_ = new FakeDevice;
        std::string templ = ::testing::TempDir() + "d3dx_texfake_XXXXXX";
        ASSERT_NE(::mkdtemp(&templ[0]), nullptr) << std::strerror(errno);
        dir_ = templ;
    }
    void TearDown() override
    {
        EXPECT_EQ(dev_->refs, 1u) << "a reference to the device leaked";
        dev_->Release();
        EXPECT_EQ(g_live, live_at_start_) << "fake objects leaked";
        std::system(("rm -rf '" + dir_ + "'").c_str());
    }
    std::string write_png(const std::string &name, const ImageRgba8 &img, bool alpha = true)
    {
        std::vector<uint8_t> bytes;
        EXPECT_TRUE(d3dx_compat::encode_png(img, alpha, &bytes).ok());
        const std::string path = dir_ + "/" + name;
        EXPECT_TRUE(d3dx_compat::write_file_atomic(path, bytes.data(), bytes.size()).ok());
        return path;
    }
    static ImageRgba8 gradient(uint32_t w, uint32_t h)
    {
        ImageRgba8 img;
        img.width = w;
        img.height = h;
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x)
                img.pixels.insert(img.pixels.end(), {uint8_t(x * 16), uint8_t(y * 16), uint8_t(x + y), 255});
        return img;
    }
    FakeTexture *load(const std::string &path, UINT w, UINT h, UINT mips, DWORD usage = 0,
                      D3DFORMAT fmt = D3DFMT_UNKNOWN, D3DPOOL pool = D3DPOOL_MANAGED, D3DCOLOR key = 0,
                      DWORD filter = D3DX_DEFAULT)
    {
        IDirect3DTexture8 *tex = nullptr;
        const HRESULT hr = D3DXCreateTextureFromFileExA(dev_, path.c_str(), w, h, mips, usage, fmt, pool, filter,
                                                        D3DX_DEFAULT, key, nullptr, nullptr, &tex);
        EXPECT_EQ(hr, D3D_OK);
        return static_cast<FakeTexture *>(tex);
    }

    int live_at_start_ = 0;
    FakeDevice *dev_ = nullptr;
    std::string dir_;
};

// Mutation caught: writing rows with width*4 instead of the locked Pitch
// (row 1 would land in row 0's padding).
TEST_F(D3dxTexFileFake, WritesEveryLevelThroughLockRectWithPitch)
{
    const std::string path = write_png("g.png", gradient(4, 2), false);
    FakeTexture *tex = load(path, D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT);
    ASSERT_NE(tex, nullptr);
    EXPECT_EQ(dev_->last_format, D3DFMT_X8R8G8B8);  // opaque PNG, Format UNKNOWN
    ASSERT_EQ(tex->levels.size(), 3u);              // 4x2, 2x1, 1x1
    const FakeSurface &l0 = *tex->levels[0];
    EXPECT_EQ(l0.texel(3, 1), 0xFF301004u);  // x=3: R=48, y=1: G=16, B=4
    EXPECT_EQ(l0.bits[4 * 4], 0xCD);          // padding after row 0 untouched
    EXPECT_EQ(tex->levels[1]->texel(1, 0), 0xFF280803u);  // box of x 2..3: R (32+48+32+48+2)/4 = 40
    EXPECT_EQ(dev_->copy_rects_calls, 0);
    EXPECT_EQ(tex->Release(), 0u);
}

// D3DX8 sizes: POW2 caps round up; NONPOW2CONDITIONAL allows a single level;
// SQUAREONLY squares; MaxTextureWidth clamps.
TEST_F(D3dxTexFileFake, SizeFollowsCaps)
{
    const std::string path = write_png("odd.png", gradient(3, 5));
    dev_->caps.TextureCaps = D3DPTEXTURECAPS_POW2;
    load(path, D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT)->Release();
    EXPECT_EQ(dev_->last_w, 4u);
    EXPECT_EQ(dev_->last_h, 8u);
    EXPECT_EQ(dev_->last_levels, 4u);

    dev_->caps.TextureCaps = D3DPTEXTURECAPS_POW2 | D3DPTEXTURECAPS_NONPOW2CONDITIONAL;
    load(path, D3DX_DEFAULT, D3DX_DEFAULT, 1)->Release();
    EXPECT_EQ(dev_->last_w, 3u);
    EXPECT_EQ(dev_->last_h, 5u);
    load(path, D3DX_DEFAULT, D3DX_DEFAULT, 0)->Release();  // a mip chain needs powers of two
    EXPECT_EQ(dev_->last_w, 4u);

    dev_->caps.TextureCaps = 0;
    load(path, 0, 0, 0)->Release();
    EXPECT_EQ(dev_->last_w, 3u);
    EXPECT_EQ(dev_->last_h, 5u);
    EXPECT_EQ(dev_->last_levels, 3u);  // 3x5, 1x2, 1x1

    dev_->caps.TextureCaps = D3DPTEXTURECAPS_SQUAREONLY;
    load(path, D3DX_DEFAULT, D3DX_DEFAULT, 1)->Release();
    EXPECT_EQ(dev_->last_w, 5u);
    EXPECT_EQ(dev_->last_h, 5u);

    dev_->caps.TextureCaps = 0;
    dev_->caps.MaxTextureWidth = 2;
    load(path, 16, 4, 2)->Release();
    EXPECT_EQ(dev_->last_w, 2u);
    EXPECT_EQ(dev_->last_h, 4u);
    EXPECT_EQ(dev_->last_levels, 2u);
}

// Linear stretch 2x1 -> 4x1 lands in the texture: 0, 25, 75, 100 in red.
TEST_F(D3dxTexFileFake, ResizeUsesFilter)
{
    ImageRgba8 img;
    img.width = 2;
    img.height = 1;
    img.pixels = {0, 0, 0, 255, 100, 0, 0, 255};
    const std::string path = write_png("s.png", img, false);
    FakeTexture *tex = load(path, 4, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, 0, D3DX_FILTER_LINEAR);
    ASSERT_NE(tex, nullptr);
    EXPECT_EQ(tex->levels[0]->texel(1, 0), 0xFF190000u);
    EXPECT_EQ(tex->levels[0]->texel(2, 0), 0xFF4B0000u);
    tex->Release();
}

// A render-target texture cannot be locked: each level goes through an image
// surface and CopyRects, and every staging surface is released.
TEST_F(D3dxTexFileFake, RenderTargetUploadsThroughImageSurface)
{
    const std::string path = write_png("rt.png", gradient(4, 4));
    FakeTexture *tex = load(path, D3DX_DEFAULT, D3DX_DEFAULT, 2, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8,
                            D3DPOOL_DEFAULT);
    ASSERT_NE(tex, nullptr);
    EXPECT_EQ(dev_->copy_rects_calls, 2);
    EXPECT_EQ(dev_->image_surfaces_created, 2);
    EXPECT_EQ(tex->levels[0]->texel(1, 2), 0xFF102003u);
    EXPECT_EQ(g_live, live_at_start_ + 1 + 1 + 2);  // device, texture, two levels: no staging left

    // Saving reads it back the same way.
    const std::string out = dir_ + "/rt_out.png";
    ASSERT_EQ(D3DXSaveTextureToFileA(out.c_str(), D3DXIFF_PNG, tex, nullptr), D3D_OK);
    EXPECT_EQ(dev_->copy_rects_calls, 3);
    ImageRgba8 back;
    d3dx_compat::ImageFileInfo info;
    ASSERT_TRUE(d3dx_compat::decode_image_file(out, &back, &info).ok());
    EXPECT_EQ(back.pixels, gradient(4, 4).pixels);
    EXPECT_EQ(tex->Release(), 0u);
}

// When the upload fails half-way, the texture is released and *ppTexture is untouched.
TEST_F(D3dxTexFileFake, FailedUploadLeaksNothing)
{
    const std::string path = write_png("f.png", gradient(4, 4));
    dev_->fail_image_surface = true;
    IDirect3DTexture8 *const sentinel = reinterpret_cast<IDirect3DTexture8 *>(0x42);
    IDirect3DTexture8 *tex = sentinel;
    EXPECT_EQ(D3DXCreateTextureFromFileExA(dev_, path.c_str(), 0, 0, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8,
                                           D3DPOOL_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr, nullptr, &tex),
              D3DERR_OUTOFVIDEOMEMORY);
    EXPECT_EQ(tex, sentinel);
    EXPECT_EQ(g_live, live_at_start_ + 1);  // only the device
}

// Format UNKNOWN + colour key -> A8R8G8B8 so the keyed texels can be transparent.
TEST_F(D3dxTexFileFake, ColorKeyChoosesAlphaFormat)
{
    ImageRgba8 img;
    img.width = 2;
    img.height = 1;
    img.pixels = {0, 0, 0, 255, 1, 2, 3, 255};
    const std::string path = write_png("k.png", img, false);
    FakeTexture *tex = load(path, 0, 0, 1, 0, D3DFMT_UNKNOWN, D3DPOOL_MANAGED, 0xFF000000u);
    ASSERT_NE(tex, nullptr);
    EXPECT_EQ(dev_->last_format, D3DFMT_A8R8G8B8);
    EXPECT_EQ(tex->levels[0]->texel(0, 0), 0x00000000u);
    EXPECT_EQ(tex->levels[0]->texel(1, 0), 0xFF010203u);
    tex->Release();
}

// Messages name the function and the cause.
TEST_F(D3dxTexFileFake, MessagesNameFunctionAndCause)
{
    FakeSurface *s = new FakeSurface(dev_, nullptr, 2, 2, D3DFMT_X8R8G8B8, 0, D3DPOOL_SYSTEMMEM, true);
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(D3DXSaveSurfaceToFileA((dir_ + "/a.tga").c_str(), D3DXIFF_TGA, s, nullptr, nullptr),
              D3DERR_INVALIDCALL);
    IDirect3DTexture8 *tex = nullptr;
    EXPECT_EQ(D3DXCreateTextureFromFileA(dev_, nullptr, &tex), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateTextureFromFileExA(dev_, "x.png", 0, 0, 0, 0, D3DFMT_D16, D3DPOOL_MANAGED, 0x10, D3DX_DEFAULT,
                                           0, nullptr, nullptr, &tex),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(),
              "d3dx_compat: D3DXSaveSurfaceToFileA: D3DXIFF_TGA is not supported; use D3DXIFF_PNG or D3DXIFF_BMP\n"
              "d3dx_compat: D3DXCreateTextureFromFileExA: pSrcFile is NULL\n"
              "d3dx_compat: D3DXCreateTextureFromFileExA: invalid Filter 0x10\n");
    s->Release();
}

TEST_F(D3dxTexFileFake, SaveValidatesArguments)
{
    FakeSurface *depth = new FakeSurface(dev_, nullptr, 2, 2, D3DFMT_D16, 0, D3DPOOL_DEFAULT, true);
    const std::string out = dir_ + "/x.png";
    EXPECT_EQ(D3DXSaveSurfaceToFileA(out.c_str(), D3DXIFF_PNG, depth, nullptr, nullptr), D3DERR_INVALIDCALL);
    depth->Release();

    FakeSurface *s = new FakeSurface(dev_, nullptr, 4, 2, D3DFMT_R5G6B5, 0, D3DPOOL_SYSTEMMEM, true);
    const RECT outside = {0, 0, 5, 2}, empty = {1, 1, 1, 2}, negative = {-1, 0, 1, 1};
    EXPECT_EQ(D3DXSaveSurfaceToFileA(out.c_str(), D3DXIFF_PNG, s, nullptr, &outside), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXSaveSurfaceToFileA(out.c_str(), D3DXIFF_PNG, s, nullptr, &empty), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXSaveSurfaceToFileA(out.c_str(), D3DXIFF_PNG, s, nullptr, &negative), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXSaveSurfaceToFileA(out.c_str(), D3DXIFF_TGA, s, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXSaveSurfaceToFileA(out.c_str(), static_cast<D3DXIMAGE_FILEFORMAT>(99), s, nullptr, nullptr),
              D3DERR_INVALIDCALL);
    struct stat st;
    EXPECT_NE(::stat(out.c_str(), &st), 0);

    // R5G6B5 saves as opaque RGB with expanded channels: 0xF800 -> (255, 0, 0).
    for (UINT y = 0; y < 2; ++y)
        for (UINT x = 0; x < 4; ++x) {
            const uint16_t v = 0xF800;
            std::memcpy(s->bits.data() + y * s->pitch + x * 2, &v, 2);
        }
    ASSERT_EQ(D3DXSaveSurfaceToFileA(out.c_str(), D3DXIFF_PNG, s, nullptr, nullptr), D3D_OK);
    ImageRgba8 back;
    d3dx_compat::ImageFileInfo info;
    ASSERT_TRUE(d3dx_compat::decode_image_file(out, &back, &info).ok());
    EXPECT_FALSE(info.has_alpha);
    EXPECT_EQ(back.row(1)[12], 255);
    EXPECT_EQ(back.row(1)[13], 0);

    // A save onto a directory is refused (not a regular file) and leaves it as it was.
    const std::string sub = dir_ + "/sub";
    ASSERT_EQ(::mkdir(sub.c_str(), 0755), 0);
    EXPECT_EQ(D3DXSaveSurfaceToFileA(sub.c_str(), D3DXIFF_BMP, s, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(::stat(sub.c_str(), &st), 0);
    EXPECT_TRUE(S_ISDIR(st.st_mode));
    s->Release();
}

// A save target that is not a regular file (here a FIFO, and a
// symlink to it) is refused with D3DERR_INVALIDCALL and one message naming the
// path, and stays what it was; a symlink to a regular file is written through.
// Mutation: map BadTarget to E_FAIL -> the HRESULTs differ; drop the S_ISREG
// check in write_file_atomic -> the FIFO becomes a regular file.
TEST_F(D3dxTexFileFake, SaveRefusesNonRegularTargets)
{
    FakeSurface *s = new FakeSurface(dev_, nullptr, 2, 2, D3DFMT_X8R8G8B8, 0, D3DPOOL_SYSTEMMEM, true);
    FakeTexture *tex = new FakeTexture(dev_, 2, 2, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED);
    const std::string fifo = dir_ + "/pipe.png", link = dir_ + "/link.png";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    ASSERT_EQ(::symlink("pipe.png", link.c_str()), 0);
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(D3DXSaveSurfaceToFileA(fifo.c_str(), D3DXIFF_PNG, s, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXSaveTextureToFileA(link.c_str(), D3DXIFF_BMP, tex, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(),
              "d3dx_compat: D3DXSaveSurfaceToFileA: '" + fifo +
                  "' is a FIFO, not a regular file; refusing to replace it\n"
                  "d3dx_compat: D3DXSaveTextureToFileA: '" + link + "' (-> '" + dir_ + "/pipe.png"
                  "') is a FIFO, not a regular file; refusing to replace it\n");
    struct stat st;
    ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    ASSERT_EQ(::lstat(link.c_str(), &st), 0);
    EXPECT_TRUE(S_ISLNK(st.st_mode));

    // Through a symlink to a regular 0600 file: written there, link and mode kept.
    const std::string file = dir_ + "/real.png", to_file = dir_ + "/to_real.png";
    ASSERT_EQ(D3DXSaveSurfaceToFileA(file.c_str(), D3DXIFF_PNG, s, nullptr, nullptr), D3D_OK);
    ASSERT_EQ(::chmod(file.c_str(), 0600), 0);
    ASSERT_EQ(::symlink("real.png", to_file.c_str()), 0);
    EXPECT_EQ(D3DXSaveTextureToFileA(to_file.c_str(), D3DXIFF_BMP, tex, nullptr), D3D_OK);
    ASSERT_EQ(::lstat(to_file.c_str(), &st), 0);
    EXPECT_TRUE(S_ISLNK(st.st_mode));
    ASSERT_EQ(::stat(file.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0600u);
    ImageRgba8 back;
    d3dx_compat::ImageFileInfo info;
    ASSERT_TRUE(d3dx_compat::decode_image_file(file, &back, &info).ok());
    EXPECT_EQ(info.kind, d3dx_compat::ImageFileKind::Bmp);
    tex->Release();
    s->Release();
}

// pSrcPalette: no supported format is palettized, so (as native D3DX for
// non-palettized surfaces) it is ignored - never read, whatever it points at.
// A pointer to a single entry (a read of 256 would be caught by ASan) gives
// byte-identical files to NULL. Mutation: refuse a non-NULL palette -> fails.
TEST_F(D3dxTexFileFake, SaveIgnoresPalette)
{
    FakeSurface *s = new FakeSurface(dev_, nullptr, 3, 2, D3DFMT_A8R8G8B8, 0, D3DPOOL_SYSTEMMEM, true);
    for (size_t i = 0; i < s->bits.size(); ++i) s->bits[i] = static_cast<uint8_t>(i * 37);
    FakeTexture *tex = new FakeTexture(dev_, 3, 2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED);
    tex->levels[0]->bits = s->bits;
    const PALETTEENTRY one = {1, 2, 3, 4};
    const std::string plain = dir_ + "/plain.png", pal = dir_ + "/pal.png";
    const std::string tplain = dir_ + "/tplain.bmp", tpal = dir_ + "/tpal.bmp";
    ASSERT_EQ(D3DXSaveSurfaceToFileA(plain.c_str(), D3DXIFF_PNG, s, nullptr, nullptr), D3D_OK);
    ASSERT_EQ(D3DXSaveSurfaceToFileA(pal.c_str(), D3DXIFF_PNG, s, &one, nullptr), D3D_OK);
    ASSERT_EQ(D3DXSaveTextureToFileA(tplain.c_str(), D3DXIFF_BMP, tex, nullptr), D3D_OK);
    ASSERT_EQ(D3DXSaveTextureToFileA(tpal.c_str(), D3DXIFF_BMP, tex, &one), D3D_OK);
    auto bytes = [](const std::string &p) {
        std::vector<uint8_t> b;
        EXPECT_TRUE(d3dx_compat::read_file_bytes(p, &b).ok()) << p;
        return b;
    };
    EXPECT_FALSE(bytes(plain).empty());
    EXPECT_EQ(bytes(plain), bytes(pal));
    EXPECT_EQ(bytes(tplain), bytes(tpal));
    tex->Release();
    s->Release();
}

// Loading keeps one full-size RGBA8 copy of the image (the decoded
// one) besides the device's texture: a 4096x4096 PNG (64 MiB decoded) into a
// one-level texture of the fake device (64 MiB) must peak below 2.5 x the
// decoded size above the RSS before the call (VmHWM, reset through
// /proc/self/clear_refs). Measured: 2.0x; before the fix 3.0x (level 0 was a
// copy of the decoded image). Mutation: level 0 = resample(src, ...) again ->
// 3.0x, fails. Skipped under ASan (its allocator keeps freed memory).
TEST_F(D3dxTexFileFake, LoadPeakMemoryIsTwiceTheImage)
{
#ifdef D3DX_TEST_UNDER_ASAN
    GTEST_SKIP() << "AddressSanitizer quarantines freed memory: peak RSS is not the program's";
#endif
    const uint32_t n = 4096;
    ImageRgba8 img;
    img.width = img.height = n;
    img.pixels.assign(size_t(n) * n * 4, 0);
    for (size_t i = 0; i < img.pixels.size(); i += 4) img.pixels[i] = static_cast<uint8_t>(i >> 12);
    const std::string path = write_png("big.png", img, false);
    img = ImageRgba8();
    const long before = d3dx_test::reset_peak_rss_kib();
    if (before < 0) GTEST_SKIP() << "cannot reset the peak RSS through /proc/self/clear_refs";
    ASSERT_GT(before, 0);
    IDirect3DTexture8 *tex = nullptr;
    ASSERT_EQ(D3DXCreateTextureFromFileExA(dev_, path.c_str(), 0, 0, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED,
                                           D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr, nullptr, &tex),
              D3D_OK);
    const long peak = d3dx_test::peak_rss_kib();
    const double decoded_kib = double(n) * n * 4 / 1024;
    const double ratio = (peak - before) / decoded_kib;
    std::printf("peak RSS growth %.2f x the decoded image (%ld KiB)\n", ratio, peak - before);
    EXPECT_LT(ratio, 2.5);
    tex->Release();
}

}  // namespace
