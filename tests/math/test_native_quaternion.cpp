// The D3DX8 quaternion functions against the vectors of Wine's d3dx9 math tests
// (expected values recorded on native Windows D3DX), with the same ULP budgets.
#include "math_test_support.h"

using namespace d3dx_compat_test;

namespace {

::testing::AssertionResult quat_ulp(const D3DXQUATERNION &got, const D3DXQUATERNION &want, uint32_t ulps)
{
    return floats_ulp(&got.x, &want.x, 4, ulps, "quaternion");
}

const D3DXQUATERNION kNul(0, 0, 0, 0), kQ(1.0f, 2.0f, 4.0f, 10.0f), kR(-3.0f, 4.0f, -5.0f, 7.0f),
    kT(-1111.0f, 111.0f, -11.0f, 1.0f), kU(91.0f, -82.0f, 7.3f, -6.4f), kSmallQ(0.1f, 0.2f, 0.3f, 0.4f),
    kSmallR(0.5f, 0.6f, 0.7f, 0.8f);
const float kScale = 0.3f, kScale2 = 0.78f;

D3DXMATRIX wine_matrix(float m00, float m11, float m22)
{
    return D3DXMATRIX(m00, 5.0f, 7.0f, 8.0f, 11.0f, m11, 16.0f, 33.0f, 19.0f, -21.0f, m22, 43.0f, 2.0f, 3.0f, -4.0f,
                      48.0f);
}

}  // namespace

TEST(NativeQuaternion, InlineHelpersAndNull)
{
    D3DXQUATERNION q;
    EXPECT_EQ(D3DXQuaternionConjugate(&q, &kQ), &q);
    EXPECT_TRUE(quat_ulp(q, D3DXQUATERNION(-1.0f, -2.0f, -4.0f, 10.0f), 0));
    EXPECT_EQ(D3DXQuaternionConjugate(&q, NULL), (D3DXQUATERNION *)NULL);
    EXPECT_EQ(D3DXQuaternionConjugate(NULL, NULL), (D3DXQUATERNION *)NULL);
    EXPECT_EQ(D3DXQuaternionDot(&kQ, &kR), 55.0f);
    EXPECT_EQ(D3DXQuaternionDot(NULL, &kR), 0.0f);
    EXPECT_EQ(D3DXQuaternionLength(&kQ), 11.0f);
    EXPECT_EQ(D3DXQuaternionLength(NULL), 0.0f);
    EXPECT_EQ(D3DXQuaternionLengthSq(&kQ), 121.0f);
    EXPECT_EQ(D3DXQuaternionLengthSq(NULL), 0.0f);
    EXPECT_EQ(D3DXQuaternionIdentity(&q), &q);
    EXPECT_TRUE(quat_ulp(q, D3DXQUATERNION(0, 0, 0, 1), 0));
    EXPECT_EQ(D3DXQuaternionIdentity(NULL), (D3DXQUATERNION *)NULL);
    EXPECT_TRUE(D3DXQuaternionIsIdentity(&q));
    EXPECT_FALSE(D3DXQuaternionIsIdentity(&kQ));
    q.w = 0x1.fffffep-1f;  // no tolerance
    EXPECT_FALSE(D3DXQuaternionIsIdentity(&q));
    EXPECT_FALSE(D3DXQuaternionIsIdentity(NULL));
}

TEST(NativeQuaternion, BaryCentric)
{
    D3DXQUATERNION got;
    EXPECT_EQ(D3DXQuaternionBaryCentric(&got, &kQ, &kR, &kT, kScale, kScale2), &got);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(-867.444458f, 87.851111f, -9.937778f, 3.235555f), 1));
}

TEST(NativeQuaternion, ExpLnAndNormCases)
{
    D3DXQUATERNION got;
    EXPECT_EQ(D3DXQuaternionExp(&got, &kQ), &got);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(-0.216382f, -0.432764f, -0.8655270f, -0.129449f), 16));
    D3DXQuaternionExp(&got, &kNul);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(0, 0, 0, 1), 0));  // no 0/0
    const D3DXQUATERNION nq1(0.2f, 0.1f, 0.3f, 0.9f);
    D3DXQuaternionExp(&got, &nq1);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(0.195366f, 0.097683f, 0.293049f, 0.930813f), 8));

    EXPECT_EQ(D3DXQuaternionLn(&got, &kQ), &got);  // w >= 1: the vector part unscaled
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(1.0f, 2.0f, 4.0f, 0.0f), 0));
    D3DXQuaternionLn(&got, &kR);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(-3.0f, 4.0f, -5.0f, 0.0f), 0));
    D3DXQUATERNION nq(1.0f / 11.0f, 2.0f / 11.0f, 4.0f / 11.0f, 10.0f / 11.0f);
    D3DXQuaternionLn(&got, &nq);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(0.093768f, 0.187536f, 0.375073f, 0.0f), 32));
    nq = D3DXQUATERNION(0, 0, 0, 1);
    D3DXQuaternionLn(&got, &nq);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(0, 0, 0, 0), 0));
    nq = D3DXQUATERNION(5.4f, 1.2f, -0.3f, -0.3f);
    D3DXQuaternionLn(&got, &nq);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(10.616652f, 2.359256f, -0.589814f, 0.0f), 1));
    D3DXQuaternionLn(&got, &nq1);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(0.206945f, 0.103473f, 0.310418f, 0.0f), 64));
    const D3DXQUATERNION w_minus_one(0.2f, 0.1f, 0.3f, -1.0f);  // mutation caught: dividing by sqrt(1-w^2) = 0
    D3DXQuaternionLn(&got, &w_minus_one);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(0.2f, 0.1f, 0.3f, 0.0f), 0));
}

TEST(NativeQuaternion, InverseMultiplyNormalize)
{
    D3DXQUATERNION got;
    EXPECT_EQ(D3DXQuaternionInverse(&got, &kQ), &got);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(-1.0f / 121.0f, -2.0f / 121.0f, -4.0f / 121.0f, 10.0f / 121.0f), 0));
    D3DXQuaternionInverse(&got, &got);
    EXPECT_TRUE(quat_ulp(got, kQ, 1));
    // Mutation caught: the Hamilton product in the other order (q r instead of r q) changes x, y and z.
    EXPECT_EQ(D3DXQuaternionMultiply(&got, &kQ, &kR), &got);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(3.0f, 61.0f, -32.0f, 85.0f), 0));
    D3DXQUATERNION a = kQ;
    D3DXQuaternionMultiply(&a, &a, &kR);  // aliasing
    EXPECT_TRUE(a == got);
    EXPECT_EQ(D3DXQuaternionNormalize(&got, &kQ), &got);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(1.0f / 11.0f, 2.0f / 11.0f, 4.0f / 11.0f, 10.0f / 11.0f), 1));
}

TEST(NativeQuaternion, RotationAxisAndYawPitchRoll)
{
    const float angle = D3DX_PI / 3.0f;
    D3DXQUATERNION got;
    D3DXVECTOR3 axis(2.0f, 7.0f, 13.0f);
    EXPECT_EQ(D3DXQuaternionRotationAxis(&got, &axis, angle), &got);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(0.067116f, 0.234905f, 0.436251f, 0.866025f), 64));
    axis = D3DXVECTOR3(0, 0, 0);
    D3DXQuaternionRotationAxis(&got, &axis, angle);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(0, 0, 0, 0.866025f), 8));
    EXPECT_EQ(D3DXQuaternionRotationYawPitchRoll(&got, D3DX_PI / 4.0f, D3DX_PI / 11.0f, D3DX_PI / 3.0f), &got);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(0.303261f, 0.262299f, 0.410073f, 0.819190f), 16));
    // The same rotation as the matrix function (mutation caught: a yaw/roll swap).
    D3DXMATRIX fromq, direct;
    D3DXMatrixRotationQuaternion(&fromq, &got);
    D3DXMatrixRotationYawPitchRoll(&direct, D3DX_PI / 4.0f, D3DX_PI / 11.0f, D3DX_PI / 3.0f);
    EXPECT_TRUE(matrix_near(fromq, direct, 1e-6f));
}

TEST(NativeQuaternion, RotationMatrixAllBranches)
{
    struct C {
        float m00, m11, m22;
        D3DXQUATERNION want;
        uint32_t ulps;
    };
    const C cases[] = {
        {10.0f, 20.0f, 30.0f, D3DXQUATERNION(2.368682f, 0.768221f, -0.384111f, 3.905125f), 16},   // trace > 0
        {-10.0f, -60.0f, 40.0f, D3DXQUATERNION(1.233905f, -0.237290f, 5.267827f, -0.284747f), 64},  // max (2,2)
        {-10.0f, 60.0f, -80.0f, D3DXQUATERNION(0.651031f, 6.144103f, -0.203447f, 0.488273f), 8},    // max (1,1)
        {-10.0f, 10.0f, -0.9f, D3DXQUATERNION(1.709495f, 2.339872f, -0.534217f, 1.282122f), 8},
        {-10.0f, 10.0f, -0.51f, D3DXQUATERNION(1.724923f, 2.318944f, -0.539039f, 1.293692f), 8},
        {-10.0f, 10.0f, -0.49f, D3DXQUATERNION(1.725726f, 2.317865f, -0.539289f, 1.294294f), 8},
        {-10.0f, 10.0f, -0.01f, D3DXQUATERNION(1.745328f, 2.291833f, -0.545415f, 1.308996f), 4},
        {-10.0f, 10.0f, 0.0f, D3DXQUATERNION(1.745743f, 2.291288f, -0.545545f, 1.309307f), 8},  // trace 0: not > 0
        {-10.0f, 10.0f, 0.01f, D3DXQUATERNION(18.408188f, 5.970223f, -2.985111f, 0.502494f), 4},
        {-10.0f, 10.0f, 0.5f, D3DXQUATERNION(15.105186f, 4.898980f, -2.449490f, 0.612372f), 8},
        {-10.0f, 10.0f, 0.70f, D3DXQUATERNION(14.188852f, 4.601790f, -2.300895f, 0.651920f), 4},
        {-10.0f, 10.0f, 0.99f, D3DXQUATERNION(13.114303f, 4.253287f, -2.126644f, 0.705337f), 4},
        {-10.0f, 10.0f, 2.0f, D3DXQUATERNION(10.680980f, 3.464102f, -1.732051f, 0.866025f), 8},
    };
    // Mutation caught: testing trace >= 0 instead of > 0 sends the m22 = 0 case down the w branch.
    for (const C &c : cases) {
        SCOPED_TRACE("m22 = " + std::to_string(c.m22));
        const D3DXMATRIX m = wine_matrix(c.m00, c.m11, c.m22);
        D3DXQUATERNION got;
        EXPECT_EQ(D3DXQuaternionRotationMatrix(&got, &m), &got);
        EXPECT_TRUE(quat_ulp(got, c.want, c.ulps));
    }
}

TEST(NativeQuaternion, Slerp)
{
    D3DXQUATERNION got;
    EXPECT_EQ(D3DXQuaternionSlerp(&got, &kQ, &kR, kScale), &got);  // nearly parallel after scaling: linear
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(-0.2f, 2.6f, 1.3f, 9.1f), 4));
    D3DXQuaternionSlerp(&got, &kQ, &kT, kScale);  // negative dot: the shorter arc
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(334.0f, -31.9f, 6.1f, 6.7f), 2));
    D3DXQuaternionSlerp(&got, &kSmallQ, &kSmallR, kScale);  // the spherical branch
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(0.239485f, 0.346580f, 0.453676f, 0.560772f), 32));
    // Unit inputs: the result is unit and at t the angle is t times the full angle.
    D3DXQUATERNION a, b;
    const D3DXVECTOR3 axis(0, 1, 0);
    D3DXQuaternionRotationAxis(&a, &axis, 0.2f);
    D3DXQuaternionRotationAxis(&b, &axis, 1.4f);
    D3DXQuaternionSlerp(&got, &a, &b, 0.25f);
    EXPECT_NEAR(2.0f * std::acos(got.w), 0.5f, 2e-6f);
}

TEST(NativeQuaternion, Squad)
{
    D3DXQUATERNION got;
    EXPECT_EQ(D3DXQuaternionSquad(&got, &kQ, &kR, &kT, &kU, kScale), &got);
    EXPECT_TRUE(quat_ulp(got, D3DXQUATERNION(-156.296f, 30.242f, -2.5022f, 7.3576f), 2));
}

TEST(NativeQuaternion, SquadSetupWineVectorsAndAliasing)
{
    D3DXQUATERNION r(1.0f, 2.0f, 4.0f, 10.0f), s(-3.0f, 4.0f, -5.0f, 7.0f), t(-1111.0f, 111.0f, -11.0f, 1.0f),
        u(91.0f, -82.0f, 7.3f, -6.4f);
    D3DXQUATERNION a, b, c;
    D3DXQuaternionSquadSetup(&a, &b, &c, &r, &s, &t, &u);
    EXPECT_TRUE(quat_ulp(a, D3DXQUATERNION(7.121285f, 2.159964f, -3.855094f, 5.362844f), 16));
    EXPECT_TRUE(quat_ulp(b, D3DXQUATERNION(-1113.492920f, 82.679260f, -6.696645f, -4.090050f), 4));
    EXPECT_TRUE(quat_ulp(c, D3DXQUATERNION(-1111.0f, 111.0f, -11.0f, 1.0f), 0));
    // A output aliasing Q1, C output aliasing Q3: B unchanged.
    a = s;
    D3DXQuaternionSquadSetup(&a, &b, &c, &r, &a, &t, &u);
    EXPECT_TRUE(quat_ulp(b, D3DXQUATERNION(-1113.492920f, 82.679260f, -6.696645f, -4.090050f), 4));
    c = u;
    D3DXQuaternionSquadSetup(&a, &b, &c, &r, &s, &t, &c);
    EXPECT_TRUE(quat_ulp(b, D3DXQUATERNION(-1113.492920f, 82.679260f, -6.696645f, -4.090050f), 4));

    r = D3DXQUATERNION(0.2f, 0.3f, 1.3f, -0.6f);
    s = D3DXQUATERNION(-3.0f, -2.0f, 4.0f, 0.2f);
    t = D3DXQUATERNION(0.4f, 8.3f, -3.1f, -2.7f);
    u = D3DXQUATERNION(1.1f, -0.7f, 9.2f, 0.0f);
    D3DXQuaternionSquadSetup(&a, &b, &c, &r, &s, &u, &t);
    EXPECT_TRUE(quat_ulp(a, D3DXQUATERNION(-4.139569f, -2.469115f, 2.364477f, 0.465494f), 16));
    EXPECT_TRUE(quat_ulp(b, D3DXQUATERNION(2.342533f, 2.365127f, 8.628538f, -0.898356f), 16));
    EXPECT_TRUE(quat_ulp(c, D3DXQUATERNION(1.1f, -0.7f, 9.2f, 0.0f), 0));
    // Mutation caught: not flipping Q2 onto Q1's hemisphere (c would be t, not -t).
    D3DXQuaternionSquadSetup(&a, &b, &c, &r, &s, &t, &u);
    EXPECT_TRUE(quat_ulp(a, D3DXQUATERNION(-3.754567f, -0.586085f, 3.815818f, -0.198150f), 32));
    EXPECT_TRUE(quat_ulp(b, D3DXQUATERNION(0.140773f, -8.737090f, -0.516593f, 3.053942f), 16));
    EXPECT_TRUE(quat_ulp(c, D3DXQUATERNION(-0.4f, -8.3f, 3.1f, 2.7f), 0));

    r = D3DXQUATERNION(-1, 0, 0, 0);
    s = D3DXQUATERNION(1, 0, 0, 0);
    t = D3DXQUATERNION(1, 0, 0, 0);
    u = D3DXQUATERNION(-1, 0, 0, 0);
    D3DXQuaternionSquadSetup(&a, &b, &c, &r, &s, &t, &u);
    EXPECT_TRUE(quat_ulp(a, D3DXQUATERNION(1, 0, 0, 0), 0));
    EXPECT_TRUE(quat_ulp(b, D3DXQUATERNION(1, 0, 0, 0), 0));
    EXPECT_TRUE(quat_ulp(c, D3DXQUATERNION(1, 0, 0, 0), 0));
}

TEST(NativeQuaternion, ToAxisAngle)
{
    const D3DXQUATERNION nq(1.0f / 22.0f, 2.0f / 22.0f, 4.0f / 22.0f, 10.0f / 22.0f);
    D3DXVECTOR3 axis;
    float angle;
    D3DXQuaternionToAxisAngle(&nq, &axis, &angle);
    EXPECT_TRUE(vec3_ulp(axis, D3DXVECTOR3(1.0f / 22.0f, 2.0f / 22.0f, 4.0f / 22.0f), 0));  // not normalized
    EXPECT_TRUE(float_ulp(angle, 2.197869f, 1));
    D3DXQuaternionToAxisAngle(&kQ, &axis, &angle);  // |w| > 1: axis still copied
    EXPECT_TRUE(vec3_ulp(axis, D3DXVECTOR3(1.0f, 2.0f, 4.0f), 0));
    D3DXQuaternionToAxisAngle(&kNul, &axis, &angle);
    EXPECT_TRUE(vec3_ulp(axis, D3DXVECTOR3(0, 0, 0), 0));
    EXPECT_TRUE(float_ulp(angle, 3.14159274e+00f, 0));
    axis = D3DXVECTOR3(5, 5, 5);
    angle = 5.0f;
    D3DXQuaternionToAxisAngle(&kNul, &axis, NULL);  // either output may be NULL
    EXPECT_TRUE(vec3_ulp(axis, D3DXVECTOR3(0, 0, 0), 0));
    D3DXQuaternionToAxisAngle(&kNul, NULL, &angle);
    EXPECT_TRUE(float_ulp(angle, 3.14159274e+00f, 0));
}

TEST(NativeQuaternion, ClassOperators)
{
    const float f[4] = {1, 2, 3, 4};
    D3DXQUATERNION a(f), b(0.5f, -1.0f, 2.0f, 1.0f);
    EXPECT_TRUE(a == D3DXQUATERNION(1, 2, 3, 4));
    const FLOAT *p = b;
    EXPECT_EQ(p[3], 1.0f);
    EXPECT_TRUE(a + b == D3DXQUATERNION(1.5f, 1.0f, 5.0f, 5.0f));
    EXPECT_TRUE(a - b == D3DXQUATERNION(0.5f, 3.0f, 1.0f, 3.0f));
    EXPECT_TRUE(a * 2.0f == D3DXQUATERNION(2, 4, 6, 8));
    EXPECT_TRUE(2.0f * a == D3DXQUATERNION(2, 4, 6, 8));
    EXPECT_TRUE(a / 2.0f == D3DXQUATERNION(0.5f, 1.0f, 1.5f, 2.0f));
    EXPECT_TRUE(-a == D3DXQUATERNION(-1, -2, -3, -4));
    EXPECT_TRUE(+a == a);
    // operator* is D3DXQuaternionMultiply(this, rhs).
    D3DXQUATERNION m;
    D3DXQuaternionMultiply(&m, &a, &b);
    EXPECT_TRUE(a * b == m);
    D3DXQUATERNION c = a;
    c *= b;
    EXPECT_TRUE(c == m);
    EXPECT_FALSE(b * a == m);  // not commutative
    c = a;
    c += b;
    c -= b;
    c *= 4.0f;
    c /= 4.0f;
    EXPECT_TRUE(c == a);
    EXPECT_TRUE(c != b);
}
