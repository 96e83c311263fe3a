/* d3dutil.h - the DirectX 8.1 SDK framework's D3DUtil helpers, headless.
 *
 * WHAT IT DOES: D3DUtil_InitMaterial / InitLight fill the structures as the SDK
 * did (a light's Diffuse is white, Direction the normalised (x, y, z), Position
 * (x, y, z), Range 1000); D3DUtil_CreateTexture finds the file with
 * DXUtil_FindMediaFile and loads it with D3DXCreateTextureFromFileEx (managed
 * pool, full mip chain, triangle filter); D3DUtil_SetColorKey turns every
 * level-0 texel of a 32-bit texture whose RGB equals the key's into
 * 0x00000000; D3DUtil_GetCubeMapViewMatrix and D3DUtil_GetRotationFromCursor
 * compute what the SDK's did (the cursor comes from GetCursorPos, see
 * dx8_win32.h); CD3DArcBall rotates by quaternions from mouse messages passed
 * to HandleMouseMessages; CD3DCamera keeps view, billboard and projection
 * matrices.
 * DOES NOT: D3DUtil_CreateVertexShader and D3DUtil_SetDeviceCursor return
 * E_NOTIMPL with a message naming them (no vertex shaders, no device cursor).
 * Public header: compiles as C++11.
 */
#ifndef D3DX_COMPAT_D3DUTIL_H
#define D3DX_COMPAT_D3DUTIL_H

#include "dx8_win32.h"
#include <d3dx_compat/d3dx8.h>

VOID D3DUtil_InitMaterial(D3DMATERIAL8 &mtrl, FLOAT r = 0.0f, FLOAT g = 0.0f, FLOAT b = 0.0f, FLOAT a = 1.0f);
VOID D3DUtil_InitLight(D3DLIGHT8 &light, D3DLIGHTTYPE ltType, FLOAT x = 0.0f, FLOAT y = 0.0f, FLOAT z = 0.0f);
HRESULT D3DUtil_CreateTexture(LPDIRECT3DDEVICE8 pd3dDevice, const TCHAR *strTexture, LPDIRECT3DTEXTURE8 *ppTexture,
                              D3DFORMAT d3dFormat = D3DFMT_UNKNOWN);
HRESULT D3DUtil_SetColorKey(LPDIRECT3DTEXTURE8 pTexture, DWORD dwColorKey);
HRESULT D3DUtil_CreateVertexShader(LPDIRECT3DDEVICE8 pd3dDevice, const TCHAR *strFilename, DWORD *pdwVertexDecl,
                                   DWORD *pdwVertexShader);
HRESULT D3DUtil_SetDeviceCursor(LPDIRECT3DDEVICE8 pd3dDevice, HCURSOR hCursor, BOOL bAddWatermark);
D3DXMATRIX D3DUtil_GetCubeMapViewMatrix(DWORD dwFace);
D3DXQUATERNION D3DUtil_GetRotationFromCursor(HWND hWnd, FLOAT fTrackBallRadius = 1.0f);

/* The arcball's helpers (the SDK declared them in d3dutil.h too).
 * UnitAxisToUnitAxis2: (from x to, from . to), the rotation by twice the angle.
 * AxisToAxis: the rotation taking direction pvFrom to direction pvTo. */
D3DXQUATERNION *WINAPI D3DXQuaternionUnitAxisToUnitAxis2(D3DXQUATERNION *pOut, const D3DXVECTOR3 *pvFrom,
                                                         const D3DXVECTOR3 *pvTo);
D3DXQUATERNION *WINAPI D3DXQuaternionAxisToAxis(D3DXQUATERNION *pOut, const D3DXVECTOR3 *pvFrom,
                                                const D3DXVECTOR3 *pvTo);

class CD3DArcBall {
    INT m_iWidth;
    INT m_iHeight;
    FLOAT m_fRadius;
    FLOAT m_fRadiusTranslation;

    D3DXQUATERNION m_qDown;
    D3DXQUATERNION m_qNow;
    D3DXMATRIXA16 m_matRotation;
    D3DXMATRIXA16 m_matRotationDelta;
    D3DXMATRIXA16 m_matTranslation;
    D3DXMATRIXA16 m_matTranslationDelta;
    BOOL m_bDrag;
    BOOL m_bRightHanded;

    D3DXVECTOR3 m_vDown;
    INT m_iLastX;
    INT m_iLastY;

    D3DXVECTOR3 ScreenToVector(int sx, int sy);

public:
    /* WM_LBUTTONDOWN starts a drag, WM_MOUSEMOVE with MK_LBUTTON rotates,
     * with MK_RBUTTON translates in x/y, with MK_MBUTTON in z; returns TRUE for
     * the messages it handled, FALSE otherwise. */
    LRESULT HandleMouseMessages(HWND, UINT, WPARAM, LPARAM);

    D3DXMATRIX *GetRotationMatrix() { return &m_matRotation; }
    D3DXMATRIX *GetRotationDeltaMatrix() { return &m_matRotationDelta; }
    D3DXMATRIX *GetTranslationMatrix() { return &m_matTranslation; }
    D3DXMATRIX *GetTranslationDeltaMatrix() { return &m_matTranslationDelta; }
    BOOL IsBeingDragged() { return m_bDrag; }
    /* The current orientation (not in the SDK's class; handy for tests and ports). */
    const D3DXQUATERNION &GetRotationQuat() const { return m_qNow; }

    VOID SetRadius(FLOAT fRadius);
    VOID SetWindow(INT w, INT h, FLOAT r = 0.9f);
    VOID SetRightHanded(BOOL bRightHanded) { m_bRightHanded = bRightHanded; }

    CD3DArcBall();
    VOID Init();
};

class CD3DCamera {
    D3DXVECTOR3 m_vEyePt;
    D3DXVECTOR3 m_vLookatPt;
    D3DXVECTOR3 m_vUpVec;

    D3DXVECTOR3 m_vView;
    D3DXVECTOR3 m_vCross;

    D3DXMATRIX m_matView;
    D3DXMATRIX m_matBillboard;

    FLOAT m_fFOV;
    FLOAT m_fAspect;
    FLOAT m_fNearPlane;
    FLOAT m_fFarPlane;
    D3DXMATRIX m_matProj;

public:
    D3DXVECTOR3 GetEyePt() { return m_vEyePt; }
    D3DXVECTOR3 GetLookatPt() { return m_vLookatPt; }
    D3DXVECTOR3 GetUpVec() { return m_vUpVec; }
    D3DXVECTOR3 GetViewDir() { return m_vView; }
    D3DXVECTOR3 GetCross() { return m_vCross; }

    D3DXMATRIX GetViewMatrix() { return m_matView; }
    D3DXMATRIX GetBillboardMatrix() { return m_matBillboard; }
    D3DXMATRIX GetProjMatrix() { return m_matProj; }

    VOID SetViewParams(const D3DXVECTOR3 &vEyePt, const D3DXVECTOR3 &vLookatPt, const D3DXVECTOR3 &vUpVec);
    VOID SetProjParams(FLOAT fFOV, FLOAT fAspect, FLOAT fNearPlane, FLOAT fFarPlane);

    CD3DCamera();
};

#endif /* D3DX_COMPAT_D3DUTIL_H */
