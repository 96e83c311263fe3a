// Headless OpenGL context creation: one small class per backend, nothing else.
// The renderer (backend/) loads its GL function table through get_proc_address;
// no file here draws or knows about Direct3D.
#pragma once

#include <memory>
#include <string>

namespace d3dx_compat {

using GlProc = void (*)();

enum class BackendKind { osmesa, egl };

const char *backend_name(BackendKind kind);

// An OpenGL 4.5 core context with no default framebuffer worth drawing into:
// everything renders into FBOs.
class GlContext {
public:
    virtual ~GlContext();
    // Makes the context current on this thread; cheap when it already is.
    // Tracks the last context made current by any backend on this thread, so
    // that an OSMesa and an EGL device used alternately never share dispatch.
    bool make_current();
    // Never trust a non-NULL result on OSMesa (it returns one for any name):
    // callers check the GL version instead.
    virtual GlProc get_proc_address(const char *name) = 0;
    virtual BackendKind kind() const = 0;

protected:
    virtual bool do_make_current() = 0;
    // Un-makes this context current. OSMesa and EGL share Mesa's GL dispatch,
    // and each skips a MakeCurrent it believes is a no-op, so the previous
    // context is released before another is made current.
    virtual void do_release_current() = 0;
    // Called by derived destructors before they destroy the native context.
    void forget_current();
    // True once exit() has begun running atexit handlers. Mesa registers its
    // own (llvmpipe's thread queues, screens) when a context is first made
    // current; a context destroyed after they ran - a device held in a static
    // and released by its destructor - crashes inside OSMesaMakeCurrent. So a
    // handler registered after Mesa's (it runs first) sets this flag, and the
    // derived destructors then leave the native context to the OS.
    static bool process_exiting();
};

// Each returns nullptr and sets *error (one line naming the cause) on failure.
std::unique_ptr<GlContext> create_osmesa_context(std::string *error);
std::unique_ptr<GlContext> create_egl_context(std::string *error);

// Backend selection: headless.h's D3DXCompatSetBackend() if called, else the
// environment variable D3DX_COMPAT_BACKEND=osmesa|egl, else OSMesa.
// Returns false (and *error) for an unknown environment value.
bool selected_backend(BackendKind *kind, std::string *error);
std::unique_ptr<GlContext> create_selected_context(std::string *error);

} // namespace d3dx_compat
