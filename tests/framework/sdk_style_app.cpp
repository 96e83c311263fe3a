//-----------------------------------------------------------------------------
// sdk_style_app.cpp - a program written the way the DirectX 8.1 SDK samples
// are (CMyD3DApplication : CD3DApplication, WinMain, the SDK's include
// spellings), built unchanged against the headless framework. The tests run
// it with the framework's flags and its own options (in lpCmdLine):
//   -log FILE        append one line per event (cmdline, confirm, frame, ...)
//   -reject-all      ConfirmDevice rejects every device
//   -reject-hw       ConfirmDevice rejects hardware and mixed vertex processing
//   -media NAME      InitDeviceObjects loads NAME with D3DUtil_CreateTexture
//                    (D3DAPPERR_MEDIANOTFOUND when it is not found)
//   -text STRING     draws STRING (no spaces) with a 36-point CD3DFont at (8, 8)
//   -fail-at K       FrameMove fails at frame K
//   -quit-at K       PostQuitMessage in frame K
//   -leak            keeps a reference to the device (D3DAPPERR_NONZEROREFCOUNT)
//   -pause-at K      Pause(TRUE) in frame K's Render
//   -mesh NAME       loads NAME (.x) into a CD3DMesh and draws it lit by
//                    ambient light only (instead of the quad)
//   -xfile NAME      the same through CD3DFile
//   -min-depth N, -min-stencil N   m_dwMinDepthBits, m_dwMinStencilBits
// Every frame: clear to RGB(0, 0, frame * 16) and a quad over the right half
// of the bottom half with red = (BYTE)(m_fTime * 100).
//-----------------------------------------------------------------------------
#define STRICT
#include <windows.h>
#include <tchar.h>
#include <stdio.h>
#include <math.h>
#include <D3DX8.h>
#include "D3DApp.h"
#include "D3DFile.h"
#include "D3DFont.h"
#include "D3DUtil.h"
#include "DXUtil.h"

struct TLVERTEX {
    FLOAT x, y, z, rhw;
    DWORD color;
};
#define D3DFVF_TLVERTEX (D3DFVF_XYZRHW | D3DFVF_DIFFUSE)

class CMyD3DApplication : public CD3DApplication
{
    TCHAR m_strLog[MAX_PATH];
    TCHAR m_strMedia[MAX_PATH];
    TCHAR m_strText[256];
    BOOL m_bRejectAll, m_bRejectHW, m_bLeak;
    int m_iFailAt, m_iQuitAt, m_iPauseAt, m_iFrame;
    CD3DFont *m_pFont;
    CD3DMesh *m_pMesh;
    CD3DFile *m_pFile;
    TCHAR m_strMesh[MAX_PATH];
    BOOL m_bUseFile;
    LPDIRECT3DTEXTURE8 m_pTexture;

    VOID Log(const TCHAR *strFormat, ...)
    {
        if (!m_strLog[0]) return;
        FILE *f = _tfopen(m_strLog, _T("a"));
        if (!f) return;
        va_list ap;
        va_start(ap, strFormat);
        vfprintf(f, strFormat, ap);
        va_end(ap);
        fputc('\n', f);
        fclose(f);
    }

protected:
    HRESULT ConfirmDevice(D3DCAPS8 *, DWORD dwBehavior, D3DFORMAT);
    HRESULT OneTimeSceneInit();
    HRESULT InitDeviceObjects();
    HRESULT RestoreDeviceObjects();
    HRESULT InvalidateDeviceObjects();
    HRESULT DeleteDeviceObjects();
    HRESULT FrameMove();
    HRESULT Render();
    HRESULT FinalCleanup();

public:
    CMyD3DApplication(LPSTR strCmdLine);
};

INT WINAPI WinMain(HINSTANCE hInst, HINSTANCE, LPSTR strCmdLine, INT)
{
    CMyD3DApplication d3dApp(strCmdLine);
    if (FAILED(d3dApp.Create(hInst)))
        return 0;
    return d3dApp.Run();
}

CMyD3DApplication::CMyD3DApplication(LPSTR strCmdLine)
{
    m_strWindowTitle = _T("SdkStyleApp");
    m_bUseDepthBuffer = TRUE;
    m_dwCreationWidth = 64;
    m_dwCreationHeight = 48;
    m_strLog[0] = m_strMedia[0] = m_strText[0] = 0;
    m_bRejectAll = m_bRejectHW = m_bLeak = FALSE;
    m_iFailAt = m_iQuitAt = m_iPauseAt = -1;
    m_iFrame = 0;
    m_pFont = NULL;
    m_pMesh = NULL;
    m_pFile = NULL;
    m_strMesh[0] = 0;
    m_bUseFile = FALSE;
    m_pTexture = NULL;

    TCHAR strArgs[1024];
    lstrcpyn(strArgs, strCmdLine, 1024);
    TCHAR *tok = _tcstok(strArgs, _T(" "));
    while (tok) {
        if (!_tcscmp(tok, _T("-log"))) { tok = _tcstok(NULL, _T(" ")); if (tok) _tcscpy(m_strLog, tok); }
        else if (!_tcscmp(tok, _T("-media"))) { tok = _tcstok(NULL, _T(" ")); if (tok) _tcscpy(m_strMedia, tok); }
        else if (!_tcscmp(tok, _T("-text"))) { tok = _tcstok(NULL, _T(" ")); if (tok) lstrcpyn(m_strText, tok, 256); }
        else if (!_tcscmp(tok, _T("-fail-at"))) { tok = _tcstok(NULL, _T(" ")); if (tok) m_iFailAt = _ttoi(tok); }
        else if (!_tcscmp(tok, _T("-quit-at"))) { tok = _tcstok(NULL, _T(" ")); if (tok) m_iQuitAt = _ttoi(tok); }
        else if (!_tcscmp(tok, _T("-pause-at"))) { tok = _tcstok(NULL, _T(" ")); if (tok) m_iPauseAt = _ttoi(tok); }
        else if (!_tcscmp(tok, _T("-mesh"))) { tok = _tcstok(NULL, _T(" ")); if (tok) _tcscpy(m_strMesh, tok); }
        else if (!_tcscmp(tok, _T("-xfile"))) { tok = _tcstok(NULL, _T(" ")); if (tok) { _tcscpy(m_strMesh, tok); m_bUseFile = TRUE; } }
        else if (!_tcscmp(tok, _T("-min-depth"))) { tok = _tcstok(NULL, _T(" ")); if (tok) m_dwMinDepthBits = _ttoi(tok); }
        else if (!_tcscmp(tok, _T("-min-stencil"))) { tok = _tcstok(NULL, _T(" ")); if (tok) m_dwMinStencilBits = _ttoi(tok); }
        else if (!_tcscmp(tok, _T("-reject-all"))) m_bRejectAll = TRUE;
        else if (!_tcscmp(tok, _T("-reject-hw"))) m_bRejectHW = TRUE;
        else if (!_tcscmp(tok, _T("-leak"))) m_bLeak = TRUE;
        if (tok) tok = _tcstok(NULL, _T(" "));
    }
    Log(_T("cmdline [%s]"), strCmdLine);
}

HRESULT CMyD3DApplication::ConfirmDevice(D3DCAPS8 *, DWORD dwBehavior, D3DFORMAT)
{
    Log(_T("confirm %s"), (dwBehavior & D3DCREATE_SOFTWARE_VERTEXPROCESSING) ? _T("sw")
                          : (dwBehavior & D3DCREATE_MIXED_VERTEXPROCESSING) ? _T("mixed") : _T("hw"));
    if (m_bRejectAll) return E_FAIL;
    if (m_bRejectHW && !(dwBehavior & D3DCREATE_SOFTWARE_VERTEXPROCESSING)) return E_FAIL;
    return S_OK;
}

HRESULT CMyD3DApplication::OneTimeSceneInit()
{
    if (m_strText[0]) m_pFont = new CD3DFont(_T("Arial"), 36, D3DFONT_BOLD);
    if (m_strMesh[0] && m_bUseFile) m_pFile = new CD3DFile();
    else if (m_strMesh[0]) m_pMesh = new CD3DMesh(_T("TheMesh"));
    return S_OK;
}

HRESULT CMyD3DApplication::InitDeviceObjects()
{
    Log(_T("created %s %ux%u"), (m_dwCreateFlags & D3DCREATE_SOFTWARE_VERTEXPROCESSING) ? _T("sw") : _T("hw"),
        (unsigned)m_d3dsdBackBuffer.Width, (unsigned)m_d3dsdBackBuffer.Height);
    Log(_T("stats %s"), m_strDeviceStats);
    Log(_T("depthformat %d"), (int)m_d3dpp.AutoDepthStencilFormat);
    if (m_strMedia[0] && FAILED(D3DUtil_CreateTexture(m_pd3dDevice, m_strMedia, &m_pTexture)))
        return D3DAPPERR_MEDIANOTFOUND;
    if (m_pFont) {
        HRESULT hr = m_pFont->InitDeviceObjects(m_pd3dDevice);
        if (FAILED(hr)) return hr;
    }
    if (m_pMesh && FAILED(m_pMesh->Create(m_pd3dDevice, m_strMesh))) return D3DAPPERR_MEDIANOTFOUND;
    if (m_pFile && FAILED(m_pFile->Create(m_pd3dDevice, m_strMesh))) return D3DAPPERR_MEDIANOTFOUND;
    if (m_pMesh) Log(_T("mesh %lu faces"), (unsigned long)m_pMesh->GetSysMemMesh()->GetNumFaces());
    if (m_pFile) Log(_T("file mesh found %d"), m_pFile->FindMesh(m_strMesh) != NULL);
    if (m_bLeak) m_pd3dDevice->AddRef();
    return S_OK;
}

HRESULT CMyD3DApplication::RestoreDeviceObjects()
{
    if (m_pMesh && FAILED(m_pMesh->RestoreDeviceObjects(m_pd3dDevice))) return E_FAIL;
    if (m_pFile && FAILED(m_pFile->RestoreDeviceObjects(m_pd3dDevice))) return E_FAIL;
    if (m_pFont) {
        HRESULT hr = m_pFont->RestoreDeviceObjects();
        if (FAILED(hr)) return hr;
        SIZE size;
        m_pFont->GetTextExtent(m_strText, &size);
        Log(_T("extent %ld %ld"), (long)size.cx, (long)size.cy);
    }
    return S_OK;
}

HRESULT CMyD3DApplication::FrameMove()
{
    Log(_T("frame %d time %.6f elapsed %.6f"), m_iFrame, m_fTime, m_fElapsedTime);
    if (m_iFrame == m_iFailAt) return E_FAIL;
    return S_OK;
}

HRESULT CMyD3DApplication::Render()
{
    if (m_iFrame == m_iQuitAt) PostQuitMessage(0);
    if (m_iFrame == m_iPauseAt) Pause(TRUE);
    m_pd3dDevice->Clear(0L, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0, 0, (m_iFrame * 16) & 0xff),
                        1.0f, 0L);
    if (SUCCEEDED(m_pd3dDevice->BeginScene())) {
        const FLOAT w = (FLOAT)m_d3dsdBackBuffer.Width, h = (FLOAT)m_d3dsdBackBuffer.Height;
        const DWORD c = D3DCOLOR_XRGB((BYTE)(m_fTime * 100.0f), 0xff, 0);
        TLVERTEX quad[4] = {{w / 2, h / 2, 0.5f, 1.0f, c}, {w, h / 2, 0.5f, 1.0f, c},
                            {w / 2, h, 0.5f, 1.0f, c},     {w, h, 0.5f, 1.0f, c}};
        m_pd3dDevice->SetRenderState(D3DRS_LIGHTING, FALSE);
        m_pd3dDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        m_pd3dDevice->SetTexture(0, NULL);
        m_pd3dDevice->SetVertexShader(D3DFVF_TLVERTEX);
        if (!m_pMesh && !m_pFile) m_pd3dDevice->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof(TLVERTEX));
        if (m_pMesh || m_pFile) {
            // Orthographic, 4 units across, the eye at z = -5: a unit at the origin
            // spans an eighth of the width per 0.5.
            D3DXMATRIX view, proj, world;
            D3DXVECTOR3 eye(0, 0, -5), at(0, 0, 0), up(0, 1, 0);
            D3DXMatrixLookAtLH(&view, &eye, &at, &up);
            D3DXMatrixOrthoLH(&proj, 4.0f, 4.0f * h / w, 0.1f, 10.0f);
            D3DXMatrixIdentity(&world);
            m_pd3dDevice->SetTransform(D3DTS_VIEW, &view);
            m_pd3dDevice->SetTransform(D3DTS_PROJECTION, &proj);
            m_pd3dDevice->SetTransform(D3DTS_WORLD, &world);
            m_pd3dDevice->SetRenderState(D3DRS_LIGHTING, TRUE);
            m_pd3dDevice->SetRenderState(D3DRS_AMBIENT, 0xffffffff);
            if (m_pMesh) m_pMesh->Render(m_pd3dDevice);
            if (m_pFile) m_pFile->Render(m_pd3dDevice);
        }
        if (m_pFont) m_pFont->DrawText(8, 8, D3DCOLOR_ARGB(255, 255, 255, 255), m_strText);
        m_pd3dDevice->EndScene();
    }
    Log(_T("framestats %s"), m_strFrameStats);
    ++m_iFrame;
    return S_OK;
}

HRESULT CMyD3DApplication::InvalidateDeviceObjects()
{
    Log(_T("invalidate"));
    if (m_pFont) m_pFont->InvalidateDeviceObjects();
    if (m_pMesh) m_pMesh->InvalidateDeviceObjects();
    if (m_pFile) m_pFile->InvalidateDeviceObjects();
    return S_OK;
}

HRESULT CMyD3DApplication::DeleteDeviceObjects()
{
    Log(_T("delete"));
    if (m_pFont) m_pFont->DeleteDeviceObjects();
    if (m_pMesh) m_pMesh->Destroy();
    if (m_pFile) m_pFile->Destroy();
    SAFE_RELEASE(m_pTexture);
    return S_OK;
}

HRESULT CMyD3DApplication::FinalCleanup()
{
    Log(_T("finalcleanup"));
    SAFE_DELETE(m_pFont);
    SAFE_DELETE(m_pMesh);
    SAFE_DELETE(m_pFile);
    return S_OK;
}
