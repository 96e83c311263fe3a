/* d3dfont.h - the DirectX 8.1 SDK framework's CD3DFont, headless.
 *
 * WHAT IT DOES: the glyphs of characters 32..126 are rasterised with FreeType
 * (GDI does not exist here) from a TrueType file chosen by the face name:
 * names containing "Courier", "Mono", "Console" or "Fixed" use DejaVu Sans
 * Mono, "Times", "Serif", "Georgia" or "Roman" DejaVu Serif, anything else
 * (Arial, Tahoma, ...) DejaVu Sans, in the Bold / Oblique (Italic) file the
 * flags ask for (a style without its file is synthesised from the regular
 * file: emboldened, or sheared for italic). The files are looked up in
 * $D3DX_COMPAT_FONT_DIR when it is set, else in /usr/share/fonts/truetype/dejavu
 * (Debian's fonts-dejavu-core / -extra). The
 * height is in points at 96 dpi (pixel height = dwHeight * 96 / 72), as GDI on a
 * default Windows desktop. Glyphs go into one A8R8G8B8 texture (white, alpha =
 * coverage; the SDK used A4R4G4B4, which our device does not have) drawn as
 * pre-transformed quads with alpha blending and alpha test, between the SDK's
 * two state blocks (the caller's states are restored after each draw).
 * DrawText positions are in pixels of the render target, DrawTextScaled's in
 * the SDK's scaled screen space (x, y in -1..1 scaled by the viewport, z the
 * depth); '\n' starts a new line. Characters outside 32..126 are skipped.
 * GetTextExtent measures what DrawText would draw.
 * DOES NOT: Render3DText (E_NOTIMPL with a message: no ID3DXMesh font path).
 * A missing font file makes InitDeviceObjects return E_FAIL with a message
 * naming the file and the directories searched.
 * Public header: compiles as C++11.
 */
#ifndef D3DX_COMPAT_D3DFONT_H
#define D3DX_COMPAT_D3DFONT_H

#include "dx8_win32.h"
#include <d3dx_compat/d3d8.h>

// Font creation flags
#define D3DFONT_BOLD 0x0001
#define D3DFONT_ITALIC 0x0002
#define D3DFONT_ZENABLE 0x0004

// Font rendering flags
#define D3DFONT_CENTERED 0x0001
#define D3DFONT_TWOSIDED 0x0002
#define D3DFONT_FILTERED 0x0004

class CD3DFont {
    TCHAR m_strFontName[80];
    DWORD m_dwFontHeight;
    DWORD m_dwFontFlags;

    LPDIRECT3DDEVICE8 m_pd3dDevice;
    LPDIRECT3DTEXTURE8 m_pTexture;
    LPDIRECT3DVERTEXBUFFER8 m_pVB;
    DWORD m_dwTexWidth;
    DWORD m_dwTexHeight;
    FLOAT m_fTextScale;
    FLOAT m_fTexCoords[128 - 32][4];
    FLOAT m_fCharOffset[128 - 32];  /* cell's left edge from the pen, pixels */
    FLOAT m_fCharAdvance[128 - 32]; /* pen advance, pixels */
    FLOAT m_fLineHeight;            /* pixels */

    HRESULT DrawQuads(const TCHAR *strText, FLOAT sx, FLOAT sy, FLOAT sz, FLOAT rhw, FLOAT fXScale, FLOAT fYScale,
                      DWORD dwColor, DWORD dwFlags);

    DWORD m_dwSavedStateBlock;
    DWORD m_dwDrawTextStateBlock;

public:
    HRESULT DrawText(FLOAT x, FLOAT y, DWORD dwColor, const TCHAR *strText, DWORD dwFlags = 0L);
    HRESULT DrawTextScaled(FLOAT x, FLOAT y, FLOAT z, FLOAT fXScale, FLOAT fYScale, DWORD dwColor, const TCHAR *strText,
                           DWORD dwFlags = 0L);
    HRESULT Render3DText(const TCHAR *strText, DWORD dwFlags = 0L);

    HRESULT GetTextExtent(const TCHAR *strText, SIZE *pSize);

    HRESULT InitDeviceObjects(LPDIRECT3DDEVICE8 pd3dDevice);
    HRESULT RestoreDeviceObjects();
    HRESULT InvalidateDeviceObjects();
    HRESULT DeleteDeviceObjects();

    CD3DFont(const TCHAR *strFontName, DWORD dwHeight, DWORD dwFlags = 0L);
    ~CD3DFont();
};

#endif /* D3DX_COMPAT_D3DFONT_H */
