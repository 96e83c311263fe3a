// ffp_key.h - FfpKey: the part of D3D8 fixed-function state that changes the
// generated GLSL (one key = one program), plus the FVF vertex layout.
//
// WHAT IT DOES: a compact (64-byte), padding-free, hashable POD describing one
// state combination, with the DirectX 8.1 SDK's numeric values stored verbatim
// wherever they fit in a byte (D3DTOP_*, D3DTA_*, D3DCMP_*, D3DMCS_*,
// D3DLIGHT_*). canonical_key() zeroes what cannot change the output, so equal
// pictures share one program.
// DOES NOT: include GL, know about the device's classes, or hold any value that
// is a uniform (matrices, colours, ranges, ALPHAREF ... live in FfpUniforms).
// The enums below mirror the SDK values so that, once d3d8types.h has the D3D
// enums, they can be static_assert-ed equal.
#ifndef D3DX_COMPAT_BACKEND_FFP_KEY_H
#define D3DX_COMPAT_BACKEND_FFP_KEY_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>

namespace d3dx_compat {
namespace ffp {

// ---- SDK numeric values (d3d8types.h names in the comments) ----------------
// D3DFVF_*
constexpr uint32_t kFvfXyz = 0x002;          // D3DFVF_XYZ
constexpr uint32_t kFvfXyzRhw = 0x004;       // D3DFVF_XYZRHW
constexpr uint32_t kFvfPositionMask = 0x00E; // D3DFVF_POSITION_MASK
constexpr uint32_t kFvfNormal = 0x010;       // D3DFVF_NORMAL
constexpr uint32_t kFvfPSize = 0x020;        // D3DFVF_PSIZE
constexpr uint32_t kFvfDiffuse = 0x040;      // D3DFVF_DIFFUSE
constexpr uint32_t kFvfSpecular = 0x080;     // D3DFVF_SPECULAR
constexpr uint32_t kFvfTexCountMask = 0xF00; // D3DFVF_TEXCOUNT_MASK
constexpr uint32_t kFvfTexCountShift = 8;    // D3DFVF_TEXCOUNT_SHIFT
constexpr uint32_t kFvfTex1 = 0x100;         // D3DFVF_TEX1
constexpr uint32_t kFvfTex2 = 0x200;         // D3DFVF_TEX2
// Every FVF bit we accept. TEXCOORDSIZE bits (16+) must be 0 = 2D coords.
constexpr uint32_t kFvfSupportedMask = kFvfPositionMask | kFvfNormal | kFvfDiffuse | kFvfSpecular | kFvfTexCountMask;

// D3DLIGHTTYPE; 0 marks an unused light slot.
enum LightType : uint8_t { kLightNone = 0, kLightPoint = 1, kLightSpot = 2, kLightDirectional = 3 };

// D3DTEXTUREOP (the supported subset; the numbers are the SDK's).
enum TextureOp : uint8_t {
    kTopDisable = 1,
    kTopSelectArg1 = 2,
    kTopSelectArg2 = 3,
    kTopModulate = 4,
    kTopModulate2x = 5,
    kTopModulate4x = 6,
    kTopAdd = 7,
};
// D3DTA_*
constexpr uint8_t kTaSelectMask = 0x0F;
constexpr uint8_t kTaDiffuse = 0x00, kTaCurrent = 0x01, kTaTexture = 0x02, kTaTFactor = 0x03, kTaSpecular = 0x04;
constexpr uint8_t kTaComplement = 0x10, kTaAlphaReplicate = 0x20;

// D3DCMPFUNC
enum CmpFunc : uint8_t {
    kCmpNever = 1,
    kCmpLess = 2,
    kCmpEqual = 3,
    kCmpLessEqual = 4,
    kCmpGreater = 5,
    kCmpNotEqual = 6,
    kCmpGreaterEqual = 7,
    kCmpAlways = 8,
};
// D3DMATERIALCOLORSOURCE
enum MaterialSource : uint8_t { kMcsMaterial = 0, kMcsColor1 = 1, kMcsColor2 = 2 };
// How the per-vertex fog factor is made (FOGENABLE TRUE, FOGTABLEMODE NONE).
enum VertexFog : uint8_t {
    kVertexFogOff = 0,           // FOGENABLE FALSE
    kVertexFogLinear = 1,        // FOGVERTEXMODE LINEAR: f from camera-space |z| (RANGEFOGENABLE FALSE)
    kVertexFogSpecularAlpha = 2, // FOGVERTEXMODE NONE, or XYZRHW vertices: f = specular alpha
};
// D3DSHADEMODE
constexpr uint32_t kShadeFlat = 1, kShadeGouraud = 2;
// D3DFOGMODE (for D3DRS_FOGVERTEXMODE / FOGTABLEMODE)
constexpr uint32_t kFogNone = 0, kFogLinear = 3;
// D3DTSS_TCI_* (the high word of D3DTSS_TEXCOORDINDEX); stored >> 16 in the key.
constexpr uint32_t kTciPassthru = 0x00000, kTciCameraSpaceNormal = 0x10000, kTciCameraSpacePosition = 0x20000;
enum TexCoordSource : uint8_t { kTexSrcPassthru = 0, kTexSrcCameraNormal = 1, kTexSrcCameraPosition = 2 };
// D3DTEXTURETRANSFORMFLAGS
constexpr uint32_t kTtffDisable = 0, kTtffCount1 = 1, kTtffCount2 = 2, kTtffCount3 = 3, kTtffCount4 = 4,
                   kTtffProjected = 256;

constexpr int kMaxLights = 8;       // lights the generator handles at once
constexpr int kMaxStages = 2;       // texture stages 0..1
constexpr int kMaxClipPlanes = 6;   // D3DCLIPPLANE0..5
constexpr int kMaxTexCoordSets = 2; // D3DFVF_TEX0..TEX2

// One texture stage. ops/args are D3DTOP_* / D3DTA_* values verbatim.
struct FfpStageKey {
    uint8_t color_op;        // D3DTSS_COLOROP
    uint8_t color_arg1;      // D3DTSS_COLORARG1 (D3DTA_* incl. COMPLEMENT/ALPHAREPLICATE)
    uint8_t color_arg2;      // D3DTSS_COLORARG2
    uint8_t alpha_op;        // D3DTSS_ALPHAOP
    uint8_t alpha_arg1;      // D3DTSS_ALPHAARG1
    uint8_t alpha_arg2;      // D3DTSS_ALPHAARG2
    uint8_t texcoord_source; // D3DTSS_TEXCOORDINDEX >> 16 (TexCoordSource)
    uint8_t texcoord_index;  // D3DTSS_TEXCOORDINDEX & 0xFFFF: FVF coordinate set
    uint8_t transform_count; // D3DTSS_TEXTURETRANSFORMFLAGS & 0xFF (0 = DISABLE, 2..4)
    uint8_t projected;       // D3DTTFF_PROJECTED set
    uint8_t texture_bound;   // SetTexture(stage, non-NULL)
    uint8_t reserved;        // always 0
};

struct FfpKey {
    uint16_t fvf;              // the FVF (validate_fvf() passed, so it fits)
    uint8_t lighting;          // D3DRS_LIGHTING
    uint8_t specular_enable;   // D3DRS_SPECULARENABLE
    uint8_t normalize_normals; // D3DRS_NORMALIZENORMALS
    uint8_t local_viewer;      // D3DRS_LOCALVIEWER (D3D8 default TRUE)
    uint8_t color_vertex;      // D3DRS_COLORVERTEX (default TRUE)
    uint8_t diffuse_source;    // D3DRS_DIFFUSEMATERIALSOURCE (default D3DMCS_COLOR1)
    uint8_t specular_source;   // D3DRS_SPECULARMATERIALSOURCE (default D3DMCS_COLOR2)
    uint8_t ambient_source;    // D3DRS_AMBIENTMATERIALSOURCE (default D3DMCS_MATERIAL)
    uint8_t emissive_source;   // D3DRS_EMISSIVEMATERIALSOURCE (default D3DMCS_MATERIAL)
    uint8_t vertex_fog;        // VertexFog: FOGENABLE with FOGTABLEMODE NONE, by FOGVERTEXMODE
    uint8_t flat_shade;        // D3DRS_SHADEMODE == D3DSHADE_FLAT
    uint8_t alpha_test_enable; // D3DRS_ALPHATESTENABLE
    uint8_t alpha_func;        // D3DRS_ALPHAFUNC (D3DCMP_*)
    uint8_t clip_plane_mask;   // D3DRS_CLIPPLANEENABLE (bits 0..5)
    // Slot i holds the D3DLIGHTTYPE of FfpUniforms::lights[i]; 0 = unused. The
    // device packs the enabled lights into slots 0..n-1 (in any fixed order).
    uint8_t light_type[kMaxLights];
    FfpStageKey stage[kMaxStages];
    uint8_t reserved[16]; // always 0; keeps sizeof a multiple of 16
};

static_assert(sizeof(FfpStageKey) == 12, "FfpStageKey must have no padding");
static_assert(sizeof(FfpKey) == 64, "FfpKey must have no padding");
static_assert(std::is_trivially_copyable<FfpKey>::value, "FfpKey is hashed bytewise");
#if __cplusplus >= 201703L
static_assert(std::has_unique_object_representations_v<FfpKey>, "FfpKey must have no padding");
#endif

// The D3D8 defaults (CreateDevice / Reset): lighting on, local viewer on, colour
// vertex on with diffuse=COLOR1, specular=COLOR2; stage 0 MODULATE
// (TEXTURE, CURRENT) / SELECTARG1 (TEXTURE); stage 1 DISABLE / DISABLE;
// TEXCOORDINDEX = stage number; ALPHAFUNC ALWAYS. fvf = XYZ.
FfpKey default_key();

// Zeroes every field that cannot change the generated code and resolves
// D3D8's substitutions, so equal outputs give equal keys:
// - XYZRHW: no lighting and no user clip planes (D3D applies neither to
//   pre-transformed vertices; Wine's transformed path likewise), no
//   camera-space texgen (refused by check_key); any vertex fog takes the
//   factor from specular alpha.
// - LIGHTING off: lights, normalize, local viewer, material sources zeroed.
// - COLORVERTEX off, or no DIFFUSE in the FVF: every source = MATERIAL (Wine's
//   rule); COLOR2 without SPECULAR reads the default specular colour 0.
// - A stage whose op reads D3DTA_TEXTURE with no texture bound becomes
//   SELECTARG1(CURRENT) (the stage passes its input through; Wine's
//   is_invalid_op(), what native drivers show).
// - COLOROP DISABLE: this and all later stages zeroed. ALPHAOP DISABLE with
//   COLOROP enabled (undefined in D3D8) passes the current alpha through.
// - Args an op does not read are zeroed; unused stage coordinates zeroed.
FfpKey canonical_key(const FfpKey &key);

// "" if the generator supports the key, else one line naming the first
// unsupported state and value ("D3DTSS_COLOROP[1] = 13 is not supported").
std::string check_key(const FfpKey &key);

// Encode D3D DWORD state values into the key's byte fields; false (and the key
// untouched) for values outside the supported subset, with *error set.
bool set_texcoord_index(FfpStageKey &stage, uint32_t d3d_value, std::string *error);
bool set_texture_transform_flags(FfpStageKey &stage, uint32_t d3d_value, std::string *error);

bool operator==(const FfpKey &a, const FfpKey &b);
inline bool operator!=(const FfpKey &a, const FfpKey &b) { return !(a == b); }
// FNV-1a over the 64 bytes.
size_t hash_key(const FfpKey &key);
struct FfpKeyHash {
    size_t operator()(const FfpKey &k) const { return hash_key(k); }
};

// ---- FVF layout ---------------------------------------------------------------
// Vertex attribute locations, fixed per FVF element (the device's VAO and the
// generated shader both use these).
enum AttribLocation : int {
    kAttribPosition = 0,  // vec3 (XYZ) or vec4 (XYZRHW: x, y, z, rhw)
    kAttribNormal = 1,    // vec3
    kAttribDiffuse = 2,   // D3DCOLOR: glVertexAttribFormat(2, GL_BGRA, GL_UNSIGNED_BYTE, GL_TRUE, off)
    kAttribSpecular = 3,  // D3DCOLOR, same format
    kAttribTexCoord0 = 4, // vec2, coordinate set 0
    kAttribTexCoord1 = 5, // vec2, coordinate set 1
};

struct FvfElement {
    bool present;
    int components;  // 2, 3 or 4 floats; 4 bytes for colours (GL_BGRA size)
    bool is_color;   // D3DCOLOR: 4 unsigned bytes B,G,R,A in memory, normalized
    uint32_t offset; // byte offset within the vertex
};

struct FvfLayout {
    FvfElement position;                   // location 0
    FvfElement normal;                     // location 1
    FvfElement diffuse;                    // location 2
    FvfElement specular;                   // location 3
    FvfElement texcoord[kMaxTexCoordSets]; // locations 4, 5
    uint32_t stride;
    int texcoord_count;
    bool rhw; // XYZRHW (pre-transformed)
};

// "" if the FVF is in the supported subset, else one line naming the bits:
// "FVF 0x1: unsupported bits 0x1 (D3DFVF_RESERVED0)". A position is required.
std::string validate_fvf(uint32_t fvf);
// Offsets in D3D8 memory order: position (12 or 16), NORMAL 12, DIFFUSE 4,
// SPECULAR 4, TEXn 8 each. Only meaningful when validate_fvf(fvf) is "".
FvfLayout fvf_layout(uint32_t fvf);

} // namespace ffp
} // namespace d3dx_compat

namespace std {
template <>
struct hash<d3dx_compat::ffp::FfpKey> {
    size_t operator()(const d3dx_compat::ffp::FfpKey &k) const { return d3dx_compat::ffp::hash_key(k); }
};
} // namespace std

#endif // D3DX_COMPAT_BACKEND_FFP_KEY_H
