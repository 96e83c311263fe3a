// ID3DXMesh over the public IDirect3DDevice8 API (d3dx8mesh.h), and the CPU
// helpers the mesh functions share: FVF layout, reading/writing a mesh's
// buffers, point representatives and adjacency.
//
// A Mesh holds one vertex buffer and one index buffer of its device (16-bit
// indices unless D3DXMESH_32BIT), the attribute id of every face in system
// memory, and the attribute table Optimize(ATTRSORT) builds. It holds a
// reference to its device (released with the mesh) and to both buffers.
#pragma once

#include <string>
#include <vector>

#include "d3dx8mesh.h"
#include "device/com_object.h"

namespace d3dx_compat {

// ---- FVF layout -----------------------------------------------------------
struct FvfLayout {
    UINT size = 0;            // bytes per vertex
    UINT position = 0;        // offset of the position (always 0)
    UINT position_floats = 0; // 3 (XYZ*, blend weights follow) or 4 (XYZRHW)
    UINT blend_floats = 0;    // blend weights, as floats (the UBYTE4 index counts as one)
    int normal = -1;          // offsets, -1 if absent
    int psize = -1;
    int diffuse = -1;
    int specular = -1;
    UINT tex_count = 0;
    int tex[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
    UINT tex_dims[8] = {0, 0, 0, 0, 0, 0, 0, 0};
};
// Empty string if FVF is a vertex format a mesh can hold; else why not.
std::string mesh_fvf_error(DWORD fvf);
FvfLayout fvf_layout(DWORD fvf);

// ---- reading a mesh through the public interface ---------------------------
struct MeshData {
    DWORD fvf = 0;
    UINT stride = 0;
    DWORD num_vertices = 0;
    DWORD num_faces = 0;
    std::vector<BYTE> vertices; // num_vertices * stride
    std::vector<DWORD> indices; // num_faces * 3, widened to 32 bits
};
// Reads vertices (optionally) and indices of any ID3DXBaseMesh.
HRESULT read_mesh(const char *function, ID3DXBaseMesh *mesh, bool want_vertices, MeshData *out);
inline const float *vertex_position(const MeshData &m, DWORD v)
{
    return reinterpret_cast<const float *>(m.vertices.data() + static_cast<size_t>(v) * m.stride);
}

// ---- adjacency -------------------------------------------------------------
// Point representatives from positions: epsilon < 0 identity; 0: exactly equal
// positions; > 0: positions closer than epsilon (the lowest such index).
std::vector<DWORD> point_reps_from_positions(const MeshData &m, float epsilon);
// Adjacency (3 per face, 0xffffffff = none) of faces sharing an edge of point
// representatives with opposite winding. Degenerate edges have no neighbour.
void adjacency_from_point_reps(const std::vector<DWORD> &indices, DWORD num_faces, const DWORD *point_reps,
                               DWORD *adjacency);

// ---- the mesh --------------------------------------------------------------
class Mesh final : public ComObject<ID3DXMesh> {
public:
    // share_vb: an existing vertex buffer of the same device and format
    // (D3DXMESH_VB_SHARE clones); nullptr creates one.
    static HRESULT create(const char *function, DWORD num_faces, DWORD num_vertices, DWORD options, DWORD fvf,
                          IDirect3DDevice8 *device, IDirect3DVertexBuffer8 *share_vb, Mesh **out);

    HRESULT STDMETHODCALLTYPE DrawSubset(DWORD AttribId) override;
    DWORD STDMETHODCALLTYPE GetNumFaces() override { return num_faces_; }
    DWORD STDMETHODCALLTYPE GetNumVertices() override { return num_vertices_; }
    DWORD STDMETHODCALLTYPE GetFVF() override { return fvf_; }
    HRESULT STDMETHODCALLTYPE GetDeclaration(DWORD Declaration[MAX_FVF_DECL_SIZE]) override;
    DWORD STDMETHODCALLTYPE GetOptions() override { return options_; }
    HRESULT STDMETHODCALLTYPE GetDevice(LPDIRECT3DDEVICE8 *ppDevice) override;
    HRESULT STDMETHODCALLTYPE CloneMeshFVF(DWORD Options, DWORD FVF, LPDIRECT3DDEVICE8 pD3DDevice,
                                           LPD3DXMESH *ppCloneMesh) override;
    HRESULT STDMETHODCALLTYPE CloneMesh(DWORD Options, CONST DWORD *pDeclaration, LPDIRECT3DDEVICE8 pD3DDevice,
                                        LPD3DXMESH *ppCloneMesh) override;
    HRESULT STDMETHODCALLTYPE GetVertexBuffer(LPDIRECT3DVERTEXBUFFER8 *ppVB) override;
    HRESULT STDMETHODCALLTYPE GetIndexBuffer(LPDIRECT3DINDEXBUFFER8 *ppIB) override;
    HRESULT STDMETHODCALLTYPE LockVertexBuffer(DWORD Flags, BYTE **ppData) override;
    HRESULT STDMETHODCALLTYPE UnlockVertexBuffer() override;
    HRESULT STDMETHODCALLTYPE LockIndexBuffer(DWORD Flags, BYTE **ppData) override;
    HRESULT STDMETHODCALLTYPE UnlockIndexBuffer() override;
    HRESULT STDMETHODCALLTYPE GetAttributeTable(D3DXATTRIBUTERANGE *pAttribTable, DWORD *pAttribTableSize) override;
    HRESULT STDMETHODCALLTYPE ConvertPointRepsToAdjacency(CONST DWORD *pPRep, DWORD *pAdjacency) override;
    HRESULT STDMETHODCALLTYPE ConvertAdjacencyToPointReps(CONST DWORD *pAdjacency, DWORD *pPRep) override;
    HRESULT STDMETHODCALLTYPE GenerateAdjacency(FLOAT Epsilon, DWORD *pAdjacency) override;
    HRESULT STDMETHODCALLTYPE LockAttributeBuffer(DWORD Flags, DWORD **ppData) override;
    HRESULT STDMETHODCALLTYPE UnlockAttributeBuffer() override;
    HRESULT STDMETHODCALLTYPE Optimize(DWORD Flags, CONST DWORD *pAdjacencyIn, DWORD *pAdjacencyOut, DWORD *pFaceRemap,
                                       LPD3DXBUFFER *ppVertexRemap, LPD3DXMESH *ppOptMesh) override;
    HRESULT STDMETHODCALLTYPE OptimizeInplace(DWORD Flags, CONST DWORD *pAdjacencyIn, DWORD *pAdjacencyOut,
                                              DWORD *pFaceRemap, LPD3DXBUFFER *ppVertexRemap) override;

    // CPU access for the implementation (mesh_optimize.cpp, shapes).
    HRESULT read(const char *function, MeshData *out);
    HRESULT write_indices(const char *function, const std::vector<DWORD> &indices);
    HRESULT write_vertices(const char *function, const BYTE *data, size_t bytes);
    // Replaces the vertex buffer by one of num_vertices (Optimize that adds or removes vertices).
    HRESULT resize_vertices(const char *function, DWORD num_vertices, const BYTE *data);
    std::vector<DWORD> &attributes() { return attrib_; }
    std::vector<D3DXATTRIBUTERANGE> &attribute_table() { return table_; }
    bool uses_32bit_indices() const { return (options_ & D3DXMESH_32BIT) != 0; }

private:
    Mesh() = default;
    ~Mesh() override;
    bool implements(REFIID riid) const override;
    HRESULT clone(const char *function, DWORD options, DWORD fvf, IDirect3DDevice8 *device, ID3DXMesh **out);

    IDirect3DDevice8 *device_ = nullptr;
    IDirect3DVertexBuffer8 *vb_ = nullptr;
    IDirect3DIndexBuffer8 *ib_ = nullptr;
    DWORD options_ = 0;
    DWORD fvf_ = 0;
    DWORD num_faces_ = 0;
    DWORD num_vertices_ = 0;
    UINT stride_ = 0;
    std::vector<DWORD> attrib_;
    std::vector<D3DXATTRIBUTERANGE> table_;
    int attrib_locks_ = 0;
};

// The D3DX buffer (D3DXCreateBuffer): zero-filled bytes.
HRESULT create_buffer(DWORD bytes, ID3DXBuffer **out);

} // namespace d3dx_compat
