// An unmodified DX8.1 SDK-framework-style program: the SDK's include
// spellings, CMyD3DApplication : CD3DApplication, WinMain, CD3DFont,
// CD3DMesh from a .x file (its name in lpCmdLine), D3DUtil_*, CD3DArcBall,
// quaternions and the matrix stack; built against the installed package with
// target_link_libraries(app PRIVATE d3dx_compat::dx8_framework).
#define STRICT
#include <windows.h>
#include <tchar.h>
#include <D3DX8.h>
#include "D3DApp.h"
#include "D3DFile.h"
#include "D3DFont.h"
#include "D3DUtil.h"
#include "DXUtil.h"

class CMyD3DApplication : public CD3DApplication
{
    CD3DFont *m_pFont;
    CD3DMesh *m_pMesh;
    CD3DArcBall m_ArcBall;
    LPD3DXMATRIXSTACK m_pStack;
    D3DMATERIAL8 m_mtrl;
    TCHAR m_strMesh[MAX_PATH];

protected:
    HRESULT OneTimeSceneInit()
    {
        m_pFont = new CD3DFont(_T("Arial"), 10, D3DFONT_BOLD);
        m_pMesh = new CD3DMesh();
        D3DUtil_InitMaterial(m_mtrl, 1.0f, 0.5f, 0.0f);
        return D3DXCreateMatrixStack(0, &m_pStack);
    }
    HRESULT InitDeviceObjects()
    {
        if (FAILED(m_pMesh->Create(m_pd3dDevice, m_strMesh)))
            return D3DAPPERR_MEDIANOTFOUND;
        return m_pFont->InitDeviceObjects(m_pd3dDevice);
    }
    HRESULT RestoreDeviceObjects()
    {
        m_ArcBall.SetWindow(m_d3dsdBackBuffer.Width, m_d3dsdBackBuffer.Height, 0.85f);
        m_pMesh->RestoreDeviceObjects(m_pd3dDevice);
        D3DXMATRIX view, proj;
        D3DXVECTOR3 eye(0, 0, -5), at(0, 0, 0), up(0, 1, 0);
        D3DXMatrixLookAtLH(&view, &eye, &at, &up);
        D3DXMatrixOrthoLH(&proj, 4.0f, 4.0f * m_d3dsdBackBuffer.Height / m_d3dsdBackBuffer.Width, 0.1f, 10.0f);
        m_pd3dDevice->SetTransform(D3DTS_VIEW, &view);
        m_pd3dDevice->SetTransform(D3DTS_PROJECTION, &proj);
        m_pd3dDevice->SetRenderState(D3DRS_AMBIENT, 0xffffffff);
        m_pd3dDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        return m_pFont->RestoreDeviceObjects();
    }
    HRESULT FrameMove()
    {
        D3DXQUATERNION q;
        D3DXVECTOR3 axis(0.0f, 1.0f, 0.0f);
        D3DXQuaternionRotationAxis(&q, &axis, m_fTime);
        D3DXMATRIX rot;
        D3DXMatrixRotationQuaternion(&rot, &q);
        m_pStack->LoadIdentity();
        m_pStack->MultMatrixLocal(&rot);
        m_pStack->MultMatrixLocal(m_ArcBall.GetRotationMatrix());
        return m_pd3dDevice->SetTransform(D3DTS_WORLD, m_pStack->GetTop());
    }
    HRESULT Render()
    {
        m_pd3dDevice->Clear(0L, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0x12, 0x34, 0x56), 1.0f, 0L);
        if (SUCCEEDED(m_pd3dDevice->BeginScene())) {
            m_pd3dDevice->SetMaterial(&m_mtrl);
            m_pMesh->Render(m_pd3dDevice);
            m_pFont->DrawText(2, 0, D3DCOLOR_ARGB(255, 255, 255, 0), m_strFrameStats);
            m_pd3dDevice->EndScene();
        }
        return S_OK;
    }
    HRESULT InvalidateDeviceObjects()
    {
        m_pMesh->InvalidateDeviceObjects();
        return m_pFont->InvalidateDeviceObjects();
    }
    HRESULT DeleteDeviceObjects()
    {
        m_pMesh->Destroy();
        return m_pFont->DeleteDeviceObjects();
    }
    HRESULT FinalCleanup()
    {
        SAFE_DELETE(m_pFont);
        SAFE_DELETE(m_pMesh);
        SAFE_RELEASE(m_pStack);
        return S_OK;
    }

public:
    CMyD3DApplication(LPSTR strCmdLine) : m_pFont(NULL), m_pMesh(NULL), m_pStack(NULL)
    {
        lstrcpyn(m_strMesh, strCmdLine, MAX_PATH);
        m_strWindowTitle = _T("FrameworkConsumer");
        m_bUseDepthBuffer = TRUE;
    }
};

INT WINAPI WinMain(HINSTANCE hInst, HINSTANCE, LPSTR strCmdLine, INT)
{
    CMyD3DApplication d3dApp(strCmdLine);
    if (FAILED(d3dApp.Create(hInst)))
        return 0;
    return d3dApp.Run();
}
