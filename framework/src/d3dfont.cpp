// d3dfont.cpp - CD3DFont of the headless DX8.1 framework (see d3dfont.h):
// FreeType rasterises the glyphs into a texture, the device draws them as
// pre-transformed textured quads between two state blocks, as the SDK's did.
#include "d3dfont.h"

#include "dxutil.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace {

struct Font2DVertex {
    FLOAT x, y, z, rhw;
    DWORD color;
    FLOAT tu, tv;
};
const DWORD kFont2DFvf = D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1;
const UINT kMaxVertices = 50 * 6;
const int kFirst = 32, kLast = 126;

bool is_regular_file(const std::string &p)
{
    struct stat st;
    return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool name_has(const std::string &lower, const char *word) { return lower.find(word) != std::string::npos; }

// The DejaVu family and style file for a face name and the SDK's flags; the
// second choice (regular of the family) is styled synthetically.
void font_files(const char *face, DWORD flags, std::string *styled, std::string *regular)
{
    std::string lower = face ? face : "";
    for (char &c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const bool bold = (flags & D3DFONT_BOLD) != 0, italic = (flags & D3DFONT_ITALIC) != 0;
    std::string family = "DejaVuSans", italic_name = "Oblique";
    if (name_has(lower, "courier") || name_has(lower, "mono") || name_has(lower, "console") || name_has(lower, "fixed"))
        family = "DejaVuSansMono";
    else if (name_has(lower, "times") || name_has(lower, "serif") || name_has(lower, "georgia") ||
             name_has(lower, "roman")) {
        family = "DejaVuSerif";
        italic_name = "Italic";
    }
    std::string style;
    if (bold) style += "Bold";
    if (italic) style += italic_name;
    *styled = family + (style.empty() ? "" : "-" + style) + ".ttf";
    *regular = family + ".ttf";
}

std::vector<std::string> font_dirs()
{
    // D3DX_COMPAT_FONT_DIR, when set, is the only directory (reproducible glyphs).
    const char *env = std::getenv("D3DX_COMPAT_FONT_DIR");
    if (env && *env) return {env};
    return {"/usr/share/fonts/truetype/dejavu"};
}

struct FtLibrary {
    FT_Library lib = nullptr;
    FT_Face face = nullptr;
    ~FtLibrary()
    {
        if (face) FT_Done_Face(face);
        if (lib) FT_Done_FreeType(lib);
    }
};

struct Glyph {
    int width = 0, height = 0, left = 0, top = 0, advance = 0;
    std::vector<unsigned char> coverage;
};

} // namespace

CD3DFont::CD3DFont(const TCHAR *strFontName, DWORD dwHeight, DWORD dwFlags)
    : m_dwFontHeight(dwHeight), m_dwFontFlags(dwFlags), m_pd3dDevice(NULL), m_pTexture(NULL), m_pVB(NULL),
      m_dwTexWidth(0), m_dwTexHeight(0), m_fTextScale(1.0f), m_fLineHeight(0.0f), m_dwSavedStateBlock(0),
      m_dwDrawTextStateBlock(0)
{
    lstrcpyn(m_strFontName, strFontName ? strFontName : "", sizeof m_strFontName);
    std::memset(m_fTexCoords, 0, sizeof m_fTexCoords);
    std::memset(m_fCharOffset, 0, sizeof m_fCharOffset);
    std::memset(m_fCharAdvance, 0, sizeof m_fCharAdvance);
}

CD3DFont::~CD3DFont()
{
    InvalidateDeviceObjects();
    DeleteDeviceObjects();
}

HRESULT CD3DFont::InitDeviceObjects(LPDIRECT3DDEVICE8 pd3dDevice)
{
    if (!pd3dDevice) return E_INVALIDARG;
    if (m_pTexture) DeleteDeviceObjects();
    m_pd3dDevice = pd3dDevice;

    // Find the font file.
    std::string styled, regular;
    font_files(m_strFontName, m_dwFontFlags, &styled, &regular);
    std::string path;
    bool synthetic = false;
    const std::vector<std::string> dirs = font_dirs();
    for (const std::string &d : dirs)
        if (path.empty() && is_regular_file(d + "/" + styled)) path = d + "/" + styled;
    for (const std::string &d : dirs)
        if (path.empty() && is_regular_file(d + "/" + regular)) {
            path = d + "/" + regular;
            synthetic = styled != regular;
        }
    if (path.empty()) {
        std::string where;
        for (const std::string &d : dirs) where += (where.empty() ? "" : ", ") + d;
        std::fprintf(stderr,
                     "CD3DFont::InitDeviceObjects: E_FAIL: font file '%s' for '%s' not found in %s "
                     "(install fonts-dejavu-core or set D3DX_COMPAT_FONT_DIR)\n",
                     styled.c_str(), m_strFontName, where.c_str());
        return E_FAIL;
    }

    FtLibrary ft;
    if (FT_Init_FreeType(&ft.lib) != 0 || FT_New_Face(ft.lib, path.c_str(), 0, &ft.face) != 0) {
        std::fprintf(stderr, "CD3DFont::InitDeviceObjects: E_FAIL: FreeType cannot read '%s'\n", path.c_str());
        return E_FAIL;
    }
    // Points at 96 dpi: the em height in pixels, as GDI's CreateFont with a
    // negative height of MulDiv(points, 96, 72).
    const unsigned pixels = std::max(1u, static_cast<unsigned>((m_dwFontHeight * 96 + 36) / 72));
    if (FT_Set_Pixel_Sizes(ft.face, 0, pixels) != 0) {
        std::fprintf(stderr, "CD3DFont::InitDeviceObjects: E_FAIL: '%s' has no %u-pixel size\n", path.c_str(), pixels);
        return E_FAIL;
    }
    if (synthetic && (m_dwFontFlags & D3DFONT_ITALIC)) {
        FT_Matrix shear = {0x10000, 0x0366A, 0, 0x10000}; // x += 0.2125 y, as FreeType's own oblique
        FT_Set_Transform(ft.face, &shear, nullptr);
    }
    const int ascender = static_cast<int>(std::ceil(ft.face->size->metrics.ascender / 64.0));
    const int descender = static_cast<int>(std::floor(ft.face->size->metrics.descender / 64.0));
    const int line = std::max(1, ascender - descender);

    Glyph glyphs[kLast - kFirst + 1];
    for (int c = kFirst; c <= kLast; ++c) {
        Glyph &g = glyphs[c - kFirst];
        if (FT_Load_Char(ft.face, static_cast<FT_ULong>(c), FT_LOAD_DEFAULT) != 0) continue;
        FT_GlyphSlot slot = ft.face->glyph;
        if (synthetic && (m_dwFontFlags & D3DFONT_BOLD) && slot->format == FT_GLYPH_FORMAT_OUTLINE)
            FT_Outline_EmboldenXY(&slot->outline, static_cast<FT_Pos>(pixels * 2), 0); // 1/32 em wider
        g.advance = static_cast<int>(std::lround(slot->advance.x / 64.0));
        if (FT_Render_Glyph(slot, FT_RENDER_MODE_NORMAL) != 0) continue;
        const FT_Bitmap &bm = slot->bitmap;
        g.width = static_cast<int>(bm.width);
        g.height = static_cast<int>(bm.rows);
        g.left = slot->bitmap_left;
        g.top = slot->bitmap_top;
        g.coverage.resize(static_cast<size_t>(g.width) * g.height);
        for (int y = 0; y < g.height; ++y)
            for (int x = 0; x < g.width; ++x) {
                const unsigned char *row = bm.buffer + static_cast<ptrdiff_t>(y) * bm.pitch;
                g.coverage[static_cast<size_t>(y) * g.width + x] =
                    bm.pixel_mode == FT_PIXEL_MODE_MONO ? ((row[x >> 3] >> (7 - (x & 7))) & 1 ? 255 : 0) : row[x];
            }
    }

    // Cells: the line's height, from the leftmost ink (or the pen) to the
    // rightmost ink (or the advance). Shelf-pack them into the smallest square
    // texture of 128..4096 that holds them all.
    struct Cell {
        int x0, x1; // relative to the pen
    } cells[kLast - kFirst + 1];
    for (int i = 0; i <= kLast - kFirst; ++i) {
        const Glyph &g = glyphs[i];
        cells[i].x0 = std::min(0, g.width ? g.left : 0);
        cells[i].x1 = std::max(g.advance, g.width ? g.left + g.width : 0);
        if (cells[i].x1 <= cells[i].x0) cells[i].x1 = cells[i].x0 + 1;
    }
    D3DCAPS8 caps;
    m_pd3dDevice->GetDeviceCaps(&caps);
    const UINT max_size = std::min<UINT>(4096, caps.MaxTextureWidth ? caps.MaxTextureWidth : 4096);
    UINT size = 128;
    std::vector<int> px(kLast - kFirst + 1), py(kLast - kFirst + 1);
    for (;; size *= 2) {
        if (size > max_size) {
            std::fprintf(stderr, "CD3DFont::InitDeviceObjects: E_FAIL: %u-point glyphs do not fit a %ux%u texture\n",
                         static_cast<unsigned>(m_dwFontHeight), max_size, max_size);
            return E_FAIL;
        }
        int x = 1, y = 1;
        bool fits = true;
        for (int i = 0; i <= kLast - kFirst && fits; ++i) {
            const int w = cells[i].x1 - cells[i].x0;
            if (x + w + 1 > static_cast<int>(size)) {
                x = 1;
                y += line + 1;
            }
            if (y + line + 1 > static_cast<int>(size) || w + 2 > static_cast<int>(size)) fits = false;
            px[i] = x;
            py[i] = y;
            x += w + 1;
        }
        if (fits) break;
    }
    m_dwTexWidth = m_dwTexHeight = size;
    m_fTextScale = 1.0f;
    m_fLineHeight = static_cast<FLOAT>(line);

    HRESULT hr = m_pd3dDevice->CreateTexture(size, size, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &m_pTexture);
    if (FAILED(hr)) return hr;
    D3DLOCKED_RECT lr;
    if (FAILED(hr = m_pTexture->LockRect(0, &lr, NULL, 0))) {
        SAFE_RELEASE(m_pTexture);
        return hr;
    }
    for (UINT y = 0; y < size; ++y)
        std::memset(static_cast<BYTE *>(lr.pBits) + static_cast<size_t>(y) * lr.Pitch, 0, size * 4);
    for (int i = 0; i <= kLast - kFirst; ++i) {
        const Glyph &g = glyphs[i];
        // Ink at (pen + left, baseline - top); the cell's origin is pen + x0.
        const int ox = px[i] + (g.left - cells[i].x0);
        const int oy = py[i] + (ascender - g.top);
        for (int y = 0; y < g.height; ++y) {
            const int ty = oy + y;
            if (ty < py[i] || ty >= py[i] + line) continue; // ink outside the line box (rare): clipped
            DWORD *row = reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + static_cast<size_t>(ty) * lr.Pitch);
            for (int x = 0; x < g.width; ++x) {
                const unsigned a = g.coverage[static_cast<size_t>(y) * g.width + x];
                if (a) row[ox + x] = (static_cast<DWORD>(a) << 24) | 0x00ffffff;
            }
        }
        m_fTexCoords[i][0] = static_cast<FLOAT>(px[i]) / size;
        m_fTexCoords[i][1] = static_cast<FLOAT>(py[i]) / size;
        m_fTexCoords[i][2] = static_cast<FLOAT>(px[i] + cells[i].x1 - cells[i].x0) / size;
        m_fTexCoords[i][3] = static_cast<FLOAT>(py[i] + line) / size;
        m_fCharOffset[i] = static_cast<FLOAT>(cells[i].x0);
        m_fCharAdvance[i] = static_cast<FLOAT>(g.advance);
    }
    m_pTexture->UnlockRect(0);
    return S_OK;
}

HRESULT CD3DFont::RestoreDeviceObjects()
{
    if (!m_pd3dDevice || !m_pTexture) return E_FAIL;
    HRESULT hr = m_pd3dDevice->CreateVertexBuffer(kMaxVertices * sizeof(Font2DVertex),
                                                  D3DUSAGE_WRITEONLY | D3DUSAGE_DYNAMIC, 0, D3DPOOL_DEFAULT, &m_pVB);
    if (FAILED(hr)) return hr;
    // Two blocks of the same states: one saves the caller's, one applies ours.
    for (int which = 0; which < 2; ++which) {
        if (FAILED(hr = m_pd3dDevice->BeginStateBlock())) return hr;
        IDirect3DDevice8 *d = m_pd3dDevice;
        d->SetTexture(0, m_pTexture);
        d->SetRenderState(D3DRS_ZENABLE, (m_dwFontFlags & D3DFONT_ZENABLE) ? D3DZB_TRUE : D3DZB_FALSE);
        d->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
        d->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
        d->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
        d->SetRenderState(D3DRS_ALPHATESTENABLE, TRUE);
        d->SetRenderState(D3DRS_ALPHAREF, 0x08);
        d->SetRenderState(D3DRS_ALPHAFUNC, D3DCMP_GREATEREQUAL);
        d->SetRenderState(D3DRS_FILLMODE, D3DFILL_SOLID);
        d->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW);
        d->SetRenderState(D3DRS_STENCILENABLE, FALSE);
        d->SetRenderState(D3DRS_CLIPPING, TRUE);
        d->SetRenderState(D3DRS_CLIPPLANEENABLE, 0);
        d->SetRenderState(D3DRS_FOGENABLE, FALSE);
        d->SetRenderState(D3DRS_COLORWRITEENABLE, 0x0000000F);
        d->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
        d->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        d->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
        d->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_MODULATE);
        d->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE);
        d->SetTextureStageState(0, D3DTSS_ALPHAARG2, D3DTA_DIFFUSE);
        d->SetTextureStageState(0, D3DTSS_MINFILTER, D3DTEXF_POINT);
        d->SetTextureStageState(0, D3DTSS_MAGFILTER, D3DTEXF_POINT);
        d->SetTextureStageState(0, D3DTSS_MIPFILTER, D3DTEXF_NONE);
        d->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, 0);
        d->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE);
        d->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_DISABLE);
        d->SetTextureStageState(1, D3DTSS_ALPHAOP, D3DTOP_DISABLE);
        DWORD token = 0;
        if (FAILED(hr = d->EndStateBlock(&token))) return hr;
        (which == 0 ? m_dwSavedStateBlock : m_dwDrawTextStateBlock) = token;
    }
    return S_OK;
}

HRESULT CD3DFont::InvalidateDeviceObjects()
{
    SAFE_RELEASE(m_pVB);
    if (m_pd3dDevice) {
        if (m_dwSavedStateBlock) m_pd3dDevice->DeleteStateBlock(m_dwSavedStateBlock);
        if (m_dwDrawTextStateBlock) m_pd3dDevice->DeleteStateBlock(m_dwDrawTextStateBlock);
    }
    m_dwSavedStateBlock = 0;
    m_dwDrawTextStateBlock = 0;
    return S_OK;
}

HRESULT CD3DFont::DeleteDeviceObjects()
{
    SAFE_RELEASE(m_pTexture);
    m_pd3dDevice = NULL;
    return S_OK;
}

HRESULT CD3DFont::GetTextExtent(const TCHAR *strText, SIZE *pSize)
{
    if (!strText || !pSize || !m_pTexture) return E_FAIL;
    FLOAT row_width = 0.0f, width = 0.0f, height = m_fLineHeight;
    for (const TCHAR *p = strText; *p; ++p) {
        const int c = static_cast<unsigned char>(*p);
        if (c == '\n') {
            row_width = 0.0f;
            height += m_fLineHeight;
            continue;
        }
        if (c < kFirst || c > kLast) continue;
        row_width += m_fCharAdvance[c - kFirst] / m_fTextScale;
        width = std::max(width, row_width);
    }
    pSize->cx = static_cast<LONG>(std::lround(width));
    pSize->cy = static_cast<LONG>(std::lround(height / m_fTextScale));
    return S_OK;
}

HRESULT CD3DFont::DrawQuads(const TCHAR *strText, FLOAT sx, FLOAT sy, FLOAT sz, FLOAT rhw, FLOAT fXScale, FLOAT fYScale,
                            DWORD dwColor, DWORD dwFlags)
{
    if (!m_pd3dDevice || !m_pVB || !m_dwDrawTextStateBlock) return E_FAIL;
    if (!strText) return E_INVALIDARG;
    IDirect3DDevice8 *d = m_pd3dDevice;
    HRESULT hr = d->CaptureStateBlock(m_dwSavedStateBlock);
    if (FAILED(hr)) return hr;
    if (FAILED(hr = d->ApplyStateBlock(m_dwDrawTextStateBlock))) return hr;
    d->SetVertexShader(kFont2DFvf);
    d->SetStreamSource(0, m_pVB, sizeof(Font2DVertex));
    if (dwFlags & D3DFONT_FILTERED) {
        d->SetTextureStageState(0, D3DTSS_MINFILTER, D3DTEXF_LINEAR);
        d->SetTextureStageState(0, D3DTSS_MAGFILTER, D3DTEXF_LINEAR);
    }
    if (dwFlags & D3DFONT_TWOSIDED) d->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);

    const FLOAT start_x = sx;
    Font2DVertex *v = NULL;
    UINT n = 0;
    auto lock = [&]() { return m_pVB->Lock(0, 0, reinterpret_cast<BYTE **>(&v), D3DLOCK_DISCARD); };
    auto flush = [&]() -> HRESULT {
        HRESULT r = m_pVB->Unlock();
        if (SUCCEEDED(r) && n) r = d->DrawPrimitive(D3DPT_TRIANGLELIST, 0, n / 3);
        n = 0;
        return r;
    };
    if (FAILED(hr = lock())) {
        d->ApplyStateBlock(m_dwSavedStateBlock);
        return hr;
    }
    for (const TCHAR *p = strText; *p && SUCCEEDED(hr); ++p) {
        const int c = static_cast<unsigned char>(*p);
        if (c == '\n') {
            sx = start_x;
            sy += m_fLineHeight * fYScale / m_fTextScale;
            continue;
        }
        if (c < kFirst || c > kLast) continue;
        const int i = c - kFirst;
        const FLOAT tx1 = m_fTexCoords[i][0], ty1 = m_fTexCoords[i][1];
        const FLOAT tx2 = m_fTexCoords[i][2], ty2 = m_fTexCoords[i][3];
        const FLOAT w = (tx2 - tx1) * m_dwTexWidth * fXScale / m_fTextScale;
        const FLOAT h = (ty2 - ty1) * m_dwTexHeight * fYScale / m_fTextScale;
        if (c != ' ') {
            // Pixel centres are at integer coordinates (D3D8): -0.5 maps texel
            // centres onto them.
            const FLOAT x0 = sx + m_fCharOffset[i] * fXScale / m_fTextScale - 0.5f, x1 = x0 + w;
            const FLOAT y0 = sy - 0.5f, y1 = y0 + h;
            const Font2DVertex quad[6] = {{x0, y1, sz, rhw, dwColor, tx1, ty2}, {x0, y0, sz, rhw, dwColor, tx1, ty1},
                                          {x1, y1, sz, rhw, dwColor, tx2, ty2}, {x1, y0, sz, rhw, dwColor, tx2, ty1},
                                          {x1, y1, sz, rhw, dwColor, tx2, ty2}, {x0, y0, sz, rhw, dwColor, tx1, ty1}};
            std::memcpy(v + n, quad, sizeof quad);
            n += 6;
            if (n == kMaxVertices) {
                if (FAILED(hr = flush())) break;
                if (FAILED(hr = lock())) break;
            }
        }
        sx += m_fCharAdvance[i] * fXScale / m_fTextScale;
    }
    if (SUCCEEDED(hr)) hr = flush();
    const HRESULT restore = d->ApplyStateBlock(m_dwSavedStateBlock);
    return FAILED(hr) ? hr : restore;
}

HRESULT CD3DFont::DrawText(FLOAT x, FLOAT y, DWORD dwColor, const TCHAR *strText, DWORD dwFlags)
{
    return DrawQuads(strText, x, y, 0.0f, 1.0f, 1.0f, 1.0f, dwColor, dwFlags);
}

HRESULT CD3DFont::DrawTextScaled(FLOAT x, FLOAT y, FLOAT z, FLOAT fXScale, FLOAT fYScale, DWORD dwColor,
                                 const TCHAR *strText, DWORD dwFlags)
{
    if (!m_pd3dDevice) return E_FAIL;
    if (!strText) return E_INVALIDARG;
    D3DVIEWPORT8 vp;
    HRESULT hr = m_pd3dDevice->GetViewport(&vp);
    if (FAILED(hr)) return hr;
    // x, y in -1..1 across the viewport; the scales are fractions of the
    // viewport's height per line of text.
    FLOAT sx = vp.X + (x + 1.0f) * vp.Width / 2.0f;
    const FLOAT sy = vp.Y + (y + 1.0f) * vp.Height / 2.0f;
    const FLOAT line = m_fLineHeight / m_fTextScale;
    const FLOAT xs = fXScale * vp.Height / line, ys = fYScale * vp.Height / line;
    if (dwFlags & D3DFONT_CENTERED) {
        SIZE ext;
        if (SUCCEEDED(GetTextExtent(strText, &ext))) sx -= ext.cx * xs / 2.0f;
    }
    return DrawQuads(strText, sx, sy, z, 1.0f, xs, ys, dwColor, dwFlags);
}

HRESULT CD3DFont::Render3DText(const TCHAR *, DWORD)
{
    std::fprintf(stderr, "CD3DFont::Render3DText: E_NOTIMPL: 3-D text is not implemented\n");
    return E_NOTIMPL;
}
