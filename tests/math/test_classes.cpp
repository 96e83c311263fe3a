// The D3DX8 C++ classes: constructors, casts, operators (d3dx8math.inl).
#include "math_test_support.h"

using namespace d3dx_compat_test;

static_assert(sizeof(D3DXVECTOR2) == 8, "D3DXVECTOR2 layout");
static_assert(sizeof(D3DXVECTOR3) == 12, "D3DXVECTOR3 layout");
static_assert(sizeof(D3DXVECTOR4) == 16, "D3DXVECTOR4 layout");
static_assert(sizeof(D3DXMATRIX) == 64, "D3DXMATRIX layout");
static_assert(sizeof(D3DXPLANE) == 16, "D3DXPLANE layout");

TEST(MathClasses, Vector2ConstructorsCastsOperators)
{
    const float f[2] = {1.5f, -2.0f};
    D3DXVECTOR2 a(f), b(3.0f, 4.0f);
    EXPECT_EQ(a.x, 1.5f);
    EXPECT_EQ(a.y, -2.0f);
    const FLOAT *pc = b;
    EXPECT_EQ(pc[1], 4.0f);
    FLOAT *pm = a;
    pm[0] = 2.0f;
    EXPECT_EQ(a.x, 2.0f);
    EXPECT_TRUE(a + b == D3DXVECTOR2(5.0f, 2.0f));
    EXPECT_TRUE(a - b == D3DXVECTOR2(-1.0f, -6.0f));
    EXPECT_TRUE(b * 2.0f == D3DXVECTOR2(6.0f, 8.0f));
    EXPECT_TRUE(2.0f * b == D3DXVECTOR2(6.0f, 8.0f));
    EXPECT_TRUE(b / 2.0f == D3DXVECTOR2(1.5f, 2.0f));
    EXPECT_TRUE(-b == D3DXVECTOR2(-3.0f, -4.0f));
    EXPECT_TRUE(+b == b);
    D3DXVECTOR2 c = b;
    c += a;
    c -= D3DXVECTOR2(1.0f, 1.0f);
    c *= 2.0f;
    c /= 4.0f;
    EXPECT_TRUE(c == D3DXVECTOR2(2.0f, 0.5f));
    EXPECT_TRUE(c != b);
    EXPECT_FALSE(c != c);
}

TEST(MathClasses, Vector3ConstructorsCastsOperators)
{
    const float f[3] = {1.0f, 2.0f, 3.0f};
    D3DVECTOR dv = {4.0f, 5.0f, 6.0f};
    D3DXVECTOR3 a(f), b(dv), c(7.0f, 8.0f, 9.0f);
    EXPECT_TRUE(a == D3DXVECTOR3(1.0f, 2.0f, 3.0f));
    EXPECT_TRUE(b == D3DXVECTOR3(4.0f, 5.0f, 6.0f));
    const FLOAT *p = c;
    EXPECT_EQ(p[2], 9.0f);
    EXPECT_TRUE(a + b == D3DXVECTOR3(5.0f, 7.0f, 9.0f));
    EXPECT_TRUE(b - a == D3DXVECTOR3(3.0f, 3.0f, 3.0f));
    EXPECT_TRUE(a * 2.0f == D3DXVECTOR3(2.0f, 4.0f, 6.0f));
    EXPECT_TRUE(0.5f * a == D3DXVECTOR3(0.5f, 1.0f, 1.5f));
    EXPECT_TRUE(a / 2.0f == D3DXVECTOR3(0.5f, 1.0f, 1.5f));
    EXPECT_TRUE(-a == D3DXVECTOR3(-1.0f, -2.0f, -3.0f));
    EXPECT_TRUE(+a == a);
    D3DXVECTOR3 d = a;
    d += b;
    d -= a;
    d *= 3.0f;
    d /= 3.0f;
    EXPECT_TRUE(d == b);
    // Vector == is a float compare: -0 equals +0 (matrices differ, see below).
    EXPECT_TRUE(D3DXVECTOR3(-0.0f, 0.0f, 0.0f) == D3DXVECTOR3(0.0f, -0.0f, 0.0f));
    EXPECT_TRUE(a != b);
}

TEST(MathClasses, VectorDivideMultipliesByReciprocal)
{
    // D3DX8: v / f is v * (1/f). For 3/7 the two differ by one ulp:
    // 3 * (1/7) = 0x1.b6db7p-2, 3 / 7 = 0x1.b6db6ep-2. Dividing directly fails this.
    const float want = 0x1.b6db7p-2f;
    volatile float seven = 7.0f;
    EXPECT_EQ((D3DXVECTOR3(3.0f, 0.0f, 0.0f) / seven).x, want);
    EXPECT_EQ((D3DXVECTOR2(3.0f, 0.0f) / seven).x, want);
    EXPECT_EQ((D3DXVECTOR4(3.0f, 0.0f, 0.0f, 0.0f) / seven).x, want);
    D3DXVECTOR3 v(3.0f, 0.0f, 0.0f);
    v /= seven;
    EXPECT_EQ(v.x, want);
}

TEST(MathClasses, Vector4ConstructorsCastsOperators)
{
    const float f[4] = {1.0f, 2.0f, 3.0f, 4.0f};
    D3DXVECTOR4 a(f), b(4.0f, 3.0f, 2.0f, 1.0f);
    EXPECT_TRUE(a + b == D3DXVECTOR4(5.0f, 5.0f, 5.0f, 5.0f));
    EXPECT_TRUE(a - b == D3DXVECTOR4(-3.0f, -1.0f, 1.0f, 3.0f));
    EXPECT_TRUE(a * 2.0f == D3DXVECTOR4(2.0f, 4.0f, 6.0f, 8.0f));
    EXPECT_TRUE(2.0f * a == a * 2.0f);
    EXPECT_TRUE(a / 4.0f == D3DXVECTOR4(0.25f, 0.5f, 0.75f, 1.0f));
    EXPECT_TRUE(-a == D3DXVECTOR4(-1.0f, -2.0f, -3.0f, -4.0f));
    D3DXVECTOR4 c = a;
    c += b;
    c -= b;
    c *= 2.0f;
    c /= 2.0f;
    EXPECT_TRUE(c == a);
    EXPECT_TRUE(a != b);
    const FLOAT *p = a;
    EXPECT_EQ(p[3], 4.0f);
}

TEST(MathClasses, MatrixConstructorsAccessCasts)
{
    float f[16];
    for (int i = 0; i < 16; ++i) f[i] = (float)(i + 1);
    D3DXMATRIX a(f);
    EXPECT_EQ(a._11, 1.0f);
    EXPECT_EQ(a._14, 4.0f);
    EXPECT_EQ(a._41, 13.0f);
    EXPECT_EQ(a._44, 16.0f);
    EXPECT_EQ(a(2, 1), 10.0f);  // row 2, column 1 = _32
    EXPECT_EQ(a._32, 10.0f);
    a(2, 1) = -1.0f;
    EXPECT_EQ(a.m[2][1], -1.0f);
    const D3DXMATRIX &ca = a;
    EXPECT_EQ(ca(2, 1), -1.0f);
    D3DMATRIX dm = a;
    D3DXMATRIX b(dm);
    EXPECT_TRUE(b == a);
    D3DXMATRIX c(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
    EXPECT_TRUE(c == D3DXMATRIX(f));
    const FLOAT *p = c;
    EXPECT_EQ(p[5], 6.0f);
    FLOAT *q = c;
    q[15] = 0.0f;
    EXPECT_EQ(c._44, 0.0f);
}

TEST(MathClasses, MatrixArithmeticOperators)
{
    const D3DXMATRIX a(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
    const D3DXMATRIX b(1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 1, 1, 1, 1);
    // A*B by hand: row (a0,a1,a2,a3) -> (a0+a3, 2a1+a3, 3a2+a3, a3).
    const D3DXMATRIX ab(5, 8, 13, 4, 13, 20, 29, 8, 21, 32, 45, 12, 29, 44, 61, 16);
    EXPECT_TRUE(matrix_ulp(a * b, ab, budget::kMultiply));
    D3DXMATRIX viaFn;
    D3DXMatrixMultiply(&viaFn, &a, &b);
    EXPECT_TRUE(a * b == viaFn);  // operator* is D3DXMatrixMultiply, bit for bit
    D3DXMATRIX c = a;
    c *= b;
    EXPECT_TRUE(c == ab);
    EXPECT_TRUE(matrix_ulp(a + b, D3DXMATRIX(2, 2, 3, 4, 5, 8, 7, 8, 9, 10, 14, 12, 14, 15, 16, 17), 0));
    EXPECT_TRUE(matrix_ulp(a - a, D3DXMATRIX(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0), 0));
    EXPECT_TRUE(matrix_ulp(a * 2.0f, 2.0f * a, 0));
    EXPECT_EQ((a * 2.0f)._43, 30.0f);
    EXPECT_EQ((a / 2.0f)._43, 7.5f);
    EXPECT_EQ((-a)._12, -2.0f);
    EXPECT_TRUE(+a == a);
    D3DXMATRIX d = a;
    d += b;
    d -= b;
    EXPECT_TRUE(d == a);
    d *= 4.0f;
    d /= 4.0f;
    EXPECT_TRUE(d == a);
}

TEST(MathClasses, MatrixDivideMultipliesByReciprocal)
{
    // D3DX8: M / f and M /= f multiply by 1/f (3/7 vs 3*(1/7) differ by one ulp).
    volatile float seven = 7.0f;
    D3DXMATRIX m = identity() * 3.0f;
    EXPECT_EQ((m / seven)._11, 0x1.b6db7p-2f);
    m /= seven;
    EXPECT_EQ(m._22, 0x1.b6db7p-2f);
}

TEST(MathClasses, MatrixEqualityIsBitwise)
{
    // D3DX8: D3DXMATRIX::operator== is memcmp, so -0 != +0 and a NaN equals
    // itself -- unlike the vector and plane classes, which compare as floats.
    D3DXMATRIX a = identity(), b = identity();
    EXPECT_TRUE(a == b);
    b._12 = -0.0f;
    EXPECT_FALSE(a == b);
    EXPECT_TRUE(a != b);
    a._12 = b._12 = std::nanf("");
    EXPECT_TRUE(a == b);
    b._12 = 1.0f;
    EXPECT_FALSE(a == b);
}

TEST(MathClasses, PlaneConstructorsCastsOperators)
{
    const float f[4] = {1.0f, 2.0f, 3.0f, 4.0f};
    D3DXPLANE a(f), b(1.0f, 2.0f, 3.0f, 4.0f);
    EXPECT_TRUE(a == b);
    EXPECT_FALSE(a != b);
    EXPECT_TRUE(-a == D3DXPLANE(-1.0f, -2.0f, -3.0f, -4.0f));
    EXPECT_TRUE(+a == a);
    EXPECT_TRUE(D3DXPLANE(0.0f, 0.0f, 0.0f, -0.0f) == D3DXPLANE(0.0f, 0.0f, 0.0f, 0.0f));
    const FLOAT *p = a;
    EXPECT_EQ(p[3], 4.0f);
    FLOAT *q = a;
    q[0] = 9.0f;
    EXPECT_EQ(a.a, 9.0f);
    EXPECT_TRUE(a != b);
}

TEST(MathClasses, ConstantsAndAngleMacros)
{
    EXPECT_EQ(D3DX_PI, 3.141592654f);
    EXPECT_TRUE(float_ulp(D3DXToRadian(180.0f), D3DX_PI, 1));
    EXPECT_TRUE(float_ulp(D3DXToDegree(D3DX_PI), 180.0f, 1));
    EXPECT_TRUE(float_ulp(D3DXToRadian(90.0f), D3DX_PI / 2.0f, 1));
}
