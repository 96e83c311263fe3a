// The bridge's pure conversions (no GL context needed). The pixel-level tests
// that each convention decision is the right one are in tests/gl.
#include <gtest/gtest.h>

#include "bridge/gl_bridge.h"

using namespace d3dx_compat;

TEST(BridgeTest, PixelFormatsFromD3D)
{
    GlPixelFormat f;
    ASSERT_TRUE(gl_pixel_format_from_d3d(D3DFMT_A8R8G8B8, &f));
    EXPECT_EQ(f.internal_format, static_cast<GLenum>(GL_RGBA8));
    EXPECT_EQ(f.format, static_cast<GLenum>(GL_BGRA)) << "0xAARRGGBB little-endian is bytes B,G,R,A";
    EXPECT_EQ(f.bytes_per_pixel, 4u);
    ASSERT_TRUE(gl_pixel_format_from_d3d(D3DFMT_R5G6B5, &f));
    EXPECT_EQ(f.type, static_cast<GLenum>(GL_UNSIGNED_SHORT_5_6_5));
    ASSERT_TRUE(gl_pixel_format_from_d3d(D3DFMT_D24S8, &f));
    EXPECT_TRUE(f.depth);
    EXPECT_TRUE(f.stencil);
    ASSERT_TRUE(gl_pixel_format_from_d3d(D3DFMT_D16, &f));
    EXPECT_FALSE(f.stencil);
    EXPECT_FALSE(gl_pixel_format_from_d3d(D3DFMT_DXT1, &f));
    EXPECT_FALSE(gl_pixel_format_from_d3d(D3DFMT_UNKNOWN, &f));
    EXPECT_EQ(d3d_pitch_from_width(D3DFMT_R5G6B5, 3), 8u);
    EXPECT_EQ(d3d_pitch_from_width(D3DFMT_X8R8G8B8, 3), 12u);
}

TEST(BridgeTest, ColorsViewportsAndRects)
{
    float rgba[4];
    gl_rgba_from_d3d_color(D3DCOLOR_ARGB(0x80, 0xff, 0x00, 0x33), rgba);
    EXPECT_FLOAT_EQ(rgba[0], 1.0f);
    EXPECT_FLOAT_EQ(rgba[1], 0.0f);
    EXPECT_FLOAT_EQ(rgba[2], 0x33 / 255.0f);
    EXPECT_FLOAT_EQ(rgba[3], 0x80 / 255.0f);
    const D3DVIEWPORT8 vp = {3, 5, 7, 11, 0.0f, 1.0f};
    const GlRect r = gl_viewport_from_d3d(vp);
    EXPECT_EQ(r.x, 3);
    EXPECT_EQ(r.y, 5) << "upper-left origin: no flip";
    EXPECT_EQ(r.width, 7);
    EXPECT_EQ(r.height, 11);
    const GlRect s = gl_scissor_from_d3d_rect({1, 2, 4, 8});
    EXPECT_EQ(s.x, 1);
    EXPECT_EQ(s.y, 2);
    EXPECT_EQ(s.width, 3);
    EXPECT_EQ(s.height, 6);
    float offset[2];
    gl_clip_offset_from_d3d_pixel_centers(64, 32, offset);
    EXPECT_FLOAT_EQ(offset[0], (63.0f / 64.0f) / 64.0f) << "63/128 of a pixel, right";
    EXPECT_FLOAT_EQ(offset[1], -(63.0f / 64.0f) / 32.0f) << "and down";
    EXPECT_EQ(gl_clip_origin_for_d3d(), static_cast<GLenum>(GL_UPPER_LEFT));
    EXPECT_EQ(gl_clip_depth_for_d3d(), static_cast<GLenum>(GL_ZERO_TO_ONE));
    EXPECT_EQ(gl_front_face_from_d3d(), static_cast<GLenum>(GL_CW));
    EXPECT_EQ(gl_transpose_from_d3d_matrix(), GL_FALSE);
}
