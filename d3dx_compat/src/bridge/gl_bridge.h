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
bool d3d_format_is_supported_color(D3DFORMAT format);        // A8R8G8B8 X8R8G8B8 R5G6B5 A1R5G5B5
bool d3d_format_is_supported_depth_stencil(D3DFORMAT format); // D16 D24S8 D24X8 D32F_LOCKABLE
// D3D pitch of a row: bytes per pixel * width rounded up to 4 bytes, which is
// also GL's default pack/unpack alignment, so rows transfer unchanged.
UINT d3d_pitch_from_width(D3DFORMAT format, UINT width);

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

} // namespace d3dx_compat
