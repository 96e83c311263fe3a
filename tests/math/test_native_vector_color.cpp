// The 2D/4D vector families, the Hermite/Catmull-Rom/barycentric splines, the
// colour functions and the Fresnel term against the vectors of Wine's d3dx9
// math tests (expected values recorded on native Windows D3DX), with the same
// ULP budgets; plus the D3DXCOLOR and D3DXMATRIXA16 classes.
#include "math_test_support.h"

using namespace d3dx_compat_test;

namespace {

::testing::AssertionResult vec2_ulp(const D3DXVECTOR2 &got, const D3DXVECTOR2 &want, uint32_t ulps)
{
    return floats_ulp(&got.x, &want.x, 2, ulps, "vector2");
}
::testing::AssertionResult color_ulp(const D3DXCOLOR &got, const D3DXCOLOR &want, uint32_t ulps)
{
    return floats_ulp(&got.r, &want.r, 4, ulps, "colour");
}

const D3DXMATRIX kM(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
const float kCoeff1 = 2.0f, kCoeff2 = 5.0f, kScale = -6.5f;

}  // namespace

TEST(NativeVector2, AllFunctions)
{
    const D3DXVECTOR2 nul(0, 0), u(3.0f, 4.0f), v(-7.0f, 9.0f), w(4.0f, -3.0f), x(2.0f, -11.0f);
    D3DXVECTOR2 got;
    EXPECT_EQ(D3DXVec2Add(&got, &u, &v), &got);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(-4.0f, 13.0f), 0));
    EXPECT_EQ(D3DXVec2Add(&got, NULL, &v), (D3DXVECTOR2 *)NULL);
    EXPECT_EQ(D3DXVec2Add(NULL, NULL, NULL), (D3DXVECTOR2 *)NULL);
    EXPECT_EQ(D3DXVec2BaryCentric(&got, &u, &v, &w, kCoeff1, kCoeff2), &got);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(-12.0f, -21.0f), 0));
    EXPECT_EQ(D3DXVec2CatmullRom(&got, &u, &v, &w, &x, kScale), &got);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(5820.25f, -3654.5625f), 0));
    EXPECT_EQ(D3DXVec2CCW(&u, &v), 55.0f);  // mutation caught: y1 x2 - x1 y2 gives -55
    EXPECT_EQ(D3DXVec2CCW(NULL, &v), 0.0f);
    EXPECT_EQ(D3DXVec2Dot(&u, &v), 15.0f);
    EXPECT_EQ(D3DXVec2Dot(NULL, NULL), 0.0f);
    EXPECT_EQ(D3DXVec2Hermite(&got, &u, &v, &w, &x, kScale), &got);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(2604.625f, -4533.0f), 0));
    EXPECT_EQ(D3DXVec2Length(&u), 5.0f);
    EXPECT_EQ(D3DXVec2Length(NULL), 0.0f);
    EXPECT_EQ(D3DXVec2LengthSq(&u), 25.0f);
    EXPECT_EQ(D3DXVec2LengthSq(NULL), 0.0f);
    EXPECT_EQ(D3DXVec2Lerp(&got, &u, &v, kScale), &got);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(68.0f, -28.5f), 0));
    EXPECT_EQ(D3DXVec2Lerp(NULL, NULL, NULL, kScale), (D3DXVECTOR2 *)NULL);
    EXPECT_EQ(D3DXVec2Maximize(&got, &u, &v), &got);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(3.0f, 9.0f), 0));
    EXPECT_EQ(D3DXVec2Maximize(&got, NULL, &v), (D3DXVECTOR2 *)NULL);
    EXPECT_EQ(D3DXVec2Minimize(&got, &u, &v), &got);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(-7.0f, 4.0f), 0));
    EXPECT_EQ(D3DXVec2Minimize(&got, NULL, &v), (D3DXVECTOR2 *)NULL);
    EXPECT_EQ(D3DXVec2Normalize(&got, &u), &got);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(0.6f, 0.8f), 0));
    D3DXVec2Normalize(&got, &nul);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(0, 0), 0));
    EXPECT_EQ(D3DXVec2Scale(&got, &u, kScale), &got);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(-19.5f, -26.0f), 0));
    EXPECT_EQ(D3DXVec2Scale(NULL, NULL, kScale), (D3DXVECTOR2 *)NULL);
    EXPECT_EQ(D3DXVec2Subtract(&got, &u, &v), &got);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(10.0f, -5.0f), 0));
    EXPECT_EQ(D3DXVec2Subtract(&got, NULL, &v), (D3DXVECTOR2 *)NULL);

    D3DXVECTOR4 t;
    EXPECT_EQ(D3DXVec2Transform(&t, &u, &kM), &t);
    EXPECT_TRUE(vec4_ulp(t, D3DXVECTOR4(36.0f, 44.0f, 52.0f, 60.0f), 0));
    t.x = u.x, t.y = u.y;
    D3DXVec2Transform(&t, reinterpret_cast<D3DXVECTOR2 *>(&t), &kM);  // aliasing
    EXPECT_TRUE(vec4_ulp(t, D3DXVECTOR4(36.0f, 44.0f, 52.0f, 60.0f), 0));
    EXPECT_EQ(D3DXVec2TransformCoord(&got, &u, &kM), &got);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(0.6f, 11.0f / 15.0f), 1));
    got = u;
    D3DXVec2TransformCoord(&got, &got, &kM);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(0.6f, 11.0f / 15.0f), 1));
    EXPECT_EQ(D3DXVec2TransformNormal(&got, &u, &kM), &got);
    EXPECT_TRUE(vec2_ulp(got, D3DXVECTOR2(23.0f, 30.0f), 0));  // mutation caught: adding row 3
}

TEST(NativeVector3, SplinesAndBaryCentric)
{
    const D3DXVECTOR3 u(9.0f, 6.0f, 2.0f), v(2.0f, -3.0f, -4.0f), w(3.0f, -5.0f, 7.0f), x(4.0f, 1.0f, 11.0f);
    D3DXVECTOR3 got;
    EXPECT_EQ(D3DXVec3BaryCentric(&got, &u, &v, &w, kCoeff1, kCoeff2), &got);
    EXPECT_TRUE(vec3_ulp(got, D3DXVECTOR3(-35.0f, -67.0f, 15.0f), 0));
    EXPECT_EQ(D3DXVec3CatmullRom(&got, &u, &v, &w, &x, kScale), &got);
    EXPECT_TRUE(vec3_ulp(got, D3DXVECTOR3(1458.0f, 22.1875f, 4141.375f), 0));
    EXPECT_EQ(D3DXVec3Hermite(&got, &u, &v, &w, &x, kScale), &got);
    EXPECT_TRUE(vec3_ulp(got, D3DXVECTOR3(-6045.75f, -6650.0f, 1358.875f), 0));
    // End conditions: Hermite passes through V1 at s = 0 and V2 at s = 1 (mutation caught: h1/h3 swapped).
    D3DXVec3Hermite(&got, &u, &v, &w, &x, 0.0f);
    EXPECT_TRUE(vec3_ulp(got, u, 0));
    D3DXVec3Hermite(&got, &u, &v, &w, &x, 1.0f);
    EXPECT_TRUE(vec3_ulp(got, w, 0));
    D3DXVec3CatmullRom(&got, &u, &v, &w, &x, 0.0f);
    EXPECT_TRUE(vec3_ulp(got, v, 0));
    D3DXVec3CatmullRom(&got, &u, &v, &w, &x, 1.0f);
    EXPECT_TRUE(vec3_ulp(got, w, 0));
    D3DXVECTOR3 a = u;
    D3DXVec3BaryCentric(&a, &a, &v, &w, kCoeff1, kCoeff2);  // aliasing
    EXPECT_TRUE(vec3_ulp(a, D3DXVECTOR3(-35.0f, -67.0f, 15.0f), 0));
}

TEST(NativeVector4, AllFunctions)
{
    const D3DXVECTOR4 u(1.0f, 2.0f, 4.0f, 10.0f), v(-3.0f, 4.0f, -5.0f, 7.0f), w(4.0f, 6.0f, -2.0f, 1.0f),
        x(6.0f, -7.0f, 8.0f, -9.0f);
    D3DXVECTOR4 got;
    EXPECT_EQ(D3DXVec4Add(&got, &u, &v), &got);
    EXPECT_TRUE(vec4_ulp(got, D3DXVECTOR4(-2.0f, 6.0f, -1.0f, 17.0f), 0));
    EXPECT_EQ(D3DXVec4Add(&got, NULL, &v), (D3DXVECTOR4 *)NULL);
    EXPECT_EQ(D3DXVec4BaryCentric(&got, &u, &v, &w, kCoeff1, kCoeff2), &got);
    EXPECT_TRUE(vec4_ulp(got, D3DXVECTOR4(8.0f, 26.0f, -44.0f, -41.0f), 0));
    EXPECT_EQ(D3DXVec4CatmullRom(&got, &u, &v, &w, &x, kScale), &got);
    EXPECT_TRUE(vec4_ulp(got, D3DXVECTOR4(2754.625f, 2367.5625f, 1060.1875f, 131.3125f), 0));
    EXPECT_EQ(D3DXVec4Cross(&got, &u, &v, &w), &got);
    EXPECT_TRUE(vec4_ulp(got, D3DXVECTOR4(390.0f, -393.0f, -316.0f, 166.0f), 0));
    // Orthogonal to all three inputs (mutation caught: a sign flipped on y or w).
    EXPECT_EQ(D3DXVec4Dot(&got, &u), 0.0f);
    EXPECT_EQ(D3DXVec4Dot(&got, &v), 0.0f);
    EXPECT_EQ(D3DXVec4Dot(&got, &w), 0.0f);
    EXPECT_EQ(D3DXVec4Dot(&u, &v), 55.0f);
    EXPECT_EQ(D3DXVec4Dot(NULL, &v), 0.0f);
    EXPECT_EQ(D3DXVec4Hermite(&got, &u, &v, &w, &x, kScale), &got);
    EXPECT_TRUE(vec4_ulp(got, D3DXVECTOR4(1224.625f, 3461.625f, -4758.875f, -5781.5f), 0));
    EXPECT_EQ(D3DXVec4Length(&u), 11.0f);
    EXPECT_EQ(D3DXVec4Length(NULL), 0.0f);
    EXPECT_EQ(D3DXVec4LengthSq(&u), 121.0f);
    EXPECT_EQ(D3DXVec4LengthSq(NULL), 0.0f);
    EXPECT_EQ(D3DXVec4Lerp(&got, &u, &v, kScale), &got);
    EXPECT_TRUE(vec4_ulp(got, D3DXVECTOR4(27.0f, -11.0f, 62.5f, 29.5f), 0));
    EXPECT_EQ(D3DXVec4Lerp(NULL, NULL, NULL, kScale), (D3DXVECTOR4 *)NULL);
    EXPECT_EQ(D3DXVec4Maximize(&got, &u, &v), &got);
    EXPECT_TRUE(vec4_ulp(got, D3DXVECTOR4(1.0f, 4.0f, 4.0f, 10.0f), 0));
    EXPECT_EQ(D3DXVec4Maximize(NULL, NULL, NULL), (D3DXVECTOR4 *)NULL);
    EXPECT_EQ(D3DXVec4Minimize(&got, &u, &v), &got);
    EXPECT_TRUE(vec4_ulp(got, D3DXVECTOR4(-3.0f, 2.0f, -5.0f, 7.0f), 0));
    EXPECT_EQ(D3DXVec4Minimize(&got, NULL, &v), (D3DXVECTOR4 *)NULL);
    EXPECT_EQ(D3DXVec4Normalize(&got, &u), &got);
    EXPECT_TRUE(vec4_ulp(got, D3DXVECTOR4(1.0f / 11.0f, 2.0f / 11.0f, 4.0f / 11.0f, 10.0f / 11.0f), 1));
    const D3DXVECTOR4 nul(0, 0, 0, 0);
    D3DXVec4Normalize(&got, &nul);
    EXPECT_TRUE(vec4_ulp(got, nul, 0));
    EXPECT_EQ(D3DXVec4Scale(&got, &u, kScale), &got);
    EXPECT_TRUE(vec4_ulp(got, D3DXVECTOR4(-6.5f, -13.0f, -26.0f, -65.0f), 0));
    EXPECT_EQ(D3DXVec4Scale(NULL, NULL, kScale), (D3DXVECTOR4 *)NULL);
    EXPECT_EQ(D3DXVec4Subtract(&got, &u, &v), &got);
    EXPECT_TRUE(vec4_ulp(got, D3DXVECTOR4(4.0f, -2.0f, 9.0f, 3.0f), 0));
    EXPECT_EQ(D3DXVec4Subtract(NULL, NULL, NULL), (D3DXVECTOR4 *)NULL);
    EXPECT_EQ(D3DXVec4Transform(&got, &u, &kM), &got);
    EXPECT_TRUE(vec4_ulp(got, D3DXVECTOR4(177.0f, 194.0f, 211.0f, 228.0f), 0));
}

TEST(NativeColor, AllFunctions)
{
    const D3DXCOLOR color(0.2f, 0.75f, 0.41f, 0.93f), color2(0.3f, 0.5f, 0.76f, 0.11f);
    D3DXCOLOR color1(0.6f, 0.55f, 0.23f, 0.82f);
    const float scale = 0.3f;
    D3DXCOLOR got;
    EXPECT_EQ(D3DXColorAdd(&got, &color1, &color2), &got);
    EXPECT_TRUE(color_ulp(got, D3DXCOLOR(0.9f, 1.05f, 0.99f, 0.93f), 1));
    EXPECT_EQ(D3DXColorAdd(&got, NULL, &color2), (D3DXCOLOR *)NULL);
    EXPECT_EQ(D3DXColorAdd(NULL, NULL, NULL), (D3DXCOLOR *)NULL);
    EXPECT_EQ(D3DXColorAdjustContrast(&got, &color, scale), &got);
    EXPECT_TRUE(color_ulp(got, D3DXCOLOR(0.41f, 0.575f, 0.473f, 0.93f), 0));
    // Mutation caught: other luminance weights (e.g. BT.601 0.299/0.587/0.114) miss by far more than 16 ULPs.
    EXPECT_EQ(D3DXColorAdjustSaturation(&got, &color, scale), &got);
    EXPECT_TRUE(color_ulp(got, D3DXCOLOR(0.486028f, 0.651028f, 0.549028f, 0.93f), 16));
    // Wine's budget here is 0, but D3DXColorLerp is an inline function: on Windows the
    // expectation comes from the (1-s)c1 + s c2 of the header the test is compiled with.
    // The SDK's d3dx8math.inl, which DX8 programs compile, has c1 + s(c2 - c1): 1 ULP
    // away in r (0.320000023 instead of 0.319999993). We keep the SDK formula.
    EXPECT_EQ(D3DXColorLerp(&got, &color, &color1, scale), &got);
    EXPECT_TRUE(color_ulp(got, D3DXCOLOR(0.32f, 0.69f, 0.356f, 0.897f), 1));
    EXPECT_EQ(got.r, 0.2f + 0.3f * (0.6f - 0.2f));  // mutation caught: the (1-s)c1 + s c2 order
    EXPECT_EQ(D3DXColorLerp(&got, NULL, &color1, scale), (D3DXCOLOR *)NULL);
    EXPECT_EQ(D3DXColorModulate(&got, &color1, &color2), &got);
    EXPECT_TRUE(color_ulp(got, D3DXCOLOR(0.18f, 0.275f, 0.1748f, 0.0902f), 0));
    EXPECT_EQ(D3DXColorModulate(NULL, NULL, &color2), (D3DXCOLOR *)NULL);
    EXPECT_EQ(D3DXColorNegative(&got, &color), &got);
    EXPECT_TRUE(color_ulp(got, D3DXCOLOR(0.8f, 0.25f, 0.59f, 0.93f), 1));  // alpha kept
    color1 = D3DXCOLOR(0.2f, 1.75f, 0.41f, 0.93f);  // no clamping above 1
    D3DXColorNegative(&got, &color1);
    EXPECT_TRUE(color_ulp(got, D3DXCOLOR(0.8f, -0.75f, 0.59f, 0.93f), 1));
    color1 = D3DXCOLOR(0.2f, -0.75f, 0.41f, 0.93f);  // nor below 0
    D3DXColorNegative(&got, &color1);
    EXPECT_TRUE(color_ulp(got, D3DXCOLOR(0.8f, 1.75f, 0.59f, 0.93f), 1));
    EXPECT_EQ(D3DXColorNegative(&got, NULL), (D3DXCOLOR *)NULL);
    EXPECT_EQ(D3DXColorScale(&got, &color, scale), &got);
    EXPECT_TRUE(color_ulp(got, D3DXCOLOR(0.06f, 0.225f, 0.123f, 0.279f), 1));
    EXPECT_EQ(D3DXColorScale(NULL, NULL, scale), (D3DXCOLOR *)NULL);
    EXPECT_EQ(D3DXColorSubtract(&got, &color, &color2), &got);
    EXPECT_TRUE(color_ulp(got, D3DXCOLOR(-0.1f, 0.25f, -0.35f, 0.82f), 1));
    EXPECT_EQ(D3DXColorSubtract(&got, NULL, &color2), (D3DXCOLOR *)NULL);
}

TEST(NativeFresnel, WineVector)
{
    EXPECT_TRUE(float_ulp(D3DXFresnelTerm(0.5f, 1.5f), 8.91867128e-02f, 1));
    // Normal incidence is ((n-1)/(n+1))^2 = 0.04 for n = 1.5.
    EXPECT_NEAR(D3DXFresnelTerm(1.0f, 1.5f), 0.04f, 1e-7f);
}

TEST(MathClasses, ColorConstructorsCastsOperators)
{
    const D3DXCOLOR c(0xff804000u);  // A8R8G8B8
    EXPECT_EQ(c.a, 1.0f);
    EXPECT_EQ(c.r, (1.0f / 255.0f) * 128.0f);
    EXPECT_EQ(c.g, (1.0f / 255.0f) * 64.0f);
    EXPECT_EQ(c.b, 0.0f);
    EXPECT_EQ((DWORD)c, 0xff804000u);  // round trip (mutation caught: R/B swapped)
    for (DWORD v = 0; v < 256; ++v) {  // every channel value round-trips through the float colour
        const DWORD argb = (v << 24) | ((255 - v) << 16) | (v << 8) | (v ^ 0x5a);
        EXPECT_EQ((DWORD)D3DXCOLOR(argb), argb);
    }
    EXPECT_EQ((DWORD)D3DXCOLOR(NAN, 0.5f, 0.5f, 1.0f), 0xff008080u);  // NaN -> 0 (the SDK's cast is undefined)
    // operator DWORD clamps to [0, 1] and rounds half up.
    EXPECT_EQ((DWORD)D3DXCOLOR(2.0f, -1.0f, 0.5f, 0.25f), 0x40ff0080u);
    const D3DCOLORVALUE cv = {0.1f, 0.2f, 0.3f, 0.4f};
    D3DXCOLOR d(cv);
    EXPECT_TRUE(d == D3DXCOLOR(0.1f, 0.2f, 0.3f, 0.4f));
    const float f[4] = {0.5f, 0.25f, 0.125f, 1.0f};
    D3DXCOLOR e(f);
    const FLOAT *pf = e;
    EXPECT_EQ(pf[2], 0.125f);
    D3DCOLORVALUE *pv = d;
    EXPECT_EQ(pv->g, 0.2f);
    const D3DCOLORVALUE &rv = e;
    EXPECT_EQ(rv.a, 1.0f);
    static_assert(sizeof(D3DXCOLOR) == sizeof(D3DCOLORVALUE), "D3DXCOLOR layout");
    EXPECT_TRUE(e + e == D3DXCOLOR(1.0f, 0.5f, 0.25f, 2.0f));
    EXPECT_TRUE(e - e == D3DXCOLOR(0, 0, 0, 0));
    EXPECT_TRUE(e * 2.0f == 2.0f * e);
    EXPECT_TRUE(e / 2.0f == D3DXCOLOR(0.25f, 0.125f, 0.0625f, 0.5f));
    EXPECT_TRUE(-e == D3DXCOLOR(-0.5f, -0.25f, -0.125f, -1.0f));
    EXPECT_TRUE(+e == e);
    D3DXCOLOR g = e;
    g += e;
    g -= e;
    g *= 8.0f;
    g /= 8.0f;
    EXPECT_TRUE(g == e);
    EXPECT_TRUE(g != d);
}

TEST(MathClasses, MatrixA16AlignedAndSameAsMatrix)
{
    static_assert(sizeof(D3DXMATRIXA16) == sizeof(D3DXMATRIX), "D3DXMATRIXA16 layout");
    static_assert(alignof(D3DXMATRIXA16) == 16, "D3DXMATRIXA16 alignment");
    D3DXMATRIXA16 a(kM);
    EXPECT_TRUE(a == kM);
    D3DXMATRIXA16 b(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1);
    D3DXMATRIX t;
    D3DXMatrixTranslation(&t, 5, 6, 7);
    EXPECT_TRUE(b == t);
    b = kM;  // assignment from a D3DXMATRIX
    EXPECT_TRUE(b == kM);
    EXPECT_EQ(D3DXMatrixMultiply(&a, &a, &t), &a);  // usable wherever a D3DXMATRIX * is
    // Heap objects are 16-byte aligned through the SDK's own operator new/new[].
    for (int k = 0; k < 8; ++k) {
        D3DXMATRIXA16 *p = new D3DXMATRIXA16(kM);
        EXPECT_EQ(reinterpret_cast<uintptr_t>(p) & 15u, 0u);
        EXPECT_TRUE(*p == kM);
        delete p;
        D3DXMATRIXA16 *arr = new D3DXMATRIXA16[3];
        EXPECT_EQ(reinterpret_cast<uintptr_t>(arr) & 15u, 0u);
        delete[] arr;
    }
}
