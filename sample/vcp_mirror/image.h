// image.h - plain RGB images read back from the device, and the comparisons
// the --compare picture and the verification tests use. No GL, no device.
#ifndef VCP_MIRROR_IMAGE_H
#define VCP_MIRROR_IMAGE_H

#include <cstdint>
#include <string>
#include <vector>

namespace vcp {

struct Image {
    uint32_t width = 0, height = 0;
    std::vector<uint32_t> argb; // 0xAARRGGBB, row 0 = top
    uint32_t at(uint32_t x, uint32_t y) const { return argb[size_t(y) * width + x]; }
};
inline int red(uint32_t c) { return int((c >> 16) & 255); }
inline int green(uint32_t c) { return int((c >> 8) & 255); }
inline int blue(uint32_t c) { return int(c & 255); }

// Per-pixel difference over a mask's white pixels (mask empty = all pixels).
struct ImageDifference {
    size_t pixels = 0;          // pixels compared
    double mae = 0;             // mean absolute error over pixels and r,g,b, in 1/255 units
    double within16 = 1;        // fraction of pixels whose max channel difference <= 16
    int max_difference = 0;     // largest channel difference
};
ImageDifference compare_images(const Image &a, const Image &b, const Image &mask);
// The same with a sub-pixel tolerance: a's channel is compared with the range
// [min, max] of b's channel over b's (2 radius + 1)^2 neighbourhood (0 inside
// it). Resampling an image (the VCP texture seen through a homography) moves
// edges by a fraction of a pixel; this metric forgives that and nothing more.
ImageDifference compare_images_neighbourhood(const Image &a, const Image &b, const Image &mask, int radius = 1);
size_t mask_pixels(const Image &mask);

// vcp | reference | |vcp - reference| x gain, side by side (a 2 px dark gap).
Image side_by_side(const Image &vcp, const Image &reference, int gain = 8);

} // namespace vcp

#endif // VCP_MIRROR_IMAGE_H
