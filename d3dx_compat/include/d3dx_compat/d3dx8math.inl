/* d3dx8math.inl - inline members of the D3DX8 math classes and the inline
 * D3DX functions (the SDK's d3dx8math.inl). Included by d3dx8math.h only.
 *
 * Semantics follow native D3DX8: every operation is a plain float32 operation
 * in the SDK's order; division by a scalar multiplies by 1.0f/f; the inline
 * helpers return 0 (scalars) or NULL (pointers) when given a NULL argument.
 */
#ifndef D3DX_COMPAT_D3DX8MATH_INL
#define D3DX_COMPAT_D3DX8MATH_INL

#include <string.h>

#ifdef __cplusplus

/* ---- D3DXVECTOR2 ---- */
D3DXINLINE D3DXVECTOR2::D3DXVECTOR2(CONST FLOAT *pf) { x = pf[0]; y = pf[1]; }
D3DXINLINE D3DXVECTOR2::D3DXVECTOR2(FLOAT fx, FLOAT fy) { x = fx; y = fy; }
D3DXINLINE D3DXVECTOR2::operator FLOAT *() { return &x; }
D3DXINLINE D3DXVECTOR2::operator CONST FLOAT *() const { return &x; }
D3DXINLINE D3DXVECTOR2 &D3DXVECTOR2::operator+=(CONST D3DXVECTOR2 &v) { x += v.x; y += v.y; return *this; }
D3DXINLINE D3DXVECTOR2 &D3DXVECTOR2::operator-=(CONST D3DXVECTOR2 &v) { x -= v.x; y -= v.y; return *this; }
D3DXINLINE D3DXVECTOR2 &D3DXVECTOR2::operator*=(FLOAT f) { x *= f; y *= f; return *this; }
D3DXINLINE D3DXVECTOR2 &D3DXVECTOR2::operator/=(FLOAT f)
{
    FLOAT inv = 1.0f / f; /* D3DX8: scales by the reciprocal */
    x *= inv; y *= inv;
    return *this;
}
D3DXINLINE D3DXVECTOR2 D3DXVECTOR2::operator+() const { return *this; }
D3DXINLINE D3DXVECTOR2 D3DXVECTOR2::operator-() const { return D3DXVECTOR2(-x, -y); }
D3DXINLINE D3DXVECTOR2 D3DXVECTOR2::operator+(CONST D3DXVECTOR2 &v) const { return D3DXVECTOR2(x + v.x, y + v.y); }
D3DXINLINE D3DXVECTOR2 D3DXVECTOR2::operator-(CONST D3DXVECTOR2 &v) const { return D3DXVECTOR2(x - v.x, y - v.y); }
D3DXINLINE D3DXVECTOR2 D3DXVECTOR2::operator*(FLOAT f) const { return D3DXVECTOR2(x * f, y * f); }
D3DXINLINE D3DXVECTOR2 D3DXVECTOR2::operator/(FLOAT f) const
{
    FLOAT inv = 1.0f / f;
    return D3DXVECTOR2(x * inv, y * inv);
}
D3DXINLINE D3DXVECTOR2 operator*(FLOAT f, CONST D3DXVECTOR2 &v) { return D3DXVECTOR2(f * v.x, f * v.y); }
D3DXINLINE BOOL D3DXVECTOR2::operator==(CONST D3DXVECTOR2 &v) const { return x == v.x && y == v.y; }
D3DXINLINE BOOL D3DXVECTOR2::operator!=(CONST D3DXVECTOR2 &v) const { return x != v.x || y != v.y; }

/* ---- D3DXVECTOR3 ---- */
D3DXINLINE D3DXVECTOR3::D3DXVECTOR3(CONST FLOAT *pf) { x = pf[0]; y = pf[1]; z = pf[2]; }
D3DXINLINE D3DXVECTOR3::D3DXVECTOR3(CONST D3DVECTOR &v) { x = v.x; y = v.y; z = v.z; }
D3DXINLINE D3DXVECTOR3::D3DXVECTOR3(FLOAT fx, FLOAT fy, FLOAT fz) { x = fx; y = fy; z = fz; }
D3DXINLINE D3DXVECTOR3::operator FLOAT *() { return &x; }
D3DXINLINE D3DXVECTOR3::operator CONST FLOAT *() const { return &x; }
D3DXINLINE D3DXVECTOR3 &D3DXVECTOR3::operator+=(CONST D3DXVECTOR3 &v)
{
    x += v.x; y += v.y; z += v.z;
    return *this;
}
D3DXINLINE D3DXVECTOR3 &D3DXVECTOR3::operator-=(CONST D3DXVECTOR3 &v)
{
    x -= v.x; y -= v.y; z -= v.z;
    return *this;
}
D3DXINLINE D3DXVECTOR3 &D3DXVECTOR3::operator*=(FLOAT f)
{
    x *= f; y *= f; z *= f;
    return *this;
}
D3DXINLINE D3DXVECTOR3 &D3DXVECTOR3::operator/=(FLOAT f)
{
    FLOAT inv = 1.0f / f; /* D3DX8: scales by the reciprocal */
    x *= inv; y *= inv; z *= inv;
    return *this;
}
D3DXINLINE D3DXVECTOR3 D3DXVECTOR3::operator+() const { return *this; }
D3DXINLINE D3DXVECTOR3 D3DXVECTOR3::operator-() const { return D3DXVECTOR3(-x, -y, -z); }
D3DXINLINE D3DXVECTOR3 D3DXVECTOR3::operator+(CONST D3DXVECTOR3 &v) const
{
    return D3DXVECTOR3(x + v.x, y + v.y, z + v.z);
}
D3DXINLINE D3DXVECTOR3 D3DXVECTOR3::operator-(CONST D3DXVECTOR3 &v) const
{
    return D3DXVECTOR3(x - v.x, y - v.y, z - v.z);
}
D3DXINLINE D3DXVECTOR3 D3DXVECTOR3::operator*(FLOAT f) const { return D3DXVECTOR3(x * f, y * f, z * f); }
D3DXINLINE D3DXVECTOR3 D3DXVECTOR3::operator/(FLOAT f) const
{
    FLOAT inv = 1.0f / f;
    return D3DXVECTOR3(x * inv, y * inv, z * inv);
}
D3DXINLINE D3DXVECTOR3 operator*(FLOAT f, CONST struct D3DXVECTOR3 &v)
{
    return D3DXVECTOR3(f * v.x, f * v.y, f * v.z);
}
D3DXINLINE BOOL D3DXVECTOR3::operator==(CONST D3DXVECTOR3 &v) const { return x == v.x && y == v.y && z == v.z; }
D3DXINLINE BOOL D3DXVECTOR3::operator!=(CONST D3DXVECTOR3 &v) const { return x != v.x || y != v.y || z != v.z; }

/* ---- D3DXVECTOR4 ---- */
D3DXINLINE D3DXVECTOR4::D3DXVECTOR4(CONST FLOAT *pf) { x = pf[0]; y = pf[1]; z = pf[2]; w = pf[3]; }
D3DXINLINE D3DXVECTOR4::D3DXVECTOR4(FLOAT fx, FLOAT fy, FLOAT fz, FLOAT fw) { x = fx; y = fy; z = fz; w = fw; }
D3DXINLINE D3DXVECTOR4::operator FLOAT *() { return &x; }
D3DXINLINE D3DXVECTOR4::operator CONST FLOAT *() const { return &x; }
D3DXINLINE D3DXVECTOR4 &D3DXVECTOR4::operator+=(CONST D3DXVECTOR4 &v)
{
    x += v.x; y += v.y; z += v.z; w += v.w;
    return *this;
}
D3DXINLINE D3DXVECTOR4 &D3DXVECTOR4::operator-=(CONST D3DXVECTOR4 &v)
{
    x -= v.x; y -= v.y; z -= v.z; w -= v.w;
    return *this;
}
D3DXINLINE D3DXVECTOR4 &D3DXVECTOR4::operator*=(FLOAT f)
{
    x *= f; y *= f; z *= f; w *= f;
    return *this;
}
D3DXINLINE D3DXVECTOR4 &D3DXVECTOR4::operator/=(FLOAT f)
{
    FLOAT inv = 1.0f / f; /* D3DX8: scales by the reciprocal */
    x *= inv; y *= inv; z *= inv; w *= inv;
    return *this;
}
D3DXINLINE D3DXVECTOR4 D3DXVECTOR4::operator+() const { return *this; }
D3DXINLINE D3DXVECTOR4 D3DXVECTOR4::operator-() const { return D3DXVECTOR4(-x, -y, -z, -w); }
D3DXINLINE D3DXVECTOR4 D3DXVECTOR4::operator+(CONST D3DXVECTOR4 &v) const
{
    return D3DXVECTOR4(x + v.x, y + v.y, z + v.z, w + v.w);
}
D3DXINLINE D3DXVECTOR4 D3DXVECTOR4::operator-(CONST D3DXVECTOR4 &v) const
{
    return D3DXVECTOR4(x - v.x, y - v.y, z - v.z, w - v.w);
}
D3DXINLINE D3DXVECTOR4 D3DXVECTOR4::operator*(FLOAT f) const { return D3DXVECTOR4(x * f, y * f, z * f, w * f); }
D3DXINLINE D3DXVECTOR4 D3DXVECTOR4::operator/(FLOAT f) const
{
    FLOAT inv = 1.0f / f;
    return D3DXVECTOR4(x * inv, y * inv, z * inv, w * inv);
}
D3DXINLINE D3DXVECTOR4 operator*(FLOAT f, CONST D3DXVECTOR4 &v)
{
    return D3DXVECTOR4(f * v.x, f * v.y, f * v.z, f * v.w);
}
D3DXINLINE BOOL D3DXVECTOR4::operator==(CONST D3DXVECTOR4 &v) const
{
    return x == v.x && y == v.y && z == v.z && w == v.w;
}
D3DXINLINE BOOL D3DXVECTOR4::operator!=(CONST D3DXVECTOR4 &v) const
{
    return x != v.x || y != v.y || z != v.z || w != v.w;
}

/* ---- D3DXMATRIX ---- */
D3DXINLINE D3DXMATRIX::D3DXMATRIX(CONST FLOAT *pf) { memcpy(&_11, pf, sizeof(D3DMATRIX)); }
D3DXINLINE D3DXMATRIX::D3DXMATRIX(CONST D3DMATRIX &mat) { memcpy(&_11, &mat, sizeof(D3DMATRIX)); }
D3DXINLINE D3DXMATRIX::D3DXMATRIX(FLOAT f11, FLOAT f12, FLOAT f13, FLOAT f14,
                                  FLOAT f21, FLOAT f22, FLOAT f23, FLOAT f24,
                                  FLOAT f31, FLOAT f32, FLOAT f33, FLOAT f34,
                                  FLOAT f41, FLOAT f42, FLOAT f43, FLOAT f44)
{
    _11 = f11; _12 = f12; _13 = f13; _14 = f14;
    _21 = f21; _22 = f22; _23 = f23; _24 = f24;
    _31 = f31; _32 = f32; _33 = f33; _34 = f34;
    _41 = f41; _42 = f42; _43 = f43; _44 = f44;
}
D3DXINLINE FLOAT &D3DXMATRIX::operator()(UINT Row, UINT Col) { return m[Row][Col]; }
D3DXINLINE FLOAT D3DXMATRIX::operator()(UINT Row, UINT Col) const { return m[Row][Col]; }
D3DXINLINE D3DXMATRIX::operator FLOAT *() { return &_11; }
D3DXINLINE D3DXMATRIX::operator CONST FLOAT *() const { return &_11; }
D3DXINLINE D3DXMATRIX &D3DXMATRIX::operator*=(CONST D3DXMATRIX &mat)
{
    D3DXMatrixMultiply(this, this, &mat);
    return *this;
}
D3DXINLINE D3DXMATRIX &D3DXMATRIX::operator+=(CONST D3DXMATRIX &mat)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m[i][j] += mat.m[i][j];
    return *this;
}
D3DXINLINE D3DXMATRIX &D3DXMATRIX::operator-=(CONST D3DXMATRIX &mat)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m[i][j] -= mat.m[i][j];
    return *this;
}
D3DXINLINE D3DXMATRIX &D3DXMATRIX::operator*=(FLOAT f)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m[i][j] *= f;
    return *this;
}
D3DXINLINE D3DXMATRIX &D3DXMATRIX::operator/=(FLOAT f)
{
    FLOAT inv = 1.0f / f; /* D3DX8: scales by the reciprocal */
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m[i][j] *= inv;
    return *this;
}
D3DXINLINE D3DXMATRIX D3DXMATRIX::operator+() const { return *this; }
D3DXINLINE D3DXMATRIX D3DXMATRIX::operator-() const
{
    D3DXMATRIX r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = -m[i][j];
    return r;
}
D3DXINLINE D3DXMATRIX D3DXMATRIX::operator*(CONST D3DXMATRIX &mat) const
{
    D3DXMATRIX r;
    D3DXMatrixMultiply(&r, this, &mat);
    return r;
}
D3DXINLINE D3DXMATRIX D3DXMATRIX::operator+(CONST D3DXMATRIX &mat) const
{
    D3DXMATRIX r(*this);
    r += mat;
    return r;
}
D3DXINLINE D3DXMATRIX D3DXMATRIX::operator-(CONST D3DXMATRIX &mat) const
{
    D3DXMATRIX r(*this);
    r -= mat;
    return r;
}
D3DXINLINE D3DXMATRIX D3DXMATRIX::operator*(FLOAT f) const
{
    D3DXMATRIX r(*this);
    r *= f;
    return r;
}
D3DXINLINE D3DXMATRIX D3DXMATRIX::operator/(FLOAT f) const
{
    D3DXMATRIX r(*this);
    r /= f;
    return r;
}
D3DXINLINE D3DXMATRIX operator*(FLOAT f, CONST D3DXMATRIX &mat)
{
    D3DXMATRIX r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = f * mat.m[i][j];
    return r;
}
/* D3DX8: matrices compare bitwise (memcmp), so -0.0f != +0.0f and identical NaNs are equal. */
D3DXINLINE BOOL D3DXMATRIX::operator==(CONST D3DXMATRIX &mat) const { return 0 == memcmp(this, &mat, sizeof(D3DXMATRIX)); }
D3DXINLINE BOOL D3DXMATRIX::operator!=(CONST D3DXMATRIX &mat) const { return 0 != memcmp(this, &mat, sizeof(D3DXMATRIX)); }

/* ---- D3DXPLANE ---- */
D3DXINLINE D3DXPLANE::D3DXPLANE(CONST FLOAT *pf) { a = pf[0]; b = pf[1]; c = pf[2]; d = pf[3]; }
D3DXINLINE D3DXPLANE::D3DXPLANE(FLOAT fa, FLOAT fb, FLOAT fc, FLOAT fd) { a = fa; b = fb; c = fc; d = fd; }
D3DXINLINE D3DXPLANE::operator FLOAT *() { return &a; }
D3DXINLINE D3DXPLANE::operator CONST FLOAT *() const { return &a; }
D3DXINLINE D3DXPLANE D3DXPLANE::operator+() const { return *this; }
D3DXINLINE D3DXPLANE D3DXPLANE::operator-() const { return D3DXPLANE(-a, -b, -c, -d); }
D3DXINLINE BOOL D3DXPLANE::operator==(CONST D3DXPLANE &p) const { return a == p.a && b == p.b && c == p.c && d == p.d; }
D3DXINLINE BOOL D3DXPLANE::operator!=(CONST D3DXPLANE &p) const { return a != p.a || b != p.b || c != p.c || d != p.d; }

#endif /* __cplusplus */

/* ---- inline functions ---- */
D3DXINLINE FLOAT D3DXVec3Length(CONST D3DXVECTOR3 *pV)
{
    if (!pV) return 0.0f;
    return sqrtf(pV->x * pV->x + pV->y * pV->y + pV->z * pV->z);
}

D3DXINLINE FLOAT D3DXVec3LengthSq(CONST D3DXVECTOR3 *pV)
{
    if (!pV) return 0.0f;
    return pV->x * pV->x + pV->y * pV->y + pV->z * pV->z;
}

D3DXINLINE FLOAT D3DXVec3Dot(CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2)
{
    if (!pV1 || !pV2) return 0.0f;
    return pV1->x * pV2->x + pV1->y * pV2->y + pV1->z * pV2->z;
}

D3DXINLINE D3DXVECTOR3 *D3DXVec3Cross(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2)
{
    FLOAT x, y, z;
    if (!pOut || !pV1 || !pV2) return NULL;
    x = pV1->y * pV2->z - pV1->z * pV2->y;
    y = pV1->z * pV2->x - pV1->x * pV2->z;
    z = pV1->x * pV2->y - pV1->y * pV2->x;
    pOut->x = x; pOut->y = y; pOut->z = z;
    return pOut;
}

D3DXINLINE D3DXVECTOR3 *D3DXVec3Add(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2)
{
    if (!pOut || !pV1 || !pV2) return NULL;
    pOut->x = pV1->x + pV2->x;
    pOut->y = pV1->y + pV2->y;
    pOut->z = pV1->z + pV2->z;
    return pOut;
}

D3DXINLINE D3DXVECTOR3 *D3DXVec3Subtract(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2)
{
    if (!pOut || !pV1 || !pV2) return NULL;
    pOut->x = pV1->x - pV2->x;
    pOut->y = pV1->y - pV2->y;
    pOut->z = pV1->z - pV2->z;
    return pOut;
}

D3DXINLINE D3DXVECTOR3 *D3DXVec3Minimize(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2)
{
    if (!pOut || !pV1 || !pV2) return NULL;
    pOut->x = pV1->x < pV2->x ? pV1->x : pV2->x;
    pOut->y = pV1->y < pV2->y ? pV1->y : pV2->y;
    pOut->z = pV1->z < pV2->z ? pV1->z : pV2->z;
    return pOut;
}

D3DXINLINE D3DXVECTOR3 *D3DXVec3Maximize(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2)
{
    if (!pOut || !pV1 || !pV2) return NULL;
    pOut->x = pV1->x > pV2->x ? pV1->x : pV2->x;
    pOut->y = pV1->y > pV2->y ? pV1->y : pV2->y;
    pOut->z = pV1->z > pV2->z ? pV1->z : pV2->z;
    return pOut;
}

D3DXINLINE D3DXVECTOR3 *D3DXVec3Scale(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, FLOAT s)
{
    if (!pOut || !pV) return NULL;
    pOut->x = pV->x * s;
    pOut->y = pV->y * s;
    pOut->z = pV->z * s;
    return pOut;
}

/* v1 + s*(v2 - v1), per component (so pOut may alias either input). */
D3DXINLINE D3DXVECTOR3 *D3DXVec3Lerp(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2, FLOAT s)
{
    if (!pOut || !pV1 || !pV2) return NULL;
    pOut->x = pV1->x + s * (pV2->x - pV1->x);
    pOut->y = pV1->y + s * (pV2->y - pV1->y);
    pOut->z = pV1->z + s * (pV2->z - pV1->z);
    return pOut;
}

D3DXINLINE D3DXMATRIX *D3DXMatrixIdentity(D3DXMATRIX *pOut)
{
    if (!pOut) return NULL;
    pOut->m[0][1] = pOut->m[0][2] = pOut->m[0][3] = 0.0f;
    pOut->m[1][0] = pOut->m[1][2] = pOut->m[1][3] = 0.0f;
    pOut->m[2][0] = pOut->m[2][1] = pOut->m[2][3] = 0.0f;
    pOut->m[3][0] = pOut->m[3][1] = pOut->m[3][2] = 0.0f;
    pOut->m[0][0] = pOut->m[1][1] = pOut->m[2][2] = pOut->m[3][3] = 1.0f;
    return pOut;
}

/* Exact compare against 1 and 0 (-0.0f counts as 0); NULL is not the identity. */
D3DXINLINE BOOL D3DXMatrixIsIdentity(CONST D3DXMATRIX *pM)
{
    if (!pM) return FALSE;
    return pM->m[0][0] == 1.0f && pM->m[0][1] == 0.0f && pM->m[0][2] == 0.0f && pM->m[0][3] == 0.0f &&
           pM->m[1][0] == 0.0f && pM->m[1][1] == 1.0f && pM->m[1][2] == 0.0f && pM->m[1][3] == 0.0f &&
           pM->m[2][0] == 0.0f && pM->m[2][1] == 0.0f && pM->m[2][2] == 1.0f && pM->m[2][3] == 0.0f &&
           pM->m[3][0] == 0.0f && pM->m[3][1] == 0.0f && pM->m[3][2] == 0.0f && pM->m[3][3] == 1.0f;
}

D3DXINLINE FLOAT D3DXPlaneDot(CONST D3DXPLANE *pP, CONST D3DXVECTOR4 *pV)
{
    if (!pP || !pV) return 0.0f;
    return pP->a * pV->x + pP->b * pV->y + pP->c * pV->z + pP->d * pV->w;
}

D3DXINLINE FLOAT D3DXPlaneDotCoord(CONST D3DXPLANE *pP, CONST D3DXVECTOR3 *pV)
{
    if (!pP || !pV) return 0.0f;
    return pP->a * pV->x + pP->b * pV->y + pP->c * pV->z + pP->d;
}

D3DXINLINE FLOAT D3DXPlaneDotNormal(CONST D3DXPLANE *pP, CONST D3DXVECTOR3 *pV)
{
    if (!pP || !pV) return 0.0f;
    return pP->a * pV->x + pP->b * pV->y + pP->c * pV->z;
}

#endif /* D3DX_COMPAT_D3DX8MATH_INL */
