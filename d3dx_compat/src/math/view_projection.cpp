// D3DX8 view and projection matrices. No argument validation, as native:
// zn > zf is legal (reversed depth), zn == zf or l == r produce inf/NaN.
#include "d3dx8math.h"
#include "math_internal.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace {

using namespace d3dx_compat::math_detail;

// All-zero matrix; the projections then set their non-zero elements, so every
// structural zero is an exact +0.0f.
D3DXMATRIX *zero(D3DXMATRIX *m)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m->m[i][j] = 0.0f;
    return m;
}

// z = normalize(at - eye); x = up x z; y = z x x; then x and y normalized (native
// order). rh negates columns 0 and 2 and the matching row-3 terms.
void look_at(D3DXMATRIX *pOut, CONST D3DXVECTOR3 *pEye, CONST D3DXVECTOR3 *pAt, CONST D3DXVECTOR3 *pUp, bool rh)
{
    const float ex = pEye->x, ey = pEye->y, ez = pEye->z;
    float zx = pAt->x - ex, zy = pAt->y - ey, zz = pAt->z - ez;
    float xx, xy, xz, yx, yy, yz;
#if defined(__SSE2__)
    // Same IEEE operations as the portable branch below, grouped so the divider
    // (shared by sqrt and div, the bottleneck here) runs 5 packed instead of 8
    // scalar/broadcast operations: one division for z, one square root for both
    // |x| and |y|, two divisions for x and y. Lane results are bit-identical.
    const float lz = sqrtf(zx * zx + zy * zy + zz * zz);
    if (lz == 0.0f) {
        zx = zy = zz = 0.0f; // D3DX8: normalize(0) = 0
    } else {
        float q[4];
        _mm_storeu_ps(q, _mm_div_ps(_mm_setr_ps(zx, zy, zz, 0.0f), _mm_setr_ps(lz, lz, lz, 1.0f)));
        zx = q[0];
        zy = q[1];
        zz = q[2];
    }
    cross3(pUp->x, pUp->y, pUp->z, zx, zy, zz, xx, xy, xz);
    cross3(zx, zy, zz, xx, xy, xz, yx, yy, yz);
    float l[4];
    _mm_storeu_ps(l, _mm_sqrt_ps(_mm_setr_ps(xx * xx + xy * xy + xz * xz, yx * yx + yy * yy + yz * yz, 0.0f, 0.0f)));
    float q0[4], q1[4];
    _mm_storeu_ps(q0, _mm_div_ps(_mm_setr_ps(xx, xy, xz, yx), _mm_setr_ps(l[0], l[0], l[0], l[1])));
    _mm_storeu_ps(q1, _mm_div_ps(_mm_setr_ps(yy, yz, 0.0f, 0.0f), _mm_setr_ps(l[1], l[1], 1.0f, 1.0f)));
    xx = q0[0];
    xy = q0[1];
    xz = q0[2];
    yx = q0[3];
    yy = q1[0];
    yz = q1[1];
    if (l[0] == 0.0f) xx = xy = xz = 0.0f;
    if (l[1] == 0.0f) yx = yy = yz = 0.0f;
#else
    normalize3(zx, zy, zz);
    cross3(pUp->x, pUp->y, pUp->z, zx, zy, zz, xx, xy, xz);
    cross3(zx, zy, zz, xx, xy, xz, yx, yy, yz);
    normalize3(xx, xy, xz);
    normalize3(yx, yy, yz);
#endif
    const float xe = xx * ex + xy * ey + xz * ez;
    const float ye = yx * ex + yy * ey + yz * ez;
    const float ze = zx * ex + zy * ey + zz * ez;
    FLOAT(&m)[4][4] = pOut->m;
    if (rh) {
        m[0][0] = -xx;
        m[0][1] = yx;
        m[0][2] = -zx;
        m[0][3] = 0.0f;
        m[1][0] = -xy;
        m[1][1] = yy;
        m[1][2] = -zy;
        m[1][3] = 0.0f;
        m[2][0] = -xz;
        m[2][1] = yz;
        m[2][2] = -zz;
        m[2][3] = 0.0f;
        m[3][0] = xe;
        m[3][1] = -ye;
        m[3][2] = ze;
        m[3][3] = 1.0f;
    } else {
        m[0][0] = xx;
        m[0][1] = yx;
        m[0][2] = zx;
        m[0][3] = 0.0f;
        m[1][0] = xy;
        m[1][1] = yy;
        m[1][2] = zy;
        m[1][3] = 0.0f;
        m[2][0] = xz;
        m[2][1] = yz;
        m[2][2] = zz;
        m[2][3] = 0.0f;
        m[3][0] = -xe;
        m[3][1] = -ye;
        m[3][2] = -ze;
        m[3][3] = 1.0f;
    }
}

} // namespace

extern "C" {

D3DXMATRIX *WINAPI D3DXMatrixLookAtLH(D3DXMATRIX *pOut, CONST D3DXVECTOR3 *pEye, CONST D3DXVECTOR3 *pAt,
                                      CONST D3DXVECTOR3 *pUp)
{
    look_at(pOut, pEye, pAt, pUp, false);
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixLookAtRH(D3DXMATRIX *pOut, CONST D3DXVECTOR3 *pEye, CONST D3DXVECTOR3 *pAt,
                                      CONST D3DXVECTOR3 *pUp)
{
    look_at(pOut, pEye, pAt, pUp, true);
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

D3DXMATRIX *WINAPI D3DXMatrixPerspectiveOffCenterRH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn,
                                                    FLOAT zf)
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

D3DXMATRIX *WINAPI D3DXMatrixPerspectiveOffCenterLH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn,
                                                    FLOAT zf)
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

D3DXMATRIX *WINAPI D3DXMatrixOrthoOffCenterRH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn, FLOAT zf)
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

D3DXMATRIX *WINAPI D3DXMatrixOrthoOffCenterLH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn, FLOAT zf)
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

} // extern "C"
