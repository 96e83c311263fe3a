// Implements IDirect3DDevice8: an offscreen device over one headless GL 4.5
// core context. The back buffer and auto depth-stencil live in FBO
// attachments; Present counts frames (and copies to a front buffer for
// GetFrontBuffer).
//
// The device keeps the D3D8 state verbatim (DeviceState, DrawState) and marks
// what changed in dirty_ (one bit per group of state, each consumed in one
// place). It never calls GL: bind_render_targets() and flush_draw_state()
// translate the dirty groups through the bridge into the plain structs of
// backend/gl_renderer.h, and the renderer sends them. Methods outside the
// subset are in device8_unsupported.cpp and go through report_unsupported().
#pragma once

#include <GL/glcorearb.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "backend/ffp_key.h"
#include "backend/gl_renderer.h"
#include "device/com_object.h"
#include "device/state_block.h"

namespace d3dx_compat {

class Direct3D8;
class Surface8;
class Texture8;
class VertexBuffer8;
class IndexBuffer8;

// Groups of D3D state changed since they were last handed to the renderer.
// Each bit has one consumer: bind_render_targets() (framebuffer, viewport) or
// flush_draw_state() (the rest), both in device8_draw.cpp.
enum DirtyBits : uint32_t {
    dirty_framebuffer = 1u << 0,           // render target, depth-stencil, the FBO they attach to
    dirty_viewport = 1u << 1,              // SetViewport: the GL viewport and depth range
    dirty_viewport_uniforms = 1u << 2,     // SetViewport: the shaders' viewport and pixel-centre offset
    dirty_depth = 1u << 3,                 // ZENABLE, ZFUNC, the FVF's position type (depth clamp)
    dirty_stencil = 1u << 4,               // STENCILENABLE/FUNC/REF/MASK/FAIL/ZFAIL/PASS
    dirty_blend = 1u << 5,                 // ALPHABLENDENABLE, SRCBLEND, DESTBLEND, BLENDOP
    dirty_raster = 1u << 6,                // CULLMODE, FILLMODE
    dirty_write_masks = 1u << 7,           // ZWRITEENABLE, COLORWRITEENABLE, STENCILWRITEMASK
    dirty_ffp_key = 1u << 8,               // anything build_key() reads: program choice, clip planes on
    dirty_render_state_uniforms = 1u << 9, // ALPHAREF, AMBIENT, TEXTUREFACTOR, FOGCOLOR/START/END
    dirty_transforms = 1u << 10,           // SetTransform (WORLD, VIEW, PROJECTION, TEXTURE0..1)
    dirty_lights = 1u << 11,               // SetLight / LightEnable: repack the enabled lights
    dirty_textures = 1u << 12,             // SetTexture or the render target changed
    dirty_samplers = 1u << 13,             // ADDRESS*, *FILTER, BORDERCOLOR, MAXANISOTROPY ...
    dirty_material = 1u << 14,             // SetMaterial
    dirty_clip_planes = 1u << 15,          // SetClipPlane
    dirty_all = 0xffffffffu,
};

class Device8 final : public ComObject<IDirect3DDevice8> {
public:
    static HRESULT create(Direct3D8 *d3d, UINT adapter, D3DDEVTYPE type, HWND focus, DWORD flags,
                          D3DPRESENT_PARAMETERS *pp, IDirect3DDevice8 **out);

    // --- IDirect3DDevice8, SDK order ---
    HRESULT STDMETHODCALLTYPE TestCooperativeLevel() override;
    UINT STDMETHODCALLTYPE GetAvailableTextureMem() override;
    HRESULT STDMETHODCALLTYPE ResourceManagerDiscardBytes(DWORD Bytes) override;
    HRESULT STDMETHODCALLTYPE GetDirect3D(IDirect3D8 **ppD3D8) override;
    HRESULT STDMETHODCALLTYPE GetDeviceCaps(D3DCAPS8 *pCaps) override;
    HRESULT STDMETHODCALLTYPE GetDisplayMode(D3DDISPLAYMODE *pMode) override;
    HRESULT STDMETHODCALLTYPE GetCreationParameters(D3DDEVICE_CREATION_PARAMETERS *pParameters) override;
    HRESULT STDMETHODCALLTYPE SetCursorProperties(UINT XHotSpot, UINT YHotSpot,
                                                  IDirect3DSurface8 *pCursorBitmap) override;
    void STDMETHODCALLTYPE SetCursorPosition(int X, int Y, DWORD Flags) override;
    BOOL STDMETHODCALLTYPE ShowCursor(BOOL bShow) override;
    HRESULT STDMETHODCALLTYPE CreateAdditionalSwapChain(D3DPRESENT_PARAMETERS *pPresentationParameters,
                                                        IDirect3DSwapChain8 **pSwapChain) override;
    HRESULT STDMETHODCALLTYPE Reset(D3DPRESENT_PARAMETERS *pPresentationParameters) override;
    HRESULT STDMETHODCALLTYPE Present(CONST RECT *pSourceRect, CONST RECT *pDestRect, HWND hDestWindowOverride,
                                      CONST RGNDATA *pDirtyRegion) override;
    HRESULT STDMETHODCALLTYPE GetBackBuffer(UINT BackBuffer, D3DBACKBUFFER_TYPE Type,
                                            IDirect3DSurface8 **ppBackBuffer) override;
    HRESULT STDMETHODCALLTYPE GetRasterStatus(D3DRASTER_STATUS *pRasterStatus) override;
    void STDMETHODCALLTYPE SetGammaRamp(DWORD Flags, CONST D3DGAMMARAMP *pRamp) override;
    void STDMETHODCALLTYPE GetGammaRamp(D3DGAMMARAMP *pRamp) override;
    HRESULT STDMETHODCALLTYPE CreateTexture(UINT Width, UINT Height, UINT Levels, DWORD Usage, D3DFORMAT Format,
                                            D3DPOOL Pool, IDirect3DTexture8 **ppTexture) override;
    HRESULT STDMETHODCALLTYPE CreateVolumeTexture(UINT Width, UINT Height, UINT Depth, UINT Levels, DWORD Usage,
                                                  D3DFORMAT Format, D3DPOOL Pool,
                                                  IDirect3DVolumeTexture8 **ppVolumeTexture) override;
    HRESULT STDMETHODCALLTYPE CreateCubeTexture(UINT EdgeLength, UINT Levels, DWORD Usage, D3DFORMAT Format,
                                                D3DPOOL Pool, IDirect3DCubeTexture8 **ppCubeTexture) override;
    HRESULT STDMETHODCALLTYPE CreateVertexBuffer(UINT Length, DWORD Usage, DWORD FVF, D3DPOOL Pool,
                                                 IDirect3DVertexBuffer8 **ppVertexBuffer) override;
    HRESULT STDMETHODCALLTYPE CreateIndexBuffer(UINT Length, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
                                                IDirect3DIndexBuffer8 **ppIndexBuffer) override;
    HRESULT STDMETHODCALLTYPE CreateRenderTarget(UINT Width, UINT Height, D3DFORMAT Format,
                                                 D3DMULTISAMPLE_TYPE MultiSample, BOOL Lockable,
                                                 IDirect3DSurface8 **ppSurface) override;
    HRESULT STDMETHODCALLTYPE CreateDepthStencilSurface(UINT Width, UINT Height, D3DFORMAT Format,
                                                        D3DMULTISAMPLE_TYPE MultiSample,
                                                        IDirect3DSurface8 **ppSurface) override;
    HRESULT STDMETHODCALLTYPE CreateImageSurface(UINT Width, UINT Height, D3DFORMAT Format,
                                                 IDirect3DSurface8 **ppSurface) override;
    HRESULT STDMETHODCALLTYPE CopyRects(IDirect3DSurface8 *pSourceSurface, CONST RECT *pSourceRectsArray, UINT cRects,
                                        IDirect3DSurface8 *pDestinationSurface, CONST POINT *pDestPointsArray) override;
    HRESULT STDMETHODCALLTYPE UpdateTexture(IDirect3DBaseTexture8 *pSourceTexture,
                                            IDirect3DBaseTexture8 *pDestinationTexture) override;
    HRESULT STDMETHODCALLTYPE GetFrontBuffer(IDirect3DSurface8 *pDestSurface) override;
    HRESULT STDMETHODCALLTYPE SetRenderTarget(IDirect3DSurface8 *pRenderTarget,
                                              IDirect3DSurface8 *pNewZStencil) override;
    HRESULT STDMETHODCALLTYPE GetRenderTarget(IDirect3DSurface8 **ppRenderTarget) override;
    HRESULT STDMETHODCALLTYPE GetDepthStencilSurface(IDirect3DSurface8 **ppZStencilSurface) override;
    HRESULT STDMETHODCALLTYPE BeginScene() override;
    HRESULT STDMETHODCALLTYPE EndScene() override;
    HRESULT STDMETHODCALLTYPE Clear(DWORD Count, CONST D3DRECT *pRects, DWORD Flags, D3DCOLOR Color, float Z,
                                    DWORD Stencil) override;
    HRESULT STDMETHODCALLTYPE SetTransform(D3DTRANSFORMSTATETYPE State, CONST D3DMATRIX *pMatrix) override;
    HRESULT STDMETHODCALLTYPE GetTransform(D3DTRANSFORMSTATETYPE State, D3DMATRIX *pMatrix) override;
    HRESULT STDMETHODCALLTYPE MultiplyTransform(D3DTRANSFORMSTATETYPE State, CONST D3DMATRIX *pMatrix) override;
    HRESULT STDMETHODCALLTYPE SetViewport(CONST D3DVIEWPORT8 *pViewport) override;
    HRESULT STDMETHODCALLTYPE GetViewport(D3DVIEWPORT8 *pViewport) override;
    HRESULT STDMETHODCALLTYPE SetMaterial(CONST D3DMATERIAL8 *pMaterial) override;
    HRESULT STDMETHODCALLTYPE GetMaterial(D3DMATERIAL8 *pMaterial) override;
    HRESULT STDMETHODCALLTYPE SetLight(DWORD Index, CONST D3DLIGHT8 *pLight) override;
    HRESULT STDMETHODCALLTYPE GetLight(DWORD Index, D3DLIGHT8 *pLight) override;
    HRESULT STDMETHODCALLTYPE LightEnable(DWORD Index, BOOL Enable) override;
    HRESULT STDMETHODCALLTYPE GetLightEnable(DWORD Index, BOOL *pEnable) override;
    HRESULT STDMETHODCALLTYPE SetClipPlane(DWORD Index, CONST float *pPlane) override;
    HRESULT STDMETHODCALLTYPE GetClipPlane(DWORD Index, float *pPlane) override;
    HRESULT STDMETHODCALLTYPE SetRenderState(D3DRENDERSTATETYPE State, DWORD Value) override;
    HRESULT STDMETHODCALLTYPE GetRenderState(D3DRENDERSTATETYPE State, DWORD *pValue) override;
    HRESULT STDMETHODCALLTYPE BeginStateBlock() override;
    HRESULT STDMETHODCALLTYPE EndStateBlock(DWORD *pToken) override;
    HRESULT STDMETHODCALLTYPE ApplyStateBlock(DWORD Token) override;
    HRESULT STDMETHODCALLTYPE CaptureStateBlock(DWORD Token) override;
    HRESULT STDMETHODCALLTYPE DeleteStateBlock(DWORD Token) override;
    HRESULT STDMETHODCALLTYPE CreateStateBlock(D3DSTATEBLOCKTYPE Type, DWORD *pToken) override;
    HRESULT STDMETHODCALLTYPE SetClipStatus(CONST D3DCLIPSTATUS8 *pClipStatus) override;
    HRESULT STDMETHODCALLTYPE GetClipStatus(D3DCLIPSTATUS8 *pClipStatus) override;
    HRESULT STDMETHODCALLTYPE GetTexture(DWORD Stage, IDirect3DBaseTexture8 **ppTexture) override;
    HRESULT STDMETHODCALLTYPE SetTexture(DWORD Stage, IDirect3DBaseTexture8 *pTexture) override;
    HRESULT STDMETHODCALLTYPE GetTextureStageState(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD *pValue) override;
    HRESULT STDMETHODCALLTYPE SetTextureStageState(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD Value) override;
    HRESULT STDMETHODCALLTYPE ValidateDevice(DWORD *pNumPasses) override;
    HRESULT STDMETHODCALLTYPE GetInfo(DWORD DevInfoID, void *pDevInfoStruct, DWORD DevInfoStructSize) override;
    HRESULT STDMETHODCALLTYPE SetPaletteEntries(UINT PaletteNumber, CONST PALETTEENTRY *pEntries) override;
    HRESULT STDMETHODCALLTYPE GetPaletteEntries(UINT PaletteNumber, PALETTEENTRY *pEntries) override;
    HRESULT STDMETHODCALLTYPE SetCurrentTexturePalette(UINT PaletteNumber) override;
    HRESULT STDMETHODCALLTYPE GetCurrentTexturePalette(UINT *PaletteNumber) override;
    HRESULT STDMETHODCALLTYPE DrawPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT StartVertex,
                                            UINT PrimitiveCount) override;
    HRESULT STDMETHODCALLTYPE DrawIndexedPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT minIndex, UINT NumVertices,
                                                   UINT startIndex, UINT primCount) override;
    HRESULT STDMETHODCALLTYPE DrawPrimitiveUP(D3DPRIMITIVETYPE PrimitiveType, UINT PrimitiveCount,
                                              CONST void *pVertexStreamZeroData, UINT VertexStreamZeroStride) override;
    HRESULT STDMETHODCALLTYPE DrawIndexedPrimitiveUP(D3DPRIMITIVETYPE PrimitiveType, UINT MinVertexIndex,
                                                     UINT NumVertexIndices, UINT PrimitiveCount, CONST void *pIndexData,
                                                     D3DFORMAT IndexDataFormat, CONST void *pVertexStreamZeroData,
                                                     UINT VertexStreamZeroStride) override;
    HRESULT STDMETHODCALLTYPE ProcessVertices(UINT SrcStartIndex, UINT DestIndex, UINT VertexCount,
                                              IDirect3DVertexBuffer8 *pDestBuffer, DWORD Flags) override;
    HRESULT STDMETHODCALLTYPE CreateVertexShader(CONST DWORD *pDeclaration, CONST DWORD *pFunction, DWORD *pHandle,
                                                 DWORD Usage) override;
    HRESULT STDMETHODCALLTYPE SetVertexShader(DWORD Handle) override;
    HRESULT STDMETHODCALLTYPE GetVertexShader(DWORD *pHandle) override;
    HRESULT STDMETHODCALLTYPE DeleteVertexShader(DWORD Handle) override;
    HRESULT STDMETHODCALLTYPE SetVertexShaderConstant(DWORD Register, CONST void *pConstantData,
                                                      DWORD ConstantCount) override;
    HRESULT STDMETHODCALLTYPE GetVertexShaderConstant(DWORD Register, void *pConstantData,
                                                      DWORD ConstantCount) override;
    HRESULT STDMETHODCALLTYPE GetVertexShaderDeclaration(DWORD Handle, void *pData, DWORD *pSizeOfData) override;
    HRESULT STDMETHODCALLTYPE GetVertexShaderFunction(DWORD Handle, void *pData, DWORD *pSizeOfData) override;
    HRESULT STDMETHODCALLTYPE SetStreamSource(UINT StreamNumber, IDirect3DVertexBuffer8 *pStreamData,
                                              UINT Stride) override;
    HRESULT STDMETHODCALLTYPE GetStreamSource(UINT StreamNumber, IDirect3DVertexBuffer8 **ppStreamData,
                                              UINT *pStride) override;
    HRESULT STDMETHODCALLTYPE SetIndices(IDirect3DIndexBuffer8 *pIndexData, UINT BaseVertexIndex) override;
    HRESULT STDMETHODCALLTYPE GetIndices(IDirect3DIndexBuffer8 **ppIndexData, UINT *pBaseVertexIndex) override;
    HRESULT STDMETHODCALLTYPE CreatePixelShader(CONST DWORD *pFunction, DWORD *pHandle) override;
    HRESULT STDMETHODCALLTYPE SetPixelShader(DWORD Handle) override;
    HRESULT STDMETHODCALLTYPE GetPixelShader(DWORD *pHandle) override;
    HRESULT STDMETHODCALLTYPE DeletePixelShader(DWORD Handle) override;
    HRESULT STDMETHODCALLTYPE SetPixelShaderConstant(DWORD Register, CONST void *pConstantData,
                                                     DWORD ConstantCount) override;
    HRESULT STDMETHODCALLTYPE GetPixelShaderConstant(DWORD Register, void *pConstantData, DWORD ConstantCount) override;
    HRESULT STDMETHODCALLTYPE GetPixelShaderFunction(DWORD Handle, void *pData, DWORD *pSizeOfData) override;
    HRESULT STDMETHODCALLTYPE DrawRectPatch(UINT Handle, CONST float *pNumSegs,
                                            CONST D3DRECTPATCH_INFO *pRectPatchInfo) override;
    HRESULT STDMETHODCALLTYPE DrawTriPatch(UINT Handle, CONST float *pNumSegs,
                                           CONST D3DTRIPATCH_INFO *pTriPatchInfo) override;
    HRESULT STDMETHODCALLTYPE DeletePatch(UINT Handle) override;

    // --- internal API ---
    GlRenderer &renderer() { return *renderer_; }
    GlBackend &backend() { return renderer_->backend(); }
    // White-box tests read GL state through this; the library goes through renderer().
    const GlFunctions &gl() const { return renderer_->gl(); }
    bool make_current() { return renderer_->make_current(); }

    // Makes the context current, attaches the current render target /
    // depth-stencil to the current FBO, binds it and sends the viewport:
    // everything a Clear or Draw* needs.
    void bind_render_targets();

    Surface8 *render_target() const { return state_.render_target; }
    Surface8 *depth_stencil() const { return state_.depth_stencil; }
    const D3DVIEWPORT8 &viewport() const { return state_.viewport; }
    bool in_scene() const { return in_scene_; }
    UINT present_count() const { return present_count_; }
    UINT draw_calls = 0; // Draw* calls that reached GL (device8_draw.cpp; D3DXCompatGetDrawCallCount)

    // ID3DXRenderToSurface renders through its own FBO: it selects it here and
    // puts the previous one back at EndScene (attachments follow the D3D state).
    GLuint framebuffer_object() const { return current_fbo_; }
    void set_framebuffer_object(GLuint fbo);
    // Deletes an FBO made with renderer().create_framebuffer(); if it is the
    // current one, the device's own FBO becomes current.
    void delete_framebuffer_object(GLuint fbo);

    // D3DPOOL_DEFAULT resources alive on this device (textures, render targets,
    // depth-stencil surfaces, vertex/index buffers): each registers itself at
    // creation and leaves at destruction. Reset refuses while the application
    // still holds a public reference on one (public_refs reads it).
    using PublicRefs = ULONG (*)(const void *resource);
    void track_default_pool(const void *resource, const char *kind, PublicRefs public_refs)
    {
        default_pool_[resource] = {kind, public_refs};
    }
    void untrack_default_pool(const void *resource) { default_pool_.erase(resource); }

    // D3D8 limits of the fixed-function subset.
    static constexpr int kRenderStateCount = 256; // D3DRENDERSTATETYPE < 256
    static constexpr int kStageCount = 8;         // D3D8 texture stages (0..1 may be enabled)
    static constexpr int kStageStateCount = 32;   // D3DTEXTURESTAGESTATETYPE < 32
    static constexpr int kTextureStages = ffp::kMaxStages;
    static constexpr int kClipPlanes = ffp::kMaxClipPlanes;

    // Lifetime hooks of the drawing state (device8_state.cpp).
    void init_draw_state();
    void release_draw_state();
    // Reset: drops the texture/stream/index bindings and returns every
    // fixed-function state to init_draw_state()'s values (GL objects kept).
    void reset_draw_state();
    // State blocks (state_block.cpp): the recording in progress is dropped and
    // every block deleted (device destruction; the GL context is current).
    void release_state_blocks();
    // Reset: the recording in progress (if any) is dropped; blocks survive.
    void end_state_block_recording();

protected:
    bool implements(REFIID riid) const override { return riid == IID_IDirect3DDevice8; }

private:
    Device8() = default;
    ~Device8() override;
    HRESULT initialise(Direct3D8 *d3d, UINT adapter, D3DDEVTYPE type, HWND focus, DWORD flags,
                       const D3DPRESENT_PARAMETERS &pp, std::unique_ptr<GlBackend> backend);
    // CreateDevice's and Reset's checks of D3DPRESENT_PARAMETERS; fills in the
    // defaults D3D8 writes back (BackBufferCount 1, format X8R8G8B8).
    // max_texture_size 0: the GL limit is not known yet (checked later).
    static HRESULT check_present_parameters(const char *fn, const D3DPRESENT_PARAMETERS &in, UINT max_texture_size,
                                            D3DPRESENT_PARAMETERS *out);
    // New back buffer, auto depth-stencil and front buffer for pp, bound, with
    // a full viewport and cleared; the old ones are destroyed only on success.
    HRESULT create_swap_chain(const char *fn, const D3DPRESENT_PARAMETERS &pp);
    void bind_surfaces(Surface8 *render_target, Surface8 *depth_stencil);
    void full_viewport();

    struct DeviceState {
        Surface8 *render_target = nullptr; // internal (binding) references
        Surface8 *depth_stencil = nullptr;
        D3DVIEWPORT8 viewport = {};
    };
    // The fixed-function state exactly as the application set it (D3D values
    // verbatim). Bound objects hold internal references.
    struct LightSlot {
        D3DLIGHT8 light;
        bool enabled;
    };
    struct DrawState {
        DWORD fvf = 0; // SetVertexShader; 0 = none yet
        D3DMATRIX world, view, projection, texture[kTextureStages];
        DWORD render_states[kRenderStateCount];
        DWORD stage_states[kStageCount][kStageStateCount];
        Texture8 *textures[kTextureStages] = {};
        D3DMATERIAL8 material = {};
        std::map<DWORD, LightSlot> lights;
        float clip_planes[kClipPlanes][4] = {};
        VertexBuffer8 *stream0 = nullptr;
        UINT stream0_stride = 0;
        IndexBuffer8 *indices = nullptr;
        UINT base_vertex_index = 0;
    };
    // State blocks (state_block.cpp). capture_state_block: the current values
    // of the states the block contains; apply_state_block: sets them through
    // the Set* methods (unchanged render / stage states skipped).
    void capture_state_block(StateBlock &block);
    void apply_state_block(const StateBlock &block);
    // Which D3DTS_ index is slot i of StateBlock::transforms.
    static D3DTRANSFORMSTATETYPE state_block_transform(int i);
    HRESULT set_render_state_checked(const char *fn, D3DRENDERSTATETYPE state, DWORD value);
    HRESULT begin_draw(const char *fn, DWORD primitive_type, UINT primitive_count, GLenum *mode, UINT *count);
    // ffp::fvf_layout(draw_.fvf).stride, recomputed only when the FVF changed.
    UINT fvf_stride()
    {
        if (stride_fvf_ != draw_.fvf) {
            stride_fvf_ = draw_.fvf;
            stride_of_fvf_ = ffp::fvf_layout(draw_.fvf).stride;
        }
        return stride_of_fvf_;
    }
    DWORD stride_fvf_ = ~0u; // never an FVF (SetVertexShader takes <= 0xffff)
    UINT stride_of_fvf_ = 0;
    HRESULT flush_draw_state(const char *fn);
    // build_key() over draw_ ("" or the refusal); textures bound to the current
    // render target count as unbound (see device8_draw.cpp).
    std::string build_current_key(ffp::FfpKey *out);
    void flush_samplers();
    void flush_textures(const char *fn);
    void flush_uniforms();
    void set_stream0(VertexBuffer8 *vb, UINT stride);
    HRESULT record_stream0(VertexBuffer8 *vb, UINT stride); // SetStreamSource while recording
    void set_indices(IndexBuffer8 *ib, UINT base);

    std::unique_ptr<GlRenderer> renderer_;
    Direct3D8 *d3d_ = nullptr;
    D3DDEVICE_CREATION_PARAMETERS creation_ = {};
    D3DPRESENT_PARAMETERS present_parameters_ = {};
    Surface8 *back_buffer_ = nullptr; // implicit, owned
    Surface8 *auto_depth_stencil_ = nullptr;
    GLuint front_buffer_ = 0; // GL texture written by Present
    DeviceState state_;
    uint32_t dirty_ = dirty_all;
    bool in_scene_ = false;
    UINT present_count_ = 0;
    GLuint default_fbo_ = 0;
    GLuint current_fbo_ = 0;
    struct TrackedResource {
        const char *kind;
        PublicRefs public_refs;
    };
    std::map<const void *, TrackedResource> default_pool_;
    DrawState draw_;
    // Stages whose texture is the current render target's (drawn as unbound);
    // build_current_key() sets them.
    bool rt_texture_unbound_[kTextureStages] = {};
    // Tokens are never reused: a deleted token stays invalid.
    std::map<DWORD, std::unique_ptr<StateBlock>> state_blocks_;
    DWORD next_state_block_token_ = 1;
    // Non-null between BeginStateBlock and EndStateBlock: the Set* methods
    // validate, then record here instead of changing the device state.
    std::unique_ptr<StateBlock> recording_;
};

} // namespace d3dx_compat
