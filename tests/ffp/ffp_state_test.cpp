// ffp_state_test.cpp - build_key(): D3D8 state arrays -> FfpKey, and the
// one-line refusals for values outside the subset. No GL.
#include <gtest/gtest.h>

#include <vector>

#include "d3d8types.h"
#include "ffp_state.h"

using namespace d3dx_compat::ffp;

namespace {

// The device's verbatim state, at D3D8's CreateDevice defaults.
struct DeviceState {
  std::vector<uint32_t> rs = std::vector<uint32_t>(256, 0);
  std::vector<uint32_t> ts[8];
  const uint32_t* ts_ptr[8];
  bool bound[8] = {};
  std::vector<uint32_t> lights;
  uint32_t fvf = kFvfXyz;
  DeviceState() {
    rs[D3DRS_SHADEMODE] = D3DSHADE_GOURAUD;
    rs[D3DRS_LIGHTING] = TRUE;
    rs[D3DRS_COLORVERTEX] = TRUE;
    rs[D3DRS_LOCALVIEWER] = TRUE;
    rs[D3DRS_DIFFUSEMATERIALSOURCE] = D3DMCS_COLOR1;
    rs[D3DRS_SPECULARMATERIALSOURCE] = D3DMCS_COLOR2;
    rs[D3DRS_ALPHAFUNC] = D3DCMP_ALWAYS;
    rs[D3DRS_CLIPPING] = TRUE;
    for (int s = 0; s < 8; ++s) {
      ts[s].assign(32, 0);
      ts[s][D3DTSS_COLOROP] = s == 0 ? D3DTOP_MODULATE : D3DTOP_DISABLE;
      ts[s][D3DTSS_ALPHAOP] = s == 0 ? D3DTOP_SELECTARG1 : D3DTOP_DISABLE;
      ts[s][D3DTSS_COLORARG1] = ts[s][D3DTSS_ALPHAARG1] = D3DTA_TEXTURE;
      ts[s][D3DTSS_COLORARG2] = ts[s][D3DTSS_ALPHAARG2] = D3DTA_CURRENT;
      ts[s][D3DTSS_TEXCOORDINDEX] = static_cast<uint32_t>(s);
      ts[s][D3DTSS_RESULTARG] = D3DTA_CURRENT;
      ts_ptr[s] = ts[s].data();
    }
  }
  std::string build(FfpKey* k) const {
    FfpStateView v{fvf, rs.data(), rs.size(), ts_ptr, 32, 8, bound, lights.data(), static_cast<int>(lights.size())};
    return build_key(v, k);
  }
};

}  // namespace

TEST(FfpState, DefaultsGiveTheCanonicalDefaultKey) {
  DeviceState d;
  FfpKey k;
  ASSERT_EQ(d.build(&k), "");
  FfpKey expect = default_key();
  EXPECT_TRUE(k == canonical_key(expect));
}

TEST(FfpState, ReadsEveryProgramState) {
  DeviceState d;
  d.fvf = kFvfXyz | kFvfNormal | kFvfDiffuse | kFvfTex1;
  d.rs[D3DRS_SPECULARENABLE] = TRUE;
  d.rs[D3DRS_NORMALIZENORMALS] = TRUE;
  d.rs[D3DRS_AMBIENTMATERIALSOURCE] = D3DMCS_COLOR1;
  d.rs[D3DRS_SHADEMODE] = D3DSHADE_FLAT;
  d.rs[D3DRS_FOGENABLE] = TRUE;
  d.rs[D3DRS_FOGVERTEXMODE] = D3DFOG_LINEAR;
  d.rs[D3DRS_ALPHATESTENABLE] = TRUE;
  d.rs[D3DRS_ALPHAFUNC] = D3DCMP_GREATEREQUAL;
  d.rs[D3DRS_CLIPPLANEENABLE] = D3DCLIPPLANE0 | D3DCLIPPLANE2;
  d.lights = {D3DLIGHT_SPOT, D3DLIGHT_DIRECTIONAL};
  d.bound[0] = true;
  d.ts[0][D3DTSS_TEXCOORDINDEX] = D3DTSS_TCI_CAMERASPACEPOSITION;
  d.ts[0][D3DTSS_TEXTURETRANSFORMFLAGS] = D3DTTFF_COUNT4 | D3DTTFF_PROJECTED;
  d.ts[1][D3DTSS_COLOROP] = D3DTOP_ADD;
  d.ts[1][D3DTSS_COLORARG1] = D3DTA_TFACTOR | D3DTA_COMPLEMENT;
  FfpKey k;
  ASSERT_EQ(d.build(&k), "");
  EXPECT_EQ(k.specular_enable, 1);
  EXPECT_EQ(k.normalize_normals, 1);
  EXPECT_EQ(k.ambient_source, kMcsColor1);
  EXPECT_EQ(k.flat_shade, 1);
  EXPECT_EQ(k.vertex_fog, kVertexFogLinear);
  EXPECT_EQ(k.alpha_func, kCmpGreaterEqual);
  EXPECT_EQ(k.clip_plane_mask, 0x5);
  EXPECT_EQ(k.light_type[0], kLightSpot);
  EXPECT_EQ(k.light_type[1], kLightDirectional);
  EXPECT_EQ(k.light_type[2], kLightNone);
  EXPECT_EQ(k.stage[0].texcoord_source, kTexSrcCameraPosition);
  EXPECT_EQ(k.stage[0].transform_count, 4);
  EXPECT_EQ(k.stage[0].projected, 1);
  EXPECT_EQ(k.stage[0].texture_bound, 1);
  EXPECT_EQ(k.stage[1].color_op, kTopAdd);
  EXPECT_EQ(k.stage[1].color_arg1, kTaTFactor | kTaComplement);
  EXPECT_EQ(k.stage[1].alpha_op, kTopSelectArg1);  // ALPHAOP DISABLE under an enabled COLOROP: current alpha
  EXPECT_EQ(k.stage[1].alpha_arg1, kTaCurrent);
  // CLIPPING FALSE turns the user planes off; FOGVERTEXMODE NONE = specular-alpha fog.
  d.rs[D3DRS_CLIPPING] = FALSE;
  d.rs[D3DRS_FOGVERTEXMODE] = D3DFOG_NONE;
  ASSERT_EQ(d.build(&k), "");
  EXPECT_EQ(k.clip_plane_mask, 0);
  EXPECT_EQ(k.vertex_fog, kVertexFogSpecularAlpha);
}

// Each refusal names the state and the value (the device returns it with
// D3DERR_INVALIDCALL). Mutation caught: a check skipped, or the canonical
// rewrite hiding an unsupported op on a stage without a texture.
TEST(FfpState, RefusesOutsideTheSubsetNamingTheState) {
  struct Case {
    void (*apply)(DeviceState&);
    const char* message;
  };
  const Case cases[] = {
      {[](DeviceState& d) { d.rs[D3DRS_SHADEMODE] = D3DSHADE_PHONG; }, "D3DRS_SHADEMODE = 3 is not supported (FLAT, GOURAUD)"},
      {[](DeviceState& d) { d.rs[D3DRS_VERTEXBLEND] = 1; }, "D3DRS_VERTEXBLEND = 1 is not supported (DISABLE only)"},
      {[](DeviceState& d) {
         d.rs[D3DRS_FOGENABLE] = TRUE;
         d.rs[D3DRS_FOGTABLEMODE] = D3DFOG_EXP;
       },
       "D3DRS_FOGTABLEMODE = 1 is not supported (pixel fog; use FOGVERTEXMODE LINEAR)"},
      {[](DeviceState& d) {
         d.rs[D3DRS_FOGENABLE] = TRUE;
         d.rs[D3DRS_FOGVERTEXMODE] = D3DFOG_EXP2;
       },
       "D3DRS_FOGVERTEXMODE = 2 is not supported (NONE, LINEAR)"},
      {[](DeviceState& d) {
         d.rs[D3DRS_FOGENABLE] = TRUE;
         d.rs[D3DRS_FOGVERTEXMODE] = D3DFOG_LINEAR;
         d.rs[D3DRS_RANGEFOGENABLE] = TRUE;
       },
       "D3DRS_RANGEFOGENABLE = TRUE is not supported"},
      {[](DeviceState& d) { d.rs[D3DRS_DIFFUSEMATERIALSOURCE] = 3; },
       "D3DRS_DIFFUSEMATERIALSOURCE = 3 is not a D3DMATERIALCOLORSOURCE"},
      {[](DeviceState& d) { d.lights.assign(9, D3DLIGHT_POINT); }, "9 lights enabled: at most 8 are supported"},
      {[](DeviceState& d) { d.ts[0][D3DTSS_COLOROP] = D3DTOP_BLENDTEXTUREALPHA; },
       "D3DTSS_COLOROP[0] = 13 is not supported"},
      {[](DeviceState& d) { d.ts[0][D3DTSS_COLORARG1] = D3DTA_TEMP; }, "D3DTSS_COLORARG1[0] = 0x5 is not supported"},
      {[](DeviceState& d) { d.ts[0][D3DTSS_RESULTARG] = D3DTA_TEMP; },
       "D3DTSS_RESULTARG[0] = 0x5 is not supported (CURRENT only)"},
      {[](DeviceState& d) { d.ts[0][D3DTSS_TEXCOORDINDEX] = D3DTSS_TCI_CAMERASPACEREFLECTIONVECTOR; },
       "D3DTSS_TEXCOORDINDEX = 0x30000 is not supported (stage 0)"},
      {[](DeviceState& d) { d.ts[0][D3DTSS_TEXTURETRANSFORMFLAGS] = D3DTTFF_COUNT1; },
       "D3DTSS_TEXTURETRANSFORMFLAGS = 0x1 is not supported (stage 0)"},
      {[](DeviceState& d) {
         d.ts[1][D3DTSS_COLOROP] = D3DTOP_MODULATE;
         d.ts[2][D3DTSS_COLOROP] = D3DTOP_MODULATE;
       },
       "texture stage 2 enabled (D3DTSS_COLOROP = 4): only stages 0..1 are supported"},
      {[](DeviceState& d) {
         d.fvf = kFvfXyz;
         d.bound[0] = true;
       },
       "D3DTSS_TEXCOORDINDEX[0] = 0: the FVF has fewer texture coordinate sets"},
      {[](DeviceState& d) { d.fvf = kFvfXyz | kFvfPSize; }, "FVF 0x22: unsupported bits 0x20 (D3DFVF_PSIZE)"},
  };
  for (const Case& c : cases) {
    DeviceState d;
    c.apply(d);
    FfpKey k = default_key();
    k.fvf = 0x1234;  // must stay untouched on failure
    EXPECT_EQ(d.build(&k), c.message);
    EXPECT_EQ(k.fvf, 0x1234);
  }
  // Stage 2 enabled behind a disabled stage 1 is unreachable: accepted.
  DeviceState d;
  d.ts[2][D3DTSS_COLOROP] = D3DTOP_MODULATE;
  FfpKey k;
  EXPECT_EQ(d.build(&k), "");
}
