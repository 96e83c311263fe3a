// D3D8 state blocks, label device. The expectations are those of Wine's d3d8
// tests (dlls/d3d8/tests/stateblock.c and device.c), which pass on Windows;
// each test names the Wine test it re-expresses. Every value type the device
// stores is covered: render states, texture stage states, transforms, the
// viewport, the material, lights and their enable flag, clip planes,
// textures, stream 0, the indices and the vertex shader (FVF).
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "device/diagnostics.h"
#include "test_device.h"

using d3dx_compat_test::DeviceTest;
using d3dx_compat_test::refcount;

namespace {

DWORD fbits(float f)
{
    DWORD d;
    std::memcpy(&d, &f, 4);
    return d;
}

D3DMATRIX matrix(float diagonal, float tx)
{
    D3DMATRIX m = {};
    m._11 = m._22 = m._33 = diagonal;
    m._44 = 1.0f;
    m._41 = tx;
    return m;
}

// One value of every kind of state the device stores. The render states and
// stage states are chosen by the D3D8 SDK's lists: ZFUNC and SRCBLEND are
// pixel states only, LIGHTING and CULLMODE vertex states only, FOGSTART and
// SHADEMODE both; COLOROP is a pixel stage state, TEXCOORDINDEX both.
struct Values {
    DWORD zfunc, srcblend;        // pixel
    DWORD lighting, cullmode;     // vertex
    DWORD fogstart, shademode;    // pixel and vertex
    DWORD colorop0;               // pixel stage state
    DWORD texcoordindex1;         // pixel and vertex stage state
    D3DMATRIX world;              // D3DSBT_ALL only (as everything below but the light and FVF)
    D3DVIEWPORT8 viewport;
    D3DMATERIAL8 material;
    D3DLIGHT8 light0;             // vertex (with its enable flag)
    bool light0_enabled;
    float clip_plane0[4];
    IDirect3DBaseTexture8 *texture0;
    IDirect3DVertexBuffer8 *stream0;
    UINT stride;
    IDirect3DIndexBuffer8 *indices;
    UINT base_vertex_index;
    DWORD fvf;                    // vertex
};

enum Field {
    f_zfunc, f_srcblend, f_lighting, f_cullmode, f_fogstart, f_shademode, f_colorop0, f_texcoordindex1, f_world,
    f_viewport, f_material, f_light0, f_light0_enable, f_clip_plane0, f_texture0, f_stream0, f_indices, f_fvf,
    f_count
};
const char *const kFieldNames[f_count] = {"ZFUNC", "SRCBLEND", "LIGHTING", "CULLMODE", "FOGSTART", "SHADEMODE",
                                          "COLOROP[0]", "TEXCOORDINDEX[1]", "WORLD", "viewport", "material",
                                          "light 0", "light 0 enable", "clip plane 0", "texture 0", "stream 0",
                                          "indices", "FVF"};

class StateBlockTest : public DeviceTest {
protected:
    void SetUp() override
    {
        DeviceTest::SetUp();
        if (!device_) return;
        ASSERT_EQ(device_->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &texture_), D3D_OK);
        ASSERT_EQ(device_->CreateVertexBuffer(64, 0, 0, D3DPOOL_MANAGED, &vb_), D3D_OK);
        ASSERT_EQ(device_->CreateIndexBuffer(64, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, &ib_), D3D_OK);

        def_ = {};
        def_.zfunc = D3DCMP_LESSEQUAL;
        def_.srcblend = D3DBLEND_ONE;
        def_.lighting = TRUE;
        def_.cullmode = D3DCULL_CCW;
        def_.fogstart = fbits(0.0f);
        def_.shademode = D3DSHADE_GOURAUD;
        def_.colorop0 = D3DTOP_MODULATE;
        def_.texcoordindex1 = 1;
        def_.world = matrix(1.0f, 0.0f);
        def_.viewport = {0, 0, 64, 64, 0.0f, 1.0f};
        def_.light0.Type = D3DLIGHT_DIRECTIONAL;
        def_.light0.Diffuse.r = def_.light0.Diffuse.g = def_.light0.Diffuse.b = 1.0f;
        def_.light0.Direction.z = 1.0f;
        def_.light0_enabled = false;
        def_.fvf = D3DFVF_XYZ | D3DFVF_DIFFUSE;

        test_ = def_;
        test_.zfunc = D3DCMP_GREATER;
        test_.srcblend = D3DBLEND_SRCALPHA;
        test_.lighting = FALSE;
        test_.cullmode = D3DCULL_NONE;
        test_.fogstart = fbits(0.5f);
        test_.shademode = D3DSHADE_FLAT;
        test_.colorop0 = D3DTOP_SELECTARG2;
        test_.texcoordindex1 = 0;
        test_.world = matrix(2.0f, 3.0f);
        test_.viewport = {8, 8, 32, 16, 0.25f, 0.75f};
        test_.material.Diffuse.r = 1.0f;
        test_.material.Power = 4.0f;
        test_.light0 = {};
        test_.light0.Type = D3DLIGHT_POINT;
        test_.light0.Diffuse.g = 0.5f;
        test_.light0.Position = {1.0f, 2.0f, 3.0f};
        test_.light0.Range = 10.0f;
        test_.light0.Attenuation0 = 1.0f;
        test_.light0_enabled = true;
        test_.clip_plane0[0] = 1.0f;
        test_.clip_plane0[3] = 0.5f;
        test_.texture0 = texture_;
        test_.stream0 = vb_;
        test_.stride = 16;
        test_.indices = ib_;
        test_.base_vertex_index = 3;
        test_.fvf = D3DFVF_XYZRHW | D3DFVF_DIFFUSE;

        set(def_);
        expect_values(def_, "setup");
    }
    void TearDown() override
    {
        if (device_) {
            // Unbind first: the fixture checks that the device goes with its last Release.
            set(def_);
            if (texture_) texture_->Release();
            if (vb_) vb_->Release();
            if (ib_) ib_->Release();
        }
        DeviceTest::TearDown();
    }

    // Every Set* of v; returns the first failure.
    HRESULT set(const Values &v)
    {
        HRESULT hr = D3D_OK;
        auto check = [&hr](HRESULT r) {
            if (hr == D3D_OK) hr = r;
        };
        check(device_->SetRenderState(D3DRS_ZFUNC, v.zfunc));
        check(device_->SetRenderState(D3DRS_SRCBLEND, v.srcblend));
        check(device_->SetRenderState(D3DRS_LIGHTING, v.lighting));
        check(device_->SetRenderState(D3DRS_CULLMODE, v.cullmode));
        check(device_->SetRenderState(D3DRS_FOGSTART, v.fogstart));
        check(device_->SetRenderState(D3DRS_SHADEMODE, v.shademode));
        check(device_->SetTextureStageState(0, D3DTSS_COLOROP, v.colorop0));
        check(device_->SetTextureStageState(1, D3DTSS_TEXCOORDINDEX, v.texcoordindex1));
        check(device_->SetTransform(D3DTS_WORLD, &v.world));
        check(device_->SetViewport(&v.viewport));
        check(device_->SetMaterial(&v.material));
        check(device_->SetLight(0, &v.light0));
        check(device_->LightEnable(0, v.light0_enabled ? TRUE : FALSE));
        check(device_->SetClipPlane(0, v.clip_plane0));
        check(device_->SetTexture(0, v.texture0));
        check(device_->SetStreamSource(0, v.stream0, v.stride));
        check(device_->SetIndices(v.indices, v.base_vertex_index));
        check(device_->SetVertexShader(v.fvf));
        return hr;
    }

    // Which fields of the device hold a's value (true) or b's (false); a field
    // holding neither fails here.
    void fields_equal(const Values &a, bool out[f_count])
    {
        DWORD d = 0;
        device_->GetRenderState(D3DRS_ZFUNC, &d);
        out[f_zfunc] = d == a.zfunc;
        device_->GetRenderState(D3DRS_SRCBLEND, &d);
        out[f_srcblend] = d == a.srcblend;
        device_->GetRenderState(D3DRS_LIGHTING, &d);
        out[f_lighting] = d == a.lighting;
        device_->GetRenderState(D3DRS_CULLMODE, &d);
        out[f_cullmode] = d == a.cullmode;
        device_->GetRenderState(D3DRS_FOGSTART, &d);
        out[f_fogstart] = d == a.fogstart;
        device_->GetRenderState(D3DRS_SHADEMODE, &d);
        out[f_shademode] = d == a.shademode;
        device_->GetTextureStageState(0, D3DTSS_COLOROP, &d);
        out[f_colorop0] = d == a.colorop0;
        device_->GetTextureStageState(1, D3DTSS_TEXCOORDINDEX, &d);
        out[f_texcoordindex1] = d == a.texcoordindex1;
        D3DMATRIX m;
        device_->GetTransform(D3DTS_WORLD, &m);
        out[f_world] = std::memcmp(&m, &a.world, sizeof m) == 0;
        D3DVIEWPORT8 vp;
        device_->GetViewport(&vp);
        out[f_viewport] = std::memcmp(&vp, &a.viewport, sizeof vp) == 0;
        D3DMATERIAL8 mat;
        device_->GetMaterial(&mat);
        out[f_material] = std::memcmp(&mat, &a.material, sizeof mat) == 0;
        D3DLIGHT8 l = {};
        device_->GetLight(0, &l);
        out[f_light0] = std::memcmp(&l, &a.light0, sizeof l) == 0;
        BOOL enabled = FALSE;
        device_->GetLightEnable(0, &enabled);
        out[f_light0_enable] = (enabled != FALSE) == a.light0_enabled;
        float plane[4];
        device_->GetClipPlane(0, plane);
        out[f_clip_plane0] = std::memcmp(plane, a.clip_plane0, sizeof plane) == 0;
        IDirect3DBaseTexture8 *t = nullptr;
        device_->GetTexture(0, &t);
        out[f_texture0] = t == a.texture0;
        if (t) t->Release();
        IDirect3DVertexBuffer8 *vb = nullptr;
        UINT stride = 0;
        device_->GetStreamSource(0, &vb, &stride);
        // D3D8: SetStreamSource(0, NULL, ...) keeps the previous stride, so an
        // unbound stream's stride says nothing about the block.
        out[f_stream0] = vb == a.stream0 && (!a.stream0 || stride == a.stride);
        if (vb) vb->Release();
        IDirect3DIndexBuffer8 *ib = nullptr;
        UINT base = 0;
        device_->GetIndices(&ib, &base);
        out[f_indices] = ib == a.indices && base == a.base_vertex_index;
        if (ib) ib->Release();
        device_->GetVertexShader(&d);
        out[f_fvf] = d == a.fvf;
    }
    void expect_values(const Values &v, const char *when)
    {
        bool eq[f_count];
        fields_equal(v, eq);
        for (int i = 0; i < f_count; ++i)
            EXPECT_TRUE(eq[i]) << when << ": " << kFieldNames[i] << " does not hold the expected value";
    }
    // restored[i]: the field must hold test_'s value, else def_'s.
    void expect_mix(const bool restored[f_count], const char *when)
    {
        bool is_test[f_count], is_def[f_count];
        fields_equal(test_, is_test);
        fields_equal(def_, is_def);
        for (int i = 0; i < f_count; ++i) {
            if (restored[i])
                EXPECT_TRUE(is_test[i]) << when << ": " << kFieldNames[i] << " was not restored by the block";
            else
                EXPECT_TRUE(is_def[i]) << when << ": " << kFieldNames[i] << " was changed by a block without it";
        }
    }

    IDirect3DTexture8 *texture_ = nullptr;
    IDirect3DVertexBuffer8 *vb_ = nullptr;
    IDirect3DIndexBuffer8 *ib_ = nullptr;
    Values def_ = {}, test_ = {};
};

} // namespace

// stateblock.c test_begin_end_state_block.
TEST_F(StateBlockTest, Wine_d3d8_stateblock_BeginEndStateBlock)
{
    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    EXPECT_EQ(device_->BeginStateBlock(), D3DERR_INVALIDCALL) << "Begin while recording";
    DWORD token = 0xdeadbeef;
    ASSERT_EQ(device_->EndStateBlock(&token), D3D_OK);
    EXPECT_NE(token, 0u);
    EXPECT_NE(token, 0xdeadbeefu);
    EXPECT_EQ(device_->DeleteStateBlock(token), D3D_OK);
    token = 0xdeadbeef;
    EXPECT_EQ(device_->EndStateBlock(&token), D3DERR_INVALIDCALL) << "End without Begin";
    EXPECT_EQ(token, 0xdeadbeefu) << "a failed EndStateBlock leaves the token alone";
}

// stateblock.c execute_test_chain_all, "abort_stateblock_events": the Set
// calls between Begin and End are recorded, not applied: Get returns the
// device's values during and after the recording, and deleting the block
// leaves the defaults. Mutation caught: Set* applying while recording.
TEST_F(StateBlockTest, Wine_d3d8_stateblock_RecordingDoesNotApply)
{
    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    EXPECT_EQ(set(test_), D3D_OK) << "Set* while recording";
    expect_values(def_, "while recording");
    DWORD token = 0;
    ASSERT_EQ(device_->EndStateBlock(&token), D3D_OK);
    expect_values(def_, "after EndStateBlock");
    EXPECT_EQ(device_->DeleteStateBlock(token), D3D_OK);
    expect_values(def_, "after DeleteStateBlock");
}

// stateblock.c "apply_stateblock_events": applying the recorded block sets
// every recorded value.
TEST_F(StateBlockTest, Wine_d3d8_stateblock_ApplyRecordedBlock)
{
    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    ASSERT_EQ(set(test_), D3D_OK);
    DWORD token = 0;
    ASSERT_EQ(device_->EndStateBlock(&token), D3D_OK);
    ASSERT_EQ(device_->ApplyStateBlock(token), D3D_OK);
    expect_values(test_, "after ApplyStateBlock");
    // A block applies as often as asked.
    ASSERT_EQ(set(def_), D3D_OK);
    ASSERT_EQ(device_->ApplyStateBlock(token), D3D_OK);
    expect_values(test_, "after the second ApplyStateBlock");
    EXPECT_EQ(device_->DeleteStateBlock(token), D3D_OK);
}

// stateblock.c "capture_reapply_stateblock_events": Capture takes the
// current (default) values of the recorded states; applying it after the
// device changed puts the defaults back.
TEST_F(StateBlockTest, Wine_d3d8_stateblock_CaptureRecordedBlockThenReapply)
{
    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    ASSERT_EQ(set(test_), D3D_OK);
    DWORD token = 0;
    ASSERT_EQ(device_->EndStateBlock(&token), D3D_OK);
    ASSERT_EQ(device_->CaptureStateBlock(token), D3D_OK);
    expect_values(def_, "after CaptureStateBlock");
    ASSERT_EQ(set(test_), D3D_OK);
    ASSERT_EQ(device_->ApplyStateBlock(token), D3D_OK);
    expect_values(def_, "after ApplyStateBlock of the captured block");
    EXPECT_EQ(device_->DeleteStateBlock(token), D3D_OK);
}

// A recorded block contains only the states set while recording: Apply and
// Capture leave the others alone. Mutation caught: a recorded block that
// captures/applies everything (as D3DSBT_ALL).
TEST_F(StateBlockTest, Wine_d3d8_stateblock_RecordedBlockContainsOnlyTheRecordedStates)
{
    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    ASSERT_EQ(device_->SetRenderState(D3DRS_ZFUNC, test_.zfunc), D3D_OK);
    ASSERT_EQ(device_->LightEnable(0, TRUE), D3D_OK); // the enable flag only, not the light's parameters
    ASSERT_EQ(device_->SetTexture(0, test_.texture0), D3D_OK);
    DWORD token = 0;
    ASSERT_EQ(device_->EndStateBlock(&token), D3D_OK);
    ASSERT_EQ(device_->ApplyStateBlock(token), D3D_OK);
    bool restored[f_count] = {};
    restored[f_zfunc] = restored[f_light0_enable] = restored[f_texture0] = true;
    expect_mix(restored, "after applying a recorded block");

    // Capture re-reads exactly those states: set everything to test_, but
    // ZFUNC, the enable flag and the texture back to the defaults, capture,
    // set test_ again and apply: only the three go back to the defaults.
    ASSERT_EQ(set(test_), D3D_OK);
    ASSERT_EQ(device_->SetRenderState(D3DRS_ZFUNC, def_.zfunc), D3D_OK);
    ASSERT_EQ(device_->LightEnable(0, FALSE), D3D_OK);
    ASSERT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    ASSERT_EQ(device_->CaptureStateBlock(token), D3D_OK);
    ASSERT_EQ(set(test_), D3D_OK);
    ASSERT_EQ(device_->ApplyStateBlock(token), D3D_OK);
    bool kept[f_count];
    fields_equal(test_, kept);
    for (int i = 0; i < f_count; ++i) {
        const bool captured = i == f_zfunc || i == f_light0_enable || i == f_texture0;
        EXPECT_EQ(kept[i], !captured) << kFieldNames[i];
    }
    EXPECT_EQ(device_->DeleteStateBlock(token), D3D_OK);
}

// stateblock.c "create_stateblock_capture_apply_events": a D3DSBT_ALL block
// created on the defaults, captured after the device changed, applies the
// captured values.
TEST_F(StateBlockTest, Wine_d3d8_stateblock_CreateCaptureApply)
{
    DWORD token = 0;
    ASSERT_EQ(device_->CreateStateBlock(D3DSBT_ALL, &token), D3D_OK);
    EXPECT_NE(token, 0u);
    expect_values(def_, "after CreateStateBlock");
    ASSERT_EQ(set(test_), D3D_OK);
    ASSERT_EQ(device_->CaptureStateBlock(token), D3D_OK);
    expect_values(test_, "after CaptureStateBlock");
    ASSERT_EQ(set(def_), D3D_OK);
    ASSERT_EQ(device_->ApplyStateBlock(token), D3D_OK);
    expect_values(test_, "after ApplyStateBlock");
    EXPECT_EQ(device_->DeleteStateBlock(token), D3D_OK);
}

// stateblock.c "create_stateblock_apply_events" for each type, with the D3D8
// SDK's pixel / vertex lists: a block restores the states of its type and
// leaves every other state alone. Mutations caught: the pixel and vertex
// lists swapped or merged; FOGSTART / SHADEMODE / TEXCOORDINDEX missing from
// either type; COLOROP in the vertex state; lights or the FVF in the pixel
// state; transforms, viewport, material, clip planes, textures, streams or
// indices in a PIXEL / VERTEX block; anything missing from D3DSBT_ALL.
TEST_F(StateBlockTest, Wine_d3d8_stateblock_CreateApplyEachTypeRestoresExactlyItsStates)
{
    struct {
        D3DSTATEBLOCKTYPE type;
        const char *name;
        std::vector<Field> restored;
    } const cases[] = {
        {D3DSBT_ALL, "D3DSBT_ALL",
         {f_zfunc, f_srcblend, f_lighting, f_cullmode, f_fogstart, f_shademode, f_colorop0, f_texcoordindex1, f_world,
          f_viewport, f_material, f_light0, f_light0_enable, f_clip_plane0, f_texture0, f_stream0, f_indices, f_fvf}},
        {D3DSBT_PIXELSTATE, "D3DSBT_PIXELSTATE",
         {f_zfunc, f_srcblend, f_fogstart, f_shademode, f_colorop0, f_texcoordindex1}},
        {D3DSBT_VERTEXSTATE, "D3DSBT_VERTEXSTATE",
         {f_lighting, f_cullmode, f_fogstart, f_shademode, f_texcoordindex1, f_light0, f_light0_enable, f_fvf}},
    };
    for (const auto &c : cases) {
        ASSERT_EQ(set(test_), D3D_OK);
        DWORD token = 0;
        ASSERT_EQ(device_->CreateStateBlock(c.type, &token), D3D_OK) << c.name;
        ASSERT_EQ(set(def_), D3D_OK);
        // Applying a captured block is silent: every value it sets was valid
        // (mutation caught: re-setting unchanged stage states that their
        // setter refuses, as TEXCOORDINDEX 2..7 of stages 2..7).
        d3dx_compat::clear_reported_messages();
        ASSERT_EQ(device_->ApplyStateBlock(token), D3D_OK) << c.name;
        EXPECT_TRUE(d3dx_compat::reported_messages().empty())
            << c.name << ": " << d3dx_compat::reported_messages().front();
        bool restored[f_count] = {};
        for (Field f : c.restored) restored[f] = true;
        expect_mix(restored, c.name);
        EXPECT_EQ(device_->DeleteStateBlock(token), D3D_OK);
        ASSERT_EQ(set(def_), D3D_OK);
    }
}

// d3d8_device_CreateStateBlock / Apply / Capture / Delete argument checks
// (Wine's d3d8 implementation of the native behaviour stateblock.c relies on).
TEST_F(StateBlockTest, Wine_d3d8_stateblock_InvalidTypesAndTokens)
{
    DWORD token = 0xdeadbeef;
    EXPECT_EQ(device_->CreateStateBlock(static_cast<D3DSTATEBLOCKTYPE>(0), &token), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CreateStateBlock(static_cast<D3DSTATEBLOCKTYPE>(4), &token), D3DERR_INVALIDCALL);
    EXPECT_EQ(token, 0xdeadbeefu);
    EXPECT_EQ(device_->CreateStateBlock(D3DSBT_ALL, nullptr), D3DERR_INVALIDCALL);

    EXPECT_EQ(device_->ApplyStateBlock(0), D3D_OK) << "token 0 is a no-op for Apply";
    EXPECT_EQ(device_->CaptureStateBlock(0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->DeleteStateBlock(0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->ApplyStateBlock(12345), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CaptureStateBlock(12345), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->DeleteStateBlock(12345), D3DERR_INVALIDCALL);

    ASSERT_EQ(device_->CreateStateBlock(D3DSBT_PIXELSTATE, &token), D3D_OK);
    ASSERT_EQ(device_->DeleteStateBlock(token), D3D_OK);
    EXPECT_EQ(device_->ApplyStateBlock(token), D3DERR_INVALIDCALL) << "deleted token";
    EXPECT_EQ(device_->CaptureStateBlock(token), D3DERR_INVALIDCALL) << "deleted token";
    EXPECT_EQ(device_->DeleteStateBlock(token), D3DERR_INVALIDCALL) << "deleted twice";
    // A new block does not take the deleted token over.
    DWORD token2 = 0;
    ASSERT_EQ(device_->CreateStateBlock(D3DSBT_VERTEXSTATE, &token2), D3D_OK);
    EXPECT_NE(token2, token);
    EXPECT_EQ(device_->ApplyStateBlock(token), D3DERR_INVALIDCALL);

    // While recording: Create, Apply and Capture are refused (Apply(0) is
    // still the no-op); Delete works.
    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    DWORD t = 0xdeadbeef;
    EXPECT_EQ(device_->CreateStateBlock(D3DSBT_ALL, &t), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->ApplyStateBlock(token2), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CaptureStateBlock(token2), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->ApplyStateBlock(0), D3D_OK);
    EXPECT_EQ(device_->DeleteStateBlock(token2), D3D_OK);
    DWORD recorded = 0;
    ASSERT_EQ(device_->EndStateBlock(&recorded), D3D_OK);
    EXPECT_NE(recorded, token2);
    EXPECT_EQ(device_->DeleteStateBlock(recorded), D3D_OK);
    // Invalid Set* calls while recording are refused as outside a recording (nothing recorded).
    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    EXPECT_EQ(device_->SetRenderState(static_cast<D3DRENDERSTATETYPE>(255), 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->SetLight(1, nullptr), D3DERR_INVALIDCALL);
    ASSERT_EQ(device_->EndStateBlock(&recorded), D3D_OK);
    EXPECT_EQ(device_->ApplyStateBlock(recorded), D3D_OK);
    EXPECT_EQ(device_->DeleteStateBlock(recorded), D3D_OK);
}

// device.c test_refcount: CreateStateBlock does not change the device's
// refcount, and binding (SetTexture / SetStreamSource / SetIndices) adds no
// public reference. A block keeps what it refers to alive without a public
// reference: after the application released everything, applying the block
// binds the same objects again. Mutation caught: the block holding raw
// pointers without a reference (the Get* below would read freed objects;
// ASan builds report it), or AddRef'ing publicly (the counts change).
TEST_F(StateBlockTest, Wine_d3d8_device_test_refcount_StateBlocks)
{
    const ULONG device_refs = refcount(device_);
    DWORD token = 0;
    ASSERT_EQ(device_->CreateStateBlock(D3DSBT_ALL, &token), D3D_OK);
    EXPECT_EQ(refcount(device_), device_refs) << "CreateStateBlock";

    IDirect3DTexture8 *tex = nullptr;
    IDirect3DVertexBuffer8 *vb = nullptr;
    IDirect3DIndexBuffer8 *ib = nullptr;
    ASSERT_EQ(device_->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &tex), D3D_OK);
    ASSERT_EQ(device_->CreateVertexBuffer(64, 0, 0, D3DPOOL_DEFAULT, &vb), D3D_OK);
    ASSERT_EQ(device_->CreateIndexBuffer(64, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &ib), D3D_OK);
    const ULONG with_resources = refcount(device_);
    ASSERT_EQ(device_->SetTexture(0, tex), D3D_OK);
    ASSERT_EQ(device_->SetStreamSource(0, vb, 12), D3D_OK);
    ASSERT_EQ(device_->SetIndices(ib, 0), D3D_OK);
    ASSERT_EQ(device_->CaptureStateBlock(token), D3D_OK);
    // Recording one more reference to each.
    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    ASSERT_EQ(device_->SetTexture(1, tex), D3D_OK);
    ASSERT_EQ(device_->SetStreamSource(0, vb, 12), D3D_OK);
    ASSERT_EQ(device_->SetIndices(ib, 0), D3D_OK);
    DWORD recorded = 0;
    ASSERT_EQ(device_->EndStateBlock(&recorded), D3D_OK);
    EXPECT_EQ(refcount(tex), 1u);
    EXPECT_EQ(refcount(vb), 1u);
    EXPECT_EQ(refcount(ib), 1u);
    EXPECT_EQ(refcount(device_), with_resources);

    // Unbind, release: the public count reaches 0 and the device loses their references.
    ASSERT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    ASSERT_EQ(device_->SetStreamSource(0, nullptr, 0), D3D_OK);
    ASSERT_EQ(device_->SetIndices(nullptr, 0), D3D_OK);
    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_EQ(vb->Release(), 0u);
    EXPECT_EQ(ib->Release(), 0u);
    EXPECT_EQ(refcount(device_), device_refs);

    ASSERT_EQ(device_->ApplyStateBlock(token), D3D_OK);
    IDirect3DBaseTexture8 *got_tex = nullptr;
    IDirect3DVertexBuffer8 *got_vb = nullptr;
    IDirect3DIndexBuffer8 *got_ib = nullptr;
    UINT stride = 0, base = 0;
    ASSERT_EQ(device_->GetTexture(0, &got_tex), D3D_OK);
    ASSERT_EQ(device_->GetStreamSource(0, &got_vb, &stride), D3D_OK);
    ASSERT_EQ(device_->GetIndices(&got_ib, &base), D3D_OK);
    EXPECT_EQ(got_tex, static_cast<IDirect3DBaseTexture8 *>(tex));
    EXPECT_EQ(got_vb, vb);
    EXPECT_EQ(got_ib, ib);
    EXPECT_EQ(stride, 12u);
    if (got_tex) {
        D3DSURFACE_DESC d = {};
        EXPECT_EQ(tex->GetLevelDesc(0, &d), D3D_OK);
        EXPECT_EQ(d.Width, 4u);
        got_tex->Release();
    }
    if (got_vb) got_vb->Release();
    if (got_ib) got_ib->Release();

    // Unbind again and delete both blocks: the last references go, the
    // device's count is back (TearDown checks the device then goes).
    ASSERT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    ASSERT_EQ(device_->SetStreamSource(0, nullptr, 0), D3D_OK);
    ASSERT_EQ(device_->SetIndices(nullptr, 0), D3D_OK);
    EXPECT_EQ(device_->DeleteStateBlock(token), D3D_OK);
    EXPECT_EQ(device_->DeleteStateBlock(recorded), D3D_OK);
    EXPECT_EQ(refcount(device_), device_refs);
}

// Blocks left alive (and a recording left open) are freed with the device:
// the device's last Release returns 0 (TearDown) and frees what they hold.
TEST_F(StateBlockTest, BlocksAndAnOpenRecordingAreFreedWithTheDevice)
{
    DWORD token = 0;
    ASSERT_EQ(set(test_), D3D_OK);
    ASSERT_EQ(device_->CreateStateBlock(D3DSBT_ALL, &token), D3D_OK);
    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    ASSERT_EQ(device_->SetTexture(0, texture_), D3D_OK);
}

// Reset (Wine's d3d8 Reset): a recording in progress ends without a block;
// blocks survive and still apply.
TEST_F(StateBlockTest, ResetEndsTheRecordingAndKeepsTheBlocks)
{
    DWORD token = 0;
    ASSERT_EQ(device_->SetRenderState(D3DRS_ZFUNC, test_.zfunc), D3D_OK);
    ASSERT_EQ(device_->CreateStateBlock(D3DSBT_PIXELSTATE, &token), D3D_OK);
    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    ASSERT_EQ(device_->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
    D3DPRESENT_PARAMETERS pp = d3dx_compat_test::default_present_parameters();
    ASSERT_EQ(device_->Reset(&pp), D3D_OK);
    DWORD recorded = 0xdeadbeef;
    EXPECT_EQ(device_->EndStateBlock(&recorded), D3DERR_INVALIDCALL) << "Reset ended the recording";
    EXPECT_EQ(recorded, 0xdeadbeefu);
    DWORD v = 0;
    ASSERT_EQ(device_->SetRenderState(D3DRS_LIGHTING, TRUE), D3D_OK);
    ASSERT_EQ(device_->GetRenderState(D3DRS_LIGHTING, &v), D3D_OK);
    EXPECT_EQ(v, static_cast<DWORD>(TRUE)) << "Set* after Reset applies (not recorded)";
    ASSERT_EQ(device_->GetRenderState(D3DRS_ZFUNC, &v), D3D_OK);
    EXPECT_EQ(v, static_cast<DWORD>(D3DCMP_LESSEQUAL)) << "Reset restores the defaults";
    ASSERT_EQ(device_->ApplyStateBlock(token), D3D_OK);
    ASSERT_EQ(device_->GetRenderState(D3DRS_ZFUNC, &v), D3D_OK);
    EXPECT_EQ(v, test_.zfunc) << "a block created before Reset applies after it";
    EXPECT_EQ(device_->DeleteStateBlock(token), D3D_OK);
    set(def_); // Reset dropped the fixture's bindings and states
}

// The SDK framework's CD3DFont pattern (d3dfont.cpp RestoreDeviceObjects /
// DrawText): record the font's states into one block and the same states
// into a second, capture the application's values into the second, then per
// draw: apply the first, draw, apply the second. Applying changes what a draw
// produces: the triangle is the texture factor's red with the font block, the
// vertex colour green again after the saved block.
TEST_F(StateBlockTest, CD3DFontSaveRestorePatternChangesTheDraw)
{
    struct RhwVertex {
        float x, y, z, rhw;
        DWORD color;
    };
    const RhwVertex v[3] = {{0, 0, 0.5f, 1, 0xff00ff00}, {64, 0, 0.5f, 1, 0xff00ff00}, {0, 64, 0.5f, 1, 0xff00ff00}};
    ASSERT_EQ(set(def_), D3D_OK);
    ASSERT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    ASSERT_EQ(device_->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
    ASSERT_EQ(device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);

    DWORD font_block = 0, saved_block = 0;
    for (int which = 0; which < 2; ++which) {
        ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
        ASSERT_EQ(device_->SetRenderState(D3DRS_TEXTUREFACTOR, 0xffff0000), D3D_OK);
        ASSERT_EQ(device_->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1), D3D_OK);
        ASSERT_EQ(device_->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TFACTOR), D3D_OK);
        ASSERT_EQ(device_->SetVertexShader(D3DFVF_XYZRHW | D3DFVF_DIFFUSE), D3D_OK);
        ASSERT_EQ(device_->EndStateBlock(which == 0 ? &font_block : &saved_block), D3D_OK);
    }
    // The application's own format for the draws below.
    ASSERT_EQ(device_->SetVertexShader(D3DFVF_XYZRHW | D3DFVF_DIFFUSE), D3D_OK);

    auto draw = [&](DWORD expected_rgb, const char *when) {
        ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0), D3D_OK);
        ASSERT_EQ(device_->BeginScene(), D3D_OK);
        EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, v, sizeof v[0]), D3D_OK) << when;
        EXPECT_EQ(device_->EndScene(), D3D_OK);
        EXPECT_EQ(read_back_buffer(4, 4) & 0xffffffu, expected_rgb) << when;
        EXPECT_EQ(read_back_buffer(60, 60) & 0xffffffu, 0u) << when;
    };
    draw(0x00ff00u, "after recording (the recorded states were not applied)");
    for (int frame = 0; frame < 2; ++frame) {
        ASSERT_EQ(device_->CaptureStateBlock(saved_block), D3D_OK);
        ASSERT_EQ(device_->ApplyStateBlock(font_block), D3D_OK);
        draw(0xff0000u, "with the font block applied");
        ASSERT_EQ(device_->ApplyStateBlock(saved_block), D3D_OK);
        draw(0x00ff00u, "after applying the saved block");
    }
    DWORD op = 0;
    ASSERT_EQ(device_->GetTextureStageState(0, D3DTSS_COLOROP, &op), D3D_OK);
    EXPECT_EQ(op, static_cast<DWORD>(D3DTOP_MODULATE));
    EXPECT_EQ(device_->DeleteStateBlock(font_block), D3D_OK);
    EXPECT_EQ(device_->DeleteStateBlock(saved_block), D3D_OK);
}

// A viewport captured for the 64x64 back buffer, applied while a smaller
// render target is bound: SetViewport refuses it with its message (the device
// keeps its viewport inside the render target) and the rest of the block is
// applied. Native D3D8 would take the viewport as it is; this is the one
// documented difference. Mutation caught: writing the viewport past the
// render target's size.
TEST_F(StateBlockTest, ViewportOutsideTheCurrentRenderTargetIsRefusedTheRestApplied)
{
    ASSERT_EQ(set(test_), D3D_OK);
    DWORD token = 0;
    ASSERT_EQ(device_->CreateStateBlock(D3DSBT_ALL, &token), D3D_OK);
    ASSERT_EQ(set(def_), D3D_OK);
    IDirect3DSurface8 *small = nullptr, *bb = nullptr, *ds = nullptr;
    ASSERT_EQ(device_->CreateRenderTarget(16, 16, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, &small), D3D_OK);
    ASSERT_EQ(device_->GetRenderTarget(&bb), D3D_OK);
    ASSERT_EQ(device_->GetDepthStencilSurface(&ds), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(small, nullptr), D3D_OK);
    d3dx_compat::clear_reported_messages();
    EXPECT_EQ(device_->ApplyStateBlock(token), D3D_OK);
    bool refused = false;
    for (const std::string &m : d3dx_compat::reported_messages())
        refused = refused || m.find("SetViewport") != std::string::npos;
    EXPECT_TRUE(refused) << "the refusal is reported, not silent";
    D3DVIEWPORT8 vp = {};
    ASSERT_EQ(device_->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(vp.Width, 16u);
    EXPECT_EQ(vp.Height, 16u);
    DWORD v = 0;
    ASSERT_EQ(device_->GetRenderState(D3DRS_ZFUNC, &v), D3D_OK);
    EXPECT_EQ(v, test_.zfunc);
    ASSERT_EQ(device_->SetRenderTarget(bb, ds), D3D_OK);
    bb->Release();
    ds->Release();
    small->Release();
    // Back on the back buffer, the captured viewport applies.
    EXPECT_EQ(device_->ApplyStateBlock(token), D3D_OK);
    ASSERT_EQ(device_->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(std::memcmp(&vp, &test_.viewport, sizeof vp), 0);
    EXPECT_EQ(device_->DeleteStateBlock(token), D3D_OK);
}

// Wine's d3d8 MultiplyTransform: it works on the
// device's transform even while recording, and the recording does not
// contain it. Mutation caught: MultiplyTransform recorded like SetTransform.
TEST_F(StateBlockTest, Wine_d3d8_MultiplyTransformWhileRecordingChangesTheDeviceNotTheBlock)
{
    const D3DMATRIX scale = matrix(2.0f, 0.0f);
    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    ASSERT_EQ(device_->MultiplyTransform(D3DTS_WORLD, &scale), D3D_OK);
    D3DMATRIX m;
    ASSERT_EQ(device_->GetTransform(D3DTS_WORLD, &m), D3D_OK);
    EXPECT_EQ(m._11, 2.0f) << "applied to the device while recording";
    DWORD token = 0;
    ASSERT_EQ(device_->EndStateBlock(&token), D3D_OK);
    const D3DMATRIX identity = matrix(1.0f, 0.0f);
    ASSERT_EQ(device_->SetTransform(D3DTS_WORLD, &identity), D3D_OK);
    ASSERT_EQ(device_->ApplyStateBlock(token), D3D_OK);
    ASSERT_EQ(device_->GetTransform(D3DTS_WORLD, &m), D3D_OK);
    EXPECT_EQ(m._11, 1.0f) << "the recorded block does not contain WORLD";
    EXPECT_EQ(device_->DeleteStateBlock(token), D3D_OK);
}
