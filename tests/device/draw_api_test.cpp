// Fixed-function drawing API, label device: error codes, what Get
// returns after Set, the D3D8 defaults, references held by bindings, buffer
// locks, and the refusals with their messages. Pixel results: tests/gl/draw_*.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "device/diagnostics.h"
#include "test_device.h"

#include <d3dx8.h>

using d3dx_compat_test::DeviceTest;
using d3dx_compat_test::refcount;

namespace {

bool reported(const std::string &needle)
{
    for (const std::string &m : d3dx_compat::reported_messages())
        if (m.find(needle) != std::string::npos) return true;
    return false;
}

DWORD fbits(float f)
{
    DWORD d;
    std::memcpy(&d, &f, 4);
    return d;
}

struct RhwVertex {
    float x, y, z, rhw;
    DWORD color;
};
const DWORD kFvfRhw = D3DFVF_XYZRHW | D3DFVF_DIFFUSE;

} // namespace

TEST_F(DeviceTest, RenderStateDefaultsAreD3D8s)
{
    struct {
        D3DRENDERSTATETYPE state;
        DWORD value;
    } const expected[] = {
        {D3DRS_ZENABLE, D3DZB_TRUE}, // auto depth-stencil
        {D3DRS_FILLMODE, D3DFILL_SOLID},
        {D3DRS_SHADEMODE, D3DSHADE_GOURAUD},
        {D3DRS_ZWRITEENABLE, TRUE},
        {D3DRS_ALPHATESTENABLE, FALSE},
        {D3DRS_SRCBLEND, D3DBLEND_ONE},
        {D3DRS_DESTBLEND, D3DBLEND_ZERO},
        {D3DRS_CULLMODE, D3DCULL_CCW},
        {D3DRS_ZFUNC, D3DCMP_LESSEQUAL},
        {D3DRS_ALPHAFUNC, D3DCMP_ALWAYS},
        {D3DRS_ALPHAREF, 0},
        {D3DRS_ALPHABLENDENABLE, FALSE},
        {D3DRS_FOGENABLE, FALSE},
        {D3DRS_FOGEND, fbits(1.0f)},
        {D3DRS_STENCILENABLE, FALSE},
        {D3DRS_STENCILFUNC, D3DCMP_ALWAYS},
        {D3DRS_STENCILFAIL, D3DSTENCILOP_KEEP},
        {D3DRS_STENCILMASK, 0xffffffffu},
        {D3DRS_STENCILWRITEMASK, 0xffffffffu},
        {D3DRS_TEXTUREFACTOR, 0xffffffffu},
        {D3DRS_CLIPPING, TRUE},
        {D3DRS_LIGHTING, TRUE},
        {D3DRS_AMBIENT, 0},
        {D3DRS_COLORVERTEX, TRUE},
        {D3DRS_LOCALVIEWER, TRUE},
        {D3DRS_NORMALIZENORMALS, FALSE},
        {D3DRS_DIFFUSEMATERIALSOURCE, D3DMCS_COLOR1},
        {D3DRS_SPECULARMATERIALSOURCE, D3DMCS_COLOR2},
        {D3DRS_AMBIENTMATERIALSOURCE, D3DMCS_MATERIAL},
        {D3DRS_EMISSIVEMATERIALSOURCE, D3DMCS_MATERIAL},
        {D3DRS_CLIPPLANEENABLE, 0},
        {D3DRS_COLORWRITEENABLE, 0xf},
        {D3DRS_BLENDOP, D3DBLENDOP_ADD},
    };
    for (const auto &e : expected) {
        DWORD v = 0xdeadbeef;
        EXPECT_EQ(device_->GetRenderState(e.state, &v), D3D_OK) << e.state;
        EXPECT_EQ(v, e.value) << "render state " << e.state;
    }
}

TEST_F(DeviceTest, ZEnableDefaultsToFalseWithoutAutoDepthStencil)
{
    device_->Release();
    device_ = nullptr;
    d3d_->Release();
    d3d_ = nullptr;
    create(d3dx_compat_test::default_present_parameters(64, 64, false));
    if (!device_) return;
    DWORD v = 7;
    EXPECT_EQ(device_->GetRenderState(D3DRS_ZENABLE, &v), D3D_OK);
    EXPECT_EQ(v, static_cast<DWORD>(D3DZB_FALSE));
}

TEST_F(DeviceTest, RenderStatesRoundTripAndRefusalsNameTheState)
{
    EXPECT_EQ(device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
    DWORD v = 0;
    EXPECT_EQ(device_->GetRenderState(D3DRS_CULLMODE, &v), D3D_OK);
    EXPECT_EQ(v, static_cast<DWORD>(D3DCULL_NONE));
    EXPECT_EQ(device_->SetRenderState(D3DRS_STENCILREF, 0x12345), D3D_OK);
    EXPECT_EQ(device_->GetRenderState(D3DRS_STENCILREF, &v), D3D_OK);
    EXPECT_EQ(v, 0x12345u);
    EXPECT_EQ(device_->SetRenderState(D3DRS_DITHERENABLE, TRUE), D3D_OK);

    d3dx_compat::clear_reported_messages();
    EXPECT_EQ(device_->SetRenderState(D3DRS_ZENABLE, D3DZB_USEW), D3DERR_INVALIDCALL);
    EXPECT_TRUE(reported("IDirect3DDevice8::SetRenderState: D3DRS_ZENABLE = 2"));
    EXPECT_EQ(device_->SetRenderState(D3DRS_SHADEMODE, 3 /* PHONG */), D3DERR_INVALIDCALL);
    EXPECT_TRUE(reported("D3DRS_SHADEMODE = 3"));
    EXPECT_EQ(device_->SetRenderState(D3DRS_FOGTABLEMODE, D3DFOG_EXP), D3DERR_INVALIDCALL);
    EXPECT_TRUE(reported("D3DRS_FOGTABLEMODE"));
    EXPECT_EQ(device_->SetRenderState(D3DRS_FOGTABLEMODE, D3DFOG_NONE), D3D_OK); // the default is fine
    // CLIPPLANEENABLE stores any value, as D3D8 (bits above plane 5 are ignored when drawing).
    EXPECT_EQ(device_->SetRenderState(D3DRS_CLIPPLANEENABLE, 1u << 6), D3D_OK);
    EXPECT_EQ(device_->SetRenderState(D3DRS_CLIPPLANEENABLE, 0), D3D_OK);
    EXPECT_EQ(device_->SetRenderState(D3DRS_CULLMODE, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->SetRenderState(static_cast<D3DRENDERSTATETYPE>(1), 0), D3DERR_INVALIDCALL);
    // A refused value leaves the stored one.
    EXPECT_EQ(device_->GetRenderState(D3DRS_CULLMODE, &v), D3D_OK);
    EXPECT_EQ(v, static_cast<DWORD>(D3DCULL_NONE));
    EXPECT_EQ(device_->GetRenderState(D3DRS_ZENABLE, nullptr), D3DERR_INVALIDCALL);
}

TEST_F(DeviceTest, TransformsRoundTripAndMultiply)
{
    D3DMATRIX m = {{{2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1}}};
    D3DMATRIX out;
    const D3DTRANSFORMSTATETYPE states[] = {D3DTS_WORLD, D3DTS_VIEW, D3DTS_PROJECTION, D3DTS_TEXTURE0, D3DTS_TEXTURE1};
    for (D3DTRANSFORMSTATETYPE s : states) {
        EXPECT_EQ(device_->GetTransform(s, &out), D3D_OK);
        EXPECT_EQ(out.m[0][0], 1.0f) << "identity by default";
        EXPECT_EQ(out.m[3][0], 0.0f);
        EXPECT_EQ(device_->SetTransform(s, &m), D3D_OK);
        EXPECT_EQ(device_->GetTransform(s, &out), D3D_OK);
        EXPECT_EQ(std::memcmp(&out, &m, sizeof m), 0);
    }
    // MultiplyTransform: current' = pMatrix * current.
    D3DMATRIX t = {{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 0, 0, 1}}};
    EXPECT_EQ(device_->MultiplyTransform(D3DTS_WORLD, &t), D3D_OK);
    EXPECT_EQ(device_->GetTransform(D3DTS_WORLD, &out), D3D_OK);
    EXPECT_EQ(out.m[3][0], 10.0f * 2.0f + 1.0f);
    EXPECT_EQ(device_->SetTransform(D3DTS_TEXTURE2, &m), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->SetTransform(D3DTS_WORLD1, &m), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->SetTransform(D3DTS_WORLD, nullptr), D3DERR_INVALIDCALL);
}

TEST_F(DeviceTest, TextureStageDefaultsAndRefusals)
{
    DWORD v = 0;
    EXPECT_EQ(device_->GetTextureStageState(0, D3DTSS_COLOROP, &v), D3D_OK);
    EXPECT_EQ(v, static_cast<DWORD>(D3DTOP_MODULATE));
    EXPECT_EQ(device_->GetTextureStageState(0, D3DTSS_ALPHAOP, &v), D3D_OK);
    EXPECT_EQ(v, static_cast<DWORD>(D3DTOP_SELECTARG1));
    EXPECT_EQ(device_->GetTextureStageState(1, D3DTSS_COLOROP, &v), D3D_OK);
    EXPECT_EQ(v, static_cast<DWORD>(D3DTOP_DISABLE));
    EXPECT_EQ(device_->GetTextureStageState(1, D3DTSS_TEXCOORDINDEX, &v), D3D_OK);
    EXPECT_EQ(v, 1u);
    EXPECT_EQ(device_->GetTextureStageState(0, D3DTSS_MAXANISOTROPY, &v), D3D_OK);
    EXPECT_EQ(v, 1u);
    EXPECT_EQ(device_->SetTextureStageState(0, D3DTSS_ADDRESSU, D3DTADDRESS_BORDER), D3D_OK);
    EXPECT_EQ(device_->GetTextureStageState(0, D3DTSS_ADDRESSU, &v), D3D_OK);
    EXPECT_EQ(v, static_cast<DWORD>(D3DTADDRESS_BORDER));
    EXPECT_EQ(device_->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION), D3D_OK);
    EXPECT_EQ(device_->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT4 | D3DTTFF_PROJECTED),
              D3D_OK);
    d3dx_compat::clear_reported_messages();
    EXPECT_EQ(device_->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_DOTPRODUCT3), D3DERR_INVALIDCALL);
    EXPECT_TRUE(reported("D3DTSS_COLOROP[0]"));
    EXPECT_EQ(device_->SetTextureStageState(0, D3DTSS_MINFILTER, D3DTEXF_GAUSSIANCUBIC), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT1), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->SetTextureStageState(8, D3DTSS_COLOROP, D3DTOP_DISABLE), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->SetTextureStageState(0, D3DTSS_RESULTARG, D3DTA_TEMP), D3DERR_INVALIDCALL);
}

TEST_F(DeviceTest, SetTextureKeepsTheTextureAliveWithoutAPublicReference)
{
    IDirect3DTexture8 *tex = nullptr;
    ASSERT_EQ(device_->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &tex), D3D_OK);
    EXPECT_EQ(device_->SetTexture(0, tex), D3D_OK);
    EXPECT_EQ(refcount(tex), 1u) << "D3D8: binding is not a public reference";
    IDirect3DBaseTexture8 *got = nullptr;
    EXPECT_EQ(device_->GetTexture(0, &got), D3D_OK);
    EXPECT_EQ(got, tex);
    EXPECT_EQ(refcount(tex), 2u) << "GetTexture AddRefs";
    got->Release();
    EXPECT_EQ(tex->Release(), 0u);
    // Still bound: GetTexture hands it out again.
    EXPECT_EQ(device_->GetTexture(0, &got), D3D_OK);
    EXPECT_NE(got, nullptr);
    if (got) got->Release();
    EXPECT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    EXPECT_EQ(device_->GetTexture(0, &got), D3D_OK);
    EXPECT_EQ(got, nullptr);
    EXPECT_EQ(device_->SetTexture(8, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->SetTexture(2, nullptr), D3D_OK);
}

TEST_F(DeviceTest, SystemMemTexturesCannotBeSet)
{
    IDirect3DTexture8 *tex = nullptr;
    ASSERT_EQ(device_->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &tex), D3D_OK);
    EXPECT_EQ(device_->SetTexture(0, tex), D3DERR_INVALIDCALL);
    tex->Release();
}

TEST_F(DeviceTest, VertexAndIndexBuffersLockAndDescribe)
{
    IDirect3DVertexBuffer8 *vb = nullptr;
    ASSERT_EQ(device_->CreateVertexBuffer(64, D3DUSAGE_WRITEONLY, kFvfRhw, D3DPOOL_MANAGED, &vb), D3D_OK);
    D3DVERTEXBUFFER_DESC vd;
    EXPECT_EQ(vb->GetDesc(&vd), D3D_OK);
    EXPECT_EQ(vd.Size, 64u);
    EXPECT_EQ(vd.FVF, kFvfRhw);
    EXPECT_EQ(vd.Type, D3DRTYPE_VERTEXBUFFER);
    EXPECT_EQ(vd.Pool, D3DPOOL_MANAGED);
    EXPECT_EQ(vd.Usage, static_cast<DWORD>(D3DUSAGE_WRITEONLY));
    EXPECT_EQ(vb->GetType(), D3DRTYPE_VERTEXBUFFER);
    BYTE *p = nullptr;
    EXPECT_EQ(vb->Lock(16, 16, &p, 0), D3D_OK);
    ASSERT_NE(p, nullptr);
    p[0] = 0xab;
    EXPECT_EQ(vb->Unlock(), D3D_OK);
    EXPECT_EQ(vb->Lock(0, 0, &p, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(p[16], 0xab);
    EXPECT_EQ(vb->Unlock(), D3D_OK);
    EXPECT_EQ(vb->Unlock(), D3DERR_INVALIDCALL);
    EXPECT_EQ(vb->Lock(60, 8, &p, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(vb->Lock(0, 0, &p, D3DLOCK_DISCARD), D3D_OK);
    EXPECT_EQ(vb->Unlock(), D3D_OK);
    EXPECT_EQ(vb->Lock(0, 0, &p, D3DLOCK_NOOVERWRITE), D3D_OK);
    EXPECT_EQ(vb->Unlock(), D3D_OK);
    EXPECT_EQ(vb->Lock(0, 0, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(vb->Release(), 0u);

    IDirect3DIndexBuffer8 *ib = nullptr;
    EXPECT_EQ(device_->CreateIndexBuffer(12, 0, D3DFMT_INDEX32, D3DPOOL_DEFAULT, &ib), D3D_OK);
    ASSERT_NE(ib, nullptr);
    D3DINDEXBUFFER_DESC id;
    EXPECT_EQ(ib->GetDesc(&id), D3D_OK);
    EXPECT_EQ(id.Format, D3DFMT_INDEX32);
    EXPECT_EQ(id.Size, 12u);
    EXPECT_EQ(ib->Release(), 0u);
    EXPECT_EQ(device_->CreateIndexBuffer(12, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &ib), D3DERR_INVALIDCALL);
    EXPECT_EQ(ib, nullptr);
    EXPECT_EQ(device_->CreateVertexBuffer(0, 0, 0, D3DPOOL_DEFAULT, &vb), D3DERR_INVALIDCALL);
}

TEST_F(DeviceTest, StreamAndIndexBindingsAreNotPublicReferences)
{
    IDirect3DVertexBuffer8 *vb = nullptr;
    IDirect3DIndexBuffer8 *ib = nullptr;
    ASSERT_EQ(device_->CreateVertexBuffer(64, 0, kFvfRhw, D3DPOOL_DEFAULT, &vb), D3D_OK);
    ASSERT_EQ(device_->CreateIndexBuffer(12, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &ib), D3D_OK);
    EXPECT_EQ(device_->SetStreamSource(0, vb, sizeof(RhwVertex)), D3D_OK);
    EXPECT_EQ(device_->SetIndices(ib, 5), D3D_OK);
    EXPECT_EQ(refcount(vb), 1u);
    EXPECT_EQ(refcount(ib), 1u);
    IDirect3DVertexBuffer8 *got_vb = nullptr;
    UINT stride = 0;
    EXPECT_EQ(device_->GetStreamSource(0, &got_vb, &stride), D3D_OK);
    EXPECT_EQ(got_vb, vb);
    EXPECT_EQ(stride, sizeof(RhwVertex));
    got_vb->Release();
    IDirect3DIndexBuffer8 *got_ib = nullptr;
    UINT base = 0;
    EXPECT_EQ(device_->GetIndices(&got_ib, &base), D3D_OK);
    EXPECT_EQ(got_ib, ib);
    EXPECT_EQ(base, 5u);
    got_ib->Release();
    EXPECT_EQ(device_->SetStreamSource(1, vb, 20), D3DERR_INVALIDCALL);
    // Released while bound: they live on until unbound (or the device goes).
    EXPECT_EQ(vb->Release(), 0u);
    EXPECT_EQ(ib->Release(), 0u);
    EXPECT_EQ(device_->SetStreamSource(0, nullptr, 0), D3D_OK);
    EXPECT_EQ(device_->SetIndices(nullptr, 0), D3D_OK);
}

TEST_F(DeviceTest, VertexShaderTakesFvfsOnly)
{
    DWORD h = 1;
    EXPECT_EQ(device_->GetVertexShader(&h), D3D_OK);
    EXPECT_EQ(h, 0u);
    EXPECT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);
    EXPECT_EQ(device_->GetVertexShader(&h), D3D_OK);
    EXPECT_EQ(h, kFvfRhw);
    d3dx_compat::clear_reported_messages();
    EXPECT_EQ(device_->SetVertexShader(D3DFVF_XYZB1), D3DERR_INVALIDCALL);
    EXPECT_TRUE(reported("IDirect3DDevice8::SetVertexShader"));
    EXPECT_EQ(device_->SetVertexShader(0xf0000001u), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->GetVertexShader(&h), D3D_OK);
    EXPECT_EQ(h, kFvfRhw);
}

TEST_F(DeviceTest, MaterialLightsAndClipPlanes)
{
    D3DMATERIAL8 m = {};
    m.Diffuse.r = 0.5f;
    m.Power = 8.0f;
    EXPECT_EQ(device_->SetMaterial(&m), D3D_OK);
    D3DMATERIAL8 got = {};
    EXPECT_EQ(device_->GetMaterial(&got), D3D_OK);
    EXPECT_EQ(std::memcmp(&m, &got, sizeof m), 0);

    D3DLIGHT8 l = {};
    EXPECT_EQ(device_->GetLight(0, &l), D3DERR_INVALIDCALL);
    BOOL on = TRUE;
    EXPECT_EQ(device_->GetLightEnable(0, &on), D3DERR_INVALIDCALL);
    // LightEnable on an unset index creates D3D8's default light.
    EXPECT_EQ(device_->LightEnable(3, TRUE), D3D_OK);
    EXPECT_EQ(device_->GetLight(3, &l), D3D_OK);
    EXPECT_EQ(l.Type, D3DLIGHT_DIRECTIONAL);
    EXPECT_EQ(l.Diffuse.r, 1.0f);
    EXPECT_EQ(l.Direction.z, 1.0f);
    EXPECT_EQ(device_->GetLightEnable(3, &on), D3D_OK);
    EXPECT_EQ(on, 128) << "D3D8 reports an enabled light as 128";
    EXPECT_EQ(device_->LightEnable(3, FALSE), D3D_OK);
    EXPECT_EQ(device_->GetLightEnable(3, &on), D3D_OK);
    EXPECT_EQ(on, FALSE);
    EXPECT_EQ(device_->LightEnable(3, TRUE), D3D_OK);
    D3DLIGHT8 p = {};
    p.Type = D3DLIGHT_POINT;
    p.Range = -1.0f;
    EXPECT_EQ(device_->SetLight(1, &p), D3DERR_INVALIDCALL);
    p.Range = 10.0f;
    p.Attenuation1 = -1.0f;
    EXPECT_EQ(device_->SetLight(1, &p), D3DERR_INVALIDCALL);
    p.Attenuation1 = 0.0f;
    p.Attenuation0 = 1.0f;
    EXPECT_EQ(device_->SetLight(1, &p), D3D_OK);
    D3DLIGHT8 s = p;
    s.Type = D3DLIGHT_SPOT;
    s.Theta = 1.0f;
    s.Phi = 0.5f;
    EXPECT_EQ(device_->SetLight(2, &s), D3DERR_INVALIDCALL) << "Theta > Phi";
    EXPECT_EQ(device_->GetLight(1, &l), D3D_OK);
    EXPECT_EQ(l.Range, 10.0f);
    for (DWORD i = 10; i < 17; ++i) EXPECT_EQ(device_->LightEnable(i, TRUE), D3D_OK);
    // A ninth enabled light: accepted as D3D8 does; drawing lit geometry is refused.
    EXPECT_EQ(device_->LightEnable(20, TRUE), D3D_OK);
    DWORD passes = 7;
    d3dx_compat::clear_reported_messages();
    EXPECT_EQ(device_->SetVertexShader(D3DFVF_XYZ | D3DFVF_NORMAL), D3D_OK);
    EXPECT_EQ(device_->ValidateDevice(&passes), D3DERR_INVALIDCALL);
    EXPECT_EQ(passes, 0u);
    EXPECT_TRUE(reported("9 lights enabled: at most 8"));
    EXPECT_EQ(device_->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
    EXPECT_EQ(device_->ValidateDevice(&passes), D3D_OK);
    EXPECT_EQ(passes, 1u);

    const float plane[4] = {0, 1, 0, -0.5f};
    float gp[4] = {};
    EXPECT_EQ(device_->SetClipPlane(0, plane), D3D_OK);
    EXPECT_EQ(device_->GetClipPlane(0, gp), D3D_OK);
    EXPECT_EQ(std::memcmp(plane, gp, sizeof gp), 0);
    EXPECT_EQ(device_->SetClipPlane(6, plane), D3DERR_INVALIDCALL);
}

TEST_F(DeviceTest, DrawingNeedsAScene)
{
    const RhwVertex v[3] = {{0, 0, 0, 1, 0xffffffff}, {10, 0, 0, 1, 0xffffffff}, {0, 10, 0, 1, 0xffffffff}};
    EXPECT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, v, sizeof v[0]), D3DERR_INVALIDCALL);
    ASSERT_EQ(device_->BeginScene(), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, v, sizeof v[0]), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitiveUP(static_cast<D3DPRIMITIVETYPE>(9), 1, v, sizeof v[0]), D3DERR_INVALIDCALL);
    // D3D8: a draw without its buffers draws nothing and is D3D_OK (conformance_test.cpp).
    EXPECT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1), D3D_OK) << "no stream 0";
    EXPECT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 3, 0, 1), D3D_OK) << "no indices";
    EXPECT_EQ(device_->EndScene(), D3D_OK);
}

TEST_F(DeviceTest, DrawPrimitiveUPFillsTheTriangle)
{
    // Smoke test of the whole draw path: an XYZRHW triangle over the top-left corner.
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000, 1.0f, 0), D3D_OK);
    const RhwVertex v[3] = {{0, 0, 0.5f, 1, 0xff00ff00}, {64, 0, 0.5f, 1, 0xff00ff00}, {0, 64, 0.5f, 1, 0xff00ff00}};
    EXPECT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);
    ASSERT_EQ(device_->BeginScene(), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, v, sizeof v[0]), D3D_OK);
    EXPECT_EQ(device_->EndScene(), D3D_OK);
    IDirect3DSurface8 *bb = nullptr;
    ASSERT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    EXPECT_EQ(read_pixel(bb, 4, 4) & 0xffffff, 0x00ff00u);
    EXPECT_EQ(read_pixel(bb, 60, 60) & 0xffffff, 0x000000u);
    bb->Release();
}

TEST_F(DeviceTest, RenderTargetTextureOnAStageIsNotSampledWhileRenderingIntoIt)
{
    IDirect3DTexture8 *tex = nullptr;
    ASSERT_EQ(device_->CreateTexture(64, 64, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &tex), D3D_OK);
    IDirect3DSurface8 *level = nullptr, *bb = nullptr, *ds = nullptr;
    ASSERT_EQ(tex->GetSurfaceLevel(0, &level), D3D_OK);
    ASSERT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    ASSERT_EQ(device_->GetDepthStencilSurface(&ds), D3D_OK);
    // Texture first, then the target and a Clear (which flushes the framebuffer).
    EXPECT_EQ(device_->SetTexture(0, tex), D3D_OK);
    ASSERT_EQ(device_->SetRenderTarget(level, nullptr), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff0000ff, 1.0f, 0), D3D_OK);
    struct TexVertex {
        float x, y, z, rhw;
        DWORD color;
        float u, v;
    };
    EXPECT_EQ(device_->SetVertexShader(kFvfRhw | D3DFVF_TEX1), D3D_OK);
    const TexVertex v[4] = {{0, 0, 0.5f, 1, 0xffff0000, 0, 0}, {64, 0, 0.5f, 1, 0xffff0000, 1, 0},
                            {0, 64, 0.5f, 1, 0xffff0000, 0, 1}, {64, 64, 0.5f, 1, 0xffff0000, 1, 1}};
    d3dx_compat::clear_reported_messages();
    ASSERT_EQ(device_->BeginScene(), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
    EXPECT_EQ(device_->EndScene(), D3D_OK);
    EXPECT_TRUE(reported("current render target's texture"));
    // Drawn as if no texture were set: MODULATE(TEXTURE, CURRENT) -> the vertex colour.
    EXPECT_EQ(read_pixel(level, 32, 32), 0xffff0000u);
    // Back on the back buffer the texture samples normally.
    ASSERT_EQ(device_->SetRenderTarget(bb, ds), D3D_OK);
    ASSERT_EQ(device_->BeginScene(), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v, sizeof v[0]), D3D_OK);
    EXPECT_EQ(device_->EndScene(), D3D_OK);
    EXPECT_EQ(read_pixel(bb, 32, 32) & 0xffffff, 0xff0000u) << "red texels times red vertices";
    EXPECT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    level->Release();
    bb->Release();
    ds->Release();
    tex->Release();
}

TEST_F(DeviceTest, RenderToSurfaceLeavesTheDrawStateAlone)
{
    IDirect3DTexture8 *tex = nullptr;
    ASSERT_EQ(device_->CreateTexture(32, 32, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &tex), D3D_OK);
    IDirect3DSurface8 *level = nullptr;
    ASSERT_EQ(tex->GetSurfaceLevel(0, &level), D3D_OK);
    ID3DXRenderToSurface *rts = nullptr;
    ASSERT_EQ(D3DXCreateRenderToSurface(device_, 32, 32, D3DFMT_A8R8G8B8, TRUE, D3DFMT_D24S8, &rts), D3D_OK);
    EXPECT_EQ(device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_CW), D3D_OK);
    D3DMATRIX w = {{{2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1}}};
    EXPECT_EQ(device_->SetTransform(D3DTS_WORLD, &w), D3D_OK);
    EXPECT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);
    ASSERT_EQ(rts->BeginScene(level, nullptr), D3D_OK);
    ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0, 1.0f, 0), D3D_OK);
    // Counter-clockwise: kept by CULLMODE CW.
    const RhwVertex v[3] = {{0, 0, 0.5f, 1, 0xff00ff00}, {0, 32, 0.5f, 1, 0xff00ff00}, {32, 0, 0.5f, 1, 0xff00ff00}};
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, v, sizeof v[0]), D3D_OK);
    ASSERT_EQ(rts->EndScene(), D3D_OK);
    EXPECT_EQ(read_pixel(level, 2, 2), 0xff00ff00u);
    DWORD cull = 0;
    D3DMATRIX got;
    EXPECT_EQ(device_->GetRenderState(D3DRS_CULLMODE, &cull), D3D_OK);
    EXPECT_EQ(cull, static_cast<DWORD>(D3DCULL_CW));
    EXPECT_EQ(device_->GetTransform(D3DTS_WORLD, &got), D3D_OK);
    EXPECT_EQ(std::memcmp(&got, &w, sizeof w), 0);
    rts->Release();
    level->Release();
    tex->Release();
}

TEST_F(DeviceTest, UpDrawsLeaveStreamZeroAndIndicesUnset)
{
    IDirect3DVertexBuffer8 *vb = nullptr;
    IDirect3DIndexBuffer8 *ib = nullptr;
    ASSERT_EQ(device_->CreateVertexBuffer(64, 0, kFvfRhw, D3DPOOL_DEFAULT, &vb), D3D_OK);
    ASSERT_EQ(device_->CreateIndexBuffer(12, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &ib), D3D_OK);
    const RhwVertex v[3] = {{0, 0, 0, 1, 0xffffffff}, {10, 0, 0, 1, 0xffffffff}, {0, 10, 0, 1, 0xffffffff}};
    const WORD idx[3] = {0, 1, 2};
    EXPECT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);
    ASSERT_EQ(device_->BeginScene(), D3D_OK);
    EXPECT_EQ(device_->SetStreamSource(0, vb, sizeof(RhwVertex)), D3D_OK);
    EXPECT_EQ(device_->SetIndices(ib, 3), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, v, sizeof v[0]), D3D_OK);
    IDirect3DVertexBuffer8 *got_vb = vb;
    UINT stride = 99;
    EXPECT_EQ(device_->GetStreamSource(0, &got_vb, &stride), D3D_OK);
    EXPECT_EQ(got_vb, nullptr) << "D3D8: DrawPrimitiveUP unsets stream 0";
    EXPECT_EQ(stride, 0u);
    IDirect3DIndexBuffer8 *got_ib = nullptr;
    UINT base = 0;
    EXPECT_EQ(device_->GetIndices(&got_ib, &base), D3D_OK);
    EXPECT_EQ(got_ib, ib) << "DrawPrimitiveUP keeps the indices";
    if (got_ib) got_ib->Release();
    EXPECT_EQ(device_->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 3, 1, idx, D3DFMT_INDEX16, v, sizeof v[0]),
              D3D_OK);
    EXPECT_EQ(device_->GetIndices(&got_ib, &base), D3D_OK);
    EXPECT_EQ(got_ib, nullptr) << "D3D8: DrawIndexedPrimitiveUP unsets the indices";
    EXPECT_EQ(device_->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 3, 1, idx, D3DFMT_D16, v, sizeof v[0]),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->EndScene(), D3D_OK);
    EXPECT_EQ(refcount(vb), 1u);
    vb->Release();
    ib->Release();
}

TEST_F(DeviceTest, DrawCallCountCountsEachDrawKindThatDrewAndNothingElse)
{
    // Mutations caught: a Draw* kind that does not count (its step is 0), one
    // counted twice (2), a refused or zero-primitive call counted, a counter
    // that is process-wide rather than per device (a fresh device starts at 0).
    EXPECT_EQ(D3DXCompatGetDrawCallCount(nullptr), 0u);
    EXPECT_EQ(D3DXCompatGetDrawCallCount(device_), 0u) << "a new device has drawn nothing";
    IDirect3DVertexBuffer8 *vb = nullptr;
    IDirect3DIndexBuffer8 *ib = nullptr;
    ASSERT_EQ(device_->CreateVertexBuffer(3 * sizeof(RhwVertex), 0, kFvfRhw, D3DPOOL_MANAGED, &vb), D3D_OK);
    ASSERT_EQ(device_->CreateIndexBuffer(3 * sizeof(WORD), 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, &ib), D3D_OK);
    const RhwVertex v[3] = {{0, 0, 0.5f, 1, 0xffffffff}, {10, 0, 0.5f, 1, 0xffffffff}, {0, 10, 0.5f, 1, 0xffffffff}};
    const WORD idx[3] = {0, 1, 2};
    BYTE *p = nullptr;
    ASSERT_EQ(vb->Lock(0, 0, &p, 0), D3D_OK);
    std::memcpy(p, v, sizeof v);
    vb->Unlock();
    ASSERT_EQ(ib->Lock(0, 0, &p, 0), D3D_OK);
    std::memcpy(p, idx, sizeof idx);
    ib->Unlock();
    EXPECT_EQ(device_->SetVertexShader(kFvfRhw), D3D_OK);

    // Refused before any scene: outside BeginScene/EndScene.
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, v, sizeof v[0]), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCompatGetDrawCallCount(device_), 0u);
    ASSERT_EQ(device_->BeginScene(), D3D_OK);
    UINT expected = 0;
    auto count = [&] { return D3DXCompatGetDrawCallCount(device_); };

    // Each kind once, checked after each call.
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, v, sizeof v[0]), D3D_OK);
    EXPECT_EQ(count(), ++expected) << "DrawPrimitiveUP";
    EXPECT_EQ(device_->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 3, 1, idx, D3DFMT_INDEX16, v, sizeof v[0]),
              D3D_OK);
    EXPECT_EQ(count(), ++expected) << "DrawIndexedPrimitiveUP";
    // Not counted: no stream source (the UP draws unset stream 0), no indices
    // (D3D8: D3D_OK, nothing drawn).
    EXPECT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1), D3D_OK);
    EXPECT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 3, 0, 1), D3D_OK);
    EXPECT_EQ(count(), expected) << "draws without a stream source / index buffer drew nothing";
    EXPECT_EQ(device_->SetStreamSource(0, vb, sizeof(RhwVertex)), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1), D3D_OK);
    EXPECT_EQ(count(), ++expected) << "DrawPrimitive";
    EXPECT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 3, 0, 1), D3D_OK) << "no indices";
    EXPECT_EQ(count(), expected) << "DrawIndexedPrimitive without indices drew nothing";
    EXPECT_EQ(device_->SetIndices(ib, 0), D3D_OK);
    EXPECT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 3, 0, 1), D3D_OK);
    EXPECT_EQ(count(), ++expected) << "DrawIndexedPrimitive";

    // Refused: primitive type that is not a D3DPRIMITIVETYPE, reads beyond the
    // buffers, NULL data, a bad index format.
    const D3DPRIMITIVETYPE bad = static_cast<D3DPRIMITIVETYPE>(9);
    EXPECT_EQ(device_->DrawPrimitive(bad, 0, 1), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->DrawIndexedPrimitive(bad, 0, 3, 0, 1), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLELIST, 1, 1), D3DERR_INVALIDCALL) << "beyond the vertex buffer";
    EXPECT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 3, 1, 1), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->DrawPrimitiveUP(bad, 1, v, sizeof v[0]), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, nullptr, sizeof v[0]), D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 3, 1, idx, D3DFMT_D16, v, sizeof v[0]),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(device_->DrawIndexedPrimitiveUP(bad, 0, 3, 1, idx, D3DFMT_INDEX16, v, sizeof v[0]),
              D3DERR_INVALIDCALL);
    float segs[4] = {1, 1, 1, 1};
    EXPECT_NE(device_->DrawRectPatch(1, segs, nullptr), D3D_OK);
    EXPECT_NE(device_->DrawTriPatch(1, segs, nullptr), D3D_OK);
    EXPECT_EQ(count(), expected) << "refused draws are not counted";
    // Zero primitives: D3D_OK, but nothing reached GL.
    EXPECT_EQ(device_->SetStreamSource(0, vb, sizeof(RhwVertex)), D3D_OK);
    EXPECT_EQ(device_->SetIndices(ib, 0), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 0), D3D_OK);
    EXPECT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 3, 0, 0), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 0, v, sizeof v[0]), D3D_OK);
    EXPECT_EQ(device_->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 3, 0, idx, D3DFMT_INDEX16, v, sizeof v[0]),
              D3D_OK);
    EXPECT_EQ(count(), expected) << "zero-primitive draws are not counted";

    // Exact over many calls of mixed kinds (not just "increases").
    EXPECT_EQ(device_->SetStreamSource(0, vb, sizeof(RhwVertex)), D3D_OK);
    EXPECT_EQ(device_->SetIndices(ib, 0), D3D_OK);
    for (int i = 0; i < 25; ++i) {
        EXPECT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1), D3D_OK);
        EXPECT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 3, 0, 1), D3D_OK);
    }
    expected += 50;
    EXPECT_EQ(count(), expected);
    EXPECT_EQ(device_->EndScene(), D3D_OK);
    // Scenes and Present do not reset it.
    EXPECT_EQ(device_->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    EXPECT_EQ(count(), expected);

    // Per device: a second device starts at 0 and does not move the first.
    IDirect3DDevice8 *other = nullptr;
    D3DPRESENT_PARAMETERS pp = d3dx_compat_test::default_present_parameters();
    ASSERT_EQ(d3d_->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp,
                                 &other),
              D3D_OK);
    EXPECT_EQ(D3DXCompatGetDrawCallCount(other), 0u);
    EXPECT_EQ(other->SetVertexShader(kFvfRhw), D3D_OK);
    ASSERT_EQ(other->BeginScene(), D3D_OK);
    EXPECT_EQ(other->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, v, sizeof v[0]), D3D_OK);
    EXPECT_EQ(other->EndScene(), D3D_OK);
    EXPECT_EQ(D3DXCompatGetDrawCallCount(other), 1u);
    EXPECT_EQ(count(), expected);
    EXPECT_EQ(other->Release(), 0u);
    EXPECT_EQ(device_->SetStreamSource(0, nullptr, 0), D3D_OK);
    EXPECT_EQ(device_->SetIndices(nullptr, 0), D3D_OK);
    vb->Release();
    ib->Release();
}
