// ID3DXRenderToSurface: the D3DX8 contract (creation, GetDesc echo, BeginScene
// checks in native order, save/restore with DepthStencil TRUE and FALSE,
// temporary target for non-render-target surfaces, refcounts, Release with an
// open scene, OnLostDevice/OnResetDevice, GL bindings restored).
#include "test_device.h"

#include <cstring>

#include <d3dx8core.h>

#include "device/device8.h"
#include "device/diagnostics.h"

using d3dx_compat_test::DeviceTest;
using d3dx_compat_test::refcount;

namespace {

bool same_viewport(const D3DVIEWPORT8 &a, const D3DVIEWPORT8 &b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct GlBindings {
    GLint framebuffer = -1, viewport[4] = {};
    GLfloat depth_range[2] = {};
};

GlBindings gl_bindings(IDirect3DDevice8 *device)
{
    auto *d = static_cast<d3dx_compat::Device8 *>(device);
    d->make_current();
    GlBindings b;
    d->gl().GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &b.framebuffer);
    d->gl().GetIntegerv(GL_VIEWPORT, b.viewport);
    d->gl().GetFloatv(GL_DEPTH_RANGE, b.depth_range);
    return b;
}

} // namespace

class RenderToSurfaceTest : public DeviceTest {
protected:
    IDirect3DTexture8 *make_target(UINT w = 32, UINT h = 32, DWORD usage = D3DUSAGE_RENDERTARGET,
                                   D3DPOOL pool = D3DPOOL_DEFAULT, UINT levels = 1)
    {
        IDirect3DTexture8 *t = nullptr;
        EXPECT_EQ(device_->CreateTexture(w, h, levels, usage, D3DFMT_X8R8G8B8, pool, &t), D3D_OK);
        return t;
    }
};

TEST_F(RenderToSurfaceTest, CreateChecksPointersOnlyAndEchoesTheDescription)
{
    ID3DXRenderToSurface *rts = reinterpret_cast<ID3DXRenderToSurface *>(0x1);
    EXPECT_EQ(D3DXCreateRenderToSurface(nullptr, 8, 8, D3DFMT_X8R8G8B8, TRUE, D3DFMT_D16, &rts), D3DERR_INVALIDCALL);
    EXPECT_EQ(rts, reinterpret_cast<ID3DXRenderToSurface *>(0x1)) << "out untouched on failure";
    EXPECT_EQ(D3DXCreateRenderToSurface(device_, 8, 8, D3DFMT_X8R8G8B8, TRUE, D3DFMT_D16, nullptr), D3DERR_INVALIDCALL);
    const ULONG before = refcount(device_);
    // Nonsense values are stored as given (D3DX8 validates nothing else).
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 0, 123456, static_cast<D3DFORMAT>(12345), 7,
                                        static_cast<D3DFORMAT>(999), &rts),
              D3D_OK);
    EXPECT_EQ(refcount(device_), before + 1) << "Create AddRefs the device";
    D3DXRTS_DESC d;
    ASSERT_EQ(rts->GetDesc(&d), D3D_OK);
    EXPECT_EQ(d.Width, 0u);
    EXPECT_EQ(d.Height, 123456u);
    EXPECT_EQ(d.Format, static_cast<D3DFORMAT>(12345));
    EXPECT_EQ(d.DepthStencil, 7);
    EXPECT_EQ(d.DepthStencilFormat, static_cast<D3DFORMAT>(999));
    IDirect3DDevice8 *dev = nullptr;
    ASSERT_EQ(rts->GetDevice(&dev), D3D_OK);
    EXPECT_EQ(dev, device_);
    dev->Release();
    void *p = nullptr;
    EXPECT_EQ(rts->QueryInterface(IID_ID3DXRenderToSurface, &p), S_OK);
    EXPECT_EQ(static_cast<ID3DXRenderToSurface *>(p)->Release(), 1u);
    EXPECT_EQ(rts->QueryInterface(IID_IDirect3DSurface8, &p), E_NOINTERFACE);
    EXPECT_EQ(rts->Release(), 0u);
    EXPECT_EQ(refcount(device_), before);
}

TEST_F(RenderToSurfaceTest, BeginSceneChecksInNativeOrder)
{
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 32, 32, D3DFMT_X8R8G8B8, FALSE, D3DFMT_UNKNOWN, &rts), D3D_OK);
    IDirect3DTexture8 *rt = make_target(), *wrong_size = make_target(16, 32), *managed = make_target(32, 32, 0, D3DPOOL_MANAGED);
    IDirect3DSurface8 *s = nullptr, *s_wrong = nullptr, *s_managed = nullptr;
    rt->GetSurfaceLevel(0, &s);
    wrong_size->GetSurfaceLevel(0, &s_wrong);
    managed->GetSurfaceLevel(0, &s_managed);
    IDirect3DSurface8 *r5 = nullptr;
    ASSERT_EQ(device_->CreateRenderTarget(32, 32, D3DFMT_R5G6B5, D3DMULTISAMPLE_NONE, FALSE, &r5), D3D_OK);

    EXPECT_EQ(rts->BeginScene(nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(rts->BeginScene(s_wrong, nullptr), D3DERR_INVALIDCALL) << "size differs";
    EXPECT_EQ(rts->BeginScene(r5, nullptr), D3DERR_INVALIDCALL) << "format differs";
    const D3DVIEWPORT8 outside = {16, 0, 17, 32, 0.0f, 1.0f};
    EXPECT_EQ(rts->BeginScene(s, &outside), D3DERR_INVALIDCALL);
    const D3DVIEWPORT8 partial = {0, 0, 16, 16, 0.0f, 1.0f};
    EXPECT_EQ(rts->BeginScene(s_managed, &partial), D3DERR_INVALIDCALL) << "partial viewport, not a render target";
    // Order: a size mismatch is reported before the viewport, even with both wrong.
    d3dx_compat::clear_reported_messages();
    EXPECT_EQ(rts->BeginScene(s_wrong, &outside), D3DERR_INVALIDCALL);
    ASSERT_FALSE(d3dx_compat::reported_messages().empty());
    EXPECT_NE(d3dx_compat::reported_messages().back().find("format or size differs"), std::string::npos);

    const D3DVIEWPORT8 full = {0, 0, 32, 32, 0.0f, 1.0f};
    ASSERT_EQ(rts->BeginScene(s_managed, &full), D3D_OK) << "a full viewport is fine on a non-render-target";
    d3dx_compat::clear_reported_messages();
    EXPECT_EQ(rts->BeginScene(nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(rts->BeginScene(s, nullptr), D3DERR_INVALIDCALL) << "scene already open";
    EXPECT_NE(d3dx_compat::reported_messages().back().find("already open"), std::string::npos);
    EXPECT_EQ(rts->EndScene(), D3D_OK);
    EXPECT_EQ(rts->EndScene(), D3DERR_INVALIDCALL) << "EndScene without BeginScene";

    r5->Release();
    s->Release();
    s_wrong->Release();
    s_managed->Release();
    rt->Release();
    wrong_size->Release();
    managed->Release();
    EXPECT_EQ(rts->Release(), 0u);
}

class RenderToSurfaceSaveRestore : public RenderToSurfaceTest, public ::testing::WithParamInterface<bool> {};

TEST_P(RenderToSurfaceSaveRestore, StateDiffersInsideAndIsRestoredAfter)
{
    const bool depth = GetParam();
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 32, 32, D3DFMT_X8R8G8B8, depth, D3DFMT_D16, &rts), D3D_OK);
    IDirect3DTexture8 *tex = make_target();
    IDirect3DSurface8 *dst = nullptr;
    tex->GetSurfaceLevel(0, &dst);
    const D3DVIEWPORT8 app_vp = {4, 8, 20, 24, 0.25f, 0.75f};
    ASSERT_EQ(device_->SetViewport(&app_vp), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0), D3D_OK); // GL bindings now current
    const GlBindings gl_before = gl_bindings(device_);

    IDirect3DSurface8 *rt_before = nullptr, *ds_before = nullptr;
    device_->GetRenderTarget(&rt_before);
    device_->GetDepthStencilSurface(&ds_before);
    ASSERT_NE(ds_before, nullptr);
    rt_before->Release();
    ds_before->Release();
    const ULONG device_refs = refcount(device_);
    const ULONG dst_refs = refcount(dst);

    const D3DVIEWPORT8 scene_vp = {2, 2, 10, 12, 0.0f, 0.5f};
    ASSERT_EQ(rts->BeginScene(dst, &scene_vp), D3D_OK);
    EXPECT_EQ(refcount(dst), dst_refs + 1) << "BeginScene AddRefs the surface";
    IDirect3DSurface8 *rt_in = nullptr, *ds_in = nullptr;
    D3DVIEWPORT8 vp_in;
    device_->GetRenderTarget(&rt_in);
    device_->GetDepthStencilSurface(&ds_in);
    device_->GetViewport(&vp_in);
    EXPECT_EQ(rt_in, dst);
    EXPECT_NE(rt_in, rt_before);
    if (depth) {
        ASSERT_NE(ds_in, nullptr);
        EXPECT_NE(ds_in, ds_before) << "its own depth buffer";
        D3DSURFACE_DESC d;
        ds_in->GetDesc(&d);
        EXPECT_EQ(d.Format, D3DFMT_D16);
        EXPECT_EQ(d.Width, 32u);
    } else {
        EXPECT_EQ(ds_in, nullptr) << "DepthStencil FALSE binds no depth buffer";
    }
    EXPECT_TRUE(same_viewport(vp_in, scene_vp));
    EXPECT_FALSE(same_viewport(vp_in, app_vp));
    const GlBindings gl_in = gl_bindings(device_);
    EXPECT_NE(gl_in.framebuffer, gl_before.framebuffer) << "its own FBO";
    EXPECT_EQ(device_->BeginScene(), D3DERR_INVALIDCALL) << "the RTS scene is a device scene";
    if (rt_in) rt_in->Release();
    if (ds_in) ds_in->Release();
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | (depth ? D3DCLEAR_ZBUFFER : 0u), 0xff00ff00, 1.0f, 0), D3D_OK);
    ASSERT_EQ(rts->EndScene(), D3D_OK);

    IDirect3DSurface8 *rt_after = nullptr, *ds_after = nullptr;
    D3DVIEWPORT8 vp_after;
    device_->GetRenderTarget(&rt_after);
    device_->GetDepthStencilSurface(&ds_after);
    device_->GetViewport(&vp_after);
    EXPECT_EQ(rt_after, rt_before);
    EXPECT_EQ(ds_after, ds_before);
    EXPECT_TRUE(same_viewport(vp_after, app_vp));
    rt_after->Release();
    ds_after->Release();
    const GlBindings gl_after = gl_bindings(device_);
    EXPECT_EQ(gl_after.framebuffer, gl_before.framebuffer);
    EXPECT_EQ(std::memcmp(gl_after.viewport, gl_before.viewport, sizeof gl_before.viewport), 0);
    EXPECT_EQ(gl_after.depth_range[0], gl_before.depth_range[0]);
    EXPECT_EQ(gl_after.depth_range[1], gl_before.depth_range[1]);
    EXPECT_EQ(refcount(device_), device_refs);
    EXPECT_EQ(refcount(dst), dst_refs);
    // The scene drew into the viewport part of the texture only.
    EXPECT_EQ(read_pixel(dst, 5, 5) & 0xffffffu, 0x00ff00u);
    EXPECT_NE(read_pixel(dst, 0, 0) & 0xffffffu, 0x00ff00u);

    dst->Release();
    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_EQ(rts->Release(), 0u);
}

INSTANTIATE_TEST_SUITE_P(DepthStencil, RenderToSurfaceSaveRestore, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool> &i) { return i.param ? "TRUE" : "FALSE"; });

TEST_F(RenderToSurfaceTest, NonRenderTargetSurfaceGetsATemporaryTargetCopiedAtEndScene)
{
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 16, 16, D3DFMT_X8R8G8B8, TRUE, D3DFMT_D24S8, &rts), D3D_OK);
    IDirect3DTexture8 *managed = make_target(16, 16, 0, D3DPOOL_MANAGED);
    IDirect3DSurface8 *dst = nullptr;
    managed->GetSurfaceLevel(0, &dst);
    ASSERT_EQ(rts->BeginScene(dst, nullptr), D3D_OK);
    IDirect3DSurface8 *rt_in = nullptr;
    device_->GetRenderTarget(&rt_in);
    EXPECT_NE(rt_in, dst) << "a temporary render target";
    D3DSURFACE_DESC d;
    rt_in->GetDesc(&d);
    EXPECT_EQ(d.Usage, static_cast<DWORD>(D3DUSAGE_RENDERTARGET));
    EXPECT_EQ(d.Width, 16u);
    rt_in->Release();
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff123456, 1.0f, 0), D3D_OK);
    EXPECT_NE(read_pixel(dst, 3, 3) & 0xffffffu, 0x123456u) << "not copied before EndScene";
    ASSERT_EQ(rts->EndScene(), D3D_OK);
    EXPECT_EQ(read_pixel(dst, 3, 3) & 0xffffffu, 0x123456u);
    dst->Release();
    EXPECT_EQ(managed->Release(), 0u);
    EXPECT_EQ(rts->Release(), 0u);
}

TEST_F(RenderToSurfaceTest, ReleaseWithAnOpenSceneDoesNotRestore)
{
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 32, 32, D3DFMT_X8R8G8B8, FALSE, D3DFMT_UNKNOWN, &rts), D3D_OK);
    IDirect3DTexture8 *tex = make_target();
    IDirect3DSurface8 *dst = nullptr;
    tex->GetSurfaceLevel(0, &dst);
    const ULONG dst_refs = refcount(dst);
    ASSERT_EQ(rts->BeginScene(dst, nullptr), D3D_OK);
    EXPECT_EQ(rts->Release(), 0u);
    EXPECT_EQ(refcount(dst), dst_refs) << "the scene's reference is dropped";
    IDirect3DSurface8 *rt = nullptr;
    device_->GetRenderTarget(&rt);
    EXPECT_EQ(rt, dst) << "not restored";
    rt->Release();
    EXPECT_EQ(device_->EndScene(), D3D_OK) << "the device scene is still open";
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0), D3D_OK);
    EXPECT_EQ(read_pixel(dst, 1, 1) & 0xffffffu, 0x0000ffu) << "the device keeps drawing into the surface";
    IDirect3DSurface8 *bb = nullptr;
    device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb);
    device_->SetRenderTarget(bb, nullptr);
    bb->Release();
    dst->Release();
    EXPECT_EQ(tex->Release(), 0u);
}

TEST_F(RenderToSurfaceTest, LostAndResetDevice)
{
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 32, 32, D3DFMT_X8R8G8B8, TRUE, D3DFMT_D16, &rts), D3D_OK);
    IDirect3DTexture8 *tex = make_target();
    IDirect3DSurface8 *dst = nullptr, *rt_before = nullptr;
    tex->GetSurfaceLevel(0, &dst);
    device_->GetRenderTarget(&rt_before);
    ASSERT_EQ(rts->BeginScene(dst, nullptr), D3D_OK);
    EXPECT_EQ(rts->OnLostDevice(), D3D_OK);
    IDirect3DSurface8 *rt = nullptr;
    device_->GetRenderTarget(&rt);
    EXPECT_EQ(rt, rt_before) << "OnLostDevice closes the scene and restores";
    rt->Release();
    EXPECT_EQ(rts->OnResetDevice(), D3D_OK);
    ASSERT_EQ(rts->BeginScene(dst, nullptr), D3D_OK);
    EXPECT_EQ(rts->EndScene(), D3D_OK);
    rt_before->Release();
    dst->Release();
    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_EQ(rts->Release(), 0u);
}

TEST_F(RenderToSurfaceTest, MipsStayStaleUnlessTheExtensionIsOn)
{
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 16, 16, D3DFMT_X8R8G8B8, FALSE, D3DFMT_UNKNOWN, &rts), D3D_OK);
    IDirect3DTexture8 *tex = make_target(16, 16, D3DUSAGE_RENDERTARGET, D3DPOOL_DEFAULT, 0);
    ASSERT_EQ(tex->GetLevelCount(), 5u);
    IDirect3DSurface8 *l0 = nullptr, *l1 = nullptr;
    tex->GetSurfaceLevel(0, &l0);
    tex->GetSurfaceLevel(1, &l1);
    // Level 1 starts black: render level 1 once.
    ID3DXRenderToSurface *rts1 = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 8, 8, D3DFMT_X8R8G8B8, FALSE, D3DFMT_UNKNOWN, &rts1), D3D_OK);
    ASSERT_EQ(rts1->BeginScene(l1, nullptr), D3D_OK);
    device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0);
    ASSERT_EQ(rts1->EndScene(), D3D_OK);

    ASSERT_EQ(rts->BeginScene(l0, nullptr), D3D_OK);
    device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffffffff, 1.0f, 0);
    ASSERT_EQ(rts->EndScene(), D3D_OK);
    EXPECT_EQ(read_pixel(l1, 2, 2) & 0xffffffu, 0u) << "D3DX8 leaves level 1 stale";
    EXPECT_EQ(D3DXCompatRenderToSurfaceAutoGenMips(nullptr, TRUE), D3DERR_INVALIDCALL);
    ASSERT_EQ(D3DXCompatRenderToSurfaceAutoGenMips(rts, TRUE), D3D_OK);
    ASSERT_EQ(rts->BeginScene(l0, nullptr), D3D_OK);
    device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xffffffff, 1.0f, 0);
    ASSERT_EQ(rts->EndScene(), D3D_OK);
    EXPECT_EQ(read_pixel(l1, 2, 2) & 0xffffffu, 0xffffffu) << "regenerated";
    l0->Release();
    l1->Release();
    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_EQ(rts->Release(), 0u);
    EXPECT_EQ(rts1->Release(), 0u);
}
