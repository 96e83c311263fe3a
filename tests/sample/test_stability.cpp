// Pins the bounds docs/stability.md establishes (stability_study; model in
// sample/vcp_mirror/stability.h). The reference is exact (long double, from
// first principles); each test names a mutation of the setup it catches.
#include <gtest/gtest.h>

#include "stability.h"

#include <cmath>

namespace {

using vcp::Precision;
using vcp::Rotation;
using vcp::ScenarioParams;
using vcp::Vec3d;

vcp::SetupError measure(const ScenarioParams &p, Rotation r, Precision pr)
{
    return vcp::measure_setup(vcp::make_scenario(p, r, pr));
}

Vec3d tilt(Vec3d a, Vec3d b, double t)
{
    return Vec3d{a.x * std::cos(t) + b.x * std::sin(t), a.y * std::cos(t) + b.y * std::sin(t),
                 a.z * std::cos(t) + b.z * std::sin(t)};
}

// Every extreme of the stability study, every setup: finite results and a defined status.
// Mutations caught: removing the acos clamp (NaN from acos(1.0000001)), the
// LookAt fallback (zero axis), or the far <= near / degenerate guards.
TEST(Stability, NoNaNAtAnyExtreme)
{
    std::vector<ScenarioParams> cases;
    for (double d : {1e-6, 1e-4, 1e4}) cases.push_back(ScenarioParams()), cases.back().distance = d;
    for (double a : {89.9, 89.99}) cases.push_back(ScenarioParams()), cases.back().angle_deg = a;
    for (double o : {1e3, 1e5, 1e7}) cases.push_back(ScenarioParams()), cases.back().offset = o;
    for (double m : {1e-3, 1e3}) cases.push_back(ScenarioParams()), cases.back().size = m;
    cases.push_back(ScenarioParams()), cases.back().far_over_near = 1e9;
    for (double t : {0.0, 1e-7, -1e-7, 1e-4})
        for (Vec3d axis : {Vec3d{0, 1, 0}, Vec3d{0, 0, -1}, Vec3d{1, 0, 0}, Vec3d{0, 0, 1}})
            cases.push_back(ScenarioParams()), cases.back().normal = tilt(axis, Vec3d{0.6, 0, 0.8}, t);
    for (const ScenarioParams &p : cases)
        for (Precision pr : {Precision::float32, Precision::float64, Precision::camera_relative})
            for (Rotation r : {Rotation::article, Rotation::basis}) {
                vcp::SetupError e = measure(p, r, pr);
                EXPECT_TRUE(e.finite);
                bool float_collapse = pr == Precision::float32 && p.offset >= 1e7;
                EXPECT_EQ(e.status, float_collapse ? vcp::MirrorStatus::degenerate_polygon : vcp::MirrorStatus::ok);
            }
}

// The bound: basis + camera-relative keeps the corner reprojection
// error below 0.5 px up to a 1e7 offset, and the reflection a viewer sees
// exact to < 0.001 px. Mutations caught: not subtracting the camera (origin 0),
// forgetting origin in vcp_world, the plane of camera-relative taken from the
// float-rounded far vertices (breaks the 1e4-distance row).
TEST(Stability, CameraRelativeBasisBelowHalfPixelUpTo1e7Offset)
{
    for (double o : {0.0, 1e3, 1e5, 1e7}) {
        ScenarioParams p;
        p.offset = o;
        vcp::SetupError e = measure(p, Rotation::basis, Precision::camera_relative);
        EXPECT_LT(e.corner_px, 0.5) << "offset " << o;
        EXPECT_LT(e.reflection_px, 1e-3) << "offset " << o;
        EXPECT_LT(e.vcp_error, 1e-6) << "offset " << o;
    }
    ScenarioParams far;
    far.distance = 1e4;
    EXPECT_LT(measure(far, Rotation::basis, Precision::camera_relative).corner_px, 0.5);
    ScenarioParams grazing;
    grazing.angle_deg = 89.99;
    EXPECT_LT(measure(grazing, Rotation::basis, Precision::camera_relative).corner_px, 0.5);
    for (double m : {1e-3, 1e3}) {
        ScenarioParams size;
        size.size = m;
        EXPECT_LT(measure(size, Rotation::basis, Precision::camera_relative).corner_px, 0.5);
    }
}

// What the study reports breaking (so the report stays true): absolute
// coordinates in float matrices at large offsets, for float AND double setups;
// the float LookAt at grazing angles.
TEST(Stability, FloatAndDoubleBreakFarFromTheOrigin)
{
    ScenarioParams p;
    p.offset = 1e5;
    EXPECT_GT(measure(p, Rotation::basis, Precision::float32).corner_px, 5.0);
    EXPECT_GT(measure(p, Rotation::basis, Precision::float64).corner_px, 1.0);
    p.offset = 1e3;
    EXPECT_LT(measure(p, Rotation::basis, Precision::float64).corner_px, 0.5);
    ScenarioParams grazing;
    grazing.angle_deg = 89.99;
    EXPECT_GT(measure(grazing, Rotation::basis, Precision::float32).corner_px, 100.0);
}

// A camera 1e-6 mirror sizes from the mirror: the float matrices' rotation
// rounding tilts the near plane by more than d, so the fit is a few pixels off,
// but the reflection (centre of projection) stays exact.
TEST(Stability, VeryCloseCameraKeepsTheReflectionExact)
{
    ScenarioParams p;
    p.distance = 1e-6;
    vcp::SetupError e = measure(p, Rotation::basis, Precision::camera_relative);
    EXPECT_LT(e.corner_px, 10.0);
    EXPECT_LT(e.reflection_px, 1e-3);
    p.distance = 1e-4;
    EXPECT_LT(measure(p, Rotation::basis, Precision::camera_relative).corner_px, 0.5);
}

// The article's acos rotation loses accuracy near axis-aligned normals where
// basis does not. Mutation caught: replacing the article's acos by atan2 (the
// bound flips), or a basis that is not step 10's orientation (basis fails).
TEST(Stability, ArticleRotationLosesAccuracyNearTheAxes)
{
    {
        // b near 0 deg. On one side acos's float precision (0.027 px at 1e-5 rad,
        // 100x basis), on the other the sign loss (2|b| of yaw: 5 px at 1e-3 rad).
        ScenarioParams p;
        p.normal = tilt(Vec3d{0, 0, 1}, Vec3d{1, 0, 0}, -1e-5);
        EXPECT_GT(measure(p, Rotation::article, Precision::float32).corner_px, 0.01);
        EXPECT_LT(measure(p, Rotation::basis, Precision::float32).corner_px, 1e-3);
        p.normal = tilt(Vec3d{0, 0, 1}, Vec3d{1, 0, 0}, 1e-3);
        for (Precision pr : {Precision::float32, Precision::float64}) {
            EXPECT_GT(measure(p, Rotation::article, pr).corner_px, 1.0);
            EXPECT_LT(measure(p, Rotation::basis, pr).corner_px, 1e-3);
        }
    }
    ScenarioParams p;
    p.normal = tilt(Vec3d{0, 0, -1}, Vec3d{1, 0, 0}, 1e-3); // b near 180 deg, the article's room
    EXPECT_GT(measure(p, Rotation::article, Precision::float32).corner_px, 1.0);
    EXPECT_LT(measure(p, Rotation::basis, Precision::float32).corner_px, 0.01);
    // Floor mirrors: without the fallback (1e-4 rad from up) the article's roll
    // disagrees with LookAt; basis shares LookAt's.
    p.normal = tilt(Vec3d{0, 1, 0}, Vec3d{0, 0, -1}, 1e-4);
    EXPECT_GT(measure(p, Rotation::article, Precision::float64).corner_px, 100.0);
    EXPECT_LT(measure(p, Rotation::basis, Precision::float64).corner_px, 1e-3);
}

// Horizontal mirrors within 1e-7 rad of world up: the fallback keeps every
// setup exact. Mutation caught: a fallback threshold of 0 (LookAt from a 1e-7
// cross product: x axis direction set by rounding, mismatch with the reference
// frame... and with step 5 when they are computed differently).
TEST(Stability, FloorMirrorNearWorldUp)
{
    for (double t : {0.0, 1e-7, 1e-5}) {
        ScenarioParams p;
        p.normal = tilt(Vec3d{0, 1, 0}, Vec3d{0, 0, -1}, t);
        for (Precision pr : {Precision::float32, Precision::float64, Precision::camera_relative}) {
            vcp::SetupError e = measure(p, Rotation::basis, pr);
            EXPECT_LT(e.corner_px, 0.01) << t;
            EXPECT_LT(e.reflection_px, 0.01) << t;
        }
    }
}

// Depth model: D16 fights most, standard D32F is no better than D24, reversed-Z
// D32F never fights in the study's rows. Mutation caught: reversed-Z built with
// near/far not swapped (it then equals D32F).
TEST(Stability, DepthPrecisionOrdering)
{
    using F = vcp::DepthFormat;
    for (double n : {1e-2, 1.0})
        for (double ratio : {1e2, 1e4, 1e9}) {
            double d16 = vcp::z_fight_rate(F::d16, n, n * ratio, 1e-4, 10, 4000);
            double d24 = vcp::z_fight_rate(F::d24, n, n * ratio, 1e-4, 10, 4000);
            double d32 = vcp::z_fight_rate(F::d32f, n, n * ratio, 1e-4, 10, 4000);
            double rev = vcp::z_fight_rate(F::d32f_reversed, n, n * ratio, 1e-4, 10, 4000);
            EXPECT_GE(d16, d24);
            EXPECT_GE(d24 + 0.01, d32);
            EXPECT_EQ(rev, 0.0) << n << " " << ratio;
            EXPECT_GT(d16, 0.3);
        }
    EXPECT_GT(vcp::z_fight_rate(F::d24, 1e-2, 1e2, 1e-4, 10, 4000), 0.0 - 1e-12);
    EXPECT_GT(vcp::z_fight_rate(F::d24, 1e-2, 1e4, 1e-4, 10, 4000), 0.2);
    EXPECT_EQ(vcp::z_fight_rate(F::d24, 1.0, 1e9, 1e-4, 10, 4000), 0.0);
}

} // namespace
