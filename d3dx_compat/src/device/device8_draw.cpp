// IDirect3DDevice8: Draw* and the draw-time flush of the fixed-function state
// (issue 4). The recipe is docs/fixed-function.md's: key -> cached program,
// FfpUniforms -> UBO at binding 0, a VAO per FVF, fixed GL state once, and
// only the dirty D3D state translated, through the bridge.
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
// in docs/fixed-function.md's terms; glFrontFace(GL_CW) is set at creation.
constexpr float kYFlip = 1.0f;
// Pseudo serials of the device's streaming buffers for the UP draws (buffer
// serials count up from 1 and never reach these).
constexpr uint64_t kUpVertexSerial = ~0ull, kUpIndexSerial = ~0ull - 1;
} // namespace

std::string Device8::build_current_key(ffp::FfpKey *out)
{
    if (draw_.fvf == 0) return "no vertex format: call SetVertexShader(FVF) first";
    const uint32_t *stages[kStageCount];
    for (int s = 0; s < kStageCount; ++s) stages[s] = draw_.stage_states[s];
    bool bound[kStageCount] = {};
    Texture8 *rt_texture = state_.render_target ? state_.render_target->container() : nullptr;
    for (int s = 0; s < kTextureStages; ++s) {
        draw_gl_.rt_texture_unbound[s] = draw_.textures[s] && draw_.textures[s] == rt_texture;
        bound[s] = draw_.textures[s] && !draw_gl_.rt_texture_unbound[s];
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

void Device8::bind_vertex_input(DWORD fvf, GLuint vb, uint64_t vb_serial, GLsizei stride, GLuint ib,
                                uint64_t ib_serial)
{
    const GlFunctions &g = gl();
    auto it = draw_gl_.vaos.find(fvf);
    if (it == draw_gl_.vaos.end()) {
        DrawResources::VertexArray va;
        va.name = backend_->create_vertex_array();
        const ffp::FvfLayout l = ffp::fvf_layout(fvf);
        struct Attr {
            const ffp::FvfElement *e;
            GLuint loc;
        };
        const Attr attrs[] = {{&l.position, ffp::kAttribPosition},     {&l.normal, ffp::kAttribNormal},
                              {&l.diffuse, ffp::kAttribDiffuse},       {&l.specular, ffp::kAttribSpecular},
                              {&l.texcoord[0], ffp::kAttribTexCoord0}, {&l.texcoord[1], ffp::kAttribTexCoord1}};
        for (const Attr &a : attrs) {
            if (!a.e->present) continue;
            // D3DCOLOR is B, G, R, A in memory: GL_BGRA size swizzles it to rgba (bridge table).
            if (a.e->is_color)
                g.VertexArrayAttribFormat(va.name, a.loc, GL_BGRA, GL_UNSIGNED_BYTE, GL_TRUE, a.e->offset);
            else
                g.VertexArrayAttribFormat(va.name, a.loc, a.e->components, GL_FLOAT, GL_FALSE, a.e->offset);
            g.VertexArrayAttribBinding(va.name, a.loc, 0);
            g.EnableVertexArrayAttrib(va.name, a.loc);
        }
        it = draw_gl_.vaos.emplace(fvf, va).first;
    }
    DrawResources::VertexArray &va = it->second;
    if (va.vertex_buffer != vb_serial || va.stride != stride) {
        g.VertexArrayVertexBuffer(va.name, 0, vb, 0, stride);
        va.vertex_buffer = vb_serial;
        va.stride = stride;
    }
    if (ib_serial && va.index_buffer != ib_serial) {
        g.VertexArrayElementBuffer(va.name, ib);
        va.index_buffer = ib_serial;
    }
    if (draw_gl_.bound_vao != va.name) {
        g.BindVertexArray(va.name);
        draw_gl_.bound_vao = va.name;
    }
}

void Device8::flush_samplers()
{
    const GlFunctions &g = gl();
    for (int s = 0; s < kTextureStages; ++s) {
        const DWORD *ts = draw_.stage_states[s];
        DrawResources::SamplerValues v = {};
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

        const GLuint sampler = draw_gl_.samplers[s];
        DrawResources::SamplerValues &have = draw_gl_.sampler_values[s];
        const bool all = !draw_gl_.sampler_values_valid[s];
        if (all || have.wrap_s != v.wrap_s) g.SamplerParameteri(sampler, GL_TEXTURE_WRAP_S, v.wrap_s);
        if (all || have.wrap_t != v.wrap_t) g.SamplerParameteri(sampler, GL_TEXTURE_WRAP_T, v.wrap_t);
        if (all || have.mag != v.mag) g.SamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, v.mag);
        if (all || have.min != v.min) g.SamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, v.min);
        if (all || std::memcmp(have.border, v.border, sizeof v.border) != 0)
            g.SamplerParameterfv(sampler, GL_TEXTURE_BORDER_COLOR, v.border);
        // GL_TEXTURE_MAX_ANISOTROPY (4.6 core; EXT_texture_filter_anisotropic, same value, on 4.5).
        if (all || have.anisotropy != v.anisotropy) g.SamplerParameterf(sampler, 0x84FE, v.anisotropy);
        if (all || have.lod_bias != v.lod_bias) g.SamplerParameterf(sampler, GL_TEXTURE_LOD_BIAS, v.lod_bias);
        if (all || have.min_lod != v.min_lod) g.SamplerParameterf(sampler, GL_TEXTURE_MIN_LOD, v.min_lod);
        if (all) g.BindSampler(static_cast<GLuint>(s), sampler);
        have = v;
        draw_gl_.sampler_values_valid[s] = true;
    }
}

void Device8::flush_textures(const char *fn)
{
    const GlFunctions &g = gl();
    for (int s = 0; s < kTextureStages; ++s) {
        Texture8 *t = draw_.textures[s];
        if (t && draw_gl_.rt_texture_unbound[s]) {
            // headless-gl.md: sampling the texture being rendered into gives
            // garbage; D3D8 calls it undefined. Draw as if the stage had no texture.
            report_unsupported(fn, "drawing with the current render target's texture bound to a stage "
                                   "(the stage is drawn as if no texture were set)",
                               D3D_OK);
            t = nullptr;
        }
        const GLuint name = t ? t->gl_name() : 0;
        if (draw_gl_.bound_textures[s] != name) {
            g.BindTextureUnit(static_cast<GLuint>(s), name);
            draw_gl_.bound_textures[s] = name;
        }
    }
}

HRESULT Device8::flush_draw_state(const char *fn)
{
    const GlFunctions &g = gl();
    // Compared by value: Clear's prepare_draw() also consumes dirty_viewport.
    if (std::memcmp(&draw_gl_.uniform_viewport, &state_.viewport, sizeof state_.viewport) != 0) {
        draw_gl_.uniform_viewport = state_.viewport;
        ffp::set_viewport(draw_gl_.uniforms, state_.viewport, kYFlip);
        dirty_ |= dirty_uniforms;
    }
    // The render target may be a bound texture (compared by value: Clear's
    // prepare_draw() also consumes dirty_framebuffer).
    const uint64_t rt_serial = state_.render_target ? state_.render_target->serial() : 0;
    if (draw_gl_.key_render_target != rt_serial) {
        draw_gl_.key_render_target = rt_serial;
        dirty_ |= dirty_textures | dirty_ffp_key;
    }
    prepare_draw();

    if (dirty_ & dirty_fixed_gl) {
        if (!draw_gl_.ubo) {
            draw_gl_.ubo = backend_->create_buffer();
            g.NamedBufferData(draw_gl_.ubo, sizeof(ffp::FfpUniforms), nullptr, GL_DYNAMIC_DRAW);
            draw_gl_.up_vbo = backend_->create_buffer();
            draw_gl_.up_ibo = backend_->create_buffer();
            for (GLuint &s : draw_gl_.samplers) s = backend_->create_sampler();
        }
        g.ProvokingVertex(GL_FIRST_VERTEX_CONVENTION); // D3DSHADE_FLAT: the first vertex's colours
        g.BindBufferBase(GL_UNIFORM_BUFFER, ffp::kFfpUniformBinding, draw_gl_.ubo);
        g.Disable(GL_DITHER); // DITHERENABLE is accepted and ignored: deterministic output
        g.FrontFace(gl_front_face_from_d3d());
        // Someone else may have changed bindings: forget what GL holds.
        for (int st = 0; st < kTextureStages; ++st) {
            draw_gl_.sampler_values_valid[st] = false;
            draw_gl_.bound_textures[st] = ~0u;
        }
        draw_gl_.bound_program = draw_gl_.bound_vao = ~0u;
        dirty_ |= dirty_samplers | dirty_textures;
        dirty_ &= ~static_cast<uint32_t>(dirty_fixed_gl);
    }

    if (dirty_ & (dirty_ffp_key | dirty_lights)) {
        ffp::FfpKey key;
        const std::string err = build_current_key(&key);
        if (!err.empty()) {
            draw_gl_.key_error = err;
            return report_unsupported(fn, err.c_str());
        }
        draw_gl_.key_error.clear();
        std::string log;
        const GLuint program = draw_gl_.programs.get(*backend_, key, &log);
        if (!program) return report_invalid_call(fn, ("generated shaders did not build: " + log).c_str(), E_FAIL);
        draw_gl_.key = key;
        draw_gl_.program = program;
        for (int i = 0; i < kClipPlanes; ++i) {
            const bool on = (key.clip_plane_mask >> i) & 1u;
            if (on != (((draw_gl_.clip_mask >> i) & 1u) != 0)) {
                if (on)
                    g.Enable(GL_CLIP_DISTANCE0 + static_cast<GLenum>(i));
                else
                    g.Disable(GL_CLIP_DISTANCE0 + static_cast<GLenum>(i));
            }
        }
        draw_gl_.clip_mask = key.clip_plane_mask;
        dirty_ &= ~static_cast<uint32_t>(dirty_ffp_key);
    }

    ffp::FfpUniforms &u = draw_gl_.uniforms;
    if (dirty_ & dirty_lights) {
        int n = 0;
        for (int i = 0; i < ffp::kMaxLights; ++i) u.lights[i] = ffp::FfpLightBlock();
        for (const auto &l : draw_.lights)
            if (l.second.enabled && n < ffp::kMaxLights) ffp::set_light(u.lights[n++], l.second.light);
        dirty_ = (dirty_ & ~static_cast<uint32_t>(dirty_lights)) | dirty_uniforms;
    }
    if (dirty_ & dirty_derived) {
        ffp::update_derived(u);
        dirty_ = (dirty_ & ~static_cast<uint32_t>(dirty_derived)) | dirty_uniforms;
    }
    if (dirty_ & dirty_uniforms) {
        g.NamedBufferSubData(draw_gl_.ubo, 0, sizeof u, &u);
        dirty_ &= ~static_cast<uint32_t>(dirty_uniforms);
    }

    const DWORD *rs = draw_.render_states;
    if (dirty_ & dirty_depth) {
        if (rs[D3DRS_ZENABLE]) g.Enable(GL_DEPTH_TEST); else g.Disable(GL_DEPTH_TEST);
        GLenum f = GL_LEQUAL;
        gl_compare_func_from_d3d(rs[D3DRS_ZFUNC], &f);
        g.DepthFunc(f);
    }
    {
        // D3D8 without D3DPMISCCAPS_CLIPTLVERTS (fill_caps does not report it):
        // pre-transformed vertices are not clipped by depth, their depth is
        // clamped to the viewport's range; with ZENABLE FALSE nothing is
        // clipped by depth. GL_DEPTH_CLAMP does both (set per draw: the
        // position type and ZENABLE each decide it).
        const bool clamp = (draw_.fvf & D3DFVF_POSITION_MASK) == D3DFVF_XYZRHW || !rs[D3DRS_ZENABLE];
        if (clamp) g.Enable(GL_DEPTH_CLAMP); else g.Disable(GL_DEPTH_CLAMP);
    }
    if (dirty_ & dirty_stencil) {
        if (rs[D3DRS_STENCILENABLE]) g.Enable(GL_STENCIL_TEST); else g.Disable(GL_STENCIL_TEST);
        GLenum f = GL_ALWAYS, fail = GL_KEEP, zfail = GL_KEEP, pass = GL_KEEP;
        gl_compare_func_from_d3d(rs[D3DRS_STENCILFUNC], &f);
        gl_stencil_op_from_d3d(rs[D3DRS_STENCILFAIL], &fail);
        gl_stencil_op_from_d3d(rs[D3DRS_STENCILZFAIL], &zfail);
        gl_stencil_op_from_d3d(rs[D3DRS_STENCILPASS], &pass);
        g.StencilFunc(f, static_cast<GLint>(rs[D3DRS_STENCILREF]), rs[D3DRS_STENCILMASK]);
        g.StencilOp(fail, zfail, pass);
    }
    if (dirty_ & dirty_blend) {
        if (rs[D3DRS_ALPHABLENDENABLE]) g.Enable(GL_BLEND); else g.Disable(GL_BLEND);
        GLenum src = GL_ONE, dst = GL_ZERO, eq = GL_FUNC_ADD;
        gl_blend_factors_from_d3d(rs[D3DRS_SRCBLEND], rs[D3DRS_DESTBLEND], &src, &dst);
        gl_blend_equation_from_d3d(rs[D3DRS_BLENDOP], &eq);
        g.BlendFunc(src, dst);
        g.BlendEquation(eq);
    }
    if (dirty_ & dirty_raster) {
        bool cull = true;
        GLenum face = GL_BACK, mode = GL_FILL;
        gl_cull_from_d3d(rs[D3DRS_CULLMODE], &cull, &face);
        if (cull) {
            g.Enable(GL_CULL_FACE);
            g.CullFace(face);
        } else {
            g.Disable(GL_CULL_FACE);
        }
        gl_polygon_mode_from_d3d_fill(rs[D3DRS_FILLMODE], &mode);
        g.PolygonMode(GL_FRONT_AND_BACK, mode);
    }
    if (dirty_ & (dirty_write_masks | dirty_scissor_and_masks)) {
        const DWORD c = rs[D3DRS_COLORWRITEENABLE];
        g.ColorMask((c & D3DCOLORWRITEENABLE_RED) != 0, (c & D3DCOLORWRITEENABLE_GREEN) != 0,
                    (c & D3DCOLORWRITEENABLE_BLUE) != 0, (c & D3DCOLORWRITEENABLE_ALPHA) != 0);
        g.DepthMask(rs[D3DRS_ZWRITEENABLE] ? GL_TRUE : GL_FALSE);
        g.StencilMask(rs[D3DRS_STENCILWRITEMASK]);
    }
    if (dirty_ & dirty_samplers) flush_samplers();
    if (dirty_ & dirty_textures) flush_textures(fn);
    dirty_ &= ~static_cast<uint32_t>(dirty_depth | dirty_stencil | dirty_blend | dirty_raster | dirty_write_masks |
                                     dirty_scissor_and_masks | dirty_samplers | dirty_textures);
    if (draw_gl_.bound_program != draw_gl_.program) {
        g.UseProgram(draw_gl_.program);
        draw_gl_.bound_program = draw_gl_.program;
    }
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

HRESULT STDMETHODCALLTYPE Device8::DrawPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT StartVertex,
                                                 UINT PrimitiveCount)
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
    const ffp::FvfLayout layout = ffp::fvf_layout(draw_.fvf);
    if (stride < layout.stride) return report_invalid_call(fn, "the stream 0 stride is smaller than the FVF's vertex");
    if (PrimitiveCount == 0) return D3D_OK;
    if ((static_cast<uint64_t>(StartVertex) + count - 1) * stride + layout.stride > vb->size())
        return report_invalid_call(fn, "the vertices read are beyond the vertex buffer");
    make_current();
    hr = flush_draw_state(fn);
    if (FAILED(hr)) return hr;
    const GlFunctions &g = gl();
    bind_vertex_input(draw_.fvf, vb->gl_name(), vb->serial(), static_cast<GLsizei>(stride), 0, 0);
    g.DrawArrays(mode, static_cast<GLint>(StartVertex), static_cast<GLsizei>(count));
    ++draw_calls;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device8::DrawIndexedPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT minIndex,
                                                        UINT NumVertices, UINT startIndex, UINT primCount)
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
    if (stride < ffp::fvf_layout(draw_.fvf).stride)
        return report_invalid_call(fn, "the stream 0 stride is smaller than the FVF's vertex");
    GLenum type;
    UINT isize;
    gl_index_type_from_d3d(ib->format(), &type, &isize);
    if (primCount == 0) return D3D_OK;
    if ((static_cast<uint64_t>(startIndex) + count) * isize > ib->size())
        return report_invalid_call(fn, "the indices read are beyond the index buffer");
    make_current();
    hr = flush_draw_state(fn);
    if (FAILED(hr)) return hr;
    const GlFunctions &g = gl();
    bind_vertex_input(draw_.fvf, vb->gl_name(), vb->serial(), static_cast<GLsizei>(stride), ib->gl_name(),
                      ib->serial());
    g.DrawElementsBaseVertex(mode, static_cast<GLsizei>(count), type,
                             reinterpret_cast<const void *>(static_cast<uintptr_t>(startIndex) * isize),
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
    const GlFunctions &g = gl();
    const size_t bytes = static_cast<size_t>(count - 1) * VertexStreamZeroStride + layout.stride;
    g.NamedBufferData(draw_gl_.up_vbo, static_cast<GLsizeiptr>(bytes), pVertexStreamZeroData, GL_STREAM_DRAW);
    bind_vertex_input(draw_.fvf, draw_gl_.up_vbo, kUpVertexSerial, static_cast<GLsizei>(VertexStreamZeroStride), 0, 0);
    g.DrawArrays(mode, 0, static_cast<GLsizei>(count));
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
    if (!pIndexData || !pVertexStreamZeroData) return report_invalid_call(fn, "NULL pIndexData or pVertexStreamZeroData");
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
    const GlFunctions &g = gl();
    // Upload only the vertices MinVertexIndex .. +NumVertexIndices; the base
    // vertex shifts the indices back onto them.
    const unsigned char *first =
        static_cast<const unsigned char *>(pVertexStreamZeroData) + static_cast<size_t>(MinVertexIndex) * VertexStreamZeroStride;
    const size_t vbytes = static_cast<size_t>(NumVertexIndices - 1) * VertexStreamZeroStride + layout.stride;
    g.NamedBufferData(draw_gl_.up_vbo, static_cast<GLsizeiptr>(vbytes), first, GL_STREAM_DRAW);
    g.NamedBufferData(draw_gl_.up_ibo, static_cast<GLsizeiptr>(static_cast<size_t>(count) * isize), pIndexData,
                      GL_STREAM_DRAW);
    bind_vertex_input(draw_.fvf, draw_gl_.up_vbo, kUpVertexSerial, static_cast<GLsizei>(VertexStreamZeroStride),
                      draw_gl_.up_ibo, kUpIndexSerial);
    g.DrawElementsBaseVertex(mode, static_cast<GLsizei>(count), type, nullptr, -static_cast<GLint>(MinVertexIndex));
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
