#include "bridge/gl_bridge.h"

namespace d3dx_compat {

bool gl_pixel_format_from_d3d(D3DFORMAT format, GlPixelFormat *out)
{
    switch (format) {
    // A8R8G8B8 is the DWORD 0xAARRGGBB: bytes B, G, R, A in memory = GL_BGRA bytes.
    case D3DFMT_A8R8G8B8: *out = {GL_RGBA8, GL_BGRA, GL_UNSIGNED_BYTE, 4, false, false}; return true;
    // X8: GL_RGB8 storage samples alpha as 1 and reads back X = 0xff.
    case D3DFMT_X8R8G8B8: *out = {GL_RGB8, GL_BGRA, GL_UNSIGNED_BYTE, 4, false, false}; return true;
    // R5G6B5: red in the high bits of the WORD, as GL_UNSIGNED_SHORT_5_6_5 with GL_RGB.
    case D3DFMT_R5G6B5: *out = {GL_RGB565, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2, false, false}; return true;
    // A1R5G5B5: alpha in bit 15, blue in the low bits: GL_BGRA + _1_5_5_5_REV.
    case D3DFMT_A1R5G5B5: *out = {GL_RGB5_A1, GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, false, false}; return true;
    case D3DFMT_D16: *out = {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, 2, true, false}; return true;
    case D3DFMT_D24X8: *out = {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 4, true, false}; return true;
    case D3DFMT_D24S8: *out = {GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, 4, true, true}; return true;
    case D3DFMT_D32F_LOCKABLE: *out = {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, 4, true, false}; return true;
    default: return false;
    }
}

bool d3d_format_is_supported_color(D3DFORMAT format)
{
    GlPixelFormat f;
    return gl_pixel_format_from_d3d(format, &f) && !f.depth;
}

bool d3d_format_is_supported_depth_stencil(D3DFORMAT format)
{
    GlPixelFormat f;
    return gl_pixel_format_from_d3d(format, &f) && f.depth;
}

UINT d3d_pitch_from_width(D3DFORMAT format, UINT width)
{
    GlPixelFormat f;
    if (!gl_pixel_format_from_d3d(format, &f)) return 0;
    return (width * f.bytes_per_pixel + 3u) & ~3u;
}

void gl_rgba_from_d3d_color(D3DCOLOR color, float out[4])
{
    out[0] = static_cast<float>((color >> 16) & 0xff) / 255.0f;
    out[1] = static_cast<float>((color >> 8) & 0xff) / 255.0f;
    out[2] = static_cast<float>(color & 0xff) / 255.0f;
    out[3] = static_cast<float>((color >> 24) & 0xff) / 255.0f;
}

GlRect gl_viewport_from_d3d(const D3DVIEWPORT8 &viewport)
{
    return {static_cast<GLint>(viewport.X), static_cast<GLint>(viewport.Y), static_cast<GLsizei>(viewport.Width),
            static_cast<GLsizei>(viewport.Height)};
}

GlRect gl_scissor_from_d3d_rect(const D3DRECT &rect)
{
    return {rect.x1, rect.y1, rect.x2 - rect.x1, rect.y2 - rect.y1};
}

void gl_clip_offset_from_d3d_pixel_centers(UINT viewport_width, UINT viewport_height, float offset[2])
{
    // Shift by 63/128 of a pixel, not 1/2 (as wined3d does): edges on integer
    // D3D coordinates then fall just before GL's half-integer centres, so
    // D3D's top-left fill rule holds whatever GL's tie-breaking is (with
    // GL_UPPER_LEFT, llvmpipe's "top" edge is D3D's bottom one). One pixel is
    // 2/width of NDC; +y in NDC is up (towards row 0), so "down" is negative.
    const float shift = 63.0f / 64.0f; // 2 * 63/128
    offset[0] = viewport_width ? shift / static_cast<float>(viewport_width) : 0.0f;
    offset[1] = viewport_height ? -shift / static_cast<float>(viewport_height) : 0.0f;
}

} // namespace d3dx_compat
