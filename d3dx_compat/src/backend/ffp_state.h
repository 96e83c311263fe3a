// ffp_state.h - build an FfpKey from the device's verbatim D3D8 state arrays.
//
// WHAT IT DOES: reads the render states and texture stage states that change
// the generated program, refuses values outside the supported subset with one
// line naming the state and value, and returns canonical_key() of the result.
// DOES NOT: store state, validate states that do not reach the generated code
// (blending, depth, stencil, sampler states: the device's), or fill uniforms.
#ifndef D3DX_COMPAT_BACKEND_FFP_STATE_H
#define D3DX_COMPAT_BACKEND_FFP_STATE_H

#include <cstddef>
#include <cstdint>
#include <string>

#include "ffp_key.h"

namespace d3dx_compat {
namespace ffp {

struct FfpStateView {
    uint32_t fvf;                  // SetVertexShader(FVF)
    const uint32_t *render_states; // indexed by D3DRENDERSTATETYPE
    size_t render_state_count;     // > D3DRS_CLIPPLANEENABLE (152)
    // stage_states[s] indexed by D3DTEXTURESTAGESTATETYPE, for s < stage_count
    // (the device's 8 stages; stages 2.. must have COLOROP DISABLE).
    const uint32_t *const *stage_states;
    size_t stage_state_count; // > D3DTSS_RESULTARG (28)
    int stage_count;
    const bool *texture_bound; // [stage_count]: SetTexture(s) non-NULL
    // D3DLIGHTTYPE of each enabled light, in the order the device packs them
    // into FfpUniforms::lights.
    const uint32_t *enabled_light_types;
    int enabled_light_count;
};

// "" and *out = canonical key, or a one-line reason (and *out untouched).
std::string build_key(const FfpStateView &state, FfpKey *out);

} // namespace ffp
} // namespace d3dx_compat

#endif // D3DX_COMPAT_BACKEND_FFP_STATE_H
