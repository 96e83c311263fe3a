// IDirect3DDevice8 state blocks, with D3D8's semantics (Wine's d3d8 tests
// stateblock.c and device.c, which pass on Windows, pin them):
// - CreateStateBlock(D3DSBT_ALL | PIXELSTATE | VERTEXSTATE) contains the
//   states of the type and captures their current values; any other type,
//   a NULL token, or a call while recording: D3DERR_INVALIDCALL.
// - BeginStateBlock / EndStateBlock: the Set* calls in between are validated
//   and recorded, NOT applied (Get* still return the device's values). Begin
//   while recording and End while not recording: D3DERR_INVALIDCALL (End
//   leaves *pToken alone).
// - ApplyStateBlock(0) is D3D_OK and does nothing; Apply / Capture while
//   recording, or of a token that is not a live block: D3DERR_INVALIDCALL.
// - CaptureStateBlock re-captures the current values of the states the block
//   contains, only those; DeleteStateBlock frees it (0 or a deleted token:
//   D3DERR_INVALIDCALL).
#include "device/state_block.h"

#include "device/device8.h"
#include "device/diagnostics.h"
#include "device/index_buffer8.h"
#include "device/texture8.h"
#include "device/vertex_buffer8.h"

namespace d3dx_compat {

// ---------------------------------------------------------------- the D3D8 SDK's state lists

bool is_pixel_render_state(DWORD state)
{
    switch (state) {
    case D3DRS_ALPHABLENDENABLE:
    case D3DRS_ALPHAFUNC:
    case D3DRS_ALPHAREF:
    case D3DRS_ALPHATESTENABLE:
    case D3DRS_BLENDOP:
    case D3DRS_COLORWRITEENABLE:
    case D3DRS_DESTBLEND:
    case D3DRS_DITHERENABLE:
    case D3DRS_EDGEANTIALIAS:
    case D3DRS_FILLMODE:
    case D3DRS_FOGDENSITY:
    case D3DRS_FOGEND:
    case D3DRS_FOGSTART:
    case D3DRS_LASTPIXEL:
    case D3DRS_LINEPATTERN:
    case D3DRS_SHADEMODE:
    case D3DRS_SRCBLEND:
    case D3DRS_STENCILENABLE:
    case D3DRS_STENCILFAIL:
    case D3DRS_STENCILFUNC:
    case D3DRS_STENCILMASK:
    case D3DRS_STENCILPASS:
    case D3DRS_STENCILREF:
    case D3DRS_STENCILWRITEMASK:
    case D3DRS_STENCILZFAIL:
    case D3DRS_TEXTUREFACTOR:
    case D3DRS_WRAP0:
    case D3DRS_WRAP1:
    case D3DRS_WRAP2:
    case D3DRS_WRAP3:
    case D3DRS_WRAP4:
    case D3DRS_WRAP5:
    case D3DRS_WRAP6:
    case D3DRS_WRAP7:
    case D3DRS_ZBIAS:
    case D3DRS_ZENABLE:
    case D3DRS_ZFUNC:
    case D3DRS_ZWRITEENABLE: return true;
    default: return false;
    }
}

bool is_vertex_render_state(DWORD state)
{
    switch (state) {
    case D3DRS_AMBIENT:
    case D3DRS_AMBIENTMATERIALSOURCE:
    case D3DRS_CLIPPING:
    case D3DRS_CLIPPLANEENABLE:
    case D3DRS_COLORVERTEX:
    case D3DRS_CULLMODE:
    case D3DRS_DIFFUSEMATERIALSOURCE:
    case D3DRS_EMISSIVEMATERIALSOURCE:
    case D3DRS_FOGCOLOR:
    case D3DRS_FOGDENSITY:
    case D3DRS_FOGENABLE:
    case D3DRS_FOGEND:
    case D3DRS_FOGSTART:
    case D3DRS_FOGTABLEMODE:
    case D3DRS_FOGVERTEXMODE:
    case D3DRS_INDEXEDVERTEXBLENDENABLE:
    case D3DRS_LIGHTING:
    case D3DRS_LOCALVIEWER:
    case D3DRS_MULTISAMPLEANTIALIAS:
    case D3DRS_MULTISAMPLEMASK:
    case D3DRS_NORMALIZENORMALS:
    case D3DRS_PATCHEDGESTYLE:
    case D3DRS_PATCHSEGMENTS:
    case D3DRS_POINTSCALE_A:
    case D3DRS_POINTSCALE_B:
    case D3DRS_POINTSCALE_C:
    case D3DRS_POINTSCALEENABLE:
    case D3DRS_POINTSIZE:
    case D3DRS_POINTSIZE_MAX:
    case D3DRS_POINTSIZE_MIN:
    case D3DRS_POINTSPRITEENABLE:
    case D3DRS_RANGEFOGENABLE:
    case D3DRS_SHADEMODE:
    case D3DRS_SOFTWAREVERTEXPROCESSING:
    case D3DRS_SPECULARENABLE:
    case D3DRS_SPECULARMATERIALSOURCE:
    case D3DRS_TWEENFACTOR:
    case D3DRS_VERTEXBLEND: return true;
    default: return false;
    }
}

// Every texture stage state is a pixel state (the sampler ones included);
// TEXCOORDINDEX and TEXTURETRANSFORMFLAGS are vertex states as well.
bool is_pixel_stage_state(DWORD type) { return is_d3d8_stage_state(type); }

bool is_vertex_stage_state(DWORD type) { return type == D3DTSS_TEXCOORDINDEX || type == D3DTSS_TEXTURETRANSFORMFLAGS; }

// ---------------------------------------------------------------- StateBlock

StateBlock::~StateBlock()
{
    for (int i = 0; i < kTextureStages; ++i) set_texture(i, nullptr);
    set_stream0(nullptr, 0);
    set_indices(nullptr, 0);
}

void StateBlock::set_texture(int stage, Texture8 *t)
{
    Texture8 *old = textures[stage];
    if (t) t->add_internal_ref();
    textures[stage] = t;
    if (old) old->release_internal_ref();
}

void StateBlock::set_stream0(VertexBuffer8 *vb, UINT stride)
{
    VertexBuffer8 *old = stream0;
    if (vb) vb->add_internal_ref();
    stream0 = vb;
    stream0_stride = stride;
    if (old) old->release_internal_ref();
}

void StateBlock::set_indices(IndexBuffer8 *ib, UINT base)
{
    IndexBuffer8 *old = indices;
    if (ib) ib->add_internal_ref();
    indices = ib;
    base_vertex_index = base;
    if (old) old->release_internal_ref();
}

// ---------------------------------------------------------------- Device8: capture / apply

D3DTRANSFORMSTATETYPE Device8::state_block_transform(int i)
{
    static const D3DTRANSFORMSTATETYPE kinds[StateBlock::kTransforms] = {D3DTS_WORLD, D3DTS_VIEW, D3DTS_PROJECTION,
                                                                         D3DTS_TEXTURE0, D3DTS_TEXTURE1};
    return kinds[i];
}

void Device8::capture_state_block(StateBlock &b)
{
    for (int i = 0; i < StateBlock::kRenderStates; ++i)
        if (b.contained_rs[i]) b.rs[i] = draw_.render_states[i];
    for (int s = 0; s < StateBlock::kStages; ++s)
        for (int t = 0; t < StateBlock::kStageStates; ++t)
            if (b.contained_tss[s][t]) b.tss[s][t] = draw_.stage_states[s][t];
    const D3DMATRIX *matrices[StateBlock::kTransforms] = {&draw_.world, &draw_.view, &draw_.projection,
                                                          &draw_.texture[0], &draw_.texture[1]};
    for (int i = 0; i < StateBlock::kTransforms; ++i)
        if (b.contained_transforms[i]) b.transforms[i] = *matrices[i];
    if (b.contained_viewport) b.viewport = state_.viewport;
    if (b.contained_material) b.material = draw_.material;
    if (b.all_lights) {
        b.lights.clear();
        for (const auto &l : draw_.lights) {
            StateBlock::Light &e = b.lights[l.first];
            e.has_light = e.has_enable = true;
            e.light = l.second.light;
            e.enabled = l.second.enabled;
        }
    } else {
        for (auto &e : b.lights) {
            auto it = draw_.lights.find(e.first);
            if (it == draw_.lights.end()) continue; // the device has no such light: the block keeps its value
            if (e.second.has_light) e.second.light = it->second.light;
            if (e.second.has_enable) e.second.enabled = it->second.enabled;
        }
    }
    for (int i = 0; i < StateBlock::kClipPlanes; ++i)
        if (b.contained_clip_planes[i])
            for (int c = 0; c < 4; ++c) b.clip_planes[i][c] = draw_.clip_planes[i][c];
    for (int i = 0; i < StateBlock::kTextureStages; ++i)
        if (b.contained_textures[i]) b.set_texture(i, draw_.textures[i]);
    if (b.contained_stream0) b.set_stream0(draw_.stream0, draw_.stream0_stride);
    if (b.contained_indices) b.set_indices(draw_.indices, draw_.base_vertex_index);
    if (b.contained_fvf) b.fvf = draw_.fvf;
}

void Device8::apply_state_block(const StateBlock &b)
{
    // Every value was validated when it was set or captured; the Set* methods
    // mark what changed for the draw path.
    static const char *const fn = "IDirect3DDevice8::ApplyStateBlock";
    // Unchanged render / stage states are skipped: some hold values their
    // setter refuses (TEXCOORDINDEX of stages 2..7 defaults to the stage number).
    for (int i = 0; i < StateBlock::kRenderStates; ++i)
        if (b.contained_rs[i] && b.rs[i] != draw_.render_states[i])
            set_render_state_checked(fn, static_cast<D3DRENDERSTATETYPE>(i), b.rs[i]);
    for (int s = 0; s < StateBlock::kStages; ++s)
        for (int t = 0; t < StateBlock::kStageStates; ++t)
            if (b.contained_tss[s][t] && b.tss[s][t] != draw_.stage_states[s][t])
                SetTextureStageState(static_cast<DWORD>(s), static_cast<D3DTEXTURESTAGESTATETYPE>(t), b.tss[s][t]);
    for (int i = 0; i < StateBlock::kTransforms; ++i)
        if (b.contained_transforms[i]) SetTransform(state_block_transform(i), &b.transforms[i]);
    // The viewport goes through SetViewport: one captured for a larger render
    // target than the current one is refused with its message (the device
    // keeps its viewport inside the render target; Clear and draws rely on it).
    if (b.contained_viewport) SetViewport(&b.viewport);
    if (b.contained_material) SetMaterial(&b.material);
    for (const auto &e : b.lights) {
        if (e.second.has_light) SetLight(e.first, &e.second.light);
        if (e.second.has_enable) LightEnable(e.first, e.second.enabled ? TRUE : FALSE);
    }
    for (int i = 0; i < StateBlock::kClipPlanes; ++i)
        if (b.contained_clip_planes[i]) SetClipPlane(static_cast<DWORD>(i), b.clip_planes[i]);
    for (int i = 0; i < StateBlock::kTextureStages; ++i)
        if (b.contained_textures[i]) SetTexture(static_cast<DWORD>(i), b.textures[i]);
    if (b.contained_stream0) SetStreamSource(0, b.stream0, b.stream0_stride);
    if (b.contained_indices) SetIndices(b.indices, b.base_vertex_index);
    // fvf 0: the block was captured before any SetVertexShader (the device
    // keeps 0 = "none yet"); SetVertexShader(0) is refused, so set it here.
    if (b.contained_fvf) {
        if (b.fvf) {
            SetVertexShader(b.fvf);
        } else if (draw_.fvf) {
            draw_.fvf = 0;
            dirty_ |= dirty_ffp_key;
        }
    }
}

HRESULT Device8::record_stream0(VertexBuffer8 *vb, UINT stride)
{
    recording_->contained_stream0 = true;
    recording_->set_stream0(vb, stride);
    return D3D_OK;
}

void Device8::release_state_blocks()
{
    recording_.reset();
    state_blocks_.clear();
}

void Device8::end_state_block_recording()
{
    if (!recording_) return;
    make_current();
    recording_.reset();
}

// ---------------------------------------------------------------- IDirect3DDevice8 methods

HRESULT STDMETHODCALLTYPE Device8::CreateStateBlock(D3DSTATEBLOCKTYPE Type, DWORD *pToken)
{
    static const char *const fn = "IDirect3DDevice8::CreateStateBlock";
    if (Type != D3DSBT_ALL && Type != D3DSBT_PIXELSTATE && Type != D3DSBT_VERTEXSTATE)
        return report_invalid_call(fn, "Type is not D3DSBT_ALL, D3DSBT_PIXELSTATE or D3DSBT_VERTEXSTATE");
    if (!pToken) return report_invalid_call(fn, "NULL pToken");
    if (recording_) return report_invalid_call(fn, "called between BeginStateBlock and EndStateBlock");
    std::unique_ptr<StateBlock> b(new StateBlock());
    const bool all = Type == D3DSBT_ALL, pixel = all || Type == D3DSBT_PIXELSTATE,
               vertex = all || Type == D3DSBT_VERTEXSTATE;
    for (int i = 0; i < StateBlock::kRenderStates; ++i) {
        const DWORD s = static_cast<DWORD>(i);
        if (!is_d3d8_render_state(s)) continue;
        if (all || (pixel && is_pixel_render_state(s)) || (vertex && is_vertex_render_state(s)))
            b->contained_rs[i] = true;
    }
    for (int t = 0; t < StateBlock::kStageStates; ++t) {
        const DWORD type = static_cast<DWORD>(t);
        if (!is_d3d8_stage_state(type)) continue;
        if (all || (pixel && is_pixel_stage_state(type)) || (vertex && is_vertex_stage_state(type)))
            for (int s = 0; s < StateBlock::kStages; ++s) b->contained_tss[s][t] = true;
    }
    if (vertex) {
        b->all_lights = true;
        b->contained_fvf = true;
    }
    if (all) {
        b->contained_transforms.set();
        b->contained_viewport = true;
        b->contained_material = true;
        b->contained_clip_planes.set();
        b->contained_textures.set();
        b->contained_stream0 = true;
        b->contained_indices = true;
    }
    capture_state_block(*b);
    const DWORD token = next_state_block_token_++;
    state_blocks_[token] = std::move(b);
    *pToken = token;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::BeginStateBlock()
{
    static const char *const fn = "IDirect3DDevice8::BeginStateBlock";
    if (recording_) return report_invalid_call(fn, "a state block is already being recorded");
    recording_.reset(new StateBlock());
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::EndStateBlock(DWORD *pToken)
{
    static const char *const fn = "IDirect3DDevice8::EndStateBlock";
    if (!recording_) return report_invalid_call(fn, "no BeginStateBlock is in progress");
    if (!pToken) return report_invalid_call(fn, "NULL pToken");
    const DWORD token = next_state_block_token_++;
    state_blocks_[token] = std::move(recording_);
    *pToken = token;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::ApplyStateBlock(DWORD Token)
{
    static const char *const fn = "IDirect3DDevice8::ApplyStateBlock";
    if (Token == 0) return D3D_OK; // D3D8 (and Wine): token 0 is a no-op
    if (recording_) return report_invalid_call(fn, "called between BeginStateBlock and EndStateBlock");
    auto it = state_blocks_.find(Token);
    if (it == state_blocks_.end()) return report_invalid_call(fn, "not a state block token (or a deleted one)");
    apply_state_block(*it->second);
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::CaptureStateBlock(DWORD Token)
{
    static const char *const fn = "IDirect3DDevice8::CaptureStateBlock";
    if (recording_) return report_invalid_call(fn, "called between BeginStateBlock and EndStateBlock");
    auto it = state_blocks_.find(Token);
    if (it == state_blocks_.end()) return report_invalid_call(fn, "not a state block token (or a deleted one)");
    make_current(); // replacing a captured texture or buffer may free an orphaned one
    capture_state_block(*it->second);
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::DeleteStateBlock(DWORD Token)
{
    static const char *const fn = "IDirect3DDevice8::DeleteStateBlock";
    auto it = state_blocks_.find(Token);
    if (it == state_blocks_.end()) return report_invalid_call(fn, "not a state block token (or a deleted one)");
    // The block's references may be the last ones on orphaned resources (their GL objects go now).
    make_current();
    state_blocks_.erase(it);
    return D3D_OK;
}

} // namespace d3dx_compat
