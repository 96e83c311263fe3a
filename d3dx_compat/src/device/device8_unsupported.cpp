// IDirect3DDevice8 methods outside the supported subset. Each returns
// D3DERR_INVALIDCALL and prints one line naming itself (once), via
// report_unsupported(). Issue 4 (fixed-function drawing) moves the drawing
// and state methods out of this file as it implements them.
#include "device/device8.h"

#include "device/diagnostics.h"

namespace d3dx_compat {

#define D3DX_COMPAT_UNSUPPORTED(name, what) report_unsupported("IDirect3DDevice8::" #name, what)
HRESULT STDMETHODCALLTYPE Device8::SetCursorProperties(UINT, UINT, IDirect3DSurface8 *) { return D3DX_COMPAT_UNSUPPORTED(SetCursorProperties, "the hardware cursor"); }
HRESULT STDMETHODCALLTYPE Device8::CreateAdditionalSwapChain(D3DPRESENT_PARAMETERS *, IDirect3DSwapChain8 **) { return D3DX_COMPAT_UNSUPPORTED(CreateAdditionalSwapChain, "additional swap chains"); }
HRESULT STDMETHODCALLTYPE Device8::Reset(D3DPRESENT_PARAMETERS *) { return D3DX_COMPAT_UNSUPPORTED(Reset, "Reset (an offscreen device is never lost)"); }
HRESULT STDMETHODCALLTYPE Device8::GetRasterStatus(D3DRASTER_STATUS *) { return D3DX_COMPAT_UNSUPPORTED(GetRasterStatus, "raster status (there is no display)"); }
HRESULT STDMETHODCALLTYPE Device8::CreateVolumeTexture(UINT, UINT, UINT, UINT, DWORD, D3DFORMAT, D3DPOOL, IDirect3DVolumeTexture8 **) { return D3DX_COMPAT_UNSUPPORTED(CreateVolumeTexture, "volume textures"); }
HRESULT STDMETHODCALLTYPE Device8::CreateCubeTexture(UINT, UINT, DWORD, D3DFORMAT, D3DPOOL, IDirect3DCubeTexture8 **) { return D3DX_COMPAT_UNSUPPORTED(CreateCubeTexture, "cube textures"); }
HRESULT STDMETHODCALLTYPE Device8::CreateVertexBuffer(UINT, DWORD, DWORD, D3DPOOL, IDirect3DVertexBuffer8 **) { return D3DX_COMPAT_UNSUPPORTED(CreateVertexBuffer, "vertex buffers (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::CreateIndexBuffer(UINT, DWORD, D3DFORMAT, D3DPOOL, IDirect3DIndexBuffer8 **) { return D3DX_COMPAT_UNSUPPORTED(CreateIndexBuffer, "index buffers (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::SetTransform(D3DTRANSFORMSTATETYPE, CONST D3DMATRIX *) { return D3DX_COMPAT_UNSUPPORTED(SetTransform, "transforms (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::GetTransform(D3DTRANSFORMSTATETYPE, D3DMATRIX *) { return D3DX_COMPAT_UNSUPPORTED(GetTransform, "transforms (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::MultiplyTransform(D3DTRANSFORMSTATETYPE, CONST D3DMATRIX *) { return D3DX_COMPAT_UNSUPPORTED(MultiplyTransform, "transforms (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::SetMaterial(CONST D3DMATERIAL8 *) { return D3DX_COMPAT_UNSUPPORTED(SetMaterial, "materials (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::GetMaterial(D3DMATERIAL8 *) { return D3DX_COMPAT_UNSUPPORTED(GetMaterial, "materials (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::SetLight(DWORD, CONST D3DLIGHT8 *) { return D3DX_COMPAT_UNSUPPORTED(SetLight, "lights (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::GetLight(DWORD, D3DLIGHT8 *) { return D3DX_COMPAT_UNSUPPORTED(GetLight, "lights (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::LightEnable(DWORD, BOOL) { return D3DX_COMPAT_UNSUPPORTED(LightEnable, "lights (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::GetLightEnable(DWORD, BOOL *) { return D3DX_COMPAT_UNSUPPORTED(GetLightEnable, "lights (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::SetClipPlane(DWORD, CONST float *) { return D3DX_COMPAT_UNSUPPORTED(SetClipPlane, "clip planes (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::GetClipPlane(DWORD, float *) { return D3DX_COMPAT_UNSUPPORTED(GetClipPlane, "clip planes (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::SetRenderState(D3DRENDERSTATETYPE, DWORD) { return D3DX_COMPAT_UNSUPPORTED(SetRenderState, "render states (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::GetRenderState(D3DRENDERSTATETYPE, DWORD *) { return D3DX_COMPAT_UNSUPPORTED(GetRenderState, "render states (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::BeginStateBlock() { return D3DX_COMPAT_UNSUPPORTED(BeginStateBlock, "state blocks"); }
HRESULT STDMETHODCALLTYPE Device8::EndStateBlock(DWORD *) { return D3DX_COMPAT_UNSUPPORTED(EndStateBlock, "state blocks"); }
HRESULT STDMETHODCALLTYPE Device8::ApplyStateBlock(DWORD) { return D3DX_COMPAT_UNSUPPORTED(ApplyStateBlock, "state blocks"); }
HRESULT STDMETHODCALLTYPE Device8::CaptureStateBlock(DWORD) { return D3DX_COMPAT_UNSUPPORTED(CaptureStateBlock, "state blocks"); }
HRESULT STDMETHODCALLTYPE Device8::DeleteStateBlock(DWORD) { return D3DX_COMPAT_UNSUPPORTED(DeleteStateBlock, "state blocks"); }
HRESULT STDMETHODCALLTYPE Device8::CreateStateBlock(D3DSTATEBLOCKTYPE, DWORD *) { return D3DX_COMPAT_UNSUPPORTED(CreateStateBlock, "state blocks"); }
HRESULT STDMETHODCALLTYPE Device8::SetClipStatus(CONST D3DCLIPSTATUS8 *) { return D3DX_COMPAT_UNSUPPORTED(SetClipStatus, "clip status"); }
HRESULT STDMETHODCALLTYPE Device8::GetClipStatus(D3DCLIPSTATUS8 *) { return D3DX_COMPAT_UNSUPPORTED(GetClipStatus, "clip status"); }
HRESULT STDMETHODCALLTYPE Device8::GetTexture(DWORD, IDirect3DBaseTexture8 **) { return D3DX_COMPAT_UNSUPPORTED(GetTexture, "texture stages (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::SetTexture(DWORD, IDirect3DBaseTexture8 *) { return D3DX_COMPAT_UNSUPPORTED(SetTexture, "texture stages (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::GetTextureStageState(DWORD, D3DTEXTURESTAGESTATETYPE, DWORD *) { return D3DX_COMPAT_UNSUPPORTED(GetTextureStageState, "texture stages (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::SetTextureStageState(DWORD, D3DTEXTURESTAGESTATETYPE, DWORD) { return D3DX_COMPAT_UNSUPPORTED(SetTextureStageState, "texture stages (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::ValidateDevice(DWORD *) { return D3DX_COMPAT_UNSUPPORTED(ValidateDevice, "ValidateDevice (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::GetInfo(DWORD, void *, DWORD) { return D3DX_COMPAT_UNSUPPORTED(GetInfo, "GetInfo"); }
HRESULT STDMETHODCALLTYPE Device8::SetPaletteEntries(UINT, CONST PALETTEENTRY *) { return D3DX_COMPAT_UNSUPPORTED(SetPaletteEntries, "palettes"); }
HRESULT STDMETHODCALLTYPE Device8::GetPaletteEntries(UINT, PALETTEENTRY *) { return D3DX_COMPAT_UNSUPPORTED(GetPaletteEntries, "palettes"); }
HRESULT STDMETHODCALLTYPE Device8::SetCurrentTexturePalette(UINT) { return D3DX_COMPAT_UNSUPPORTED(SetCurrentTexturePalette, "palettes"); }
HRESULT STDMETHODCALLTYPE Device8::GetCurrentTexturePalette(UINT *) { return D3DX_COMPAT_UNSUPPORTED(GetCurrentTexturePalette, "palettes"); }
HRESULT STDMETHODCALLTYPE Device8::DrawPrimitive(D3DPRIMITIVETYPE, UINT, UINT) { return D3DX_COMPAT_UNSUPPORTED(DrawPrimitive, "drawing (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::DrawIndexedPrimitive(D3DPRIMITIVETYPE, UINT, UINT, UINT, UINT) { return D3DX_COMPAT_UNSUPPORTED(DrawIndexedPrimitive, "drawing (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::DrawPrimitiveUP(D3DPRIMITIVETYPE, UINT, CONST void *, UINT) { return D3DX_COMPAT_UNSUPPORTED(DrawPrimitiveUP, "drawing (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::DrawIndexedPrimitiveUP(D3DPRIMITIVETYPE, UINT, UINT, UINT, CONST void *, D3DFORMAT, CONST void *, UINT) { return D3DX_COMPAT_UNSUPPORTED(DrawIndexedPrimitiveUP, "drawing (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::ProcessVertices(UINT, UINT, UINT, IDirect3DVertexBuffer8 *, DWORD) { return D3DX_COMPAT_UNSUPPORTED(ProcessVertices, "ProcessVertices"); }
HRESULT STDMETHODCALLTYPE Device8::CreateVertexShader(CONST DWORD *, CONST DWORD *, DWORD *, DWORD) { return D3DX_COMPAT_UNSUPPORTED(CreateVertexShader, "programmable vertex shaders"); }
HRESULT STDMETHODCALLTYPE Device8::SetVertexShader(DWORD) { return D3DX_COMPAT_UNSUPPORTED(SetVertexShader, "vertex formats (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::GetVertexShader(DWORD *) { return D3DX_COMPAT_UNSUPPORTED(GetVertexShader, "vertex formats (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::DeleteVertexShader(DWORD) { return D3DX_COMPAT_UNSUPPORTED(DeleteVertexShader, "programmable vertex shaders"); }
HRESULT STDMETHODCALLTYPE Device8::SetVertexShaderConstant(DWORD, CONST void *, DWORD) { return D3DX_COMPAT_UNSUPPORTED(SetVertexShaderConstant, "programmable vertex shaders"); }
HRESULT STDMETHODCALLTYPE Device8::GetVertexShaderConstant(DWORD, void *, DWORD) { return D3DX_COMPAT_UNSUPPORTED(GetVertexShaderConstant, "programmable vertex shaders"); }
HRESULT STDMETHODCALLTYPE Device8::GetVertexShaderDeclaration(DWORD, void *, DWORD *) { return D3DX_COMPAT_UNSUPPORTED(GetVertexShaderDeclaration, "programmable vertex shaders"); }
HRESULT STDMETHODCALLTYPE Device8::GetVertexShaderFunction(DWORD, void *, DWORD *) { return D3DX_COMPAT_UNSUPPORTED(GetVertexShaderFunction, "programmable vertex shaders"); }
HRESULT STDMETHODCALLTYPE Device8::SetStreamSource(UINT, IDirect3DVertexBuffer8 *, UINT) { return D3DX_COMPAT_UNSUPPORTED(SetStreamSource, "vertex streams (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::GetStreamSource(UINT, IDirect3DVertexBuffer8 **, UINT *) { return D3DX_COMPAT_UNSUPPORTED(GetStreamSource, "vertex streams (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::SetIndices(IDirect3DIndexBuffer8 *, UINT) { return D3DX_COMPAT_UNSUPPORTED(SetIndices, "index buffers (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::GetIndices(IDirect3DIndexBuffer8 **, UINT *) { return D3DX_COMPAT_UNSUPPORTED(GetIndices, "index buffers (fixed-function drawing, issue 4)"); }
HRESULT STDMETHODCALLTYPE Device8::CreatePixelShader(CONST DWORD *, DWORD *) { return D3DX_COMPAT_UNSUPPORTED(CreatePixelShader, "pixel shaders"); }
HRESULT STDMETHODCALLTYPE Device8::SetPixelShader(DWORD) { return D3DX_COMPAT_UNSUPPORTED(SetPixelShader, "pixel shaders"); }
HRESULT STDMETHODCALLTYPE Device8::GetPixelShader(DWORD *) { return D3DX_COMPAT_UNSUPPORTED(GetPixelShader, "pixel shaders"); }
HRESULT STDMETHODCALLTYPE Device8::DeletePixelShader(DWORD) { return D3DX_COMPAT_UNSUPPORTED(DeletePixelShader, "pixel shaders"); }
HRESULT STDMETHODCALLTYPE Device8::SetPixelShaderConstant(DWORD, CONST void *, DWORD) { return D3DX_COMPAT_UNSUPPORTED(SetPixelShaderConstant, "pixel shaders"); }
HRESULT STDMETHODCALLTYPE Device8::GetPixelShaderConstant(DWORD, void *, DWORD) { return D3DX_COMPAT_UNSUPPORTED(GetPixelShaderConstant, "pixel shaders"); }
HRESULT STDMETHODCALLTYPE Device8::GetPixelShaderFunction(DWORD, void *, DWORD *) { return D3DX_COMPAT_UNSUPPORTED(GetPixelShaderFunction, "pixel shaders"); }
HRESULT STDMETHODCALLTYPE Device8::DrawRectPatch(UINT, CONST float *, CONST D3DRECTPATCH_INFO *) { return D3DX_COMPAT_UNSUPPORTED(DrawRectPatch, "patches"); }
HRESULT STDMETHODCALLTYPE Device8::DrawTriPatch(UINT, CONST float *, CONST D3DTRIPATCH_INFO *) { return D3DX_COMPAT_UNSUPPORTED(DrawTriPatch, "patches"); }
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
    for (int i = 0; i < 256; ++i)
        pRamp->red[i] = pRamp->green[i] = pRamp->blue[i] = static_cast<WORD>(i * 257);
}

#undef D3DX_COMPAT_UNSUPPORTED

} // namespace d3dx_compat
