// D3DX8 matrix functions: hand-derived exact expectations, aliasing, degenerate cases.
#include "math_test_support.h"

using namespace d3dx_compat_test;

namespace {
const D3DXMATRIX kA(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
const D3DXMATRIX kB(1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 1, 1, 1, 1);
const D3DXMATRIX kAB(5, 8, 13, 4, 13, 20, 29, 8, 21, 32, 45, 12, 29, 44, 61, 16);
// det 16; inverse derived exactly in rational arithmetic, all entries dyadic.
const D3DXMATRIX kM(3, 3, 2, 2, 1, -1, 1, -1, -2, 3, -3, 3, 1, -1, -3, 3);
const D3DXMATRIX kMInv(0, 3, 1, 0, 0, 2.25f, 1, -0.25f, 0.25f, -61.0f / 16, -1.5f, 1.0f / 16, 0.25f, -65.0f / 16,
                       -1.5f, 5.0f / 16);
D3DXMATRIX sentinel() { return identity() * 42.0f; }
}  // namespace

TEST(MatrixIdentity, WritesIdentityAndHandlesNull)
{
    D3DXMATRIX m = sentinel();
    EXPECT_EQ(D3DXMatrixIdentity(&m), &m);
    EXPECT_TRUE(m == D3DXMATRIX(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1));
    EXPECT_EQ(D3DXMatrixIdentity(NULL), (D3DXMATRIX *)NULL);
}

TEST(MatrixIsIdentity, ExactCompareNegativeZeroCountsAndNullIsFalse)
{
    D3DXMATRIX m = identity();
    EXPECT_TRUE(D3DXMatrixIsIdentity(&m));
    m._23 = -0.0f;  // compares equal to 0
    EXPECT_TRUE(D3DXMatrixIsIdentity(&m));
    m._23 = 1e-30f;  // no tolerance
    EXPECT_FALSE(D3DXMatrixIsIdentity(&m));
    m = identity();
    m._44 = 0x1.fffffep-1f;
    EXPECT_FALSE(D3DXMatrixIsIdentity(&m));
    EXPECT_FALSE(D3DXMatrixIsIdentity(NULL));
}

TEST(MatrixMultiply, HandDerivedExactAndAliasing)
{
    D3DXMATRIX out = sentinel();
    EXPECT_EQ(D3DXMatrixMultiply(&out, &kA, &kB), &out);
    EXPECT_TRUE(matrix_ulp(out, kAB, budget::kMultiply));
    // Row-vector order: A*B != B*A. Swapping the operands' roles fails this.
    D3DXMATRIX ba;
    D3DXMatrixMultiply(&ba, &kB, &kA);
    EXPECT_FALSE(ba == kAB);
    D3DXMATRIX a = kA, b = kB;
    EXPECT_EQ(D3DXMatrixMultiply(&a, &a, &kB), &a);  // pOut == pM1
    EXPECT_TRUE(matrix_ulp(a, kAB, budget::kMultiply));
    EXPECT_EQ(D3DXMatrixMultiply(&b, &kA, &b), &b);  // pOut == pM2
    EXPECT_TRUE(matrix_ulp(b, kAB, budget::kMultiply));
    D3DXMATRIX s = kB, ss;
    D3DXMatrixMultiply(&ss, &kB, &kB);
    D3DXMatrixMultiply(&s, &s, &s);  // all three the same
    EXPECT_TRUE(s == ss);
    EXPECT_TRUE(matrix_ulp(ss, D3DXMATRIX(1, 0, 0, 0, 0, 4, 0, 0, 0, 0, 9, 0, 2, 3, 4, 1), 0));
}

TEST(MatrixMultiplyTranspose, IsTransposeOfProductAndAliases)
{
    D3DXMATRIX out, want;
    EXPECT_EQ(D3DXMatrixMultiplyTranspose(&out, &kA, &kB), &out);
    D3DXMatrixTranspose(&want, &kAB);
    EXPECT_TRUE(matrix_ulp(out, want, budget::kMultiply));
    EXPECT_EQ(out._12, 13.0f);
    D3DXMATRIX a = kA;
    D3DXMatrixMultiplyTranspose(&a, &a, &kB);
    EXPECT_TRUE(a == want);
    D3DXMATRIX b = kB;
    D3DXMatrixMultiplyTranspose(&b, &kA, &b);
    EXPECT_TRUE(b == want);
}

TEST(MatrixTranspose, SwapsAndAliases)
{
    D3DXMATRIX t;
    EXPECT_EQ(D3DXMatrixTranspose(&t, &kA), &t);
    EXPECT_TRUE(t == D3DXMATRIX(1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 4, 8, 12, 16));
    D3DXMATRIX a = kA;
    D3DXMatrixTranspose(&a, &a);  // in place must not read overwritten elements
    EXPECT_TRUE(a == t);
}

TEST(MatrixfDeterminant, HandDerived)
{
    EXPECT_EQ(D3DXMatrixfDeterminant(&kM), 16.0f);
    EXPECT_EQ(D3DXMatrixfDeterminant(&kA), 0.0f);  // rank 2
    const D3DXMATRIX d(2, 0, 0, 0, 0, 4, 0, 0, 0, 0, 8, 0, 1, 2, 3, 1);
    EXPECT_EQ(D3DXMatrixfDeterminant(&d), 64.0f);
    // An odd permutation (swap rows 0 and 1) flips the sign. Dropping a cofactor sign fails this.
    const D3DXMATRIX p(0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    EXPECT_EQ(D3DXMatrixfDeterminant(&p), -1.0f);
    EXPECT_EQ(D3DXMatrixfDeterminant(&kB), 6.0f);
}

TEST(MatrixInverse, HandDerivedExactWithDeterminant)
{
    D3DXMATRIX out = sentinel();
    float det = 0;
    EXPECT_EQ(D3DXMatrixInverse(&out, &det, &kM), &out);
    EXPECT_TRUE(matrix_ulp(out, kMInv, budget::kInverse));
    EXPECT_EQ(det, 16.0f);  // determinant exact
    EXPECT_EQ(det, D3DXMatrixfDeterminant(&kM));
}

TEST(MatrixInverse, AffineHasExactStructuralZeros)
{
    const D3DXMATRIX m(2, 0, 0, 0, 0, 4, 0, 0, 0, 0, 8, 0, 1, 2, 3, 1);
    D3DXMATRIX out;
    ASSERT_NE(D3DXMatrixInverse(&out, NULL, &m), (D3DXMATRIX *)NULL);  // pDeterminant may be NULL
    EXPECT_TRUE(matrix_ulp(out, D3DXMATRIX(0.5f, 0, 0, 0, 0, 0.25f, 0, 0, 0, 0, 0.125f, 0, -0.5f, -0.5f, -0.375f, 1),
                           budget::kInverse));
    EXPECT_EQ(out._14, 0.0f);
    EXPECT_EQ(out._24, 0.0f);
    EXPECT_EQ(out._34, 0.0f);
    EXPECT_EQ(out._44, 1.0f);
}

TEST(MatrixInverse, InPlace)
{
    D3DXMATRIX m = kM;
    float det = 0;
    EXPECT_EQ(D3DXMatrixInverse(&m, &det, &m), &m);
    EXPECT_TRUE(matrix_ulp(m, kMInv, budget::kInverse));
    EXPECT_EQ(det, 16.0f);
}

TEST(MatrixInverse, SingularReturnsNullAndWritesNothing)
{
    // D3DX8: det exactly 0 -> NULL; neither pOut nor *pDeterminant is written.
    D3DXMATRIX out = sentinel();
    float det = 7.0f;
    EXPECT_EQ(D3DXMatrixInverse(&out, &det, &kA), (D3DXMATRIX *)NULL);
    EXPECT_TRUE(out == sentinel());
    EXPECT_EQ(det, 7.0f);
    D3DXMATRIX z = D3DXMATRIX(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
    EXPECT_EQ(D3DXMatrixInverse(&out, &det, &z), (D3DXMATRIX *)NULL);
    EXPECT_TRUE(out == sentinel());
    D3DXMATRIX self = kA;  // in place, singular: untouched
    EXPECT_EQ(D3DXMatrixInverse(&self, NULL, &self), (D3DXMATRIX *)NULL);
    EXPECT_TRUE(self == kA);
}

TEST(MatrixInverse, TinyButNonZeroDeterminantIsInverted)
{
    // No epsilon: only an exact 0 counts as singular.
    D3DXMATRIX m = identity() * 1e-10f;
    m._44 = 1.0f;
    D3DXMATRIX out;
    float det = 0;
    ASSERT_NE(D3DXMatrixInverse(&out, &det, &m), (D3DXMATRIX *)NULL);
    EXPECT_GT(det, 0.0f);
    EXPECT_TRUE(float_ulp(out._11, 1e10f, 2));
}

TEST(MatrixTranslationScaling, ExactLayout)
{
    D3DXMATRIX t = sentinel(), s = sentinel();
    EXPECT_EQ(D3DXMatrixTranslation(&t, 1.5f, -2.0f, 3.0f), &t);
    EXPECT_TRUE(matrix_ulp(t, D3DXMATRIX(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1.5f, -2.0f, 3.0f, 1),
                           budget::kTranslation));
    EXPECT_EQ(D3DXMatrixScaling(&s, 2.0f, -3.0f, 0.5f), &s);
    EXPECT_TRUE(matrix_ulp(s, D3DXMATRIX(2, 0, 0, 0, 0, -3, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 1), 0));
    // Translation lives in row 3: (0,0,0) moves to (1.5,-2,3).
    D3DXVECTOR3 o(0, 0, 0), r;
    D3DXVec3TransformCoord(&r, &o, &t);
    EXPECT_TRUE(vec3_ulp(r, D3DXVECTOR3(1.5f, -2.0f, 3.0f), 0));
}

TEST(MatrixRotation, AxisRotationsLayoutAndDirection)
{
    const float a = D3DX_PI / 3.0f;
    const float c = (float)std::cos((double)a), s = (float)std::sin((double)a);
    D3DXMATRIX x = sentinel(), y = sentinel(), z = sentinel();
    EXPECT_EQ(D3DXMatrixRotationX(&x, a), &x);
    EXPECT_EQ(D3DXMatrixRotationY(&y, a), &y);
    EXPECT_EQ(D3DXMatrixRotationZ(&z, a), &z);
    // RotationX: m11 = cos, m12 = sin, m21 = -sin, m22 = cos (left-handed: y turns toward z).
    EXPECT_TRUE(matrix_ulp(x, D3DXMATRIX(1, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0, 0, 0, 1), budget::kRotationXY));
    // RotationY: m00 = cos, m02 = -sin, m20 = sin, m22 = cos. Swapping the sin signs fails this.
    EXPECT_TRUE(matrix_ulp(y, D3DXMATRIX(c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1), budget::kRotationXY));
    EXPECT_TRUE(matrix_ulp(z, D3DXMATRIX(c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1), budget::kRotationXY));
    D3DXMatrixRotationX(&x, 0.0f);
    EXPECT_TRUE(D3DXMatrixIsIdentity(&x));
}

TEST(MatrixRotationAxis, MatchesAxisRotationsAndNormalizesAxis)
{
    const float a = 0.75f;
    D3DXMATRIX r, z;
    const D3DXVECTOR3 axis(0.0f, 0.0f, 2.0f);  // not unit: normalized first
    EXPECT_EQ(D3DXMatrixRotationAxis(&r, &axis, a), &r);
    D3DXMatrixRotationZ(&z, a);
    EXPECT_TRUE(matrix_ulp(r, z, budget::kRotationAxis));
    const D3DXVECTOR3 xaxis(-3.0f, 0.0f, 0.0f);
    D3DXMatrixRotationAxis(&r, &xaxis, a);
    D3DXMATRIX x;
    D3DXMatrixRotationX(&x, -a);
    EXPECT_TRUE(matrix_ulp(r, x, budget::kRotationAxis));
    // 120 degrees about (1,1,1) cycles x -> y -> z.
    const D3DXVECTOR3 diag(1.0f, 1.0f, 1.0f), ex(1.0f, 0.0f, 0.0f);
    D3DXMatrixRotationAxis(&r, &diag, 2.0f * D3DX_PI / 3.0f);
    D3DXVECTOR3 t;
    D3DXVec3TransformNormal(&t, &ex, &r);
    EXPECT_TRUE(vec3_near(t, D3DXVECTOR3(0.0f, 1.0f, 0.0f), 1e-6f));
    EXPECT_EQ(r._14, 0.0f);
    EXPECT_EQ(r._41, 0.0f);
    EXPECT_EQ(r._44, 1.0f);
}

TEST(MatrixReflect, ArticleErratumYZPlaneFlipsX)
{
    // The article claims diagonal {1,-1,1} for the y-z plane; x = 0 flips x.
    const D3DXPLANE yz(1.0f, 0.0f, 0.0f, 0.0f);
    D3DXMATRIX r = sentinel();
    EXPECT_EQ(D3DXMatrixReflect(&r, &yz), &r);
    EXPECT_TRUE(matrix_ulp(r, D3DXMATRIX(-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1), budget::kReflect));
    EXPECT_EQ(r._11, -1.0f);
    EXPECT_EQ(r._22, 1.0f);
    EXPECT_EQ(r._33, 1.0f);
    EXPECT_EQ(r._44, 1.0f);
}

TEST(MatrixReflect, HandDerivedNormalizesWholePlane)
{
    // (0,2,0,-4) normalizes to (0,1,0,-2): the plane y = 2. Row 3 = (-2da, -2db, -2dc) = (0,4,0).
    // Normalizing only (a,b,c) and not d gives row 3 (0,8,0): fails this.
    const D3DXPLANE p(0.0f, 2.0f, 0.0f, -4.0f);
    D3DXMATRIX r;
    D3DXMatrixReflect(&r, &p);
    EXPECT_TRUE(matrix_ulp(r, D3DXMATRIX(1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 4, 0, 1), budget::kReflect));
    // 3-4-5 normal: n = (0.6, 0, 0.8), d = -2.
    const D3DXPLANE q(3.0f, 0.0f, 4.0f, -10.0f);
    D3DXMatrixReflect(&r, &q);
    EXPECT_TRUE(matrix_ulp(r, D3DXMATRIX(0.28f, 0, -0.96f, 0, 0, 1, 0, 0, -0.96f, 0, -0.28f, 0, 2.4f, 0, 3.2f, 1),
                           budget::kReflect));
}

TEST(MatrixReflect, ZeroNormalGivesIdentity)
{
    const D3DXPLANE p(0.0f, 0.0f, 0.0f, 5.0f);
    D3DXMATRIX r = sentinel();
    D3DXMatrixReflect(&r, &p);
    EXPECT_TRUE(D3DXMatrixIsIdentity(&r));
}

TEST(MatrixReflect, PlaneStoredInOutputMatrix)
{
    // pOut overlapping the plane (first row of the matrix holds it) still works.
    D3DXMATRIX m = sentinel();
    m._11 = 0.0f; m._12 = 2.0f; m._13 = 0.0f; m._14 = -4.0f;
    D3DXMatrixReflect(&m, reinterpret_cast<const D3DXPLANE *>(&m._11));
    EXPECT_TRUE(matrix_ulp(m, D3DXMATRIX(1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 4, 0, 1), budget::kReflect));
}
