// image_convert.h - internal: pixel-format conversion, colour key and resampling
// for D3DX texture files. Works on top-down RGBA8 images (byte order R,G,B,A).
//
// DOES NOT: touch Direct3D or GL objects, dither, or handle palettized,
// compressed or floating-point formats. Only the four D3D8 texture formats
// the mirror port uses are convertible; everything else is rejected by the caller.
#ifndef D3DX_COMPAT_SRC_D3DX_IMAGE_CONVERT_H
#define D3DX_COMPAT_SRC_D3DX_IMAGE_CONVERT_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace d3dx_compat {

// A decoded image: row 0 is the top row, 4 bytes per pixel R,G,B,A, no padding.
struct ImageRgba8 {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> pixels; // width * height * 4 bytes

    uint8_t *row(uint32_t y) { return pixels.data() + static_cast<size_t>(y) * width * 4u; }
    const uint8_t *row(uint32_t y) const { return pixels.data() + static_cast<size_t>(y) * width * 4u; }
};

// The D3D8 formats a texture file can be converted to or from. The values are
// the D3DFORMAT values, so a D3DFORMAT converts with a cast (checked by
// pixel_layout_from_d3dformat()).
enum class PixelLayout : uint32_t {
    A8R8G8B8 = 21,
    X8R8G8B8 = 22,
    R5G6B5 = 23,
    A1R5G5B5 = 25,
};

// The layout for a D3DFORMAT value, or false if we cannot convert it.
bool pixel_layout_from_d3dformat(uint32_t d3dformat, PixelLayout *out);
uint32_t bytes_per_pixel(PixelLayout layout);
bool layout_has_alpha(PixelLayout layout);

// One pixel. D3D formats are little-endian packed ARGB words: A8R8G8B8 is the
// bytes B,G,R,A in memory. Channel reduction rounds to nearest
// ((v * max + 127) / 255); expansion replicates the high bits ((v << 3) | (v >> 2)
// for 5 bits), so 0 and 255 survive a round trip exactly.
// X8R8G8B8 writes 0xFF into X; R5G6B5 and X8R8G8B8 read back alpha 255;
// A1R5G5B5 stores alpha >= 128 as 1 and reads 1 as 255.
uint32_t pack_pixel(const uint8_t rgba[4], PixelLayout layout);
void unpack_pixel(uint32_t packed, PixelLayout layout, uint8_t rgba[4]);

// Whole images. dst/src point at row 0 of locked memory with the given pitch
// (bytes between rows, as IDirect3DSurface8::LockRect reports).
void store_rgba8(const ImageRgba8 &src, PixelLayout layout, void *dst, size_t dst_pitch);
// Rows [first_row, first_row + rows) of `src` only; dst points at the first of them.
void store_rgba8_rows(const ImageRgba8 &src, uint32_t first_row, uint32_t rows, PixelLayout layout, void *dst,
                      size_t dst_pitch);
void load_rgba8(const void *src, size_t src_pitch, PixelLayout layout, uint32_t width, uint32_t height,
                ImageRgba8 *dst);

// D3DX8: every pixel whose ARGB value equals the key becomes transparent black
// 0x00000000 (alpha is compared too; a key of 0 means "no colour key").
void apply_color_key(ImageRgba8 *image, uint32_t argb_key);

// Resampling filters (the low byte of a D3DX_FILTER value).
enum class ResampleFilter {
    None,   // copy the overlapping top-left part; the rest is transparent black
    Point,  // nearest: source texel floor(x * src_w / dst_w), as Wine's D3DX does
    Linear, // bilinear between texel centres, edges clamped
    Box,    // area average of the source texels a destination texel covers
};

// Resize src to width x height (both >= 1) with the filter.
ImageRgba8 resample(const ImageRgba8 &src, uint32_t width, uint32_t height, ResampleFilter filter);

// The next mip level: max(1, w / 2) x max(1, h / 2). With Box, each texel is the
// average of the 2x2 (or 2x1 / 1x2) block it covers, rounded half up:
// (a + b + c + d + 2) / 4.
ImageRgba8 next_mip_level(const ImageRgba8 &src, ResampleFilter filter);

} // namespace d3dx_compat

#endif
