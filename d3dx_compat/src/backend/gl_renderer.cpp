#include "backend/gl_renderer.h"

#include "bridge/gl_bridge.h"

namespace d3dx_compat {
namespace {
// GL_TEXTURE_MAX_ANISOTROPY (4.6 core; EXT_texture_filter_anisotropic, same value, on 4.5).
constexpr GLenum kTextureMaxAnisotropy = 0x84FE;
} // namespace

GlRenderer::GlRenderer(std::unique_ptr<GlBackend> backend) : backend_(std::move(backend))
{
    const GlFunctions &g = gl();
    // D3D's conventions (bridge/gl_bridge.h): upper-left origin, [0, 1] clip
    // depth, clockwise front faces.
    g.ClipControl(gl_clip_origin_for_d3d(), gl_clip_depth_for_d3d());
    g.FrontFace(gl_front_face_from_d3d());
    g.ProvokingVertex(GL_FIRST_VERTEX_CONVENTION); // D3DSHADE_FLAT: the first vertex's colours
    g.Disable(GL_DITHER);                          // DITHERENABLE is accepted and ignored: deterministic output
    ffp::init_uniforms(uniforms_);
    ubo_ = backend_->create_buffer();
    if (ubo_) g.NamedBufferData(ubo_, sizeof(ffp::FfpUniforms), &uniforms_, GL_DYNAMIC_DRAW);
    g.BindBufferBase(GL_UNIFORM_BUFFER, ffp::kFfpUniformBinding, ubo_);
    stream_vbo_ = backend_->create_buffer();
    stream_ibo_ = backend_->create_buffer();
    for (int s = 0; s < ffp::kMaxStages; ++s) {
        samplers_[s] = backend_->create_sampler();
        g.BindSampler(static_cast<GLuint>(s), samplers_[s]);
        bound_textures_[s] = ~0u;
    }
}

GlRenderer::~GlRenderer()
{
    make_current();
    programs_.clear(*backend_);
    for (auto &v : vaos_) backend_->delete_object(GlObjectKind::vertex_array, v.second.name);
    backend_->delete_object(GlObjectKind::buffer, ubo_);
    backend_->delete_object(GlObjectKind::buffer, stream_vbo_);
    backend_->delete_object(GlObjectKind::buffer, stream_ibo_);
    for (GLuint s : samplers_) backend_->delete_object(GlObjectKind::sampler, s);
}

void GlRenderer::enable(GLenum cap, bool on)
{
    if (on)
        gl().Enable(cap);
    else
        gl().Disable(cap);
}

// ---------------------------------------------------------------- objects

GLuint GlRenderer::create_texture(GLsizei levels, GLenum internal_format, GLsizei width, GLsizei height)
{
    const GLuint name = backend_->create_texture(GL_TEXTURE_2D);
    if (name) gl().TextureStorage2D(name, levels, internal_format, width, height);
    return name;
}

GLuint GlRenderer::create_renderbuffer(GLenum internal_format, GLsizei width, GLsizei height)
{
    const GLuint name = backend_->create_renderbuffer();
    if (name) gl().NamedRenderbufferStorage(name, internal_format, width, height);
    return name;
}

GLuint GlRenderer::create_buffer(GLsizeiptr size, const void *data, GLenum usage)
{
    const GLuint name = backend_->create_buffer();
    if (name) gl().NamedBufferData(name, size, data, usage);
    return name;
}

GLuint GlRenderer::create_framebuffer() { return backend_->create_framebuffer(); }

void GlRenderer::delete_texture(GLuint name)
{
    for (GLuint &t : bound_textures_)
        if (t == name) t = ~0u;
    backend_->delete_object(GlObjectKind::texture, name);
}

void GlRenderer::delete_renderbuffer(GLuint name) { backend_->delete_object(GlObjectKind::renderbuffer, name); }

void GlRenderer::delete_buffer(GLuint name) { backend_->delete_object(GlObjectKind::buffer, name); }

void GlRenderer::delete_framebuffer(GLuint name)
{
    if (!name) return;
    attachments_.erase(name);
    // Deleting the bound framebuffer binds 0.
    if (bound_fbo_ == name) bound_fbo_ = 0;
    backend_->delete_object(GlObjectKind::framebuffer, name);
}

// ---------------------------------------------------------------- uploads and read-backs

void GlRenderer::buffer_data(GLuint buffer, GLsizeiptr size, const void *data, GLenum usage)
{
    gl().NamedBufferData(buffer, size, data, usage);
}

void GlRenderer::buffer_sub_data(GLuint buffer, GLintptr offset, GLsizeiptr size, const void *data)
{
    gl().NamedBufferSubData(buffer, offset, size, data);
}

void GlRenderer::texture_upload(GLuint texture, GLint level, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format,
                                GLenum type, GLint row_length, const void *pixels)
{
    const GlFunctions &g = gl();
    g.PixelStorei(GL_UNPACK_ROW_LENGTH, row_length);
    g.TextureSubImage2D(texture, level, x, y, w, h, format, type, pixels);
    g.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
}

void GlRenderer::texture_read_back(GLuint texture, GLint level, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format,
                                   GLenum type, GLint row_length, size_t bytes, void *pixels)
{
    const GlFunctions &g = gl();
    g.PixelStorei(GL_PACK_ROW_LENGTH, row_length);
    g.GetTextureSubImage(texture, level, x, y, 0, w, h, 1, format, type, static_cast<GLsizei>(bytes), pixels);
    g.PixelStorei(GL_PACK_ROW_LENGTH, 0);
}

void GlRenderer::copy_texture(GLuint src, GLint src_level, GLint sx, GLint sy, GLuint dst, GLint dst_level, GLint dx,
                              GLint dy, GLsizei w, GLsizei h)
{
    gl().CopyImageSubData(src, GL_TEXTURE_2D, src_level, sx, sy, 0, dst, GL_TEXTURE_2D, dst_level, dx, dy, 0, w, h, 1);
}

void GlRenderer::clear_texture(GLuint texture, GLint level, GLenum format, GLenum type, const void *value)
{
    gl().ClearTexImage(texture, level, format, type, value);
}

void GlRenderer::generate_mipmaps(GLuint texture) { gl().GenerateTextureMipmap(texture); }

void GlRenderer::set_texture_base_level(GLuint texture, GLint level)
{
    gl().TextureParameteri(texture, GL_TEXTURE_BASE_LEVEL, level);
}

// ---------------------------------------------------------------- render targets

void GlRenderer::bind_framebuffer(GLuint fbo)
{
    if (bound_fbo_ != fbo) {
        gl().BindFramebuffer(GL_FRAMEBUFFER, fbo);
        bound_fbo_ = fbo;
    }
}

void GlRenderer::set_render_targets(GLuint fbo, const GlRenderTargets &t)
{
    const GlFunctions &g = gl();
    Attachments &a = attachments_[fbo];
    if (!a.multisample) {
        if (a.color != t.color_serial) {
            g.NamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, t.color_texture, t.color_level);
            a.color = t.color_serial;
        }
        if (a.depth != t.depth_serial) {
            // Detach both so that a D24S8 -> D16 change leaves no stencil behind.
            g.NamedFramebufferRenderbuffer(fbo, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);
            if (t.depth_renderbuffer)
                g.NamedFramebufferRenderbuffer(fbo,
                                               t.depth_has_stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                                               GL_RENDERBUFFER, t.depth_renderbuffer);
            a.depth = t.depth_serial;
        }
    }
    bind_framebuffer(fbo);
}

void GlRenderer::set_viewport(const GlViewportState &v)
{
    if (viewport_known_ && viewport_ == v) return;
    const GlFunctions &g = gl();
    g.Viewport(v.region.x, v.region.y, v.region.width, v.region.height);
    g.DepthRangef(v.min_z, v.max_z);
    viewport_ = v;
    viewport_known_ = true;
}

void GlRenderer::send_write_masks(const GlWriteMasks &m)
{
    const GlFunctions &g = gl();
    g.ColorMask(m.red, m.green, m.blue, m.alpha);
    g.DepthMask(m.depth ? GL_TRUE : GL_FALSE);
    g.StencilMask(m.stencil);
    current_.masks = m;
    pipeline_dirty_ = true;
}

void GlRenderer::clear(GLuint fbo, const GlRect *regions, size_t count, const GlClearValues &c)
{
    const GlFunctions &g = gl();
    // D3D8 Clear ignores COLORWRITEENABLE / ZWRITEENABLE / STENCILWRITEMASK.
    g.Enable(GL_SCISSOR_TEST);
    send_write_masks(GlWriteMasks());
    for (size_t i = 0; i < count; ++i) {
        const GlRect &r = regions[i];
        g.Scissor(r.x, r.y, r.width, r.height);
        if (c.color) g.ClearNamedFramebufferfv(fbo, GL_COLOR, 0, c.rgba);
        if (c.depth && c.stencil)
            g.ClearNamedFramebufferfi(fbo, GL_DEPTH_STENCIL, 0, c.depth_value, c.stencil_value);
        else if (c.depth)
            g.ClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &c.depth_value);
        else if (c.stencil)
            g.ClearNamedFramebufferiv(fbo, GL_STENCIL, 0, &c.stencil_value);
    }
    // The scissor test is off everywhere else.
    g.Disable(GL_SCISSOR_TEST);
}

// ---------------------------------------------------------------- multisampling

GLint GlRenderer::max_samples()
{
    GLint n = 0;
    gl().GetIntegerv(GL_MAX_SAMPLES, &n);
    return n;
}

std::vector<GLint> GlRenderer::renderbuffer_sample_counts(GLenum internal_format)
{
    const GlFunctions &g = gl();
    GLint n = 0;
    g.GetInternalformativ(GL_RENDERBUFFER, internal_format, GL_NUM_SAMPLE_COUNTS, 1, &n);
    std::vector<GLint> counts(static_cast<size_t>(n > 0 ? n : 0));
    if (n > 0) g.GetInternalformativ(GL_RENDERBUFFER, internal_format, GL_SAMPLES, n, counts.data());
    return counts;
}

bool GlRenderer::create_multisample(GLsizei n, GLenum color_format, GLenum depth_format, bool depth_has_stencil,
                                    GLsizei w, GLsizei h, GlMultisampleTarget *out, std::string *why)
{
    const GlFunctions &g = gl();
    GlMultisampleTarget t;
    t.depth_has_stencil = depth_has_stencil;
    for (int i = 0; i < 16 && g.GetError() != GL_NO_ERROR; ++i) {} // errors left by others are not ours
    t.color = backend_->create_renderbuffer();
    if (t.color) g.NamedRenderbufferStorageMultisample(t.color, n, color_format, w, h);
    if (depth_format) {
        t.depth = backend_->create_renderbuffer();
        if (t.depth) g.NamedRenderbufferStorageMultisample(t.depth, n, depth_format, w, h);
    }
    t.resolve_fbo = backend_->create_framebuffer();
    const GLenum error = g.GetError();
    GLint got = 0;
    if (t.color) g.GetNamedRenderbufferParameteriv(t.color, GL_RENDERBUFFER_SAMPLES, &got);
    std::string reason;
    if (!t.color || (depth_format && !t.depth) || !t.resolve_fbo)
        reason = "GL could not create the renderbuffers";
    else if (error != GL_NO_ERROR)
        reason = "GL error " + std::to_string(error) + " allocating the renderbuffers";
    else if (got != n)
        reason = "GL allocated " + std::to_string(got) + " samples";
    if (reason.empty()) {
        // Completeness, and a defined first content (black, depth 1, stencil 0),
        // checked on the resolve FBO.
        const GLenum ds_point = depth_has_stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
        g.NamedFramebufferRenderbuffer(t.resolve_fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color);
        if (t.depth) g.NamedFramebufferRenderbuffer(t.resolve_fbo, ds_point, GL_RENDERBUFFER, t.depth);
        const GLenum status = g.CheckNamedFramebufferStatus(t.resolve_fbo, GL_FRAMEBUFFER);
        if (status == GL_FRAMEBUFFER_COMPLETE) {
            g.Disable(GL_SCISSOR_TEST);
            send_write_masks(GlWriteMasks());
            const float black[4] = {0, 0, 0, 0};
            g.ClearNamedFramebufferfv(t.resolve_fbo, GL_COLOR, 0, black);
            if (t.depth) g.ClearNamedFramebufferfi(t.resolve_fbo, GL_DEPTH_STENCIL, 0, 1.0f, 0);
        } else {
            reason = "the multisampled framebuffer is incomplete (status " + std::to_string(status) + ")";
        }
        g.NamedFramebufferRenderbuffer(t.resolve_fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 0);
        if (t.depth) g.NamedFramebufferRenderbuffer(t.resolve_fbo, ds_point, GL_RENDERBUFFER, 0);
    }
    if (reason.empty()) {
        *out = t;
        return true;
    }
    delete_multisample(&t);
    if (why) *why = reason;
    return false;
}

void GlRenderer::delete_multisample(GlMultisampleTarget *t)
{
    if (t->color) backend_->delete_object(GlObjectKind::renderbuffer, t->color);
    if (t->depth) backend_->delete_object(GlObjectKind::renderbuffer, t->depth);
    delete_framebuffer(t->resolve_fbo);
    *t = GlMultisampleTarget();
}

void GlRenderer::attach_multisample(GLuint fbo, const GlMultisampleTarget &t)
{
    const GlFunctions &g = gl();
    g.NamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color);
    g.NamedFramebufferRenderbuffer(fbo, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);
    if (t.depth)
        g.NamedFramebufferRenderbuffer(fbo, t.depth_has_stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                                       GL_RENDERBUFFER, t.depth);
    attachments_[fbo].multisample = true;
}

void GlRenderer::resolve_multisample(GLuint fbo, const GlMultisampleTarget &t, GLuint texture, GLint level,
                                     const GlRect &r)
{
    const GlFunctions &g = gl();
    const GLint x0 = r.x, y0 = r.y, x1 = r.x + r.width, y1 = r.y + r.height;
    g.NamedFramebufferTexture(t.resolve_fbo, GL_COLOR_ATTACHMENT0, texture, level);
    // The scissor test is off outside clear(); the colour mask is forced
    // (whether a blit obeys it differs between drivers).
    GlWriteMasks m = current_.masks;
    m.red = m.green = m.blue = m.alpha = true;
    g.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    current_.masks = m;
    pipeline_dirty_ = true;
    g.BlitNamedFramebuffer(fbo, t.resolve_fbo, x0, y0, x1, y1, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    g.NamedFramebufferTexture(t.resolve_fbo, GL_COLOR_ATTACHMENT0, 0, 0);
}

void GlRenderer::detach_multisample(GLuint fbo)
{
    const GlFunctions &g = gl();
    g.NamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 0);
    g.NamedFramebufferRenderbuffer(fbo, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);
    attachments_[fbo] = Attachments();
}

// ---------------------------------------------------------------- drawing

void GlRenderer::set_texture(int unit, GLuint texture)
{
    if (bound_textures_[unit] == texture) return;
    gl().BindTextureUnit(static_cast<GLuint>(unit), texture);
    bound_textures_[unit] = texture;
}

void GlRenderer::set_sampler(int unit, const GlSamplerState &v)
{
    const GlFunctions &g = gl();
    const GLuint s = samplers_[unit];
    GlSamplerState &have = sampler_values_[unit];
    const bool all = !sampler_values_known_[unit];
    if (all || have.wrap_s != v.wrap_s) g.SamplerParameteri(s, GL_TEXTURE_WRAP_S, v.wrap_s);
    if (all || have.wrap_t != v.wrap_t) g.SamplerParameteri(s, GL_TEXTURE_WRAP_T, v.wrap_t);
    if (all || have.mag != v.mag) g.SamplerParameteri(s, GL_TEXTURE_MAG_FILTER, v.mag);
    if (all || have.min != v.min) g.SamplerParameteri(s, GL_TEXTURE_MIN_FILTER, v.min);
    if (all || have.border[0] != v.border[0] || have.border[1] != v.border[1] || have.border[2] != v.border[2] ||
        have.border[3] != v.border[3])
        g.SamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, v.border);
    if (all || have.anisotropy != v.anisotropy) g.SamplerParameterf(s, kTextureMaxAnisotropy, v.anisotropy);
    if (all || have.lod_bias != v.lod_bias) g.SamplerParameterf(s, GL_TEXTURE_LOD_BIAS, v.lod_bias);
    if (all || have.min_lod != v.min_lod) g.SamplerParameterf(s, GL_TEXTURE_MIN_LOD, v.min_lod);
    have = v;
    sampler_values_known_[unit] = true;
}

GLuint GlRenderer::program_for(const ffp::FfpKey &key, std::string *log) { return programs_.get(*backend_, key, log); }

void GlRenderer::upload_uniforms() { gl().NamedBufferSubData(ubo_, 0, sizeof uniforms_, &uniforms_); }

GlRenderer::VertexArray &GlRenderer::vertex_array_for(uint32_t fvf)
{
    if (last_vao_ && last_fvf_ == fvf) return *last_vao_;
    const GlFunctions &g = gl();
    auto it = vaos_.find(fvf);
    if (it == vaos_.end()) {
        VertexArray va;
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
        it = vaos_.emplace(fvf, va).first;
    }
    last_fvf_ = fvf;
    last_vao_ = &it->second;
    return it->second;
}

void GlRenderer::set_vertex_input(uint32_t fvf, GLuint vb, uint64_t vb_serial, GLsizei stride, GLuint ib,
                                  uint64_t ib_serial)
{
    const GlFunctions &g = gl();
    VertexArray &va = vertex_array_for(fvf);
    if (va.vertex_buffer != vb_serial || va.stride != stride) {
        g.VertexArrayVertexBuffer(va.name, 0, vb, 0, stride);
        va.vertex_buffer = vb_serial;
        va.stride = stride;
    }
    if (ib_serial && va.index_buffer != ib_serial) {
        g.VertexArrayElementBuffer(va.name, ib);
        va.index_buffer = ib_serial;
    }
    if (bound_vao_ != va.name) {
        g.BindVertexArray(va.name);
        bound_vao_ = va.name;
    }
}

void GlRenderer::apply_pipeline()
{
    const GlFunctions &g = gl();
    if (pipeline_dirty_ || !current_known_) send_pipeline();
    if (bound_program_ != program_) {
        g.UseProgram(program_);
        bound_program_ = program_;
    }
}

void GlRenderer::send_pipeline()
{
    const GlFunctions &g = gl();
    const bool all = !current_known_;
    const Pipeline &d = desired_;
    Pipeline &c = current_;
    if (all || !(c.depth == d.depth)) {
        if (all || c.depth.test != d.depth.test) enable(GL_DEPTH_TEST, d.depth.test);
        if (all || c.depth.func != d.depth.func) g.DepthFunc(d.depth.func);
        if (all || c.depth.clamp != d.depth.clamp) enable(GL_DEPTH_CLAMP, d.depth.clamp);
        c.depth = d.depth;
    }
    if (all || !(c.stencil == d.stencil)) {
        const GlStencilState &s = d.stencil;
        if (all || c.stencil.test != s.test) enable(GL_STENCIL_TEST, s.test);
        g.StencilFunc(s.func, s.ref, s.mask);
        g.StencilOp(s.fail, s.zfail, s.pass);
        c.stencil = s;
    }
    if (all || !(c.blend == d.blend)) {
        const GlBlendState &b = d.blend;
        if (all || c.blend.enable != b.enable) enable(GL_BLEND, b.enable);
        g.BlendFunc(b.src, b.dst);
        g.BlendEquation(b.equation);
        c.blend = b;
    }
    if (all || !(c.raster == d.raster)) {
        const GlRasterState &r = d.raster;
        if (all || c.raster.cull != r.cull) enable(GL_CULL_FACE, r.cull);
        if (r.cull && (all || c.raster.cull_face != r.cull_face)) g.CullFace(r.cull_face);
        if (all || c.raster.polygon_mode != r.polygon_mode) g.PolygonMode(GL_FRONT_AND_BACK, r.polygon_mode);
        c.raster = r;
        if (!r.cull) c.raster.cull_face = ~0u; // not sent: unknown
    }
    if (all || !(c.masks == d.masks)) send_write_masks(d.masks);
    const unsigned changed = all ? 0x3fu : static_cast<unsigned>(c.clip_mask ^ d.clip_mask);
    for (int i = 0; i < ffp::kMaxClipPlanes; ++i)
        if ((changed >> i) & 1u) enable(GL_CLIP_DISTANCE0 + static_cast<GLenum>(i), ((d.clip_mask >> i) & 1u) != 0);
    c.clip_mask = d.clip_mask;
    current_known_ = true;
    pipeline_dirty_ = false;
}

void GlRenderer::draw_arrays(GLenum mode, GLint first, GLsizei count)
{
    apply_pipeline();
    gl().DrawArrays(mode, first, count);
}

void GlRenderer::draw_elements(GLenum mode, GLsizei count, GLenum index_type, size_t index_offset, GLint base_vertex)
{
    apply_pipeline();
    gl().DrawElementsBaseVertex(mode, count, index_type, reinterpret_cast<const void *>(index_offset), base_vertex);
}

// Pseudo serials of the streaming buffers (buffer serials count up from 1 and
// never reach these).
namespace {
constexpr uint64_t kStreamVertexSerial = ~0ull, kStreamIndexSerial = ~0ull - 1;
}

void GlRenderer::draw_arrays_from_memory(uint32_t fvf, GLenum mode, const void *vertices, size_t vertex_bytes,
                                         GLsizei stride, GLsizei count)
{
    gl().NamedBufferData(stream_vbo_, static_cast<GLsizeiptr>(vertex_bytes), vertices, GL_STREAM_DRAW);
    set_vertex_input(fvf, stream_vbo_, kStreamVertexSerial, stride, 0, 0);
    draw_arrays(mode, 0, count);
}

void GlRenderer::draw_elements_from_memory(uint32_t fvf, GLenum mode, const void *vertices, size_t vertex_bytes,
                                           GLsizei stride, const void *indices, size_t index_bytes, GLenum index_type,
                                           GLsizei count, GLint base_vertex)
{
    const GlFunctions &g = gl();
    g.NamedBufferData(stream_vbo_, static_cast<GLsizeiptr>(vertex_bytes), vertices, GL_STREAM_DRAW);
    g.NamedBufferData(stream_ibo_, static_cast<GLsizeiptr>(index_bytes), indices, GL_STREAM_DRAW);
    set_vertex_input(fvf, stream_vbo_, kStreamVertexSerial, stride, stream_ibo_, kStreamIndexSerial);
    draw_elements(mode, count, index_type, 0, base_vertex);
}

void GlRenderer::invalidate_state_cache()
{
    const GlFunctions &g = gl();
    current_known_ = false;
    pipeline_dirty_ = true;
    bound_program_ = bound_vao_ = bound_fbo_ = ~0u;
    viewport_known_ = false;
    for (int s = 0; s < ffp::kMaxStages; ++s) {
        bound_textures_[s] = ~0u;
        sampler_values_known_[s] = false;
        g.BindSampler(static_cast<GLuint>(s), samplers_[s]);
    }
    g.BindBufferBase(GL_UNIFORM_BUFFER, ffp::kFfpUniformBinding, ubo_);
    g.Disable(GL_SCISSOR_TEST);
}

} // namespace d3dx_compat
