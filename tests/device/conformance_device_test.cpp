// Wine's d3d8 device.c tests (which pass on Windows), re-expressed against the
// headless device: their setups and expected values, on this project's 64x64
// device. Checks that meet a feature this project refuses by design assert the
// refusal (D3DERR_INVALIDCALL and its one-line message) and record it, so the
// conformance table in docs/coverage.md lists it. Each test names the mutation
// of the implementation it catches where it guards a rule this project once got
// wrong.
#include "conformance_util.h"
#include "test_device.h"

#include <device/diagnostics.h>

#include <cstring>
#include <iterator>
#include <string>
#include <vector>

namespace {

using d3dx_compat_test::default_present_parameters;
using d3dx_compat_test::DeviceTest;
using d3dx_compat_test::refcount;
using d3dx_compat_test::wine_origin;
using d3dx_compat_test::wine_refused;

void *const kSentinel = reinterpret_cast<void *>(static_cast<uintptr_t>(0xdeadbeef));

class WineDeviceTest : public DeviceTest {
protected:
    // hr is D3DERR_INVALIDCALL (or `code`) and the call printed its one-line
    // message containing `needle`; recorded as a refusal `why`.
    void expect_refused(HRESULT hr, const char *needle, const std::string &why, HRESULT code = D3DERR_INVALIDCALL)
    {
        EXPECT_EQ(hr, code) << why;
        bool found = false;
        for (const std::string &m : d3dx_compat::reported_messages())
            if (m.find(needle) != std::string::npos) found = true;
        EXPECT_TRUE(found) << "no message naming '" << needle << "' for " << why;
        d3dx_compat::clear_reported_messages();
        wine_refused(why);
    }
    void SetUp() override
    {
        DeviceTest::SetUp();
        d3dx_compat::clear_reported_messages();
    }
};

// ------------------------------------------------------------ creation, caps

// Wine d3d8 device.c test_mipmap_levels: Levels 0 makes the full chain.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_mipmap_levels)
{
    wine_origin("device.c", "test_mipmap_levels");
    const struct {
        UINT w, h, levels;
    } cases[] = {{32, 32, 6}, {256, 1, 9}, {1, 256, 9}, {1, 1, 1}};
    for (const auto &c : cases) {
        IDirect3DTexture8 *t = nullptr;
        ASSERT_EQ(device_->CreateTexture(c.w, c.h, 0, 0, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &t), D3D_OK);
        EXPECT_EQ(t->GetLevelCount(), c.levels) << c.w << "x" << c.h;
        t->Release();
    }
}

// Wine d3d8 device.c test_swapchain: GetBackBuffer(1) of a one-buffer device is
// D3DERR_INVALIDCALL and writes NULL; the type argument is ignored (LEFT,
// RIGHT, any value give the same surface). Additional swap chains are refused.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_swapchain)
{
    wine_origin("device.c", "test_swapchain");
    IDirect3DSurface8 *bb = reinterpret_cast<IDirect3DSurface8 *>(kSentinel);
    EXPECT_EQ(device_->GetBackBuffer(1, D3DBACKBUFFER_TYPE_MONO, &bb), D3DERR_INVALIDCALL);
    EXPECT_EQ(bb, nullptr);
    ASSERT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    for (DWORD type : {DWORD(D3DBACKBUFFER_TYPE_LEFT), DWORD(D3DBACKBUFFER_TYPE_RIGHT), DWORD(0xdeadbeef)}) {
        IDirect3DSurface8 *other = nullptr;
        EXPECT_EQ(device_->GetBackBuffer(0, static_cast<D3DBACKBUFFER_TYPE>(type), &other), D3D_OK);
        EXPECT_EQ(other, bb);
        if (other) other->Release();
    }
    bb->Release();

    D3DPRESENT_PARAMETERS pp = default_present_parameters();
    IDirect3DSwapChain8 *sc = nullptr;
    expect_refused(device_->CreateAdditionalSwapChain(&pp, &sc), "CreateAdditionalSwapChain",
                   "CreateAdditionalSwapChain: additional swap chains are not implemented");
}

// Wine d3d8 device.c test_refcount (implicit surfaces and resources): the
// render target is held by the device with a public count of 0: GetRenderTarget
// AddRefs it and the device, Release gives both back; a created resource holds
// one device reference; a texture level shares its texture's count.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_refcount)
{
    wine_origin("device.c", "test_refcount");
    ULONG device_refs = refcount(device_);
    EXPECT_EQ(device_refs, 1u);
    IDirect3DSurface8 *rt = nullptr;
    ASSERT_EQ(device_->GetRenderTarget(&rt), D3D_OK);
    EXPECT_EQ(refcount(device_), ++device_refs);
    EXPECT_EQ(refcount(rt), 1u);
    EXPECT_EQ(rt->AddRef(), 2u);
    EXPECT_EQ(refcount(device_), device_refs) << "AddRef of the surface is not forwarded";
    EXPECT_EQ(rt->Release(), 1u);
    EXPECT_EQ(rt->Release(), 0u);
    EXPECT_EQ(refcount(device_), --device_refs);
    void *container = nullptr;
    ASSERT_EQ(device_->GetRenderTarget(&rt), D3D_OK);
    EXPECT_EQ(rt->GetContainer(IID_IDirect3DDevice8, &container), D3D_OK);
    EXPECT_EQ(container, device_);
    if (container) static_cast<IUnknown *>(container)->Release();
    rt->Release();

    IDirect3DVertexBuffer8 *vb = nullptr;
    ASSERT_EQ(device_->CreateVertexBuffer(16, 0, 0, D3DPOOL_DEFAULT, &vb), D3D_OK);
    EXPECT_EQ(refcount(device_), device_refs + 1);
    EXPECT_EQ(vb->Release(), 0u);
    EXPECT_EQ(refcount(device_), device_refs);

    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(32, 32, 2, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &t), D3D_OK);
    EXPECT_EQ(refcount(device_), device_refs + 1);
    IDirect3DSurface8 *level = nullptr;
    ASSERT_EQ(t->GetSurfaceLevel(1, &level), D3D_OK);
    EXPECT_EQ(refcount(t), 2u);
    EXPECT_EQ(refcount(level), 2u);
    EXPECT_EQ(level->Release(), 1u);
    EXPECT_EQ(t->Release(), 0u);
    EXPECT_EQ(refcount(device_), device_refs);
}

// Wine d3d8 device.c test_cursor: the hardware cursor is refused by design
// (there is no display).
TEST_F(WineDeviceTest, Wine_d3d8_device_test_cursor)
{
    wine_origin("device.c", "test_cursor");
    IDirect3DSurface8 *cursor = nullptr;
    ASSERT_EQ(device_->CreateImageSurface(32, 32, D3DFMT_A8R8G8B8, &cursor), D3D_OK);
    expect_refused(device_->SetCursorProperties(0, 0, cursor), "SetCursorProperties",
                   "SetCursorProperties: no hardware cursor (no display)");
    cursor->Release();
}

// Wine d3d8 device.c test_states: D3DRS_ZVISIBLE TRUE and FALSE are accepted
// natively; this device accepts only the default (FALSE) and refuses TRUE.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_states)
{
    wine_origin("device.c", "test_states");
    expect_refused(device_->SetRenderState(D3DRS_ZVISIBLE, TRUE), "D3DRS_ZVISIBLE",
                   "D3DRS_ZVISIBLE TRUE: only the default");
    EXPECT_EQ(device_->SetRenderState(D3DRS_ZVISIBLE, FALSE), D3D_OK);
}

// Wine d3d8 device.c test_scene: BeginScene while in a scene and EndScene
// outside one are D3DERR_INVALIDCALL; CopyRects inside a scene is D3D_OK.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_scene)
{
    wine_origin("device.c", "test_scene");
    EXPECT_EQ(device_->EndScene(), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->BeginScene(), D3D_OK);
    EXPECT_EQ(device_->BeginScene(), D3DERR_INVALIDCALL);
    IDirect3DSurface8 *rt = nullptr, *image = nullptr;
    ASSERT_EQ(device_->GetRenderTarget(&rt), D3D_OK);
    ASSERT_EQ(device_->CreateImageSurface(64, 64, D3DFMT_X8R8G8B8, &image), D3D_OK);
    EXPECT_EQ(device_->CopyRects(rt, nullptr, 0, image, nullptr), D3D_OK);
    EXPECT_EQ(device_->EndScene(), D3D_OK);
    EXPECT_EQ(device_->EndScene(), D3DERR_INVALIDCALL);
    image->Release();
    rt->Release();
}

// Wine d3d8 device.c test_shader / test_unsupported_shaders: vertex and pixel
// shaders are refused by design (fixed function only); a shader handle passed
// to SetVertexShader is refused too.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_shader)
{
    wine_origin("device.c", "test_shader");
    // D3DVSD_STREAM(0), D3DVSD_REG(D3DVSDE_POSITION, D3DVSDT_FLOAT3), D3DVSD_END()
    static const DWORD decl[] = {0x20000000, 0x40020000, 0xffffffff};
    static const DWORD vs[] = {0xfffe0101, 0x0000ffff};
    static const DWORD ps[] = {0xffff0101, 0x0000ffff};
    DWORD handle = 0;
    expect_refused(device_->CreateVertexShader(decl, vs, &handle, 0), "CreateVertexShader",
                   "CreateVertexShader: programmable vertex shaders");
    expect_refused(device_->CreatePixelShader(ps, &handle), "CreatePixelShader", "CreatePixelShader: pixel shaders");
    expect_refused(device_->SetVertexShader(0x10000), "SetVertexShader", "SetVertexShader with a shader handle");
    D3DCAPS8 caps = {};
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    EXPECT_EQ(caps.VertexShaderVersion, 0u) << "caps must not promise shaders";
    EXPECT_EQ(caps.PixelShaderVersion, 0u);
}

// Wine d3d8 device.c test_limits: a texture can be bound to every stage up to
// MaxTextureBlendStages. This device draws stages 0..1 and reports
// MaxSimultaneousTextures 2: stages 2..7 are refused.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_limits)
{
    wine_origin("device.c", "test_limits");
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t), D3D_OK);
    D3DCAPS8 caps = {};
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    EXPECT_EQ(caps.MaxSimultaneousTextures, 2u);
    for (DWORD i = 0; i < 8; ++i) {
        const HRESULT hr = device_->SetTexture(i, t);
        if (i < caps.MaxSimultaneousTextures) {
            EXPECT_EQ(hr, D3D_OK) << "stage " << i;
        } else {
            expect_refused(hr, "SetTexture", "SetTexture on stages 2..7 (two texture units)");
        }
        EXPECT_EQ(device_->SetTexture(i, nullptr), D3D_OK);
    }
    t->Release();
}

// Wine d3d8 device.c test_lights: up to MaxActiveLights lights can be enabled
// (LightEnable itself sets no limit); GetLightEnable returns 128 for an enabled
// light.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_lights)
{
    wine_origin("device.c", "test_lights");
    D3DCAPS8 caps = {};
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    ASSERT_GE(caps.MaxActiveLights, 1u);
    for (DWORD i = 0; i <= caps.MaxActiveLights; ++i) {
        EXPECT_EQ(device_->LightEnable(i, TRUE), D3D_OK) << i;
        BOOL enabled = FALSE;
        EXPECT_EQ(device_->GetLightEnable(i, &enabled), D3D_OK);
        EXPECT_EQ(enabled, 128) << i;
    }
    for (DWORD i = 0; i <= caps.MaxActiveLights; ++i) EXPECT_EQ(device_->LightEnable(i, FALSE), D3D_OK);
}

// Wine d3d8 device.c test_render_zero_triangles: DrawIndexedPrimitiveUP with
// zero primitives (and NULL index data) is D3D_OK.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_render_zero_triangles)
{
    wine_origin("device.c", "test_render_zero_triangles");
    const struct {
        float x, y, z;
        DWORD c;
    } quad[4] = {{0, 0, 0.1f, 0xffffffff}, {0, 1, 0.1f, 0xffffffff}, {1, 0, 0.1f, 0xffffffff},
                 {1, 1, 0.1f, 0xffffffff}};
    ASSERT_EQ(device_->SetVertexShader(D3DFVF_XYZ | D3DFVF_DIFFUSE), D3D_OK);
    ASSERT_EQ(device_->BeginScene(), D3D_OK);
    EXPECT_EQ(device_->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 0, 0, nullptr, D3DFMT_INDEX16, quad,
                                              sizeof(quad[0])),
              D3D_OK);
    EXPECT_EQ(device_->EndScene(), D3D_OK);
}

// Wine d3d8 device.c test_set_rt_vp_scissor: every SetRenderTarget with a
// render target (the current one too, and inside a state-block recording)
// resets the viewport to the whole target.
// Mutation caught: resetting only when the target changes (the old rule): the
// viewport stayed (10, 20, 30, 40) after SetRenderTarget(rt) with rt current.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_set_rt_vp_scissor)
{
    wine_origin("device.c", "test_set_rt_vp_scissor");
    IDirect3DSurface8 *rt = nullptr;
    ASSERT_EQ(device_->CreateRenderTarget(128, 128, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, &rt), D3D_OK);
    D3DVIEWPORT8 vp = {};
    ASSERT_EQ(device_->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(vp.Width, 64u);
    EXPECT_EQ(vp.Height, 64u);
    auto expect_full = [&](const char *when) {
        D3DVIEWPORT8 v = {};
        ASSERT_EQ(device_->GetViewport(&v), D3D_OK);
        EXPECT_EQ(v.X, 0u) << when;
        EXPECT_EQ(v.Y, 0u) << when;
        EXPECT_EQ(v.Width, 128u) << when;
        EXPECT_EQ(v.Height, 128u) << when;
        EXPECT_EQ(v.MinZ, 0.0f) << when;
        EXPECT_EQ(v.MaxZ, 1.0f) << when;
    };
    ASSERT_EQ(device_->SetRenderTarget(rt, nullptr), D3D_OK);
    expect_full("after SetRenderTarget");

    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(rt, nullptr), D3D_OK);
    DWORD sb = 0;
    ASSERT_EQ(device_->EndStateBlock(&sb), D3D_OK);
    ASSERT_EQ(device_->DeleteStateBlock(sb), D3D_OK);
    expect_full("after a recording");

    vp = {10, 20, 30, 40, 0.25f, 0.75f};
    ASSERT_EQ(device_->SetViewport(&vp), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(rt, nullptr), D3D_OK);
    expect_full("after SetRenderTarget of the current target");
    rt->Release();
}

// Wine d3d8 device.c test_vb_lock_flags: every flag combination locks a
// dynamic write-only vertex buffer (READONLY with DISCARD or NOOVERWRITE, and
// bogus flags such as 0xdeadbeef, are not errors). READONLY wins over
// DISCARD / NOOVERWRITE: the contents stay.
// Mutation caught: the old refusals of READONLY|DISCARD and unknown bits.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_vb_lock_flags)
{
    wine_origin("device.c", "test_vb_lock_flags");
    IDirect3DVertexBuffer8 *vb = nullptr;
    ASSERT_EQ(device_->CreateVertexBuffer(1024, D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY, 0, D3DPOOL_DEFAULT, &vb),
              D3D_OK);
    const DWORD flags[] = {D3DLOCK_READONLY,
                           D3DLOCK_DISCARD,
                           D3DLOCK_NOOVERWRITE,
                           D3DLOCK_NOOVERWRITE | D3DLOCK_DISCARD,
                           D3DLOCK_NOOVERWRITE | D3DLOCK_READONLY,
                           D3DLOCK_READONLY | D3DLOCK_DISCARD,
                           0xdeadbeef};
    for (DWORD f : flags) {
        BYTE *data = nullptr;
        EXPECT_EQ(vb->Lock(0, 0, &data, f), D3D_OK) << std::hex << f;
        EXPECT_NE(data, nullptr);
        if (data) {
            EXPECT_EQ(vb->Unlock(), D3D_OK);
        }
    }
    vb->Release();
    IDirect3DIndexBuffer8 *ib = nullptr;
    ASSERT_EQ(device_->CreateIndexBuffer(64, D3DUSAGE_DYNAMIC, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &ib), D3D_OK);
    BYTE *data = nullptr;
    EXPECT_EQ(ib->Lock(0, 0, &data, D3DLOCK_READONLY | D3DLOCK_DISCARD), D3D_OK) << "index buffers alike";
    if (data) {
        EXPECT_EQ(ib->Unlock(), D3D_OK);
    }
    ib->Release();
}

// Wine d3d8 device.c test_texture_stage_states: the default of every stage
// state on every stage up to MaxTextureBlendStages.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_texture_stage_states)
{
    wine_origin("device.c", "test_texture_stage_states");
    D3DCAPS8 caps = {};
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    ASSERT_GE(caps.MaxTextureBlendStages, 1u);
    for (DWORD i = 0; i < caps.MaxTextureBlendStages; ++i) {
        const struct {
            D3DTEXTURESTAGESTATETYPE type;
            DWORD want;
        } states[] = {
            {D3DTSS_COLOROP, i ? DWORD(D3DTOP_DISABLE) : DWORD(D3DTOP_MODULATE)},
            {D3DTSS_COLORARG1, D3DTA_TEXTURE},
            {D3DTSS_COLORARG2, D3DTA_CURRENT},
            {D3DTSS_ALPHAOP, i ? DWORD(D3DTOP_DISABLE) : DWORD(D3DTOP_SELECTARG1)},
            {D3DTSS_ALPHAARG1, D3DTA_TEXTURE},
            {D3DTSS_ALPHAARG2, D3DTA_CURRENT},
            {D3DTSS_BUMPENVMAT00, 0},
            {D3DTSS_BUMPENVMAT01, 0},
            {D3DTSS_BUMPENVMAT10, 0},
            {D3DTSS_BUMPENVMAT11, 0},
            {D3DTSS_TEXCOORDINDEX, i},
            {D3DTSS_BUMPENVLSCALE, 0},
            {D3DTSS_BUMPENVLOFFSET, 0},
            {D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE},
            {D3DTSS_COLORARG0, D3DTA_CURRENT},
            {D3DTSS_ALPHAARG0, D3DTA_CURRENT},
            {D3DTSS_RESULTARG, D3DTA_CURRENT},
        };
        for (const auto &s : states) {
            DWORD value = 0xdeadbeef;
            EXPECT_EQ(device_->GetTextureStageState(i, s.type, &value), D3D_OK);
            EXPECT_EQ(value, s.want) << "stage " << i << " state " << s.type;
        }
    }
}

// Wine d3d8 device.c test_cube_textures: without D3DPTEXTURECAPS_CUBEMAP,
// CreateCubeTexture is D3DERR_INVALIDCALL in every pool (native, as here).
TEST_F(WineDeviceTest, Wine_d3d8_device_test_cube_textures)
{
    wine_origin("device.c", "test_cube_textures");
    D3DCAPS8 caps = {};
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    EXPECT_EQ(caps.TextureCaps & (D3DPTEXTURECAPS_CUBEMAP | D3DPTEXTURECAPS_VOLUMEMAP), 0u);
    for (D3DPOOL pool : {D3DPOOL_DEFAULT, D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM}) {
        IDirect3DCubeTexture8 *cube = nullptr;
        expect_refused(device_->CreateCubeTexture(512, 1, 0, D3DFMT_X8R8G8B8, pool, &cube), "CreateCubeTexture",
                       "CreateCubeTexture: cube textures (no D3DPTEXTURECAPS_CUBEMAP)");
    }
    IDirect3DVolumeTexture8 *volume = nullptr;
    expect_refused(device_->CreateVolumeTexture(16, 16, 16, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &volume),
                   "CreateVolumeTexture", "CreateVolumeTexture: volume textures (no D3DPTEXTURECAPS_VOLUMEMAP)");
}

// Wine d3d8 device.c test_get_set_texture: SetTexture(0, NULL) is D3D_OK and
// GetTexture then writes NULL.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_get_set_texture)
{
    wine_origin("device.c", "test_get_set_texture");
    IDirect3DBaseTexture8 *t = reinterpret_cast<IDirect3DBaseTexture8 *>(kSentinel);
    EXPECT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    EXPECT_EQ(device_->GetTexture(0, &t), D3D_OK);
    EXPECT_EQ(t, nullptr);
    IDirect3DTexture8 *tex = nullptr;
    ASSERT_EQ(device_->CreateTexture(16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &tex), D3D_OK);
    EXPECT_EQ(device_->SetTexture(0, tex), D3D_OK);
    EXPECT_EQ(device_->GetTexture(0, &t), D3D_OK);
    EXPECT_EQ(t, static_cast<IDirect3DBaseTexture8 *>(tex));
    if (t) t->Release();
    EXPECT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    tex->Release();
}

// Wine d3d8 device.c test_image_surface_pool: CreateImageSurface gives a
// D3DPOOL_SYSTEMMEM surface (the DX8 documentation's rule, not SCRATCH).
TEST_F(WineDeviceTest, Wine_d3d8_device_test_image_surface_pool)
{
    wine_origin("device.c", "test_image_surface_pool");
    IDirect3DSurface8 *s = nullptr;
    ASSERT_EQ(device_->CreateImageSurface(128, 128, D3DFMT_A8R8G8B8, &s), D3D_OK);
    D3DSURFACE_DESC d = {};
    ASSERT_EQ(s->GetDesc(&d), D3D_OK);
    EXPECT_EQ(d.Pool, D3DPOOL_SYSTEMMEM);
    s->Release();
}

// Wine d3d8 device.c test_surface_get_container: a texture level's container
// through IUnknown, IDirect3DResource8, IDirect3DBaseTexture8 and
// IDirect3DTexture8 is the texture; IDirect3DSurface8 is E_NOINTERFACE and
// writes NULL.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_surface_get_container)
{
    wine_origin("device.c", "test_surface_get_container");
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(128, 128, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &t), D3D_OK);
    IDirect3DSurface8 *s = nullptr;
    ASSERT_EQ(t->GetSurfaceLevel(0, &s), D3D_OK);
    for (const IID *iid : {&IID_IUnknown, &IID_IDirect3DResource8, &IID_IDirect3DBaseTexture8, &IID_IDirect3DTexture8}) {
        void *c = nullptr;
        EXPECT_EQ(s->GetContainer(*iid, &c), D3D_OK);
        EXPECT_EQ(c, static_cast<void *>(static_cast<IUnknown *>(t)));
        if (c) static_cast<IUnknown *>(c)->Release();
    }
    void *c = kSentinel;
    EXPECT_EQ(s->GetContainer(IID_IDirect3DSurface8, &c), E_NOINTERFACE);
    EXPECT_EQ(c, nullptr);
    s->Release();
    t->Release();
}

// Wine d3d8 device.c test_lockrect_invalid, the offset rows: a lock of a valid
// rectangle returns base + top * Pitch + left * 4 (image surfaces, texture
// levels through the surface and through the texture); a second lock with a
// rectangle fails; CreateTexture with D3DUSAGE_WRITEONLY is D3DERR_INVALIDCALL.
// Texture levels with a rectangle outside the level: native hands out the
// pointer, this device refuses (the pointer would lie outside the allocation).
// Deviation: a GL-backed level (MANAGED, DEFAULT) is locked through a buffer of
// the locked rows only, so the pointer is not base + top * Pitch + left * 4 of
// an earlier lock; what is written through it lands in the rectangle (checked).
using d3dx_compat_test::wine_deviation;
TEST_F(WineDeviceTest, Wine_d3d8_device_test_lockrect_invalid_offsets)
{
    wine_origin("device.c", "test_lockrect_invalid");
    const RECT valid[] = {{60, 60, 68, 68}, {120, 60, 128, 68}, {60, 120, 68, 128}};
    for (int kind = 0; kind < 3; ++kind) {
        IDirect3DTexture8 *t = nullptr;
        IDirect3DSurface8 *s = nullptr;
        if (kind == 0) {
            ASSERT_EQ(device_->CreateImageSurface(128, 128, D3DFMT_A8R8G8B8, &s), D3D_OK);
        } else {
            ASSERT_EQ(device_->CreateTexture(128, 128, 1, 0, D3DFMT_A8R8G8B8,
                                             kind == 1 ? D3DPOOL_MANAGED : D3DPOOL_SYSTEMMEM, &t),
                      D3D_OK);
            ASSERT_EQ(t->GetSurfaceLevel(0, &s), D3D_OK);
        }
        D3DLOCKED_RECT lr;
        ASSERT_EQ(s->LockRect(&lr, nullptr, 0), D3D_OK);
        BYTE *base = static_cast<BYTE *>(lr.pBits);
        ASSERT_EQ(s->UnlockRect(), D3D_OK);
        const bool gl_backed = kind == 1;
        for (const RECT &r : valid) {
            ASSERT_EQ(s->LockRect(&lr, &r, 0), D3D_OK);
            if (gl_backed) {
                // The first texel of the rectangle, then found through a whole lock.
                *static_cast<DWORD *>(lr.pBits) = 0x12345678u + DWORD(r.left + r.top);
            } else {
                EXPECT_EQ(static_cast<BYTE *>(lr.pBits) - base, r.top * lr.Pitch + r.left * 4) << "kind " << kind;
            }
            ASSERT_EQ(s->UnlockRect(), D3D_OK);
            if (t) {
                ASSERT_EQ(t->LockRect(0, &lr, &r, 0), D3D_OK);
                if (!gl_backed) {
                    EXPECT_EQ(static_cast<BYTE *>(lr.pBits) - base, r.top * lr.Pitch + r.left * 4);
                }
                ASSERT_EQ(t->UnlockRect(0), D3D_OK);
            }
            if (gl_backed) {
                ASSERT_EQ(s->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK);
                EXPECT_EQ(*reinterpret_cast<const DWORD *>(static_cast<BYTE *>(lr.pBits) + r.top * lr.Pitch + r.left * 4),
                          0x12345678u + DWORD(r.left + r.top));
                ASSERT_EQ(s->UnlockRect(), D3D_OK);
                wine_deviation("GL-backed texture levels lock through a buffer of the locked rows: the pointer is not "
                               "base + top * Pitch + left * 4 of an earlier lock");
            }
        }
        EXPECT_EQ(s->LockRect(&lr, &valid[0], 0), D3D_OK);
        EXPECT_EQ(s->LockRect(&lr, &valid[0], 0), D3DERR_INVALIDCALL);
        EXPECT_EQ(s->LockRect(&lr, &valid[1], 0), D3DERR_INVALIDCALL);
        EXPECT_EQ(s->UnlockRect(), D3D_OK);
        if (t) {
            const RECT outside = {60, 60, 136, 68};
            lr.pBits = kSentinel;
            expect_refused(s->LockRect(&lr, &outside, 0), "LockRect",
                           "texture-level LockRect outside the level (native does not validate)");
            IDirect3DTexture8 *wo = reinterpret_cast<IDirect3DTexture8 *>(kSentinel);
            EXPECT_EQ(device_->CreateTexture(128, 128, 1, D3DUSAGE_WRITEONLY, D3DFMT_A8R8G8B8,
                                             kind == 1 ? D3DPOOL_MANAGED : D3DPOOL_SYSTEMMEM, &wo),
                      D3DERR_INVALIDCALL);
            d3dx_compat::clear_reported_messages();
        }
        s->Release();
        if (t) t->Release();
    }
}

// Wine d3d8 device.c test_private_data: byte data (a texture's and its levels'
// are separate; NULL data asks the size; a short buffer is D3DERR_MOREDATA with
// the size written and the data untouched; an unknown GUID is
// D3DERR_NOTFOUND with the pointer and size untouched). D3DSPD_IUNKNOWN (the
// data holds a reference) is refused by design.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_private_data)
{
    wine_origin("device.c", "test_private_data");
    static const GUID guid = {0xfdb37466, 0x428f, 0x4edf, {0xa3, 0x7f, 0x9b, 0x1d, 0xf4, 0x88, 0xc5, 0xfc}};
    static const GUID guid2 = {0x2e5afac2, 0x87b5, 0x4c10, {0x9b, 0x4b, 0x89, 0xd7, 0xd1, 0x12, 0xe7, 0x2b}};
    IDirect3DSurface8 *surface = nullptr;
    ASSERT_EQ(device_->CreateImageSurface(4, 4, D3DFMT_A8R8G8B8, &surface), D3D_OK);
    expect_refused(surface->SetPrivateData(guid, device_, sizeof(IUnknown *), D3DSPD_IUNKNOWN), "SetPrivateData",
                   "SetPrivateData D3DSPD_IUNKNOWN: interface private data");
    DWORD data[4] = {1, 2, 3, 4};
    ASSERT_EQ(surface->SetPrivateData(guid, data, sizeof(data), 0), D3D_OK);
    DWORD size = 1;
    EXPECT_EQ(surface->GetPrivateData(guid, nullptr, &size), D3D_OK);
    EXPECT_EQ(size, sizeof(data));
    DWORD out[4] = {9, 9, 9, 9};
    size = 1;
    EXPECT_EQ(surface->GetPrivateData(guid, out, &size), D3DERR_MOREDATA);
    EXPECT_EQ(size, sizeof(data));
    EXPECT_EQ(out[0], 9u);
    size = 0xdeadbabe;
    EXPECT_EQ(surface->GetPrivateData(guid2, out, &size), D3DERR_NOTFOUND);
    EXPECT_EQ(size, 0xdeadbabeu);
    EXPECT_EQ(out[0], 9u);
    surface->Release();

    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(4, 4, 2, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t), D3D_OK);
    IDirect3DSurface8 *l0 = nullptr, *l1 = nullptr;
    ASSERT_EQ(t->GetSurfaceLevel(0, &l0), D3D_OK);
    ASSERT_EQ(t->GetSurfaceLevel(1, &l1), D3D_OK);
    ASSERT_EQ(t->SetPrivateData(guid, data, sizeof(data), 0), D3D_OK);
    size = sizeof(out);
    EXPECT_EQ(l0->GetPrivateData(guid, out, &size), D3DERR_NOTFOUND) << "the level's data is its own";
    EXPECT_EQ(t->GetPrivateData(guid, out, &size), D3D_OK);
    EXPECT_EQ(std::memcmp(out, data, sizeof(data)), 0);
    EXPECT_EQ(t->FreePrivateData(guid), D3D_OK);
    ASSERT_EQ(l0->SetPrivateData(guid, data, sizeof(data), 0), D3D_OK);
    EXPECT_EQ(l1->GetPrivateData(guid, out, &size), D3DERR_NOTFOUND);
    EXPECT_EQ(l0->FreePrivateData(guid), D3D_OK);
    l1->Release();
    l0->Release();
    t->Release();
}

// Wine d3d8 device.c test_surface_dimensions: a zero width or height is
// D3DERR_INVALIDCALL.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_surface_dimensions)
{
    wine_origin("device.c", "test_surface_dimensions");
    IDirect3DSurface8 *s = nullptr;
    EXPECT_EQ(device_->CreateImageSurface(0, 1, D3DFMT_A8R8G8B8, &s), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->CreateImageSurface(1, 0, D3DFMT_A8R8G8B8, &s), D3DERR_INVALIDCALL);
}

// Wine d3d8 device.c test_surface_double_unlock: UnlockRect of a lockable
// render target or an image surface that is not locked is D3DERR_INVALIDCALL,
// before and after a lock.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_surface_double_unlock)
{
    wine_origin("device.c", "test_surface_double_unlock");
    for (int i = 0; i < 2; ++i) {
        IDirect3DSurface8 *s = nullptr;
        if (i == 0) {
            ASSERT_EQ(device_->CreateRenderTarget(64, 64, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, TRUE, &s), D3D_OK);
        } else {
            ASSERT_EQ(device_->CreateImageSurface(64, 64, D3DFMT_X8R8G8B8, &s), D3D_OK);
        }
        EXPECT_EQ(s->UnlockRect(), D3DERR_INVALIDCALL);
        D3DLOCKED_RECT lr;
        EXPECT_EQ(s->LockRect(&lr, nullptr, 0), D3D_OK);
        EXPECT_EQ(s->UnlockRect(), D3D_OK);
        EXPECT_EQ(s->UnlockRect(), D3DERR_INVALIDCALL);
        s->Release();
    }
}

// Wine d3d8 device.c test_set_palette: palettes are refused by design (no
// palettised formats).
TEST_F(WineDeviceTest, Wine_d3d8_device_test_set_palette)
{
    wine_origin("device.c", "test_set_palette");
    PALETTEENTRY pal[256] = {};
    expect_refused(device_->SetPaletteEntries(0, pal), "SetPaletteEntries", "SetPaletteEntries: palettes (no P8)");
}

// Wine d3d8 device.c test_update_texture_pool: UpdateTexture copies only
// SYSTEMMEM -> DEFAULT; every other pool pair is D3DERR_INVALIDCALL.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_update_texture_pool)
{
    wine_origin("device.c", "test_update_texture_pool");
    const D3DPOOL pools[] = {D3DPOOL_DEFAULT, D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM};
    for (D3DPOOL src : pools) {
        for (D3DPOOL dst : pools) {
            IDirect3DTexture8 *a = nullptr, *b = nullptr;
            ASSERT_EQ(device_->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, src, &a), D3D_OK);
            ASSERT_EQ(device_->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, dst, &b), D3D_OK);
            const HRESULT want = src == D3DPOOL_SYSTEMMEM && dst == D3DPOOL_DEFAULT ? D3D_OK : D3DERR_INVALIDCALL;
            EXPECT_EQ(device_->UpdateTexture(a, b), want) << "pool " << src << " -> " << dst;
            a->Release();
            b->Release();
        }
    }
}

// Wine d3d8 device.c test_create_rt_ds_fail: a render target of a depth format
// and a depth-stencil surface of a colour format are D3DERR_INVALIDCALL and
// write NULL.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_create_rt_ds_fail)
{
    wine_origin("device.c", "test_create_rt_ds_fail");
    IDirect3DSurface8 *s = reinterpret_cast<IDirect3DSurface8 *>(kSentinel);
    EXPECT_EQ(device_->CreateRenderTarget(4, 4, D3DFMT_D16, D3DMULTISAMPLE_NONE, FALSE, &s), D3DERR_INVALIDCALL);
    EXPECT_EQ(s, nullptr);
    s = reinterpret_cast<IDirect3DSurface8 *>(kSentinel);
    EXPECT_EQ(device_->CreateDepthStencilSurface(4, 4, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, &s), D3DERR_INVALIDCALL);
    EXPECT_EQ(s, nullptr);
}

// Wine d3d8 device.c test_resource_type: GetType and the descriptions' Type.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_resource_type)
{
    wine_origin("device.c", "test_resource_type");
    IDirect3DSurface8 *s = nullptr;
    ASSERT_EQ(device_->CreateImageSurface(4, 4, D3DFMT_X8R8G8B8, &s), D3D_OK);
    D3DSURFACE_DESC d = {};
    ASSERT_EQ(s->GetDesc(&d), D3D_OK);
    EXPECT_EQ(d.Type, D3DRTYPE_SURFACE);
    s->Release();
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(2, 8, 4, 0, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &t), D3D_OK);
    EXPECT_EQ(t->GetType(), D3DRTYPE_TEXTURE);
    ASSERT_EQ(t->GetSurfaceLevel(2, &s), D3D_OK);
    ASSERT_EQ(s->GetDesc(&d), D3D_OK);
    EXPECT_EQ(d.Type, D3DRTYPE_SURFACE);
    EXPECT_EQ(d.Width, 1u);
    EXPECT_EQ(d.Height, 2u);
    ASSERT_EQ(t->GetLevelDesc(2, &d), D3D_OK);
    EXPECT_EQ(d.Type, D3DRTYPE_SURFACE);
    s->Release();
    t->Release();
    IDirect3DVertexBuffer8 *vb = nullptr;
    ASSERT_EQ(device_->CreateVertexBuffer(16, 0, 0, D3DPOOL_MANAGED, &vb), D3D_OK);
    EXPECT_EQ(vb->GetType(), D3DRTYPE_VERTEXBUFFER);
    vb->Release();
}

// Wine d3d8 device.c test_mipmap_lock: two levels of one texture can be locked
// at the same time.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_mipmap_lock)
{
    wine_origin("device.c", "test_mipmap_lock");
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(device_->CreateTexture(4, 4, 2, 0, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &t), D3D_OK);
    D3DLOCKED_RECT l0, l1;
    EXPECT_EQ(t->LockRect(0, &l0, nullptr, 0), D3D_OK);
    EXPECT_EQ(t->LockRect(1, &l1, nullptr, 0), D3D_OK);
    EXPECT_EQ(t->UnlockRect(0), D3D_OK);
    EXPECT_EQ(t->UnlockRect(1), D3D_OK);
    t->Release();
}

// Wine d3d8 device.c test_writeonly_resource: a WRITEONLY vertex buffer's lock
// still returns what was written (0 flags and READONLY).
TEST_F(WineDeviceTest, Wine_d3d8_device_test_writeonly_resource)
{
    wine_origin("device.c", "test_writeonly_resource");
    const float quad[12] = {-1, -1, 0.5f, -1, 1, 0.5f, 1, -1, 0.5f, 1, 1, 0.5f};
    IDirect3DVertexBuffer8 *vb = nullptr;
    ASSERT_EQ(device_->CreateVertexBuffer(sizeof(quad), D3DUSAGE_WRITEONLY, 0, D3DPOOL_DEFAULT, &vb), D3D_OK);
    BYTE *p = nullptr;
    ASSERT_EQ(vb->Lock(0, 0, &p, D3DLOCK_DISCARD), D3D_OK);
    std::memcpy(p, quad, sizeof(quad));
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    ASSERT_EQ(device_->SetVertexShader(D3DFVF_XYZ), D3D_OK);
    ASSERT_EQ(device_->SetStreamSource(0, vb, 12), D3D_OK);
    ASSERT_EQ(device_->BeginScene(), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2), D3D_OK);
    ASSERT_EQ(device_->EndScene(), D3D_OK);
    ASSERT_EQ(vb->Lock(0, 0, &p, 0), D3D_OK);
    EXPECT_EQ(std::memcmp(p, quad, sizeof(quad)), 0);
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    ASSERT_EQ(vb->Lock(0, 0, &p, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(std::memcmp(p, quad, sizeof(quad)), 0);
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    ASSERT_EQ(device_->SetStreamSource(0, nullptr, 0), D3D_OK);
    vb->Release();
}

// Wine d3d8 device.c test_lost_device (windowed rows): a windowed device is
// never lost: TestCooperativeLevel and Present are D3D_OK.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_lost_device)
{
    wine_origin("device.c", "test_lost_device");
    EXPECT_EQ(device_->TestCooperativeLevel(), D3D_OK);
    EXPECT_EQ(device_->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    EXPECT_EQ(device_->TestCooperativeLevel(), D3D_OK);
}

// Wine d3d8 device.c test_clip_planes_limits: planes 0..MaxUserClipPlanes-1
// start at (0, 0, 0, 0) and keep what is set; D3DRS_CLIPPLANEENABLE stores any
// value (0xffffffff, 0x80000000) and GetRenderState returns it.
// Mutation caught: refusing CLIPPLANEENABLE bits above plane 5 (the old rule).
TEST_F(WineDeviceTest, Wine_d3d8_device_test_clip_planes_limits)
{
    wine_origin("device.c", "test_clip_planes_limits");
    D3DCAPS8 caps = {};
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    EXPECT_EQ(caps.MaxUserClipPlanes, 6u);
    float plane[4];
    for (DWORD j = 0; j < caps.MaxUserClipPlanes; ++j) {
        std::memset(plane, 0xff, sizeof plane);
        EXPECT_EQ(device_->GetClipPlane(j, plane), D3D_OK);
        EXPECT_TRUE(plane[0] == 0 && plane[1] == 0 && plane[2] == 0 && plane[3] == 0) << j;
    }
    for (DWORD j = 0; j < caps.MaxUserClipPlanes; ++j) {
        const float p[4] = {2, 8, 5, float(j)};
        EXPECT_EQ(device_->SetClipPlane(j, p), D3D_OK);
    }
    for (DWORD j = 0; j < caps.MaxUserClipPlanes; ++j) {
        EXPECT_EQ(device_->GetClipPlane(j, plane), D3D_OK);
        EXPECT_TRUE(plane[0] == 2 && plane[1] == 8 && plane[2] == 5 && plane[3] == float(j)) << j;
    }
    for (DWORD v : {0xffffffffu, 0x80000000u}) {
        EXPECT_EQ(device_->SetRenderState(D3DRS_CLIPPLANEENABLE, v), D3D_OK);
        DWORD got = 0;
        EXPECT_EQ(device_->GetRenderState(D3DRS_CLIPPLANEENABLE, &got), D3D_OK);
        EXPECT_EQ(got, v);
    }
}

// Wine d3d8 device.c test_device_caps: no flag outside the ones D3D8 defines
// for each caps field; MaxActiveLights <= 10, MaxUserClipPlanes <= 8,
// MaxVertexW 0 or >= 1e10; IDirect3D8::GetDeviceCaps agrees with the device's.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_device_caps)
{
    wine_origin("device.c", "test_device_caps");
    D3DCAPS8 caps = {}, caps2 = {};
    ASSERT_EQ(d3d_->GetDeviceCaps(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, &caps2), D3D_OK);
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    EXPECT_EQ(std::memcmp(&caps, &caps2, sizeof caps), 0);
    EXPECT_EQ(caps.AdapterOrdinal, 0u);
    EXPECT_EQ(caps.Caps & ~DWORD(D3DCAPS_READ_SCANLINE), 0u);
    EXPECT_EQ(caps.Caps2 & ~DWORD(D3DCAPS2_CANCALIBRATEGAMMA | D3DCAPS2_CANRENDERWINDOWED | D3DCAPS2_CANMANAGERESOURCE |
                                  D3DCAPS2_DYNAMICTEXTURES | D3DCAPS2_FULLSCREENGAMMA | D3DCAPS2_NO2DDURING3DSCENE |
                                  D3DCAPS2_RESERVED),
              0u);
    EXPECT_EQ(caps.Caps3 & ~DWORD(D3DCAPS3_ALPHA_FULLSCREEN_FLIP_OR_DISCARD | D3DCAPS3_RESERVED), 0u);
    EXPECT_EQ(caps.PrimitiveMiscCaps &
                  ~DWORD(D3DPMISCCAPS_MASKZ | D3DPMISCCAPS_LINEPATTERNREP | D3DPMISCCAPS_CULLNONE |
                         D3DPMISCCAPS_CULLCW | D3DPMISCCAPS_CULLCCW | D3DPMISCCAPS_COLORWRITEENABLE |
                         D3DPMISCCAPS_CLIPPLANESCALEDPOINTS | D3DPMISCCAPS_CLIPTLVERTS | D3DPMISCCAPS_TSSARGTEMP |
                         D3DPMISCCAPS_BLENDOP | D3DPMISCCAPS_NULLREFERENCE),
              0u);
    EXPECT_EQ(caps.RasterCaps &
                  ~DWORD(D3DPRASTERCAPS_DITHER | D3DPRASTERCAPS_PAT | D3DPRASTERCAPS_ZTEST | D3DPRASTERCAPS_FOGVERTEX |
                         D3DPRASTERCAPS_FOGTABLE | D3DPRASTERCAPS_ANTIALIASEDGES | D3DPRASTERCAPS_MIPMAPLODBIAS |
                         D3DPRASTERCAPS_ZBIAS | D3DPRASTERCAPS_ZBUFFERLESSHSR | D3DPRASTERCAPS_FOGRANGE |
                         D3DPRASTERCAPS_ANISOTROPY | D3DPRASTERCAPS_WBUFFER | D3DPRASTERCAPS_WFOG |
                         D3DPRASTERCAPS_ZFOG | D3DPRASTERCAPS_COLORPERSPECTIVE |
                         D3DPRASTERCAPS_STRETCHBLTMULTISAMPLE),
              0u);
    const DWORD blend = D3DPBLENDCAPS_ZERO | D3DPBLENDCAPS_ONE | D3DPBLENDCAPS_SRCCOLOR | D3DPBLENDCAPS_INVSRCCOLOR |
                        D3DPBLENDCAPS_SRCALPHA | D3DPBLENDCAPS_INVSRCALPHA | D3DPBLENDCAPS_DESTALPHA |
                        D3DPBLENDCAPS_INVDESTALPHA | D3DPBLENDCAPS_DESTCOLOR | D3DPBLENDCAPS_INVDESTCOLOR |
                        D3DPBLENDCAPS_SRCALPHASAT | D3DPBLENDCAPS_BOTHSRCALPHA | D3DPBLENDCAPS_BOTHINVSRCALPHA;
    EXPECT_EQ(caps.SrcBlendCaps & ~blend, 0u);
    EXPECT_EQ(caps.DestBlendCaps & ~blend, 0u);
    EXPECT_EQ(caps.TextureCaps &
                  ~DWORD(D3DPTEXTURECAPS_PERSPECTIVE | D3DPTEXTURECAPS_POW2 | D3DPTEXTURECAPS_ALPHA |
                         D3DPTEXTURECAPS_SQUAREONLY | D3DPTEXTURECAPS_TEXREPEATNOTSCALEDBYSIZE |
                         D3DPTEXTURECAPS_ALPHAPALETTE | D3DPTEXTURECAPS_NONPOW2CONDITIONAL |
                         D3DPTEXTURECAPS_PROJECTED | D3DPTEXTURECAPS_CUBEMAP | D3DPTEXTURECAPS_VOLUMEMAP |
                         D3DPTEXTURECAPS_MIPMAP | D3DPTEXTURECAPS_MIPVOLUMEMAP | D3DPTEXTURECAPS_MIPCUBEMAP |
                         D3DPTEXTURECAPS_CUBEMAP_POW2 | D3DPTEXTURECAPS_VOLUMEMAP_POW2),
              0u);
    const DWORD filter = D3DPTFILTERCAPS_MINFPOINT | D3DPTFILTERCAPS_MINFLINEAR | D3DPTFILTERCAPS_MINFANISOTROPIC |
                         D3DPTFILTERCAPS_MIPFPOINT | D3DPTFILTERCAPS_MIPFLINEAR | D3DPTFILTERCAPS_MAGFPOINT |
                         D3DPTFILTERCAPS_MAGFLINEAR | D3DPTFILTERCAPS_MAGFANISOTROPIC |
                         D3DPTFILTERCAPS_MAGFAFLATCUBIC | D3DPTFILTERCAPS_MAGFGAUSSIANCUBIC;
    EXPECT_EQ(caps.TextureFilterCaps & ~filter, 0u);
    EXPECT_EQ(caps.CubeTextureFilterCaps & ~filter, 0u);
    EXPECT_EQ(caps.VolumeTextureFilterCaps & ~filter, 0u);
    EXPECT_EQ(caps.LineCaps & ~DWORD(D3DLINECAPS_TEXTURE | D3DLINECAPS_ZTEST | D3DLINECAPS_BLEND |
                                     D3DLINECAPS_ALPHACMP | D3DLINECAPS_FOG),
              0u);
    EXPECT_EQ(caps.StencilCaps & ~DWORD(D3DSTENCILCAPS_KEEP | D3DSTENCILCAPS_ZERO | D3DSTENCILCAPS_REPLACE |
                                        D3DSTENCILCAPS_INCRSAT | D3DSTENCILCAPS_DECRSAT | D3DSTENCILCAPS_INVERT |
                                        D3DSTENCILCAPS_INCR | D3DSTENCILCAPS_DECR),
              0u);
    EXPECT_EQ(caps.VertexProcessingCaps &
                  ~DWORD(D3DVTXPCAPS_TEXGEN | D3DVTXPCAPS_MATERIALSOURCE7 | D3DVTXPCAPS_DIRECTIONALLIGHTS |
                         D3DVTXPCAPS_POSITIONALLIGHTS | D3DVTXPCAPS_LOCALVIEWER | D3DVTXPCAPS_TWEENING |
                         D3DVTXPCAPS_NO_VSDT_UBYTE4),
              0u);
    EXPECT_LE(caps.MaxActiveLights, 10u);
    EXPECT_LE(caps.MaxUserClipPlanes, 8u);
    EXPECT_TRUE(caps.MaxVertexW == 0.0f || caps.MaxVertexW >= 1e10f) << caps.MaxVertexW;
}

// Wine d3d8 device.c test_texture_stage_states + texop_test's caps rule (a
// D3DTOP whose D3DTEXOPCAPS bit is clear is skipped): the ops the caps report
// are exactly the ops SetTextureStageState accepts; the others are refused
// with their message, so a program that checks the caps never meets a refusal.
TEST_F(WineDeviceTest, Wine_d3d8_visual_texop_test_caps_match_accepted_ops)
{
    wine_origin("visual.c", "texop_test");
    D3DCAPS8 caps = {};
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    for (DWORD op = D3DTOP_DISABLE; op <= D3DTOP_LERP; ++op) {
        const bool in_caps = op == D3DTOP_DISABLE || (caps.TextureOpCaps & (1u << (op - 1))) != 0;
        const HRESULT hr = device_->SetTextureStageState(0, D3DTSS_COLOROP, op);
        if (in_caps) {
            EXPECT_EQ(hr, D3D_OK) << "D3DTOP " << op << " is in TextureOpCaps";
        } else {
            expect_refused(hr, "D3DTSS_COLOROP", "COLOROP/ALPHAOP outside DISABLE, SELECTARG1/2, MODULATE(2X/4X), "
                                                 "ADD (not in D3DTEXOPCAPS)");
        }
    }
    EXPECT_EQ(device_->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE), D3D_OK);
}

// Wine d3d8 device.c test_get_info: GetInfo is refused by design (no driver
// statistics); native returns E_FAIL / S_FALSE.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_get_info)
{
    wine_origin("device.c", "test_get_info");
    BYTE info[1024];
    expect_refused(device_->GetInfo(4, info, 16), "GetInfo", "GetInfo: no driver statistics");
}

// Wine d3d8 device.c test_multiply_transform: from identity, MultiplyTransform
// of each transform type gives the matrix passed.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_multiply_transform)
{
    wine_origin("device.c", "test_multiply_transform");
    D3DMATRIX m = {};
    for (int i = 0; i < 16; ++i) (&m._11)[i] = float(i + 1);
    for (D3DTRANSFORMSTATETYPE t : {D3DTS_WORLD, D3DTS_VIEW, D3DTS_PROJECTION, D3DTS_TEXTURE0, D3DTS_TEXTURE1}) {
        D3DMATRIX got = {};
        EXPECT_EQ(device_->GetTransform(t, &got), D3D_OK);
        EXPECT_EQ(got._11, 1.0f);
        EXPECT_EQ(got._12, 0.0f);
        EXPECT_EQ(device_->MultiplyTransform(t, &m), D3D_OK);
        EXPECT_EQ(device_->GetTransform(t, &got), D3D_OK);
        EXPECT_EQ(std::memcmp(&got, &m, sizeof m), 0) << "transform " << t;
    }
}

// Wine d3d8 device.c test_creation_parameters: GetCreationParameters returns
// the adapter, type, focus window and behaviour flags given to CreateDevice.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_creation_parameters)
{
    wine_origin("device.c", "test_creation_parameters");
    D3DDEVICE_CREATION_PARAMETERS p = {};
    ASSERT_EQ(device_->GetCreationParameters(&p), D3D_OK);
    EXPECT_EQ(p.AdapterOrdinal, 0u);
    EXPECT_EQ(p.DeviceType, D3DDEVTYPE_HAL);
    EXPECT_EQ(p.hFocusWindow, nullptr);
    EXPECT_EQ(p.BehaviorFlags, DWORD(D3DCREATE_SOFTWARE_VERTEXPROCESSING));
}

// Wine d3d8 device.c test_reset / test_reset_resources: Reset with a
// D3DPOOL_DEFAULT resource alive is D3DERR_INVALIDCALL; after its release Reset
// works, the viewport is the new size and render states are back to their
// defaults; MANAGED resources survive.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_reset)
{
    wine_origin("device.c", "test_reset");
    IDirect3DTexture8 *def = nullptr, *managed = nullptr;
    ASSERT_EQ(device_->CreateTexture(16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &def), D3D_OK);
    ASSERT_EQ(device_->CreateTexture(16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &managed), D3D_OK);
    ASSERT_EQ(device_->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
    D3DPRESENT_PARAMETERS pp = default_present_parameters(32, 16);
    EXPECT_EQ(device_->Reset(&pp), D3DERR_INVALIDCALL);
    def->Release();
    EXPECT_EQ(device_->Reset(&pp), D3D_OK);
    D3DVIEWPORT8 vp = {};
    ASSERT_EQ(device_->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(vp.Width, 32u);
    EXPECT_EQ(vp.Height, 16u);
    DWORD lighting = 0;
    ASSERT_EQ(device_->GetRenderState(D3DRS_LIGHTING, &lighting), D3D_OK);
    EXPECT_EQ(lighting, DWORD(TRUE));
    D3DLOCKED_RECT lr;
    EXPECT_EQ(managed->LockRect(0, &lr, nullptr, 0), D3D_OK);
    EXPECT_EQ(managed->UnlockRect(0), D3D_OK);
    managed->Release();
}

// Wine d3d8 device.c test_shader_versions: the caps' shader versions are at
// most vs 1.1 / ps 1.4 (this device: none).
TEST_F(WineDeviceTest, Wine_d3d8_device_test_shader_versions)
{
    wine_origin("device.c", "test_shader_versions");
    D3DCAPS8 caps = {};
    ASSERT_EQ(d3d_->GetDeviceCaps(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, &caps), D3D_OK);
    EXPECT_LE(caps.VertexShaderVersion, 0xfffe0101u);  // D3DVS_VERSION(1, 1)
    EXPECT_LE(caps.PixelShaderVersion, 0xffff0104u);   // D3DPS_VERSION(1, 4)
}

// Wine d3d8 device.c test_display_modes: at least one mode, each X8R8G8B8 or
// R5G6B5.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_display_modes)
{
    wine_origin("device.c", "test_display_modes");
    const UINT count = d3d_->GetAdapterModeCount(D3DADAPTER_DEFAULT);
    EXPECT_GT(count, 0u);
    for (UINT i = 0; i < count; ++i) {
        D3DDISPLAYMODE m = {};
        EXPECT_EQ(d3d_->EnumAdapterModes(D3DADAPTER_DEFAULT, i, &m), D3D_OK);
        EXPECT_TRUE(m.Format == D3DFMT_X8R8G8B8 || m.Format == D3DFMT_R5G6B5) << m.Format;
    }
}

// Wine d3d8 device.c test_display_formats: CheckDeviceType succeeds exactly
// when the display format has a mode (or the device is windowed), the
// back-buffer format is a render-target format of that display format
// (CheckDeviceFormat) and equals it or is its alpha variant; D3DFMT_UNKNOWN,
// A1R5G5B5 and A8R8G8B8 are never display formats.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_display_formats)
{
    wine_origin("device.c", "test_display_formats");
    const struct {
        D3DFORMAT format, alpha_format;
        bool display, windowed;
    } formats[] = {{D3DFMT_R5G6B5, D3DFMT_UNKNOWN, true, true},
                   {D3DFMT_X1R5G5B5, D3DFMT_A1R5G5B5, true, true},
                   {D3DFMT_A1R5G5B5, D3DFMT_A1R5G5B5, false, false},
                   {D3DFMT_X8R8G8B8, D3DFMT_A8R8G8B8, true, true},
                   {D3DFMT_A8R8G8B8, D3DFMT_A8R8G8B8, false, false},
                   {D3DFMT_UNKNOWN, D3DFMT_UNKNOWN, false, false}};
    for (const auto &d : formats) {
        bool has_modes = false;
        D3DDISPLAYMODE m;
        for (UINT i = 0; d3d_->EnumAdapterModes(D3DADAPTER_DEFAULT, i, &m) == D3D_OK; ++i)
            if (m.Format == d.format) has_modes = true;
        for (BOOL windowed = FALSE; windowed <= TRUE; ++windowed) {
            for (const auto &b : formats) {
                bool should_pass = false;
                if (d.display && (d.windowed || !windowed) && (has_modes || windowed)) {
                    const D3DFORMAT bb = windowed && b.format == D3DFMT_UNKNOWN ? d.format : b.format;
                    const HRESULT hr = d3d_->CheckDeviceFormat(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, d.format,
                                                               D3DUSAGE_RENDERTARGET, D3DRTYPE_SURFACE, bb);
                    should_pass = hr == D3D_OK && (d.format == b.format ||
                                                   (d.alpha_format && d.alpha_format == b.alpha_format));
                }
                const HRESULT hr = d3d_->CheckDeviceType(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, d.format, b.format,
                                                         windowed);
                EXPECT_EQ(SUCCEEDED(hr), should_pass) << "display " << d.format << " back buffer " << b.format
                                                      << " windowed " << windowed;
            }
        }
    }
}

// Wine d3d8 device.c test_checkdevicemultisampletype / test_invalid_multisample:
// MULTISAMPLE_NONE is available; a type above 16 is D3DERR_INVALIDCALL.
// Multisampled swap chains and render targets are refused by design
// (NOTAVAILABLE; the only multisampled path is ID3DXRenderToSurface's
// extension).
TEST_F(WineDeviceTest, Wine_d3d8_device_test_checkdevicemultisampletype)
{
    wine_origin("device.c", "test_checkdevicemultisampletype");
    EXPECT_EQ(d3d_->CheckDeviceMultiSampleType(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, TRUE,
                                               D3DMULTISAMPLE_NONE),
              D3D_OK);
    EXPECT_EQ(d3d_->CheckDeviceMultiSampleType(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, TRUE,
                                               static_cast<D3DMULTISAMPLE_TYPE>(65536)),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(d3d_->CheckDeviceMultiSampleType(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, TRUE,
                                               D3DMULTISAMPLE_2_SAMPLES),
              D3DERR_NOTAVAILABLE);
    IDirect3DSurface8 *rt = nullptr;
    d3dx_compat::clear_reported_messages();
    expect_refused(device_->CreateRenderTarget(64, 64, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_2_SAMPLES, FALSE, &rt),
                   "CreateRenderTarget", "multisampled swap chains and render targets (NOTAVAILABLE)",
                   D3DERR_NOTAVAILABLE);
}

// ------------------------------------------------------------ stateblock.c

// Wine d3d8 stateblock.c, its light state test run through the event chains:
// a light never set reads D3DERR_INVALIDCALL from GetLight and GetLightEnable
// with the outputs untouched; set + enabled reads back with enabled 128; a
// recording that is deleted leaves the default; an applied recording, an ALL
// and a VERTEXSTATE block restore the test light; a PIXELSTATE block leaves
// the light alone.
TEST_F(WineDeviceTest, Wine_d3d8_stateblock_light_state_chains)
{
    wine_origin("stateblock.c", "light_test (execute_test_chain_all)");
    D3DLIGHT8 poison;
    std::memset(&poison, 0x5a, sizeof poison);
    D3DLIGHT8 got = poison;
    BOOL enabled = 0x1337c0de;
    EXPECT_EQ(device_->GetLightEnable(0, &enabled), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->GetLight(0, &got), D3DERR_INVALIDCALL);
    EXPECT_EQ(enabled, 0x1337c0de);
    EXPECT_EQ(std::memcmp(&got, &poison, sizeof got), 0) << "GetLight wrote on failure";

    D3DLIGHT8 def = {};
    def.Type = D3DLIGHT_DIRECTIONAL;
    def.Diffuse = {1, 1, 1, 0};
    def.Direction = {0, 0, 1};
    D3DLIGHT8 test = {};
    test.Type = D3DLIGHT_POINT;
    test.Diffuse = {2, 2, 2, 2};
    test.Specular = {3, 3, 3, 3};
    test.Ambient = {4, 4, 4, 4};
    test.Position = {5, 5, 5};
    test.Direction = {6, 6, 6};
    test.Range = 7;
    test.Falloff = 8;
    test.Attenuation0 = 9;
    test.Attenuation1 = 10;
    test.Attenuation2 = 11;
    test.Theta = 12;
    test.Phi = 13;
    auto apply = [&](const D3DLIGHT8 &l, BOOL on) {
        EXPECT_EQ(device_->SetLight(0, &l), D3D_OK);
        EXPECT_EQ(device_->LightEnable(0, on), D3D_OK);
    };
    auto check = [&](const D3DLIGHT8 &l, BOOL on, const char *stage) {
        D3DLIGHT8 v = poison;
        BOOL e = 0x1337c0de;
        EXPECT_EQ(device_->GetLightEnable(0, &e), D3D_OK) << stage;
        EXPECT_EQ(device_->GetLight(0, &v), D3D_OK) << stage;
        EXPECT_EQ(e, on) << stage;
        EXPECT_EQ(std::memcmp(&v, &l, sizeof v), 0) << stage;
    };
    apply(test, TRUE);
    check(test, 128, "write-read");
    apply(def, FALSE);

    DWORD sb = 0;
    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    apply(test, TRUE);
    ASSERT_EQ(device_->EndStateBlock(&sb), D3D_OK);
    ASSERT_EQ(device_->DeleteStateBlock(sb), D3D_OK);
    check(def, FALSE, "recording deleted");

    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    apply(test, TRUE);
    ASSERT_EQ(device_->EndStateBlock(&sb), D3D_OK);
    ASSERT_EQ(device_->ApplyStateBlock(sb), D3D_OK);
    ASSERT_EQ(device_->DeleteStateBlock(sb), D3D_OK);
    check(test, 128, "recording applied");
    apply(def, FALSE);

    for (D3DSTATEBLOCKTYPE type : {D3DSBT_ALL, D3DSBT_VERTEXSTATE, D3DSBT_PIXELSTATE}) {
        apply(test, TRUE);
        ASSERT_EQ(device_->CreateStateBlock(type, &sb), D3D_OK);
        apply(def, FALSE);
        ASSERT_EQ(device_->ApplyStateBlock(sb), D3D_OK);
        ASSERT_EQ(device_->DeleteStateBlock(sb), D3D_OK);
        if (type == D3DSBT_PIXELSTATE)
            check(def, FALSE, "pixel block");
        else
            check(test, 128, type == D3DSBT_ALL ? "all block" : "vertex block");
        apply(def, FALSE);
    }
}

// Wine d3d8 stateblock.c, its transform state test: VIEW, PROJECTION,
// TEXTURE0 and WORLD(0) start as identity, read back what is set, and an ALL
// or VERTEXSTATE... block restores them (transforms belong to ALL only:
// Wine's out_vertex / out_pixel data keep the defaults for both partial
// types). TEXTURE7 and WORLDMATRIX(255) are refused by design.
TEST_F(WineDeviceTest, Wine_d3d8_stateblock_transform_state_chains)
{
    wine_origin("stateblock.c", "transform_test (execute_test_chain_all)");
    const D3DTRANSFORMSTATETYPE types[] = {D3DTS_VIEW, D3DTS_PROJECTION, D3DTS_TEXTURE0, D3DTS_WORLD};
    D3DMATRIX identity = {};
    identity._11 = identity._22 = identity._33 = identity._44 = 1;
    D3DMATRIX test = {};
    for (int i = 0; i < 16; ++i) (&test._11)[i] = 1.25f * float(i) - 3.0f;
    for (D3DTRANSFORMSTATETYPE t : types) {
        D3DMATRIX m;
        ASSERT_EQ(device_->GetTransform(t, &m), D3D_OK);
        EXPECT_EQ(std::memcmp(&m, &identity, sizeof m), 0) << "initial " << t;
    }
    for (D3DSTATEBLOCKTYPE type : {D3DSBT_ALL, D3DSBT_VERTEXSTATE, D3DSBT_PIXELSTATE}) {
        for (D3DTRANSFORMSTATETYPE t : types) ASSERT_EQ(device_->SetTransform(t, &test), D3D_OK);
        DWORD sb = 0;
        ASSERT_EQ(device_->CreateStateBlock(type, &sb), D3D_OK);
        for (D3DTRANSFORMSTATETYPE t : types) ASSERT_EQ(device_->SetTransform(t, &identity), D3D_OK);
        ASSERT_EQ(device_->ApplyStateBlock(sb), D3D_OK);
        ASSERT_EQ(device_->DeleteStateBlock(sb), D3D_OK);
        for (D3DTRANSFORMSTATETYPE t : types) {
            D3DMATRIX m;
            ASSERT_EQ(device_->GetTransform(t, &m), D3D_OK);
            EXPECT_EQ(std::memcmp(&m, type == D3DSBT_ALL ? &test : &identity, sizeof m), 0)
                << "block type " << type << " transform " << t;
        }
        for (D3DTRANSFORMSTATETYPE t : types) ASSERT_EQ(device_->SetTransform(t, &identity), D3D_OK);
    }
    expect_refused(device_->SetTransform(D3DTS_TEXTURE7, &test), "SetTransform", "TEXTURE2..7 transforms (two stages)");
    expect_refused(device_->SetTransform(static_cast<D3DTRANSFORMSTATETYPE>(256 + 255), &test), "SetTransform",
                   "WORLDMATRIX(1..255) (no vertex blending)");
}

DWORD fbits(float f)
{
    DWORD d;
    std::memcpy(&d, &f, 4);
    return d;
}

// Wine d3d8 stateblock.c test_state_management, its render-state test: every
// state of Wine's list starts at D3D8's default (POINTSIZE_MAX = the caps'
// MaxPointSize, ZENABLE TRUE with an auto depth-stencil); Wine's test values
// read back; a VERTEXSTATE block restores exactly the vertex states, a
// PIXELSTATE block the pixel states (FOGSTART/END/DENSITY and SHADEMODE are
// both), ALL every one. The values this device refuses (w-buffer, PHONG, table
// and EXP fog, range fog, WRAPn, vertex blending, point sprites and scaling,
// continuous N-patches) are refused with their message and stay at the
// default.
// Mutation caught: POINTSIZE_MAX defaulting to 64 while the caps say 1 (the
// old default); a state missing from a block type's list.
TEST_F(WineDeviceTest, Wine_d3d8_stateblock_test_state_management_render_states)
{
    wine_origin("stateblock.c", "test_state_management (render states)");
    D3DCAPS8 caps = {};
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    enum Kind { vertex = 1, pixel = 2, both = 3, none = 0 };
    const struct {
        D3DRENDERSTATETYPE state;
        DWORD def, test;
        int kind;
    } rows[] = {
        {D3DRS_ZENABLE, D3DZB_TRUE, D3DZB_USEW, pixel},
        {D3DRS_FILLMODE, D3DFILL_SOLID, D3DFILL_WIREFRAME, pixel},
        {D3DRS_SHADEMODE, D3DSHADE_GOURAUD, D3DSHADE_PHONG, both},
        {D3DRS_ZWRITEENABLE, TRUE, FALSE, pixel},
        {D3DRS_ALPHATESTENABLE, FALSE, TRUE, pixel},
        {D3DRS_LASTPIXEL, TRUE, FALSE, pixel},
        {D3DRS_SRCBLEND, D3DBLEND_ONE, D3DBLEND_SRCALPHASAT, pixel},
        {D3DRS_DESTBLEND, D3DBLEND_ZERO, D3DBLEND_INVDESTALPHA, pixel},
        {D3DRS_CULLMODE, D3DCULL_CCW, D3DCULL_CW, vertex},
        {D3DRS_ZFUNC, D3DCMP_LESSEQUAL, D3DCMP_NOTEQUAL, pixel},
        {D3DRS_ALPHAREF, 0, 10, pixel},
        {D3DRS_ALPHAFUNC, D3DCMP_ALWAYS, D3DCMP_GREATER, pixel},
        {D3DRS_DITHERENABLE, FALSE, TRUE, pixel},
        {D3DRS_ALPHABLENDENABLE, FALSE, TRUE, pixel},
        {D3DRS_FOGENABLE, FALSE, TRUE, vertex},
        {D3DRS_SPECULARENABLE, FALSE, TRUE, vertex},
        {D3DRS_FOGCOLOR, 0, 1u << 31, vertex},
        {D3DRS_FOGTABLEMODE, D3DFOG_NONE, D3DFOG_EXP, vertex},
        {D3DRS_FOGSTART, fbits(0.0f), fbits(0.1f), both},
        {D3DRS_FOGEND, fbits(1.0f), fbits(0.8f), both},
        {D3DRS_FOGDENSITY, fbits(1.0f), fbits(0.5f), both},
        {D3DRS_RANGEFOGENABLE, FALSE, TRUE, vertex},
        {D3DRS_STENCILENABLE, FALSE, TRUE, pixel},
        {D3DRS_STENCILFAIL, D3DSTENCILOP_KEEP, D3DSTENCILOP_INCRSAT, pixel},
        {D3DRS_STENCILZFAIL, D3DSTENCILOP_KEEP, D3DSTENCILOP_REPLACE, pixel},
        {D3DRS_STENCILPASS, D3DSTENCILOP_KEEP, D3DSTENCILOP_INVERT, pixel},
        {D3DRS_STENCILFUNC, D3DCMP_ALWAYS, D3DCMP_LESS, pixel},
        {D3DRS_STENCILREF, 0, 10, pixel},
        {D3DRS_STENCILMASK, 0xffffffff, 0xff00ff00, pixel},
        {D3DRS_STENCILWRITEMASK, 0xffffffff, 0x00ff00ff, pixel},
        {D3DRS_TEXTUREFACTOR, 0xffffffff, 0xf0f0f0f0, pixel},
        {D3DRS_WRAP0, 0, D3DWRAPCOORD_0 | D3DWRAPCOORD_2, pixel},
        {D3DRS_WRAP1, 0, D3DWRAPCOORD_1 | D3DWRAPCOORD_3, pixel},
        {D3DRS_WRAP2, 0, D3DWRAPCOORD_2 | D3DWRAPCOORD_3, pixel},
        {D3DRS_WRAP3, 0, D3DWRAPCOORD_3 | D3DWRAPCOORD_0, pixel},
        {D3DRS_WRAP4, 0, D3DWRAPCOORD_0 | D3DWRAPCOORD_1 | D3DWRAPCOORD_2, pixel},
        {D3DRS_WRAP5, 0, D3DWRAPCOORD_1 | D3DWRAPCOORD_3 | D3DWRAPCOORD_2, pixel},
        {D3DRS_WRAP6, 0, D3DWRAPCOORD_2 | D3DWRAPCOORD_1 | D3DWRAPCOORD_0, pixel},
        {D3DRS_WRAP7, 0, D3DWRAPCOORD_1 | D3DWRAPCOORD_0 | D3DWRAPCOORD_2 | D3DWRAPCOORD_3, pixel},
        {D3DRS_CLIPPING, TRUE, FALSE, vertex},
        {D3DRS_LIGHTING, TRUE, FALSE, vertex},
        {D3DRS_AMBIENT, 0, 255u << 16, vertex},
        {D3DRS_FOGVERTEXMODE, D3DFOG_NONE, D3DFOG_EXP2, vertex},
        {D3DRS_COLORVERTEX, TRUE, FALSE, vertex},
        {D3DRS_LOCALVIEWER, TRUE, FALSE, vertex},
        {D3DRS_NORMALIZENORMALS, FALSE, TRUE, vertex},
        {D3DRS_DIFFUSEMATERIALSOURCE, D3DMCS_COLOR1, D3DMCS_COLOR2, vertex},
        {D3DRS_SPECULARMATERIALSOURCE, D3DMCS_COLOR2, D3DMCS_MATERIAL, vertex},
        {D3DRS_AMBIENTMATERIALSOURCE, D3DMCS_MATERIAL, D3DMCS_COLOR1, vertex},
        {D3DRS_EMISSIVEMATERIALSOURCE, D3DMCS_MATERIAL, D3DMCS_COLOR2, vertex},
        {D3DRS_VERTEXBLEND, D3DVBF_DISABLE, D3DVBF_3WEIGHTS, vertex},
        {D3DRS_CLIPPLANEENABLE, 0, 0xf1f1f1f1, vertex},
        {D3DRS_POINTSIZE_MIN, fbits(0.0f), fbits(0.7f), vertex},
        {D3DRS_POINTSPRITEENABLE, FALSE, TRUE, vertex},
        {D3DRS_POINTSCALEENABLE, FALSE, TRUE, vertex},
        {D3DRS_POINTSCALE_A, fbits(1.0f), fbits(0.7f), vertex},
        {D3DRS_POINTSCALE_B, fbits(0.0f), fbits(0.5f), vertex},
        {D3DRS_POINTSCALE_C, fbits(0.0f), fbits(0.4f), vertex},
        {D3DRS_MULTISAMPLEANTIALIAS, TRUE, FALSE, vertex},
        {D3DRS_MULTISAMPLEMASK, 0xffffffff, 0xabcddbca, vertex},
        {D3DRS_PATCHEDGESTYLE, D3DPATCHEDGE_DISCRETE, D3DPATCHEDGE_CONTINUOUS, vertex},
        {D3DRS_POINTSIZE_MAX, fbits(caps.MaxPointSize), fbits(77.0f), vertex},
        {D3DRS_INDEXEDVERTEXBLENDENABLE, FALSE, TRUE, vertex},
        {D3DRS_COLORWRITEENABLE, 0xf, 0x9, pixel},
        {D3DRS_TWEENFACTOR, fbits(0.0f), fbits(0.2f), vertex},
        {D3DRS_BLENDOP, D3DBLENDOP_ADD, D3DBLENDOP_REVSUBTRACT, pixel},
    };
    std::vector<bool> accepted;
    for (const auto &r : rows) {
        DWORD v = 0x1337c0de;
        EXPECT_EQ(device_->GetRenderState(r.state, &v), D3D_OK);
        EXPECT_EQ(v, r.def) << "default of state " << r.state;
    }
    for (const auto &r : rows) {
        const HRESULT hr = device_->SetRenderState(r.state, r.test);
        accepted.push_back(hr == D3D_OK);
        if (hr != D3D_OK) {
            expect_refused(hr, "SetRenderState", "render-state values: w-buffer, PHONG, table/EXP fog, range fog, "
                                                 "WRAPn, vertex blending, point sprites/scale, continuous N-patches");
        }
    }
    auto check = [&](int block_kind, const char *stage) {
        for (size_t i = 0; i < std::size(rows); ++i) {
            DWORD v = 0x1337c0de;
            EXPECT_EQ(device_->GetRenderState(rows[i].state, &v), D3D_OK);
            const bool restored = accepted[i] && (rows[i].kind & block_kind) != 0;
            EXPECT_EQ(v, restored ? rows[i].test : rows[i].def) << stage << ": state " << rows[i].state;
        }
    };
    check(both, "write-read");
    auto apply_defaults = [&] {
        for (const auto &r : rows) EXPECT_EQ(device_->SetRenderState(r.state, r.def), D3D_OK) << r.state;
    };
    auto apply_tests = [&] {
        for (size_t i = 0; i < std::size(rows); ++i) {
            if (accepted[i]) {
                EXPECT_EQ(device_->SetRenderState(rows[i].state, rows[i].test), D3D_OK);
            }
        }
    };
    for (D3DSTATEBLOCKTYPE type : {D3DSBT_ALL, D3DSBT_VERTEXSTATE, D3DSBT_PIXELSTATE}) {
        apply_tests();
        DWORD sb = 0;
        ASSERT_EQ(device_->CreateStateBlock(type, &sb), D3D_OK);
        apply_defaults();
        ASSERT_EQ(device_->ApplyStateBlock(sb), D3D_OK);
        ASSERT_EQ(device_->DeleteStateBlock(sb), D3D_OK);
        check(type == D3DSBT_ALL ? both : type == D3DSBT_VERTEXSTATE ? vertex : pixel,
              type == D3DSBT_ALL ? "ALL block" : type == D3DSBT_VERTEXSTATE ? "VERTEXSTATE block" : "PIXELSTATE block");
        apply_defaults();
    }
}

// Wine d3d8 stateblock.c test_state_management, its resource test: index
// buffer, stream 0 (stride 64), the textures of every stage, the FVF. An ALL
// block restores them; VERTEXSTATE and PIXELSTATE blocks leave the buffers and
// textures (a VERTEXSTATE block restores the vertex shader, here the FVF).
// SetVertexShader(0), Wine's default, is accepted.
// Mutation caught: SetVertexShader(0) refused (the old rule: the FVF stayed).
TEST_F(WineDeviceTest, Wine_d3d8_stateblock_test_state_management_resources)
{
    wine_origin("stateblock.c", "test_state_management (resources)");
    D3DCAPS8 caps = {};
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);
    IDirect3DIndexBuffer8 *ib = nullptr;
    IDirect3DVertexBuffer8 *vb = nullptr;
    ASSERT_EQ(device_->CreateIndexBuffer(64, D3DUSAGE_DYNAMIC, D3DFMT_INDEX32, D3DPOOL_DEFAULT, &ib), D3D_OK);
    ASSERT_EQ(device_->CreateVertexBuffer(64, D3DUSAGE_DYNAMIC, 0, D3DPOOL_DEFAULT, &vb), D3D_OK);
    std::vector<IDirect3DTexture8 *> tex(caps.MaxTextureBlendStages, nullptr);
    for (auto &t : tex) ASSERT_EQ(device_->CreateTexture(64, 64, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &t), D3D_OK);
    const DWORD fvf = D3DFVF_XYZ | D3DFVF_DIFFUSE;
    auto apply = [&](bool test) {
        EXPECT_EQ(device_->SetVertexShader(test ? fvf : 0), D3D_OK);
        EXPECT_EQ(device_->SetIndices(test ? ib : nullptr, 0), D3D_OK);
        EXPECT_EQ(device_->SetStreamSource(0, test ? vb : nullptr, 64), D3D_OK);
        for (DWORD i = 0; i < tex.size(); ++i) EXPECT_EQ(device_->SetTexture(i, test ? tex[i] : nullptr), D3D_OK);
    };
    auto check = [&](bool buffers, DWORD want_fvf, const char *stage) {
        IDirect3DIndexBuffer8 *gi = reinterpret_cast<IDirect3DIndexBuffer8 *>(kSentinel);
        UINT base = 0;
        EXPECT_EQ(device_->GetIndices(&gi, &base), D3D_OK);
        EXPECT_EQ(gi, buffers ? ib : nullptr) << stage;
        if (gi) gi->Release();
        IDirect3DVertexBuffer8 *gv = reinterpret_cast<IDirect3DVertexBuffer8 *>(kSentinel);
        UINT stride = 0;
        EXPECT_EQ(device_->GetStreamSource(0, &gv, &stride), D3D_OK);
        EXPECT_EQ(gv, buffers ? vb : nullptr) << stage;
        if (gv) gv->Release();
        for (DWORD i = 0; i < tex.size(); ++i) {
            IDirect3DBaseTexture8 *gt = reinterpret_cast<IDirect3DBaseTexture8 *>(kSentinel);
            EXPECT_EQ(device_->GetTexture(i, &gt), D3D_OK);
            EXPECT_EQ(gt, buffers ? static_cast<IDirect3DBaseTexture8 *>(tex[i]) : nullptr) << stage << " stage " << i;
            if (gt) gt->Release();
        }
        DWORD v = 0xdeadbeef;
        EXPECT_EQ(device_->GetVertexShader(&v), D3D_OK);
        EXPECT_EQ(v, want_fvf) << stage;
    };
    check(false, 0, "initial");
    apply(true);
    check(true, fvf, "write-read");
    for (D3DSTATEBLOCKTYPE type : {D3DSBT_ALL, D3DSBT_VERTEXSTATE, D3DSBT_PIXELSTATE}) {
        apply(true);
        DWORD sb = 0;
        ASSERT_EQ(device_->CreateStateBlock(type, &sb), D3D_OK);
        apply(false);
        d3dx_compat::clear_reported_messages();
        ASSERT_EQ(device_->ApplyStateBlock(sb), D3D_OK);
        ASSERT_EQ(device_->DeleteStateBlock(sb), D3D_OK);
        check(type == D3DSBT_ALL, type == D3DSBT_PIXELSTATE ? 0 : fvf,
              type == D3DSBT_ALL ? "ALL block" : type == D3DSBT_VERTEXSTATE ? "VERTEXSTATE block" : "PIXELSTATE block");
    }
    d3dx_compat::clear_reported_messages();
    apply(false);
    for (auto *t : tex) t->Release();
    vb->Release();
    ib->Release();
}

// Wine d3d8 device.c test_resource_priority: a resource starts at priority 0;
// SetPriority returns the previous priority; only MANAGED resources keep one
// (the others read 0).
TEST_F(WineDeviceTest, Wine_d3d8_device_test_resource_priority)
{
    wine_origin("device.c", "test_resource_priority");
    for (D3DPOOL pool : {D3DPOOL_DEFAULT, D3DPOOL_SYSTEMMEM, D3DPOOL_MANAGED}) {
        const DWORD expected = pool == D3DPOOL_MANAGED ? 1 : 0;
        IDirect3DTexture8 *t = nullptr;
        ASSERT_EQ(device_->CreateTexture(16, 16, 0, 0, D3DFMT_X8R8G8B8, pool, &t), D3D_OK);
        EXPECT_EQ(t->GetPriority(), 0u) << "pool " << pool;
        EXPECT_EQ(t->SetPriority(1), 0u);
        EXPECT_EQ(t->GetPriority(), expected) << "pool " << pool;
        EXPECT_EQ(t->SetPriority(2), expected);
        t->Release();
        IDirect3DVertexBuffer8 *vb = nullptr;
        ASSERT_EQ(device_->CreateVertexBuffer(256, 0, 0, pool, &vb), D3D_OK);
        EXPECT_EQ(vb->GetPriority(), 0u);
        EXPECT_EQ(vb->SetPriority(1), 0u);
        EXPECT_EQ(vb->GetPriority(), expected) << "buffer pool " << pool;
        vb->Release();
    }
}

// Wine d3d8 device.c test_get_display_mode: a windowed device's GetDisplayMode
// is the adapter's display mode.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_get_display_mode)
{
    wine_origin("device.c", "test_get_display_mode");
    D3DDISPLAYMODE a = {}, d = {};
    ASSERT_EQ(d3d_->GetAdapterDisplayMode(D3DADAPTER_DEFAULT, &a), D3D_OK);
    ASSERT_EQ(device_->GetDisplayMode(&d), D3D_OK);
    EXPECT_EQ(d.Width, a.Width);
    EXPECT_EQ(d.Height, a.Height);
    EXPECT_EQ(d.Format, a.Format);
    EXPECT_EQ(d.Format, D3DFMT_X8R8G8B8);
}

// Wine d3d8 device.c test_ApplyStateBlock: SetIndices inside a recording is
// not applied (GetIndices stays NULL) until ApplyStateBlock; the block holds
// no public reference; ApplyStateBlock(0) is D3D_OK; CaptureStateBlock(0) is
// D3DERR_INVALIDCALL.
TEST_F(WineDeviceTest, Wine_d3d8_device_test_ApplyStateBlock)
{
    wine_origin("device.c", "test_ApplyStateBlock");
    IDirect3DIndexBuffer8 *ib = nullptr;
    ASSERT_EQ(device_->CreateIndexBuffer(64, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &ib), D3D_OK);
    ASSERT_EQ(device_->BeginStateBlock(), D3D_OK);
    ASSERT_EQ(device_->SetIndices(ib, 0), D3D_OK);
    DWORD sb = 0;
    ASSERT_EQ(device_->EndStateBlock(&sb), D3D_OK);
    IDirect3DIndexBuffer8 *got = reinterpret_cast<IDirect3DIndexBuffer8 *>(kSentinel);
    UINT base = 0;
    ASSERT_EQ(device_->GetIndices(&got, &base), D3D_OK);
    EXPECT_EQ(got, nullptr) << "recorded, not applied";
    EXPECT_EQ(refcount(ib), 1u) << "the block holds no public reference";
    ASSERT_EQ(device_->ApplyStateBlock(sb), D3D_OK);
    ASSERT_EQ(device_->GetIndices(&got, &base), D3D_OK);
    EXPECT_EQ(got, ib);
    if (got) got->Release();
    EXPECT_EQ(device_->CaptureStateBlock(0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->ApplyStateBlock(0), D3D_OK);
    ASSERT_EQ(device_->DeleteStateBlock(sb), D3D_OK);
    ASSERT_EQ(device_->SetIndices(nullptr, 0), D3D_OK);
    ib->Release();
}

// Wine d3d8 device.c test_lockable_backbuffer: without
// D3DPRESENTFLAG_LOCKABLE_BACKBUFFER a READONLY LockRect of the back buffer is
// D3DERR_INVALIDCALL; after a Reset with the flag (640x480 A8R8G8B8, D24S8)
// and on a device created with it, LockRect / UnlockRect succeed. Wine's
// multisampled rows run only where CheckDeviceMultiSampleType accepts 4
// samples; this device reports NOTAVAILABLE (multisampled swap chains are
// refused by design), so those rows are skipped as on such a native driver.
// Mutation caught (checked): Reset not taking the new Flags (the lock after
// Reset refused).
TEST_F(WineDeviceTest, Wine_d3d8_device_test_lockable_backbuffer)
{
    wine_origin("device.c", "test_lockable_backbuffer");
    IDirect3DSurface8 *bb = nullptr;
    D3DLOCKED_RECT lr = {};
    ASSERT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    EXPECT_EQ(bb->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3DERR_INVALIDCALL) << "not lockable";
    bb->Release();

    D3DPRESENT_PARAMETERS pp = {};
    pp.BackBufferWidth = 640;
    pp.BackBufferHeight = 480;
    pp.BackBufferFormat = D3DFMT_A8R8G8B8;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.Windowed = TRUE;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D24S8;
    pp.Flags = D3DPRESENTFLAG_LOCKABLE_BACKBUFFER;
    ASSERT_EQ(device_->Reset(&pp), D3D_OK);
    ASSERT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    EXPECT_EQ(bb->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK) << "lockable after Reset";
    EXPECT_EQ(bb->UnlockRect(), D3D_OK);
    bb->Release();
    EXPECT_EQ(device_->Release(), 0u);
    device_ = nullptr;

    D3DPRESENT_PARAMETERS created = default_present_parameters(640, 480);
    created.Flags = D3DPRESENTFLAG_LOCKABLE_BACKBUFFER;
    ASSERT_EQ(d3d_->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                                 &created, &device_),
              D3D_OK);
    ASSERT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    EXPECT_EQ(bb->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK) << "lockable from CreateDevice";
    EXPECT_EQ(bb->UnlockRect(), D3D_OK);
    bb->Release();

    EXPECT_EQ(d3d_->CheckDeviceMultiSampleType(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, D3DFMT_A8R8G8B8, TRUE,
                                               D3DMULTISAMPLE_4_SAMPLES),
              D3DERR_NOTAVAILABLE);
    wine_refused("multisampled back buffers (NOTAVAILABLE): the multisampled-lock rows are skipped, as Wine does");
}

} // namespace
