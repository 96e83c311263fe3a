// ffp_reference.cpp - D3D8 fixed-function equations in double (see
// docs/fixed-function.md for the sources of each formula).
#include "ffp_reference.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace d3dx_compat {
namespace ffp {

namespace {

using Vec3d = std::array<double, 3>;

Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3d add(const Vec3d& a, const Vec3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3d scale(const Vec3d& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double length(const Vec3d& a) { return std::sqrt(dot(a, a)); }
Vec3d normalize(const Vec3d& a) {
  const double l = length(a);
  return l > 0.0 ? scale(a, 1.0 / l) : a;
}
Vec3d mul3(const Vec3d& a, const Vec3d& b) { return {a[0] * b[0], a[1] * b[1], a[2] * b[2]}; }
double sat(double x) { return std::min(1.0, std::max(0.0, x)); }
Vec4d sat4(const Vec4d& v) { return {sat(v[0]), sat(v[1]), sat(v[2]), sat(v[3])}; }

// D3D row vector times matrix: r[c] = sum_k v[k] m[k][c].
Vec4d transform(const Vec4d& v, const D3DMATRIX& m) {
  Vec4d r{};
  for (int c = 0; c < 4; ++c) {
    double s = 0.0;
    for (int k = 0; k < 4; ++k) s += v[k] * static_cast<double>(m.m[k][c]);
    r[c] = s;
  }
  return r;
}
// Direction (w = 0) through the upper 3x3.
Vec3d transform_dir(const Vec3d& v, const D3DMATRIX& m) {
  const Vec4d r = transform({v[0], v[1], v[2], 0.0}, m);
  return {r[0], r[1], r[2]};
}
Vec3d xyz(const Vec4d& v) { return {v[0], v[1], v[2]}; }
Vec3d vec3(const Vector3& v) { return {v.x, v.y, v.z}; }
Vec3d rgb(const ColorValue& c) { return {c.r, c.g, c.b}; }
Vec4d rgba(const ColorValue& c) { return {c.r, c.g, c.b, c.a}; }

// M = A*B (D3D convention: apply A first).
D3DMATRIX multiply(const D3DMATRIX& a, const D3DMATRIX& b) {
  D3DMATRIX r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += static_cast<double>(a.m[i][k]) * b.m[k][j];
      r.m[i][j] = static_cast<float>(s);
    }
  return r;
}

// The inverse of the upper-left N x N of `wv` by Gauss-Jordan with partial
// pivoting (an independent route from ffp_uniforms' 3x3 cofactors); false when
// it is singular.
template <int N>
bool invert_upper_left(const D3DMATRIX& wv, double inv[N][N]) {
  double a[N][2 * N];
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < 2 * N; ++c) a[r][c] = c < N ? static_cast<double>(wv.m[r][c]) : (c - N == r ? 1.0 : 0.0);
  for (int c = 0; c < N; ++c) {
    int p = c;
    for (int r = c + 1; r < N; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[p][c])) p = r;
    if (a[p][c] == 0.0) return false;
    for (int k = 0; k < 2 * N; ++k) std::swap(a[c][k], a[p][k]);
    const double d = a[c][c];
    for (int k = 0; k < 2 * N; ++k) a[c][k] /= d;
    for (int r = 0; r < N; ++r)
      if (r != c) {
        const double f = a[r][c];
        for (int k = 0; k < 2 * N; ++k) a[r][k] -= f * a[c][k];
      }
  }
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) inv[r][c] = a[r][N + c];
  return true;
}

// (n, 0) * (M^-1)^T for the whole 4x4 world-view matrix M (D3D8 lights with
// the 4x4 inverse transpose; it differs from the 3x3 one for a non-affine M);
// a singular M falls back to n * (A^-1)^T for its upper 3x3 A, and a singular A
// gives 0 (not exercised by tests). n'[c] = sum_k n[k] inv[c][k] (k < 3: n's
// 4th component is 0).
Vec3d transform_normal(const Vec3d& n, const D3DMATRIX& wv) {
  double inv4[4][4], inv3[3][3];
  Vec3d out{};
  if (invert_upper_left<4>(wv, inv4)) {
    for (int c = 0; c < 3; ++c) out[c] = n[0] * inv4[c][0] + n[1] * inv4[c][1] + n[2] * inv4[c][2];
  } else if (invert_upper_left<3>(wv, inv3)) {
    for (int c = 0; c < 3; ++c) out[c] = n[0] * inv3[c][0] + n[1] * inv3[c][1] + n[2] * inv3[c][2];
  }
  return out;
}

D3DMATRIX identity() {
  D3DMATRIX m;
  std::memset(&m, 0, sizeof m);
  m._11 = m._22 = m._33 = m._44 = 1.0f;
  return m;
}

}  // namespace

Vec4d color_from_d3dcolor(uint32_t argb) {
  return {((argb >> 16) & 0xFFu) / 255.0, ((argb >> 8) & 0xFFu) / 255.0, (argb & 0xFFu) / 255.0,
          ((argb >> 24) & 0xFFu) / 255.0};
}

RefState default_ref_state() {
  RefState s;
  std::memset(&s, 0, sizeof s);
  s.key = default_key();
  s.world = s.view = s.projection = identity();
  s.texture_matrix[0] = s.texture_matrix[1] = identity();
  s.tfactor = 0xFFFFFFFFu;
  s.fog_start = 0.0f;
  s.fog_end = 1.0f;
  s.viewport = D3DVIEWPORT8{0, 0, 64, 64, 0.0f, 1.0f};
  return s;
}

RefVertexOut reference_vertex(const RefState& st, const RefVertex& v) {
  const FfpKey k = canonical_key(st.key);
  const bool rhw = (k.fvf & kFvfPositionMask) == kFvfXyzRhw;
  const Vec4d vdiffuse = (k.fvf & kFvfDiffuse) ? color_from_d3dcolor(v.diffuse) : Vec4d{1, 1, 1, 1};
  const Vec4d vspecular = (k.fvf & kFvfSpecular) ? color_from_d3dcolor(v.specular) : Vec4d{0, 0, 0, 0};
  RefVertexOut o;
  std::memset(&o, 0, sizeof o);
  const double vpx = st.viewport.X, vpy = st.viewport.Y, vpw = st.viewport.Width, vph = st.viewport.Height;

  Vec3d n{0.0, 0.0, 0.0};
  if (rhw) {
    // Pre-transformed: x, y are window pixels, z depth, rhw = 1/w.
    const double w = v.position[3] != 0.0f ? 1.0 / v.position[3] : 1.0;
    const double ndc_x = 2.0 * (v.position[0] - vpx) / vpw - 1.0;
    const double ndc_y = 1.0 - 2.0 * (v.position[1] - vpy) / vph;
    o.clip = {ndc_x * w, ndc_y * w, v.position[2] * w, w};
    o.window_x = v.position[0];
    o.window_y = v.position[1];
    o.depth = v.position[2];
    o.diffuse = vdiffuse;
    o.specular = vspecular;
  } else {
    const Vec4d p{v.position[0], v.position[1], v.position[2], 1.0};
    o.world = transform(p, st.world);
    o.camera = transform(o.world, st.view);
    o.clip = transform(o.camera, st.projection);
    const double iw = 1.0 / o.clip[3];
    o.window_x = vpx + (1.0 + o.clip[0] * iw) * vpw / 2.0;
    o.window_y = vpy + (1.0 - o.clip[1] * iw) * vph / 2.0;
    o.depth = st.viewport.MinZ + o.clip[2] * iw * (st.viewport.MaxZ - st.viewport.MinZ);
    for (int i = 0; i < kMaxClipPlanes; ++i) {
      const float* pl = st.clip_planes[i];
      o.clip_distance[i] = (k.clip_plane_mask & (1u << i))
                               ? pl[0] * o.world[0] + pl[1] * o.world[1] + pl[2] * o.world[2] + pl[3] * o.world[3]
                               : 1.0;
    }
    if (k.fvf & kFvfNormal) {
      n = transform_normal({v.normal[0], v.normal[1], v.normal[2]}, multiply(st.world, st.view));
      if (k.normalize_normals) n = normalize(n);
    }
    if (k.lighting) {
      // D3D8 "Mathematics of Lighting", evaluated in camera space.
      auto source = [&](uint8_t src, const ColorValue& mat) -> Vec4d {
        if (src == kMcsColor1) return vdiffuse;
        if (src == kMcsColor2) return vspecular;
        return rgba(mat);
      };
      const Vec4d cd = source(k.diffuse_source, st.material.Diffuse);
      const Vec4d cs = source(k.specular_source, st.material.Specular);
      const Vec4d ca = source(k.ambient_source, st.material.Ambient);
      const Vec4d ce = source(k.emissive_source, st.material.Emissive);
      const Vec3d P = xyz(o.camera);
      Vec3d amb{0, 0, 0}, dif{0, 0, 0}, spe{0, 0, 0};
      for (int i = 0; i < kMaxLights; ++i) {
        if (!k.light_type[i]) continue;
        const LightDesc& l = st.lights[i];
        Vec3d L;
        double atten = 1.0, spot = 1.0;
        if (k.light_type[i] == kLightDirectional) {
          L = scale(normalize(transform_dir(vec3(l.Direction), st.view)), -1.0);
        } else {
          const Vec3d lp = xyz(transform({l.Position.x, l.Position.y, l.Position.z, 1.0}, st.view));
          const Vec3d d = sub(lp, P);
          const double dist = length(d);
          L = normalize(d);
          atten = dist > l.Range ? 0.0
                                 : 1.0 / (l.Attenuation0 + l.Attenuation1 * dist + l.Attenuation2 * dist * dist);
          if (k.light_type[i] == kLightSpot) {
            const Vec3d ldcs = normalize(transform_dir(vec3(l.Direction), st.view));
            const double rho = dot(ldcs, scale(L, -1.0));
            const double ct = std::cos(l.Theta / 2.0), cp = std::cos(l.Phi / 2.0);
            if (rho > ct)
              spot = 1.0;
            else if (rho <= cp)
              spot = 0.0;
            else
              spot = std::pow((rho - cp) / (ct - cp), static_cast<double>(l.Falloff));
          }
        }
        const double as = atten * spot;
        amb = add(amb, scale(rgb(l.Ambient), as));
        const double ndl = dot(n, L);
        if (ndl > 0.0) {
          dif = add(dif, scale(rgb(l.Diffuse), ndl * as));
          if (k.specular_enable) {
            const Vec3d V = k.local_viewer ? scale(normalize(P), -1.0) : Vec3d{0.0, 0.0, -1.0};
            const double ndh = dot(n, normalize(add(V, L)));
            if (ndh > 0.0) spe = add(spe, scale(rgb(l.Specular), std::pow(ndh, static_cast<double>(st.material.Power)) * as));
          }
        }
      }
      const Vec4d ga = color_from_d3dcolor(st.ambient);
      const Vec3d c = add(add(mul3({ca[0], ca[1], ca[2]}, add({ga[0], ga[1], ga[2]}, amb)),
                              mul3({cd[0], cd[1], cd[2]}, dif)),
                          {ce[0], ce[1], ce[2]});
      o.diffuse = sat4({c[0], c[1], c[2], cd[3]});
      o.specular = k.specular_enable ? sat4({cs[0] * spe[0], cs[1] * spe[1], cs[2] * spe[2], cs[3]})
                                     : Vec4d{0, 0, 0, 0};
    } else {
      o.diffuse = vdiffuse;
      o.specular = vspecular;
    }
  }

  for (int s = 0; s < kMaxStages; ++s) {
    const FfpStageKey& sk = k.stage[s];
    if (!sk.texture_bound) continue;
    Vec4d src;
    if (sk.texcoord_source == kTexSrcCameraPosition)
      src = {o.camera[0], o.camera[1], o.camera[2], 1.0};
    else if (sk.texcoord_source == kTexSrcCameraNormal)
      src = {n[0], n[1], n[2], 1.0};
    else
      src = {v.texcoord[sk.texcoord_index % kMaxTexCoordSets][0], v.texcoord[sk.texcoord_index % kMaxTexCoordSets][1],
             1.0, 0.0};  // D3D8 pads a 2D coordinate as (u, v, 1, 0)
    const Vec4d t = sk.transform_count ? transform(src, st.texture_matrix[s]) : src;
    if (sk.projected && sk.transform_count == kTtffCount2)
      o.tex[s] = {t[0], 0.0, t[1], 0.0};
    else if (sk.projected && sk.transform_count == kTtffCount3)
      o.tex[s] = {t[0], t[1], t[2], 0.0};
    else if (sk.projected && sk.transform_count == kTtffCount4)
      o.tex[s] = {t[0], t[1], t[3], 0.0};
    else
      o.tex[s] = {t[0], t[1], 1.0, 0.0};
  }

  if (k.vertex_fog == kVertexFogSpecularAlpha) {
    o.fog = vspecular[3];  // the vertex's own specular alpha, not the lit specular
  } else if (k.vertex_fog == kVertexFogLinear) {
    o.fog = sat((st.fog_end - std::fabs(o.camera[2])) / (static_cast<double>(st.fog_end) - st.fog_start));
  } else {
    o.fog = 1.0;
  }
  return o;
}

std::array<double, 2> reference_texcoord(const RefVertexOut& out, int stage) {
  return {out.tex[stage][0] / out.tex[stage][2], out.tex[stage][1] / out.tex[stage][2]};
}

namespace {
Vec4d arg_value(uint8_t arg, const Vec4d& cur, const Vec4d& diffuse, const Vec4d& specular, const Vec4d& texel,
                const Vec4d& tfactor) {
  Vec4d v;
  switch (arg & kTaSelectMask) {
    case kTaDiffuse: v = diffuse; break;
    case kTaCurrent: v = cur; break;
    case kTaTexture: v = texel; break;
    case kTaTFactor: v = tfactor; break;
    case kTaSpecular: v = specular; break;
    default: v = {0, 0, 0, 0}; break;
  }
  if (arg & kTaComplement)
    for (double& x : v) x = 1.0 - x;
  if (arg & kTaAlphaReplicate) v = {v[3], v[3], v[3], v[3]};
  return v;
}
double op_value(uint8_t op, double a1, double a2) {
  switch (op) {
    case kTopSelectArg1: return a1;
    case kTopSelectArg2: return a2;
    case kTopModulate: return a1 * a2;
    case kTopModulate2x: return sat(2.0 * a1 * a2);
    case kTopModulate4x: return sat(4.0 * a1 * a2);
    case kTopAdd: return sat(a1 + a2);
    default: return a1;
  }
}
}  // namespace

RefFragment reference_fragment(const RefState& st, const Vec4d& diffuse, const Vec4d& specular,
                               const Vec4d texels[kMaxStages], double fog) {
  const FfpKey k = canonical_key(st.key);
  const Vec4d tfactor = color_from_d3dcolor(st.tfactor);
  Vec4d cur = diffuse;  // stage 0's CURRENT is the diffuse colour
  for (int s = 0; s < kMaxStages; ++s) {
    const FfpStageKey& sk = k.stage[s];
    if (sk.color_op == kTopDisable) break;
    const Vec4d c1 = arg_value(sk.color_arg1, cur, diffuse, specular, texels[s], tfactor);
    const Vec4d c2 = arg_value(sk.color_arg2, cur, diffuse, specular, texels[s], tfactor);
    const Vec4d a1 = arg_value(sk.alpha_arg1, cur, diffuse, specular, texels[s], tfactor);
    const Vec4d a2 = arg_value(sk.alpha_arg2, cur, diffuse, specular, texels[s], tfactor);
    Vec4d next;
    for (int i = 0; i < 3; ++i) next[i] = sat(op_value(sk.color_op, c1[i], c2[i]));
    next[3] = sat(op_value(sk.alpha_op, a1[3], a2[3]));
    cur = next;
  }
  if (k.specular_enable)
    for (int i = 0; i < 3; ++i) cur[i] = std::min(1.0, cur[i] + specular[i]);
  if (k.vertex_fog) {
    const Vec4d fc = color_from_d3dcolor(st.fog_color);
    for (int i = 0; i < 3; ++i) cur[i] = fog * cur[i] + (1.0 - fog) * fc[i];
  }
  RefFragment f{cur, false};
  if (k.alpha_test_enable) {
    const double a8 = std::floor(cur[3] * 255.0 + 0.5), ref = st.alpha_ref;
    bool pass = true;
    switch (k.alpha_func) {
      case kCmpNever: pass = false; break;
      case kCmpLess: pass = a8 < ref; break;
      case kCmpEqual: pass = a8 == ref; break;
      case kCmpLessEqual: pass = a8 <= ref; break;
      case kCmpGreater: pass = a8 > ref; break;
      case kCmpNotEqual: pass = a8 != ref; break;
      case kCmpGreaterEqual: pass = a8 >= ref; break;
      default: pass = true; break;
    }
    f.discarded = !pass;
  }
  return f;
}

}  // namespace ffp
}  // namespace d3dx_compat
