// Numerical behaviour at the extremes of float range. None of this is special-
// cased by native D3DX: these are consequences of its float32 formulas, pinned
// so a port knows where the math stops being trustworthy (and so a "fix" that
// would diverge from native numbers is noticed).
#include "math_test_support.h"

using namespace d3dx_compat_test;

TEST(Extremes, NormalizeUnderflowAndOverflowGiveZero)
{
    // x*x underflows to 0 below ~1e-23 and overflows to inf above ~1.8e19:
    // either way the result is the zero vector (x/0 is never evaluated; x/inf = 0).
    D3DXVECTOR3 o(9, 9, 9);
    const D3DXVECTOR3 tiny(1e-30f, 0, 0), huge(1e20f, 0, 0);
    D3DXVec3Normalize(&o, &tiny);
    EXPECT_TRUE(o == D3DXVECTOR3(0, 0, 0));
    D3DXVec3Normalize(&o, &huge);
    EXPECT_TRUE(o == D3DXVECTOR3(0, 0, 0));
    // Just inside the range it still works (3-4-5 at 1e18).
    const D3DXVECTOR3 big(3e18f, 4e18f, 0);
    D3DXVec3Normalize(&o, &big);
    EXPECT_TRUE(vec3_ulp(o, D3DXVECTOR3(0.6f, 0.8f, 0), budget::kVec3Normalize));
}

TEST(Extremes, NormalizeOfDenormalSquaredLengthIsNotUnit)
{
    // 1e-22 squared is a denormal with few significant bits: the length is off by
    // about 1%, so the "unit" vector has length ~1.01. Scaling the input first
    // would fix it -- and would diverge from native numbers.
    const D3DXVECTOR3 v(1e-22f, 0, 0);
    D3DXVECTOR3 o;
    D3DXVec3Normalize(&o, &v);
    EXPECT_GT(o.x, 1.005f);
    EXPECT_LT(o.x, 1.02f);
    const D3DXVECTOR3 ok(1e-18f, 0, 0);  // squared length 1e-36 is still normal
    D3DXVec3Normalize(&o, &ok);
    EXPECT_TRUE(float_ulp(o.x, 1.0f, budget::kVec3Normalize));
}

TEST(Extremes, ReflectWithUnderOrOverflowingNormalIsIdentity)
{
    // The plane normalization sees |n| = 0 (underflow) or inf (overflow): the
    // normalized plane is zero and the reflection degenerates to the identity.
    D3DXMATRIX r;
    const D3DXPLANE tiny(1e-23f, 0, 0, 0), huge(0, 1e20f, 0, 5);
    D3DXMatrixReflect(&r, &tiny);
    EXPECT_TRUE(D3DXMatrixIsIdentity(&r));
    D3DXMatrixReflect(&r, &huge);
    EXPECT_TRUE(D3DXMatrixIsIdentity(&r));
    // A plane given with a merely large scale is fine: (0, 1e15, 0, -2e15) is y = 2.
    const D3DXPLANE scaled(0, 1e15f, 0, -2e15f);
    D3DXMatrixReflect(&r, &scaled);
    EXPECT_TRUE(matrix_ulp(r, D3DXMATRIX(1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 4, 0, 1), budget::kReflect));
}

TEST(Extremes, InverseDeterminantOverflowAndUnderflow)
{
    D3DXMATRIX s, inv = identity() * 42.0f;
    float det = 7.0f;
    // uniform scale 1e-12: det 1e-36 (normal) -> correct inverse.
    D3DXMatrixScaling(&s, 1e-12f, 1e-12f, 1e-12f);
    ASSERT_NE(D3DXMatrixInverse(&inv, &det, &s), (D3DXMATRIX *)NULL);
    EXPECT_TRUE(float_ulp(inv._11, 1e12f, 2));
    // 1e-13: det 1e-39 is denormal but not 0, so it is inverted -- and 1/det
    // overflows to inf: the "inverse" holds inf and NaN. Native does the same.
    D3DXMatrixScaling(&s, 1e-13f, 1e-13f, 1e-13f);
    ASSERT_NE(D3DXMatrixInverse(&inv, &det, &s), (D3DXMATRIX *)NULL);
    EXPECT_GT(det, 0.0f);
    EXPECT_TRUE(std::isinf(inv._11));
    EXPECT_TRUE(std::isnan(inv._12));  // 0 * inf
    // 1e-16: det underflows to exactly 0 -> NULL, nothing written.
    D3DXMatrixScaling(&s, 1e-16f, 1e-16f, 1e-16f);
    const float before = det;
    EXPECT_EQ(D3DXMatrixInverse(&inv, &det, &s), (D3DXMATRIX *)NULL);
    EXPECT_EQ(det, before);
    // 1e13: det overflows to inf, 1/det = 0: a zero "inverse", returned as success.
    D3DXMatrixScaling(&s, 1e13f, 1e13f, 1e13f);
    ASSERT_NE(D3DXMatrixInverse(&inv, &det, &s), (D3DXMATRIX *)NULL);
    EXPECT_TRUE(std::isinf(det));
    EXPECT_EQ(inv._11, 0.0f);
}

TEST(Extremes, PerspectiveDepthCollapsesForHugeFarOverNear)
{
    // far/near = 1e9: depth 1.0f is reached long before the far plane, so all of
    // z in [1e5, 1e6] lands on the same depth value. This is the "how deep should
    // the reflection go" trade of the article's step 9: keep far/near small.
    D3DXMATRIX p;
    D3DXMatrixPerspectiveOffCenterLH(&p, -1e-3f, 1e-3f, -1e-3f, 1e-3f, 1e-3f, 1e6f);
    const D3DXVECTOR3 a(0, 0, 1e5f), b(0, 0, 1e6f), n(0, 0, 1e-3f);
    D3DXVECTOR3 pa, pb, pn;
    D3DXVec3TransformCoord(&pa, &a, &p);
    D3DXVec3TransformCoord(&pb, &b, &p);
    D3DXVec3TransformCoord(&pn, &n, &p);
    EXPECT_EQ(pa.z, pb.z);
    EXPECT_EQ(pb.z, 1.0f);
    EXPECT_LT(std::fabs(pn.z), 1e-6f);  // the near plane still maps to ~0
}

TEST(Extremes, LookAtFarFromOriginLosesSmallOffsets)
{
    // at - eye is a float subtraction: at x = 1e7 the float spacing is 1, so a
    // 0.3 sideways offset of the target vanishes and the view looks straight down +z.
    const D3DXVECTOR3 eye(1e7f, 0, 0), at(1e7f + 0.3f, 0, 1), up(0, 1, 0);
    D3DXMATRIX v;
    D3DXMatrixLookAtLH(&v, &eye, &at, &up);
    EXPECT_EQ(v._13, 0.0f);
    EXPECT_EQ(v._33, 1.0f);
    // The translation row still takes the eye to the origin exactly here.
    D3DXVECTOR3 o;
    D3DXVec3TransformCoord(&o, &eye, &v);
    EXPECT_TRUE(vec3_near(o, D3DXVECTOR3(0, 0, 0), 1.0f));
}
