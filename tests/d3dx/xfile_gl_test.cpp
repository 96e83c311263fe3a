// D3DXLoadMeshFromX, D3DXLoadMeshFromXInMemory and D3DXSaveMeshToX through a
// real headless device: Wine's documents and error codes, the ID3DXMesh the
// load builds (vertex/index/attribute buffers, attribute table, adjacency,
// materials buffer), save/load round trips in every format, refcounts.
// Skipped, with the reason, when no headless GL device can be created.
#include "d3dx8mesh.h"

#include "xfile_wine_docs.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace {

using namespace xfile_wine;

ULONG ref_count(IUnknown *o)
{
    o->AddRef();
    return o->Release();
}

class D3dxXFileGL : public ::testing::Test {
protected:
    void SetUp() override
    {
        d3d_ = Direct3DCreate8(D3D_SDK_VERSION);
        if (!d3d_) GTEST_SKIP() << "Direct3DCreate8 returned NULL";
        D3DPRESENT_PARAMETERS pp = {};
        pp.BackBufferWidth = 8;
        pp.BackBufferHeight = 4;
        pp.BackBufferFormat = D3DFMT_X8R8G8B8;
        pp.BackBufferCount = 1;
        pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
        pp.Windowed = TRUE;
        const HRESULT hr = d3d_->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr,
                                              D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev_);
        if (FAILED(hr) || !dev_)
            GTEST_SKIP() << "no headless GL device (CreateDevice returned 0x" << std::hex << hr << ")";
        std::string templ = ::testing::TempDir() + "d3dx_xfile_XXXXXX";
        ASSERT_NE(::mkdtemp(&templ[0]), nullptr) << std::strerror(errno);
        dir_ = templ;
    }
    void TearDown() override
    {
        if (dev_) {
            EXPECT_EQ(dev_->Release(), 0u) << "something still holds the device";
        }
        if (d3d_) d3d_->Release();
        if (!dir_.empty()) std::system(("rm -rf '" + dir_ + "'").c_str());
    }

    HRESULT load_mem(const std::string &doc, ID3DXMesh **mesh, ID3DXBuffer **adj = nullptr, ID3DXBuffer **mats = nullptr,
                     DWORD *nmat = nullptr, DWORD options = D3DXMESH_MANAGED)
    {
        return D3DXLoadMeshFromXInMemory(reinterpret_cast<PBYTE>(const_cast<char *>(doc.data())), DWORD(doc.size()),
                                         options, dev_, adj, mats, nmat, mesh);
    }

    IDirect3D8 *d3d_ = nullptr;
    IDirect3DDevice8 *dev_ = nullptr;
    std::string dir_;
};

struct Vtx {
    float pos[3], normal[3];
    DWORD diffuse;
    float uv[2];
};

void expect_box_mesh(ID3DXMesh *mesh)
{
    ASSERT_EQ(mesh->GetFVF(), DWORD(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_TEX1));
    ASSERT_EQ(mesh->GetNumVertices(), 24u);
    ASSERT_EQ(mesh->GetNumFaces(), 12u);
    ASSERT_EQ(D3DXGetFVFVertexSize(mesh->GetFVF()), sizeof(Vtx));
    BYTE *vb = nullptr;
    ASSERT_EQ(mesh->LockVertexBuffer(D3DLOCK_READONLY, &vb), D3D_OK);
    const Vtx *v = reinterpret_cast<const Vtx *>(vb);
    for (int i = 0; i < 24; ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(std::memcmp(v[i].pos, kBoxVertices[i].pos, 12), 0);
        EXPECT_EQ(std::memcmp(v[i].normal, kBoxVertices[i].normal, 12), 0);
        EXPECT_EQ(v[i].diffuse, kBoxVertices[i].diffuse);
        EXPECT_EQ(std::memcmp(v[i].uv, kBoxVertices[i].uv, 8), 0);
    }
    mesh->UnlockVertexBuffer();
    BYTE *ib = nullptr;
    ASSERT_EQ(mesh->LockIndexBuffer(D3DLOCK_READONLY, &ib), D3D_OK);
    const WORD *w = reinterpret_cast<const WORD *>(ib);
    for (int i = 0; i < 36; ++i) EXPECT_EQ(w[i], kBoxIndices[i]) << i;
    mesh->UnlockIndexBuffer();
    DWORD *attr = nullptr;
    ASSERT_EQ(mesh->LockAttributeBuffer(D3DLOCK_READONLY, &attr), D3D_OK);
    for (int f = 0; f < 12; ++f) EXPECT_EQ(attr[f], f < 6 ? 0u : 1u) << f;
    mesh->UnlockAttributeBuffer();
}

void expect_box_materials(ID3DXBuffer *mats, DWORD n)
{
    ASSERT_EQ(n, 2u);
    ASSERT_GE(mats->GetBufferSize(), 2 * sizeof(D3DXMATERIAL));
    const D3DXMATERIAL *m = static_cast<const D3DXMATERIAL *>(mats->GetBufferPointer());
    const D3DCOLORVALUE blue = {0, 0, 1, 1}, white = {1, 1, 1, 1}, black1 = {0, 0, 0, 1};
    auto same = [](const D3DCOLORVALUE &a, const D3DCOLORVALUE &b) {
        return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
    };
    EXPECT_TRUE(same(m[0].MatD3D.Diffuse, blue));
    EXPECT_TRUE(same(m[0].MatD3D.Ambient, black1));
    EXPECT_TRUE(same(m[0].MatD3D.Specular, white));
    EXPECT_TRUE(same(m[0].MatD3D.Emissive, black1));
    EXPECT_EQ(m[0].MatD3D.Power, 0.5f);
    EXPECT_EQ(m[0].pTextureFilename, nullptr);
    EXPECT_TRUE(same(m[1].MatD3D.Diffuse, white));
    EXPECT_EQ(m[1].MatD3D.Power, 1.0f);
    ASSERT_NE(m[1].pTextureFilename, nullptr);
    EXPECT_STREQ(m[1].pTextureFilename, "texture.jpg");
    // The name lives inside the buffer.
    const char *base = static_cast<const char *>(mats->GetBufferPointer());
    EXPECT_GE(m[1].pTextureFilename, base);
    EXPECT_LT(m[1].pTextureFilename, base + mats->GetBufferSize());
}

// Wine's D3DXLoadMeshTest argument checks (d3dx9; the same calls in DX8.1).
TEST_F(D3dxXFileGL, WineArgumentChecksAndEmptyFile)
{
    ID3DXMesh *mesh = reinterpret_cast<ID3DXMesh *>(0x1);
    const std::string simple(kSimple);
    PBYTE mem = reinterpret_cast<PBYTE>(const_cast<char *>(simple.data()));
    EXPECT_EQ(D3DXLoadMeshFromXInMemory(nullptr, 0, D3DXMESH_MANAGED, dev_, nullptr, nullptr, nullptr, &mesh),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXLoadMeshFromXInMemory(nullptr, DWORD(simple.size()), D3DXMESH_MANAGED, dev_, nullptr, nullptr, nullptr,
                                        &mesh),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXLoadMeshFromXInMemory(mem, 0, D3DXMESH_MANAGED, dev_, nullptr, nullptr, nullptr, &mesh),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXLoadMeshFromXInMemory(mem, DWORD(simple.size()), D3DXMESH_MANAGED, dev_, nullptr, nullptr, nullptr,
                                        nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXLoadMeshFromXInMemory(mem, DWORD(simple.size()), D3DXMESH_MANAGED, nullptr, nullptr, nullptr, nullptr,
                                        &mesh),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(load_mem("xof 0303txt 0032", &mesh), E_FAIL);
    EXPECT_EQ(mesh, reinterpret_cast<ID3DXMesh *>(0x1)) << "no output on failure";
    EXPECT_EQ(D3DXLoadMeshFromX(nullptr, D3DXMESH_MANAGED, dev_, nullptr, nullptr, nullptr, &mesh), D3DERR_INVALIDCALL);

    DWORD n = 0;
    ID3DXBuffer *mats = nullptr;
    ASSERT_EQ(load_mem(simple, &mesh, nullptr, &mats, &n), D3D_OK);
    EXPECT_EQ(mesh->GetFVF(), DWORD(D3DFVF_XYZ));
    EXPECT_EQ(mesh->GetOptions(), DWORD(D3DXMESH_MANAGED));
    ASSERT_EQ(n, 1u);  // the default material
    const D3DXMATERIAL *m = static_cast<const D3DXMATERIAL *>(mats->GetBufferPointer());
    EXPECT_EQ(m->MatD3D.Diffuse.r, 0.5f);
    EXPECT_EQ(m->MatD3D.Diffuse.a, 0.0f);
    EXPECT_EQ(m->MatD3D.Specular.g, 0.5f);
    EXPECT_EQ(m->MatD3D.Ambient.a, 0.0f);
    EXPECT_EQ(m->pTextureFilename, nullptr);
    EXPECT_EQ(mats->Release(), 0u);
    EXPECT_EQ(mesh->Release(), 0u);
}

// Catches: a wrong vertex layout in the buffer, 16-bit indices written wrong,
// the attribute table not built, adjacency other than GenerateAdjacency(0).
TEST_F(D3dxXFileGL, WineBoxBuildsTheNativeMesh)
{
    ID3DXMesh *mesh = nullptr;
    ID3DXBuffer *adj = nullptr, *mats = nullptr;
    DWORD n = 0;
    const ULONG dev_refs = ref_count(dev_);
    ASSERT_EQ(load_mem(kBox, &mesh, &adj, &mats, &n), D3D_OK);
    EXPECT_GT(ref_count(dev_), dev_refs) << "the mesh (and its buffers) hold the device";
    expect_box_mesh(mesh);
    expect_box_materials(mats, n);
    D3DXATTRIBUTERANGE table[4] = {};
    DWORD entries = 0;
    ASSERT_EQ(mesh->GetAttributeTable(nullptr, &entries), D3D_OK);
    ASSERT_EQ(entries, 2u);
    ASSERT_EQ(mesh->GetAttributeTable(table, &entries), D3D_OK);
    EXPECT_EQ(table[0].AttribId, 0u);
    EXPECT_EQ(table[0].FaceStart, 0u);
    EXPECT_EQ(table[0].FaceCount, 6u);
    EXPECT_EQ(table[1].AttribId, 1u);
    EXPECT_EQ(table[1].FaceStart, 6u);
    EXPECT_EQ(table[1].FaceCount, 6u);
    ASSERT_EQ(adj->GetBufferSize(), 36 * sizeof(DWORD));
    std::vector<DWORD> expect(36);
    ASSERT_EQ(mesh->GenerateAdjacency(0.0f, expect.data()), D3D_OK);
    EXPECT_EQ(std::memcmp(adj->GetBufferPointer(), expect.data(), 36 * sizeof(DWORD)), 0);
    EXPECT_EQ(adj->Release(), 0u);
    EXPECT_EQ(mats->Release(), 0u);
    EXPECT_EQ(mesh->Release(), 0u);
    EXPECT_EQ(ref_count(dev_), dev_refs);
}

// Three separate triangles with the frame transforms so far (Wine's
// merged_vertex_buffer); adjacency per source mesh: none shared. 32-bit indices.
TEST_F(D3dxXFileGL, WineFramedMergesWithTransforms32Bit)
{
    ID3DXMesh *mesh = nullptr;
    ID3DXBuffer *adj = nullptr;
    ASSERT_EQ(load_mem(kFramed, &mesh, &adj, nullptr, nullptr, D3DXMESH_MANAGED | D3DXMESH_32BIT), D3D_OK);
    ASSERT_EQ(mesh->GetNumVertices(), 9u);
    BYTE *vb = nullptr;
    ASSERT_EQ(mesh->LockVertexBuffer(D3DLOCK_READONLY, &vb), D3D_OK);
    const float *p = reinterpret_cast<const float *>(vb);
    const float z[9] = {0, 0, 0, 2, 2, 2, 5, 5, 5};
    for (int i = 0; i < 9; ++i) EXPECT_EQ(p[i * 3 + 2], z[i]) << i;
    mesh->UnlockVertexBuffer();
    BYTE *ib = nullptr;
    ASSERT_EQ(mesh->LockIndexBuffer(D3DLOCK_READONLY, &ib), D3D_OK);
    for (DWORD i = 0; i < 9; ++i) EXPECT_EQ(reinterpret_cast<const DWORD *>(ib)[i], i);
    mesh->UnlockIndexBuffer();
    const DWORD *a = static_cast<const DWORD *>(adj->GetBufferPointer());
    for (int i = 0; i < 9; ++i) EXPECT_EQ(a[i], 0xFFFFFFFFu);
    adj->Release();
    mesh->Release();
}

// Save in every format, load back from the file: the same mesh. Catches a
// writer/loader mismatch in any format and a save that is not atomic.
TEST_F(D3dxXFileGL, SaveLoadRoundTripEveryFormat)
{
    ID3DXMesh *box = nullptr;
    ID3DXBuffer *mats = nullptr;
    DWORD n = 0;
    ASSERT_EQ(load_mem(kBox, &box, nullptr, &mats, &n), D3D_OK);
    const DWORD formats[] = {DXFILEFORMAT_TEXT, DXFILEFORMAT_BINARY, DXFILEFORMAT_TEXT | DXFILEFORMAT_COMPRESSED,
                             DXFILEFORMAT_BINARY | DXFILEFORMAT_COMPRESSED};
    const char *heads[] = {"xof 0302txt 0032", "xof 0302bin 0032", "xof 0302tzip0032", "xof 0302bzip0032"};
    for (int i = 0; i < 4; ++i) {
        SCOPED_TRACE(heads[i]);
        std::string path = dir_ + "/box" + std::to_string(i) + ".x";
        ASSERT_EQ(D3DXSaveMeshToX(&path[0], box, nullptr, static_cast<D3DXMATERIAL *>(mats->GetBufferPointer()), n,
                                  formats[i]),
                  D3D_OK);
        FILE *f = std::fopen(path.c_str(), "rb");
        ASSERT_NE(f, nullptr);
        char head[17] = {};
        ASSERT_EQ(std::fread(head, 1, 16, f), 16u);
        std::fclose(f);
        EXPECT_STREQ(head, heads[i]);
        ID3DXMesh *back = nullptr;
        ID3DXBuffer *back_mats = nullptr;
        DWORD back_n = 0;
        ASSERT_EQ(D3DXLoadMeshFromX(&path[0], D3DXMESH_MANAGED, dev_, nullptr, &back_mats, &back_n, &back), D3D_OK);
        expect_box_mesh(back);
        expect_box_materials(back_mats, back_n);
        back_mats->Release();
        back->Release();
    }
    mats->Release();
    box->Release();
}

TEST_F(D3dxXFileGL, LoadErrorsAreInvalidDataAndWriteNothing)
{
    ID3DXMesh *mesh = reinterpret_cast<ID3DXMesh *>(0x1);
    ID3DXBuffer *mats = reinterpret_cast<ID3DXBuffer *>(0x2);
    DWORD n = 77;
    std::string missing = dir_ + "/missing.x";
    EXPECT_EQ(D3DXLoadMeshFromX(&missing[0], D3DXMESH_MANAGED, dev_, nullptr, &mats, &n, &mesh), D3DXERR_INVALIDDATA);
    std::string bad_path = dir_ + "/bad.x";
    FILE *f = std::fopen(bad_path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("xof 0303txt 0032\nMesh {\n3; 0;0;0;, 1;0;0;, 0;1;0;;\n1;\n3;0,1,7;;\n}\n", f);
    std::fclose(f);
    EXPECT_EQ(D3DXLoadMeshFromX(&bad_path[0], D3DXMESH_MANAGED, dev_, nullptr, &mats, &n, &mesh), D3DXERR_INVALIDDATA);
    EXPECT_EQ(D3DXLoadMeshFromX(&dir_[0], D3DXMESH_MANAGED, dev_, nullptr, &mats, &n, &mesh), D3DXERR_INVALIDDATA);
    EXPECT_EQ(load_mem("xof 0303txt 0032\nMesh { 3; 0;0;0;, 1;0;0;, 0;1;0;; 1; 3;0,1,2;; ", &mesh, nullptr, &mats, &n),
              D3DXERR_INVALIDDATA);
    EXPECT_EQ(load_mem("not an x file at all", &mesh, nullptr, &mats, &n), D3DXERR_INVALIDDATA);
    EXPECT_EQ(mesh, reinterpret_cast<ID3DXMesh *>(0x1));
    EXPECT_EQ(mats, reinterpret_cast<ID3DXBuffer *>(0x2));
    EXPECT_EQ(n, 77u);
}

TEST_F(D3dxXFileGL, TooManyVerticesFor16BitIndices)
{
    std::string doc = "xof 0303txt 0032\nMesh {\n65537;\n";
    for (int i = 0; i < 65537; ++i) doc += std::to_string(i) + ";0;0;,";
    doc.back() = ';';
    doc += ";\n1; 3;0,1,65536;;\n}\n";
    ID3DXMesh *mesh = nullptr;
    EXPECT_EQ(load_mem(doc, &mesh), D3DERR_INVALIDCALL);
    ASSERT_EQ(load_mem(doc, &mesh, nullptr, nullptr, nullptr, D3DXMESH_MANAGED | D3DXMESH_32BIT), D3D_OK);
    EXPECT_EQ(mesh->GetNumVertices(), 65537u);
    mesh->Release();
}

TEST_F(D3dxXFileGL, SaveRefusesBadArgumentsAndKeepsTheOldFile)
{
    ID3DXMesh *box = nullptr;
    ASSERT_EQ(load_mem(kBox, &box), D3D_OK);
    std::string path = dir_ + "/out.x";
    EXPECT_EQ(D3DXSaveMeshToX(nullptr, box, nullptr, nullptr, 0, DXFILEFORMAT_TEXT), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXSaveMeshToX(&path[0], nullptr, nullptr, nullptr, 0, DXFILEFORMAT_TEXT), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXSaveMeshToX(&path[0], box, nullptr, nullptr, 0, 4), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXSaveMeshToX(&path[0], box, nullptr, nullptr, 2, DXFILEFORMAT_TEXT), D3DERR_INVALIDCALL);
    // Attribute 1 with only one material given.
    D3DXMATERIAL one = {};
    EXPECT_EQ(D3DXSaveMeshToX(&path[0], box, nullptr, &one, 1, DXFILEFORMAT_TEXT), D3DERR_INVALIDCALL);
    struct stat st;
    EXPECT_NE(::stat(path.c_str(), &st), 0) << "nothing written by a refused save";
    // A directory as the target.
    EXPECT_EQ(D3DXSaveMeshToX(&dir_[0], box, nullptr, nullptr, 0, DXFILEFORMAT_TEXT), D3DERR_INVALIDCALL);
    // An FVF the .x Mesh templates cannot hold.
    ID3DXMesh *tex2 = nullptr;
    ASSERT_EQ(box->CloneMeshFVF(D3DXMESH_MANAGED, D3DFVF_XYZ | D3DFVF_TEX2, dev_, &tex2), D3D_OK);
    EXPECT_EQ(D3DXSaveMeshToX(&path[0], tex2, nullptr, nullptr, 0, DXFILEFORMAT_TEXT), D3DERR_INVALIDCALL);
    tex2->Release();
    // Without materials: no MeshMaterialList; loading gives the default material.
    ASSERT_EQ(D3DXSaveMeshToX(&path[0], box, nullptr, nullptr, 0, DXFILEFORMAT_BINARY), D3D_OK);
    ID3DXMesh *back = nullptr;
    DWORD n = 0;
    ASSERT_EQ(D3DXLoadMeshFromX(&path[0], D3DXMESH_MANAGED, dev_, nullptr, nullptr, &n, &back), D3D_OK);
    EXPECT_EQ(n, 1u);
    EXPECT_EQ(back->GetNumVertices(), 24u);
    back->Release();
    box->Release();
}

}  // namespace
