// D3D8 state blocks (IDirect3DDevice8::CreateStateBlock, BeginStateBlock /
// EndStateBlock, ApplyStateBlock, CaptureStateBlock, DeleteStateBlock).
//
// A StateBlock is a set of device states ("which ones": the contained_* flags)
// and a value for each of them. CreateStateBlock(type) contains the states of
// the type and captures their current values; a recorded block contains the
// states set between BeginStateBlock and EndStateBlock, with the values set.
// Device8 fills and applies blocks (state_block.cpp); this file is the data.
//
// Resources a block refers to (textures, the stream 0 vertex buffer, the index
// buffer) are held by internal references, as the device's own bindings: the
// public refcount D3D8 reports does not change (Wine's d3d8 test_refcount), and
// the object stays alive while a block can still apply it.
#pragma once

#include <bitset>
#include <map>

#include "d3d8.h"

namespace d3dx_compat {

class Texture8;
class VertexBuffer8;
class IndexBuffer8;

// Known D3D8 render-state / texture-stage-state numbers (device8_state.cpp).
bool is_d3d8_render_state(DWORD state);
bool is_d3d8_stage_state(DWORD type);

// The D3D8 SDK's lists of "pixel" and "vertex" states for
// D3DSBT_PIXELSTATE / D3DSBT_VERTEXSTATE (some states are in both).
bool is_pixel_render_state(DWORD state);
bool is_vertex_render_state(DWORD state);
bool is_pixel_stage_state(DWORD type);
bool is_vertex_stage_state(DWORD type);

struct StateBlock {
    static constexpr int kRenderStates = 256;
    static constexpr int kStages = 8;
    static constexpr int kStageStates = 32;
    static constexpr int kTextureStages = 2;
    static constexpr int kClipPlanes = 6;
    // World, view, projection, texture 0, texture 1 (the transforms the device stores).
    static constexpr int kTransforms = 5;

    StateBlock() = default;
    ~StateBlock(); // releases the internal references
    StateBlock(const StateBlock &) = delete;
    StateBlock &operator=(const StateBlock &) = delete;

    // Reference-counted setters (the old value's reference goes after the new one is taken).
    void set_texture(int stage, Texture8 *t);
    void set_stream0(VertexBuffer8 *vb, UINT stride);
    void set_indices(IndexBuffer8 *ib, UINT base);

    std::bitset<kRenderStates> contained_rs;
    DWORD rs[kRenderStates] = {};
    std::bitset<kStageStates> contained_tss[kStages];
    DWORD tss[kStages][kStageStates] = {};
    std::bitset<kTransforms> contained_transforms;
    D3DMATRIX transforms[kTransforms] = {};
    bool contained_viewport = false;
    D3DVIEWPORT8 viewport = {};
    bool contained_material = false;
    D3DMATERIAL8 material = {};
    // Lights: each entry holds its parameters and/or its enable flag.
    // all_lights: a D3DSBT_ALL / D3DSBT_VERTEXSTATE block: Capture takes every
    // light the device has (a recorded block re-captures only its entries).
    struct Light {
        bool has_light = false, has_enable = false;
        D3DLIGHT8 light = {};
        bool enabled = false;
    };
    bool all_lights = false;
    std::map<DWORD, Light> lights;
    std::bitset<kClipPlanes> contained_clip_planes;
    float clip_planes[kClipPlanes][4] = {};
    std::bitset<kTextureStages> contained_textures;
    Texture8 *textures[kTextureStages] = {};
    bool contained_stream0 = false;
    VertexBuffer8 *stream0 = nullptr;
    UINT stream0_stride = 0;
    bool contained_indices = false;
    IndexBuffer8 *indices = nullptr;
    UINT base_vertex_index = 0;
    bool contained_fvf = false;
    DWORD fvf = 0;
};

} // namespace d3dx_compat
