// ffp_render_test.cpp - pixels drawn with the generated shaders (VAO and
// uniform block set up by hand, as GlRenderer does) against ffp_reference's
// D3D8 equations. Most probes are 1-pixel points: a point's pixel is exactly
// its vertex's colour, so lighting is compared without interpolation.
// Each test names in a comment a mutation of the generator it catches.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "d3dx8math.h"
#include "ffp_gl.h"
#include "ffp_reference.h"

using namespace d3dx_compat::ffp;
using namespace ffp_test;

namespace {

constexpr int kW = 64, kH = 64;
constexpr uint32_t kBackground = 0x00FF00FFu;  // magenta, alpha 0: never a lit result here

int byte_of(double v) { return static_cast<int>(std::floor(std::min(1.0, std::max(0.0, v)) * 255.0 + 0.5)); }
uint32_t argb_of(const Vec4d& c) {
  return (uint32_t(byte_of(c[3])) << 24) | (uint32_t(byte_of(c[0])) << 16) | (uint32_t(byte_of(c[1])) << 8) |
         uint32_t(byte_of(c[2]));
}
bool close(uint32_t a, uint32_t b, int tol) {
  for (int s = 0; s < 32; s += 8)
    if (std::abs(int((a >> s) & 0xFF) - int((b >> s) & 0xFF)) > tol) return false;
  return true;
}
std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08X", v);
  return b;
}
ColorValue cv(float r, float g, float b, float a = 1.0f) { return ColorValue{r, g, b, a}; }
D3DMATRIX to_d3d(const D3DXMATRIX& m) {
  D3DMATRIX r;
  std::memcpy(&r, &m, sizeof r);
  return r;
}

class FfpRender : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!ensure_context(&why)) GTEST_SKIP() << "no GL 4.5 core context: " << why;
    target.reset(new Target(kW, kH));
    rs = default_ref_state();
    rs.key.lighting = 0;
    // A perspective camera (90 degrees, square) at a rotated, translated eye.
    D3DXMATRIX view, proj;
    const D3DXVECTOR3 eye(3.0f, 2.0f, -6.0f), at(0.0f, 0.0f, 0.0f), up(0.0f, 1.0f, 0.0f);
    D3DXMatrixLookAtLH(&view, &eye, &at, &up);
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 2.0f, 1.0f, 0.5f, 100.0f);
    rs.view = to_d3d(view);
    rs.projection = to_d3d(proj);
  }
  void TearDown() override {
    for (GLuint& t : tex)
      if (t) gl.DeleteTextures(1, &t);
    target.reset();
  }

  FfpUniforms uniforms() const {
    // What the device does at draw time, through the public helpers.
    FfpUniforms u;
    init_uniforms(u);
    set_matrix(u.world, rs.world);
    set_matrix(u.view, rs.view);
    set_matrix(u.projection, rs.projection);
    for (int s = 0; s < kMaxStages; ++s) set_matrix(u.texture_matrix[s], rs.texture_matrix[s]);
    update_derived(u);
    for (int i = 0; i < kMaxLights; ++i) set_light(u.lights[i], rs.lights[i]);
    set_material(u.material, rs.material);
    color_from_argb(u.global_ambient, rs.ambient);
    color_from_argb(u.texture_factor, rs.tfactor);
    set_fog(u, rs.fog_start, rs.fog_end, rs.fog_color);
    u.alpha_ref = static_cast<float>(rs.alpha_ref);
    std::memcpy(u.clip_planes, rs.clip_planes, sizeof u.clip_planes);
    set_viewport(u, rs.viewport, y_flip);
    return u;
  }

  // D3D8 memory layout, packed by hand (independently of fvf_layout()).
  std::vector<unsigned char> pack(const std::vector<RefVertex>& vs) const {
    std::vector<unsigned char> out;
    auto put = [&](const void* p, size_t n) {
      const unsigned char* b = static_cast<const unsigned char*>(p);
      out.insert(out.end(), b, b + n);
    };
    const uint32_t fvf = rs.key.fvf;
    for (const RefVertex& v : vs) {
      put(v.position, (fvf & kFvfXyzRhw) ? 16 : 12);
      if (fvf & kFvfNormal) put(v.normal, 12);
      if (fvf & kFvfDiffuse) put(&v.diffuse, 4);  // little-endian DWORD: B, G, R, A bytes
      if (fvf & kFvfSpecular) put(&v.specular, 4);
      const uint32_t sets = (fvf & kFvfTexCountMask) >> kFvfTexCountShift;
      for (uint32_t i = 0; i < sets; ++i) put(v.texcoord[i], 8);
    }
    return out;
  }

  void draw(GLenum mode, const std::vector<RefVertex>& vs) {
    ASSERT_EQ(check_key(rs.key), "");
    const GLint vy = y_flip < 0 ? static_cast<GLint>(rs.viewport.Y)
                                : static_cast<GLint>(kH - rs.viewport.Y - rs.viewport.Height);
    gl.Viewport(static_cast<GLint>(rs.viewport.X), vy, static_cast<GLsizei>(rs.viewport.Width),
                static_cast<GLsizei>(rs.viewport.Height));
    std::string err;
    ASSERT_TRUE(ffp_test::draw(rs.key, uniforms(), pack(vs), mode, static_cast<int>(vs.size()), tex, &err)) << err;
  }

  // D3D pixel (x, y), row 0 = top, whatever y_flip is.
  uint32_t pixel(int x, int y) const { return target->argb_at(x, y_flip < 0 ? y : kH - 1 - y); }

  // A model-space point that lands on D3D pixel (px, py) at camera depth zc.
  RefVertex at_pixel(int px, int py, float zc) const {
    const double ndc_x = 2.0 * (px - static_cast<double>(rs.viewport.X)) / rs.viewport.Width - 1.0;
    const double ndc_y = 1.0 - 2.0 * (py - static_cast<double>(rs.viewport.Y)) / rs.viewport.Height;
    const D3DXVECTOR3 cam(static_cast<float>(ndc_x * zc / rs.projection._11),
                          static_cast<float>(ndc_y * zc / rs.projection._22), zc);
    D3DXMATRIX wv, inv;
    D3DXMatrixMultiply(&wv, reinterpret_cast<const D3DXMATRIX*>(&rs.world), reinterpret_cast<const D3DXMATRIX*>(&rs.view));
    D3DXMatrixInverse(&inv, nullptr, &wv);
    D3DXVECTOR3 p;
    D3DXVec3TransformCoord(&p, &cam, &inv);
    RefVertex v;
    std::memset(&v, 0, sizeof v);
    v.position[0] = p.x;
    v.position[1] = p.y;
    v.position[2] = p.z;
    v.diffuse = 0xFFFFFFFFu;
    return v;
  }

  // Draws the probes as points and compares each pixel with the reference.
  void check_points(const std::vector<RefVertex>& vs, int tol, const char* what) {
    target->clear(kBackground);
    draw(GL_POINTS, vs);
    for (size_t i = 0; i < vs.size(); ++i) {
      const RefVertexOut o = reference_vertex(rs, vs[i]);
      const int px = static_cast<int>(std::floor(o.window_x + 0.5)), py = static_cast<int>(std::floor(o.window_y + 0.5));
      ASSERT_LT(std::fabs(o.window_x - px), 0.25) << what << " probe " << i << " not at a pixel centre";
      ASSERT_LT(std::fabs(o.window_y - py), 0.25) << what << " probe " << i << " not at a pixel centre";
      ASSERT_TRUE(px >= 0 && px < kW && py >= 0 && py < kH) << what << " probe " << i << " off screen";
      const RefFragment f = reference_fragment(rs, o.diffuse, o.specular, texel, o.fog);
      const uint32_t expect = f.discarded ? kBackground : argb_of(f.color);
      const uint32_t got = pixel(px, py);
      EXPECT_TRUE(close(got, expect, tol)) << what << " probe " << i << " at (" << px << "," << py << "): got "
                                           << hex(got) << " expected " << hex(expect);
    }
  }

  void set_textures_1x1(uint32_t t0, uint32_t t1) {
    for (GLuint& t : tex)
      if (t) gl.DeleteTextures(1, &t);
    tex[0] = make_texture(1, 1, {t0});
    tex[1] = make_texture(1, 1, {t1});
    texel[0] = color_from_d3dcolor(t0);
    texel[1] = color_from_d3dcolor(t1);
  }

  std::unique_ptr<Target> target;
  RefState rs;
  float y_flip = -1.0f;  // upside down: GL row 0 = D3D row 0 (see docs/fixed-function.md)
  GLuint tex[2] = {0, 0};
  Vec4d texel[2] = {{0, 0, 0, 0}, {0, 0, 0, 0}};
};

void lit_setup(RefState& rs, uint32_t fvf) {
  rs.key.fvf = static_cast<uint16_t>(fvf);
  rs.key.lighting = 1;
  rs.material.Diffuse = cv(0.8f, 0.6f, 0.4f, 0.75f);
  rs.material.Ambient = cv(0.5f, 0.3f, 0.7f);
  rs.material.Emissive = cv(0.05f, 0.1f, 0.0f);
  rs.material.Specular = cv(0.9f, 0.7f, 0.5f, 0.5f);
  rs.material.Power = 12.0f;
  rs.ambient = 0x00201008u;
}

}  // namespace

// Mutations caught: N.L not clamped at 0 (the back-facing probes), the light
// direction not negated or not taken through the view matrix, the ambient
// term missing the global ambient, emissive dropped, alpha not from Cd.
TEST_F(FfpRender, DirectionalLightDiffuseAmbientEmissive) {
  lit_setup(rs, kFvfXyz | kFvfNormal);
  rs.key.light_type[0] = kLightDirectional;
  LightDesc& l = rs.lights[0];
  l.Type = kLightDirectional;
  l.Diffuse = cv(0.9f, 0.8f, 0.7f);
  l.Ambient = cv(0.1f, 0.2f, 0.1f);
  l.Direction = {-1.0f, -2.0f, 2.0f};  // not normalized: D3D normalizes it
  std::vector<RefVertex> vs;
  const float normals[][3] = {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {0.6f, 0.8f, 0}, {-0.3f, 0.9f, -0.3f}, {0, 0, 1}, {1, 2, -2}};
  int i = 0;
  for (const auto& n : normals) {
    RefVertex v = at_pixel(8 + 7 * i, 10 + 6 * i, 4.0f + i);
    std::memcpy(v.normal, n, sizeof v.normal);
    vs.push_back(v);
    ++i;
  }
  rs.key.normalize_normals = 1;
  check_points(vs, 1, "directional");
  // The light direction through a rotated view: the same world picture.
  D3DXMATRIX rot;
  D3DXMatrixRotationY(&rot, 0.7f);
  rs.world = to_d3d(rot);
  std::vector<RefVertex> vs2;
  i = 0;
  for (const auto& n : normals) {
    RefVertex v = at_pixel(8 + 7 * i, 10 + 6 * i, 4.0f + i);
    std::memcpy(v.normal, n, sizeof v.normal);
    vs2.push_back(v);
    ++i;
  }
  check_points(vs2, 1, "directional, rotated world");
}

// Mutations caught: attenuation with d instead of d^2 for a2, Range ignored
// (probes beyond 7 units must get ambient-free, diffuse-free colour), the
// light position not taken through the view matrix.
TEST_F(FfpRender, PointLightAttenuationAndRange) {
  lit_setup(rs, kFvfXyz | kFvfNormal);
  rs.key.light_type[0] = kLightPoint;
  rs.key.normalize_normals = 1;
  LightDesc& l = rs.lights[0];
  l.Type = kLightPoint;
  l.Diffuse = cv(1.0f, 0.9f, 0.8f);
  l.Ambient = cv(0.3f, 0.3f, 0.2f);
  l.Position = {1.0f, 3.0f, -1.0f};
  l.Range = 7.0f;
  l.Attenuation0 = 0.4f;
  l.Attenuation1 = 0.1f;
  l.Attenuation2 = 0.05f;
  std::vector<RefVertex> vs;
  int inside = 0, outside = 0;
  for (int i = 0; i < 12; ++i) {
    RefVertex v = at_pixel(5 + 5 * i, 6 + (i * 7) % 50, 2.0f + 1.0f * i);
    // Normal towards the light (world = identity), so N.L = 1 and atten shows.
    double d[3] = {l.Position.x - v.position[0], l.Position.y - v.position[1], l.Position.z - v.position[2]};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int c = 0; c < 3; ++c) v.normal[c] = static_cast<float>(d[c] / len);
    (len > l.Range ? outside : inside)++;
    vs.push_back(v);
  }
  ASSERT_GT(inside, 2);
  ASSERT_GT(outside, 2);
  check_points(vs, 1, "point");
}

// Probes at growing angles from a spot's axis: inside theta/2 (spot = 1),
// between (the falloff power), outside phi/2 (spot = 0). Mutations caught:
// cos(theta) instead of cos(theta/2), falloff exponent ignored, rho taken
// against L instead of -L.
TEST_F(FfpRender, SpotConeInsideBetweenOutside) {
  lit_setup(rs, kFvfXyz | kFvfNormal);
  D3DXMATRIX ident;
  D3DXMatrixIdentity(&ident);
  rs.view = to_d3d(ident);  // camera = world, spot at the eye looking down +z
  rs.key.light_type[0] = kLightSpot;
  LightDesc& l = rs.lights[0];
  l.Type = kLightSpot;
  l.Diffuse = cv(1.0f, 1.0f, 0.9f);
  l.Ambient = cv(0.2f, 0.1f, 0.1f);
  l.Position = {0.0f, 0.0f, 0.0f};
  l.Direction = {0.0f, 0.0f, 1.0f};
  l.Range = 100.0f;
  l.Attenuation0 = 1.0f;
  l.Theta = 20.0f * D3DX_PI / 180.0f;  // inner half angle 10 deg: r < 5.6 px
  l.Phi = 60.0f * D3DX_PI / 180.0f;    // outer half angle 30 deg: r > 18.5 px
  l.Falloff = 2.0f;
  std::vector<RefVertex> vs;
  int in = 0, between = 0, out = 0;
  const int offsets[] = {0, 3, 8, 11, 14, 17, 22, 27};
  for (int r : offsets) {
    RefVertex v = at_pixel(32 + r, 32, 5.0f);
    const double len = std::sqrt(double(v.position[0]) * v.position[0] + double(v.position[1]) * v.position[1] +
                                 double(v.position[2]) * v.position[2]);
    for (int c = 0; c < 3; ++c) v.normal[c] = static_cast<float>(-v.position[c] / len);  // facing the light
    const double rho = v.position[2] / len;
    if (rho > std::cos(l.Theta / 2))
      ++in;
    else if (rho <= std::cos(l.Phi / 2))
      ++out;
    else
      ++between;
    vs.push_back(v);
  }
  ASSERT_GE(in, 2);
  ASSERT_GE(between, 3);
  ASSERT_GE(out, 2);
  check_points(vs, 1, "spot");
}

// Mutations caught: specular added with SPECULARENABLE off, H built from
// (0,0,+1) for the non-local viewer, local viewer using P instead of -P,
// power ignored.
TEST_F(FfpRender, SpecularOnOffLocalViewer) {
  lit_setup(rs, kFvfXyz | kFvfNormal);
  rs.key.light_type[0] = kLightDirectional;
  rs.key.light_type[1] = kLightPoint;
  rs.lights[0].Type = kLightDirectional;
  rs.lights[0].Diffuse = cv(0.4f, 0.3f, 0.3f);
  rs.lights[0].Specular = cv(1.0f, 1.0f, 1.0f);
  rs.lights[0].Direction = {0.2f, -0.3f, 1.0f};
  rs.lights[1].Type = kLightPoint;
  rs.lights[1].Diffuse = cv(0.2f, 0.3f, 0.2f);
  rs.lights[1].Specular = cv(0.6f, 0.8f, 1.0f);
  rs.lights[1].Position = {2.0f, 4.0f, -5.0f};
  rs.lights[1].Range = 50.0f;
  rs.lights[1].Attenuation0 = 1.0f;
  rs.material.Power = 6.0f;
  std::vector<RefVertex> vs;
  for (int i = 0; i < 9; ++i) {
    RefVertex v = at_pixel(6 + 6 * i, 30 + (i % 3) * 8 - 8, 3.0f + 0.5f * i);
    // Normals roughly towards the eye so highlights appear.
    D3DXVECTOR3 n(3.0f - v.position[0] + 0.5f * (i % 3), 2.0f - v.position[1], -6.0f - v.position[2]);
    D3DXVec3Normalize(&n, &n);
    v.normal[0] = n.x;
    v.normal[1] = n.y;
    v.normal[2] = n.z;
    vs.push_back(v);
  }
  for (int spec = 0; spec < 2; ++spec)
    for (int local = 0; local < 2; ++local) {
      rs.key.specular_enable = static_cast<uint8_t>(spec);
      rs.key.local_viewer = static_cast<uint8_t>(local);
      check_points(vs, 1, spec ? (local ? "specular, local viewer" : "specular, infinite viewer") : "specular off");
    }
  // The highlight really contributes (otherwise the test proves nothing).
  rs.key.specular_enable = 1;
  const RefVertexOut o = reference_vertex(rs, vs[4]);
  EXPECT_GT(o.specular[0] + o.specular[1] + o.specular[2], 0.1);
}

// COLORVERTEX: material colours come from the vertex where the sources say so.
// Mutations caught: COLOR1/COLOR2 swapped, a source ignored, alpha from the
// material when DIFFUSEMATERIALSOURCE = COLOR1.
TEST_F(FfpRender, MaterialSourcesFromVertexColours) {
  lit_setup(rs, kFvfXyz | kFvfNormal | kFvfDiffuse | kFvfSpecular);
  rs.key.light_type[0] = kLightDirectional;
  rs.key.specular_enable = 1;
  rs.lights[0].Type = kLightDirectional;
  rs.lights[0].Diffuse = cv(0.7f, 0.7f, 0.7f);
  rs.lights[0].Ambient = cv(0.3f, 0.3f, 0.3f);
  rs.lights[0].Specular = cv(0.5f, 0.5f, 0.5f);
  rs.lights[0].Direction = {0.3f, -0.2f, 1.0f};
  std::vector<RefVertex> vs;
  for (int i = 0; i < 4; ++i) {
    RefVertex v = at_pixel(10 + 12 * i, 20 + 6 * i, 4.0f);
    v.normal[0] = 0.1f * i;
    v.normal[1] = 0.3f;
    v.normal[2] = -1.0f;
    v.diffuse = 0x80C04020u + 0x00081018u * i;
    v.specular = 0x40306090u - 0x00100808u * i;
    vs.push_back(v);
  }
  rs.key.normalize_normals = 1;
  const uint8_t combos[][4] = {{kMcsColor1, kMcsColor2, kMcsMaterial, kMcsMaterial},
                               {kMcsMaterial, kMcsMaterial, kMcsColor1, kMcsColor2},
                               {kMcsColor2, kMcsColor1, kMcsColor2, kMcsColor1},
                               {kMcsColor1, kMcsColor1, kMcsColor1, kMcsMaterial}};
  for (const auto& c : combos) {
    rs.key.diffuse_source = c[0];
    rs.key.specular_source = c[1];
    rs.key.ambient_source = c[2];
    rs.key.emissive_source = c[3];
    rs.key.color_vertex = 1;
    check_points(vs, 1, "material sources");
    rs.key.color_vertex = 0;
    check_points(vs, 1, "material sources, COLORVERTEX off");
  }
  // DIFFUSE present, SPECULAR absent: a COLOR2 source falls back to the
  // material (D3D8), it does not read a default specular colour.
  rs.key.fvf = kFvfXyz | kFvfNormal | kFvfDiffuse;
  rs.key.color_vertex = 1;
  rs.key.ambient_source = kMcsColor2;
  rs.key.specular_source = kMcsColor2;
  check_points(vs, 1, "COLOR2 without SPECULAR");
  const RefVertexOut o = reference_vertex(rs, vs[0]);
  rs.key.ambient_source = kMcsMaterial;
  rs.key.specular_source = kMcsMaterial;
  const RefVertexOut m = reference_vertex(rs, vs[0]);
  EXPECT_GT(o.specular[0] + o.specular[1] + o.specular[2], 0.1);
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(o.specular[c], m.specular[c]) << c;
    EXPECT_EQ(o.diffuse[c], m.diffuse[c]) << c;
  }
}

// LIGHTING on, no normal in the FVF: D3D lights with N = 0 (ambient +
// emissive only). Eight lights of all types at once.
// Mutation caught: normalize() of a zero normal (NaN), lights beyond slot 0 ignored.
TEST_F(FfpRender, NoNormalAndEightLights) {
  lit_setup(rs, kFvfXyz);
  for (int i = 0; i < kMaxLights; ++i) {
    const uint8_t type = static_cast<uint8_t>(1 + i % 3);
    rs.key.light_type[i] = type;
    LightDesc& l = rs.lights[i];
    l.Type = type;
    l.Ambient = cv(0.03f * i, 0.02f, 0.01f * (8 - i));
    l.Diffuse = cv(0.1f, 0.1f, 0.1f);
    l.Position = {float(i), 1.0f, -2.0f};
    l.Direction = {0.0f, -1.0f, 1.0f};
    l.Range = 40.0f;
    l.Attenuation0 = 1.0f;
    l.Theta = 1.0f;
    l.Phi = 2.0f;
    l.Falloff = 1.0f;
  }
  std::vector<RefVertex> vs;
  for (int i = 0; i < 6; ++i) vs.push_back(at_pixel(5 + 10 * i, 40, 3.0f + i));
  check_points(vs, 1, "no normal");
  rs.key.fvf = kFvfXyz | kFvfNormal;
  for (RefVertex& v : vs) {
    v.normal[0] = 0.2f;
    v.normal[1] = 0.9f;
    v.normal[2] = -0.3f;
  }
  check_points(vs, 1, "eight lights");
}

// Non-uniform world scale: NORMALIZENORMALS off keeps the inverse-transpose
// normal's length (D3D does not renormalize), on renormalizes.
// Then a D3DXMatrixReflect world. Mutation caught: the generator normalizing
// unconditionally, or using the world matrix itself for normals.
TEST_F(FfpRender, NormalMatrixAndNormalizeNormals) {
  lit_setup(rs, kFvfXyz | kFvfNormal);
  D3DXMATRIX s;
  D3DXMatrixScaling(&s, 2.0f, 0.5f, 1.5f);  // det 1.5: the 1/det matters
  rs.world = to_d3d(s);
  rs.key.light_type[0] = kLightDirectional;
  rs.lights[0].Type = kLightDirectional;
  rs.lights[0].Diffuse = cv(0.5f, 0.5f, 0.5f);
  rs.lights[0].Direction = {-0.5f, -1.0f, 0.5f};
  std::vector<RefVertex> vs;
  for (int i = 0; i < 5; ++i) {
    RefVertex v = at_pixel(8 + 11 * i, 50 - 8 * i, 5.0f);
    v.normal[0] = 0.5f - 0.2f * i;
    v.normal[1] = 0.7f;
    v.normal[2] = -0.5f;
    vs.push_back(v);
  }
  rs.key.normalize_normals = 0;
  check_points(vs, 1, "normalize off");
  rs.key.normalize_normals = 1;
  check_points(vs, 1, "normalize on");
  // A mirror's world (D3DXMatrixReflect, det -1): normals reflect with the geometry.
  D3DXMATRIX r;
  const D3DXPLANE plane(0.3f, 1.0f, 0.2f, -1.0f);
  D3DXMatrixReflect(&r, &plane);
  rs.world = to_d3d(r);
  std::vector<RefVertex> rv;
  for (int i = 0; i < 5; ++i) {
    RefVertex v = at_pixel(8 + 11 * i, 50 - 8 * i, 5.0f);
    v.normal[0] = 0.5f - 0.2f * i;
    v.normal[1] = -0.7f;
    v.normal[2] = 0.5f;
    rv.push_back(v);
  }
  check_points(rv, 1, "reflected world");
}

// Every op with every argument (TEXTURE, DIFFUSE, CURRENT, TFACTOR, SPECULAR,
// each plain, COMPLEMENT, ALPHAREPLICATE, both) in both stages, for colour and
// alpha. Mutations caught: any op formula (2X without the 2, ADD unclamped),
// CURRENT in stage 0 not being diffuse, a modifier applied to the wrong arg,
// stage 1 reading stage 0's texture.
TEST_F(FfpRender, TextureOpsWithEveryArgument) {
  rs.key.fvf = kFvfXyz | kFvfDiffuse | kFvfSpecular | kFvfTex1;
  rs.tfactor = 0x60308050u;
  set_textures_1x1(0xC0A06020u, 0x4050C090u);
  RefVertex v = at_pixel(20, 30, 4.0f);
  v.diffuse = 0x80408060u;
  v.specular = 0x30201040u;
  v.texcoord[0][0] = v.texcoord[0][1] = 0.5f;
  const uint8_t ops[] = {kTopSelectArg1, kTopSelectArg2, kTopModulate, kTopModulate2x, kTopModulate4x, kTopAdd};
  const uint8_t sels[] = {kTaTexture, kTaDiffuse, kTaCurrent, kTaTFactor, kTaSpecular};
  const uint8_t mods[] = {0, kTaComplement, kTaAlphaReplicate, kTaComplement | kTaAlphaReplicate};
  int draws = 0;
  for (int stage = 0; stage < 2; ++stage)
    for (uint8_t op : ops)
      for (uint8_t sel : sels)
        for (uint8_t mod : mods)
          for (int which = 0; which < 2; ++which) {
            rs.key = default_key();
            rs.key.fvf = kFvfXyz | kFvfDiffuse | kFvfSpecular | kFvfTex1;
            rs.key.lighting = 0;
            rs.key.stage[0].texture_bound = rs.key.stage[1].texture_bound = 1;
            rs.key.stage[1].texcoord_index = 0;
            rs.key.stage[0].color_op = kTopModulate;
            rs.key.stage[0].alpha_op = kTopModulate;
            if (stage == 1) {
              rs.key.stage[1].color_op = kTopAdd;
              rs.key.stage[1].alpha_op = kTopAdd;
            }
            FfpStageKey& st = rs.key.stage[stage];
            const uint8_t arg = static_cast<uint8_t>(sel | mod);
            st.color_op = op;
            st.alpha_op = ops[(&op - ops + 2) % 6];
            (which == 0 ? st.color_arg1 : st.color_arg2) = arg;
            (which == 0 ? st.alpha_arg2 : st.alpha_arg1) = arg;
            check_points({v}, 1, ("stage " + std::to_string(stage) + " op " + std::to_string(op) + " arg " +
                                  std::to_string(arg) + (which ? " as arg2" : " as arg1")).c_str());
            ++draws;
            if (HasFatalFailure()) return;
          }
  EXPECT_EQ(draws, 2 * 6 * 5 * 4 * 2);
}

// D3D8: a stage that reads D3DTA_TEXTURE with no texture bound passes CURRENT
// through; DISABLE ends the cascade; SPECULARENABLE adds the specular colour
// after the stages. Mutation caught: sampling unit 0 anyway (black), stage 1
// still applied after stage 0 DISABLE, specular added before the stages.
TEST_F(FfpRender, UnboundTextureDisableAndSpecularAdd) {
  rs.key.fvf = kFvfXyz | kFvfDiffuse | kFvfSpecular | kFvfTex1;
  set_textures_1x1(0xFF0000FFu, 0xFF00FF00u);
  RefVertex v = at_pixel(40, 12, 4.0f);
  v.diffuse = 0x80604020u;
  v.specular = 0x00303030u;
  rs.key.stage[0].texture_bound = 0;  // default MODULATE(TEXTURE, CURRENT)
  check_points({v}, 0, "unbound texture");
  EXPECT_EQ(pixel(40, 12), 0x80604020u);
  rs.key.specular_enable = 1;
  check_points({v}, 0, "specular add");
  EXPECT_EQ(pixel(40, 12), 0x80907050u);
  rs.key.stage[0].texture_bound = 1;
  rs.key.stage[0].color_op = kTopDisable;
  rs.key.stage[1].color_op = kTopSelectArg1;
  rs.key.stage[1].texture_bound = 1;
  check_points({v}, 0, "stage 0 disabled");
  EXPECT_EQ(pixel(40, 12), 0x80907050u);
}

// The mirror's projective texturing: TEXCOORDINDEX = CAMERASPACEPOSITION,
// D3DTS_TEXTURE0 = T, COUNT4 | PROJECTED. Texels computed by hand:
// T rows: (0.25,0,0,0), (0,-0.25,0,0), (0.5,0.5,0,1), (0.5,0,0,0), so
// (x,y,z,1)*T = (0.25x + 0.5z + 0.5, -0.25y + 0.5z, 0, z) and
// u = (0.25x + 0.5z + 0.5)/z, v = (-0.25y + 0.5z)/z.
//   camera (1, -0.5, 2):   u = 1.75/2 = 0.875 -> column 3, v = 1.125/2 = 0.5625 -> row 2
//   camera (-1.5, 1.5, 2): u = 1.125/2 = 0.5625 -> column 2, v = 0.625/2 = 0.3125 -> row 1
// Mutations caught: the camera position fed as (x,y,z,0) (row 3 lost: columns
// 2 and 1), division by the 3rd element (z = 0: garbage), no division at all,
// texture matrix transposed.
TEST_F(FfpRender, ProjectiveTexturingCameraSpacePositionCount4Projected) {
  D3DXMATRIX ident;
  D3DXMatrixIdentity(&ident);
  rs.view = to_d3d(ident);
  rs.key.fvf = kFvfXyz | kFvfDiffuse;
  rs.key.stage[0].texture_bound = 1;
  rs.key.stage[0].color_op = kTopSelectArg1;
  rs.key.stage[0].alpha_op = kTopSelectArg1;
  std::string err;
  ASSERT_TRUE(set_texcoord_index(rs.key.stage[0], kTciCameraSpacePosition, &err));
  ASSERT_TRUE(set_texture_transform_flags(rs.key.stage[0], kTtffCount4 | kTtffProjected, &err));
  std::vector<uint32_t> texels(16);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) texels[row * 4 + col] = 0xFF000011u | (uint32_t(col * 60) << 16) | (uint32_t(row * 60) << 8);
  tex[0] = make_texture(4, 4, texels);
  D3DMATRIX t;
  std::memset(&t, 0, sizeof t);
  t._11 = 0.25f;
  t._22 = -0.25f;
  t._31 = 0.5f;
  t._32 = 0.5f;
  t._34 = 1.0f;
  t._41 = 0.5f;
  rs.texture_matrix[0] = t;
  // Camera (1,-0.5,2): x/z = 0.5 -> D3D pixel 32 + 16 = 48; y/z = -0.25 -> pixel 32 + 8 = 40.
  // Camera (-1.5,1.5,2): pixel (8, 8).
  RefVertex a, b;
  std::memset(&a, 0, sizeof a);
  std::memset(&b, 0, sizeof b);
  a.position[0] = 1.0f;  a.position[1] = -0.5f; a.position[2] = 2.0f;
  b.position[0] = -1.5f; b.position[1] = 1.5f;  b.position[2] = 2.0f;
  a.diffuse = b.diffuse = 0xFFFFFFFFu;
  target->clear(kBackground);
  draw(GL_POINTS, {a, b});
  EXPECT_EQ(hex(pixel(48, 40)), hex(texels[2 * 4 + 3])) << "camera (1,-0.5,2) -> texel column 3, row 2";
  EXPECT_EQ(hex(pixel(8, 8)), hex(texels[1 * 4 + 2])) << "camera (-1.5,1.5,2) -> texel column 2, row 1";
  // The reference agrees with the hand values.
  const auto uva = reference_texcoord(reference_vertex(rs, a), 0);
  EXPECT_DOUBLE_EQ(uva[0], 0.875);
  EXPECT_DOUBLE_EQ(uva[1], 0.5625);
  // COUNT3 | PROJECTED divides by the 3rd element: move q into column 2.
  t._34 = 0.0f;
  t._33 = 1.0f;
  rs.texture_matrix[0] = t;
  ASSERT_TRUE(set_texture_transform_flags(rs.key.stage[0], kTtffCount3 | kTtffProjected, &err));
  target->clear(kBackground);
  draw(GL_POINTS, {a, b});
  EXPECT_EQ(hex(pixel(48, 40)), hex(texels[2 * 4 + 3])) << "COUNT3|PROJECTED";
  EXPECT_EQ(hex(pixel(8, 8)), hex(texels[1 * 4 + 2])) << "COUNT3|PROJECTED";
}

// A 2D texcoord enters the texture matrix as (u, v, 1, 0): rows 3 (_31,_32)
// translate it, row 4 does not (the well-known D3D quirk).
// (0.1, 0.2) with _31 = 0.5, _32 = 0.25, _41 = _42 = 0.3:
//   u = 0.6 -> column 2, v = 0.45 -> row 1 (4x4 texture).
// Mutation caught: padding as (u, v, 0, 1) (GL's convention) gives u = 0.4,
// v = 0.5 -> column 1, row 2.
TEST_F(FfpRender, TwoDimensionalCoordinatesTranslateByThirdRow) {
  rs.key.fvf = kFvfXyz | kFvfTex1;
  rs.key.stage[0].texture_bound = 1;
  rs.key.stage[0].color_op = kTopSelectArg1;
  rs.key.stage[0].alpha_op = kTopSelectArg1;
  std::string err;
  ASSERT_TRUE(set_texture_transform_flags(rs.key.stage[0], kTtffCount2, &err));
  std::vector<uint32_t> texels(16);
  for (int i = 0; i < 16; ++i) texels[i] = 0xFF000000u | uint32_t(i * 16) << 16 | uint32_t(255 - i * 16);
  tex[0] = make_texture(4, 4, texels);
  D3DMATRIX t;
  std::memset(&t, 0, sizeof t);
  t._11 = t._22 = t._33 = t._44 = 1.0f;
  t._31 = 0.5f;
  t._32 = 0.25f;
  t._41 = 0.3f;
  t._42 = 0.3f;
  rs.texture_matrix[0] = t;
  RefVertex v = at_pixel(30, 30, 4.0f);
  v.texcoord[0][0] = 0.1f;
  v.texcoord[0][1] = 0.2f;
  target->clear(kBackground);
  draw(GL_POINTS, {v});
  EXPECT_EQ(hex(pixel(30, 30)), hex(texels[1 * 4 + 2]));
}

// ALPHAREF compared with the 8-bit alpha. Probes with alpha 0x7F, 0x80, 0x81
// against ALPHAREF 0x80 for every D3DCMPFUNC.
// Mutation caught: comparing alpha with ref/255 in float without rounding
// (0x80 EQUAL fails), LESS/LESSEQUAL swapped, test applied before the stages.
TEST_F(FfpRender, AlphaTestEveryFunc) {
  rs.key.fvf = kFvfXyz | kFvfDiffuse;
  rs.key.alpha_test_enable = 1;
  rs.alpha_ref = 0x80;
  std::vector<RefVertex> vs;
  const uint32_t alphas[] = {0x7F, 0x80, 0x81};
  for (int i = 0; i < 3; ++i) {
    RefVertex v = at_pixel(16 + 16 * i, 32, 4.0f);
    v.diffuse = (alphas[i] << 24) | 0x00336699u;
    vs.push_back(v);
  }
  const bool expect_drawn[9][3] = {{}, {false, false, false}, {true, false, false}, {false, true, false},
                                   {true, true, false}, {false, false, true}, {true, false, true},
                                   {false, true, true}, {true, true, true}};
  for (uint8_t f = kCmpNever; f <= kCmpAlways; ++f) {
    rs.key.alpha_func = f;
    check_points(vs, 0, ("alpha func " + std::to_string(f)).c_str());
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(pixel(16 + 16 * i, 32) != kBackground, expect_drawn[f][i]) << "func " << int(f) << " alpha " << alphas[i];
  }
}

// A world-space clip plane halves a quad, also under a reflected (det -1) world.
// Model: a red quad at model x < 0, a green one at x > 0, both at z = 0.
// Plane (1,0,0,0): keep world x >= 0.
//   world = I:            right half green, left half clipped.
//   world = D3DXMatrixReflect(x = 0) = scale(-1,1,1): red is now at world x > 0: right half red.
// Mutation caught: planes applied to model-space (or camera-space) positions,
// the plane sign flipped (keeping dot < 0).
TEST_F(FfpRender, ClipPlaneHalvesQuadInWorldSpace) {
  D3DXMATRIX view;
  const D3DXVECTOR3 eye(0.0f, 0.0f, -10.0f), at(0.0f, 0.0f, 0.0f), up(0.0f, 1.0f, 0.0f);
  D3DXMatrixLookAtLH(&view, &eye, &at, &up);
  rs.view = to_d3d(view);
  rs.key.fvf = kFvfXyz | kFvfDiffuse;
  rs.key.clip_plane_mask = 1;
  rs.clip_planes[0][0] = 1.0f;
  auto quad = [](float x0, float x1, uint32_t c) {
    std::vector<RefVertex> q(6);
    const float xs[6] = {x0, x1, x0, x0, x1, x1}, ys[6] = {-20, -20, 20, 20, -20, 20};
    for (int i = 0; i < 6; ++i) {
      std::memset(&q[i], 0, sizeof q[i]);
      q[i].position[0] = xs[i];
      q[i].position[1] = ys[i];
      q[i].diffuse = c;
    }
    return q;
  };
  std::vector<RefVertex> vs = quad(-20, 0, 0xFFFF0000u), green = quad(0, 20, 0xFF00FF00u);
  vs.insert(vs.end(), green.begin(), green.end());
  for (int reflected = 0; reflected < 2; ++reflected) {
    D3DXMATRIX w;
    const D3DXPLANE mirror(1.0f, 0.0f, 0.0f, 0.0f);  // the plane x = 0
    if (reflected)
      D3DXMatrixReflect(&w, &mirror);  // = scale(-1, 1, 1), det -1
    else
      D3DXMatrixIdentity(&w);
    rs.world = to_d3d(w);
    target->clear(kBackground);
    draw(GL_TRIANGLES, vs);
    const uint32_t right = reflected ? 0xFFFF0000u : 0xFF00FF00u;
    for (int y : {5, 32, 58}) {
      EXPECT_EQ(hex(pixel(10, y)), hex(kBackground)) << "left half must be clipped, reflected=" << reflected;
      EXPECT_EQ(hex(pixel(54, y)), hex(right)) << "right half, reflected=" << reflected;
      EXPECT_EQ(hex(pixel(33, y)), hex(right)) << "just right of the plane";
      EXPECT_EQ(hex(pixel(30, y)), hex(kBackground)) << "just left of the plane";
    }
  }
  // A plane with d: keep y >= 2 (world), i.e. (0, 1, 0, -2).
  D3DXMATRIX ident;
  D3DXMatrixIdentity(&ident);
  rs.world = to_d3d(ident);
  rs.clip_planes[0][0] = 0.0f;
  rs.clip_planes[0][1] = 1.0f;
  rs.clip_planes[0][3] = -2.0f;
  target->clear(kBackground);
  draw(GL_TRIANGLES, vs);
  // World y = 2 at z = 0 from 10 units with a 90 degree fov: pixel row 32 - 32 * 0.2 = 25.6.
  EXPECT_NE(pixel(54, 20), kBackground);
  EXPECT_EQ(pixel(54, 30), kBackground);
}

// XYZRHW: x, y are D3D render-target pixels (row 0 = top), independent of the
// viewport's X, Y; rhw = 1/w. A point at (10, 20) lands on pixel (10, 20) for
// both y_flip conventions. Mutation caught: the half-pixel shift applied with
// the wrong sign (lands on 9 or 19), the viewport offset added twice, the y
// axis not inverted.
TEST_F(FfpRender, PretransformedPointLandsOnItsPixel) {
  rs.key.fvf = kFvfXyzRhw | kFvfDiffuse;
  RefVertex v;
  std::memset(&v, 0, sizeof v);
  v.position[0] = 10.0f;
  v.position[1] = 20.0f;
  v.position[2] = 0.5f;
  v.position[3] = 0.25f;
  v.diffuse = 0xFF2040C0u;
  for (float flip : {-1.0f, 1.0f})
    for (int vp = 0; vp < 2; ++vp) {
      y_flip = flip;
      rs.viewport = vp ? D3DVIEWPORT8{6, 4, 50, 40, 0.0f, 1.0f} : D3DVIEWPORT8{0, 0, kW, kH, 0.0f, 1.0f};
      target->clear(kBackground);
      draw(GL_POINTS, {v});
      EXPECT_EQ(hex(pixel(10, 20)), hex(v.diffuse)) << "y_flip " << flip << " viewport " << vp;
      EXPECT_EQ(pixel(9, 20), kBackground);
      EXPECT_EQ(pixel(10, 19), kBackground);
      EXPECT_EQ(pixel(10, 21), kBackground);
      // GL memory row of D3D row 20: 20 upside down, 43 otherwise.
      EXPECT_EQ(target->argb_at(10, flip < 0 ? 20 : kH - 1 - 20), v.diffuse);
    }
}

// Transformed probes on both y conventions land where the reference says
// (check_points asserts each lands on its D3D pixel).
TEST_F(FfpRender, TransformedPointsBothYConventions) {
  rs.key.fvf = kFvfXyz | kFvfDiffuse;
  std::vector<RefVertex> vs;
  for (int i = 0; i < 5; ++i) {
    RefVertex v = at_pixel(3 + 13 * i, 60 - 14 * i, 2.0f + i);
    v.diffuse = 0xFF102030u + 0x00203010u * i;
    vs.push_back(v);
  }
  for (float flip : {-1.0f, 1.0f}) {
    y_flip = flip;
    check_points(vs, 0, flip < 0 ? "upside down" : "upright");
  }
}

// D3DSHADE_FLAT: the whole triangle takes the first vertex's colours (with
// glProvokingVertex(GL_FIRST_VERTEX_CONVENTION)); GOURAUD interpolates.
// Mutation caught: `flat` missing, or the last vertex's colour used.
TEST_F(FfpRender, FlatShadingUsesFirstVertex) {
  rs.key.fvf = kFvfXyzRhw | kFvfDiffuse | kFvfSpecular;
  rs.key.specular_enable = 1;
  std::vector<RefVertex> tri(3);
  const float pos[3][2] = {{4, 4}, {60, 8}, {8, 60}};
  const uint32_t cols[3] = {0xFF402010u, 0xFF10C020u, 0xFF2010C0u};
  for (int i = 0; i < 3; ++i) {
    std::memset(&tri[i], 0, sizeof tri[i]);
    tri[i].position[0] = pos[i][0];
    tri[i].position[1] = pos[i][1];
    tri[i].position[2] = 0.5f;
    tri[i].position[3] = 1.0f;
    tri[i].diffuse = cols[i];
    tri[i].specular = 0x00101010u * (i + 1);
  }
  rs.key.flat_shade = 1;
  target->clear(kBackground);
  draw(GL_TRIANGLES, tri);
  for (int p : {6, 12, 20, 30})
    EXPECT_EQ(hex(pixel(p, 10)), hex(0xFF503020u)) << "flat: first vertex diffuse + specular";
  rs.key.flat_shade = 0;
  target->clear(kBackground);
  draw(GL_TRIANGLES, tri);
  EXPECT_NE(pixel(30, 10), 0xFF503020u);
}

// Linear vertex fog on camera-space z: f = (end - z)/(end - start), clamped.
// Probes before start, between, after end. Mutation caught: fog on the
// distance instead of z (probes are off-axis), f and 1-f swapped, fog
// applied to alpha.
TEST_F(FfpRender, LinearVertexFog) {
  rs.key.fvf = kFvfXyz | kFvfDiffuse;
  rs.key.vertex_fog = 1;
  rs.fog_start = 4.0f;
  rs.fog_end = 12.0f;
  rs.fog_color = 0xFF8040C0u;
  std::vector<RefVertex> vs;
  const float zs[] = {2.0f, 5.0f, 7.5f, 10.0f, 14.0f};
  for (int i = 0; i < 5; ++i) {
    RefVertex v = at_pixel(6 + 12 * i, 8 + 10 * i, zs[i]);
    v.diffuse = 0x80103060u;
    vs.push_back(v);
  }
  check_points(vs, 1, "fog");
  EXPECT_EQ(pixel(6, 8), 0x80103060u);  // z < start: no fog
  EXPECT_EQ(pixel(54, 48) & 0x00FFFFFFu, 0x008040C0u);  // z > end: fog colour
}

// The winding rule the device must use: D3D's front faces are clockwise on
// screen. y_flip = +1 keeps the picture upright in GL window space, so D3D's
// CW is GL's CW (glFrontFace(GL_CW)); y_flip = -1 mirrors it vertically, so
// D3D's CW arrives as GL's CCW (glFrontFace(GL_CCW)). With glCullFace(GL_BACK)
// D3DCULL_CCW (the default) then culls what D3D culls. A det -1 world needs
// nothing extra: the geometry itself flips, as in D3D.
// Mutation caught: the front-face rule inverted for either y convention.
TEST_F(FfpRender, FrontFaceRuleForBothYConventions) {
  rs.key.fvf = kFvfXyzRhw | kFvfDiffuse;
  auto tri = [](bool clockwise) {
    std::vector<RefVertex> t(3);
    const float cw[3][2] = {{8, 8}, {56, 8}, {8, 56}};  // top-left, top-right, bottom-left: CW on screen
    for (int i = 0; i < 3; ++i) {
      const int j = clockwise ? i : (3 - i) % 3;
      std::memset(&t[i], 0, sizeof t[i]);
      t[i].position[0] = cw[j][0];
      t[i].position[1] = cw[j][1];
      t[i].position[2] = 0.5f;
      t[i].position[3] = 1.0f;
      t[i].diffuse = 0xFF30C060u;
    }
    return t;
  };
  gl.Enable(GL_CULL_FACE);
  gl.CullFace(GL_BACK);
  for (float flip : {-1.0f, 1.0f}) {
    y_flip = flip;
    gl.FrontFace(flip < 0 ? GL_CCW : GL_CW);
    for (int cw = 0; cw < 2; ++cw) {
      target->clear(kBackground);
      draw(GL_TRIANGLES, tri(cw != 0));
      EXPECT_EQ(pixel(16, 16) != kBackground, cw != 0) << "y_flip " << flip << (cw ? " CW" : " CCW");
    }
  }
  gl.Disable(GL_CULL_FACE);
  gl.FrontFace(GL_CCW);
}

// TCI_CAMERASPACENORMAL with no transform: (u, v) = the camera-space normal's
// x, y. View = identity, normal (0.64, 0.48, -0.6) (unit, NORMALIZENORMALS on):
// u = 0.64 -> column 2, v = 0.48 -> row 1 of a 4x4 texture.
// Mutation caught: the unnormalized normal used (world scale 2 makes |n| = 0.5
// before normalizing: u = 0.32 -> column 1, v = 0.24 -> row 0), NORMALIZENORMALS
// dropped from the key when LIGHTING is off.
TEST_F(FfpRender, CameraSpaceNormalTexCoords) {
  D3DXMATRIX ident, s;
  D3DXMatrixIdentity(&ident);
  D3DXMatrixScaling(&s, 2.0f, 2.0f, 2.0f);
  rs.view = to_d3d(ident);
  rs.world = to_d3d(s);
  rs.key.fvf = kFvfXyz | kFvfNormal;
  rs.key.normalize_normals = 1;
  rs.key.stage[0].texture_bound = 1;
  rs.key.stage[0].color_op = kTopSelectArg1;
  rs.key.stage[0].alpha_op = kTopSelectArg1;
  std::string err;
  ASSERT_TRUE(set_texcoord_index(rs.key.stage[0], kTciCameraSpaceNormal, &err));
  std::vector<uint32_t> texels(16);
  for (int i = 0; i < 16; ++i) texels[i] = 0xFF000000u | uint32_t(i * 16 + 8) << 8 | uint32_t(i * 13);
  tex[0] = make_texture(4, 4, texels);
  RefVertex v = at_pixel(20, 44, 3.0f);
  v.normal[0] = 0.64f;
  v.normal[1] = 0.48f;
  v.normal[2] = -0.6f;
  target->clear(kBackground);
  draw(GL_POINTS, {v});
  EXPECT_EQ(hex(pixel(20, 44)), hex(texels[1 * 4 + 2]));
  const auto uv = reference_texcoord(reference_vertex(rs, v), 0);
  EXPECT_NEAR(uv[0], 0.64, 1e-6);
  EXPECT_NEAR(uv[1], 0.48, 1e-6);
}

// Pre-transformed vertices with FOGENABLE take the fog factor from the
// specular alpha. Mutation caught: computing z-based fog for XYZRHW.
TEST_F(FfpRender, PretransformedFogFromSpecularAlpha) {
  rs.key.fvf = kFvfXyzRhw | kFvfDiffuse | kFvfSpecular;
  rs.key.vertex_fog = 1;
  rs.fog_color = 0xFF00FF80u;
  rs.fog_start = 0.0f;
  rs.fog_end = 1.0f;
  std::vector<RefVertex> vs;
  const uint32_t fogs[] = {0xFF, 0xC0, 0x40, 0x00};
  for (int i = 0; i < 4; ++i) {
    RefVertex v;
    std::memset(&v, 0, sizeof v);
    v.position[0] = 10.0f + 12.0f * i;
    v.position[1] = 30.0f;
    v.position[2] = 0.9f;  // z-based fog would be nearly full
    v.position[3] = 1.0f;
    v.diffuse = 0xFF8020C0u;
    v.specular = fogs[i] << 24;
    vs.push_back(v);
  }
  check_points(vs, 1, "rhw fog");
  EXPECT_EQ(pixel(10, 30), 0xFF8020C0u);
  EXPECT_EQ(pixel(46, 30), 0xFF00FF80u);
  // Transformed vertices with FOGVERTEXMODE NONE: the same rule, even lit
  // (the factor is the input specular alpha, not the lit specular).
  rs.key.fvf = kFvfXyz | kFvfNormal | kFvfDiffuse | kFvfSpecular;
  rs.key.lighting = 1;
  rs.key.vertex_fog = kVertexFogSpecularAlpha;
  rs.material.Ambient = cv(0.5f, 0.5f, 0.5f);
  rs.ambient = 0xFFFFFFFFu;
  std::vector<RefVertex> ts;
  for (int i = 0; i < 4; ++i) {
    RefVertex v = at_pixel(10 + 12 * i, 40, 5.0f);
    v.specular = fogs[i] << 24;
    v.normal[2] = -1.0f;
    ts.push_back(v);
  }
  check_points(ts, 1, "FOGVERTEXMODE NONE");
}

// Everything at once on one probe: lit (point + spot + directional, specular,
// local viewer, vertex diffuse as material), two textured stages, TFACTOR,
// specular add, fog, alpha test passing.
TEST_F(FfpRender, CompositeLitTexturedFogged) {
  lit_setup(rs, kFvfXyz | kFvfNormal | kFvfDiffuse | kFvfTex1);
  rs.key.specular_enable = 1;
  rs.key.normalize_normals = 1;
  rs.key.light_type[0] = kLightPoint;
  rs.key.light_type[1] = kLightSpot;
  rs.key.light_type[2] = kLightDirectional;
  for (int i = 0; i < 3; ++i) {
    LightDesc& l = rs.lights[i];
    l.Type = rs.key.light_type[i];
    l.Diffuse = cv(0.3f + 0.1f * i, 0.3f, 0.2f);
    l.Specular = cv(0.4f, 0.4f, 0.4f);
    l.Ambient = cv(0.05f, 0.05f, 0.1f);
    l.Position = {2.0f, 3.0f, -4.0f};
    l.Direction = {-0.2f, -0.3f, 1.0f};
    l.Range = 30.0f;
    l.Attenuation0 = 0.8f;
    l.Attenuation1 = 0.05f;
    l.Theta = 0.6f;
    l.Phi = 1.8f;
    l.Falloff = 1.0f;
  }
  rs.key.stage[0].texture_bound = rs.key.stage[1].texture_bound = 1;
  rs.key.stage[1].texcoord_index = 0;
  rs.key.stage[1].color_op = kTopModulate2x;
  rs.key.stage[1].color_arg1 = kTaTFactor;
  rs.key.stage[1].alpha_op = kTopModulate;
  rs.tfactor = 0xC0A0B0E0u;
  rs.key.vertex_fog = 1;
  rs.fog_start = 2.0f;
  rs.fog_end = 20.0f;
  rs.fog_color = 0xFF304050u;
  rs.key.alpha_test_enable = 1;
  rs.key.alpha_func = kCmpGreater;
  rs.alpha_ref = 0x10;
  set_textures_1x1(0xE0C08060u, 0xFF90A0B0u);
  std::vector<RefVertex> vs;
  for (int i = 0; i < 6; ++i) {
    RefVertex v = at_pixel(6 + 10 * i, 14 + 7 * i, 3.0f + 1.5f * i);
    v.normal[0] = 0.2f * i - 0.5f;
    v.normal[1] = 0.8f;
    v.normal[2] = -0.6f;
    v.diffuse = 0xD0806040u + 0x00101010u * i;
    v.texcoord[0][0] = v.texcoord[0][1] = 0.5f;
    vs.push_back(v);
  }
  check_points(vs, 1, "composite");
}

// Gouraud: a lit triangle's interior is the barycentric blend of the
// reference vertex colours (perspective-correct). Probes at the centroid of a
// screen-aligned triangle at constant depth (so perspective-correct and
// screen-linear interpolation agree).
// Mutation caught: lighting moved to the fragment shader (per-pixel), or the
// vertex colours not interpolated.
TEST_F(FfpRender, GouraudInterpolatesVertexLighting) {
  lit_setup(rs, kFvfXyz | kFvfNormal);
  D3DXMATRIX ident;
  D3DXMatrixIdentity(&ident);
  rs.view = to_d3d(ident);
  rs.key.light_type[0] = kLightPoint;
  rs.lights[0].Type = kLightPoint;
  rs.lights[0].Diffuse = cv(1.0f, 0.9f, 0.7f);
  rs.lights[0].Position = {0.0f, 0.0f, 2.0f};
  rs.lights[0].Range = 50.0f;
  rs.lights[0].Attenuation0 = 0.2f;
  rs.lights[0].Attenuation2 = 0.3f;
  std::vector<RefVertex> tri = {at_pixel(2, 2, 4.0f), at_pixel(62, 2, 4.0f), at_pixel(2, 62, 4.0f)};
  for (RefVertex& v : tri) {
    v.normal[0] = 0.0f;
    v.normal[1] = 0.0f;
    v.normal[2] = -1.0f;
  }
  target->clear(kBackground);
  draw(GL_TRIANGLES, tri);
  // Barycentric weights of D3D pixel (12, 22): x = 2 + 60*b1, y = 2 + 60*b2.
  const double b1 = 10.0 / 60.0, b2 = 20.0 / 60.0, b0 = 1.0 - b1 - b2;
  Vec4d blend{0, 0, 0, 0};
  for (int c = 0; c < 4; ++c)
    blend[c] = b0 * reference_vertex(rs, tri[0]).diffuse[c] + b1 * reference_vertex(rs, tri[1]).diffuse[c] +
               b2 * reference_vertex(rs, tri[2]).diffuse[c];
  // The three vertices differ a lot; a per-pixel evaluation would not match.
  const RefVertexOut mid = reference_vertex(rs, at_pixel(12, 22, 4.0f));
  EXPECT_GT(std::fabs(mid.diffuse[0] - blend[0]) + std::fabs(mid.diffuse[2] - blend[2]), 0.03);
  EXPECT_TRUE(close(pixel(12, 22), argb_of(blend), 2)) << hex(pixel(12, 22)) << " vs " << hex(argb_of(blend));
}
