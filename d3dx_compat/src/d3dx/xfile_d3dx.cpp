// xfile_d3dx.cpp - the d3dx8mesh.h .x functions: D3DXLoadMeshFromX,
// D3DXLoadMeshFromXInMemory and D3DXSaveMeshToX over the GL-free xfile module
// (xfile.h) and the public ID3DXMesh interface.
//
// Return values (docs/xfile.md):
// - NULL filename / memory / device / ppMesh, a zero size, an unknown Format or
//   a NULL pMaterials with NumMaterials > 0: D3DERR_INVALIDCALL.
// - A file that cannot be read, or malformed content: D3DXERR_INVALIDDATA with
//   one line "d3dx_compat: <function>: <file>: line N|byte N: <why>" on stderr.
// - A well-formed file without any mesh: E_FAIL (as native).
// - More than 65536 vertices without D3DXMESH_32BIT: D3DERR_INVALIDCALL.
// - Saving: a mesh whose FVF has components the .x Mesh templates cannot hold
//   (anything beyond XYZ, NORMAL, DIFFUSE and one 2D texture coordinate):
//   D3DERR_INVALIDCALL; the file is written atomically (write_file_atomic):
//   a failed write leaves an existing file as it was (E_FAIL), a directory or
//   device node as the target is D3DERR_INVALIDCALL.
// On failure no output pointer is written.
#include "d3dx8mesh.h"
#include "d3dx_call.h"

#include "d3dx/mesh.h"
#include "device/diagnostics.h"
#include "image_codec.h"
#include "xfile.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace d3dx_compat {
namespace {

// Adjacency of the merged mesh: each source mesh's own GenerateAdjacency(0.0f)
// (faces of different meshes are never adjacent), face ids offset.
void part_adjacency(const xfile::MeshData &md, DWORD *out)
{
    const size_t parts = md.part_first_face.size();
    for (size_t p = 0; p < parts; ++p) {
        const uint32_t f0 = md.part_first_face[p], v0 = md.part_first_vertex[p];
        const uint32_t f1 = p + 1 < parts ? md.part_first_face[p + 1] : static_cast<uint32_t>(md.num_faces());
        const uint32_t v1 = p + 1 < parts ? md.part_first_vertex[p + 1] : static_cast<uint32_t>(md.num_vertices());
        MeshData m;
        m.fvf = D3DFVF_XYZ;
        m.stride = 12;
        m.num_vertices = v1 - v0;
        m.num_faces = f1 - f0;
        m.vertices.resize(static_cast<size_t>(m.num_vertices) * 12);
        std::memcpy(m.vertices.data(), md.positions.data() + static_cast<size_t>(v0) * 3, m.vertices.size());
        m.indices.resize(static_cast<size_t>(m.num_faces) * 3);
        for (size_t i = 0; i < m.indices.size(); ++i) m.indices[i] = md.indices[static_cast<size_t>(f0) * 3 + i] - v0;
        const std::vector<DWORD> reps = point_reps_from_positions(m, 0.0f);
        DWORD *adj = out + static_cast<size_t>(f0) * 3;
        adjacency_from_point_reps(m.indices, m.num_faces, reps.data(), adj);
        for (size_t i = 0; i < m.indices.size(); ++i)
            if (adj[i] != 0xFFFFFFFFu) adj[i] += f0;
    }
}

HRESULT create_d3dx_mesh(const char *fn, const xfile::MeshData &md, DWORD options, IDirect3DDevice8 *device,
                         LPD3DXBUFFER *ppAdjacency, LPD3DXBUFFER *ppMaterials, DWORD *pNumMaterials, LPD3DXMESH *ppMesh,
                         const std::string &source)
{
    const DWORD nv = static_cast<DWORD>(md.num_vertices()), nf = static_cast<DWORD>(md.num_faces());
    if (nf == 0) return d3dx_fail(fn, D3DXERR_INVALIDDATA, source + ": the mesh has vertices but no faces");
    if (!(options & D3DXMESH_32BIT) && nv > 0x10000)
        return d3dx_fail(fn, D3DERR_INVALIDCALL,
                         source + ": " + std::to_string(nv) + " vertices need 32-bit indices (D3DXMESH_32BIT)");
    ComRef<ID3DXMesh> mesh;
    HRESULT hr = D3DXCreateMeshFVF(nf, nv, options, md.fvf, device, &mesh.p);
    if (FAILED(hr)) return hr;

    BYTE *vb = nullptr;
    hr = mesh.p->LockVertexBuffer(0, &vb);
    if (FAILED(hr)) return hr;
    const UINT stride = D3DXGetFVFVertexSize(md.fvf);
    for (DWORD v = 0; v < nv; ++v) {
        BYTE *o = vb + static_cast<size_t>(v) * stride;
        std::memcpy(o, &md.positions[static_cast<size_t>(v) * 3], 12);
        o += 12;
        if (md.fvf & D3DFVF_NORMAL) {
            std::memcpy(o, &md.normals[static_cast<size_t>(v) * 3], 12);
            o += 12;
        }
        if (md.fvf & D3DFVF_DIFFUSE) {
            std::memcpy(o, &md.colors[v], 4);
            o += 4;
        }
        if (md.fvf & D3DFVF_TEX1) std::memcpy(o, &md.texcoords[static_cast<size_t>(v) * 2], 8);
    }
    mesh.p->UnlockVertexBuffer();

    BYTE *ib = nullptr;
    hr = mesh.p->LockIndexBuffer(0, &ib);
    if (FAILED(hr)) return hr;
    if (options & D3DXMESH_32BIT) {
        std::memcpy(ib, md.indices.data(), md.indices.size() * 4);
    } else {
        WORD *w = reinterpret_cast<WORD *>(ib);
        for (size_t i = 0; i < md.indices.size(); ++i) w[i] = static_cast<WORD>(md.indices[i]);
    }
    mesh.p->UnlockIndexBuffer();

    DWORD *attr = nullptr;
    hr = mesh.p->LockAttributeBuffer(0, &attr);
    if (FAILED(hr)) return hr;
    std::memcpy(attr, md.attributes.data(), md.attributes.size() * 4);
    mesh.p->UnlockAttributeBuffer();
    // The faces are already in attribute order: this builds the attribute table
    // (GetAttributeTable) as native's load does, without moving anything.
    hr = mesh.p->OptimizeInplace(D3DXMESHOPT_ATTRSORT | D3DXMESHOPT_IGNOREVERTS, nullptr, nullptr, nullptr, nullptr);
    if (FAILED(hr)) return hr;

    ComRef<ID3DXBuffer> adjacency, materials;
    if (ppAdjacency) {
        hr = D3DXCreateBuffer(nf * 3 * sizeof(DWORD), &adjacency.p);
        if (FAILED(hr)) return hr;
        part_adjacency(md, static_cast<DWORD *>(adjacency.p->GetBufferPointer()));
    }
    const DWORD nm = static_cast<DWORD>(md.materials.size());
    if (ppMaterials) {
        size_t bytes = nm * sizeof(D3DXMATERIAL);
        for (const xfile::Material &m : md.materials)
            if (m.has_texture) bytes += m.texture.size() + 1;
        if (bytes > 0xFFFFFFFFu) return d3dx_fail(fn, D3DXERR_INVALIDDATA, source + ": material names too long");
        hr = D3DXCreateBuffer(static_cast<DWORD>(bytes), &materials.p);
        if (FAILED(hr)) return hr;
        BYTE *base = static_cast<BYTE *>(materials.p->GetBufferPointer());
        std::memset(base, 0, bytes);
        D3DXMATERIAL *out = reinterpret_cast<D3DXMATERIAL *>(base);
        char *strings = reinterpret_cast<char *>(out + nm);
        for (DWORD i = 0; i < nm; ++i) {
            const xfile::Material &m = md.materials[i];
            D3DMATERIAL8 &d = out[i].MatD3D;
            std::memcpy(&d.Diffuse, m.diffuse, 16);
            std::memcpy(&d.Ambient, m.ambient, 16);
            std::memcpy(&d.Specular, m.specular, 16);
            std::memcpy(&d.Emissive, m.emissive, 16);
            d.Power = m.power;
            out[i].pTextureFilename = nullptr;
            if (m.has_texture) {
                std::memcpy(strings, m.texture.c_str(), m.texture.size() + 1);
                out[i].pTextureFilename = strings;
                strings += m.texture.size() + 1;
            }
        }
    }
    *ppMesh = mesh.detach();
    if (ppAdjacency) *ppAdjacency = adjacency.detach();
    if (ppMaterials) *ppMaterials = materials.detach();
    if (pNumMaterials) *pNumMaterials = nm;
    return D3D_OK;
}

HRESULT load(const char *fn, const void *data, size_t size, const std::string &source, DWORD options,
             IDirect3DDevice8 *device, LPD3DXBUFFER *ppAdjacency, LPD3DXBUFFER *ppMaterials, DWORD *pNumMaterials,
             LPD3DXMESH *ppMesh)
{
    xfile::MeshData md;
    const xfile::Status st = xfile::load_mesh(data, size, source, &md);
    if (st.code == xfile::Status::NoMesh) return d3dx_fail(fn, E_FAIL, st.message);
    if (!st.ok()) return d3dx_fail(fn, D3DXERR_INVALIDDATA, st.message);
    return create_d3dx_mesh(fn, md, options, device, ppAdjacency, ppMaterials, pNumMaterials, ppMesh, source);
}

} // namespace
} // namespace d3dx_compat

using namespace d3dx_compat;

extern "C" {

HRESULT WINAPI D3DXLoadMeshFromXInMemory(PBYTE Memory, DWORD SizeOfMemory, DWORD Options, LPDIRECT3DDEVICE8 pD3D,
                                         LPD3DXBUFFER *ppAdjacency, LPD3DXBUFFER *ppMaterials, DWORD *pNumMaterials,
                                         LPD3DXMESH *ppMesh)
{
    static const char *const fn = "D3DXLoadMeshFromXInMemory";
    if (!Memory) return report_invalid_call(fn, "NULL Memory");
    if (!SizeOfMemory) return report_invalid_call(fn, "SizeOfMemory 0");
    if (!pD3D) return report_invalid_call(fn, "NULL device");
    if (!ppMesh) return report_invalid_call(fn, "NULL ppMesh");
    return load(fn, Memory, SizeOfMemory, "<memory>", Options, pD3D, ppAdjacency, ppMaterials, pNumMaterials, ppMesh);
}

HRESULT WINAPI D3DXLoadMeshFromX(LPSTR pFilename, DWORD Options, LPDIRECT3DDEVICE8 pD3D, LPD3DXBUFFER *ppAdjacency,
                                 LPD3DXBUFFER *ppMaterials, DWORD *pNumMaterials, LPD3DXMESH *ppMesh)
{
    static const char *const fn = "D3DXLoadMeshFromX";
    if (!pFilename) return report_invalid_call(fn, "NULL pFilename");
    if (!pD3D) return report_invalid_call(fn, "NULL device");
    if (!ppMesh) return report_invalid_call(fn, "NULL ppMesh");
    std::vector<uint8_t> bytes;
    const ImageStatus rd = read_file_bytes(pFilename, &bytes);
    if (!rd.ok()) return d3dx_fail(fn, D3DXERR_INVALIDDATA, rd.message);
    return load(fn, bytes.data(), bytes.size(), pFilename, Options, pD3D, ppAdjacency, ppMaterials, pNumMaterials,
                ppMesh);
}

HRESULT WINAPI D3DXSaveMeshToX(LPSTR pFilename, LPD3DXMESH pMesh, CONST DWORD *pAdjacency,
                               CONST LPD3DXMATERIAL pMaterials, DWORD NumMaterials, DWORD Format)
{
    static const char *const fn = "D3DXSaveMeshToX";
    (void)pAdjacency; // the .x Mesh has no adjacency: read never (native writes none either)
    if (!pFilename) return report_invalid_call(fn, "NULL pFilename");
    if (!pMesh) return report_invalid_call(fn, "NULL pMesh");
    if (Format & ~DWORD(DXFILEFORMAT_TEXT | DXFILEFORMAT_COMPRESSED))
        return report_invalid_call(
            fn, ("unknown Format " + std::to_string(Format) + " (DXFILEFORMAT_BINARY, _TEXT, optionally | _COMPRESSED)")
                    .c_str());
    if (NumMaterials && !pMaterials) return report_invalid_call(fn, "NULL pMaterials with NumMaterials > 0");
    const DWORD fvf = pMesh->GetFVF();
    const DWORD allowed = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_TEX1;
    if ((fvf & D3DFVF_POSITION_MASK) != D3DFVF_XYZ || (fvf & ~allowed & ~D3DFVF_TEXCOUNT_MASK) ||
        (fvf & D3DFVF_TEXCOUNT_MASK) > D3DFVF_TEX1 || (fvf >> 16) != 0) {
        char b[128];
        std::snprintf(b, sizeof b,
                      "FVF 0x%X has components the .x Mesh templates cannot hold (only XYZ, NORMAL, DIFFUSE, TEX1 with "
                      "2D coordinates are written)",
                      static_cast<unsigned>(fvf));
        return report_invalid_call(fn, b);
    }
    MeshData m;
    HRESULT hr = read_mesh(fn, pMesh, true, &m);
    if (FAILED(hr)) return hr;
    xfile::MeshData md;
    md.fvf = fvf;
    md.positions.resize(static_cast<size_t>(m.num_vertices) * 3);
    if (fvf & D3DFVF_NORMAL) md.normals.resize(static_cast<size_t>(m.num_vertices) * 3);
    if (fvf & D3DFVF_DIFFUSE) md.colors.resize(m.num_vertices);
    if (fvf & D3DFVF_TEX1) md.texcoords.resize(static_cast<size_t>(m.num_vertices) * 2);
    for (DWORD v = 0; v < m.num_vertices; ++v) {
        const BYTE *p = m.vertices.data() + static_cast<size_t>(v) * m.stride;
        std::memcpy(&md.positions[static_cast<size_t>(v) * 3], p, 12);
        p += 12;
        if (fvf & D3DFVF_NORMAL) {
            std::memcpy(&md.normals[static_cast<size_t>(v) * 3], p, 12);
            p += 12;
        }
        if (fvf & D3DFVF_DIFFUSE) {
            std::memcpy(&md.colors[v], p, 4);
            p += 4;
        }
        if (fvf & D3DFVF_TEX1) std::memcpy(&md.texcoords[static_cast<size_t>(v) * 2], p, 8);
    }
    md.indices.assign(m.indices.begin(), m.indices.end());
    md.attributes.resize(m.num_faces);
    DWORD *attr = nullptr;
    hr = pMesh->LockAttributeBuffer(D3DLOCK_READONLY, &attr);
    if (FAILED(hr)) return hr;
    std::memcpy(md.attributes.data(), attr, md.attributes.size() * 4);
    pMesh->UnlockAttributeBuffer();
    for (DWORD i = 0; i < NumMaterials; ++i) {
        xfile::Material x;
        const D3DMATERIAL8 &d = pMaterials[i].MatD3D;
        std::memcpy(x.diffuse, &d.Diffuse, 16);
        std::memcpy(x.ambient, &d.Ambient, 16);
        std::memcpy(x.specular, &d.Specular, 16);
        std::memcpy(x.emissive, &d.Emissive, 16);
        x.power = d.Power;
        if (pMaterials[i].pTextureFilename) {
            x.has_texture = true;
            x.texture = pMaterials[i].pTextureFilename;
        }
        md.materials.push_back(std::move(x));
    }
    if (md.materials.empty()) md.attributes.clear(); // no MeshMaterialList is written
    xfile::SaveFormat sf;
    const bool text = (Format & DXFILEFORMAT_TEXT) != 0, zip = (Format & DXFILEFORMAT_COMPRESSED) != 0;
    sf = text ? (zip ? xfile::SaveFormat::CompressedText : xfile::SaveFormat::Text)
              : (zip ? xfile::SaveFormat::CompressedBinary : xfile::SaveFormat::Binary);
    std::vector<uint8_t> bytes;
    const xfile::Status ws = xfile::write_mesh(md, sf, &bytes);
    if (!ws.ok()) return d3dx_fail(fn, D3DERR_INVALIDCALL, std::string(pFilename) + ": " + ws.message);
    const ImageStatus wr = write_file_atomic(pFilename, bytes.data(), bytes.size());
    if (wr.code == ImageStatus::BadTarget) return d3dx_fail(fn, D3DERR_INVALIDCALL, wr.message);
    if (!wr.ok()) return d3dx_fail(fn, E_FAIL, wr.message);
    return D3D_OK;
}

} // extern "C"
