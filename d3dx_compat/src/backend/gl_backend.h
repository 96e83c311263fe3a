// The renderer side of a device's GL context: the function table loaded
// through the platform's get_proc_address, the version check, and a count of
// live GL object names (resource-lifetime tests read it).
#pragma once

#include <GL/glcorearb.h>

#include <memory>
#include <string>

#include "platform/gl_context.h"

namespace d3dx_compat {

struct GlFunctions {
#define D3DX_COMPAT_GL_FN(type, name) type name = nullptr;
#include "backend/gl_functions.inc"
#undef D3DX_COMPAT_GL_FN
};

enum class GlObjectKind { texture, renderbuffer, framebuffer, buffer, vertex_array, program, sampler, count };

// Process-wide number of live GL names of one kind created through GlBackend.
long live_gl_objects(GlObjectKind kind);
long live_gl_objects_total();

class GlBackend {
public:
    // nullptr and *error (one line naming the cause) when no usable context exists.
    static std::unique_ptr<GlBackend> create(std::string *error);
    ~GlBackend();

    GlBackend(const GlBackend &) = delete;
    GlBackend &operator=(const GlBackend &) = delete;

    bool make_current() { return context_->make_current(); }
    const GlFunctions &gl() const { return gl_; }
    BackendKind kind() const { return context_->kind(); }
    const std::string &renderer() const { return renderer_; }
    const std::string &version() const { return version_; }
    const std::string &vendor() const { return vendor_; }
    int max_texture_size() const { return max_texture_size_; }
    int max_renderbuffer_size() const { return max_renderbuffer_size_; }

    // Creation/deletion of GL names goes through these so that live counts stay exact.
    GLuint create_texture(GLenum target);
    GLuint create_renderbuffer();
    GLuint create_framebuffer();
    GLuint create_buffer();
    GLuint create_vertex_array();
    GLuint create_sampler();
    GLuint create_program(const char *vertex_src, const char *fragment_src, std::string *log);
    void delete_object(GlObjectKind kind, GLuint name);

private:
    GlBackend() = default;
    std::unique_ptr<GlContext> context_;
    GlFunctions gl_;
    std::string renderer_, version_, vendor_;
    int max_texture_size_ = 0;
    int max_renderbuffer_size_ = 0;
};

} // namespace d3dx_compat
