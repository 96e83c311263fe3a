// ffp_compile_test.cpp - every class of generated variant compiles and links
// on a real GL 4.5 core context (OSMesa), swept one dimension at a time from
// several bases plus a seeded random cross product. Duplicate programs are
// skipped via canonical_key().
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "ffp_gl.h"

using namespace d3dx_compat::ffp;
using namespace ffp_test;

namespace {

class FfpCompile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!ensure_context(&why)) GTEST_SKIP() << "no GL 4.5 core context: " << why;
  }
  // Compiles and links canonical variants not seen yet; returns how many.
  int build_all(const std::vector<FfpKey>& keys) {
    static std::set<std::string> seen;
    int built = 0;
    for (const FfpKey& raw : keys) {
      const std::string err = check_key(raw);
      EXPECT_EQ(err, "") << "test generated an unsupported key";
      if (!err.empty()) continue;
      const FfpKey k = canonical_key(raw);
      const std::string id(reinterpret_cast<const char*>(&k), sizeof k);
      if (!seen.insert(id).second) continue;
      const FfpShaderSource src = generate_shaders(k);
      std::string log;
      const GLuint prog = build_program(src.vertex, src.fragment, &log);
      EXPECT_NE(prog, 0u) << describe(k) << "\n" << log;
      if (prog) gl.DeleteProgram(prog);
      ++built;
    }
    std::printf("[ ffp      ] %d distinct programs compiled and linked (%zu so far) on %s\n", built, seen.size(),
                renderer_string().c_str());
    return built;
  }
  static std::string describe(const FfpKey& k) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "fvf=0x%x lit=%u spec=%u lights=%u%u%u%u%u%u%u%u st0=%u/%u/%u st1=%u/%u/%u",
                  k.fvf, k.lighting, k.specular_enable, k.light_type[0], k.light_type[1], k.light_type[2],
                  k.light_type[3], k.light_type[4], k.light_type[5], k.light_type[6], k.light_type[7],
                  k.stage[0].color_op, k.stage[0].color_arg1, k.stage[0].color_arg2, k.stage[1].color_op,
                  k.stage[1].color_arg1, k.stage[1].color_arg2);
    return buf;
  }
};

std::vector<uint32_t> all_fvfs() {
  std::vector<uint32_t> out;
  for (uint32_t pos : {kFvfXyz, kFvfXyzRhw})
    for (uint32_t extra = 0; extra < 8; ++extra)
      for (uint32_t tex = 0; tex <= 2; ++tex)
        out.push_back(pos | ((extra & 1) ? kFvfNormal : 0) | ((extra & 2) ? kFvfDiffuse : 0) |
                      ((extra & 4) ? kFvfSpecular : 0) | (tex << kFvfTexCountShift));
  return out;
}

FfpKey full_xyz() {
  FfpKey k = default_key();
  k.fvf = kFvfXyz | kFvfNormal | kFvfDiffuse | kFvfSpecular | kFvfTex2;
  return k;
}

const uint8_t kOps[] = {kTopDisable, kTopSelectArg1, kTopSelectArg2, kTopModulate, kTopModulate2x, kTopModulate4x, kTopAdd};
std::vector<uint8_t> all_args() {
  std::vector<uint8_t> a;
  for (uint8_t sel : {kTaDiffuse, kTaCurrent, kTaTexture, kTaTFactor, kTaSpecular})
    for (uint8_t mod : {uint8_t(0), kTaComplement, kTaAlphaReplicate, uint8_t(kTaComplement | kTaAlphaReplicate)})
      a.push_back(static_cast<uint8_t>(sel | mod));
  return a;
}

}  // namespace

TEST_F(FfpCompile, EveryFvfLitUnlitFlatFogged) {
  std::vector<FfpKey> keys;
  for (uint32_t fvf : all_fvfs())
    for (int variant = 0; variant < 6; ++variant) {
      FfpKey k = default_key();
      k.fvf = static_cast<uint16_t>(fvf);
      k.lighting = variant != 0;
      if (variant >= 2) {
        k.light_type[0] = kLightDirectional;
        k.light_type[1] = kLightPoint;
        k.light_type[2] = kLightSpot;
        k.specular_enable = 1;
        k.normalize_normals = 1;
      }
      k.flat_shade = variant == 3;
      k.vertex_fog = variant == 4 ? kVertexFogLinear : 0;
      if (variant == 5) k.vertex_fog = kVertexFogSpecularAlpha;
      k.local_viewer = variant != 5;
      const int sets = static_cast<int>((fvf & kFvfTexCountMask) >> kFvfTexCountShift);
      for (int s = 0; s < sets; ++s) {
        k.stage[s].texture_bound = 1;
        k.stage[s].color_op = kTopModulate;
        k.stage[s].alpha_op = kTopModulate;
      }
      keys.push_back(k);
    }
  EXPECT_GT(build_all(keys), 100);
}

TEST_F(FfpCompile, EveryLightTypeInEverySlotAndSpecularMode) {
  std::vector<FfpKey> keys;
  for (int slot = 0; slot < kMaxLights; ++slot)
    for (uint8_t type : {kLightPoint, kLightSpot, kLightDirectional})
      for (int spec = 0; spec < 4; ++spec) {
        FfpKey k = full_xyz();
        k.light_type[slot] = type;
        k.specular_enable = spec & 1;
        k.local_viewer = (spec >> 1) & 1;
        keys.push_back(k);
      }
  FfpKey eight = full_xyz();
  for (int i = 0; i < kMaxLights; ++i) eight.light_type[i] = static_cast<uint8_t>(1 + i % 3);
  eight.specular_enable = 1;
  keys.push_back(eight);
  EXPECT_GT(build_all(keys), 50);
}

TEST_F(FfpCompile, EveryMaterialSourceCombination) {
  std::vector<FfpKey> keys;
  for (int m = 0; m < 81; ++m)
    for (int spec = 0; spec < 2; ++spec) {
      FfpKey k = full_xyz();
      k.light_type[0] = kLightDirectional;
      k.specular_enable = static_cast<uint8_t>(spec);
      k.diffuse_source = m % 3;
      k.specular_source = (m / 3) % 3;
      k.ambient_source = (m / 9) % 3;
      k.emissive_source = (m / 27) % 3;
      keys.push_back(k);
    }
  EXPECT_GT(build_all(keys), 50);
}

TEST_F(FfpCompile, EveryAlphaFuncAndClipMask) {
  std::vector<FfpKey> keys;
  for (uint8_t f = kCmpNever; f <= kCmpAlways; ++f) {
    FfpKey k = full_xyz();
    k.alpha_test_enable = 1;
    k.alpha_func = f;
    keys.push_back(k);
  }
  for (int mask = 1; mask < 64; ++mask) {
    FfpKey k = full_xyz();
    k.clip_plane_mask = static_cast<uint8_t>(mask);
    keys.push_back(k);
  }
  EXPECT_GT(build_all(keys), 60);
}

TEST_F(FfpCompile, EveryStageOpWithEveryArg) {
  std::vector<FfpKey> keys;
  const std::vector<uint8_t> args = all_args();
  for (int stage = 0; stage < kMaxStages; ++stage)
    for (uint8_t op : kOps)
      for (uint8_t a : args)
        for (int which = 0; which < 4; ++which) {
          FfpKey k = full_xyz();
          k.lighting = 0;
          k.specular_enable = 1;
          for (int s = 0; s <= stage; ++s) {
            k.stage[s].texture_bound = 1;
            k.stage[s].color_op = kTopModulate;
            k.stage[s].alpha_op = kTopModulate;
          }
          FfpStageKey& st = k.stage[stage];
          if (which < 2) {
            st.color_op = op;
            (which == 0 ? st.color_arg1 : st.color_arg2) = a;
          } else if (op != kTopDisable) {
            st.alpha_op = op;
            (which == 2 ? st.alpha_arg1 : st.alpha_arg2) = a;
          }
          keys.push_back(k);
        }
  EXPECT_GT(build_all(keys), 200);
}

TEST_F(FfpCompile, EveryTexCoordSourceAndTransform) {
  std::vector<FfpKey> keys;
  for (int stage = 0; stage < kMaxStages; ++stage)
    for (uint8_t src : {kTexSrcPassthru, kTexSrcCameraNormal, kTexSrcCameraPosition})
      for (uint8_t idx = 0; idx < 2; ++idx)
        for (uint8_t count : {uint8_t(0), uint8_t(2), uint8_t(3), uint8_t(4)})
          for (uint8_t proj = 0; proj < 2; ++proj) {
            if (count == 0 && proj) continue;
            for (int lit = 0; lit < 2; ++lit) {
              FfpKey k = full_xyz();
              k.lighting = static_cast<uint8_t>(lit);
              k.stage[0].texture_bound = 1;
              k.stage[1].texture_bound = 1;
              k.stage[1].color_op = kTopModulate;
              k.stage[1].alpha_op = kTopModulate;
              k.stage[stage].texcoord_source = src;
              k.stage[stage].texcoord_index = idx;
              k.stage[stage].transform_count = count;
              k.stage[stage].projected = proj;
              keys.push_back(k);
            }
          }
  EXPECT_GT(build_all(keys), 50);
}

// Seeded random cross product of all dimensions (valid keys only).
TEST_F(FfpCompile, RandomCombinations) {
  std::mt19937 rng(20260613u);
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  const std::vector<uint32_t> fvfs = all_fvfs();
  const std::vector<uint8_t> args = all_args();
  std::vector<FfpKey> keys;
  while (keys.size() < 300) {
    FfpKey k = default_key();
    k.fvf = static_cast<uint16_t>(fvfs[pick(static_cast<int>(fvfs.size()))]);
    const bool rhw = (k.fvf & kFvfXyzRhw) != 0;
    const int sets = static_cast<int>((k.fvf & kFvfTexCountMask) >> kFvfTexCountShift);
    k.lighting = static_cast<uint8_t>(pick(2));
    k.specular_enable = static_cast<uint8_t>(pick(2));
    k.normalize_normals = static_cast<uint8_t>(pick(2));
    k.local_viewer = static_cast<uint8_t>(pick(2));
    k.color_vertex = static_cast<uint8_t>(pick(2));
    k.diffuse_source = static_cast<uint8_t>(pick(3));
    k.specular_source = static_cast<uint8_t>(pick(3));
    k.ambient_source = static_cast<uint8_t>(pick(3));
    k.emissive_source = static_cast<uint8_t>(pick(3));
    k.vertex_fog = static_cast<uint8_t>(pick(3));
    k.flat_shade = static_cast<uint8_t>(pick(2));
    k.alpha_test_enable = static_cast<uint8_t>(pick(2));
    k.alpha_func = static_cast<uint8_t>(1 + pick(8));
    k.clip_plane_mask = rhw ? 0 : static_cast<uint8_t>(pick(64));
    for (int i = 0; i < kMaxLights; ++i) k.light_type[i] = static_cast<uint8_t>(pick(4));
    for (int s = 0; s < kMaxStages; ++s) {
      FfpStageKey& st = k.stage[s];
      st.color_op = kOps[pick(7)];
      st.alpha_op = kOps[1 + pick(6)];
      st.color_arg1 = args[pick(static_cast<int>(args.size()))];
      st.color_arg2 = args[pick(static_cast<int>(args.size()))];
      st.alpha_arg1 = args[pick(static_cast<int>(args.size()))];
      st.alpha_arg2 = args[pick(static_cast<int>(args.size()))];
      st.texture_bound = static_cast<uint8_t>(pick(2));
      st.texcoord_source = rhw ? 0 : static_cast<uint8_t>(pick(3));
      st.texcoord_index = static_cast<uint8_t>(sets ? pick(sets) : 0);
      if (st.texcoord_source == kTexSrcPassthru && sets == 0) st.texture_bound = 0;
      const uint8_t counts[] = {0, 2, 3, 4};
      st.transform_count = counts[pick(4)];
      st.projected = st.transform_count ? static_cast<uint8_t>(pick(2)) : 0;
    }
    if (check_key(k).empty()) keys.push_back(k);
  }
  EXPECT_GT(build_all(keys), 200);
}
