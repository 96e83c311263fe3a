/* dxutil.h - the DirectX 8.1 SDK framework's DXUtil helpers, headless.
 *
 * WHAT IT DOES: SAFE_* macros; DXUtil_Timer on a monotonic clock with the
 * SDK's commands (TIMER_ADVANCE steps a stopped timer by 0.1 s);
 * DXUtil_FindMediaFile looks for a regular file as given (relative to the
 * current directory), then in DXUtil_GetDXSDKMediaPath(); that path is the
 * environment variable D3DX_COMPAT_MEDIA_PATH (a '/' appended when missing),
 * or "" when unset (the SDK read it from the registry). A file not found makes
 * FindMediaFile copy the name into strPath, return E_FAIL and remember the name
 * for the D3DAPPERR_MEDIANOTFOUND message. The string conversions use the C
 * library's mbstowcs / wcstombs (current locale) and always terminate the
 * destination. DXUtil_Trace formats like printf and writes to stderr.
 * DOES NOT: read or write the registry (the DXUtil_*RegKey functions return
 * E_NOTIMPL and print a message naming themselves).
 * Input strings are const (the SDK wrote TCHAR*): every SDK call still compiles.
 * Public header: compiles as C++11.
 */
#ifndef D3DX_COMPAT_DXUTIL_H
#define D3DX_COMPAT_DXUTIL_H

#include "dx8_win32.h"

#define SAFE_DELETE(p)                                                                                                 \
    {                                                                                                                  \
        if (p) {                                                                                                       \
            delete (p);                                                                                                \
            (p) = NULL;                                                                                                \
        }                                                                                                              \
    }
#define SAFE_DELETE_ARRAY(p)                                                                                           \
    {                                                                                                                  \
        if (p) {                                                                                                       \
            delete[](p);                                                                                               \
            (p) = NULL;                                                                                                \
        }                                                                                                              \
    }
#define SAFE_RELEASE(p)                                                                                                \
    {                                                                                                                  \
        if (p) {                                                                                                       \
            (p)->Release();                                                                                            \
            (p) = NULL;                                                                                                \
        }                                                                                                              \
    }

const TCHAR *DXUtil_GetDXSDKMediaPath();
HRESULT DXUtil_FindMediaFile(TCHAR *strPath, const TCHAR *strFilename);

HRESULT DXUtil_WriteStringRegKey(HKEY hKey, const TCHAR *strRegName, const TCHAR *strValue);
HRESULT DXUtil_WriteIntRegKey(HKEY hKey, const TCHAR *strRegName, DWORD dwValue);
HRESULT DXUtil_WriteGuidRegKey(HKEY hKey, const TCHAR *strRegName, GUID guidValue);
HRESULT DXUtil_WriteBoolRegKey(HKEY hKey, const TCHAR *strRegName, BOOL bValue);
HRESULT DXUtil_ReadStringRegKey(HKEY hKey, const TCHAR *strRegName, TCHAR *strValue, DWORD dwLength,
                                const TCHAR *strDefault);
HRESULT DXUtil_ReadIntRegKey(HKEY hKey, const TCHAR *strRegName, DWORD *pdwValue, DWORD dwDefault);
HRESULT DXUtil_ReadGuidRegKey(HKEY hKey, const TCHAR *strRegName, GUID *pGuidValue, GUID &guidDefault);
HRESULT DXUtil_ReadBoolRegKey(HKEY hKey, const TCHAR *strRegName, BOOL *pbValue, BOOL bDefault);

enum TIMER_COMMAND {
    TIMER_RESET,
    TIMER_START,
    TIMER_STOP,
    TIMER_ADVANCE,
    TIMER_GETABSOLUTETIME,
    TIMER_GETAPPTIME,
    TIMER_GETELAPSEDTIME
};
/* Seconds. RESET/START/STOP/ADVANCE return 0; an unknown command returns -1. */
FLOAT __stdcall DXUtil_Timer(TIMER_COMMAND command);

VOID DXUtil_ConvertAnsiStringToWide(WCHAR *wstrDestination, const CHAR *strSource, int cchDestChar = -1);
VOID DXUtil_ConvertWideStringToAnsi(CHAR *strDestination, const WCHAR *wstrSource, int cchDestChar = -1);
VOID DXUtil_ConvertGenericStringToAnsi(CHAR *strDestination, const TCHAR *tstrSource, int cchDestChar = -1);
VOID DXUtil_ConvertGenericStringToWide(WCHAR *wstrDestination, const TCHAR *tstrSource, int cchDestChar = -1);
VOID DXUtil_ConvertAnsiStringToGeneric(TCHAR *tstrDestination, const CHAR *strSource, int cchDestChar = -1);
VOID DXUtil_ConvertWideStringToGeneric(TCHAR *tstrDestination, const WCHAR *wstrSource, int cchDestChar = -1);

VOID DXUtil_Trace(const TCHAR *strMsg, ...);
/* "file(line): hr=0x...: msg" to stderr; returns hr. */
HRESULT _DbgOut(const TCHAR *strFile, DWORD dwLine, HRESULT hr, const TCHAR *strMsg);

#if defined(DEBUG) || defined(_DEBUG)
#define DXTRACE DXUtil_Trace
#define DEBUG_MSG(str) _DbgOut(__FILE__, (DWORD)__LINE__, 0, str)
#else
#define DXTRACE sizeof
#define DEBUG_MSG(str) (0L)
#endif

#endif /* D3DX_COMPAT_DXUTIL_H */
