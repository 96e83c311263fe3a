// d3dutil.cpp - D3DUtil_*, CD3DArcBall and CD3DCamera of the headless DX8.1
// framework (see d3dutil.h). Quaternions go through d3dx8math.h
// (D3DXQuaternionMultiply(q1, q2) is the rotation q1 followed by q2).
#include "d3dutil.h"

#include "dxutil.h"

#include <cmath>
#include <cstdio>
#include <cstring>

VOID D3DUtil_InitMaterial(D3DMATERIAL8 &mtrl, FLOAT r, FLOAT g, FLOAT b, FLOAT a)
{
    std::memset(&mtrl, 0, sizeof mtrl);
    mtrl.Diffuse.r = mtrl.Ambient.r = r;
    mtrl.Diffuse.g = mtrl.Ambient.g = g;
    mtrl.Diffuse.b = mtrl.Ambient.b = b;
    mtrl.Diffuse.a = mtrl.Ambient.a = a;
}

VOID D3DUtil_InitLight(D3DLIGHT8 &light, D3DLIGHTTYPE ltType, FLOAT x, FLOAT y, FLOAT z)
{
    std::memset(&light, 0, sizeof light);
    light.Type = ltType;
    light.Diffuse.r = 1.0f;
    light.Diffuse.g = 1.0f;
    light.Diffuse.b = 1.0f;
    D3DXVECTOR3 dir(x, y, z);
    D3DXVec3Normalize(&dir, &dir);
    light.Direction = dir;
    light.Position.x = x;
    light.Position.y = y;
    light.Position.z = z;
    light.Range = 1000.0f;
}

HRESULT D3DUtil_CreateTexture(LPDIRECT3DDEVICE8 pd3dDevice, const TCHAR *strTexture, LPDIRECT3DTEXTURE8 *ppTexture,
                              D3DFORMAT d3dFormat)
{
    if (!pd3dDevice || !strTexture || !ppTexture) return E_INVALIDARG;
    TCHAR strPath[MAX_PATH];
    if (FAILED(DXUtil_FindMediaFile(strPath, strTexture))) return D3DERR_NOTFOUND;
    return D3DXCreateTextureFromFileEx(pd3dDevice, strPath, D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, 0, d3dFormat,
                                       D3DPOOL_MANAGED, D3DX_FILTER_TRIANGLE | D3DX_FILTER_MIRROR,
                                       D3DX_FILTER_TRIANGLE | D3DX_FILTER_MIRROR, 0, NULL, NULL, ppTexture);
}

HRESULT D3DUtil_SetColorKey(LPDIRECT3DTEXTURE8 pTexture, DWORD dwColorKey)
{
    if (!pTexture) return E_INVALIDARG;
    D3DSURFACE_DESC d;
    HRESULT hr = pTexture->GetLevelDesc(0, &d);
    if (FAILED(hr)) return hr;
    if (d.Format != D3DFMT_A8R8G8B8 && d.Format != D3DFMT_X8R8G8B8) {
        std::fprintf(stderr, "D3DUtil_SetColorKey: E_NOTIMPL: only 32-bit (A8R8G8B8, X8R8G8B8) textures\n");
        return E_NOTIMPL;
    }
    D3DLOCKED_RECT lr;
    if (FAILED(hr = pTexture->LockRect(0, &lr, NULL, 0))) return hr;
    const DWORD key = dwColorKey & 0x00ffffff;
    for (UINT y = 0; y < d.Height; ++y) {
        DWORD *row = reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + static_cast<size_t>(y) * lr.Pitch);
        for (UINT x = 0; x < d.Width; ++x)
            if ((row[x] & 0x00ffffff) == key) row[x] = 0x00000000;
    }
    return pTexture->UnlockRect(0);
}

HRESULT D3DUtil_CreateVertexShader(LPDIRECT3DDEVICE8, const TCHAR *, DWORD *, DWORD *)
{
    std::fprintf(stderr, "D3DUtil_CreateVertexShader: E_NOTIMPL: the device has no vertex shaders\n");
    return E_NOTIMPL;
}

HRESULT D3DUtil_SetDeviceCursor(LPDIRECT3DDEVICE8, HCURSOR, BOOL)
{
    std::fprintf(stderr, "D3DUtil_SetDeviceCursor: E_NOTIMPL: a headless device has no cursor\n");
    return E_NOTIMPL;
}

D3DXMATRIX D3DUtil_GetCubeMapViewMatrix(DWORD dwFace)
{
    D3DXVECTOR3 eye(0.0f, 0.0f, 0.0f), look(0.0f, 0.0f, 0.0f), up(0.0f, 0.0f, 0.0f);
    switch (dwFace) {
    case D3DCUBEMAP_FACE_POSITIVE_X:
        look = D3DXVECTOR3(1, 0, 0);
        up = D3DXVECTOR3(0, 1, 0);
        break;
    case D3DCUBEMAP_FACE_NEGATIVE_X:
        look = D3DXVECTOR3(-1, 0, 0);
        up = D3DXVECTOR3(0, 1, 0);
        break;
    case D3DCUBEMAP_FACE_POSITIVE_Y:
        look = D3DXVECTOR3(0, 1, 0);
        up = D3DXVECTOR3(0, 0, -1);
        break;
    case D3DCUBEMAP_FACE_NEGATIVE_Y:
        look = D3DXVECTOR3(0, -1, 0);
        up = D3DXVECTOR3(0, 0, 1);
        break;
    case D3DCUBEMAP_FACE_POSITIVE_Z:
        look = D3DXVECTOR3(0, 0, 1);
        up = D3DXVECTOR3(0, 1, 0);
        break;
    case D3DCUBEMAP_FACE_NEGATIVE_Z:
        look = D3DXVECTOR3(0, 0, -1);
        up = D3DXVECTOR3(0, 1, 0);
        break;
    default: break; // the SDK's result for an unknown face: LookAt of zero vectors
    }
    D3DXMATRIX m;
    D3DXMatrixLookAtLH(&m, &eye, &look, &up);
    return m;
}

D3DXQUATERNION D3DUtil_GetRotationFromCursor(HWND hWnd, FLOAT r)
{
    POINT pt;
    RECT rc;
    if (!GetCursorPos(&pt) || !GetClientRect(hWnd, &rc) || rc.right <= rc.left || rc.bottom <= rc.top)
        return D3DXQUATERNION(0.0f, 0.0f, 0.0f, 1.0f);
    ScreenToClient(hWnd, &pt);
    const FLOAT sx = ((2.0f * pt.x) / (rc.right - rc.left)) - 1;
    const FLOAT sy = ((2.0f * pt.y) / (rc.bottom - rc.top)) - 1;
    if (sx == 0.0f && sy == 0.0f) return D3DXQUATERNION(0.0f, 0.0f, 0.0f, 1.0f);
    const FLOAT d2 = std::sqrt(sx * sx + sy * sy);
    // Inside: on the sphere of radius r; outside: on the hyperbola r^2 / (2 d).
    const FLOAT sz = d2 < r * 0.70710678118654752440f ? std::sqrt(r * r - d2 * d2) : (r * r) / (2.0f * d2);
    const D3DXVECTOR3 p1(sx, sy, sz), p2(0.0f, 0.0f, r);
    D3DXVECTOR3 axis;
    D3DXVec3Cross(&axis, &p1, &p2);
    const D3DXVECTOR3 d(p2.x - p1.x, p2.y - p1.y, p2.z - p1.z);
    FLOAT t = D3DXVec3Length(&d) / (2.0f * r);
    if (t > 1.0f) t = 1.0f;
    if (t < -1.0f) t = -1.0f;
    // The SDK passes asin(t) (half the angle between p1 and p2) as the angle.
    D3DXQUATERNION q;
    D3DXQuaternionRotationAxis(&q, &axis, std::asin(t));
    return q;
}

D3DXQUATERNION *WINAPI D3DXQuaternionUnitAxisToUnitAxis2(D3DXQUATERNION *pOut, const D3DXVECTOR3 *pvFrom,
                                                         const D3DXVECTOR3 *pvTo)
{
    if (!pOut || !pvFrom || !pvTo) return pOut;
    D3DXVECTOR3 axis;
    D3DXVec3Cross(&axis, pvFrom, pvTo);
    pOut->x = axis.x;
    pOut->y = axis.y;
    pOut->z = axis.z;
    pOut->w = D3DXVec3Dot(pvFrom, pvTo);
    return pOut;
}

D3DXQUATERNION *WINAPI D3DXQuaternionAxisToAxis(D3DXQUATERNION *pOut, const D3DXVECTOR3 *pvFrom,
                                                const D3DXVECTOR3 *pvTo)
{
    if (!pOut || !pvFrom || !pvTo) return pOut;
    D3DXVECTOR3 a, b;
    D3DXVec3Normalize(&a, pvFrom);
    D3DXVec3Normalize(&b, pvTo);
    D3DXVECTOR3 half(a.x + b.x, a.y + b.y, a.z + b.z);
    D3DXVec3Normalize(&half, &half);
    return D3DXQuaternionUnitAxisToUnitAxis2(pOut, &a, &half);
}

// ---- CD3DArcBall ----

CD3DArcBall::CD3DArcBall()
    : m_iWidth(0), m_iHeight(0), m_fRadius(1.0f), m_fRadiusTranslation(1.0f), m_bDrag(FALSE), m_bRightHanded(FALSE),
      m_vDown(0.0f, 0.0f, 0.0f), m_iLastX(0), m_iLastY(0)
{
    Init();
    RECT rc;
    if (GetClientRect(GetForegroundWindow(), &rc)) SetWindow(rc.right, rc.bottom);
}

VOID CD3DArcBall::Init()
{
    D3DXQuaternionIdentity(&m_qDown);
    D3DXQuaternionIdentity(&m_qNow);
    D3DXMatrixIdentity(&m_matRotation);
    D3DXMatrixIdentity(&m_matRotationDelta);
    D3DXMatrixIdentity(&m_matTranslation);
    D3DXMatrixIdentity(&m_matTranslationDelta);
    m_bDrag = FALSE;
    m_fRadiusTranslation = 1.0f;
    m_bRightHanded = FALSE;
}

VOID CD3DArcBall::SetWindow(INT w, INT h, FLOAT r)
{
    m_iWidth = w;
    m_iHeight = h;
    m_fRadius = r;
}

VOID CD3DArcBall::SetRadius(FLOAT fRadius) { m_fRadiusTranslation = fRadius; }

D3DXVECTOR3 CD3DArcBall::ScreenToVector(int sx, int sy)
{
    if (m_iWidth <= 0 || m_iHeight <= 0 || m_fRadius == 0.0f) return D3DXVECTOR3(0.0f, 0.0f, 1.0f);
    FLOAT x = -(sx - m_iWidth / 2) / (m_fRadius * m_iWidth / 2);
    FLOAT y = (sy - m_iHeight / 2) / (m_fRadius * m_iHeight / 2);
    if (m_bRightHanded) {
        x = -x;
        y = -y;
    }
    FLOAT z = 0.0f;
    const FLOAT mag = x * x + y * y;
    if (mag > 1.0f) {
        const FLOAT scale = 1.0f / std::sqrt(mag);
        x *= scale;
        y *= scale;
    } else {
        z = std::sqrt(1.0f - mag);
    }
    return D3DXVECTOR3(x, y, z);
}

LRESULT CD3DArcBall::HandleMouseMessages(HWND, UINT uMsg, WPARAM wParam, LPARAM lParam)
{
    const int mx = GET_X_LPARAM(lParam);
    const int my = GET_Y_LPARAM(lParam);
    switch (uMsg) {
    case WM_RBUTTONDOWN:
    case WM_MBUTTONDOWN:
        m_iLastX = mx;
        m_iLastY = my;
        return TRUE;
    case WM_LBUTTONDOWN:
        m_bDrag = TRUE;
        m_vDown = ScreenToVector(mx, my);
        m_qDown = m_qNow;
        return TRUE;
    case WM_LBUTTONUP: m_bDrag = FALSE; return TRUE;
    case WM_MOUSEMOVE:
        if ((wParam & MK_RBUTTON) || (wParam & MK_MBUTTON)) {
            const FLOAT dx = m_iWidth > 0 ? (m_iLastX - mx) * m_fRadiusTranslation / m_iWidth : 0.0f;
            const FLOAT dy = m_iHeight > 0 ? (m_iLastY - my) * m_fRadiusTranslation / m_iHeight : 0.0f;
            if (wParam & MK_RBUTTON)
                D3DXMatrixTranslation(&m_matTranslationDelta, -2 * dx, 2 * dy, 0.0f);
            else
                D3DXMatrixTranslation(&m_matTranslationDelta, 0.0f, 0.0f, 5 * dy);
            D3DXMatrixMultiply(&m_matTranslation, &m_matTranslation, &m_matTranslationDelta);
            m_iLastX = mx;
            m_iLastY = my;
        } else if ((wParam & MK_LBUTTON) && m_bDrag) {
            const D3DXVECTOR3 cur = ScreenToVector(mx, my);
            D3DXQUATERNION q;
            D3DXQuaternionAxisToAxis(&q, &m_vDown, &cur);
            D3DXQuaternionMultiply(&m_qNow, &m_qDown, &q);
            D3DXMatrixRotationQuaternion(&m_matRotationDelta, &q);
            D3DXMatrixRotationQuaternion(&m_matRotation, &m_qNow);
        } else {
            D3DXMatrixIdentity(&m_matRotationDelta);
            D3DXMatrixIdentity(&m_matTranslationDelta);
        }
        return TRUE;
    default: return FALSE;
    }
}

// ---- CD3DCamera ----

CD3DCamera::CD3DCamera()
{
    SetViewParams(D3DXVECTOR3(0.0f, 0.0f, 0.0f), D3DXVECTOR3(0.0f, 0.0f, 1.0f), D3DXVECTOR3(0.0f, 1.0f, 0.0f));
    SetProjParams(D3DX_PI / 4, 1.0f, 1.0f, 1000.0f);
}

VOID CD3DCamera::SetViewParams(const D3DXVECTOR3 &vEyePt, const D3DXVECTOR3 &vLookatPt, const D3DXVECTOR3 &vUpVec)
{
    m_vEyePt = vEyePt;
    m_vLookatPt = vLookatPt;
    m_vUpVec = vUpVec;
    const D3DXVECTOR3 v(vLookatPt.x - vEyePt.x, vLookatPt.y - vEyePt.y, vLookatPt.z - vEyePt.z);
    D3DXVec3Normalize(&m_vView, &v);
    D3DXVec3Cross(&m_vCross, &m_vView, &m_vUpVec);
    D3DXMatrixLookAtLH(&m_matView, &m_vEyePt, &m_vLookatPt, &m_vUpVec);
    D3DXMatrixInverse(&m_matBillboard, NULL, &m_matView);
    m_matBillboard._41 = 0.0f;
    m_matBillboard._42 = 0.0f;
    m_matBillboard._43 = 0.0f;
}

VOID CD3DCamera::SetProjParams(FLOAT fFOV, FLOAT fAspect, FLOAT fNearPlane, FLOAT fFarPlane)
{
    m_fFOV = fFOV;
    m_fAspect = fAspect;
    m_fNearPlane = fNearPlane;
    m_fFarPlane = fFarPlane;
    D3DXMatrixPerspectiveFovLH(&m_matProj, fFOV, fAspect, fNearPlane, fFarPlane);
}
