#include "device/diagnostics.h"

#include <cstdio>
#include <mutex>
#include <set>

#include "headless.h"

namespace d3dx_compat {
namespace {

constexpr size_t kKeptMessages = 4096;
std::mutex g_mutex;
std::set<std::string> g_printed;
std::vector<std::string> g_reported;
thread_local std::string g_last_error;

const char *hr_name(HRESULT hr)
{
    switch (hr) {
    case D3D_OK: return "D3D_OK"; // a warning: the call goes on (e.g. a draw with a degraded state)
    case D3DERR_INVALIDCALL: return "D3DERR_INVALIDCALL";
    case D3DERR_NOTAVAILABLE: return "D3DERR_NOTAVAILABLE";
    case D3DERR_NOTFOUND: return "D3DERR_NOTFOUND";
    case D3DERR_OUTOFVIDEOMEMORY: return "D3DERR_OUTOFVIDEOMEMORY";
    case E_NOTIMPL: return "E_NOTIMPL";
    case E_OUTOFMEMORY: return "E_OUTOFMEMORY";
    default: return "an error";
    }
}

HRESULT report(const std::string &message, HRESULT hr)
{
    std::lock_guard<std::mutex> lock(g_mutex);
    g_reported.push_back(message);
    // Only the latest ones are kept: an app repeating a refused call every
    // frame must not grow memory without bound (about 110 bytes per call).
    if (g_reported.size() > kKeptMessages)
        g_reported.erase(g_reported.begin(), g_reported.begin() + static_cast<long>(kKeptMessages / 2));
    if (g_printed.insert(message).second) std::fprintf(stderr, "%s\n", message.c_str());
    return hr;
}

} // namespace

HRESULT report_unsupported(const char *function, const char *what, HRESULT hr)
{
    // Messages built elsewhere (the fixed-function key's) already end in "is
    // not supported"; saying it twice read "... is not supported is not supported".
    const std::string w = what;
    const bool says_so = w.find("not supported") != std::string::npos;
    return report(std::string("d3dx_compat: ") + function + ": " + w + (says_so ? "" : " is not supported") +
                      "; returning " + hr_name(hr),
                  hr);
}

HRESULT report_invalid_call(const char *function, const char *why, HRESULT hr)
{
    return report(std::string("d3dx_compat: ") + function + ": " + why + "; returning " + hr_name(hr), hr);
}

void set_last_error(const std::string &message) { g_last_error = message; }

std::vector<std::string> reported_messages()
{
    std::lock_guard<std::mutex> lock(g_mutex);
    return g_reported;
}

void clear_reported_messages()
{
    std::lock_guard<std::mutex> lock(g_mutex);
    g_reported.clear();
}

} // namespace d3dx_compat

extern "C" const char *WINAPI D3DXCompatGetLastError(void) { return d3dx_compat::g_last_error.c_str(); }
