// D3DX8 matrix functions (general and affine). Results are computed into a
// local matrix and copied out last, so pOut may alias any input.
#include "d3dx8math.h"

namespace {

// Four float lanes. With GCC/Clang vector extensions each lane operation is one
// IEEE single-precision operation, exactly as the scalar code would do it (and
// -ffp-contract=off keeps multiply and add separate), so results are bit-identical
// to the scalar formula; it only lets the compiler use packed SSE instructions.
#if defined(__GNUC__)
typedef float lanes4 __attribute__((vector_size(16)));
#define D3DX_COMPAT_LANES(a, b, c, d)                                                                                  \
    lanes4 { a, b, c, d }
#else
struct lanes4 {
    float v[4];
    float operator[](int i) const { return v[i]; }
};
inline lanes4 operator*(lanes4 a, lanes4 b)
{
    return {{a.v[0] * b.v[0], a.v[1] * b.v[1], a.v[2] * b.v[2], a.v[3] * b.v[3]}};
}
inline lanes4 operator-(lanes4 a, lanes4 b)
{
    return {{a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2], a.v[3] - b.v[3]}};
}
inline lanes4 operator+(lanes4 a, lanes4 b)
{
    return {{a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2], a.v[3] + b.v[3]}};
}
#define D3DX_COMPAT_LANES(a, b, c, d)                                                                                  \
    lanes4                                                                                                             \
    {                                                                                                                  \
        {                                                                                                              \
            a, b, c, d                                                                                                 \
        }                                                                                                              \
    }
#endif

// The adjugate (transposed cofactor matrix) of a, row by row, and the
// determinant expanded along row 0. Cofactor C[i][j] = (-1)^(i+j) minor(i,j) is
// evaluated as sign * ((p*x - q*y) + r*z) from the 2x2 minors of rows 2,3 (s_kl,
// for cofactors of rows 0,1) and rows 0,1 (t_kl, for rows 2,3). Lane k of
// adjugate row i is C[k][i]. D3DXMatrixInverse and D3DXMatrixfDeterminant share
// this, so the determinant they report is identical.
struct Adjugate {
    lanes4 row[4];
    FLOAT det;
};

void compute_adjugate(const D3DMATRIX &m, Adjugate *out)
{
    const FLOAT(&a)[4][4] = m.m;
    // G_x = (a1x, a0x, a3x, a2x): the row each lane's cofactor expands along.
    const lanes4 g0 = D3DX_COMPAT_LANES(a[1][0], a[0][0], a[3][0], a[2][0]);
    const lanes4 g1 = D3DX_COMPAT_LANES(a[1][1], a[0][1], a[3][1], a[2][1]);
    const lanes4 g2 = D3DX_COMPAT_LANES(a[1][2], a[0][2], a[3][2], a[2][2]);
    const lanes4 g3 = D3DX_COMPAT_LANES(a[1][3], a[0][3], a[3][3], a[2][3]);
    // M_kl = (s_kl, s_kl, t_kl, t_kl), s_kl = a2k a3l - a2l a3k, t_kl = a0k a1l - a0l a1k.
    const lanes4 u0 = D3DX_COMPAT_LANES(a[2][0], a[2][0], a[0][0], a[0][0]);
    const lanes4 u1 = D3DX_COMPAT_LANES(a[2][1], a[2][1], a[0][1], a[0][1]);
    const lanes4 u2 = D3DX_COMPAT_LANES(a[2][2], a[2][2], a[0][2], a[0][2]);
    const lanes4 v1 = D3DX_COMPAT_LANES(a[3][1], a[3][1], a[1][1], a[1][1]);
    const lanes4 v2 = D3DX_COMPAT_LANES(a[3][2], a[3][2], a[1][2], a[1][2]);
    const lanes4 v3 = D3DX_COMPAT_LANES(a[3][3], a[3][3], a[1][3], a[1][3]);
    const lanes4 u3 = D3DX_COMPAT_LANES(a[2][3], a[2][3], a[0][3], a[0][3]);
    const lanes4 v0 = D3DX_COMPAT_LANES(a[3][0], a[3][0], a[1][0], a[1][0]);
    const lanes4 m01 = u0 * v1 - u1 * v0;
    const lanes4 m02 = u0 * v2 - u2 * v0;
    const lanes4 m03 = u0 * v3 - u3 * v0;
    const lanes4 m12 = u1 * v2 - u2 * v1;
    const lanes4 m13 = u1 * v3 - u3 * v1;
    const lanes4 m23 = u2 * v3 - u3 * v2;
    const lanes4 plus_minus = D3DX_COMPAT_LANES(1.0f, -1.0f, 1.0f, -1.0f);
    const lanes4 minus_plus = D3DX_COMPAT_LANES(-1.0f, 1.0f, -1.0f, 1.0f);
    // Multiplying by +-1 is an exact sign flip: same value as negating the sum.
    out->row[0] = (g1 * m23 - g2 * m13 + g3 * m12) * plus_minus;
    out->row[1] = (g0 * m23 - g2 * m03 + g3 * m02) * minus_plus;
    out->row[2] = (g0 * m13 - g1 * m03 + g3 * m01) * plus_minus;
    out->row[3] = (g0 * m12 - g1 * m02 + g2 * m01) * minus_plus;
    // det = a00 C00 + a01 C01 + a02 C02 + a03 C03; C0j is lane 0 of adjugate row j.
    out->det =
        a[0][0] * out->row[0][0] + a[0][1] * out->row[1][0] + a[0][2] * out->row[2][0] + a[0][3] * out->row[3][0];
}

void set_identity(D3DMATRIX *m)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m->m[i][j] = i == j ? 1.0f : 0.0f;
}

} // namespace

extern "C" {

FLOAT WINAPI D3DXMatrixfDeterminant(CONST D3DXMATRIX *pM)
{
    Adjugate adj;
    compute_adjugate(*pM, &adj);
    return adj.det;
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
    // out[i][j] = a[i][0] b[0][j] + a[i][1] b[1][j] + a[i][2] b[2][j] + a[i][3] b[3][j], summed left to
    // right; lane j of row i is that sum, so each row is four packed products and three packed adds.
    const FLOAT(&a)[4][4] = pM1->m;
    const FLOAT(&b)[4][4] = pM2->m;
    const lanes4 b0 = D3DX_COMPAT_LANES(b[0][0], b[0][1], b[0][2], b[0][3]);
    const lanes4 b1 = D3DX_COMPAT_LANES(b[1][0], b[1][1], b[1][2], b[1][3]);
    const lanes4 b2 = D3DX_COMPAT_LANES(b[2][0], b[2][1], b[2][2], b[2][3]);
    const lanes4 b3 = D3DX_COMPAT_LANES(b[3][0], b[3][1], b[3][2], b[3][3]);
    lanes4 r[4];
    for (int i = 0; i < 4; ++i) {
        const lanes4 ai0 = D3DX_COMPAT_LANES(a[i][0], a[i][0], a[i][0], a[i][0]);
        const lanes4 ai1 = D3DX_COMPAT_LANES(a[i][1], a[i][1], a[i][1], a[i][1]);
        const lanes4 ai2 = D3DX_COMPAT_LANES(a[i][2], a[i][2], a[i][2], a[i][2]);
        const lanes4 ai3 = D3DX_COMPAT_LANES(a[i][3], a[i][3], a[i][3], a[i][3]);
        r[i] = ai0 * b0 + ai1 * b1 + ai2 * b2 + ai3 * b3;
    }
    for (int i = 0; i < 4; ++i) // all inputs are read: pOut may alias pM1 or pM2
        for (int j = 0; j < 4; ++j) pOut->m[i][j] = r[i][j];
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
    Adjugate adj;
    compute_adjugate(*pM, &adj);
    if (adj.det == 0.0f) return NULL; // D3DX8: singular, nothing written
    if (pDeterminant) *pDeterminant = adj.det;
    const FLOAT inv = 1.0f / adj.det; // D3DX8: adjugate times the reciprocal
    const lanes4 k = D3DX_COMPAT_LANES(inv, inv, inv, inv);
    for (int i = 0; i < 4; ++i) {
        const lanes4 r = adj.row[i] * k;
        pOut->m[i][0] = r[0];
        pOut->m[i][1] = r[1];
        pOut->m[i][2] = r[2];
        pOut->m[i][3] = r[3];
    }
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
    D3DXPlaneNormalize(&p, pPlane); // zero normal -> zero plane -> identity below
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

} // extern "C"
