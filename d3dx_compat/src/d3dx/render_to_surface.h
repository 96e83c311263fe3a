// Implements ID3DXRenderToSurface (D3DX8) over one GL framebuffer object per
// object. Behaviour follows D3DX8's contract (docs/coverage.md, "ID3DXRenderToSurface"):
// BeginScene checks in native order, saves render target / depth-stencil /
// viewport, binds the surface (or a temporary render target copied into a
// non-render-target surface at EndScene) with its own depth buffer or none,
// and EndScene restores everything, GL bindings included.
// Extension (headless.h): with multisampling on, the scene renders into
// multisampled colour/depth renderbuffers attached to the same FBO over the
// surfaces the device bound there, and EndScene resolves the colour into the
// target (GlRenderer::resolve_multisample), and the FBO gets the device's
// surfaces back at the next scene. Every GL operation goes through the
// device's renderer.
#pragma once

#include <GL/glcorearb.h>

#include "backend/gl_renderer.h"
#include "d3dx8core.h"
#include "device/com_object.h"

namespace d3dx_compat {

class Device8;
class Surface8;

class RenderToSurface final : public ComObject<ID3DXRenderToSurface> {
public:
    static HRESULT create(IDirect3DDevice8 *device, const D3DXRTS_DESC &desc, ID3DXRenderToSurface **out);

    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice8 **ppDevice) override;
    HRESULT STDMETHODCALLTYPE GetDesc(D3DXRTS_DESC *pDesc) override;
    HRESULT STDMETHODCALLTYPE BeginScene(IDirect3DSurface8 *pSurface, CONST D3DVIEWPORT8 *pViewport) override;
    HRESULT STDMETHODCALLTYPE EndScene() override;
    HRESULT STDMETHODCALLTYPE OnLostDevice() override;
    HRESULT STDMETHODCALLTYPE OnResetDevice() override;

    // headless.h extension: regenerate the mip chain at EndScene (off by default).
    void set_auto_gen_mips(bool enable) { auto_gen_mips_ = enable; }
    // headless.h extension: D3DMULTISAMPLE_NONE or 2..16 samples (checked against GL).
    HRESULT set_multisample(D3DMULTISAMPLE_TYPE type);
    D3DMULTISAMPLE_TYPE multisample() const { return samples_; }
    GLuint framebuffer_object() const { return fbo_; }

protected:
    bool implements(REFIID riid) const override { return riid == IID_ID3DXRenderToSurface; }

private:
    RenderToSurface(Device8 *device, const D3DXRTS_DESC &desc);
    ~RenderToSurface() override;

    // The named steps of a scene (Wine's render.c does the same).
    void capture_device_state();
    void restore_device_state();
    void release_scene_objects();
    void release_framebuffer();
    // The multisampled renderbuffers of samples_ (desc_'s size and formats),
    // checked complete and cleared; NOTAVAILABLE with a message if GL cannot.
    HRESULT allocate_multisample(const char *fn);
    void release_multisample();
    void attach_multisample();
    void resolve_multisample();

    Device8 *device_;
    D3DXRTS_DESC desc_;
    GLuint fbo_ = 0;
    bool in_scene_ = false;
    bool auto_gen_mips_ = false;
    D3DMULTISAMPLE_TYPE samples_ = D3DMULTISAMPLE_NONE;
    GlMultisampleTarget msaa_; // renderbuffers while samples_ != NONE

    // Open scene only:
    Surface8 *surface_ = nullptr;              // AddRef'd destination
    IDirect3DSurface8 *temp_target_ = nullptr; // when the destination is not a render target
    IDirect3DSurface8 *depth_stencil_ = nullptr;
    IDirect3DSurface8 *saved_render_target_ = nullptr;
    IDirect3DSurface8 *saved_depth_stencil_ = nullptr;
    D3DVIEWPORT8 saved_viewport_ = {};
    GLuint saved_fbo_ = 0;
    bool msaa_scene_ = false;            // fbo_ holds the multisampled renderbuffers
    Surface8 *resolve_target_ = nullptr; // surface_ or temp_target_ (not a reference of its own)
    D3DVIEWPORT8 scene_viewport_ = {};   // the region resolved
};

} // namespace d3dx_compat
