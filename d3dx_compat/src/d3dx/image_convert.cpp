// image_convert.cpp - see image_convert.h.
#include "image_convert.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace d3dx_compat {

bool pixel_layout_from_d3dformat(uint32_t d3dformat, PixelLayout *out)
{
    switch (d3dformat) {
    case 21: *out = PixelLayout::A8R8G8B8; return true;
    case 22: *out = PixelLayout::X8R8G8B8; return true;
    case 23: *out = PixelLayout::R5G6B5; return true;
    case 25: *out = PixelLayout::A1R5G5B5; return true;
    default: return false;
    }
}

uint32_t bytes_per_pixel(PixelLayout layout)
{
    return (layout == PixelLayout::A8R8G8B8 || layout == PixelLayout::X8R8G8B8) ? 4u : 2u;
}

bool layout_has_alpha(PixelLayout layout) { return layout == PixelLayout::A8R8G8B8 || layout == PixelLayout::A1R5G5B5; }

namespace {

// Round-to-nearest reduction of an 8-bit channel to `max` (31, 63 or 1).
inline uint32_t reduce(uint32_t v, uint32_t max) { return (v * max + 127u) / 255u; }
inline uint8_t expand5(uint32_t v) { return static_cast<uint8_t>((v << 3) | (v >> 2)); }
inline uint8_t expand6(uint32_t v) { return static_cast<uint8_t>((v << 2) | (v >> 4)); }

} // namespace

uint32_t pack_pixel(const uint8_t rgba[4], PixelLayout layout)
{
    const uint32_t r = rgba[0], g = rgba[1], b = rgba[2], a = rgba[3];
    switch (layout) {
    case PixelLayout::A8R8G8B8: return (a << 24) | (r << 16) | (g << 8) | b;
    case PixelLayout::X8R8G8B8: return 0xFF000000u | (r << 16) | (g << 8) | b;
    case PixelLayout::R5G6B5: return (reduce(r, 31) << 11) | (reduce(g, 63) << 5) | reduce(b, 31);
    case PixelLayout::A1R5G5B5:
        return (reduce(a, 1) << 15) | (reduce(r, 31) << 10) | (reduce(g, 31) << 5) | reduce(b, 31);
    }
    return 0;
}

void unpack_pixel(uint32_t p, PixelLayout layout, uint8_t rgba[4])
{
    switch (layout) {
    case PixelLayout::A8R8G8B8:
    case PixelLayout::X8R8G8B8:
        rgba[0] = static_cast<uint8_t>(p >> 16);
        rgba[1] = static_cast<uint8_t>(p >> 8);
        rgba[2] = static_cast<uint8_t>(p);
        rgba[3] = layout == PixelLayout::A8R8G8B8 ? static_cast<uint8_t>(p >> 24) : 255;
        return;
    case PixelLayout::R5G6B5:
        rgba[0] = expand5((p >> 11) & 31u);
        rgba[1] = expand6((p >> 5) & 63u);
        rgba[2] = expand5(p & 31u);
        rgba[3] = 255;
        return;
    case PixelLayout::A1R5G5B5:
        rgba[0] = expand5((p >> 10) & 31u);
        rgba[1] = expand5((p >> 5) & 31u);
        rgba[2] = expand5(p & 31u);
        rgba[3] = (p & 0x8000u) ? 255 : 0;
        return;
    }
}

void store_rgba8(const ImageRgba8 &src, PixelLayout layout, void *dst, size_t dst_pitch)
{
    store_rgba8_rows(src, 0, src.height, layout, dst, dst_pitch);
}

void store_rgba8_rows(const ImageRgba8 &src, uint32_t first_row, uint32_t rows, PixelLayout layout, void *dst,
                      size_t dst_pitch)
{
    const uint32_t bpp = bytes_per_pixel(layout);
    for (uint32_t y = 0; y < rows; ++y) {
        const uint8_t *s = src.row(first_row + y);
        uint8_t *d = static_cast<uint8_t *>(dst) + y * dst_pitch;
        for (uint32_t x = 0; x < src.width; ++x, s += 4, d += bpp) {
            const uint32_t p = pack_pixel(s, layout);
            // Little-endian words regardless of the host.
            for (uint32_t i = 0; i < bpp; ++i) d[i] = static_cast<uint8_t>(p >> (8 * i));
        }
    }
}

void load_rgba8(const void *src, size_t src_pitch, PixelLayout layout, uint32_t width, uint32_t height, ImageRgba8 *dst)
{
    const uint32_t bpp = bytes_per_pixel(layout);
    dst->width = width;
    dst->height = height;
    dst->pixels.assign(static_cast<size_t>(width) * height * 4u, 0);
    for (uint32_t y = 0; y < height; ++y) {
        const uint8_t *s = static_cast<const uint8_t *>(src) + y * src_pitch;
        uint8_t *d = dst->row(y);
        for (uint32_t x = 0; x < width; ++x, s += bpp, d += 4) {
            uint32_t p = 0;
            for (uint32_t i = 0; i < bpp; ++i) p |= static_cast<uint32_t>(s[i]) << (8 * i);
            unpack_pixel(p, layout, d);
        }
    }
}

void apply_color_key(ImageRgba8 *image, uint32_t argb_key)
{
    if (argb_key == 0) return;
    const uint8_t key[4] = {static_cast<uint8_t>(argb_key >> 16), static_cast<uint8_t>(argb_key >> 8),
                            static_cast<uint8_t>(argb_key), static_cast<uint8_t>(argb_key >> 24)};
    uint8_t *p = image->pixels.data();
    for (size_t i = 0, n = image->pixels.size() / 4; i < n; ++i, p += 4)
        if (std::memcmp(p, key, 4) == 0) std::memset(p, 0, 4);
}

namespace {

// Overlap of destination texel d with the source texels along one axis, in
// units of 1/dst_n source texels: destination d covers [d*src_n, (d+1)*src_n)
// and source s covers [s*dst_n, (s+1)*dst_n).
struct Span {
    uint32_t first = 0;
    std::vector<uint32_t> weights;
};

std::vector<Span> box_spans(uint32_t src_n, uint32_t dst_n)
{
    std::vector<Span> spans(dst_n);
    for (uint32_t d = 0; d < dst_n; ++d) {
        const uint64_t lo = static_cast<uint64_t>(d) * src_n, hi = lo + src_n;
        Span &sp = spans[d];
        sp.first = static_cast<uint32_t>(lo / dst_n);
        for (uint64_t s = sp.first; s * dst_n < hi && s < src_n; ++s) {
            const uint64_t s_lo = s * dst_n, s_hi = s_lo + dst_n;
            sp.weights.push_back(static_cast<uint32_t>(std::min(hi, s_hi) - std::max(lo, s_lo)));
        }
    }
    return spans;
}

void resample_box(const ImageRgba8 &src, ImageRgba8 *dst)
{
    const std::vector<Span> xs = box_spans(src.width, dst->width), ys = box_spans(src.height, dst->height);
    // The weights of one destination texel sum to src_w * src_h.
    const uint64_t total = static_cast<uint64_t>(src.width) * src.height;
    for (uint32_t y = 0; y < dst->height; ++y) {
        uint8_t *d = dst->row(y);
        for (uint32_t x = 0; x < dst->width; ++x, d += 4) {
            uint64_t sum[4] = {0, 0, 0, 0};
            for (size_t j = 0; j < ys[y].weights.size(); ++j) {
                const uint8_t *s = src.row(ys[y].first + static_cast<uint32_t>(j)) + xs[x].first * 4u;
                for (size_t i = 0; i < xs[x].weights.size(); ++i, s += 4) {
                    const uint64_t w = static_cast<uint64_t>(ys[y].weights[j]) * xs[x].weights[i];
                    for (int c = 0; c < 4; ++c) sum[c] += w * s[c];
                }
            }
            for (int c = 0; c < 4; ++c) d[c] = static_cast<uint8_t>((sum[c] + total / 2) / total);
        }
    }
}

void resample_point(const ImageRgba8 &src, ImageRgba8 *dst)
{
    for (uint32_t y = 0; y < dst->height; ++y) {
        const uint32_t sy = static_cast<uint32_t>(static_cast<uint64_t>(y) * src.height / dst->height);
        uint8_t *d = dst->row(y);
        for (uint32_t x = 0; x < dst->width; ++x, d += 4) {
            const uint32_t sx = static_cast<uint32_t>(static_cast<uint64_t>(x) * src.width / dst->width);
            std::memcpy(d, src.row(sy) + sx * 4u, 4);
        }
    }
}

void resample_linear(const ImageRgba8 &src, ImageRgba8 *dst)
{
    auto coord = [](uint32_t d, uint32_t src_n, uint32_t dst_n, uint32_t *i0, uint32_t *i1, double *f) {
        double s = (d + 0.5) * src_n / dst_n - 0.5;
        s = std::max(0.0, std::min(s, static_cast<double>(src_n - 1)));
        *i0 = static_cast<uint32_t>(s);
        *i1 = std::min(*i0 + 1, src_n - 1);
        *f = s - *i0;
    };
    for (uint32_t y = 0; y < dst->height; ++y) {
        uint32_t y0, y1;
        double fy;
        coord(y, src.height, dst->height, &y0, &y1, &fy);
        uint8_t *d = dst->row(y);
        for (uint32_t x = 0; x < dst->width; ++x, d += 4) {
            uint32_t x0, x1;
            double fx;
            coord(x, src.width, dst->width, &x0, &x1, &fx);
            const uint8_t *a = src.row(y0) + x0 * 4u, *b = src.row(y0) + x1 * 4u;
            const uint8_t *c = src.row(y1) + x0 * 4u, *e = src.row(y1) + x1 * 4u;
            for (int k = 0; k < 4; ++k) {
                const double top = a[k] + (b[k] - a[k]) * fx, bottom = c[k] + (e[k] - c[k]) * fx;
                d[k] = static_cast<uint8_t>(std::floor(top + (bottom - top) * fy + 0.5));
            }
        }
    }
}

void resample_none(const ImageRgba8 &src, ImageRgba8 *dst)
{
    const uint32_t w = std::min(src.width, dst->width), h = std::min(src.height, dst->height);
    for (uint32_t y = 0; y < h; ++y) std::memcpy(dst->row(y), src.row(y), static_cast<size_t>(w) * 4u);
}

} // namespace

ImageRgba8 resample(const ImageRgba8 &src, uint32_t width, uint32_t height, ResampleFilter filter)
{
    ImageRgba8 dst;
    dst.width = width;
    dst.height = height;
    dst.pixels.assign(static_cast<size_t>(width) * height * 4u, 0);
    if (width == src.width && height == src.height && filter != ResampleFilter::None) {
        dst.pixels = src.pixels;
        return dst;
    }
    switch (filter) {
    case ResampleFilter::None: resample_none(src, &dst); break;
    case ResampleFilter::Point: resample_point(src, &dst); break;
    case ResampleFilter::Linear: resample_linear(src, &dst); break;
    case ResampleFilter::Box: resample_box(src, &dst); break;
    }
    return dst;
}

ImageRgba8 next_mip_level(const ImageRgba8 &src, ResampleFilter filter)
{
    return resample(src, std::max(1u, src.width / 2), std::max(1u, src.height / 2), filter);
}

} // namespace d3dx_compat
