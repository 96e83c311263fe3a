// ID3DXRenderToSurface: the D3DX8 contract (creation, GetDesc echo, BeginScene
// checks in native order, save/restore with DepthStencil TRUE and FALSE,
// temporary target for non-render-target surfaces, refcounts, Release with an
// open scene, OnLostDevice/OnResetDevice, GL bindings restored), and the
// multisampling extension (D3DXCompatRenderToSurfaceMultiSample).
#include "test_device.h"

#include <cstring>

#include <d3dx8core.h>

#include <cstdio>
#include <map>
#include <vector>

#include "backend/gl_backend.h"
#include "device/device8.h"
#include "d3dx/render_to_surface.h"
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

// ---------------------------------------------------------------- multisampling extension

namespace {

struct RhwVertex {
    float x, y, z, rhw;
    DWORD color;
};
const DWORD kFvfRhw = D3DFVF_XYZRHW | D3DFVF_DIFFUSE;

bool reported(const std::string &needle)
{
    for (const std::string &m : d3dx_compat::reported_messages())
        if (m.find(needle) != std::string::npos) return true;
    return false;
}

// The sample counts GL lists for a renderbuffer format, and GL_MAX_SAMPLES.
std::vector<GLint> gl_sample_counts(IDirect3DDevice8 *device, GLenum internal_format)
{
    auto *d = static_cast<d3dx_compat::Device8 *>(device);
    d->make_current();
    GLint n = 0;
    d->gl().GetInternalformativ(GL_RENDERBUFFER, internal_format, GL_NUM_SAMPLE_COUNTS, 1, &n);
    std::vector<GLint> v(static_cast<size_t>(n > 0 ? n : 0));
    if (n > 0) d->gl().GetInternalformativ(GL_RENDERBUFFER, internal_format, GL_SAMPLES, n, v.data());
    return v;
}

GLint gl_max_samples(IDirect3DDevice8 *device)
{
    auto *d = static_cast<d3dx_compat::Device8 *>(device);
    d->make_current();
    GLint m = 0;
    d->gl().GetIntegerv(GL_MAX_SAMPLES, &m);
    return m;
}

bool listed(const std::vector<GLint> &v, GLint n)
{
    for (GLint c : v)
        if (c == n) return true;
    return false;
}

} // namespace

class RenderToSurfaceMsaaTest : public RenderToSurfaceTest {
protected:
    // Every pixel of a colour surface, 0xAARRGGBB, row by row.
    std::vector<DWORD> read_all(IDirect3DSurface8 *surface)
    {
        D3DSURFACE_DESC d;
        surface->GetDesc(&d);
        std::vector<DWORD> out;
        IDirect3DSurface8 *image = nullptr;
        EXPECT_EQ(device_->CreateImageSurface(d.Width, d.Height, d.Format, &image), D3D_OK);
        if (!image) return out;
        EXPECT_EQ(device_->CopyRects(surface, nullptr, 0, image, nullptr), D3D_OK);
        D3DLOCKED_RECT lr;
        if (image->LockRect(&lr, nullptr, D3DLOCK_READONLY) == D3D_OK) {
            for (UINT y = 0; y < d.Height; ++y)
                for (UINT x = 0; x < d.Width; ++x)
                    out.push_back(reinterpret_cast<const DWORD *>(static_cast<const BYTE *>(lr.pBits) + y * lr.Pitch)[x]);
            image->UnlockRect();
        }
        image->Release();
        return out;
    }
    // A white triangle over a black clear, in an RTS scene on dst, whose only
    // edge inside the surface is a long sloped one (edges on integer
    // coordinates would cut D3D's pixel centres and give 1/2 everywhere).
    void draw_edge_scene(ID3DXRenderToSurface *rts, IDirect3DSurface8 *dst)
    {
        ASSERT_EQ(rts->BeginScene(dst, nullptr), D3D_OK);
        ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0), D3D_OK);
        ASSERT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);
        ASSERT_EQ(device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
        const RhwVertex v[3] = {
            {-8, -8, 0.5f, 1, 0xffffffff}, {40, -8, 0.5f, 1, 0xffffffff}, {-8, 35.3f, 0.5f, 1, 0xffffffff}};
        EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, v, sizeof v[0]), D3D_OK);
        ASSERT_EQ(rts->EndScene(), D3D_OK);
    }
    // Fill a surface with one colour through a plain (not multisampled) RTS.
    void fill(IDirect3DSurface8 *dst, D3DCOLOR c)
    {
        D3DSURFACE_DESC d;
        dst->GetDesc(&d);
        ID3DXRenderToSurface *plain = nullptr;
        ASSERT_EQ(D3DXCreateRenderToSurface(device_, d.Width, d.Height, d.Format, FALSE, D3DFMT_UNKNOWN, &plain), D3D_OK);
        ASSERT_EQ(plain->BeginScene(dst, nullptr), D3D_OK);
        ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, c, 1.0f, 0), D3D_OK);
        ASSERT_EQ(plain->EndScene(), D3D_OK);
        EXPECT_EQ(plain->Release(), 0u);
    }
};

TEST_F(RenderToSurfaceMsaaTest, FourSamplesResolveTheEdgeToCoverageFractions)
{
    // Mutations caught: skipping the resolve (the surface keeps its blue fill),
    // 1 sample or MSAA ignored (only 0/255: no intermediate pixels), a sample
    // count other than 4 (values not on the k*255/4 grid), resolving the wrong
    // attachment (no white at all).
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 32, 32, D3DFMT_X8R8G8B8, TRUE, D3DFMT_D24S8, &rts), D3D_OK);
    IDirect3DTexture8 *tex = make_target();
    IDirect3DSurface8 *dst = nullptr;
    tex->GetSurfaceLevel(0, &dst);

    struct Histogram {
        std::map<int, int> values; // green channel -> pixels
        int intermediate = 0, off_grid = 0, blue = 0;
    };
    auto histogram = [&](bool quarter_grid) {
        Histogram h;
        for (DWORD p : read_all(dst)) {
            const int r = (p >> 16) & 0xff, g = (p >> 8) & 0xff, b = p & 0xff;
            if (r != g || g != b) ++h.blue; // not grey: the fill survived
            ++h.values[g];
            if (g != 0 && g != 255) ++h.intermediate;
            if (quarter_grid) {
                // k/4 coverage: 0, 63.75, 127.5, 191.25, 255 (+-1 for rounding).
                const double k = g / 63.75;
                const double frac = k - static_cast<int>(k + 0.5);
                if (frac * 63.75 > 1.0 || frac * 63.75 < -1.0) ++h.off_grid;
            }
        }
        return h;
    };

    fill(dst, 0xff0000ff);
    draw_edge_scene(rts, dst);
    Histogram plain = histogram(false);
    EXPECT_EQ(plain.intermediate, 0) << "without multisampling every pixel is 0 or 255";
    EXPECT_EQ(plain.blue, 0);
    EXPECT_GT(plain.values[255], 400) << "the triangle covers ~460 of 1024 pixels";

    ASSERT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_4_SAMPLES), D3D_OK);
    fill(dst, 0xff0000ff);
    draw_edge_scene(rts, dst);
    Histogram msaa = histogram(true);
    std::printf("4x MSAA edge, green value: pixels =");
    for (const auto &kv : msaa.values) std::printf(" %d:%d", kv.first, kv.second);
    std::printf("\n");
    EXPECT_EQ(msaa.blue, 0) << "the resolve overwrote the whole surface";
    // The edge crosses 32 columns and 29 rows: at most ~61 pixels are partly covered.
    EXPECT_GE(msaa.intermediate, 20);
    EXPECT_LE(msaa.intermediate, 64);
    EXPECT_EQ(msaa.off_grid, 0) << "4 samples: coverage is a multiple of 1/4";
    EXPECT_GT(msaa.values[255], 400);
    // The same scene's interior and exterior agree with the plain render.
    EXPECT_EQ(read_pixel(dst, 2, 2) & 0xffffffu, 0xffffffu);
    EXPECT_EQ(read_pixel(dst, 30, 30) & 0xffffffu, 0u);

    // Off again: back to 0/255 in the same surface (the device re-attaches its surfaces).
    ASSERT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_NONE), D3D_OK);
    fill(dst, 0xff0000ff);
    draw_edge_scene(rts, dst);
    const Histogram again = histogram(false);
    EXPECT_EQ(again.intermediate, 0);
    EXPECT_EQ(again.blue, 0) << "the plain scene drew into the surface, not the old renderbuffer";
    EXPECT_EQ(again.values, plain.values);

    dst->Release();
    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_EQ(rts->Release(), 0u);
}

TEST_F(RenderToSurfaceMsaaTest, WorksWithoutADepthBuffer)
{
    // DepthStencil FALSE: a colour renderbuffer only. Mutation caught: a depth
    // renderbuffer required (BeginScene fails) or left attached from the device's state.
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 32, 32, D3DFMT_A8R8G8B8, FALSE, D3DFMT_UNKNOWN, &rts), D3D_OK);
    ASSERT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_4_SAMPLES), D3D_OK);
    IDirect3DTexture8 *tex = nullptr;
    ASSERT_EQ(device_->CreateTexture(32, 32, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &tex), D3D_OK);
    IDirect3DSurface8 *dst = nullptr;
    tex->GetSurfaceLevel(0, &dst);
    ASSERT_EQ(rts->BeginScene(dst, nullptr), D3D_OK);
    IDirect3DSurface8 *ds = reinterpret_cast<IDirect3DSurface8 *>(0x1);
    EXPECT_EQ(device_->GetDepthStencilSurface(&ds), D3DERR_NOTFOUND);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0x00000000, 1.0f, 0), D3D_OK);
    ASSERT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);
    ASSERT_EQ(device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
    const RhwVertex v[3] = {
        {-8, -8, 0.5f, 1, 0xffffffff}, {40, -8, 0.5f, 1, 0xffffffff}, {-8, 35.3f, 0.5f, 1, 0xffffffff}};
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, v, sizeof v[0]), D3D_OK);
    ASSERT_EQ(rts->EndScene(), D3D_OK);
    int intermediate = 0, alpha_matches = 0;
    for (DWORD p : read_all(dst)) {
        const DWORD g = (p >> 8) & 0xff;
        intermediate += g != 0 && g != 255;
        alpha_matches += (p >> 24) == g; // alpha is resolved like the colour (0 -> 255)
    }
    EXPECT_GE(intermediate, 20);
    EXPECT_EQ(alpha_matches, 32 * 32);
    dst->Release();
    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_EQ(rts->Release(), 0u);
}

TEST_F(RenderToSurfaceMsaaTest, ResolvesIntoNonRenderTargetsAndRegeneratesMips)
{
    // A MANAGED texture (temporary target, resolved then copied) with a mip
    // chain and AutoGenMips: level 1 averages the resolved level 0.
    // Mutation caught: mips regenerated before the resolve (level 1 stays the blue fill's).
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 32, 32, D3DFMT_X8R8G8B8, TRUE, D3DFMT_D16, &rts), D3D_OK);
    ASSERT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_4_SAMPLES), D3D_OK);
    ASSERT_EQ(D3DXCompatRenderToSurfaceAutoGenMips(rts, TRUE), D3D_OK);
    IDirect3DTexture8 *tex = make_target(32, 32, 0, D3DPOOL_MANAGED, 0);
    IDirect3DSurface8 *l0 = nullptr, *l1 = nullptr;
    tex->GetSurfaceLevel(0, &l0);
    tex->GetSurfaceLevel(1, &l1);
    draw_edge_scene(rts, l0);
    int intermediate = 0;
    for (DWORD p : read_all(l0)) intermediate += ((p >> 8) & 0xff) != 0 && ((p >> 8) & 0xff) != 255;
    EXPECT_GE(intermediate, 20) << "resolved through the temporary target";
    EXPECT_EQ(read_pixel(l1, 1, 1) & 0xffffffu, 0xffffffu) << "level 1 regenerated from the resolved level 0";
    EXPECT_EQ(read_pixel(l1, 15, 15) & 0xffffffu, 0u);
    l0->Release();
    l1->Release();
    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_EQ(rts->Release(), 0u);
}

class RenderToSurfaceMsaaDepth : public RenderToSurfaceMsaaTest, public ::testing::WithParamInterface<D3DFORMAT> {};

TEST_P(RenderToSurfaceMsaaDepth, NearerQuadWinsInsideTheMultisampledPass)
{
    // Mutation caught: no (or a non-multisampled) depth buffer in the
    // multisampled pass: the quad drawn last would win, or the FBO would be incomplete.
    const D3DFORMAT depth = GetParam();
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 32, 32, D3DFMT_X8R8G8B8, TRUE, depth, &rts), D3D_OK);
    ASSERT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_4_SAMPLES), D3D_OK);
    IDirect3DTexture8 *tex = make_target();
    IDirect3DSurface8 *dst = nullptr;
    tex->GetSurfaceLevel(0, &dst);
    auto quad = [&](float x0, float x1, float z, D3DCOLOR c) {
        const RhwVertex v[4] = {{x0, 0, z, 1, c}, {x1, 0, z, 1, c}, {x0, 32, z, 1, c}, {x1, 32, z, 1, c}};
        EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
    };
    ASSERT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);
    ASSERT_EQ(device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
    ASSERT_EQ(device_->SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE), D3D_OK);
    ASSERT_EQ(rts->BeginScene(dst, nullptr), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0), D3D_OK);
    // Left half: near red first, far green second. Right half: far first, near second.
    quad(0, 16, 0.25f, 0xffff0000);
    quad(0, 16, 0.75f, 0xff00ff00);
    quad(16, 32, 0.75f, 0xff00ff00);
    quad(16, 32, 0.25f, 0xffff0000);
    ASSERT_EQ(rts->EndScene(), D3D_OK);
    EXPECT_EQ(read_pixel(dst, 4, 16) & 0xffffffu, 0xff0000u) << "near drawn first stays";
    EXPECT_EQ(read_pixel(dst, 28, 16) & 0xffffffu, 0xff0000u) << "near drawn second wins";

    if (depth == D3DFMT_D24S8) {
        // The stencil is multisampled too: mark the left half, then draw only where it is 0.
        ASSERT_EQ(rts->BeginScene(dst, nullptr), D3D_OK);
        ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0xff000000, 1.0f, 0),
                  D3D_OK);
        device_->SetRenderState(D3DRS_STENCILENABLE, TRUE);
        device_->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_ALWAYS);
        device_->SetRenderState(D3DRS_STENCILREF, 1);
        device_->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_REPLACE);
        device_->SetRenderState(D3DRS_COLORWRITEENABLE, 0);
        quad(0, 16, 0.5f, 0xffffffff);
        device_->SetRenderState(D3DRS_COLORWRITEENABLE, 0xf);
        device_->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
        device_->SetRenderState(D3DRS_STENCILREF, 0);
        device_->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
        device_->SetRenderState(D3DRS_ZFUNC, D3DCMP_ALWAYS);
        quad(0, 32, 0.5f, 0xff0000ff);
        ASSERT_EQ(rts->EndScene(), D3D_OK);
        device_->SetRenderState(D3DRS_STENCILENABLE, FALSE);
        device_->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
        EXPECT_EQ(read_pixel(dst, 4, 16) & 0xffffffu, 0u) << "stencil 1: blocked";
        EXPECT_EQ(read_pixel(dst, 28, 16) & 0xffffffu, 0x0000ffu) << "stencil 0: drawn";
    }
    dst->Release();
    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_EQ(rts->Release(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Formats, RenderToSurfaceMsaaDepth,
                         ::testing::Values(D3DFMT_D16, D3DFMT_D24S8, D3DFMT_D24X8, D3DFMT_D32F_LOCKABLE),
                         [](const ::testing::TestParamInfo<D3DFORMAT> &i) {
                             switch (i.param) {
                             case D3DFMT_D16: return "D16";
                             case D3DFMT_D24S8: return "D24S8";
                             case D3DFMT_D24X8: return "D24X8";
                             default: return "D32F_LOCKABLE";
                             }
                         });

TEST_F(RenderToSurfaceMsaaTest, BindingsStateAndRefcountsAreRestored)
{
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 32, 32, D3DFMT_X8R8G8B8, TRUE, D3DFMT_D24S8, &rts), D3D_OK);
    IDirect3DTexture8 *tex = make_target();
    IDirect3DSurface8 *dst = nullptr;
    tex->GetSurfaceLevel(0, &dst);
    const D3DVIEWPORT8 app_vp = {4, 8, 20, 24, 0.25f, 0.75f};
    ASSERT_EQ(device_->SetViewport(&app_vp), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0, 1.0f, 0), D3D_OK);
    const GlBindings gl_before = gl_bindings(device_);
    IDirect3DSurface8 *rt_before = nullptr, *ds_before = nullptr;
    device_->GetRenderTarget(&rt_before);
    device_->GetDepthStencilSurface(&ds_before);
    const ULONG device_refs = refcount(device_), dst_refs = refcount(dst), rts_refs = refcount(rts);

    ASSERT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_4_SAMPLES), D3D_OK);
    EXPECT_EQ(refcount(device_), device_refs);
    EXPECT_EQ(refcount(rts), rts_refs);
    // A partial viewport: only it is resolved; the rest keeps the fill.
    fill(dst, 0xff0000ff);
    const D3DVIEWPORT8 scene_vp = {2, 2, 10, 12, 0.0f, 1.0f};
    ASSERT_EQ(rts->BeginScene(dst, &scene_vp), D3D_OK);
    EXPECT_EQ(refcount(dst), dst_refs + 1);
    const GlBindings gl_in = gl_bindings(device_);
    EXPECT_NE(gl_in.framebuffer, gl_before.framebuffer);
    EXPECT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_NONE), D3DERR_INVALIDCALL) << "inside the scene";
    EXPECT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_2_SAMPLES), D3DERR_INVALIDCALL);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff00ff00, 1.0f, 0), D3D_OK);
    ASSERT_EQ(rts->EndScene(), D3D_OK);

    const GlBindings gl_after = gl_bindings(device_);
    EXPECT_EQ(gl_after.framebuffer, gl_before.framebuffer);
    EXPECT_EQ(std::memcmp(gl_after.viewport, gl_before.viewport, sizeof gl_before.viewport), 0);
    EXPECT_EQ(gl_after.depth_range[0], gl_before.depth_range[0]);
    EXPECT_EQ(gl_after.depth_range[1], gl_before.depth_range[1]);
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
    EXPECT_EQ(refcount(device_), device_refs);
    EXPECT_EQ(refcount(dst), dst_refs);
    EXPECT_EQ(refcount(rts), rts_refs);
    rt_before->Release();
    ds_before->Release();
    // Mutation caught: resolving the whole surface (the outside would turn black/green).
    EXPECT_EQ(read_pixel(dst, 5, 5) & 0xffffffu, 0x00ff00u);
    EXPECT_EQ(read_pixel(dst, 0, 0) & 0xffffffu, 0x0000ffu) << "outside the scene viewport: untouched";
    EXPECT_EQ(read_pixel(dst, 20, 20) & 0xffffffu, 0x0000ffu);

    // The device keeps drawing correctly into its own back buffer afterwards,
    // with its write masks re-sent (the resolve forced them).
    ASSERT_EQ(device_->SetRenderState(D3DRS_COLORWRITEENABLE, D3DCOLORWRITEENABLE_RED), D3D_OK);
    ASSERT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);
    ASSERT_EQ(device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
    ASSERT_EQ(rts->BeginScene(dst, nullptr), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK);
    const RhwVertex v[4] = {{0, 0, 0.5f, 1, 0xffffffff}, {32, 0, 0.5f, 1, 0xffffffff},
                            {0, 32, 0.5f, 1, 0xffffffff}, {32, 32, 0.5f, 1, 0xffffffff}};
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
    ASSERT_EQ(rts->EndScene(), D3D_OK);
    EXPECT_EQ(read_pixel(dst, 16, 16) & 0xffffffu, 0xff0000u) << "COLORWRITEENABLE red only inside the MSAA pass";
    ASSERT_EQ(device_->BeginScene(), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
    ASSERT_EQ(device_->EndScene(), D3D_OK);
    IDirect3DSurface8 *bb = nullptr;
    device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb);
    EXPECT_EQ(read_pixel(bb, 8, 12) & 0xffffffu, 0xff0000u) << "back buffer: drawn, red only";
    bb->Release();
    device_->SetRenderState(D3DRS_COLORWRITEENABLE, 0xf);

    // OnLostDevice frees the buffers and keeps the setting; the next scene makes them again.
    EXPECT_EQ(rts->OnLostDevice(), D3D_OK);
    EXPECT_EQ(rts->OnResetDevice(), D3D_OK);
    fill(dst, 0xff0000ff);
    draw_edge_scene(rts, dst);
    int intermediate = 0;
    for (DWORD p : read_all(dst)) intermediate += ((p >> 8) & 0xff) != 0 && ((p >> 8) & 0xff) != 255;
    EXPECT_GE(intermediate, 20) << "still multisampled after OnLostDevice/OnResetDevice";

    dst->Release();
    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_EQ(rts->Release(), 0u);
}

TEST_F(RenderToSurfaceMsaaTest, ErrorCodesAndTheCountsGlOffers)
{
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 16, 16, D3DFMT_X8R8G8B8, TRUE, D3DFMT_D24S8, &rts), D3D_OK);
    EXPECT_EQ(D3DXCompatRenderToSurfaceMultiSample(nullptr, D3DMULTISAMPLE_4_SAMPLES), D3DERR_INVALIDCALL);
    d3dx_compat::clear_reported_messages();
    EXPECT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, static_cast<D3DMULTISAMPLE_TYPE>(1)), D3DERR_INVALIDCALL);
    EXPECT_TRUE(reported("MultiSampleType 1 is not a D3DMULTISAMPLE_TYPE"));
    EXPECT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, static_cast<D3DMULTISAMPLE_TYPE>(17)), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, static_cast<D3DMULTISAMPLE_TYPE>(0x7fffffff)),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_NONE), D3D_OK) << "off when off: fine";

    // Every count 2..16: D3D_OK exactly where GL lists it for both formats.
    const GLint max = gl_max_samples(device_);
    const std::vector<GLint> color = gl_sample_counts(device_, GL_RGB8), ds = gl_sample_counts(device_, GL_DEPTH24_STENCIL8);
    std::string ok;
    int refused = 0; // the first count GL does not offer
    for (int n = 2; n <= 16; ++n) {
        const bool expect = n <= max && listed(color, n) && listed(ds, n);
        if (!expect && !refused) refused = n;
        d3dx_compat::clear_reported_messages();
        const HRESULT hr = D3DXCompatRenderToSurfaceMultiSample(rts, static_cast<D3DMULTISAMPLE_TYPE>(n));
        EXPECT_EQ(hr, expect ? D3D_OK : D3DERR_NOTAVAILABLE) << n << " samples";
        if (FAILED(hr)) {
            EXPECT_TRUE(reported(std::to_string(n) + " samples")) << "the message names the count " << n;
        } else {
            ok += " " + std::to_string(n);
        }
    }
    std::printf("GL_MAX_SAMPLES %d; counts accepted:%s\n", max, ok.c_str());
    EXPECT_TRUE(listed(color, 4) && max >= 4) << "GL 4.5 core requires 4 samples for RGB8";
    // A refused count leaves the setting as it was (4 samples); a scene still works.
    ASSERT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_4_SAMPLES), D3D_OK);
    if (refused) {
        EXPECT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, static_cast<D3DMULTISAMPLE_TYPE>(refused)),
                  D3DERR_NOTAVAILABLE);
    }
    EXPECT_EQ(static_cast<d3dx_compat::RenderToSurface *>(rts)->multisample(), D3DMULTISAMPLE_4_SAMPLES);
    IDirect3DTexture8 *tex = make_target(16, 16);
    IDirect3DSurface8 *dst = nullptr;
    tex->GetSurfaceLevel(0, &dst);
    ASSERT_EQ(rts->BeginScene(dst, nullptr), D3D_OK);
    EXPECT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_NONE), D3DERR_INVALIDCALL)
        << "between BeginScene and EndScene";
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff112233, 1.0f, 0), D3D_OK);
    ASSERT_EQ(rts->EndScene(), D3D_OK);
    EXPECT_EQ(read_pixel(dst, 3, 3) & 0xffffffu, 0x112233u);

    // A description that cannot be multisampled.
    ID3DXRenderToSurface *bad = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 16, 16, D3DFMT_UNKNOWN, FALSE, D3DFMT_UNKNOWN, &bad), D3D_OK);
    EXPECT_EQ(D3DXCompatRenderToSurfaceMultiSample(bad, D3DMULTISAMPLE_4_SAMPLES), D3DERR_INVALIDCALL);
    EXPECT_EQ(bad->Release(), 0u);
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 16, 16, D3DFMT_X8R8G8B8, TRUE, D3DFMT_X8R8G8B8, &bad), D3D_OK);
    EXPECT_EQ(D3DXCompatRenderToSurfaceMultiSample(bad, D3DMULTISAMPLE_4_SAMPLES), D3DERR_INVALIDCALL);
    EXPECT_EQ(bad->Release(), 0u);

    // The swap chain and render targets stay honest: still no multisampling there.
    ASSERT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_4_SAMPLES), D3D_OK);
    EXPECT_EQ(d3d_->CheckDeviceMultiSampleType(0, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, TRUE, D3DMULTISAMPLE_4_SAMPLES),
              D3DERR_NOTAVAILABLE);
    IDirect3DSurface8 *ms = nullptr;
    EXPECT_EQ(device_->CreateRenderTarget(16, 16, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_4_SAMPLES, FALSE, &ms),
              D3DERR_NOTAVAILABLE);
    EXPECT_EQ(device_->CreateDepthStencilSurface(16, 16, D3DFMT_D24S8, D3DMULTISAMPLE_4_SAMPLES, &ms),
              D3DERR_NOTAVAILABLE);
    dst->Release();
    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_EQ(rts->Release(), 0u);
}

TEST_F(RenderToSurfaceMsaaTest, ThousandOnOffCyclesLeaveGlObjectsFlat)
{
    // Mutation caught: renderbuffers or the resolve FBO not freed when turned
    // off / re-allocated (the live count grows by 2-3 per cycle).
    using d3dx_compat::live_gl_objects;
    using d3dx_compat::live_gl_objects_total;
    using d3dx_compat::GlObjectKind;
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 16, 16, D3DFMT_X8R8G8B8, TRUE, D3DFMT_D16, &rts), D3D_OK);
    IDirect3DTexture8 *tex = make_target(16, 16);
    IDirect3DSurface8 *dst = nullptr;
    tex->GetSurfaceLevel(0, &dst);
    auto one = [&](int i) {
        ASSERT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_4_SAMPLES), D3D_OK);
        ASSERT_EQ(rts->BeginScene(dst, nullptr), D3D_OK);
        ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000 | i, 1.0f, 0), D3D_OK);
        ASSERT_EQ(rts->EndScene(), D3D_OK);
        if (i % 5 == 0) {
            ASSERT_EQ(rts->OnLostDevice(), D3D_OK);
        }
        ASSERT_EQ(D3DXCompatRenderToSurfaceMultiSample(rts, D3DMULTISAMPLE_NONE), D3D_OK);
        ASSERT_EQ(rts->BeginScene(dst, nullptr), D3D_OK);
        ASSERT_EQ(rts->EndScene(), D3D_OK);
    };
    for (int i = 0; i < 20; ++i) one(i);
    const long objects = live_gl_objects_total();
    const long renderbuffers = live_gl_objects(GlObjectKind::renderbuffer);
    const long framebuffers = live_gl_objects(GlObjectKind::framebuffer);
    for (int i = 0; i < 1000; ++i) one(i);
    std::printf("live GL objects after 1,000 MSAA on/off cycles: %ld (before %ld; renderbuffers %ld, framebuffers %ld)\n",
                live_gl_objects_total(), objects, live_gl_objects(GlObjectKind::renderbuffer),
                live_gl_objects(GlObjectKind::framebuffer));
    EXPECT_EQ(live_gl_objects_total(), objects);
    EXPECT_EQ(live_gl_objects(GlObjectKind::renderbuffer), renderbuffers);
    EXPECT_EQ(live_gl_objects(GlObjectKind::framebuffer), framebuffers);
    EXPECT_EQ(read_pixel(dst, 1, 1) & 0xffffffu, 0x0003e7u) << "the last multisampled clear (i = 999) was resolved";
    dst->Release();
    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_EQ(rts->Release(), 0u);
}
