// ffp_state.cpp - D3D8 state arrays -> FfpKey, with the subset's refusals.
#include "ffp_state.h"

#include <cstdio>

#include "d3d8types.h"

namespace d3dx_compat {
namespace ffp {

namespace {

std::string msg(const char *fmt, unsigned a, unsigned b = 0, unsigned c = 0)
{
    char buf[200];
    std::snprintf(buf, sizeof buf, fmt, a, b, c);
    return buf;
}

bool byte_value(uint32_t v, uint8_t *out)
{
    if (v > 0xFFu) return false;
    *out = static_cast<uint8_t>(v);
    return true;
}

} // namespace

std::string build_key(const FfpStateView &st, FfpKey *out)
{
    if (!st.render_states || st.render_state_count <= D3DRS_CLIPPLANEENABLE ||
        (st.stage_count > 0 && !st.stage_states) || st.stage_state_count <= D3DTSS_RESULTARG)
        return "build_key(): state arrays too short";
    const std::string fvf_error = validate_fvf(st.fvf);
    if (!fvf_error.empty()) return fvf_error;
    auto rs = [&](D3DRENDERSTATETYPE s) { return st.render_states[s]; };

    FfpKey k = default_key();
    k.fvf = static_cast<uint16_t>(st.fvf);
    k.lighting = rs(D3DRS_LIGHTING) != 0;
    k.specular_enable = rs(D3DRS_SPECULARENABLE) != 0;
    k.normalize_normals = rs(D3DRS_NORMALIZENORMALS) != 0;
    k.local_viewer = rs(D3DRS_LOCALVIEWER) != 0;
    k.color_vertex = rs(D3DRS_COLORVERTEX) != 0;
    const D3DRENDERSTATETYPE sources[4] = {D3DRS_DIFFUSEMATERIALSOURCE, D3DRS_SPECULARMATERIALSOURCE,
                                           D3DRS_AMBIENTMATERIALSOURCE, D3DRS_EMISSIVEMATERIALSOURCE};
    const char *source_names[4] = {"D3DRS_DIFFUSEMATERIALSOURCE", "D3DRS_SPECULARMATERIALSOURCE",
                                   "D3DRS_AMBIENTMATERIALSOURCE", "D3DRS_EMISSIVEMATERIALSOURCE"};
    uint8_t *source_fields[4] = {&k.diffuse_source, &k.specular_source, &k.ambient_source, &k.emissive_source};
    for (int i = 0; i < 4; ++i) {
        const uint32_t v = rs(sources[i]);
        if (v > D3DMCS_COLOR2) return std::string(source_names[i]) + msg(" = %u is not a D3DMATERIALCOLORSOURCE", v);
        *source_fields[i] = static_cast<uint8_t>(v);
    }

    const uint32_t shade = rs(D3DRS_SHADEMODE);
    if (shade != D3DSHADE_FLAT && shade != D3DSHADE_GOURAUD)
        return msg("D3DRS_SHADEMODE = %u is not supported (FLAT, GOURAUD)", shade);
    k.flat_shade = shade == D3DSHADE_FLAT;

    if (rs(D3DRS_VERTEXBLEND) != D3DVBF_DISABLE)
        return msg("D3DRS_VERTEXBLEND = %u is not supported (DISABLE only)", rs(D3DRS_VERTEXBLEND));

    k.vertex_fog = kVertexFogOff;
    if (rs(D3DRS_FOGENABLE)) {
        if (rs(D3DRS_FOGTABLEMODE) != D3DFOG_NONE)
            return msg("D3DRS_FOGTABLEMODE = %u is not supported (pixel fog; use FOGVERTEXMODE LINEAR)",
                       rs(D3DRS_FOGTABLEMODE));
        const uint32_t vm = rs(D3DRS_FOGVERTEXMODE);
        if (vm == D3DFOG_NONE) {
            k.vertex_fog = kVertexFogSpecularAlpha;
        } else if (vm == D3DFOG_LINEAR) {
            if (rs(D3DRS_RANGEFOGENABLE) && (st.fvf & kFvfPositionMask) != kFvfXyzRhw)
                return "D3DRS_RANGEFOGENABLE = TRUE is not supported";
            k.vertex_fog = kVertexFogLinear;
        } else {
            return msg("D3DRS_FOGVERTEXMODE = %u is not supported (NONE, LINEAR)", vm);
        }
    }

    k.alpha_test_enable = rs(D3DRS_ALPHATESTENABLE) != 0;
    if (!byte_value(rs(D3DRS_ALPHAFUNC), &k.alpha_func) || k.alpha_func < kCmpNever || k.alpha_func > kCmpAlways)
        return msg("D3DRS_ALPHAFUNC = %u is not a D3DCMPFUNC", rs(D3DRS_ALPHAFUNC));

    // D3DRS_CLIPPING FALSE turns user clip planes off too. Bits above plane 5
    // name planes the device does not have (MaxUserClipPlanes 6; SetClipPlane
    // refuses them, so they would stay (0, 0, 0, 0), which clips nothing): ignored.
    const uint32_t planes = (rs(D3DRS_CLIPPING) ? rs(D3DRS_CLIPPLANEENABLE) : 0u) & ((1u << kMaxClipPlanes) - 1u);
    k.clip_plane_mask = static_cast<uint8_t>(planes);

    if (k.lighting) {
        if (st.enabled_light_count > kMaxLights)
            return msg("%u lights enabled: at most %u are supported", static_cast<unsigned>(st.enabled_light_count),
                       static_cast<unsigned>(kMaxLights));
        for (int i = 0; i < st.enabled_light_count; ++i) {
            const uint32_t t = st.enabled_light_types[i];
            if (t < D3DLIGHT_POINT || t > D3DLIGHT_DIRECTIONAL) return msg("D3DLIGHTTYPE %u is not supported", t);
            k.light_type[i] = static_cast<uint8_t>(t);
        }
    }

    bool cascade = true; // every stage so far enabled
    for (int s = 0; s < st.stage_count; ++s) {
        const uint32_t *ts = st.stage_states[s];
        if (s >= kMaxStages) {
            if (cascade && ts[D3DTSS_COLOROP] != D3DTOP_DISABLE)
                return msg("texture stage %u enabled (D3DTSS_COLOROP = %u): only stages 0..1 are supported",
                           static_cast<unsigned>(s), ts[D3DTSS_COLOROP]);
            break;
        }
        cascade = cascade && ts[D3DTSS_COLOROP] != D3DTOP_DISABLE;
        FfpStageKey &sk = k.stage[s];
        const struct {
            D3DTEXTURESTAGESTATETYPE state;
            const char *name;
            uint8_t *field;
        } bytes[] = {{D3DTSS_COLOROP, "D3DTSS_COLOROP", &sk.color_op},
                     {D3DTSS_COLORARG1, "D3DTSS_COLORARG1", &sk.color_arg1},
                     {D3DTSS_COLORARG2, "D3DTSS_COLORARG2", &sk.color_arg2},
                     {D3DTSS_ALPHAOP, "D3DTSS_ALPHAOP", &sk.alpha_op},
                     {D3DTSS_ALPHAARG1, "D3DTSS_ALPHAARG1", &sk.alpha_arg1},
                     {D3DTSS_ALPHAARG2, "D3DTSS_ALPHAARG2", &sk.alpha_arg2}};
        for (const auto &b : bytes)
            if (!byte_value(ts[b.state], b.field))
                return std::string(b.name) + msg("[%u] = 0x%x is not supported", static_cast<unsigned>(s), ts[b.state]);
        if (ts[D3DTSS_RESULTARG] != D3DTA_CURRENT)
            return msg("D3DTSS_RESULTARG[%u] = 0x%x is not supported (CURRENT only)", static_cast<unsigned>(s),
                       ts[D3DTSS_RESULTARG]);
        std::string err;
        if (!set_texcoord_index(sk, ts[D3DTSS_TEXCOORDINDEX], &err) ||
            !set_texture_transform_flags(sk, ts[D3DTSS_TEXTURETRANSFORMFLAGS], &err))
            return err + msg(" (stage %u)", static_cast<unsigned>(s));
        sk.texture_bound = st.texture_bound && st.texture_bound[s];
    }
    for (int s = st.stage_count; s < kMaxStages; ++s) {
        k.stage[s].color_op = kTopDisable;
        k.stage[s].alpha_op = kTopDisable;
    }

    // Check the raw key: canonical_key() would hide e.g. an unsupported op on
    // a stage whose texture is missing.
    const std::string err = check_key(k);
    if (!err.empty()) return err;
    *out = canonical_key(k);
    return "";
}

} // namespace ffp
} // namespace d3dx_compat
