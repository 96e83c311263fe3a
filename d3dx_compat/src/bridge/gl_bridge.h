// Every Direct3D 8 <-> OpenGL convention, in one place. Function names say the
// direction (gl_X_from_d3d_Y). Nothing else in the project includes both the
// D3D enums and GL. The table of decisions is docs/conventions.md.
//
// Storage decision: every image (loaded texture, render target, back buffer)
// keeps D3D's row order in memory, row 0 = top row = v 0. Rendering follows
// because glClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE) makes NDC y = +1 land in
// row 0. Consequences: LockRect, glTextureSubImage2D and glGetTextureSubImage
// never flip; D3D viewports and Clear rects map to GL rectangles unchanged;
// texture v maps to GL t unchanged for loaded and rendered textures alike.
#pragma once

#include <GL/glcorearb.h>

#include <cstdint>

#include "d3d8types.h"

namespace d3dx_compat {

struct GlPixelFormat {
    GLenum internal_format;
    GLenum format; // transfer format for glTextureSubImage2D / glGetTextureSubImage
    GLenum type;
    UINT bytes_per_pixel;
    bool depth;
    bool stencil;
};

// False for formats outside the subset.
bool gl_pixel_format_from_d3d(D3DFORMAT format, GlPixelFormat *out);
bool d3d_format_is_supported_color(D3DFORMAT format);         // A8R8G8B8 X8R8G8B8 R5G6B5 A1R5G5B5
bool d3d_format_is_supported_depth_stencil(D3DFORMAT format); // D16 D24S8 D24X8 D32F_LOCKABLE
// D3D pitch of a row: bytes per pixel * width rounded up to 4 bytes, which is
// also GL's default pack/unpack alignment, so rows transfer unchanged.
// Callers pass widths whose pitch fits a UINT (d3d_surface_bytes checked first).
UINT d3d_pitch_from_width(D3DFORMAT format, UINT width);
// pitch * height of a width x height surface, exact in 64 bits for any UINT
// width and height (0 for formats outside the subset). Creation refuses what
// does not fit a DWORD (D3DSURFACE_DESC::Size) before anything is allocated.
uint64_t d3d_surface_bytes(D3DFORMAT format, uint64_t width, uint64_t height);

// D3DCOLOR (0xAARRGGBB) to GL RGBA floats in [0, 1].
void gl_rgba_from_d3d_color(D3DCOLOR color, float out[4]);

// Clip control that gives D3D's conventions: upper-left origin (row order
// above) and clip z in [0, w] -> depth [0, 1], so D3D projections work unchanged.
constexpr GLenum gl_clip_origin_for_d3d() { return GL_UPPER_LEFT; }
constexpr GLenum gl_clip_depth_for_d3d() { return GL_ZERO_TO_ONE; }

// D3D front faces are clockwise as seen on screen. With GL_UPPER_LEFT, GL
// negates the window-space area, so "clockwise on screen" stays GL_CW.
constexpr GLenum gl_front_face_from_d3d() { return GL_CW; }

// D3D row-vector row-major matrices have the memory of the same transform as a
// GL column-major column-vector matrix: upload untransposed, shader does M * v.
constexpr GLboolean gl_transpose_from_d3d_matrix() { return GL_FALSE; }

struct GlRect {
    GLint x, y;
    GLsizei width, height;
};
// Unchanged coordinates because of the upper-left origin (no H - y - h flip).
GlRect gl_viewport_from_d3d(const D3DVIEWPORT8 &viewport);
GlRect gl_scissor_from_d3d_rect(const D3DRECT &rect);

// D3D8 puts pixel centres at integer screen coordinates, GL at +0.5. Add
// (offset[0] * w, offset[1] * w) to clip-space x, y (w = clip w) in the vertex
// shader: a shift of 63/128 pixel right and down (as wined3d does), which also
// gives D3D's top-left fill rule for edges on integer coordinates.
void gl_clip_offset_from_d3d_pixel_centers(UINT viewport_width, UINT viewport_height, float offset[2]);

// ---- fixed-function draw state. Each returns false for a D3D value
// outside the supported subset and leaves *out untouched.

// D3DCMPFUNC (ZFUNC, STENCILFUNC; ALPHAFUNC is done in the shader).
bool gl_compare_func_from_d3d(DWORD d3d_cmp, GLenum *out);
// D3DBLEND for SRCBLEND / DESTBLEND. BOTHSRCALPHA / BOTHINVSRCALPHA (which set
// both factors) are resolved by gl_blend_factors_from_d3d.
bool gl_blend_factor_from_d3d(DWORD d3d_blend, GLenum *out);
// SRCBLEND + DESTBLEND -> GL (src, dst), D3D8's BOTH* rule included.
bool gl_blend_factors_from_d3d(DWORD d3d_src, DWORD d3d_dst, GLenum *src, GLenum *dst);
// D3DBLENDOP -> glBlendEquation.
bool gl_blend_equation_from_d3d(DWORD d3d_blend_op, GLenum *out);
// D3DSTENCILOP: INCRSAT/DECRSAT clamp (GL_INCR/GL_DECR), INCR/DECR wrap (GL_*_WRAP).
bool gl_stencil_op_from_d3d(DWORD d3d_op, GLenum *out);
// D3DTEXTUREADDRESS -> GL_TEXTURE_WRAP_S/T value.
bool gl_wrap_from_d3d_address(DWORD d3d_address, GLenum *out);
// D3DTEXF_* MAGFILTER: POINT -> NEAREST, LINEAR and ANISOTROPIC -> LINEAR.
bool gl_mag_filter_from_d3d(DWORD d3d_mag, GLenum *out);
// MINFILTER x MIPFILTER (NONE: no mip levels are read).
bool gl_min_filter_from_d3d(DWORD d3d_min, DWORD d3d_mip, GLenum *out);
// D3DFILLMODE -> glPolygonMode.
bool gl_polygon_mode_from_d3d_fill(DWORD d3d_fill, GLenum *out);
// D3DCULL with the front face of gl_front_face_from_d3d() (GL_CW): CCW culls
// GL_BACK, CW culls GL_FRONT, NONE disables culling (*enable = false).
bool gl_cull_from_d3d(DWORD d3d_cull, bool *enable, GLenum *face);
// D3DPRIMITIVETYPE + PrimitiveCount -> GL mode and the number of vertices
// (indices) D3D reads: list n, 2n, 3n; strips n+1, n+2; fan n+2.
bool gl_primitive_from_d3d(DWORD d3d_type, UINT primitive_count, GLenum *mode, UINT *vertex_count);
// D3DFMT_INDEX16 / INDEX32 -> GL_UNSIGNED_SHORT / INT and the index size.
bool gl_index_type_from_d3d(D3DFORMAT format, GLenum *type, UINT *bytes);

} // namespace d3dx_compat
