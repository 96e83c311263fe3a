#include "backend/gl_backend.h"

#include <atomic>

namespace d3dx_compat {
namespace {

std::atomic<long> g_live[static_cast<int>(GlObjectKind::count)];
constexpr int g_required_major = 4, g_required_minor = 5;

void count(GlObjectKind kind, long delta) { g_live[static_cast<int>(kind)] += delta; }

} // namespace

long live_gl_objects(GlObjectKind kind) { return g_live[static_cast<int>(kind)].load(); }

long live_gl_objects_total()
{
    long total = 0;
    for (const auto &n : g_live) total += n.load();
    return total;
}

std::unique_ptr<GlBackend> GlBackend::create(std::string *error)
{
    std::unique_ptr<GlBackend> backend(new GlBackend());
    backend->context_ = create_selected_context(error);
    if (!backend->context_) return nullptr;
    GlContext &ctx = *backend->context_;
    GlFunctions &gl = backend->gl_;
#define D3DX_COMPAT_GL_FN(type, name) gl.name = reinterpret_cast<type>(ctx.get_proc_address("gl" #name));
#include "backend/gl_functions.inc"
#undef D3DX_COMPAT_GL_FN
    const std::string where = std::string("backend ") + backend_name(ctx.kind()) + ": ";
    if (!gl.GetString || !gl.GetIntegerv) {
        if (error) *error = where + "glGetString/glGetIntegerv not found";
        return nullptr;
    }
    // OSMesaGetProcAddress returns non-NULL for any name: the version, not the
    // pointers, tells whether the 4.5 functions are real.
    GLint major = 0, minor = 0, profile = 0;
    gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    gl.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    const char *version = reinterpret_cast<const char *>(gl.GetString(GL_VERSION));
    const char *renderer = reinterpret_cast<const char *>(gl.GetString(GL_RENDERER));
    const char *vendor = reinterpret_cast<const char *>(gl.GetString(GL_VENDOR));
    backend->version_ = version ? version : "";
    backend->renderer_ = renderer ? renderer : "";
    backend->vendor_ = vendor ? vendor : "";
    if (major * 100 + minor < g_required_major * 100 + g_required_minor || !(profile & GL_CONTEXT_CORE_PROFILE_BIT)) {
        if (error)
            *error = where + "needs OpenGL " + std::to_string(g_required_major) + "." +
                     std::to_string(g_required_minor) + " core, the context is '" + backend->version_ + "'" +
                     ((profile & GL_CONTEXT_CORE_PROFILE_BIT) ? "" : " (not core)");
        return nullptr;
    }
    gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &backend->max_texture_size_);
    gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &backend->max_renderbuffer_size_);
    return backend;
}

GlBackend::~GlBackend() = default;

GLuint GlBackend::create_texture(GLenum target)
{
    GLuint name = 0;
    gl_.CreateTextures(target, 1, &name);
    if (name) count(GlObjectKind::texture, 1);
    return name;
}

GLuint GlBackend::create_renderbuffer()
{
    GLuint name = 0;
    gl_.CreateRenderbuffers(1, &name);
    if (name) count(GlObjectKind::renderbuffer, 1);
    return name;
}

GLuint GlBackend::create_framebuffer()
{
    GLuint name = 0;
    gl_.CreateFramebuffers(1, &name);
    if (name) count(GlObjectKind::framebuffer, 1);
    return name;
}

GLuint GlBackend::create_buffer()
{
    GLuint name = 0;
    gl_.CreateBuffers(1, &name);
    if (name) count(GlObjectKind::buffer, 1);
    return name;
}

GLuint GlBackend::create_vertex_array()
{
    GLuint name = 0;
    gl_.CreateVertexArrays(1, &name);
    if (name) count(GlObjectKind::vertex_array, 1);
    return name;
}

GLuint GlBackend::create_sampler()
{
    GLuint name = 0;
    gl_.CreateSamplers(1, &name);
    if (name) count(GlObjectKind::sampler, 1);
    return name;
}

GLuint GlBackend::create_program(const char *vertex_src, const char *fragment_src, std::string *log)
{
    auto compile = [&](GLenum type, const char *src) -> GLuint {
        GLuint shader = gl_.CreateShader(type);
        gl_.ShaderSource(shader, 1, &src, nullptr);
        gl_.CompileShader(shader);
        GLint ok = 0;
        gl_.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char buf[1024] = {};
            gl_.GetShaderInfoLog(shader, sizeof buf, nullptr, buf);
            if (log) *log += buf;
            gl_.DeleteShader(shader);
            return 0;
        }
        return shader;
    };
    GLuint vs = compile(GL_VERTEX_SHADER, vertex_src);
    GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_src);
    if (!vs || !fs) {
        if (vs) gl_.DeleteShader(vs);
        if (fs) gl_.DeleteShader(fs);
        return 0;
    }
    GLuint program = gl_.CreateProgram();
    gl_.AttachShader(program, vs);
    gl_.AttachShader(program, fs);
    gl_.LinkProgram(program);
    gl_.DeleteShader(vs);
    gl_.DeleteShader(fs);
    GLint ok = 0;
    gl_.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char buf[1024] = {};
        gl_.GetProgramInfoLog(program, sizeof buf, nullptr, buf);
        if (log) *log += buf;
        gl_.DeleteProgram(program);
        return 0;
    }
    count(GlObjectKind::program, 1);
    return program;
}

void GlBackend::delete_object(GlObjectKind kind, GLuint name)
{
    if (!name) return;
    switch (kind) {
    case GlObjectKind::texture: gl_.DeleteTextures(1, &name); break;
    case GlObjectKind::renderbuffer: gl_.DeleteRenderbuffers(1, &name); break;
    case GlObjectKind::framebuffer: gl_.DeleteFramebuffers(1, &name); break;
    case GlObjectKind::buffer: gl_.DeleteBuffers(1, &name); break;
    case GlObjectKind::vertex_array: gl_.DeleteVertexArrays(1, &name); break;
    case GlObjectKind::program: gl_.DeleteProgram(name); break;
    case GlObjectKind::sampler: gl_.DeleteSamplers(1, &name); break;
    case GlObjectKind::count: return;
    }
    count(kind, -1);
}

} // namespace d3dx_compat
