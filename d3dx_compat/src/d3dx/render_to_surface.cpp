#include "d3dx/render_to_surface.h"

#include "device/device8.h"
#include "device/diagnostics.h"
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
    device_->Release();
}

void RenderToSurface::release_framebuffer()
{
    if (!fbo_) return;
    device_->make_current();
    device_->forget_framebuffer_object(fbo_);
    device_->backend().delete_object(GlObjectKind::framebuffer, fbo_);
    fbo_ = 0;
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
    device_->prepare_draw();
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
        fbo_ = device_->backend().create_framebuffer();
        if (!fbo_) hr = D3DERR_OUTOFVIDEOMEMORY;
    }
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
    device_->prepare_draw(); // attach the surfaces to this object's FBO now
    in_scene_ = true;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE RenderToSurface::EndScene()
{
    if (!in_scene_) return report_invalid_call("ID3DXRenderToSurface::EndScene", "no scene is open");
    const HRESULT hr = device_->EndScene();
    if (temp_target_) device_->CopyRects(temp_target_, nullptr, 0, surface_, nullptr);
    // D3DX8 leaves lower mip levels stale; the opt-in extension regenerates them.
    if (auto_gen_mips_ && surface_->container() && surface_->gl_level() == 0) surface_->container()->generate_mips();
    restore_device_state();
    release_scene_objects();
    in_scene_ = false;
    return hr;
}

HRESULT STDMETHODCALLTYPE RenderToSurface::OnLostDevice()
{
    // Closes an open scene (restoring the device) and frees the GL framebuffer.
    if (in_scene_) EndScene();
    release_framebuffer();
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
