// ffp_uniforms.h - FfpUniforms: the std140 uniform block the generated
// fixed-function shaders read (GLSL block "FfpUniforms", binding 0), and the
// helpers that fill it from D3D8 values.
//
// WHAT IT DOES: one plain struct whose bytes are uploaded as-is
// (glBufferSubData / glNamedBufferSubData) to the buffer bound at
// kFfpUniformBinding; the offsets are static_asserted here and checked against
// the GL compiler's own layout in tests/ffp.
// Matrices are D3D matrices copied verbatim (row-major memory, row vectors):
// std140 reads them as column-major mat4, so GLSL `M * v` equals D3D's `v * M`.
// DOES NOT: talk to GL, track dirtiness, or validate D3D values (the device does).
#ifndef D3DX_COMPAT_BACKEND_FFP_UNIFORMS_H
#define D3DX_COMPAT_BACKEND_FFP_UNIFORMS_H

#include <cstddef>
#include <cstdint>

#include "d3d8types.h"
#include "ffp_key.h"

namespace d3dx_compat {
namespace ffp {

constexpr unsigned kFfpUniformBinding = 0; // glBindBufferBase(GL_UNIFORM_BUFFER, 0, buf)
// Texture stage s samples texture unit s (sampler2D ffp_tex0 / ffp_tex1, binding = s).

// Same members and order as D3DCOLORVALUE / D3DLIGHT8 / D3DMATERIAL8
// (ffp_uniforms.cpp static_asserts the layouts equal).
struct ColorValue {
    float r, g, b, a;
};
struct Vector3 {
    float x, y, z;
};
struct LightDesc { // D3DLIGHT8
    uint32_t Type; // D3DLIGHTTYPE
    ColorValue Diffuse, Specular, Ambient;
    Vector3 Position, Direction; // world space
    float Range, Falloff, Attenuation0, Attenuation1, Attenuation2, Theta, Phi;
};
struct MaterialDesc { // D3DMATERIAL8
    ColorValue Diffuse, Ambient, Specular, Emissive;
    float Power;
};

// std140 light: 112 bytes.
struct FfpLightBlock {
    float diffuse[4];
    float specular[4];
    float ambient[4];
    float position[4];  // world space, w = 1 (the shader applies the view matrix)
    float direction[4]; // world space, w = 0
    float range, falloff, attenuation0, attenuation1;
    float attenuation2, cos_half_theta, cos_half_phi, pad0; // cos(Theta/2), cos(Phi/2)
};
struct FfpMaterialBlock { // 80 bytes
    float diffuse[4];
    float ambient[4];
    float specular[4];
    float emissive[4];
    float power, pad0, pad1, pad2;
};

struct FfpUniforms {
    float world[16];                      // D3DTS_WORLD, verbatim
    float view[16];                       // D3DTS_VIEW
    float projection[16];                 // D3DTS_PROJECTION
    float world_view[16];                 // derived: world * view (update_derived)
    float normal_matrix[12];              // derived: mat3 (3 std140 columns) = inverse transpose of world_view's 3x3
    float texture_matrix[kMaxStages][16]; // D3DTS_TEXTURE0..1
    FfpLightBlock lights[kMaxLights];     // slot i <-> FfpKey::light_type[i]
    FfpMaterialBlock material;
    float global_ambient[4];              // D3DRS_AMBIENT (ARGB -> r,g,b,a)
    float texture_factor[4];              // D3DRS_TEXTUREFACTOR
    float fog_color[4];                   // D3DRS_FOGCOLOR (alpha unused)
    float viewport[4];                    // D3D viewport X, Y, Width, Height (pixels)
    float ndc_offset[4];                  // x, y: pixel-centre offset in NDC (set_viewport), z, w: 0
    float clip_planes[kMaxClipPlanes][4]; // SetClipPlane, world space
    float fog_start, fog_end;             // D3DRS_FOGSTART / FOGEND (as floats)
    float alpha_ref;                      // D3DRS_ALPHAREF, 0..255 as a float (integer valued)
    float y_flip;                         // +1: D3D NDC y as GL NDC y; -1: upside down (see docs)
};

#define D3DX_COMPAT_FFP_OFFSET(member, value)                                                                          \
    static_assert(offsetof(FfpUniforms, member) == (value), "std140 offset of " #member)
D3DX_COMPAT_FFP_OFFSET(world, 0);
D3DX_COMPAT_FFP_OFFSET(view, 64);
D3DX_COMPAT_FFP_OFFSET(projection, 128);
D3DX_COMPAT_FFP_OFFSET(world_view, 192);
D3DX_COMPAT_FFP_OFFSET(normal_matrix, 256);
D3DX_COMPAT_FFP_OFFSET(texture_matrix, 304);
D3DX_COMPAT_FFP_OFFSET(lights, 432);
D3DX_COMPAT_FFP_OFFSET(material, 1328);
D3DX_COMPAT_FFP_OFFSET(global_ambient, 1408);
D3DX_COMPAT_FFP_OFFSET(texture_factor, 1424);
D3DX_COMPAT_FFP_OFFSET(fog_color, 1440);
D3DX_COMPAT_FFP_OFFSET(viewport, 1456);
D3DX_COMPAT_FFP_OFFSET(ndc_offset, 1472);
D3DX_COMPAT_FFP_OFFSET(clip_planes, 1488);
D3DX_COMPAT_FFP_OFFSET(fog_start, 1584);
D3DX_COMPAT_FFP_OFFSET(fog_end, 1588);
D3DX_COMPAT_FFP_OFFSET(alpha_ref, 1592);
D3DX_COMPAT_FFP_OFFSET(y_flip, 1596);
#undef D3DX_COMPAT_FFP_OFFSET
static_assert(sizeof(FfpLightBlock) == 112, "std140 light");
static_assert(sizeof(FfpMaterialBlock) == 80, "std140 material");
static_assert(sizeof(FfpUniforms) == 1600, "std140 block size");

// D3D8 state defaults: identity matrices, zero lights, zero material, ambient 0,
// TFACTOR 0xFFFFFFFF, fog 0..1 black, ALPHAREF 0, y_flip +1, 1x1 viewport.
void init_uniforms(FfpUniforms &u);

void set_matrix(float dst[16], const D3DMATRIX &m); // verbatim copy
// Recompute world_view and normal_matrix after world or view changed.
// A singular world_view gives the transposed adjugate (directions still right
// under NORMALIZENORMALS) instead of infinities.
void update_derived(FfpUniforms &u);
// D3DCOLOR 0xAARRGGBB -> {r, g, b, a} in 0..1 (byte / 255).
void color_from_argb(float dst[4], uint32_t argb);
void set_light(FfpLightBlock &dst, const LightDesc &light); // precomputes the cosines
void set_material(FfpMaterialBlock &dst, const MaterialDesc &m);
// The same from the SDK structs (layouts static_asserted identical).
void set_light(FfpLightBlock &dst, const D3DLIGHT8 &light);
void set_material(FfpMaterialBlock &dst, const D3DMATERIAL8 &m);
// viewport (D3D values) plus the render-target convention:
// y_flip +1 renders D3D's top row to GL's top row (window y = H-1-row, the OSMesa
// colour buffer's natural orientation); y_flip -1 renders it to GL row 0, so GL
// memory order equals D3D's top-down order (render-to-texture then samples with
// D3D's v unchanged). pixel_center: how far D3D's integer pixel centres sit from
// GL's half-integer ones, in pixels * 2 (1.0 = exactly half a pixel; Wine uses
// 63/64 so that edges through pixel centres round the way D3D's top-left rule does).
void set_viewport(FfpUniforms &u, const D3DVIEWPORT8 &vp, float y_flip, float pixel_center = 63.0f / 64.0f);
// D3DRS_FOGSTART/FOGEND are floats stored in a DWORD; pass the float values.
inline void set_fog(FfpUniforms &u, float start, float end, uint32_t argb)
{
    u.fog_start = start;
    u.fog_end = end;
    color_from_argb(u.fog_color, argb);
}

} // namespace ffp
} // namespace d3dx_compat

#endif // D3DX_COMPAT_BACKEND_FFP_UNIFORMS_H
