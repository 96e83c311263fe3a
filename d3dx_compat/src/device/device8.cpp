// IDirect3DDevice8: the supported subset (creation, surfaces, textures,
// render targets, Clear, scenes, Present, viewport). The rest of the vtable
// is in device8_unsupported.cpp.
#include "device/device8.h"

#include <algorithm>
#include <string>
#include <vector>

#include "bridge/gl_bridge.h"
#include "device/diagnostics.h"
#include "device/direct3d8.h"
#include "device/resource_limits.h"
#include "device/surface8.h"
#include "device/texture8.h"

namespace d3dx_compat {
namespace {

Surface8 *impl(IDirect3DSurface8 *s) { return static_cast<Surface8 *>(s); }

D3DSURFACE_DESC surface_desc(UINT w, UINT h, D3DFORMAT format, DWORD usage, D3DPOOL pool)
{
    D3DSURFACE_DESC d = {};
    d.Format = format;
    d.Type = D3DRTYPE_SURFACE;
    d.Usage = usage;
    d.Pool = pool;
    d.MultiSampleType = D3DMULTISAMPLE_NONE;
    d.Width = w;
    d.Height = h;
    return d;
}

// "a 640x480 A8R8G8B8 surface" for size refusals.
std::string describe(UINT w, UINT h, D3DFORMAT format, const char *kind)
{
    const char *name = format == D3DFMT_A8R8G8B8        ? "A8R8G8B8"
                       : format == D3DFMT_X8R8G8B8      ? "X8R8G8B8"
                       : format == D3DFMT_R5G6B5        ? "R5G6B5"
                       : format == D3DFMT_A1R5G5B5      ? "A1R5G5B5"
                       : format == D3DFMT_D16           ? "D16"
                       : format == D3DFMT_D24S8         ? "D24S8"
                       : format == D3DFMT_D24X8         ? "D24X8"
                       : format == D3DFMT_D32F_LOCKABLE ? "D32F_LOCKABLE"
                                                        : "format";
    return "a " + std::to_string(w) + "x" + std::to_string(h) + " " + name + " " + kind;
}

} // namespace

// ---------------------------------------------------------------- creation

HRESULT Device8::create(Direct3D8 *d3d, UINT adapter, D3DDEVTYPE type, HWND focus, DWORD flags,
                        D3DPRESENT_PARAMETERS *pp, IDirect3DDevice8 **out)
{
    static const char *const fn = "IDirect3D8::CreateDevice";
    set_last_error("");
    if (!out) return report_invalid_call(fn, "NULL ppReturnedDeviceInterface");
    *out = nullptr;
    if (!pp) return report_invalid_call(fn, "NULL pPresentationParameters");
    if (adapter != D3DADAPTER_DEFAULT) return report_invalid_call(fn, "Adapter is not D3DADAPTER_DEFAULT");
    if (type != D3DDEVTYPE_HAL) {
        set_last_error("IDirect3D8::CreateDevice: only D3DDEVTYPE_HAL exists");
        return report_unsupported(fn, "a device type other than D3DDEVTYPE_HAL", D3DERR_NOTAVAILABLE);
    }
    const DWORD vp = flags & (D3DCREATE_SOFTWARE_VERTEXPROCESSING | D3DCREATE_HARDWARE_VERTEXPROCESSING |
                              D3DCREATE_MIXED_VERTEXPROCESSING);
    if (vp != D3DCREATE_SOFTWARE_VERTEXPROCESSING && vp != D3DCREATE_HARDWARE_VERTEXPROCESSING &&
        vp != D3DCREATE_MIXED_VERTEXPROCESSING)
        return report_invalid_call(fn, "BehaviorFlags must hold exactly one *_VERTEXPROCESSING flag");
    D3DPRESENT_PARAMETERS p;
    HRESULT hr = check_present_parameters(fn, *pp, 0, &p);
    if (FAILED(hr)) return hr;
    std::string error;
    std::unique_ptr<GlBackend> backend = GlBackend::create(&error);
    if (!backend) {
        set_last_error("IDirect3D8::CreateDevice: " + error);
        report_invalid_call(fn, error.c_str(), D3DERR_NOTAVAILABLE);
        return D3DERR_NOTAVAILABLE;
    }
    hr = check_present_parameters(fn, *pp, static_cast<UINT>(backend->max_texture_size()), &p);
    if (FAILED(hr)) return hr;
    Device8 *device = new Device8();
    hr = device->initialise(d3d, adapter, type, focus, flags, p, std::move(backend));
    if (FAILED(hr)) {
        device->Release();
        return hr;
    }
    *pp = p; // D3D8 writes back the values it chose (count 1, format)
    *out = device;
    return D3D_OK;
}

HRESULT Device8::check_present_parameters(const char *fn, const D3DPRESENT_PARAMETERS &in, UINT max_texture_size,
                                          D3DPRESENT_PARAMETERS *out)
{
    D3DPRESENT_PARAMETERS p = in;
    if (p.BackBufferWidth == 0 || p.BackBufferHeight == 0)
        return report_invalid_call(fn, "a zero back-buffer size needs a window, and this device has none");
    if (p.BackBufferFormat == D3DFMT_UNKNOWN) p.BackBufferFormat = D3DFMT_X8R8G8B8;
    if (p.BackBufferFormat != D3DFMT_X8R8G8B8 && p.BackBufferFormat != D3DFMT_A8R8G8B8)
        return report_unsupported(fn, "a BackBufferFormat other than X8R8G8B8/A8R8G8B8", D3DERR_INVALIDCALL);
    if (p.BackBufferCount > 3) return report_invalid_call(fn, "BackBufferCount > 3");
    if (p.BackBufferCount > 1) return report_unsupported(fn, "more than one back buffer", D3DERR_NOTAVAILABLE);
    if (p.BackBufferCount == 0) p.BackBufferCount = 1;
    if (p.MultiSampleType != D3DMULTISAMPLE_NONE)
        return report_unsupported(fn, "a multisampled back buffer", D3DERR_NOTAVAILABLE);
    if (p.SwapEffect < D3DSWAPEFFECT_DISCARD || p.SwapEffect > D3DSWAPEFFECT_COPY_VSYNC)
        return report_invalid_call(fn, "invalid SwapEffect");
    if (p.EnableAutoDepthStencil && !d3d_format_is_supported_depth_stencil(p.AutoDepthStencilFormat))
        return report_unsupported(fn, "this AutoDepthStencilFormat", D3DERR_INVALIDCALL);
    if (max_texture_size && (p.BackBufferWidth > max_texture_size || p.BackBufferHeight > max_texture_size))
        return report_invalid_call(fn, "back buffer larger than GL_MAX_TEXTURE_SIZE");
    // Before any GL object exists: the back buffer (and its depth-stencil) must fit.
    HRESULT hr = check_resource_bytes(
        fn, describe(p.BackBufferWidth, p.BackBufferHeight, p.BackBufferFormat, "back buffer").c_str(),
        d3d_surface_bytes(p.BackBufferFormat, p.BackBufferWidth, p.BackBufferHeight), D3DERR_OUTOFVIDEOMEMORY);
    if (FAILED(hr)) return hr;
    if (p.EnableAutoDepthStencil) {
        hr = check_resource_bytes(
            fn,
            describe(p.BackBufferWidth, p.BackBufferHeight, p.AutoDepthStencilFormat, "auto depth-stencil surface")
                .c_str(),
            d3d_surface_bytes(p.AutoDepthStencilFormat, p.BackBufferWidth, p.BackBufferHeight),
            D3DERR_OUTOFVIDEOMEMORY);
        if (FAILED(hr)) return hr;
    }
    *out = p;
    return D3D_OK;
}

HRESULT Device8::initialise(Direct3D8 *d3d, UINT adapter, D3DDEVTYPE type, HWND focus, DWORD flags,
                            const D3DPRESENT_PARAMETERS &pp, std::unique_ptr<GlBackend> backend)
{
    renderer_.reset(new GlRenderer(std::move(backend)));
    d3d_ = d3d;
    d3d_->AddRef();
    creation_ = {adapter, type, focus, flags};
    present_parameters_ = pp;
    init_draw_state();
    default_fbo_ = renderer_->create_framebuffer();
    if (!default_fbo_) {
        set_last_error("IDirect3D8::CreateDevice: GL objects for the back buffer could not be created");
        return D3DERR_OUTOFVIDEOMEMORY;
    }
    current_fbo_ = default_fbo_;
    return create_swap_chain("IDirect3D8::CreateDevice", pp);
}

HRESULT Device8::create_swap_chain(const char *fn, const D3DPRESENT_PARAMETERS &pp)
{
    const bool lockable = (pp.Flags & D3DPRESENTFLAG_LOCKABLE_BACKBUFFER) != 0;
    Surface8 *back_buffer =
        Surface8::create_implicit(this,
                                  surface_desc(pp.BackBufferWidth, pp.BackBufferHeight, pp.BackBufferFormat,
                                               D3DUSAGE_RENDERTARGET, D3DPOOL_DEFAULT),
                                  lockable);
    Surface8 *auto_depth_stencil = nullptr;
    if (pp.EnableAutoDepthStencil)
        auto_depth_stencil =
            Surface8::create_implicit(this,
                                      surface_desc(pp.BackBufferWidth, pp.BackBufferHeight, pp.AutoDepthStencilFormat,
                                                   D3DUSAGE_DEPTHSTENCIL, D3DPOOL_DEFAULT),
                                      false);
    GlPixelFormat f;
    gl_pixel_format_from_d3d(pp.BackBufferFormat, &f);
    const GLuint front_buffer = renderer_->create_texture(
        1, f.internal_format, static_cast<GLsizei>(pp.BackBufferWidth), static_cast<GLsizei>(pp.BackBufferHeight));
    if (!back_buffer || (pp.EnableAutoDepthStencil && !auto_depth_stencil) || !front_buffer) {
        if (back_buffer) back_buffer->destroy_owned();
        if (auto_depth_stencil) auto_depth_stencil->destroy_owned();
        renderer_->delete_texture(front_buffer);
        set_last_error(std::string(fn) + ": GL objects for the back buffer could not be created");
        return D3DERR_OUTOFVIDEOMEMORY;
    }
    // Unbind first: releasing the binding may destroy an orphaned app surface.
    bind_surfaces(nullptr, nullptr);
    if (back_buffer_) back_buffer_->destroy_owned();
    if (auto_depth_stencil_) auto_depth_stencil_->destroy_owned();
    renderer_->delete_texture(front_buffer_);
    back_buffer_ = back_buffer;
    auto_depth_stencil_ = auto_depth_stencil;
    front_buffer_ = front_buffer;

    const unsigned char black[4] = {0, 0, 0, 0};
    renderer_->clear_texture(front_buffer_, 0, GL_BGRA, GL_UNSIGNED_BYTE, black);
    renderer_->clear_texture(back_buffer_->gl_name(), 0, GL_BGRA, GL_UNSIGNED_BYTE, black);
    bind_surfaces(back_buffer_, auto_depth_stencil_);
    full_viewport();
    // Deterministic start: depth 1.0, stencil 0.
    if (auto_depth_stencil_) {
        GlPixelFormat df;
        gl_pixel_format_from_d3d(pp.AutoDepthStencilFormat, &df);
        Clear(0, nullptr, D3DCLEAR_ZBUFFER | (df.stencil ? D3DCLEAR_STENCIL : 0u), 0, 1.0f, 0);
    }
    return D3D_OK;
}

Device8::~Device8()
{
    if (renderer_) {
        make_current();
        // Binding references may be the last ones on app surfaces, textures
        // and buffers (their GL objects go while the context still exists);
        // so may the references state blocks hold.
        release_state_blocks();
        release_draw_state();
        bind_surfaces(nullptr, nullptr);
        if (back_buffer_) back_buffer_->destroy_owned();
        if (auto_depth_stencil_) auto_depth_stencil_->destroy_owned();
        renderer_->delete_framebuffer(default_fbo_);
        renderer_->delete_texture(front_buffer_);
        renderer_.reset(); // the draw path's own GL objects go with it
    }
    if (d3d_) d3d_->Release();
}

// ---------------------------------------------------------------- framebuffer plumbing

void Device8::bind_surfaces(Surface8 *render_target, Surface8 *depth_stencil)
{
    if (render_target) render_target->add_binding_ref();
    if (depth_stencil) depth_stencil->add_binding_ref();
    Surface8 *old_rt = state_.render_target, *old_ds = state_.depth_stencil;
    state_.render_target = render_target;
    state_.depth_stencil = depth_stencil;
    dirty_ |= dirty_framebuffer;
    // A texture bound to a stage may be (or stop being) the render target's.
    if (render_target != old_rt) dirty_ |= dirty_textures | dirty_ffp_key;
    // Releasing may destroy an orphaned surface: do it after the switch.
    if (old_rt) old_rt->release_binding_ref();
    if (old_ds) old_ds->release_binding_ref();
}

void Device8::full_viewport()
{
    state_.viewport = {0,
                       0,
                       state_.render_target ? state_.render_target->desc().Width : 0,
                       state_.render_target ? state_.render_target->desc().Height : 0,
                       0.0f,
                       1.0f};
    dirty_ |= dirty_viewport | dirty_viewport_uniforms;
}

void Device8::set_framebuffer_object(GLuint fbo)
{
    current_fbo_ = fbo ? fbo : default_fbo_;
    dirty_ |= dirty_framebuffer;
}

void Device8::delete_framebuffer_object(GLuint fbo)
{
    if (!fbo) return;
    make_current();
    renderer_->delete_framebuffer(fbo);
    if (current_fbo_ == fbo) set_framebuffer_object(default_fbo_);
}

// ---------------------------------------------------------------- simple queries

// An offscreen device is never lost (no display, no focus window to lose):
// always D3D_OK, never D3DERR_DEVICELOST / D3DERR_DEVICENOTRESET. Reset still
// works as D3D8's (new back-buffer size, states back to the creation defaults).
HRESULT STDMETHODCALLTYPE Device8::TestCooperativeLevel() { return D3D_OK; }

UINT STDMETHODCALLTYPE Device8::GetAvailableTextureMem()
{
    // No meaningful figure for a software/GL device: report 256 MiB, as many drivers cap it.
    return 256u * 1024u * 1024u;
}

HRESULT STDMETHODCALLTYPE Device8::ResourceManagerDiscardBytes(DWORD) { return D3D_OK; }

HRESULT STDMETHODCALLTYPE Device8::GetDirect3D(IDirect3D8 **ppD3D8)
{
    if (!ppD3D8) return report_invalid_call("IDirect3DDevice8::GetDirect3D", "NULL ppD3D8");
    d3d_->AddRef();
    *ppD3D8 = d3d_;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetDeviceCaps(D3DCAPS8 *pCaps)
{
    if (!pCaps) return report_invalid_call("IDirect3DDevice8::GetDeviceCaps", "NULL pCaps");
    Direct3D8::fill_caps(pCaps, static_cast<UINT>(renderer_->backend().max_texture_size()));
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetDisplayMode(D3DDISPLAYMODE *pMode)
{
    if (!pMode) return report_invalid_call("IDirect3DDevice8::GetDisplayMode", "NULL pMode");
    *pMode = Direct3D8::display_mode();
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetCreationParameters(D3DDEVICE_CREATION_PARAMETERS *pParameters)
{
    if (!pParameters) return report_invalid_call("IDirect3DDevice8::GetCreationParameters", "NULL pParameters");
    *pParameters = creation_;
    return D3D_OK;
}

// ---------------------------------------------------------------- Reset

HRESULT STDMETHODCALLTYPE Device8::Reset(D3DPRESENT_PARAMETERS *pPresentationParameters)
{
    static const char *const fn = "IDirect3DDevice8::Reset";
    if (!pPresentationParameters) return report_invalid_call(fn, "NULL pPresentationParameters");
    // CreateDevice's checks and error codes; nothing changes when they fail.
    D3DPRESENT_PARAMETERS p;
    const HRESULT checked = check_present_parameters(fn, *pPresentationParameters,
                                                     static_cast<UINT>(renderer_->backend().max_texture_size()), &p);
    if (FAILED(checked)) return checked;
    // D3D8: every D3DPOOL_DEFAULT resource must be released first (bindings
    // alone do not count: Reset drops them), and the implicit surfaces may
    // hold no application reference.
    size_t held = 0;
    const char *kind = nullptr;
    for (const auto &r : default_pool_)
        if (r.second.public_refs(r.first) > 0) {
            if (!held) kind = r.second.kind;
            ++held;
        }
    if (held) {
        const std::string why = std::to_string(held) + " D3DPOOL_DEFAULT resource(s) still alive (" + kind +
                                (held > 1 ? ", ..." : "") + "); release them before Reset";
        return report_invalid_call(fn, why.c_str());
    }
    if (back_buffer_->public_refcount() > 0)
        return report_invalid_call(fn, "the application still holds the back buffer (GetBackBuffer/GetRenderTarget)");
    if (auto_depth_stencil_ && auto_depth_stencil_->public_refcount() > 0)
        return report_invalid_call(fn, "the application still holds the auto depth-stencil (GetDepthStencilSurface)");

    make_current();
    // A recording in progress ends without a block (as Wine's d3d8 Reset);
    // state blocks survive.
    end_state_block_recording();
    // The old implicit surfaces die in create_swap_chain: nothing may still
    // point at them (FBO attachment caches compare serials, which are new).
    const D3DPRESENT_PARAMETERS previous = present_parameters_;
    present_parameters_ = p;
    reset_draw_state(); // ZENABLE's default follows the new EnableAutoDepthStencil
    set_framebuffer_object(default_fbo_);
    const HRESULT hr = create_swap_chain(fn, p);
    if (FAILED(hr)) {
        // The old swap chain is still in place; the states are the defaults.
        present_parameters_ = previous;
        reset_draw_state();
        return hr;
    }
    in_scene_ = false;            // the reset device is outside any scene, as after CreateDevice
    *pPresentationParameters = p; // written back like CreateDevice's (count 1, format)
    return D3D_OK;
}

// ---------------------------------------------------------------- present / back buffer

HRESULT STDMETHODCALLTYPE Device8::Present(CONST RECT *pSourceRect, CONST RECT *pDestRect, HWND hDestWindowOverride,
                                           CONST RGNDATA *pDirtyRegion)
{
    if (pSourceRect || pDestRect || hDestWindowOverride || pDirtyRegion)
        return report_unsupported("IDirect3DDevice8::Present", "presenting with rectangles, a window or a region");
    make_current();
    const D3DSURFACE_DESC &d = back_buffer_->desc();
    renderer_->copy_texture(back_buffer_->gl_name(), 0, 0, 0, front_buffer_, 0, 0, 0, static_cast<GLsizei>(d.Width),
                            static_cast<GLsizei>(d.Height));
    ++present_count_;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetBackBuffer(UINT BackBuffer, D3DBACKBUFFER_TYPE, IDirect3DSurface8 **ppBackBuffer)
{
    static const char *const fn = "IDirect3DDevice8::GetBackBuffer";
    if (!ppBackBuffer) return report_invalid_call(fn, "NULL ppBackBuffer");
    if (BackBuffer >= present_parameters_.BackBufferCount) {
        *ppBackBuffer = nullptr;
        return report_invalid_call(fn, "BackBuffer index out of range");
    }
    back_buffer_->AddRef();
    *ppBackBuffer = back_buffer_;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetFrontBuffer(IDirect3DSurface8 *pDestSurface)
{
    static const char *const fn = "IDirect3DDevice8::GetFrontBuffer";
    if (!pDestSurface) return report_invalid_call(fn, "NULL pDestSurface");
    Surface8 *dst = impl(pDestSurface);
    const D3DSURFACE_DESC &bb = back_buffer_->desc();
    // D3D8: the destination is an A8R8G8B8 system-memory surface of the display size
    // (here: the back buffer's size, there being no display).
    if (dst->desc().Format != D3DFMT_A8R8G8B8 || dst->storage() != Surface8::Storage::system_memory ||
        dst->desc().Width != bb.Width || dst->desc().Height != bb.Height)
        return report_invalid_call(fn, "pDestSurface must be an A8R8G8B8 image surface of the back buffer's size");
    if (dst->is_locked()) return report_invalid_call(fn, "pDestSurface is locked");
    make_current();
    std::vector<unsigned char> rows(static_cast<size_t>(dst->pitch()) * bb.Height);
    renderer_->texture_read_back(front_buffer_, 0, 0, 0, static_cast<GLsizei>(bb.Width),
                                 static_cast<GLsizei>(bb.Height), GL_BGRA, GL_UNSIGNED_BYTE, 0, rows.size(),
                                 rows.data());
    dst->write_pixels(0, 0, static_cast<LONG>(bb.Width), static_cast<LONG>(bb.Height), rows.data(), dst->pitch());
    return D3D_OK;
}

// ---------------------------------------------------------------- resource creation

HRESULT STDMETHODCALLTYPE Device8::CreateTexture(UINT Width, UINT Height, UINT Levels, DWORD Usage, D3DFORMAT Format,
                                                 D3DPOOL Pool, IDirect3DTexture8 **ppTexture)
{
    static const char *const fn = "IDirect3DDevice8::CreateTexture";
    if (!ppTexture) return report_invalid_call(fn, "NULL ppTexture");
    // D3D8: D3DFMT_UNKNOWN is refused before *ppTexture is written (it keeps its
    // value); the other refusals write NULL.
    if (Format == D3DFMT_UNKNOWN) return report_invalid_call(fn, "Format is D3DFMT_UNKNOWN");
    *ppTexture = nullptr;
    if (!Width || !Height) return report_invalid_call(fn, "zero Width or Height");
    if (Pool != D3DPOOL_DEFAULT && Pool != D3DPOOL_MANAGED && Pool != D3DPOOL_SYSTEMMEM)
        return report_invalid_call(fn, "invalid Pool");
    if (Usage & ~static_cast<DWORD>(D3DUSAGE_RENDERTARGET))
        return report_unsupported(fn, "a Usage other than 0 or D3DUSAGE_RENDERTARGET");
    if ((Usage & D3DUSAGE_RENDERTARGET) && Pool != D3DPOOL_DEFAULT)
        return report_invalid_call(fn, "D3DUSAGE_RENDERTARGET requires D3DPOOL_DEFAULT");
    if (!d3d_format_is_supported_color(Format))
        return report_unsupported(fn, "this texture format (supported: A8R8G8B8, X8R8G8B8, R5G6B5, A1R5G5B5)");
    const UINT max_size = static_cast<UINT>(renderer_->backend().max_texture_size());
    if (Width > max_size || Height > max_size) return report_invalid_call(fn, "size above MaxTextureWidth/Height");
    const UINT full = Texture8::full_chain_levels(Width, Height);
    if (Levels == 0) Levels = full;
    if (Levels > full) return report_invalid_call(fn, "more Levels than the full mip chain");
    const HRESULT sized = check_resource_bytes(fn, describe(Width, Height, Format, "texture").c_str(),
                                               d3d_texture_bytes(Format, Width, Height, Levels),
                                               Pool == D3DPOOL_SYSTEMMEM ? E_OUTOFMEMORY : D3DERR_OUTOFVIDEOMEMORY);
    if (FAILED(sized)) return sized;
    make_current();
    Texture8 *t = Texture8::create(this, Width, Height, Levels, Usage, Format, Pool);
    if (!t) return D3DERR_OUTOFVIDEOMEMORY;
    *ppTexture = t;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::CreateRenderTarget(UINT Width, UINT Height, D3DFORMAT Format,
                                                      D3DMULTISAMPLE_TYPE MultiSample, BOOL Lockable,
                                                      IDirect3DSurface8 **ppSurface)
{
    static const char *const fn = "IDirect3DDevice8::CreateRenderTarget";
    if (!ppSurface) return report_invalid_call(fn, "NULL ppSurface");
    // D3D8: D3DFMT_UNKNOWN is refused before *ppSurface is written (it keeps its
    // value); the other refusals write NULL (CreateImageSurface writes NULL for all).
    if (Format == D3DFMT_UNKNOWN) return report_invalid_call(fn, "Format is D3DFMT_UNKNOWN");
    *ppSurface = nullptr;
    if (!Width || !Height) return report_invalid_call(fn, "zero Width or Height");
    if (MultiSample != D3DMULTISAMPLE_NONE)
        return report_unsupported(fn, "multisampled render targets", D3DERR_NOTAVAILABLE);
    if (!d3d_format_is_supported_color(Format))
        return report_unsupported(fn, "this render-target format (supported: A8R8G8B8, X8R8G8B8, R5G6B5, A1R5G5B5)");
    const UINT max_size = static_cast<UINT>(renderer_->backend().max_texture_size());
    if (Width > max_size || Height > max_size) return report_invalid_call(fn, "size above GL_MAX_TEXTURE_SIZE");
    const HRESULT sized = check_resource_bytes(fn, describe(Width, Height, Format, "render target").c_str(),
                                               d3d_surface_bytes(Format, Width, Height), D3DERR_OUTOFVIDEOMEMORY);
    if (FAILED(sized)) return sized;
    make_current();
    Surface8 *s = Surface8::create_standalone(
        this, Surface8::Role::render_target,
        surface_desc(Width, Height, Format, D3DUSAGE_RENDERTARGET, D3DPOOL_DEFAULT), Lockable != FALSE);
    if (!s) return D3DERR_OUTOFVIDEOMEMORY;
    *ppSurface = s;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::CreateDepthStencilSurface(UINT Width, UINT Height, D3DFORMAT Format,
                                                             D3DMULTISAMPLE_TYPE MultiSample,
                                                             IDirect3DSurface8 **ppSurface)
{
    static const char *const fn = "IDirect3DDevice8::CreateDepthStencilSurface";
    if (!ppSurface) return report_invalid_call(fn, "NULL ppSurface");
    // D3D8: D3DFMT_UNKNOWN is refused before *ppSurface is written (it keeps its
    // value); the other refusals write NULL (CreateImageSurface writes NULL for all).
    if (Format == D3DFMT_UNKNOWN) return report_invalid_call(fn, "Format is D3DFMT_UNKNOWN");
    *ppSurface = nullptr;
    if (!Width || !Height) return report_invalid_call(fn, "zero Width or Height");
    if (MultiSample != D3DMULTISAMPLE_NONE)
        return report_unsupported(fn, "multisampled depth-stencil surfaces", D3DERR_NOTAVAILABLE);
    if (!d3d_format_is_supported_depth_stencil(Format))
        return report_unsupported(fn, "this depth-stencil format (supported: D16, D24S8, D24X8, D32F_LOCKABLE)");
    const UINT max_size = static_cast<UINT>(renderer_->backend().max_renderbuffer_size());
    if (Width > max_size || Height > max_size) return report_invalid_call(fn, "size above GL_MAX_RENDERBUFFER_SIZE");
    const HRESULT sized = check_resource_bytes(fn, describe(Width, Height, Format, "depth-stencil surface").c_str(),
                                               d3d_surface_bytes(Format, Width, Height), D3DERR_OUTOFVIDEOMEMORY);
    if (FAILED(sized)) return sized;
    make_current();
    Surface8 *s =
        Surface8::create_standalone(this, Surface8::Role::depth_stencil,
                                    surface_desc(Width, Height, Format, D3DUSAGE_DEPTHSTENCIL, D3DPOOL_DEFAULT), false);
    if (!s) return D3DERR_OUTOFVIDEOMEMORY;
    *ppSurface = s;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::CreateImageSurface(UINT Width, UINT Height, D3DFORMAT Format,
                                                      IDirect3DSurface8 **ppSurface)
{
    static const char *const fn = "IDirect3DDevice8::CreateImageSurface";
    if (!ppSurface) return report_invalid_call(fn, "NULL ppSurface");
    *ppSurface = nullptr;
    if (!Width || !Height) return report_invalid_call(fn, "zero Width or Height");
    if (!d3d_format_is_supported_color(Format))
        return report_unsupported(fn, "this image-surface format (supported: A8R8G8B8, X8R8G8B8, R5G6B5, A1R5G5B5)");
    // System memory: no GL limit, the DWORD and budget rules only.
    const HRESULT sized = check_resource_bytes(fn, describe(Width, Height, Format, "image surface").c_str(),
                                               d3d_surface_bytes(Format, Width, Height), E_OUTOFMEMORY);
    if (FAILED(sized)) return sized;
    Surface8 *s = Surface8::create_standalone(this, Surface8::Role::image,
                                              surface_desc(Width, Height, Format, 0, D3DPOOL_SYSTEMMEM), true);
    if (!s) return E_OUTOFMEMORY;
    *ppSurface = s;
    return D3D_OK;
}

// ---------------------------------------------------------------- copies

HRESULT STDMETHODCALLTYPE Device8::CopyRects(IDirect3DSurface8 *pSourceSurface, CONST RECT *pSourceRectsArray,
                                             UINT cRects, IDirect3DSurface8 *pDestinationSurface,
                                             CONST POINT *pDestPointsArray)
{
    static const char *const fn = "IDirect3DDevice8::CopyRects";
    if (!pSourceSurface || !pDestinationSurface) return report_invalid_call(fn, "NULL surface");
    Surface8 *src = impl(pSourceSurface), *dst = impl(pDestinationSurface);
    if (src->device() != this || dst->device() != this)
        return report_invalid_call(fn, "a surface belongs to another device");
    if (src == dst) return report_invalid_call(fn, "source and destination are the same surface");
    if (src->desc().Format != dst->desc().Format)
        return report_invalid_call(fn, "source and destination formats differ (CopyRects does not convert)");
    if (src->is_depth_stencil() || dst->is_depth_stencil())
        return report_invalid_call(fn, "depth-stencil surfaces cannot be copied");
    if (src->is_locked() || dst->is_locked()) return report_invalid_call(fn, "a surface is locked");
    const LONG sw = static_cast<LONG>(src->desc().Width), sh = static_cast<LONG>(src->desc().Height);
    const LONG dw = static_cast<LONG>(dst->desc().Width), dh = static_cast<LONG>(dst->desc().Height);
    std::vector<RECT> rects;
    std::vector<POINT> points;
    if (cRects == 0 || !pSourceRectsArray) {
        // D3D8: no rectangles copies the whole source to (0, 0).
        rects.push_back({0, 0, sw, sh});
        points.push_back({0, 0});
    } else {
        for (UINT i = 0; i < cRects; ++i) {
            rects.push_back(pSourceRectsArray[i]);
            points.push_back(pDestPointsArray ? pDestPointsArray[i]
                                              : POINT{pSourceRectsArray[i].left, pSourceRectsArray[i].top});
        }
    }
    for (size_t i = 0; i < rects.size(); ++i) {
        const RECT &r = rects[i];
        const POINT &p = points[i];
        if (r.left < 0 || r.top < 0 || r.left >= r.right || r.top >= r.bottom || r.right > sw || r.bottom > sh)
            return report_invalid_call(fn, "a source rectangle is empty or outside the source surface");
        // 64-bit: POINT {0x7FFFFFFF, ...} + width overflowed LONG and passed.
        if (p.x < 0 || p.y < 0 || int64_t(p.x) + (int64_t(r.right) - r.left) > dw ||
            int64_t(p.y) + (int64_t(r.bottom) - r.top) > dh)
            return report_invalid_call(fn, "a destination rectangle is outside the destination surface");
    }
    for (size_t i = 0; i < rects.size(); ++i) Surface8::copy_rect(*src, rects[i], *dst, points[i]);
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::UpdateTexture(IDirect3DBaseTexture8 *pSourceTexture,
                                                 IDirect3DBaseTexture8 *pDestinationTexture)
{
    static const char *const fn = "IDirect3DDevice8::UpdateTexture";
    if (!pSourceTexture || !pDestinationTexture) return report_invalid_call(fn, "NULL texture");
    if (pSourceTexture->GetType() != D3DRTYPE_TEXTURE || pDestinationTexture->GetType() != D3DRTYPE_TEXTURE)
        return report_unsupported(fn, "cube and volume textures");
    Texture8 *src = static_cast<Texture8 *>(pSourceTexture), *dst = static_cast<Texture8 *>(pDestinationTexture);
    if (src->device() != this || dst->device() != this)
        return report_invalid_call(fn, "a texture belongs to another device");
    // D3D8: system memory to default pool, same format, same top-level size,
    // the source having at least as many levels; levels copied one to one.
    if (src->pool() != D3DPOOL_SYSTEMMEM || dst->pool() != D3DPOOL_DEFAULT)
        return report_invalid_call(fn, "the source must be D3DPOOL_SYSTEMMEM and the destination D3DPOOL_DEFAULT");
    if (src->format() != dst->format()) return report_invalid_call(fn, "the formats differ");
    const D3DSURFACE_DESC &s0 = src->level(0)->desc(), &d0 = dst->level(0)->desc();
    if (s0.Width != d0.Width || s0.Height != d0.Height) return report_invalid_call(fn, "the sizes differ");
    if (src->GetLevelCount() < dst->GetLevelCount())
        return report_invalid_call(fn, "the source has fewer levels than the destination");
    for (DWORD i = 0; i < dst->GetLevelCount(); ++i) {
        Surface8 *from = src->level(i), *to = dst->level(i);
        if (from->is_locked() || to->is_locked()) return report_invalid_call(fn, "a level is locked");
        const RECT r = {0, 0, static_cast<LONG>(from->desc().Width), static_cast<LONG>(from->desc().Height)};
        Surface8::copy_rect(*from, r, *to, POINT{0, 0});
    }
    return D3D_OK;
}

// ---------------------------------------------------------------- render targets

HRESULT STDMETHODCALLTYPE Device8::SetRenderTarget(IDirect3DSurface8 *pRenderTarget, IDirect3DSurface8 *pNewZStencil)
{
    static const char *const fn = "IDirect3DDevice8::SetRenderTarget";
    // D3D8: a NULL render target keeps the current one; a NULL depth-stencil unbinds it.
    Surface8 *rt = pRenderTarget ? impl(pRenderTarget) : state_.render_target;
    Surface8 *ds = pNewZStencil ? impl(pNewZStencil) : nullptr;
    // D3D8: a surface of another device is refused (it would bind another GL
    // context's objects); nothing changes.
    if (rt->device() != this) return report_invalid_call(fn, "pRenderTarget belongs to another device");
    if (ds && ds->device() != this) return report_invalid_call(fn, "pNewZStencil belongs to another device");
    if (!rt->is_render_target())
        return report_invalid_call(fn, "pRenderTarget was not created with D3DUSAGE_RENDERTARGET");
    if (ds && !ds->is_depth_stencil())
        return report_invalid_call(fn, "pNewZStencil was not created with D3DUSAGE_DEPTHSTENCIL");
    if (ds && (ds->desc().Width < rt->desc().Width || ds->desc().Height < rt->desc().Height))
        return report_invalid_call(fn, "the depth-stencil surface is smaller than the render target");
    bind_surfaces(rt, ds);
    // D3D8: every call with a render target (the current one too) resets the
    // viewport to the whole target (Wine's d3d8 test_set_rt_vp_scissor).
    if (pRenderTarget) full_viewport();
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetRenderTarget(IDirect3DSurface8 **ppRenderTarget)
{
    if (!ppRenderTarget) return report_invalid_call("IDirect3DDevice8::GetRenderTarget", "NULL ppRenderTarget");
    state_.render_target->AddRef();
    *ppRenderTarget = state_.render_target;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetDepthStencilSurface(IDirect3DSurface8 **ppZStencilSurface)
{
    if (!ppZStencilSurface)
        return report_invalid_call("IDirect3DDevice8::GetDepthStencilSurface", "NULL ppZStencilSurface");
    // D3D8: no depth-stencil bound -> D3DERR_NOTFOUND and NULL.
    *ppZStencilSurface = state_.depth_stencil;
    if (!state_.depth_stencil) return D3DERR_NOTFOUND;
    state_.depth_stencil->AddRef();
    return D3D_OK;
}

// ---------------------------------------------------------------- scenes, Clear, viewport

HRESULT STDMETHODCALLTYPE Device8::BeginScene()
{
    if (in_scene_) return report_invalid_call("IDirect3DDevice8::BeginScene", "BeginScene inside a scene");
    in_scene_ = true;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::EndScene()
{
    if (!in_scene_) return report_invalid_call("IDirect3DDevice8::EndScene", "EndScene without BeginScene");
    in_scene_ = false;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::Clear(DWORD Count, CONST D3DRECT *pRects, DWORD Flags, D3DCOLOR Color, float Z,
                                         DWORD Stencil)
{
    static const char *const fn = "IDirect3DDevice8::Clear";
    if (Flags & ~static_cast<DWORD>(D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL))
        return report_invalid_call(fn, "unknown Flags");
    Surface8 *ds = state_.depth_stencil;
    GlPixelFormat df = {};
    if (ds) gl_pixel_format_from_d3d(ds->desc().Format, &df);
    if ((Flags & (D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL)) && !ds)
        return report_invalid_call(fn, "D3DCLEAR_ZBUFFER/STENCIL without a depth-stencil surface");
    if ((Flags & D3DCLEAR_STENCIL) && !df.stencil)
        return report_invalid_call(fn, "D3DCLEAR_STENCIL on a depth format without stencil");
    // The depth buffer's range is [0, 1]; NaN would reach GL (and clamp to 0).
    if ((Flags & D3DCLEAR_ZBUFFER) && !(Z >= 0.0f && Z <= 1.0f))
        return report_invalid_call(fn, "Z outside [0, 1] (or NaN) with D3DCLEAR_ZBUFFER");
    if (Flags == 0) return D3D_OK;

    // D3D8: the cleared area is each rectangle intersected with the viewport
    // (an inverted rectangle clears nothing); NULL pRects clears the viewport
    // whatever Count says; Count 0 with rectangles clears nothing (D3D_OK).
    if (Count == 0 && pRects) return D3D_OK;
    const D3DVIEWPORT8 &vp = state_.viewport;
    const D3DRECT vr = {static_cast<LONG>(vp.X), static_cast<LONG>(vp.Y), static_cast<LONG>(vp.X + vp.Width),
                        static_cast<LONG>(vp.Y + vp.Height)};
    std::vector<D3DRECT> rects;
    if (!pRects) {
        rects.push_back(vr);
    } else {
        for (DWORD i = 0; i < Count; ++i) {
            D3DRECT r = {std::max(pRects[i].x1, vr.x1), std::max(pRects[i].y1, vr.y1), std::min(pRects[i].x2, vr.x2),
                         std::min(pRects[i].y2, vr.y2)};
            if (r.x1 < r.x2 && r.y1 < r.y2) rects.push_back(r);
        }
    }
    bind_render_targets();
    GlClearValues c;
    c.color = (Flags & D3DCLEAR_TARGET) != 0;
    c.depth = (Flags & D3DCLEAR_ZBUFFER) != 0;
    c.stencil = (Flags & D3DCLEAR_STENCIL) != 0;
    gl_rgba_from_d3d_color(Color, c.rgba);
    c.depth_value = Z;
    c.stencil_value = static_cast<GLint>(Stencil & 0xff);
    std::vector<GlRect> regions;
    regions.reserve(rects.size());
    for (const D3DRECT &r : rects) regions.push_back(gl_scissor_from_d3d_rect(r));
    renderer_->clear(current_fbo_, regions.data(), regions.size(), c);
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::SetViewport(CONST D3DVIEWPORT8 *pViewport)
{
    static const char *const fn = "IDirect3DDevice8::SetViewport";
    if (!pViewport) return report_invalid_call(fn, "NULL pViewport");
    const D3DSURFACE_DESC &d = state_.render_target->desc();
    if (static_cast<uint64_t>(pViewport->X) + pViewport->Width > d.Width ||
        static_cast<uint64_t>(pViewport->Y) + pViewport->Height > d.Height)
        return report_invalid_call(fn, "the viewport is outside the render target");
    // D3D8 documents the depth range as 0 <= MinZ <= MaxZ <= 1; GL would take
    // NaN, values outside [0, 1] (clamped) and an inverted range silently.
    const float z0 = pViewport->MinZ, z1 = pViewport->MaxZ;
    if (!(z0 >= 0.0f && z0 <= 1.0f && z1 >= 0.0f && z1 <= 1.0f))
        return report_invalid_call(fn, "MinZ and MaxZ must lie in [0, 1] (NaN is neither)");
    if (z0 > z1) return report_invalid_call(fn, "MinZ > MaxZ");
    if (recording_) {
        recording_->contained_viewport = true;
        recording_->viewport = *pViewport;
        return D3D_OK;
    }
    state_.viewport = *pViewport;
    dirty_ |= dirty_viewport | dirty_viewport_uniforms;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetViewport(D3DVIEWPORT8 *pViewport)
{
    if (!pViewport) return report_invalid_call("IDirect3DDevice8::GetViewport", "NULL pViewport");
    *pViewport = state_.viewport;
    return D3D_OK;
}

} // namespace d3dx_compat

// ---------------------------------------------------------------- headless.h device queries

extern "C" UINT WINAPI D3DXCompatGetPresentCount(IDirect3DDevice8 *device)
{
    return device ? static_cast<d3dx_compat::Device8 *>(device)->present_count() : 0;
}

extern "C" const char *WINAPI D3DXCompatGetRendererString(IDirect3DDevice8 *device)
{
    return device ? static_cast<d3dx_compat::Device8 *>(device)->backend().renderer().c_str() : "";
}

extern "C" const char *WINAPI D3DXCompatGetVersionString(IDirect3DDevice8 *device)
{
    return device ? static_cast<d3dx_compat::Device8 *>(device)->backend().version().c_str() : "";
}
