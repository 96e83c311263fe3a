/* d3dx8core.h - the D3DX8 core subset d3dx_compat implements:
 * ID3DXRenderToSurface and D3DXCreateRenderToSurface, with D3DX8's signatures
 * (BeginScene(surface, viewport), EndScene() without a filter argument).
 *
 * ID3DXBuffer (D3DXCreateBuffer, implemented with the meshes) is declared here,
 * where the DirectX 8.1 SDK declares it.
 *
 * DOES NOT: provide ID3DXFont, ID3DXSprite, ID3DXRenderToEnvMap or the shader
 * assemblers.
 * Public header: compiles as C++11.
 */
#ifndef D3DX_COMPAT_D3DX8CORE_H
#define D3DX_COMPAT_D3DX8CORE_H

#include "d3d8.h"

/* {932E6A7E-C68E-45dd-A7BF-53D19C86DB1F} */
static const IID IID_ID3DXBuffer = {0x932e6a7e, 0xc68e, 0x45dd, {0xa7, 0xbf, 0x53, 0xd1, 0x9c, 0x86, 0xdb, 0x1f}};

/* A reference-counted block of bytes (adjacency, materials, remaps). */
struct ID3DXBuffer : public IUnknown {
    virtual LPVOID STDMETHODCALLTYPE GetBufferPointer() = 0;
    virtual DWORD STDMETHODCALLTYPE GetBufferSize() = 0;
};
typedef ID3DXBuffer *LPD3DXBUFFER;

/* {82DF5B90-E34E-496e-AC1C-62117A6A5913} */
static const IID IID_ID3DXRenderToSurface = {
    0x82df5b90, 0xe34e, 0x496e, {0xac, 0x1c, 0x62, 0x11, 0x7a, 0x6a, 0x59, 0x13}};

typedef struct _D3DXRTS_DESC {
    UINT Width;
    UINT Height;
    D3DFORMAT Format;
    BOOL DepthStencil;
    D3DFORMAT DepthStencilFormat;
} D3DXRTS_DESC;

struct ID3DXRenderToSurface : public IUnknown {
    virtual HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice8 **ppDevice) = 0;
    virtual HRESULT STDMETHODCALLTYPE GetDesc(D3DXRTS_DESC *pDesc) = 0;
    virtual HRESULT STDMETHODCALLTYPE BeginScene(IDirect3DSurface8 *pSurface, CONST D3DVIEWPORT8 *pViewport) = 0;
    virtual HRESULT STDMETHODCALLTYPE EndScene() = 0;
    virtual HRESULT STDMETHODCALLTYPE OnLostDevice() = 0;
    virtual HRESULT STDMETHODCALLTYPE OnResetDevice() = 0;
};
typedef ID3DXRenderToSurface *LPD3DXRENDERTOSURFACE;

extern "C" HRESULT WINAPI D3DXCreateRenderToSurface(IDirect3DDevice8 *pDevice, UINT Width, UINT Height,
                                                    D3DFORMAT Format, BOOL DepthStencil, D3DFORMAT DepthStencilFormat,
                                                    ID3DXRenderToSurface **ppRenderToSurface);

#endif /* D3DX_COMPAT_D3DX8CORE_H */
