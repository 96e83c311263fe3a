// ID3DXMesh (d3dx8mesh.h): creation, buffers, locks, DrawSubset, clones,
// declarators, ID3DXBuffer. See mesh.h.
#include "d3dx/mesh.h"

#include <algorithm>
#include <cstring>
#include <new>

#include "device/diagnostics.h"

namespace d3dx_compat {

namespace {

// Every D3DXMESH_* bit a mesh can be created with (D3DXMESH_VB_SHARE only by a clone).
constexpr DWORD kMeshCreateOptions = D3DXMESH_32BIT | D3DXMESH_DONOTCLIP | D3DXMESH_POINTS | D3DXMESH_RTPATCHES |
                                     D3DXMESH_NPATCHES | D3DXMESH_VB_SYSTEMMEM | D3DXMESH_VB_MANAGED |
                                     D3DXMESH_VB_WRITEONLY | D3DXMESH_VB_DYNAMIC | D3DXMESH_VB_SOFTWAREPROCESSING |
                                     D3DXMESH_IB_SYSTEMMEM | D3DXMESH_IB_MANAGED | D3DXMESH_IB_WRITEONLY |
                                     D3DXMESH_IB_DYNAMIC | D3DXMESH_IB_SOFTWAREPROCESSING;

D3DPOOL pool_from_options(DWORD options, bool vertex)
{
    const DWORD sys = vertex ? D3DXMESH_VB_SYSTEMMEM : D3DXMESH_IB_SYSTEMMEM;
    const DWORD managed = vertex ? D3DXMESH_VB_MANAGED : D3DXMESH_IB_MANAGED;
    if (options & sys) return D3DPOOL_SYSTEMMEM; // overrides MANAGED, as documented
    if (options & managed) return D3DPOOL_MANAGED;
    return D3DPOOL_DEFAULT;
}

DWORD usage_from_options(DWORD options, bool vertex)
{
    DWORD usage = 0;
    if (options & D3DXMESH_DONOTCLIP) usage |= D3DUSAGE_DONOTCLIP;
    if (options & D3DXMESH_POINTS) usage |= D3DUSAGE_POINTS;
    if (options & D3DXMESH_RTPATCHES) usage |= D3DUSAGE_RTPATCHES;
    if (options & D3DXMESH_NPATCHES) usage |= D3DUSAGE_NPATCHES;
    if (options & (vertex ? D3DXMESH_VB_WRITEONLY : D3DXMESH_IB_WRITEONLY)) usage |= D3DUSAGE_WRITEONLY;
    if (options & (vertex ? D3DXMESH_VB_DYNAMIC : D3DXMESH_IB_DYNAMIC)) usage |= D3DUSAGE_DYNAMIC;
    if (options & (vertex ? D3DXMESH_VB_SOFTWAREPROCESSING : D3DXMESH_IB_SOFTWAREPROCESSING))
        usage |= D3DUSAGE_SOFTWAREPROCESSING;
    return usage;
}

HRESULT check_options(const char *fn, DWORD options, bool clone)
{
    if (options & D3DXMESH_USEHWONLY) return report_unsupported(fn, "D3DXMESH_USEHWONLY (an ID3DXSkinMesh option)");
    if (options & D3DXMESH_VB_SHARE && !clone)
        return report_invalid_call(fn, "D3DXMESH_VB_SHARE is only valid for Clone*");
    const DWORD known = kMeshCreateOptions | (clone ? DWORD(D3DXMESH_VB_SHARE) : 0u);
    if (options & ~known) return report_invalid_call(fn, "Options has bits that are no D3DXMESH_* value");
    return D3D_OK;
}

class Buffer final : public ComObject<ID3DXBuffer> {
public:
    explicit Buffer(DWORD size) : data_(size ? size : 1, 0), size_(size) {}
    LPVOID STDMETHODCALLTYPE GetBufferPointer() override { return data_.data(); }
    DWORD STDMETHODCALLTYPE GetBufferSize() override { return size_; }

private:
    bool implements(REFIID riid) const override { return riid == IID_ID3DXBuffer; }
    std::vector<unsigned char> data_;
    DWORD size_;
};

} // namespace

// ---------------------------------------------------------------------------
// FVF layout
std::string mesh_fvf_error(DWORD fvf)
{
    if (fvf & D3DFVF_RESERVED0) return "the FVF has the reserved bit 0x1 set";
    if (fvf & D3DFVF_RESERVED2) return "the FVF has reserved bits 0xE000 set";
    const DWORD pos = fvf & D3DFVF_POSITION_MASK;
    if (pos == 0) return "the FVF has no position (D3DFVF_XYZ, XYZRHW or XYZBn)";
    if ((fvf & D3DFVF_LASTBETA_UBYTE4) && (pos < D3DFVF_XYZB1 || pos > D3DFVF_XYZB5))
        return "D3DFVF_LASTBETA_UBYTE4 without blend weights (D3DFVF_XYZBn)";
    const DWORD tex = (fvf & D3DFVF_TEXCOUNT_MASK) >> D3DFVF_TEXCOUNT_SHIFT;
    if (tex > 8) return "the FVF has more than 8 texture coordinate sets";
    for (DWORD i = tex; i < 8; ++i)
        if ((fvf >> (16 + 2 * i)) & 3) return "the FVF sizes a texture coordinate set beyond its count";
    return std::string();
}

FvfLayout fvf_layout(DWORD fvf)
{
    FvfLayout l;
    UINT off = 0;
    switch (fvf & D3DFVF_POSITION_MASK) {
    case D3DFVF_XYZRHW: l.position_floats = 4; break;
    case D3DFVF_XYZ: l.position_floats = 3; break;
    default:
        if ((fvf & D3DFVF_POSITION_MASK) >= D3DFVF_XYZB1) {
            l.position_floats = 3;
            l.blend_floats = ((fvf & D3DFVF_POSITION_MASK) - D3DFVF_XYZB1) / 2 + 1;
        }
        break;
    }
    off = 4 * (l.position_floats + l.blend_floats);
    if (fvf & D3DFVF_NORMAL) {
        l.normal = int(off);
        off += 12;
    }
    if (fvf & D3DFVF_PSIZE) {
        l.psize = int(off);
        off += 4;
    }
    if (fvf & D3DFVF_DIFFUSE) {
        l.diffuse = int(off);
        off += 4;
    }
    if (fvf & D3DFVF_SPECULAR) {
        l.specular = int(off);
        off += 4;
    }
    l.tex_count = std::min<UINT>((fvf & D3DFVF_TEXCOUNT_MASK) >> D3DFVF_TEXCOUNT_SHIFT, 8);
    for (UINT i = 0; i < l.tex_count; ++i) {
        // Format code: 0 = 2 floats, 1 = 3, 2 = 4, 3 = 1 (D3DFVF_TEXTUREFORMATn).
        static const UINT dims[4] = {2, 3, 4, 1};
        l.tex_dims[i] = dims[(fvf >> (16 + 2 * i)) & 3];
        l.tex[i] = int(off);
        off += 4 * l.tex_dims[i];
    }
    l.size = off;
    return l;
}

// ---------------------------------------------------------------------------
// Reading any ID3DXBaseMesh
HRESULT read_mesh(const char *fn, ID3DXBaseMesh *mesh, bool want_vertices, MeshData *out)
{
    out->fvf = mesh->GetFVF();
    out->num_vertices = mesh->GetNumVertices();
    out->num_faces = mesh->GetNumFaces();
    const std::string err = mesh_fvf_error(out->fvf);
    if (!err.empty()) return report_invalid_call(fn, err.c_str());
    out->stride = fvf_layout(out->fvf).size;
    BYTE *p = nullptr;
    if (want_vertices) {
        HRESULT hr = mesh->LockVertexBuffer(D3DLOCK_READONLY, &p);
        if (FAILED(hr)) return hr;
        out->vertices.assign(p, p + static_cast<size_t>(out->num_vertices) * out->stride);
        mesh->UnlockVertexBuffer();
    }
    HRESULT hr = mesh->LockIndexBuffer(D3DLOCK_READONLY, &p);
    if (FAILED(hr)) return hr;
    const size_t n = static_cast<size_t>(out->num_faces) * 3;
    out->indices.resize(n);
    if (mesh->GetOptions() & D3DXMESH_32BIT) {
        std::memcpy(out->indices.data(), p, n * 4);
    } else {
        const WORD *w = reinterpret_cast<const WORD *>(p);
        for (size_t i = 0; i < n; ++i) out->indices[i] = w[i];
    }
    mesh->UnlockIndexBuffer();
    return D3D_OK;
}

// ---------------------------------------------------------------------------
// Mesh
HRESULT Mesh::create(const char *fn, DWORD num_faces, DWORD num_vertices, DWORD options, DWORD fvf,
                     IDirect3DDevice8 *device, IDirect3DVertexBuffer8 *share_vb, Mesh **out)
{
    *out = nullptr;
    if (!device) return report_invalid_call(fn, "NULL device");
    if (num_faces == 0) return report_invalid_call(fn, "NumFaces is 0");
    if (num_vertices == 0) return report_invalid_call(fn, "NumVertices is 0");
    // D3DXMESH_VB_SHARE is refused by D3DXCreateMesh(FVF) before this point.
    HRESULT hr = check_options(fn, options, true);
    if (FAILED(hr)) return hr;
    const std::string err = mesh_fvf_error(fvf);
    if (!err.empty()) return report_invalid_call(fn, err.c_str());
    if (!(options & D3DXMESH_32BIT) && num_vertices > 0x10000)
        return report_invalid_call(fn, "more than 65536 vertices with 16-bit indices (no D3DXMESH_32BIT)");
    const UINT stride = fvf_layout(fvf).size;
    const uint64_t vb_bytes = uint64_t(num_vertices) * stride;
    const uint64_t ib_bytes = uint64_t(num_faces) * 3 * ((options & D3DXMESH_32BIT) ? 4 : 2);
    if (vb_bytes > 0xFFFFFFFFull || ib_bytes > 0xFFFFFFFFull)
        return report_invalid_call(fn, "the vertex or index buffer would exceed 4 GiB");

    Mesh *m = new (std::nothrow) Mesh();
    if (!m) return E_OUTOFMEMORY;
    m->options_ = options;
    m->fvf_ = fvf;
    m->num_faces_ = num_faces;
    m->num_vertices_ = num_vertices;
    m->stride_ = stride;
    try {
        m->attrib_.assign(num_faces, 0);
    } catch (const std::bad_alloc &) {
        delete m;
        return E_OUTOFMEMORY;
    }
    device->AddRef();
    m->device_ = device;
    if (share_vb) {
        share_vb->AddRef();
        m->vb_ = share_vb;
    } else {
        hr = device->CreateVertexBuffer(UINT(vb_bytes), usage_from_options(options, true), fvf,
                                        pool_from_options(options, true), &m->vb_);
        if (FAILED(hr)) {
            m->Release();
            return hr;
        }
    }
    hr = device->CreateIndexBuffer(UINT(ib_bytes), usage_from_options(options, false),
                                   (options & D3DXMESH_32BIT) ? D3DFMT_INDEX32 : D3DFMT_INDEX16,
                                   pool_from_options(options, false), &m->ib_);
    if (FAILED(hr)) {
        m->Release();
        return hr;
    }
    *out = m;
    return D3D_OK;
}

Mesh::~Mesh()
{
    if (ib_) ib_->Release();
    if (vb_) vb_->Release();
    if (device_) device_->Release();
}

bool Mesh::implements(REFIID riid) const { return riid == IID_ID3DXBaseMesh || riid == IID_ID3DXMesh; }

HRESULT Mesh::GetDevice(LPDIRECT3DDEVICE8 *ppDevice)
{
    if (!ppDevice) return report_invalid_call("ID3DXMesh::GetDevice", "NULL ppDevice");
    device_->AddRef();
    *ppDevice = device_;
    return D3D_OK;
}

HRESULT Mesh::GetDeclaration(DWORD Declaration[MAX_FVF_DECL_SIZE])
{
    if (!Declaration) return report_invalid_call("ID3DXMesh::GetDeclaration", "NULL Declaration");
    return D3DXDeclaratorFromFVF(fvf_, Declaration);
}

HRESULT Mesh::GetVertexBuffer(LPDIRECT3DVERTEXBUFFER8 *ppVB)
{
    if (!ppVB) return report_invalid_call("ID3DXMesh::GetVertexBuffer", "NULL ppVB");
    vb_->AddRef();
    *ppVB = vb_;
    return D3D_OK;
}

HRESULT Mesh::GetIndexBuffer(LPDIRECT3DINDEXBUFFER8 *ppIB)
{
    if (!ppIB) return report_invalid_call("ID3DXMesh::GetIndexBuffer", "NULL ppIB");
    ib_->AddRef();
    *ppIB = ib_;
    return D3D_OK;
}

HRESULT Mesh::LockVertexBuffer(DWORD Flags, BYTE **ppData)
{
    if (!ppData) return report_invalid_call("ID3DXMesh::LockVertexBuffer", "NULL ppData");
    return vb_->Lock(0, 0, ppData, Flags);
}

HRESULT Mesh::UnlockVertexBuffer() { return vb_->Unlock(); }

HRESULT Mesh::LockIndexBuffer(DWORD Flags, BYTE **ppData)
{
    if (!ppData) return report_invalid_call("ID3DXMesh::LockIndexBuffer", "NULL ppData");
    return ib_->Lock(0, 0, ppData, Flags);
}

HRESULT Mesh::UnlockIndexBuffer() { return ib_->Unlock(); }

HRESULT Mesh::LockAttributeBuffer(DWORD Flags, DWORD **ppData)
{
    if (!ppData) return report_invalid_call("ID3DXMesh::LockAttributeBuffer", "NULL ppData");
    // A lock that may write invalidates the attribute table (Optimize rebuilds it).
    if (!(Flags & D3DLOCK_READONLY)) table_.clear();
    ++attrib_locks_;
    *ppData = attrib_.data();
    return D3D_OK;
}

HRESULT Mesh::UnlockAttributeBuffer()
{
    if (attrib_locks_ == 0)
        return report_invalid_call("ID3DXMesh::UnlockAttributeBuffer", "the attribute buffer is not locked");
    --attrib_locks_;
    return D3D_OK;
}

HRESULT Mesh::GetAttributeTable(D3DXATTRIBUTERANGE *pAttribTable, DWORD *pAttribTableSize)
{
    if (pAttribTableSize) *pAttribTableSize = DWORD(table_.size());
    if (pAttribTable && !table_.empty())
        std::memcpy(pAttribTable, table_.data(), table_.size() * sizeof(D3DXATTRIBUTERANGE));
    return D3D_OK;
}

HRESULT Mesh::DrawSubset(DWORD AttribId)
{
    static const char *const fn = "ID3DXMesh::DrawSubset";
    HRESULT hr = device_->SetVertexShader(fvf_);
    if (SUCCEEDED(hr)) hr = device_->SetStreamSource(0, vb_, stride_);
    if (SUCCEEDED(hr)) hr = device_->SetIndices(ib_, 0);
    if (FAILED(hr)) return report_invalid_call(fn, "the device refused the mesh's FVF, vertex or index buffer", hr);
    if (!table_.empty()) {
        // Attribute-sorted: one draw per range of this id.
        for (const D3DXATTRIBUTERANGE &r : table_) {
            if (r.AttribId != AttribId || r.FaceCount == 0) continue;
            hr = device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, r.VertexStart, r.VertexCount, r.FaceStart * 3,
                                               r.FaceCount);
            if (FAILED(hr)) return hr;
        }
        return D3D_OK;
    }
    // No attribute table: one draw per run of consecutive faces with this id.
    DWORD f = 0;
    while (f < num_faces_) {
        if (attrib_[f] != AttribId) {
            ++f;
            continue;
        }
        DWORD end = f;
        while (end < num_faces_ && attrib_[end] == AttribId) ++end;
        hr = device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, num_vertices_, f * 3, end - f);
        if (FAILED(hr)) return hr;
        f = end;
    }
    return D3D_OK;
}

HRESULT Mesh::read(const char *fn, MeshData *out) { return read_mesh(fn, this, true, out); }

HRESULT Mesh::write_indices(const char *, const std::vector<DWORD> &indices)
{
    BYTE *p = nullptr;
    HRESULT hr = ib_->Lock(0, 0, &p, 0);
    if (FAILED(hr)) return hr;
    const size_t n = std::min(indices.size(), static_cast<size_t>(num_faces_) * 3);
    if (options_ & D3DXMESH_32BIT) {
        std::memcpy(p, indices.data(), n * 4);
    } else {
        WORD *w = reinterpret_cast<WORD *>(p);
        for (size_t i = 0; i < n; ++i) w[i] = WORD(indices[i]);
    }
    return ib_->Unlock();
}

HRESULT Mesh::write_vertices(const char *, const BYTE *data, size_t bytes)
{
    BYTE *p = nullptr;
    HRESULT hr = vb_->Lock(0, 0, &p, 0);
    if (FAILED(hr)) return hr;
    std::memcpy(p, data, std::min(bytes, static_cast<size_t>(num_vertices_) * stride_));
    return vb_->Unlock();
}

HRESULT Mesh::resize_vertices(const char *fn, DWORD num_vertices, const BYTE *data)
{
    if (num_vertices == 0) return report_invalid_call(fn, "the optimized mesh would have no vertices");
    if (!(options_ & D3DXMESH_32BIT) && num_vertices > 0x10000)
        return report_invalid_call(fn, "more than 65536 vertices with 16-bit indices after splitting vertices");
    const uint64_t bytes = uint64_t(num_vertices) * stride_;
    if (bytes > 0xFFFFFFFFull) return report_invalid_call(fn, "the vertex buffer would exceed 4 GiB");
    IDirect3DVertexBuffer8 *vb = nullptr;
    HRESULT hr = device_->CreateVertexBuffer(UINT(bytes), usage_from_options(options_, true), fvf_,
                                             pool_from_options(options_, true), &vb);
    if (FAILED(hr)) return hr;
    BYTE *p = nullptr;
    hr = vb->Lock(0, 0, &p, 0);
    if (FAILED(hr)) {
        vb->Release();
        return hr;
    }
    std::memcpy(p, data, size_t(bytes));
    vb->Unlock();
    vb_->Release();
    vb_ = vb;
    num_vertices_ = num_vertices;
    return D3D_OK;
}

// ---------------------------------------------------------------------------
// Clones
HRESULT Mesh::clone(const char *fn, DWORD options, DWORD fvf, IDirect3DDevice8 *device, ID3DXMesh **out)
{
    if (!out) return report_invalid_call(fn, "NULL ppCloneMesh");
    *out = nullptr;
    if (!device) return report_invalid_call(fn, "NULL pD3DDevice");
    const std::string err = mesh_fvf_error(fvf);
    if (!err.empty()) return report_invalid_call(fn, err.c_str());
    const bool share = (options & D3DXMESH_VB_SHARE) != 0;
    if (share && (fvf != fvf_ || device != device_))
        return report_invalid_call(fn, "D3DXMESH_VB_SHARE needs the same FVF and device as the source mesh");

    MeshData src;
    HRESULT hr = read(fn, &src);
    if (FAILED(hr)) return hr;
    Mesh *m = nullptr;
    hr = create(fn, num_faces_, num_vertices_, options, fvf, device, share ? vb_ : nullptr, &m);
    if (FAILED(hr)) return hr;

    if (!share) {
        // Copy the components both formats have; the others are zero.
        const FvfLayout a = fvf_layout(fvf_), b = fvf_layout(fvf);
        std::vector<BYTE> dst(static_cast<size_t>(num_vertices_) * b.size, 0);
        for (DWORD v = 0; v < num_vertices_; ++v) {
            const BYTE *s = src.vertices.data() + static_cast<size_t>(v) * a.size;
            BYTE *d = dst.data() + static_cast<size_t>(v) * b.size;
            std::memcpy(d, s, 4 * std::min(a.position_floats, b.position_floats));
            std::memcpy(d + 4 * b.position_floats, s + 4 * a.position_floats,
                        4 * std::min(a.blend_floats, b.blend_floats));
            if (a.normal >= 0 && b.normal >= 0) std::memcpy(d + b.normal, s + a.normal, 12);
            if (a.psize >= 0 && b.psize >= 0) std::memcpy(d + b.psize, s + a.psize, 4);
            if (a.diffuse >= 0 && b.diffuse >= 0) std::memcpy(d + b.diffuse, s + a.diffuse, 4);
            if (a.specular >= 0 && b.specular >= 0) std::memcpy(d + b.specular, s + a.specular, 4);
            for (UINT t = 0; t < std::min(a.tex_count, b.tex_count); ++t)
                std::memcpy(d + b.tex[t], s + a.tex[t], 4 * std::min(a.tex_dims[t], b.tex_dims[t]));
        }
        hr = m->write_vertices(fn, dst.data(), dst.size());
    }
    if (SUCCEEDED(hr)) hr = m->write_indices(fn, src.indices);
    if (FAILED(hr)) {
        m->Release();
        return hr;
    }
    m->attrib_ = attrib_;
    m->table_ = table_;
    *out = m;
    return D3D_OK;
}

HRESULT Mesh::CloneMeshFVF(DWORD Options, DWORD FVF, LPDIRECT3DDEVICE8 pD3DDevice, LPD3DXMESH *ppCloneMesh)
{
    return clone("ID3DXMesh::CloneMeshFVF", Options, FVF, pD3DDevice, ppCloneMesh);
}

HRESULT Mesh::CloneMesh(DWORD Options, CONST DWORD *pDeclaration, LPDIRECT3DDEVICE8 pD3DDevice, LPD3DXMESH *ppCloneMesh)
{
    static const char *const fn = "ID3DXMesh::CloneMesh";
    if (!pDeclaration) return report_invalid_call(fn, "NULL pDeclaration");
    DWORD fvf = 0;
    if (FAILED(D3DXFVFFromDeclarator(pDeclaration, &fvf)))
        return report_unsupported(fn, "a vertex declarator that is no FVF (vertex shaders)");
    return clone(fn, Options, fvf, pD3DDevice, ppCloneMesh);
}

HRESULT create_buffer(DWORD bytes, ID3DXBuffer **out)
{
    try {
        *out = new Buffer(bytes);
    } catch (const std::bad_alloc &) {
        *out = nullptr;
        return E_OUTOFMEMORY;
    }
    return D3D_OK;
}

} // namespace d3dx_compat

using namespace d3dx_compat;

// ---------------------------------------------------------------------------
// Declarators (D3D8 vertex shader declarations that describe an FVF)
namespace {
DWORD vsd_reg(DWORD reg, DWORD type) { return D3DVSD_REG(reg, type); }
} // namespace

extern "C" HRESULT WINAPI D3DXDeclaratorFromFVF(DWORD FVF, DWORD Declaration[MAX_FVF_DECL_SIZE])
{
    static const char *const fn = "D3DXDeclaratorFromFVF";
    if (!Declaration) return report_invalid_call(fn, "NULL Declaration");
    const std::string err = mesh_fvf_error(FVF);
    if (!err.empty()) return report_invalid_call(fn, err.c_str());
    const FvfLayout l = fvf_layout(FVF);
    DWORD n = 0;
    Declaration[n++] = D3DVSD_STREAM(0);
    Declaration[n++] = vsd_reg(D3DVSDE_POSITION, l.position_floats == 4 ? D3DVSDT_FLOAT4 : D3DVSDT_FLOAT3);
    if (l.blend_floats) {
        const bool ubyte4 = (FVF & D3DFVF_LASTBETA_UBYTE4) != 0;
        const UINT weights = l.blend_floats - (ubyte4 ? 1 : 0);
        if (weights) Declaration[n++] = vsd_reg(D3DVSDE_BLENDWEIGHT, D3DVSDT_FLOAT1 + (weights - 1));
        if (ubyte4) Declaration[n++] = vsd_reg(D3DVSDE_BLENDINDICES, D3DVSDT_UBYTE4);
    }
    if (l.normal >= 0) Declaration[n++] = vsd_reg(D3DVSDE_NORMAL, D3DVSDT_FLOAT3);
    if (l.psize >= 0) Declaration[n++] = vsd_reg(D3DVSDE_PSIZE, D3DVSDT_FLOAT1);
    if (l.diffuse >= 0) Declaration[n++] = vsd_reg(D3DVSDE_DIFFUSE, D3DVSDT_D3DCOLOR);
    if (l.specular >= 0) Declaration[n++] = vsd_reg(D3DVSDE_SPECULAR, D3DVSDT_D3DCOLOR);
    for (UINT t = 0; t < l.tex_count; ++t)
        Declaration[n++] = vsd_reg(D3DVSDE_TEXCOORD0 + t, D3DVSDT_FLOAT1 + (l.tex_dims[t] - 1));
    Declaration[n++] = D3DVSD_END();
    return D3D_OK;
}

extern "C" HRESULT WINAPI D3DXFVFFromDeclarator(CONST DWORD *pDeclarator, DWORD *pFVF)
{
    static const char *const fn = "D3DXFVFFromDeclarator";
    if (!pDeclarator || !pFVF) return report_invalid_call(fn, "NULL pDeclarator or pFVF");
    // One stream (0), then registers in FVF order with the FVF's data types.
    size_t i = 0;
    if (pDeclarator[i] != D3DVSD_STREAM(0)) return D3DERR_INVALIDCALL;
    ++i;
    DWORD fvf = 0;
    int stage = 0; // 0 position, 1 weights, 2 indices, 3 normal, 4 psize, 5 diffuse, 6 specular, 7+ texcoords
    UINT weights = 0;
    bool ubyte4 = false;
    DWORD tex = 0;
    for (; i < 64 && pDeclarator[i] != D3DVSD_END(); ++i) {
        const DWORD t = pDeclarator[i];
        if ((t & D3DVSD_TOKENTYPEMASK) != D3DVSD_MAKETOKENTYPE(D3DVSD_TOKEN_STREAMDATA) ||
            (t & D3DVSD_DATALOADTYPEMASK))
            return D3DERR_INVALIDCALL; // skips, constants, tessellator, other streams: no FVF
        if (t & ~(D3DVSD_TOKENTYPEMASK | D3DVSD_DATATYPEMASK | D3DVSD_VERTEXREGMASK)) return D3DERR_INVALIDCALL;
        const DWORD reg = t & D3DVSD_VERTEXREGMASK;
        const DWORD type = (t & D3DVSD_DATATYPEMASK) >> D3DVSD_DATATYPESHIFT;
        auto next = [&](int s) {
            if (s < stage) return false;
            stage = s + 1;
            return true;
        };
        if (reg == D3DVSDE_POSITION) {
            if (!next(0)) return D3DERR_INVALIDCALL;
            if (type == D3DVSDT_FLOAT3)
                fvf |= D3DFVF_XYZ;
            else if (type == D3DVSDT_FLOAT4)
                fvf |= D3DFVF_XYZRHW;
            else
                return D3DERR_INVALIDCALL;
        } else if (reg == D3DVSDE_BLENDWEIGHT) {
            if (!next(1) || type > D3DVSDT_FLOAT4 || (fvf & D3DFVF_POSITION_MASK) != D3DFVF_XYZ)
                return D3DERR_INVALIDCALL;
            weights = type + 1;
        } else if (reg == D3DVSDE_BLENDINDICES) {
            if (!next(2) || type != D3DVSDT_UBYTE4 || (fvf & D3DFVF_POSITION_MASK) != D3DFVF_XYZ)
                return D3DERR_INVALIDCALL;
            ubyte4 = true;
        } else if (reg == D3DVSDE_NORMAL) {
            if (!next(3) || type != D3DVSDT_FLOAT3) return D3DERR_INVALIDCALL;
            fvf |= D3DFVF_NORMAL;
        } else if (reg == D3DVSDE_PSIZE) {
            if (!next(4) || type != D3DVSDT_FLOAT1) return D3DERR_INVALIDCALL;
            fvf |= D3DFVF_PSIZE;
        } else if (reg == D3DVSDE_DIFFUSE) {
            if (!next(5) || type != D3DVSDT_D3DCOLOR) return D3DERR_INVALIDCALL;
            fvf |= D3DFVF_DIFFUSE;
        } else if (reg == D3DVSDE_SPECULAR) {
            if (!next(6) || type != D3DVSDT_D3DCOLOR) return D3DERR_INVALIDCALL;
            fvf |= D3DFVF_SPECULAR;
        } else if (reg >= D3DVSDE_TEXCOORD0 && reg <= D3DVSDE_TEXCOORD7) {
            if (reg - D3DVSDE_TEXCOORD0 != tex || type > D3DVSDT_FLOAT4) return D3DERR_INVALIDCALL;
            stage = 7;
            static const DWORD format[4] = {D3DFVF_TEXTUREFORMAT1, D3DFVF_TEXTUREFORMAT2, D3DFVF_TEXTUREFORMAT3,
                                            D3DFVF_TEXTUREFORMAT4};
            fvf |= format[type] << (16 + 2 * tex);
            ++tex;
        } else {
            return D3DERR_INVALIDCALL;
        }
    }
    if (i == 64 || !(fvf & D3DFVF_POSITION_MASK)) return D3DERR_INVALIDCALL;
    if (weights || ubyte4) {
        const UINT n = weights + (ubyte4 ? 1 : 0);
        if (n > 5) return D3DERR_INVALIDCALL;
        fvf = (fvf & ~DWORD(D3DFVF_POSITION_MASK)) | (D3DFVF_XYZB1 + 2 * (n - 1));
        if (ubyte4) fvf |= D3DFVF_LASTBETA_UBYTE4;
    }
    fvf |= tex << D3DFVF_TEXCOUNT_SHIFT;
    *pFVF = fvf;
    return D3D_OK;
}

extern "C" UINT WINAPI D3DXGetFVFVertexSize(DWORD FVF) { return fvf_layout(FVF).size; }

// ---------------------------------------------------------------------------
extern "C" HRESULT WINAPI D3DXCreateMeshFVF(DWORD NumFaces, DWORD NumVertices, DWORD Options, DWORD FVF,
                                            LPDIRECT3DDEVICE8 pD3D, LPD3DXMESH *ppMesh)
{
    static const char *const fn = "D3DXCreateMeshFVF";
    if (!ppMesh) return report_invalid_call(fn, "NULL ppMesh");
    if (Options & D3DXMESH_VB_SHARE) return report_invalid_call(fn, "D3DXMESH_VB_SHARE is only valid for Clone*");
    Mesh *m = nullptr;
    HRESULT hr = Mesh::create(fn, NumFaces, NumVertices, Options, FVF, pD3D, nullptr, &m);
    *ppMesh = m;
    return hr;
}

extern "C" HRESULT WINAPI D3DXCreateMesh(DWORD NumFaces, DWORD NumVertices, DWORD Options, CONST DWORD *pDeclaration,
                                         LPDIRECT3DDEVICE8 pD3D, LPD3DXMESH *ppMesh)
{
    static const char *const fn = "D3DXCreateMesh";
    if (!ppMesh) return report_invalid_call(fn, "NULL ppMesh");
    if (!pDeclaration) return report_invalid_call(fn, "NULL pDeclaration");
    DWORD fvf = 0;
    if (FAILED(D3DXFVFFromDeclarator(pDeclaration, &fvf)))
        return report_unsupported(fn, "a vertex declarator that is no FVF (vertex shaders)");
    return D3DXCreateMeshFVF(NumFaces, NumVertices, Options, fvf, pD3D, ppMesh);
}

extern "C" HRESULT WINAPI D3DXCreateBuffer(DWORD NumBytes, LPD3DXBUFFER *ppBuffer)
{
    if (!ppBuffer) return report_invalid_call("D3DXCreateBuffer", "NULL ppBuffer");
    return create_buffer(NumBytes, ppBuffer);
}
