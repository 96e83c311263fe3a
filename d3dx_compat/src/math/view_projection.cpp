// D3DX8 view and projection matrices. No argument validation, as native:
// zn > zf is legal (reversed depth), zn == zf or l == r produce inf/NaN.
#include "d3dx8math.h"

namespace {

// All-zero matrix; the projections then set their non-zero elements, so every
// structural zero is an exact +0.0f.
D3DXMATRIX *zero(D3DXMATRIX *m)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m->m[i][j] = 0.0f;
    return m;
}

FLOAT dot3(const D3DXVECTOR3 &a, const D3DXVECTOR3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// z = normalize(at - eye); x = up x z; y = z x x; then x and y normalized (native order).
void look_at_basis(CONST D3DXVECTOR3 *pEye, CONST D3DXVECTOR3 *pAt, CONST D3DXVECTOR3 *pUp, D3DXVECTOR3 *x,
                   D3DXVECTOR3 *y, D3DXVECTOR3 *z)
{
    D3DXVec3Subtract(z, pAt, pEye);
    D3DXVec3Normalize(z, z);
    D3DXVec3Cross(x, pUp, z);
    D3DXVec3Cross(y, z, x);
    D3DXVec3Normalize(x, x);
    D3DXVec3Normalize(y, y);
}

}  // namespace

extern "C" {

D3DXMATRIX *WINAPI D3DXMatrixLookAtLH(D3DXMATRIX *pOut, CONST D3DXVECTOR3 *pEye, CONST D3DXVECTOR3 *pAt,
                                      CONST D3DXVECTOR3 *pUp)
{
    D3DXVECTOR3 x, y, z;
    const D3DXVECTOR3 eye = *pEye;
    look_at_basis(pEye, pAt, pUp, &x, &y, &z);
    zero(pOut);
    pOut->m[0][0] = x.x; pOut->m[1][0] = x.y; pOut->m[2][0] = x.z;
    pOut->m[0][1] = y.x; pOut->m[1][1] = y.y; pOut->m[2][1] = y.z;
    pOut->m[0][2] = z.x; pOut->m[1][2] = z.y; pOut->m[2][2] = z.z;
    pOut->m[3][0] = -dot3(x, eye);
    pOut->m[3][1] = -dot3(y, eye);
    pOut->m[3][2] = -dot3(z, eye);
    pOut->m[3][3] = 1.0f;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixLookAtRH(D3DXMATRIX *pOut, CONST D3DXVECTOR3 *pEye, CONST D3DXVECTOR3 *pAt,
                                      CONST D3DXVECTOR3 *pUp)
{
    D3DXVECTOR3 x, y, z;
    const D3DXVECTOR3 eye = *pEye;
    look_at_basis(pEye, pAt, pUp, &x, &y, &z);
    zero(pOut);
    // Same basis as LH with columns 0 and 2 negated.
    pOut->m[0][0] = -x.x; pOut->m[1][0] = -x.y; pOut->m[2][0] = -x.z;
    pOut->m[0][1] = y.x;  pOut->m[1][1] = y.y;  pOut->m[2][1] = y.z;
    pOut->m[0][2] = -z.x; pOut->m[1][2] = -z.y; pOut->m[2][2] = -z.z;
    pOut->m[3][0] = dot3(x, eye);
    pOut->m[3][1] = -dot3(y, eye);
    pOut->m[3][2] = dot3(z, eye);
    pOut->m[3][3] = 1.0f;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixPerspectiveRH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf)
{
    zero(pOut);
    pOut->m[0][0] = 2.0f * zn / w;
    pOut->m[1][1] = 2.0f * zn / h;
    pOut->m[2][2] = zf / (zn - zf);
    pOut->m[2][3] = -1.0f;
    pOut->m[3][2] = zn * zf / (zn - zf);
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixPerspectiveLH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf)
{
    zero(pOut);
    pOut->m[0][0] = 2.0f * zn / w;
    pOut->m[1][1] = 2.0f * zn / h;
    pOut->m[2][2] = zf / (zf - zn);
    pOut->m[2][3] = 1.0f;
    pOut->m[3][2] = zn * zf / (zn - zf);
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixPerspectiveFovRH(D3DXMATRIX *pOut, FLOAT fovy, FLOAT Aspect, FLOAT zn, FLOAT zf)
{
    const FLOAT t = tanf(fovy / 2.0f);
    zero(pOut);
    pOut->m[0][0] = 1.0f / (Aspect * t);
    pOut->m[1][1] = 1.0f / t;
    pOut->m[2][2] = zf / (zn - zf);
    pOut->m[2][3] = -1.0f;
    pOut->m[3][2] = zf * zn / (zn - zf);
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixPerspectiveFovLH(D3DXMATRIX *pOut, FLOAT fovy, FLOAT Aspect, FLOAT zn, FLOAT zf)
{
    const FLOAT t = tanf(fovy / 2.0f);
    zero(pOut);
    pOut->m[0][0] = 1.0f / (Aspect * t);
    pOut->m[1][1] = 1.0f / t;
    pOut->m[2][2] = zf / (zf - zn);
    pOut->m[2][3] = 1.0f;
    pOut->m[3][2] = zf * zn / (zn - zf);
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixPerspectiveOffCenterRH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t,
                                                    FLOAT zn, FLOAT zf)
{
    zero(pOut);
    pOut->m[0][0] = 2.0f * zn / (r - l);
    pOut->m[1][1] = 2.0f * zn / (t - b);
    // D3DX8: (l+r)/(r-l) and (t+b)/(t-b) evaluated as 1 + 2l/(r-l) and -1 - 2t/(b-t).
    pOut->m[2][0] = 1.0f + 2.0f * l / (r - l);
    pOut->m[2][1] = -1.0f - 2.0f * t / (b - t);
    pOut->m[2][2] = zf / (zn - zf);
    pOut->m[2][3] = -1.0f;
    pOut->m[3][2] = zn * zf / (zn - zf);
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixPerspectiveOffCenterLH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t,
                                                    FLOAT zn, FLOAT zf)
{
    zero(pOut);
    pOut->m[0][0] = 2.0f * zn / (r - l);
    pOut->m[1][1] = 2.0f * zn / (t - b);
    // D3DX8: (l+r)/(l-r) and (t+b)/(b-t) evaluated as -1 - 2l/(r-l) and 1 + 2t/(b-t).
    pOut->m[2][0] = -1.0f - 2.0f * l / (r - l);
    pOut->m[2][1] = 1.0f + 2.0f * t / (b - t);
    pOut->m[2][2] = zf / (zf - zn);
    pOut->m[2][3] = 1.0f;
    pOut->m[3][2] = zn * zf / (zn - zf);
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixOrthoRH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf)
{
    zero(pOut);
    pOut->m[0][0] = 2.0f / w;
    pOut->m[1][1] = 2.0f / h;
    pOut->m[2][2] = 1.0f / (zn - zf);
    pOut->m[3][2] = zn / (zn - zf);
    pOut->m[3][3] = 1.0f;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixOrthoLH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf)
{
    zero(pOut);
    pOut->m[0][0] = 2.0f / w;
    pOut->m[1][1] = 2.0f / h;
    pOut->m[2][2] = 1.0f / (zf - zn);
    pOut->m[3][2] = zn / (zn - zf);
    pOut->m[3][3] = 1.0f;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixOrthoOffCenterRH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn,
                                              FLOAT zf)
{
    zero(pOut);
    pOut->m[0][0] = 2.0f / (r - l);
    pOut->m[1][1] = 2.0f / (t - b);
    pOut->m[2][2] = 1.0f / (zn - zf);
    // D3DX8: (l+r)/(l-r) and (t+b)/(b-t) evaluated as -1 - 2l/(r-l) and 1 + 2t/(b-t).
    pOut->m[3][0] = -1.0f - 2.0f * l / (r - l);
    pOut->m[3][1] = 1.0f + 2.0f * t / (b - t);
    pOut->m[3][2] = zn / (zn - zf);
    pOut->m[3][3] = 1.0f;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixOrthoOffCenterLH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn,
                                              FLOAT zf)
{
    zero(pOut);
    pOut->m[0][0] = 2.0f / (r - l);
    pOut->m[1][1] = 2.0f / (t - b);
    pOut->m[2][2] = 1.0f / (zf - zn);
    pOut->m[3][0] = -1.0f - 2.0f * l / (r - l);
    pOut->m[3][1] = 1.0f + 2.0f * t / (b - t);
    pOut->m[3][2] = zn / (zn - zf);
    pOut->m[3][3] = 1.0f;
    return pOut;
}

}  // extern "C"
