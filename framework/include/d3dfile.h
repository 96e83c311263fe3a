/* d3dfile.h - the DirectX 8.1 SDK framework's CD3DMesh, CD3DFrame and
 * CD3DFile, headless, on d3dx8mesh.h's D3DXLoadMeshFromX.
 *
 * WHAT IT DOES: CD3DMesh::Create finds the .x file with DXUtil_FindMediaFile
 * (D3DAPPERR_MEDIANOTFOUND when it is not there) and loads it with
 * D3DXLoadMeshFromX into a system-memory mesh, with its
 * materials (ambient set to diffuse, as the SDK did) and their textures
 * (D3DUtil_CreateTexture; a texture that does not load is left NULL, as the
 * SDK did); RestoreDeviceObjects clones it into a managed local mesh; SetFVF
 * clones both to another FVF and computes normals when the new FVF adds them;
 * Render draws every subset, opaque (diffuse alpha 1) and/or alpha ones,
 * setting each subset's material and texture unless UseMeshMaterials(FALSE).
 * CD3DFrame is the SDK's tree of frames (matrix, mesh, next, child) with
 * FindMesh, FindFrame, EnumMeshes, Render (each frame's matrix multiplied onto
 * the world transform). CD3DFile::Create loads the file through
 * D3DXLoadMeshFromX, which merges every mesh of the file with its frames'
 * transforms applied: the CD3DFile is one frame holding that one mesh, named
 * after the file.
 * DOES NOT: read the frame hierarchy itself (there is no IDirectXFile here:
 * the Create(LPDIRECTXFILEDATA) overloads and CD3DFile::CreateFromResource
 * are not provided), or animation.
 * Input strings are const (the SDK wrote TCHAR*).
 * Public header: compiles as C++11.
 */
#ifndef D3DX_COMPAT_D3DFILE_H
#define D3DX_COMPAT_D3DFILE_H

#include "dx8_win32.h"
#include <d3dx_compat/d3dx8.h>
#include <d3dx_compat/d3dx8mesh.h>

class CD3DMesh {
public:
    TCHAR m_strName[512];

    LPD3DXMESH m_pSysMemMesh; /* system-memory mesh, lives through resets */
    LPD3DXMESH m_pLocalMesh;  /* managed mesh, rebuilt by RestoreDeviceObjects */

    DWORD m_dwNumMaterials;
    D3DMATERIAL8 *m_pMaterials;
    LPDIRECT3DTEXTURE8 *m_pTextures;
    BOOL m_bUseMaterials;

public:
    HRESULT Render(LPDIRECT3DDEVICE8 pd3dDevice, BOOL bDrawOpaqueSubsets = TRUE, BOOL bDrawAlphaSubsets = TRUE);

    LPD3DXMESH GetSysMemMesh() { return m_pSysMemMesh; }
    LPD3DXMESH GetLocalMesh() { return m_pLocalMesh; }

    VOID UseMeshMaterials(BOOL bFlag) { m_bUseMaterials = bFlag; }
    HRESULT SetFVF(LPDIRECT3DDEVICE8 pd3dDevice, DWORD dwFVF);

    HRESULT RestoreDeviceObjects(LPDIRECT3DDEVICE8 pd3dDevice);
    HRESULT InvalidateDeviceObjects();

    HRESULT Create(LPDIRECT3DDEVICE8 pd3dDevice, const TCHAR *strFilename);
    HRESULT Destroy();

    CD3DMesh(const TCHAR *strName = _T("CD3DFile_Mesh"));
    virtual ~CD3DMesh();
};

class CD3DFrame {
public:
    TCHAR m_strName[512];
    D3DXMATRIX m_mat;
    CD3DMesh *m_pMesh;
    TCHAR m_strMeshName[512];

    CD3DFrame *m_pNext;
    CD3DFrame *m_pChild;

public:
    VOID SetMatrix(D3DXMATRIX *pmat) { m_mat = *pmat; }
    D3DXMATRIX *GetMatrix() { return &m_mat; }

    CD3DMesh *FindMesh(const TCHAR *strMeshName);
    CD3DFrame *FindFrame(const TCHAR *strFrameName);
    BOOL EnumMeshes(BOOL (*EnumMeshCB)(CD3DMesh *, VOID *), VOID *pContext);

    HRESULT Destroy();
    HRESULT RestoreDeviceObjects(LPDIRECT3DDEVICE8 pd3dDevice);
    HRESULT InvalidateDeviceObjects();
    HRESULT Render(LPDIRECT3DDEVICE8 pd3dDevice, BOOL bDrawOpaqueSubsets = TRUE, BOOL bDrawAlphaSubsets = TRUE,
                   D3DXMATRIX *pmatWorldMatrix = NULL);

    CD3DFrame(const TCHAR *strName = _T("CD3DFile_Frame"));
    virtual ~CD3DFrame();
};

class CD3DFile : public CD3DFrame {
public:
    HRESULT Create(LPDIRECT3DDEVICE8 pd3dDevice, const TCHAR *strFilename);
    /* Renders with pmatWorldMatrix (or the device's world transform) as the
     * root's parent; the device's world transform is restored afterwards. */
    HRESULT Render(LPDIRECT3DDEVICE8 pd3dDevice, D3DXMATRIX *pmatWorldMatrix = NULL);

    CD3DFile() : CD3DFrame(_T("CD3DFile_Root")) {}
};

#endif /* D3DX_COMPAT_D3DFILE_H */
