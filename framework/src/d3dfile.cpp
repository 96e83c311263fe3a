// d3dfile.cpp - CD3DMesh, CD3DFrame, CD3DFile of the headless DX8.1
// framework (see d3dfile.h), on D3DXLoadMeshFromX and ID3DXMesh.
#include "d3dfile.h"

#include "d3dapp.h"
#include "d3dutil.h"
#include "dxutil.h"

#include <cstdio>
#include <cstring>

// ---- CD3DMesh ----

CD3DMesh::CD3DMesh(const TCHAR *strName)
    : m_pSysMemMesh(NULL), m_pLocalMesh(NULL), m_dwNumMaterials(0), m_pMaterials(NULL), m_pTextures(NULL),
      m_bUseMaterials(TRUE)
{
    lstrcpyn(m_strName, strName ? strName : "", sizeof m_strName);
}

CD3DMesh::~CD3DMesh() { Destroy(); }

HRESULT CD3DMesh::Create(LPDIRECT3DDEVICE8 pd3dDevice, const TCHAR *strFilename)
{
    if (!pd3dDevice || !strFilename) return E_INVALIDARG;
    Destroy();
    TCHAR strPath[MAX_PATH];
    if (FAILED(DXUtil_FindMediaFile(strPath, strFilename))) return D3DAPPERR_MEDIANOTFOUND;
    LPD3DXBUFFER pMtrlBuffer = NULL;
    HRESULT hr = D3DXLoadMeshFromX(strPath, D3DXMESH_SYSTEMMEM, pd3dDevice, NULL, &pMtrlBuffer, &m_dwNumMaterials,
                                   &m_pSysMemMesh);
    if (FAILED(hr)) {
        std::fprintf(stderr, "CD3DMesh::Create: D3DXLoadMeshFromX('%s') failed (0x%08x)\n", strPath,
                     static_cast<unsigned>(hr));
        m_pSysMemMesh = NULL;
        m_dwNumMaterials = 0;
        return hr;
    }
    if (pMtrlBuffer && m_dwNumMaterials > 0) {
        const D3DXMATERIAL *d3dxMtrls = static_cast<const D3DXMATERIAL *>(pMtrlBuffer->GetBufferPointer());
        m_pMaterials = new D3DMATERIAL8[m_dwNumMaterials];
        m_pTextures = new LPDIRECT3DTEXTURE8[m_dwNumMaterials];
        for (DWORD i = 0; i < m_dwNumMaterials; ++i) {
            m_pMaterials[i] = d3dxMtrls[i].MatD3D;
            m_pMaterials[i].Ambient = m_pMaterials[i].Diffuse;
            m_pTextures[i] = NULL;
            if (d3dxMtrls[i].pTextureFilename && d3dxMtrls[i].pTextureFilename[0]) {
                // As the SDK: a texture that does not load draws untextured.
                if (FAILED(D3DUtil_CreateTexture(pd3dDevice, d3dxMtrls[i].pTextureFilename, &m_pTextures[i])))
                    m_pTextures[i] = NULL;
            }
        }
    }
    SAFE_RELEASE(pMtrlBuffer);
    return S_OK;
}

HRESULT CD3DMesh::SetFVF(LPDIRECT3DDEVICE8 pd3dDevice, DWORD dwFVF)
{
    if (!pd3dDevice) return E_INVALIDARG;
    LPD3DXMESH pTempSysMemMesh = NULL, pTempLocalMesh = NULL;
    HRESULT hr;
    if (m_pSysMemMesh) {
        if (FAILED(hr = m_pSysMemMesh->CloneMeshFVF(D3DXMESH_SYSTEMMEM, dwFVF, pd3dDevice, &pTempSysMemMesh)))
            return hr;
    }
    if (m_pLocalMesh) {
        if (FAILED(hr = m_pLocalMesh->CloneMeshFVF(0L, dwFVF, pd3dDevice, &pTempLocalMesh))) {
            SAFE_RELEASE(pTempSysMemMesh);
            return hr;
        }
    }
    const DWORD oldFVF = m_pSysMemMesh ? m_pSysMemMesh->GetFVF() : (m_pLocalMesh ? m_pLocalMesh->GetFVF() : 0);
    SAFE_RELEASE(m_pSysMemMesh);
    SAFE_RELEASE(m_pLocalMesh);
    m_pSysMemMesh = pTempSysMemMesh;
    m_pLocalMesh = pTempLocalMesh;
    // Normals the old FVF did not have are computed, as the SDK did.
    if (!(oldFVF & D3DFVF_NORMAL) && (dwFVF & D3DFVF_NORMAL)) {
        if (m_pSysMemMesh && FAILED(hr = D3DXComputeNormals(m_pSysMemMesh, NULL))) return hr;
        if (m_pLocalMesh && FAILED(hr = D3DXComputeNormals(m_pLocalMesh, NULL))) return hr;
    }
    return S_OK;
}

HRESULT CD3DMesh::RestoreDeviceObjects(LPDIRECT3DDEVICE8 pd3dDevice)
{
    if (!m_pSysMemMesh) return E_FAIL;
    SAFE_RELEASE(m_pLocalMesh);
    return m_pSysMemMesh->CloneMeshFVF(D3DXMESH_MANAGED, m_pSysMemMesh->GetFVF(), pd3dDevice, &m_pLocalMesh);
}

HRESULT CD3DMesh::InvalidateDeviceObjects()
{
    SAFE_RELEASE(m_pLocalMesh);
    return S_OK;
}

HRESULT CD3DMesh::Destroy()
{
    InvalidateDeviceObjects();
    for (DWORD i = 0; m_pTextures && i < m_dwNumMaterials; ++i) SAFE_RELEASE(m_pTextures[i]);
    SAFE_DELETE_ARRAY(m_pTextures);
    SAFE_DELETE_ARRAY(m_pMaterials);
    SAFE_RELEASE(m_pSysMemMesh);
    m_dwNumMaterials = 0;
    return S_OK;
}

HRESULT CD3DMesh::Render(LPDIRECT3DDEVICE8 pd3dDevice, BOOL bDrawOpaqueSubsets, BOOL bDrawAlphaSubsets)
{
    if (!pd3dDevice) return E_INVALIDARG;
    if (!m_pLocalMesh) return E_FAIL;
    HRESULT hr;
    // A mesh without materials draws its subset 0 with the device's state.
    const DWORD subsets = m_dwNumMaterials ? m_dwNumMaterials : 1;
    for (int pass = 0; pass < 2; ++pass) {
        const bool alpha = pass == 1;
        if ((alpha && !bDrawAlphaSubsets) || (!alpha && !bDrawOpaqueSubsets)) continue;
        for (DWORD i = 0; i < subsets; ++i) {
            if (m_bUseMaterials && m_pMaterials) {
                if ((m_pMaterials[i].Diffuse.a < 1.0f) != alpha) continue;
                pd3dDevice->SetMaterial(&m_pMaterials[i]);
                pd3dDevice->SetTexture(0, m_pTextures[i]);
            } else if (alpha) {
                continue; // without materials everything is opaque
            }
            if (FAILED(hr = m_pLocalMesh->DrawSubset(i))) return hr;
        }
    }
    return S_OK;
}

// ---- CD3DFrame ----

CD3DFrame::CD3DFrame(const TCHAR *strName) : m_pMesh(NULL), m_pNext(NULL), m_pChild(NULL)
{
    lstrcpyn(m_strName, strName ? strName : "", sizeof m_strName);
    m_strMeshName[0] = 0;
    D3DXMatrixIdentity(&m_mat);
}

CD3DFrame::~CD3DFrame()
{
    SAFE_DELETE(m_pChild);
    SAFE_DELETE(m_pNext);
    SAFE_DELETE(m_pMesh);
}

CD3DMesh *CD3DFrame::FindMesh(const TCHAR *strMeshName)
{
    if (!strMeshName) return NULL;
    if (m_pMesh && !lstrcmpi(m_pMesh->m_strName, strMeshName)) return m_pMesh;
    CD3DMesh *pMesh = NULL;
    if (m_pChild && (pMesh = m_pChild->FindMesh(strMeshName))) return pMesh;
    if (m_pNext && (pMesh = m_pNext->FindMesh(strMeshName))) return pMesh;
    return NULL;
}

CD3DFrame *CD3DFrame::FindFrame(const TCHAR *strFrameName)
{
    if (!strFrameName) return NULL;
    if (!lstrcmpi(m_strName, strFrameName)) return this;
    CD3DFrame *pFrame = NULL;
    if (m_pChild && (pFrame = m_pChild->FindFrame(strFrameName))) return pFrame;
    if (m_pNext && (pFrame = m_pNext->FindFrame(strFrameName))) return pFrame;
    return NULL;
}

BOOL CD3DFrame::EnumMeshes(BOOL (*EnumMeshCB)(CD3DMesh *, VOID *), VOID *pContext)
{
    if (!EnumMeshCB) return FALSE;
    if (m_pMesh) EnumMeshCB(m_pMesh, pContext);
    if (m_pChild) m_pChild->EnumMeshes(EnumMeshCB, pContext);
    if (m_pNext) m_pNext->EnumMeshes(EnumMeshCB, pContext);
    return TRUE;
}

HRESULT CD3DFrame::Destroy()
{
    if (m_pMesh) m_pMesh->Destroy();
    if (m_pChild) m_pChild->Destroy();
    if (m_pNext) m_pNext->Destroy();
    SAFE_DELETE(m_pMesh);
    SAFE_DELETE(m_pNext);
    SAFE_DELETE(m_pChild);
    return S_OK;
}

HRESULT CD3DFrame::RestoreDeviceObjects(LPDIRECT3DDEVICE8 pd3dDevice)
{
    HRESULT hr;
    if (m_pMesh && FAILED(hr = m_pMesh->RestoreDeviceObjects(pd3dDevice))) return hr;
    if (m_pChild && FAILED(hr = m_pChild->RestoreDeviceObjects(pd3dDevice))) return hr;
    if (m_pNext && FAILED(hr = m_pNext->RestoreDeviceObjects(pd3dDevice))) return hr;
    return S_OK;
}

HRESULT CD3DFrame::InvalidateDeviceObjects()
{
    if (m_pMesh) m_pMesh->InvalidateDeviceObjects();
    if (m_pChild) m_pChild->InvalidateDeviceObjects();
    if (m_pNext) m_pNext->InvalidateDeviceObjects();
    return S_OK;
}

HRESULT CD3DFrame::Render(LPDIRECT3DDEVICE8 pd3dDevice, BOOL bDrawOpaqueSubsets, BOOL bDrawAlphaSubsets,
                          D3DXMATRIX *pmatWorldMatrix)
{
    if (!pd3dDevice) return E_INVALIDARG;
    // The world transform of this frame: its matrix onto the parent's.
    D3DXMATRIX matSavedWorld, matWorld;
    if (pmatWorldMatrix)
        matSavedWorld = *pmatWorldMatrix;
    else
        pd3dDevice->GetTransform(D3DTS_WORLD, &matSavedWorld);
    D3DXMatrixMultiply(&matWorld, &m_mat, &matSavedWorld);
    pd3dDevice->SetTransform(D3DTS_WORLD, &matWorld);
    HRESULT hr = S_OK;
    if (m_pMesh) hr = m_pMesh->Render(pd3dDevice, bDrawOpaqueSubsets, bDrawAlphaSubsets);
    if (SUCCEEDED(hr) && m_pChild) hr = m_pChild->Render(pd3dDevice, bDrawOpaqueSubsets, bDrawAlphaSubsets, &matWorld);
    pd3dDevice->SetTransform(D3DTS_WORLD, &matSavedWorld);
    if (SUCCEEDED(hr) && m_pNext)
        hr = m_pNext->Render(pd3dDevice, bDrawOpaqueSubsets, bDrawAlphaSubsets, &matSavedWorld);
    return hr;
}

// ---- CD3DFile ----

HRESULT CD3DFile::Create(LPDIRECT3DDEVICE8 pd3dDevice, const TCHAR *strFilename)
{
    if (!pd3dDevice || !strFilename) return E_INVALIDARG;
    Destroy();
    CD3DMesh *pMesh = new CD3DMesh(strFilename);
    HRESULT hr = pMesh->Create(pd3dDevice, strFilename);
    if (FAILED(hr)) {
        delete pMesh;
        return hr;
    }
    m_pMesh = pMesh;
    lstrcpyn(m_strMeshName, strFilename, sizeof m_strMeshName);
    return S_OK;
}

HRESULT CD3DFile::Render(LPDIRECT3DDEVICE8 pd3dDevice, D3DXMATRIX *pmatWorldMatrix)
{
    if (!pd3dDevice) return E_INVALIDARG;
    D3DXMATRIX matSaved;
    pd3dDevice->GetTransform(D3DTS_WORLD, &matSaved);
    // Opaque subsets first, then the alpha ones, as the SDK.
    HRESULT hr = CD3DFrame::Render(pd3dDevice, TRUE, FALSE, pmatWorldMatrix);
    if (SUCCEEDED(hr)) hr = CD3DFrame::Render(pd3dDevice, FALSE, TRUE, pmatWorldMatrix);
    pd3dDevice->SetTransform(D3DTS_WORLD, &matSaved);
    return hr;
}
