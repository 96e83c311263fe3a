/* d3dx8mesh.h - D3DX8 meshes with the DirectX 8.1 SDK's names, values and
 * signatures: ID3DXBaseMesh / ID3DXMesh, D3DXCreateMesh(FVF), the bounding,
 * normal and ray helpers, and the .x file functions.
 *
 * WHAT IT DOES: a mesh keeps its vertices and 16-bit (32-bit with
 * D3DXMESH_32BIT) indices in an IDirect3DVertexBuffer8 / IDirect3DIndexBuffer8
 * of the device it was created on (it holds a reference to that device), and
 * its attribute ids (one DWORD per face) in system memory. Everything is done
 * through the public IDirect3DDevice8 interface, so a mesh works on any device
 * that implements vertex/index buffers and DrawIndexedPrimitive.
 * Vertex declarations (D3DXCreateMesh, CloneMesh, GetDeclaration) are D3D8
 * vertex-shader declarators; a declarator is accepted when it describes an FVF
 * (one stream, the FVF's registers in FVF order, D3DXFVFFromDeclarator
 * succeeds). docs/coverage.md lists every supported call and value.
 *
 * DOES NOT: provide ID3DXPMesh, ID3DXSPMesh, ID3DXSkinMesh or the functions
 * that create them (progressive and skinned meshes), D3DXCleanMesh,
 * D3DXValidMesh, D3DXWeldVertices, D3DXSplitMesh, D3DXTessellateNPatches,
 * D3DXComputeTangent, D3DXConvertMeshSubsetTo(Single)Strip(s),
 * D3DXLoadMeshFromXResource or D3DXLoadMeshFromXof (no IDirectXFile here):
 * they are not declared, so code using them fails to compile rather than at
 * run time.
 * Public header: compiles as C++11.
 */
#ifndef D3DX_COMPAT_D3DX8MESH_H
#define D3DX_COMPAT_D3DX8MESH_H

#include "d3d8.h"
#include "d3dx8core.h"
#include "d3dx8math.h"

/* ---- dxfile.h: the .x file formats (D3DXSaveMeshToX's Format) ----
 * DXFILEFORMAT_COMPRESSED is OR'd with TEXT or BINARY. */
#ifndef DXFILEFORMAT_BINARY
typedef DWORD DXFILEFORMAT;
#define DXFILEFORMAT_BINARY 0
#define DXFILEFORMAT_TEXT 1
#define DXFILEFORMAT_COMPRESSED 2
#endif

/* ---- D3D8 vertex shader declarator tokens (d3d8types.h in the SDK) ----
 * Only what D3DXCreateMesh / CloneMesh / GetDeclaration use. */
#ifndef D3DVSD_TOKENTYPESHIFT
#define D3DVSD_TOKEN_NOP 0
#define D3DVSD_TOKEN_STREAM 1
#define D3DVSD_TOKEN_STREAMDATA 2
#define D3DVSD_TOKEN_TESSELLATOR 3
#define D3DVSD_TOKEN_CONSTMEM 4
#define D3DVSD_TOKEN_EXT 5
#define D3DVSD_TOKEN_END 7
#define D3DVSD_TOKENTYPESHIFT 29
#define D3DVSD_TOKENTYPEMASK (7u << D3DVSD_TOKENTYPESHIFT)
#define D3DVSD_STREAMNUMBERSHIFT 0
#define D3DVSD_STREAMNUMBERMASK (0xFu << D3DVSD_STREAMNUMBERSHIFT)
#define D3DVSD_DATALOADTYPESHIFT 28
#define D3DVSD_DATALOADTYPEMASK (0x1u << D3DVSD_DATALOADTYPESHIFT)
#define D3DVSD_DATATYPESHIFT 16
#define D3DVSD_DATATYPEMASK (0xFu << D3DVSD_DATATYPESHIFT)
#define D3DVSD_SKIPCOUNTSHIFT 16
#define D3DVSD_SKIPCOUNTMASK (0xFu << D3DVSD_SKIPCOUNTSHIFT)
#define D3DVSD_VERTEXREGSHIFT 0
#define D3DVSD_VERTEXREGMASK (0x1Fu << D3DVSD_VERTEXREGSHIFT)
#define D3DVSD_VERTEXREGINSHIFT 20
#define D3DVSD_VERTEXREGINMASK (0xFu << D3DVSD_VERTEXREGINSHIFT)
#define D3DVSD_CONSTCOUNTSHIFT 25
#define D3DVSD_CONSTCOUNTMASK (0xFu << D3DVSD_CONSTCOUNTSHIFT)
#define D3DVSD_CONSTADDRESSSHIFT 0
#define D3DVSD_CONSTADDRESSMASK (0x7Fu << D3DVSD_CONSTADDRESSSHIFT)
#define D3DVSD_STREAMTESSSHIFT 28
#define D3DVSD_STREAMTESSMASK (1u << D3DVSD_STREAMTESSSHIFT)
#define D3DVSD_MAKETOKENTYPE(tokenType) ((((DWORD)(tokenType)) << D3DVSD_TOKENTYPESHIFT) & D3DVSD_TOKENTYPEMASK)
#define D3DVSD_STREAM(_StreamNumber) (D3DVSD_MAKETOKENTYPE(D3DVSD_TOKEN_STREAM) | (DWORD)(_StreamNumber))
#define D3DVSD_STREAM_TESS() (D3DVSD_MAKETOKENTYPE(D3DVSD_TOKEN_STREAM) | (D3DVSD_STREAMTESSMASK))
#define D3DVSD_REG(_VertexRegister, _Type)                                                                             \
    (D3DVSD_MAKETOKENTYPE(D3DVSD_TOKEN_STREAMDATA) | ((DWORD)(_Type) << D3DVSD_DATATYPESHIFT) |                        \
     (DWORD)(_VertexRegister))
#define D3DVSD_SKIP(_DWORDCount)                                                                                       \
    (D3DVSD_MAKETOKENTYPE(D3DVSD_TOKEN_STREAMDATA) | 0x10000000u | ((DWORD)(_DWORDCount) << D3DVSD_SKIPCOUNTSHIFT))
#define D3DVSD_CONST(_ConstantAddress, _Count)                                                                         \
    (D3DVSD_MAKETOKENTYPE(D3DVSD_TOKEN_CONSTMEM) | ((DWORD)(_Count) << D3DVSD_CONSTCOUNTSHIFT) |                       \
     (DWORD)(_ConstantAddress))
#define D3DVSD_END() 0xFFFFFFFFu
#define D3DVSD_NOP() 0x00000000u
#define D3DVSDT_FLOAT1 0x00
#define D3DVSDT_FLOAT2 0x01
#define D3DVSDT_FLOAT3 0x02
#define D3DVSDT_FLOAT4 0x03
#define D3DVSDT_D3DCOLOR 0x04
#define D3DVSDT_UBYTE4 0x05
#define D3DVSDT_SHORT2 0x06
#define D3DVSDT_SHORT4 0x07
#define D3DVSDE_POSITION 0
#define D3DVSDE_BLENDWEIGHT 1
#define D3DVSDE_BLENDINDICES 2
#define D3DVSDE_NORMAL 3
#define D3DVSDE_PSIZE 4
#define D3DVSDE_DIFFUSE 5
#define D3DVSDE_SPECULAR 6
#define D3DVSDE_TEXCOORD0 7
#define D3DVSDE_TEXCOORD1 8
#define D3DVSDE_TEXCOORD2 9
#define D3DVSDE_TEXCOORD3 10
#define D3DVSDE_TEXCOORD4 11
#define D3DVSDE_TEXCOORD5 12
#define D3DVSDE_TEXCOORD6 13
#define D3DVSDE_TEXCOORD7 14
#define D3DVSDE_POSITION2 15
#define D3DVSDE_NORMAL2 16
#endif

/* ---- D3DX error codes (d3dx8mesh.h) ---- */
#ifndef _FACDD
#define _FACDD 0x876
#endif
#ifndef MAKE_DDHRESULT
#define MAKE_DDHRESULT(code) MAKE_HRESULT(1, _FACDD, code)
#endif
#ifndef D3DXERR_CANNOTMODIFYINDEXBUFFER
#define D3DXERR_CANNOTMODIFYINDEXBUFFER MAKE_DDHRESULT(2900) /* 0x88760B54 */
#endif
#ifndef D3DXERR_INVALIDMESH
#define D3DXERR_INVALIDMESH MAKE_DDHRESULT(2901) /* 0x88760B55 */
#endif
#ifndef D3DXERR_CANNOTATTRSORT
#define D3DXERR_CANNOTATTRSORT MAKE_DDHRESULT(2902) /* 0x88760B56 */
#endif
#ifndef D3DXERR_SKINNINGNOTSUPPORTED
#define D3DXERR_SKINNINGNOTSUPPORTED MAKE_DDHRESULT(2903) /* 0x88760B57 */
#endif
#ifndef D3DXERR_TOOMANYINFLUENCES
#define D3DXERR_TOOMANYINFLUENCES MAKE_DDHRESULT(2904) /* 0x88760B58 */
#endif
#ifndef D3DXERR_INVALIDDATA
#define D3DXERR_INVALIDDATA MAKE_DDHRESULT(2905) /* 0x88760B59 */
#endif
#ifndef D3DXERR_LOADEDMESHASNODATA
#define D3DXERR_LOADEDMESHASNODATA MAKE_DDHRESULT(2906) /* 0x88760B5A */
#endif

/* {2A835771-BF4D-43f4-8E14-82A809F17D8A} */
static const IID IID_ID3DXBaseMesh = {0x2a835771, 0xbf4d, 0x43f4, {0x8e, 0x14, 0x82, 0xa8, 0x09, 0xf1, 0x7d, 0x8a}};
/* {CCAE5C3B-4DD1-4d0f-997E-4684CA64557F} */
static const IID IID_ID3DXMesh = {0xccae5c3b, 0x4dd1, 0x4d0f, {0x99, 0x7e, 0x46, 0x84, 0xca, 0x64, 0x55, 0x7f}};

/* Mesh options - lower 3 bytes only, the upper byte is used by D3DXMESHOPT_*. */
enum _D3DXMESH {
    D3DXMESH_32BIT = 0x001,                   /* 32-bit indices; 16-bit if not set */
    D3DXMESH_DONOTCLIP = 0x002,               /* D3DUSAGE_DONOTCLIP for VB & IB */
    D3DXMESH_POINTS = 0x004,                  /* D3DUSAGE_POINTS for VB & IB */
    D3DXMESH_RTPATCHES = 0x008,               /* D3DUSAGE_RTPATCHES for VB & IB */
    D3DXMESH_NPATCHES = 0x4000,               /* D3DUSAGE_NPATCHES for VB & IB */
    D3DXMESH_VB_SYSTEMMEM = 0x010,            /* D3DPOOL_SYSTEMMEM for the VB */
    D3DXMESH_VB_MANAGED = 0x020,              /* D3DPOOL_MANAGED for the VB */
    D3DXMESH_VB_WRITEONLY = 0x040,            /* D3DUSAGE_WRITEONLY for the VB */
    D3DXMESH_VB_DYNAMIC = 0x080,              /* D3DUSAGE_DYNAMIC for the VB */
    D3DXMESH_VB_SOFTWAREPROCESSING = 0x8000,  /* D3DUSAGE_SOFTWAREPROCESSING for the VB */
    D3DXMESH_IB_SYSTEMMEM = 0x100,            /* D3DPOOL_SYSTEMMEM for the IB */
    D3DXMESH_IB_MANAGED = 0x200,              /* D3DPOOL_MANAGED for the IB */
    D3DXMESH_IB_WRITEONLY = 0x400,            /* D3DUSAGE_WRITEONLY for the IB */
    D3DXMESH_IB_DYNAMIC = 0x800,              /* D3DUSAGE_DYNAMIC for the IB */
    D3DXMESH_IB_SOFTWAREPROCESSING = 0x10000, /* D3DUSAGE_SOFTWAREPROCESSING for the IB */
    D3DXMESH_VB_SHARE = 0x1000,               /* Clone* only: the clone shares the vertex buffer */
    D3DXMESH_USEHWONLY = 0x2000,              /* ID3DXSkinMesh::ConvertToBlendedMesh only */
    D3DXMESH_SYSTEMMEM = 0x110,               /* VB_SYSTEMMEM | IB_SYSTEMMEM */
    D3DXMESH_MANAGED = 0x220,                 /* VB_MANAGED | IB_MANAGED */
    D3DXMESH_WRITEONLY = 0x440,               /* VB_WRITEONLY | IB_WRITEONLY */
    D3DXMESH_DYNAMIC = 0x880,                 /* VB_DYNAMIC | IB_DYNAMIC */
    D3DXMESH_SOFTWAREPROCESSING = 0x18000     /* VB_ | IB_SOFTWAREPROCESSING */
};

/* Option values for D3DXGeneratePMesh / D3DXSimplifyMesh (not provided). */
enum _D3DXMESHSIMP { D3DXMESHSIMP_VERTEX = 0x1, D3DXMESHSIMP_FACE = 0x2 };

enum _MAX_FVF_DECL_SIZE { MAX_FVF_DECL_SIZE = 20 };

/* ID3DXMesh::Optimize options - upper byte only. */
enum _D3DXMESHOPT {
    D3DXMESHOPT_COMPACT = 0x01000000,
    D3DXMESHOPT_ATTRSORT = 0x02000000,
    D3DXMESHOPT_VERTEXCACHE = 0x04000000,
    D3DXMESHOPT_STRIPREORDER = 0x08000000,
    D3DXMESHOPT_IGNOREVERTS = 0x10000000, /* optimize faces only, don't touch vertices */
    D3DXMESHOPT_SHAREVB = 0x1000          /* same as D3DXMESH_VB_SHARE */
};

#define UNUSED16 (0xffff)
#define UNUSED32 (0xffffffff)

struct ID3DXBaseMesh;
struct ID3DXMesh;
typedef ID3DXBaseMesh *LPD3DXBASEMESH;
typedef ID3DXMesh *LPD3DXMESH;

typedef struct _D3DXATTRIBUTERANGE {
    DWORD AttribId;
    DWORD FaceStart;
    DWORD FaceCount;
    DWORD VertexStart;
    DWORD VertexCount;
} D3DXATTRIBUTERANGE;
typedef D3DXATTRIBUTERANGE *LPD3DXATTRIBUTERANGE;

extern "C" {
struct D3DXMATERIAL {
    D3DMATERIAL8 MatD3D;
    LPSTR pTextureFilename;
};
typedef struct D3DXMATERIAL *LPD3DXMATERIAL;
}

typedef struct _D3DXATTRIBUTEWEIGHTS {
    FLOAT Position;
    FLOAT Boundary;
    FLOAT Normal;
    FLOAT Diffuse;
    FLOAT Specular;
    FLOAT Tex[8];
} D3DXATTRIBUTEWEIGHTS;
typedef D3DXATTRIBUTEWEIGHTS *LPD3DXATTRIBUTEWEIGHTS;

typedef struct _D3DXINTERSECTINFO {
    DWORD FaceIndex; /* index of face intersected */
    FLOAT U;         /* barycentric hit coordinates */
    FLOAT V;
    FLOAT Dist; /* ray-intersection parameter distance */
} D3DXINTERSECTINFO, *LPD3DXINTERSECTINFO;

struct ID3DXBaseMesh : public IUnknown {
    virtual HRESULT STDMETHODCALLTYPE DrawSubset(DWORD AttribId) = 0;
    virtual DWORD STDMETHODCALLTYPE GetNumFaces() = 0;
    virtual DWORD STDMETHODCALLTYPE GetNumVertices() = 0;
    virtual DWORD STDMETHODCALLTYPE GetFVF() = 0;
    virtual HRESULT STDMETHODCALLTYPE GetDeclaration(DWORD Declaration[MAX_FVF_DECL_SIZE]) = 0;
    virtual DWORD STDMETHODCALLTYPE GetOptions() = 0;
    virtual HRESULT STDMETHODCALLTYPE GetDevice(LPDIRECT3DDEVICE8 *ppDevice) = 0;
    virtual HRESULT STDMETHODCALLTYPE CloneMeshFVF(DWORD Options, DWORD FVF, LPDIRECT3DDEVICE8 pD3DDevice,
                                                   LPD3DXMESH *ppCloneMesh) = 0;
    virtual HRESULT STDMETHODCALLTYPE CloneMesh(DWORD Options, CONST DWORD *pDeclaration, LPDIRECT3DDEVICE8 pD3DDevice,
                                                LPD3DXMESH *ppCloneMesh) = 0;
    virtual HRESULT STDMETHODCALLTYPE GetVertexBuffer(LPDIRECT3DVERTEXBUFFER8 *ppVB) = 0;
    virtual HRESULT STDMETHODCALLTYPE GetIndexBuffer(LPDIRECT3DINDEXBUFFER8 *ppIB) = 0;
    virtual HRESULT STDMETHODCALLTYPE LockVertexBuffer(DWORD Flags, BYTE **ppData) = 0;
    virtual HRESULT STDMETHODCALLTYPE UnlockVertexBuffer() = 0;
    virtual HRESULT STDMETHODCALLTYPE LockIndexBuffer(DWORD Flags, BYTE **ppData) = 0;
    virtual HRESULT STDMETHODCALLTYPE UnlockIndexBuffer() = 0;
    virtual HRESULT STDMETHODCALLTYPE GetAttributeTable(D3DXATTRIBUTERANGE *pAttribTable, DWORD *pAttribTableSize) = 0;
    virtual HRESULT STDMETHODCALLTYPE ConvertPointRepsToAdjacency(CONST DWORD *pPRep, DWORD *pAdjacency) = 0;
    virtual HRESULT STDMETHODCALLTYPE ConvertAdjacencyToPointReps(CONST DWORD *pAdjacency, DWORD *pPRep) = 0;
    virtual HRESULT STDMETHODCALLTYPE GenerateAdjacency(FLOAT Epsilon, DWORD *pAdjacency) = 0;
};

struct ID3DXMesh : public ID3DXBaseMesh {
    virtual HRESULT STDMETHODCALLTYPE LockAttributeBuffer(DWORD Flags, DWORD **ppData) = 0;
    virtual HRESULT STDMETHODCALLTYPE UnlockAttributeBuffer() = 0;
    virtual HRESULT STDMETHODCALLTYPE Optimize(DWORD Flags, CONST DWORD *pAdjacencyIn, DWORD *pAdjacencyOut,
                                               DWORD *pFaceRemap, LPD3DXBUFFER *ppVertexRemap,
                                               LPD3DXMESH *ppOptMesh) = 0;
    virtual HRESULT STDMETHODCALLTYPE OptimizeInplace(DWORD Flags, CONST DWORD *pAdjacencyIn, DWORD *pAdjacencyOut,
                                                      DWORD *pFaceRemap, LPD3DXBUFFER *ppVertexRemap) = 0;
};

extern "C" {

HRESULT WINAPI D3DXCreateMesh(DWORD NumFaces, DWORD NumVertices, DWORD Options, CONST DWORD *pDeclaration,
                              LPDIRECT3DDEVICE8 pD3D, LPD3DXMESH *ppMesh);

HRESULT WINAPI D3DXCreateMeshFVF(DWORD NumFaces, DWORD NumVertices, DWORD Options, DWORD FVF, LPDIRECT3DDEVICE8 pD3D,
                                 LPD3DXMESH *ppMesh);

HRESULT WINAPI D3DXComputeBoundingSphere(PVOID pPointsFVF, DWORD NumVertices, DWORD FVF, D3DXVECTOR3 *pCenter,
                                         FLOAT *pRadius);

HRESULT WINAPI D3DXComputeBoundingBox(PVOID pPointsFVF, DWORD NumVertices, DWORD FVF, D3DXVECTOR3 *pMin,
                                      D3DXVECTOR3 *pMax);

HRESULT WINAPI D3DXComputeNormals(LPD3DXBASEMESH pMesh, CONST DWORD *pAdjacency);

HRESULT WINAPI D3DXCreateBuffer(DWORD NumBytes, LPD3DXBUFFER *ppBuffer);

/* The .x file functions: text, binary and compressed .x files. */
HRESULT WINAPI D3DXLoadMeshFromX(LPSTR pFilename, DWORD Options, LPDIRECT3DDEVICE8 pD3D, LPD3DXBUFFER *ppAdjacency,
                                 LPD3DXBUFFER *ppMaterials, DWORD *pNumMaterials, LPD3DXMESH *ppMesh);

HRESULT WINAPI D3DXLoadMeshFromXInMemory(PBYTE Memory, DWORD SizeOfMemory, DWORD Options, LPDIRECT3DDEVICE8 pD3D,
                                         LPD3DXBUFFER *ppAdjacency, LPD3DXBUFFER *ppMaterials, DWORD *pNumMaterials,
                                         LPD3DXMESH *ppMesh);

HRESULT WINAPI D3DXSaveMeshToX(LPSTR pFilename, LPD3DXMESH pMesh, CONST DWORD *pAdjacency,
                               CONST LPD3DXMATERIAL pMaterials, DWORD NumMaterials, DWORD Format);

UINT WINAPI D3DXGetFVFVertexSize(DWORD FVF);

HRESULT WINAPI D3DXDeclaratorFromFVF(DWORD FVF, DWORD Declaration[MAX_FVF_DECL_SIZE]);

HRESULT WINAPI D3DXFVFFromDeclarator(CONST DWORD *pDeclarator, DWORD *pFVF);

HRESULT WINAPI D3DXIntersect(LPD3DXBASEMESH pMesh, CONST D3DXVECTOR3 *pRayPos, CONST D3DXVECTOR3 *pRayDir,
                             BOOL *pHit,              /* TRUE if any faces were intersected */
                             DWORD *pFaceIndex,       /* index of the closest face intersected */
                             FLOAT *pU,               /* barycentric hit coordinates */
                             FLOAT *pV,               /* barycentric hit coordinates */
                             FLOAT *pDist,            /* ray-intersection parameter distance */
                             LPD3DXBUFFER *ppAllHits, /* D3DXINTERSECTINFO for every hit */
                             DWORD *pCountOfHits);    /* number of entries in *ppAllHits */

HRESULT WINAPI D3DXIntersectSubset(LPD3DXBASEMESH pMesh, DWORD AttribId, CONST D3DXVECTOR3 *pRayPos,
                                   CONST D3DXVECTOR3 *pRayDir, BOOL *pHit, DWORD *pFaceIndex, FLOAT *pU, FLOAT *pV,
                                   FLOAT *pDist, LPD3DXBUFFER *ppAllHits, DWORD *pCountOfHits);

/* No WINAPI: the DirectX 8.1 SDK declares D3DXIntersectTri without it. */
BOOL D3DXIntersectTri(CONST D3DXVECTOR3 *p0, CONST D3DXVECTOR3 *p1, CONST D3DXVECTOR3 *p2, CONST D3DXVECTOR3 *pRayPos,
                      CONST D3DXVECTOR3 *pRayDir, FLOAT *pU, FLOAT *pV, FLOAT *pDist);

BOOL WINAPI D3DXSphereBoundProbe(CONST D3DXVECTOR3 *pCenter, FLOAT Radius, CONST D3DXVECTOR3 *pRayPosition,
                                 CONST D3DXVECTOR3 *pRayDirection);

BOOL WINAPI D3DXBoxBoundProbe(CONST D3DXVECTOR3 *pMin, CONST D3DXVECTOR3 *pMax, CONST D3DXVECTOR3 *pRayPosition,
                              CONST D3DXVECTOR3 *pRayDirection);

} /* extern "C" */

#endif /* D3DX_COMPAT_D3DX8MESH_H */
