// ffp_uniform_test.cpp - the C++ FfpUniforms struct against the GL compiler's
// std140 layout of the generated block, and the matrix convention (GLSL M * v
// equals D3D's v * M for matrices uploaded verbatim) computed on the GPU.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <random>

#include "ffp_gl.h"

using namespace d3dx_compat::ffp;
using namespace ffp_test;

namespace {

class FfpUniformGL : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!ensure_context(&why)) GTEST_SKIP() << "no GL 4.5 core context: " << why;
  }
};

D3DMATRIX random_matrix(std::mt19937& rng) {
  std::uniform_real_distribution<float> d(-2.0f, 2.0f);
  D3DMATRIX m;
  for (auto& row : m.m)
    for (float& x : row) x = d(rng);
  return m;
}

// D3D: r = v * M (row vector).
void row_times(const float v[4], const D3DMATRIX& m, double r[4]) {
  for (int c = 0; c < 4; ++c) {
    r[c] = 0.0;
    for (int k = 0; k < 4; ++k) r[c] += static_cast<double>(v[k]) * m.m[k][c];
  }
}

}  // namespace

// Mutation caught: a member reordered or a missing pad in FfpUniforms (or in
// the GLSL block text) shifts an offset; a wrong mat3 stride (12 instead of 16).
TEST_F(FfpUniformGL, CppOffsetsMatchGlStd140Layout) {
  const std::string vs = "#version 450 core\n" + uniform_block_glsl() +
                         "void main() { gl_Position = ffp.world * vec4(ffp.y_flip); }\n";
  const std::string fs = "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  std::string log;
  const GLuint prog = build_program(vs, fs, &log);
  ASSERT_NE(prog, 0u) << log;
  const GLuint block = gl.GetUniformBlockIndex(prog, "FfpUniforms");
  ASSERT_NE(block, GL_INVALID_INDEX);
  GLint size = 0;
  gl.GetActiveUniformBlockiv(prog, block, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
  EXPECT_EQ(size, static_cast<GLint>(sizeof(FfpUniforms)));
  struct Member { const char* name; size_t offset; };
  const Member members[] = {
      {"FfpUniforms.world", offsetof(FfpUniforms, world)},
      {"FfpUniforms.view", offsetof(FfpUniforms, view)},
      {"FfpUniforms.projection", offsetof(FfpUniforms, projection)},
      {"FfpUniforms.world_view", offsetof(FfpUniforms, world_view)},
      {"FfpUniforms.normal_matrix", offsetof(FfpUniforms, normal_matrix)},
      {"FfpUniforms.texture_matrix[0]", offsetof(FfpUniforms, texture_matrix)},
      {"FfpUniforms.lights[0].diffuse", offsetof(FfpUniforms, lights) + offsetof(FfpLightBlock, diffuse)},
      {"FfpUniforms.lights[0].direction", offsetof(FfpUniforms, lights) + offsetof(FfpLightBlock, direction)},
      {"FfpUniforms.lights[0].range", offsetof(FfpUniforms, lights) + offsetof(FfpLightBlock, range)},
      {"FfpUniforms.lights[0].attenuation2", offsetof(FfpUniforms, lights) + offsetof(FfpLightBlock, attenuation2)},
      {"FfpUniforms.lights[0].cos_half_phi", offsetof(FfpUniforms, lights) + offsetof(FfpLightBlock, cos_half_phi)},
      {"FfpUniforms.lights[7].position",
       offsetof(FfpUniforms, lights) + 7 * sizeof(FfpLightBlock) + offsetof(FfpLightBlock, position)},
      {"FfpUniforms.material.diffuse", offsetof(FfpUniforms, material) + offsetof(FfpMaterialBlock, diffuse)},
      {"FfpUniforms.material.emissive", offsetof(FfpUniforms, material) + offsetof(FfpMaterialBlock, emissive)},
      {"FfpUniforms.material.power", offsetof(FfpUniforms, material) + offsetof(FfpMaterialBlock, power)},
      {"FfpUniforms.global_ambient", offsetof(FfpUniforms, global_ambient)},
      {"FfpUniforms.texture_factor", offsetof(FfpUniforms, texture_factor)},
      {"FfpUniforms.fog_color", offsetof(FfpUniforms, fog_color)},
      {"FfpUniforms.viewport", offsetof(FfpUniforms, viewport)},
      {"FfpUniforms.ndc_offset", offsetof(FfpUniforms, ndc_offset)},
      {"FfpUniforms.clip_planes[0]", offsetof(FfpUniforms, clip_planes)},
      {"FfpUniforms.fog_start", offsetof(FfpUniforms, fog_start)},
      {"FfpUniforms.fog_end", offsetof(FfpUniforms, fog_end)},
      {"FfpUniforms.alpha_ref", offsetof(FfpUniforms, alpha_ref)},
      {"FfpUniforms.y_flip", offsetof(FfpUniforms, y_flip)},
  };
  for (const Member& m : members) {
    GLuint index = GL_INVALID_INDEX;
    gl.GetUniformIndices(prog, 1, &m.name, &index);
    ASSERT_NE(index, GL_INVALID_INDEX) << m.name;
    GLint offset = -1;
    gl.GetActiveUniformsiv(prog, 1, &index, GL_UNIFORM_OFFSET, &offset);
    EXPECT_EQ(offset, static_cast<GLint>(m.offset)) << m.name;
  }
  const char* arrays[] = {"FfpUniforms.texture_matrix[0]", "FfpUniforms.clip_planes[0]", "FfpUniforms.normal_matrix"};
  GLuint idx[3];
  gl.GetUniformIndices(prog, 3, arrays, idx);
  GLint strides[3], mstrides[3];
  gl.GetActiveUniformsiv(prog, 3, idx, GL_UNIFORM_ARRAY_STRIDE, strides);
  gl.GetActiveUniformsiv(prog, 3, idx, GL_UNIFORM_MATRIX_STRIDE, mstrides);
  EXPECT_EQ(strides[0], 64);
  EXPECT_EQ(strides[1], 16);
  EXPECT_EQ(mstrides[0], 16);
  EXPECT_EQ(mstrides[2], 16);
  GLint row_major = 1;
  gl.GetActiveUniformsiv(prog, 1, &idx[0], GL_UNIFORM_IS_ROW_MAJOR, &row_major);
  EXPECT_EQ(row_major, 0);  // column-major: D3D memory read as the transposed matrix
  gl.DeleteProgram(prog);
}

// D3D matrices uploaded verbatim: GLSL `M * v` = D3D `v * M`, for every
// matrix member, and the normal matrix keeps normals perpendicular to
// transformed tangents. Mutation caught: transposing on upload, computing
// world_view as view * world, or using the non-inverted 3x3 for normals.
TEST_F(FfpUniformGL, GlslMatrixTimesVectorEqualsD3DRowVectorTimesMatrix) {
  std::mt19937 rng(7u);
  FfpUniforms u;
  init_uniforms(u);
  const D3DMATRIX w = random_matrix(rng), v = random_matrix(rng), p = random_matrix(rng), t1 = random_matrix(rng);
  set_matrix(u.world, w);
  set_matrix(u.view, v);
  set_matrix(u.projection, p);
  set_matrix(u.texture_matrix[1], t1);
  update_derived(u);
  const std::string cs = "#version 450 core\nlayout(local_size_x = 1) in;\n" + uniform_block_glsl() +
                         "layout(std430, binding = 1) buffer Out { vec4 r[6]; } o;\n"
                         "void main() {\n"
                         "  vec4 v = vec4(0.5, -1.25, 2.0, 1.0);\n"
                         "  o.r[0] = ffp.world * v; o.r[1] = ffp.view * v; o.r[2] = ffp.projection * v;\n"
                         "  o.r[3] = ffp.world_view * v; o.r[4] = ffp.texture_matrix[1] * v;\n"
                         "  o.r[5] = vec4(ffp.normal_matrix * vec3(0.3, 0.9, -0.4), 0.0);\n"
                         "}\n";
  std::string log;
  const GLuint prog = build_compute(cs, &log);
  ASSERT_NE(prog, 0u) << log;
  GLuint bufs[2];
  gl.GenBuffers(2, bufs);
  gl.BindBuffer(GL_UNIFORM_BUFFER, bufs[0]);
  gl.BufferData(GL_UNIFORM_BUFFER, sizeof u, &u, GL_STATIC_DRAW);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, kFfpUniformBinding, bufs[0]);
  gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, bufs[1]);
  gl.BufferData(GL_SHADER_STORAGE_BUFFER, 6 * 16, nullptr, GL_STATIC_READ);
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, bufs[1]);
  gl.UseProgram(prog);
  gl.DispatchCompute(1, 1, 1);
  gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  float out[6][4];
  gl.GetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof out, out);
  const float vin[4] = {0.5f, -1.25f, 2.0f, 1.0f};
  double expect[4];
  D3DMATRIX wv;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += static_cast<double>(w.m[r][k]) * v.m[k][c];
      wv.m[r][c] = static_cast<float>(s);
    }
  const D3DMATRIX* ms[5] = {&w, &v, &p, &wv, &t1};
  for (int i = 0; i < 5; ++i) {
    row_times(vin, *ms[i], expect);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(out[i][c], expect[c], 1e-4 * (1.0 + std::fabs(expect[c]))) << i << "," << c;
  }
  // D3D8 transforms normals by the inverse transpose of the whole 4x4
  // world-view M: n' = ((n, 0) * (M^-1)^T).xyz, i.e. n'[c] = sum_k n[k] M^-1[c][k].
  // M^-1 here by the adjugate (Cramer), independent of update_derived()'s route.
  const double n[3] = {0.3, 0.9, -0.4};
  auto det3 = [&](int skip_r, int skip_c) {
    double m3[3][3];
    for (int r = 0, rr = 0; r < 4; ++r) {
      if (r == skip_r) continue;
      for (int c = 0, cc = 0; c < 4; ++c) {
        if (c == skip_c) continue;
        m3[rr][cc++] = wv.m[r][c];
      }
      ++rr;
    }
    return m3[0][0] * (m3[1][1] * m3[2][2] - m3[1][2] * m3[2][1]) -
           m3[0][1] * (m3[1][0] * m3[2][2] - m3[1][2] * m3[2][0]) +
           m3[0][2] * (m3[1][0] * m3[2][1] - m3[1][1] * m3[2][0]);
  };
  double det = 0.0;
  for (int c = 0; c < 4; ++c) det += ((c % 2) ? -1.0 : 1.0) * wv.m[0][c] * det3(0, c);
  ASSERT_GT(std::fabs(det), 1e-6);
  for (int c = 0; c < 3; ++c) {
    double want = 0.0;
    for (int k = 0; k < 3; ++k) {
      // M^-1[c][k] = cofactor(k, c) / det.
      const double inv_ck = (((k + c) % 2) ? -1.0 : 1.0) * det3(k, c) / det;
      want += n[k] * inv_ck;
    }
    EXPECT_NEAR(out[5][c], want, 1e-4 * (1.0 + std::fabs(want))) << "normal axis " << c;
  }
  gl.DeleteBuffers(2, bufs);
  gl.DeleteProgram(prog);
}
