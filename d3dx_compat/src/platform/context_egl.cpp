// EGL context creation without any window system: the first EGL device
// (EGL_EXT_platform_device: the path to a GPU) if one works, else Mesa's
// surfaceless platform. A 4.5 core context made current with no surface.
#include "platform/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>

namespace d3dx_compat {
namespace {

class EglContext final : public GlContext {
public:
    EglContext(EGLDisplay dpy, EGLContext ctx) : dpy_(dpy), ctx_(ctx) {}
    ~EglContext() override
    {
        forget_current();
        if (process_exiting()) return; // see GlContext::process_exiting
        if (eglGetCurrentContext() == ctx_) eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(dpy_, ctx_);
        // The display is shared by every context of the process (eglInitialize is
        // reference-counted per display in Mesa only with EGL_KHR_display_reference),
        // so it is left initialised.
    }
    bool do_make_current() override { return eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_) == EGL_TRUE; }
    void do_release_current() override { eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }
    GlProc get_proc_address(const char *name) override { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); }
    BackendKind kind() const override { return BackendKind::egl; }

private:
    EGLDisplay dpy_;
    EGLContext ctx_;
};

bool has_extension(const char *list, const char *name)
{
    if (!list) return false;
    const size_t n = std::strlen(name);
    for (const char *p = list; (p = std::strstr(p, name)) != nullptr; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

EGLContext create_core_context(EGLDisplay dpy)
{
    if (!eglBindAPI(EGL_OPENGL_API)) return EGL_NO_CONTEXT;
    const EGLint attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION,           4,       EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    return eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
}

EGLDisplay initialise(EGLDisplay dpy)
{
    if (dpy == EGL_NO_DISPLAY) return EGL_NO_DISPLAY;
    EGLint major = 0, minor = 0;
    return eglInitialize(dpy, &major, &minor) ? dpy : EGL_NO_DISPLAY;
}

} // namespace

std::unique_ptr<GlContext> create_egl_context(std::string *error)
{
    const char *client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!client_ext || !get_platform_display) {
        if (error) *error = "EGL: eglGetPlatformDisplayEXT is not available (no EGL_EXT_platform_base)";
        return nullptr;
    }
    EGLDisplay candidates[2] = {EGL_NO_DISPLAY, EGL_NO_DISPLAY};
    if (has_extension(client_ext, "EGL_EXT_platform_device")) {
        auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        EGLDeviceEXT devices[4];
        EGLint count = 0;
        if (query_devices && query_devices(4, devices, &count) && count > 0)
            candidates[0] = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
    }
    if (has_extension(client_ext, "EGL_MESA_platform_surfaceless"))
        candidates[1] = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);

    for (EGLDisplay candidate : candidates) {
        EGLDisplay dpy = initialise(candidate);
        if (dpy == EGL_NO_DISPLAY) continue;
        const char *ext = eglQueryString(dpy, EGL_EXTENSIONS);
        if (!has_extension(ext, "EGL_KHR_no_config_context") || !has_extension(ext, "EGL_KHR_surfaceless_context"))
            continue;
        EGLContext ctx = create_core_context(dpy);
        if (ctx == EGL_NO_CONTEXT) continue;
        std::unique_ptr<GlContext> result(new EglContext(dpy, ctx));
        if (result->make_current()) return result;
    }
    if (error) *error = "EGL: no device or surfaceless display gave an OpenGL 4.5 core context";
    return nullptr;
}

} // namespace d3dx_compat
