// texture_file.cpp - D3DX8 texture files (d3dx8tex.h) over the public D3D8 COM
// interfaces only: no knowledge of how the device stores textures.
//
// Choices where native behaviour is not pinned (see docs/coverage-tex.md):
// - Missing or unreadable file -> D3DXERR_INVALIDDATA, as native D3DX reports a
//   bad path; corrupt or unsupported data -> D3DXERR_INVALIDDATA.
// - NULL pointers, unsupported formats, filters or save formats -> D3DERR_INVALIDCALL.
// - A failed save (disk, permissions) -> E_FAIL; the destination is untouched.
// - A save to something that is not a regular file (directory, device node,
//   FIFO, socket, or a symlink to one) -> D3DERR_INVALIDCALL, nothing written;
//   a symlink to a regular file is written through; an existing file keeps its
//   mode and owner (write_file_atomic).
// - Palettes: no supported file or texture format is palettized, so, as native
//   D3DX does for non-palettized surfaces, pSrcPalette is ignored on saving
//   (any value, read never) and pPalette is never written on loading.
// - Every failure prints one line "d3dx_compat: <function>: <why>" to stderr.
#include "d3dx8tex.h"
#include "d3dx_call.h"

#include "image_codec.h"
#include "image_convert.h"

#include <algorithm>
#include <cstdio>
#include <new>
#include <string>

namespace d3dx_compat {
namespace {

std::string format_name(uint32_t f)
{
    switch (f) {
    case D3DFMT_A8R8G8B8: return "D3DFMT_A8R8G8B8";
    case D3DFMT_X8R8G8B8: return "D3DFMT_X8R8G8B8";
    case D3DFMT_R5G6B5: return "D3DFMT_R5G6B5";
    case D3DFMT_A1R5G5B5: return "D3DFMT_A1R5G5B5";
    case D3DFMT_R8G8B8: return "D3DFMT_R8G8B8";
    case D3DFMT_X1R5G5B5: return "D3DFMT_X1R5G5B5";
    case D3DFMT_A4R4G4B4: return "D3DFMT_A4R4G4B4";
    case D3DFMT_D16: return "D3DFMT_D16";
    case D3DFMT_D24S8: return "D3DFMT_D24S8";
    case D3DFMT_D24X8: return "D3DFMT_D24X8";
    default: return "format " + std::to_string(f);
    }
}

std::string hex(DWORD v)
{
    char b[16];
    std::snprintf(b, sizeof b, "0x%X", static_cast<unsigned>(v));
    return b;
}

const char *file_format_name(D3DXIMAGE_FILEFORMAT f)
{
    switch (f) {
    case D3DXIFF_BMP: return "D3DXIFF_BMP";
    case D3DXIFF_JPG: return "D3DXIFF_JPG";
    case D3DXIFF_TGA: return "D3DXIFF_TGA";
    case D3DXIFF_PNG: return "D3DXIFF_PNG";
    case D3DXIFF_DDS: return "D3DXIFF_DDS";
    case D3DXIFF_PPM: return "D3DXIFF_PPM";
    case D3DXIFF_DIB: return "D3DXIFF_DIB";
    default: return "an unknown D3DXIMAGE_FILEFORMAT";
    }
}

// A D3DX_FILTER value -> our resampler. D3DX_DEFAULT is `dflt`. DITHER is
// accepted (results are rounded, not dithered); MIRROR flags only change what
// lies past the edges, which area and 2:1 filters never read.
bool parse_filter(DWORD filter, DWORD dflt, ResampleFilter *out)
{
    if (filter == D3DX_DEFAULT) filter = dflt;
    const DWORD allowed = 0xFu | D3DX_FILTER_MIRROR | D3DX_FILTER_DITHER;
    if (filter & ~allowed) return false;
    switch (filter & 0xFu) {
    case D3DX_FILTER_NONE: *out = ResampleFilter::None; return true;
    case D3DX_FILTER_POINT: *out = ResampleFilter::Point; return true;
    case D3DX_FILTER_LINEAR: *out = ResampleFilter::Linear; return true;
    case D3DX_FILTER_TRIANGLE: // area average: equal weights, not D3DX's tent
    case D3DX_FILTER_BOX: *out = ResampleFilter::Box; return true;
    default: return false;
    }
}

UINT full_chain_levels(UINT w, UINT h)
{
    UINT levels = 1;
    for (UINT m = std::max(w, h); m > 1; m >>= 1) ++levels;
    return levels;
}

UINT next_pow2(UINT v)
{
    UINT p = 1;
    while (p < v && p < 0x80000000u) p <<= 1;
    return p;
}

// D3DX8 (D3DXCheckTextureRequirements): sizes become powers of two when the
// device requires it (POW2 without NONPOW2CONDITIONAL for a single level),
// square for SQUAREONLY, and are clamped to the maximum texture size.
void fit_to_caps(IDirect3DDevice8 *device, UINT *w, UINT *h, UINT mip_request)
{
    D3DCAPS8 caps = {};
    if (FAILED(device->GetDeviceCaps(&caps))) return;
    const bool single_level = mip_request == 1;
    const bool pow2 = (caps.TextureCaps & D3DPTEXTURECAPS_POW2) &&
                      !((caps.TextureCaps & D3DPTEXTURECAPS_NONPOW2CONDITIONAL) && single_level);
    if (pow2) {
        *w = next_pow2(*w);
        *h = next_pow2(*h);
    }
    if (caps.TextureCaps & D3DPTEXTURECAPS_SQUAREONLY) *w = *h = std::max(*w, *h);
    if (caps.MaxTextureWidth) *w = std::min<UINT>(*w, caps.MaxTextureWidth);
    if (caps.MaxTextureHeight) *h = std::min<UINT>(*h, caps.MaxTextureHeight);
}

// D3D8: render targets and (non-dynamic) default-pool resources cannot be
// locked; those go straight to the staging path instead of provoking a failed
// LockRect. Anything else is locked, with the staging path as the fallback.
bool may_lock(const D3DSURFACE_DESC &desc)
{
    return !(desc.Usage & D3DUSAGE_RENDERTARGET) && (desc.Pool != D3DPOOL_DEFAULT || (desc.Usage & D3DUSAGE_DYNAMIC));
}

// Writes `*image` into `surface` in `layout`: by locking it, or, where the
// surface cannot be locked (render targets, default pool), through a lockable
// image surface and CopyRects, as D3D8 code does. A lockable surface is
// written in bands of rows (the device's lock buffer is one band, not a second
// full image); `*image` is freed once written.
HRESULT upload_surface(const char *fn, IDirect3DDevice8 *device, IDirect3DSurface8 *surface,
                       const D3DSURFACE_DESC &desc, PixelLayout layout, ImageRgba8 *image)
{
    D3DLOCKED_RECT lr;
    if (may_lock(desc)) {
        // Bands of rows of about 1 MiB: a GL-backed surface's lock buffer holds
        // the locked rows only, so the upload adds a band, not a second image.
        const size_t row_bytes = static_cast<size_t>(desc.Width) * 4u;
        const UINT band = static_cast<UINT>(std::max<size_t>(1, (size_t(1) << 20) / std::max<size_t>(1, row_bytes)));
        bool locked_all = true;
        for (UINT y0 = 0; y0 < desc.Height && locked_all; y0 += band) {
            const UINT y1 = std::min(desc.Height, y0 + band);
            const RECT rows = {0, static_cast<LONG>(y0), static_cast<LONG>(desc.Width), static_cast<LONG>(y1)};
            if (FAILED(surface->LockRect(&lr, &rows, 0))) {
                if (y0 > 0) return d3dx_fail(fn, D3DERR_INVALIDCALL, "cannot lock the next band of rows");
                locked_all = false;
                break;
            }
            store_rgba8_rows(*image, y0, y1 - y0, layout, lr.pBits, static_cast<size_t>(lr.Pitch));
            const HRESULT hr = surface->UnlockRect();
            if (FAILED(hr)) return hr;
        }
        if (locked_all) {
            *image = ImageRgba8();
            return D3D_OK;
        }
    }
    ComRef<IDirect3DSurface8> staging;
    HRESULT hr = device->CreateImageSurface(desc.Width, desc.Height, desc.Format, staging.out());
    if (FAILED(hr)) return d3dx_fail(fn, hr, "surface is not lockable and CreateImageSurface failed");
    hr = staging->LockRect(&lr, nullptr, 0);
    if (FAILED(hr)) return d3dx_fail(fn, hr, "cannot lock the staging image surface");
    store_rgba8(*image, layout, lr.pBits, static_cast<size_t>(lr.Pitch));
    *image = ImageRgba8();
    staging->UnlockRect();
    hr = device->CopyRects(staging.p, nullptr, 0, surface, nullptr);
    if (FAILED(hr)) return d3dx_fail(fn, hr, "CopyRects from the staging surface failed");
    return D3D_OK;
}

// Reads `rect` of `surface` as RGBA8, locking it directly or through
// CreateImageSurface + CopyRects when it cannot be locked.
HRESULT read_surface(const char *fn, IDirect3DSurface8 *surface, const D3DSURFACE_DESC &desc, PixelLayout layout,
                     const RECT &rect, ImageRgba8 *out)
{
    const UINT w = static_cast<UINT>(rect.right - rect.left), h = static_cast<UINT>(rect.bottom - rect.top);
    D3DLOCKED_RECT lr;
    if (may_lock(desc) && SUCCEEDED(surface->LockRect(&lr, &rect, D3DLOCK_READONLY))) {
        load_rgba8(lr.pBits, static_cast<size_t>(lr.Pitch), layout, w, h, out);
        return surface->UnlockRect();
    }
    ComRef<IDirect3DDevice8> device;
    HRESULT hr = surface->GetDevice(device.out());
    if (FAILED(hr)) return d3dx_fail(fn, hr, "surface is not lockable and GetDevice failed");
    ComRef<IDirect3DSurface8> staging;
    hr = device->CreateImageSurface(desc.Width, desc.Height, desc.Format, staging.out());
    if (FAILED(hr)) return d3dx_fail(fn, hr, "surface is not lockable and CreateImageSurface failed");
    hr = device->CopyRects(surface, nullptr, 0, staging.p, nullptr);
    if (FAILED(hr)) return d3dx_fail(fn, hr, "CopyRects into the staging image surface failed");
    hr = staging->LockRect(&lr, &rect, D3DLOCK_READONLY);
    if (FAILED(hr)) return d3dx_fail(fn, hr, "cannot lock the staging image surface");
    load_rgba8(lr.pBits, static_cast<size_t>(lr.Pitch), layout, w, h, out);
    return staging->UnlockRect();
}

HRESULT save_surface(const char *fn, LPCSTR file, D3DXIMAGE_FILEFORMAT dest_format, IDirect3DSurface8 *surface,
                     const RECT *src_rect)
{
    if (!file) return d3dx_fail(fn, D3DERR_INVALIDCALL, "pDestFile is NULL");
    if (!surface) return d3dx_fail(fn, D3DERR_INVALIDCALL, "pSrcSurface is NULL");
    if (dest_format != D3DXIFF_PNG && dest_format != D3DXIFF_BMP)
        return d3dx_fail(fn, D3DERR_INVALIDCALL,
                         std::string(file_format_name(dest_format)) +
                             " is not supported; use D3DXIFF_PNG or D3DXIFF_BMP");
    D3DSURFACE_DESC desc;
    HRESULT hr = surface->GetDesc(&desc);
    if (FAILED(hr)) return d3dx_fail(fn, hr, "GetDesc failed");
    PixelLayout layout;
    if (!pixel_layout_from_d3dformat(static_cast<uint32_t>(desc.Format), &layout))
        return d3dx_fail(fn, D3DERR_INVALIDCALL, format_name(desc.Format) + " surfaces cannot be saved");
    RECT rect = {0, 0, static_cast<LONG>(desc.Width), static_cast<LONG>(desc.Height)};
    if (src_rect) {
        if (src_rect->left < 0 || src_rect->top < 0 || src_rect->left >= src_rect->right ||
            src_rect->top >= src_rect->bottom || src_rect->right > static_cast<LONG>(desc.Width) ||
            src_rect->bottom > static_cast<LONG>(desc.Height))
            return d3dx_fail(fn, D3DERR_INVALIDCALL, "pSrcRect is empty or outside the surface");
        rect = *src_rect;
    }
    ImageRgba8 image;
    try {
        hr = read_surface(fn, surface, desc, layout, rect, &image);
        if (FAILED(hr)) return hr;
        std::vector<uint8_t> bytes;
        const bool alpha = layout_has_alpha(layout);
        const ImageStatus st =
            dest_format == D3DXIFF_PNG ? encode_png(image, alpha, &bytes) : encode_bmp(image, alpha, &bytes);
        if (!st.ok()) return d3dx_fail(fn, E_FAIL, st.message);
        const ImageStatus wr = write_file_atomic(file, bytes.data(), bytes.size());
        if (!wr.ok()) return d3dx_fail(fn, wr.code == ImageStatus::BadTarget ? D3DERR_INVALIDCALL : E_FAIL, wr.message);
    } catch (const std::bad_alloc &) {
        return d3dx_fail(fn, E_OUTOFMEMORY, "out of memory");
    }
    return D3D_OK;
}

void fill_info(const ImageFileInfo &fi, D3DXIMAGE_INFO *info)
{
    info->Width = fi.width;
    info->Height = fi.height;
    info->Depth = 1;
    info->MipLevels = 1;
    info->Format = fi.has_alpha ? D3DFMT_A8R8G8B8 : D3DFMT_X8R8G8B8; // what the file decodes to here
    info->ResourceType = D3DRTYPE_TEXTURE;
    info->ImageFileFormat = fi.kind == ImageFileKind::Png ? D3DXIFF_PNG : D3DXIFF_BMP;
}

HRESULT not_wide(const char *fn)
{
    return d3dx_fail(fn, E_NOTIMPL, "wide-character file names are not supported; use the A function");
}

} // namespace
} // namespace d3dx_compat

using namespace d3dx_compat;

HRESULT WINAPI D3DXGetImageInfoFromFileA(LPCSTR pSrcFile, D3DXIMAGE_INFO *pSrcInfo)
{
    const char *fn = "D3DXGetImageInfoFromFileA";
    if (!pSrcFile) return d3dx_fail(fn, D3DERR_INVALIDCALL, "pSrcFile is NULL");
    if (!pSrcInfo) return d3dx_fail(fn, D3DERR_INVALIDCALL, "pSrcInfo is NULL");
    try {
        std::vector<uint8_t> bytes;
        ImageStatus st = read_file_bytes(pSrcFile, &bytes);
        if (!st.ok()) return d3dx_fail(fn, D3DXERR_INVALIDDATA, st.message);
        ImageFileInfo fi;
        st = probe_image(bytes.data(), bytes.size(), &fi);
        if (!st.ok()) return d3dx_fail(fn, D3DXERR_INVALIDDATA, std::string("'") + pSrcFile + "': " + st.message);
        fill_info(fi, pSrcInfo);
    } catch (const std::bad_alloc &) {
        return d3dx_fail(fn, E_OUTOFMEMORY, "out of memory");
    }
    return D3D_OK;
}

HRESULT WINAPI D3DXGetImageInfoFromFileW(LPCWSTR, D3DXIMAGE_INFO *) { return not_wide("D3DXGetImageInfoFromFileW"); }

HRESULT WINAPI D3DXCreateTextureFromFileExA(LPDIRECT3DDEVICE8 pDevice, LPCSTR pSrcFile, UINT Width, UINT Height,
                                            UINT MipLevels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, DWORD Filter,
                                            DWORD MipFilter, D3DCOLOR ColorKey, D3DXIMAGE_INFO *pSrcInfo,
                                            PALETTEENTRY *pPalette, LPDIRECT3DTEXTURE8 *ppTexture)
{
    (void)pPalette; // no palettized formats: nothing to return
    const char *fn = "D3DXCreateTextureFromFileExA";
    if (!pDevice) return d3dx_fail(fn, D3DERR_INVALIDCALL, "pDevice is NULL");
    if (!pSrcFile) return d3dx_fail(fn, D3DERR_INVALIDCALL, "pSrcFile is NULL");
    if (!ppTexture) return d3dx_fail(fn, D3DERR_INVALIDCALL, "ppTexture is NULL");
    ResampleFilter filter, mip_filter;
    // D3DX8: D3DX_DEFAULT is TRIANGLE | DITHER for Filter and BOX | DITHER for MipFilter.
    if (!parse_filter(Filter, D3DX_FILTER_TRIANGLE | D3DX_FILTER_DITHER, &filter))
        return d3dx_fail(fn, D3DERR_INVALIDCALL, "invalid Filter " + hex(Filter));
    if (!parse_filter(MipFilter, D3DX_FILTER_BOX | D3DX_FILTER_DITHER, &mip_filter))
        return d3dx_fail(fn, D3DERR_INVALIDCALL, "invalid MipFilter " + hex(MipFilter));

    try {
        ImageRgba8 src;
        ImageFileInfo fi;
        const ImageStatus st = decode_image_file(pSrcFile, &src, &fi);
        if (!st.ok()) return d3dx_fail(fn, D3DXERR_INVALIDDATA, st.message);

        // Texture description: D3DX_DEFAULT or 0 means "from the file".
        UINT w = (Width == 0 || Width == D3DX_DEFAULT) ? src.width : Width;
        UINT h = (Height == 0 || Height == D3DX_DEFAULT) ? src.height : Height;
        fit_to_caps(pDevice, &w, &h, MipLevels);
        const UINT full = full_chain_levels(w, h);
        const UINT levels = (MipLevels == 0 || MipLevels == D3DX_DEFAULT) ? full : std::min(MipLevels, full);
        D3DFORMAT format = Format;
        if (format == D3DFMT_UNKNOWN || static_cast<UINT>(format) == D3DX_DEFAULT)
            // D3DX: a colour key needs somewhere to put the transparency.
            format = (fi.has_alpha || ColorKey != 0) ? D3DFMT_A8R8G8B8 : D3DFMT_X8R8G8B8;
        PixelLayout layout;
        if (!pixel_layout_from_d3dformat(static_cast<uint32_t>(format), &layout))
            return d3dx_fail(fn, D3DERR_INVALIDCALL,
                             format_name(format) + " is not supported (A8R8G8B8, X8R8G8B8, R5G6B5, A1R5G5B5 are)");

        apply_color_key(&src, ColorKey);

        ComRef<IDirect3DTexture8> tex;
        HRESULT hr = pDevice->CreateTexture(w, h, levels, Usage, format, Pool, tex.out());
        if (FAILED(hr)) return d3dx_fail(fn, hr, "CreateTexture failed");

        // Memory: the decoded image is the only full-size RGBA8 copy. Level 0 takes
        // it over when no resize is needed (filters other than NONE return the
        // source unchanged then; NONE copies all of it), each next level is made
        // before the current one is uploaded, and upload_surface frees the current
        // image once it is converted into the locked surface.
        const DWORD count = tex->GetLevelCount();
        std::vector<D3DSURFACE_DESC> descs(count);
        for (DWORD level = 0; level < count; ++level) {
            hr = tex->GetLevelDesc(level, &descs[level]);
            if (FAILED(hr)) return d3dx_fail(fn, hr, "GetLevelDesc failed");
        }
        ImageRgba8 level_image;
        if (count > 0) {
            if (descs[0].Width == src.width && descs[0].Height == src.height)
                level_image = std::move(src);
            else
                level_image = resample(src, descs[0].Width, descs[0].Height, filter);
            src = ImageRgba8();
        }
        for (DWORD level = 0; level < count; ++level) {
            const D3DSURFACE_DESC &desc = descs[level];
            ImageRgba8 next;
            if (level + 1 < count)
                next = resample(level_image, descs[level + 1].Width, descs[level + 1].Height, mip_filter);
            ComRef<IDirect3DSurface8> surface;
            hr = tex->GetSurfaceLevel(level, surface.out());
            if (FAILED(hr)) return d3dx_fail(fn, hr, "GetSurfaceLevel failed");
            hr = upload_surface(fn, pDevice, surface.p, desc, layout, &level_image);
            if (FAILED(hr)) return hr;
            level_image = std::move(next);
        }
        if (pSrcInfo) fill_info(fi, pSrcInfo);
        *ppTexture = tex.detach();
    } catch (const std::bad_alloc &) {
        return d3dx_fail(fn, E_OUTOFMEMORY, "out of memory");
    }
    return D3D_OK;
}

HRESULT WINAPI D3DXCreateTextureFromFileExW(LPDIRECT3DDEVICE8, LPCWSTR, UINT, UINT, UINT, DWORD, D3DFORMAT, D3DPOOL,
                                            DWORD, DWORD, D3DCOLOR, D3DXIMAGE_INFO *, PALETTEENTRY *,
                                            LPDIRECT3DTEXTURE8 *)
{
    return not_wide("D3DXCreateTextureFromFileExW");
}

HRESULT WINAPI D3DXCreateTextureFromFileA(LPDIRECT3DDEVICE8 pDevice, LPCSTR pSrcFile, LPDIRECT3DTEXTURE8 *ppTexture)
{
    return D3DXCreateTextureFromFileExA(pDevice, pSrcFile, D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, 0, D3DFMT_UNKNOWN,
                                        D3DPOOL_MANAGED, D3DX_DEFAULT, D3DX_DEFAULT, 0, nullptr, nullptr, ppTexture);
}

HRESULT WINAPI D3DXCreateTextureFromFileW(LPDIRECT3DDEVICE8, LPCWSTR, LPDIRECT3DTEXTURE8 *)
{
    return not_wide("D3DXCreateTextureFromFileW");
}

HRESULT WINAPI D3DXSaveSurfaceToFileA(LPCSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat, LPDIRECT3DSURFACE8 pSrcSurface,
                                      CONST PALETTEENTRY *pSrcPalette, CONST RECT *pSrcRect)
{
    (void)pSrcPalette; // ignored, never read: no supported format is palettized (see the top of the file)
    return save_surface("D3DXSaveSurfaceToFileA", pDestFile, DestFormat, pSrcSurface, pSrcRect);
}

HRESULT WINAPI D3DXSaveSurfaceToFileW(LPCWSTR, D3DXIMAGE_FILEFORMAT, LPDIRECT3DSURFACE8, CONST PALETTEENTRY *,
                                      CONST RECT *)
{
    return not_wide("D3DXSaveSurfaceToFileW");
}

HRESULT WINAPI D3DXSaveTextureToFileA(LPCSTR pDestFile, D3DXIMAGE_FILEFORMAT DestFormat,
                                      LPDIRECT3DBASETEXTURE8 pSrcTexture, CONST PALETTEENTRY *pSrcPalette)
{
    (void)pSrcPalette; // ignored, never read: no supported format is palettized
    const char *fn = "D3DXSaveTextureToFileA";
    if (!pSrcTexture) return d3dx_fail(fn, D3DERR_INVALIDCALL, "pSrcTexture is NULL");
    if (pSrcTexture->GetType() != D3DRTYPE_TEXTURE)
        return d3dx_fail(fn, D3DERR_INVALIDCALL, "only 2D textures are saved (no cube or volume textures)");
    ComRef<IDirect3DTexture8> tex;
    HRESULT hr = pSrcTexture->QueryInterface(IID_IDirect3DTexture8, reinterpret_cast<void **>(tex.out()));
    if (FAILED(hr)) return d3dx_fail(fn, D3DERR_INVALIDCALL, "pSrcTexture is not an IDirect3DTexture8");
    ComRef<IDirect3DSurface8> level0; // D3DX8 saves the top level only
    hr = tex->GetSurfaceLevel(0, level0.out());
    if (FAILED(hr)) return d3dx_fail(fn, hr, "GetSurfaceLevel(0) failed");
    return save_surface(fn, pDestFile, DestFormat, level0.p, nullptr);
}

HRESULT WINAPI D3DXSaveTextureToFileW(LPCWSTR, D3DXIMAGE_FILEFORMAT, LPDIRECT3DBASETEXTURE8, CONST PALETTEENTRY *)
{
    return not_wide("D3DXSaveTextureToFileW");
}
