// Backend selection (headless.h API, then D3DX_COMPAT_BACKEND, then OSMesa).
#include "platform/gl_context.h"

#include "headless.h"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace d3dx_compat {
namespace {
D3DX_COMPAT_BACKEND g_requested = D3DX_COMPAT_BACKEND_DEFAULT;
}

namespace {
thread_local GlContext *t_current = nullptr;
std::atomic<bool> g_process_exiting{false};
void mark_process_exiting() { g_process_exiting.store(true); }
} // namespace

bool GlContext::process_exiting() { return g_process_exiting.load(); }

GlContext::~GlContext() = default;

bool GlContext::make_current()
{
    if (t_current == this) return true;
    if (t_current) t_current->do_release_current();
    t_current = nullptr;
    if (!do_make_current()) return false;
    t_current = this;
    // After the first successful MakeCurrent, so that it runs before Mesa's handlers.
    static const bool exit_hook = (std::atexit(mark_process_exiting), true);
    (void)exit_hook;
    return true;
}

void GlContext::forget_current()
{
    if (t_current == this) t_current = nullptr;
}

const char *backend_name(BackendKind kind) { return kind == BackendKind::egl ? "egl" : "osmesa"; }

bool selected_backend(BackendKind *kind, std::string *error)
{
    if (g_requested == D3DX_COMPAT_BACKEND_OSMESA) {
        *kind = BackendKind::osmesa;
        return true;
    }
    if (g_requested == D3DX_COMPAT_BACKEND_EGL) {
        *kind = BackendKind::egl;
        return true;
    }
    const char *env = std::getenv("D3DX_COMPAT_BACKEND");
    if (!env || !*env || std::strcmp(env, "osmesa") == 0) {
        *kind = BackendKind::osmesa;
        return true;
    }
    if (std::strcmp(env, "egl") == 0) {
        *kind = BackendKind::egl;
        return true;
    }
    if (error) *error = std::string("D3DX_COMPAT_BACKEND='") + env + "' is not a backend (use osmesa or egl)";
    return false;
}

std::unique_ptr<GlContext> create_selected_context(std::string *error)
{
    BackendKind kind;
    if (!selected_backend(&kind, error)) return nullptr;
    return kind == BackendKind::egl ? create_egl_context(error) : create_osmesa_context(error);
}

} // namespace d3dx_compat

extern "C" HRESULT WINAPI D3DXCompatSetBackend(D3DX_COMPAT_BACKEND backend)
{
    if (backend != D3DX_COMPAT_BACKEND_DEFAULT && backend != D3DX_COMPAT_BACKEND_OSMESA &&
        backend != D3DX_COMPAT_BACKEND_EGL)
        return E_INVALIDARG;
    d3dx_compat::g_requested = backend;
    return S_OK;
}

extern "C" D3DX_COMPAT_BACKEND WINAPI D3DXCompatGetBackend()
{
    d3dx_compat::BackendKind kind;
    if (!d3dx_compat::selected_backend(&kind, nullptr)) return D3DX_COMPAT_BACKEND_DEFAULT;
    return kind == d3dx_compat::BackendKind::egl ? D3DX_COMPAT_BACKEND_EGL : D3DX_COMPAT_BACKEND_OSMESA;
}
