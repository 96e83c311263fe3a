//-----------------------------------------------------------------------------
// File: clip_mirror.cpp
//
// Desc: A planar mirror made with user clip planes, written the way the
//       DirectX 8.1 SDK samples are (CMyD3DApplication : CD3DApplication,
//       WinMain, the SDK's include spellings) and built unchanged against
//       d3dx_compat::dx8_framework.
//
//       The scene is a checkered floor, the letter F (letter_f.x, loaded with
//       CD3DMesh) turning in front of a free-standing mirror, and a second F
//       (cyan) standing behind the mirror. Each frame:
//
//       1. The reflected scene. D3DXMatrixReflect gives the reflection in the
//          mirror's plane; every object is drawn with its world matrix times
//          that reflection, so the reflected world lies behind the mirror.
//          Five user clip planes (world space) keep only what is seen through
//          the mirror: four through the eye and each edge of the mirror quad,
//          facing inwards, and the mirror's plane itself, facing away from
//          the viewer, so that nothing that stood behind the mirror (the cyan
//          F) is reflected to its front. A reflection reverses the triangles'
//          winding, so the cull mode is swapped to D3DCULL_CW, and the lights'
//          directions are reflected too, so the reflection is lit as the
//          object is. No stencil buffer, no render-to-texture.
//       2. The mirror: a quad blended over the reflection (a slight tint),
//          writing depth, so that what stands behind the mirror is hidden.
//       3. The scene itself.
//       4. The frame and device statistics with CD3DFont.
//
//       Media: letter_f.x, found with DXUtil_FindMediaFile (the current
//       directory, then D3DX_COMPAT_MEDIA_PATH); a missing file is
//       D3DAPPERR_MEDIANOTFOUND.
//
//       Run headless with the framework's flags, e.g. (one line)
//         D3DX_COMPAT_MEDIA_PATH=sample/clip_mirror/media
//           clip_mirror --frames 60 --size 640x480 --out-dir frames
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

//-----------------------------------------------------------------------------
// The scene (world units; left-handed, y up). The tests of this sample state
// these numbers again and check the picture against them.
//-----------------------------------------------------------------------------
static const D3DXVECTOR3 g_vEyePt(1.0f, 1.2f, -3.6f);
static const D3DXVECTOR3 g_vLookatPt(-0.25f, 0.75f, 0.0f);
static const D3DXVECTOR3 g_vUpVec(0.0f, 1.0f, 0.0f);

// The mirror: x -0.5 .. 0.5, y 0.35 .. 1.3 in the plane z = 0, facing -z.
static const FLOAT g_fMirrorLeft = -0.5f, g_fMirrorRight = 0.5f;
static const FLOAT g_fMirrorBottom = 0.35f, g_fMirrorTop = 1.3f;
static const DWORD g_dwMirrorColor = D3DCOLOR_ARGB(0x40, 0xc0, 0xd0, 0xe0);

// The letter F in front of the mirror turns about its own vertical axis.
static const D3DXVECTOR3 g_vObjectPos(-0.62f, 0.0f, -0.9f);
static const FLOAT g_fObjectSpin = 0.6f; // radians per second
// The cyan F behind the mirror.
static const D3DXVECTOR3 g_vBehindPos(0.35f, 0.1f, 0.7f);

// The floor: 0.5-unit tiles over x -2.5 .. 2.5, z -3 .. 0 (it ends at the mirror).
static const int g_iFloorTilesX = 10, g_iFloorTilesZ = 6;
static const FLOAT g_fFloorTile = 0.5f;
static const DWORD g_dwFloorLight = D3DCOLOR_XRGB(0x90, 0x90, 0x90);
static const DWORD g_dwFloorDark = D3DCOLOR_XRGB(0x58, 0x58, 0x58);

static const DWORD g_dwBackground = D3DCOLOR_XRGB(0x00, 0x00, 0x60);

struct COLORVERTEX
{
    D3DXVECTOR3 p;
    DWORD color;
};
#define D3DFVF_COLORVERTEX (D3DFVF_XYZ | D3DFVF_DIFFUSE)

#define NUM_FLOOR_VERTICES (g_iFloorTilesX * g_iFloorTilesZ * 6)

//-----------------------------------------------------------------------------
// Name: class CMyD3DApplication
// Desc: Application class. The base class (CD3DApplication) provides the
//       generic functionality needed in all Direct3D samples. CMyD3DApplication
//       adds functionality specific to this sample program.
//-----------------------------------------------------------------------------
class CMyD3DApplication : public CD3DApplication
{
    CD3DFont *m_pFont;
    CD3DMesh *m_pObject;
    LPDIRECT3DVERTEXBUFFER8 m_pFloorVB;
    COLORVERTEX m_MirrorVertex[4];

    D3DXMATRIX m_matView;
    D3DXMATRIX m_matObject; // the turning F
    D3DXMATRIX m_matBehind; // the F behind the mirror
    D3DXPLANE m_planeMirror; // faces the viewer (-z)
    D3DXPLANE m_planeClip[5];
    D3DLIGHT8 m_Light[2];
    D3DMATERIAL8 m_mtrlBehind;

    HRESULT RenderScene(const D3DXMATRIX *pmatReflect);
    HRESULT RenderMirror();

protected:
    HRESULT OneTimeSceneInit();
    HRESULT InitDeviceObjects();
    HRESULT RestoreDeviceObjects();
    HRESULT InvalidateDeviceObjects();
    HRESULT DeleteDeviceObjects();
    HRESULT Render();
    HRESULT FrameMove();
    HRESULT FinalCleanup();

public:
    CMyD3DApplication();
};

//-----------------------------------------------------------------------------
// Name: WinMain()
// Desc: Entry point to the program. Initializes everything, and goes into a
//       message-processing loop. Idle time is used to render the scene.
//-----------------------------------------------------------------------------
INT WINAPI WinMain(HINSTANCE hInst, HINSTANCE, LPSTR, INT)
{
    CMyD3DApplication d3dApp;

    if (FAILED(d3dApp.Create(hInst)))
        return 0;

    return d3dApp.Run();
}

//-----------------------------------------------------------------------------
// Name: CMyD3DApplication()
// Desc: Application constructor. Sets attributes for the app.
//-----------------------------------------------------------------------------
CMyD3DApplication::CMyD3DApplication()
{
    m_strWindowTitle = _T("ClipMirror: Using D3D Clip Planes");
    m_bUseDepthBuffer = TRUE;

    m_pFont = new CD3DFont(_T("Arial"), 12, D3DFONT_BOLD);
    m_pObject = new CD3DMesh();
    m_pFloorVB = NULL;
}

//-----------------------------------------------------------------------------
// Name: OneTimeSceneInit()
// Desc: Called during initial app startup, this function performs all the
//       permanent initialization.
//-----------------------------------------------------------------------------
HRESULT CMyD3DApplication::OneTimeSceneInit()
{
    // The mirror's corners, clockwise seen from the front (-z).
    m_MirrorVertex[0].p = D3DXVECTOR3(g_fMirrorLeft, g_fMirrorBottom, 0.0f);
    m_MirrorVertex[1].p = D3DXVECTOR3(g_fMirrorLeft, g_fMirrorTop, 0.0f);
    m_MirrorVertex[2].p = D3DXVECTOR3(g_fMirrorRight, g_fMirrorTop, 0.0f);
    m_MirrorVertex[3].p = D3DXVECTOR3(g_fMirrorRight, g_fMirrorBottom, 0.0f);
    for (int i = 0; i < 4; i++)
        m_MirrorVertex[i].color = g_dwMirrorColor;

    // The mirror's plane; its normal points to the viewer's side.
    D3DXPlaneFromPoints(&m_planeMirror, &m_MirrorVertex[0].p, &m_MirrorVertex[1].p, &m_MirrorVertex[2].p);

    D3DXMatrixTranslation(&m_matBehind, g_vBehindPos.x, g_vBehindPos.y, g_vBehindPos.z);
    D3DUtil_InitMaterial(m_mtrlBehind, 0.0f, 1.0f, 1.0f, 1.0f);

    // A key light (0.45) from the front right and a fill light (0.25) from
    // behind: with the ambient light (0.3) they add up to at most 1, so no
    // colour saturates.
    D3DUtil_InitLight(m_Light[0], D3DLIGHT_DIRECTIONAL, -0.4f, -0.6f, 0.7f);
    D3DUtil_InitLight(m_Light[1], D3DLIGHT_DIRECTIONAL, 0.5f, -0.5f, -0.7f);
    m_Light[0].Diffuse.r = m_Light[0].Diffuse.g = m_Light[0].Diffuse.b = 0.45f;
    m_Light[1].Diffuse.r = m_Light[1].Diffuse.g = m_Light[1].Diffuse.b = 0.25f;

    return S_OK;
}

//-----------------------------------------------------------------------------
// Name: FrameMove()
// Desc: Called once per frame, the call is the entry point for animating
//       the scene.
//-----------------------------------------------------------------------------
HRESULT CMyD3DApplication::FrameMove()
{
    // The F turns about its vertical axis.
    D3DXMATRIX matRotate, matTrans;
    D3DXMatrixRotationY(&matRotate, m_fTime * g_fObjectSpin);
    D3DXMatrixTranslation(&matTrans, g_vObjectPos.x, g_vObjectPos.y, g_vObjectPos.z);
    D3DXMatrixMultiply(&m_matObject, &matRotate, &matTrans);

    // The clip planes: one through the eye and each edge of the mirror,
    // oriented so that the mirror's centre is on their positive (kept) side,
    // and the mirror's plane turned around, which keeps what lies behind it.
    D3DXVECTOR3 vCentre = 0.25f * (m_MirrorVertex[0].p + m_MirrorVertex[1].p + m_MirrorVertex[2].p +
                                   m_MirrorVertex[3].p);
    for (int i = 0; i < 4; i++)
    {
        D3DXPlaneFromPoints(&m_planeClip[i], &g_vEyePt, &m_MirrorVertex[i].p, &m_MirrorVertex[(i + 1) % 4].p);
        if (D3DXPlaneDotCoord(&m_planeClip[i], &vCentre) < 0.0f)
            m_planeClip[i] = -m_planeClip[i];
    }
    m_planeClip[4] = -m_planeMirror;

    return S_OK;
}

//-----------------------------------------------------------------------------
// Name: RenderScene()
// Desc: Draws the floor and the two letters, each with its world matrix
//       followed by pmatReflect when that is not NULL.
//-----------------------------------------------------------------------------
HRESULT CMyD3DApplication::RenderScene(const D3DXMATRIX *pmatReflect)
{
    D3DXMATRIX matWorld;

    // The floor: unlit vertex colours.
    D3DXMatrixIdentity(&matWorld);
    if (pmatReflect)
        D3DXMatrixMultiply(&matWorld, &matWorld, pmatReflect);
    m_pd3dDevice->SetTransform(D3DTS_WORLD, &matWorld);
    m_pd3dDevice->SetRenderState(D3DRS_LIGHTING, FALSE);
    m_pd3dDevice->SetVertexShader(D3DFVF_COLORVERTEX);
    m_pd3dDevice->SetStreamSource(0, m_pFloorVB, sizeof(COLORVERTEX));
    m_pd3dDevice->DrawPrimitive(D3DPT_TRIANGLELIST, 0, NUM_FLOOR_VERTICES / 3);

    // The letters, lit.
    m_pd3dDevice->SetRenderState(D3DRS_LIGHTING, TRUE);
    matWorld = m_matObject;
    if (pmatReflect)
        D3DXMatrixMultiply(&matWorld, &matWorld, pmatReflect);
    m_pd3dDevice->SetTransform(D3DTS_WORLD, &matWorld);
    m_pObject->Render(m_pd3dDevice);

    matWorld = m_matBehind;
    if (pmatReflect)
        D3DXMatrixMultiply(&matWorld, &matWorld, pmatReflect);
    m_pd3dDevice->SetTransform(D3DTS_WORLD, &matWorld);
    m_pObject->UseMeshMaterials(FALSE);
    m_pd3dDevice->SetMaterial(&m_mtrlBehind);
    m_pObject->Render(m_pd3dDevice);
    m_pObject->UseMeshMaterials(TRUE);

    return S_OK;
}

//-----------------------------------------------------------------------------
// Name: RenderMirror()
// Desc: The mirror's surface, blended over the reflection. It writes depth,
//       so what stands behind the mirror is hidden from the scene pass.
//-----------------------------------------------------------------------------
HRESULT CMyD3DApplication::RenderMirror()
{
    D3DXMATRIX matWorld;
    D3DXMatrixIdentity(&matWorld);
    m_pd3dDevice->SetTransform(D3DTS_WORLD, &matWorld);
    m_pd3dDevice->SetRenderState(D3DRS_LIGHTING, FALSE);
    m_pd3dDevice->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
    m_pd3dDevice->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
    m_pd3dDevice->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
    m_pd3dDevice->SetVertexShader(D3DFVF_COLORVERTEX);
    m_pd3dDevice->DrawPrimitiveUP(D3DPT_TRIANGLEFAN, 2, m_MirrorVertex, sizeof(COLORVERTEX));
    m_pd3dDevice->SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE);
    return S_OK;
}

//-----------------------------------------------------------------------------
// Name: Render()
// Desc: Called once per frame, the call is the entry point for 3d
//       rendering. This function sets up render states, clears the
//       viewport, and renders the scene.
//-----------------------------------------------------------------------------
HRESULT CMyD3DApplication::Render()
{
    m_pd3dDevice->Clear(0L, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, g_dwBackground, 1.0f, 0L);

    if (SUCCEEDED(m_pd3dDevice->BeginScene()))
    {
        // 1. The reflected scene, clipped to what the mirror shows.
        D3DXMATRIX matReflect;
        D3DXMatrixReflect(&matReflect, &m_planeMirror);

        for (DWORD i = 0; i < 5; i++)
            m_pd3dDevice->SetClipPlane(i, (FLOAT *)&m_planeClip[i]);
        m_pd3dDevice->SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0 | D3DCLIPPLANE1 | D3DCLIPPLANE2 |
                                                                 D3DCLIPPLANE3 | D3DCLIPPLANE4);
        m_pd3dDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_CW);
        for (DWORD i = 0; i < 2; i++)
        {
            D3DLIGHT8 light = m_Light[i];
            D3DXVec3TransformNormal((D3DXVECTOR3 *)&light.Direction, (D3DXVECTOR3 *)&m_Light[i].Direction,
                                    &matReflect);
            m_pd3dDevice->SetLight(i, &light);
        }
        RenderScene(&matReflect);

        m_pd3dDevice->SetRenderState(D3DRS_CLIPPLANEENABLE, 0);
        m_pd3dDevice->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW);
        for (DWORD i = 0; i < 2; i++)
            m_pd3dDevice->SetLight(i, &m_Light[i]);

        // 2. The mirror over it.
        RenderMirror();

        // 3. The scene.
        RenderScene(NULL);

        // 4. The statistics.
        m_pFont->DrawText(2, 0, D3DCOLOR_ARGB(255, 255, 255, 0), m_strFrameStats);
        m_pFont->DrawText(2, 20, D3DCOLOR_ARGB(255, 255, 255, 0), m_strDeviceStats);

        m_pd3dDevice->EndScene();
    }

    return S_OK;
}

//-----------------------------------------------------------------------------
// Name: InitDeviceObjects()
// Desc: Initialize scene objects.
//-----------------------------------------------------------------------------
HRESULT CMyD3DApplication::InitDeviceObjects()
{
    HRESULT hr;

    if (FAILED(hr = m_pFont->InitDeviceObjects(m_pd3dDevice)))
        return hr;

    // Load the letter; CD3DMesh looks for it with DXUtil_FindMediaFile.
    if (FAILED(m_pObject->Create(m_pd3dDevice, _T("letter_f.x"))))
        return D3DAPPERR_MEDIANOTFOUND;
    m_pObject->SetFVF(m_pd3dDevice, D3DFVF_XYZ | D3DFVF_NORMAL);

    // The floor: a checkerboard of two triangles per tile, clockwise from above.
    if (FAILED(hr = m_pd3dDevice->CreateVertexBuffer(NUM_FLOOR_VERTICES * sizeof(COLORVERTEX), D3DUSAGE_WRITEONLY,
                                                     D3DFVF_COLORVERTEX, D3DPOOL_MANAGED, &m_pFloorVB)))
        return hr;
    COLORVERTEX *v;
    if (FAILED(hr = m_pFloorVB->Lock(0, 0, (BYTE **)&v, 0)))
        return hr;
    for (int z = 0; z < g_iFloorTilesZ; z++)
    {
        for (int x = 0; x < g_iFloorTilesX; x++)
        {
            const FLOAT x0 = (x - g_iFloorTilesX / 2) * g_fFloorTile, x1 = x0 + g_fFloorTile;
            const FLOAT z0 = -(g_iFloorTilesZ - z) * g_fFloorTile, z1 = z0 + g_fFloorTile;
            const DWORD c = ((x + z) & 1) ? g_dwFloorDark : g_dwFloorLight;
            const D3DXVECTOR3 p[6] = {D3DXVECTOR3(x0, 0.0f, z0), D3DXVECTOR3(x0, 0.0f, z1),
                                      D3DXVECTOR3(x1, 0.0f, z1), D3DXVECTOR3(x0, 0.0f, z0),
                                      D3DXVECTOR3(x1, 0.0f, z1), D3DXVECTOR3(x1, 0.0f, z0)};
            for (int i = 0; i < 6; i++, v++)
            {
                v->p = p[i];
                v->color = c;
            }
        }
    }
    m_pFloorVB->Unlock();

    return S_OK;
}

//-----------------------------------------------------------------------------
// Name: RestoreDeviceObjects()
// Desc: Restore device-memory objects and state after a device is created or
//       resized.
//-----------------------------------------------------------------------------
HRESULT CMyD3DApplication::RestoreDeviceObjects()
{
    m_pFont->RestoreDeviceObjects();
    m_pObject->RestoreDeviceObjects(m_pd3dDevice);

    // The view and projection matrices.
    D3DXMatrixLookAtLH(&m_matView, &g_vEyePt, &g_vLookatPt, &g_vUpVec);
    m_pd3dDevice->SetTransform(D3DTS_VIEW, &m_matView);

    D3DXMATRIX matProj;
    FLOAT fAspect = (FLOAT)m_d3dsdBackBuffer.Width / (FLOAT)m_d3dsdBackBuffer.Height;
    D3DXMatrixPerspectiveFovLH(&matProj, D3DX_PI / 4, fAspect, 0.5f, 50.0f);
    m_pd3dDevice->SetTransform(D3DTS_PROJECTION, &matProj);

    // Render states and lights.
    m_pd3dDevice->SetRenderState(D3DRS_ZENABLE, TRUE);
    m_pd3dDevice->SetRenderState(D3DRS_DITHERENABLE, TRUE);
    m_pd3dDevice->SetRenderState(D3DRS_AMBIENT, D3DCOLOR_XRGB(0x4c, 0x4c, 0x4c));
    m_pd3dDevice->SetLight(0, &m_Light[0]);
    m_pd3dDevice->SetLight(1, &m_Light[1]);
    m_pd3dDevice->LightEnable(0, TRUE);
    m_pd3dDevice->LightEnable(1, TRUE);

    return S_OK;
}

//-----------------------------------------------------------------------------
// Name: InvalidateDeviceObjects()
// Desc: Called when the device-dependent objects are about to be lost.
//-----------------------------------------------------------------------------
HRESULT CMyD3DApplication::InvalidateDeviceObjects()
{
    m_pFont->InvalidateDeviceObjects();
    m_pObject->InvalidateDeviceObjects();
    return S_OK;
}

//-----------------------------------------------------------------------------
// Name: DeleteDeviceObjects()
// Desc: Called when the app is exiting, or the device is being changed,
//       this function deletes any device dependent objects.
//-----------------------------------------------------------------------------
HRESULT CMyD3DApplication::DeleteDeviceObjects()
{
    m_pFont->DeleteDeviceObjects();
    m_pObject->Destroy();
    SAFE_RELEASE(m_pFloorVB);
    return S_OK;
}

//-----------------------------------------------------------------------------
// Name: FinalCleanup()
// Desc: Called before the app exits, this function gives the app the chance
//       to cleanup after itself.
//-----------------------------------------------------------------------------
HRESULT CMyD3DApplication::FinalCleanup()
{
    SAFE_DELETE(m_pFont);
    SAFE_DELETE(m_pObject);
    return S_OK;
}
