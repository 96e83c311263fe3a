// Native D3D8 behaviour that Wine's d3d8 conformance tests (dlls/d3d8/tests,
// which pass on Windows) pin down, re-expressed against this implementation.
// Each test is named after the Wine test function it follows, says which
// expectation it takes, and names the mutation of the implementation it
// catches (checked once by reverting the fix).
#include "conformance_util.h"
#include "test_device.h"

#include <cstring>

namespace {

using d3dx_compat_test::default_present_parameters;
using d3dx_compat_test::DeviceTest;
using d3dx_compat_test::wine_origin;

void *const kSentinel = reinterpret_cast<void *>(static_cast<uintptr_t>(0xdeadbeef));

class ConformanceTest : public DeviceTest {
protected:
    // A second device on the same IDirect3D8 (its own GL context).
    IDirect3DDevice8 *second_device()
    {
        D3DPRESENT_PARAMETERS pp = default_present_parameters();
        IDirect3DDevice8 *d = nullptr;
        EXPECT_EQ(d3d_->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr,
                                     D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &d),
                  D3D_OK);
        return d;
    }
    void fill_back_buffer_via_clear(DWORD color)
    {
        ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, color, 1.0f, 0), D3D_OK);
    }
};

// ------------------------------------------------------------ other devices' objects

// Wine d3d8 device.c test_render_target_device_mismatch: SetRenderTarget with a
// render target made by another device (or another device's own back buffer)
// is D3DERR_INVALIDCALL and the render target stays the original.
// Mutation caught: the device-ownership check in SetRenderTarget removed (the
// call returned D3D_OK and bound the other context's texture).
TEST_F(ConformanceTest, Wine_d3d8_device_test_render_target_device_mismatch)
{
    wine_origin("device.c", "test_render_target_device_mismatch");
    IDirect3DSurface8 *rt = nullptr;
    ASSERT_EQ(device_->GetRenderTarget(&rt), D3D_OK);
    IDirect3DDevice8 *device2 = second_device();
    ASSERT_NE(device2, nullptr);

    IDirect3DSurface8 *surface = nullptr;
    ASSERT_EQ(device2->CreateRenderTarget(64, 64, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, FALSE, &surface), D3D_OK);
    EXPECT_EQ(device_->SetRenderTarget(surface, nullptr), D3DERR_INVALIDCALL);
    surface->Release();

    ASSERT_EQ(device2->GetRenderTarget(&surface), D3D_OK);
    EXPECT_EQ(device_->SetRenderTarget(surface, nullptr), D3DERR_INVALIDCALL);
    surface->Release();

    // The same for the depth-stencil argument (this implementation's reading of
    // the same rule: a surface of another device is never bound).
    IDirect3DSurface8 *ds2 = nullptr;
    ASSERT_EQ(device2->CreateDepthStencilSurface(64, 64, D3DFMT_D24S8, D3DMULTISAMPLE_NONE, &ds2), D3D_OK);
    EXPECT_EQ(device_->SetRenderTarget(nullptr, ds2), D3DERR_INVALIDCALL);
    ds2->Release();

    ASSERT_EQ(device_->GetRenderTarget(&surface), D3D_OK);
    EXPECT_EQ(surface, rt);
    surface->Release();
    IDirect3DSurface8 *ds = nullptr;
    EXPECT_EQ(device_->GetDepthStencilSurface(&ds), D3D_OK) << "the depth-stencil surface was unbound";
    if (ds) ds->Release();
    rt->Release();
    EXPECT_EQ(device2->Release(), 0u);
}

// The same rule for the other calls that take a resource: SetTexture,
// SetStreamSource, SetIndices, CopyRects and UpdateTexture refuse another
// device's objects (D3DERR_INVALIDCALL) instead of using another GL context's
// names. Mutation caught: the ownership checks in CopyRects / UpdateTexture
// removed (both returned D3D_OK and copied between contexts).
TEST_F(ConformanceTest, Wine_d3d8_device_test_render_target_device_mismatch_other_calls)
{
    wine_origin("device.c", "test_render_target_device_mismatch");
    IDirect3DDevice8 *device2 = second_device();
    ASSERT_NE(device2, nullptr);

    IDirect3DTexture8 *tex2 = nullptr;
    ASSERT_EQ(device2->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &tex2), D3D_OK);
    EXPECT_EQ(device_->SetTexture(0, tex2), D3DERR_INVALIDCALL);

    IDirect3DVertexBuffer8 *vb2 = nullptr;
    ASSERT_EQ(device2->CreateVertexBuffer(64, 0, 0, D3DPOOL_MANAGED, &vb2), D3D_OK);
    EXPECT_EQ(device_->SetStreamSource(0, vb2, 16), D3DERR_INVALIDCALL);
    IDirect3DIndexBuffer8 *ib2 = nullptr;
    ASSERT_EQ(device2->CreateIndexBuffer(64, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, &ib2), D3D_OK);
    EXPECT_EQ(device_->SetIndices(ib2, 0), D3DERR_INVALIDCALL);

    IDirect3DSurface8 *img1 = nullptr, *img2 = nullptr;
    ASSERT_EQ(device_->CreateImageSurface(8, 8, D3DFMT_A8R8G8B8, &img1), D3D_OK);
    ASSERT_EQ(device2->CreateImageSurface(8, 8, D3DFMT_A8R8G8B8, &img2), D3D_OK);
    EXPECT_EQ(device_->CopyRects(img2, nullptr, 0, img1, nullptr), D3DERR_INVALIDCALL) << "source of device 2";
    EXPECT_EQ(device_->CopyRects(img1, nullptr, 0, img2, nullptr), D3DERR_INVALIDCALL) << "destination of device 2";

    IDirect3DTexture8 *sys1 = nullptr, *def1 = nullptr, *sys2 = nullptr, *def2 = nullptr;
    ASSERT_EQ(device_->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &sys1), D3D_OK);
    ASSERT_EQ(device_->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &def1), D3D_OK);
    ASSERT_EQ(device2->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &sys2), D3D_OK);
    ASSERT_EQ(device2->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &def2), D3D_OK);
    EXPECT_EQ(device_->UpdateTexture(sys2, def1), D3DERR_INVALIDCALL) << "source of device 2";
    EXPECT_EQ(device_->UpdateTexture(sys1, def2), D3DERR_INVALIDCALL) << "destination of device 2";
    EXPECT_EQ(device_->UpdateTexture(sys1, def1), D3D_OK);

    for (IUnknown *o : {static_cast<IUnknown *>(tex2), static_cast<IUnknown *>(vb2), static_cast<IUnknown *>(ib2),
                        static_cast<IUnknown *>(img1), static_cast<IUnknown *>(img2), static_cast<IUnknown *>(sys1),
                        static_cast<IUnknown *>(def1), static_cast<IUnknown *>(sys2), static_cast<IUnknown *>(def2)})
        o->Release();
    EXPECT_EQ(device2->Release(), 0u);
}

// ------------------------------------------------------------ Clear

// Wine d3d8 visual.c clear_test: Count 0 with a non-NULL rectangle clears
// nothing (D3D_OK); Count 1 with NULL pRects clears the whole viewport (D3D_OK);
// an inverted rectangle among valid ones is skipped, the others are cleared.
// Mutation caught: Count 0 with rectangles treated as "clear the viewport"
// (the old rule): the centre turned red.
TEST_F(ConformanceTest, Wine_d3d8_visual_clear_test_count_and_rects)
{
    wine_origin("visual.c", "clear_test");
    fill_back_buffer_via_clear(0xffffffff);
    const D3DRECT whole = {0, 0, 64, 64};
    EXPECT_EQ(device_->Clear(0, &whole, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(read_back_buffer(32, 32) & 0xffffff, 0xffffffu) << "Count 0, rect != NULL cleared";

    EXPECT_EQ(device_->Clear(1, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0), D3D_OK);
    EXPECT_EQ(read_back_buffer(32, 32) & 0xffffff, 0x00ff00u) << "Count 1, rect NULL did not clear";

    // Two rectangles: the first inverted (y1 > y2), the second the top-left quarter.
    fill_back_buffer_via_clear(0xffffffff);
    const D3DRECT two[2] = {{0, 64, 32, 32}, {0, 0, 32, 32}};
    EXPECT_EQ(device_->Clear(2, two, D3DCLEAR_TARGET, 0xffff0000, 1.0f, 0), D3D_OK);
    EXPECT_EQ(read_back_buffer(16, 16) & 0xffffff, 0xff0000u) << "the valid rectangle";
    EXPECT_EQ(read_back_buffer(16, 48) & 0xffffff, 0xffffffu) << "the inverted rectangle";
    const D3DRECT negneg = {64, 32, 32, 0};
    EXPECT_EQ(device_->Clear(1, &negneg, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0), D3D_OK);
    EXPECT_EQ(read_back_buffer(48, 16) & 0xffffff, 0xffffffu) << "(neg, neg)";
}

// ------------------------------------------------------------ streams and draws

// Wine d3d8 device.c test_set_stream_source: SetStreamSource(0, NULL, 0) unbinds
// the buffer but GetStreamSource keeps reporting the previous stride.
// Mutation caught: storing the NULL call's stride (GetStreamSource reported 0).
TEST_F(ConformanceTest, Wine_d3d8_device_test_set_stream_source_null_keeps_stride)
{
    wine_origin("device.c", "test_set_stream_source");
    IDirect3DVertexBuffer8 *vb = nullptr;
    ASSERT_EQ(device_->CreateVertexBuffer(512, 0, 0, D3DPOOL_DEFAULT, &vb), D3D_OK);
    ASSERT_EQ(device_->SetStreamSource(0, vb, 32), D3D_OK);
    EXPECT_EQ(device_->SetStreamSource(0, nullptr, 0), D3D_OK);
    IDirect3DVertexBuffer8 *got = reinterpret_cast<IDirect3DVertexBuffer8 *>(kSentinel);
    UINT stride = 0;
    EXPECT_EQ(device_->GetStreamSource(0, &got, &stride), D3D_OK);
    EXPECT_EQ(got, nullptr);
    EXPECT_EQ(stride, 32u);
    vb->Release();
}

// Wine d3d8 device.c test_draw_primitive: DrawIndexedPrimitive with no index
// buffer set, and DrawPrimitive / DrawIndexedPrimitive with no vertex buffer on
// stream 0, return D3D_OK (and draw nothing).
// Mutation caught: the old D3DERR_INVALIDCALL returns for a missing buffer.
TEST_F(ConformanceTest, Wine_d3d8_device_test_draw_primitive_without_buffers)
{
    wine_origin("device.c", "test_draw_primitive");
    struct V {
        float x, y, z;
        DWORD c;
    };
    const V quad[4] = {{-1, -1, 0, 0xffff0000}, {-1, 1, 0, 0xffff0000}, {1, -1, 0, 0xffff0000},
                       {1, 1, 0, 0xffff0000}};
    const WORD indices[6] = {0, 1, 2, 2, 1, 3};
    fill_back_buffer_via_clear(0xff0000ff);
    ASSERT_EQ(device_->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
    ASSERT_EQ(device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
    ASSERT_EQ(device_->SetVertexShader(D3DFVF_XYZ | D3DFVF_DIFFUSE), D3D_OK);
    IDirect3DVertexBuffer8 *vb = nullptr;
    ASSERT_EQ(device_->CreateVertexBuffer(sizeof(quad), 0, 0, D3DPOOL_DEFAULT, &vb), D3D_OK);
    BYTE *p = nullptr;
    ASSERT_EQ(vb->Lock(0, 0, &p, 0), D3D_OK);
    std::memcpy(p, quad, sizeof(quad));
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    IDirect3DIndexBuffer8 *ib = nullptr;
    ASSERT_EQ(device_->CreateIndexBuffer(sizeof(indices), 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &ib), D3D_OK);
    ASSERT_EQ(ib->Lock(0, 0, &p, 0), D3D_OK);
    std::memcpy(p, indices, sizeof(indices));
    ASSERT_EQ(ib->Unlock(), D3D_OK);

    ASSERT_EQ(device_->BeginScene(), D3D_OK);
    // No stream source at all.
    EXPECT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 2), D3D_OK);
    EXPECT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 4, 0, 2), D3D_OK);
    // A vertex buffer, no index buffer.
    ASSERT_EQ(device_->SetStreamSource(0, vb, sizeof(V)), D3D_OK);
    EXPECT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 4, 0, 2), D3D_OK);
    // An index buffer, the vertex buffer unbound again.
    ASSERT_EQ(device_->SetIndices(ib, 0), D3D_OK);
    ASSERT_EQ(device_->SetStreamSource(0, nullptr, 0), D3D_OK);
    EXPECT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 4, 0, 2), D3D_OK);
    EXPECT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2), D3D_OK);
    ASSERT_EQ(device_->EndScene(), D3D_OK);
    EXPECT_EQ(read_back_buffer(32, 32) & 0xffffff, 0x0000ffu) << "a draw without its buffers drew something";

    // With both buffers the same call draws (the quad covers the target).
    ASSERT_EQ(device_->BeginScene(), D3D_OK);
    ASSERT_EQ(device_->SetStreamSource(0, vb, sizeof(V)), D3D_OK);
    EXPECT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 4, 0, 2), D3D_OK);
    ASSERT_EQ(device_->EndScene(), D3D_OK);
    EXPECT_EQ(read_back_buffer(32, 32) & 0xffffff, 0xff0000u);

    ASSERT_EQ(device_->SetStreamSource(0, nullptr, 0), D3D_OK);
    ASSERT_EQ(device_->SetIndices(nullptr, 0), D3D_OK);
    vb->Release();
    ib->Release();
}

// ------------------------------------------------------------ LockRect

// Wine d3d8 device.c test_lockrect_invalid, the image ("scratch") surface rows
// (validate, clear): a LockRect that fails (a bad rectangle, or the surface
// already locked) sets pBits to NULL and Pitch to 0; a second UnlockRect is
// D3DERR_INVALIDCALL.
// Mutation caught: not clearing *pLockedRect on failure (pBits stayed 0xdeadbeef).
TEST_F(ConformanceTest, Wine_d3d8_device_test_lockrect_invalid_surface_clears_on_failure)
{
    wine_origin("device.c", "test_lockrect_invalid");
    IDirect3DSurface8 *surface = nullptr;
    ASSERT_EQ(device_->CreateImageSurface(128, 128, D3DFMT_A8R8G8B8, &surface), D3D_OK);
    const RECT invalid[] = {{60, 60, 60, 68}, {60, 60, 68, 60}, {68, 60, 60, 68}, {60, 68, 68, 60},
                            {-8, 60, 0, 68},  {60, -8, 68, 0},  {-16, 60, -8, 68}, {60, -16, 68, -8},
                            {60, 60, 136, 68}, {60, 60, 68, 136}, {136, 60, 144, 68}, {60, 136, 68, 144}};
    for (const RECT &r : invalid) {
        D3DLOCKED_RECT lr;
        lr.pBits = kSentinel;
        lr.Pitch = 1;
        EXPECT_EQ(surface->LockRect(&lr, &r, 0), D3DERR_INVALIDCALL);
        EXPECT_EQ(lr.pBits, nullptr);
        EXPECT_EQ(lr.Pitch, 0);
    }
    D3DLOCKED_RECT lr;
    ASSERT_EQ(surface->LockRect(&lr, nullptr, 0), D3D_OK);
    lr.pBits = kSentinel;
    lr.Pitch = 1;
    EXPECT_EQ(surface->LockRect(&lr, nullptr, 0), D3DERR_INVALIDCALL) << "already locked";
    EXPECT_EQ(lr.pBits, nullptr);
    EXPECT_EQ(lr.Pitch, 0);
    EXPECT_EQ(surface->UnlockRect(), D3D_OK);
    EXPECT_EQ(surface->UnlockRect(), D3DERR_INVALIDCALL);
    surface->Release();
}

// Wine d3d8 device.c test_lockrect_invalid, the 2D texture rows (managed and
// system-memory textures): a second lock of a level fails and leaves
// *pLockedRect as it was; UnlockRect of a level that is not locked is D3D_OK,
// through the texture and through the level's surface.
// (Native texture levels also accept rectangles outside the level; this
// implementation refuses them: see docs/coverage.md.)
// Mutation caught: UnlockRect of an unlocked level returning D3DERR_INVALIDCALL
// (the old rule); clearing *pLockedRect for texture levels too.
TEST_F(ConformanceTest, Wine_d3d8_device_test_lockrect_invalid_texture_double_unlock)
{
    wine_origin("device.c", "test_lockrect_invalid");
    for (D3DPOOL pool : {D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM}) {
        IDirect3DTexture8 *texture = nullptr;
        ASSERT_EQ(device_->CreateTexture(128, 128, 1, 0, D3DFMT_A8R8G8B8, pool, &texture), D3D_OK);
        IDirect3DSurface8 *surface = nullptr;
        ASSERT_EQ(texture->GetSurfaceLevel(0, &surface), D3D_OK);
        D3DLOCKED_RECT lr;
        ASSERT_EQ(surface->LockRect(&lr, nullptr, 0), D3D_OK);
        EXPECT_EQ(surface->UnlockRect(), D3D_OK);
        EXPECT_EQ(surface->UnlockRect(), D3D_OK) << "pool " << pool;

        ASSERT_EQ(texture->LockRect(0, &lr, nullptr, 0), D3D_OK);
        lr.pBits = kSentinel;
        lr.Pitch = 1;
        EXPECT_EQ(texture->LockRect(0, &lr, nullptr, 0), D3DERR_INVALIDCALL);
        EXPECT_EQ(lr.pBits, kSentinel);
        EXPECT_EQ(lr.Pitch, 1);
        EXPECT_EQ(surface->LockRect(&lr, nullptr, 0), D3DERR_INVALIDCALL);
        EXPECT_EQ(texture->UnlockRect(0), D3D_OK);
        EXPECT_EQ(texture->UnlockRect(0), D3D_OK) << "pool " << pool;
        surface->Release();
        texture->Release();
    }
}

// ------------------------------------------------------------ Create* out pointers

// Wine d3d8 device.c test_format_unknown: with D3DFMT_UNKNOWN, CreateRenderTarget,
// CreateDepthStencilSurface and CreateTexture return D3DERR_INVALIDCALL and leave
// the out pointer as it was; CreateImageSurface returns D3DERR_INVALIDCALL and
// writes NULL. (For a format the device does not support, as Wine's P8 rows,
// all of them write NULL.)
// Mutation caught: writing NULL before the D3DFMT_UNKNOWN check (the old order).
TEST_F(ConformanceTest, Wine_d3d8_device_test_format_unknown)
{
    wine_origin("device.c", "test_format_unknown");
    void *iface = kSentinel;
    EXPECT_EQ(device_->CreateRenderTarget(64, 64, D3DFMT_UNKNOWN, D3DMULTISAMPLE_NONE, FALSE,
                                          reinterpret_cast<IDirect3DSurface8 **>(&iface)),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(iface, kSentinel);
    iface = kSentinel;
    EXPECT_EQ(device_->CreateDepthStencilSurface(64, 64, D3DFMT_UNKNOWN, D3DMULTISAMPLE_NONE,
                                                 reinterpret_cast<IDirect3DSurface8 **>(&iface)),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(iface, kSentinel);
    iface = kSentinel;
    EXPECT_EQ(device_->CreateImageSurface(64, 64, D3DFMT_UNKNOWN, reinterpret_cast<IDirect3DSurface8 **>(&iface)),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(iface, nullptr);
    iface = kSentinel;
    EXPECT_EQ(device_->CreateTexture(64, 64, 1, 0, D3DFMT_UNKNOWN, D3DPOOL_DEFAULT,
                                     reinterpret_cast<IDirect3DTexture8 **>(&iface)),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(iface, kSentinel);

    // P8 is not supported here: every Create* writes NULL.
    iface = kSentinel;
    EXPECT_EQ(device_->CreateRenderTarget(64, 64, D3DFMT_P8, D3DMULTISAMPLE_NONE, FALSE,
                                          reinterpret_cast<IDirect3DSurface8 **>(&iface)),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(iface, nullptr);
    iface = kSentinel;
    EXPECT_EQ(device_->CreateDepthStencilSurface(64, 64, D3DFMT_P8, D3DMULTISAMPLE_NONE,
                                                 reinterpret_cast<IDirect3DSurface8 **>(&iface)),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(iface, nullptr);
    iface = kSentinel;
    EXPECT_EQ(device_->CreateTexture(64, 64, 1, 0, D3DFMT_P8, D3DPOOL_DEFAULT,
                                     reinterpret_cast<IDirect3DTexture8 **>(&iface)),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(iface, nullptr);
}

}  // namespace
