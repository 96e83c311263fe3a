// D3DX8 plane functions, including the PlaneFromPointNormal aliasing quirk.
#include "math_test_support.h"

using namespace d3dx_compat_test;

TEST(PlaneFromPointNormal, HandDerivedNormalUsedAsGiven)
{
    const D3DXVECTOR3 p(1, 2, 3), n(0, 0, 2);
    D3DXPLANE out(9, 9, 9, 9);
    EXPECT_EQ(D3DXPlaneFromPointNormal(&out, &p, &n), &out);
    EXPECT_TRUE(plane_ulp(out, D3DXPLANE(0, 0, 2, -6), budget::kPlaneFromPointNormal));  // not normalized
}

TEST(PlaneFromPointNormal, QuirkOutputAliasingPointUsesNewABC)
{
    // D3DX8: a,b,c are written before d is computed, so with pOut == (D3DXPLANE*)pPoint
    // d = -(n.n) = -4 instead of -(p.n) = -6. Reading the point first fails this pin.
    D3DXPLANE storage(1, 2, 3, 0);
    const D3DXVECTOR3 n(0, 0, 2);
    D3DXPlaneFromPointNormal(&storage, reinterpret_cast<const D3DXVECTOR3 *>(&storage), &n);
    EXPECT_TRUE(plane_ulp(storage, D3DXPLANE(0, 0, 2, -4), 0));
}

TEST(PlaneFromPointNormal, OutputAliasingNormalIsNormal)
{
    D3DXPLANE storage(0, 0, 2, 0);
    const D3DXVECTOR3 p(1, 2, 3);
    D3DXPlaneFromPointNormal(&storage, &p, reinterpret_cast<const D3DXVECTOR3 *>(&storage));
    EXPECT_TRUE(plane_ulp(storage, D3DXPLANE(0, 0, 2, -6), 0));
}

TEST(PlaneFromPoints, HandDerivedUnitPlane)
{
    // (0,0,1), (1,0,1), (0,1,1): (p2-p1) x (p3-p1) = (1,0,0) x (0,1,0) = (0,0,1), d = -1.
    const D3DXVECTOR3 a(0, 0, 1), b(1, 0, 1), c(0, 1, 1);
    D3DXPLANE out;
    EXPECT_EQ(D3DXPlaneFromPoints(&out, &a, &b, &c), &out);
    EXPECT_TRUE(plane_ulp(out, D3DXPLANE(0, 0, 1, -1), budget::kPlaneFromPoints));
    // Winding decides the side: swapping b and c flips the normal.
    D3DXPlaneFromPoints(&out, &a, &c, &b);
    EXPECT_TRUE(plane_ulp(out, D3DXPLANE(0, 0, -1, 1), budget::kPlaneFromPoints));
    // A scaled triangle still gives a unit normal (3-4-5).
    const D3DXVECTOR3 o(0, 0, 0), u(4, 0, -3), v(0, 7, 0);
    D3DXPlaneFromPoints(&out, &o, &u, &v);  // (4,0,-3)x(0,7,0) = (21,0,28) -> (0.6,0,0.8)
    EXPECT_TRUE(plane_ulp(out, D3DXPLANE(0.6f, 0, 0.8f, 0), budget::kPlaneFromPoints));
}

TEST(PlaneFromPoints, CollinearGivesZeroPlane)
{
    const D3DXVECTOR3 a(1, 1, 1), b(2, 2, 2), c(3, 3, 3);
    D3DXPLANE out(9, 9, 9, 9);
    EXPECT_EQ(D3DXPlaneFromPoints(&out, &a, &b, &c), &out);
    EXPECT_TRUE(plane_ulp(out, D3DXPLANE(0, 0, 0, 0), 0));
    D3DXPlaneFromPoints(&out, &a, &a, &a);
    EXPECT_TRUE(plane_ulp(out, D3DXPLANE(0, 0, 0, 0), 0));
}

TEST(PlaneNormalize, DividesAllFourAndAliases)
{
    const D3DXPLANE p(0, 3, 4, 10);
    D3DXPLANE out;
    EXPECT_EQ(D3DXPlaneNormalize(&out, &p), &out);
    EXPECT_TRUE(plane_ulp(out, D3DXPLANE(0, 0.6f, 0.8f, 2), budget::kPlaneNormalize));
    D3DXPLANE q = p;
    D3DXPlaneNormalize(&q, &q);
    EXPECT_TRUE(q == out);
}

TEST(PlaneNormalize, ZeroNormalGivesZeroPlane)
{
    const D3DXPLANE p(0, 0, 0, 3);
    D3DXPLANE out(9, 9, 9, 9);
    D3DXPlaneNormalize(&out, &p);
    EXPECT_TRUE(plane_ulp(out, D3DXPLANE(0, 0, 0, 0), 0));
}

TEST(PlaneDot, DotCoordNormalAndNull)
{
    const D3DXPLANE p(1, 2, 3, 4);
    const D3DXVECTOR4 v4(5, 6, 7, 8);
    const D3DXVECTOR3 v3(5, 6, 7);
    EXPECT_EQ(D3DXPlaneDot(&p, &v4), 70.0f);        // 5+12+21+32
    EXPECT_EQ(D3DXPlaneDotCoord(&p, &v3), 42.0f);   // 38 + d
    EXPECT_EQ(D3DXPlaneDotNormal(&p, &v3), 38.0f);  // ignores d
    EXPECT_EQ(D3DXPlaneDot(NULL, &v4), 0.0f);
    EXPECT_EQ(D3DXPlaneDot(&p, NULL), 0.0f);
    EXPECT_EQ(D3DXPlaneDotCoord(NULL, &v3), 0.0f);
    EXPECT_EQ(D3DXPlaneDotCoord(&p, NULL), 0.0f);
    EXPECT_EQ(D3DXPlaneDotNormal(NULL, &v3), 0.0f);
    EXPECT_EQ(D3DXPlaneDotNormal(&p, NULL), 0.0f);
}

TEST(PlaneIntersectLine, HandDerivedInfiniteLine)
{
    // Plane z = 1; line through (1,2,0) and (1,2,4) crosses at (1,2,1).
    const D3DXPLANE p(0, 0, 1, -1);
    const D3DXVECTOR3 v1(1, 2, 0), v2(1, 2, 4);
    D3DXVECTOR3 out;
    EXPECT_EQ(D3DXPlaneIntersectLine(&out, &p, &v1, &v2), &out);
    EXPECT_TRUE(vec3_ulp(out, D3DXVECTOR3(1, 2, 1), budget::kPlaneIntersectLine));
    // The line is infinite: the crossing may lie outside the segment.
    const D3DXVECTOR3 w1(0, 0, 2), w2(0, 0, 3);
    D3DXPlaneIntersectLine(&out, &p, &w1, &w2);
    EXPECT_TRUE(vec3_ulp(out, D3DXVECTOR3(0, 0, 1), budget::kPlaneIntersectLine));
}

TEST(PlaneIntersectLine, ParallelReturnsNullAndLeavesOutput)
{
    const D3DXPLANE p(0, 0, 1, -1);
    const D3DXVECTOR3 v1(0, 0, 0), v2(5, 3, 0);
    D3DXVECTOR3 out(9, 9, 9);
    EXPECT_EQ(D3DXPlaneIntersectLine(&out, &p, &v1, &v2), (D3DXVECTOR3 *)NULL);
    EXPECT_TRUE(out == D3DXVECTOR3(9, 9, 9));
}

TEST(PlaneIntersectLine, Aliasing)
{
    const D3DXPLANE p(0, 0, 1, -1);
    D3DXVECTOR3 v1(1, 2, 0), v2(1, 2, 4);
    D3DXPlaneIntersectLine(&v1, &p, &v1, &v2);
    EXPECT_TRUE(vec3_ulp(v1, D3DXVECTOR3(1, 2, 1), budget::kPlaneIntersectLine));
    D3DXVECTOR3 w1(1, 2, 0), w2(1, 2, 4);
    D3DXPlaneIntersectLine(&w2, &p, &w1, &w2);
    EXPECT_TRUE(vec3_ulp(w2, D3DXVECTOR3(1, 2, 1), budget::kPlaneIntersectLine));
}

TEST(PlaneTransform, InverseTransposeMovesPlane)
{
    // Plane z = 1 translated by (0,0,2) is z = 3; the caller passes (T^-1)^T.
    const D3DXPLANE p(0, 0, 1, -1);
    D3DXMATRIX t, ti, tit;
    D3DXMatrixTranslation(&t, 0, 0, 2);
    D3DXMatrixInverse(&ti, NULL, &t);
    D3DXMatrixTranspose(&tit, &ti);
    D3DXPLANE out;
    EXPECT_EQ(D3DXPlaneTransform(&out, &p, &tit), &out);
    EXPECT_TRUE(plane_ulp(out, D3DXPLANE(0, 0, 1, -3), budget::kPlaneTransform));
    D3DXPLANE q = p;
    D3DXPlaneTransform(&q, &q, &tit);
    EXPECT_TRUE(q == out);
    // The plane is a row vector times M: (1,2,3,4) -> (1+4, 4+4, 9+4, 4).
    const D3DXMATRIX m(1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 1, 1, 1, 1);
    const D3DXPLANE r(1, 2, 3, 4);
    D3DXPlaneTransform(&out, &r, &m);
    EXPECT_TRUE(plane_ulp(out, D3DXPLANE(5, 8, 13, 4), budget::kPlaneTransform));
}
