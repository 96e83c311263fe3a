/* d3dx8tex.h - D3DX8 texture files, with the DirectX 8.1 SDK's names, values
 * and signatures: load a PNG or BMP file into a texture, save a surface or a
 * texture level 0 to PNG or BMP.
 *
 * WHAT IT DOES: implemented only through the public IDirect3D* interfaces
 * (CreateTexture, GetSurfaceLevel, LockRect, CreateImageSurface, CopyRects), so
 * it behaves the same on any device that implements those. Files are decoded to
 * 8-bit RGBA (16-bit PNG channels rounded), colour-keyed, resized and
 * mip-filtered, then converted to A8R8G8B8, X8R8G8B8, R5G6B5 or A1R5G5B5.
 * Saves are atomic: a temporary file in the same directory renamed over the
 * destination, so a failed save leaves no partial file and an existing file intact.
 * Only regular files are written: a destination that is a directory, device
 * node, FIFO or socket is refused with D3DERR_INVALIDCALL; a symlink is written
 * through to its target; an existing file keeps its mode and owner.
 * Loading reads regular files only (at most 256 MiB) and decodes at most 256 MiB
 * of RGBA8 (e.g. 8192 x 8192); beyond that D3DXERR_INVALIDDATA.
 * DOES NOT: read JPG, TGA, DDS, PPM or DIB files, save anything but
 * D3DXIFF_PNG / D3DXIFF_BMP, palettes (no supported format is palettized:
 * pSrcPalette is ignored on saving, never read, and pPalette is left untouched
 * on loading), cube or volume textures,
 * resources, in-memory files, or dithering (D3DX_FILTER_DITHER is accepted and
 * results are rounded to nearest). The W (wide-char) functions return E_NOTIMPL.
 * See docs/coverage-tex.md for each supported value.
 * Public header: compiles as C++11.
 */
#ifndef D3DX_COMPAT_D3DX8TEX_H
#define D3DX_COMPAT_D3DX8TEX_H

#include "d3d8.h"

#ifndef D3DX_DEFAULT
#define D3DX_DEFAULT ((UINT)-1)
#endif

/* D3DX error codes (d3dx8.h). */
#ifndef _FACDD
#define _FACDD 0x876
#endif
#ifndef MAKE_DDHRESULT
#define MAKE_DDHRESULT(code) MAKE_HRESULT(1, _FACDD, code)
#endif
#ifndef D3DXERR_INVALIDDATA
#define D3DXERR_INVALIDDATA MAKE_DDHRESULT(2905) /* 0x88760B59 */
#endif

/* Filters: exactly one of NONE..BOX in the low byte, optionally OR'd with the
 * MIRROR and DITHER flags. */
#define D3DX_FILTER_NONE (1 << 0)
#define D3DX_FILTER_POINT (2 << 0)
#define D3DX_FILTER_LINEAR (3 << 0)
#define D3DX_FILTER_TRIANGLE (4 << 0)
#define D3DX_FILTER_BOX (5 << 0)
#define D3DX_FILTER_MIRROR_U (1 << 16)
#define D3DX_FILTER_MIRROR_V (2 << 16)
#define D3DX_FILTER_MIRROR_W (4 << 16)
#define D3DX_FILTER_MIRROR (7 << 16)
#define D3DX_FILTER_DITHER (8 << 16)

typedef enum _D3DXIMAGE_FILEFORMAT {
    D3DXIFF_BMP = 0,
    D3DXIFF_JPG = 1,
    D3DXIFF_TGA = 2,
    D3DXIFF_PNG = 3,
    D3DXIFF_DDS = 4,
    D3DXIFF_PPM = 5,
    D3DXIFF_DIB = 6,
    D3DXIFF_FORCE_DWORD = 0x7fffffff
} D3DXIMAGE_FILEFORMAT;

typedef struct _D3DXIMAGE_INFO {
    UINT Width;
    UINT Height;
    UINT Depth;
    UINT MipLevels;
    D3DFORMAT Format;
    D3DRESOURCETYPE ResourceType;
    D3DXIMAGE_FILEFORMAT ImageFileFormat;
} D3DXIMAGE_INFO;

HRESULT WINAPI D3DXGetImageInfoFromFileA(LPCSTR pSrcFile, D3DXIMAGE_INFO *pSrcInfo);
HRESULT WINAPI D3DXGetImageInfoFromFileW(LPCWSTR pSrcFile, D3DXIMAGE_INFO *pSrcInfo);

HRESULT WINAPI D3DXCreateTextureFromFileA(LPDIRECT3DDEVICE8 pDevice, LPCSTR pSrcFile, LPDIRECT3DTEXTURE8 *ppTexture);
HRESULT WINAPI D3DXCreateTextureFromFileW(LPDIRECT3DDEVICE8 pDevice, LPCWSTR pSrcFile, LPDIRECT3DTEXTURE8 *ppTexture);

HRESULT WINAPI D3DXCreateTextureFromFileExA(LPDIRECT3DDEVICE8 pDevice, LPCSTR pSrcFile, UINT Width, UINT Height,
                                            UINT MipLevels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, DWORD Filter,
                                            DWORD MipFilter, D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo,
                                            PALETTEENTRY *pPalette, LPDIRECT3DTEXTURE8 *ppTexture);
HRESULT WINAPI D3DXCreateTextureFromFileExW(LPDIRECT3DDEVICE8 pDevice, LPCWSTR pSrcFile, UINT Width, UINT Height,
                                            UINT MipLevels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, DWORD Filter,
                                            DWORD MipFilter, D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo,
                                            PALETTEENTRY *pPalette, LPDIRECT3DTEXTURE8 *ppTexture);

HRESULT WINAPI D3DXSaveSurfaceToFileA(LPCSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat, LPDIRECT3DSURFACE8 pSrcSurface,
                                      CONST PALETTEENTRY *pSrcPalette, CONST RECT *pSrcRect);
HRESULT WINAPI D3DXSaveSurfaceToFileW(LPCWSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat,
                                      LPDIRECT3DSURFACE8 pSrcSurface, CONST PALETTEENTRY *pSrcPalette,
                                      CONST RECT *pSrcRect);

HRESULT WINAPI D3DXSaveTextureToFileA(LPCSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat,
                                      LPDIRECT3DBASETEXTURE8 pSrcTexture, CONST PALETTEENTRY *pSrcPalette);
HRESULT WINAPI D3DXSaveTextureToFileW(LPCWSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat,
                                      LPDIRECT3DBASETEXTURE8 pSrcTexture, CONST PALETTEENTRY *pSrcPalette);

#ifdef UNICODE
#define D3DXGetImageInfoFromFile D3DXGetImageInfoFromFileW
#define D3DXCreateTextureFromFile D3DXCreateTextureFromFileW
#define D3DXCreateTextureFromFileEx D3DXCreateTextureFromFileExW
#define D3DXSaveSurfaceToFile D3DXSaveSurfaceToFileW
#define D3DXSaveTextureToFile D3DXSaveTextureToFileW
#else
#define D3DXGetImageInfoFromFile D3DXGetImageInfoFromFileA
#define D3DXCreateTextureFromFile D3DXCreateTextureFromFileA
#define D3DXCreateTextureFromFileEx D3DXCreateTextureFromFileExA
#define D3DXSaveSurfaceToFile D3DXSaveSurfaceToFileA
#define D3DXSaveTextureToFile D3DXSaveTextureToFileA
#endif

#endif /* D3DX_COMPAT_D3DX8TEX_H */
