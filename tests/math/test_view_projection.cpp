// D3DX8 view and projection matrices: hand-derived values, native rounding
// quirks, no validation of degenerate arguments.
#include "math_test_support.h"

using namespace d3dx_compat_test;

namespace {
D3DXMATRIX sentinel() { return identity() * 42.0f; }
const float kInf = INFINITY;
}  // namespace

TEST(MatrixLookAtLH, HandDerivedAxisAligned)
{
    // eye (2,0,0) looking at the origin: z = (-1,0,0), x = up x z = (0,0,1), y = z x x = (0,1,0).
    const D3DXVECTOR3 eye(2, 0, 0), at(0, 0, 0), up(0, 1, 0);
    D3DXMATRIX v = sentinel();
    EXPECT_EQ(D3DXMatrixLookAtLH(&v, &eye, &at, &up), &v);
    EXPECT_TRUE(matrix_ulp(v, D3DXMATRIX(0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 2, 1), budget::kLookAt));
    // eye (1,2,3) looking down +z: rotation is the identity, row 3 = -eye.
    const D3DXVECTOR3 e2(1, 2, 3), a2(1, 2, 7);
    D3DXMatrixLookAtLH(&v, &e2, &a2, &up);
    EXPECT_TRUE(matrix_ulp(v, D3DXMATRIX(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, -2, -3, 1), budget::kLookAt));
}

TEST(MatrixLookAtLH, UpNeedNotBeUnitOrPerpendicular)
{
    const D3DXVECTOR3 eye(2, 0, 0), at(0, 0, 0), up(-5, 3, 0);  // y component positive
    D3DXMATRIX v;
    D3DXMatrixLookAtLH(&v, &eye, &at, &up);
    EXPECT_TRUE(matrix_ulp(v, D3DXMATRIX(0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 2, 1), budget::kLookAt));
}

TEST(MatrixLookAtRH, HandDerivedAxisAligned)
{
    // Same basis as LH; columns 0 and 2 negated, row 3 = (x.eye, -y.eye, z.eye).
    const D3DXVECTOR3 eye(2, 0, 0), at(0, 0, 0), up(0, 1, 0);
    D3DXMATRIX v = sentinel();
    EXPECT_EQ(D3DXMatrixLookAtRH(&v, &eye, &at, &up), &v);
    EXPECT_TRUE(matrix_ulp(v, D3DXMATRIX(0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, -2, 1), budget::kLookAt));
    D3DXVECTOR3 p;
    D3DXVec3TransformCoord(&p, &at, &v);  // at lands on -z (right-handed)
    EXPECT_TRUE(vec3_ulp(p, D3DXVECTOR3(0, 0, -2), 0));
}

TEST(MatrixLookAt, EyeEqualsAtGivesZeroBasisNotNaN)
{
    // D3DX8: normalize(0) = 0, so the rotation block is all zeros.
    const D3DXVECTOR3 eye(1, 2, 3), up(0, 1, 0);
    D3DXMATRIX lh, rh;
    D3DXMatrixLookAtLH(&lh, &eye, &eye, &up);
    D3DXMatrixLookAtRH(&rh, &eye, &eye, &up);
    const D3DXMATRIX want(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1);
    EXPECT_TRUE(matrix_ulp(lh, want, 0));
    EXPECT_TRUE(matrix_ulp(rh, want, 0));
}

TEST(MatrixLookAt, UpParallelToViewGivesZeroXY)
{
    // A horizontal mirror with world up: the view direction is parallel to up.
    // x = up x z = 0 and y = z x x = 0; only the z column survives.
    const D3DXVECTOR3 eye(0, 5, 0), at(0, -1, 0), up(0, 1, 0);
    D3DXMATRIX v;
    D3DXMatrixLookAtLH(&v, &eye, &at, &up);
    EXPECT_TRUE(matrix_ulp(v, D3DXMATRIX(0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 0, 0, 5, 1), 0));
}

TEST(MatrixLookAt, OutputMayAliasInputsMemory)
{
    // pOut's storage holds eye, at and up: everything is read before writing.
    D3DXMATRIX m = sentinel();
    D3DXVECTOR3 *eye = reinterpret_cast<D3DXVECTOR3 *>(&m._11);
    D3DXVECTOR3 *at = reinterpret_cast<D3DXVECTOR3 *>(&m._21);
    D3DXVECTOR3 *up = reinterpret_cast<D3DXVECTOR3 *>(&m._31);
    *eye = D3DXVECTOR3(2, 0, 0);
    *at = D3DXVECTOR3(0, 0, 0);
    *up = D3DXVECTOR3(0, 1, 0);
    D3DXMatrixLookAtLH(&m, eye, at, up);
    EXPECT_TRUE(matrix_ulp(m, D3DXMATRIX(0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 2, 1), budget::kLookAt));
}

TEST(MatrixPerspectiveOffCenterLH, HandDerived)
{
    // l=-1 r=3 b=-2 t=2 zn=1 zf=5: 2zn/(r-l) = 0.5, 2zn/(t-b) = 0.5, (l+r)/(l-r) = -0.5,
    // (t+b)/(b-t) = 0, zf/(zf-zn) = 1.25, zn*zf/(zn-zf) = -1.25.
    D3DXMATRIX p = sentinel();
    EXPECT_EQ(D3DXMatrixPerspectiveOffCenterLH(&p, -1, 3, -2, 2, 1, 5), &p);
    EXPECT_TRUE(matrix_ulp(p, D3DXMATRIX(0.5f, 0, 0, 0, 0, 0.5f, 0, 0, -0.5f, 0, 1.25f, 1, 0, 0, -1.25f, 0),
                           budget::kPerspectiveOffCenter));
    // Asymmetric in y too: b=0 t=4 -> m11 = 0.5, m21 = (4+0)/(0-4) = -1.
    D3DXMatrixPerspectiveOffCenterLH(&p, 1, 5, 0, 4, 2, 4);
    EXPECT_TRUE(matrix_ulp(p, D3DXMATRIX(1, 0, 0, 0, 0, 1, 0, 0, -1.5f, -1, 2, 1, 0, 0, -4, 0),
                           budget::kPerspectiveOffCenter));
}

TEST(MatrixPerspectiveOffCenterLH, NativeRoundingOfOffsets)
{
    // D3DX8: m20 is evaluated as -1 - 2l/(r-l), m21 as 1 + 2t/(b-t). For l=-30 r=-9
    // that is 0x1.db6db8p+0, while (l+r)/(l-r) rounds to 0x1.db6db6p+0: the direct
    // formula fails this bit-exact pin.
    D3DXMATRIX p;
    D3DXMatrixPerspectiveOffCenterLH(&p, -30, -9, -30, -9, 1, 2);
    EXPECT_EQ(p._31, 0x1.db6db8p+0f);
    EXPECT_EQ(p._32, 0x1.db6db8p+0f);  // 1 + 2t/(b-t), b=-30 t=-9; (t+b)/(b-t) gives 0x1.db6db6p+0
}

TEST(MatrixPerspectiveOffCenterRH, HandDerived)
{
    // RH: m20 = (l+r)/(r-l) = 0.5, m21 = (t+b)/(t-b) = 0, m22 = zf/(zn-zf) = -1.25, m23 = -1.
    D3DXMATRIX p = sentinel();
    EXPECT_EQ(D3DXMatrixPerspectiveOffCenterRH(&p, -1, 3, -2, 2, 1, 5), &p);
    EXPECT_TRUE(matrix_ulp(p, D3DXMATRIX(0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0.5f, 0, -1.25f, -1, 0, 0, -1.25f, 0),
                           budget::kPerspectiveOffCenter));
    D3DXMatrixPerspectiveOffCenterRH(&p, -30, -9, 0, 4, 1, 2);
    EXPECT_EQ(p._31, -0x1.db6db8p+0f);  // D3DX8: 1 + 2l/(r-l)
    EXPECT_EQ(p._32, 1.0f);
}

TEST(MatrixPerspectiveOffCenter, NoValidation)
{
    D3DXMATRIX p;
    // Reversed depth is legal: zn=5 zf=1 -> m22 = 1/(1-5) = -0.25, m32 = 5/(5-1) = 1.25.
    D3DXMatrixPerspectiveOffCenterLH(&p, -1, 1, -1, 1, 5, 1);
    EXPECT_TRUE(matrix_ulp(p, D3DXMATRIX(5, 0, 0, 0, 0, 5, 0, 0, 0, 0, -0.25f, 1, 0, 0, 1.25f, 0), 0));
    // zn == zf divides by zero: inf, no error.
    D3DXMatrixPerspectiveOffCenterLH(&p, -1, 1, -1, 1, 1, 1);
    EXPECT_EQ(p._33, kInf);
    EXPECT_EQ(p._43, kInf);
    // l == r: inf/NaN in column 0/row 2, still returns pOut.
    EXPECT_EQ(D3DXMatrixPerspectiveOffCenterLH(&p, 1, 1, -1, 1, 1, 2), &p);
    EXPECT_TRUE(std::isinf(p._11));
}

TEST(MatrixPerspectiveLHRH, HandDerived)
{
    D3DXMATRIX p = sentinel();
    EXPECT_EQ(D3DXMatrixPerspectiveLH(&p, 2, 4, 1, 5), &p);
    EXPECT_TRUE(matrix_ulp(p, D3DXMATRIX(1, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 1.25f, 1, 0, 0, -1.25f, 0),
                           budget::kPerspective));
    EXPECT_EQ(D3DXMatrixPerspectiveRH(&p, 2, 4, 1, 5), &p);
    EXPECT_TRUE(matrix_ulp(p, D3DXMATRIX(1, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, -1.25f, -1, 0, 0, -1.25f, 0),
                           budget::kPerspective));
}

TEST(MatrixPerspectiveFovLHRH, HandDerived)
{
    // fovy = 90 degrees: tan(45) = 1, so m11 = 1 and m00 = 1/aspect.
    D3DXMATRIX p = sentinel();
    EXPECT_EQ(D3DXMatrixPerspectiveFovLH(&p, D3DX_PI / 2, 2, 1, 5), &p);
    EXPECT_TRUE(matrix_ulp(p, D3DXMATRIX(0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1.25f, 1, 0, 0, -1.25f, 0),
                           budget::kPerspectiveFov));
    EXPECT_EQ(D3DXMatrixPerspectiveFovRH(&p, D3DX_PI / 2, 2, 1, 5), &p);
    EXPECT_TRUE(matrix_ulp(p, D3DXMATRIX(0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1.25f, -1, 0, 0, -1.25f, 0),
                           budget::kPerspectiveFov));
    // A perspective over the same frustum agrees: w = 2*zn*tan = 2*aspect... (fov 90, aspect 2, zn 1 -> w 4, h 2)
    D3DXMATRIX q;
    D3DXMatrixPerspectiveLH(&q, 4, 2, 1, 5);
    D3DXMatrixPerspectiveFovLH(&p, D3DX_PI / 2, 2, 1, 5);
    EXPECT_TRUE(matrix_ulp(p, q, budget::kPerspectiveFov));
}

TEST(MatrixOrthoLHRH, HandDerived)
{
    D3DXMATRIX o = sentinel();
    EXPECT_EQ(D3DXMatrixOrthoLH(&o, 4, 2, 1, 5), &o);
    EXPECT_TRUE(matrix_ulp(o, D3DXMATRIX(0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.25f, 0, 0, 0, -0.25f, 1), budget::kOrtho));
    EXPECT_EQ(D3DXMatrixOrthoRH(&o, 4, 2, 1, 5), &o);
    EXPECT_TRUE(
        matrix_ulp(o, D3DXMATRIX(0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, -0.25f, 0, 0, 0, -0.25f, 1), budget::kOrtho));
}

TEST(MatrixOrthoOffCenterLHRH, HandDerived)
{
    // l=-1 r=3 b=-2 t=2 zn=1 zf=5: row 3 = ((l+r)/(l-r), (t+b)/(b-t), zn/(zn-zf)) = (-0.5, 0, -0.25).
    D3DXMATRIX o = sentinel();
    EXPECT_EQ(D3DXMatrixOrthoOffCenterLH(&o, -1, 3, -2, 2, 1, 5), &o);
    EXPECT_TRUE(matrix_ulp(o, D3DXMATRIX(0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0.25f, 0, -0.5f, 0, -0.25f, 1),
                           budget::kOrthoOffCenter));
    EXPECT_EQ(D3DXMatrixOrthoOffCenterRH(&o, -1, 3, -2, 2, 1, 5), &o);
    EXPECT_TRUE(matrix_ulp(o, D3DXMATRIX(0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, -0.25f, 0, -0.5f, 0, -0.25f, 1),
                           budget::kOrthoOffCenter));
    // Maps the box corners: (l,b,zn) -> (-1,-1,0), (r,t,zf) -> (1,1,1).
    D3DXMatrixOrthoOffCenterLH(&o, -1, 3, -2, 2, 1, 5);
    D3DXVECTOR3 lo(-1, -2, 1), hi(3, 2, 5), p;
    D3DXVec3TransformCoord(&p, &lo, &o);
    EXPECT_TRUE(vec3_ulp(p, D3DXVECTOR3(-1, -1, 0), 0));
    D3DXVec3TransformCoord(&p, &hi, &o);
    EXPECT_TRUE(vec3_ulp(p, D3DXVECTOR3(1, 1, 1), 0));
}
