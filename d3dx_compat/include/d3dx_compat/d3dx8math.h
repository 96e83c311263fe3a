/* d3dx8math.h - the D3DX8 math subset (vectors, matrices, planes), with the
 * DirectX 8.1 SDK's names, signatures and struct layouts.
 *
 * WHAT IT DOES: float32 arithmetic in native D3DX order of operations, so
 * results match native D3DX8 within the ULP budgets of native test suites
 * (docs/math-accuracy.md). Every function returning a pointer returns pOut, and
 * pOut may alias any input (one native quirk: see D3DXPlaneFromPointNormal).
 * DOES NOT: provide quaternions, colours, matrix stacks, SH or the 2D/4D
 * vector function families beyond what is declared here.
 * Public header: compiles as C++11.
 */
#ifndef D3DX_COMPAT_D3DX8MATH_H
#define D3DX_COMPAT_D3DX8MATH_H

#include "d3d8types.h"
#include <math.h>

#define D3DX_PI ((FLOAT)3.141592654f)
#define D3DX_1BYPI ((FLOAT)0.318309886f)
#define D3DXToRadian(degree) ((degree) * (D3DX_PI / 180.0f))
#define D3DXToDegree(radian) ((radian) * (180.0f / D3DX_PI))

#ifndef D3DXINLINE
#define D3DXINLINE inline
#endif

/* ---- D3DXVECTOR2 ---- */
typedef struct D3DXVECTOR2 {
#ifdef __cplusplus
public:
    D3DXVECTOR2() {}
    D3DXVECTOR2(CONST FLOAT *);
    D3DXVECTOR2(FLOAT x, FLOAT y);

    operator FLOAT *();
    operator CONST FLOAT *() const;

    D3DXVECTOR2 &operator+=(CONST D3DXVECTOR2 &);
    D3DXVECTOR2 &operator-=(CONST D3DXVECTOR2 &);
    D3DXVECTOR2 &operator*=(FLOAT);
    D3DXVECTOR2 &operator/=(FLOAT);

    D3DXVECTOR2 operator+() const;
    D3DXVECTOR2 operator-() const;

    D3DXVECTOR2 operator+(CONST D3DXVECTOR2 &) const;
    D3DXVECTOR2 operator-(CONST D3DXVECTOR2 &) const;
    D3DXVECTOR2 operator*(FLOAT) const;
    D3DXVECTOR2 operator/(FLOAT) const;

    friend D3DXVECTOR2 operator*(FLOAT, CONST D3DXVECTOR2 &);

    BOOL operator==(CONST D3DXVECTOR2 &) const;
    BOOL operator!=(CONST D3DXVECTOR2 &) const;

public:
#endif
    FLOAT x, y;
} D3DXVECTOR2, *LPD3DXVECTOR2;

/* ---- D3DXVECTOR3 ---- */
#ifdef __cplusplus
typedef struct D3DXVECTOR3 : public D3DVECTOR {
public:
    D3DXVECTOR3() {}
    D3DXVECTOR3(CONST FLOAT *);
    D3DXVECTOR3(CONST D3DVECTOR &);
    D3DXVECTOR3(FLOAT x, FLOAT y, FLOAT z);

    operator FLOAT *();
    operator CONST FLOAT *() const;

    D3DXVECTOR3 &operator+=(CONST D3DXVECTOR3 &);
    D3DXVECTOR3 &operator-=(CONST D3DXVECTOR3 &);
    D3DXVECTOR3 &operator*=(FLOAT);
    D3DXVECTOR3 &operator/=(FLOAT);

    D3DXVECTOR3 operator+() const;
    D3DXVECTOR3 operator-() const;

    D3DXVECTOR3 operator+(CONST D3DXVECTOR3 &) const;
    D3DXVECTOR3 operator-(CONST D3DXVECTOR3 &) const;
    D3DXVECTOR3 operator*(FLOAT) const;
    D3DXVECTOR3 operator/(FLOAT) const;

    friend D3DXVECTOR3 operator*(FLOAT, CONST struct D3DXVECTOR3 &);

    BOOL operator==(CONST D3DXVECTOR3 &) const;
    BOOL operator!=(CONST D3DXVECTOR3 &) const;
} D3DXVECTOR3, *LPD3DXVECTOR3;
#else
typedef struct _D3DVECTOR D3DXVECTOR3, *LPD3DXVECTOR3;
#endif

/* ---- D3DXVECTOR4 ---- */
typedef struct D3DXVECTOR4 {
#ifdef __cplusplus
public:
    D3DXVECTOR4() {}
    D3DXVECTOR4(CONST FLOAT *);
    D3DXVECTOR4(FLOAT x, FLOAT y, FLOAT z, FLOAT w);

    operator FLOAT *();
    operator CONST FLOAT *() const;

    D3DXVECTOR4 &operator+=(CONST D3DXVECTOR4 &);
    D3DXVECTOR4 &operator-=(CONST D3DXVECTOR4 &);
    D3DXVECTOR4 &operator*=(FLOAT);
    D3DXVECTOR4 &operator/=(FLOAT);

    D3DXVECTOR4 operator+() const;
    D3DXVECTOR4 operator-() const;

    D3DXVECTOR4 operator+(CONST D3DXVECTOR4 &) const;
    D3DXVECTOR4 operator-(CONST D3DXVECTOR4 &) const;
    D3DXVECTOR4 operator*(FLOAT) const;
    D3DXVECTOR4 operator/(FLOAT) const;

    friend D3DXVECTOR4 operator*(FLOAT, CONST D3DXVECTOR4 &);

    BOOL operator==(CONST D3DXVECTOR4 &) const;
    BOOL operator!=(CONST D3DXVECTOR4 &) const;

public:
#endif
    FLOAT x, y, z, w;
} D3DXVECTOR4, *LPD3DXVECTOR4;

/* ---- D3DXMATRIX ---- */
#ifdef __cplusplus
typedef struct D3DXMATRIX : public D3DMATRIX {
public:
    D3DXMATRIX() {}
    D3DXMATRIX(CONST FLOAT *);
    D3DXMATRIX(CONST D3DMATRIX &);
    D3DXMATRIX(FLOAT _11, FLOAT _12, FLOAT _13, FLOAT _14,
               FLOAT _21, FLOAT _22, FLOAT _23, FLOAT _24,
               FLOAT _31, FLOAT _32, FLOAT _33, FLOAT _34,
               FLOAT _41, FLOAT _42, FLOAT _43, FLOAT _44);

    FLOAT &operator()(UINT Row, UINT Col);
    FLOAT operator()(UINT Row, UINT Col) const;

    operator FLOAT *();
    operator CONST FLOAT *() const;

    D3DXMATRIX &operator*=(CONST D3DXMATRIX &);
    D3DXMATRIX &operator+=(CONST D3DXMATRIX &);
    D3DXMATRIX &operator-=(CONST D3DXMATRIX &);
    D3DXMATRIX &operator*=(FLOAT);
    D3DXMATRIX &operator/=(FLOAT);

    D3DXMATRIX operator+() const;
    D3DXMATRIX operator-() const;

    D3DXMATRIX operator*(CONST D3DXMATRIX &) const;
    D3DXMATRIX operator+(CONST D3DXMATRIX &) const;
    D3DXMATRIX operator-(CONST D3DXMATRIX &) const;
    D3DXMATRIX operator*(FLOAT) const;
    D3DXMATRIX operator/(FLOAT) const;

    friend D3DXMATRIX operator*(FLOAT, CONST D3DXMATRIX &);

    /* D3DX8: bitwise (memcmp), so -0.0f != +0.0f; the vector and plane == compare as floats. */
    BOOL operator==(CONST D3DXMATRIX &) const;
    BOOL operator!=(CONST D3DXMATRIX &) const;
} D3DXMATRIX, *LPD3DXMATRIX;
#else
typedef struct _D3DMATRIX D3DXMATRIX, *LPD3DXMATRIX;
#endif

/* ---- D3DXPLANE ---- */
typedef struct D3DXPLANE {
#ifdef __cplusplus
public:
    D3DXPLANE() {}
    D3DXPLANE(CONST FLOAT *);
    D3DXPLANE(FLOAT a, FLOAT b, FLOAT c, FLOAT d);

    operator FLOAT *();
    operator CONST FLOAT *() const;

    D3DXPLANE operator+() const;
    D3DXPLANE operator-() const;

    BOOL operator==(CONST D3DXPLANE &) const;
    BOOL operator!=(CONST D3DXPLANE &) const;

public:
#endif
    FLOAT a, b, c, d;
} D3DXPLANE, *LPD3DXPLANE;

/* ---- inline functions (native: d3dx8math.inl) ---- */
/* NULL inputs: the length/dot helpers return 0, the others return NULL. */
D3DXINLINE FLOAT D3DXVec3Length(CONST D3DXVECTOR3 *pV);
D3DXINLINE FLOAT D3DXVec3LengthSq(CONST D3DXVECTOR3 *pV);
D3DXINLINE FLOAT D3DXVec3Dot(CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2);
D3DXINLINE D3DXVECTOR3 *D3DXVec3Cross(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2);
D3DXINLINE D3DXVECTOR3 *D3DXVec3Add(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2);
D3DXINLINE D3DXVECTOR3 *D3DXVec3Subtract(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2);
D3DXINLINE D3DXVECTOR3 *D3DXVec3Minimize(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2);
D3DXINLINE D3DXVECTOR3 *D3DXVec3Maximize(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2);
D3DXINLINE D3DXVECTOR3 *D3DXVec3Scale(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, FLOAT s);
D3DXINLINE D3DXVECTOR3 *D3DXVec3Lerp(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2, FLOAT s);
D3DXINLINE D3DXMATRIX *D3DXMatrixIdentity(D3DXMATRIX *pOut);
/* Exact compare with 1 and 0 (-0.0f counts as 0); NULL is not the identity. */
D3DXINLINE BOOL D3DXMatrixIsIdentity(CONST D3DXMATRIX *pM);
D3DXINLINE FLOAT D3DXPlaneDot(CONST D3DXPLANE *pP, CONST D3DXVECTOR4 *pV);
D3DXINLINE FLOAT D3DXPlaneDotCoord(CONST D3DXPLANE *pP, CONST D3DXVECTOR3 *pV);
D3DXINLINE FLOAT D3DXPlaneDotNormal(CONST D3DXPLANE *pP, CONST D3DXVECTOR3 *pV);

#ifdef __cplusplus
extern "C" {
#endif

/* ---- vectors ---- */
/* A zero vector normalizes to the zero vector (no NaN). */
D3DXVECTOR3 *WINAPI D3DXVec3Normalize(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV);
D3DXVECTOR4 *WINAPI D3DXVec3Transform(D3DXVECTOR4 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DXMATRIX *pM);
/* Divides by w = x*m14 + y*m24 + z*m34 + m44 with no guard: w == 0 gives inf/NaN. */
D3DXVECTOR3 *WINAPI D3DXVec3TransformCoord(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DXMATRIX *pM);
D3DXVECTOR3 *WINAPI D3DXVec3TransformNormal(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DXMATRIX *pM);
/* M = world*view*proj (NULL matrices skipped); NULL viewport returns the NDC point. */
D3DXVECTOR3 *WINAPI D3DXVec3Project(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DVIEWPORT8 *pViewport,
                                    CONST D3DXMATRIX *pProjection, CONST D3DXMATRIX *pView,
                                    CONST D3DXMATRIX *pWorld);
/* Inverse of Project; a singular combined matrix is used as is (not inverted). */
D3DXVECTOR3 *WINAPI D3DXVec3Unproject(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DVIEWPORT8 *pViewport,
                                      CONST D3DXMATRIX *pProjection, CONST D3DXMATRIX *pView,
                                      CONST D3DXMATRIX *pWorld);
D3DXVECTOR4 *WINAPI D3DXVec4Transform(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV, CONST D3DXMATRIX *pM);

/* ---- matrices ---- */
FLOAT WINAPI D3DXMatrixDeterminant(CONST D3DXMATRIX *pM);
D3DXMATRIX *WINAPI D3DXMatrixTranspose(D3DXMATRIX *pOut, CONST D3DXMATRIX *pM);
D3DXMATRIX *WINAPI D3DXMatrixMultiply(D3DXMATRIX *pOut, CONST D3DXMATRIX *pM1, CONST D3DXMATRIX *pM2);
D3DXMATRIX *WINAPI D3DXMatrixMultiplyTranspose(D3DXMATRIX *pOut, CONST D3DXMATRIX *pM1, CONST D3DXMATRIX *pM2);
/* Singular (det exactly 0): returns NULL, writes neither pOut nor *pDeterminant. */
D3DXMATRIX *WINAPI D3DXMatrixInverse(D3DXMATRIX *pOut, FLOAT *pDeterminant, CONST D3DXMATRIX *pM);
D3DXMATRIX *WINAPI D3DXMatrixScaling(D3DXMATRIX *pOut, FLOAT sx, FLOAT sy, FLOAT sz);
D3DXMATRIX *WINAPI D3DXMatrixTranslation(D3DXMATRIX *pOut, FLOAT x, FLOAT y, FLOAT z);
D3DXMATRIX *WINAPI D3DXMatrixRotationX(D3DXMATRIX *pOut, FLOAT Angle);
D3DXMATRIX *WINAPI D3DXMatrixRotationY(D3DXMATRIX *pOut, FLOAT Angle);
D3DXMATRIX *WINAPI D3DXMatrixRotationZ(D3DXMATRIX *pOut, FLOAT Angle);
D3DXMATRIX *WINAPI D3DXMatrixRotationAxis(D3DXMATRIX *pOut, CONST D3DXVECTOR3 *pV, FLOAT Angle);
/* eye == at, or up parallel to at - eye, gives zero basis columns (normalize(0) = 0), not NaN. */
D3DXMATRIX *WINAPI D3DXMatrixLookAtRH(D3DXMATRIX *pOut, CONST D3DXVECTOR3 *pEye, CONST D3DXVECTOR3 *pAt,
                                      CONST D3DXVECTOR3 *pUp);
D3DXMATRIX *WINAPI D3DXMatrixLookAtLH(D3DXMATRIX *pOut, CONST D3DXVECTOR3 *pEye, CONST D3DXVECTOR3 *pAt,
                                      CONST D3DXVECTOR3 *pUp);
/* Projections validate nothing: zn > zf is legal (reversed depth); zn == zf, w == 0, l == r give inf/NaN. */
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveRH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveLH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveFovRH(D3DXMATRIX *pOut, FLOAT fovy, FLOAT Aspect, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveFovLH(D3DXMATRIX *pOut, FLOAT fovy, FLOAT Aspect, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveOffCenterRH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t,
                                                    FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveOffCenterLH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t,
                                                    FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixOrthoRH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixOrthoLH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixOrthoOffCenterRH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn,
                                              FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixOrthoOffCenterLH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn,
                                              FLOAT zf);
/* The plane is normalized first; a zero normal gives the identity. */
D3DXMATRIX *WINAPI D3DXMatrixReflect(D3DXMATRIX *pOut, CONST D3DXPLANE *pPlane);

/* ---- planes ---- */
/* D3DX8: a,b,c are written before d is computed, so with pOut == (D3DXPLANE*)pPoint
 * the d comes from the new a,b,c (reproduced). */
D3DXPLANE *WINAPI D3DXPlaneFromPointNormal(D3DXPLANE *pOut, CONST D3DXVECTOR3 *pPoint, CONST D3DXVECTOR3 *pNormal);
/* Unit plane (normalized cross product); collinear points give the zero plane, no error. */
D3DXPLANE *WINAPI D3DXPlaneFromPoints(D3DXPLANE *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2,
                                      CONST D3DXVECTOR3 *pV3);
/* Divides all four coefficients by |(a,b,c)|; a zero normal gives the zero plane. */
D3DXPLANE *WINAPI D3DXPlaneNormalize(D3DXPLANE *pOut, CONST D3DXPLANE *pP);
/* Infinite line; parallel to the plane (n.(v2-v1) == 0): returns NULL, pOut untouched. */
D3DXVECTOR3 *WINAPI D3DXPlaneIntersectLine(D3DXVECTOR3 *pOut, CONST D3DXPLANE *pP, CONST D3DXVECTOR3 *pV1,
                                           CONST D3DXVECTOR3 *pV2);
/* The plane as a row 4-vector times pM: pass the inverse transpose of the point transform. */
D3DXPLANE *WINAPI D3DXPlaneTransform(D3DXPLANE *pOut, CONST D3DXPLANE *pP, CONST D3DXMATRIX *pM);

#ifdef __cplusplus
}
#endif

#include "d3dx8math.inl"

#endif /* D3DX_COMPAT_D3DX8MATH_H */
