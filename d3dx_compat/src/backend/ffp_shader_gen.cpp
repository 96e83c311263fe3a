// ffp_shader_gen.cpp - FfpKey -> GLSL 4.50 core. The formulas are D3D8's
// fixed-function equations; docs/fixed-function.md derives each one, and
// tests/ffp/ffp_reference.cpp computes the same on the CPU for the tests.
#include "ffp_shader_gen.h"

#include <string>

namespace d3dx_compat {
namespace ffp {

namespace {

std::string num(int i) { return std::to_string(i); }

bool rhw_of(const FfpKey &k) { return (k.fvf & kFvfPositionMask) == kFvfXyzRhw; }

bool stage_active(const FfpKey &k, int s)
{
    for (int i = 0; i <= s; ++i)
        if (k.stage[i].color_op == kTopDisable) return false;
    return true;
}
// canonical_key() leaves texture_bound set only where an op reads the texture.
bool stage_samples(const FfpKey &k, int s) { return stage_active(k, s) && k.stage[s].texture_bound; }

int clip_count(const FfpKey &k)
{
    int n = 0;
    for (int i = 0; i < kMaxClipPlanes; ++i)
        if (k.clip_plane_mask & (1u << i)) n = i + 1;
    return n;
}

const char *material_color(uint8_t source, const char *material)
{
    // canonical_key() folded the sources to MATERIAL unless the vertex has a
    // diffuse colour; a missing specular reads the constant default 0.
    if (source == kMcsColor1) return "a_diffuse";
    if (source == kMcsColor2) return "a_specular";
    return material;
}

std::string vertex_shader(const FfpKey &k)
{
    const bool rhw = rhw_of(k);
    const bool has_normal = (k.fvf & kFvfNormal) != 0;
    const bool has_diffuse = (k.fvf & kFvfDiffuse) != 0;
    const bool has_specular = (k.fvf & kFvfSpecular) != 0;
    const int tex_sets = static_cast<int>((k.fvf & kFvfTexCountMask) >> kFvfTexCountShift);
    const char *flat = k.flat_shade ? "flat " : "";
    const int clips = clip_count(k);

    std::string s = "#version 450 core\n";
    s += uniform_block_glsl();
    s += std::string("layout(location = 0) in ") + (rhw ? "vec4" : "vec3") + " a_position;\n";
    if (has_normal) s += "layout(location = 1) in vec3 a_normal;\n";
    if (has_diffuse) s += "layout(location = 2) in vec4 a_diffuse;\n";
    if (has_specular) s += "layout(location = 3) in vec4 a_specular;\n";
    for (int i = 0; i < tex_sets && i < kMaxTexCoordSets; ++i)
        s += "layout(location = " + num(kAttribTexCoord0 + i) + ") in vec2 a_texcoord" + num(i) + ";\n";
    s += std::string(flat) + "out vec4 v_diffuse;\n";
    s += std::string(flat) + "out vec4 v_specular;\n";
    for (int st = 0; st < kMaxStages; ++st)
        if (stage_samples(k, st)) s += "out vec3 v_tex" + num(st) + ";\n";
    if (k.vertex_fog) s += "out float v_fog;\n";
    if (clips) s += "out float gl_ClipDistance[" + num(clips) + "];\n";
    s += "void main() {\n";
    if (!has_diffuse) s += "  const vec4 a_diffuse = vec4(1.0);\n";   // D3D default diffuse 0xFFFFFFFF
    if (!has_specular) s += "  const vec4 a_specular = vec4(0.0);\n"; // and specular 0
    if (rhw) {
        // Pre-transformed: x, y in render-target pixels, z in 0..1, rhw = 1/w.
        s += "  float w = a_position.w != 0.0 ? 1.0 / a_position.w : 1.0;\n"
             "  vec2 ndc = vec2(2.0 * (a_position.x - ffp.viewport.x) / ffp.viewport.z - 1.0,\n"
             "                  1.0 - 2.0 * (a_position.y - ffp.viewport.y) / ffp.viewport.w);\n"
             "  vec4 clip = vec4(ndc * w, a_position.z * w, w);\n";
    } else {
        s += "  vec4 wpos = ffp.world * vec4(a_position, 1.0);\n"
             "  vec4 cpos = ffp.world_view * vec4(a_position, 1.0);\n"
             "  vec4 clip = ffp.projection * cpos;\n";
        for (int i = 0; i < clips; ++i) {
            if (k.clip_plane_mask & (1u << i))
                s += "  gl_ClipDistance[" + num(i) + "] = dot(ffp.clip_planes[" + num(i) + "], wpos);\n";
            else
                s += "  gl_ClipDistance[" + num(i) + "] = 1.0;\n";
        }
        bool need_normal = k.lighting != 0;
        for (int st = 0; st < kMaxStages; ++st)
            if (stage_samples(k, st) && k.stage[st].texcoord_source == kTexSrcCameraNormal) need_normal = true;
        if (need_normal) {
            if (has_normal) {
                s += "  vec3 n = ffp.normal_matrix * a_normal;\n";
                if (k.normalize_normals) s += "  if (dot(n, n) > 0.0) n = normalize(n);\n";
            } else {
                s += "  vec3 n = vec3(0.0);\n"; // D3D lights a vertex without a normal with N = 0
            }
        }
    }
    // D3D NDC -> GL NDC: optional y flip, then the pixel-centre shift (in clip units).
    s += "  gl_Position = vec4(clip.x + ffp.ndc_offset.x * clip.w,\n"
         "                     ffp.y_flip * clip.y + ffp.ndc_offset.y * clip.w, clip.z, clip.w);\n";

    if (k.lighting && !rhw) {
        const std::string md = material_color(k.diffuse_source, "ffp.material.diffuse");
        const std::string ms = material_color(k.specular_source, "ffp.material.specular");
        const std::string ma = material_color(k.ambient_source, "ffp.material.ambient");
        const std::string me = material_color(k.emissive_source, "ffp.material.emissive");
        s += "  vec3 P = cpos.xyz;\n"
             "  vec3 amb = vec3(0.0), dif = vec3(0.0), spe = vec3(0.0);\n";
        if (k.specular_enable)
            s += k.local_viewer ? "  vec3 V = -normalize(P);\n"
                                : "  const vec3 V = vec3(0.0, 0.0, -1.0);\n"; // viewer at -infinity z (LH camera)
        for (int i = 0; i < kMaxLights; ++i) {
            const uint8_t type = k.light_type[i];
            if (type == kLightNone) continue;
            const std::string L = "ffp.lights[" + num(i) + "]";
            s += "  {\n";
            if (type == kLightDirectional) {
                s += "    vec3 L = -normalize(mat3(ffp.view) * " + L +
                     ".direction.xyz);\n"
                     "    float att = 1.0;\n";
            } else {
                s += "    vec3 d = (ffp.view * vec4(" + L +
                     ".position.xyz, 1.0)).xyz - P;\n"
                     "    float dist = length(d);\n"
                     "    vec3 L = dist > 0.0 ? d / dist : vec3(0.0);\n"
                     "    float att = dist > " +
                     L + ".range ? 0.0 : 1.0 / (" + L + ".attenuation0 + " + L + ".attenuation1 * dist + " + L +
                     ".attenuation2 * dist * dist);\n";
                if (type == kLightSpot) {
                    s += "    float rho = dot(-L, normalize(mat3(ffp.view) * " + L +
                         ".direction.xyz));\n"
                         "    float ct = " +
                         L + ".cos_half_theta, cp = " + L +
                         ".cos_half_phi;\n"
                         "    att *= rho > ct ? 1.0 : (rho <= cp ? 0.0 : pow((rho - cp) / (ct - cp), " +
                         L + ".falloff));\n";
                }
            }
            s += "    amb += " + L +
                 ".ambient.rgb * att;\n"
                 "    float ndl = dot(n, L);\n"
                 "    if (ndl > 0.0) {\n"
                 "      dif += " +
                 L + ".diffuse.rgb * (ndl * att);\n";
            if (k.specular_enable)
                s += "      float ndh = dot(n, normalize(V + L));\n"
                     "      if (ndh > 0.0) spe += " +
                     L + ".specular.rgb * (pow(ndh, ffp.material.power) * att);\n";
            s += "    }\n  }\n";
        }
        s += "  v_diffuse = clamp(vec4(" + ma + ".rgb * (ffp.global_ambient.rgb + amb) + " + md + ".rgb * dif + " + me +
             ".rgb, " + md + ".a), 0.0, 1.0);\n";
        if (k.specular_enable)
            s += "  v_specular = clamp(vec4(" + ms + ".rgb * spe, " + ms + ".a), 0.0, 1.0);\n";
        else
            s += "  v_specular = vec4(0.0);\n";
    } else {
        s += "  v_diffuse = a_diffuse;\n  v_specular = a_specular;\n";
    }

    for (int st = 0; st < kMaxStages; ++st) {
        if (!stage_samples(k, st)) continue;
        const FfpStageKey &sk = k.stage[st];
        std::string src;
        if (sk.texcoord_source == kTexSrcCameraPosition) {
            src = "vec4(cpos.xyz, 1.0)";
        } else if (sk.texcoord_source == kTexSrcCameraNormal) {
            src = "vec4(n, 1.0)";
        } else if (sk.texcoord_index < tex_sets) {
            // D3D8 extends a 2D coordinate to (u, v, 1, 0) before the texture matrix,
            // which is why _31/_32 translate 2D coordinates.
            src = "vec4(a_texcoord" + num(sk.texcoord_index) + ", 1.0, 0.0)";
        } else {
            src = "vec4(0.0, 0.0, 1.0, 0.0)"; // refused by check_key
        }
        const std::string t = "t" + num(st);
        s += "  vec4 " + t + " = " + src + ";\n";
        if (sk.transform_count != kTtffDisable) s += "  " + t + " = ffp.texture_matrix[" + num(st) + "] * " + t + ";\n";
        // v_texN = (s, t, q); the fragment shader divides by q per pixel.
        std::string out = "vec3(" + t + ".xy, 1.0)";
        if (sk.projected && sk.transform_count == kTtffCount2) out = "vec3(" + t + ".x, 0.0, " + t + ".y)";
        if (sk.projected && sk.transform_count == kTtffCount3) out = "vec3(" + t + ".xy, " + t + ".z)";
        if (sk.projected && sk.transform_count == kTtffCount4) out = "vec3(" + t + ".xy, " + t + ".w)";
        s += "  v_tex" + num(st) + " = " + out + ";\n";
    }

    if (k.vertex_fog == kVertexFogSpecularAlpha)
        s += "  v_fog = a_specular.a;\n"; // the application's fog factor (the input specular alpha)
    else if (k.vertex_fog == kVertexFogLinear)
        s += "  v_fog = clamp((ffp.fog_end - abs(cpos.z)) / (ffp.fog_end - ffp.fog_start), 0.0, 1.0);\n";
    s += "}\n";
    return s;
}

std::string arg_expr(uint8_t arg, bool first_stage, int stage)
{
    std::string v;
    switch (arg & kTaSelectMask) {
    case kTaDiffuse: v = "v_diffuse"; break;
    case kTaCurrent: v = first_stage ? "v_diffuse" : "cur"; break; // stage 0: CURRENT = diffuse
    case kTaTexture: v = "tex" + num(stage); break;
    case kTaTFactor: v = "ffp.texture_factor"; break;
    case kTaSpecular: v = "v_specular"; break;
    default: v = "vec4(0.0)"; break;
    }
    if (arg & kTaComplement) v = "(vec4(1.0) - " + v + ")";
    if (arg & kTaAlphaReplicate) v = v + ".aaaa";
    return v;
}

std::string op_expr(uint8_t op, const std::string &a1, const std::string &a2)
{
    switch (op) {
    case kTopSelectArg1: return a1;
    case kTopSelectArg2: return a2;
    case kTopModulate: return "(" + a1 + " * " + a2 + ")";
    case kTopModulate2x: return "clamp(2.0 * " + a1 + " * " + a2 + ", 0.0, 1.0)";
    case kTopModulate4x: return "clamp(4.0 * " + a1 + " * " + a2 + ", 0.0, 1.0)";
    case kTopAdd: return "clamp(" + a1 + " + " + a2 + ", 0.0, 1.0)";
    default: return a1;
    }
}

const char *cmp_expr(uint8_t func)
{
    switch (func) {
    case kCmpNever: return "false";
    case kCmpLess: return "a8 < ffp.alpha_ref";
    case kCmpEqual: return "a8 == ffp.alpha_ref";
    case kCmpLessEqual: return "a8 <= ffp.alpha_ref";
    case kCmpGreater: return "a8 > ffp.alpha_ref";
    case kCmpNotEqual: return "a8 != ffp.alpha_ref";
    case kCmpGreaterEqual: return "a8 >= ffp.alpha_ref";
    default: return "true";
    }
}

std::string fragment_shader(const FfpKey &k)
{
    const char *flat = k.flat_shade ? "flat " : "";
    std::string s = "#version 450 core\n";
    s += uniform_block_glsl();
    s += std::string(flat) + "in vec4 v_diffuse;\n";
    s += std::string(flat) + "in vec4 v_specular;\n";
    for (int st = 0; st < kMaxStages; ++st)
        if (stage_samples(k, st)) {
            s += "in vec3 v_tex" + num(st) + ";\n";
            s += "layout(binding = " + num(st) + ") uniform sampler2D ffp_tex" + num(st) + ";\n";
        }
    if (k.vertex_fog) s += "in float v_fog;\n";
    s += "layout(location = 0) out vec4 frag_color;\n"
         "void main() {\n"
         "  vec4 cur = v_diffuse;\n";
    for (int st = 0; st < kMaxStages; ++st) {
        if (!stage_active(k, st)) break;
        const FfpStageKey &sk = k.stage[st];
        if (stage_samples(k, st))
            s += "  vec4 tex" + num(st) + " = texture(ffp_tex" + num(st) + ", v_tex" + num(st) + ".xy / v_tex" +
                 num(st) + ".z);\n";
        const bool first = st == 0;
        const std::string c =
            op_expr(sk.color_op, arg_expr(sk.color_arg1, first, st), arg_expr(sk.color_arg2, first, st));
        const std::string a =
            op_expr(sk.alpha_op, arg_expr(sk.alpha_arg1, first, st), arg_expr(sk.alpha_arg2, first, st));
        s += "  cur = clamp(vec4((" + c + ").rgb, (" + a + ").a), 0.0, 1.0);\n";
    }
    if (k.specular_enable) s += "  cur.rgb = min(cur.rgb + v_specular.rgb, vec3(1.0));\n";
    if (k.vertex_fog) s += "  cur.rgb = mix(ffp.fog_color.rgb, cur.rgb, v_fog);\n";
    if (k.alpha_test_enable && k.alpha_func != kCmpAlways) {
        // D3D compares the 8-bit alpha with ALPHAREF (0..255).
        s += "  float a8 = floor(cur.a * 255.0 + 0.5);\n";
        s += std::string("  if (!(") + cmp_expr(k.alpha_func) + ")) discard;\n";
    }
    s += "  frag_color = cur;\n}\n";
    return s;
}

} // namespace

const std::string &uniform_block_glsl()
{
    static const std::string kBlock = "struct FfpLight {\n"
                                      "  vec4 diffuse; vec4 specular; vec4 ambient; vec4 position; vec4 direction;\n"
                                      "  float range; float falloff; float attenuation0; float attenuation1;\n"
                                      "  float attenuation2; float cos_half_theta; float cos_half_phi; float pad0;\n"
                                      "};\n"
                                      "struct FfpMaterial {\n"
                                      "  vec4 diffuse; vec4 ambient; vec4 specular; vec4 emissive;\n"
                                      "  float power; float pad0; float pad1; float pad2;\n"
                                      "};\n"
                                      "layout(std140, binding = 0) uniform FfpUniforms {\n"
                                      "  mat4 world; mat4 view; mat4 projection; mat4 world_view;\n"
                                      "  mat3 normal_matrix;\n"
                                      "  mat4 texture_matrix[2];\n"
                                      "  FfpLight lights[8];\n"
                                      "  FfpMaterial material;\n"
                                      "  vec4 global_ambient; vec4 texture_factor; vec4 fog_color;\n"
                                      "  vec4 viewport; vec4 ndc_offset;\n"
                                      "  vec4 clip_planes[6];\n"
                                      "  float fog_start; float fog_end; float alpha_ref; float y_flip;\n"
                                      "} ffp;\n";
    return kBlock;
}

FfpShaderSource generate_shaders(const FfpKey &key)
{
    const FfpKey k = canonical_key(key);
    return FfpShaderSource{vertex_shader(k), fragment_shader(k)};
}

} // namespace ffp
} // namespace d3dx_compat
