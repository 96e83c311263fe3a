// Tests of the article's steps 2-10 (sample/vcp_mirror/mirror_camera.h), no GL.
// Each test names a mutation of the implementation it catches.
#include <gtest/gtest.h>

#include "mirror_camera.h"
#include "scene.h"
#include "stability.h"

#include <cmath>

namespace {

using vcp::Vec3d;

bool finite_matrix(const D3DXMATRIX &m)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (!std::isfinite(m.m[i][j])) return false;
    return true;
}

// Project a setup-space point through the mirror camera: NDC x, y, z.
D3DXVECTOR3 ndc(const vcp::MirrorCamera &c, const D3DXVECTOR3 &p)
{
    D3DXMATRIX vp;
    D3DXMatrixMultiply(&vp, &c.view, &c.projection);
    D3DXVECTOR3 out;
    D3DXVec3TransformCoord(&out, &p, &vp);
    return out;
}

// The article's room: an upright wall mirror facing -z, bottom edge first
// (right-to-left for the viewer, i.e. left-to-right for the virtual camera).
std::vector<Vec3d> wall_mirror() { return {{1, 0.5, 5}, {-1, 0.5, 5}, {-1, 2.5, 5}, {1, 2.5, 5}}; }

vcp::MirrorSetupInput input(std::vector<Vec3d> mirror, Vec3d eye, vcp::Rotation r = vcp::Rotation::basis,
                            vcp::Precision p = vcp::Precision::float32)
{
    vcp::MirrorSetupInput in;
    in.mirror = std::move(mirror);
    in.eye = eye;
    in.far_plane = 100;
    in.rotation = r;
    in.precision = p;
    return in;
}

// The corners of a correct setup land exactly on the NDC edges of the fitted
// frustum: every vertex inside [-1,1]^2, the extremes on -1 and +1, depth 0
// (the near plane lies on the mirror).
void expect_fitted(const vcp::MirrorCamera &c, float tol = 2e-5f)
{
    ASSERT_EQ(c.status, vcp::MirrorStatus::ok) << c.message;
    float lo_x = 1e9f, hi_x = -1e9f, lo_y = 1e9f, hi_y = -1e9f;
    for (const D3DXVECTOR3 &p : c.mirror) {
        D3DXVECTOR3 q = ndc(c, p);
        lo_x = std::min(lo_x, q.x);
        hi_x = std::max(hi_x, q.x);
        lo_y = std::min(lo_y, q.y);
        hi_y = std::max(hi_y, q.y);
        EXPECT_NEAR(q.z, 0.0f, 1e-4f) << "vertex not on the near plane";
    }
    EXPECT_NEAR(lo_x, -1.0f, tol);
    EXPECT_NEAR(hi_x, 1.0f, tol);
    EXPECT_NEAR(lo_y, -1.0f, tol);
    EXPECT_NEAR(hi_y, 1.0f, tol);
}

// Step 2. Mutation caught: the article's text, diagonal {1,-1,1} for the y-z plane.
TEST(MirrorSteps, Step2ReflectionOfYZPlaneFlipsX)
{
    D3DXMATRIX r = vcp::step2_reflection_matrix(D3DXPLANE(1, 0, 0, 0));
    EXPECT_EQ(r._11, -1.0f);
    EXPECT_EQ(r._22, 1.0f);
    EXPECT_EQ(r._33, 1.0f);
    EXPECT_EQ(r._44, 1.0f);
    EXPECT_NEAR(D3DXMatrixfDeterminant(&r), -1.0f, 1e-6f);
}

// Steps 2-3. Mutation caught: VCP = eye (step 3 skipped) or a sign error in the plane's d.
TEST(MirrorSteps, Step3VcpIsTheCameraMirroredThroughThePlane)
{
    std::vector<D3DXVECTOR3> m;
    for (const Vec3d &v : wall_mirror()) m.push_back(vcp::to_d3dx(v));
    D3DXPLANE plane = vcp::mirror_plane(m);
    EXPECT_NEAR(plane.c, -1.0f, 1e-6f) << "normal out of the reflecting side";
    EXPECT_NEAR(plane.d, 5.0f, 1e-6f);
    D3DXVECTOR3 v = vcp::step3_virtual_camera_position(vcp::step2_reflection_matrix(plane), D3DXVECTOR3(0.5f, 1.7f, 1));
    EXPECT_NEAR(v.x, 0.5f, 1e-6f);
    EXPECT_NEAR(v.y, 1.7f, 1e-6f);
    EXPECT_NEAR(v.z, 9.0f, 1e-5f);
}

// Step 4. Mutation caught: dropping the in-plane epsilon, or testing d > 0 for "behind".
TEST(MirrorSteps, Step4DistanceSignAndPlaneEpsilon)
{
    D3DXVECTOR3 n(0, 0, -1), v(1, 0.5f, 5);
    EXPECT_EQ(vcp::step4_camera_distance(D3DXVECTOR3(0, 1, 1), v, n, 2.8f).side, vcp::CameraSide::front);
    EXPECT_NEAR(vcp::step4_camera_distance(D3DXVECTOR3(0, 1, 1), v, n, 2.8f).distance, 4.0f, 1e-6f);
    EXPECT_EQ(vcp::step4_camera_distance(D3DXVECTOR3(0, 1, 6), v, n, 2.8f).side, vcp::CameraSide::behind);
    EXPECT_EQ(vcp::step4_camera_distance(D3DXVECTOR3(0, 1, 5), v, n, 2.8f).side, vcp::CameraSide::in_plane);
}

TEST(MirrorCamera, BehindAndInPlaneSkipStepsWithoutNaN)
{
    // Mutation caught: running steps 5-11 for a camera behind the mirror (NaN-free but wrong status).
    for (double z : {6.0, 5.0, 5.0 + 1e-9}) {
        vcp::MirrorCamera c = vcp::compute_mirror_camera(input(wall_mirror(), {0, 1, z}));
        EXPECT_NE(c.status, vcp::MirrorStatus::ok) << "z=" << z;
        EXPECT_TRUE(finite_matrix(c.view) && finite_matrix(c.projection));
        EXPECT_FALSE(c.message.empty());
    }
    EXPECT_EQ(vcp::compute_mirror_camera(input(wall_mirror(), {0, 1, 6})).status, vcp::MirrorStatus::camera_behind);
    EXPECT_EQ(vcp::compute_mirror_camera(input(wall_mirror(), {0, 1, 5})).status, vcp::MirrorStatus::camera_in_plane);
}

// Steps 5-10 for both rotations in the article's own room.
// Mutations caught: shifting the projection centre (Figure 10: e.g. swapping
// l/r or b/t in step 9, or min/max taken before the step-7 translation), the
// wrong composition order in step 5 (RotationX * RotationY), and a basis that
// is not step 10's orientation.
TEST(MirrorCamera, CornersLandOnTheFrustumEdgesInTheArticleRoom)
{
    for (vcp::Rotation r : {vcp::Rotation::article, vcp::Rotation::basis})
        for (Vec3d eye : {Vec3d{0, 1.7, 0}, Vec3d{-2, 2.8, 1.5}, Vec3d{3, 0.2, 4}}) {
            SCOPED_TRACE(vcp::to_string(r));
            vcp::MirrorCamera c = vcp::compute_mirror_camera(input(wall_mirror(), eye, r));
            expect_fitted(c);
        }
}

// A tilted, rolled, generic mirror and non-rectangular polygons (basis).
TEST(MirrorCamera, CornersLandOnTheFrustumEdgesForAnyPolygon)
{
    vcp::ScenarioParams p;
    expect_fitted(vcp::compute_mirror_camera(vcp::make_scenario(p, vcp::Rotation::basis, vcp::Precision::float32)));
    // The article's rotation on a tilted (pitched 10 deg) mirror: needs RotationY * RotationX.
    expect_fitted(vcp::compute_mirror_camera(vcp::make_scenario(p, vcp::Rotation::article, vcp::Precision::float32)),
                  1e-4f);
    // Rolled rectangle: rotate the wall mirror 30 deg about its normal.
    std::vector<Vec3d> rolled;
    const double a = 0.5235987755982988;
    for (const Vec3d &v : wall_mirror()) {
        double x = v.x, y = v.y - 1.5;
        rolled.push_back({x * std::cos(a) - y * std::sin(a), 1.5 + x * std::sin(a) + y * std::cos(a), 5});
    }
    expect_fitted(vcp::compute_mirror_camera(input(rolled, {0.3, 1.2, 0.5})));
    // Triangle and a concave pentagon, clockwise from the front.
    expect_fitted(vcp::compute_mirror_camera(input({{1, 0.5, 5}, {-1, 0.5, 5}, {0, 2.5, 5}}, {0.3, 1.2, 0.5})));
    expect_fitted(vcp::compute_mirror_camera(
        input({{1, 0.5, 5}, {-1, 0.5, 5}, {-1, 2.5, 5}, {0, 1.5, 5}, {1, 2.5, 5}}, {-0.7, 2.0, 1.0})));
}

// The reflection of a world point P seen through the mirror at M coincides with
// the virtual camera's image of P: projective texture lookup at M == image of P.
// Mutations caught: step 10 looking from the real camera instead of the VCP,
// a VCP reflected through the wrong plane (d sign), a near plane not at the mirror
// is NOT caught here (xy only) but by expect_fitted's depth check.
TEST(MirrorCamera, ReflectedPointMatchesTheTextureLookupAtTheMirror)
{
    for (vcp::Rotation r : {vcp::Rotation::article, vcp::Rotation::basis}) {
        Vec3d eye{0.4, 1.6, 1.0};
        vcp::MirrorCamera c = vcp::compute_mirror_camera(input(wall_mirror(), eye, r));
        ASSERT_EQ(c.status, vcp::MirrorStatus::ok);
        const D3DXVECTOR3 objects[] = {{0.2f, 1.0f, 3.0f}, {-1.5f, 0.3f, 2.0f}, {2.0f, 2.0f, 0.0f}};
        for (const D3DXVECTOR3 &p : objects) {
            // Where the eye sees P in the mirror: the line eye -> reflect(P) meets z = 5.
            D3DXVECTOR3 pr(p.x, p.y, 10.0f - p.z), e((float)eye.x, (float)eye.y, (float)eye.z);
            float t = (5.0f - e.z) / (pr.z - e.z);
            D3DXVECTOR3 m = e + t * (pr - e);
            D3DXVECTOR2 tp = vcp::project_to_texture(c, p, 512, 512);
            D3DXVECTOR2 tm = vcp::project_to_texture(c, m, 512, 512);
            EXPECT_NEAR(tp.x, tm.x, 1e-5f);
            EXPECT_NEAR(tp.y, tm.y, 1e-5f);
        }
    }
}

// End to end on the CPU. The reflection texture (N x N) "renders" at texel
// (s, t) the point of the horizontal plane y = target_y on the ray of its D3D8
// pixel centre (screen (s, t)) from the VCP through inverse(view * projection);
// the mirror looks the texture up at mirror point M through texture_transform.
// The point found must be the one the real camera sees by reflecting its ray
// at M, to a small fraction of a texel. Returns the worst error in texels.
double texture_lookup_error(const std::vector<D3DXVECTOR3> &mirror, const D3DXVECTOR3 &eye, float target_y,
                            vcp::Precision precision, int *count)
{
    vcp::MirrorSetupInput in;
    for (const D3DXVECTOR3 &v : mirror) in.mirror.push_back(vcp::to_vec3d(v));
    in.eye = vcp::to_vec3d(eye);
    in.precision = precision;
    vcp::MirrorCamera c = vcp::compute_mirror_camera(in);
    EXPECT_EQ(c.status, vcp::MirrorStatus::ok);
    const int N = 128;
    const double ox = c.origin.x, oy = c.origin.y, oz = c.origin.z;
    D3DXMATRIX vp, inv;
    D3DXMatrixMultiply(&vp, &c.view, &c.projection);
    if (!D3DXMatrixInverse(&inv, NULL, &vp)) return 1e30;
    // The target-plane point (world x, z) texel coordinate (s, t) shows.
    auto texel_sees = [&](double s_, double t_, double *x, double *z) {
        D3DXVECTOR3 ndc(float(2 * s_ / N - 1), float(1 - 2 * t_ / N), 0.5f), w;
        D3DXVec3TransformCoord(&w, &ndc, &inv);
        double px = c.vcp.x + ox, py = c.vcp.y + oy, pz = c.vcp.z + oz;
        double dx = w.x - c.vcp.x, dy = w.y - c.vcp.y, dz = w.z - c.vcp.z;
        double k = (target_y - py) / dy;
        if (!(k > 0)) return false;
        *x = px + k * dx;
        *z = pz + k * dz;
        return true;
    };
    D3DXMATRIX tt = vcp::texture_transform(c, N, N);
    vcp::PolygonPlane plane = vcp::polygon_plane(mirror);
    D3DXVECTOR3 n = vcp::to_d3dx(plane.normal);
    double worst = 0;
    *count = 0;
    for (int b = 1; b < 40; ++b)
        for (int a = 1; a < 40; ++a) {
            D3DXVECTOR3 m = mirror[0] + (a / 40.0f) * (mirror[1] - mirror[0]) + (b / 40.0f) * (mirror[3] - mirror[0]);
            // Direct: the eye's ray reflected at M onto the target plane.
            D3DXVECTOR3 d = m - eye;
            D3DXVECTOR3 r = d - 2 * D3DXVec3Dot(&d, &n) * n;
            double k = (target_y - double(m.y)) / r.y;
            if (!(k > 0)) continue;
            double fx = m.x + k * r.x, fz = m.z + k * r.z;
            // VCP: projective texture lookup at M (setup coordinates), texel centres at integers.
            D3DXVECTOR3 ms(float(m.x - ox), float(m.y - oy), float(m.z - oz));
            D3DXVECTOR4 h;
            D3DXVec3Transform(&h, &ms, &tt);
            double s_ = h.x / h.w * N - 0.5, t_ = h.y / h.w * N - 0.5;
            double x0, z0, x1, z1, x2, z2;
            if (!texel_sees(s_, t_, &x0, &z0) || !texel_sees(s_ + 1, t_, &x1, &z1) || !texel_sees(s_, t_ + 1, &x2, &z2))
                continue;
            double texel = std::min(std::hypot(x1 - x0, z1 - z0), std::hypot(x2 - x0, z2 - z0));
            worst = std::max(worst, std::hypot(fx - x0, fz - z0) / texel);
            ++*count;
        }
    return worst;
}

// The article's Figure 8 tell (the floor seen in the default room's wall
// mirror) and a floor mirror seeing the ceiling (the horizontal-mirror
// fallback), float and camera-relative. Mutations caught: v not flipped in
// texture_transform (metres off), the half-texel bias missing (0.5 texel), the
// VCP not reflected (step 3 skipped), camera-relative origin not applied.
TEST(MirrorTexture, CpuRaycastThroughTheMirrorMatchesTheReflectedRay)
{
    vcp::Scene scene = vcp::default_scene();
    const std::vector<D3DXVECTOR3> floor_mirror = {{1, 0.01f, 0}, {-1, 0.01f, 0}, {-1, 0.01f, 2}, {1, 0.01f, 2}};
    ASSERT_GT(vcp::polygon_plane(floor_mirror).normal.y, 0.99);
    for (vcp::Precision pr : {vcp::Precision::float32, vcp::Precision::camera_relative}) {
        SCOPED_TRACE(vcp::to_string(pr));
        int count = 0;
        for (const D3DXVECTOR3 eye : {scene.eye, D3DXVECTOR3(-1.5f, 2.4f, 1.0f), D3DXVECTOR3(2.0f, 0.9f, 3.5f)}) {
            EXPECT_LT(texture_lookup_error(scene.mirror, eye, 0.0f, pr, &count), 0.05) << "texels, wall mirror";
            EXPECT_GT(count, 100) << "too few mirror points see the floor";
        }
        for (const D3DXVECTOR3 eye : {D3DXVECTOR3(0, 1.7f, 1), D3DXVECTOR3(0.3f, 1.7f, -2)}) {
            EXPECT_LT(texture_lookup_error(floor_mirror, eye, 3.0f, pr, &count), 0.05) << "texels, floor mirror";
            EXPECT_GT(count, 100) << "too few mirror points see the ceiling";
        }
    }
}

// Step 10 uses WORLD up: the virtual camera's x axis is horizontal even for a
// tilted mirror. Mutation caught: an up that rolls with the camera in step 10
// (the mirror's own up keeps x horizontal here and is caught by the rolled
// rectangle of CornersLandOnTheFrustumEdgesForAnyPolygon).
TEST(MirrorCamera, Step10UsesWorldUp)
{
    vcp::ScenarioParams p;
    vcp::MirrorCamera c = vcp::compute_mirror_camera(vcp::make_scenario(p, vcp::Rotation::basis, vcp::Precision::float32));
    ASSERT_EQ(c.status, vcp::MirrorStatus::ok);
    EXPECT_NEAR(c.view._21, 0.0f, 1e-6f) << "view x axis has a world-y component";
    EXPECT_FALSE(c.up.fallback);
}

// Horizontal mirrors: world up parallel to the view direction. Mutation caught:
// removing the fallback (LookAt gives a zero x axis and a singular view).
TEST(MirrorCamera, FloorMirrorUsesTheMirrorsOwnAxis)
{
    std::vector<Vec3d> floor = vcp::make_rect_mirror({0, 0, 0}, {0, 1, 0}, 2, 3);
    for (Vec3d eye : {Vec3d{0, 2, 0}, Vec3d{0.5, 1.5, -2}})
        for (vcp::Precision pr : {vcp::Precision::float32, vcp::Precision::float64, vcp::Precision::camera_relative}) {
            vcp::MirrorCamera c = vcp::compute_mirror_camera(input(floor, eye, vcp::Rotation::basis, pr));
            expect_fitted(c);
            EXPECT_NE(D3DXMatrixfDeterminant(&c.view), 0.0f);
        }
    EXPECT_TRUE(vcp::compute_mirror_camera(input(floor, {0, 2, 0})).up.fallback);
}

// The article's rotation: acos gives |angle|; its z-sign check (negate the y
// angle when the rotated normal has z < 0) recovers the sign only when the
// y angle b (virtual camera yaw, b = 180 deg + mirror yaw) has |b| in (45, 135)
// deg. For a mirror yawed by a in (0, 45) or (135, 180) deg from facing -z the
// fitted frustum is wrong: pinned, so a change in the article port shows up.
// Basis is right everywhere. Mutation caught: dropping the z-sign check fails
// the yaw 90 and 120 cases.
TEST(MirrorCamera, ArticleRotationSignLossIsWhereExpected)
{
    auto yawed = [](double deg) {
        double a = deg * 3.14159265358979 / 180;
        vcp::ScenarioParams p;
        p.normal = Vec3d{std::sin(a), 0, -std::cos(a)}; // yaw about y from -z
        p.angle_deg = 10;
        return p;
    };
    for (double deg : {-90.0, -30.0, 90.0, 120.0}) {
        SCOPED_TRACE(deg);
        vcp::MirrorCamera c = vcp::compute_mirror_camera(
            vcp::make_scenario(yawed(deg), vcp::Rotation::article, vcp::Precision::float32));
        expect_fitted(c, 1e-4f);
        EXPECT_EQ(c.rotation_step.y_angle_negated, deg > 0);
    }
    for (double deg : {30.0, 170.0}) {
        SCOPED_TRACE(deg);
        EXPECT_GT(vcp::measure_setup(vcp::make_scenario(yawed(deg), vcp::Rotation::article, vcp::Precision::float32))
                      .corner_px,
                  10.0);
        EXPECT_LT(vcp::measure_setup(vcp::make_scenario(yawed(deg), vcp::Rotation::basis, vcp::Precision::float32))
                      .corner_px,
                  0.05);
    }
}

// The public float steps, called one by one in the article's order (as the
// sample's render_frame does), give bit for bit what compute_mirror_camera
// gives. Mutation caught: the composed pipeline and the step functions drifting
// apart (e.g. a different up or near plane in one of them).
TEST(MirrorSteps, StepByStepEqualsComputeMirrorCamera)
{
    vcp::ScenarioParams p;
    for (vcp::Rotation r : {vcp::Rotation::article, vcp::Rotation::basis}) {
        vcp::MirrorSetupInput in = vcp::make_scenario(p, r, vcp::Precision::float32);
        vcp::MirrorCamera c = vcp::compute_mirror_camera(in);
        ASSERT_EQ(c.status, vcp::MirrorStatus::ok);
        std::vector<D3DXVECTOR3> mirror;
        for (const Vec3d &v : in.mirror) mirror.push_back(vcp::to_d3dx(v));
        D3DXVECTOR3 eye = vcp::to_d3dx(in.eye), world_up(0, 1, 0);
        D3DXPLANE plane = vcp::mirror_plane(mirror);
        D3DXVECTOR3 n(plane.a, plane.b, plane.c);
        D3DXMATRIX reflection = vcp::step2_reflection_matrix(plane);                         // step 2
        D3DXVECTOR3 vcp_pos = vcp::step3_virtual_camera_position(reflection, eye);           // step 3
        vcp::CameraDistance d = vcp::step4_camera_distance(eye, mirror[0], n,                // step 4
                                                           (float)vcp::polygon_plane(mirror).size);
        ASSERT_EQ(d.side, vcp::CameraSide::front);
        vcp::ViewUp up = vcp::choose_view_up(eye, vcp_pos, world_up, vcp::mirror_up_vector(mirror, n));
        vcp::MirrorRotation rot = vcp::step5_rotation(r, mirror, n, eye, vcp_pos, up.up);    // step 5
        D3DXVECTOR3 rvcp = vcp::step6_rotate_vcp(rot.rotation, vcp_pos);                     // step 6
        std::vector<D3DXVECTOR3> cs = vcp::step7_translate_mirror(mirror, rot.rotation, rvcp); // step 7
        vcp::FrustumBox box = vcp::step8_min_max(cs);                                         // step 8
        D3DXMATRIX proj = vcp::step9_projection(box, d.distance, (float)in.far_plane);      // step 9
        D3DXMATRIX view = vcp::step10_view(vcp_pos, eye, up.up);                             // step 10
        EXPECT_TRUE(reflection == c.reflection);
        EXPECT_TRUE(vcp_pos == c.vcp);
        EXPECT_EQ(d.distance, c.distance.distance);
        EXPECT_TRUE(rot.rotation == c.rotation_step.rotation);
        EXPECT_EQ(box.min_x, c.box.min_x);
        EXPECT_EQ(box.max_y, c.box.max_y);
        EXPECT_TRUE(proj == c.projection);
        EXPECT_TRUE(view == c.view);
    }
}

// The defaults are the study's choice (docs/stability.md): basis + camera-relative.
TEST(MirrorCamera, DefaultsAreTheStudysChoice)
{
    vcp::MirrorSetupInput in;
    EXPECT_EQ(in.rotation, vcp::Rotation::basis);
    EXPECT_EQ(in.precision, vcp::Precision::camera_relative);
    vcp::Rotation r;
    vcp::Precision p;
    EXPECT_TRUE(vcp::parse_rotation("article", &r) && r == vcp::Rotation::article);
    EXPECT_TRUE(vcp::parse_precision("camera-relative", &p) && p == vcp::Precision::camera_relative);
    EXPECT_FALSE(vcp::parse_rotation("Basis", &r));
    EXPECT_FALSE(vcp::parse_precision("half", &p));
}

TEST(MirrorCamera, DegenerateAndNonPlanarPolygons)
{
    using S = vcp::MirrorStatus;
    Vec3d eye{0, 1, 0};
    EXPECT_EQ(vcp::compute_mirror_camera(input({{0, 0, 5}, {1, 0, 5}}, eye)).status, S::degenerate_polygon);
    EXPECT_EQ(vcp::compute_mirror_camera(input({{0, 0, 5}, {1, 0, 5}, {2, 0, 5}}, eye)).status, S::degenerate_polygon);
    EXPECT_EQ(vcp::compute_mirror_camera(input({{0, 0, 5}, {0, 0, 5}, {0, 0, 5}}, eye)).status, S::degenerate_polygon);
    EXPECT_EQ(vcp::compute_mirror_camera(input({{0, 0, 5}, {NAN, 0, 5}, {0, 1, 5}}, eye)).status, S::degenerate_polygon);
    std::vector<Vec3d> bent = wall_mirror();
    bent[2].z += 0.01;
    vcp::MirrorCamera c = vcp::compute_mirror_camera(input(bent, eye));
    EXPECT_EQ(c.status, S::non_planar_polygon);
    EXPECT_NE(c.message.find("not planar"), std::string::npos);
    // Within tolerance (1e-4 sizes) it is planar.
    bent[2].z = 5 + 1e-5;
    EXPECT_EQ(vcp::compute_mirror_camera(input(bent, eye)).status, S::ok);
    vcp::MirrorSetupInput far = input(wall_mirror(), {0, 1, 0});
    far.far_plane = 5; // == near
    EXPECT_EQ(vcp::compute_mirror_camera(far).status, S::far_not_beyond_near);
}

// Below kMinFloatExtent float products underflow: fuzz_mirror_setup's finding (a
// 1e-41 mirror at the origin gave status ok with near 1.4e-45 and an infinite
// texture coordinate; regression input tests/fuzz/regressions/fuzz_mirror_setup/).
// Mutation caught: dropping either absolute check returns ok for these.
TEST(MirrorCamera, MirrorsAndDistancesBelowTheFloatFloorAreRefused)
{
    using S = vcp::MirrorStatus;
    for (vcp::Precision p : {vcp::Precision::float32, vcp::Precision::float64, vcp::Precision::camera_relative}) {
        vcp::MirrorSetupInput tiny = input({{0, -2.69049305e-41, 8.96831017e-44}, {0, 2.20003859e-43, 0},
                                            {8.68805048e-44, 0, 0}}, {0, 0, 0});
        tiny.precision = p;
        vcp::MirrorCamera c = vcp::compute_mirror_camera(tiny);
        EXPECT_EQ(c.status, S::degenerate_polygon) << vcp::to_string(p);
        EXPECT_NE(c.message.find("1e-18"), std::string::npos) << c.message;
        // A 1e-9 mirror seen from 1e26: view x projection would overflow float
        // (fuzz_mirror_setup's second finding). Mutation caught: no range check -> ok.
        vcp::MirrorSetupInput huge = input({{-5e-10, -5e-10, 0}, {5e-10, -5e-10, 0}, {5e-10, 5e-10, 0},
                                            {-5e-10, 5e-10, 0}}, {0, 0, 1e26});
        huge.precision = p;
        huge.far_plane = 1e31;
        c = vcp::compute_mirror_camera(huge);
        EXPECT_NE(c.status, S::ok) << vcp::to_string(p);
        EXPECT_TRUE(std::isfinite(vcp::texture_transform(c, 0, 0)._11)) << vcp::to_string(p);
        // (Precision::float32 refuses a 1e-12 mirror already: its float plane has zero area.)
        if (p == vcp::Precision::float32) continue;
        // A 1e-12 mirror seen from 5e-19: beyond the relative in-plane epsilon
        // (1e-7 sizes = 1.4e-19), below the absolute floor.
        vcp::MirrorSetupInput close = input({{-5e-13, -5e-13, 0}, {5e-13, -5e-13, 0}, {5e-13, 5e-13, 0},
                                             {-5e-13, 5e-13, 0}}, {0, 0, 5e-19});
        close.precision = p;
        c = vcp::compute_mirror_camera(close);
        EXPECT_EQ(c.status, S::camera_in_plane) << vcp::to_string(p);
        EXPECT_TRUE(std::isfinite(c.projection._11) && std::isfinite(c.view._11));
        // The same mirror seen from 1e-12 is fine.
        close.eye = {0, 0, 1e-12};
        EXPECT_EQ(vcp::compute_mirror_camera(close).status, S::ok) << vcp::to_string(p);
    }
}

// The three precisions agree near the origin; camera-relative works in
// coordinates relative to the eye. Mutation caught: forgetting to add the
// origin back to vcp_world, or not subtracting it from the mirror.
TEST(MirrorCamera, PrecisionsAgreeNearTheOrigin)
{
    vcp::ScenarioParams p;
    for (vcp::Precision pr : {vcp::Precision::float32, vcp::Precision::float64, vcp::Precision::camera_relative}) {
        vcp::MirrorSetupInput in = vcp::make_scenario(p, vcp::Rotation::basis, pr);
        vcp::MirrorCamera c = vcp::compute_mirror_camera(in);
        expect_fitted(c);
        vcp::ExactMirror e = vcp::exact_mirror(in);
        EXPECT_NEAR(c.vcp_world.x, (double)e.vcp[0], 1e-5);
        EXPECT_NEAR(c.vcp_world.y, (double)e.vcp[1], 1e-5);
        EXPECT_NEAR(c.vcp_world.z, (double)e.vcp[2], 1e-5);
        if (pr == vcp::Precision::camera_relative) EXPECT_EQ(c.origin.x, in.eye.x);
        else EXPECT_EQ(c.origin.x, 0.0);
        // An object drawn with to_setup_space(world) lands where the setup expects it:
        // the world-space mirror centre through the relative world matrix projects
        // inside the virtual camera's frustum.
        D3DXMATRIX world, rel;
        D3DXMatrixTranslation(&world, 0, 0, 0);
        rel = vcp::to_setup_space(world, c.origin);
        D3DXVECTOR3 centre(0, 0, 0), setup;
        D3DXVec3TransformCoord(&setup, &centre, &rel); // the world origin, in setup space
        EXPECT_NEAR(setup.x, -c.origin.x, 1e-6);
        D3DXVECTOR3 mid = (c.mirror[0] + c.mirror[2]) * 0.5f;
        D3DXVECTOR3 q = ndc(c, mid);
        EXPECT_LT(std::fabs(q.x), 1.0f);
        EXPECT_LT(std::fabs(q.y), 1.0f);
    }
}

// Projective texturing: the mirror's corners map to the corners of [0,1]^2 with
// v = 0 at the top; the matrix form equals the per-vertex D3DXVec3Project form;
// the camera-space form equals the world form. Mutations caught: v not flipped
// (v = 0 at the bottom), a missing or doubled half-texel bias.
TEST(MirrorTexture, TransformMapsTheMirrorOntoTheTexture)
{
    vcp::MirrorCamera c = vcp::compute_mirror_camera(input(wall_mirror(), {0.2, 1.4, 1}));
    ASSERT_EQ(c.status, vcp::MirrorStatus::ok);
    D3DXMATRIX t0 = vcp::texture_transform(c, 0, 0), t = vcp::texture_transform(c, 256, 128);
    for (const D3DXVECTOR3 &p : c.mirror) {
        D3DXVECTOR4 h;
        D3DXVec3Transform(&h, &p, &t0);
        float u = h.x / h.w, v = h.y / h.w;
        EXPECT_NEAR(std::min(std::fabs(u), std::fabs(u - 1)), 0.0f, 1e-5f);
        EXPECT_NEAR(std::min(std::fabs(v), std::fabs(v - 1)), 0.0f, 1e-5f);
        // Top of the mirror (y = 2.5) at v = 0.
        EXPECT_NEAR(v, p.y > 2 ? 0.0f : 1.0f, 1e-5f);
        D3DXVec3Transform(&h, &p, &t);
        D3DXVECTOR2 q = vcp::project_to_texture(c, p, 256, 128);
        EXPECT_NEAR(h.x / h.w, q.x, 1e-5f);
        EXPECT_NEAR(h.y / h.w, q.y, 1e-5f);
        EXPECT_NEAR(h.x / h.w - u, 0.5f / 256, 1e-5f);
        EXPECT_NEAR(h.y / h.w - v, 0.5f / 128, 1e-5f);
    }
    D3DXMATRIX real_view;
    D3DXVECTOR3 eye(0.2f, 1.4f, 1), at(0, 1.5f, 5), up(0, 1, 0);
    D3DXMatrixLookAtLH(&real_view, &eye, &at, &up);
    D3DXMATRIX tc = vcp::camera_space_texture_transform(c, real_view, 256, 128);
    for (const D3DXVECTOR3 &p : c.mirror) {
        D3DXVECTOR3 cs;
        D3DXVec3TransformCoord(&cs, &p, &real_view);
        D3DXVECTOR4 a, b;
        D3DXVec3Transform(&a, &cs, &tc);
        D3DXVec3Transform(&b, &p, &t);
        EXPECT_NEAR(a.x / a.w, b.x / b.w, 1e-4f);
        EXPECT_NEAR(a.y / a.w, b.y / b.w, 1e-4f);
    }
}

// Footprint on the real screen: visible, partly visible, off screen, sub-pixel.
TEST(MirrorFootprint, VisibilityAreaAndAutoSize)
{
    std::vector<D3DXVECTOR3> m;
    for (const Vec3d &v : wall_mirror()) m.push_back(vcp::to_d3dx(v));
    D3DXMATRIX view, proj;
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 3, 4.0f / 3, 0.1f, 1e6f);
    auto look = [&](D3DXVECTOR3 eye, D3DXVECTOR3 at) {
        D3DXVECTOR3 up(0, 1, 0);
        D3DXMatrixLookAtLH(&view, &eye, &at, &up);
        return vcp::mirror_footprint(m, view, proj, 800, 600);
    };
    vcp::MirrorFootprint full = look({0, 1.5f, 0}, {0, 1.5f, 5});
    EXPECT_EQ(full.visibility, vcp::Visibility::on_screen);
    EXPECT_GT(full.pixel_area, 1000);
    EXPECT_GE(full.suggested_texture_size, UINT(full.max_x - full.min_x));
    EXPECT_EQ(look({0, 1.5f, 0}, {0, 1.5f, -5}).visibility, vcp::Visibility::off_screen); // behind the camera
    EXPECT_EQ(look({0, 1.5f, 3}, {1, 1.5f, 5}).visibility, vcp::Visibility::partial);
    vcp::MirrorFootprint tiny = look({0, 1.5f, -1e5f}, {0, 1.5f, 5});
    EXPECT_NE(tiny.visibility, vcp::Visibility::off_screen);
    EXPECT_LT(tiny.pixel_area, 1.0);
    EXPECT_EQ(tiny.suggested_texture_size, 1u);
    EXPECT_TRUE(std::isfinite(tiny.pixel_area));
}

// --rt-size auto: the texture's texels per screen pixel along the mirror's own
// axes. A 2 m x 1 m mirror facing the camera at 519.6/100 m, 800 x 600, 60 deg
// vertical fov: 100 px per metre, so 200 x 100 px. Catches: measuring along the
// screen's x/y instead of the mirror's axes (the rolled camera), taking the
// clipped on-screen box instead of the whole mirror (the half-visible one), a
// square or power-of-two size, oversample not applied.
TEST(MirrorFootprint, TextureFitFollowsThePixelDensityAlongTheMirrorsAxes)
{
    const float d = 300.0f / std::tan(D3DX_PI / 6) / 100.0f; // 100 px per metre at this distance
    const std::vector<D3DXVECTOR3> m = {{1, -0.5f, d}, {-1, -0.5f, d}, {-1, 0.5f, d}, {1, 0.5f, d}};
    const D3DXVECTOR3 n(0, 0, -1), up(0, 1, 0);
    D3DXMATRIX proj;
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 3, 4.0f / 3, 0.1f, 100.0f);
    auto fit = [&](D3DXVECTOR3 eye, D3DXVECTOR3 at, D3DXVECTOR3 cam_up, double oversample, UINT max_size = 4096) {
        D3DXMATRIX view;
        D3DXMatrixLookAtLH(&view, &eye, &at, &cam_up);
        return vcp::fit_texture_to_footprint(m, n, up, view, proj, 800, 600, oversample, max_size);
    };
    const vcp::TextureFit one = fit({0, 0, 0}, {0, 0, 1}, up, 1);
    ASSERT_TRUE(one.valid);
    EXPECT_NEAR(one.width, 200.0, 1.0);
    EXPECT_NEAR(one.height, 100.0, 1.0);
    EXPECT_NEAR(one.pixels_x, 200.0, 0.5);
    EXPECT_NEAR(one.texels_per_pixel, 1.0, 0.01);
    EXPECT_GT(one.samples, 500); // the whole 32 x 32 grid is inside the rectangle and on screen
    const vcp::TextureFit four = fit({0, 0, 0}, {0, 0, 1}, up, 4);
    EXPECT_NEAR(four.width, 800.0, 2.0);
    EXPECT_NEAR(four.height, 400.0, 2.0);
    EXPECT_NEAR(four.texels_per_pixel, 4.0, 0.02);
    // A rolled camera sees the mirror just as large along its own axes.
    const vcp::TextureFit rolled = fit({0, 0, 0}, {0, 0, 1}, {std::sin(0.5f), std::cos(0.5f), 0}, 4);
    EXPECT_NEAR(rolled.width, 800.0, 2.0);
    EXPECT_NEAR(rolled.height, 400.0, 2.0);
    // Half of it off screen (the screen is 8 m wide at the mirror; the camera 4 m to the side): the same
    // density, the whole mirror's extent.
    const vcp::TextureFit half = fit({-4, 0, 0}, {-4, 0, 1}, up, 4);
    ASSERT_TRUE(half.valid);
    EXPECT_LT(half.samples, one.samples);
    EXPECT_NEAR(half.width, 800.0, 2.0);
    EXPECT_NEAR(half.height, 400.0, 2.0);
    // Clamped to the largest texture; texels_per_pixel says what the clamp leaves.
    const vcp::TextureFit clamped = fit({0, 0, 0}, {0, 0, 1}, up, 4, 256);
    EXPECT_EQ(clamped.width, 256u);
    EXPECT_EQ(clamped.height, 256u);
    EXPECT_NEAR(clamped.texels_per_pixel, std::sqrt(256.0 / 200 * 256.0 / 100), 0.02);
    // Behind the camera: nothing visible, no size.
    EXPECT_FALSE(fit({0, 0, 0}, {0, 0, -1}, up, 4).valid);
}

} // namespace

// ---- the screen frustum (the renderer's default) ----
namespace {
vcp::MirrorSetupInput screen_input(vcp::Precision p = vcp::Precision::camera_relative)
{
    vcp::MirrorSetupInput in = input(wall_mirror(), Vec3d{0.8, 1.7, -2.5}, vcp::Rotation::basis, p);
    in.frustum = vcp::Frustum::screen;
    in.at = Vec3d{0, 1.2, 5};
    in.fov_y_deg = 60;
    in.width = 640;
    in.height = 480;
    return in;
}
// D3D screen position (pixel centres at integers) of a setup-space point through view x projection.
void screen_of(const D3DXMATRIX &view, const D3DXMATRIX &proj, const D3DXVECTOR3 &p, double w, double h, double *x,
               double *y)
{
    D3DXMATRIX vp;
    D3DXMatrixMultiply(&vp, &view, &proj);
    D3DXVECTOR3 n;
    D3DXVec3TransformCoord(&n, &p, &vp);
    *x = (n.x + 1) * 0.5 * w;
    *y = (1 - n.y) * 0.5 * h;
}
} // namespace

// The crop maps screen pixel (x, y) to texture pixel (x - x0, y - y0) exactly:
// a point's texture position through the mirrored camera equals its screen
// position through the real camera minus the rectangle's corner (the point is
// on the mirror, so the reflection leaves it). The rectangle holds the whole
// mirror with a margin and has even edges. Mutations caught: crop scale or
// offset wrong (positions off by pixels), the reflection missing from the
// view (det +1), the clip plane not requested.
TEST(MirrorScreenFrustum, CropMapsScreenPixelsOntoTexels)
{
    const vcp::MirrorCamera c = vcp::compute_mirror_camera(screen_input());
    ASSERT_EQ(c.status, vcp::MirrorStatus::ok) << c.message;
    EXPECT_EQ(c.frustum, vcp::Frustum::screen);
    EXPECT_TRUE(c.mirrored);
    EXPECT_TRUE(c.clip_at_plane);
    const D3DXMATRIX &m = c.view; // the 3x3's determinant: -1 (a reflection)
    const double det = m._11 * (double(m._22) * m._33 - double(m._23) * m._32) -
                       m._12 * (double(m._21) * m._33 - double(m._23) * m._31) +
                       m._13 * (double(m._21) * m._32 - double(m._22) * m._31);
    EXPECT_NEAR(det, -1.0, 1e-5);
    const vcp::ScreenRect &r = c.rect;
    EXPECT_EQ(r.x0 % 2, 0);
    EXPECT_EQ(r.y0 % 2, 0);
    EXPECT_EQ(r.x1 % 2, 0);
    EXPECT_EQ(r.y1 % 2, 0);
    for (const D3DXVECTOR3 &p : c.mirror) {
        double sx, sy, tx, ty;
        screen_of(c.real_view, c.real_projection, p, 640, 480, &sx, &sy);
        screen_of(c.view, c.projection, p, r.width(), r.height(), &tx, &ty);
        EXPECT_NEAR(tx, sx - r.x0, 2e-3) << "vertex " << p.x << "," << p.y << "," << p.z;
        EXPECT_NEAR(ty, sy - r.y0, 2e-3);
        EXPECT_GE(sx, r.x0 + 1.0); // the margin
        EXPECT_LE(sx, r.x1 - 2.0);
        EXPECT_GE(sy, r.y0 + 1.0);
        EXPECT_LE(sy, r.y1 - 2.0);
    }
    // The draw camera is the mapping camera unless a variation says otherwise.
    for (int i = 0; i < 16; ++i) {
        EXPECT_EQ(c.draw_view.m[i / 4][i % 4], c.view.m[i / 4][i % 4]);
        EXPECT_EQ(c.draw_projection.m[i / 4][i % 4], c.projection.m[i / 4][i % 4]);
    }
}

// The camera-space texture transform sends a mirror point (real camera space)
// to u = (x - x0 + 0.5) / width: its texel's centre. Mutation caught: the
// half-texel bias dropped or doubled, the crop offset wrong.
TEST(MirrorScreenFrustum, TextureTransformHitsTexelCentres)
{
    const vcp::MirrorCamera c = vcp::compute_mirror_camera(screen_input());
    ASSERT_EQ(c.status, vcp::MirrorStatus::ok);
    const UINT w = c.rect.width(), h = c.rect.height();
    const D3DXMATRIX t = vcp::camera_space_texture_transform(c, c.real_view, w, h);
    for (const D3DXVECTOR3 &p : c.mirror) {
        D3DXVECTOR3 cam;
        D3DXVec3TransformCoord(&cam, &p, &c.real_view);
        D3DXVECTOR4 q;
        D3DXVec3Transform(&q, &cam, &t);
        double sx, sy;
        screen_of(c.real_view, c.real_projection, p, 640, 480, &sx, &sy);
        EXPECT_NEAR(q.x / q.w * w, sx - c.rect.x0 + 0.5, 2e-3);
        EXPECT_NEAR(q.y / q.w * h, sy - c.rect.y0 + 0.5, 2e-3);
    }
}

// The variations are parameters: the crop error moves the mapping (not the
// drawing) by exactly one pixel, no_clip_plane drops the clip, and a mirror
// off screen is its own status. Precisions agree on the rectangle.
TEST(MirrorScreenFrustum, VariationsOffScreenAndPrecisions)
{
    vcp::MirrorSetupInput in = screen_input();
    in.variation.crop_error_px = 1;
    in.variation.no_clip_plane = true;
    const vcp::MirrorCamera c = vcp::compute_mirror_camera(in), ok = vcp::compute_mirror_camera(screen_input());
    ASSERT_EQ(c.status, vcp::MirrorStatus::ok);
    EXPECT_FALSE(c.clip_at_plane);
    double x0, y0, x1, y1;
    screen_of(c.view, c.projection, c.mirror[0], c.rect.width(), c.rect.height(), &x1, &y1);
    screen_of(c.draw_view, c.draw_projection, c.mirror[0], c.rect.width(), c.rect.height(), &x0, &y0);
    EXPECT_NEAR(x0 - x1, 1.0, 1e-3);
    EXPECT_NEAR(y0 - y1, 0.0, 1e-3);
    EXPECT_EQ(c.rect.x0, ok.rect.x0);
    vcp::MirrorSetupInput away = screen_input();
    away.at = Vec3d{0.8, 1.7, -10}; // looking away from the mirror
    const vcp::MirrorCamera a = vcp::compute_mirror_camera(away);
    EXPECT_EQ(a.status, vcp::MirrorStatus::off_screen);
    EXPECT_FALSE(a.message.empty());
    for (vcp::Precision p : {vcp::Precision::float32, vcp::Precision::float64}) {
        const vcp::MirrorCamera q = vcp::compute_mirror_camera(screen_input(p));
        ASSERT_EQ(q.status, vcp::MirrorStatus::ok);
        EXPECT_EQ(q.rect.x0, ok.rect.x0);
        EXPECT_EQ(q.rect.x1, ok.rect.x1);
        EXPECT_EQ(q.rect.y0, ok.rect.y0);
        EXPECT_EQ(q.rect.y1, ok.rect.y1);
    }
}

// The real camera's near plane has the same floor as the fitted frustum's
// camera distance (kMinFloatExtent): found by fuzz_mirror_setup, a denormal
// near (8e-45) passed "near > 0" and a point just in front of it projected to
// inf. Mutation caught: the guard back at "real_near > 0" (the 1e-40 case
// comes back ok).
TEST(MirrorScreenFrustum, RealNearBelowFloatFloorIsRefused)
{
    for (float near_plane : {1e-40f, 8.4e-45f, 1e-19f, 0.0f, -1.0f}) {
        vcp::MirrorSetupInput in = screen_input();
        in.real_near = near_plane;
        const vcp::MirrorCamera c = vcp::compute_mirror_camera(in);
        EXPECT_EQ(c.status, vcp::MirrorStatus::degenerate_polygon) << near_plane;
        EXPECT_NE(c.message.find("1e-18 <= near < far"), std::string::npos) << c.message;
    }
    vcp::MirrorSetupInput in = screen_input();
    in.real_near = 1e-18f;
    EXPECT_EQ(vcp::compute_mirror_camera(in).status, vcp::MirrorStatus::ok);
}
