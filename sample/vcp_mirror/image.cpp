#include "image.h"

#include <algorithm>
#include <cstdlib>

namespace vcp {

namespace {
bool in_mask(const Image &mask, size_t i) { return mask.argb.empty() || (mask.argb[i] & 0x00FFFFFF) != 0; }
} // namespace

size_t mask_pixels(const Image &mask)
{
    size_t n = 0;
    for (size_t i = 0; i < mask.argb.size(); ++i) n += in_mask(mask, i) ? 1 : 0;
    return n;
}

ImageDifference compare_images(const Image &a, const Image &b, const Image &mask)
{
    ImageDifference d;
    if (a.width != b.width || a.height != b.height || a.argb.size() != b.argb.size()) {
        d.within16 = 0;
        d.mae = 255;
        d.max_difference = 255;
        return d;
    }
    if (!mask.argb.empty() && mask.argb.size() != a.argb.size()) return compare_images(a, b, Image{});
    double sum = 0;
    size_t ok = 0;
    for (size_t i = 0; i < a.argb.size(); ++i) {
        if (!in_mask(mask, i)) continue;
        const int dr = std::abs(red(a.argb[i]) - red(b.argb[i]));
        const int dg = std::abs(green(a.argb[i]) - green(b.argb[i]));
        const int db = std::abs(blue(a.argb[i]) - blue(b.argb[i]));
        const int m = std::max(dr, std::max(dg, db));
        sum += dr + dg + db;
        ok += m <= 16 ? 1 : 0;
        d.max_difference = std::max(d.max_difference, m);
        ++d.pixels;
    }
    if (d.pixels) {
        d.mae = sum / (3.0 * double(d.pixels));
        d.within16 = double(ok) / double(d.pixels);
    }
    return d;
}

ImageDifference compare_images_neighbourhood(const Image &a, const Image &b, const Image &mask, int radius)
{
    ImageDifference d;
    if (a.width != b.width || a.height != b.height || a.argb.size() != b.argb.size() ||
        (!mask.argb.empty() && mask.argb.size() != a.argb.size())) {
        d.within16 = 0;
        d.mae = 255;
        d.max_difference = 255;
        return d;
    }
    double sum = 0;
    size_t ok = 0;
    const int w = int(a.width), h = int(a.height);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * w + x;
            if (!in_mask(mask, i)) continue;
            int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
            for (int dy = -radius; dy <= radius; ++dy)
                for (int dx = -radius; dx <= radius; ++dx) {
                    const int xx = std::min(w - 1, std::max(0, x + dx)), yy = std::min(h - 1, std::max(0, y + dy));
                    const uint32_t c = b.argb[size_t(yy) * w + xx];
                    const int ch[3] = {red(c), green(c), blue(c)};
                    for (int k = 0; k < 3; ++k) {
                        lo[k] = std::min(lo[k], ch[k]);
                        hi[k] = std::max(hi[k], ch[k]);
                    }
                }
            const uint32_t c = a.argb[i];
            const int ch[3] = {red(c), green(c), blue(c)};
            int m = 0;
            for (int k = 0; k < 3; ++k) {
                const int e = ch[k] < lo[k] ? lo[k] - ch[k] : ch[k] > hi[k] ? ch[k] - hi[k] : 0;
                sum += e;
                m = std::max(m, e);
            }
            ok += m <= 16 ? 1 : 0;
            d.max_difference = std::max(d.max_difference, m);
            ++d.pixels;
        }
    if (d.pixels) {
        d.mae = sum / (3.0 * double(d.pixels));
        d.within16 = double(ok) / double(d.pixels);
    }
    return d;
}

Image side_by_side(const Image &vcp, const Image &reference, int gain)
{
    const uint32_t gap = 2, w = vcp.width, h = vcp.height;
    Image out;
    out.width = 3 * w + 2 * gap;
    out.height = h;
    out.argb.assign(size_t(out.width) * h, 0xFF202020u);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const uint32_t a = vcp.at(x, y);
            const uint32_t b = (reference.width == w && reference.height == h) ? reference.at(x, y) : 0xFF000000u;
            auto amp = [gain](int p, int q) { return uint32_t(std::min(255, std::abs(p - q) * gain)); };
            const uint32_t diff = 0xFF000000u | amp(red(a), red(b)) << 16 | amp(green(a), green(b)) << 8 |
                                  amp(blue(a), blue(b));
            out.argb[size_t(y) * out.width + x] = a;
            out.argb[size_t(y) * out.width + w + gap + x] = b;
            out.argb[size_t(y) * out.width + 2 * (w + gap) + x] = diff;
        }
    return out;
}

} // namespace vcp
