// Properties on thousands of seeded random inputs. Each property stops at its
// first failing case and prints it. Tolerances are absolute, scaled by the size
// of the inputs (the numbers involved are near 0, where ULPs say nothing).
#include "math_test_support.h"

#include <cfloat>

using namespace d3dx_compat_test;

#define CHECK_CASE(i, expr)                                                  \
    do {                                                                     \
        const ::testing::AssertionResult r_ = (expr);                        \
        if (!r_) {                                                           \
            ADD_FAILURE() << "random case " << (i) << ": " << r_.message(); \
            return;                                                          \
        }                                                                    \
    } while (0)

namespace {
constexpr float kEps = FLT_EPSILON;

float max_abs(const D3DXVECTOR3 &v) { return std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z))); }

::testing::AssertionResult near_value(float got, float want, float tol, const char *what)
{
    if (std::fabs(got - want) <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << what << ": got " << float_str(got) << ", expected " << float_str(want)
                                         << " (tolerance " << float_str(tol) << ")";
}

D3DXPLANE random_plane(Rng &rng)
{
    const D3DXVECTOR3 n = rng.direction();  // not unit: Reflect normalizes
    return D3DXPLANE(n.x, n.y, n.z, rng.uniform(-10.0f, 10.0f));
}
}  // namespace

TEST(ReflectProperties, InvolutionDetMinusOneFixesPlaneFlipsNormal)
{
    Rng rng(kSeed);
    for (int i = 0; i < kRandomCases; ++i) {
        const D3DXPLANE pl = random_plane(rng);
        const double nl = std::sqrt((double)pl.a * pl.a + (double)pl.b * pl.b + (double)pl.c * pl.c);
        const double dn = pl.d / nl;
        D3DXMATRIX r, rr;
        D3DXMatrixReflect(&r, &pl);
        const float scale = 1.0f + 2.0f * (float)std::fabs(dn);

        // R*R = I. Writing 1 + 2aa on the diagonal fails this.
        D3DXMatrixMultiply(&rr, &r, &r);
        CHECK_CASE(i, matrix_near(rr, identity(), 16 * kEps * scale));

        // det = -1 (a mirror flips winding). Reflecting with I - n n^T (a projection) fails this.
        CHECK_CASE(i, near_value(D3DXMatrixfDeterminant(&r), -1.0f, 16 * kEps, "det"));

        // Points on the plane stay put. Using +2da in row 3, or not dividing d by |n|, fails this.
        const D3DXVECTOR3 q = rng.vec3(-10.0f, 10.0f);
        const double s = ((double)pl.a * q.x + (double)pl.b * q.y + (double)pl.c * q.z + pl.d) / (nl * nl);
        const D3DXVECTOR3 on((float)(q.x - s * pl.a), (float)(q.y - s * pl.b), (float)(q.z - s * pl.c));
        D3DXVECTOR3 img;
        D3DXVec3TransformCoord(&img, &on, &r);
        CHECK_CASE(i, vec3_near(img, on, 32 * kEps * (scale + max_abs(on))));

        // The unit normal maps to -normal. Transposing the off-diagonal signs fails this.
        const D3DXVECTOR3 n((float)(pl.a / nl), (float)(pl.b / nl), (float)(pl.c / nl));
        D3DXVECTOR3 nn;
        D3DXVec3TransformNormal(&nn, &n, &r);
        CHECK_CASE(i, vec3_near(nn, -n, 8 * kEps));

        // A point off the plane goes to the other side at the same distance.
        const float before = D3DXPlaneDotCoord(&pl, &q), after = D3DXPlaneDotCoord(&pl, (D3DXVec3TransformCoord(&img, &q, &r), &img));
        CHECK_CASE(i, near_value(after, -before, 64 * kEps * (scale + max_abs(q)) * (float)nl, "signed distance"));
    }
}

TEST(LookAtProperties, OrthonormalEyeToOriginAtToPlusZ)
{
    Rng rng(kSeed + 1);
    for (int i = 0; i < kRandomCases; ++i) {
        const D3DXVECTOR3 eye = rng.vec3(-100.0f, 100.0f);
        const D3DXVECTOR3 dir = rng.direction();
        const float dist = rng.uniform(0.1f, 100.0f);
        const D3DXVECTOR3 at = eye + dir * (dist / D3DXVec3Length(&dir));
        D3DXVECTOR3 up, c;
        do {  // keep up away from the view direction (the degenerate case is pinned elsewhere)
            up = rng.direction() * rng.uniform(0.5f, 4.0f);
            D3DXVec3Cross(&c, &up, &dir);
        } while (D3DXVec3Length(&c) < 0.1f * D3DXVec3Length(&up) * D3DXVec3Length(&dir));
        const D3DXVECTOR3 d = at - eye;
        const float len = D3DXVec3Length(&d);
        const float tol = 32 * kEps * (1.0f + max_abs(eye) + max_abs(at));

        for (int rh = 0; rh < 2; ++rh) {
            D3DXMATRIX v;
            if (rh)
                D3DXMatrixLookAtRH(&v, &eye, &at, &up);
            else
                D3DXMatrixLookAtLH(&v, &eye, &at, &up);
            // The 3x3 block is orthonormal: V3 * V3^T = I. Skipping the final normalize of x or y fails this.
            D3DXMATRIX r = v, rt, prod;
            r._41 = r._42 = r._43 = 0.0f;
            D3DXMatrixTranspose(&rt, &r);
            D3DXMatrixMultiply(&prod, &r, &rt);
            CHECK_CASE(i, matrix_near(prod, identity(), 16 * kEps));
            EXPECT_EQ(v._14, 0.0f);
            EXPECT_EQ(v._24, 0.0f);
            EXPECT_EQ(v._34, 0.0f);
            EXPECT_EQ(v._44, 1.0f);
            // eye -> origin. Dropping the minus sign of row 3 fails this.
            D3DXVECTOR3 p;
            D3DXVec3TransformCoord(&p, &eye, &v);
            CHECK_CASE(i, vec3_near(p, D3DXVECTOR3(0, 0, 0), tol));
            // at -> +z (LH) or -z (RH) at its distance. Using eye - at for z fails this.
            D3DXVec3TransformCoord(&p, &at, &v);
            CHECK_CASE(i, vec3_near(p, D3DXVECTOR3(0, 0, rh ? -len : len), tol));
            // up lands in the y-z plane, on +y. Computing y as x cross z fails this.
            D3DXVECTOR3 u;
            D3DXVec3TransformNormal(&u, &up, &v);
            CHECK_CASE(i, near_value(u.x, 0.0f, 16 * kEps * D3DXVec3Length(&up), "up.x"));
            if (!(u.y > 0.0f)) {
                ADD_FAILURE() << "random case " << i << ": up maps to y = " << u.y;
                return;
            }
        }
    }
}

TEST(PerspectiveOffCenterLHProperties, NearCornersToNdcFarPlaneToOne)
{
    Rng rng(kSeed + 2);
    for (int i = 0; i < kRandomCases; ++i) {
        const float l = rng.uniform(-10.0f, 10.0f), r = l + rng.uniform(0.1f, 20.0f);
        const float b = rng.uniform(-10.0f, 10.0f), t = b + rng.uniform(0.1f, 20.0f);
        const float zn = rng.uniform(0.1f, 10.0f), zf = zn + rng.uniform(0.5f, 1000.0f);
        D3DXMATRIX p;
        D3DXMatrixPerspectiveOffCenterLH(&p, l, r, b, t, zn, zf);
        const float kx = 1.0f + 2.0f * std::fmax(std::fabs(l), std::fabs(r)) / (r - l);
        const float ky = 1.0f + 2.0f * std::fmax(std::fabs(b), std::fabs(t)) / (t - b);
        const float kz = 1.0f + zf / (zf - zn);
        const float xs[2] = {l, r}, ys[2] = {b, t};
        for (int cx = 0; cx < 2; ++cx)
            for (int cy = 0; cy < 2; ++cy) {
                // Near rectangle corners -> (+-1, +-1, 0). Swapping the (l+r)/(l-r) sign fails this;
                // so does a centre of projection off the mirror (the article's Figures 8-10).
                const D3DXVECTOR3 nearc(xs[cx], ys[cy], zn);
                D3DXVECTOR3 ndc;
                D3DXVec3TransformCoord(&ndc, &nearc, &p);
                CHECK_CASE(i, near_value(ndc.x, cx ? 1.0f : -1.0f, 16 * kEps * kx, "near x"));
                CHECK_CASE(i, near_value(ndc.y, cy ? 1.0f : -1.0f, 16 * kEps * ky, "near y"));
                CHECK_CASE(i, near_value(ndc.z, 0.0f, 16 * kEps * kz, "near z"));
                // The same ray at the far plane -> same x, y and z = 1. m22 = zf/(zn-zf) fails this.
                const double k = (double)zf / zn;
                const D3DXVECTOR3 farc((float)(xs[cx] * k), (float)(ys[cy] * k), zf);
                D3DXVec3TransformCoord(&ndc, &farc, &p);
                CHECK_CASE(i, near_value(ndc.x, cx ? 1.0f : -1.0f, 32 * kEps * kx, "far x"));
                CHECK_CASE(i, near_value(ndc.y, cy ? 1.0f : -1.0f, 32 * kEps * ky, "far y"));
                CHECK_CASE(i, near_value(ndc.z, 1.0f, 16 * kEps * kz, "far z"));
            }
        // Structural zeros are exact zeros.
        EXPECT_EQ(p._12, 0.0f);
        EXPECT_EQ(p._21, 0.0f);
        EXPECT_EQ(p._44, 0.0f);
        EXPECT_EQ(p._41, 0.0f);
    }
}

namespace {
// Well-conditioned random matrices: scale * rotation * translation, and dense
// matrices dominated by their diagonal.
D3DXMATRIX random_matrix(Rng &rng, int kind)
{
    D3DXMATRIX m;
    if (kind == 0) {
        D3DXMATRIX s, rot, t;
        D3DXMatrixScaling(&s, rng.uniform(0.5f, 2.0f), rng.uniform(0.5f, 2.0f), rng.uniform(0.5f, 2.0f));
        const D3DXVECTOR3 axis = rng.direction();
        D3DXMatrixRotationAxis(&rot, &axis, rng.uniform(-3.14f, 3.14f));
        D3DXMatrixTranslation(&t, rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10));
        m = s * rot * t;
    } else {
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) m.m[r][c] = rng.uniform(-1.0f, 1.0f) + (r == c ? 4.0f : 0.0f);
    }
    return m;
}
}  // namespace

TEST(InverseProperties, InverseTimesMatrixIsIdentity)
{
    Rng rng(kSeed + 3);
    for (int i = 0; i < kRandomCases; ++i) {
        const int kind = i & 1;
        const D3DXMATRIX m = random_matrix(rng, kind);
        D3DXMATRIX inv, prod;
        float det = 0;
        ASSERT_NE(D3DXMatrixInverse(&inv, &det, &m), (D3DXMATRIX *)NULL) << "case " << i;
        EXPECT_EQ(det, D3DXMatrixfDeterminant(&m));  // the same determinant, bit for bit
        // Inv * M = I. A wrong cofactor sign or transposing the adjugate fails this.
        D3DXMatrixMultiply(&prod, &inv, &m);
        CHECK_CASE(i, matrix_near(prod, identity(), kind == 0 ? 256 * kEps : 64 * kEps));
        if (kind == 0) {  // affine in, affine out: column 3 exactly (0,0,0,1)
            EXPECT_EQ(inv._14, 0.0f);
            EXPECT_EQ(inv._24, 0.0f);
            EXPECT_EQ(inv._34, 0.0f);
            // m44 = C33/det with C33 and det rounded along different paths: near 1, not exactly 1.
            CHECK_CASE(i, float_ulp(inv._44, 1.0f, 4));
        }
    }
}

TEST(TransformCoordProperties, EqualsTransformThenDivide)
{
    Rng rng(kSeed + 4);
    for (int i = 0; i < kRandomCases; ++i) {
        D3DXMATRIX m;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) m.m[r][c] = rng.uniform(-2.0f, 2.0f);
        m._44 += 8.0f;  // keep w away from 0
        const D3DXVECTOR3 v = rng.vec3(-1.0f, 1.0f);
        D3DXVECTOR4 h;
        D3DXVECTOR3 c;
        D3DXVec3Transform(&h, &v, &m);
        D3DXVec3TransformCoord(&c, &v, &m);
        // Dropping m44 from w, or transforming by the transpose, fails this.
        CHECK_CASE(i, vec3_ulp(c, D3DXVECTOR3(h.x / h.w, h.y / h.w, h.z / h.w), budget::kVec3TransformCoord));
    }
}

TEST(PlaneFromPointsProperties, UnitNormalThroughAllThreePoints)
{
    Rng rng(kSeed + 5);
    for (int i = 0; i < kRandomCases; ++i) {
        const D3DXVECTOR3 a = rng.vec3(-10, 10), b = rng.vec3(-10, 10), c = rng.vec3(-10, 10);
        D3DXVECTOR3 e1 = b - a, e2 = c - a, n;
        D3DXVec3Cross(&n, &e1, &e2);
        if (D3DXVec3Length(&n) < 1.0f) continue;  // skip nearly collinear triples
        D3DXPLANE p;
        D3DXPlaneFromPoints(&p, &a, &b, &c);
        const D3DXVECTOR3 pn(p.a, p.b, p.c);
        CHECK_CASE(i, near_value(D3DXVec3Length(&pn), 1.0f, 4 * kEps, "|n|"));
        const float tol = 256 * kEps * 10.0f;
        CHECK_CASE(i, near_value(D3DXPlaneDotCoord(&p, &a), 0.0f, tol, "a on plane"));
        CHECK_CASE(i, near_value(D3DXPlaneDotCoord(&p, &b), 0.0f, tol, "b on plane"));
        CHECK_CASE(i, near_value(D3DXPlaneDotCoord(&p, &c), 0.0f, tol, "c on plane"));
    }
}

TEST(ProjectProperties, UnprojectInvertsProject)
{
    Rng rng(kSeed + 6);
    D3DVIEWPORT8 vp;
    vp.X = 0;
    vp.Y = 0;
    vp.Width = 640;
    vp.Height = 480;
    vp.MinZ = 0.0f;
    vp.MaxZ = 1.0f;
    D3DXMATRIX proj;
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 3, 4.0f / 3.0f, 1.0f, 100.0f);
    for (int i = 0; i < kRandomCases; ++i) {
        const D3DXVECTOR3 eye = rng.vec3(-5, 5), at = rng.vec3(-5, 5) + D3DXVECTOR3(0, 0, 20), up(0, 1, 0);
        D3DXMATRIX view;
        D3DXMatrixLookAtLH(&view, &eye, &at, &up);
        D3DXVECTOR3 p = at + rng.vec3(-2, 2), s, back;
        D3DXVec3Project(&s, &p, &vp, &proj, &view, NULL);
        D3DXVec3Unproject(&back, &s, &vp, &proj, &view, NULL);
        CHECK_CASE(i, vec3_near(back, p, 1e-3f));
    }
}
