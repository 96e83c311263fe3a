// d3dapp.cpp - CD3DApplication of the headless DX8.1 framework (see d3dapp.h).
#include "d3dapp.h"

#include "dxutil.h"
#include "framework_internal.h"

#include <d3dx_compat/d3dx8tex.h>

#include <d3dx_compat/headless.h>

#include <cerrno>
#include <climits>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

using namespace d3dx_compat_framework;

const D3DXCompatFrameworkSettings *D3DXCompatGetFrameworkSettings()
{
    static D3DXCompatFrameworkSettings s;
    const Settings &in = settings();
    s.frames = in.frames;
    s.fixedStep = in.fixed_step;
    s.width = in.width;
    s.height = in.height;
    s.outDir = in.out_dir.c_str();
    s.framesGiven = in.frames_given ? TRUE : FALSE;
    return &s;
}

namespace {

std::string hr_hex(HRESULT hr)
{
    char b[16];
    std::snprintf(b, sizeof b, "0x%08x", static_cast<unsigned>(hr));
    return b;
}

const char *behavior_name(DWORD b)
{
    if (b & D3DCREATE_PUREDEVICE) return "pure hw vp";
    if (b & D3DCREATE_HARDWARE_VERTEXPROCESSING) return "hw vp";
    if (b & D3DCREATE_MIXED_VERTEXPROCESSING) return "mixed vp";
    return "sw vp";
}

} // namespace

// --out-dir DIR: frames are saved into a staging directory inside DIR and
// renamed into place only when every frame of the run succeeded. A frame file
// that exists keeps its mode and owner; a symbolic link to a regular file on
// the same file system is written through (the link stays), the rules of
// D3DXSaveSurfaceToFile; anything else is refused before the first frame.
class FrameSink {
public:
    explicit FrameSink(const std::string &dir) : dir_(dir) {}
    ~FrameSink() { abandon(); }

    bool open(std::string *error)
    {
        if (::mkdir(dir_.c_str(), 0777) == 0)
            created_ = true;
        else if (errno != EEXIST)
            return fail(error, "cannot create --out-dir '" + dir_ + "': " + std::strerror(errno));
        struct stat st;
        if (::stat(dir_.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
            return fail(error, "--out-dir '" + dir_ + "' is not a directory");
        staging_ = dir_ + "/.dx8_framework-frames-XXXXXX";
        if (!::mkdtemp(&staging_[0])) {
            const std::string why = std::strerror(errno);
            staging_.clear();
            return fail(error, "cannot write '" + final_path(0) + "': cannot create a staging directory in '" + dir_ +
                                   "': " + why);
        }
        if (::stat(staging_.c_str(), &st) != 0)
            return fail(error, "cannot stat '" + staging_ + "': " + std::strerror(errno));
        staging_dev_ = st.st_dev;
        return true;
    }

    // A destination that exists and is not a regular file (or a link to one on
    // this file system) would only fail at the end, after every frame was
    // rendered: refuse it first.
    bool check_destinations(UINT frames, std::string *error)
    {
        targets_.assign(frames, Target());
        for (UINT i = 0; i < frames; ++i)
            if (!resolve(final_path(i), &targets_[i], error)) return false;
        return true;
    }

    bool save(UINT i, IDirect3DSurface8 *surface, std::string *error)
    {
        const std::string tmp = staging_ + name(i);
        const HRESULT hr = D3DXSaveSurfaceToFileA(tmp.c_str(), D3DXIFF_PNG, surface, NULL, NULL);
        if (FAILED(hr)) {
            ::unlink(tmp.c_str());
            return fail(error,
                        "cannot write '" + final_path(i) + "': D3DXSaveSurfaceToFile failed (" + hr_hex(hr) + ")");
        }
        staged_.push_back(tmp);
        if (i < targets_.size() && targets_[i].exists) { // an existing frame file keeps its mode and owner
            const struct stat &was = targets_[i].old;
            struct stat now;
            if (::stat(tmp.c_str(), &now) != 0 ||
                ((now.st_uid != was.st_uid || now.st_gid != was.st_gid) &&
                 ::chown(tmp.c_str(), was.st_uid, was.st_gid) != 0) ||
                ::chmod(tmp.c_str(), was.st_mode & 07777) != 0)
                return fail(error,
                            "cannot keep the mode and owner of '" + final_path(i) + "': " + std::strerror(errno));
        }
        return true;
    }

    bool commit(std::string *error)
    {
        for (size_t i = 0; i < staged_.size(); ++i) {
            const std::string dest = i < targets_.size() ? targets_[i].dest : final_path(static_cast<UINT>(i));
            if (::rename(staged_[i].c_str(), dest.c_str()) != 0) {
                const std::string why = std::strerror(errno);
                // Frames 0..i-1 are in place already: say exactly what is where.
                *error = "cannot rename '" + staged_[i] + "' to '" + dest + "': " + why + "; frames 0.." +
                         std::to_string(static_cast<long>(i) - 1) + " are in place, the rest in '" + staging_ + "'";
                staged_.clear();
                staging_.clear();
                return false;
            }
        }
        staged_.clear();
        ::rmdir(staging_.c_str());
        staging_.clear();
        created_ = false;
        return true;
    }

    void abandon()
    {
        for (const std::string &f : staged_) ::unlink(f.c_str());
        staged_.clear();
        if (!staging_.empty()) ::rmdir(staging_.c_str());
        staging_.clear();
        if (created_) ::rmdir(dir_.c_str());
        created_ = false;
    }

private:
    struct Target {
        std::string dest; // where the frame is renamed to
        bool exists = false;
        struct stat old; // what is there now (exists)
    };

    static const char *kind(mode_t m)
    {
        if (S_ISDIR(m)) return "a directory";
        if (S_ISFIFO(m)) return "a FIFO";
        if (S_ISCHR(m)) return "a character device";
        if (S_ISBLK(m)) return "a block device";
        if (S_ISSOCK(m)) return "a socket";
        if (S_ISLNK(m)) return "a symbolic link";
        return "not a file";
    }

    bool resolve(const std::string &path, Target *t, std::string *error)
    {
        t->dest = path;
        t->exists = false;
        struct stat lst;
        if (::lstat(path.c_str(), &lst) != 0) {
            if (errno == ENOENT) return true;
            return fail(error, "cannot write '" + path + "': " + std::strerror(errno));
        }
        if (S_ISLNK(lst.st_mode)) {
            char resolved[PATH_MAX];
            if (!::realpath(path.c_str(), resolved) || ::stat(resolved, &t->old) != 0)
                return fail(error, "cannot write '" + path +
                                       "': it is a symbolic link whose target cannot be resolved (" +
                                       std::strerror(errno) + ")");
            if (!S_ISREG(t->old.st_mode))
                return fail(error, "cannot write '" + path + "' (-> '" + resolved +
                                       "'): its target is not a regular file (" + kind(t->old.st_mode) + ")");
            if (t->old.st_dev != staging_dev_)
                return fail(error, "cannot write '" + path + "': it links to '" + resolved +
                                       "' on another file system (a frame is moved into place by rename)");
            t->dest = resolved;
            t->exists = true;
            return true;
        }
        if (!S_ISREG(lst.st_mode))
            return fail(error,
                        "cannot write '" + path + "': it exists and is not a regular file (" + kind(lst.st_mode) + ")");
        t->old = lst;
        t->exists = true;
        return true;
    }

    static std::string name(UINT i)
    {
        char b[32];
        std::snprintf(b, sizeof b, "/frame_%04u.png", i);
        return b;
    }
    std::string final_path(UINT i) const { return dir_ + name(i); }
    bool fail(std::string *error, const std::string &why)
    {
        *error = why;
        return false;
    }

    std::string dir_, staging_;
    dev_t staging_dev_ = 0;
    std::vector<Target> targets_;
    std::vector<std::string> staged_;
    bool created_ = false;
};

CD3DApplication::CD3DApplication()
{
    std::memset(m_Adapters, 0, sizeof m_Adapters);
    m_dwNumAdapters = 0;
    m_dwAdapter = 0;
    m_bWindowed = TRUE;
    m_bActive = FALSE;
    m_bReady = FALSE;
    m_bHasFocus = FALSE;
    m_bFrameMoving = TRUE;
    m_bSingleStep = FALSE;
    m_dwPauseCount = 0;
    m_uMovingFrames = 0;
    m_bDeviceObjectsInited = FALSE;
    m_bDeviceObjectsRestored = FALSE;
    m_bOneTimeInited = FALSE;
    m_strErrorDetail[0] = '\0';

    std::memset(&m_d3dpp, 0, sizeof m_d3dpp);
    m_hWnd = NULL;
    m_hWndFocus = NULL;
    m_hMenu = NULL;
    m_pD3D = NULL;
    m_pd3dDevice = NULL;
    std::memset(&m_d3dCaps, 0, sizeof m_d3dCaps);
    std::memset(&m_d3dsdBackBuffer, 0, sizeof m_d3dsdBackBuffer);
    m_dwCreateFlags = 0;
    m_dwWindowStyle = 0;
    std::memset(&m_rcWindowBounds, 0, sizeof m_rcWindowBounds);
    std::memset(&m_rcWindowClient, 0, sizeof m_rcWindowClient);

    m_fTime = 0.0f;
    m_fElapsedTime = 0.0f;
    m_fFPS = 0.0f;
    m_strDeviceStats[0] = _T('\0');
    m_strFrameStats[0] = _T('\0');

    m_strWindowTitle = _T("D3D8 Application");
    m_bUseDepthBuffer = FALSE;
    m_dwMinDepthBits = 16;
    m_dwMinStencilBits = 0;
    m_dwCreationWidth = 400;
    m_dwCreationHeight = 300;
    m_bShowCursorWhenFullscreen = FALSE;
    m_bClipCursorWhenFullscreen = TRUE;
}

CD3DApplication::~CD3DApplication()
{
    // A program that never ran Run() (or returned early) still gives the device back.
    if (m_pd3dDevice) {
        m_pd3dDevice->Release();
        m_pd3dDevice = NULL;
    }
    SAFE_RELEASE(m_pD3D);
}

HRESULT CD3DApplication::DisplayErrorMsg(HRESULT hr, DWORD dwType)
{
    std::string what;
    switch (static_cast<DWORD>(hr)) {
    case D3DAPPERR_NODIRECT3D: what = "D3DAPPERR_NODIRECT3D: Direct3DCreate8 failed"; break;
    case D3DAPPERR_NOWINDOW: what = "D3DAPPERR_NOWINDOW: no window"; break;
    case D3DAPPERR_NOCOMPATIBLEDEVICES: what = "D3DAPPERR_NOCOMPATIBLEDEVICES: no compatible Direct3D device"; break;
    case D3DAPPERR_NOWINDOWABLEDEVICES:
        what = "D3DAPPERR_NOWINDOWABLEDEVICES: no device can render into a window";
        break;
    case D3DAPPERR_NOHARDWAREDEVICE: what = "D3DAPPERR_NOHARDWAREDEVICE: no hardware device"; break;
    case D3DAPPERR_HALNOTCOMPATIBLE:
        what = "D3DAPPERR_HALNOTCOMPATIBLE: the program needs what the HAL device does not have";
        break;
    case D3DAPPERR_NOWINDOWEDHAL: what = "D3DAPPERR_NOWINDOWEDHAL: the HAL device cannot render windowed"; break;
    case D3DAPPERR_NODESKTOPHAL: what = "D3DAPPERR_NODESKTOPHAL: the HAL device cannot use the desktop format"; break;
    case D3DAPPERR_NOHALTHISMODE: what = "D3DAPPERR_NOHALTHISMODE: the HAL device cannot use this mode"; break;
    case D3DAPPERR_NONZEROREFCOUNT:
        what = "D3DAPPERR_NONZEROREFCOUNT: a D3D object still has references after cleanup (not all objects were "
               "released)";
        break;
    case D3DAPPERR_MEDIANOTFOUND:
        what = "D3DAPPERR_MEDIANOTFOUND: could not load required media";
        if (!missing_media().empty())
            what += " (not found: '" + missing_media() +
                    "'; searched the current directory and D3DX_COMPAT_MEDIA_PATH='" + DXUtil_GetDXSDKMediaPath() +
                    "')";
        break;
    case D3DAPPERR_RESETFAILED: what = "D3DAPPERR_RESETFAILED: could not reset the Direct3D device"; break;
    case D3DAPPERR_NULLREFDEVICE: what = "D3DAPPERR_NULLREFDEVICE: the reference device renders nothing"; break;
    case static_cast<DWORD>(E_OUTOFMEMORY): what = "E_OUTOFMEMORY: not enough memory"; break;
    case static_cast<DWORD>(D3DERR_OUTOFVIDEOMEMORY): what = "D3DERR_OUTOFVIDEOMEMORY: not enough video memory"; break;
    default: what = "error " + hr_hex(hr); break;
    }
    if (m_strErrorDetail[0]) {
        what += std::string(": ") + m_strErrorDetail;
        m_strErrorDetail[0] = '\0';
    }
    std::fprintf(stderr, "%s: %s\n", m_strWindowTitle ? m_strWindowTitle : "D3D8 Application", what.c_str());
    std::fflush(stderr);
    if (dwType == MSGERR_APPMUSTEXIT) set_fatal();
    return hr;
}

VOID CD3DApplication::SetErrorDetail(const TCHAR *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    std::vsnprintf(m_strErrorDetail, sizeof m_strErrorDetail, fmt, ap);
    va_end(ap);
}

BOOL CD3DApplication::FindDepthStencilFormat(UINT iAdapter, D3DDEVTYPE DeviceType, D3DFORMAT TargetFormat,
                                             D3DFORMAT *pDepthStencilFormat)
{
    // The SDK's order: the smallest format that has the bits asked for.
    struct Candidate {
        D3DFORMAT format;
        DWORD depth, stencil;
    };
    static const Candidate candidates[] = {{D3DFMT_D16, 16, 0},   {D3DFMT_D15S1, 15, 1},   {D3DFMT_D24X8, 24, 0},
                                           {D3DFMT_D24S8, 24, 8}, {D3DFMT_D24X4S4, 24, 4}, {D3DFMT_D32, 32, 0}};
    for (const Candidate &c : candidates) {
        if (m_dwMinDepthBits > c.depth || m_dwMinStencilBits > c.stencil) continue;
        if (FAILED(m_pD3D->CheckDeviceFormat(iAdapter, DeviceType, TargetFormat, D3DUSAGE_DEPTHSTENCIL,
                                             D3DRTYPE_SURFACE, c.format)))
            continue;
        if (FAILED(m_pD3D->CheckDepthStencilMatch(iAdapter, DeviceType, TargetFormat, TargetFormat, c.format)))
            continue;
        *pDepthStencilFormat = c.format;
        return TRUE;
    }
    return FALSE;
}

HRESULT CD3DApplication::BuildDeviceList()
{
    static const D3DDEVTYPE types[] = {D3DDEVTYPE_HAL, D3DDEVTYPE_REF};
    static const TCHAR *const type_names[] = {_T("HAL"), _T("REF")};
    m_dwNumAdapters = 0;
    D3DAdapterInfo &a = m_Adapters[0];
    std::memset(&a, 0, sizeof a);
    m_pD3D->GetAdapterIdentifier(D3DADAPTER_DEFAULT, 0, &a.d3dAdapterIdentifier);
    if (FAILED(m_pD3D->GetAdapterDisplayMode(D3DADAPTER_DEFAULT, &a.d3ddmDesktop))) {
        SetErrorDetail("IDirect3D8::GetAdapterDisplayMode failed");
        return D3DAPPERR_NOCOMPATIBLEDEVICES;
    }
    const D3DFORMAT format = a.d3ddmDesktop.Format;
    const UINT width = settings().width ? settings().width : m_dwCreationWidth;
    const UINT height = settings().height ? settings().height : m_dwCreationHeight;
    std::string tried;
    bool any_caps = false, rejected_depth = false;
    for (int t = 0; t < 2; ++t) {
        D3DDeviceInfo &dev = a.devices[a.dwNumDevices];
        std::memset(&dev, 0, sizeof dev);
        dev.DeviceType = types[t];
        dev.strDesc = type_names[t];
        if (FAILED(m_pD3D->GetDeviceCaps(D3DADAPTER_DEFAULT, types[t], &dev.d3dCaps))) continue;
        any_caps = true;
        if (FAILED(m_pD3D->CheckDeviceType(D3DADAPTER_DEFAULT, types[t], format, format, TRUE))) continue;
        // The SDK's order of vertex processing, each asked of ConfirmDevice.
        DWORD behaviors[4];
        int nb = 0;
        if (dev.d3dCaps.DevCaps & D3DDEVCAPS_HWTRANSFORMANDLIGHT) {
            if (dev.d3dCaps.DevCaps & D3DDEVCAPS_PUREDEVICE)
                behaviors[nb++] = D3DCREATE_HARDWARE_VERTEXPROCESSING | D3DCREATE_PUREDEVICE;
            behaviors[nb++] = D3DCREATE_HARDWARE_VERTEXPROCESSING;
            behaviors[nb++] = D3DCREATE_MIXED_VERTEXPROCESSING;
        }
        behaviors[nb++] = D3DCREATE_SOFTWARE_VERTEXPROCESSING;
        DWORD chosen = 0;
        bool confirmed = false;
        for (int b = 0; b < nb && !confirmed; ++b) {
            if (!tried.empty()) tried += ", ";
            tried += std::string(type_names[t]) + " " + behavior_name(behaviors[b]);
            if (SUCCEEDED(ConfirmDevice(&dev.d3dCaps, behaviors[b], format))) {
                chosen = behaviors[b];
                confirmed = true;
            }
        }
        if (!confirmed) continue;
        D3DModeInfo &m = dev.modes[0];
        m.Width = width;
        m.Height = height;
        m.Format = format;
        m.dwBehavior = chosen;
        m.DepthStencilFormat = D3DFMT_UNKNOWN;
        if (m_bUseDepthBuffer && !FindDepthStencilFormat(D3DADAPTER_DEFAULT, types[t], format, &m.DepthStencilFormat)) {
            rejected_depth = true;
            continue;
        }
        dev.dwNumModes = 1;
        dev.bCanDoWindowed = TRUE;
        dev.bWindowed = TRUE;
        dev.MultiSampleTypeWindowed = D3DMULTISAMPLE_NONE;
        dev.MultiSampleTypeFullscreen = D3DMULTISAMPLE_NONE;
        ++a.dwNumDevices;
    }
    if (a.dwNumDevices == 0) {
        if (!any_caps)
            SetErrorDetail("IDirect3D8::GetDeviceCaps failed for HAL and REF");
        else if (rejected_depth)
            SetErrorDetail("no depth/stencil format with %u depth and %u stencil bits (m_dwMinDepthBits, "
                           "m_dwMinStencilBits)",
                           static_cast<unsigned>(m_dwMinDepthBits), static_cast<unsigned>(m_dwMinStencilBits));
        else
            SetErrorDetail("ConfirmDevice rejected every device (%s, display format %s)", tried.c_str(),
                           format == D3DFMT_X8R8G8B8 ? "D3DFMT_X8R8G8B8" : "other");
        return D3DAPPERR_NOCOMPATIBLEDEVICES;
    }
    a.dwCurrentDevice = 0;
    m_dwNumAdapters = 1;
    m_dwAdapter = 0;
    return S_OK;
}

HRESULT CD3DApplication::Create(HINSTANCE)
{
    HRESULT hr;
    if (m_pD3D || m_pd3dDevice) {
        SetErrorDetail("Create called twice");
        return DisplayErrorMsg(E_FAIL, MSGERR_APPMUSTEXIT);
    }
    m_pD3D = Direct3DCreate8(D3D_SDK_VERSION);
    if (!m_pD3D) return DisplayErrorMsg(D3DAPPERR_NODIRECT3D, MSGERR_APPMUSTEXIT);
    if (FAILED(hr = BuildDeviceList())) {
        SAFE_RELEASE(m_pD3D);
        return DisplayErrorMsg(hr, MSGERR_APPMUSTEXIT);
    }
    // The window: its client area is the back buffer.
    const UINT width = settings().width ? settings().width : m_dwCreationWidth;
    const UINT height = settings().height ? settings().height : m_dwCreationHeight;
    if (width == 0 || height == 0) {
        SAFE_RELEASE(m_pD3D);
        SetErrorDetail("m_dwCreationWidth x m_dwCreationHeight is %ux%u", width, height);
        return DisplayErrorMsg(D3DAPPERR_NOWINDOW, MSGERR_APPMUSTEXIT);
    }
    m_dwCreationWidth = width;
    m_dwCreationHeight = height;
    set_window_size(width, height);
    m_hWnd = window_handle();
    m_hWndFocus = m_hWnd;
    SetRect(&m_rcWindowClient, 0, 0, static_cast<int>(width), static_cast<int>(height));
    m_rcWindowBounds = m_rcWindowClient;

    DXUtil_Timer(TIMER_START);
    // From here on a fatal error closes the window, as the SDK's did: its
    // WM_CLOSE ran Cleanup3DEnvironment, FinalCleanup included (also after a
    // failed OneTimeSceneInit).
    m_bOneTimeInited = TRUE;
    if (FAILED(hr = OneTimeSceneInit())) {
        if (!m_strErrorDetail[0]) SetErrorDetail("OneTimeSceneInit failed (%s)", hr_hex(hr).c_str());
        DisplayErrorMsg(hr, MSGERR_APPMUSTEXIT);
        Cleanup3DEnvironment();
        return hr;
    }
    if (FAILED(hr = Initialize3DEnvironment())) {
        DisplayErrorMsg(hr, MSGERR_APPMUSTEXIT);
        Cleanup3DEnvironment();
        return hr;
    }
    m_bActive = TRUE;
    m_bReady = TRUE;
    m_bHasFocus = TRUE;
    return S_OK;
}

HRESULT CD3DApplication::Initialize3DEnvironment()
{
    D3DAdapterInfo &a = m_Adapters[m_dwAdapter];
    D3DDeviceInfo &dev = a.devices[a.dwCurrentDevice];
    D3DModeInfo &mode = dev.modes[dev.dwCurrentMode];

    std::memset(&m_d3dpp, 0, sizeof m_d3dpp);
    m_d3dpp.Windowed = TRUE;
    m_d3dpp.BackBufferCount = 1;
    m_d3dpp.MultiSampleType = dev.MultiSampleTypeWindowed;
    m_d3dpp.EnableAutoDepthStencil = m_bUseDepthBuffer;
    m_d3dpp.AutoDepthStencilFormat = mode.DepthStencilFormat;
    m_d3dpp.hDeviceWindow = m_hWnd;
    m_d3dpp.BackBufferWidth = m_dwCreationWidth;
    m_d3dpp.BackBufferHeight = m_dwCreationHeight;
    m_d3dpp.BackBufferFormat = a.d3ddmDesktop.Format;
    m_d3dpp.SwapEffect = D3DSWAPEFFECT_DISCARD;

    HRESULT hr =
        m_pD3D->CreateDevice(m_dwAdapter, dev.DeviceType, m_hWndFocus, mode.dwBehavior, &m_d3dpp, &m_pd3dDevice);
    if (FAILED(hr)) {
        m_pd3dDevice = NULL;
        SetErrorDetail("IDirect3D8::CreateDevice failed (%s): %s", hr_hex(hr).c_str(), D3DXCompatGetLastError());
        return hr == D3DERR_NOTAVAILABLE ? static_cast<HRESULT>(D3DAPPERR_NOCOMPATIBLEDEVICES) : hr;
    }
    m_dwCreateFlags = mode.dwBehavior;
    m_pd3dDevice->GetDeviceCaps(&m_d3dCaps);

    std::snprintf(m_strDeviceStats, sizeof m_strDeviceStats, "%s (%s): %s", dev.strDesc, behavior_name(mode.dwBehavior),
                  a.d3dAdapterIdentifier.Description);

    IDirect3DSurface8 *bb = NULL;
    if (SUCCEEDED(m_pd3dDevice->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb))) {
        bb->GetDesc(&m_d3dsdBackBuffer);
        bb->Release();
    }

    if (SUCCEEDED(hr = InitDeviceObjects())) {
        m_bDeviceObjectsInited = TRUE;
        if (SUCCEEDED(hr = RestoreDeviceObjects())) {
            m_bDeviceObjectsRestored = TRUE;
            return S_OK;
        }
        if (!m_strErrorDetail[0] && hr != static_cast<HRESULT>(D3DAPPERR_MEDIANOTFOUND))
            SetErrorDetail("RestoreDeviceObjects failed (%s)", hr_hex(hr).c_str());
    } else if (!m_strErrorDetail[0] && hr != static_cast<HRESULT>(D3DAPPERR_MEDIANOTFOUND)) {
        SetErrorDetail("InitDeviceObjects failed (%s)", hr_hex(hr).c_str());
    }
    // Undo what succeeded, in the SDK's order, and give the device back.
    InvalidateDeviceObjects();
    m_bDeviceObjectsRestored = FALSE;
    DeleteDeviceObjects();
    m_bDeviceObjectsInited = FALSE;
    SAFE_RELEASE(m_pd3dDevice);
    return hr;
}

VOID CD3DApplication::UpdateStats(UINT)
{
    m_fFPS = settings().fixed_step > 0.0f ? 1.0f / settings().fixed_step : 0.0f;
    std::snprintf(m_strFrameStats, sizeof m_strFrameStats, "%.02f fps (%ux%ux%u)", m_fFPS,
                  static_cast<unsigned>(m_d3dsdBackBuffer.Width), static_cast<unsigned>(m_d3dsdBackBuffer.Height),
                  m_d3dsdBackBuffer.Format == D3DFMT_R5G6B5 || m_d3dsdBackBuffer.Format == D3DFMT_A1R5G5B5 ? 16u : 32u);
}

HRESULT CD3DApplication::Render3DEnvironment(UINT frame, FrameSink *sink)
{
    HRESULT hr;
    if (FAILED(hr = m_pd3dDevice->TestCooperativeLevel())) {
        SetErrorDetail("IDirect3DDevice8::TestCooperativeLevel failed (%s)", hr_hex(hr).c_str());
        return hr;
    }
    const FLOAT step = settings().fixed_step;
    if (m_dwPauseCount == 0) {
        m_fTime = static_cast<FLOAT>(m_uMovingFrames) * step;
        m_fElapsedTime = step;
        ++m_uMovingFrames;
        if (FAILED(hr = FrameMove())) {
            if (!m_strErrorDetail[0]) SetErrorDetail("FrameMove failed at frame %u (%s)", frame, hr_hex(hr).c_str());
            return hr;
        }
    } else {
        m_fElapsedTime = 0.0f;
    }
    if (FAILED(hr = Render())) {
        if (!m_strErrorDetail[0]) SetErrorDetail("Render failed at frame %u (%s)", frame, hr_hex(hr).c_str());
        return hr;
    }
    UpdateStats(frame);
    if (sink) {
        IDirect3DSurface8 *bb = NULL;
        if (FAILED(hr = m_pd3dDevice->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb))) {
            SetErrorDetail("GetBackBuffer failed at frame %u (%s)", frame, hr_hex(hr).c_str());
            return hr;
        }
        std::string error;
        const bool ok = sink->save(frame, bb, &error);
        bb->Release();
        if (!ok) {
            SetErrorDetail("%s", error.c_str());
            return E_FAIL;
        }
    }
    if (FAILED(hr = m_pd3dDevice->Present(NULL, NULL, NULL, NULL))) {
        SetErrorDetail("Present failed at frame %u (%s)", frame, hr_hex(hr).c_str());
        return hr;
    }
    return S_OK;
}

INT CD3DApplication::Run()
{
    if (!m_bReady || !m_pd3dDevice) {
        // Create failed (already reported) or was never called.
        if (!fatal()) {
            SetErrorDetail("Run called without a successful Create");
            DisplayErrorMsg(E_FAIL, MSGERR_APPMUSTEXIT);
        }
        return 0;
    }
    const Settings &s = settings();
    FrameSink sink(s.out_dir);
    FrameSink *out = NULL;
    std::string error;
    HRESULT hr = S_OK;
    if (!s.out_dir.empty()) {
        if (!sink.open(&error) || !sink.check_destinations(s.frames, &error)) {
            SetErrorDetail("%s; no frame written", error.c_str());
            DisplayErrorMsg(E_FAIL, MSGERR_APPMUSTEXIT);
            Cleanup3DEnvironment();
            return 0;
        }
        out = &sink;
    }
    clear_quit();
    m_uMovingFrames = 0;
    UINT rendered = 0;
    for (UINT i = 0; i < s.frames && !quit_requested(); ++i) {
        if (FAILED(hr = Render3DEnvironment(i, out))) break;
        ++rendered;
    }
    if (FAILED(hr)) {
        sink.abandon();
        if (out) {
            const size_t n = std::strlen(m_strErrorDetail);
            std::snprintf(m_strErrorDetail + n, sizeof m_strErrorDetail - n, "; no frame written to '%s'",
                          s.out_dir.c_str());
        }
        DisplayErrorMsg(hr, MSGERR_APPMUSTEXIT);
        Cleanup3DEnvironment();
        return 0;
    }
    Cleanup3DEnvironment();
    if (fatal()) { // cleanup failed (D3DAPPERR_NONZEROREFCOUNT): no frames either
        sink.abandon();
        return 0;
    }
    if (out) {
        if (!sink.commit(&error)) {
            SetErrorDetail("%s", error.c_str());
            DisplayErrorMsg(E_FAIL, MSGERR_APPMUSTEXIT);
            return 0;
        }
        std::printf("wrote %u frames to %s\n", rendered, s.out_dir.c_str());
    }
    return 0;
}

HRESULT CD3DApplication::D3DXCompatCleanup() { return Cleanup3DEnvironment(); }

HRESULT CD3DApplication::Cleanup3DEnvironment()
{
    HRESULT result = S_OK;
    m_bActive = FALSE;
    m_bReady = FALSE;
    if (m_pd3dDevice) {
        if (m_bDeviceObjectsRestored) InvalidateDeviceObjects();
        m_bDeviceObjectsRestored = FALSE;
        if (m_bDeviceObjectsInited) DeleteDeviceObjects();
        m_bDeviceObjectsInited = FALSE;
        const ULONG left = m_pd3dDevice->Release();
        m_pd3dDevice = NULL;
        if (left > 0) {
            SetErrorDetail("the device has %u references left", static_cast<unsigned>(left));
            DisplayErrorMsg(D3DAPPERR_NONZEROREFCOUNT, MSGERR_APPMUSTEXIT);
            result = D3DAPPERR_NONZEROREFCOUNT;
        }
    }
    SAFE_RELEASE(m_pD3D);
    if (m_bOneTimeInited) FinalCleanup();
    m_bOneTimeInited = FALSE;
    return result;
}

LRESULT CD3DApplication::MsgProc(HWND hWnd, UINT uMsg, WPARAM wParam, LPARAM lParam)
{
    return DefWindowProc(hWnd, uMsg, wParam, lParam);
}

VOID CD3DApplication::Pause(BOOL bPause)
{
    if (bPause) {
        if (m_dwPauseCount++ == 0) DXUtil_Timer(TIMER_STOP);
    } else if (m_dwPauseCount > 0) {
        if (--m_dwPauseCount == 0) DXUtil_Timer(TIMER_START);
    }
    m_bFrameMoving = m_dwPauseCount == 0;
}

std::vector<std::string> D3DXCompatSplitCommandLine(const char *cmdline)
{
    std::vector<std::string> args;
    if (!cmdline) return args;
    const char *p = cmdline;
    for (;;) {
        while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\v') ++p;
        if (!*p) break;
        std::string arg;
        bool quoted = false;
        for (; *p && (quoted || (*p != ' ' && *p != '\t' && *p != '\n' && *p != '\v'));) {
            if (*p == '\\') {
                size_t n = 0;
                while (*p == '\\') ++n, ++p;
                if (*p == '"') { // 2n -> n and a quote that toggles; 2n+1 -> n and a literal quote
                    arg.append(n / 2, '\\');
                    if (n % 2) {
                        arg += '"';
                        ++p;
                    }
                } else {
                    arg.append(n, '\\');
                }
                continue;
            }
            if (*p == '"') {
                if (quoted && p[1] == '"') { // "" inside quotes: a literal quote (as msvcrt since 2008)
                    arg += '"';
                    p += 2;
                    continue;
                }
                quoted = !quoted;
                ++p;
                continue;
            }
            arg += *p++;
        }
        args.push_back(arg);
    }
    return args;
}
