/* d3dx8shape.h - the D3DX8 shapes with the DirectX 8.1 SDK's signatures:
 * D3DXCreatePolygon, D3DXCreateBox, D3DXCreateCylinder, D3DXCreateSphere,
 * D3DXCreateTorus, D3DXCreateTeapot.
 *
 * WHAT IT DOES: builds a D3DFVF_XYZ | D3DFVF_NORMAL ID3DXMesh (managed pool,
 * 16-bit indices, attribute id 0 everywhere); box, polygon, sphere, cylinder
 * and torus with native D3DX's vertex count, vertex order, positions, normals
 * and index order; *ppAdjacency (when not NULL): 3 DWORDs per face,
 * 0xffffffff for an open edge, faces meeting where edge positions are equal
 * (native's box and polygon tables). The teapot is Newell's 32 Bezier patches
 * on a 7 x 7 grid each (1568 vertices, 2304 faces, y up): a real teapot, but
 * not native's tessellation (see docs/coverage.md).
 *
 * DOES NOT: D3DXCreateTextA / D3DXCreateTextW (they outline a GDI font on an
 * HDC, which does not exist here): they return E_NOTIMPL with a message and
 * create nothing.
 * Public header: compiles as C++11.
 */
#ifndef D3DX_COMPAT_D3DX8SHAPE_H
#define D3DX_COMPAT_D3DX8SHAPE_H

#include "d3dx8mesh.h"

#ifndef D3DX_COMPAT_HAVE_GLYPHMETRICSFLOAT
#define D3DX_COMPAT_HAVE_GLYPHMETRICSFLOAT
/* wingdi.h's glyph metrics, for D3DXCreateText's signature only. */
typedef struct _POINTFLOAT {
    FLOAT x;
    FLOAT y;
} POINTFLOAT, *PPOINTFLOAT;
typedef struct _GLYPHMETRICSFLOAT {
    FLOAT gmfBlackBoxX;
    FLOAT gmfBlackBoxY;
    POINTFLOAT gmfptGlyphOrigin;
    FLOAT gmfCellIncX;
    FLOAT gmfCellIncY;
} GLYPHMETRICSFLOAT, *PGLYPHMETRICSFLOAT, *LPGLYPHMETRICSFLOAT;
#endif

extern "C" {

HRESULT WINAPI D3DXCreatePolygon(LPDIRECT3DDEVICE8 pDevice, FLOAT Length, UINT Sides, LPD3DXMESH *ppMesh,
                                 LPD3DXBUFFER *ppAdjacency);

HRESULT WINAPI D3DXCreateBox(LPDIRECT3DDEVICE8 pDevice, FLOAT Width, FLOAT Height, FLOAT Depth, LPD3DXMESH *ppMesh,
                             LPD3DXBUFFER *ppAdjacency);

HRESULT WINAPI D3DXCreateCylinder(LPDIRECT3DDEVICE8 pDevice, FLOAT Radius1, FLOAT Radius2, FLOAT Length, UINT Slices,
                                  UINT Stacks, LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency);

HRESULT WINAPI D3DXCreateSphere(LPDIRECT3DDEVICE8 pDevice, FLOAT Radius, UINT Slices, UINT Stacks, LPD3DXMESH *ppMesh,
                                LPD3DXBUFFER *ppAdjacency);

HRESULT WINAPI D3DXCreateTorus(LPDIRECT3DDEVICE8 pDevice, FLOAT InnerRadius, FLOAT OuterRadius, UINT Sides, UINT Rings,
                               LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency);

HRESULT WINAPI D3DXCreateTeapot(LPDIRECT3DDEVICE8 pDevice, LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency);

/* Not supported (GDI): E_NOTIMPL and a message. */
HRESULT WINAPI D3DXCreateTextA(LPDIRECT3DDEVICE8 pDevice, HDC hDC, LPCSTR pText, FLOAT Deviation, FLOAT Extrusion,
                               LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency, LPGLYPHMETRICSFLOAT pGlyphMetrics);
HRESULT WINAPI D3DXCreateTextW(LPDIRECT3DDEVICE8 pDevice, HDC hDC, LPCWSTR pText, FLOAT Deviation, FLOAT Extrusion,
                               LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency, LPGLYPHMETRICSFLOAT pGlyphMetrics);

} /* extern "C" */

#ifdef UNICODE
#define D3DXCreateText D3DXCreateTextW
#else
#define D3DXCreateText D3DXCreateTextA
#endif

#endif /* D3DX_COMPAT_D3DX8SHAPE_H */
