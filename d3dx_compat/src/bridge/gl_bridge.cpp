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
    case D3DFMT_D32F_LOCKABLE:
        *out = {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, 4, true, false};
        return true;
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

uint64_t d3d_surface_bytes(D3DFORMAT format, uint64_t width, uint64_t height)
{
    GlPixelFormat f;
    if (!gl_pixel_format_from_d3d(format, &f)) return 0;
    // width, height < 2^32 and bytes_per_pixel <= 8: the pitch is < 2^36 and
    // the product could pass 2^64 only for both sizes near 2^32; saturate.
    const uint64_t pitch = (width * f.bytes_per_pixel + 3u) & ~uint64_t(3);
    if (height && pitch > UINT64_MAX / height) return UINT64_MAX;
    return pitch * height;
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

namespace d3dx_compat {

bool gl_compare_func_from_d3d(DWORD d3d_cmp, GLenum *out)
{
    static const GLenum table[] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                   GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    if (d3d_cmp < D3DCMP_NEVER || d3d_cmp > D3DCMP_ALWAYS) return false;
    *out = table[d3d_cmp - D3DCMP_NEVER];
    return true;
}

bool gl_blend_factor_from_d3d(DWORD d3d_blend, GLenum *out)
{
    static const GLenum table[] = {GL_ZERO,
                                   GL_ONE,
                                   GL_SRC_COLOR,
                                   GL_ONE_MINUS_SRC_COLOR,
                                   GL_SRC_ALPHA,
                                   GL_ONE_MINUS_SRC_ALPHA,
                                   GL_DST_ALPHA,
                                   GL_ONE_MINUS_DST_ALPHA,
                                   GL_DST_COLOR,
                                   GL_ONE_MINUS_DST_COLOR,
                                   GL_SRC_ALPHA_SATURATE};
    if (d3d_blend < D3DBLEND_ZERO || d3d_blend > D3DBLEND_SRCALPHASAT) return false;
    *out = table[d3d_blend - D3DBLEND_ZERO];
    return true;
}

bool gl_blend_factors_from_d3d(DWORD d3d_src, DWORD d3d_dst, GLenum *src, GLenum *dst)
{
    // D3D8: SRCBLEND BOTHSRCALPHA = (SRCALPHA, INVSRCALPHA), BOTHINVSRCALPHA =
    // (INVSRCALPHA, SRCALPHA), overriding DESTBLEND.
    if (d3d_src == D3DBLEND_BOTHSRCALPHA || d3d_src == D3DBLEND_BOTHINVSRCALPHA) {
        const bool inv = d3d_src == D3DBLEND_BOTHINVSRCALPHA;
        *src = inv ? GL_ONE_MINUS_SRC_ALPHA : GL_SRC_ALPHA;
        *dst = inv ? GL_SRC_ALPHA : GL_ONE_MINUS_SRC_ALPHA;
        return true;
    }
    GLenum s, d;
    if (!gl_blend_factor_from_d3d(d3d_src, &s)) return false;
    // SRCALPHASAT is a source-only factor in GL.
    if (d3d_dst == D3DBLEND_SRCALPHASAT || !gl_blend_factor_from_d3d(d3d_dst, &d)) return false;
    *src = s;
    *dst = d;
    return true;
}

bool gl_blend_equation_from_d3d(DWORD d3d_blend_op, GLenum *out)
{
    static const GLenum table[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    if (d3d_blend_op < D3DBLENDOP_ADD || d3d_blend_op > D3DBLENDOP_MAX) return false;
    *out = table[d3d_blend_op - D3DBLENDOP_ADD];
    return true;
}

bool gl_stencil_op_from_d3d(DWORD d3d_op, GLenum *out)
{
    static const GLenum table[] = {GL_KEEP, GL_ZERO,   GL_REPLACE,   GL_INCR,
                                   GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
    if (d3d_op < D3DSTENCILOP_KEEP || d3d_op > D3DSTENCILOP_DECR) return false;
    *out = table[d3d_op - D3DSTENCILOP_KEEP];
    return true;
}

bool gl_wrap_from_d3d_address(DWORD d3d_address, GLenum *out)
{
    static const GLenum table[] = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER,
                                   GL_MIRROR_CLAMP_TO_EDGE};
    if (d3d_address < D3DTADDRESS_WRAP || d3d_address > D3DTADDRESS_MIRRORONCE) return false;
    *out = table[d3d_address - D3DTADDRESS_WRAP];
    return true;
}

bool gl_mag_filter_from_d3d(DWORD d3d_mag, GLenum *out)
{
    if (d3d_mag == D3DTEXF_POINT)
        *out = GL_NEAREST;
    else if (d3d_mag == D3DTEXF_LINEAR || d3d_mag == D3DTEXF_ANISOTROPIC)
        *out = GL_LINEAR;
    else
        return false;
    return true;
}

bool gl_min_filter_from_d3d(DWORD d3d_min, DWORD d3d_mip, GLenum *out)
{
    if (d3d_min != D3DTEXF_POINT && d3d_min != D3DTEXF_LINEAR && d3d_min != D3DTEXF_ANISOTROPIC) return false;
    const bool linear = d3d_min != D3DTEXF_POINT;
    switch (d3d_mip) {
    case D3DTEXF_NONE: *out = linear ? GL_LINEAR : GL_NEAREST; return true;
    case D3DTEXF_POINT: *out = linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST; return true;
    case D3DTEXF_LINEAR: *out = linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR; return true;
    default: return false;
    }
}

bool gl_polygon_mode_from_d3d_fill(DWORD d3d_fill, GLenum *out)
{
    static const GLenum table[] = {GL_POINT, GL_LINE, GL_FILL};
    if (d3d_fill < D3DFILL_POINT || d3d_fill > D3DFILL_SOLID) return false;
    *out = table[d3d_fill - D3DFILL_POINT];
    return true;
}

bool gl_cull_from_d3d(DWORD d3d_cull, bool *enable, GLenum *face)
{
    static_assert(gl_front_face_from_d3d() == GL_CW, "the cull mapping assumes GL front = D3D clockwise");
    switch (d3d_cull) {
    case D3DCULL_NONE:
        *enable = false;
        *face = GL_BACK;
        return true;
    case D3DCULL_CW:
        *enable = true;
        *face = GL_FRONT;
        return true;
    case D3DCULL_CCW:
        *enable = true;
        *face = GL_BACK;
        return true;
    default: return false;
    }
}

bool gl_primitive_from_d3d(DWORD d3d_type, UINT primitive_count, GLenum *mode, UINT *vertex_count)
{
    const uint64_t n = primitive_count;
    uint64_t v = 0;
    switch (d3d_type) {
    case D3DPT_POINTLIST:
        *mode = GL_POINTS;
        v = n;
        break;
    case D3DPT_LINELIST:
        *mode = GL_LINES;
        v = 2 * n;
        break;
    case D3DPT_LINESTRIP:
        *mode = GL_LINE_STRIP;
        v = n + 1;
        break;
    case D3DPT_TRIANGLELIST:
        *mode = GL_TRIANGLES;
        v = 3 * n;
        break;
    case D3DPT_TRIANGLESTRIP:
        *mode = GL_TRIANGLE_STRIP;
        v = n + 2;
        break;
    case D3DPT_TRIANGLEFAN:
        *mode = GL_TRIANGLE_FAN;
        v = n + 2;
        break;
    default: return false;
    }
    if (v > 0xffffffffu) return false;
    *vertex_count = static_cast<UINT>(v);
    return true;
}

bool gl_index_type_from_d3d(D3DFORMAT format, GLenum *type, UINT *bytes)
{
    if (format == D3DFMT_INDEX16) {
        *type = GL_UNSIGNED_SHORT;
        *bytes = 2;
        return true;
    }
    if (format == D3DFMT_INDEX32) {
        *type = GL_UNSIGNED_INT;
        *bytes = 4;
        return true;
    }
    return false;
}

} // namespace d3dx_compat
