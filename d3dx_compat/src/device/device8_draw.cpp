// IDirect3DDevice8: Draw* and the draw-time hand-over of the D3D state to the
// renderer. The recipe is docs/fixed-function.md's: key -> cached program,
// FfpUniforms -> the uniform block, a VAO per FVF; only the dirty groups of
// D3D state are translated (through the bridge) into the renderer's structs.
#include <cstring>
#include <string>
#include <vector>

#include "backend/ffp_state.h"
#include "bridge/gl_bridge.h"
#include "device/device8.h"
#include "device/diagnostics.h"
#include "device/index_buffer8.h"
#include "device/surface8.h"
#include "device/texture8.h"
#include "device/vertex_buffer8.h"
#include "headless.h"

namespace d3dx_compat {

namespace {
// With GL_UPPER_LEFT clip control (bridge), D3D's NDC y is GL's: y_flip = +1
// in docs/fixed-function.md's terms.
constexpr float kYFlip = 1.0f;

float bits_float(DWORD d)
{
    float f;
    std::memcpy(&f, &d, sizeof f);
    return f;
}
} // namespace

std::string Device8::build_current_key(ffp::FfpKey *out)
{
    if (draw_.fvf == 0) return "no vertex format: call SetVertexShader(FVF) first";
    const uint32_t *stages[kStageCount];
    for (int s = 0; s < kStageCount; ++s) stages[s] = draw_.stage_states[s];
    bool bound[kStageCount] = {};
    Texture8 *rt_texture = state_.render_target ? state_.render_target->container() : nullptr;
    for (int s = 0; s < kTextureStages; ++s) {
        rt_texture_unbound_[s] = draw_.textures[s] && draw_.textures[s] == rt_texture;
        bound[s] = draw_.textures[s] && !rt_texture_unbound_[s];
    }
    // All enabled lights: build_key() refuses more than 8 with LIGHTING on.
    std::vector<uint32_t> light_types;
    for (const auto &l : draw_.lights)
        if (l.second.enabled) light_types.push_back(l.second.light.Type);
    const int n = static_cast<int>(light_types.size());
    ffp::FfpStateView view = {};
    view.fvf = draw_.fvf;
    view.render_states = draw_.render_states;
    view.render_state_count = kRenderStateCount;
    view.stage_states = stages;
    view.stage_state_count = kStageStateCount;
    view.stage_count = kStageCount;
    view.texture_bound = bound;
    view.enabled_light_types = light_types.data();
    view.enabled_light_count = n;
    return ffp::build_key(view, out);
}

void Device8::bind_render_targets()
{
    make_current();
    if (dirty_ & dirty_framebuffer) {
        Surface8 *rt = state_.render_target;
        Surface8 *ds = state_.depth_stencil;
        GlRenderTargets t;
        if (rt) {
            t.color_texture = rt->gl_name();
            t.color_level = rt->gl_level();
            t.color_serial = rt->serial();
        }
        if (ds) {
            GlPixelFormat f;
            gl_pixel_format_from_d3d(ds->desc().Format, &f);
            t.depth_renderbuffer = ds->gl_name();
            t.depth_has_stencil = f.stencil;
            t.depth_serial = ds->serial();
        }
        renderer_->set_render_targets(current_fbo_, t);
        dirty_ &= ~static_cast<uint32_t>(dirty_framebuffer);
    }
    if (dirty_ & dirty_viewport) {
        renderer_->set_viewport({gl_viewport_from_d3d(state_.viewport), state_.viewport.MinZ, state_.viewport.MaxZ});
        dirty_ &= ~static_cast<uint32_t>(dirty_viewport);
    }
}

void Device8::flush_samplers()
{
    for (int s = 0; s < kTextureStages; ++s) {
        const DWORD *ts = draw_.stage_states[s];
        GlSamplerState v;
        GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT, mag = GL_NEAREST, min = GL_NEAREST;
        gl_wrap_from_d3d_address(ts[D3DTSS_ADDRESSU], &wrap_s);
        gl_wrap_from_d3d_address(ts[D3DTSS_ADDRESSV], &wrap_t);
        gl_mag_filter_from_d3d(ts[D3DTSS_MAGFILTER], &mag);
        DWORD mip = ts[D3DTSS_MIPFILTER];
        // A one-level texture has no mips to read: NONE avoids an incomplete texture.
        if (draw_.textures[s] && draw_.textures[s]->GetLevelCount() <= 1) mip = D3DTEXF_NONE;
        gl_min_filter_from_d3d(ts[D3DTSS_MINFILTER], mip, &min);
        v.wrap_s = static_cast<GLint>(wrap_s);
        v.wrap_t = static_cast<GLint>(wrap_t);
        v.mag = static_cast<GLint>(mag);
        v.min = static_cast<GLint>(min);
        gl_rgba_from_d3d_color(ts[D3DTSS_BORDERCOLOR], v.border);
        const bool aniso = ts[D3DTSS_MAGFILTER] == D3DTEXF_ANISOTROPIC || ts[D3DTSS_MINFILTER] == D3DTEXF_ANISOTROPIC;
        float max_aniso = static_cast<float>(ts[D3DTSS_MAXANISOTROPY]);
        if (max_aniso < 1.0f) max_aniso = 1.0f;
        if (max_aniso > 16.0f) max_aniso = 16.0f;
        v.anisotropy = aniso ? max_aniso : 1.0f;
        std::memcpy(&v.lod_bias, &ts[D3DTSS_MIPMAPLODBIAS], sizeof v.lod_bias);
        // D3D8 MAXMIPLEVEL: the most detailed level used.
        v.min_lod = static_cast<float>(ts[D3DTSS_MAXMIPLEVEL]);
        renderer_->set_sampler(s, v);
    }
}

void Device8::flush_textures(const char *fn)
{
    for (int s = 0; s < kTextureStages; ++s) {
        Texture8 *t = draw_.textures[s];
        if (t && rt_texture_unbound_[s]) {
            // Sampling the texture being rendered into gives garbage on GL;
            // D3D8 calls it undefined. Draw as if the stage had no texture.
            report_unsupported(fn,
                               "drawing with the current render target's texture bound to a stage "
                               "(the stage is drawn as if no texture were set)",
                               D3D_OK);
            t = nullptr;
        }
        renderer_->set_texture(s, t ? t->gl_name() : 0);
    }
}

void Device8::flush_uniforms()
{
    constexpr uint32_t uniform_bits = dirty_viewport_uniforms | dirty_render_state_uniforms | dirty_transforms |
                                      dirty_lights | dirty_material | dirty_clip_planes;
    if (!(dirty_ & uniform_bits)) return;
    ffp::FfpUniforms &u = renderer_->uniforms();
    const DWORD *rs = draw_.render_states;
    if (dirty_ & dirty_viewport_uniforms) ffp::set_viewport(u, state_.viewport, kYFlip);
    if (dirty_ & dirty_render_state_uniforms) {
        u.alpha_ref = static_cast<float>(rs[D3DRS_ALPHAREF] & 0xffu);
        ffp::color_from_argb(u.global_ambient, rs[D3DRS_AMBIENT]);
        ffp::color_from_argb(u.texture_factor, rs[D3DRS_TEXTUREFACTOR]);
        ffp::set_fog(u, bits_float(rs[D3DRS_FOGSTART]), bits_float(rs[D3DRS_FOGEND]), rs[D3DRS_FOGCOLOR]);
    }
    if (dirty_ & dirty_transforms) {
        ffp::set_matrix(u.world, draw_.world);
        ffp::set_matrix(u.view, draw_.view);
        ffp::set_matrix(u.projection, draw_.projection);
        for (int t = 0; t < kTextureStages; ++t) ffp::set_matrix(u.texture_matrix[t], draw_.texture[t]);
        ffp::update_derived(u);
    }
    if (dirty_ & dirty_lights) {
        int n = 0;
        for (int i = 0; i < ffp::kMaxLights; ++i) u.lights[i] = ffp::FfpLightBlock();
        for (const auto &l : draw_.lights)
            if (l.second.enabled && n < ffp::kMaxLights) ffp::set_light(u.lights[n++], l.second.light);
    }
    if (dirty_ & dirty_material) ffp::set_material(u.material, draw_.material);
    if (dirty_ & dirty_clip_planes)
        for (int p = 0; p < kClipPlanes; ++p)
            for (int i = 0; i < 4; ++i) u.clip_planes[p][i] = draw_.clip_planes[p][i];
    renderer_->upload_uniforms();
    dirty_ &= ~uniform_bits;
}

HRESULT Device8::flush_draw_state(const char *fn)
{
    bind_render_targets();

    if (dirty_ & dirty_ffp_key) {
        ffp::FfpKey key;
        const std::string err = build_current_key(&key);
        if (!err.empty()) return report_unsupported(fn, err.c_str());
        std::string log;
        const GLuint program = renderer_->program_for(key, &log);
        if (!program) return report_invalid_call(fn, ("generated shaders did not build: " + log).c_str(), E_FAIL);
        renderer_->set_program(program);
        renderer_->set_clip_plane_mask(key.clip_plane_mask);
        dirty_ &= ~static_cast<uint32_t>(dirty_ffp_key);
    }
    flush_uniforms();

    const DWORD *rs = draw_.render_states;
    if (dirty_ & dirty_depth) {
        GlDepthState d;
        d.test = rs[D3DRS_ZENABLE] != 0;
        gl_compare_func_from_d3d(rs[D3DRS_ZFUNC], &d.func);
        // D3D8 without D3DPMISCCAPS_CLIPTLVERTS (fill_caps does not report it):
        // pre-transformed vertices are not clipped by depth, their depth is
        // clamped to the viewport's range; with ZENABLE FALSE nothing is
        // clipped by depth. GL_DEPTH_CLAMP does both.
        d.clamp = (draw_.fvf & D3DFVF_POSITION_MASK) == D3DFVF_XYZRHW || !rs[D3DRS_ZENABLE];
        renderer_->set_depth(d);
    }
    if (dirty_ & dirty_stencil) {
        GlStencilState st;
        st.test = rs[D3DRS_STENCILENABLE] != 0;
        gl_compare_func_from_d3d(rs[D3DRS_STENCILFUNC], &st.func);
        gl_stencil_op_from_d3d(rs[D3DRS_STENCILFAIL], &st.fail);
        gl_stencil_op_from_d3d(rs[D3DRS_STENCILZFAIL], &st.zfail);
        gl_stencil_op_from_d3d(rs[D3DRS_STENCILPASS], &st.pass);
        st.ref = static_cast<GLint>(rs[D3DRS_STENCILREF]);
        st.mask = rs[D3DRS_STENCILMASK];
        renderer_->set_stencil(st);
    }
    if (dirty_ & dirty_blend) {
        GlBlendState b;
        b.enable = rs[D3DRS_ALPHABLENDENABLE] != 0;
        gl_blend_factors_from_d3d(rs[D3DRS_SRCBLEND], rs[D3DRS_DESTBLEND], &b.src, &b.dst);
        gl_blend_equation_from_d3d(rs[D3DRS_BLENDOP], &b.equation);
        renderer_->set_blend(b);
    }
    if (dirty_ & dirty_raster) {
        GlRasterState r;
        r.cull = true;
        gl_cull_from_d3d(rs[D3DRS_CULLMODE], &r.cull, &r.cull_face);
        gl_polygon_mode_from_d3d_fill(rs[D3DRS_FILLMODE], &r.polygon_mode);
        renderer_->set_raster(r);
    }
    if (dirty_ & dirty_write_masks) {
        const DWORD c = rs[D3DRS_COLORWRITEENABLE];
        GlWriteMasks m;
        m.red = (c & D3DCOLORWRITEENABLE_RED) != 0;
        m.green = (c & D3DCOLORWRITEENABLE_GREEN) != 0;
        m.blue = (c & D3DCOLORWRITEENABLE_BLUE) != 0;
        m.alpha = (c & D3DCOLORWRITEENABLE_ALPHA) != 0;
        m.depth = rs[D3DRS_ZWRITEENABLE] != 0;
        m.stencil = rs[D3DRS_STENCILWRITEMASK];
        renderer_->set_write_masks(m);
    }
    if (dirty_ & dirty_samplers) flush_samplers();
    if (dirty_ & dirty_textures) flush_textures(fn);
    dirty_ &= ~static_cast<uint32_t>(dirty_depth | dirty_stencil | dirty_blend | dirty_raster | dirty_write_masks |
                                     dirty_samplers | dirty_textures);
    return D3D_OK;
}

HRESULT Device8::begin_draw(const char *fn, DWORD primitive_type, UINT primitive_count, GLenum *mode, UINT *count)
{
    if (!in_scene_) return report_invalid_call(fn, "drawing outside BeginScene/EndScene");
    if (!gl_primitive_from_d3d(primitive_type, primitive_count, mode, count))
        return report_invalid_call(fn, "PrimitiveType is not a D3DPRIMITIVETYPE");
    if (draw_.fvf == 0) return report_invalid_call(fn, "no vertex format: call SetVertexShader(FVF) first");
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::DrawPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT StartVertex, UINT PrimitiveCount)
{
    static const char *const fn = "IDirect3DDevice8::DrawPrimitive";
    GLenum mode;
    UINT count;
    HRESULT hr = begin_draw(fn, PrimitiveType, PrimitiveCount, &mode, &count);
    if (FAILED(hr)) return hr;
    VertexBuffer8 *vb = draw_.stream0;
    // D3D8: no vertex buffer on stream 0 draws nothing and returns D3D_OK.
    if (!vb) return D3D_OK;
    const UINT stride = draw_.stream0_stride;
    const UINT vertex_size = fvf_stride();
    if (stride < vertex_size) return report_invalid_call(fn, "the stream 0 stride is smaller than the FVF's vertex");
    if (PrimitiveCount == 0) return D3D_OK;
    if ((static_cast<uint64_t>(StartVertex) + count - 1) * stride + vertex_size > vb->size())
        return report_invalid_call(fn, "the vertices read are beyond the vertex buffer");
    make_current();
    hr = flush_draw_state(fn);
    if (FAILED(hr)) return hr;
    renderer_->set_vertex_input(draw_.fvf, vb->gl_name(), vb->serial(), static_cast<GLsizei>(stride), 0, 0);
    renderer_->draw_arrays(mode, static_cast<GLint>(StartVertex), static_cast<GLsizei>(count));
    ++draw_calls;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::DrawIndexedPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT minIndex, UINT NumVertices,
                                                        UINT startIndex, UINT primCount)
{
    static const char *const fn = "IDirect3DDevice8::DrawIndexedPrimitive";
    (void)minIndex; // hints only: GL reads exactly the indexed vertices
    (void)NumVertices;
    GLenum mode;
    UINT count;
    HRESULT hr = begin_draw(fn, PrimitiveType, primCount, &mode, &count);
    if (FAILED(hr)) return hr;
    VertexBuffer8 *vb = draw_.stream0;
    IndexBuffer8 *ib = draw_.indices;
    // D3D8: no vertex buffer on stream 0, or no index buffer, draws nothing and
    // returns D3D_OK (nothing is read).
    if (!vb || !ib) return D3D_OK;
    const UINT stride = draw_.stream0_stride;
    if (stride < fvf_stride()) return report_invalid_call(fn, "the stream 0 stride is smaller than the FVF's vertex");
    GLenum type;
    UINT isize;
    gl_index_type_from_d3d(ib->format(), &type, &isize);
    if (primCount == 0) return D3D_OK;
    if ((static_cast<uint64_t>(startIndex) + count) * isize > ib->size())
        return report_invalid_call(fn, "the indices read are beyond the index buffer");
    make_current();
    hr = flush_draw_state(fn);
    if (FAILED(hr)) return hr;
    renderer_->set_vertex_input(draw_.fvf, vb->gl_name(), vb->serial(), static_cast<GLsizei>(stride), ib->gl_name(),
                                ib->serial());
    renderer_->draw_elements(mode, static_cast<GLsizei>(count), type, static_cast<size_t>(startIndex) * isize,
                             static_cast<GLint>(draw_.base_vertex_index));
    ++draw_calls;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::DrawPrimitiveUP(D3DPRIMITIVETYPE PrimitiveType, UINT PrimitiveCount,
                                                   CONST void *pVertexStreamZeroData, UINT VertexStreamZeroStride)
{
    static const char *const fn = "IDirect3DDevice8::DrawPrimitiveUP";
    GLenum mode;
    UINT count;
    HRESULT hr = begin_draw(fn, PrimitiveType, PrimitiveCount, &mode, &count);
    if (FAILED(hr)) return hr;
    // D3D8 (wined3d): nothing to draw is D3D_OK and leaves the streams alone.
    if (PrimitiveCount == 0 || VertexStreamZeroStride == 0) return D3D_OK;
    if (!pVertexStreamZeroData) return report_invalid_call(fn, "NULL pVertexStreamZeroData");
    const ffp::FvfLayout layout = ffp::fvf_layout(draw_.fvf);
    if (VertexStreamZeroStride < layout.stride)
        return report_invalid_call(fn, "VertexStreamZeroStride is smaller than the FVF's vertex");
    // D3D8: DrawPrimitiveUP leaves stream 0 unset afterwards (the indices stay).
    set_stream0(nullptr, 0);
    make_current();
    hr = flush_draw_state(fn);
    if (FAILED(hr)) return hr;
    const size_t bytes = static_cast<size_t>(count - 1) * VertexStreamZeroStride + layout.stride;
    renderer_->draw_arrays_from_memory(draw_.fvf, mode, pVertexStreamZeroData, bytes,
                                       static_cast<GLsizei>(VertexStreamZeroStride), static_cast<GLsizei>(count));
    ++draw_calls;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::DrawIndexedPrimitiveUP(D3DPRIMITIVETYPE PrimitiveType, UINT MinVertexIndex,
                                                          UINT NumVertexIndices, UINT PrimitiveCount,
                                                          CONST void *pIndexData, D3DFORMAT IndexDataFormat,
                                                          CONST void *pVertexStreamZeroData,
                                                          UINT VertexStreamZeroStride)
{
    static const char *const fn = "IDirect3DDevice8::DrawIndexedPrimitiveUP";
    GLenum mode;
    UINT count;
    HRESULT hr = begin_draw(fn, PrimitiveType, PrimitiveCount, &mode, &count);
    if (FAILED(hr)) return hr;
    // D3D8 (wined3d): nothing to draw is D3D_OK and leaves the streams alone.
    if (PrimitiveCount == 0 || VertexStreamZeroStride == 0 || NumVertexIndices == 0) return D3D_OK;
    if (!pIndexData || !pVertexStreamZeroData)
        return report_invalid_call(fn, "NULL pIndexData or pVertexStreamZeroData");
    GLenum type;
    UINT isize;
    if (!gl_index_type_from_d3d(IndexDataFormat, &type, &isize))
        return report_invalid_call(fn, "IndexDataFormat is not D3DFMT_INDEX16 or D3DFMT_INDEX32");
    const ffp::FvfLayout layout = ffp::fvf_layout(draw_.fvf);
    if (VertexStreamZeroStride < layout.stride)
        return report_invalid_call(fn, "VertexStreamZeroStride is smaller than the FVF's vertex");
    // D3D8: DrawIndexedPrimitiveUP leaves stream 0, the index buffer and the
    // base vertex index unset afterwards.
    set_stream0(nullptr, 0);
    set_indices(nullptr, 0);
    make_current();
    hr = flush_draw_state(fn);
    if (FAILED(hr)) return hr;
    // Upload only the vertices MinVertexIndex .. +NumVertexIndices; the base
    // vertex shifts the indices back onto them.
    const unsigned char *first = static_cast<const unsigned char *>(pVertexStreamZeroData) +
                                 static_cast<size_t>(MinVertexIndex) * VertexStreamZeroStride;
    const size_t vbytes = static_cast<size_t>(NumVertexIndices - 1) * VertexStreamZeroStride + layout.stride;
    renderer_->draw_elements_from_memory(draw_.fvf, mode, first, vbytes, static_cast<GLsizei>(VertexStreamZeroStride),
                                         pIndexData, static_cast<size_t>(count) * isize, type,
                                         static_cast<GLsizei>(count), -static_cast<GLint>(MinVertexIndex));
    ++draw_calls;
    return D3D_OK;
}

} // namespace d3dx_compat

// headless.h: the Draw* calls that drew. DrawRectPatch/DrawTriPatch are
// refused (device8_unsupported.cpp) and so never count.
extern "C" UINT WINAPI D3DXCompatGetDrawCallCount(IDirect3DDevice8 *device)
{
    return device ? static_cast<d3dx_compat::Device8 *>(device)->draw_calls : 0;
}
