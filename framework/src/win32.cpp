// win32.cpp - the headless Win32 equivalents of dx8_win32.h and the
// framework's shared state.
#include "framework_internal.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

namespace d3dx_compat_framework {

namespace {
struct Window {
    unsigned width = 0, height = 0;
} g_window;
bool g_fatal = false;
bool g_quit = false;
POINT g_cursor = {0, 0};
std::string g_missing_media;

std::chrono::steady_clock::time_point start_time()
{
    static const std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
    return t0;
}
} // namespace

Settings &settings()
{
    static Settings s;
    return s;
}

HWND window_handle() { return reinterpret_cast<HWND>(&g_window); }
void set_window_size(unsigned width, unsigned height)
{
    g_window.width = width;
    g_window.height = height;
}
bool is_window(HWND hwnd, unsigned *width, unsigned *height)
{
    if (hwnd != window_handle()) return false;
    if (width) *width = g_window.width;
    if (height) *height = g_window.height;
    return true;
}

void set_fatal() { g_fatal = true; }
bool fatal() { return g_fatal; }
bool quit_requested() { return g_quit; }
void clear_quit() { g_quit = false; }
void set_missing_media(const std::string &name) { g_missing_media = name; }
const std::string &missing_media() { return g_missing_media; }

} // namespace d3dx_compat_framework

using namespace d3dx_compat_framework;

LPTSTR lstrcpyn(LPTSTR dst, LPCTSTR src, int n)
{
    if (!dst || !src || n <= 0) return dst;
    const size_t len = std::strlen(src);
    const size_t k = len < static_cast<size_t>(n - 1) ? len : static_cast<size_t>(n - 1);
    std::memmove(dst, src, k);
    dst[k] = '\0';
    return dst;
}

int MessageBox(HWND, LPCTSTR lpText, LPCTSTR lpCaption, UINT uType)
{
    std::fprintf(stderr, "%s: %s\n", lpCaption ? lpCaption : "Error", lpText ? lpText : "");
    std::fflush(stderr);
    // No user to click: the default button's answer.
    static const int buttons[][3] = {{IDOK, IDOK, IDOK},           {IDOK, IDCANCEL, IDCANCEL},
                                     {IDABORT, IDRETRY, IDIGNORE}, {IDYES, IDNO, IDCANCEL},
                                     {IDYES, IDNO, IDNO},          {IDRETRY, IDCANCEL, IDCANCEL}};
    const unsigned kind = uType & 0xf;
    const unsigned def = (uType >> 8) & 0xf;
    if (kind > 5) return IDOK;
    return buttons[kind][def > 2 ? 0 : def];
}

void OutputDebugString(LPCTSTR s)
{
    if (!s) return;
    std::fputs(s, stderr);
    std::fflush(stderr);
}

HWND GetFocus(void) { return nullptr; }
HWND GetForegroundWindow(void) { return window_handle(); }
HWND GetActiveWindow(void) { return window_handle(); }

DWORD timeGetTime(void)
{
    using namespace std::chrono;
    return static_cast<DWORD>(duration_cast<milliseconds>(steady_clock::now() - start_time()).count());
}
DWORD GetTickCount(void) { return timeGetTime(); }

BOOL QueryPerformanceCounter(LARGE_INTEGER *c)
{
    if (!c) return FALSE;
    using namespace std::chrono;
    c->QuadPart = duration_cast<nanoseconds>(steady_clock::now().time_since_epoch()).count();
    return TRUE;
}
BOOL QueryPerformanceFrequency(LARGE_INTEGER *f)
{
    if (!f) return FALSE;
    f->QuadPart = 1000000000LL;
    return TRUE;
}

void Sleep(DWORD ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

BOOL GetClientRect(HWND hWnd, LPRECT r)
{
    unsigned w = 0, h = 0;
    if (!r || !is_window(hWnd, &w, &h)) return FALSE;
    r->left = r->top = 0;
    r->right = static_cast<LONG>(w);
    r->bottom = static_cast<LONG>(h);
    return TRUE;
}
BOOL GetWindowRect(HWND hWnd, LPRECT r) { return GetClientRect(hWnd, r); }
BOOL GetCursorPos(LPPOINT p)
{
    if (!p) return FALSE;
    *p = g_cursor;
    return TRUE;
}
BOOL SetCursorPos(int x, int y)
{
    g_cursor.x = x;
    g_cursor.y = y;
    return TRUE;
}
// The window's client area is at the screen origin.
BOOL ScreenToClient(HWND hWnd, LPPOINT p) { return p && is_window(hWnd, nullptr, nullptr) ? TRUE : FALSE; }
BOOL ClientToScreen(HWND hWnd, LPPOINT p) { return p && is_window(hWnd, nullptr, nullptr) ? TRUE : FALSE; }
SHORT GetKeyState(int) { return 0; }
SHORT GetAsyncKeyState(int) { return 0; }
void PostQuitMessage(int) { g_quit = true; }
LRESULT DefWindowProc(HWND, UINT, WPARAM, LPARAM) { return 0; }
BOOL SetWindowText(HWND hWnd, LPCTSTR) { return is_window(hWnd, nullptr, nullptr) ? TRUE : FALSE; }
int ShowCursor(BOOL bShow)
{
    static int count = 0;
    count += bShow ? 1 : -1;
    return count;
}
BOOL SetRect(LPRECT r, int l, int t, int rt, int b)
{
    if (!r) return FALSE;
    r->left = l;
    r->top = t;
    r->right = rt;
    r->bottom = b;
    return TRUE;
}
BOOL SetRectEmpty(LPRECT r) { return SetRect(r, 0, 0, 0, 0); }
BOOL InflateRect(LPRECT r, int dx, int dy)
{
    if (!r) return FALSE;
    r->left -= dx;
    r->top -= dy;
    r->right += dx;
    r->bottom += dy;
    return TRUE;
}
BOOL OffsetRect(LPRECT r, int dx, int dy)
{
    if (!r) return FALSE;
    r->left += dx;
    r->right += dx;
    r->top += dy;
    r->bottom += dy;
    return TRUE;
}
BOOL PtInRect(const RECT *r, POINT p)
{
    return r && p.x >= r->left && p.x < r->right && p.y >= r->top && p.y < r->bottom ? TRUE : FALSE;
}
DWORD GetLastError(void) { return 0; }
