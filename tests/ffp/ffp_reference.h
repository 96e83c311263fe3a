// ffp_reference.h - a CPU reference, in double, of D3D8's fixed-function vertex
// processing (transform, lighting, texture coordinates, fog) and pixel
// processing (texture stages, specular add, fog blend, alpha test).
//
// WHAT IT DOES: evaluates the D3D8 documentation's equations literally, one
// vertex or one fragment at a time, for the tests to compare the generated
// shaders' pixels with ("values computed by hand from D3D8's equations").
// DOES NOT: rasterize, interpolate, or sample textures: the caller supplies the
// texels a fragment sees. It is written independently of ffp_shader_gen.cpp
// (only canonical_key() is shared: it encodes D3D8's substitution rules).
#ifndef D3DX_COMPAT_BACKEND_FFP_REFERENCE_H
#define D3DX_COMPAT_BACKEND_FFP_REFERENCE_H

#include <array>
#include <cstdint>

#include "d3d8types.h"
#include "ffp_key.h"
#include "ffp_uniforms.h"

namespace d3dx_compat {
namespace ffp {

using Vec4d = std::array<double, 4>;

struct RefState {
  FfpKey key;  // as the device would build it; canonical_key() is applied inside
  D3DMATRIX world, view, projection;
  D3DMATRIX texture_matrix[kMaxStages];
  LightDesc lights[kMaxLights];  // slot i <-> key.light_type[i]
  MaterialDesc material;
  uint32_t ambient;    // D3DRS_AMBIENT
  uint32_t tfactor;    // D3DRS_TEXTUREFACTOR
  uint32_t fog_color;  // D3DRS_FOGCOLOR
  float fog_start, fog_end;
  uint32_t alpha_ref;  // 0..255
  float clip_planes[kMaxClipPlanes][4];
  D3DVIEWPORT8 viewport;
};
// Identity matrices, D3D8 default render states (default_key()), 64x64 viewport.
RefState default_ref_state();

struct RefVertex {
  float position[4];  // x, y, z (XYZ) or x, y, z, rhw (XYZRHW)
  float normal[3];
  uint32_t diffuse, specular;  // D3DCOLOR; used only when the FVF has them
  float texcoord[kMaxTexCoordSets][2];
};

struct RefVertexOut {
  Vec4d clip;      // D3D clip space (before y flip and pixel-centre shift)
  Vec4d camera;    // camera-space position (XYZ vertices)
  Vec4d world;     // world-space position
  Vec4d diffuse;   // lit or passed-through vertex colours, 0..1
  Vec4d specular;
  Vec4d tex[kMaxStages];  // (s, t, q) before the per-pixel divide; [3] unused
  double fog;      // 1 = no fog
  double clip_distance[kMaxClipPlanes];
  double window_x, window_y;  // D3D window coordinates (pixel centres at integers)
  double depth;
};

RefVertexOut reference_vertex(const RefState& state, const RefVertex& v);
// (u, v) a stage samples: tex.xy / tex.q.
std::array<double, 2> reference_texcoord(const RefVertexOut& out, int stage);

struct RefFragment {
  Vec4d color;
  bool discarded;  // alpha test failed
};
// texels[s]: what stage s's texture returns at this fragment (rgba 0..1).
RefFragment reference_fragment(const RefState& state, const Vec4d& diffuse, const Vec4d& specular,
                               const Vec4d texels[kMaxStages], double fog);

Vec4d color_from_d3dcolor(uint32_t argb);

}  // namespace ffp
}  // namespace d3dx_compat

#endif  // D3DX_COMPAT_BACKEND_FFP_REFERENCE_H
