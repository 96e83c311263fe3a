// D3DX8 vector functions: inline helpers (NULL -> 0/NULL), normalize, transforms,
// project/unproject.
#include "math_test_support.h"

using namespace d3dx_compat_test;

namespace {
const D3DXVECTOR3 kV1(1, 2, 3), kV2(4, -5, 6);
}

TEST(Vec3Inline, LengthDotCrossHandDerived)
{
    const D3DXVECTOR3 v(2, 3, 6);
    EXPECT_TRUE(float_ulp(D3DXVec3Length(&v), 7.0f, budget::kVec3Length));
    EXPECT_EQ(D3DXVec3LengthSq(&v), 49.0f);
    EXPECT_TRUE(float_ulp(D3DXVec3Dot(&kV1, &kV2), 12.0f, budget::kVec3Dot));  // 4 - 10 + 18
    D3DXVECTOR3 c;
    EXPECT_EQ(D3DXVec3Cross(&c, &kV1, &kV2), &c);
    // (2*6 - 3*-5, 3*4 - 1*6, 1*-5 - 2*4) = (27, 6, -13)
    EXPECT_TRUE(vec3_ulp(c, D3DXVECTOR3(27, 6, -13), budget::kVec3Cross));
    const D3DXVECTOR3 ex(1, 0, 0), ey(0, 1, 0);
    D3DXVec3Cross(&c, &ex, &ey);  // x cross y = z (component formula, independent of handedness)
    EXPECT_TRUE(c == D3DXVECTOR3(0, 0, 1));
}

TEST(Vec3Inline, NullArguments)
{
    D3DXVECTOR3 o;
    EXPECT_EQ(D3DXVec3Length(NULL), 0.0f);
    EXPECT_EQ(D3DXVec3LengthSq(NULL), 0.0f);
    EXPECT_EQ(D3DXVec3Dot(NULL, &kV1), 0.0f);
    EXPECT_EQ(D3DXVec3Dot(&kV1, NULL), 0.0f);
    EXPECT_EQ(D3DXVec3Cross(NULL, &kV1, &kV2), (D3DXVECTOR3 *)NULL);
    EXPECT_EQ(D3DXVec3Cross(&o, NULL, &kV2), (D3DXVECTOR3 *)NULL);
    EXPECT_EQ(D3DXVec3Cross(&o, &kV1, NULL), (D3DXVECTOR3 *)NULL);
    EXPECT_EQ(D3DXVec3Add(NULL, &kV1, &kV2), (D3DXVECTOR3 *)NULL);
    EXPECT_EQ(D3DXVec3Add(&o, NULL, &kV2), (D3DXVECTOR3 *)NULL);
    EXPECT_EQ(D3DXVec3Subtract(&o, &kV1, NULL), (D3DXVECTOR3 *)NULL);
    EXPECT_EQ(D3DXVec3Minimize(&o, NULL, &kV2), (D3DXVECTOR3 *)NULL);
    EXPECT_EQ(D3DXVec3Maximize(NULL, &kV1, &kV2), (D3DXVECTOR3 *)NULL);
    EXPECT_EQ(D3DXVec3Scale(&o, NULL, 2.0f), (D3DXVECTOR3 *)NULL);
    EXPECT_EQ(D3DXVec3Scale(NULL, &kV1, 2.0f), (D3DXVECTOR3 *)NULL);
    EXPECT_EQ(D3DXVec3Lerp(&o, &kV1, NULL, 0.5f), (D3DXVECTOR3 *)NULL);
}

TEST(Vec3Inline, ComponentwiseHelpersAndAliasing)
{
    D3DXVECTOR3 o;
    EXPECT_EQ(D3DXVec3Add(&o, &kV1, &kV2), &o);
    EXPECT_TRUE(o == D3DXVECTOR3(5, -3, 9));
    EXPECT_EQ(D3DXVec3Subtract(&o, &kV1, &kV2), &o);
    EXPECT_TRUE(o == D3DXVECTOR3(-3, 7, -3));
    EXPECT_EQ(D3DXVec3Minimize(&o, &kV1, &kV2), &o);
    EXPECT_TRUE(o == D3DXVECTOR3(1, -5, 3));
    EXPECT_EQ(D3DXVec3Maximize(&o, &kV1, &kV2), &o);
    EXPECT_TRUE(o == D3DXVECTOR3(4, 2, 6));
    EXPECT_EQ(D3DXVec3Scale(&o, &kV1, -2.0f), &o);
    EXPECT_TRUE(o == D3DXVECTOR3(-2, -4, -6));
    EXPECT_EQ(D3DXVec3Lerp(&o, &kV1, &kV2, 0.25f), &o);  // v1 + s(v2 - v1)
    EXPECT_TRUE(o == D3DXVECTOR3(1.75f, 0.25f, 3.75f));

    D3DXVECTOR3 a = kV1, b = kV2;
    D3DXVec3Cross(&a, &a, &b);  // cross computes into a local first
    EXPECT_TRUE(a == D3DXVECTOR3(27, 6, -13));
    a = kV1;
    D3DXVec3Cross(&b, &a, &b);
    EXPECT_TRUE(b == D3DXVECTOR3(27, 6, -13));
    a = kV1;
    D3DXVec3Add(&a, &a, &a);
    EXPECT_TRUE(a == D3DXVECTOR3(2, 4, 6));
    a = kV1;
    D3DXVec3Subtract(&a, &kV2, &a);
    EXPECT_TRUE(a == D3DXVECTOR3(3, -7, 3));
    a = kV1;
    D3DXVec3Lerp(&a, &a, &kV2, 0.25f);
    EXPECT_TRUE(a == D3DXVECTOR3(1.75f, 0.25f, 3.75f));
    b = kV2;
    D3DXVec3Lerp(&b, &kV1, &b, 0.25f);
    EXPECT_TRUE(b == D3DXVECTOR3(1.75f, 0.25f, 3.75f));
    a = kV1;
    D3DXVec3Minimize(&a, &a, &kV2);
    EXPECT_TRUE(a == D3DXVECTOR3(1, -5, 3));
    a = kV1;
    D3DXVec3Scale(&a, &a, 2.0f);
    EXPECT_TRUE(a == D3DXVECTOR3(2, 4, 6));
}

TEST(Vec3Normalize, HandDerivedZeroAndAliasing)
{
    const D3DXVECTOR3 v(3, 0, -4);
    D3DXVECTOR3 o;
    EXPECT_EQ(D3DXVec3Normalize(&o, &v), &o);
    EXPECT_TRUE(vec3_ulp(o, D3DXVECTOR3(0.6f, 0, -0.8f), budget::kVec3Normalize));
    D3DXVECTOR3 a = v;
    D3DXVec3Normalize(&a, &a);
    EXPECT_TRUE(a == o);
    // D3DX8: the zero vector normalizes to zero, not NaN.
    const D3DXVECTOR3 z(0, 0, 0);
    o = D3DXVECTOR3(9, 9, 9);
    D3DXVec3Normalize(&o, &z);
    EXPECT_TRUE(o == D3DXVECTOR3(0, 0, 0));
    EXPECT_FALSE(std::isnan(o.x));
}

namespace {
// Row-vector transform with a non-trivial w column: w = z + 0.
const D3DXMATRIX kT(2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 1, 1, 1, 1, 0);
}

TEST(Vec3Transform, HandDerivedAndAliasing)
{
    const D3DXVECTOR3 v(1, 2, 4);
    D3DXVECTOR4 o;
    EXPECT_EQ(D3DXVec3Transform(&o, &v, &kT), &o);
    EXPECT_TRUE(vec4_ulp(o, D3DXVECTOR4(3, 5, 9, 4), budget::kVec3Transform));  // (x,y,z,1) * M
    // pOut overlapping pV's storage (a D3DXVECTOR4 whose xyz is the input).
    D3DXVECTOR4 s(1, 2, 4, 99);
    D3DXVec3Transform(&s, reinterpret_cast<const D3DXVECTOR3 *>(&s), &kT);
    EXPECT_TRUE(s == D3DXVECTOR4(3, 5, 9, 4));
}

TEST(Vec3TransformCoord, DividesByWAndAliases)
{
    const D3DXVECTOR3 v(1, 2, 4);
    D3DXVECTOR3 o;
    EXPECT_EQ(D3DXVec3TransformCoord(&o, &v, &kT), &o);
    EXPECT_TRUE(vec3_ulp(o, D3DXVECTOR3(0.75f, 1.25f, 2.25f), budget::kVec3TransformCoord));  // (3,5,9)/4
    D3DXVECTOR3 a = v;
    D3DXVec3TransformCoord(&a, &a, &kT);
    EXPECT_TRUE(a == o);
}

TEST(Vec3TransformCoord, ZeroWGivesInfAndNaN)
{
    // D3DX8: no guard: w = 0 -> x/0 = inf, 0/0 = NaN.
    const D3DXMATRIX m(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0);  // w = z
    const D3DXVECTOR3 v(1, -2, 0);
    D3DXVECTOR3 o;
    EXPECT_EQ(D3DXVec3TransformCoord(&o, &v, &m), &o);
    EXPECT_EQ(o.x, INFINITY);
    EXPECT_EQ(o.y, -INFINITY);
    EXPECT_TRUE(std::isnan(o.z));
}

TEST(Vec3TransformNormal, IgnoresTranslationAndAliases)
{
    const D3DXVECTOR3 v(1, 2, 4);
    D3DXVECTOR3 o;
    EXPECT_EQ(D3DXVec3TransformNormal(&o, &v, &kT), &o);
    EXPECT_TRUE(vec3_ulp(o, D3DXVECTOR3(2, 4, 8), budget::kVec3TransformNormal));
    D3DXVECTOR3 a = v;
    D3DXVec3TransformNormal(&a, &a, &kT);
    EXPECT_TRUE(a == o);
}

TEST(Vec4Transform, HandDerivedAndAliasing)
{
    const D3DXVECTOR4 v(1, 2, 4, 2);
    D3DXVECTOR4 o;
    EXPECT_EQ(D3DXVec4Transform(&o, &v, &kT), &o);
    EXPECT_TRUE(vec4_ulp(o, D3DXVECTOR4(4, 6, 10, 4), 0));  // row 3 scaled by w = 2
    D3DXVECTOR4 a = v;
    D3DXVec4Transform(&a, &a, &kT);
    EXPECT_TRUE(a == o);
}

namespace {
D3DVIEWPORT8 viewport()
{
    D3DVIEWPORT8 vp;
    vp.X = 10;
    vp.Y = 20;
    vp.Width = 200;
    vp.Height = 100;
    vp.MinZ = 0.0f;
    vp.MaxZ = 1.0f;
    return vp;
}
}  // namespace

TEST(Vec3Project, ViewportMappingHandDerived)
{
    // NULL matrices are skipped: p = v. x = X + (1+p.x)W/2, y = Y + (1-p.y)H/2 (y down).
    const D3DVIEWPORT8 vp = viewport();
    const D3DXVECTOR3 v(0.5f, 0.5f, 0.25f);
    D3DXVECTOR3 o;
    EXPECT_EQ(D3DXVec3Project(&o, &v, &vp, NULL, NULL, NULL), &o);
    EXPECT_TRUE(vec3_ulp(o, D3DXVECTOR3(160, 45, 0.25f), budget::kVec3Project));
    // NULL viewport returns the transformed point; world is applied first.
    D3DXMATRIX world, view, proj;
    D3DXMatrixTranslation(&world, 1, 0, 0);
    D3DXMatrixScaling(&view, 2, 2, 2);
    D3DXMatrixTranslation(&proj, 0, 0, 1);
    const D3DXVECTOR3 zero(0, 0, 0);
    D3DXVec3Project(&o, &zero, NULL, &proj, &view, &world);  // ((0+1)*2, 0, 0+1)
    EXPECT_TRUE(vec3_ulp(o, D3DXVECTOR3(2, 0, 1), budget::kVec3Project));
    D3DXVECTOR3 a = zero;
    D3DXVec3Project(&a, &a, &vp, &proj, &view, &world);
    EXPECT_TRUE(vec3_ulp(a, D3DXVECTOR3(310, 70, 1), budget::kVec3Project));
}

TEST(Vec3Unproject, InvertsProject)
{
    const D3DVIEWPORT8 vp = viewport();
    const D3DXVECTOR3 s(160, 45, 0.25f);
    D3DXVECTOR3 o;
    EXPECT_EQ(D3DXVec3Unproject(&o, &s, &vp, NULL, NULL, NULL), &o);
    EXPECT_TRUE(vec3_ulp(o, D3DXVECTOR3(0.5f, 0.5f, 0.25f), budget::kVec3Unproject));
    D3DXMATRIX world, view, proj;
    D3DXMatrixTranslation(&world, 1, 0, 0);
    D3DXMatrixScaling(&view, 2, 2, 2);
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 3, 2.0f, 1.0f, 100.0f);
    const D3DXVECTOR3 p(0.25f, -0.5f, 4.0f);
    D3DXVECTOR3 screen, back;
    D3DXVec3Project(&screen, &p, &vp, &proj, &view, &world);
    D3DXVec3Unproject(&back, &screen, &vp, &proj, &view, &world);
    EXPECT_TRUE(vec3_near(back, p, 1e-4f));
    D3DXVECTOR3 a = screen;
    D3DXVec3Unproject(&a, &a, &vp, &proj, &view, &world);
    EXPECT_TRUE(a == back);
}
