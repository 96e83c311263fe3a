// An unmodified DX8.1 SDK-framework-style program: the SDK's include
// spellings, CMyD3DApplication : CD3DApplication, WinMain, CD3DFont,
// D3DUtil_*; built against the installed package with
// target_link_libraries(app PRIVATE d3dx_compat::dx8_framework).
#define STRICT
#include <windows.h>
#include <tchar.h>
#include <D3DX8.h>
#include "D3DApp.h"
#include "D3DFont.h"
#include "D3DUtil.h"
#include "DXUtil.h"

class CMyD3DApplication : public CD3DApplication
{
    CD3DFont *m_pFont;
    D3DMATERIAL8 m_mtrl;

protected:
    HRESULT OneTimeSceneInit()
    {
        m_pFont = new CD3DFont(_T("Arial"), 10, D3DFONT_BOLD);
        D3DUtil_InitMaterial(m_mtrl, 1.0f, 0.5f, 0.0f);
        return S_OK;
    }
    HRESULT InitDeviceObjects() { return m_pFont->InitDeviceObjects(m_pd3dDevice); }
    HRESULT RestoreDeviceObjects() { return m_pFont->RestoreDeviceObjects(); }
    HRESULT Render()
    {
        m_pd3dDevice->Clear(0L, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0x12, 0x34, 0x56), 1.0f, 0L);
        if (SUCCEEDED(m_pd3dDevice->BeginScene())) {
            m_pFont->DrawText(2, 0, D3DCOLOR_ARGB(255, 255, 255, 0), m_strFrameStats);
            m_pd3dDevice->EndScene();
        }
        return S_OK;
    }
    HRESULT InvalidateDeviceObjects() { return m_pFont->InvalidateDeviceObjects(); }
    HRESULT DeleteDeviceObjects() { return m_pFont->DeleteDeviceObjects(); }
    HRESULT FinalCleanup()
    {
        SAFE_DELETE(m_pFont);
        return S_OK;
    }

public:
    CMyD3DApplication() : m_pFont(NULL)
    {
        m_strWindowTitle = _T("FrameworkConsumer");
        m_bUseDepthBuffer = TRUE;
    }
};

INT WINAPI WinMain(HINSTANCE hInst, HINSTANCE, LPSTR, INT)
{
    CMyD3DApplication d3dApp;
    if (FAILED(d3dApp.Create(hInst)))
        return 0;
    return d3dApp.Run();
}
