/* d3dapp.h - the DirectX 8.1 SDK framework's CD3DApplication, headless.
 *
 * WHAT IT DOES: Create() builds the device list of the default adapter (our
 * IDirect3D8 has one HAL device), asks ConfirmDevice for each vertex-processing
 * behaviour in the SDK's order (hardware, mixed, software) and uses the first
 * one confirmed, picks the first depth/stencil format with at least
 * m_dwMinDepthBits / m_dwMinStencilBits that the device accepts (when
 * m_bUseDepthBuffer), creates the device offscreen (windowed, X8R8G8B8 back
 * buffer of m_dwCreationWidth x m_dwCreationHeight, or --size), then calls
 * OneTimeSceneInit, InitDeviceObjects, RestoreDeviceObjects. Run() renders the
 * frames the command line asks for (--frames, default 1): frame i calls
 * FrameMove and Render with m_fTime = i * step and m_fElapsedTime = step
 * (--fixed-step, default 1/60 s), updates m_fFPS / m_strFrameStats and
 * Presents; with --out-dir every presented frame is saved as
 * DIR/frame_NNNN.png, all or none (an existing frame file keeps its mode and
 * owner; a symbolic link to a regular file on the same file system is written
 * through, as D3DXSaveSurfaceToFile does; anything else is refused before the
 * first frame). Then it calls InvalidateDeviceObjects,
 * DeleteDeviceObjects, releases the device (a reference left over is
 * D3DAPPERR_NONZEROREFCOUNT) and calls FinalCleanup.
 * A failed Create undoes what succeeded and, once OneTimeSceneInit was
 * called, calls FinalCleanup (the SDK's WM_CLOSE after its message box did).
 * Errors: a failed step prints "<window title>: <D3DAPPERR_ name or HRESULT>:
 * <message>" on stderr, and the process exits non-zero whatever WinMain
 * returns (the SDK showed a message box); no frame file is left behind.
 * Pause(TRUE) freezes time: frames still render and present, FrameMove is not
 * called and m_fTime stays, m_fElapsedTime is 0, until Pause(FALSE) as often.
 * DOES NOT: open windows, switch to fullscreen, show the device-selection
 * dialog, or send window messages to MsgProc (the framework never calls it).
 * Public header: compiles as C++11.
 */
#ifndef D3DX_COMPAT_D3DAPP_H
#define D3DX_COMPAT_D3DAPP_H

#include "dx8_win32.h"
#include <d3dx_compat/d3d8.h>

#include <string>
#include <vector>

enum APPMSGTYPE { MSG_NONE, MSGERR_APPMUSTEXIT, MSGWARN_SWITCHEDTOREF };

#define D3DAPPERR_NODIRECT3D 0x82000001
#define D3DAPPERR_NOWINDOW 0x82000002
#define D3DAPPERR_NOCOMPATIBLEDEVICES 0x82000003
#define D3DAPPERR_NOWINDOWABLEDEVICES 0x82000004
#define D3DAPPERR_NOHARDWAREDEVICE 0x82000005
#define D3DAPPERR_HALNOTCOMPATIBLE 0x82000006
#define D3DAPPERR_NOWINDOWEDHAL 0x82000007
#define D3DAPPERR_NODESKTOPHAL 0x82000008
#define D3DAPPERR_NOHALTHISMODE 0x82000009
#define D3DAPPERR_NONZEROREFCOUNT 0x8200000a
#define D3DAPPERR_MEDIANOTFOUND 0x8200000b
#define D3DAPPERR_RESETFAILED 0x8200000c
#define D3DAPPERR_NULLREFDEVICE 0x8200000d

struct D3DModeInfo {
    DWORD Width;
    DWORD Height;
    D3DFORMAT Format;
    DWORD dwBehavior;
    D3DFORMAT DepthStencilFormat;
};

struct D3DDeviceInfo {
    D3DDEVTYPE DeviceType;
    D3DCAPS8 d3dCaps;
    const TCHAR *strDesc;
    BOOL bCanDoWindowed;
    DWORD dwNumModes;
    D3DModeInfo modes[150];
    DWORD dwCurrentMode;
    BOOL bWindowed;
    D3DMULTISAMPLE_TYPE MultiSampleTypeWindowed;
    D3DMULTISAMPLE_TYPE MultiSampleTypeFullscreen;
};

struct D3DAdapterInfo {
    D3DADAPTER_IDENTIFIER8 d3dAdapterIdentifier;
    D3DDISPLAYMODE d3ddmDesktop;
    DWORD dwNumDevices;
    D3DDeviceInfo devices[5];
    DWORD dwCurrentDevice;
};

class CD3DApplication {
    // Internal state (as the SDK's; m_Adapters is filled by Create).
    D3DAdapterInfo m_Adapters[1];
    DWORD m_dwNumAdapters;
    DWORD m_dwAdapter;
    BOOL m_bWindowed;
    BOOL m_bActive;
    BOOL m_bReady;
    BOOL m_bHasFocus;
    BOOL m_bFrameMoving;
    BOOL m_bSingleStep;
    DWORD m_dwPauseCount;
    UINT m_uMovingFrames;
    BOOL m_bDeviceObjectsInited;
    BOOL m_bDeviceObjectsRestored;
    BOOL m_bOneTimeInited;
    TCHAR m_strErrorDetail[512]; /* appended to the next DisplayErrorMsg */

    HRESULT DisplayErrorMsg(HRESULT hr, DWORD dwType);
    HRESULT BuildDeviceList();
    BOOL FindDepthStencilFormat(UINT iAdapter, D3DDEVTYPE DeviceType, D3DFORMAT TargetFormat,
                                D3DFORMAT *pDepthStencilFormat);
    HRESULT Initialize3DEnvironment();
    HRESULT Cleanup3DEnvironment();
    HRESULT Render3DEnvironment(UINT frame, class FrameSink *sink);
    VOID UpdateStats(UINT frame);

protected:
    D3DPRESENT_PARAMETERS m_d3dpp;
    HWND m_hWnd;
    HWND m_hWndFocus;
    HMENU m_hMenu;
    LPDIRECT3D8 m_pD3D;
    LPDIRECT3DDEVICE8 m_pd3dDevice;
    D3DCAPS8 m_d3dCaps;
    D3DSURFACE_DESC m_d3dsdBackBuffer;
    DWORD m_dwCreateFlags;
    DWORD m_dwWindowStyle;
    RECT m_rcWindowBounds;
    RECT m_rcWindowClient;

    FLOAT m_fTime;
    FLOAT m_fElapsedTime;
    FLOAT m_fFPS;
    TCHAR m_strDeviceStats[90];
    TCHAR m_strFrameStats[90];

    const TCHAR *m_strWindowTitle;
    BOOL m_bUseDepthBuffer;
    DWORD m_dwMinDepthBits;
    DWORD m_dwMinStencilBits;
    DWORD m_dwCreationWidth;
    DWORD m_dwCreationHeight;
    BOOL m_bShowCursorWhenFullscreen;
    BOOL m_bClipCursorWhenFullscreen;

    virtual HRESULT ConfirmDevice(D3DCAPS8 *, DWORD, D3DFORMAT) { return S_OK; }
    virtual HRESULT OneTimeSceneInit() { return S_OK; }
    virtual HRESULT InitDeviceObjects() { return S_OK; }
    virtual HRESULT RestoreDeviceObjects() { return S_OK; }
    virtual HRESULT FrameMove() { return S_OK; }
    virtual HRESULT Render() { return S_OK; }
    virtual HRESULT InvalidateDeviceObjects() { return S_OK; }
    virtual HRESULT DeleteDeviceObjects() { return S_OK; }
    virtual HRESULT FinalCleanup() { return S_OK; }

    /* d3dx_compat extension (not in the SDK): the text appended to the next
     * error the framework reports ("<title>: <error>: <detail>"), for example
     * set by an overridable before it returns a failure. A detail set by the
     * program is kept; the framework's own ("Render failed at frame 3 ...")
     * only fills an empty one. */
    VOID SetErrorDetail(const TCHAR *strFormat, ...);

public:
    virtual HRESULT Create(HINSTANCE hInstance);
    virtual INT Run();
    virtual LRESULT MsgProc(HWND hWnd, UINT uMsg, WPARAM wParam, LPARAM lParam);
    virtual VOID Pause(BOOL bPause);

    /* d3dx_compat extension (not in the SDK), for programs, tests and
     * benchmarks that call Create() and then drive the device themselves
     * instead of Run(): what Run() does after its last frame -
     * InvalidateDeviceObjects, DeleteDeviceObjects, releasing the device (a
     * reference left over is D3DAPPERR_NONZEROREFCOUNT, reported on stderr and
     * returned) and FinalCleanup. Does nothing (S_OK) when there is nothing to
     * clean up: after Run(), after a failed Create, or called twice. A derived
     * class calls it from its destructor when it may own device objects. */
    HRESULT D3DXCompatCleanup();

    CD3DApplication();
    virtual ~CD3DApplication();
};

/* The framework's own command-line settings (from main()), for programs and
 * tests that want to read them. Not in the SDK. */
struct D3DXCompatFrameworkSettings {
    UINT frames;        /* --frames N (default 1) */
    FLOAT fixedStep;    /* --fixed-step S (default 1/60) */
    UINT width, height; /* --size WxH (0 x 0 when not given) */
    const char *outDir; /* --out-dir DIR ("" when not given) */
    BOOL framesGiven;   /* --frames was on the command line (frames is 1 either way when not) */
};
const D3DXCompatFrameworkSettings *D3DXCompatGetFrameworkSettings();

/* d3dx_compat extension (not in the SDK): lpCmdLine split back into the
 * arguments it was built from, by CommandLineToArgvW's rules (white space
 * separates; "..." groups; 2n backslashes before a quote are n backslashes,
 * 2n+1 are n and a literal quote; other backslashes are literal) - the inverse
 * of the quoting main() applies to each argument it passes through. NULL or
 * blank: no arguments. */
std::vector<std::string> D3DXCompatSplitCommandLine(const char *lpCmdLine);

#endif /* D3DX_COMPAT_D3DAPP_H */
