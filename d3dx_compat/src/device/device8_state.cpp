// IDirect3DDevice8: the fixed-function state methods. Setters
// validate and record the D3D values verbatim in draw_ and mark what changed
// in dirty_; device8_draw.cpp translates them for the renderer at draw time.
// Values outside the supported subset are refused here with one line naming
// the state; docs/coverage.md lists them.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "backend/ffp_key.h"
#include "bridge/gl_bridge.h"
#include "device/device8.h"
#include "device/diagnostics.h"
#include "device/index_buffer8.h"
#include "device/resource_limits.h"
#include "device/surface8.h"
#include "device/texture8.h"
#include "device/vertex_buffer8.h"

namespace d3dx_compat {
namespace {

const D3DMATRIX kIdentity = {{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}};

// How SetRenderState treats a state.
enum class Rs {
    unknown,      // not a D3D8 render state
    any,          // any value (stored; meaning handled where it is read, or harmless)
    boolean,      // stored verbatim (non-zero = TRUE, as D3D)
    cmp,          // D3DCMPFUNC
    blend,        // D3DBLEND
    blend_op,     // D3DBLENDOP
    stencil_op,   // D3DSTENCILOP
    cull,         // D3DCULL
    fill,         // D3DFILLMODE
    shade,        // FLAT, GOURAUD
    zenable,      // FALSE, TRUE (not USEW)
    mcs,          // D3DMATERIALCOLORSOURCE
    fog_vertex,   // NONE, LINEAR
    clip_planes,  // any value stored; bits 0..5 drawn
    color_write,  // bits 0..3
    only_default, // unsupported feature: only its default value (or an equivalent) is accepted
};

// Every D3D8 render state, one row each: name, how SetRenderState checks the
// value (Rs), the dirty group it belongs to (which translation in
// device8_draw.cpp reads it; 0: read nowhere at draw time) and its CreateDevice
// default (DirectX 8.1 SDK, "Render States"; Wine's state init). Floats are
// their bit patterns. ZENABLE's default follows the auto depth-stencil
// (default_render_states). docs/conventions.md: adding a render state.
constexpr DWORD kF0 = 0x00000000u, kF1 = 0x3f800000u; // 0.0f, 1.0f
#define D3DX_COMPAT_RENDER_STATES(X)                                                                                   \
    X(D3DRS_ZENABLE, zenable, dirty_depth, D3DZB_FALSE)                                                                \
    X(D3DRS_FILLMODE, fill, dirty_raster, D3DFILL_SOLID)                                                               \
    X(D3DRS_SHADEMODE, shade, dirty_ffp_key, D3DSHADE_GOURAUD)                                                         \
    X(D3DRS_LINEPATTERN, only_default, 0, 0)                                                                           \
    X(D3DRS_ZWRITEENABLE, boolean, dirty_write_masks, TRUE)                                                            \
    X(D3DRS_ALPHATESTENABLE, boolean, dirty_ffp_key, FALSE)                                                            \
    X(D3DRS_LASTPIXEL, any, 0, TRUE)                                                                                   \
    X(D3DRS_SRCBLEND, blend, dirty_blend, D3DBLEND_ONE)                                                                \
    X(D3DRS_DESTBLEND, blend, dirty_blend, D3DBLEND_ZERO)                                                              \
    X(D3DRS_CULLMODE, cull, dirty_raster, D3DCULL_CCW)                                                                 \
    X(D3DRS_ZFUNC, cmp, dirty_depth, D3DCMP_LESSEQUAL)                                                                 \
    X(D3DRS_ALPHAREF, any, dirty_render_state_uniforms, 0)                                                             \
    X(D3DRS_ALPHAFUNC, cmp, dirty_ffp_key, D3DCMP_ALWAYS)                                                              \
    X(D3DRS_DITHERENABLE, boolean, 0, FALSE)                                                                           \
    X(D3DRS_ALPHABLENDENABLE, boolean, dirty_blend, FALSE)                                                             \
    X(D3DRS_FOGENABLE, boolean, dirty_ffp_key, FALSE)                                                                  \
    X(D3DRS_SPECULARENABLE, boolean, dirty_ffp_key, FALSE)                                                             \
    X(D3DRS_ZVISIBLE, only_default, 0, 0)                                                                              \
    X(D3DRS_FOGCOLOR, any, dirty_render_state_uniforms, 0)                                                             \
    X(D3DRS_FOGTABLEMODE, only_default, dirty_ffp_key, D3DFOG_NONE)                                                    \
    X(D3DRS_FOGSTART, any, dirty_render_state_uniforms, kF0)                                                           \
    X(D3DRS_FOGEND, any, dirty_render_state_uniforms, kF1)                                                             \
    X(D3DRS_FOGDENSITY, any, 0, kF1)                                                                                   \
    X(D3DRS_EDGEANTIALIAS, only_default, 0, FALSE)                                                                     \
    X(D3DRS_ZBIAS, only_default, 0, 0)                                                                                 \
    X(D3DRS_RANGEFOGENABLE, only_default, dirty_ffp_key, FALSE)                                                        \
    X(D3DRS_STENCILENABLE, boolean, dirty_stencil, FALSE)                                                              \
    X(D3DRS_STENCILFAIL, stencil_op, dirty_stencil, D3DSTENCILOP_KEEP)                                                 \
    X(D3DRS_STENCILZFAIL, stencil_op, dirty_stencil, D3DSTENCILOP_KEEP)                                                \
    X(D3DRS_STENCILPASS, stencil_op, dirty_stencil, D3DSTENCILOP_KEEP)                                                 \
    X(D3DRS_STENCILFUNC, cmp, dirty_stencil, D3DCMP_ALWAYS)                                                            \
    X(D3DRS_STENCILREF, any, dirty_stencil, 0)                                                                         \
    X(D3DRS_STENCILMASK, any, dirty_stencil, 0xffffffffu)                                                              \
    X(D3DRS_STENCILWRITEMASK, any, dirty_write_masks, 0xffffffffu)                                                     \
    X(D3DRS_TEXTUREFACTOR, any, dirty_render_state_uniforms, 0xffffffffu)                                              \
    X(D3DRS_WRAP0, only_default, 0, 0)                                                                                 \
    X(D3DRS_WRAP1, only_default, 0, 0)                                                                                 \
    X(D3DRS_WRAP2, only_default, 0, 0)                                                                                 \
    X(D3DRS_WRAP3, only_default, 0, 0)                                                                                 \
    X(D3DRS_WRAP4, only_default, 0, 0)                                                                                 \
    X(D3DRS_WRAP5, only_default, 0, 0)                                                                                 \
    X(D3DRS_WRAP6, only_default, 0, 0)                                                                                 \
    X(D3DRS_WRAP7, only_default, 0, 0)                                                                                 \
    X(D3DRS_CLIPPING, boolean, dirty_ffp_key, TRUE)                                                                    \
    X(D3DRS_LIGHTING, boolean, dirty_ffp_key, TRUE)                                                                    \
    X(D3DRS_AMBIENT, any, dirty_render_state_uniforms, 0)                                                              \
    X(D3DRS_FOGVERTEXMODE, fog_vertex, dirty_ffp_key, D3DFOG_NONE)                                                     \
    X(D3DRS_COLORVERTEX, boolean, dirty_ffp_key, TRUE)                                                                 \
    X(D3DRS_LOCALVIEWER, boolean, dirty_ffp_key, TRUE)                                                                 \
    X(D3DRS_NORMALIZENORMALS, boolean, dirty_ffp_key, FALSE)                                                           \
    X(D3DRS_DIFFUSEMATERIALSOURCE, mcs, dirty_ffp_key, D3DMCS_COLOR1)                                                  \
    X(D3DRS_SPECULARMATERIALSOURCE, mcs, dirty_ffp_key, D3DMCS_COLOR2)                                                 \
    X(D3DRS_AMBIENTMATERIALSOURCE, mcs, dirty_ffp_key, D3DMCS_MATERIAL)                                                \
    X(D3DRS_EMISSIVEMATERIALSOURCE, mcs, dirty_ffp_key, D3DMCS_MATERIAL)                                               \
    X(D3DRS_VERTEXBLEND, only_default, dirty_ffp_key, D3DVBF_DISABLE)                                                  \
    X(D3DRS_CLIPPLANEENABLE, clip_planes, dirty_ffp_key, 0)                                                            \
    X(D3DRS_SOFTWAREVERTEXPROCESSING, boolean, 0, FALSE)                                                               \
    X(D3DRS_POINTSIZE, only_default, 0, kF1)                                                                           \
    X(D3DRS_POINTSIZE_MIN, any, 0, kF0)                                                                                \
    X(D3DRS_POINTSPRITEENABLE, only_default, 0, FALSE)                                                                 \
    X(D3DRS_POINTSCALEENABLE, only_default, 0, FALSE)                                                                  \
    X(D3DRS_POINTSCALE_A, any, 0, kF1)                                                                                 \
    X(D3DRS_POINTSCALE_B, any, 0, kF0)                                                                                 \
    X(D3DRS_POINTSCALE_C, any, 0, kF0)                                                                                 \
    X(D3DRS_MULTISAMPLEANTIALIAS, boolean, 0, TRUE)                                                                    \
    X(D3DRS_MULTISAMPLEMASK, any, 0, 0xffffffffu)                                                                      \
    X(D3DRS_PATCHEDGESTYLE, only_default, 0, D3DPATCHEDGE_DISCRETE)                                                    \
    X(D3DRS_PATCHSEGMENTS, any, 0, kF1)                                                                                \
    X(D3DRS_DEBUGMONITORTOKEN, any, 0, 0xbaadcafeu) /* as Wine's state init */                                         \
    X(D3DRS_POINTSIZE_MAX, any, 0, kF1)             /* = D3DCAPS8::MaxPointSize (Wine stateblock) */                   \
    X(D3DRS_INDEXEDVERTEXBLENDENABLE, only_default, 0, FALSE)                                                          \
    X(D3DRS_COLORWRITEENABLE, color_write, dirty_write_masks, 0xfu)                                                    \
    X(D3DRS_TWEENFACTOR, any, 0, kF0)                                                                                  \
    X(D3DRS_BLENDOP, blend_op, dirty_blend, D3DBLENDOP_ADD)                                                            \
    X(D3DRS_POSITIONORDER, any, 0, D3DORDER_CUBIC)                                                                     \
    X(D3DRS_NORMALORDER, any, 0, D3DORDER_LINEAR)

struct RsInfo {
    const char *name;
    Rs kind;
    DWORD dirty;
};

RsInfo rs_info(DWORD state)
{
    switch (state) {
#define D3DX_COMPAT_RS_INFO(name, kind, dirty, value)                                                                  \
    case name: return {#name, Rs::kind, static_cast<DWORD>(dirty)};
        D3DX_COMPAT_RENDER_STATES(D3DX_COMPAT_RS_INFO)
#undef D3DX_COMPAT_RS_INFO
    default: return {nullptr, Rs::unknown, 0};
    }
}

// D3D8's CreateDevice defaults (the table's last column); states outside the
// table are 0. ZENABLE is TRUE with an auto depth-stencil.
void default_render_states(DWORD rs[Device8::kRenderStateCount], bool auto_depth)
{
    for (int i = 0; i < Device8::kRenderStateCount; ++i) rs[i] = 0;
#define D3DX_COMPAT_RS_DEFAULT(name, kind, dirty, value) rs[name] = static_cast<DWORD>(value);
    D3DX_COMPAT_RENDER_STATES(D3DX_COMPAT_RS_DEFAULT)
#undef D3DX_COMPAT_RS_DEFAULT
    if (auto_depth) rs[D3DRS_ZENABLE] = D3DZB_TRUE;
}

void default_stage_states(DWORD ts[Device8::kStageStateCount], DWORD stage)
{
    for (int i = 0; i < Device8::kStageStateCount; ++i) ts[i] = 0;
    ts[D3DTSS_COLOROP] = stage == 0 ? D3DTOP_MODULATE : D3DTOP_DISABLE;
    ts[D3DTSS_COLORARG1] = D3DTA_TEXTURE;
    ts[D3DTSS_COLORARG2] = D3DTA_CURRENT;
    ts[D3DTSS_ALPHAOP] = stage == 0 ? D3DTOP_SELECTARG1 : D3DTOP_DISABLE;
    ts[D3DTSS_ALPHAARG1] = D3DTA_TEXTURE;
    ts[D3DTSS_ALPHAARG2] = D3DTA_CURRENT;
    ts[D3DTSS_TEXCOORDINDEX] = stage;
    ts[D3DTSS_ADDRESSU] = D3DTADDRESS_WRAP;
    ts[D3DTSS_ADDRESSV] = D3DTADDRESS_WRAP;
    ts[D3DTSS_ADDRESSW] = D3DTADDRESS_WRAP;
    ts[D3DTSS_MAGFILTER] = D3DTEXF_POINT;
    ts[D3DTSS_MINFILTER] = D3DTEXF_POINT;
    ts[D3DTSS_MIPFILTER] = D3DTEXF_NONE;
    ts[D3DTSS_MAXANISOTROPY] = 1;
    ts[D3DTSS_TEXTURETRANSFORMFLAGS] = D3DTTFF_DISABLE;
    ts[D3DTSS_COLORARG0] = D3DTA_CURRENT;
    ts[D3DTSS_ALPHAARG0] = D3DTA_CURRENT;
    ts[D3DTSS_RESULTARG] = D3DTA_CURRENT;
}

// The value an unsupported ("only_default") state may keep; equivalents included.
bool is_default_value(DWORD state, DWORD value)
{
    DWORD rs[Device8::kRenderStateCount];
    default_render_states(rs, false);
    return rs[state] == value;
}

std::string state_message(const char *name, DWORD value, const char *what)
{
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s = %u (0x%x): %s", name, static_cast<unsigned>(value),
                  static_cast<unsigned>(value), what);
    return buf;
}

bool valid_texture_arg(DWORD arg)
{
    const DWORD select = arg & D3DTA_SELECTMASK;
    return (arg & ~static_cast<DWORD>(D3DTA_SELECTMASK | D3DTA_COMPLEMENT | D3DTA_ALPHAREPLICATE)) == 0 &&
           select <= D3DTA_SPECULAR;
}

bool valid_texture_op(DWORD op) { return op >= D3DTOP_DISABLE && op <= D3DTOP_ADD; }

const char *stage_state_name(DWORD type)
{
    // A macro list: clang-format 14 would indent it as one statement.
    // clang-format off
    switch (type) {
#define TSS(n) case n: return #n;
        TSS(D3DTSS_COLOROP) TSS(D3DTSS_COLORARG1) TSS(D3DTSS_COLORARG2) TSS(D3DTSS_ALPHAOP)
        TSS(D3DTSS_ALPHAARG1) TSS(D3DTSS_ALPHAARG2) TSS(D3DTSS_BUMPENVMAT00) TSS(D3DTSS_BUMPENVMAT01)
        TSS(D3DTSS_BUMPENVMAT10) TSS(D3DTSS_BUMPENVMAT11) TSS(D3DTSS_TEXCOORDINDEX) TSS(D3DTSS_ADDRESSU)
        TSS(D3DTSS_ADDRESSV) TSS(D3DTSS_BORDERCOLOR) TSS(D3DTSS_MAGFILTER) TSS(D3DTSS_MINFILTER)
        TSS(D3DTSS_MIPFILTER) TSS(D3DTSS_MIPMAPLODBIAS) TSS(D3DTSS_MAXMIPLEVEL) TSS(D3DTSS_MAXANISOTROPY)
        TSS(D3DTSS_BUMPENVLSCALE) TSS(D3DTSS_BUMPENVLOFFSET) TSS(D3DTSS_TEXTURETRANSFORMFLAGS)
        TSS(D3DTSS_ADDRESSW) TSS(D3DTSS_COLORARG0) TSS(D3DTSS_ALPHAARG0) TSS(D3DTSS_RESULTARG)
#undef TSS
    default: return nullptr;
    }
    // clang-format on
}

// Index into draw_.texture for D3DTS_TEXTURE0..1, -1 otherwise.
int texture_transform_index(D3DTRANSFORMSTATETYPE state)
{
    if (state == D3DTS_TEXTURE0) return 0;
    if (state == D3DTS_TEXTURE1) return 1;
    return -1;
}

void multiply(const D3DMATRIX &a, const D3DMATRIX &b, D3DMATRIX *out)
{
    D3DMATRIX r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            float s = 0.0f;
            for (int k = 0; k < 4; ++k) s += a.m[i][k] * b.m[k][j];
            r.m[i][j] = s;
        }
    *out = r;
}

} // namespace

bool is_d3d8_render_state(DWORD state)
{
    return state < Device8::kRenderStateCount && rs_info(state).kind != Rs::unknown;
}

bool is_d3d8_stage_state(DWORD type) { return type < Device8::kStageStateCount && stage_state_name(type) != nullptr; }

// ---------------------------------------------------------------- lifetime

void Device8::init_draw_state()
{
    draw_ = DrawState();
    draw_.world = draw_.view = draw_.projection = kIdentity;
    for (D3DMATRIX &t : draw_.texture) t = kIdentity;
    default_render_states(draw_.render_states, present_parameters_.EnableAutoDepthStencil != FALSE);
    for (DWORD s = 0; s < kStageCount; ++s) default_stage_states(draw_.stage_states[s], s);
    dirty_ = dirty_all;
}

void Device8::reset_draw_state()
{
    // Bindings go first (they may be the last references on released resources).
    for (Texture8 *&t : draw_.textures) {
        Texture8 *old = t;
        t = nullptr;
        if (old) old->release_internal_ref();
    }
    set_stream0(nullptr, 0);
    set_indices(nullptr, 0);
    init_draw_state();
}

void Device8::release_draw_state()
{
    for (Texture8 *&t : draw_.textures) {
        Texture8 *old = t;
        t = nullptr;
        if (old) old->release_internal_ref();
    }
    set_stream0(nullptr, 0);
    set_indices(nullptr, 0);
}

// ---------------------------------------------------------------- transforms

HRESULT STDMETHODCALLTYPE Device8::SetTransform(D3DTRANSFORMSTATETYPE State, CONST D3DMATRIX *pMatrix)
{
    static const char *const fn = "IDirect3DDevice8::SetTransform";
    if (!pMatrix) return report_invalid_call(fn, "NULL pMatrix");
    const int t = texture_transform_index(State);
    if (recording_) {
        for (int i = 0; i < StateBlock::kTransforms; ++i)
            if (state_block_transform(i) == State) {
                recording_->contained_transforms[i] = true;
                recording_->transforms[i] = *pMatrix;
                return D3D_OK;
            }
        return report_unsupported(fn, "this transform state (supported: WORLD, VIEW, PROJECTION, TEXTURE0..1)");
    }
    if (State == D3DTS_WORLD)
        draw_.world = *pMatrix;
    else if (State == D3DTS_VIEW)
        draw_.view = *pMatrix;
    else if (State == D3DTS_PROJECTION)
        draw_.projection = *pMatrix;
    else if (t >= 0)
        draw_.texture[t] = *pMatrix;
    else
        return report_unsupported(fn, "this transform state (supported: WORLD, VIEW, PROJECTION, TEXTURE0..1)");
    dirty_ |= dirty_transforms;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetTransform(D3DTRANSFORMSTATETYPE State, D3DMATRIX *pMatrix)
{
    static const char *const fn = "IDirect3DDevice8::GetTransform";
    if (!pMatrix) return report_invalid_call(fn, "NULL pMatrix");
    const int t = texture_transform_index(State);
    if (State == D3DTS_WORLD)
        *pMatrix = draw_.world;
    else if (State == D3DTS_VIEW)
        *pMatrix = draw_.view;
    else if (State == D3DTS_PROJECTION)
        *pMatrix = draw_.projection;
    else if (t >= 0)
        *pMatrix = draw_.texture[t];
    else
        return report_unsupported(fn, "this transform state (supported: WORLD, VIEW, PROJECTION, TEXTURE0..1)");
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::MultiplyTransform(D3DTRANSFORMSTATETYPE State, CONST D3DMATRIX *pMatrix)
{
    static const char *const fn = "IDirect3DDevice8::MultiplyTransform";
    if (!pMatrix) return report_invalid_call(fn, "NULL pMatrix");
    D3DMATRIX current;
    const HRESULT hr = GetTransform(State, &current);
    if (FAILED(hr)) return hr;
    // D3D8: the new matrix is pMatrix * current (the SDK: "multiplies ... by the
    // specified matrix": M' = M_in * M_current in row-vector order).
    D3DMATRIX r;
    multiply(*pMatrix, current, &r);
    // As Wine's d3d8 implements it: MultiplyTransform changes
    // the device's transform even while a state block is being recorded, and
    // is not recorded.
    std::unique_ptr<StateBlock> recording = std::move(recording_);
    const HRESULT set = SetTransform(State, &r);
    recording_ = std::move(recording);
    return set;
}

// ---------------------------------------------------------------- render states

HRESULT Device8::set_render_state_checked(const char *fn, D3DRENDERSTATETYPE State, DWORD Value)
{
    const DWORD index = static_cast<DWORD>(State);
    const RsInfo info = index < kRenderStateCount ? rs_info(index) : RsInfo{nullptr, Rs::unknown, 0};
    if (info.kind == Rs::unknown) {
        char buf[80];
        std::snprintf(buf, sizeof buf, "render state %u is not a D3D8 render state", static_cast<unsigned>(index));
        return report_invalid_call(fn, buf);
    }
    GLenum e;
    bool ok = true;
    const char *allowed = "";
    switch (info.kind) {
    case Rs::unknown:
    case Rs::any:
    case Rs::boolean: break;
    case Rs::cmp:
        ok = gl_compare_func_from_d3d(Value, &e);
        allowed = "not a D3DCMPFUNC";
        break;
    case Rs::blend:
        ok = gl_blend_factor_from_d3d(Value, &e) || Value == D3DBLEND_BOTHSRCALPHA || Value == D3DBLEND_BOTHINVSRCALPHA;
        if (ok && State == D3DRS_DESTBLEND && Value == D3DBLEND_SRCALPHASAT) ok = false;
        allowed = "not a supported D3DBLEND";
        break;
    case Rs::blend_op:
        ok = gl_blend_equation_from_d3d(Value, &e);
        allowed = "not a D3DBLENDOP";
        break;
    case Rs::stencil_op:
        ok = gl_stencil_op_from_d3d(Value, &e);
        allowed = "not a D3DSTENCILOP";
        break;
    case Rs::cull:
        ok = Value >= D3DCULL_NONE && Value <= D3DCULL_CCW;
        allowed = "not a D3DCULL";
        break;
    case Rs::fill:
        ok = gl_polygon_mode_from_d3d_fill(Value, &e);
        allowed = "not a D3DFILLMODE";
        break;
    case Rs::shade:
        ok = Value == D3DSHADE_FLAT || Value == D3DSHADE_GOURAUD;
        allowed = "is not supported (FLAT, GOURAUD)";
        break;
    case Rs::zenable:
        ok = Value == D3DZB_FALSE || Value == D3DZB_TRUE;
        allowed = "is not supported (FALSE, TRUE; no w-buffer)";
        break;
    case Rs::mcs:
        ok = Value <= D3DMCS_COLOR2;
        allowed = "not a D3DMATERIALCOLORSOURCE";
        break;
    case Rs::fog_vertex:
        ok = Value == D3DFOG_NONE || Value == D3DFOG_LINEAR;
        allowed = "is not supported (NONE, LINEAR)";
        break;
    case Rs::clip_planes:
        // D3D8 stores any value (Wine's d3d8 test_clip_planes_limits); bits
        // above plane 5 (MaxUserClipPlanes 6) are ignored when drawing.
        ok = true;
        break;
    case Rs::color_write:
        ok = (Value & ~0xfu) == 0;
        allowed = "has bits other than RED|GREEN|BLUE|ALPHA";
        break;
    case Rs::only_default:
        ok = is_default_value(index, Value);
        allowed = "is not supported (only the default)";
        break;
    }
    if (!ok) return report_unsupported(fn, state_message(info.name, Value, allowed).c_str());
    if (recording_) {
        recording_->contained_rs[index] = true;
        recording_->rs[index] = Value;
        return D3D_OK;
    }
    if (draw_.render_states[index] == Value) return D3D_OK;
    draw_.render_states[index] = Value;
    dirty_ |= info.dirty;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::SetRenderState(D3DRENDERSTATETYPE State, DWORD Value)
{
    return set_render_state_checked("IDirect3DDevice8::SetRenderState", State, Value);
}

HRESULT STDMETHODCALLTYPE Device8::GetRenderState(D3DRENDERSTATETYPE State, DWORD *pValue)
{
    static const char *const fn = "IDirect3DDevice8::GetRenderState";
    if (!pValue) return report_invalid_call(fn, "NULL pValue");
    const DWORD index = static_cast<DWORD>(State);
    if (index >= kRenderStateCount || rs_info(index).kind == Rs::unknown)
        return report_invalid_call(fn, "not a D3D8 render state");
    *pValue = draw_.render_states[index];
    return D3D_OK;
}

// ---------------------------------------------------------------- material, lights, clip planes

HRESULT STDMETHODCALLTYPE Device8::SetMaterial(CONST D3DMATERIAL8 *pMaterial)
{
    if (!pMaterial) return report_invalid_call("IDirect3DDevice8::SetMaterial", "NULL pMaterial");
    if (recording_) {
        recording_->contained_material = true;
        recording_->material = *pMaterial;
        return D3D_OK;
    }
    draw_.material = *pMaterial;
    dirty_ |= dirty_material;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetMaterial(D3DMATERIAL8 *pMaterial)
{
    if (!pMaterial) return report_invalid_call("IDirect3DDevice8::GetMaterial", "NULL pMaterial");
    *pMaterial = draw_.material;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::SetLight(DWORD Index, CONST D3DLIGHT8 *pLight)
{
    static const char *const fn = "IDirect3DDevice8::SetLight";
    if (!pLight) return report_invalid_call(fn, "NULL pLight");
    if (pLight->Type < D3DLIGHT_POINT || pLight->Type > D3DLIGHT_DIRECTIONAL)
        return report_invalid_call(fn, "Type is not a D3DLIGHTTYPE");
    // Every member after Type is a float; NaN and infinity would pass the range
    // checks below (NaN compares false) and light every vertex with NaN.
    {
        const D3DLIGHT8 &l = *pLight;
        const float members[] = {l.Diffuse.r,    l.Diffuse.g,    l.Diffuse.b,    l.Diffuse.a,  l.Specular.r,
                                 l.Specular.g,   l.Specular.b,   l.Specular.a,   l.Ambient.r,  l.Ambient.g,
                                 l.Ambient.b,    l.Ambient.a,    l.Position.x,   l.Position.y, l.Position.z,
                                 l.Direction.x,  l.Direction.y,  l.Direction.z,  l.Range,      l.Falloff,
                                 l.Attenuation0, l.Attenuation1, l.Attenuation2, l.Theta,      l.Phi};
        for (float f : members)
            if (!std::isfinite(f)) return report_invalid_call(fn, "a non-finite (NaN or infinite) member");
    }
    // D3D8 documents Range >= 0, 0 <= Theta <= Phi <= pi.
    if (pLight->Type != D3DLIGHT_DIRECTIONAL && pLight->Range < 0.0f)
        return report_invalid_call(fn, "Range < 0 for a point or spot light");
    // Wine's wined3d_device_set_light (checked against native): negative attenuation is invalid.
    if (pLight->Type != D3DLIGHT_DIRECTIONAL &&
        (pLight->Attenuation0 < 0.0f || pLight->Attenuation1 < 0.0f || pLight->Attenuation2 < 0.0f))
        return report_invalid_call(fn, "negative Attenuation0/1/2 for a point or spot light");
    if (pLight->Type == D3DLIGHT_SPOT && (pLight->Theta < 0.0f || pLight->Phi < 0.0f || pLight->Theta > pLight->Phi ||
                                          pLight->Phi > 3.14159265358979f + 1e-6f))
        return report_invalid_call(fn, "spot light needs 0 <= Theta <= Phi <= pi");
    if (recording_) {
        StateBlock::Light &e = recording_->lights[Index];
        e.has_light = true;
        e.light = *pLight;
        return D3D_OK;
    }
    auto it = draw_.lights.find(Index);
    if (it == draw_.lights.end())
        draw_.lights.emplace(Index, LightSlot{*pLight, false});
    else
        it->second.light = *pLight;
    // The light's type is part of the key.
    dirty_ |= dirty_lights | dirty_ffp_key;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetLight(DWORD Index, D3DLIGHT8 *pLight)
{
    static const char *const fn = "IDirect3DDevice8::GetLight";
    if (!pLight) return report_invalid_call(fn, "NULL pLight");
    auto it = draw_.lights.find(Index);
    if (it == draw_.lights.end()) return report_invalid_call(fn, "no light was set at this Index");
    *pLight = it->second.light;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::LightEnable(DWORD Index, BOOL Enable)
{
    if (recording_) {
        StateBlock::Light &e = recording_->lights[Index];
        e.has_enable = true;
        e.enabled = Enable != FALSE;
        return D3D_OK;
    }
    auto it = draw_.lights.find(Index);
    if (it == draw_.lights.end()) {
        // D3D8: enabling an unset light creates the default one: a white
        // directional light along +z.
        D3DLIGHT8 l = {};
        l.Type = D3DLIGHT_DIRECTIONAL;
        l.Diffuse.r = l.Diffuse.g = l.Diffuse.b = 1.0f;
        l.Direction.z = 1.0f;
        it = draw_.lights.emplace(Index, LightSlot{l, false}).first;
    }
    const bool enable = Enable != FALSE;
    // D3D8 accepts more than MaxActiveLights enabled lights here; drawing
    // with more than 8 (and LIGHTING on) is refused by build_key().
    if (it->second.enabled != enable) {
        it->second.enabled = enable;
        dirty_ |= dirty_lights | dirty_ffp_key;
    }
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetLightEnable(DWORD Index, BOOL *pEnable)
{
    static const char *const fn = "IDirect3DDevice8::GetLightEnable";
    if (!pEnable) return report_invalid_call(fn, "NULL pEnable");
    auto it = draw_.lights.find(Index);
    if (it == draw_.lights.end()) return report_invalid_call(fn, "no light was set at this Index");
    // D3D8 reports an enabled light as 128, not 1 (Wine's wined3d does the same).
    *pEnable = it->second.enabled ? 128 : FALSE;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::SetClipPlane(DWORD Index, CONST float *pPlane)
{
    static const char *const fn = "IDirect3DDevice8::SetClipPlane";
    if (!pPlane) return report_invalid_call(fn, "NULL pPlane");
    if (Index >= static_cast<DWORD>(kClipPlanes)) return report_invalid_call(fn, "Index >= MaxUserClipPlanes (6)");
    if (recording_) {
        recording_->contained_clip_planes[Index] = true;
        for (int i = 0; i < 4; ++i) recording_->clip_planes[Index][i] = pPlane[i];
        return D3D_OK;
    }
    for (int i = 0; i < 4; ++i) draw_.clip_planes[Index][i] = pPlane[i];
    dirty_ |= dirty_clip_planes;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetClipPlane(DWORD Index, float *pPlane)
{
    static const char *const fn = "IDirect3DDevice8::GetClipPlane";
    if (!pPlane) return report_invalid_call(fn, "NULL pPlane");
    if (Index >= static_cast<DWORD>(kClipPlanes)) return report_invalid_call(fn, "Index >= MaxUserClipPlanes (6)");
    for (int i = 0; i < 4; ++i) pPlane[i] = draw_.clip_planes[Index][i];
    return D3D_OK;
}

// ---------------------------------------------------------------- textures and stages

HRESULT STDMETHODCALLTYPE Device8::SetTexture(DWORD Stage, IDirect3DBaseTexture8 *pTexture)
{
    static const char *const fn = "IDirect3DDevice8::SetTexture";
    if (Stage >= static_cast<DWORD>(kStageCount)) return report_invalid_call(fn, "Stage >= 8");
    if (Stage >= static_cast<DWORD>(kTextureStages)) {
        if (pTexture) return report_unsupported(fn, "a texture on stage 2..7 (MaxSimultaneousTextures = 2)");
        return D3D_OK;
    }
    Texture8 *t = nullptr;
    if (pTexture) {
        if (pTexture->GetType() != D3DRTYPE_TEXTURE) return report_unsupported(fn, "cube and volume textures");
        t = static_cast<Texture8 *>(pTexture);
        if (t->device() != this) return report_invalid_call(fn, "the texture belongs to another device");
        if (t->pool() == D3DPOOL_SYSTEMMEM)
            return report_invalid_call(fn, "a D3DPOOL_SYSTEMMEM texture cannot be used for drawing");
    }
    if (recording_) {
        recording_->contained_textures[Stage] = true;
        recording_->set_texture(static_cast<int>(Stage), t);
        return D3D_OK;
    }
    Texture8 *old = draw_.textures[Stage];
    if (old == t) return D3D_OK;
    // D3D8 keeps bound textures alive without a public reference (as the
    // render-target binding does).
    if (t) t->add_internal_ref();
    draw_.textures[Stage] = t;
    dirty_ |= dirty_textures | dirty_ffp_key | dirty_samplers;
    if (old) old->release_internal_ref();
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetTexture(DWORD Stage, IDirect3DBaseTexture8 **ppTexture)
{
    static const char *const fn = "IDirect3DDevice8::GetTexture";
    if (!ppTexture) return report_invalid_call(fn, "NULL ppTexture");
    if (Stage >= static_cast<DWORD>(kStageCount)) {
        *ppTexture = nullptr;
        return report_invalid_call(fn, "Stage >= 8");
    }
    Texture8 *t = Stage < static_cast<DWORD>(kTextureStages) ? draw_.textures[Stage] : nullptr;
    if (t) t->AddRef();
    *ppTexture = t;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::SetTextureStageState(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD Value)
{
    static const char *const fn = "IDirect3DDevice8::SetTextureStageState";
    if (Stage >= static_cast<DWORD>(kStageCount)) return report_invalid_call(fn, "Stage >= 8");
    const char *name = static_cast<DWORD>(Type) < kStageStateCount ? stage_state_name(Type) : nullptr;
    if (!name) return report_invalid_call(fn, "not a D3D8 texture stage state");
    char label[64];
    std::snprintf(label, sizeof label, "%s[%u]", name, static_cast<unsigned>(Stage));
    DWORD dirty = 0;
    bool ok = true;
    const char *allowed = "";
    GLenum e;
    std::string err;
    ffp::FfpStageKey scratch = {};
    switch (Type) {
    case D3DTSS_COLOROP:
    case D3DTSS_ALPHAOP:
        ok = valid_texture_op(Value);
        allowed = "is not supported (DISABLE, SELECTARG1/2, MODULATE, MODULATE2X/4X, ADD)";
        dirty = dirty_ffp_key;
        break;
    case D3DTSS_COLORARG1:
    case D3DTSS_COLORARG2:
    case D3DTSS_ALPHAARG1:
    case D3DTSS_ALPHAARG2:
        ok = valid_texture_arg(Value);
        allowed = "is not supported (DIFFUSE, CURRENT, TEXTURE, TFACTOR, SPECULAR [| COMPLEMENT | ALPHAREPLICATE])";
        dirty = dirty_ffp_key;
        break;
    case D3DTSS_TEXCOORDINDEX:
        ok = ffp::set_texcoord_index(scratch, Value, &err);
        dirty = dirty_ffp_key;
        break;
    case D3DTSS_TEXTURETRANSFORMFLAGS:
        ok = ffp::set_texture_transform_flags(scratch, Value, &err);
        dirty = dirty_ffp_key;
        break;
    case D3DTSS_RESULTARG:
        ok = Value == D3DTA_CURRENT;
        allowed = "is not supported (CURRENT only)";
        dirty = dirty_ffp_key;
        break;
    case D3DTSS_ADDRESSU:
    case D3DTSS_ADDRESSV:
        ok = gl_wrap_from_d3d_address(Value, &e);
        allowed = "not a D3DTEXTUREADDRESS";
        dirty = dirty_samplers;
        break;
    case D3DTSS_MAGFILTER:
    case D3DTSS_MINFILTER:
        ok = gl_mag_filter_from_d3d(Value, &e);
        allowed = "is not supported (POINT, LINEAR, ANISOTROPIC)";
        dirty = dirty_samplers;
        break;
    case D3DTSS_MIPFILTER:
        ok = Value == D3DTEXF_NONE || Value == D3DTEXF_POINT || Value == D3DTEXF_LINEAR;
        allowed = "is not supported (NONE, POINT, LINEAR)";
        dirty = dirty_samplers;
        break;
    case D3DTSS_BORDERCOLOR:
    case D3DTSS_MAXANISOTROPY:
    case D3DTSS_MIPMAPLODBIAS:
    case D3DTSS_MAXMIPLEVEL: dirty = dirty_samplers; break;
    default: break; // bump-mapping values, ADDRESSW, ARG0s: stored, not read by the supported ops
    }
    if (!ok) {
        if (!err.empty()) return report_unsupported(fn, err.c_str());
        return report_unsupported(fn, state_message(label, Value, allowed).c_str());
    }
    if (recording_) {
        recording_->contained_tss[Stage][Type] = true;
        recording_->tss[Stage][Type] = Value;
        return D3D_OK;
    }
    DWORD &slot = draw_.stage_states[Stage][Type];
    if (slot == Value) return D3D_OK;
    slot = Value;
    dirty_ |= dirty;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetTextureStageState(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD *pValue)
{
    static const char *const fn = "IDirect3DDevice8::GetTextureStageState";
    if (!pValue) return report_invalid_call(fn, "NULL pValue");
    if (Stage >= static_cast<DWORD>(kStageCount)) return report_invalid_call(fn, "Stage >= 8");
    if (static_cast<DWORD>(Type) >= kStageStateCount || !stage_state_name(Type))
        return report_invalid_call(fn, "not a D3D8 texture stage state");
    *pValue = draw_.stage_states[Stage][Type];
    return D3D_OK;
}

// ---------------------------------------------------------------- vertex format, streams, buffers

HRESULT STDMETHODCALLTYPE Device8::SetVertexShader(DWORD Handle)
{
    static const char *const fn = "IDirect3DDevice8::SetVertexShader";
    // D3D8: values above 0xF0000000... are CreateVertexShader handles; none exist here.
    if (Handle > 0xffffu) return report_invalid_call(fn, "not an FVF (programmable vertex shaders are not supported)");
    // 0 (the default: no vertex shader) is accepted, as D3D8 (Wine's d3d8
    // stateblock test sets it back); a draw with it is refused (no FVF).
    const std::string err = Handle == 0 ? std::string() : ffp::validate_fvf(Handle);
    if (!err.empty()) return report_unsupported(fn, err.c_str());
    if (recording_) {
        recording_->contained_fvf = true;
        recording_->fvf = Handle;
        return D3D_OK;
    }
    if (draw_.fvf != Handle) {
        draw_.fvf = Handle;
        dirty_ |= dirty_ffp_key | dirty_depth; // the position type decides the depth clamp
    }
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetVertexShader(DWORD *pHandle)
{
    if (!pHandle) return report_invalid_call("IDirect3DDevice8::GetVertexShader", "NULL pHandle");
    *pHandle = draw_.fvf;
    return D3D_OK;
}

void Device8::set_stream0(VertexBuffer8 *vb, UINT stride)
{
    VertexBuffer8 *old = draw_.stream0;
    if (vb) vb->add_internal_ref();
    draw_.stream0 = vb;
    draw_.stream0_stride = stride;
    if (old) old->release_internal_ref();
}

void Device8::set_indices(IndexBuffer8 *ib, UINT base)
{
    IndexBuffer8 *old = draw_.indices;
    if (ib) ib->add_internal_ref();
    draw_.indices = ib;
    draw_.base_vertex_index = base;
    if (old) old->release_internal_ref();
}

HRESULT STDMETHODCALLTYPE Device8::SetStreamSource(UINT StreamNumber, IDirect3DVertexBuffer8 *pStreamData, UINT Stride)
{
    static const char *const fn = "IDirect3DDevice8::SetStreamSource";
    if (StreamNumber >= 16) return report_invalid_call(fn, "StreamNumber >= 16");
    if (StreamNumber != 0) return report_unsupported(fn, "streams other than 0 (MaxStreams = 1)");
    VertexBuffer8 *vb = static_cast<VertexBuffer8 *>(pStreamData);
    if (vb && vb->device() != this) return report_invalid_call(fn, "the vertex buffer belongs to another device");
    // D3D8: unbinding (NULL) keeps the stride GetStreamSource reports.
    const UINT stride = vb ? Stride : draw_.stream0_stride;
    if (recording_) return record_stream0(vb, stride);
    set_stream0(vb, stride);
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetStreamSource(UINT StreamNumber, IDirect3DVertexBuffer8 **ppStreamData,
                                                   UINT *pStride)
{
    static const char *const fn = "IDirect3DDevice8::GetStreamSource";
    if (!ppStreamData || !pStride) return report_invalid_call(fn, "NULL ppStreamData or pStride");
    if (StreamNumber >= 16) return report_invalid_call(fn, "StreamNumber >= 16");
    VertexBuffer8 *vb = StreamNumber == 0 ? draw_.stream0 : nullptr;
    if (vb) vb->AddRef();
    *ppStreamData = vb;
    *pStride = StreamNumber == 0 ? draw_.stream0_stride : 0;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::SetIndices(IDirect3DIndexBuffer8 *pIndexData, UINT BaseVertexIndex)
{
    static const char *const fn = "IDirect3DDevice8::SetIndices";
    IndexBuffer8 *ib = static_cast<IndexBuffer8 *>(pIndexData);
    if (ib && ib->device() != this) return report_invalid_call(fn, "the index buffer belongs to another device");
    if (recording_) {
        recording_->contained_indices = true;
        recording_->set_indices(ib, BaseVertexIndex);
        return D3D_OK;
    }
    set_indices(ib, BaseVertexIndex);
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::GetIndices(IDirect3DIndexBuffer8 **ppIndexData, UINT *pBaseVertexIndex)
{
    static const char *const fn = "IDirect3DDevice8::GetIndices";
    if (!ppIndexData || !pBaseVertexIndex) return report_invalid_call(fn, "NULL ppIndexData or pBaseVertexIndex");
    if (draw_.indices) draw_.indices->AddRef();
    *ppIndexData = draw_.indices;
    *pBaseVertexIndex = draw_.base_vertex_index;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::CreateVertexBuffer(UINT Length, DWORD Usage, DWORD FVF, D3DPOOL Pool,
                                                      IDirect3DVertexBuffer8 **ppVertexBuffer)
{
    static const char *const fn = "IDirect3DDevice8::CreateVertexBuffer";
    if (!ppVertexBuffer) return report_invalid_call(fn, "NULL ppVertexBuffer");
    *ppVertexBuffer = nullptr;
    if (Length == 0) return report_invalid_call(fn, "Length is 0");
    if (Pool != D3DPOOL_DEFAULT && Pool != D3DPOOL_MANAGED && Pool != D3DPOOL_SYSTEMMEM)
        return report_invalid_call(fn, "Pool is not DEFAULT, MANAGED or SYSTEMMEM");
    const DWORD known = D3DUSAGE_WRITEONLY | D3DUSAGE_DYNAMIC | D3DUSAGE_SOFTWAREPROCESSING | D3DUSAGE_DONOTCLIP |
                        D3DUSAGE_POINTS | D3DUSAGE_RTPATCHES | D3DUSAGE_NPATCHES;
    if (Usage & ~known) return report_invalid_call(fn, "Usage has flags a vertex buffer cannot have");
    // D3D8: the FVF only describes the buffer (ProcessVertices); 0 is valid.
    if (FVF) {
        const std::string err = ffp::validate_fvf(FVF);
        if (!err.empty()) return report_unsupported(fn, err.c_str());
    }
    const HRESULT sized = check_resource_bytes(fn, "a vertex buffer", Length,
                                               Pool == D3DPOOL_SYSTEMMEM ? E_OUTOFMEMORY : D3DERR_OUTOFVIDEOMEMORY);
    if (FAILED(sized)) return sized;
    make_current();
    VertexBuffer8 *vb = VertexBuffer8::create(this, Length, Usage, FVF, Pool);
    if (!vb) return D3DERR_OUTOFVIDEOMEMORY;
    *ppVertexBuffer = vb;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::CreateIndexBuffer(UINT Length, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool,
                                                     IDirect3DIndexBuffer8 **ppIndexBuffer)
{
    static const char *const fn = "IDirect3DDevice8::CreateIndexBuffer";
    if (!ppIndexBuffer) return report_invalid_call(fn, "NULL ppIndexBuffer");
    *ppIndexBuffer = nullptr;
    if (Length == 0) return report_invalid_call(fn, "Length is 0");
    if (Format != D3DFMT_INDEX16 && Format != D3DFMT_INDEX32)
        return report_invalid_call(fn, "Format is not D3DFMT_INDEX16 or D3DFMT_INDEX32");
    if (Pool != D3DPOOL_DEFAULT && Pool != D3DPOOL_MANAGED && Pool != D3DPOOL_SYSTEMMEM)
        return report_invalid_call(fn, "Pool is not DEFAULT, MANAGED or SYSTEMMEM");
    const DWORD known = D3DUSAGE_WRITEONLY | D3DUSAGE_DYNAMIC | D3DUSAGE_SOFTWAREPROCESSING | D3DUSAGE_DONOTCLIP |
                        D3DUSAGE_POINTS | D3DUSAGE_RTPATCHES | D3DUSAGE_NPATCHES;
    if (Usage & ~known) return report_invalid_call(fn, "Usage has flags an index buffer cannot have");
    const HRESULT sized = check_resource_bytes(fn, "an index buffer", Length,
                                               Pool == D3DPOOL_SYSTEMMEM ? E_OUTOFMEMORY : D3DERR_OUTOFVIDEOMEMORY);
    if (FAILED(sized)) return sized;
    make_current();
    IndexBuffer8 *ib = IndexBuffer8::create(this, Length, Usage, Format, Pool);
    if (!ib) return D3DERR_OUTOFVIDEOMEMORY;
    *ppIndexBuffer = ib;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::ValidateDevice(DWORD *pNumPasses)
{
    static const char *const fn = "IDirect3DDevice8::ValidateDevice";
    if (!pNumPasses) return report_invalid_call(fn, "NULL pNumPasses");
    ffp::FfpKey key;
    const std::string err = build_current_key(&key);
    *pNumPasses = err.empty() ? 1 : 0;
    return err.empty() ? D3D_OK : report_unsupported(fn, err.c_str());
}

} // namespace d3dx_compat
