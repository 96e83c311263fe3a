// Headless OpenGL context creation: one small class per backend, nothing else.
// The renderer (backend/) loads its GL function table through get_proc_address;
// no file here draws or knows about Direct3D (CONVENTIONS point 5).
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
    virtual ~GlContext() = default;
    // Makes the context current on this thread; cheap when it already is.
    virtual bool make_current() = 0;
    // Never trust a non-NULL result on OSMesa (it returns one for any name):
    // callers check the GL version instead.
    virtual GlProc get_proc_address(const char *name) = 0;
    virtual BackendKind kind() const = 0;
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
