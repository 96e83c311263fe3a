/* d3dx8math.h - all of the DirectX 8.1 SDK's d3dx8math.h: vectors, matrices
 * (and D3DXMATRIXA16), quaternions, planes, colours, D3DXFresnelTerm and the
 * ID3DXMatrixStack, with the SDK's names, signatures and struct layouts.
 *
 * WHAT IT DOES: float32 arithmetic in native D3DX order of operations, so
 * results match native D3DX within the ULP budgets of native test suites
 * (docs/math-accuracy.md). Every function returning a pointer returns pOut, and
 * pOut may alias any input (one native quirk: see D3DXPlaneFromPointNormal).
 * D3DX9-only names (D3DXMatrixDeterminant, D3DXMatrixDecompose, the *Array
 * transforms, SH, float16) are not declared: DX8.1 code calls
 * D3DXMatrixfDeterminant. Code written against D3DX9 that only needs the
 * determinant's D3DX9 spelling may define D3DX_COMPAT_D3DX9_NAMES before
 * including this header (opt-in; maps D3DXMatrixDeterminant to
 * D3DXMatrixfDeterminant).
 * DOES NOT: provide the matrix-stack COM interface to C (C sees an opaque
 * ID3DXMatrixStack; the project's IUnknown is C++).
 * Public header: compiles as C++11 and C11.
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
    D3DXMATRIX(FLOAT _11, FLOAT _12, FLOAT _13, FLOAT _14, FLOAT _21, FLOAT _22, FLOAT _23, FLOAT _24, FLOAT _31,
               FLOAT _32, FLOAT _33, FLOAT _34, FLOAT _41, FLOAT _42, FLOAT _43, FLOAT _44);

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

/* ---- D3DXMATRIXA16 ----
 * The SDK's 16-byte aligned matrix. The SDK aligns it only on VC7 and is the
 * plain D3DXMATRIX elsewhere; here the struct is alignas(16) on every C++11
 * compiler (sizeof stays 64), and its operator new/new[] over-allocate and
 * store the offset byte exactly as the SDK's do. Not virtual: delete a
 * D3DXMATRIXA16 through a D3DXMATRIXA16 pointer, never a D3DXMATRIX one. */
#ifdef __cplusplus
typedef struct alignas(16) _D3DXMATRIXA16 : public D3DXMATRIX {
    _D3DXMATRIXA16() {}
    _D3DXMATRIXA16(CONST FLOAT *pf) : D3DXMATRIX(pf) {}
    _D3DXMATRIXA16(CONST D3DMATRIX &mat) : D3DXMATRIX(mat) {}
    _D3DXMATRIXA16(FLOAT f11, FLOAT f12, FLOAT f13, FLOAT f14, FLOAT f21, FLOAT f22, FLOAT f23, FLOAT f24, FLOAT f31,
                   FLOAT f32, FLOAT f33, FLOAT f34, FLOAT f41, FLOAT f42, FLOAT f43, FLOAT f44)
        : D3DXMATRIX(f11, f12, f13, f14, f21, f22, f23, f24, f31, f32, f33, f34, f41, f42, f43, f44)
    {}

    void *operator new(size_t s);
    void *operator new[](size_t s);
    void operator delete(void *p);
    void operator delete[](void *p);

    struct _D3DXMATRIXA16 &operator=(CONST D3DXMATRIX &rhs);
} _D3DXMATRIXA16;
#else
typedef D3DXMATRIX _D3DXMATRIXA16;
#endif

#ifndef _ALIGN_16
#define _ALIGN_16 /* the alignment is on the C++ type itself */
#endif
#define D3DXMATRIXA16 _ALIGN_16 _D3DXMATRIXA16
typedef D3DXMATRIXA16 *LPD3DXMATRIXA16;

/* ---- D3DXQUATERNION ---- */
typedef struct D3DXQUATERNION {
#ifdef __cplusplus
public:
    D3DXQUATERNION() {}
    D3DXQUATERNION(CONST FLOAT *);
    D3DXQUATERNION(FLOAT x, FLOAT y, FLOAT z, FLOAT w);

    operator FLOAT *();
    operator CONST FLOAT *() const;

    D3DXQUATERNION &operator+=(CONST D3DXQUATERNION &);
    D3DXQUATERNION &operator-=(CONST D3DXQUATERNION &);
    /* q *= r is D3DXQuaternionMultiply(&q, &q, &r): the rotation q followed by r. */
    D3DXQUATERNION &operator*=(CONST D3DXQUATERNION &);
    D3DXQUATERNION &operator*=(FLOAT);
    D3DXQUATERNION &operator/=(FLOAT);

    D3DXQUATERNION operator+() const;
    D3DXQUATERNION operator-() const;

    D3DXQUATERNION operator+(CONST D3DXQUATERNION &) const;
    D3DXQUATERNION operator-(CONST D3DXQUATERNION &) const;
    D3DXQUATERNION operator*(CONST D3DXQUATERNION &) const;
    D3DXQUATERNION operator*(FLOAT) const;
    D3DXQUATERNION operator/(FLOAT) const;

    friend D3DXQUATERNION operator*(FLOAT, CONST D3DXQUATERNION &);

    BOOL operator==(CONST D3DXQUATERNION &) const;
    BOOL operator!=(CONST D3DXQUATERNION &) const;

#endif
    FLOAT x, y, z, w;
} D3DXQUATERNION, *LPD3DXQUATERNION;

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

/* ---- D3DXCOLOR ---- */
typedef struct D3DXCOLOR {
#ifdef __cplusplus
public:
    D3DXCOLOR() {}
    /* Each 8-bit channel of the A8R8G8B8 value times 1/255. */
    D3DXCOLOR(DWORD argb);
    D3DXCOLOR(CONST FLOAT *);
    D3DXCOLOR(CONST D3DCOLORVALUE &);
    D3DXCOLOR(FLOAT r, FLOAT g, FLOAT b, FLOAT a);

    /* A8R8G8B8: each channel clamped to [0,1], times 255, rounded (+0.5, truncated). */
    operator DWORD() const;

    operator FLOAT *();
    operator CONST FLOAT *() const;

    operator D3DCOLORVALUE *();
    operator CONST D3DCOLORVALUE *() const;

    operator D3DCOLORVALUE &();
    operator CONST D3DCOLORVALUE &() const;

    D3DXCOLOR &operator+=(CONST D3DXCOLOR &);
    D3DXCOLOR &operator-=(CONST D3DXCOLOR &);
    D3DXCOLOR &operator*=(FLOAT);
    D3DXCOLOR &operator/=(FLOAT);

    D3DXCOLOR operator+() const;
    D3DXCOLOR operator-() const;

    D3DXCOLOR operator+(CONST D3DXCOLOR &) const;
    D3DXCOLOR operator-(CONST D3DXCOLOR &) const;
    D3DXCOLOR operator*(FLOAT) const;
    D3DXCOLOR operator/(FLOAT) const;

    friend D3DXCOLOR operator*(FLOAT, CONST D3DXCOLOR &);

    BOOL operator==(CONST D3DXCOLOR &) const;
    BOOL operator!=(CONST D3DXCOLOR &) const;

#endif
    FLOAT r, g, b, a;
} D3DXCOLOR, *LPD3DXCOLOR;

/* ---- inline functions (native: d3dx8math.inl) ----
 * NULL inputs: the scalar helpers return 0 (FALSE), the others return NULL. */
D3DXINLINE FLOAT D3DXVec2Length(CONST D3DXVECTOR2 *pV);
D3DXINLINE FLOAT D3DXVec2LengthSq(CONST D3DXVECTOR2 *pV);
D3DXINLINE FLOAT D3DXVec2Dot(CONST D3DXVECTOR2 *pV1, CONST D3DXVECTOR2 *pV2);
/* z of (x1,y1,0) x (x2,y2,0) */
D3DXINLINE FLOAT D3DXVec2CCW(CONST D3DXVECTOR2 *pV1, CONST D3DXVECTOR2 *pV2);
D3DXINLINE D3DXVECTOR2 *D3DXVec2Add(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV1, CONST D3DXVECTOR2 *pV2);
D3DXINLINE D3DXVECTOR2 *D3DXVec2Subtract(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV1, CONST D3DXVECTOR2 *pV2);
D3DXINLINE D3DXVECTOR2 *D3DXVec2Minimize(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV1, CONST D3DXVECTOR2 *pV2);
D3DXINLINE D3DXVECTOR2 *D3DXVec2Maximize(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV1, CONST D3DXVECTOR2 *pV2);
D3DXINLINE D3DXVECTOR2 *D3DXVec2Scale(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV, FLOAT s);
D3DXINLINE D3DXVECTOR2 *D3DXVec2Lerp(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV1, CONST D3DXVECTOR2 *pV2, FLOAT s);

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

D3DXINLINE FLOAT D3DXVec4Length(CONST D3DXVECTOR4 *pV);
D3DXINLINE FLOAT D3DXVec4LengthSq(CONST D3DXVECTOR4 *pV);
D3DXINLINE FLOAT D3DXVec4Dot(CONST D3DXVECTOR4 *pV1, CONST D3DXVECTOR4 *pV2);
D3DXINLINE D3DXVECTOR4 *D3DXVec4Add(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV1, CONST D3DXVECTOR4 *pV2);
D3DXINLINE D3DXVECTOR4 *D3DXVec4Subtract(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV1, CONST D3DXVECTOR4 *pV2);
D3DXINLINE D3DXVECTOR4 *D3DXVec4Minimize(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV1, CONST D3DXVECTOR4 *pV2);
D3DXINLINE D3DXVECTOR4 *D3DXVec4Maximize(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV1, CONST D3DXVECTOR4 *pV2);
D3DXINLINE D3DXVECTOR4 *D3DXVec4Scale(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV, FLOAT s);
D3DXINLINE D3DXVECTOR4 *D3DXVec4Lerp(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV1, CONST D3DXVECTOR4 *pV2, FLOAT s);

D3DXINLINE D3DXMATRIX *D3DXMatrixIdentity(D3DXMATRIX *pOut);
/* Exact compare with 1 and 0 (-0.0f counts as 0); NULL is not the identity. */
D3DXINLINE BOOL D3DXMatrixIsIdentity(CONST D3DXMATRIX *pM);

D3DXINLINE FLOAT D3DXQuaternionLength(CONST D3DXQUATERNION *pQ);
D3DXINLINE FLOAT D3DXQuaternionLengthSq(CONST D3DXQUATERNION *pQ);
D3DXINLINE FLOAT D3DXQuaternionDot(CONST D3DXQUATERNION *pQ1, CONST D3DXQUATERNION *pQ2);
/* (0, 0, 0, 1) */
D3DXINLINE D3DXQUATERNION *D3DXQuaternionIdentity(D3DXQUATERNION *pOut);
D3DXINLINE BOOL D3DXQuaternionIsIdentity(CONST D3DXQUATERNION *pQ);
/* (-x, -y, -z, w) */
D3DXINLINE D3DXQUATERNION *D3DXQuaternionConjugate(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ);

D3DXINLINE FLOAT D3DXPlaneDot(CONST D3DXPLANE *pP, CONST D3DXVECTOR4 *pV);
D3DXINLINE FLOAT D3DXPlaneDotCoord(CONST D3DXPLANE *pP, CONST D3DXVECTOR3 *pV);
D3DXINLINE FLOAT D3DXPlaneDotNormal(CONST D3DXPLANE *pP, CONST D3DXVECTOR3 *pV);

/* (1-r, 1-g, 1-b, a) */
D3DXINLINE D3DXCOLOR *D3DXColorNegative(D3DXCOLOR *pOut, CONST D3DXCOLOR *pC);
D3DXINLINE D3DXCOLOR *D3DXColorAdd(D3DXCOLOR *pOut, CONST D3DXCOLOR *pC1, CONST D3DXCOLOR *pC2);
D3DXINLINE D3DXCOLOR *D3DXColorSubtract(D3DXCOLOR *pOut, CONST D3DXCOLOR *pC1, CONST D3DXCOLOR *pC2);
D3DXINLINE D3DXCOLOR *D3DXColorScale(D3DXCOLOR *pOut, CONST D3DXCOLOR *pC, FLOAT s);
/* (r1*r2, g1*g2, b1*b2, a1*a2) */
D3DXINLINE D3DXCOLOR *D3DXColorModulate(D3DXCOLOR *pOut, CONST D3DXCOLOR *pC1, CONST D3DXCOLOR *pC2);
/* c1 + s(c2 - c1), alpha included */
D3DXINLINE D3DXCOLOR *D3DXColorLerp(D3DXCOLOR *pOut, CONST D3DXCOLOR *pC1, CONST D3DXCOLOR *pC2, FLOAT s);

#ifdef __cplusplus
extern "C" {
#endif

/* ---- 2D vectors ---- */
/* A zero vector normalizes to the zero vector (no NaN). */
D3DXVECTOR2 *WINAPI D3DXVec2Normalize(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV);
/* Hermite: position V1, tangent T1 at s = 0; position V2, tangent T2 at s = 1. */
D3DXVECTOR2 *WINAPI D3DXVec2Hermite(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV1, CONST D3DXVECTOR2 *pT1,
                                    CONST D3DXVECTOR2 *pV2, CONST D3DXVECTOR2 *pT2, FLOAT s);
/* Catmull-Rom through V1 (s = 0) and V2 (s = 1), V0 and V3 the neighbours. */
D3DXVECTOR2 *WINAPI D3DXVec2CatmullRom(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV0, CONST D3DXVECTOR2 *pV1,
                                       CONST D3DXVECTOR2 *pV2, CONST D3DXVECTOR2 *pV3, FLOAT s);
/* V1 + f(V2-V1) + g(V3-V1), evaluated as (1-f-g)V1 + fV2 + gV3. */
D3DXVECTOR2 *WINAPI D3DXVec2BaryCentric(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV1, CONST D3DXVECTOR2 *pV2,
                                        CONST D3DXVECTOR2 *pV3, FLOAT f, FLOAT g);
/* (x, y, 0, 1) times pM. */
D3DXVECTOR4 *WINAPI D3DXVec2Transform(D3DXVECTOR4 *pOut, CONST D3DXVECTOR2 *pV, CONST D3DXMATRIX *pM);
/* (x, y, 0, 1) times pM, divided by w (no guard for w == 0). */
D3DXVECTOR2 *WINAPI D3DXVec2TransformCoord(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV, CONST D3DXMATRIX *pM);
/* (x, y, 0, 0) times pM. */
D3DXVECTOR2 *WINAPI D3DXVec2TransformNormal(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV, CONST D3DXMATRIX *pM);

/* ---- 3D vectors ---- */
/* A zero vector normalizes to the zero vector (no NaN). */
D3DXVECTOR3 *WINAPI D3DXVec3Normalize(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV);
D3DXVECTOR3 *WINAPI D3DXVec3Hermite(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pT1,
                                    CONST D3DXVECTOR3 *pV2, CONST D3DXVECTOR3 *pT2, FLOAT s);
D3DXVECTOR3 *WINAPI D3DXVec3CatmullRom(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV0, CONST D3DXVECTOR3 *pV1,
                                       CONST D3DXVECTOR3 *pV2, CONST D3DXVECTOR3 *pV3, FLOAT s);
D3DXVECTOR3 *WINAPI D3DXVec3BaryCentric(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2,
                                        CONST D3DXVECTOR3 *pV3, FLOAT f, FLOAT g);
D3DXVECTOR4 *WINAPI D3DXVec3Transform(D3DXVECTOR4 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DXMATRIX *pM);
/* Divides by w = x*m14 + y*m24 + z*m34 + m44 with no guard: w == 0 gives inf/NaN. */
D3DXVECTOR3 *WINAPI D3DXVec3TransformCoord(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DXMATRIX *pM);
D3DXVECTOR3 *WINAPI D3DXVec3TransformNormal(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DXMATRIX *pM);
/* M = world*view*proj (NULL matrices skipped); NULL viewport returns the NDC point. */
D3DXVECTOR3 *WINAPI D3DXVec3Project(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DVIEWPORT8 *pViewport,
                                    CONST D3DXMATRIX *pProjection, CONST D3DXMATRIX *pView, CONST D3DXMATRIX *pWorld);
/* Inverse of Project; a singular combined matrix is used as is (not inverted). */
D3DXVECTOR3 *WINAPI D3DXVec3Unproject(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DVIEWPORT8 *pViewport,
                                      CONST D3DXMATRIX *pProjection, CONST D3DXMATRIX *pView, CONST D3DXMATRIX *pWorld);

/* ---- 4D vectors ---- */
/* The 4D cross product: the vector orthogonal to V1, V2 and V3. */
D3DXVECTOR4 *WINAPI D3DXVec4Cross(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV1, CONST D3DXVECTOR4 *pV2,
                                  CONST D3DXVECTOR4 *pV3);
/* A zero vector normalizes to the zero vector (no NaN). */
D3DXVECTOR4 *WINAPI D3DXVec4Normalize(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV);
D3DXVECTOR4 *WINAPI D3DXVec4Hermite(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV1, CONST D3DXVECTOR4 *pT1,
                                    CONST D3DXVECTOR4 *pV2, CONST D3DXVECTOR4 *pT2, FLOAT s);
D3DXVECTOR4 *WINAPI D3DXVec4CatmullRom(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV0, CONST D3DXVECTOR4 *pV1,
                                       CONST D3DXVECTOR4 *pV2, CONST D3DXVECTOR4 *pV3, FLOAT s);
D3DXVECTOR4 *WINAPI D3DXVec4BaryCentric(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV1, CONST D3DXVECTOR4 *pV2,
                                        CONST D3DXVECTOR4 *pV3, FLOAT f, FLOAT g);
D3DXVECTOR4 *WINAPI D3DXVec4Transform(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV, CONST D3DXMATRIX *pM);

/* ---- matrices ---- */
FLOAT WINAPI D3DXMatrixfDeterminant(CONST D3DXMATRIX *pM);
D3DXMATRIX *WINAPI D3DXMatrixTranspose(D3DXMATRIX *pOut, CONST D3DXMATRIX *pM);
/* Out = M1 * M2: the transformation M1 followed by M2 (row vectors). */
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
/* The quaternion is used as given (not normalized): a non-unit q also scales. */
D3DXMATRIX *WINAPI D3DXMatrixRotationQuaternion(D3DXMATRIX *pOut, CONST D3DXQUATERNION *pQ);
/* Roll about Z, then pitch about X, then yaw about Y. */
D3DXMATRIX *WINAPI D3DXMatrixRotationYawPitchRoll(D3DXMATRIX *pOut, FLOAT Yaw, FLOAT Pitch, FLOAT Roll);
/* Msc^-1 * Msr^-1 * Ms * Msr * Msc * Mrc^-1 * Mr * Mrc * Mt; NULL arguments are the identity
 * (a NULL scaling skips the scaling centre and scaling rotation too). Msr^-1 is the
 * rotation of the conjugate quaternion. */
D3DXMATRIX *WINAPI D3DXMatrixTransformation(D3DXMATRIX *pOut, CONST D3DXVECTOR3 *pScalingCenter,
                                            CONST D3DXQUATERNION *pScalingRotation, CONST D3DXVECTOR3 *pScaling,
                                            CONST D3DXVECTOR3 *pRotationCenter, CONST D3DXQUATERNION *pRotation,
                                            CONST D3DXVECTOR3 *pTranslation);
/* Ms * Mrc^-1 * Mr * Mrc * Mt; NULL arguments are the identity. */
D3DXMATRIX *WINAPI D3DXMatrixAffineTransformation(D3DXMATRIX *pOut, FLOAT Scaling, CONST D3DXVECTOR3 *pRotationCenter,
                                                  CONST D3DXQUATERNION *pRotation, CONST D3DXVECTOR3 *pTranslation);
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
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveOffCenterRH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn,
                                                    FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixPerspectiveOffCenterLH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn,
                                                    FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixOrthoRH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixOrthoLH(D3DXMATRIX *pOut, FLOAT w, FLOAT h, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixOrthoOffCenterRH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn, FLOAT zf);
D3DXMATRIX *WINAPI D3DXMatrixOrthoOffCenterLH(D3DXMATRIX *pOut, FLOAT l, FLOAT r, FLOAT b, FLOAT t, FLOAT zn, FLOAT zf);
/* Flattens geometry onto the plane as lit from pLight (w = 0: directional, w = 1: point).
 * The plane is normalized first; the matrix is dot(P, L) * I - L P^T. */
D3DXMATRIX *WINAPI D3DXMatrixShadow(D3DXMATRIX *pOut, CONST D3DXVECTOR4 *pLight, CONST D3DXPLANE *pPlane);
/* The plane is normalized first; a zero normal gives the identity. */
D3DXMATRIX *WINAPI D3DXMatrixReflect(D3DXMATRIX *pOut, CONST D3DXPLANE *pPlane);

/* ---- quaternions ---- */
/* Axis = (x, y, z) unnormalized; angle = 2 acos(w) (|w| > 1 gives NaN). Either output may be NULL. */
void WINAPI D3DXQuaternionToAxisAngle(CONST D3DXQUATERNION *pQ, D3DXVECTOR3 *pAxis, FLOAT *pAngle);
/* The upper 3x3 of pM (assumed a rotation); trace > 0 uses w, else the largest diagonal. */
D3DXQUATERNION *WINAPI D3DXQuaternionRotationMatrix(D3DXQUATERNION *pOut, CONST D3DXMATRIX *pM);
/* The axis is normalized (a zero axis gives (0, 0, 0, cos(Angle/2))). */
D3DXQUATERNION *WINAPI D3DXQuaternionRotationAxis(D3DXQUATERNION *pOut, CONST D3DXVECTOR3 *pV, FLOAT Angle);
D3DXQUATERNION *WINAPI D3DXQuaternionRotationYawPitchRoll(D3DXQUATERNION *pOut, FLOAT Yaw, FLOAT Pitch, FLOAT Roll);
/* Out = Q2 * Q1 in Hamilton order: the rotation Q1 followed by Q2 (as D3DXMatrixMultiply). */
D3DXQUATERNION *WINAPI D3DXQuaternionMultiply(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ1,
                                              CONST D3DXQUATERNION *pQ2);
/* Divides by the length; a zero quaternion gives NaN (native does not guard). */
D3DXQUATERNION *WINAPI D3DXQuaternionNormalize(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ);
/* Conjugate divided by the squared length. */
D3DXQUATERNION *WINAPI D3DXQuaternionInverse(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ);
/* For unit q = (sin(t) v, cos(t)): (t v, 0). w >= 1 or w == -1 gives (x, y, z, 0). */
D3DXQUATERNION *WINAPI D3DXQuaternionLn(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ);
/* For pure q = (t v, w ignored): (sin(t) v, cos(t)); a zero vector part gives the identity. */
D3DXQUATERNION *WINAPI D3DXQuaternionExp(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ);
/* Shortest-arc slerp from Q1 (t = 0) to Q2 (t = 1); nearly parallel inputs (1 - |dot| <= 0.001) lerp. */
D3DXQUATERNION *WINAPI D3DXQuaternionSlerp(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ1, CONST D3DXQUATERNION *pQ2,
                                           FLOAT t);
/* Slerp(Slerp(Q1, C, t), Slerp(A, B, t), 2t(1-t)). */
D3DXQUATERNION *WINAPI D3DXQuaternionSquad(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ1, CONST D3DXQUATERNION *pA,
                                           CONST D3DXQUATERNION *pB, CONST D3DXQUATERNION *pC, FLOAT t);
/* Control points A, B, C for Squad from Q1 to Q2 (Q0, Q3 the neighbours); C is Q2 on Q1's hemisphere. */
void WINAPI D3DXQuaternionSquadSetup(D3DXQUATERNION *pAOut, D3DXQUATERNION *pBOut, D3DXQUATERNION *pCOut,
                                     CONST D3DXQUATERNION *pQ0, CONST D3DXQUATERNION *pQ1, CONST D3DXQUATERNION *pQ2,
                                     CONST D3DXQUATERNION *pQ3);
/* Slerp(Slerp(Q1, Q2, f+g), Slerp(Q1, Q3, f+g), g/(f+g)). */
D3DXQUATERNION *WINAPI D3DXQuaternionBaryCentric(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ1,
                                                 CONST D3DXQUATERNION *pQ2, CONST D3DXQUATERNION *pQ3, FLOAT f,
                                                 FLOAT g);

/* ---- planes ---- */
/* Divides all four coefficients by |(a,b,c)|; a zero normal gives the zero plane. */
D3DXPLANE *WINAPI D3DXPlaneNormalize(D3DXPLANE *pOut, CONST D3DXPLANE *pP);
/* Infinite line; parallel to the plane (n.(v2-v1) == 0): returns NULL, pOut untouched. */
D3DXVECTOR3 *WINAPI D3DXPlaneIntersectLine(D3DXVECTOR3 *pOut, CONST D3DXPLANE *pP, CONST D3DXVECTOR3 *pV1,
                                           CONST D3DXVECTOR3 *pV2);
/* D3DX8: a,b,c are written before d is computed, so with pOut == (D3DXPLANE*)pPoint
 * the d comes from the new a,b,c (reproduced). */
D3DXPLANE *WINAPI D3DXPlaneFromPointNormal(D3DXPLANE *pOut, CONST D3DXVECTOR3 *pPoint, CONST D3DXVECTOR3 *pNormal);
/* Unit plane (normalized cross product); collinear points give the zero plane, no error. */
D3DXPLANE *WINAPI D3DXPlaneFromPoints(D3DXPLANE *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2,
                                      CONST D3DXVECTOR3 *pV3);
/* The plane as a row 4-vector times pM: pass the inverse transpose of the point transform. */
D3DXPLANE *WINAPI D3DXPlaneTransform(D3DXPLANE *pOut, CONST D3DXPLANE *pP, CONST D3DXMATRIX *pM);

/* ---- colours ---- */
/* grey + s(c - grey), grey = 0.2125 r + 0.7154 g + 0.0721 b; alpha copied. */
D3DXCOLOR *WINAPI D3DXColorAdjustSaturation(D3DXCOLOR *pOut, CONST D3DXCOLOR *pC, FLOAT s);
/* 0.5 + c(colour - 0.5) per channel; alpha copied. */
D3DXCOLOR *WINAPI D3DXColorAdjustContrast(D3DXCOLOR *pOut, CONST D3DXCOLOR *pC, FLOAT c);

/* ---- misc ---- */
/* Fresnel reflectance for cos(theta) and the relative refraction index. */
FLOAT WINAPI D3DXFresnelTerm(FLOAT CosTheta, FLOAT RefractionIndex);

#ifdef __cplusplus
}
#endif

/* ---- matrix stack ---- */
#ifdef __cplusplus
/* {E3357330-CC5E-11d2-A434-00A0C90629A8} */
static const IID IID_ID3DXMatrixStack = {0xe3357330, 0xcc5e, 0x11d2, {0xa4, 0x34, 0x00, 0xa0, 0xc9, 0x06, 0x29, 0xa8}};

/* A stack of matrices (initially one identity). "X" multiplies the top on the
 * right (about the world origin: top = top * X); "XLocal" on the left (about
 * the object's local origin: top = X * top). Pop on a one-entry stack succeeds
 * and leaves it unchanged; Push that cannot grow returns E_OUTOFMEMORY and
 * leaves the stack unchanged; NULL matrix/axis pointers return D3DERR_INVALIDCALL. */
struct ID3DXMatrixStack : public IUnknown {
    virtual HRESULT STDMETHODCALLTYPE Pop() = 0;
    virtual HRESULT STDMETHODCALLTYPE Push() = 0;
    virtual HRESULT STDMETHODCALLTYPE LoadIdentity() = 0;
    virtual HRESULT STDMETHODCALLTYPE LoadMatrix(CONST D3DXMATRIX *pM) = 0;
    virtual HRESULT STDMETHODCALLTYPE MultMatrix(CONST D3DXMATRIX *pM) = 0;
    virtual HRESULT STDMETHODCALLTYPE MultMatrixLocal(CONST D3DXMATRIX *pM) = 0;
    virtual HRESULT STDMETHODCALLTYPE RotateAxis(CONST D3DXVECTOR3 *pV, FLOAT Angle) = 0;
    virtual HRESULT STDMETHODCALLTYPE RotateAxisLocal(CONST D3DXVECTOR3 *pV, FLOAT Angle) = 0;
    virtual HRESULT STDMETHODCALLTYPE RotateYawPitchRoll(FLOAT Yaw, FLOAT Pitch, FLOAT Roll) = 0;
    virtual HRESULT STDMETHODCALLTYPE RotateYawPitchRollLocal(FLOAT Yaw, FLOAT Pitch, FLOAT Roll) = 0;
    virtual HRESULT STDMETHODCALLTYPE Scale(FLOAT x, FLOAT y, FLOAT z) = 0;
    virtual HRESULT STDMETHODCALLTYPE ScaleLocal(FLOAT x, FLOAT y, FLOAT z) = 0;
    virtual HRESULT STDMETHODCALLTYPE Translate(FLOAT x, FLOAT y, FLOAT z) = 0;
    virtual HRESULT STDMETHODCALLTYPE TranslateLocal(FLOAT x, FLOAT y, FLOAT z) = 0;
    virtual D3DXMATRIX *STDMETHODCALLTYPE GetTop() = 0;
};
#else
typedef struct ID3DXMatrixStack ID3DXMatrixStack;
#endif
typedef ID3DXMatrixStack *LPD3DXMATRIXSTACK;

#ifdef __cplusplus
extern "C" {
#endif
/* Flags is unused (the SDK: "set to 0"; any value is accepted, as native). A NULL ppStack gives
 * D3DERR_INVALIDCALL, a failed allocation E_OUTOFMEMORY (and *ppStack = NULL). The new stack
 * holds one identity matrix and one reference. */
HRESULT WINAPI D3DXCreateMatrixStack(DWORD Flags, LPD3DXMATRIXSTACK *ppStack);
#ifdef __cplusplus
}
#endif

/* Opt-in D3DX9 spelling (see the top of this file). */
#ifdef D3DX_COMPAT_D3DX9_NAMES
#define D3DXMatrixDeterminant D3DXMatrixfDeterminant
#endif

#include "d3dx8math.inl"

#endif /* D3DX_COMPAT_D3DX8MATH_H */
