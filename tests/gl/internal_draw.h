// Test support: a minimal draw path of its own, beside the fixed-function
// one: triangles with positions given in D3D clip space, an optional D3D
// matrix (uploaded untransposed), an optional texture sampled with D3D UVs,
// D3D8 pixel centres. It pins the bridge's conventions by pixel tests
// independently of the shader generator, with the same bridge functions the
// device's draw path uses. It drives GL through the device's function table
// and then invalidates the renderer's state cache.
#pragma once

#include "d3d8.h"

namespace d3dx_compat {

class Device8;

struct InternalVertex {
    float x, y, z, w; // D3D clip space (before the optional transform)
    float u, v;       // D3D texture coordinates, v = 0 at the top row
    D3DCOLOR diffuse; // used when no texture is given
};

struct InternalDrawOptions {
    const D3DMATRIX *transform = nullptr; // row-vector D3D matrix: v' = v * M
    IDirect3DTexture8 *texture = nullptr; // sampled with point filtering, clamped
    bool cull_counter_clockwise = false;  // D3DCULL_CCW (the D3D default)
    bool depth_test_less = false;         // D3DCMP_LESS with z writes
    bool d3d_pixel_centers = true;        // false only to show what the offset fixes
};

HRESULT internal_draw_triangles(Device8 &device, const InternalVertex *vertices, UINT vertex_count,
                                const InternalDrawOptions &options);

} // namespace d3dx_compat
