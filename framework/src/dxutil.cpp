// dxutil.cpp - DXUtil_* of the headless DX8.1 framework (see dxutil.h).
#include "dxutil.h"

#include "framework_internal.h"

#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/stat.h>

namespace {
bool is_regular_file(const std::string &path)
{
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

HRESULT no_registry(const char *fn)
{
    std::fprintf(stderr, "%s: E_NOTIMPL: there is no registry in the headless framework\n", fn);
    return E_NOTIMPL;
}
} // namespace

const TCHAR *DXUtil_GetDXSDKMediaPath()
{
    static std::string path;
    const char *env = std::getenv("D3DX_COMPAT_MEDIA_PATH");
    path = env ? env : "";
    if (!path.empty() && path.back() != '/') path += '/';
    return path.c_str();
}

HRESULT DXUtil_FindMediaFile(TCHAR *strPath, const TCHAR *strFilename)
{
    if (!strPath || !strFilename) return E_INVALIDARG;
    const std::string name = strFilename;
    const std::string candidates[2] = {name, std::string(DXUtil_GetDXSDKMediaPath()) + name};
    for (const std::string &c : candidates) {
        if (!c.empty() && c.size() < MAX_PATH && is_regular_file(c)) {
            std::memcpy(strPath, c.c_str(), c.size() + 1);
            return S_OK;
        }
    }
    // The SDK's contract: the name itself as the path, and E_FAIL.
    lstrcpyn(strPath, strFilename, MAX_PATH);
    d3dx_compat_framework::set_missing_media(name);
    return E_FAIL;
}

HRESULT DXUtil_WriteStringRegKey(HKEY, const TCHAR *, const TCHAR *) { return no_registry("DXUtil_WriteStringRegKey"); }
HRESULT DXUtil_WriteIntRegKey(HKEY, const TCHAR *, DWORD) { return no_registry("DXUtil_WriteIntRegKey"); }
HRESULT DXUtil_WriteGuidRegKey(HKEY, const TCHAR *, GUID) { return no_registry("DXUtil_WriteGuidRegKey"); }
HRESULT DXUtil_WriteBoolRegKey(HKEY, const TCHAR *, BOOL) { return no_registry("DXUtil_WriteBoolRegKey"); }
HRESULT DXUtil_ReadStringRegKey(HKEY, const TCHAR *, TCHAR *, DWORD, const TCHAR *)
{
    return no_registry("DXUtil_ReadStringRegKey");
}
HRESULT DXUtil_ReadIntRegKey(HKEY, const TCHAR *, DWORD *, DWORD) { return no_registry("DXUtil_ReadIntRegKey"); }
HRESULT DXUtil_ReadGuidRegKey(HKEY, const TCHAR *, GUID *, GUID &) { return no_registry("DXUtil_ReadGuidRegKey"); }
HRESULT DXUtil_ReadBoolRegKey(HKEY, const TCHAR *, BOOL *, BOOL) { return no_registry("DXUtil_ReadBoolRegKey"); }

FLOAT __stdcall DXUtil_Timer(TIMER_COMMAND command)
{
    // The SDK's semantics: a stopped timer reads its stop time; START after
    // STOP shifts the base by the time stopped; the initial state is stopped
    // at 0, so the first START makes the application time 0.
    static bool stopped = true;
    static double base = 0.0, stop = 0.0, last_elapsed = 0.0;
    const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    const double t = stop != 0.0 ? stop : now;
    switch (command) {
    case TIMER_RESET:
        base = t;
        last_elapsed = t;
        stop = 0.0;
        stopped = false;
        return 0.0f;
    case TIMER_START:
        if (stopped) base += now - stop;
        stop = 0.0;
        last_elapsed = now;
        stopped = false;
        return 0.0f;
    case TIMER_STOP:
        if (!stopped) {
            stop = now;
            last_elapsed = now;
            stopped = true;
        }
        return 0.0f;
    case TIMER_ADVANCE:
        if (stopped) stop += 0.1;
        return 0.0f;
    case TIMER_GETABSOLUTETIME: return static_cast<FLOAT>(now);
    case TIMER_GETAPPTIME: return static_cast<FLOAT>(t - base);
    case TIMER_GETELAPSEDTIME: {
        const double e = t - last_elapsed;
        last_elapsed = t;
        return static_cast<FLOAT>(e);
    }
    }
    return -1.0f;
}

namespace {
int dest_count(int cch, size_t source_len) { return cch == -1 ? static_cast<int>(source_len) + 1 : cch; }
} // namespace

VOID DXUtil_ConvertAnsiStringToWide(WCHAR *dst, const CHAR *src, int cch)
{
    if (!dst || !src) return;
    cch = dest_count(cch, std::strlen(src));
    if (cch <= 0) return;
    size_t n = std::mbstowcs(dst, src, static_cast<size_t>(cch - 1));
    if (n == static_cast<size_t>(-1)) n = 0; // invalid multibyte sequence: empty
    dst[n < static_cast<size_t>(cch) ? n : static_cast<size_t>(cch - 1)] = 0;
}

VOID DXUtil_ConvertWideStringToAnsi(CHAR *dst, const WCHAR *src, int cch)
{
    if (!dst || !src) return;
    cch = dest_count(cch, std::wcslen(src));
    if (cch <= 0) return;
    size_t n = std::wcstombs(dst, src, static_cast<size_t>(cch - 1));
    if (n == static_cast<size_t>(-1)) n = 0; // unrepresentable character: empty
    dst[n < static_cast<size_t>(cch) ? n : static_cast<size_t>(cch - 1)] = 0;
}

VOID DXUtil_ConvertGenericStringToAnsi(CHAR *dst, const TCHAR *src, int cch)
{
    if (!dst || !src) return;
    if (cch == -1)
        std::strcpy(dst, src);
    else if (cch > 0)
        lstrcpyn(dst, src, cch);
}
VOID DXUtil_ConvertGenericStringToWide(WCHAR *dst, const TCHAR *src, int cch)
{
    DXUtil_ConvertAnsiStringToWide(dst, src, cch);
}
VOID DXUtil_ConvertAnsiStringToGeneric(TCHAR *dst, const CHAR *src, int cch)
{
    DXUtil_ConvertGenericStringToAnsi(dst, src, cch);
}
VOID DXUtil_ConvertWideStringToGeneric(TCHAR *dst, const WCHAR *src, int cch)
{
    DXUtil_ConvertWideStringToAnsi(dst, src, cch);
}

VOID DXUtil_Trace(const TCHAR *strMsg, ...)
{
    if (!strMsg) return;
    char buf[512];
    va_list ap;
    va_start(ap, strMsg);
    std::vsnprintf(buf, sizeof buf, strMsg, ap);
    va_end(ap);
    OutputDebugString(buf);
}

HRESULT _DbgOut(const TCHAR *strFile, DWORD dwLine, HRESULT hr, const TCHAR *strMsg)
{
    char buf[512];
    std::snprintf(buf, sizeof buf, "%s(%u): hr=0x%08x: %s\n", strFile ? strFile : "?", static_cast<unsigned>(dwLine),
                  static_cast<unsigned>(hr), strMsg ? strMsg : "");
    OutputDebugString(buf);
    return hr;
}
