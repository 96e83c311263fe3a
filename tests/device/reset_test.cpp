// IDirect3DDevice8::Reset: a new back buffer / auto depth-stencil at
// the new size, every state back to CreateDevice's defaults, refusals while
// D3DPOOL_DEFAULT resources or implicit-surface references are alive, bad
// parameters refused exactly as CreateDevice refuses them with nothing
// changed, and ID3DXRenderToSurface OnLostDevice -> Reset -> OnResetDevice
// cycles that keep rendering with GL object counts flat.
#include "test_device.h"

#include <cstring>
#include <string>
#include <vector>

#include <d3dx8.h>

#include "backend/gl_backend.h"
#include "device/diagnostics.h"

using d3dx_compat_test::DeviceTest;
using d3dx_compat_test::default_present_parameters;
using d3dx_compat_test::refcount;

namespace {

struct RhwVertex {
    float x, y, z, rhw;
    DWORD color;
};
struct TexVertex {
    float x, y, z, rhw;
    DWORD color;
    float u, v;
};
const DWORD kFvfRhw = D3DFVF_XYZRHW | D3DFVF_DIFFUSE;

bool reported(const std::string &needle)
{
    for (const std::string &m : d3dx_compat::reported_messages())
        if (m.find(needle) != std::string::npos) return true;
    return false;
}

bool is_identity(const D3DMATRIX &m)
{
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            if (m.m[r][c] != (r == c ? 1.0f : 0.0f)) return false;
    return true;
}

} // namespace

class ResetTest : public DeviceTest {
protected:
    D3DSURFACE_DESC back_buffer_desc()
    {
        D3DSURFACE_DESC d = {};
        IDirect3DSurface8 *bb = nullptr;
        EXPECT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
        if (bb) {
            bb->GetDesc(&d);
            bb->Release();
        }
        return d;
    }
    // A full-target XYZRHW quad of one colour (depth test as the states say).
    void draw_quad(float w, float h, DWORD color)
    {
        const RhwVertex v[4] = {{0, 0, 0.5f, 1, color}, {w, 0, 0.5f, 1, color}, {0, h, 0.5f, 1, color},
                                {w, h, 0.5f, 1, color}};
        ASSERT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);
        ASSERT_EQ(device_->BeginScene(), D3D_OK);
        EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
        ASSERT_EQ(device_->EndScene(), D3D_OK);
    }
};

TEST_F(ResetTest, NewBackBufferSizeIsClearedDrawnAndReadBack)
{
    // Catches: Reset keeping the old 64x64 back buffer (GetDesc, the pixel at
    // x = 90 would be outside it), the viewport not following the new size
    // (Clear/draw would stop at 64), no new auto depth-stencil, no write-back.
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff112233, 1.0f, 0), D3D_OK);
    D3DPRESENT_PARAMETERS pp = default_present_parameters(96, 40);
    pp.BackBufferCount = 0;
    pp.BackBufferFormat = D3DFMT_UNKNOWN;
    ASSERT_EQ(device_->Reset(&pp), D3D_OK);
    EXPECT_EQ(pp.BackBufferCount, 1u) << "written back as CreateDevice does";
    EXPECT_EQ(pp.BackBufferFormat, D3DFMT_X8R8G8B8);
    EXPECT_EQ(device_->TestCooperativeLevel(), D3D_OK) << "an offscreen device is never lost";

    const D3DSURFACE_DESC d = back_buffer_desc();
    EXPECT_EQ(d.Width, 96u);
    EXPECT_EQ(d.Height, 40u);
    EXPECT_EQ(d.Format, D3DFMT_X8R8G8B8);
    IDirect3DSurface8 *ds = nullptr;
    ASSERT_EQ(device_->GetDepthStencilSurface(&ds), D3D_OK);
    D3DSURFACE_DESC dd;
    ds->GetDesc(&dd);
    EXPECT_EQ(dd.Width, 96u);
    EXPECT_EQ(dd.Height, 40u);
    ds->Release();
    D3DVIEWPORT8 vp;
    ASSERT_EQ(device_->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(vp.X, 0u);
    EXPECT_EQ(vp.Y, 0u);
    EXPECT_EQ(vp.Width, 96u);
    EXPECT_EQ(vp.Height, 40u);
    EXPECT_EQ(vp.MinZ, 0.0f);
    EXPECT_EQ(vp.MaxZ, 1.0f);

    EXPECT_EQ(read_back_buffer(90, 35) & 0xffffffu, 0u) << "the new back buffer starts black";
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(read_back_buffer(95, 39) & 0xffffffu, 0xff0000u) << "Clear covers the new size";
    // A triangle over the right half only: drawn through the new viewport.
    const RhwVertex v[3] = {{48, 0, 0.5f, 1, 0xff00ff00}, {96, 0, 0.5f, 1, 0xff00ff00}, {96, 40, 0.5f, 1, 0xff00ff00}};
    ASSERT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);
    ASSERT_EQ(device_->BeginScene(), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, v, sizeof v[0]), D3D_OK);
    ASSERT_EQ(device_->EndScene(), D3D_OK);
    EXPECT_EQ(read_back_buffer(94, 2) & 0xffffffu, 0x00ff00u);
    EXPECT_EQ(read_back_buffer(50, 38) & 0xffffffu, 0xff0000u) << "below the diagonal: still the clear colour";
    // Present and GetFrontBuffer follow the new size too.
    ASSERT_EQ(device_->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    IDirect3DSurface8 *front = nullptr;
    ASSERT_EQ(device_->CreateImageSurface(96, 40, D3DFMT_A8R8G8B8, &front), D3D_OK);
    ASSERT_EQ(device_->GetFrontBuffer(front), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(front->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(reinterpret_cast<const DWORD *>(static_cast<const BYTE *>(lr.pBits) + 2 * lr.Pitch)[94] & 0xffffffu,
              0x00ff00u);
    front->UnlockRect();
    front->Release();

    // Back to a depth-less 16x16: ZENABLE's default follows the new parameters.
    pp = default_present_parameters(16, 16, false);
    ASSERT_EQ(device_->Reset(&pp), D3D_OK);
    EXPECT_EQ(back_buffer_desc().Width, 16u);
    EXPECT_EQ(device_->GetDepthStencilSurface(&ds), D3DERR_NOTFOUND);
    DWORD z = 1;
    ASSERT_EQ(device_->GetRenderState(D3DRS_ZENABLE, &z), D3D_OK);
    EXPECT_EQ(z, static_cast<DWORD>(D3DZB_FALSE));
}

TEST_F(ResetTest, StatesReturnToTheCreationDefaults)
{
    // Catches: Reset leaving any of these as the application set them (render
    // state, stage state, transforms, light, material, clip plane, viewport,
    // FVF, texture / stream / index bindings).
    IDirect3DTexture8 *tex = nullptr;
    ASSERT_EQ(device_->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &tex), D3D_OK);
    IDirect3DVertexBuffer8 *vb = nullptr;
    ASSERT_EQ(device_->CreateVertexBuffer(64, 0, kFvfRhw, D3DPOOL_MANAGED, &vb), D3D_OK);
    IDirect3DIndexBuffer8 *ib = nullptr;
    ASSERT_EQ(device_->CreateIndexBuffer(12, 0, D3DFMT_INDEX16, D3DPOOL_SYSTEMMEM, &ib), D3D_OK);
    const ULONG tex_refs = refcount(tex);

    D3DMATRIX scale = {};
    scale._11 = 2.0f;
    scale._22 = 3.0f;
    scale._33 = 4.0f;
    scale._44 = 1.0f;
    ASSERT_EQ(device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
    ASSERT_EQ(device_->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
    ASSERT_EQ(device_->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG2), D3D_OK);
    ASSERT_EQ(device_->SetTransform(D3DTS_WORLD, &scale), D3D_OK);
    ASSERT_EQ(device_->SetTransform(D3DTS_VIEW, &scale), D3D_OK);
    ASSERT_EQ(device_->SetTransform(D3DTS_PROJECTION, &scale), D3D_OK);
    ASSERT_EQ(device_->SetTexture(0, tex), D3D_OK);
    ASSERT_EQ(device_->SetStreamSource(0, vb, sizeof(RhwVertex)), D3D_OK);
    ASSERT_EQ(device_->SetIndices(ib, 3), D3D_OK);
    ASSERT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);
    D3DLIGHT8 light = {};
    light.Type = D3DLIGHT_DIRECTIONAL;
    light.Diffuse.r = 1.0f;
    light.Direction.z = 1.0f;
    ASSERT_EQ(device_->SetLight(0, &light), D3D_OK);
    ASSERT_EQ(device_->LightEnable(0, TRUE), D3D_OK);
    D3DMATERIAL8 mat = {};
    mat.Diffuse.g = 0.5f;
    ASSERT_EQ(device_->SetMaterial(&mat), D3D_OK);
    const float plane[4] = {1, 2, 3, 4};
    ASSERT_EQ(device_->SetClipPlane(0, plane), D3D_OK);
    const D3DVIEWPORT8 small = {4, 4, 8, 8, 0.25f, 0.5f};
    ASSERT_EQ(device_->SetViewport(&small), D3D_OK);

    D3DPRESENT_PARAMETERS pp = default_present_parameters(64, 64);
    ASSERT_EQ(device_->Reset(&pp), D3D_OK);

    DWORD v = 0;
    device_->GetRenderState(D3DRS_CULLMODE, &v);
    EXPECT_EQ(v, static_cast<DWORD>(D3DCULL_CCW));
    device_->GetRenderState(D3DRS_LIGHTING, &v);
    EXPECT_EQ(v, static_cast<DWORD>(TRUE));
    device_->GetTextureStageState(0, D3DTSS_COLOROP, &v);
    EXPECT_EQ(v, static_cast<DWORD>(D3DTOP_MODULATE));
    for (D3DTRANSFORMSTATETYPE t : {D3DTS_WORLD, D3DTS_VIEW, D3DTS_PROJECTION}) {
        D3DMATRIX m;
        ASSERT_EQ(device_->GetTransform(t, &m), D3D_OK);
        EXPECT_TRUE(is_identity(m)) << "transform " << t;
    }
    IDirect3DBaseTexture8 *bound = reinterpret_cast<IDirect3DBaseTexture8 *>(0x1);
    ASSERT_EQ(device_->GetTexture(0, &bound), D3D_OK);
    EXPECT_EQ(bound, nullptr);
    EXPECT_EQ(refcount(tex), tex_refs) << "the binding's internal reference is gone, the app's stays";
    IDirect3DVertexBuffer8 *bound_vb = reinterpret_cast<IDirect3DVertexBuffer8 *>(0x1);
    UINT stride = 99;
    ASSERT_EQ(device_->GetStreamSource(0, &bound_vb, &stride), D3D_OK);
    EXPECT_EQ(bound_vb, nullptr);
    EXPECT_EQ(stride, 0u);
    IDirect3DIndexBuffer8 *bound_ib = reinterpret_cast<IDirect3DIndexBuffer8 *>(0x1);
    UINT base = 99;
    ASSERT_EQ(device_->GetIndices(&bound_ib, &base), D3D_OK);
    EXPECT_EQ(bound_ib, nullptr);
    EXPECT_EQ(base, 0u);
    DWORD fvf = 1;
    ASSERT_EQ(device_->GetVertexShader(&fvf), D3D_OK);
    EXPECT_EQ(fvf, 0u);
    BOOL enabled = TRUE;
    EXPECT_EQ(device_->GetLightEnable(0, &enabled), D3DERR_INVALIDCALL) << "no light 0 after Reset";
    D3DMATERIAL8 m2;
    ASSERT_EQ(device_->GetMaterial(&m2), D3D_OK);
    EXPECT_EQ(m2.Diffuse.g, 0.0f);
    float p2[4] = {9, 9, 9, 9};
    ASSERT_EQ(device_->GetClipPlane(0, p2), D3D_OK);
    EXPECT_EQ(p2[0], 0.0f);
    EXPECT_EQ(p2[3], 0.0f);
    D3DVIEWPORT8 vp;
    ASSERT_EQ(device_->GetViewport(&vp), D3D_OK);
    EXPECT_EQ(vp.X, 0u);
    EXPECT_EQ(vp.Width, 64u);
    EXPECT_EQ(vp.MaxZ, 1.0f);

    // Managed resources keep working: the texture, filled after Reset, is drawn.
    D3DLOCKED_RECT lr;
    ASSERT_EQ(tex->LockRect(0, &lr, nullptr, 0), D3D_OK);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + y * lr.Pitch)[x] = 0xff0000ffu;
    ASSERT_EQ(tex->UnlockRect(0), D3D_OK);
    ASSERT_EQ(device_->SetTexture(0, tex), D3D_OK);
    ASSERT_EQ(device_->SetVertexShader(kFvfRhw | D3DFVF_TEX1), D3D_OK);
    const TexVertex q[4] = {{0, 0, 0.5f, 1, 0xffffffff, 0, 0}, {64, 0, 0.5f, 1, 0xffffffff, 1, 0},
                            {0, 64, 0.5f, 1, 0xffffffff, 0, 1}, {64, 64, 0.5f, 1, 0xffffffff, 1, 1}};
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0), D3D_OK);
    ASSERT_EQ(device_->BeginScene(), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, q, sizeof q[0]), D3D_OK);
    ASSERT_EQ(device_->EndScene(), D3D_OK);
    EXPECT_EQ(read_back_buffer(32, 32) & 0xffffffu, 0x0000ffu) << "MODULATE(texture, white) after Reset";
    ASSERT_EQ(device_->SetTexture(0, nullptr), D3D_OK);

    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_EQ(vb->Release(), 0u);
    EXPECT_EQ(ib->Release(), 0u);
}

TEST_F(ResetTest, RefusedWhileDefaultPoolResourcesAreAliveAndSucceedsOnceReleased)
{
    // Catches: Reset not tracking one of the D3DPOOL_DEFAULT kinds (it would
    // succeed with the resource alive), tracking managed/system-memory ones
    // (it would refuse them), or changing the device before refusing.
    D3DPRESENT_PARAMETERS pp = default_present_parameters(32, 32);
    IDirect3DSurface8 *rt = nullptr, *ds = nullptr;
    IDirect3DTexture8 *tex = nullptr;
    IDirect3DVertexBuffer8 *vb = nullptr;
    IDirect3DIndexBuffer8 *ib = nullptr;
    ASSERT_EQ(device_->CreateRenderTarget(8, 8, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, &rt), D3D_OK);
    ASSERT_EQ(device_->CreateDepthStencilSurface(8, 8, D3DFMT_D16, D3DMULTISAMPLE_NONE, &ds), D3D_OK);
    ASSERT_EQ(device_->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &tex), D3D_OK);
    ASSERT_EQ(device_->CreateVertexBuffer(64, 0, 0, D3DPOOL_DEFAULT, &vb), D3D_OK);
    ASSERT_EQ(device_->CreateIndexBuffer(64, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &ib), D3D_OK);
    IUnknown *alive[] = {rt, ds, tex, vb, ib};
    ASSERT_EQ(device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
    for (IUnknown *&r : alive) {
        d3dx_compat::clear_reported_messages();
        EXPECT_EQ(device_->Reset(&pp), D3DERR_INVALIDCALL) << "with resource " << (&r - alive) << " alive";
        EXPECT_TRUE(reported("IDirect3DDevice8::Reset")) << "a one-line message";
        EXPECT_EQ(back_buffer_desc().Width, 64u) << "nothing changed";
        DWORD cull = 0;
        device_->GetRenderState(D3DRS_CULLMODE, &cull);
        EXPECT_EQ(cull, static_cast<DWORD>(D3DCULL_NONE)) << "nothing changed";
        EXPECT_EQ(r->Release(), 0u);
    }
    // Managed and system-memory resources do not block Reset.
    IDirect3DTexture8 *managed = nullptr, *sysmem = nullptr;
    IDirect3DSurface8 *image = nullptr;
    ASSERT_EQ(device_->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &managed), D3D_OK);
    ASSERT_EQ(device_->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &sysmem), D3D_OK);
    ASSERT_EQ(device_->CreateImageSurface(8, 8, D3DFMT_A8R8G8B8, &image), D3D_OK);
    EXPECT_EQ(device_->Reset(&pp), D3D_OK);
    EXPECT_EQ(back_buffer_desc().Width, 32u);
    EXPECT_EQ(managed->Release(), 0u);
    EXPECT_EQ(sysmem->Release(), 0u);
    EXPECT_EQ(image->Release(), 0u);
}

TEST_F(ResetTest, RefusedWhileTheAppHoldsTheImplicitSurfaces)
{
    // Catches: Reset destroying a back buffer / auto depth-stencil the
    // application still points at (a use-after-free under ASan), whichever
    // getter handed it out.
    D3DPRESENT_PARAMETERS pp = default_present_parameters(32, 32);
    IDirect3DSurface8 *s = nullptr;
    ASSERT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &s), D3D_OK);
    EXPECT_EQ(device_->Reset(&pp), D3DERR_INVALIDCALL);
    EXPECT_EQ(s->Release(), 0u);
    ASSERT_EQ(device_->GetRenderTarget(&s), D3D_OK);
    EXPECT_EQ(device_->Reset(&pp), D3DERR_INVALIDCALL);
    EXPECT_EQ(s->Release(), 0u);
    ASSERT_EQ(device_->GetDepthStencilSurface(&s), D3D_OK);
    EXPECT_EQ(device_->Reset(&pp), D3DERR_INVALIDCALL);
    EXPECT_EQ(s->Release(), 0u);
    EXPECT_EQ(back_buffer_desc().Width, 64u);
    EXPECT_EQ(device_->Reset(&pp), D3D_OK);
    EXPECT_EQ(back_buffer_desc().Width, 32u);
}

TEST_F(ResetTest, BoundButReleasedRenderTargetIsDroppedWithoutLeaking)
{
    // Catches: Reset forgetting the binding reference on an app render target
    // the app already released (its GL texture would leak), or counting a
    // binding as an application reference (Reset would refuse).
    const long before = d3dx_compat::live_gl_objects_total();
    IDirect3DSurface8 *rt = nullptr;
    ASSERT_EQ(device_->CreateRenderTarget(8, 8, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, &rt), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(rt, nullptr), D3D_OK);
    IDirect3DTexture8 *tex = nullptr;
    ASSERT_EQ(device_->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &tex), D3D_OK);
    ASSERT_EQ(device_->SetTexture(1, tex), D3D_OK);
    EXPECT_EQ(rt->Release(), 0u);
    EXPECT_EQ(tex->Release(), 0u);
    EXPECT_GT(d3dx_compat::live_gl_objects_total(), before);
    D3DPRESENT_PARAMETERS pp = default_present_parameters(64, 64);
    ASSERT_EQ(device_->Reset(&pp), D3D_OK);
    EXPECT_EQ(d3dx_compat::live_gl_objects_total(), before);
    EXPECT_EQ(back_buffer_desc().Width, 64u);
    IDirect3DSurface8 *cur = nullptr;
    ASSERT_EQ(device_->GetRenderTarget(&cur), D3D_OK);
    D3DSURFACE_DESC d;
    cur->GetDesc(&d);
    EXPECT_EQ(d.Width, 64u) << "the render target is the new back buffer again";
    cur->Release();
}

TEST_F(ResetTest, BadParametersAreRefusedLikeCreateDeviceWithNothingChanged)
{
    // Catches: Reset accepting parameters CreateDevice refuses, returning a
    // different code than CreateDevice for them, or touching the device
    // (back buffer contents, size, states) before refusing.
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0), D3D_OK);
    ASSERT_EQ(device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_CW), D3D_OK);
    const D3DVIEWPORT8 small = {1, 2, 30, 20, 0.0f, 1.0f};
    ASSERT_EQ(device_->SetViewport(&small), D3D_OK);
    D3DCAPS8 caps;
    ASSERT_EQ(device_->GetDeviceCaps(&caps), D3D_OK);

    std::vector<D3DPRESENT_PARAMETERS> bad;
    auto add = [&](void (*mutate)(D3DPRESENT_PARAMETERS &, UINT), UINT arg) {
        D3DPRESENT_PARAMETERS p = default_present_parameters(32, 32);
        mutate(p, arg);
        bad.push_back(p);
    };
    add([](D3DPRESENT_PARAMETERS &p, UINT) { p.BackBufferWidth = 0; }, 0);
    add([](D3DPRESENT_PARAMETERS &p, UINT) { p.BackBufferHeight = 0; }, 0);
    add([](D3DPRESENT_PARAMETERS &p, UINT) { p.BackBufferFormat = D3DFMT_R5G6B5; }, 0);
    add([](D3DPRESENT_PARAMETERS &p, UINT) { p.BackBufferCount = 4; }, 0);
    add([](D3DPRESENT_PARAMETERS &p, UINT) { p.BackBufferCount = 2; }, 0);
    add([](D3DPRESENT_PARAMETERS &p, UINT) { p.MultiSampleType = D3DMULTISAMPLE_4_SAMPLES; }, 0);
    add([](D3DPRESENT_PARAMETERS &p, UINT) { p.SwapEffect = static_cast<D3DSWAPEFFECT>(0); }, 0);
    add([](D3DPRESENT_PARAMETERS &p, UINT) { p.SwapEffect = static_cast<D3DSWAPEFFECT>(99); }, 0);
    add([](D3DPRESENT_PARAMETERS &p, UINT) { p.AutoDepthStencilFormat = D3DFMT_A8R8G8B8; }, 0);
    add([](D3DPRESENT_PARAMETERS &p, UINT max) { p.BackBufferWidth = max + 1; }, caps.MaxTextureWidth);

    for (size_t i = 0; i < bad.size(); ++i) {
        D3DPRESENT_PARAMETERS for_create = bad[i], for_reset = bad[i];
        IDirect3DDevice8 *other = nullptr;
        const HRESULT create_hr = d3d_->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr,
                                                     D3DCREATE_SOFTWARE_VERTEXPROCESSING, &for_create, &other);
        ASSERT_TRUE(FAILED(create_hr)) << "case " << i;
        EXPECT_EQ(device_->Reset(&for_reset), create_hr) << "case " << i << ": the same code as CreateDevice";
        EXPECT_EQ(std::memcmp(&for_reset, &bad[i], sizeof for_reset), 0) << "case " << i << ": not written back";
    }
    EXPECT_EQ(device_->Reset(nullptr), D3DERR_INVALIDCALL);

    EXPECT_EQ(back_buffer_desc().Width, 64u);
    EXPECT_EQ(read_back_buffer(50, 50) & 0xffffffu, 0x0000ffu) << "the back buffer's contents survive";
    DWORD cull = 0;
    device_->GetRenderState(D3DRS_CULLMODE, &cull);
    EXPECT_EQ(cull, static_cast<DWORD>(D3DCULL_CW));
    D3DVIEWPORT8 vp;
    device_->GetViewport(&vp);
    EXPECT_EQ(std::memcmp(&vp, &small, sizeof vp), 0);
}

TEST_F(ResetTest, RenderToSurfaceSurvivesAHundredLostResetCycles)
{
    // Catches: OnLostDevice/Reset/OnResetDevice losing the RTS's framebuffer
    // or depth buffer (wrong or no pixel), the device state after Reset not
    // letting the RTS bind (BeginScene fails), and a GL object leaked per
    // cycle (the count after cycle 100 would exceed the one after cycle 1).
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 16, 16, D3DFMT_X8R8G8B8, TRUE, D3DFMT_D16, &rts), D3D_OK);
    // A managed destination (not a render target: the RTS renders into a
    // temporary target and copies) survives every Reset.
    IDirect3DTexture8 *managed = nullptr;
    ASSERT_EQ(device_->CreateTexture(16, 16, 1, 0, D3DFMT_X8R8G8B8, D3DPOOL_MANAGED, &managed), D3D_OK);
    IDirect3DSurface8 *managed_level = nullptr;
    managed->GetSurfaceLevel(0, &managed_level);
    long objects_after_first = -1;
    for (int cycle = 0; cycle < 100; ++cycle) {
        SCOPED_TRACE("cycle " + std::to_string(cycle));
        // A default-pool render-target texture, created after each Reset.
        IDirect3DTexture8 *target = nullptr;
        ASSERT_EQ(device_->CreateTexture(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &target),
                  D3D_OK);
        IDirect3DSurface8 *level = nullptr;
        target->GetSurfaceLevel(0, &level);
        const DWORD color = 0xff000000u | static_cast<DWORD>((cycle * 37) & 0xff) << 16 |
                            static_cast<DWORD>((cycle * 11 + 5) & 0xff) << 8 | static_cast<DWORD>(255 - cycle);
        // Depth: a far quad must lose against a near one drawn first.
        ASSERT_EQ(rts->BeginScene(level, nullptr), D3D_OK);
        ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0), D3D_OK);
        ASSERT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);
        const RhwVertex near_quad[4] = {{0, 0, 0.2f, 1, color}, {16, 0, 0.2f, 1, color}, {0, 16, 0.2f, 1, color},
                                        {16, 16, 0.2f, 1, color}};
        const RhwVertex far_quad[4] = {{0, 0, 0.8f, 1, 0xffffffff}, {16, 0, 0.8f, 1, 0xffffffff},
                                       {0, 16, 0.8f, 1, 0xffffffff}, {16, 16, 0.8f, 1, 0xffffffff}};
        EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, near_quad, sizeof near_quad[0]), D3D_OK);
        EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, far_quad, sizeof far_quad[0]), D3D_OK);
        ASSERT_EQ(rts->EndScene(), D3D_OK);
        EXPECT_EQ(read_pixel(level, 7, 9) & 0xffffffu, color & 0xffffffu);

        ASSERT_EQ(rts->BeginScene(managed_level, nullptr), D3D_OK);
        ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, color ^ 0x00ffffffu, 1.0f, 0), D3D_OK);
        ASSERT_EQ(rts->EndScene(), D3D_OK);
        D3DLOCKED_RECT lr;
        ASSERT_EQ(managed_level->LockRect(&lr, nullptr, D3DLOCK_READONLY), D3D_OK);
        EXPECT_EQ(static_cast<const DWORD *>(lr.pBits)[5] & 0xffffffu, (color ^ 0x00ffffffu) & 0xffffffu);
        managed_level->UnlockRect();

        level->Release();
        EXPECT_EQ(target->Release(), 0u);
        ASSERT_EQ(rts->OnLostDevice(), D3D_OK);
        D3DPRESENT_PARAMETERS pp = default_present_parameters(cycle % 2 ? 64 : 48, cycle % 3 ? 64 : 32);
        ASSERT_EQ(device_->Reset(&pp), D3D_OK);
        ASSERT_EQ(device_->TestCooperativeLevel(), D3D_OK);
        ASSERT_EQ(rts->OnResetDevice(), D3D_OK);
        if (cycle == 0) objects_after_first = d3dx_compat::live_gl_objects_total();
    }
    EXPECT_EQ(d3dx_compat::live_gl_objects_total(), objects_after_first) << "GL objects flat over 100 cycles";
    // An open RTS scene holds default-pool objects and the back buffer: Reset refuses.
    IDirect3DTexture8 *target = nullptr;
    ASSERT_EQ(device_->CreateTexture(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &target),
              D3D_OK);
    IDirect3DSurface8 *level = nullptr;
    target->GetSurfaceLevel(0, &level);
    level->Release();
    ASSERT_EQ(rts->BeginScene(managed_level, nullptr), D3D_OK);
    D3DPRESENT_PARAMETERS pp = default_present_parameters();
    EXPECT_EQ(device_->Reset(&pp), D3DERR_INVALIDCALL);
    ASSERT_EQ(rts->EndScene(), D3D_OK);
    EXPECT_EQ(target->Release(), 0u);

    managed_level->Release();
    EXPECT_EQ(managed->Release(), 0u);
    EXPECT_EQ(rts->Release(), 0u);
}
