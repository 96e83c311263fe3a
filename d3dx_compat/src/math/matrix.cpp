// D3DX8 matrix functions (general and affine). Results are computed into a
// local matrix and copied out last, so pOut may alias any input.
#include "d3dx8math.h"

namespace {

// Cofactor matrix of a (cof[i][j] = (-1)^(i+j) * minor(i, j)) and the
// determinant expanded along row 0, in the order D3DXMatrixInverse and
// D3DXMatrixDeterminant share (so the determinant they report is identical).
struct Cofactors {
    FLOAT c[4][4];
    FLOAT det;
};

void compute_cofactors(const D3DMATRIX &m, Cofactors *out)
{
    const FLOAT(&a)[4][4] = m.m;
    // 2x2 minors of rows 2,3 (s) and rows 0,1 (t); index = the two columns.
    const FLOAT s01 = a[2][0] * a[3][1] - a[2][1] * a[3][0];
    const FLOAT s02 = a[2][0] * a[3][2] - a[2][2] * a[3][0];
    const FLOAT s03 = a[2][0] * a[3][3] - a[2][3] * a[3][0];
    const FLOAT s12 = a[2][1] * a[3][2] - a[2][2] * a[3][1];
    const FLOAT s13 = a[2][1] * a[3][3] - a[2][3] * a[3][1];
    const FLOAT s23 = a[2][2] * a[3][3] - a[2][3] * a[3][2];
    const FLOAT t01 = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    const FLOAT t02 = a[0][0] * a[1][2] - a[0][2] * a[1][0];
    const FLOAT t03 = a[0][0] * a[1][3] - a[0][3] * a[1][0];
    const FLOAT t12 = a[0][1] * a[1][2] - a[0][2] * a[1][1];
    const FLOAT t13 = a[0][1] * a[1][3] - a[0][3] * a[1][1];
    const FLOAT t23 = a[0][2] * a[1][3] - a[0][3] * a[1][2];
    FLOAT(&c)[4][4] = out->c;
    c[0][0] = (a[1][1] * s23 - a[1][2] * s13 + a[1][3] * s12);
    c[0][1] = -(a[1][0] * s23 - a[1][2] * s03 + a[1][3] * s02);
    c[0][2] = (a[1][0] * s13 - a[1][1] * s03 + a[1][3] * s01);
    c[0][3] = -(a[1][0] * s12 - a[1][1] * s02 + a[1][2] * s01);
    c[1][0] = -(a[0][1] * s23 - a[0][2] * s13 + a[0][3] * s12);
    c[1][1] = (a[0][0] * s23 - a[0][2] * s03 + a[0][3] * s02);
    c[1][2] = -(a[0][0] * s13 - a[0][1] * s03 + a[0][3] * s01);
    c[1][3] = (a[0][0] * s12 - a[0][1] * s02 + a[0][2] * s01);
    c[2][0] = (a[3][1] * t23 - a[3][2] * t13 + a[3][3] * t12);
    c[2][1] = -(a[3][0] * t23 - a[3][2] * t03 + a[3][3] * t02);
    c[2][2] = (a[3][0] * t13 - a[3][1] * t03 + a[3][3] * t01);
    c[2][3] = -(a[3][0] * t12 - a[3][1] * t02 + a[3][2] * t01);
    c[3][0] = -(a[2][1] * t23 - a[2][2] * t13 + a[2][3] * t12);
    c[3][1] = (a[2][0] * t23 - a[2][2] * t03 + a[2][3] * t02);
    c[3][2] = -(a[2][0] * t13 - a[2][1] * t03 + a[2][3] * t01);
    c[3][3] = (a[2][0] * t12 - a[2][1] * t02 + a[2][2] * t01);
    out->det = a[0][0] * c[0][0] + a[0][1] * c[0][1] + a[0][2] * c[0][2] + a[0][3] * c[0][3];
}

void set_identity(D3DMATRIX *m)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m->m[i][j] = i == j ? 1.0f : 0.0f;
}

}  // namespace

extern "C" {

FLOAT WINAPI D3DXMatrixDeterminant(CONST D3DXMATRIX *pM)
{
    Cofactors cf;
    compute_cofactors(*pM, &cf);
    return cf.det;
}

D3DXMATRIX *WINAPI D3DXMatrixTranspose(D3DXMATRIX *pOut, CONST D3DXMATRIX *pM)
{
    D3DMATRIX r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = pM->m[j][i];
    *static_cast<D3DMATRIX *>(pOut) = r;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixMultiply(D3DXMATRIX *pOut, CONST D3DXMATRIX *pM1, CONST D3DXMATRIX *pM2)
{
    const FLOAT(&a)[4][4] = pM1->m;
    const FLOAT(&b)[4][4] = pM2->m;
    D3DMATRIX r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            r.m[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + a[i][3] * b[3][j];
    *static_cast<D3DMATRIX *>(pOut) = r;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixMultiplyTranspose(D3DXMATRIX *pOut, CONST D3DXMATRIX *pM1, CONST D3DXMATRIX *pM2)
{
    D3DXMATRIX r;
    D3DXMatrixMultiply(&r, pM1, pM2);
    return D3DXMatrixTranspose(pOut, &r);
}

D3DXMATRIX *WINAPI D3DXMatrixInverse(D3DXMATRIX *pOut, FLOAT *pDeterminant, CONST D3DXMATRIX *pM)
{
    Cofactors cf;
    compute_cofactors(*pM, &cf);
    if (cf.det == 0.0f) return NULL;  // D3DX8: singular, nothing written
    if (pDeterminant) *pDeterminant = cf.det;
    const FLOAT inv = 1.0f / cf.det;  // D3DX8: cofactors times the reciprocal
    D3DMATRIX r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = cf.c[j][i] * inv;
    *static_cast<D3DMATRIX *>(pOut) = r;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixScaling(D3DXMATRIX *pOut, FLOAT sx, FLOAT sy, FLOAT sz)
{
    set_identity(pOut);
    pOut->m[0][0] = sx;
    pOut->m[1][1] = sy;
    pOut->m[2][2] = sz;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixTranslation(D3DXMATRIX *pOut, FLOAT x, FLOAT y, FLOAT z)
{
    set_identity(pOut);
    pOut->m[3][0] = x;
    pOut->m[3][1] = y;
    pOut->m[3][2] = z;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixRotationX(D3DXMATRIX *pOut, FLOAT Angle)
{
    const FLOAT c = cosf(Angle), s = sinf(Angle);
    set_identity(pOut);
    pOut->m[1][1] = c;
    pOut->m[1][2] = s;
    pOut->m[2][1] = -s;
    pOut->m[2][2] = c;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixRotationY(D3DXMATRIX *pOut, FLOAT Angle)
{
    const FLOAT c = cosf(Angle), s = sinf(Angle);
    set_identity(pOut);
    pOut->m[0][0] = c;
    pOut->m[0][2] = -s;
    pOut->m[2][0] = s;
    pOut->m[2][2] = c;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixRotationZ(D3DXMATRIX *pOut, FLOAT Angle)
{
    const FLOAT c = cosf(Angle), s = sinf(Angle);
    set_identity(pOut);
    pOut->m[0][0] = c;
    pOut->m[0][1] = s;
    pOut->m[1][0] = -s;
    pOut->m[1][1] = c;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixRotationAxis(D3DXMATRIX *pOut, CONST D3DXVECTOR3 *pV, FLOAT Angle)
{
    D3DXVECTOR3 n;
    D3DXVec3Normalize(&n, pV);
    const FLOAT s = sinf(Angle), c = cosf(Angle), k = 1.0f - c;
    D3DMATRIX r;
    r.m[0][0] = k * n.x * n.x + c;
    r.m[0][1] = k * n.y * n.x + s * n.z;
    r.m[0][2] = k * n.z * n.x - s * n.y;
    r.m[1][0] = k * n.x * n.y - s * n.z;
    r.m[1][1] = k * n.y * n.y + c;
    r.m[1][2] = k * n.z * n.y + s * n.x;
    r.m[2][0] = k * n.x * n.z + s * n.y;
    r.m[2][1] = k * n.y * n.z - s * n.x;
    r.m[2][2] = k * n.z * n.z + c;
    r.m[0][3] = r.m[1][3] = r.m[2][3] = 0.0f;
    r.m[3][0] = r.m[3][1] = r.m[3][2] = 0.0f;
    r.m[3][3] = 1.0f;
    *static_cast<D3DMATRIX *>(pOut) = r;
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixReflect(D3DXMATRIX *pOut, CONST D3DXPLANE *pPlane)
{
    D3DXPLANE p;
    D3DXPlaneNormalize(&p, pPlane);  // zero normal -> zero plane -> identity below
    D3DMATRIX r;
    r.m[0][0] = 1.0f - 2.0f * p.a * p.a;
    r.m[0][1] = -2.0f * p.a * p.b;
    r.m[0][2] = -2.0f * p.a * p.c;
    r.m[1][0] = -2.0f * p.a * p.b;
    r.m[1][1] = 1.0f - 2.0f * p.b * p.b;
    r.m[1][2] = -2.0f * p.b * p.c;
    r.m[2][0] = -2.0f * p.a * p.c;
    r.m[2][1] = -2.0f * p.b * p.c;
    r.m[2][2] = 1.0f - 2.0f * p.c * p.c;
    r.m[3][0] = -2.0f * p.d * p.a;
    r.m[3][1] = -2.0f * p.d * p.b;
    r.m[3][2] = -2.0f * p.d * p.c;
    r.m[0][3] = r.m[1][3] = r.m[2][3] = 0.0f;
    r.m[3][3] = 1.0f;
    *static_cast<D3DMATRIX *>(pOut) = r;
    return pOut;
}

}  // extern "C"
