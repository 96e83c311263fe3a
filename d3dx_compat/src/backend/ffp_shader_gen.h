// ffp_shader_gen.h - GLSL 4.50 core source for D3D8's fixed-function pipeline,
// one vertex + fragment pair per FfpKey.
//
// WHAT IT DOES: per-vertex camera-space lighting (directional, point, spot) as
// the D3D8 documentation defines it, material sources, texture coordinate
// generation (pass-through, CAMERASPACENORMAL, CAMERASPACEPOSITION), texture
// transforms with COUNTn / PROJECTED, two blending stages, specular add, linear
// vertex fog, alpha test, world-space user clip planes, XYZRHW vertices, D3D's
// pixel centres and an optional y flip. See docs/fixed-function.md.
// DOES NOT: call GL (it returns strings), cache programs, set fixed GL state
// (provoking vertex, clip-distance enables, front face, blending, depth,
// stencil, sampler state): the device does that at draw time.
//
// Interface the device binds:
//   vertex attributes: AttribLocation in ffp_key.h (0 position .. 5 texcoord1)
//   uniform block:     "FfpUniforms", std140, binding kFfpUniformBinding (0)
//   samplers:          ffp_tex0 on unit 0, ffp_tex1 on unit 1 (layout binding)
//   output:            location 0
#ifndef D3DX_COMPAT_BACKEND_FFP_SHADER_GEN_H
#define D3DX_COMPAT_BACKEND_FFP_SHADER_GEN_H

#include <string>

#include "ffp_key.h"

namespace d3dx_compat {
namespace ffp {

struct FfpShaderSource {
    std::string vertex;
    std::string fragment;
};

// The GLSL declaration of the FfpUniforms block (matches ffp_uniforms.h).
const std::string &uniform_block_glsl();

// Generates the program for canonical_key(key). Call check_key() first: an
// unsupported key yields shaders that still compile but whose output is
// unspecified.
FfpShaderSource generate_shaders(const FfpKey &key);

} // namespace ffp
} // namespace d3dx_compat

#endif // D3DX_COMPAT_BACKEND_FFP_SHADER_GEN_H
