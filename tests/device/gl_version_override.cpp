#include "gl_version_override.h"

#include <EGL/egl.h>
#include <GL/glcorearb.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <atomic>
#include <cstdio>
#include <cstring>

namespace {

std::atomic<int> g_major{0}, g_minor{0};
char g_version[64];

// One pair of wrappers per loader: OSMesa's and EGL's functions differ and
// both may be in use in one process.
template <int Loader>
struct Hooks {
    static inline PFNGLGETINTEGERVPROC real_get_integerv = nullptr;
    static inline PFNGLGETSTRINGPROC real_get_string = nullptr;
    static void APIENTRY get_integerv(GLenum pname, GLint *data)
    {
        real_get_integerv(pname, data);
        if (!g_major.load()) return;
        if (pname == GL_MAJOR_VERSION) *data = g_major.load();
        if (pname == GL_MINOR_VERSION) *data = g_minor.load();
    }
    static const GLubyte *APIENTRY get_string(GLenum name)
    {
        if (name == GL_VERSION && g_major.load()) return reinterpret_cast<const GLubyte *>(g_version);
        return real_get_string(name);
    }
    template <typename Proc>
    static Proc wrap(const char *name, Proc p)
    {
        if (!p) return p;
        if (std::strcmp(name, "glGetIntegerv") == 0) {
            real_get_integerv = reinterpret_cast<PFNGLGETINTEGERVPROC>(p);
            return reinterpret_cast<Proc>(&get_integerv);
        }
        if (std::strcmp(name, "glGetString") == 0) {
            real_get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(p);
            return reinterpret_cast<Proc>(&get_string);
        }
        return p;
    }
};

} // namespace

namespace d3dx_compat_test {

void override_gl_version(int major, int minor)
{
    std::snprintf(g_version, sizeof g_version, "%d.%d (version overridden by the test)", major, minor);
    g_minor = minor;
    g_major = major;
}

} // namespace d3dx_compat_test

// The static d3dx_compat_gl library linked into this executable resolves these
// two loaders to the definitions here, which forward to the real ones.
extern "C" GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *name)
{
    using Fn = OSMESAproc (*)(const char *);
    static const Fn next = reinterpret_cast<Fn>(dlsym(RTLD_NEXT, "OSMesaGetProcAddress"));
    return Hooks<0>::wrap(name, next ? next(name) : nullptr);
}

extern "C" EGLAPI __eglMustCastToProperFunctionPointerType EGLAPIENTRY eglGetProcAddress(const char *name)
{
    using Fn = __eglMustCastToProperFunctionPointerType (*)(const char *);
    static const Fn next = reinterpret_cast<Fn>(dlsym(RTLD_NEXT, "eglGetProcAddress"));
    return Hooks<1>::wrap(name, next ? next(name) : nullptr);
}
