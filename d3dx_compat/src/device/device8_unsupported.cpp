// IDirect3DDevice8 methods outside the supported subset. Each returns
// D3DERR_INVALIDCALL and prints one line naming itself (once), via
// report_unsupported(). The fixed-function drawing and state methods are in
// device8_state.cpp and device8_draw.cpp.
#include "device/device8.h"

#include "device/diagnostics.h"

namespace d3dx_compat {

#define D3DX_COMPAT_UNSUPPORTED(name, what) report_unsupported("IDirect3DDevice8::" #name, what)
HRESULT STDMETHODCALLTYPE Device8::SetCursorProperties(UINT, UINT, IDirect3DSurface8 *)
{
    return D3DX_COMPAT_UNSUPPORTED(SetCursorProperties, "the hardware cursor");
}
HRESULT STDMETHODCALLTYPE Device8::CreateAdditionalSwapChain(D3DPRESENT_PARAMETERS *, IDirect3DSwapChain8 **)
{
    return D3DX_COMPAT_UNSUPPORTED(CreateAdditionalSwapChain, "additional swap chains");
}
HRESULT STDMETHODCALLTYPE Device8::GetRasterStatus(D3DRASTER_STATUS *)
{
    return D3DX_COMPAT_UNSUPPORTED(GetRasterStatus, "raster status (there is no display)");
}
HRESULT STDMETHODCALLTYPE Device8::CreateVolumeTexture(UINT, UINT, UINT, UINT, DWORD, D3DFORMAT, D3DPOOL,
                                                       IDirect3DVolumeTexture8 **)
{
    return D3DX_COMPAT_UNSUPPORTED(CreateVolumeTexture, "volume textures");
}
HRESULT STDMETHODCALLTYPE Device8::CreateCubeTexture(UINT, UINT, DWORD, D3DFORMAT, D3DPOOL, IDirect3DCubeTexture8 **)
{
    return D3DX_COMPAT_UNSUPPORTED(CreateCubeTexture, "cube textures");
}
HRESULT STDMETHODCALLTYPE Device8::SetClipStatus(CONST D3DCLIPSTATUS8 *)
{
    return D3DX_COMPAT_UNSUPPORTED(SetClipStatus, "clip status");
}
HRESULT STDMETHODCALLTYPE Device8::GetClipStatus(D3DCLIPSTATUS8 *)
{
    return D3DX_COMPAT_UNSUPPORTED(GetClipStatus, "clip status");
}
HRESULT STDMETHODCALLTYPE Device8::GetInfo(DWORD, void *, DWORD) { return D3DX_COMPAT_UNSUPPORTED(GetInfo, "GetInfo"); }
HRESULT STDMETHODCALLTYPE Device8::SetPaletteEntries(UINT, CONST PALETTEENTRY *)
{
    return D3DX_COMPAT_UNSUPPORTED(SetPaletteEntries, "palettes");
}
HRESULT STDMETHODCALLTYPE Device8::GetPaletteEntries(UINT, PALETTEENTRY *)
{
    return D3DX_COMPAT_UNSUPPORTED(GetPaletteEntries, "palettes");
}
HRESULT STDMETHODCALLTYPE Device8::SetCurrentTexturePalette(UINT)
{
    return D3DX_COMPAT_UNSUPPORTED(SetCurrentTexturePalette, "palettes");
}
HRESULT STDMETHODCALLTYPE Device8::GetCurrentTexturePalette(UINT *)
{
    return D3DX_COMPAT_UNSUPPORTED(GetCurrentTexturePalette, "palettes");
}
HRESULT STDMETHODCALLTYPE Device8::ProcessVertices(UINT, UINT, UINT, IDirect3DVertexBuffer8 *, DWORD)
{
    return D3DX_COMPAT_UNSUPPORTED(ProcessVertices, "ProcessVertices");
}
HRESULT STDMETHODCALLTYPE Device8::CreateVertexShader(CONST DWORD *, CONST DWORD *, DWORD *, DWORD)
{
    return D3DX_COMPAT_UNSUPPORTED(CreateVertexShader, "programmable vertex shaders");
}
HRESULT STDMETHODCALLTYPE Device8::DeleteVertexShader(DWORD)
{
    return D3DX_COMPAT_UNSUPPORTED(DeleteVertexShader, "programmable vertex shaders");
}
HRESULT STDMETHODCALLTYPE Device8::SetVertexShaderConstant(DWORD, CONST void *, DWORD)
{
    return D3DX_COMPAT_UNSUPPORTED(SetVertexShaderConstant, "programmable vertex shaders");
}
HRESULT STDMETHODCALLTYPE Device8::GetVertexShaderConstant(DWORD, void *, DWORD)
{
    return D3DX_COMPAT_UNSUPPORTED(GetVertexShaderConstant, "programmable vertex shaders");
}
HRESULT STDMETHODCALLTYPE Device8::GetVertexShaderDeclaration(DWORD, void *, DWORD *)
{
    return D3DX_COMPAT_UNSUPPORTED(GetVertexShaderDeclaration, "programmable vertex shaders");
}
HRESULT STDMETHODCALLTYPE Device8::GetVertexShaderFunction(DWORD, void *, DWORD *)
{
    return D3DX_COMPAT_UNSUPPORTED(GetVertexShaderFunction, "programmable vertex shaders");
}
HRESULT STDMETHODCALLTYPE Device8::CreatePixelShader(CONST DWORD *, DWORD *)
{
    return D3DX_COMPAT_UNSUPPORTED(CreatePixelShader, "pixel shaders");
}
HRESULT STDMETHODCALLTYPE Device8::SetPixelShader(DWORD)
{
    return D3DX_COMPAT_UNSUPPORTED(SetPixelShader, "pixel shaders");
}
HRESULT STDMETHODCALLTYPE Device8::GetPixelShader(DWORD *)
{
    return D3DX_COMPAT_UNSUPPORTED(GetPixelShader, "pixel shaders");
}
HRESULT STDMETHODCALLTYPE Device8::DeletePixelShader(DWORD)
{
    return D3DX_COMPAT_UNSUPPORTED(DeletePixelShader, "pixel shaders");
}
HRESULT STDMETHODCALLTYPE Device8::SetPixelShaderConstant(DWORD, CONST void *, DWORD)
{
    return D3DX_COMPAT_UNSUPPORTED(SetPixelShaderConstant, "pixel shaders");
}
HRESULT STDMETHODCALLTYPE Device8::GetPixelShaderConstant(DWORD, void *, DWORD)
{
    return D3DX_COMPAT_UNSUPPORTED(GetPixelShaderConstant, "pixel shaders");
}
HRESULT STDMETHODCALLTYPE Device8::GetPixelShaderFunction(DWORD, void *, DWORD *)
{
    return D3DX_COMPAT_UNSUPPORTED(GetPixelShaderFunction, "pixel shaders");
}
HRESULT STDMETHODCALLTYPE Device8::DrawRectPatch(UINT, CONST float *, CONST D3DRECTPATCH_INFO *)
{
    return D3DX_COMPAT_UNSUPPORTED(DrawRectPatch, "patches");
}
HRESULT STDMETHODCALLTYPE Device8::DrawTriPatch(UINT, CONST float *, CONST D3DTRIPATCH_INFO *)
{
    return D3DX_COMPAT_UNSUPPORTED(DrawTriPatch, "patches");
}
HRESULT STDMETHODCALLTYPE Device8::DeletePatch(UINT) { return D3DX_COMPAT_UNSUPPORTED(DeletePatch, "patches"); }

// void / BOOL methods: they cannot return an error; they still say so once.
void STDMETHODCALLTYPE Device8::SetCursorPosition(int, int, DWORD)
{
    report_unsupported("IDirect3DDevice8::SetCursorPosition", "the hardware cursor");
}

BOOL STDMETHODCALLTYPE Device8::ShowCursor(BOOL)
{
    report_unsupported("IDirect3DDevice8::ShowCursor", "the hardware cursor");
    return FALSE;
}

void STDMETHODCALLTYPE Device8::SetGammaRamp(DWORD, CONST D3DGAMMARAMP *)
{
    report_unsupported("IDirect3DDevice8::SetGammaRamp", "gamma ramps (there is no display)");
}

void STDMETHODCALLTYPE Device8::GetGammaRamp(D3DGAMMARAMP *pRamp)
{
    report_unsupported("IDirect3DDevice8::GetGammaRamp", "gamma ramps (an identity ramp is returned)");
    if (!pRamp) return;
    for (int i = 0; i < 256; ++i) pRamp->red[i] = pRamp->green[i] = pRamp->blue[i] = static_cast<WORD>(i * 257);
}

#undef D3DX_COMPAT_UNSUPPORTED

} // namespace d3dx_compat
