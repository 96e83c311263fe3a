// fuzz_device_calls - random sequences (<= 64 calls, sizes <= 64x64) of device,
// texture, surface, state-block and render-to-surface calls through the public
// D3D8 / D3DX8 API, on one OSMesa device created once per process.
//
// The model: `handles` holds one entry per public reference this harness owns
// (AddRef duplicates an entry, Release removes one, in any order). Locks and
// scene nesting are modelled too. Checks:
//  - every failing call returns a D3D/COM error code (never a garbage HRESULT);
//  - misuse the model knows for certain returns D3DERR_INVALIDCALL: BeginScene
//    inside a scene, EndScene outside one, locking a locked surface/level,
//    unlocking an unlocked one, RTS EndScene without BeginScene, RTS BeginScene twice;
//  - successful creators/getters return a non-NULL object;
//  - Reset with random present parameters (invalid ones included): refused
//    when the model knows the parameters are invalid, D3DERR_INVALIDCALL while
//    the harness holds a D3DPOOL_DEFAULT resource, an implicit surface or an
//    open RTS scene, and otherwise D3D_OK with the new back-buffer size and a
//    full viewport;
//  - at the end of each input, after releasing every reference held, a Reset
//    to the original 64x64 parameters succeeds (it also unbinds everything),
//    the device's refcount is back to its baseline (resources hold the device:
//    nothing leaked), and a Clear + read-back still works (state consistent).
#include <d3d8.h>
#include <d3dx8core.h>
#include <headless.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

[[noreturn]] void fail(const char *what, long hr = 0)
{
    std::fprintf(stderr, "fuzz_device_calls: check failed: %s (hr 0x%08lx, last error: %s)\n", what,
                 (unsigned long)hr & 0xffffffffUL, D3DXCompatGetLastError());
    std::abort();
}
#define CHECK(cond) \
    do {            \
        if (!(cond)) fail(#cond); \
    } while (0)

bool known_error(HRESULT hr)
{
    switch (hr) {
    case D3DERR_INVALIDCALL: case D3DERR_NOTAVAILABLE: case D3DERR_OUTOFVIDEOMEMORY: case E_NOTIMPL:
    case E_OUTOFMEMORY: case E_INVALIDARG: case E_NOINTERFACE: case D3DERR_WRONGTEXTUREFORMAT:
    case D3DERR_DEVICELOST: case D3DERR_DEVICENOTRESET: case D3DERR_NOTFOUND: case D3DERR_DRIVERINTERNALERROR:
    case D3DERR_CONFLICTINGRENDERSTATE: case D3DERR_UNSUPPORTEDCOLOROPERATION: case D3DERR_UNSUPPORTEDCOLORARG:
    case D3DERR_UNSUPPORTEDALPHAOPERATION: case D3DERR_UNSUPPORTEDALPHAARG: case D3DERR_TOOMANYOPERATIONS:
    case D3DERR_CONFLICTINGTEXTUREFILTER: case D3DERR_UNSUPPORTEDFACTORVALUE: case D3DERR_UNSUPPORTEDTEXTUREFILTER:
    case D3DERR_DRIVERINVALIDCALL:
        return true;
    default:
        return false;
    }
}
HRESULT ck(HRESULT hr, const char *what)
{
    if (FAILED(hr) && !known_error(hr)) fail(what, hr);
    return hr;
}
#define CALL(expr) ck((expr), #expr)
#define EXPECT_INVALIDCALL(expr) \
    do { \
        HRESULT hr_ = (expr); \
        if (hr_ != D3DERR_INVALIDCALL) fail("misuse not refused: " #expr, hr_); \
    } while (0)

D3DPRESENT_PARAMETERS original_parameters()
{
    D3DPRESENT_PARAMETERS pp = {};
    pp.BackBufferWidth = 64;
    pp.BackBufferHeight = 64;
    pp.BackBufferFormat = D3DFMT_X8R8G8B8;
    pp.BackBufferCount = 1;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.Windowed = TRUE;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D24S8;
    return pp;
}

struct Device {
    IDirect3D8 *d3d = nullptr;
    IDirect3DDevice8 *dev = nullptr;
    ULONG baseline = 0;
    UINT max_size = 0;
    Device()
    {
        D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_OSMESA);
        d3d = Direct3DCreate8(D3D_SDK_VERSION);
        if (!d3d) fail("Direct3DCreate8");
        D3DPRESENT_PARAMETERS pp = original_parameters();
        if (FAILED(d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                                     &pp, &dev)))
            fail("CreateDevice");
        D3DCAPS8 caps;
        if (FAILED(dev->GetDeviceCaps(&caps))) fail("GetDeviceCaps");
        max_size = caps.MaxTextureWidth;
        dev->AddRef();
        baseline = dev->Release();
    }
    ~Device()
    {
        dev->Release();
        d3d->Release();
    }
};

enum class Kind { texture, surface, rts };
struct Handle {
    Kind kind;
    IUnknown *obj;          // what Release is called on
    IUnknown *group;        // lifetime group: the texture for a level, else obj
    IDirect3DTexture8 *tex; // for Kind::texture and levels
    int level;              // level index for a level surface, -1 otherwise
    bool blocks_reset;      // D3DPOOL_DEFAULT (or an implicit surface): Reset must refuse while held
};
struct Lock {
    IUnknown *group;
    int level;       // -1: a standalone surface
    IUnknown *via;   // the object we locked through (kept alive by the no-release rule)
    bool via_texture;
};

struct Reader {
    const uint8_t *d;
    size_t n, pos = 0;
    bool more() const { return pos < n; }
    uint8_t u8() { return pos < n ? d[pos++] : 0; }
    uint32_t u32() { uint32_t v = 0; for (int i = 0; i < 4; ++i) v = (v << 8) | u8(); return v; }
    float f32() { uint32_t b = u32(); float f; std::memcpy(&f, &b, sizeof f); return f; }
    UINT dim() { return 1 + u8() % 64; }
    LONG coord() { return (LONG)(int8_t)u8(); } // -128..127: in and out of range
};

D3DFORMAT color_format(uint8_t b)
{
    static const D3DFORMAT f[] = {D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8, D3DFMT_R5G6B5, D3DFMT_X1R5G5B5,
                                  D3DFMT_A1R5G5B5, D3DFMT_A4R4G4B4, D3DFMT_A8,       D3DFMT_D16,
                                  D3DFMT_D24S8,   (D3DFORMAT)12345};
    return f[b % (sizeof f / sizeof f[0])];
}
UINT bytes_per_pixel(D3DFORMAT f)
{
    switch (f) {
    case D3DFMT_A8: return 1;
    case D3DFMT_R5G6B5: case D3DFMT_X1R5G5B5: case D3DFMT_A1R5G5B5: case D3DFMT_A4R4G4B4: case D3DFMT_D16: return 2;
    default: return 4;
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static Device D;
    IDirect3DDevice8 *dev = D.dev;
    Reader r{data, size};
    std::vector<Handle> handles;
    std::vector<DWORD> state_blocks; // live state-block tokens
    std::vector<Lock> locks;
    bool in_scene = false;
    std::vector<std::pair<ID3DXRenderToSurface *, bool>> rts_state; // per RTS object: inside its BeginScene

    auto pick = [&](Kind k, bool any = false) -> Handle * {
        std::vector<Handle *> c;
        for (auto &h : handles)
            if (any || h.kind == k) c.push_back(&h);
        if (c.empty()) return nullptr;
        return c[r.u8() % c.size()];
    };
    auto pick_surface = [&]() -> IDirect3DSurface8 * {
        Handle *h = pick(Kind::surface);
        return h ? static_cast<IDirect3DSurface8 *>(h->obj) : nullptr;
    };
    auto group_handles = [&](IUnknown *g) {
        return std::count_if(handles.begin(), handles.end(), [&](const Handle &h) { return h.group == g; });
    };
    auto locked = [&](IUnknown *g, int level) {
        return std::find_if(locks.begin(), locks.end(), [&](const Lock &l) { return l.group == g && l.level == level; });
    };
    // Render targets, depth-stencil surfaces and what the device's getters
    // return (implicit or app render targets / depth-stencils) block Reset;
    // image surfaces do not.
    auto add_surface = [&](IDirect3DSurface8 *s, bool blocks_reset) {
        CHECK(s != nullptr);
        handles.push_back(Handle{Kind::surface, s, s, nullptr, -1, blocks_reset});
    };
    auto rts_inside = [&](ID3DXRenderToSurface *o) -> bool & {
        for (auto &p : rts_state)
            if (p.first == o) return p.second;
        rts_state.push_back({o, false});
        return rts_state.back().second;
    };

    for (int call = 0; call < 64 && r.more(); ++call) {
        const uint8_t op = r.u8() % 26;
        switch (op) {
        case 0: { // CreateTexture
            UINT w = r.dim(), h = r.dim(), levels = r.u8() % 5;
            DWORD usage = (r.u8() & 1) ? D3DUSAGE_RENDERTARGET : 0;
            D3DFORMAT f = color_format(r.u8());
            D3DPOOL pool = (D3DPOOL)(r.u8() % 4);
            IDirect3DTexture8 *t = nullptr;
            if (SUCCEEDED(CALL(dev->CreateTexture(w, h, levels, usage, f, pool, &t)))) {
                CHECK(t != nullptr);
                handles.push_back(Handle{Kind::texture, t, t, t, -1, pool == D3DPOOL_DEFAULT});
            }
            break;
        }
        case 1: { // CreateRenderTarget
            UINT w = r.dim(), h = r.dim();
            D3DFORMAT f = color_format(r.u8());
            BOOL lockable = r.u8() & 1;
            IDirect3DSurface8 *s = nullptr;
            if (SUCCEEDED(CALL(dev->CreateRenderTarget(w, h, f, D3DMULTISAMPLE_NONE, lockable, &s)))) add_surface(s, true);
            break;
        }
        case 2: { // CreateDepthStencilSurface
            UINT w = r.dim(), h = r.dim();
            D3DFORMAT f = (r.u8() & 1) ? D3DFMT_D16 : color_format(r.u8());
            IDirect3DSurface8 *s = nullptr;
            if (SUCCEEDED(CALL(dev->CreateDepthStencilSurface(w, h, f, D3DMULTISAMPLE_NONE, &s)))) add_surface(s, true);
            break;
        }
        case 3: { // CreateImageSurface
            UINT w = r.dim(), h = r.dim();
            D3DFORMAT f = color_format(r.u8());
            IDirect3DSurface8 *s = nullptr;
            if (SUCCEEDED(CALL(dev->CreateImageSurface(w, h, f, &s)))) add_surface(s, false);
            break;
        }
        case 4: { // GetSurfaceLevel
            Handle *t = pick(Kind::texture);
            if (!t || t->level >= 0) break;
            UINT level = r.u8() % 8;
            IDirect3DSurface8 *s = nullptr;
            if (SUCCEEDED(CALL(t->tex->GetSurfaceLevel(level, &s)))) {
                CHECK(s != nullptr);
                handles.push_back(Handle{Kind::surface, s, t->tex, t->tex, (int)level, t->blocks_reset});
            }
            break;
        }
        case 5: { // GetBackBuffer / GetRenderTarget / GetDepthStencilSurface
            IDirect3DSurface8 *s = nullptr;
            HRESULT hr;
            switch (r.u8() % 3) {
            case 0: hr = CALL(dev->GetBackBuffer(r.u8() % 2, D3DBACKBUFFER_TYPE_MONO, &s)); break;
            case 1: hr = CALL(dev->GetRenderTarget(&s)); break;
            default: hr = CALL(dev->GetDepthStencilSurface(&s)); break;
            }
            if (SUCCEEDED(hr) && s) add_surface(s, true);
            break;
        }
        case 6: { // AddRef a held object
            Handle *h = pick(Kind::surface, true);
            if (!h) break;
            h->obj->AddRef();
            handles.push_back(*h);
            break;
        }
        case 7: { // Release, any order (not the last reference of a locked or mid-scene object)
            if (handles.empty()) break;
            size_t i = r.u8() % handles.size();
            Handle h = handles[i];
            bool group_locked = std::any_of(locks.begin(), locks.end(), [&](const Lock &l) { return l.group == h.group; });
            if (group_locked && group_handles(h.group) == 1) break;
            if (h.kind == Kind::rts && rts_inside(static_cast<ID3DXRenderToSurface *>(h.obj)) && group_handles(h.group) == 1)
                break;
            handles.erase(handles.begin() + i);
            h.obj->Release();
            break;
        }
        case 8: { // SetRenderTarget
            IDirect3DSurface8 *rt = (r.u8() & 3) ? pick_surface() : nullptr;
            IDirect3DSurface8 *ds = (r.u8() & 3) ? pick_surface() : nullptr;
            CALL(dev->SetRenderTarget(rt, ds));
            break;
        }
        case 9: case 10: { // surface LockRect / UnlockRect
            Handle *h = pick(Kind::surface);
            if (!h) break;
            auto *s = static_cast<IDirect3DSurface8 *>(h->obj);
            auto it = locked(h->group, h->level);
            if (op == 9) {
                RECT rc = {r.coord(), r.coord(), r.coord(), r.coord()};
                const bool use_rect = r.u8() & 1;
                DWORD flags = (r.u8() & 1) ? D3DLOCK_READONLY : 0;
                D3DLOCKED_RECT lr = {};
                HRESULT hr = CALL(s->LockRect(&lr, use_rect ? &rc : nullptr, flags));
                if (it != locks.end()) {
                    if (hr != D3DERR_INVALIDCALL) fail("LockRect of a locked surface not refused", hr);
                } else if (SUCCEEDED(hr)) {
                    D3DSURFACE_DESC d;
                    CHECK(SUCCEEDED(s->GetDesc(&d)));
                    UINT w = d.Width, hh = d.Height;
                    if (use_rect) {
                        if (!(rc.left >= 0 && rc.top >= 0 && rc.left < rc.right && rc.top < rc.bottom &&
                              (UINT)rc.right <= d.Width && (UINT)rc.bottom <= d.Height))
                            fail("LockRect accepted a rect outside the surface or empty", hr);
                        w = (UINT)(rc.right - rc.left);
                        hh = (UINT)(rc.bottom - rc.top);
                    }
                    CHECK(lr.pBits != nullptr);
                    if (!(flags & D3DLOCK_READONLY)) {
                        BYTE *p = static_cast<BYTE *>(lr.pBits);
                        const UINT row = w * bytes_per_pixel(d.Format);
                        std::memset(p, 0x5a, row);                                  // first row
                        std::memset(p + (size_t)(hh - 1) * lr.Pitch, 0xa5, row); // last row
                    }
                    locks.push_back(Lock{h->group, h->level, s, false});
                }
            } else {
                if (it == locks.end()) {
                    // D3D8: a texture level that is not locked unlocks as a no-op
                    // (D3D_OK); a standalone surface refuses. A surface reached
                    // through GetRenderTarget / GetDepthStencilSurface can be a
                    // level too (a render-target texture's level bound as the
                    // render target): its container says so.
                    IDirect3DTexture8 *container = nullptr;
                    const bool is_level =
                        h->level >= 0 ||
                        SUCCEEDED(s->GetContainer(IID_IDirect3DTexture8, reinterpret_cast<void **>(&container)));
                    if (container) container->Release();
                    if (is_level) {
                        if (CALL(s->UnlockRect()) != D3D_OK) fail("UnlockRect of an unlocked level not D3D_OK");
                    } else {
                        EXPECT_INVALIDCALL(s->UnlockRect());
                    }
                } else {
                    CALL(s->UnlockRect());
                    locks.erase(it);
                }
            }
            break;
        }
        case 11: case 12: { // texture LockRect(level) / UnlockRect(level)
            Handle *h = pick(Kind::texture);
            if (!h) break;
            int level = r.u8() % 6;
            auto it = locked(h->group, level);
            const UINT levels = h->tex->GetLevelCount();
            if (op == 11) {
                D3DLOCKED_RECT lr = {};
                RECT rc = {r.coord(), r.coord(), r.coord(), r.coord()};
                HRESULT hr = CALL(h->tex->LockRect(level, &lr, (r.u8() & 1) ? &rc : nullptr, 0));
                if (it != locks.end()) {
                    if (hr != D3DERR_INVALIDCALL) fail("texture LockRect of a locked level not refused", hr);
                } else if (SUCCEEDED(hr)) {
                    CHECK((UINT)level < levels);
                    CHECK(lr.pBits != nullptr);
                    static_cast<BYTE *>(lr.pBits)[0] ^= 1;
                    locks.push_back(Lock{h->group, level, h->tex, true});
                }
            } else {
                if (it == locks.end()) {
                    // D3D8: an existing level that is not locked unlocks as a no-op.
                    if ((UINT)level < levels) {
                        if (CALL(h->tex->UnlockRect(level)) != D3D_OK)
                            fail("UnlockRect of an unlocked level not D3D_OK");
                    } else {
                        EXPECT_INVALIDCALL(h->tex->UnlockRect(level));
                    }
                } else {
                    CALL(h->tex->UnlockRect(level));
                    locks.erase(it);
                }
            }
            break;
        }
        case 13: { // CopyRects with random rects / points
            IDirect3DSurface8 *src = pick_surface(), *dst = pick_surface();
            RECT rects[3];
            POINT pts[3];
            UINT n = r.u8() % 4;
            for (auto &rc : rects) rc = RECT{r.coord(), r.coord(), r.coord(), r.coord()};
            for (auto &p : pts) p = POINT{r.coord(), r.coord()};
            const uint8_t m = r.u8();
            CALL(dev->CopyRects(src, (m & 1) ? rects : nullptr, n, dst, (m & 2) ? pts : nullptr));
            break;
        }
        case 14: { // Clear with random rects
            D3DRECT rects[3];
            for (auto &rc : rects) rc = D3DRECT{r.coord(), r.coord(), r.coord(), r.coord()};
            DWORD count = r.u8() % 4;
            const uint8_t m = r.u8();
            DWORD flags = (m & 7);
            if (m & 8) flags |= 0x100; // an undefined flag bit
            CALL(dev->Clear(count, (m & 16) ? nullptr : rects, flags, r.u32(), r.f32(), r.u32()));
            break;
        }
        case 15: // BeginScene
            if (in_scene) {
                EXPECT_INVALIDCALL(dev->BeginScene());
            } else if (SUCCEEDED(CALL(dev->BeginScene()))) {
                in_scene = true;
            }
            break;
        case 16: // EndScene
            if (!in_scene) {
                EXPECT_INVALIDCALL(dev->EndScene());
            } else {
                CALL(dev->EndScene());
                in_scene = false;
            }
            break;
        case 17: { // D3DXCreateRenderToSurface
            UINT w = r.dim(), h = r.dim();
            D3DFORMAT f = color_format(r.u8());
            BOOL depth = r.u8() & 1;
            D3DFORMAT df = (r.u8() & 1) ? D3DFMT_D16 : color_format(r.u8());
            ID3DXRenderToSurface *o = nullptr;
            if (SUCCEEDED(CALL(D3DXCreateRenderToSurface(dev, w, h, f, depth, df, &o)))) {
                CHECK(o != nullptr);
                handles.push_back(Handle{Kind::rts, o, o, nullptr, -1, false});
            }
            break;
        }
        case 18: { // RTS BeginScene
            Handle *h = pick(Kind::rts);
            if (!h) break;
            auto *o = static_cast<ID3DXRenderToSurface *>(h->obj);
            IDirect3DSurface8 *s = (r.u8() & 7) ? pick_surface() : nullptr;
            D3DVIEWPORT8 vp = {(DWORD)(r.u8() % 70), (DWORD)(r.u8() % 70), (DWORD)(r.u8() % 70), (DWORD)(r.u8() % 70),
                               r.f32(), r.f32()};
            const bool use_vp = r.u8() & 1;
            bool &inside = rts_inside(o);
            HRESULT hr = CALL(o->BeginScene(s, use_vp ? &vp : nullptr));
            if (inside) {
                if (hr != D3DERR_INVALIDCALL) fail("RTS BeginScene twice not refused", hr);
            } else if (SUCCEEDED(hr)) {
                CHECK(!in_scene); // it begins a device scene, which must have been refused inside one
                inside = true;
                in_scene = true;
            }
            break;
        }
        case 19: { // RTS EndScene
            Handle *h = pick(Kind::rts);
            if (!h) break;
            auto *o = static_cast<ID3DXRenderToSurface *>(h->obj);
            bool &inside = rts_inside(o);
            if (!inside) {
                EXPECT_INVALIDCALL(o->EndScene());
            } else {
                CALL(o->EndScene());
                inside = false;
                in_scene = false;
            }
            break;
        }
        case 20: { // SetTexture
            Handle *h = (r.u8() & 3) ? pick(Kind::texture) : nullptr;
            CALL(dev->SetTexture(r.u8() % 3, h ? h->tex : nullptr));
            break;
        }
        case 21: { // UpdateTexture
            Handle *a = pick(Kind::texture), *b = pick(Kind::texture);
            CALL(dev->UpdateTexture(a ? a->tex : nullptr, b ? b->tex : nullptr));
            break;
        }
        case 22: // Present / SetViewport
            if (r.u8() & 1) {
                CALL(dev->Present(nullptr, nullptr, nullptr, nullptr));
            } else {
                D3DVIEWPORT8 vp = {(DWORD)(r.u8() % 70), (DWORD)(r.u8() % 70), (DWORD)(r.u8() % 70),
                                   (DWORD)(r.u8() % 70), r.f32(), r.f32()};
                CALL(dev->SetViewport(&vp));
            }
            break;
        case 23: { // RTS OnLostDevice / OnResetDevice
            Handle *h = pick(Kind::rts);
            if (!h) break;
            auto *o = static_cast<ID3DXRenderToSurface *>(h->obj);
            if (rts_inside(o)) break;
            CALL((r.u8() & 1) ? o->OnLostDevice() : o->OnResetDevice());
            break;
        }
        case 25: { // state blocks: create (any type), record, apply, capture, delete (live or random tokens)
            auto token = [&]() -> DWORD {
                if (state_blocks.empty() || r.u8() % 8 == 0) return r.u8();
                return state_blocks[r.u8() % state_blocks.size()];
            };
            DWORD t = 0;
            switch (r.u8() % 6) {
            case 0:
                if (SUCCEEDED(CALL(dev->CreateStateBlock(static_cast<D3DSTATEBLOCKTYPE>(r.u8() % 5), &t))))
                    state_blocks.push_back(t);
                break;
            case 1: CALL(dev->BeginStateBlock()); break;
            case 2:
                if (SUCCEEDED(CALL(dev->EndStateBlock(&t)))) state_blocks.push_back(t);
                break;
            case 3: CALL(dev->ApplyStateBlock(token())); break;
            case 4: CALL(dev->CaptureStateBlock(token())); break;
            case 5:
                t = token();
                if (SUCCEEDED(CALL(dev->DeleteStateBlock(t))))
                    state_blocks.erase(std::remove(state_blocks.begin(), state_blocks.end(), t), state_blocks.end());
                break;
            }
            break;
        }
        case 24: { // Reset with random present parameters
            D3DPRESENT_PARAMETERS pp = original_parameters();
            auto extent = [&]() -> UINT {
                const uint8_t b = r.u8();
                return b % 16 == 0 ? 0 : b % 16 == 1 ? D.max_size + 1 + b : 1 + b % 64;
            };
            pp.BackBufferWidth = extent();
            pp.BackBufferHeight = extent();
            static const D3DFORMAT bb_formats[] = {D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8, D3DFMT_UNKNOWN, D3DFMT_R5G6B5,
                                                   (D3DFORMAT)12345};
            pp.BackBufferFormat = bb_formats[r.u8() % 5];
            pp.BackBufferCount = r.u8() % 5;
            pp.MultiSampleType = (r.u8() % 8 == 0) ? D3DMULTISAMPLE_2_SAMPLES : D3DMULTISAMPLE_NONE;
            pp.SwapEffect = (D3DSWAPEFFECT)(r.u8() % 6);
            pp.EnableAutoDepthStencil = r.u8() & 1;
            static const D3DFORMAT ds_formats[] = {D3DFMT_D16, D3DFMT_D24S8, D3DFMT_D24X8, D3DFMT_A8R8G8B8,
                                                   (D3DFORMAT)0};
            pp.AutoDepthStencilFormat = ds_formats[r.u8() % 5];
            pp.Flags = (r.u8() & 1) ? D3DPRESENTFLAG_LOCKABLE_BACKBUFFER : 0;
            const bool valid =
                pp.BackBufferWidth >= 1 && pp.BackBufferWidth <= D.max_size && pp.BackBufferHeight >= 1 &&
                pp.BackBufferHeight <= D.max_size &&
                (pp.BackBufferFormat == D3DFMT_X8R8G8B8 || pp.BackBufferFormat == D3DFMT_A8R8G8B8 ||
                 pp.BackBufferFormat == D3DFMT_UNKNOWN) &&
                pp.BackBufferCount <= 1 && pp.MultiSampleType == D3DMULTISAMPLE_NONE &&
                pp.SwapEffect >= D3DSWAPEFFECT_DISCARD && pp.SwapEffect <= D3DSWAPEFFECT_COPY_VSYNC &&
                (!pp.EnableAutoDepthStencil || pp.AutoDepthStencilFormat == D3DFMT_D16 ||
                 pp.AutoDepthStencilFormat == D3DFMT_D24S8 || pp.AutoDepthStencilFormat == D3DFMT_D24X8);
            const bool blocked =
                std::any_of(handles.begin(), handles.end(), [](const Handle &h) { return h.blocks_reset; }) ||
                std::any_of(rts_state.begin(), rts_state.end(), [](const std::pair<ID3DXRenderToSurface *, bool> &p) {
                    return p.second;
                });
            const D3DPRESENT_PARAMETERS asked = pp;
            const HRESULT hr = CALL(dev->Reset(&pp));
            if (!valid) {
                if (SUCCEEDED(hr)) fail("Reset accepted invalid present parameters", hr);
                if (std::memcmp(&pp, &asked, sizeof pp) != 0) fail("a refused Reset wrote the parameters back");
            } else if (blocked) {
                if (hr != D3DERR_INVALIDCALL) fail("Reset with default-pool resources held not refused", hr);
            } else {
                if (hr != D3D_OK) fail("Reset refused valid parameters with nothing held", hr);
                in_scene = false; // Reset ends the device's scene
                CHECK(pp.BackBufferCount == 1);
                IDirect3DSurface8 *bb = nullptr;
                CHECK(SUCCEEDED(dev->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb)));
                D3DSURFACE_DESC d;
                CHECK(SUCCEEDED(bb->GetDesc(&d)));
                bb->Release();
                CHECK(d.Width == asked.BackBufferWidth && d.Height == asked.BackBufferHeight);
                D3DVIEWPORT8 vp;
                CHECK(SUCCEEDED(dev->GetViewport(&vp)));
                CHECK(vp.X == 0 && vp.Y == 0 && vp.Width == d.Width && vp.Height == d.Height);
                IDirect3DSurface8 *ds = nullptr;
                const HRESULT dhr = dev->GetDepthStencilSurface(&ds);
                CHECK(asked.EnableAutoDepthStencil ? dhr == D3D_OK : dhr == D3DERR_NOTFOUND);
                if (ds) ds->Release();
                CHECK(dev->TestCooperativeLevel() == D3D_OK);
            }
            break;
        }
        }
    }

    // Wind down: end scenes, unlock, unbind, release everything held.
    for (auto &p : rts_state)
        if (p.second) {
            CALL(p.first->EndScene());
            p.second = false;
            in_scene = false;
        }
    if (in_scene) CALL(dev->EndScene());
    for (auto &l : locks) {
        if (l.via_texture)
            CALL(static_cast<IDirect3DTexture8 *>(l.via)->UnlockRect(l.level));
        else
            CALL(static_cast<IDirect3DSurface8 *>(l.via)->UnlockRect());
    }
    for (auto &h : handles) h.obj->Release();
    handles.clear();
    // State blocks: an open recording ends, every live token deletes (the
    // blocks' references may be the last ones on released resources).
    {
        DWORD t = 0;
        if (SUCCEEDED(dev->EndStateBlock(&t))) state_blocks.push_back(t);
    }
    for (DWORD t : state_blocks)
        if (FAILED(dev->DeleteStateBlock(t))) fail("DeleteStateBlock of a live token");
    state_blocks.clear();
    // Nothing held any more: Reset must succeed, and it drops every binding.
    D3DPRESENT_PARAMETERS pp = original_parameters();
    const HRESULT reset_hr = dev->Reset(&pp);
    if (reset_hr != D3D_OK) fail("Reset after releasing everything", reset_hr);
    dev->AddRef();
    const ULONG now = dev->Release();
    if (now != D.baseline) {
        std::fprintf(stderr, "fuzz_device_calls: device refcount %lu after releasing everything, baseline %lu\n",
                     (unsigned long)now, (unsigned long)D.baseline);
        fail("leaked references");
    }
    // Still working: Clear the original target and read a pixel back.
    if (FAILED(dev->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff336699u, 1.0f, 0))) fail("Clear after the sequence");
    IDirect3DSurface8 *img = nullptr, *bb = nullptr;
    if (FAILED(dev->CreateImageSurface(64, 64, D3DFMT_X8R8G8B8, &img))) fail("CreateImageSurface after the sequence");
    if (FAILED(dev->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb))) fail("GetBackBuffer after the sequence");
    if (FAILED(dev->CopyRects(bb, nullptr, 0, img, nullptr))) fail("CopyRects after the sequence");
    bb->Release();
    D3DLOCKED_RECT lr;
    if (FAILED(img->LockRect(&lr, nullptr, D3DLOCK_READONLY))) fail("LockRect after the sequence");
    const DWORD px = static_cast<const DWORD *>(lr.pBits)[0];
    img->UnlockRect();
    img->Release();
    if ((px & 0x00ffffffu) != 0x336699u) fail("Clear result wrong after the sequence", (long)px);
    return 0;
}
