/* headless.h - d3dx_compat's documented extensions to the D3D8/D3DX8 API.
 * Nothing here exists in the DirectX SDK; legacy code never needs this header,
 * headless test programs may use it.
 *
 * Backend selection, in order of precedence:
 *   1. D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_OSMESA | _EGL) before CreateDevice;
 *   2. the environment variable D3DX_COMPAT_BACKEND=osmesa|egl;
 *   3. OSMesa.
 * EGL tries the first EGL device (EGL_EXT_platform_device, a GPU where there is
 * one), then Mesa's surfaceless platform. An unavailable backend makes
 * IDirect3D8::CreateDevice return D3DERR_NOTAVAILABLE; D3DXCompatGetLastError()
 * then names the cause.
 *
 * DOES NOT: choose a GPU by name, share contexts between devices, or make a
 * device usable from several threads at once.
 */
#ifndef D3DX_COMPAT_HEADLESS_H
#define D3DX_COMPAT_HEADLESS_H

#include "d3d8.h"

typedef enum _D3DX_COMPAT_BACKEND {
    D3DX_COMPAT_BACKEND_DEFAULT = 0, /* environment variable, else OSMesa */
    D3DX_COMPAT_BACKEND_OSMESA = 1,
    D3DX_COMPAT_BACKEND_EGL = 2
} D3DX_COMPAT_BACKEND;

struct ID3DXRenderToSurface;

extern "C" {

/* Applies to devices created afterwards. E_INVALIDARG for an unknown value. */
HRESULT WINAPI D3DXCompatSetBackend(D3DX_COMPAT_BACKEND backend);
/* The backend the next CreateDevice will use (DEFAULT if the environment names none valid). */
D3DX_COMPAT_BACKEND WINAPI D3DXCompatGetBackend(void);

/* The one-line reason of the last failed CreateDevice on this thread ("" if none). */
const char *WINAPI D3DXCompatGetLastError(void);

/* GL_RENDERER / GL_VERSION of a device's context, e.g. to store beside golden images. */
const char *WINAPI D3DXCompatGetRendererString(IDirect3DDevice8 *device);
const char *WINAPI D3DXCompatGetVersionString(IDirect3DDevice8 *device);

/* Number of successful IDirect3DDevice8::Present calls on a device. */
UINT WINAPI D3DXCompatGetPresentCount(IDirect3DDevice8 *device);

/* Opt-in: regenerate the destination texture's mip chain at
 * ID3DXRenderToSurface::EndScene (level 0 surfaces of a texture only).
 * D3DX8 itself leaves the lower levels stale, which is the default. */
HRESULT WINAPI D3DXCompatRenderToSurfaceAutoGenMips(ID3DXRenderToSurface *rts, BOOL enable);

/* Opt-in multisampling of an ID3DXRenderToSurface (D3D8 cannot resolve a
 * multisampled render target into a texture; this is the only multisampled
 * path, the swap chain and CreateRenderTarget refuse MSAA). While type is
 * D3DMULTISAMPLE_2_SAMPLES..16_SAMPLES, BeginScene renders into multisampled
 * colour and depth(-stencil) renderbuffers of the description's formats and
 * EndScene resolves the colour of the BeginScene viewport into the destination
 * surface (then regenerates mips if AutoGenMips is on); depth/stencil is not
 * resolved. The renderbuffers persist between scenes: viewport pixels a scene
 * neither clears nor draws keep their previous content, not the surface's.
 * D3DMULTISAMPLE_NONE turns it off (the default). D3DERR_INVALIDCALL for NULL,
 * a value that is not a D3DMULTISAMPLE_TYPE, or a call while a scene is open;
 * D3DERR_NOTAVAILABLE when GL cannot multisample the formats at that count
 * (checked here, against GL_MAX_SAMPLES and the formats' sample counts). */
HRESULT WINAPI D3DXCompatRenderToSurfaceMultiSample(ID3DXRenderToSurface *rts, D3DMULTISAMPLE_TYPE type);

/* Number of Draw* calls (DrawPrimitive, DrawIndexedPrimitive, DrawPrimitiveUP,
 * DrawIndexedPrimitiveUP) that drew, since the device was created: refused
 * calls (an error code) and calls of zero primitives (D3D_OK, nothing drawn)
 * are not counted. 0 for a NULL device. */
UINT WINAPI D3DXCompatGetDrawCallCount(IDirect3DDevice8 *device);

} /* extern "C" */

#endif /* D3DX_COMPAT_HEADLESS_H */
