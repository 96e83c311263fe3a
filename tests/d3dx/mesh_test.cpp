// ID3DXMesh and the d3dx8mesh.h functions through the public API, on the GL
// device. Expected values are native D3DX's where Wine's d3dx9 mesh tests
// record them (error codes, GetFVFVertexSize, IntersectTri, the bound probes,
// bounding volumes, GenerateAdjacency, the point-rep conversions); the rest
// are worked out by hand in each test.
#include <d3dx8.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <vector>

#include "test_device.h"

using d3dx_compat_test::DeviceTest;
using d3dx_compat_test::refcount;

namespace {

constexpr DWORD kNo = 0xffffffffu;

struct PNC {  // D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE
    float x, y, z, nx, ny, nz;
    DWORD color;
};
constexpr DWORD kFvfPNC = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE;

class D3dxMesh : public DeviceTest {
protected:
    // A mesh with the given vertices (positions; normal +z) and 32- or 16-bit indices.
    ID3DXMesh *make(const std::vector<D3DXVECTOR3> &pos, const std::vector<DWORD> &idx, DWORD options = 0,
                    const std::vector<DWORD> &attributes = {})
    {
        ID3DXMesh *m = nullptr;
        EXPECT_EQ(D3DXCreateMeshFVF(DWORD(idx.size() / 3), DWORD(pos.size()), options, kFvfPNC, device_, &m),
                  D3D_OK);
        if (!m) return nullptr;
        BYTE *p = nullptr;
        EXPECT_EQ(m->LockVertexBuffer(0, &p), D3D_OK);
        PNC *v = reinterpret_cast<PNC *>(p);
        for (size_t k = 0; k < pos.size(); ++k) v[k] = {pos[k].x, pos[k].y, pos[k].z, 0, 0, 1, 0xff000000u | DWORD(k)};
        m->UnlockVertexBuffer();
        EXPECT_EQ(m->LockIndexBuffer(0, &p), D3D_OK);
        for (size_t k = 0; k < idx.size(); ++k) {
            if (options & D3DXMESH_32BIT)
                reinterpret_cast<DWORD *>(p)[k] = idx[k];
            else
                reinterpret_cast<WORD *>(p)[k] = WORD(idx[k]);
        }
        m->UnlockIndexBuffer();
        if (!attributes.empty()) {
            DWORD *a = nullptr;
            EXPECT_EQ(m->LockAttributeBuffer(0, &a), D3D_OK);
            std::copy(attributes.begin(), attributes.end(), a);
            m->UnlockAttributeBuffer();
        }
        return m;
    }
    static std::vector<DWORD> indices(ID3DXMesh *m)
    {
        BYTE *p = nullptr;
        std::vector<DWORD> out(m->GetNumFaces() * 3);
        if (m->LockIndexBuffer(D3DLOCK_READONLY, &p) != D3D_OK) return out;
        for (size_t k = 0; k < out.size(); ++k)
            out[k] = (m->GetOptions() & D3DXMESH_32BIT) ? reinterpret_cast<DWORD *>(p)[k]
                                                         : reinterpret_cast<WORD *>(p)[k];
        m->UnlockIndexBuffer();
        return out;
    }
    static std::vector<PNC> vertices(ID3DXMesh *m)
    {
        BYTE *p = nullptr;
        std::vector<PNC> out(m->GetNumVertices());
        if (m->LockVertexBuffer(D3DLOCK_READONLY, &p) != D3D_OK) return out;
        std::memcpy(out.data(), p, out.size() * sizeof(PNC));
        m->UnlockVertexBuffer();
        return out;
    }
};

TEST_F(D3dxMesh, CreateMeshFVFInvalidCalls)
{
    ID3DXMesh *m = nullptr;
    EXPECT_EQ(D3DXCreateMeshFVF(0, 0, 0, 0, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateMeshFVF(1, 3, D3DXMESH_MANAGED, D3DFVF_XYZ | D3DFVF_NORMAL, nullptr, &m), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateMeshFVF(0, 3, D3DXMESH_MANAGED, D3DFVF_XYZ | D3DFVF_NORMAL, device_, &m), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateMeshFVF(1, 0, D3DXMESH_MANAGED, D3DFVF_XYZ | D3DFVF_NORMAL, device_, &m), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateMeshFVF(1, 3, D3DXMESH_MANAGED, 0xdeadbeef, device_, &m), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateMeshFVF(1, 3, D3DXMESH_MANAGED, D3DFVF_XYZ | D3DFVF_NORMAL, device_, nullptr),
              D3DERR_INVALIDCALL);
    // Not a D3DXMESH_* bit; VB_SHARE outside a clone; 16-bit indices cannot address 65537 vertices.
    EXPECT_EQ(D3DXCreateMeshFVF(1, 3, 0x00800000, D3DFVF_XYZ, device_, &m), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateMeshFVF(1, 3, D3DXMESH_VB_SHARE, D3DFVF_XYZ, device_, &m), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateMeshFVF(1, 65537, 0, D3DFVF_XYZ, device_, &m), D3DERR_INVALIDCALL);
    EXPECT_EQ(m, nullptr);
    ASSERT_EQ(D3DXCreateMeshFVF(1, 65537, D3DXMESH_32BIT | D3DXMESH_SYSTEMMEM, D3DFVF_XYZ, device_, &m), D3D_OK);
    m->Release();
    ASSERT_EQ(D3DXCreateMeshFVF(1, 3, 0, D3DFVF_XYZ | D3DFVF_NORMAL, device_, &m), D3D_OK);
    m->Release();
}

// What a mesh reports and the buffers it made. Mutations caught: VB_SYSTEMMEM
// not overriding VB_MANAGED, a WRITEONLY/DYNAMIC flag not passed on, 32-bit
// indices without D3DXMESH_32BIT.
TEST_F(D3dxMesh, OptionsMapToPoolsUsagesAndIndexFormat)
{
    ID3DXMesh *m = nullptr;
    ASSERT_EQ(D3DXCreateMeshFVF(2, 4, D3DXMESH_MANAGED, D3DFVF_XYZ | D3DFVF_NORMAL, device_, &m), D3D_OK);
    EXPECT_EQ(m->GetOptions(), DWORD(D3DXMESH_MANAGED));
    EXPECT_EQ(m->GetFVF(), DWORD(D3DFVF_XYZ | D3DFVF_NORMAL));
    EXPECT_EQ(m->GetNumFaces(), 2u);
    EXPECT_EQ(m->GetNumVertices(), 4u);
    IDirect3DVertexBuffer8 *vb = nullptr;
    IDirect3DIndexBuffer8 *ib = nullptr;
    ASSERT_EQ(m->GetVertexBuffer(&vb), D3D_OK);
    ASSERT_EQ(m->GetIndexBuffer(&ib), D3D_OK);
    D3DVERTEXBUFFER_DESC vd;
    D3DINDEXBUFFER_DESC id;
    vb->GetDesc(&vd);
    ib->GetDesc(&id);
    EXPECT_EQ(vd.Pool, D3DPOOL_MANAGED);
    EXPECT_EQ(vd.Usage, 0u);
    EXPECT_EQ(vd.Size, 4u * 24u);
    EXPECT_EQ(id.Format, D3DFMT_INDEX16);
    EXPECT_EQ(id.Size, 2u * 3u * 2u);
    vb->Release();
    ib->Release();
    EXPECT_EQ(m->GetVertexBuffer(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(m->GetDevice(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(m->GetDeclaration(nullptr), D3DERR_INVALIDCALL);
    m->Release();

    const DWORD opts = D3DXMESH_32BIT | D3DXMESH_VB_SYSTEMMEM | D3DXMESH_VB_MANAGED | D3DXMESH_VB_WRITEONLY |
                       D3DXMESH_IB_DYNAMIC;
    ASSERT_EQ(D3DXCreateMeshFVF(1, 3, opts, D3DFVF_XYZ, device_, &m), D3D_OK);
    m->GetVertexBuffer(&vb);
    m->GetIndexBuffer(&ib);
    vb->GetDesc(&vd);
    ib->GetDesc(&id);
    EXPECT_EQ(vd.Pool, D3DPOOL_SYSTEMMEM);
    EXPECT_EQ(vd.Usage, DWORD(D3DUSAGE_WRITEONLY));
    EXPECT_EQ(id.Pool, D3DPOOL_DEFAULT);
    EXPECT_EQ(id.Usage, DWORD(D3DUSAGE_DYNAMIC));
    EXPECT_EQ(id.Format, D3DFMT_INDEX32);
    EXPECT_EQ(id.Size, 12u);
    vb->Release();
    ib->Release();
    m->Release();
}

// Mutations caught: a mesh that does not hold its device, GetDevice without
// AddRef, a clone on another device not holding that one.
TEST_F(D3dxMesh, MeshHoldsItsDeviceUntilReleased)
{
    const ULONG before = refcount(device_);
    ID3DXMesh *m = nullptr;
    ASSERT_EQ(D3DXCreateMeshFVF(1, 3, D3DXMESH_MANAGED, D3DFVF_XYZ, device_, &m), D3D_OK);
    const ULONG with_mesh = refcount(device_);
    EXPECT_GT(with_mesh, before);
    IDirect3DDevice8 *got = nullptr;
    ASSERT_EQ(m->GetDevice(&got), D3D_OK);
    EXPECT_EQ(got, device_);
    EXPECT_EQ(refcount(device_), with_mesh + 1);
    got->Release();
    EXPECT_EQ(refcount(m), 1u);
    ID3DXMesh *clone = nullptr;
    ASSERT_EQ(m->CloneMeshFVF(D3DXMESH_MANAGED, D3DFVF_XYZ, device_, &clone), D3D_OK);
    EXPECT_EQ(m->Release(), 0u);
    EXPECT_GT(refcount(device_), before);  // the clone still holds it
    EXPECT_EQ(clone->Release(), 0u);
    EXPECT_EQ(refcount(device_), before);
    // QueryInterface answers for the mesh interfaces only.
    ASSERT_EQ(D3DXCreateMeshFVF(1, 3, 0, D3DFVF_XYZ, device_, &m), D3D_OK);
    void *q = nullptr;
    EXPECT_EQ(m->QueryInterface(IID_ID3DXBaseMesh, &q), S_OK);
    static_cast<IUnknown *>(q)->Release();
    EXPECT_EQ(m->QueryInterface(IID_ID3DXBuffer, &q), E_NOINTERFACE);
    m->Release();
}

TEST_F(D3dxMesh, Buffer)
{
    ID3DXBuffer *b = nullptr;
    EXPECT_EQ(D3DXCreateBuffer(16, nullptr), D3DERR_INVALIDCALL);
    ASSERT_EQ(D3DXCreateBuffer(16, &b), D3D_OK);
    EXPECT_EQ(b->GetBufferSize(), 16u);
    const BYTE *p = static_cast<const BYTE *>(b->GetBufferPointer());
    ASSERT_NE(p, nullptr);
    for (int k = 0; k < 16; ++k) EXPECT_EQ(p[k], 0) << "buffers start zeroed";
    EXPECT_EQ(b->Release(), 0u);
}

// Sizes from Wine's D3DXGetFVFVertexSize test (the D3D8 FVFs among them).
// Mutation caught: texture coordinate formats decoded with the wrong bit pairs.
TEST_F(D3dxMesh, FVFVertexSize)
{
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ), 12u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZB3), 24u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZB5), 32u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_NORMAL), 24u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_DIFFUSE), 16u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE1(0)), 16u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_TEX2 | D3DFVF_TEXCOORDSIZE1(0) | D3DFVF_TEXCOORDSIZE1(1)), 20u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE2(0)), 20u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_TEX8), 76u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE3(0)), 24u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_TEX4 | D3DFVF_TEXCOORDSIZE3(0) | D3DFVF_TEXCOORDSIZE3(1) |
                                   D3DFVF_TEXCOORDSIZE3(2) | D3DFVF_TEXCOORDSIZE3(3)),
              60u);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZ | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE4(0)), 28u);
    DWORD all4 = 0;
    for (int k = 0; k < 8; ++k) all4 |= D3DFVF_TEXCOORDSIZE4(k);
    EXPECT_EQ(D3DXGetFVFVertexSize(D3DFVF_XYZB5 | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_SPECULAR | D3DFVF_TEX8 |
                                   all4),
              180u);
}

// D3D8 declarators: the FVF's registers in FVF order on stream 0.
// Mutations caught: texture sizes mapped to the wrong D3DVSDT, the
// UBYTE4 index counted as a weight, out-of-order registers accepted.
TEST_F(D3dxMesh, DeclaratorsRoundTripFVFs)
{
    const DWORD fvfs[] = {D3DFVF_XYZ,
                          D3DFVF_XYZ | D3DFVF_NORMAL,
                          D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR,
                          D3DFVF_XYZB2 | D3DFVF_NORMAL | D3DFVF_TEX1,
                          D3DFVF_XYZB3 | D3DFVF_LASTBETA_UBYTE4 | D3DFVF_PSIZE,
                          D3DFVF_XYZ | D3DFVF_TEX4 | D3DFVF_TEXCOORDSIZE1(0) | D3DFVF_TEXCOORDSIZE3(1) |
                              D3DFVF_TEXCOORDSIZE2(2) | D3DFVF_TEXCOORDSIZE4(3)};
    for (DWORD fvf : fvfs) {
        DWORD decl[MAX_FVF_DECL_SIZE];
        ASSERT_EQ(D3DXDeclaratorFromFVF(fvf, decl), D3D_OK) << std::hex << fvf;
        DWORD back = 0;
        ASSERT_EQ(D3DXFVFFromDeclarator(decl, &back), D3D_OK) << std::hex << fvf;
        EXPECT_EQ(back, fvf);
    }
    DWORD decl[MAX_FVF_DECL_SIZE];
    ASSERT_EQ(D3DXDeclaratorFromFVF(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1, decl), D3D_OK);
    const DWORD want[] = {D3DVSD_STREAM(0), D3DVSD_REG(D3DVSDE_POSITION, D3DVSDT_FLOAT3),
                          D3DVSD_REG(D3DVSDE_NORMAL, D3DVSDT_FLOAT3), D3DVSD_REG(D3DVSDE_TEXCOORD0, D3DVSDT_FLOAT2),
                          D3DVSD_END()};
    for (int k = 0; k < 5; ++k) EXPECT_EQ(decl[k], want[k]) << k;
    EXPECT_EQ(D3DXDeclaratorFromFVF(0xdeadbeef, decl), D3DERR_INVALIDCALL);

    DWORD fvf = 0;
    const DWORD normal_first[] = {D3DVSD_STREAM(0), D3DVSD_REG(D3DVSDE_NORMAL, D3DVSDT_FLOAT3),
                                  D3DVSD_REG(D3DVSDE_POSITION, D3DVSDT_FLOAT3), D3DVSD_END()};
    EXPECT_EQ(D3DXFVFFromDeclarator(normal_first, &fvf), D3DERR_INVALIDCALL);
    const DWORD two_streams[] = {D3DVSD_STREAM(0), D3DVSD_REG(D3DVSDE_POSITION, D3DVSDT_FLOAT3), D3DVSD_STREAM(1),
                                 D3DVSD_REG(D3DVSDE_NORMAL, D3DVSDT_FLOAT3), D3DVSD_END()};
    EXPECT_EQ(D3DXFVFFromDeclarator(two_streams, &fvf), D3DERR_INVALIDCALL);
    const DWORD skip[] = {D3DVSD_STREAM(0), D3DVSD_REG(D3DVSDE_POSITION, D3DVSDT_FLOAT3), D3DVSD_SKIP(2),
                          D3DVSD_END()};
    EXPECT_EQ(D3DXFVFFromDeclarator(skip, &fvf), D3DERR_INVALIDCALL);
    const DWORD tex_gap[] = {D3DVSD_STREAM(0), D3DVSD_REG(D3DVSDE_POSITION, D3DVSDT_FLOAT3),
                             D3DVSD_REG(D3DVSDE_TEXCOORD1, D3DVSDT_FLOAT2), D3DVSD_END()};
    EXPECT_EQ(D3DXFVFFromDeclarator(tex_gap, &fvf), D3DERR_INVALIDCALL);

    // D3DXCreateMesh takes such a declarator; GetDeclaration gives it back.
    ID3DXMesh *m = nullptr;
    EXPECT_EQ(D3DXCreateMesh(1, 3, D3DXMESH_MANAGED, nullptr, device_, &m), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateMesh(1, 3, D3DXMESH_MANAGED, skip, device_, &m), D3DERR_INVALIDCALL);
    ASSERT_EQ(D3DXCreateMesh(1, 3, D3DXMESH_MANAGED, want, device_, &m), D3D_OK);
    EXPECT_EQ(m->GetFVF(), DWORD(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1));
    DWORD got[MAX_FVF_DECL_SIZE];
    ASSERT_EQ(m->GetDeclaration(got), D3D_OK);
    for (int k = 0; k < 5; ++k) EXPECT_EQ(got[k], want[k]) << k;
    m->Release();
}

// Wine's D3DXIntersectTri cases. Mutations caught: u and v swapped, the
// distance normalized by |dir|, the negative half of the ray accepted,
// coplanar rays counted as hits.
TEST_F(D3dxMesh, IntersectTri)
{
    D3DXVECTOR3 v[3] = {{1, 0, 0}, {2, 0, 0}, {1, 1, 0}};
    D3DXVECTOR3 pos(-14.5f, -23.75f, -32.0f), dir(2, 3, 4);
    float u = 0, vv = 0, d = 0;
    EXPECT_TRUE(D3DXIntersectTri(&v[0], &v[1], &v[2], &pos, &dir, &u, &vv, &d));
    EXPECT_NEAR(u, 0.5f, 1e-4f);
    EXPECT_NEAR(vv, 0.25f, 1e-4f);
    EXPECT_NEAR(d, 8.0f, 1e-4f);
    EXPECT_TRUE(D3DXIntersectTri(&v[0], &v[1], &v[2], &pos, &dir, nullptr, nullptr, nullptr));
    // Reversed winding still hits (no culling).
    D3DXVECTOR3 r[3] = {{1, 1, 0}, {2, 0, 0}, {1, 0, 0}};
    EXPECT_TRUE(D3DXIntersectTri(&r[0], &r[1], &r[2], &pos, &dir, &u, &vv, &d));
    EXPECT_NEAR(u, 0.5f, 1e-4f);
    EXPECT_NEAR(vv, 0.25f, 1e-4f);
    D3DXVECTOR3 t[3] = {{1, 1, -1}, {2, 0, -0.5f}, {1, 0, 0}};
    EXPECT_TRUE(D3DXIntersectTri(&t[0], &t[1], &t[2], &pos, &dir, &u, &vv, &d));
    EXPECT_NEAR(u, 0.375f, 1e-4f);
    EXPECT_NEAR(vv, 0.5625f, 1e-4f);
    EXPECT_NEAR(d, 7.9375f, 1e-4f);
    D3DXVECTOR3 behind(17.5f, 24.25f, 32.0f);
    EXPECT_FALSE(D3DXIntersectTri(&v[0], &v[1], &v[2], &behind, &dir, &u, &vv, &d));
    D3DXVECTOR3 c[3] = {{4, 0, 0}, {6, 0, 0}, {4, 2, 0}}, cpos(1, 1, 0), cdir(1, 0, 0);
    EXPECT_FALSE(D3DXIntersectTri(&c[0], &c[1], &c[2], &cpos, &cdir, &u, &vv, &d));
}

// Wine's bound probe cases. Mutations caught: the box test ignoring the ray's
// direction, edges excluded, the sphere test accepting rays pointing away.
TEST_F(D3dxMesh, BoundProbes)
{
    D3DXVECTOR3 lo(-3, -2, -1), hi(7, 8, 9), pos(5, 5, 11), dir(-4, -5, -6);
    EXPECT_TRUE(D3DXBoxBoundProbe(&lo, &hi, &pos, &dir));
    dir = D3DXVECTOR3(4, 5, 6);
    EXPECT_FALSE(D3DXBoxBoundProbe(&lo, &hi, &pos, &dir));
    pos = D3DXVECTOR3(-4, 1, -2);
    EXPECT_TRUE(D3DXBoxBoundProbe(&lo, &hi, &pos, &dir));
    lo = hi = D3DXVECTOR3(1, 0, 0);
    pos = D3DXVECTOR3(0, 1, 0);
    dir = D3DXVECTOR3(0, 3, 0);
    EXPECT_FALSE(D3DXBoxBoundProbe(&lo, &hi, &pos, &dir));
    lo = D3DXVECTOR3(1, 2, 3), hi = D3DXVECTOR3(10, 15, 20), pos = D3DXVECTOR3(3, 7, -6), dir = D3DXVECTOR3(7, 8, 9);
    EXPECT_TRUE(D3DXBoxBoundProbe(&lo, &hi, &pos, &dir));
    lo = D3DXVECTOR3(0, 0, 0), hi = D3DXVECTOR3(1, 1, 1), pos = D3DXVECTOR3(-3, 0, 0), dir = D3DXVECTOR3(0, 1, 0);
    EXPECT_FALSE(D3DXBoxBoundProbe(&lo, &hi, &pos, &dir));
    dir = D3DXVECTOR3(1, 0, 0);
    EXPECT_TRUE(D3DXBoxBoundProbe(&lo, &hi, &pos, &dir));  // along an edge

    const D3DXVECTOR3 centre(1, 2, 3);
    const float radius = std::sqrt(77.0f);
    dir = D3DXVECTOR3(2, -4, 2);
    pos = D3DXVECTOR3(5, 5, 9);
    EXPECT_TRUE(D3DXSphereBoundProbe(&centre, radius, &pos, &dir));
    pos = D3DXVECTOR3(45, -75, 49);
    EXPECT_FALSE(D3DXSphereBoundProbe(&centre, radius, &pos, &dir));
    pos = D3DXVECTOR3(5, 11, 9);
    EXPECT_FALSE(D3DXSphereBoundProbe(&centre, radius, &pos, &dir));
}

// Wine's bounding box / sphere cases (DX8 takes an FVF where DX9 takes a stride).
// Mutations caught: the centre as the box centre instead of the mean, the
// first vertex skipped, NumVertices read one short.
TEST_F(D3dxMesh, BoundingBoxAndSphere)
{
    D3DXVECTOR3 v[5] = {{2.0f, 5.9f, -1.2f}, {-1.87f, 7.9f, 7.4f}, {7.43f, -0.9f, 11.9f}, {-6.92f, 6.3f, -3.8f},
                        {11.4f, -8.1f, 4.5f}};
    D3DXVECTOR3 lo, hi, c;
    float r = 0;
    ASSERT_EQ(D3DXComputeBoundingBox(v, 5, D3DFVF_XYZ, &lo, &hi), D3D_OK);
    EXPECT_NEAR(lo.x, -6.92f, 1e-4f); EXPECT_NEAR(lo.y, -8.1f, 1e-4f); EXPECT_NEAR(lo.z, -3.8f, 1e-4f);
    EXPECT_NEAR(hi.x, 11.4f, 1e-4f); EXPECT_NEAR(hi.y, 7.9f, 1e-4f); EXPECT_NEAR(hi.z, 11.9f, 1e-4f);
    ASSERT_EQ(D3DXComputeBoundingBox(v, 4, D3DFVF_XYZ, &lo, &hi), D3D_OK);
    EXPECT_NEAR(lo.y, -0.9f, 1e-4f); EXPECT_NEAR(hi.x, 7.43f, 1e-4f);
    ASSERT_EQ(D3DXComputeBoundingSphere(v, 5, D3DFVF_XYZ, &c, &r), D3D_OK);
    EXPECT_NEAR(c.x, 2.408f, 1e-4f); EXPECT_NEAR(c.y, 2.22f, 1e-4f); EXPECT_NEAR(c.z, 3.76f, 1e-4f);
    EXPECT_NEAR(r, 13.707883f, 1e-4f);
    D3DXVECTOR3 w[2] = {{1, 1, 1}, {9, 9, 9}};
    ASSERT_EQ(D3DXComputeBoundingSphere(w, 2, D3DFVF_XYZ, &c, &r), D3D_OK);
    EXPECT_NEAR(r, 6.928203f, 1e-4f);
    EXPECT_NEAR(c.x, 5.0f, 1e-4f);
    // The FVF gives the stride: positions every 24 bytes with a normal between.
    float pn[2][6] = {{1, 1, 1, 0, 0, 1}, {9, 9, 9, 0, 0, 1}};
    ASSERT_EQ(D3DXComputeBoundingBox(pn, 2, D3DFVF_XYZ | D3DFVF_NORMAL, &lo, &hi), D3D_OK);
    EXPECT_EQ(hi.x, 9.0f);
    EXPECT_EQ(D3DXComputeBoundingBox(nullptr, 5, D3DFVF_XYZ, &lo, &hi), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXComputeBoundingBox(v, 5, D3DFVF_XYZ, nullptr, &hi), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXComputeBoundingBox(v, 5, D3DFVF_XYZ, &lo, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXComputeBoundingSphere(nullptr, 5, D3DFVF_XYZ, &c, &r), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXComputeBoundingSphere(v, 5, D3DFVF_XYZ, nullptr, &r), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXComputeBoundingSphere(v, 5, D3DFVF_XYZ, &c, nullptr), D3DERR_INVALIDCALL);
}

// Wine's GenerateAdjacency cases. Mutations caught: epsilon compared with <=,
// per-axis deltas instead of distance, same-winding edges joined, epsilon 0
// joining by index only.
TEST_F(D3dxMesh, GenerateAdjacency)
{
    const std::vector<D3DXVECTOR3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const std::vector<D3DXVECTOR3> split = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const std::vector<D3DXVECTOR3> lifted = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0.25f}, {1, 1, 0.25f}, {0, 1, 0.25f}};
    const std::vector<D3DXVECTOR3> diag = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0.25f, 0.25f}, {1, 1.25f, 0.25f},
                                           {0, 1.25f, 0.25f}};
    const std::vector<DWORD> joined = {kNo, kNo, 1, 0, kNo, kNo}, apart(6, kNo);
    const struct {
        const std::vector<D3DXVECTOR3> *v;
        std::vector<DWORD> idx;
        float eps;
        const std::vector<DWORD> *want;
    } cases[] = {
        {&quad, {0, 1, 2, 0, 2, 3}, -1.0f, &joined},   {&split, {0, 1, 2, 3, 4, 5}, -1.0f, &apart},
        {&split, {0, 1, 2, 3, 4, 5}, 0.0f, &joined},   {&lifted, {0, 1, 2, 3, 4, 5}, 0.25f, &apart},
        {&lifted, {0, 1, 2, 3, 4, 5}, 0.250001f, &joined}, {&diag, {0, 1, 2, 3, 4, 5}, 0.353f, &apart},
        {&diag, {0, 1, 2, 3, 4, 5}, 0.354f, &joined},  {&quad, {0, 1, 2, 0, 3, 2}, 0.0f, &apart},
    };
    int n = 0;
    for (const auto &c : cases) {
        ID3DXMesh *m = make(*c.v, c.idx);
        ASSERT_NE(m, nullptr);
        if (n == 0) {
            EXPECT_EQ(m->GenerateAdjacency(0.0f, nullptr), D3DERR_INVALIDCALL);
        }
        std::vector<DWORD> adj(6, 12345);
        ASSERT_EQ(m->GenerateAdjacency(c.eps, adj.data()), D3D_OK);
        EXPECT_EQ(adj, *c.want) << "case " << n;
        m->Release();
        ++n;
    }
}

// Wine's point representative meshes (both directions). Mutations caught: one
// propagation pass only (mesh 8 needs the reverse pass), the highest index
// kept instead of the lowest, a collapsed face given neighbours.
struct RepCase {
    std::vector<D3DXVECTOR3> v;
    std::vector<DWORD> idx;
    std::vector<DWORD> adjacency;
    std::vector<DWORD> reps;
};
std::vector<RepCase> rep_cases()
{
    return {
        // one face
        {{{0, 3, 0}, {2, 3, 0}, {0, 0, 0}}, {0, 1, 2}, {kNo, kNo, kNo}, {0, 1, 2}},
        // right neighbour
        {{{0, 3, 0}, {2, 3, 0}, {0, 0, 0}, {3, 3, 0}, {3, 0, 0}, {1, 0, 0}},
         {0, 1, 2, 3, 4, 5},
         {kNo, 1, kNo, kNo, kNo, 0},
         {0, 1, 2, 1, 4, 2}},
        // left neighbour
        {{{0, 3, 0}, {2, 3, 0}, {0, 0, 0}, {-1, 3, 0}, {-1, 0, 0}, {-3, 0, 0}},
         {0, 1, 2, 3, 4, 5},
         {kNo, kNo, 1, 0, kNo, kNo},
         {0, 1, 2, 0, 2, 5}},
        // above
        {{{0, 3, 0}, {2, 3, 0}, {0, 0, 0}, {2, 7, 0}, {2, 4, 0}, {0, 4, 0}},
         {0, 1, 2, 3, 4, 5},
         {1, kNo, kNo, kNo, 0, kNo},
         {0, 1, 2, 3, 1, 0}},
        // gap in the mesh
        {{{0, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {0.1f, 1, 0}, {2.1f, 1, 0}, {1.1f, -1, 0}, {-1, -1.1f, 0},
          {1, -1.1f, 0}, {0, -3.1f, 0}, {1.1f, -1.1f, 0}, {2.1f, -3.1f, 0}, {0.1f, -3.1f, 0}, {1.2f, -1.1f, 0},
          {3.2f, -1.1f, 0}, {2.2f, -3.1f, 0}, {2.2f, 1, 0}, {3.2f, -1, 0}, {1.2f, -1, 0}},
         {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17},
         {kNo, 2, kNo, kNo, 5, kNo, 0, kNo, kNo, 4, kNo, kNo, 5, kNo, 3, kNo, 4, 1},
         {0, 1, 2, 3, 4, 5, 2, 1, 8, 5, 10, 11, 5, 13, 10, 4, 13, 5}},
        // indices re-ordered
        {{{0, 3, 0}, {2, 3, 0}, {0, 0, 0}, {3, 3, 0}, {3, 0, 0}, {1, 0, 0}, {4, 3, 0}, {6, 0, 0}, {4, 0, 0}},
         {0, 1, 2, 6, 7, 8, 3, 4, 5},
         {kNo, 1, kNo, 2, kNo, 0, kNo, kNo, 1},
         {0, 1, 2, 1, 4, 5, 1, 5, 2}},
        // re-ordered with a double replacement
        {{{0, 3, 0}, {2, 3, 0}, {0, 0, 0}, {4, -4, 0}, {6, -4, 0}, {4, -7, 0}, {4, 3, 0}, {6, 0, 0}, {4, 0, 0},
          {3, 3, 0}, {3, 0, 0}, {1, 0, 0}},
         {0, 1, 2, 9, 10, 11, 6, 7, 8, 3, 4, 5},
         {kNo, 1, kNo, 2, kNo, 0, kNo, 3, 1, 2, kNo, kNo},
         {0, 1, 2, 3, 4, 5, 1, 4, 3, 1, 3, 2}},
        // shared vertices
        {{{0, 3, 0}, {2, 3, 0}, {0, 0, 0}, {2, 0, 0}}, {0, 1, 2, 1, 3, 2}, {kNo, 1, kNo, kNo, kNo, 0}, {0, 1, 2, 3}},
    };
}

TEST_F(D3dxMesh, ConvertAdjacencyToPointReps)
{
    int n = 0;
    for (const RepCase &c : rep_cases()) {
        for (DWORD options : {DWORD(D3DXMESH_32BIT | D3DXMESH_SYSTEMMEM), DWORD(D3DXMESH_SYSTEMMEM)}) {
            ID3DXMesh *m = make(c.v, c.idx, options);
            ASSERT_NE(m, nullptr);
            std::vector<DWORD> reps(c.v.size(), 12345);
            ASSERT_EQ(m->ConvertAdjacencyToPointReps(c.adjacency.data(), reps.data()), D3D_OK);
            EXPECT_EQ(reps, c.reps) << "case " << n << (options & D3DXMESH_32BIT ? " 32-bit" : " 16-bit");
            if (n == 0) {
                EXPECT_EQ(m->ConvertAdjacencyToPointReps(c.adjacency.data(), nullptr), D3DERR_INVALIDCALL);
                EXPECT_EQ(m->ConvertAdjacencyToPointReps(nullptr, nullptr), D3DERR_INVALIDCALL);
            }
            m->Release();
        }
        ++n;
    }
}

TEST_F(D3dxMesh, ConvertPointRepsToAdjacency)
{
    int n = 0;
    for (const RepCase &c : rep_cases()) {
        ID3DXMesh *m = make(c.v, c.idx, D3DXMESH_32BIT | D3DXMESH_SYSTEMMEM);
        ASSERT_NE(m, nullptr);
        std::vector<DWORD> adj(c.idx.size(), 12345);
        ASSERT_EQ(m->ConvertPointRepsToAdjacency(c.reps.data(), adj.data()), D3D_OK);
        EXPECT_EQ(adj, c.adjacency) << "case " << n;
        // NULL point reps: every vertex its own; only the shared-vertex mesh has neighbours.
        ASSERT_EQ(m->ConvertPointRepsToAdjacency(nullptr, adj.data()), D3D_OK);
        const bool shares = c.v.size() == 4 && c.idx.size() == 6;
        EXPECT_EQ(adj, shares ? c.adjacency : std::vector<DWORD>(c.idx.size(), kNo)) << "case " << n;
        EXPECT_EQ(m->ConvertPointRepsToAdjacency(c.reps.data(), nullptr), D3DERR_INVALIDCALL);
        m->Release();
        ++n;
    }
}

// Adjacency round trip through both conversions and GenerateAdjacency on a shape.
TEST_F(D3dxMesh, AdjacencyRoundTrip)
{
    ID3DXMesh *box = nullptr;
    ID3DXBuffer *adjacency = nullptr;
    ASSERT_EQ(D3DXCreateBox(device_, 1, 2, 3, &box, &adjacency), D3D_OK);
    std::vector<DWORD> reps(box->GetNumVertices()), back(box->GetNumFaces() * 3);
    ASSERT_EQ(box->ConvertAdjacencyToPointReps(static_cast<DWORD *>(adjacency->GetBufferPointer()), reps.data()),
              D3D_OK);
    // Each of the 8 corners is 3 vertices; all get the corner's lowest index.
    std::vector<DWORD> distinct = reps;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    EXPECT_EQ(distinct.size(), 8u);
    ASSERT_EQ(box->ConvertPointRepsToAdjacency(reps.data(), back.data()), D3D_OK);
    const DWORD *a = static_cast<const DWORD *>(adjacency->GetBufferPointer());
    EXPECT_TRUE(std::equal(back.begin(), back.end(), a));
    adjacency->Release();
    box->Release();
}

// Clones: the new FVF keeps positions (and what both formats have), zeroes
// what is new; indices change width; VB_SHARE shares the buffer.
// Mutations caught: components copied at the source's offsets, the attribute
// buffer not copied, 16-bit indices read as 32-bit.
TEST_F(D3dxMesh, CloneKeepsPositionsAcrossFormats)
{
    ID3DXMesh *m = make({{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}}, {0, 1, 2, 2, 1, 3}, 0, {5, 7});
    ASSERT_NE(m, nullptr);
    ID3DXMesh *c = nullptr;
    const DWORD fvf = D3DFVF_XYZ | D3DFVF_TEX1;
    ASSERT_EQ(m->CloneMeshFVF(D3DXMESH_32BIT | D3DXMESH_SYSTEMMEM, fvf, device_, &c), D3D_OK);
    EXPECT_EQ(c->GetFVF(), fvf);
    EXPECT_EQ(c->GetOptions(), DWORD(D3DXMESH_32BIT | D3DXMESH_SYSTEMMEM));
    BYTE *p = nullptr;
    ASSERT_EQ(c->LockVertexBuffer(D3DLOCK_READONLY, &p), D3D_OK);
    const float *f = reinterpret_cast<const float *>(p);
    for (int v = 0; v < 4; ++v) {
        EXPECT_EQ(f[v * 5 + 0], float(3 * v + 1));
        EXPECT_EQ(f[v * 5 + 1], float(3 * v + 2));
        EXPECT_EQ(f[v * 5 + 2], float(3 * v + 3));
        EXPECT_EQ(f[v * 5 + 3], 0.0f);
        EXPECT_EQ(f[v * 5 + 4], 0.0f);
    }
    c->UnlockVertexBuffer();
    EXPECT_EQ(indices(c), (std::vector<DWORD>{0, 1, 2, 2, 1, 3}));
    DWORD *attr = nullptr;
    ASSERT_EQ(c->LockAttributeBuffer(D3DLOCK_READONLY, &attr), D3D_OK);
    EXPECT_EQ(attr[0], 5u);
    EXPECT_EQ(attr[1], 7u);
    c->UnlockAttributeBuffer();
    // Back to the full format through a declarator: the normal and colour are gone (zero).
    DWORD decl[MAX_FVF_DECL_SIZE];
    ASSERT_EQ(D3DXDeclaratorFromFVF(kFvfPNC, decl), D3D_OK);
    ID3DXMesh *d = nullptr;
    ASSERT_EQ(c->CloneMesh(0, decl, device_, &d), D3D_OK);
    const std::vector<PNC> dv = vertices(d);
    EXPECT_EQ(dv[3].x, 10.0f);
    EXPECT_EQ(dv[3].nz, 0.0f);
    EXPECT_EQ(dv[3].color, 0u);
    EXPECT_EQ(indices(d), (std::vector<DWORD>{0, 1, 2, 2, 1, 3}));
    // Components at other offsets: the colour (24 -> 12) and the normal (XYZ -> XYZRHW: 12 -> 16).
    ID3DXMesh *e = nullptr;
    ASSERT_EQ(m->CloneMeshFVF(0, D3DFVF_XYZ | D3DFVF_DIFFUSE, device_, &e), D3D_OK);
    ASSERT_EQ(e->LockVertexBuffer(D3DLOCK_READONLY, &p), D3D_OK);
    EXPECT_EQ(reinterpret_cast<const DWORD *>(p + 16)[3], 0xff000001u) << "vertex 1's colour";
    e->UnlockVertexBuffer();
    e->Release();
    ASSERT_EQ(m->CloneMeshFVF(0, D3DFVF_XYZRHW | D3DFVF_NORMAL, device_, &e), D3D_OK);
    ASSERT_EQ(e->LockVertexBuffer(D3DLOCK_READONLY, &p), D3D_OK);
    f = reinterpret_cast<const float *>(p);
    EXPECT_EQ(f[7 + 3], 0.0f) << "vertex 1's rhw is new: zero";
    EXPECT_EQ(f[7 + 6], 1.0f) << "vertex 1's normal z";
    e->UnlockVertexBuffer();
    e->Release();
    // VB_SHARE: same buffer; refused with another FVF.
    ID3DXMesh *s = nullptr;
    EXPECT_EQ(m->CloneMeshFVF(D3DXMESH_VB_SHARE, fvf, device_, &s), D3DERR_INVALIDCALL);
    ASSERT_EQ(m->CloneMeshFVF(D3DXMESH_VB_SHARE | D3DXMESH_32BIT, kFvfPNC, device_, &s), D3D_OK);
    IDirect3DVertexBuffer8 *a = nullptr, *b = nullptr;
    m->GetVertexBuffer(&a);
    s->GetVertexBuffer(&b);
    EXPECT_EQ(a, b);
    a->Release();
    b->Release();
    s->Release();
    EXPECT_EQ(m->CloneMeshFVF(0, fvf, nullptr, &s), D3DERR_INVALIDCALL);
    EXPECT_EQ(s, nullptr);
    EXPECT_EQ(m->CloneMeshFVF(0, fvf, device_, nullptr), D3DERR_INVALIDCALL);
    d->Release();
    c->Release();
    m->Release();
}

// OptimizeInplace(ATTRSORT): faces stably sorted by attribute, one range per
// id, vertices renumbered per range with shared vertices split.
// Mutations caught: an unstable sort, ranges not contiguous in vertices,
// VertexCount off by one, the face remap given old -> new.
TEST_F(D3dxMesh, OptimizeAttrSortBuildsTheAttributeTable)
{
    // Four faces, attributes 1 0 1 0; faces 0 and 1 share vertices 1 and 2.
    ID3DXMesh *m = make({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}},
                        {0, 1, 2, 2, 1, 3, 1, 4, 3, 3, 4, 5}, 0, {1, 0, 1, 0});
    ASSERT_NE(m, nullptr);
    DWORD size = 99;
    ASSERT_EQ(m->GetAttributeTable(nullptr, &size), D3D_OK);
    EXPECT_EQ(size, 0u);
    DWORD remap[4];
    ID3DXBuffer *vremap = nullptr;
    ASSERT_EQ(m->OptimizeInplace(D3DXMESHOPT_ATTRSORT, nullptr, nullptr, remap, &vremap), D3D_OK);
    EXPECT_EQ(std::vector<DWORD>(remap, remap + 4), (std::vector<DWORD>{1, 3, 0, 2}));
    ASSERT_EQ(m->GetAttributeTable(nullptr, &size), D3D_OK);
    ASSERT_EQ(size, 2u);
    D3DXATTRIBUTERANGE t[2];
    ASSERT_EQ(m->GetAttributeTable(t, &size), D3D_OK);
    // Range 0: old faces 1, 3 use old vertices {1,2,3} and {3,4,5} -> new 0..4.
    EXPECT_EQ(t[0].AttribId, 0u); EXPECT_EQ(t[0].FaceStart, 0u); EXPECT_EQ(t[0].FaceCount, 2u);
    EXPECT_EQ(t[0].VertexStart, 0u); EXPECT_EQ(t[0].VertexCount, 5u);
    // Range 1: old faces 0, 2 use {0,1,2} and {1,4,3} -> {0,1,2,3,4}, new 5..9 (1..4 split).
    EXPECT_EQ(t[1].AttribId, 1u); EXPECT_EQ(t[1].FaceStart, 2u); EXPECT_EQ(t[1].FaceCount, 2u);
    EXPECT_EQ(t[1].VertexStart, 5u); EXPECT_EQ(t[1].VertexCount, 5u);
    EXPECT_EQ(m->GetNumVertices(), 10u);
    ASSERT_EQ(vremap->GetBufferSize(), 10u * 4u);
    const DWORD *vr = static_cast<const DWORD *>(vremap->GetBufferPointer());
    EXPECT_EQ(std::vector<DWORD>(vr, vr + 10), (std::vector<DWORD>{1, 2, 3, 4, 5, 0, 1, 2, 3, 4}));
    // The faces still draw the same triangles: positions through the new indices.
    const std::vector<DWORD> idx = indices(m);
    const std::vector<PNC> v = vertices(m);
    EXPECT_EQ(idx, (std::vector<DWORD>{1, 0, 2, 2, 3, 4, 5, 6, 7, 6, 9, 8}));
    EXPECT_EQ(v[5].x, 0.0f); EXPECT_EQ(v[9].x, 2.0f);
    DWORD *attr = nullptr;
    ASSERT_EQ(m->LockAttributeBuffer(D3DLOCK_READONLY, &attr), D3D_OK);
    EXPECT_EQ(std::vector<DWORD>(attr, attr + 4), (std::vector<DWORD>{0, 0, 1, 1}));
    m->UnlockAttributeBuffer();
    ASSERT_EQ(m->GetAttributeTable(nullptr, &size), D3D_OK);
    EXPECT_EQ(size, 2u) << "a read-only lock keeps the table";
    ASSERT_EQ(m->LockAttributeBuffer(0, &attr), D3D_OK);
    m->UnlockAttributeBuffer();
    ASSERT_EQ(m->GetAttributeTable(nullptr, &size), D3D_OK);
    EXPECT_EQ(size, 0u) << "a writable lock discards the table";
    vremap->Release();
    m->Release();
}

// ATTRSORT is stable: faces with equal ids keep their order (100 faces, ids
// (7k) mod 3). Mutation caught: std::sort instead of a stable sort.
TEST_F(D3dxMesh, OptimizeAttrSortIsStable)
{
    std::vector<D3DXVECTOR3> pos;
    std::vector<DWORD> idx, attr;
    for (DWORD f = 0; f < 100; ++f) {
        pos.insert(pos.end(), {D3DXVECTOR3(float(f), 0, 0), D3DXVECTOR3(float(f), 1, 0), D3DXVECTOR3(float(f) + 1, 0, 0)});
        idx.insert(idx.end(), {3 * f, 3 * f + 1, 3 * f + 2});
        attr.push_back((7 * f) % 3);
    }
    ID3DXMesh *m = make(pos, idx, D3DXMESH_SYSTEMMEM, attr);
    ASSERT_NE(m, nullptr);
    std::vector<DWORD> remap(100);
    ASSERT_EQ(m->OptimizeInplace(D3DXMESHOPT_ATTRSORT | D3DXMESHOPT_IGNOREVERTS, nullptr, nullptr, remap.data(), nullptr),
              D3D_OK);
    for (size_t k = 1; k < remap.size(); ++k) {
        const DWORD a = attr[remap[k - 1]], b = attr[remap[k]];
        ASSERT_LE(a, b) << k;
        if (a == b) {
            EXPECT_LT(remap[k - 1], remap[k]) << "face order within id " << a;
        }
    }
    m->Release();
}

// IGNOREVERTS: faces sorted, vertices untouched; ranges from the indices.
// COMPACT: unused vertices dropped, order kept. Optimize: a new mesh.
TEST_F(D3dxMesh, OptimizeIgnoreVertsCompactAndOptimize)
{
    const std::vector<D3DXVECTOR3> pos = {{0, 0, 0}, {9, 9, 9}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    ID3DXMesh *m = make(pos, {0, 2, 3, 3, 2, 4}, 0, {3, 2});
    ASSERT_NE(m, nullptr);
    ASSERT_EQ(m->OptimizeInplace(D3DXMESHOPT_ATTRSORT | D3DXMESHOPT_IGNOREVERTS, nullptr, nullptr, nullptr, nullptr),
              D3D_OK);
    EXPECT_EQ(m->GetNumVertices(), 5u);
    EXPECT_EQ(indices(m), (std::vector<DWORD>{3, 2, 4, 0, 2, 3}));
    D3DXATTRIBUTERANGE t[2];
    DWORD size = 0;
    m->GetAttributeTable(t, &size);
    ASSERT_EQ(size, 2u);
    EXPECT_EQ(t[0].AttribId, 2u); EXPECT_EQ(t[0].VertexStart, 2u); EXPECT_EQ(t[0].VertexCount, 3u);
    EXPECT_EQ(t[1].AttribId, 3u); EXPECT_EQ(t[1].VertexStart, 0u); EXPECT_EQ(t[1].VertexCount, 4u);

    ID3DXMesh *o = nullptr;
    DWORD adj_out[6];
    ASSERT_EQ(m->Optimize(D3DXMESHOPT_COMPACT | D3DXMESH_32BIT, nullptr, adj_out, nullptr, nullptr, &o), D3D_OK);
    EXPECT_EQ(o->GetOptions(), DWORD(D3DXMESH_32BIT));
    EXPECT_EQ(o->GetNumVertices(), 4u);  // vertex 1 was unused
    const std::vector<PNC> v = vertices(o);
    EXPECT_EQ(v[1].x, 1.0f);  // old vertex 2 moved down, order kept
    EXPECT_EQ(indices(o), (std::vector<DWORD>{2, 1, 3, 0, 1, 2}));
    EXPECT_EQ(std::vector<DWORD>(adj_out, adj_out + 6), (std::vector<DWORD>{1, kNo, kNo, kNo, 0, kNo}));
    EXPECT_EQ(m->GetNumVertices(), 5u) << "Optimize leaves the source alone";
    o->Release();

    EXPECT_EQ(m->OptimizeInplace(0, nullptr, nullptr, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(m->OptimizeInplace(D3DXMESHOPT_IGNOREVERTS, nullptr, nullptr, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(m->OptimizeInplace(D3DXMESHOPT_VERTEXCACHE | D3DXMESHOPT_STRIPREORDER, nullptr, nullptr, nullptr,
                                 nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(m->Optimize(D3DXMESHOPT_ATTRSORT, nullptr, nullptr, nullptr, nullptr, nullptr), D3DERR_INVALIDCALL);
    m->Release();
}

// Post-transform cache misses of a face order with a FIFO of `size` entries.
size_t cache_misses(const std::vector<DWORD> &idx, size_t size)
{
    std::vector<DWORD> fifo;
    size_t misses = 0;
    for (DWORD i : idx) {
        if (std::find(fifo.begin(), fifo.end(), i) != fifo.end()) continue;
        ++misses;
        fifo.push_back(i);
        if (fifo.size() > size) fifo.erase(fifo.begin());
    }
    return misses;
}

// VERTEXCACHE on a 32 x 32 grid whose faces are shuffled: fewer misses of a
// 16-entry FIFO cache than the shuffled order (by a quarter) and than row order, the same triangles, vertices in
// first-use order. STRIPREORDER: consecutive faces share an edge most of the
// time. Mutation caught: the reorder not applied (the miss counts equal).
TEST_F(D3dxMesh, OptimizeVertexCacheAndStripReorder)
{
    const int n = 32;
    std::vector<D3DXVECTOR3> pos;
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) pos.push_back(D3DXVECTOR3(float(x), float(y), 0));
    std::vector<DWORD> quads;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const DWORD a = y * (n + 1) + x, b = a + 1, c = a + n + 1, d = c + 1;
            quads.insert(quads.end(), {a, b, c, c, b, d});
        }
    // Deterministic shuffle of the faces.
    std::vector<DWORD> order(quads.size() / 3);
    std::iota(order.begin(), order.end(), 0u);
    uint32_t state = 12345u;
    for (size_t k = order.size(); k > 1; --k) {
        state = state * 1664525u + 1013904223u;
        std::swap(order[k - 1], order[(state >> 8) % k]);
    }
    std::vector<DWORD> shuffled;
    for (DWORD f : order) shuffled.insert(shuffled.end(), quads.begin() + f * 3, quads.begin() + f * 3 + 3);

    for (DWORD flag : {DWORD(D3DXMESHOPT_VERTEXCACHE), DWORD(D3DXMESHOPT_STRIPREORDER)}) {
        ID3DXMesh *m = make(pos, shuffled, D3DXMESH_32BIT | D3DXMESH_SYSTEMMEM);
        ASSERT_NE(m, nullptr);
        std::vector<DWORD> remap(order.size());
        ASSERT_EQ(m->OptimizeInplace(flag, nullptr, nullptr, remap.data(), nullptr), D3D_OK);
        const std::vector<DWORD> idx = indices(m);
        const std::vector<PNC> v = vertices(m);
        // Same triangles: new face k is old face remap[k], through the new vertices.
        for (size_t k = 0; k < remap.size(); ++k)
            for (int c = 0; c < 3; ++c) {
                const D3DXVECTOR3 &want = pos[shuffled[remap[k] * 3 + c]];
                ASSERT_EQ(v[idx[k * 3 + c]].x, want.x);
                ASSERT_EQ(v[idx[k * 3 + c]].y, want.y);
            }
        // Vertices in first-use order.
        DWORD next = 0;
        for (DWORD i : idx)
            if (i >= next) {
                ASSERT_EQ(i, next);
                ++next;
            }
        if (flag == D3DXMESHOPT_VERTEXCACHE) {
            const size_t opt = cache_misses(idx, 16), shuf = cache_misses(shuffled, 16), rows = cache_misses(quads, 16);
            // At least one miss per vertex (1089); shuffled is about one per face (2048).
            EXPECT_LT(opt, shuf * 3 / 4) << opt << " misses vs " << shuf << " shuffled";
            EXPECT_LT(opt, rows) << opt << " misses vs " << rows << " in row order";
        } else {
            size_t shared = 0;
            for (size_t k = 1; k < remap.size(); ++k) {
                int common = 0;
                for (int a = 0; a < 3; ++a)
                    for (int b = 0; b < 3; ++b) common += idx[k * 3 + a] == idx[(k - 1) * 3 + b];
                shared += common >= 2;
            }
            EXPECT_GT(shared, remap.size() * 8 / 10) << shared << " of " << remap.size();
        }
        m->Release();
    }
}

// D3DXComputeNormals: angle-weighted face normals around each point; with
// adjacency, split vertices of one point share it. Mutations caught: equal or
// area weights (the tent's normal), the face normal's sign flipped, adjacency
// ignored (the box corners).
TEST_F(D3dxMesh, ComputeNormals)
{
    // A tent: vertex 0 at the origin shared by a face in z = 0 (90 degrees at
    // vertex 0, normal -z for this winding) and a face in x = 0 (45 degrees, normal -x).
    ID3DXMesh *m = make({{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 1}, {0, 0, 1}}, {0, 1, 2, 0, 3, 1});
    ASSERT_NE(m, nullptr);
    ASSERT_EQ(D3DXComputeNormals(m, nullptr), D3D_OK);
    std::vector<PNC> v = vertices(m);
    // Face 0: cross((0,1,0), (1,0,0)) = (0,0,-1); face 1: cross((0,1,1), (0,1,0)) = (-1,0,0).
    // Vertex 0: normalize(pi/2 * (0,0,-1) + pi/4 * (-1,0,0)) = -(1, 0, 2) / sqrt(5).
    EXPECT_NEAR(v[0].nx, -1.0f / std::sqrt(5.0f), 1e-5f);
    EXPECT_NEAR(v[0].ny, 0.0f, 1e-5f);
    EXPECT_NEAR(v[0].nz, -2.0f / std::sqrt(5.0f), 1e-5f);
    EXPECT_NEAR(v[2].nz, -1.0f, 1e-5f);  // only in face 0
    EXPECT_NEAR(v[3].nx, -1.0f, 1e-5f);  // only in face 1
    EXPECT_NEAR(v[4].nx, 0.0f, 1e-5f);   // in no face: zero
    EXPECT_NEAR(v[4].nz, 0.0f, 1e-5f);
    m->Release();

    ID3DXMesh *box = nullptr;
    ID3DXBuffer *adjacency = nullptr;
    ASSERT_EQ(D3DXCreateBox(device_, 2, 4, 6, &box, &adjacency), D3D_OK);
    ASSERT_EQ(D3DXComputeNormals(box, nullptr), D3D_OK);
    BYTE *p = nullptr;
    ASSERT_EQ(box->LockVertexBuffer(D3DLOCK_READONLY, &p), D3D_OK);
    const float *f = reinterpret_cast<const float *>(p);
    EXPECT_NEAR(f[3], -1.0f, 1e-5f);  // vertex 0 on the -x side: the side's normal
    EXPECT_NEAR(f[4], 0.0f, 1e-5f);
    box->UnlockVertexBuffer();
    ASSERT_EQ(D3DXComputeNormals(box, static_cast<DWORD *>(adjacency->GetBufferPointer())), D3D_OK);
    ASSERT_EQ(box->LockVertexBuffer(D3DLOCK_READONLY, &p), D3D_OK);
    f = reinterpret_cast<const float *>(p);
    // Vertex 0 = corner (-1,-1,-1): three sides, 90 degrees each -> (-1,-1,-1)/sqrt(3).
    const float s = 1.0f / std::sqrt(3.0f);
    EXPECT_NEAR(f[3], -s, 1e-5f);
    EXPECT_NEAR(f[4], -s, 1e-5f);
    EXPECT_NEAR(f[5], -s, 1e-5f);
    box->UnlockVertexBuffer();
    adjacency->Release();

    ID3DXMesh *nonormal = nullptr;
    ASSERT_EQ(box->CloneMeshFVF(0, D3DFVF_XYZ, device_, &nonormal), D3D_OK);
    EXPECT_EQ(D3DXComputeNormals(nonormal, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXComputeNormals(nullptr, nullptr), D3DERR_INVALIDCALL);
    nonormal->Release();
    box->Release();
}

// D3DXIntersect on a box: a ray through two sides hits both, the nearer one
// first. Mutations caught: the farthest hit reported, hits not counted.
TEST_F(D3dxMesh, IntersectMesh)
{
    ID3DXMesh *box = nullptr;
    ASSERT_EQ(D3DXCreateBox(device_, 2, 2, 2, &box, nullptr), D3D_OK);
    const D3DXVECTOR3 pos(0.25f, 0.5f, -5.0f), dir(0, 0, 1);
    BOOL hit = FALSE;
    DWORD face = 99, count = 0;
    float u, v, dist = 0;
    ID3DXBuffer *all = nullptr;
    ASSERT_EQ(D3DXIntersect(box, &pos, &dir, &hit, &face, &u, &v, &dist, &all, &count), D3D_OK);
    EXPECT_TRUE(hit);
    EXPECT_EQ(count, 2u);
    EXPECT_NEAR(dist, 4.0f, 1e-5f);
    EXPECT_TRUE(face == 10 || face == 11) << face;  // the -z side
    ASSERT_NE(all, nullptr);
    ASSERT_EQ(all->GetBufferSize(), 2 * sizeof(D3DXINTERSECTINFO));
    const D3DXINTERSECTINFO *h = static_cast<const D3DXINTERSECTINFO *>(all->GetBufferPointer());
    EXPECT_NEAR(std::max(h[0].Dist, h[1].Dist), 6.0f, 1e-5f);
    all->Release();
    const D3DXVECTOR3 away(0, 0, -1);
    ASSERT_EQ(D3DXIntersect(box, &pos, &away, &hit, nullptr, nullptr, nullptr, nullptr, nullptr, &count), D3D_OK);
    EXPECT_FALSE(hit);
    EXPECT_EQ(count, 0u);
    // Subsets: mark the +z side (faces 8, 9) attribute 1; only that one is hit.
    DWORD *attr = nullptr;
    ASSERT_EQ(box->LockAttributeBuffer(0, &attr), D3D_OK);
    attr[8] = attr[9] = 1;
    box->UnlockAttributeBuffer();
    ASSERT_EQ(D3DXIntersectSubset(box, 1, &pos, &dir, &hit, &face, nullptr, nullptr, &dist, nullptr, &count), D3D_OK);
    EXPECT_TRUE(hit);
    EXPECT_EQ(count, 1u);
    EXPECT_NEAR(dist, 6.0f, 1e-5f);
    EXPECT_EQ(D3DXIntersect(nullptr, &pos, &dir, &hit, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr),
              D3DERR_INVALIDCALL);
    box->Release();
}

// DrawSubset draws the faces of one attribute id: two materials (emissive red
// for subset 0, green for subset 1) on the two halves of the screen, drawn
// one subset at a time, without an attribute table (interleaved faces) and
// with one (after ATTRSORT). Mutations caught: DrawSubset drawing every face,
// drawing only the first run of an id, the attribute table's FaceStart not
// multiplied by 3.
TEST_F(D3dxMesh, DrawSubsetDrawsEachAttributesFaces)
{
    // Clip space = world space (identity transforms). Left half: faces 0, 2
    // (attribute 0); right half: faces 1, 3 (attribute 1); interleaved.
    const std::vector<D3DXVECTOR3> pos = {{-1, 1, 0.5f}, {0, 1, 0.5f}, {-1, -1, 0.5f}, {0, -1, 0.5f},
                                          {0, 1, 0.5f},  {1, 1, 0.5f}, {0, -1, 0.5f},  {1, -1, 0.5f}};
    // Clockwise on screen (D3D front faces): top-left, top-right, bottom-left.
    const std::vector<DWORD> idx = {0, 1, 2, 4, 5, 6, 2, 1, 3, 6, 5, 7};
    for (int sorted = 0; sorted < 2; ++sorted) {
        SCOPED_TRACE(sorted ? "with attribute table" : "without attribute table");
        ID3DXMesh *m = make(pos, idx, D3DXMESH_MANAGED, {0, 1, 0, 1});
        ASSERT_NE(m, nullptr);
        if (sorted) {
            ASSERT_EQ(m->OptimizeInplace(D3DXMESHOPT_ATTRSORT, nullptr, nullptr, nullptr, nullptr), D3D_OK);
        }
        device_->SetRenderState(D3DRS_LIGHTING, TRUE);
        device_->SetRenderState(D3DRS_AMBIENT, 0);
        device_->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE);
        device_->SetRenderState(D3DRS_DIFFUSEMATERIALSOURCE, D3DMCS_MATERIAL);
        device_->SetRenderState(D3DRS_EMISSIVEMATERIALSOURCE, D3DMCS_MATERIAL);
        device_->SetRenderState(D3DRS_AMBIENTMATERIALSOURCE, D3DMCS_MATERIAL);
        device_->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
        device_->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_DIFFUSE);
        device_->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
        device_->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_DIFFUSE);
        D3DMATERIAL8 mat[2] = {};
        mat[0].Emissive.r = mat[0].Diffuse.a = 1.0f;
        mat[1].Emissive.g = mat[1].Diffuse.a = 1.0f;
        IDirect3DSurface8 *bb = nullptr;
        ASSERT_EQ(device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
        for (DWORD subset = 0; subset < 3; ++subset) {
            ASSERT_EQ(device_->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK);
            ASSERT_EQ(device_->BeginScene(), D3D_OK);
            device_->SetMaterial(&mat[subset % 2]);
            EXPECT_EQ(m->DrawSubset(subset), D3D_OK);
            ASSERT_EQ(device_->EndScene(), D3D_OK);
            const DWORD left_top = read_pixel(bb, 16, 8), left_bottom = read_pixel(bb, 8, 56);
            const DWORD right_top = read_pixel(bb, 48, 8), right_bottom = read_pixel(bb, 56, 56);
            const DWORD red = 0xffff0000, green = 0xff00ff00, black = 0xff000000;
            // Subset 2 has no faces: nothing drawn.
            EXPECT_EQ(left_top | 0xff000000, subset == 0 ? red : black) << "subset " << subset;
            EXPECT_EQ(left_bottom | 0xff000000, subset == 0 ? red : black) << "subset " << subset;
            EXPECT_EQ(right_top | 0xff000000, subset == 1 ? green : black) << "subset " << subset;
            EXPECT_EQ(right_bottom | 0xff000000, subset == 1 ? green : black) << "subset " << subset;
        }
        bb->Release();
        // The device keeps the mesh's buffers bound (as native): unbind before releasing.
        device_->SetStreamSource(0, nullptr, 0);
        device_->SetIndices(nullptr, 0);
        EXPECT_EQ(m->Release(), 0u);
    }
}

TEST_F(D3dxMesh, LocksAndUnlocks)
{
    ID3DXMesh *m = make({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2});
    ASSERT_NE(m, nullptr);
    BYTE *p = nullptr;
    DWORD *a = nullptr;
    EXPECT_EQ(m->LockVertexBuffer(0, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(m->LockIndexBuffer(0, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(m->LockAttributeBuffer(0, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(m->UnlockAttributeBuffer(), D3DERR_INVALIDCALL);
    ASSERT_EQ(m->LockAttributeBuffer(0, &a), D3D_OK);
    EXPECT_EQ(a[0], 0u) << "attribute ids start at 0";
    EXPECT_EQ(m->OptimizeInplace(D3DXMESHOPT_ATTRSORT, nullptr, nullptr, nullptr, nullptr), D3DERR_INVALIDCALL)
        << "no optimize while the attribute buffer is locked";
    EXPECT_EQ(m->UnlockAttributeBuffer(), D3D_OK);
    ASSERT_EQ(m->LockIndexBuffer(0, &p), D3D_OK);
    reinterpret_cast<WORD *>(p)[2] = 7;  // beyond the 3 vertices
    m->UnlockIndexBuffer();
    DWORD adj[3];
    EXPECT_EQ(m->GenerateAdjacency(0.0f, adj), D3DERR_INVALIDCALL) << "an index beyond the vertices is refused";
    m->Release();
}

} // namespace
