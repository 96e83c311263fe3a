// ffp_key.cpp - FfpKey defaults, canonicalization, validation, FVF layout.
#include "ffp_key.h"

#include <cstdio>
#include <cstring>

#include "d3d8types.h"

namespace d3dx_compat {
namespace ffp {

// The key stores the SDK's values verbatim: pin them to d3d8types.h.
// (eq() compares as integers: the enum types differ.)
namespace {
constexpr bool eq(long long a, long long b) { return a == b; }
} // namespace
static_assert(eq(kFvfXyz, D3DFVF_XYZ) && eq(kFvfXyzRhw, D3DFVF_XYZRHW) && eq(kFvfPositionMask, D3DFVF_POSITION_MASK) &&
                  eq(kFvfNormal, D3DFVF_NORMAL) && eq(kFvfPSize, D3DFVF_PSIZE) && eq(kFvfDiffuse, D3DFVF_DIFFUSE) &&
                  eq(kFvfSpecular, D3DFVF_SPECULAR) && eq(kFvfTexCountMask, D3DFVF_TEXCOUNT_MASK) &&
                  eq(kFvfTexCountShift, D3DFVF_TEXCOUNT_SHIFT) && eq(kFvfTex1, D3DFVF_TEX1) &&
                  eq(kFvfTex2, D3DFVF_TEX2),
              "D3DFVF_*");
static_assert(eq(kLightPoint, D3DLIGHT_POINT) && eq(kLightSpot, D3DLIGHT_SPOT) &&
                  eq(kLightDirectional, D3DLIGHT_DIRECTIONAL),
              "D3DLIGHTTYPE");
static_assert(eq(kTopDisable, D3DTOP_DISABLE) && eq(kTopSelectArg1, D3DTOP_SELECTARG1) &&
                  eq(kTopSelectArg2, D3DTOP_SELECTARG2) && eq(kTopModulate, D3DTOP_MODULATE) &&
                  eq(kTopModulate2x, D3DTOP_MODULATE2X) && eq(kTopModulate4x, D3DTOP_MODULATE4X) &&
                  eq(kTopAdd, D3DTOP_ADD),
              "D3DTEXTUREOP");
static_assert(eq(kTaSelectMask, D3DTA_SELECTMASK) && eq(kTaDiffuse, D3DTA_DIFFUSE) && eq(kTaCurrent, D3DTA_CURRENT) &&
                  eq(kTaTexture, D3DTA_TEXTURE) && eq(kTaTFactor, D3DTA_TFACTOR) && eq(kTaSpecular, D3DTA_SPECULAR) &&
                  eq(kTaComplement, D3DTA_COMPLEMENT) && eq(kTaAlphaReplicate, D3DTA_ALPHAREPLICATE),
              "D3DTA_*");
static_assert(eq(kCmpNever, D3DCMP_NEVER) && eq(kCmpLess, D3DCMP_LESS) && eq(kCmpEqual, D3DCMP_EQUAL) &&
                  eq(kCmpLessEqual, D3DCMP_LESSEQUAL) && eq(kCmpGreater, D3DCMP_GREATER) &&
                  eq(kCmpNotEqual, D3DCMP_NOTEQUAL) && eq(kCmpGreaterEqual, D3DCMP_GREATEREQUAL) &&
                  eq(kCmpAlways, D3DCMP_ALWAYS),
              "D3DCMPFUNC");
static_assert(eq(kMcsMaterial, D3DMCS_MATERIAL) && eq(kMcsColor1, D3DMCS_COLOR1) && eq(kMcsColor2, D3DMCS_COLOR2),
              "D3DMATERIALCOLORSOURCE");
static_assert(eq(kShadeFlat, D3DSHADE_FLAT) && eq(kShadeGouraud, D3DSHADE_GOURAUD), "D3DSHADEMODE");
static_assert(eq(kFogNone, D3DFOG_NONE) && eq(kFogLinear, D3DFOG_LINEAR), "D3DFOGMODE");
static_assert(eq(kTciPassthru, D3DTSS_TCI_PASSTHRU) && eq(kTciCameraSpaceNormal, D3DTSS_TCI_CAMERASPACENORMAL) &&
                  eq(kTciCameraSpacePosition, D3DTSS_TCI_CAMERASPACEPOSITION),
              "D3DTSS_TCI_*");
static_assert(eq(kTtffDisable, D3DTTFF_DISABLE) && eq(kTtffCount1, D3DTTFF_COUNT1) && eq(kTtffCount2, D3DTTFF_COUNT2) &&
                  eq(kTtffCount3, D3DTTFF_COUNT3) && eq(kTtffCount4, D3DTTFF_COUNT4) &&
                  eq(kTtffProjected, D3DTTFF_PROJECTED),
              "D3DTEXTURETRANSFORMFLAGS");

FfpKey default_key()
{
    FfpKey k;
    std::memset(&k, 0, sizeof k);
    k.fvf = kFvfXyz;
    k.lighting = 1;
    k.local_viewer = 1;
    k.color_vertex = 1;
    k.diffuse_source = kMcsColor1;
    k.specular_source = kMcsColor2;
    k.ambient_source = kMcsMaterial;
    k.emissive_source = kMcsMaterial;
    k.alpha_func = kCmpAlways;
    for (int s = 0; s < kMaxStages; ++s) {
        FfpStageKey &st = k.stage[s];
        st.color_op = s == 0 ? kTopModulate : kTopDisable;
        st.alpha_op = s == 0 ? kTopSelectArg1 : kTopDisable;
        st.color_arg1 = kTaTexture;
        st.color_arg2 = kTaCurrent;
        st.alpha_arg1 = kTaTexture;
        st.alpha_arg2 = kTaCurrent;
        st.texcoord_index = static_cast<uint8_t>(s);
    }
    return k;
}

namespace {

bool op_reads_arg1(uint8_t op) { return op != kTopDisable && op != kTopSelectArg2; }
bool op_reads_arg2(uint8_t op) { return op != kTopDisable && op != kTopSelectArg1; }

// Wine's is_invalid_op(): an op that reads D3DTA_TEXTURE while no texture is
// bound makes the stage pass CURRENT through.
bool reads_missing_texture(uint8_t op, uint8_t a1, uint8_t a2, bool bound)
{
    if (bound || op == kTopDisable) return false;
    if ((a1 & kTaSelectMask) == kTaTexture && op_reads_arg1(op)) return true;
    if ((a2 & kTaSelectMask) == kTaTexture && op_reads_arg2(op)) return true;
    return false;
}

void zero_unread_args(uint8_t op, uint8_t &a1, uint8_t &a2)
{
    if (!op_reads_arg1(op)) a1 = 0;
    if (!op_reads_arg2(op)) a2 = 0;
}

bool op_supported(uint8_t op)
{
    return op == kTopDisable || op == kTopSelectArg1 || op == kTopSelectArg2 || op == kTopModulate ||
           op == kTopModulate2x || op == kTopModulate4x || op == kTopAdd;
}

bool arg_supported(uint8_t arg)
{
    if (arg & ~(kTaSelectMask | kTaComplement | kTaAlphaReplicate)) return false;
    const uint8_t sel = arg & kTaSelectMask;
    return sel == kTaDiffuse || sel == kTaCurrent || sel == kTaTexture || sel == kTaTFactor || sel == kTaSpecular;
}

bool stage_uses_texture(const FfpStageKey &st)
{
    const bool c = (op_reads_arg1(st.color_op) && (st.color_arg1 & kTaSelectMask) == kTaTexture) ||
                   (op_reads_arg2(st.color_op) && (st.color_arg2 & kTaSelectMask) == kTaTexture);
    const bool a = (op_reads_arg1(st.alpha_op) && (st.alpha_arg1 & kTaSelectMask) == kTaTexture) ||
                   (op_reads_arg2(st.alpha_op) && (st.alpha_arg2 & kTaSelectMask) == kTaTexture);
    return c || a;
}

} // namespace

FfpKey canonical_key(const FfpKey &in)
{
    FfpKey k = in;
    std::memset(k.reserved, 0, sizeof k.reserved);
    const bool rhw = (k.fvf & kFvfPositionMask) == kFvfXyzRhw;
    if (rhw) {
        // D3D8 does not light or fog-compute pre-transformed vertices.
        k.lighting = 0;
        k.clip_plane_mask = 0;
        if (k.vertex_fog) k.vertex_fog = kVertexFogSpecularAlpha; // Wine: WINED3D_FFP_VS_FOG_FOGCOORD
    }
    k.clip_plane_mask &= (1u << kMaxClipPlanes) - 1u;
    if (!k.lighting) {
        std::memset(k.light_type, 0, sizeof k.light_type);
        k.local_viewer = 0;
        k.color_vertex = 0;
        k.diffuse_source = k.specular_source = k.ambient_source = k.emissive_source = 0;
    } else {
        if (!k.specular_enable) k.local_viewer = 0;
        // D3D8: with COLORVERTEX each source falls back to the material on its
        // own when the colour it names is missing from the vertex: COLOR1 without
        // DIFFUSE, COLOR2 without SPECULAR (a COLOR2 source is honoured when only
        // SPECULAR is present).
        uint8_t *srcs[4] = {&k.diffuse_source, &k.specular_source, &k.ambient_source, &k.emissive_source};
        for (uint8_t *s : srcs)
            if (!k.color_vertex || (*s == kMcsColor1 && !(k.fvf & kFvfDiffuse)) ||
                (*s == kMcsColor2 && !(k.fvf & kFvfSpecular)))
                *s = kMcsMaterial;
        if (!k.specular_enable) k.specular_source = kMcsMaterial;
        k.color_vertex = 1; // folded into the sources (so canonical_key is idempotent)
    }
    if (!k.alpha_test_enable) k.alpha_func = 0;

    bool disabled = false;
    for (int s = 0; s < kMaxStages; ++s) {
        FfpStageKey &st = k.stage[s];
        st.reserved = 0;
        if (disabled || st.color_op == kTopDisable) {
            disabled = true;
            std::memset(&st, 0, sizeof st);
            st.color_op = st.alpha_op = kTopDisable;
            continue;
        }
        const bool bound = st.texture_bound != 0;
        if (reads_missing_texture(st.color_op, st.color_arg1, st.color_arg2, bound)) {
            st.color_op = kTopSelectArg1;
            st.color_arg1 = kTaCurrent;
        }
        if (st.alpha_op == kTopDisable || reads_missing_texture(st.alpha_op, st.alpha_arg1, st.alpha_arg2, bound)) {
            st.alpha_op = kTopSelectArg1;
            st.alpha_arg1 = kTaCurrent;
        }
        zero_unread_args(st.color_op, st.color_arg1, st.color_arg2);
        zero_unread_args(st.alpha_op, st.alpha_arg1, st.alpha_arg2);
        if (!stage_uses_texture(st)) {
            // Neither the sampler nor the coordinates can change the picture.
            st.texture_bound = 0;
            st.texcoord_source = st.texcoord_index = st.transform_count = st.projected = 0;
        } else {
            st.texture_bound = 1;
            if (st.texcoord_source != kTexSrcPassthru) st.texcoord_index = 0;
            if (st.transform_count == kTtffDisable) st.projected = 0;
        }
    }
    // NORMALIZENORMALS matters wherever a normal is used: lighting and
    // CAMERASPACENORMAL texture coordinates.
    bool normal_used = k.lighting != 0;
    for (int s = 0; s < kMaxStages; ++s)
        if (k.stage[s].texture_bound && k.stage[s].texcoord_source == kTexSrcCameraNormal) normal_used = true;
    if (!normal_used || !(k.fvf & kFvfNormal)) k.normalize_normals = 0;
    return k;
}

namespace {
std::string fmt(const char *f, unsigned a, unsigned b = 0)
{
    char buf[160];
    std::snprintf(buf, sizeof buf, f, a, b);
    return buf;
}
} // namespace

std::string check_key(const FfpKey &k)
{
    const std::string fvf_error = validate_fvf(k.fvf);
    if (!fvf_error.empty()) return fvf_error;
    const bool rhw = (k.fvf & kFvfPositionMask) == kFvfXyzRhw;
    const int tex_sets = static_cast<int>((k.fvf & kFvfTexCountMask) >> kFvfTexCountShift);
    if (k.clip_plane_mask & ~((1u << kMaxClipPlanes) - 1u))
        return fmt("D3DRS_CLIPPLANEENABLE = 0x%x: only planes 0..5 are supported", k.clip_plane_mask);
    if (k.vertex_fog > kVertexFogSpecularAlpha) return fmt("vertex fog mode %u is not supported", k.vertex_fog);
    if (k.alpha_test_enable && (k.alpha_func < kCmpNever || k.alpha_func > kCmpAlways))
        return fmt("D3DRS_ALPHAFUNC = %u is not a D3DCMPFUNC", k.alpha_func);
    if (k.lighting) {
        for (int i = 0; i < kMaxLights; ++i)
            if (k.light_type[i] > kLightDirectional)
                return fmt("light slot %u: D3DLIGHTTYPE %u is not supported", static_cast<unsigned>(i),
                           k.light_type[i]);
        const uint8_t srcs[4] = {k.diffuse_source, k.specular_source, k.ambient_source, k.emissive_source};
        const char *names[4] = {"D3DRS_DIFFUSEMATERIALSOURCE", "D3DRS_SPECULARMATERIALSOURCE",
                                "D3DRS_AMBIENTMATERIALSOURCE", "D3DRS_EMISSIVEMATERIALSOURCE"};
        for (int i = 0; i < 4; ++i)
            if (srcs[i] > kMcsColor2)
                return std::string(names[i]) + fmt(" = %u is not a D3DMATERIALCOLORSOURCE", srcs[i]);
    }
    for (int s = 0; s < kMaxStages; ++s) {
        const FfpStageKey &st = k.stage[s];
        if (!op_supported(st.color_op)) return fmt("D3DTSS_COLOROP[%u] = %u is not supported", s, st.color_op);
        if (st.color_op == kTopDisable) break;
        if (!op_supported(st.alpha_op)) return fmt("D3DTSS_ALPHAOP[%u] = %u is not supported", s, st.alpha_op);
        const uint8_t args[4] = {st.color_arg1, st.color_arg2, st.alpha_arg1, st.alpha_arg2};
        const char *names[4] = {
            "D3DTSS_COLORARG1[%u] = 0x%x is not supported", "D3DTSS_COLORARG2[%u] = 0x%x is not supported",
            "D3DTSS_ALPHAARG1[%u] = 0x%x is not supported", "D3DTSS_ALPHAARG2[%u] = 0x%x is not supported"};
        const uint8_t ops[4] = {st.color_op, st.color_op, st.alpha_op, st.alpha_op};
        for (int i = 0; i < 4; ++i) {
            const bool read = (i % 2 == 0) ? op_reads_arg1(ops[i]) : op_reads_arg2(ops[i]);
            if (read && !arg_supported(args[i])) return fmt(names[i], s, args[i]);
        }
        if (st.texcoord_source > kTexSrcCameraPosition)
            return fmt("D3DTSS_TEXCOORDINDEX[%u]: D3DTSS_TCI 0x%x is not supported", s, st.texcoord_source << 16u);
        if (st.transform_count == kTtffCount1 || st.transform_count > kTtffCount4)
            return fmt("D3DTSS_TEXTURETRANSFORMFLAGS[%u] = %u is not supported", s, st.transform_count);
        if (!stage_uses_texture(st) || !st.texture_bound) continue;
        if (rhw && st.texcoord_source != kTexSrcPassthru)
            return fmt("D3DTSS_TEXCOORDINDEX[%u]: camera-space coordinates with D3DFVF_XYZRHW are not supported", s);
        if (st.texcoord_source == kTexSrcPassthru && st.texcoord_index >= tex_sets)
            return fmt("D3DTSS_TEXCOORDINDEX[%u] = %u: the FVF has fewer texture coordinate sets", s,
                       st.texcoord_index);
    }
    return "";
}

bool set_texcoord_index(FfpStageKey &stage, uint32_t v, std::string *error)
{
    const uint32_t src = v >> 16, idx = v & 0xFFFFu;
    if (src > kTexSrcCameraPosition || idx >= kMaxTexCoordSets) {
        if (error) *error = fmt("D3DTSS_TEXCOORDINDEX = 0x%x is not supported", v);
        return false;
    }
    stage.texcoord_source = static_cast<uint8_t>(src);
    stage.texcoord_index = static_cast<uint8_t>(idx);
    return true;
}

bool set_texture_transform_flags(FfpStageKey &stage, uint32_t v, std::string *error)
{
    const uint32_t count = v & ~kTtffProjected;
    const bool projected = (v & kTtffProjected) != 0;
    const bool ok = count == kTtffDisable ? !projected : (count >= kTtffCount2 && count <= kTtffCount4);
    if (!ok) {
        if (error) *error = fmt("D3DTSS_TEXTURETRANSFORMFLAGS = 0x%x is not supported", v);
        return false;
    }
    stage.transform_count = static_cast<uint8_t>(count);
    stage.projected = projected ? 1 : 0;
    return true;
}

bool operator==(const FfpKey &a, const FfpKey &b) { return std::memcmp(&a, &b, sizeof(FfpKey)) == 0; }

size_t hash_key(const FfpKey &key)
{
    unsigned char bytes[sizeof(FfpKey)];
    std::memcpy(bytes, &key, sizeof bytes);
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return static_cast<size_t>(h);
}

std::string validate_fvf(uint32_t fvf)
{
    std::string names;
    uint32_t bad = fvf & ~kFvfSupportedMask;
    const uint32_t pos = fvf & kFvfPositionMask;
    if (pos != kFvfXyz && pos != kFvfXyzRhw) bad |= pos;
    const uint32_t tex = (fvf & kFvfTexCountMask) >> kFvfTexCountShift;
    if (tex > static_cast<uint32_t>(kMaxTexCoordSets)) bad |= fvf & kFvfTexCountMask;
    if (!bad && pos) return "";
    struct Name {
        uint32_t bits;
        const char *name;
    };
    static const Name kNames[] = {{0x001, "D3DFVF_RESERVED0"},
                                  {0x020, "D3DFVF_PSIZE"},
                                  {0x1000, "D3DFVF_LASTBETA_UBYTE4"},
                                  {0xE000, "D3DFVF_RESERVED2"},
                                  {0xFFFF0000u, "D3DFVF_TEXCOORDSIZEn (only 2D coordinates)"}};
    for (const Name &n : kNames)
        if (bad & n.bits) names += std::string(names.empty() ? "" : ", ") + n.name;
    if (pos != kFvfXyz && pos != kFvfXyzRhw && pos != 0) {
        static const char *kPos[] = {"",
                                     "D3DFVF_XYZ",
                                     "D3DFVF_XYZRHW",
                                     "D3DFVF_XYZB1",
                                     "D3DFVF_XYZB2",
                                     "D3DFVF_XYZB3",
                                     "D3DFVF_XYZB4",
                                     "D3DFVF_XYZB5"};
        names += std::string(names.empty() ? "" : ", ") + kPos[pos >> 1];
    }
    if (tex > static_cast<uint32_t>(kMaxTexCoordSets))
        names += std::string(names.empty() ? "" : ", ") + fmt("D3DFVF_TEX%u (at most TEX2)", tex);
    if (!pos) {
        names += std::string(names.empty() ? "" : ", ") + "no position (D3DFVF_XYZ or D3DFVF_XYZRHW required)";
        return fmt("FVF 0x%x: ", fvf) + names;
    }
    return fmt("FVF 0x%x: unsupported bits 0x%x (", fvf, bad) + names + ")";
}

FvfLayout fvf_layout(uint32_t fvf)
{
    FvfLayout l;
    std::memset(&l, 0, sizeof l);
    uint32_t off = 0;
    l.rhw = (fvf & kFvfPositionMask) == kFvfXyzRhw;
    l.position = {true, l.rhw ? 4 : 3, false, off};
    off += l.rhw ? 16 : 12;
    if (fvf & kFvfNormal) {
        l.normal = {true, 3, false, off};
        off += 12;
    }
    if (fvf & kFvfDiffuse) {
        l.diffuse = {true, 4, true, off};
        off += 4;
    }
    if (fvf & kFvfSpecular) {
        l.specular = {true, 4, true, off};
        off += 4;
    }
    uint32_t tex = (fvf & kFvfTexCountMask) >> kFvfTexCountShift;
    if (tex > static_cast<uint32_t>(kMaxTexCoordSets)) tex = kMaxTexCoordSets;
    l.texcoord_count = static_cast<int>(tex);
    for (uint32_t i = 0; i < tex; ++i) {
        l.texcoord[i] = {true, 2, false, off};
        off += 8;
    }
    l.stride = off;
    return l;
}

} // namespace ffp
} // namespace d3dx_compat
