// GlRenderer: the only user of a device's GL function table (with GlBackend,
// which loads it, and platform/, which creates the context). It owns every GL
// object the device draws with and a cache of the GL state it last sent, so
// that unchanged values are not sent again.
//
// The device hands it plain structs of GL values (translated from D3D8 state
// by the bridge) and never touches GL itself. Fixed-function pipeline state
// (depth, stencil, blend, raster, write masks, clip distances) is recorded as
// "desired" and sent at the next draw where it differs from what GL holds;
// Clear and the multisample resolve change GL's masks and scissor and update
// the cache, so the next draw puts the desired masks back by itself.
//
// Buffers, textures, renderbuffers, framebuffers: created and deleted here
// (names counted by GlBackend), uploads and read-backs with D3D's row pitch.
//
// DOES NOT: know D3D types beyond the FVF and the fixed-function key, or
// validate anything (the device checks D3D values before calling).
#pragma once

#include <GL/glcorearb.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "backend/ffp_key.h"
#include "backend/ffp_program_cache.h"
#include "backend/ffp_uniforms.h"
#include "backend/gl_backend.h"
#include "bridge/gl_bridge.h"

namespace d3dx_compat {

struct GlViewportState {
    GlRect region;
    float min_z, max_z;
    bool operator==(const GlViewportState &o) const
    {
        return region.x == o.region.x && region.y == o.region.y && region.width == o.region.width &&
               region.height == o.region.height && min_z == o.min_z && max_z == o.max_z;
    }
};

struct GlDepthState {
    bool test = false;
    GLenum func = GL_LESS;
    bool clamp = false; // GL_DEPTH_CLAMP
    bool operator==(const GlDepthState &o) const { return test == o.test && func == o.func && clamp == o.clamp; }
};

struct GlStencilState {
    bool test = false;
    GLenum func = GL_ALWAYS;
    GLint ref = 0;
    GLuint mask = ~0u;
    GLenum fail = GL_KEEP, zfail = GL_KEEP, pass = GL_KEEP;
    bool operator==(const GlStencilState &o) const
    {
        return test == o.test && func == o.func && ref == o.ref && mask == o.mask && fail == o.fail &&
               zfail == o.zfail && pass == o.pass;
    }
};

struct GlBlendState {
    bool enable = false;
    GLenum src = GL_ONE, dst = GL_ZERO, equation = GL_FUNC_ADD;
    bool operator==(const GlBlendState &o) const
    {
        return enable == o.enable && src == o.src && dst == o.dst && equation == o.equation;
    }
};

struct GlRasterState {
    bool cull = false;
    GLenum cull_face = GL_BACK;
    GLenum polygon_mode = GL_FILL;
    bool operator==(const GlRasterState &o) const
    {
        return cull == o.cull && cull_face == o.cull_face && polygon_mode == o.polygon_mode;
    }
};

struct GlWriteMasks {
    bool red = true, green = true, blue = true, alpha = true;
    bool depth = true;
    GLuint stencil = ~0u;
    bool operator==(const GlWriteMasks &o) const
    {
        return red == o.red && green == o.green && blue == o.blue && alpha == o.alpha && depth == o.depth &&
               stencil == o.stencil;
    }
};

struct GlSamplerState {
    GLint wrap_s = GL_REPEAT, wrap_t = GL_REPEAT, mag = GL_NEAREST, min = GL_NEAREST;
    float border[4] = {0, 0, 0, 0};
    float anisotropy = 1.0f, lod_bias = 0.0f, min_lod = 0.0f;
};

// What the current FBO's attachments should be. Serials identify the
// surfaces (GL names are reused, serials are not); 0 = nothing attached.
struct GlRenderTargets {
    GLuint color_texture = 0;
    GLint color_level = 0;
    uint64_t color_serial = 0;
    GLuint depth_renderbuffer = 0;
    bool depth_has_stencil = false;
    uint64_t depth_serial = 0;
};

struct GlClearValues {
    bool color = false, depth = false, stencil = false;
    float rgba[4] = {0, 0, 0, 0};
    float depth_value = 1.0f;
    GLint stencil_value = 0;
};

// Multisampled colour (and depth) renderbuffers plus the FBO used to clear
// them at creation and to resolve them into a texture level.
struct GlMultisampleTarget {
    GLuint color = 0, depth = 0, resolve_fbo = 0;
    bool depth_has_stencil = false;
};

class GlRenderer {
public:
    // Takes the current context's backend; sets the fixed GL state (clip
    // control, front face, provoking vertex, dither off, uniform block).
    explicit GlRenderer(std::unique_ptr<GlBackend> backend);
    // Deletes the renderer's own objects (programs, VAOs, samplers, buffers).
    ~GlRenderer();
    GlRenderer(const GlRenderer &) = delete;
    GlRenderer &operator=(const GlRenderer &) = delete;

    GlBackend &backend() { return *backend_; }
    const GlFunctions &gl() const { return backend_->gl(); }
    bool make_current() { return backend_->make_current(); }

    // ---- objects (0 when GL could not create one)
    GLuint create_texture(GLsizei levels, GLenum internal_format, GLsizei width, GLsizei height);
    GLuint create_renderbuffer(GLenum internal_format, GLsizei width, GLsizei height);
    GLuint create_buffer(GLsizeiptr size, const void *data, GLenum usage);
    GLuint create_framebuffer();
    void delete_texture(GLuint name);
    void delete_renderbuffer(GLuint name);
    void delete_buffer(GLuint name);
    void delete_framebuffer(GLuint name); // its attachment cache goes with it

    // ---- uploads and read-backs. row_length: pixels per row in client memory.
    void buffer_data(GLuint buffer, GLsizeiptr size, const void *data, GLenum usage);
    void buffer_sub_data(GLuint buffer, GLintptr offset, GLsizeiptr size, const void *data);
    void texture_upload(GLuint texture, GLint level, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type,
                        GLint row_length, const void *pixels);
    void texture_read_back(GLuint texture, GLint level, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format,
                           GLenum type, GLint row_length, size_t bytes, void *pixels);
    void copy_texture(GLuint src, GLint src_level, GLint sx, GLint sy, GLuint dst, GLint dst_level, GLint dx, GLint dy,
                      GLsizei w, GLsizei h);
    void clear_texture(GLuint texture, GLint level, GLenum format, GLenum type, const void *value);
    void generate_mipmaps(GLuint texture);
    void set_texture_base_level(GLuint texture, GLint level);

    // ---- render targets
    // Attaches targets to fbo (only what changed since the last call for that
    // FBO) and binds it. While a multisample target is attached to fbo, the
    // targets are where resolve_multisample writes, and fbo keeps the
    // multisampled renderbuffers.
    void set_render_targets(GLuint fbo, const GlRenderTargets &targets);
    void set_viewport(const GlViewportState &viewport);
    // Clears each region of fbo with the scissor test; write masks all on.
    void clear(GLuint fbo, const GlRect *regions, size_t count, const GlClearValues &values);

    // ---- multisampling
    GLint max_samples();
    std::vector<GLint> renderbuffer_sample_counts(GLenum internal_format);
    // Exactly `samples` samples, cleared to black / depth 1 / stencil 0, or
    // false with *why (nothing left allocated).
    bool create_multisample(GLsizei samples, GLenum color_format, GLenum depth_format, bool depth_has_stencil,
                            GLsizei width, GLsizei height, GlMultisampleTarget *out, std::string *why);
    void delete_multisample(GlMultisampleTarget *target);
    void attach_multisample(GLuint fbo, const GlMultisampleTarget &target);
    // Blits region of fbo's multisampled colour into texture's level.
    void resolve_multisample(GLuint fbo, const GlMultisampleTarget &target, GLuint texture, GLint level,
                             const GlRect &region);
    // fbo gets its render targets back at the next set_render_targets.
    void detach_multisample(GLuint fbo);

    // ---- fixed-function drawing. Pipeline state is sent at the next draw.
    // (Each setter marks the pipeline for comparison at the next draw; a draw
    // after none of them, and after no clear or resolve, compares nothing.)
    void set_depth(const GlDepthState &s)
    {
        desired_.depth = s;
        pipeline_dirty_ = true;
    }
    void set_stencil(const GlStencilState &s)
    {
        desired_.stencil = s;
        pipeline_dirty_ = true;
    }
    void set_blend(const GlBlendState &s)
    {
        desired_.blend = s;
        pipeline_dirty_ = true;
    }
    void set_raster(const GlRasterState &s)
    {
        desired_.raster = s;
        pipeline_dirty_ = true;
    }
    void set_write_masks(const GlWriteMasks &s)
    {
        desired_.masks = s;
        pipeline_dirty_ = true;
    }
    void set_clip_plane_mask(uint8_t mask)
    {
        desired_.clip_mask = mask;
        pipeline_dirty_ = true;
    }
    void set_texture(int unit, GLuint texture);
    void set_sampler(int unit, const GlSamplerState &s);
    // The program for a canonical key (built on first use), or 0 with *log.
    GLuint program_for(const ffp::FfpKey &key, std::string *log);
    void set_program(GLuint program) { program_ = program; }
    // The uniform block's CPU copy; upload_uniforms() sends it.
    ffp::FfpUniforms &uniforms() { return uniforms_; }
    void upload_uniforms();
    // The FVF's vertex array with stream 0 = (vertex buffer, stride) and the
    // element buffer (ib_serial 0: leave it as is), bound.
    void set_vertex_input(uint32_t fvf, GLuint vb, uint64_t vb_serial, GLsizei stride, GLuint ib, uint64_t ib_serial);
    void draw_arrays(GLenum mode, GLint first, GLsizei count);
    void draw_elements(GLenum mode, GLsizei count, GLenum index_type, size_t index_offset, GLint base_vertex);
    // Draws from client memory through the renderer's streaming buffers.
    void draw_arrays_from_memory(uint32_t fvf, GLenum mode, const void *vertices, size_t vertex_bytes, GLsizei stride,
                                 GLsizei count);
    void draw_elements_from_memory(uint32_t fvf, GLenum mode, const void *vertices, size_t vertex_bytes, GLsizei stride,
                                   const void *indices, size_t index_bytes, GLenum index_type, GLsizei count,
                                   GLint base_vertex);

    // After GL was driven by someone else (test support code): forget the
    // cache, so that everything is sent again.
    void invalidate_state_cache();

private:
    struct Pipeline {
        GlDepthState depth;
        GlStencilState stencil;
        GlBlendState blend;
        GlRasterState raster;
        GlWriteMasks masks;
        uint8_t clip_mask = 0;
    };
    struct Attachments {
        uint64_t color = 0, depth = 0;
        bool multisample = false;
    };
    struct VertexArray {
        GLuint name = 0;
        uint64_t vertex_buffer = 0, index_buffer = 0;
        GLsizei stride = 0;
    };
    void apply_pipeline(); // send_pipeline() when needed, then the program
    void send_pipeline();
    VertexArray &vertex_array_for(uint32_t fvf); // created on first use
    void send_write_masks(const GlWriteMasks &m);
    void bind_framebuffer(GLuint fbo);
    void enable(GLenum cap, bool on);

    std::unique_ptr<GlBackend> backend_;
    FfpProgramCache programs_;
    ffp::FfpUniforms uniforms_;
    GLuint ubo_ = 0, stream_vbo_ = 0, stream_ibo_ = 0;
    GLuint samplers_[ffp::kMaxStages] = {};
    std::map<uint32_t, VertexArray> vaos_;
    // The last FVF's entry of vaos_ (map nodes stay put): a draw with the
    // FVF of the draw before does no map look-up.
    uint32_t last_fvf_ = 0;
    VertexArray *last_vao_ = nullptr;
    std::map<GLuint, Attachments> attachments_;

    Pipeline desired_, current_;
    bool current_known_ = false; // false: current_ is not what GL holds
    // desired_ or current_ may differ since the last apply_pipeline().
    bool pipeline_dirty_ = true;
    GLuint program_ = 0;
    // What GL holds (~0u: unknown).
    GLuint bound_program_ = ~0u, bound_vao_ = ~0u, bound_fbo_ = ~0u;
    GLuint bound_textures_[ffp::kMaxStages];
    GlSamplerState sampler_values_[ffp::kMaxStages];
    bool sampler_values_known_[ffp::kMaxStages] = {};
    GlViewportState viewport_ = {};
    bool viewport_known_ = false;
};

} // namespace d3dx_compat
