#include "d3dx/render_to_surface.h"

#include <string>
#include <vector>

#include "bridge/gl_bridge.h"
#include "device/device8.h"
#include "device/diagnostics.h"
#include "device/resource_limits.h"
#include "device/surface8.h"
#include "device/texture8.h"
#include "headless.h"

namespace d3dx_compat {

HRESULT RenderToSurface::create(IDirect3DDevice8 *device, const D3DXRTS_DESC &desc, ID3DXRenderToSurface **out)
{
    // D3DX8 validates nothing but the pointers; the description is kept as given.
    RenderToSurface *rts = new RenderToSurface(static_cast<Device8 *>(device), desc);
    *out = rts;
    return D3D_OK;
}

RenderToSurface::RenderToSurface(Device8 *device, const D3DXRTS_DESC &desc) : device_(device), desc_(desc)
{
    device_->AddRef();
}

RenderToSurface::~RenderToSurface()
{
    // D3DX8: releasing with a scene open does not restore the device state;
    // it only drops the references the scene held.
    release_scene_objects();
    release_framebuffer();
    release_multisample();
    device_->Release();
}

void RenderToSurface::release_framebuffer()
{
    if (!fbo_) return;
    device_->delete_framebuffer_object(fbo_);
    fbo_ = 0;
}

void RenderToSurface::release_multisample()
{
    if (!msaa_.color && !msaa_.depth && !msaa_.resolve_fbo) return;
    device_->make_current();
    device_->renderer().delete_multisample(&msaa_);
}

namespace {

std::string join(const std::vector<GLint> &v)
{
    std::string s;
    for (GLint c : v) s += (s.empty() ? "" : ", ") + std::to_string(c);
    return s.empty() ? "none" : s;
}

} // namespace

HRESULT RenderToSurface::set_multisample(D3DMULTISAMPLE_TYPE type)
{
    static const char *const fn = "D3DXCompatRenderToSurfaceMultiSample";
    const unsigned n = static_cast<unsigned>(type);
    if (n == 1 || n > 16)
        return report_invalid_call(fn,
                                   ("MultiSampleType " + std::to_string(n) + " is not a D3DMULTISAMPLE_TYPE").c_str());
    if (in_scene_) return report_invalid_call(fn, "called between BeginScene and EndScene");
    if (type == samples_ && (n == 0 || msaa_.color)) return D3D_OK;
    if (n == 0) {
        release_multisample();
        samples_ = D3DMULTISAMPLE_NONE;
        return D3D_OK;
    }
    // A refused count leaves the setting as it was.
    GlPixelFormat color = {}, depth = {};
    if (!gl_pixel_format_from_d3d(desc_.Format, &color) || color.depth)
        return report_invalid_call(fn, "the description's Format is not a supported colour format");
    if (desc_.DepthStencil && (!gl_pixel_format_from_d3d(desc_.DepthStencilFormat, &depth) || !depth.depth))
        return report_invalid_call(fn, "the description's DepthStencilFormat is not a supported depth format");
    if (desc_.Width == 0 || desc_.Height == 0) return report_invalid_call(fn, "the description's size is zero");
    // The device's size rules, per multisampled renderbuffer, before GL allocates.
    const UINT max_size = static_cast<UINT>(device_->backend().max_renderbuffer_size());
    if (desc_.Width > max_size || desc_.Height > max_size)
        return report_invalid_call(fn, "the description's size is above GL_MAX_RENDERBUFFER_SIZE");
    for (D3DFORMAT f : {desc_.Format, desc_.DepthStencil ? desc_.DepthStencilFormat : D3DFMT_UNKNOWN}) {
        if (f == D3DFMT_UNKNOWN) continue;
        const uint64_t bytes = d3d_surface_bytes(f, desc_.Width, desc_.Height);
        const HRESULT sized =
            check_resource_bytes(fn, ("a " + std::to_string(n) + "-sample renderbuffer").c_str(),
                                 bytes > UINT64_MAX / n ? UINT64_MAX : bytes * n, D3DERR_OUTOFVIDEOMEMORY);
        if (FAILED(sized)) return sized;
    }
    device_->make_current();
    GlRenderer &r = device_->renderer();
    const GLint max_samples = r.max_samples();
    const std::string count = std::to_string(n) + " samples";
    if (static_cast<GLint>(n) > max_samples)
        return report_invalid_call(fn, (count + " exceed GL_MAX_SAMPLES (" + std::to_string(max_samples) + ")").c_str(),
                                   D3DERR_NOTAVAILABLE);
    // Exactly n samples, as D3D: GL would silently round an unlisted count up.
    const GLenum formats[2] = {color.internal_format, desc_.DepthStencil ? depth.internal_format : GLenum(0)};
    for (GLenum f : formats) {
        if (!f) continue;
        const std::vector<GLint> counts = r.renderbuffer_sample_counts(f);
        bool listed = false;
        for (GLint c : counts) listed = listed || c == static_cast<GLint>(n);
        if (!listed)
            return report_invalid_call(fn,
                                       (count + " are not offered by GL for the " +
                                        (f == color.internal_format ? "colour" : "depth") + " format (it offers " +
                                        join(counts) + ")")
                                           .c_str(),
                                       D3DERR_NOTAVAILABLE);
    }
    release_multisample();
    samples_ = type;
    const HRESULT hr = allocate_multisample(fn);
    if (FAILED(hr)) samples_ = D3DMULTISAMPLE_NONE;
    return hr;
}

HRESULT RenderToSurface::allocate_multisample(const char *fn)
{
    device_->make_current();
    GlPixelFormat color, depth = {};
    gl_pixel_format_from_d3d(desc_.Format, &color);
    if (desc_.DepthStencil) gl_pixel_format_from_d3d(desc_.DepthStencilFormat, &depth);
    const GLsizei n = static_cast<GLsizei>(samples_);
    std::string why;
    if (device_->renderer().create_multisample(
            n, color.internal_format, desc_.DepthStencil ? depth.internal_format : GLenum(0), depth.stencil,
            static_cast<GLsizei>(desc_.Width), static_cast<GLsizei>(desc_.Height), &msaa_, &why))
        return D3D_OK;
    return report_invalid_call(fn, (std::to_string(n) + " samples: " + why).c_str(), D3DERR_NOTAVAILABLE);
}

void RenderToSurface::attach_multisample()
{
    // Over what bind_render_targets() attached to fbo_ for the device's
    // surfaces: draws in the scene render into the multisampled buffers.
    device_->renderer().attach_multisample(fbo_, msaa_);
    msaa_scene_ = true;
}

void RenderToSurface::resolve_multisample()
{
    device_->make_current();
    // The region BeginScene opened (the whole surface without a viewport):
    // pixels outside it keep the surface's content.
    const D3DVIEWPORT8 &v = scene_viewport_;
    const GlRect region = {static_cast<GLint>(v.X), static_cast<GLint>(v.Y), static_cast<GLsizei>(v.Width),
                           static_cast<GLsizei>(v.Height)};
    GlRenderer &r = device_->renderer();
    r.resolve_multisample(fbo_, msaa_, resolve_target_->gl_name(), resolve_target_->gl_level(), region);
    r.detach_multisample(fbo_);
}

void RenderToSurface::release_scene_objects()
{
    auto drop = [](IDirect3DSurface8 *&s) {
        if (s) s->Release();
        s = nullptr;
    };
    drop(saved_render_target_);
    drop(saved_depth_stencil_);
    drop(temp_target_);
    drop(depth_stencil_);
    if (surface_) surface_->Release();
    surface_ = nullptr;
}

HRESULT STDMETHODCALLTYPE RenderToSurface::GetDevice(IDirect3DDevice8 **ppDevice)
{
    if (!ppDevice) return report_invalid_call("ID3DXRenderToSurface::GetDevice", "NULL ppDevice");
    device_->AddRef();
    *ppDevice = device_;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE RenderToSurface::GetDesc(D3DXRTS_DESC *pDesc)
{
    if (!pDesc) return report_invalid_call("ID3DXRenderToSurface::GetDesc", "NULL pDesc");
    *pDesc = desc_;
    return D3D_OK;
}

void RenderToSurface::capture_device_state()
{
    device_->GetRenderTarget(&saved_render_target_);
    if (FAILED(device_->GetDepthStencilSurface(&saved_depth_stencil_))) saved_depth_stencil_ = nullptr;
    device_->GetViewport(&saved_viewport_);
    saved_fbo_ = device_->framebuffer_object();
}

void RenderToSurface::restore_device_state()
{
    device_->set_framebuffer_object(saved_fbo_);
    device_->SetRenderTarget(saved_render_target_, saved_depth_stencil_);
    device_->SetViewport(&saved_viewport_);
    // Put the GL bindings back now, not at the next draw.
    device_->bind_render_targets();
}

HRESULT STDMETHODCALLTYPE RenderToSurface::BeginScene(IDirect3DSurface8 *pSurface, CONST D3DVIEWPORT8 *pViewport)
{
    static const char *const fn = "ID3DXRenderToSurface::BeginScene";
    // Checks in D3DX8's order.
    if (!pSurface) return report_invalid_call(fn, "NULL pSurface");
    if (in_scene_) return report_invalid_call(fn, "a scene is already open");
    Surface8 *surface = static_cast<Surface8 *>(pSurface);
    const D3DSURFACE_DESC &d = surface->desc();
    if (d.Format != desc_.Format || d.Width != desc_.Width || d.Height != desc_.Height)
        return report_invalid_call(fn, "the surface's format or size differs from the description");
    if (pViewport && (static_cast<uint64_t>(pViewport->X) + pViewport->Width > d.Width ||
                      static_cast<uint64_t>(pViewport->Y) + pViewport->Height > d.Height))
        return report_invalid_call(fn, "the viewport is outside the surface");
    const bool full = !pViewport || (pViewport->X == 0 && pViewport->Y == 0 && pViewport->Width == d.Width &&
                                     pViewport->Height == d.Height);
    if (!full && !surface->is_render_target())
        return report_invalid_call(fn, "a partial viewport on a surface that is not a render target");

    capture_device_state();
    surface->AddRef();
    surface_ = surface;
    HRESULT hr = D3D_OK;
    IDirect3DSurface8 *target = surface;
    if (!surface->is_render_target()) {
        hr = device_->CreateRenderTarget(d.Width, d.Height, d.Format, D3DMULTISAMPLE_NONE, FALSE, &temp_target_);
        target = temp_target_;
    }
    if (SUCCEEDED(hr) && desc_.DepthStencil)
        hr = device_->CreateDepthStencilSurface(d.Width, d.Height, desc_.DepthStencilFormat, D3DMULTISAMPLE_NONE,
                                                &depth_stencil_);
    if (SUCCEEDED(hr) && !fbo_) {
        device_->make_current();
        fbo_ = device_->renderer().create_framebuffer();
        if (!fbo_) hr = D3DERR_OUTOFVIDEOMEMORY;
    }
    // After OnLostDevice the multisampled buffers are made again.
    if (SUCCEEDED(hr) && samples_ != D3DMULTISAMPLE_NONE && !msaa_.color) hr = allocate_multisample(fn);
    if (SUCCEEDED(hr)) {
        // Attachments are rebound on this object's FBO per scene.
        device_->set_framebuffer_object(fbo_);
        hr = device_->SetRenderTarget(target, depth_stencil_); // NULL depth: none bound
    }
    if (SUCCEEDED(hr) && pViewport) hr = device_->SetViewport(pViewport);
    if (SUCCEEDED(hr)) hr = device_->BeginScene();
    if (FAILED(hr)) {
        restore_device_state();
        release_scene_objects();
        return hr;
    }
    device_->bind_render_targets(); // attach the surfaces to this object's FBO now
    if (samples_ != D3DMULTISAMPLE_NONE) {
        resolve_target_ = static_cast<Surface8 *>(target);
        scene_viewport_ = pViewport ? *pViewport : D3DVIEWPORT8{0, 0, d.Width, d.Height, 0.0f, 1.0f};
        attach_multisample();
    }
    in_scene_ = true;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE RenderToSurface::EndScene()
{
    if (!in_scene_) return report_invalid_call("ID3DXRenderToSurface::EndScene", "no scene is open");
    const HRESULT hr = device_->EndScene();
    if (msaa_scene_) resolve_multisample();
    if (temp_target_) device_->CopyRects(temp_target_, nullptr, 0, surface_, nullptr);
    // D3DX8 leaves lower mip levels stale; the opt-in extension regenerates them.
    if (auto_gen_mips_ && surface_->container() && surface_->gl_level() == 0) surface_->container()->generate_mips();
    restore_device_state();
    msaa_scene_ = false;
    resolve_target_ = nullptr;
    release_scene_objects();
    in_scene_ = false;
    return hr;
}

HRESULT STDMETHODCALLTYPE RenderToSurface::OnLostDevice()
{
    // Closes an open scene (restoring the device) and frees the GL framebuffer.
    if (in_scene_) EndScene();
    release_framebuffer();
    release_multisample(); // made again by the next BeginScene (the setting stays)
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE RenderToSurface::OnResetDevice()
{
    // The framebuffer object is recreated by the next BeginScene.
    return D3D_OK;
}

} // namespace d3dx_compat

extern "C" HRESULT WINAPI D3DXCreateRenderToSurface(IDirect3DDevice8 *pDevice, UINT Width, UINT Height,
                                                    D3DFORMAT Format, BOOL DepthStencil, D3DFORMAT DepthStencilFormat,
                                                    ID3DXRenderToSurface **ppRenderToSurface)
{
    if (!pDevice || !ppRenderToSurface)
        return d3dx_compat::report_invalid_call("D3DXCreateRenderToSurface", "NULL pDevice or ppRenderToSurface");
    const D3DXRTS_DESC desc = {Width, Height, Format, DepthStencil, DepthStencilFormat};
    return d3dx_compat::RenderToSurface::create(pDevice, desc, ppRenderToSurface);
}

extern "C" HRESULT WINAPI D3DXCompatRenderToSurfaceAutoGenMips(ID3DXRenderToSurface *rts, BOOL enable)
{
    if (!rts)
        return d3dx_compat::report_invalid_call("D3DXCompatRenderToSurfaceAutoGenMips", "NULL ID3DXRenderToSurface");
    static_cast<d3dx_compat::RenderToSurface *>(rts)->set_auto_gen_mips(enable != FALSE);
    return D3D_OK;
}

extern "C" HRESULT WINAPI D3DXCompatRenderToSurfaceMultiSample(ID3DXRenderToSurface *rts, D3DMULTISAMPLE_TYPE type)
{
    if (!rts)
        return d3dx_compat::report_invalid_call("D3DXCompatRenderToSurfaceMultiSample", "NULL ID3DXRenderToSurface");
    return static_cast<d3dx_compat::RenderToSurface *>(rts)->set_multisample(type);
}
