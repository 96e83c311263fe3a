// fuzz_surface_rects - the surface size, CopyRects and LockRect arithmetic
// on one OSMesa device created once per process.
//
// Each input creates two surfaces (image surface, lockable render target, or
// level 0 of a SYSTEMMEM / MANAGED texture) whose width and height are drawn
// from values that broke 32-bit arithmetic (near 2^30, 2^31, 2^32, 65536, the
// GL limit) or small ones, then calls CopyRects with rectangles and points near
// 2^31 and LockRect with rectangles and flags, and checks each result against
// a 64-bit model written here independently of the library:
//  - creation succeeds exactly when both sizes are non-zero, pitch * height
//    fits the 256 MiB budget (GetAvailableTextureMem), and, for GL-backed
//    kinds, both sizes are within MaxTextureWidth/Height; a refusal is
//    D3DERR_INVALIDCALL for zero sizes, GL limits and sizes a DWORD cannot
//    hold, else E_OUTOFMEMORY (system memory) / D3DERR_OUTOFVIDEOMEMORY;
//  - a successful surface's Size is pitch * height, and a lock of it hands out
//    pBits for which the first and the last byte of the rectangle are written
//    (ASan flags any buffer that is too short);
//  - CopyRects returns D3D_OK exactly when every rectangle is non-empty and in
//    the source and every destination rectangle (computed in 64 bits) is in
//    the destination; LockRect exactly when the flags are D3D8's and the
//    rectangle (or NULL) is in the surface.
// Big surfaces that the model allows are allocated for real: the harness keeps
// them at most 64 MiB (beyond, the input is skipped before any call).
#include <d3d8.h>
#include <headless.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

namespace {

[[noreturn]] void fail(const char *what, long hr = 0)
{
    std::fprintf(stderr, "fuzz_surface_rects: check failed: %s (hr 0x%08lx, last error: %s)\n", what,
                 (unsigned long)hr & 0xffffffffUL, D3DXCompatGetLastError());
    std::abort();
}

constexpr uint64_t kBudget = uint64_t(256) << 20;
constexpr uint64_t kHarnessMax = uint64_t(64) << 20;

struct Device {
    IDirect3D8 *d3d = nullptr;
    IDirect3DDevice8 *dev = nullptr;
    UINT max_size = 0;
    Device()
    {
        D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_OSMESA);
        d3d = Direct3DCreate8(D3D_SDK_VERSION);
        if (!d3d) fail("Direct3DCreate8");
        D3DPRESENT_PARAMETERS pp = {};
        pp.BackBufferWidth = pp.BackBufferHeight = 16;
        pp.BackBufferFormat = D3DFMT_X8R8G8B8;
        pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
        pp.Windowed = TRUE;
        if (FAILED(d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                                     &pp, &dev)))
            fail("CreateDevice");
        D3DCAPS8 caps;
        if (FAILED(dev->GetDeviceCaps(&caps))) fail("GetDeviceCaps");
        max_size = caps.MaxTextureWidth;
        if (dev->GetAvailableTextureMem() != kBudget) fail("GetAvailableTextureMem is not the model's budget");
    }
    ~Device()
    {
        dev->Release();
        d3d->Release();
    }
};

struct Reader {
    const uint8_t *d;
    size_t n, pos = 0;
    uint8_t u8() { return pos < n ? d[pos++] : 0; }
    // Sizes: small ones, and the values near the edges of 32-bit arithmetic.
    UINT size()
    {
        const uint8_t c = u8(), k = u8();
        switch (c % 12) {
        case 0: return 0;
        case 1: return 0x3FFFFFFFu + k % 4;
        case 2: return 0x7FFFFFFEu + k % 4;
        case 3: return 0xFFFFFFFCu + k % 4;
        case 4: return 65535u + k % 3;
        case 5: return 16383u + k % 3;
        case 6: return 8191u + k % 3;
        case 7: return 4096u * (1u + k % 16);
        default: return 1u + k % 64;
        }
    }
    // Coordinates: in and around a small surface, and near +-2^31.
    LONG coord()
    {
        const uint8_t c = u8(), k = u8();
        switch (c % 8) {
        case 0: return 0x7FFFFFFF - k % 8;
        case 1: return static_cast<LONG>(-0x7FFFFFFF - 1 + k % 8);
        case 2: return static_cast<LONG>(0x40000000 - 4 + k % 8);
        default: return static_cast<LONG>(k % 80) - 8;
        }
    }
};

const D3DFORMAT kFormats[4] = {D3DFMT_A8R8G8B8, D3DFMT_X8R8G8B8, D3DFMT_R5G6B5, D3DFMT_A1R5G5B5};
uint64_t bpp(D3DFORMAT f) { return f == D3DFMT_R5G6B5 || f == D3DFMT_A1R5G5B5 ? 2 : 4; }
uint64_t pitch(D3DFORMAT f, uint64_t w) { return (w * bpp(f) + 3) & ~uint64_t(3); }

struct Made {
    IDirect3DSurface8 *surface = nullptr;
    IDirect3DTexture8 *texture = nullptr;
    UINT w = 0, h = 0;
    D3DFORMAT format = D3DFMT_UNKNOWN;
    void release()
    {
        if (surface) surface->Release();
        if (texture) texture->Release();
        surface = nullptr;
        texture = nullptr;
    }
};

// Creates one surface; false when the input is skipped (model allows more than the harness keeps).
bool make(Device &g, Reader &r, Made *m)
{
    const int kind = r.u8() % 4;
    const D3DFORMAT f = kFormats[r.u8() % 4];
    const UINT w = r.size(), h = r.size();
    // pitch < 2^35 and h < 2^32: the product can pass 64 bits only in theory; checked anyway.
    const bool overflow = h && pitch(f, w) > UINT64_MAX / h;
    const uint64_t bytes = overflow ? UINT64_MAX : pitch(f, w) * h;
    const bool gl = kind != 0;
    const bool expect_ok =
        w && h && !overflow && bytes <= kBudget && (!gl || (w <= g.max_size && h <= g.max_size));
    // The refusal's code: zero sizes, GL limits and sizes a DWORD cannot hold are
    // invalid calls; above the budget is out of (video) memory.
    const HRESULT expect_hr = expect_ok ? D3D_OK
                              : (!w || !h || (gl && (w > g.max_size || h > g.max_size)) || bytes > 0xFFFFFFFFull)
                                  ? D3DERR_INVALIDCALL
                              : (kind == 0 || kind == 2) ? E_OUTOFMEMORY
                                                          : D3DERR_OUTOFVIDEOMEMORY;
    if (expect_ok && bytes > kHarnessMax) return false;
    HRESULT hr;
    switch (kind) {
    case 0: hr = g.dev->CreateImageSurface(w, h, f, &m->surface); break;
    case 1: hr = g.dev->CreateRenderTarget(w, h, f, D3DMULTISAMPLE_NONE, TRUE, &m->surface); break;
    default:
        hr = g.dev->CreateTexture(w, h, 1, 0, f, kind == 2 ? D3DPOOL_SYSTEMMEM : D3DPOOL_MANAGED, &m->texture);
        if (SUCCEEDED(hr) && FAILED(m->texture->GetSurfaceLevel(0, &m->surface))) fail("GetSurfaceLevel");
        break;
    }
    if (SUCCEEDED(hr) != expect_ok) {
        std::fprintf(stderr, "kind %d format %d %ux%u (%llu bytes)\n", kind, int(f), w, h, (unsigned long long)bytes);
        fail(expect_ok ? "creation refused what the model allows" : "creation allowed what the model refuses", hr);
    }
    if (FAILED(hr)) {
        if (hr != expect_hr) {
            std::fprintf(stderr, "kind %d format %d %ux%u: want 0x%08lx\n", kind, int(f), w, h,
                         (unsigned long)expect_hr & 0xffffffffUL);
            fail("creation refused with another code than the model's", hr);
        }
        if (m->surface || m->texture) fail("a refused creation returned an object");
        return true;
    }
    D3DSURFACE_DESC d;
    if (FAILED(m->surface->GetDesc(&d)) || d.Width != w || d.Height != h || d.Size != bytes) fail("GetDesc");
    m->w = w;
    m->h = h;
    m->format = f;
    return true;
}

bool rect_in(const RECT &rc, UINT w, UINT h)
{
    return rc.left >= 0 && rc.top >= 0 && rc.left < rc.right && rc.top < rc.bottom && int64_t(rc.right) <= w &&
           int64_t(rc.bottom) <= h;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static Device g;
    Reader r{data, size};
    Made a, b;
    if (!make(g, r, &a) || !make(g, r, &b)) {
        a.release();
        b.release();
        return 0;
    }
    if (a.surface && b.surface) {
        // CopyRects: up to 3 rectangles (the first bad one fails the call, nothing is copied after it).
        const UINT count = 1 + r.u8() % 3;
        RECT rects[3];
        POINT points[3];
        bool ok = a.format == b.format;
        for (UINT i = 0; i < count; ++i) {
            rects[i] = {r.coord(), r.coord(), r.coord(), r.coord()};
            points[i] = {r.coord(), r.coord()};
            const RECT &rc = rects[i];
            const POINT &p = points[i];
            ok = ok && rect_in(rc, a.w, a.h) && p.x >= 0 && p.y >= 0 &&
                 int64_t(p.x) + (int64_t(rc.right) - rc.left) <= int64_t(b.w) &&
                 int64_t(p.y) + (int64_t(rc.bottom) - rc.top) <= int64_t(b.h);
        }
        const HRESULT hr = g.dev->CopyRects(a.surface, rects, count, b.surface, points);
        if (SUCCEEDED(hr) != ok) fail(ok ? "CopyRects refused a valid copy" : "CopyRects accepted an invalid copy", hr);
    }
    for (Made *m : {&a, &b}) {
        if (!m->surface) continue;
        const bool whole = r.u8() & 1;
        RECT rc = {r.coord(), r.coord(), r.coord(), r.coord()};
        const uint8_t pick = r.u8();
        const DWORD flags = pick < 200 ? (pick & 1 ? D3DLOCK_READONLY : 0) | (pick & 2 ? D3DLOCK_NOSYSLOCK : 0)
                                       : (DWORD(pick) << 24 | 0x1u);
        const bool ok = (flags & ~DWORD(D3DLOCK_READONLY | D3DLOCK_NOSYSLOCK)) == 0 && (whole || rect_in(rc, m->w, m->h));
        D3DLOCKED_RECT lr = {};
        const HRESULT hr = m->surface->LockRect(&lr, whole ? nullptr : &rc, flags);
        if (SUCCEEDED(hr) != ok) fail(ok ? "LockRect refused a valid lock" : "LockRect accepted an invalid lock", hr);
        if (FAILED(hr)) continue;
        if (!lr.pBits || uint64_t(lr.Pitch) != pitch(m->format, m->w)) fail("LockRect's pBits / Pitch");
        if (whole) rc = {0, 0, LONG(m->w), LONG(m->h)};
        unsigned char *p = static_cast<unsigned char *>(lr.pBits);
        const uint64_t last = uint64_t(rc.bottom - rc.top - 1) * uint64_t(lr.Pitch) +
                              uint64_t(rc.right - rc.left) * bpp(m->format) - 1;
        p[0] ^= 0x5A;   // ASan: the rectangle's first byte is in the buffer
        p[last] ^= 0x5A; // and its last
        if (FAILED(m->surface->UnlockRect())) fail("UnlockRect");
    }
    a.release();
    b.release();
    return 0;
}
