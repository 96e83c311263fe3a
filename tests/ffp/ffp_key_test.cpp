// ffp_key_test.cpp - FfpKey equality/hashing/canonicalization, FVF layouts and
// validation. No GL.
#include <gtest/gtest.h>

#include <cstring>
#include <unordered_set>

#include "ffp_key.h"
#include "ffp_shader_gen.h"

using namespace d3dx_compat::ffp;

namespace {

// Mutation caught: an offset table that forgets the 4-byte rhw, or orders
// SPECULAR before DIFFUSE, or sizes TEXn as 16 bytes.
struct LayoutCase {
  uint32_t fvf;
  int normal, diffuse, specular, tex0, tex1;  // -1 = absent
  uint32_t stride;
};
const LayoutCase kLayouts[] = {
    {kFvfXyz, -1, -1, -1, -1, -1, 12},
    {kFvfXyzRhw, -1, -1, -1, -1, -1, 16},
    {kFvfXyz | kFvfNormal, 12, -1, -1, -1, -1, 24},
    {kFvfXyz | kFvfDiffuse, -1, 12, -1, -1, -1, 16},
    {kFvfXyz | kFvfSpecular, -1, -1, 12, -1, -1, 16},
    {kFvfXyz | kFvfDiffuse | kFvfSpecular, -1, 12, 16, -1, -1, 20},
    {kFvfXyz | kFvfTex1, -1, -1, -1, 12, -1, 20},
    {kFvfXyz | kFvfTex2, -1, -1, -1, 12, 20, 28},
    {kFvfXyz | kFvfNormal | kFvfTex1, 12, -1, -1, 24, -1, 32},
    {kFvfXyz | kFvfNormal | kFvfDiffuse | kFvfTex1, 12, 24, -1, 28, -1, 36},
    {kFvfXyz | kFvfNormal | kFvfDiffuse | kFvfSpecular | kFvfTex2, 12, 24, 28, 32, 40, 48},
    {kFvfXyzRhw | kFvfDiffuse, -1, 16, -1, -1, -1, 20},
    {kFvfXyzRhw | kFvfDiffuse | kFvfTex1, -1, 16, -1, 20, -1, 28},
    {kFvfXyzRhw | kFvfDiffuse | kFvfSpecular | kFvfTex2, -1, 16, 20, 24, 32, 40},
    {kFvfXyzRhw | kFvfNormal, 16, -1, -1, -1, -1, 28},
};

void expect_element(const FvfElement& e, int off, const char* what, uint32_t fvf) {
  SCOPED_TRACE(std::string(what) + " fvf=" + std::to_string(fvf));
  EXPECT_EQ(e.present, off >= 0);
  if (off >= 0) {
    EXPECT_EQ(e.offset, static_cast<uint32_t>(off));
  }
}

}  // namespace

TEST(FfpFvf, LayoutOffsetsAndStrides) {
  for (const LayoutCase& c : kLayouts) {
    ASSERT_EQ(validate_fvf(c.fvf), "") << c.fvf;
    const FvfLayout l = fvf_layout(c.fvf);
    EXPECT_EQ(l.stride, c.stride) << "fvf 0x" << std::hex << c.fvf;
    EXPECT_TRUE(l.position.present);
    EXPECT_EQ(l.position.offset, 0u);
    EXPECT_EQ(l.position.components, (c.fvf & kFvfXyzRhw) ? 4 : 3);
    EXPECT_EQ(l.rhw, (c.fvf & kFvfXyzRhw) != 0);
    expect_element(l.normal, c.normal, "normal", c.fvf);
    expect_element(l.diffuse, c.diffuse, "diffuse", c.fvf);
    expect_element(l.specular, c.specular, "specular", c.fvf);
    expect_element(l.texcoord[0], c.tex0, "tex0", c.fvf);
    expect_element(l.texcoord[1], c.tex1, "tex1", c.fvf);
    if (l.diffuse.present) {
      EXPECT_TRUE(l.diffuse.is_color);
    }
    if (l.texcoord[0].present) {
      EXPECT_EQ(l.texcoord[0].components, 2);
    }
  }
}

// Every supported FVF: stride = sum of element sizes (catches a missed size).
TEST(FfpFvf, StrideIsSumOfElementsForAllSupported) {
  int n = 0;
  for (uint32_t pos : {kFvfXyz, kFvfXyzRhw})
    for (uint32_t extra = 0; extra < 8; ++extra)
      for (uint32_t tex = 0; tex <= 2; ++tex) {
        const uint32_t fvf = pos | ((extra & 1) ? kFvfNormal : 0) | ((extra & 2) ? kFvfDiffuse : 0) |
                             ((extra & 4) ? kFvfSpecular : 0) | (tex << kFvfTexCountShift);
        ASSERT_EQ(validate_fvf(fvf), "");
        const uint32_t expect = (pos == kFvfXyz ? 12 : 16) + ((extra & 1) ? 12 : 0) + ((extra & 2) ? 4 : 0) +
                                ((extra & 4) ? 4 : 0) + 8 * tex;
        EXPECT_EQ(fvf_layout(fvf).stride, expect) << fvf;
        ++n;
      }
  EXPECT_EQ(n, 48);
}

// The message names the offending bits (the device returns it with D3DERR_INVALIDCALL).
TEST(FfpFvf, ValidationNamesUnsupportedBits) {
  EXPECT_EQ(validate_fvf(kFvfXyz | kFvfPSize), "FVF 0x22: unsupported bits 0x20 (D3DFVF_PSIZE)");
  EXPECT_EQ(validate_fvf(0x006), "FVF 0x6: unsupported bits 0x6 (D3DFVF_XYZB1)");
  EXPECT_EQ(validate_fvf(kFvfXyz | 0x300), "FVF 0x302: unsupported bits 0x300 (D3DFVF_TEX3 (at most TEX2))");
  EXPECT_EQ(validate_fvf(kFvfXyz | kFvfTex1 | 0x30000),
            "FVF 0x30102: unsupported bits 0x30000 (D3DFVF_TEXCOORDSIZEn (only 2D coordinates))");
  EXPECT_EQ(validate_fvf(kFvfNormal), "FVF 0x10: no position (D3DFVF_XYZ or D3DFVF_XYZRHW required)");
  EXPECT_EQ(validate_fvf(kFvfXyz | 0x001), "FVF 0x3: unsupported bits 0x1 (D3DFVF_RESERVED0)");
}

TEST(FfpKey, DefaultsAreD3D8Defaults) {
  const FfpKey k = default_key();
  EXPECT_EQ(k.lighting, 1);
  EXPECT_EQ(k.local_viewer, 1);
  EXPECT_EQ(k.color_vertex, 1);
  EXPECT_EQ(k.diffuse_source, kMcsColor1);
  EXPECT_EQ(k.specular_source, kMcsColor2);
  EXPECT_EQ(k.stage[0].color_op, kTopModulate);
  EXPECT_EQ(k.stage[0].alpha_op, kTopSelectArg1);
  EXPECT_EQ(k.stage[1].color_op, kTopDisable);
  EXPECT_EQ(k.stage[1].texcoord_index, 1);
  EXPECT_EQ(check_key(k), "");
}

// Mutation caught: operator== or hash ignoring a field (any byte).
TEST(FfpKey, EqualityAndHashSeeEveryByte) {
  const FfpKey base = default_key();
  EXPECT_TRUE(base == default_key());
  EXPECT_EQ(hash_key(base), hash_key(default_key()));
  std::unordered_set<size_t> hashes{hash_key(base)};
  for (size_t i = 0; i < sizeof(FfpKey); ++i) {
    FfpKey k = base;
    unsigned char bytes[sizeof(FfpKey)];
    std::memcpy(bytes, &k, sizeof k);
    bytes[i] ^= 0x01;
    std::memcpy(&k, bytes, sizeof k);
    EXPECT_FALSE(k == base) << "byte " << i;
    EXPECT_TRUE(k != base);
    hashes.insert(std::hash<FfpKey>()(k));
  }
  EXPECT_EQ(hashes.size(), sizeof(FfpKey) + 1) << "single-bit changes collide";
}

TEST(FfpKey, CanonicalMergesEquivalentStates) {
  // Lighting off: light types and sources cannot matter.
  FfpKey a = default_key(), b = default_key();
  a.lighting = b.lighting = 0;
  a.light_type[0] = kLightSpot;
  b.diffuse_source = kMcsMaterial;
  EXPECT_TRUE(canonical_key(a) == canonical_key(b));
  // Stage 0 disabled: stage 1 is irrelevant.
  a = default_key();
  b = default_key();
  a.stage[0].color_op = b.stage[0].color_op = kTopDisable;
  b.stage[1].color_op = kTopAdd;
  EXPECT_TRUE(canonical_key(a) == canonical_key(b));
  // Default stage 0 with no texture bound == SELECTARG1(CURRENT) == DISABLE picture-wise,
  // and texcoord state is irrelevant.
  a = default_key();
  b = default_key();
  b.stage[0].texcoord_index = 1;
  b.stage[0].transform_count = 4;
  EXPECT_TRUE(canonical_key(a) == canonical_key(b));
  EXPECT_EQ(canonical_key(a).stage[0].color_op, kTopSelectArg1);
  EXPECT_EQ(canonical_key(a).stage[0].color_arg1, kTaCurrent);
  // ... but with a texture bound they differ.
  a.stage[0].texture_bound = b.stage[0].texture_bound = 1;
  a.fvf = b.fvf = kFvfXyz | kFvfTex2;
  EXPECT_FALSE(canonical_key(a) == canonical_key(b));
  // COLORVERTEX with the vertex colour absent: the material is used.
  a = default_key();
  b = default_key();
  b.color_vertex = 0;
  EXPECT_TRUE(canonical_key(a) == canonical_key(b));
  a.fvf = kFvfXyz | kFvfDiffuse;
  b.fvf = a.fvf;
  EXPECT_FALSE(canonical_key(a) == canonical_key(b));
  // D3D8: each source falls back on its own: a COLOR2 source with SPECULAR
  // present (and no DIFFUSE) reads the vertex specular; COLOR1 sources fall back.
  a = default_key();
  a.fvf = kFvfXyz | kFvfNormal | kFvfSpecular;
  a.specular_enable = 1;
  EXPECT_EQ(canonical_key(a).specular_source, kMcsColor2);
  EXPECT_EQ(canonical_key(a).diffuse_source, kMcsMaterial);
  a.fvf = kFvfXyz | kFvfNormal | kFvfDiffuse;
  EXPECT_EQ(canonical_key(a).specular_source, kMcsMaterial);
  EXPECT_EQ(canonical_key(a).diffuse_source, kMcsColor1);
  // NORMALIZENORMALS survives LIGHTING off while CAMERASPACENORMAL texgen uses it.
  a = default_key();
  a.lighting = 0;
  a.fvf = kFvfXyz | kFvfNormal;
  a.normalize_normals = 1;
  EXPECT_EQ(canonical_key(a).normalize_normals, 0);
  a.stage[0].texture_bound = 1;
  a.stage[0].texcoord_source = kTexSrcCameraNormal;
  EXPECT_EQ(canonical_key(a).normalize_normals, 1);
  // Fog on XYZRHW vertices always takes the factor from specular alpha.
  a = default_key();
  a.fvf = kFvfXyzRhw | kFvfSpecular;
  a.vertex_fog = kVertexFogLinear;
  EXPECT_EQ(canonical_key(a).vertex_fog, kVertexFogSpecularAlpha);
  // Canonicalizing is idempotent.
  EXPECT_TRUE(canonical_key(canonical_key(a)) == canonical_key(a));
}

TEST(FfpKey, CheckKeyNamesUnsupportedState) {
  FfpKey k = default_key();
  k.stage[0].color_op = 13;  // D3DTOP_BLENDTEXTUREALPHA
  EXPECT_EQ(check_key(k), "D3DTSS_COLOROP[0] = 13 is not supported");
  k = default_key();
  k.stage[0].texture_bound = 1;
  k.fvf = kFvfXyz;
  EXPECT_EQ(check_key(k), "D3DTSS_TEXCOORDINDEX[0] = 0: the FVF has fewer texture coordinate sets");
  k = default_key();
  k.stage[0].color_arg1 = 5;  // D3DTA_TEMP
  EXPECT_EQ(check_key(k), "D3DTSS_COLORARG1[0] = 0x5 is not supported");
  k = default_key();
  k.fvf = kFvfXyzRhw;
  k.clip_plane_mask = 1;  // accepted: D3D does not clip pre-transformed vertices by user planes
  EXPECT_EQ(check_key(k), "");
  EXPECT_EQ(canonical_key(k).clip_plane_mask, 0);
  k = default_key();
  k.clip_plane_mask = 0x40;
  EXPECT_EQ(check_key(k), "D3DRS_CLIPPLANEENABLE = 0x40: only planes 0..5 are supported");
}

TEST(FfpKey, EncodesTexCoordIndexAndTransformFlags) {
  FfpStageKey st{};
  std::string err;
  EXPECT_TRUE(set_texcoord_index(st, kTciCameraSpacePosition | 1, &err));
  EXPECT_EQ(st.texcoord_source, kTexSrcCameraPosition);
  EXPECT_EQ(st.texcoord_index, 1);
  EXPECT_FALSE(set_texcoord_index(st, 0x30000, &err));  // CAMERASPACEREFLECTIONVECTOR
  EXPECT_EQ(err, "D3DTSS_TEXCOORDINDEX = 0x30000 is not supported");
  EXPECT_EQ(st.texcoord_source, kTexSrcCameraPosition);  // untouched
  EXPECT_TRUE(set_texture_transform_flags(st, kTtffCount4 | kTtffProjected, &err));
  EXPECT_EQ(st.transform_count, 4);
  EXPECT_EQ(st.projected, 1);
  EXPECT_FALSE(set_texture_transform_flags(st, kTtffCount1, &err));
  EXPECT_EQ(err, "D3DTSS_TEXTURETRANSFORMFLAGS = 0x1 is not supported");
  EXPECT_FALSE(set_texture_transform_flags(st, kTtffProjected, &err));
}

// The generator's interface: attribute locations and sampler bindings appear as documented.
TEST(FfpShaderGen, DeclaresDocumentedInterface) {
  FfpKey k = default_key();
  k.fvf = kFvfXyz | kFvfNormal | kFvfDiffuse | kFvfSpecular | kFvfTex2;
  k.stage[0].texture_bound = 1;
  k.stage[1].color_op = kTopModulate;
  k.stage[1].alpha_op = kTopSelectArg1;
  k.stage[1].texture_bound = 1;
  const FfpShaderSource s = generate_shaders(k);
  EXPECT_NE(s.vertex.find("layout(location = 0) in vec3 a_position;"), std::string::npos);
  EXPECT_NE(s.vertex.find("layout(location = 1) in vec3 a_normal;"), std::string::npos);
  EXPECT_NE(s.vertex.find("layout(location = 2) in vec4 a_diffuse;"), std::string::npos);
  EXPECT_NE(s.vertex.find("layout(location = 3) in vec4 a_specular;"), std::string::npos);
  EXPECT_NE(s.vertex.find("layout(location = 4) in vec2 a_texcoord0;"), std::string::npos);
  EXPECT_NE(s.vertex.find("layout(location = 5) in vec2 a_texcoord1;"), std::string::npos);
  EXPECT_NE(s.fragment.find("layout(binding = 0) uniform sampler2D ffp_tex0;"), std::string::npos);
  EXPECT_NE(s.fragment.find("layout(binding = 1) uniform sampler2D ffp_tex1;"), std::string::npos);
  EXPECT_NE(s.vertex.find("layout(std140, binding = 0) uniform FfpUniforms"), std::string::npos);
  EXPECT_EQ(s.vertex.find("#version 450 core"), 0u);
  EXPECT_EQ(s.fragment.find("#version 450 core"), 0u);
}
