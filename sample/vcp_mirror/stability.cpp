// stability.cpp - exact reference and error metrics for the mirror setup (see stability.h).
// Written from first principles in long double, on purpose without the step
// functions, D3DX or the V3/M4 helpers of mirror_camera.cpp.
#include "stability.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace vcp {
namespace {

using L = long double;
struct X3 {
    L v[3];
};
X3 x3(const Vec3d &a) { return X3{{a.x, a.y, a.z}}; }
X3 operator-(const X3 &a, const X3 &b) { return X3{{a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2]}}; }
X3 operator+(const X3 &a, const X3 &b) { return X3{{a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2]}}; }
X3 operator*(L s, const X3 &a) { return X3{{s * a.v[0], s * a.v[1], s * a.v[2]}}; }
L dotl(const X3 &a, const X3 &b) { return a.v[0] * b.v[0] + a.v[1] * b.v[1] + a.v[2] * b.v[2]; }
X3 crossl(const X3 &a, const X3 &b)
{
    return X3{{a.v[1] * b.v[2] - a.v[2] * b.v[1], a.v[2] * b.v[0] - a.v[0] * b.v[2], a.v[0] * b.v[1] - a.v[1] * b.v[0]}};
}
L lenl(const X3 &a) { return std::sqrt(dotl(a, a)); }
X3 unitl(const X3 &a)
{
    L n = lenl(a);
    return n > 0 ? (1 / n) * a : a;
}

// Homogeneous point (p, 1) times a float D3D matrix, in long double.
void apply(const X3 &p, const D3DXMATRIX &m, L out[4])
{
    for (int c = 0; c < 4; ++c) out[c] = p.v[0] * m.m[0][c] + p.v[1] * m.m[1][c] + p.v[2] * m.m[2][c] + m.m[3][c];
}
void apply4(const L in[4], const D3DXMATRIX &m, L out[4])
{
    for (int c = 0; c < 4; ++c)
        out[c] = in[0] * m.m[0][c] + in[1] * m.m[1][c] + in[2] * m.m[2][c] + in[3] * m.m[3][c];
}
// NDC (x, y) of a world point through the computed camera (origin subtracted exactly).
void computed_ndc(const MirrorCamera &cam, const X3 &world, L ndc[2])
{
    X3 rel = world - x3(cam.origin);
    L v[4], c[4];
    apply(rel, cam.view, v);
    apply4(v, cam.projection, c);
    ndc[0] = c[0] / c[3];
    ndc[1] = c[1] / c[3];
}

bool finite_m(const D3DXMATRIX &m)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (!std::isfinite(m.m[i][j])) return false;
    return true;
}
bool finite_v(const D3DXVECTOR3 &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

std::vector<Vec3d> make_rect_mirror(const Vec3d &center, const Vec3d &normal, double width, double height,
                                    const Vec3d &world_up)
{
    X3 n = unitl(x3(normal)), up = unitl(x3(world_up));
    X3 x = crossl(up, n);
    if (lenl(x) < 1e-4L) { // horizontal mirror: world x projected into the plane
        X3 wx{{1, 0, 0}};
        x = wx - dotl(wx, n) * n;
        if (lenl(x) < 1e-4L) x = X3{{0, 0, 1}} - n.v[2] * n;
    }
    x = unitl(x);
    X3 y = crossl(n, x);
    X3 c = x3(center);
    L hw = L(width) / 2, hh = L(height) / 2;
    // v0 -> v1 along +x (the virtual camera's left-to-right); (v1-v0)x(v2-v0) = +n.
    X3 v[4] = {c - hw * x - hh * y, c + hw * x - hh * y, c + hw * x + hh * y, c - hw * x + hh * y};
    std::vector<Vec3d> out;
    for (const X3 &p : v) out.push_back(Vec3d{double(p.v[0]), double(p.v[1]), double(p.v[2])});
    return out;
}

MirrorSetupInput make_scenario(const ScenarioParams &p, Rotation rotation, Precision precision)
{
    MirrorSetupInput in;
    Vec3d c{p.offset, p.offset, p.offset};
    in.mirror = make_rect_mirror(c, p.normal, p.size, p.size, p.world_up);
    X3 n = unitl(x3(p.normal));
    X3 t = unitl(x3(in.mirror[1]) - x3(in.mirror[0]));
    L th = L(p.angle_deg) * 3.14159265358979323846264338327950288L / 180;
    L dist = L(p.distance) * L(p.size);
    X3 eye = x3(c) + dist * (std::cos(th) * n + std::sin(th) * t);
    in.eye = Vec3d{double(eye.v[0]), double(eye.v[1]), double(eye.v[2])};
    in.world_up = p.world_up;
    in.far_plane = double(dist * std::cos(th)) * p.far_over_near;
    in.rotation = rotation;
    in.precision = precision;
    return in;
}

ExactMirror exact_mirror(const MirrorSetupInput &input, int fallback)
{
    ExactMirror e;
    const std::vector<Vec3d> &m = input.mirror;
    if (m.size() < 3) return e;
    std::vector<X3> v;
    for (const Vec3d &p : m) v.push_back(x3(p));
    // Newell, relative to v0.
    X3 n{{0, 0, 0}}, lo = v[0], hi = v[0];
    for (size_t i = 0; i < v.size(); ++i) {
        n = n + crossl(v[i] - v[0], v[(i + 1) % v.size()] - v[0]);
        for (int k = 0; k < 3; ++k) {
            lo.v[k] = std::min(lo.v[k], v[i].v[k]);
            hi.v[k] = std::max(hi.v[k], v[i].v[k]);
        }
    }
    if (!(lenl(n) > 0)) return e;
    n = unitl(n);
    e.size = lenl(hi - lo);
    X3 eye = x3(input.eye);
    e.distance = dotl(eye - v[0], n);
    if (!(e.distance > 0)) return e;
    X3 vcp = eye - (2 * e.distance) * n;
    X3 up = unitl(x3(input.world_up));
    if (fallback == 1 || (fallback < 0 && lenl(crossl(up, n)) < L(kUpParallelSine))) {
        X3 edge = v[1] - v[0];
        up = unitl(crossl(n, unitl(edge)));
    }
    X3 x = unitl(crossl(up, n));
    X3 y = crossl(n, x);
    for (int k = 0; k < 3; ++k) {
        e.normal[k] = n.v[k];
        e.vcp[k] = vcp.v[k];
        e.axis[0][k] = x.v[k];
        e.axis[1][k] = y.v[k];
        e.axis[2][k] = n.v[k];
    }
    e.min_x = e.min_y = std::numeric_limits<L>::infinity();
    e.max_x = e.max_y = -std::numeric_limits<L>::infinity();
    for (const X3 &p : v) {
        X3 q = p - vcp;
        L cx = dotl(q, x) * e.distance / dotl(q, n), cy = dotl(q, y) * e.distance / dotl(q, n);
        e.min_x = std::min(e.min_x, cx);
        e.max_x = std::max(e.max_x, cx);
        e.min_y = std::min(e.min_y, cy);
        e.max_y = std::max(e.max_y, cy);
    }
    e.valid = true;
    return e;
}

SetupError measure_setup(const MirrorSetupInput &input, UINT width, UINT height)
{
    SetupError err;
    MirrorCamera cam = compute_mirror_camera(input);
    err.status = cam.status;
    err.finite = finite_m(cam.view) && finite_m(cam.projection) && finite_m(cam.reflection) &&
                 finite_m(cam.rotation_step.rotation) && finite_v(cam.vcp) && finite_v(cam.rotated_vcp) &&
                 std::isfinite(cam.distance.distance) && std::isfinite(cam.vcp_world.x) &&
                 std::isfinite(cam.vcp_world.y) && std::isfinite(cam.vcp_world.z);
    for (const D3DXVECTOR3 &p : cam.camera_space_mirror) err.finite = err.finite && finite_v(p);
    ExactMirror e = exact_mirror(input, cam.status == MirrorStatus::ok ? int(cam.up.fallback) : -1);
    if (cam.status != MirrorStatus::ok || !e.valid) {
        const double inf = std::numeric_limits<double>::infinity();
        err.vcp_error = err.corner_px = err.reflection_px = (cam.status == MirrorStatus::ok) != e.valid ? inf : 0;
        return err;
    }
    const L hw = L(width) / 2, hh = L(height) / 2;
    X3 vcp{{e.vcp[0], e.vcp[1], e.vcp[2]}};
    X3 ax[3];
    for (int k = 0; k < 3; ++k) ax[k] = X3{{e.axis[k][0], e.axis[k][1], e.axis[k][2]}};

    // Centre of projection of the computed view: c * R + t = 0, R the 3x3 block.
    {
        const D3DXMATRIX &v = cam.view;
        L r[3][3], t[3];
        for (int i = 0; i < 3; ++i) {
            t[i] = v.m[3][i];
            for (int j = 0; j < 3; ++j) r[i][j] = v.m[i][j];
        }
        // Solve c R = -t  <=>  R^T c^T = -t^T (Cramer).
        L a[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) a[i][j] = r[j][i];
        auto det3 = [](L m[3][3]) {
            return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                   m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        };
        L det = det3(a);
        X3 c{{0, 0, 0}};
        for (int k = 0; k < 3; ++k) {
            L b[3][3];
            std::memcpy(b, a, sizeof b);
            for (int i = 0; i < 3; ++i) b[i][k] = -t[i];
            c.v[k] = det3(b) / det;
        }
        c = c + x3(cam.origin);
        err.vcp_error = double(lenl(c - vcp) / e.size);
    }
    // Corners: computed NDC against the exact fitted frustum's NDC.
    for (const Vec3d &p : input.mirror) {
        X3 q = x3(p) - vcp;
        L z = dotl(q, ax[2]);
        L px = dotl(q, ax[0]) * e.distance / z, py = dotl(q, ax[1]) * e.distance / z;
        L ex = (2 * px - (e.min_x + e.max_x)) / (e.max_x - e.min_x);
        L ey = (2 * py - (e.min_y + e.max_y)) / (e.max_y - e.min_y);
        L ndc[2];
        computed_ndc(cam, x3(p), ndc);
        err.corner_px = std::max(err.corner_px, double(std::max(std::fabs(ndc[0] - ex) * hw, std::fabs(ndc[1] - ey) * hh)));
    }
    // Reflection: a point P seen in the mirror at M must have M's texture position.
    X3 centroid{{0, 0, 0}};
    for (const Vec3d &p : input.mirror) centroid = centroid + (L(1) / L(input.mirror.size())) * x3(p);
    std::vector<X3> points{centroid};
    for (const Vec3d &p : input.mirror) points.push_back(centroid + L(0.8) * (x3(p) - centroid));
    for (const X3 &m : points) {
        X3 ray = unitl(m - vcp);
        for (L s : {L(0.5), L(5)}) {
            X3 p = m + (s * e.size) * ray;
            L a[2], b[2];
            computed_ndc(cam, m, a);
            computed_ndc(cam, p, b);
            err.reflection_px =
                std::max(err.reflection_px, double(std::max(std::fabs(a[0] - b[0]) * hw, std::fabs(a[1] - b[1]) * hh)));
        }
    }
    if (!std::isfinite(err.corner_px) || !std::isfinite(err.reflection_px) || !std::isfinite(err.vcp_error))
        err.finite = false;
    return err;
}

const char *to_string(DepthFormat f)
{
    switch (f) {
    case DepthFormat::d16: return "D16";
    case DepthFormat::d24: return "D24";
    case DepthFormat::d32f: return "D32F";
    case DepthFormat::d32f_reversed: return "D32F reversed-Z";
    }
    return "?";
}

double z_fight_rate(DepthFormat format, double near_plane, double far_plane, double separation, double depth_range,
                    int samples)
{
    const bool reversed = format == DepthFormat::d32f_reversed;
    D3DXMATRIX proj;
    // Reversed-Z: near and far swapped in the projection (depth 1 at near), GREATER test.
    if (reversed) D3DXMatrixPerspectiveOffCenterLH(&proj, -1, 1, -1, 1, (float)far_plane, (float)near_plane);
    else D3DXMatrixPerspectiveOffCenterLH(&proj, -1, 1, -1, 1, (float)near_plane, (float)far_plane);
    const float m22 = proj._33, m32 = proj._43;
    auto window_depth = [&](double z) -> double {
        float zf = (float)z;
        volatile float clip = zf * m22; // no FMA: separate float ops, like the GPU's mul + add
        clip = clip + m32;
        float d = clip / zf;
        d = std::min(1.0f, std::max(0.0f, d));
        switch (format) {
        case DepthFormat::d16: return std::nearbyint(double(d) * 65535.0);
        case DepthFormat::d24: return std::nearbyint(double(d) * 16777215.0);
        default: return double(d);
        }
    };
    // Surfaces between near and far only.
    depth_range = std::min(depth_range, far_plane - near_plane - separation);
    if (!(depth_range > 0) || samples <= 0) return 0;
    int fights = 0;
    for (int i = 0; i < samples; ++i) {
        double z = near_plane + depth_range * (i + 0.5) / samples;
        double a = window_depth(z), b = window_depth(z + separation);
        bool nearer_wins = reversed ? a > b : a < b;
        if (!nearer_wins) ++fights;
    }
    return double(fights) / samples;
}

} // namespace vcp
