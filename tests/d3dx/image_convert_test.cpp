// Unit tests for image_convert: D3D8 pixel layouts, colour key, resampling.
// Each numeric test names, in a comment, a plausible bug (mutation) it catches.
#include "image_convert.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

namespace d3dx_compat {
namespace {

ImageRgba8 make_image(uint32_t w, uint32_t h, std::initializer_list<uint8_t> rgba)
{
    ImageRgba8 img;
    img.width = w;
    img.height = h;
    img.pixels.assign(rgba.begin(), rgba.end());
    EXPECT_EQ(img.pixels.size(), static_cast<size_t>(w) * h * 4u);
    return img;
}

ImageRgba8 grey_image(uint32_t w, uint32_t h, std::initializer_list<uint8_t> values)
{
    ImageRgba8 img;
    img.width = w;
    img.height = h;
    for (uint8_t v : values) img.pixels.insert(img.pixels.end(), {v, v, v, 255});
    EXPECT_EQ(img.pixels.size(), static_cast<size_t>(w) * h * 4u);
    return img;
}

uint8_t red_at(const ImageRgba8 &img, uint32_t x, uint32_t y) { return img.row(y)[x * 4]; }

TEST(ImageConvert, LayoutsFromD3dFormat)
{
    PixelLayout l;
    EXPECT_TRUE(pixel_layout_from_d3dformat(21, &l));
    EXPECT_EQ(l, PixelLayout::A8R8G8B8);
    EXPECT_TRUE(pixel_layout_from_d3dformat(22, &l));
    EXPECT_EQ(l, PixelLayout::X8R8G8B8);
    EXPECT_TRUE(pixel_layout_from_d3dformat(23, &l));
    EXPECT_EQ(l, PixelLayout::R5G6B5);
    EXPECT_TRUE(pixel_layout_from_d3dformat(25, &l));
    EXPECT_EQ(l, PixelLayout::A1R5G5B5);
    EXPECT_FALSE(pixel_layout_from_d3dformat(20, &l));  // R8G8B8: not a texture format here
    EXPECT_FALSE(pixel_layout_from_d3dformat(24, &l));  // X1R5G5B5
    EXPECT_FALSE(pixel_layout_from_d3dformat(0, &l));
    EXPECT_EQ(bytes_per_pixel(PixelLayout::A8R8G8B8), 4u);
    EXPECT_EQ(bytes_per_pixel(PixelLayout::R5G6B5), 2u);
    EXPECT_TRUE(layout_has_alpha(PixelLayout::A1R5G5B5));
    EXPECT_FALSE(layout_has_alpha(PixelLayout::X8R8G8B8));
}

// Mutation caught: storing R,G,B,A byte order instead of D3D's B,G,R,A
// (little-endian ARGB), or a big-endian word store.
TEST(ImageConvert, A8R8G8B8IsBgraInMemory)
{
    const uint8_t rgba[4] = {0x12, 0x34, 0x56, 0x78};
    EXPECT_EQ(pack_pixel(rgba, PixelLayout::A8R8G8B8), 0x78123456u);
    ImageRgba8 img = make_image(1, 1, {0x12, 0x34, 0x56, 0x78});
    uint8_t mem[4] = {};
    store_rgba8(img, PixelLayout::A8R8G8B8, mem, 4);
    EXPECT_EQ(mem[0], 0x56);
    EXPECT_EQ(mem[1], 0x34);
    EXPECT_EQ(mem[2], 0x12);
    EXPECT_EQ(mem[3], 0x78);
    ImageRgba8 back;
    load_rgba8(mem, 4, PixelLayout::A8R8G8B8, 1, 1, &back);
    EXPECT_EQ(back.pixels, img.pixels);
}

// Mutation caught: copying alpha into X (X must be 0xFF) or reading X as alpha.
TEST(ImageConvert, X8R8G8B8WritesFfAndReadsOpaque)
{
    const uint8_t rgba[4] = {1, 2, 3, 0};
    EXPECT_EQ(pack_pixel(rgba, PixelLayout::X8R8G8B8), 0xFF010203u);
    uint8_t out[4];
    unpack_pixel(0x00A0B0C0u, PixelLayout::X8R8G8B8, out);
    EXPECT_EQ(out[0], 0xA0);
    EXPECT_EQ(out[1], 0xB0);
    EXPECT_EQ(out[2], 0xC0);
    EXPECT_EQ(out[3], 255);
}

// Mutation caught: truncating (v >> 3, v >> 2) instead of rounding
// (v * 31 + 127) / 255: 7 -> 1 (truncation 0), 3 -> 1 in 6 bits (truncation 0),
// 250 -> 30 (truncation 31); and a swapped R/B field.
TEST(ImageConvert, R5G6B5RoundsToNearest)
{
    const uint8_t a[4] = {7, 3, 7, 255};
    EXPECT_EQ(pack_pixel(a, PixelLayout::R5G6B5), 0x0821u);
    const uint8_t b[4] = {250, 0, 0, 255};
    EXPECT_EQ(pack_pixel(b, PixelLayout::R5G6B5), 30u << 11);
    const uint8_t c[4] = {255, 0, 0, 0};
    EXPECT_EQ(pack_pixel(c, PixelLayout::R5G6B5), 0xF800u);
    const uint8_t d[4] = {0, 255, 0, 0};
    EXPECT_EQ(pack_pixel(d, PixelLayout::R5G6B5), 0x07E0u);
    const uint8_t e[4] = {0, 0, 255, 0};
    EXPECT_EQ(pack_pixel(e, PixelLayout::R5G6B5), 0x001Fu);
    ImageRgba8 img = make_image(1, 1, {7, 3, 7, 255});
    uint8_t mem[2] = {};
    store_rgba8(img, PixelLayout::R5G6B5, mem, 2);
    EXPECT_EQ(mem[0], 0x21);  // little-endian 16-bit word
    EXPECT_EQ(mem[1], 0x08);
}

// Mutation caught: expanding with v << 3 only (31 -> 248 instead of 255,
// 1 -> 8 either way, so the 0xFFFF case is the one that fails).
TEST(ImageConvert, R5G6B5ExpandsByBitReplication)
{
    uint8_t out[4];
    unpack_pixel(0x0821u, PixelLayout::R5G6B5, out);
    EXPECT_EQ(out[0], 8);
    EXPECT_EQ(out[1], 4);
    EXPECT_EQ(out[2], 8);
    EXPECT_EQ(out[3], 255);
    unpack_pixel(0xFFFFu, PixelLayout::R5G6B5, out);
    EXPECT_EQ(out[0], 255);
    EXPECT_EQ(out[1], 255);
    EXPECT_EQ(out[2], 255);
    unpack_pixel(0x8410u, PixelLayout::R5G6B5, out);  // r=16, g=32, b=16
    EXPECT_EQ(out[0], 132);                            // (16 << 3) | (16 >> 2)
    EXPECT_EQ(out[1], 130);                            // (32 << 2) | (32 >> 4)
    EXPECT_EQ(out[2], 132);
}

// Mutation caught: alpha threshold off by one (127 must give 0, 128 give 1),
// using the 6-bit green of R5G6B5, or A read back as 1 instead of 255.
TEST(ImageConvert, A1R5G5B5)
{
    const uint8_t a[4] = {255, 255, 0, 128};
    EXPECT_EQ(pack_pixel(a, PixelLayout::A1R5G5B5), 0x8000u | 0x7C00u | 0x03E0u);
    const uint8_t b[4] = {0, 0, 255, 127};
    EXPECT_EQ(pack_pixel(b, PixelLayout::A1R5G5B5), 0x001Fu);
    uint8_t out[4];
    unpack_pixel(0x8000u | (1u << 10) | (31u << 5), PixelLayout::A1R5G5B5, out);
    EXPECT_EQ(out[0], 8);
    EXPECT_EQ(out[1], 255);
    EXPECT_EQ(out[2], 0);
    EXPECT_EQ(out[3], 255);
    unpack_pixel(0x7FFFu, PixelLayout::A1R5G5B5, out);
    EXPECT_EQ(out[3], 0);
}

// Property: for every 8-bit value, reduce-then-expand lands on the nearest
// representable 5- and 6-bit level. Mutation caught: any bias in the rounding.
TEST(ImageConvert, ReductionPicksNearestLevel)
{
    for (int v = 0; v < 256; ++v) {
        const uint8_t px[4] = {static_cast<uint8_t>(v), static_cast<uint8_t>(v), static_cast<uint8_t>(v), 255};
        uint8_t out[4];
        unpack_pixel(pack_pixel(px, PixelLayout::R5G6B5), PixelLayout::R5G6B5, out);
        // Nearest level in exact arithmetic: the code k minimising |k*255/31 - v|.
        int best5 = 0, best6 = 0;
        for (int k = 0; k < 32; ++k)
            if (std::abs(k * 255 - v * 31) < std::abs(best5 * 255 - v * 31)) best5 = k;
        for (int k = 0; k < 64; ++k)
            if (std::abs(k * 255 - v * 63) < std::abs(best6 * 255 - v * 63)) best6 = k;
        EXPECT_EQ(pack_pixel(px, PixelLayout::R5G6B5) >> 11, static_cast<uint32_t>(best5)) << "v=" << v;
        EXPECT_EQ((pack_pixel(px, PixelLayout::R5G6B5) >> 5) & 63u, static_cast<uint32_t>(best6)) << "v=" << v;
        EXPECT_LE(std::abs(out[0] - v), 4) << "v=" << v;
        EXPECT_LE(std::abs(out[1] - v), 2) << "v=" << v;
    }
}

// Mutation caught: ignoring the pitch (rows packed) or writing into the row padding.
TEST(ImageConvert, StoreAndLoadHonourPitch)
{
    ImageRgba8 img = make_image(2, 2, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
    uint8_t mem[2 * 12];
    std::fill(mem, mem + sizeof mem, 0xEE);
    store_rgba8(img, PixelLayout::A8R8G8B8, mem, 12);
    const uint8_t row1[4] = {11, 10, 9, 12};
    EXPECT_EQ(0, std::memcmp(mem + 12, row1, 4));
    for (int i = 8; i < 12; ++i) EXPECT_EQ(mem[i], 0xEE);
    for (int i = 20; i < 24; ++i) EXPECT_EQ(mem[i], 0xEE);
    ImageRgba8 back;
    load_rgba8(mem, 12, PixelLayout::A8R8G8B8, 2, 2, &back);
    EXPECT_EQ(back.pixels, img.pixels);
}

// D3DX8: a pixel equal to the ARGB key becomes 0x00000000; alpha takes part in
// the comparison. Mutation caught: comparing RGB only, keying to opaque black,
// or treating key 0 as "key black".
TEST(ImageConvert, ColorKey)
{
    ImageRgba8 img = make_image(3, 1, {255, 0, 255, 255, 255, 0, 255, 254, 0, 0, 0, 0});
    apply_color_key(&img, 0xFFFF00FFu);
    const ImageRgba8 want = make_image(3, 1, {0, 0, 0, 0, 255, 0, 255, 254, 0, 0, 0, 0});
    EXPECT_EQ(img.pixels, want.pixels);

    ImageRgba8 black = make_image(1, 1, {0, 0, 0, 255});
    apply_color_key(&black, 0);
    EXPECT_EQ(black.pixels[3], 255);
    apply_color_key(&black, 0xFF000000u);
    EXPECT_EQ(black.pixels[3], 0);
}

// 2x2 box average rounded half up. Hand values: (10+20+30+41+2)/4 = 25,
// (1+2+2+2+2)/4 = 2. Mutation caught: dropping the +2 (gives 1), averaging
// only a row or a column, or picking one texel.
TEST(ImageConvert, BoxMipLevel)
{
    const ImageRgba8 src = grey_image(4, 2, {10, 20, 1, 2, 30, 41, 2, 2});
    const ImageRgba8 mip = next_mip_level(src, ResampleFilter::Box);
    ASSERT_EQ(mip.width, 2u);
    ASSERT_EQ(mip.height, 1u);
    EXPECT_EQ(red_at(mip, 0, 0), 25);
    EXPECT_EQ(red_at(mip, 1, 0), 2);
    EXPECT_EQ(mip.row(0)[3], 255);  // alpha averaged too (all 255)

    // A 1-wide level halves only the other axis: (0 + 1 + 1) / 2 = 1, (7 + 9 + 1) / 2 = 8.
    const ImageRgba8 col = grey_image(1, 4, {0, 1, 7, 9});
    const ImageRgba8 half = next_mip_level(col, ResampleFilter::Box);
    ASSERT_EQ(half.width, 1u);
    ASSERT_EQ(half.height, 2u);
    EXPECT_EQ(red_at(half, 0, 0), 1);
    EXPECT_EQ(red_at(half, 0, 1), 8);
}

// A whole chain: 8x2 -> 4x1 -> 2x1 -> 1x1; the last level is the mean.
// Mutation caught: a level size of w/2 without the max(1, ...) clamp.
TEST(ImageConvert, MipChainSizes)
{
    ImageRgba8 level = grey_image(8, 2, {0, 0, 0, 0, 0, 0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255});
    const uint32_t want[][2] = {{4, 1}, {2, 1}, {1, 1}, {1, 1}};
    for (const auto &w : want) {
        level = next_mip_level(level, ResampleFilter::Box);
        EXPECT_EQ(level.width, w[0]);
        EXPECT_EQ(level.height, w[1]);
    }
    EXPECT_EQ(red_at(level, 0, 0), 128);  // (0 + 0 + 255 + 255 + 2) / 4 at the first step, then constant
}

// Non-integer box ratio: 3 -> 2 weights texels 2:1 and 1:2.
// (2*0 + 30 + 1) / 3 = 10, (30 + 2*90 + 1) / 3 = 70. Mutation caught: equal
// weights (15 and 60) or a half-open interval off by one.
TEST(ImageConvert, BoxResampleFractionalWeights)
{
    const ImageRgba8 src = grey_image(3, 1, {0, 30, 90});
    const ImageRgba8 dst = resample(src, 2, 1, ResampleFilter::Box);
    EXPECT_EQ(red_at(dst, 0, 0), 10);
    EXPECT_EQ(red_at(dst, 1, 0), 70);
}

// Point picks floor(x * src / dst) (Wine's D3DX choice): texels 0 and 2.
// Mutation caught: sampling at texel centres ((x + 0.5) * 2 picks 1 and 3).
TEST(ImageConvert, PointFilter)
{
    const ImageRgba8 src = grey_image(4, 4, {0, 1, 2, 3, 10, 11, 12, 13, 20, 21, 22, 23, 30, 31, 32, 33});
    const ImageRgba8 dst = next_mip_level(src, ResampleFilter::Point);
    EXPECT_EQ(red_at(dst, 0, 0), 0);
    EXPECT_EQ(red_at(dst, 1, 0), 2);
    EXPECT_EQ(red_at(dst, 0, 1), 20);
    EXPECT_EQ(red_at(dst, 1, 1), 22);
}

// Bilinear between texel centres, clamped: 2 -> 4 gives 0, 25, 75, 100.
// Mutation caught: no -0.5 centre offset (gives 0, 50, 100, 100).
TEST(ImageConvert, LinearFilter)
{
    const ImageRgba8 src = grey_image(2, 1, {0, 100});
    const ImageRgba8 dst = resample(src, 4, 1, ResampleFilter::Linear);
    EXPECT_EQ(red_at(dst, 0, 0), 0);
    EXPECT_EQ(red_at(dst, 1, 0), 25);
    EXPECT_EQ(red_at(dst, 2, 0), 75);
    EXPECT_EQ(red_at(dst, 3, 0), 100);
}

// D3DX_FILTER_NONE: no scaling; outside the source is transparent black.
// Mutation caught: stretching, or padding with opaque black.
TEST(ImageConvert, NoneFilterCopiesAndPads)
{
    const ImageRgba8 src = grey_image(2, 2, {1, 2, 3, 4});
    const ImageRgba8 big = resample(src, 3, 3, ResampleFilter::None);
    EXPECT_EQ(red_at(big, 0, 0), 1);
    EXPECT_EQ(red_at(big, 1, 1), 4);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(big.row(2)[2 * 4 + c], 0);
    EXPECT_EQ(big.row(0)[2 * 4 + 3], 0);
    const ImageRgba8 small = resample(src, 1, 2, ResampleFilter::None);
    EXPECT_EQ(red_at(small, 0, 0), 1);
    EXPECT_EQ(red_at(small, 0, 1), 3);
}

}  // namespace
}  // namespace d3dx_compat
