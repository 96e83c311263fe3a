// Test support for the D3DX8 math tests: ULP comparison in the style of Wine's
// tests/math.c, per-function ULP budgets, printable matrices, and a portable
// seeded random source.
#ifndef D3DX_COMPAT_TESTS_MATH_TEST_SUPPORT_H
#define D3DX_COMPAT_TESTS_MATH_TEST_SUPPORT_H

#include <d3dx8math.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <sstream>
#include <string>

namespace d3dx_compat_test {

// Native test suites' budgets (Wine's d3dx9 math tests, which pass on Windows; docs/math-accuracy.md), in ULPs.
namespace budget {
constexpr uint32_t kExact = 0;
constexpr uint32_t kMultiply = 0, kTranslation = 0, kTranspose = 0, kVec3Cross = 0, kVec3Dot = 0,
                   kVec3Length = 0, kVec3Transform = 0, kVec3TransformNormal = 0, kPlaneTransform = 0,
                   kPlaneFromPointNormal = 0;
constexpr uint32_t kInverse = 1, kRotationXY = 1, kVec3Normalize = 1, kVec3TransformCoord = 1,
                   kPlaneIntersectLine = 1;
constexpr uint32_t kPlaneNormalize = 2;
constexpr uint32_t kPerspectiveFov = 4, kPerspective = 4;
constexpr uint32_t kPerspectiveOffCenter = 8;
constexpr uint32_t kOrtho = 16;
constexpr uint32_t kOrthoOffCenter = 32, kLookAt = 32, kReflect = 32, kRotationAxis = 32;
constexpr uint32_t kPlaneFromPoints = 64;
constexpr uint32_t kVec3Project = 64, kVec3Unproject = 32;
}  // namespace budget

// Distance in ULPs on a monotonic integer line: +0 and -0 are the same point,
// values of opposite sign never match (UINT64_MAX), NaN matches only NaN.
inline uint64_t ulp_distance(float a, float b)
{
    if (std::isnan(a) || std::isnan(b)) return (std::isnan(a) && std::isnan(b)) ? 0 : UINT64_MAX;
    if (a == b) return 0;  // also +0 == -0
    if ((a < 0) != (b < 0) && a != 0.0f && b != 0.0f) return UINT64_MAX;
    int32_t ia, ib;
    std::memcpy(&ia, &a, sizeof ia);
    std::memcpy(&ib, &b, sizeof ib);
    // Map sign-magnitude to a monotonic two's complement line; -0 maps onto +0.
    const int64_t la = ia < 0 ? -(int64_t)(ia & 0x7fffffff) : (int64_t)ia;
    const int64_t lb = ib < 0 ? -(int64_t)(ib & 0x7fffffff) : (int64_t)ib;
    return (uint64_t)(la > lb ? la - lb : lb - la);
}

inline std::string float_str(float f)
{
    std::ostringstream s;
    s.precision(9);
    s << f;
    return s.str();
}

inline std::string matrix_str(const D3DMATRIX &m)
{
    std::ostringstream s;
    s.precision(9);
    for (int i = 0; i < 4; ++i) {
        s << "    [";
        for (int j = 0; j < 4; ++j) s << (j ? ", " : "") << m.m[i][j];
        s << "]\n";
    }
    return s.str();
}

inline std::string ulp_str(uint64_t u) { return u == UINT64_MAX ? std::string("inf (sign/NaN mismatch)") : std::to_string(u); }

// Every element within `ulps` of the expectation; on failure prints both
// matrices and the worst element.
inline ::testing::AssertionResult matrix_ulp(const D3DMATRIX &got, const D3DMATRIX &want, uint32_t ulps)
{
    uint64_t worst = 0;
    int wi = 0, wj = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const uint64_t d = ulp_distance(got.m[i][j], want.m[i][j]);
            if (d > worst) { worst = d; wi = i; wj = j; }
        }
    if (worst <= ulps) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "matrix differs by " << ulp_str(worst) << " ulps (budget " << ulps << ") at m[" << wi << "][" << wj
           << "]: got " << float_str(got.m[wi][wj]) << ", expected " << float_str(want.m[wi][wj]) << "\n  got:\n"
           << matrix_str(got) << "  expected:\n" << matrix_str(want);
}

inline ::testing::AssertionResult floats_ulp(const float *got, const float *want, int n, uint32_t ulps,
                                             const char *what)
{
    uint64_t worst = 0;
    int wi = 0;
    for (int i = 0; i < n; ++i) {
        const uint64_t d = ulp_distance(got[i], want[i]);
        if (d > worst) { worst = d; wi = i; }
    }
    if (worst <= ulps) return ::testing::AssertionSuccess();
    std::ostringstream g, w;
    g.precision(9);
    w.precision(9);
    for (int i = 0; i < n; ++i) {
        g << (i ? ", " : "") << got[i];
        w << (i ? ", " : "") << want[i];
    }
    return ::testing::AssertionFailure() << what << " differs by " << ulp_str(worst) << " ulps (budget " << ulps
                                         << ") at [" << wi << "]: got (" << g.str() << "), expected (" << w.str()
                                         << ")";
}

inline ::testing::AssertionResult vec3_ulp(const D3DVECTOR &got, const D3DVECTOR &want, uint32_t ulps)
{
    return floats_ulp(&got.x, &want.x, 3, ulps, "vector");
}
inline ::testing::AssertionResult vec4_ulp(const D3DXVECTOR4 &got, const D3DXVECTOR4 &want, uint32_t ulps)
{
    return floats_ulp(&got.x, &want.x, 4, ulps, "vector4");
}
inline ::testing::AssertionResult plane_ulp(const D3DXPLANE &got, const D3DXPLANE &want, uint32_t ulps)
{
    return floats_ulp(&got.a, &want.a, 4, ulps, "plane");
}
inline ::testing::AssertionResult float_ulp(float got, float want, uint32_t ulps)
{
    return floats_ulp(&got, &want, 1, ulps, "value");
}

// Absolute closeness for properties (values near 0 where ULPs are meaningless).
inline ::testing::AssertionResult matrix_near(const D3DMATRIX &got, const D3DMATRIX &want, float tol)
{
    float worst = 0;
    int wi = 0, wj = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const float d = std::fabs(got.m[i][j] - want.m[i][j]);
            if (!(d <= worst)) { worst = d; wi = i; wj = j; }
        }
    if (worst <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "matrix differs by " << float_str(worst) << " (tolerance "
                                         << float_str(tol) << ") at m[" << wi << "][" << wj << "]\n  got:\n"
                                         << matrix_str(got) << "  expected:\n" << matrix_str(want);
}

inline ::testing::AssertionResult vec3_near(const D3DVECTOR &got, const D3DVECTOR &want, float tol)
{
    const float d = std::fmax(std::fabs(got.x - want.x), std::fmax(std::fabs(got.y - want.y), std::fabs(got.z - want.z)));
    if (d <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "vector differs by " << float_str(d) << " (tolerance " << float_str(tol)
                                         << "): got (" << float_str(got.x) << ", " << float_str(got.y) << ", "
                                         << float_str(got.z) << "), expected (" << float_str(want.x) << ", "
                                         << float_str(want.y) << ", " << float_str(want.z) << ")";
}

inline D3DXMATRIX make_matrix(std::initializer_list<float> v)
{
    D3DXMATRIX m;
    int k = 0;
    for (float f : v) m.m[k / 4][k % 4] = f, ++k;
    return m;
}

inline D3DXMATRIX identity()
{
    D3DXMATRIX m;
    D3DXMatrixIdentity(&m);
    return m;
}

// Portable seeded randomness: std::mt19937's sequence is fixed by the standard,
// the uniform mapping is ours (std::uniform_real_distribution is not portable).
class Rng {
public:
    explicit Rng(uint32_t seed) : gen_(seed) {}
    // Uniform in [lo, hi), computed in double from 24 random bits.
    float uniform(float lo, float hi)
    {
        const double u = (double)(gen_() >> 8) * (1.0 / 16777216.0);
        return (float)((double)lo + ((double)hi - (double)lo) * u);
    }
    D3DXVECTOR3 vec3(float lo, float hi) { return D3DXVECTOR3(uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)); }
    // A direction with length in [0.25, 1] before normalization (never degenerate).
    D3DXVECTOR3 direction()
    {
        for (;;) {
            D3DXVECTOR3 v = vec3(-1.0f, 1.0f);
            const float l = D3DXVec3Length(&v);
            if (l >= 0.25f && l <= 1.0f) return v;
        }
    }

private:
    std::mt19937 gen_;
};

constexpr uint32_t kSeed = 20260513u;
constexpr int kRandomCases = 4000;

}  // namespace d3dx_compat_test

#endif
