#include "device/direct3d8.h"

#include <cstdio>
#include <cstring>

#include "backend/gl_backend.h"
#include "bridge/gl_bridge.h"
#include "device/device8.h"
#include "device/diagnostics.h"

namespace d3dx_compat {

void Direct3D8::probe()
{
    if (probed_) return;
    probed_ = true;
    std::unique_ptr<GlBackend> backend = GlBackend::create(&probe_error_);
    if (!backend) return;
    renderer_ = backend->renderer();
    version_ = backend->version();
    max_texture_size_ = static_cast<UINT>(backend->max_texture_size());
}

D3DDISPLAYMODE Direct3D8::display_mode()
{
    // There is no display: one nominal desktop mode, so that windowed DX8 code
    // that asks for the desktop format gets X8R8G8B8.
    return {1024, 768, 60, D3DFMT_X8R8G8B8};
}

HRESULT STDMETHODCALLTYPE Direct3D8::RegisterSoftwareDevice(void *)
{
    return report_unsupported("IDirect3D8::RegisterSoftwareDevice", "software rasterizer plug-ins");
}

UINT STDMETHODCALLTYPE Direct3D8::GetAdapterCount() { return 1; }

HRESULT STDMETHODCALLTYPE Direct3D8::GetAdapterIdentifier(UINT Adapter, DWORD, D3DADAPTER_IDENTIFIER8 *pIdentifier)
{
    static const char *const fn = "IDirect3D8::GetAdapterIdentifier";
    if (Adapter != D3DADAPTER_DEFAULT) return report_invalid_call(fn, "Adapter out of range");
    if (!pIdentifier) return report_invalid_call(fn, "NULL pIdentifier");
    probe();
    std::memset(pIdentifier, 0, sizeof *pIdentifier);
    BackendKind kind = BackendKind::osmesa;
    selected_backend(&kind, nullptr);
    std::snprintf(pIdentifier->Driver, sizeof pIdentifier->Driver, "d3dx_compat (%s)", backend_name(kind));
    std::snprintf(pIdentifier->Description, sizeof pIdentifier->Description, "%s",
                  renderer_.empty() ? ("no OpenGL 4.5 context: " + probe_error_).c_str() : renderer_.c_str());
    pIdentifier->WHQLLevel = 0;
    return D3D_OK;
}

UINT STDMETHODCALLTYPE Direct3D8::GetAdapterModeCount(UINT Adapter) { return Adapter == D3DADAPTER_DEFAULT ? 1 : 0; }

HRESULT STDMETHODCALLTYPE Direct3D8::EnumAdapterModes(UINT Adapter, UINT Mode, D3DDISPLAYMODE *pMode)
{
    static const char *const fn = "IDirect3D8::EnumAdapterModes";
    if (Adapter != D3DADAPTER_DEFAULT || Mode != 0 || !pMode)
        return report_invalid_call(fn, "Adapter/Mode out of range or NULL pMode");
    *pMode = display_mode();
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Direct3D8::GetAdapterDisplayMode(UINT Adapter, D3DDISPLAYMODE *pMode)
{
    if (Adapter != D3DADAPTER_DEFAULT || !pMode)
        return report_invalid_call("IDirect3D8::GetAdapterDisplayMode", "Adapter out of range or NULL pMode");
    *pMode = display_mode();
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Direct3D8::CheckDeviceType(UINT Adapter, D3DDEVTYPE CheckType, D3DFORMAT DisplayFormat,
                                                     D3DFORMAT BackBufferFormat, BOOL)
{
    if (Adapter != D3DADAPTER_DEFAULT) return D3DERR_INVALIDCALL;
    if (CheckType != D3DDEVTYPE_HAL) return D3DERR_NOTAVAILABLE;
    if (DisplayFormat != D3DFMT_X8R8G8B8) return D3DERR_NOTAVAILABLE;
    if (BackBufferFormat != D3DFMT_X8R8G8B8 && BackBufferFormat != D3DFMT_A8R8G8B8) return D3DERR_NOTAVAILABLE;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Direct3D8::CheckDeviceFormat(UINT Adapter, D3DDEVTYPE DeviceType, D3DFORMAT AdapterFormat,
                                                       DWORD Usage, D3DRESOURCETYPE RType, D3DFORMAT CheckFormat)
{
    if (Adapter != D3DADAPTER_DEFAULT) return D3DERR_INVALIDCALL;
    if (DeviceType != D3DDEVTYPE_HAL) return D3DERR_NOTAVAILABLE;
    // The adapter's only display format (as CheckDeviceType): a format checked
    // against another display mode is not available (Wine's d3d8
    // test_display_formats ties the two answers together).
    if (AdapterFormat != D3DFMT_X8R8G8B8) return D3DERR_NOTAVAILABLE;
    if (d3d_format_is_supported_color(CheckFormat)) {
        if (Usage & ~static_cast<DWORD>(D3DUSAGE_RENDERTARGET)) return D3DERR_NOTAVAILABLE;
        return (RType == D3DRTYPE_TEXTURE || RType == D3DRTYPE_SURFACE) ? D3D_OK : D3DERR_NOTAVAILABLE;
    }
    if (d3d_format_is_supported_depth_stencil(CheckFormat))
        return (Usage == D3DUSAGE_DEPTHSTENCIL && RType == D3DRTYPE_SURFACE) ? D3D_OK : D3DERR_NOTAVAILABLE;
    return D3DERR_NOTAVAILABLE;
}

HRESULT STDMETHODCALLTYPE Direct3D8::CheckDeviceMultiSampleType(UINT Adapter, D3DDEVTYPE DeviceType,
                                                                D3DFORMAT SurfaceFormat, BOOL,
                                                                D3DMULTISAMPLE_TYPE MultiSampleType)
{
    if (Adapter != D3DADAPTER_DEFAULT) return D3DERR_INVALIDCALL;
    if (MultiSampleType > D3DMULTISAMPLE_16_SAMPLES) return D3DERR_INVALIDCALL;
    if (DeviceType != D3DDEVTYPE_HAL) return D3DERR_NOTAVAILABLE;
    if (!d3d_format_is_supported_color(SurfaceFormat) && !d3d_format_is_supported_depth_stencil(SurfaceFormat))
        return D3DERR_NOTAVAILABLE;
    return MultiSampleType == D3DMULTISAMPLE_NONE ? D3D_OK : D3DERR_NOTAVAILABLE;
}

HRESULT STDMETHODCALLTYPE Direct3D8::CheckDepthStencilMatch(UINT Adapter, D3DDEVTYPE DeviceType, D3DFORMAT,
                                                            D3DFORMAT RenderTargetFormat, D3DFORMAT DepthStencilFormat)
{
    if (Adapter != D3DADAPTER_DEFAULT) return D3DERR_INVALIDCALL;
    if (DeviceType != D3DDEVTYPE_HAL) return D3DERR_NOTAVAILABLE;
    // Any supported colour format works with any supported depth format in one FBO.
    return d3d_format_is_supported_color(RenderTargetFormat) &&
                   d3d_format_is_supported_depth_stencil(DepthStencilFormat)
               ? D3D_OK
               : D3DERR_NOTAVAILABLE;
}

HRESULT STDMETHODCALLTYPE Direct3D8::GetDeviceCaps(UINT Adapter, D3DDEVTYPE DeviceType, D3DCAPS8 *pCaps)
{
    static const char *const fn = "IDirect3D8::GetDeviceCaps";
    if (Adapter != D3DADAPTER_DEFAULT) return report_invalid_call(fn, "Adapter out of range");
    if (!pCaps) return report_invalid_call(fn, "NULL pCaps");
    if (DeviceType != D3DDEVTYPE_HAL) return D3DERR_NOTAVAILABLE;
    probe();
    fill_caps(pCaps, max_texture_size_);
    return D3D_OK;
}

HMONITOR STDMETHODCALLTYPE Direct3D8::GetAdapterMonitor(UINT) { return nullptr; }

HRESULT STDMETHODCALLTYPE Direct3D8::CreateDevice(UINT Adapter, D3DDEVTYPE DeviceType, HWND hFocusWindow,
                                                  DWORD BehaviorFlags, D3DPRESENT_PARAMETERS *pPresentationParameters,
                                                  IDirect3DDevice8 **ppReturnedDeviceInterface)
{
    return Device8::create(this, Adapter, DeviceType, hFocusWindow, BehaviorFlags, pPresentationParameters,
                           ppReturnedDeviceInterface);
}

void Direct3D8::fill_caps(D3DCAPS8 *c, UINT max_texture_size)
{
    std::memset(c, 0, sizeof *c);
    c->DeviceType = D3DDEVTYPE_HAL;
    c->AdapterOrdinal = D3DADAPTER_DEFAULT;
    c->Caps2 = D3DCAPS2_CANRENDERWINDOWED | D3DCAPS2_CANMANAGERESOURCE;
    c->PresentationIntervals = D3DPRESENT_INTERVAL_IMMEDIATE | D3DPRESENT_INTERVAL_ONE;
    c->DevCaps = D3DDEVCAPS_EXECUTESYSTEMMEMORY | D3DDEVCAPS_TLVERTEXSYSTEMMEMORY | D3DDEVCAPS_TEXTURESYSTEMMEMORY |
                 D3DDEVCAPS_DRAWPRIMTLVERTEX | D3DDEVCAPS_HWTRANSFORMANDLIGHT | D3DDEVCAPS_HWRASTERIZATION;
    // Fixed-function caps below describe the fixed-function subset (docs/coverage.md);
    // keep them in step with what Draw* really does.
    c->PrimitiveMiscCaps = D3DPMISCCAPS_MASKZ | D3DPMISCCAPS_CULLNONE | D3DPMISCCAPS_CULLCW | D3DPMISCCAPS_CULLCCW |
                           D3DPMISCCAPS_COLORWRITEENABLE;
    c->RasterCaps = D3DPRASTERCAPS_DITHER | D3DPRASTERCAPS_ZTEST | D3DPRASTERCAPS_FOGVERTEX | D3DPRASTERCAPS_ANISOTROPY;
    const DWORD cmp = D3DPCMPCAPS_NEVER | D3DPCMPCAPS_LESS | D3DPCMPCAPS_EQUAL | D3DPCMPCAPS_LESSEQUAL |
                      D3DPCMPCAPS_GREATER | D3DPCMPCAPS_NOTEQUAL | D3DPCMPCAPS_GREATEREQUAL | D3DPCMPCAPS_ALWAYS;
    c->ZCmpCaps = cmp;
    c->AlphaCmpCaps = cmp;
    const DWORD blend = D3DPBLENDCAPS_ZERO | D3DPBLENDCAPS_ONE | D3DPBLENDCAPS_SRCCOLOR | D3DPBLENDCAPS_INVSRCCOLOR |
                        D3DPBLENDCAPS_SRCALPHA | D3DPBLENDCAPS_INVSRCALPHA | D3DPBLENDCAPS_DESTALPHA |
                        D3DPBLENDCAPS_INVDESTALPHA | D3DPBLENDCAPS_DESTCOLOR | D3DPBLENDCAPS_INVDESTCOLOR;
    c->SrcBlendCaps = blend;
    c->DestBlendCaps = blend;
    c->ShadeCaps = D3DPSHADECAPS_COLORGOURAUDRGB | D3DPSHADECAPS_SPECULARGOURAUDRGB | D3DPSHADECAPS_ALPHAGOURAUDBLEND;
    c->TextureCaps =
        D3DPTEXTURECAPS_PERSPECTIVE | D3DPTEXTURECAPS_ALPHA | D3DPTEXTURECAPS_PROJECTED | D3DPTEXTURECAPS_MIPMAP;
    c->TextureFilterCaps = D3DPTFILTERCAPS_MINFPOINT | D3DPTFILTERCAPS_MINFLINEAR | D3DPTFILTERCAPS_MINFANISOTROPIC |
                           D3DPTFILTERCAPS_MIPFPOINT | D3DPTFILTERCAPS_MIPFLINEAR | D3DPTFILTERCAPS_MAGFPOINT |
                           D3DPTFILTERCAPS_MAGFLINEAR | D3DPTFILTERCAPS_MAGFANISOTROPIC;
    c->TextureAddressCaps = D3DPTADDRESSCAPS_WRAP | D3DPTADDRESSCAPS_MIRROR | D3DPTADDRESSCAPS_CLAMP |
                            D3DPTADDRESSCAPS_BORDER | D3DPTADDRESSCAPS_INDEPENDENTUV;
    c->LineCaps = D3DLINECAPS_TEXTURE | D3DLINECAPS_ZTEST | D3DLINECAPS_BLEND | D3DLINECAPS_ALPHACMP;
    c->MaxTextureWidth = max_texture_size;
    c->MaxTextureHeight = max_texture_size;
    c->MaxTextureRepeat = 8192;
    c->MaxTextureAspectRatio = max_texture_size;
    c->MaxAnisotropy = 16;
    c->MaxVertexW = 1e10f;
    c->GuardBandLeft = -32768.0f;
    c->GuardBandTop = -32768.0f;
    c->GuardBandRight = 32768.0f;
    c->GuardBandBottom = 32768.0f;
    c->StencilCaps = D3DSTENCILCAPS_KEEP | D3DSTENCILCAPS_ZERO | D3DSTENCILCAPS_REPLACE | D3DSTENCILCAPS_INCRSAT |
                     D3DSTENCILCAPS_DECRSAT | D3DSTENCILCAPS_INVERT | D3DSTENCILCAPS_INCR | D3DSTENCILCAPS_DECR;
    c->FVFCaps = 2; // texture coordinate sets
    c->TextureOpCaps = D3DTEXOPCAPS_DISABLE | D3DTEXOPCAPS_SELECTARG1 | D3DTEXOPCAPS_SELECTARG2 |
                       D3DTEXOPCAPS_MODULATE | D3DTEXOPCAPS_MODULATE2X | D3DTEXOPCAPS_MODULATE4X | D3DTEXOPCAPS_ADD;
    c->MaxTextureBlendStages = 2;
    c->MaxSimultaneousTextures = 2;
    c->VertexProcessingCaps =
        D3DVTXPCAPS_TEXGEN | D3DVTXPCAPS_MATERIALSOURCE7 | D3DVTXPCAPS_DIRECTIONALLIGHTS | D3DVTXPCAPS_POSITIONALLIGHTS;
    c->MaxActiveLights = 8;
    c->MaxUserClipPlanes = 6;
    c->MaxVertexBlendMatrices = 0;
    c->MaxPointSize = 1.0f;
    c->MaxPrimitiveCount = 0xffffff;
    c->MaxVertexIndex = 0xffffff;
    c->MaxStreams = 1;
    c->MaxStreamStride = 256;
    c->VertexShaderVersion = 0; // no programmable shaders
    c->PixelShaderVersion = 0;
}

} // namespace d3dx_compat

extern "C" IDirect3D8 *WINAPI Direct3DCreate8(UINT SDKVersion)
{
    if (SDKVersion != D3D_SDK_VERSION) {
        d3dx_compat::report_invalid_call("Direct3DCreate8", "SDKVersion is not D3D_SDK_VERSION (220); returning NULL");
        return nullptr;
    }
    return d3dx_compat::Direct3D8::create();
}
