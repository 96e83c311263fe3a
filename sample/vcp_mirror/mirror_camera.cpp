// mirror_camera.cpp - steps 2-10 of the article's VCP mirror (see mirror_camera.h).
//
// The steps are written once, as templates over the scalar: float runs the D3DX
// calls the article uses (D3DXMatrixReflect, D3DXVec3TransformCoord,
// D3DXMatrixRotationX/Y, D3DXMatrixPerspectiveOffCenterLH, D3DXMatrixLookAtLH);
// double runs the same formulas (reference/d3dx-behaviour.md) in double.
#include "mirror_camera.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <utility>

namespace vcp {
namespace {

template <class T> struct V3 {
    T x, y, z;
};
template <class T> struct M4 {
    T m[4][4];
};
template <class T> struct P4 {
    T a, b, c, d;
};

template <class T> V3<T> sub(V3<T> a, V3<T> b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> T dot(V3<T> a, V3<T> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> V3<T> cross(V3<T> a, V3<T> b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T> T length(V3<T> a) { return std::sqrt(dot(a, a)); }

// ---- float: the D3DX calls ----
D3DXVECTOR3 dx(V3<float> v) { return D3DXVECTOR3(v.x, v.y, v.z); }
V3<float> fv(const D3DXVECTOR3 &v) { return {v.x, v.y, v.z}; }
M4<float> fm(const D3DXMATRIX &m)
{
    M4<float> r;
    std::memcpy(r.m, m.m, sizeof r.m);
    return r;
}
D3DXMATRIX dxm(const M4<float> &m)
{
    D3DXMATRIX r;
    std::memcpy(r.m, m.m, sizeof r.m);
    return r;
}

V3<float> normalize(V3<float> v)
{
    D3DXVECTOR3 in = dx(v), out;
    D3DXVec3Normalize(&out, &in);
    return fv(out);
}
M4<float> reflect(P4<float> p)
{
    D3DXPLANE plane(p.a, p.b, p.c, p.d);
    D3DXMATRIX m;
    D3DXMatrixReflect(&m, &plane);
    return fm(m);
}
V3<float> transform_coord(V3<float> v, const M4<float> &m)
{
    D3DXVECTOR3 in = dx(v), out;
    D3DXMATRIX mm = dxm(m);
    D3DXVec3TransformCoord(&out, &in, &mm);
    return fv(out);
}
V3<float> transform_normal(V3<float> v, const M4<float> &m)
{
    D3DXVECTOR3 in = dx(v), out;
    D3DXMATRIX mm = dxm(m);
    D3DXVec3TransformNormal(&out, &in, &mm);
    return fv(out);
}
M4<float> rotation_x(float a)
{
    D3DXMATRIX m;
    D3DXMatrixRotationX(&m, a);
    return fm(m);
}
M4<float> rotation_y(float a)
{
    D3DXMATRIX m;
    D3DXMatrixRotationY(&m, a);
    return fm(m);
}
M4<float> multiply(const M4<float> &a, const M4<float> &b)
{
    D3DXMATRIX ma = dxm(a), mb = dxm(b), out;
    D3DXMatrixMultiply(&out, &ma, &mb);
    return fm(out);
}
M4<float> look_at_lh(V3<float> eye, V3<float> at, V3<float> up)
{
    D3DXVECTOR3 e = dx(eye), a = dx(at), u = dx(up);
    D3DXMATRIX m;
    D3DXMatrixLookAtLH(&m, &e, &a, &u);
    return fm(m);
}
M4<float> off_center_lh(float l, float r, float b, float t, float zn, float zf)
{
    D3DXMATRIX m;
    D3DXMatrixPerspectiveOffCenterLH(&m, l, r, b, t, zn, zf);
    return fm(m);
}

// ---- double: the same formulas ----
V3<double> normalize(V3<double> v)
{
    double len = length(v);
    if (len == 0) return {0, 0, 0};
    return {v.x / len, v.y / len, v.z / len};
}
M4<double> identity_d()
{
    M4<double> m{};
    for (int i = 0; i < 4; ++i) m.m[i][i] = 1;
    return m;
}
M4<double> reflect(P4<double> p)
{
    double len = std::sqrt(p.a * p.a + p.b * p.b + p.c * p.c);
    if (len == 0) return identity_d();
    double n[3] = {p.a / len, p.b / len, p.c / len}, d = p.d / len;
    M4<double> m{};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m.m[i][j] = (i == j ? 1.0 : 0.0) - 2 * n[i] * n[j];
        m.m[3][i] = -2 * d * n[i];
    }
    m.m[3][3] = 1;
    return m;
}
V3<double> transform_coord(V3<double> v, const M4<double> &m)
{
    double x = v.x * m.m[0][0] + v.y * m.m[1][0] + v.z * m.m[2][0] + m.m[3][0];
    double y = v.x * m.m[0][1] + v.y * m.m[1][1] + v.z * m.m[2][1] + m.m[3][1];
    double z = v.x * m.m[0][2] + v.y * m.m[1][2] + v.z * m.m[2][2] + m.m[3][2];
    double w = v.x * m.m[0][3] + v.y * m.m[1][3] + v.z * m.m[2][3] + m.m[3][3];
    return {x / w, y / w, z / w};
}
V3<double> transform_normal(V3<double> v, const M4<double> &m)
{
    return {v.x * m.m[0][0] + v.y * m.m[1][0] + v.z * m.m[2][0],
            v.x * m.m[0][1] + v.y * m.m[1][1] + v.z * m.m[2][1],
            v.x * m.m[0][2] + v.y * m.m[1][2] + v.z * m.m[2][2]};
}
M4<double> rotation_x(double a)
{
    M4<double> m = identity_d();
    m.m[1][1] = std::cos(a);
    m.m[1][2] = std::sin(a);
    m.m[2][1] = -std::sin(a);
    m.m[2][2] = std::cos(a);
    return m;
}
M4<double> rotation_y(double a)
{
    M4<double> m = identity_d();
    m.m[0][0] = std::cos(a);
    m.m[0][2] = -std::sin(a);
    m.m[2][0] = std::sin(a);
    m.m[2][2] = std::cos(a);
    return m;
}
M4<double> multiply(const M4<double> &a, const M4<double> &b)
{
    M4<double> r{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) r.m[i][j] += a.m[i][k] * b.m[k][j];
    return r;
}
M4<double> look_at_lh(V3<double> eye, V3<double> at, V3<double> up)
{
    V3<double> z = normalize(sub(at, eye));
    V3<double> x = cross(up, z);
    V3<double> y = cross(z, x);
    x = normalize(x);
    y = normalize(y);
    M4<double> m{};
    const V3<double> axes[3] = {x, y, z};
    for (int c = 0; c < 3; ++c) {
        m.m[0][c] = axes[c].x;
        m.m[1][c] = axes[c].y;
        m.m[2][c] = axes[c].z;
        m.m[3][c] = -dot(axes[c], eye);
    }
    m.m[3][3] = 1;
    return m;
}
M4<double> off_center_lh(double l, double r, double b, double t, double zn, double zf)
{
    M4<double> m{};
    m.m[0][0] = 2 * zn / (r - l);
    m.m[1][1] = 2 * zn / (t - b);
    m.m[2][0] = (l + r) / (l - r);
    m.m[2][1] = (t + b) / (b - t);
    m.m[2][2] = zf / (zf - zn);
    m.m[2][3] = 1;
    m.m[3][2] = zn * zf / (zn - zf);
    return m;
}

template <class T> T clamp_unit(T v) { return std::max(T(-1), std::min(T(1), v)); }

// ---- the steps, once ----
template <class T> struct Plane {
    bool valid;
    V3<T> normal;
    P4<T> plane;
    T size;
};
// Newell's normal relative to v0, in the working precision.
template <class T> Plane<T> plane_of(const std::vector<V3<T>> &v)
{
    Plane<T> p{};
    if (v.size() < 3) return p;
    V3<T> n{0, 0, 0}, lo = v[0], hi = v[0];
    for (size_t i = 0; i < v.size(); ++i) {
        V3<T> a = sub(v[i], v[0]), b = sub(v[(i + 1) % v.size()], v[0]);
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
        lo = {std::min(lo.x, v[i].x), std::min(lo.y, v[i].y), std::min(lo.z, v[i].z)};
        hi = {std::max(hi.x, v[i].x), std::max(hi.y, v[i].y), std::max(hi.z, v[i].z)};
    }
    p.size = length(sub(hi, lo));
    // Newell's sum equals sum(a x b) = 2*area*normal; for a triangle it is
    // (v1-v0)x(v2-v0): out of the face wound clockwise as seen from the front.
    T len = length(n);
    if (!(len > 0) || !std::isfinite(len) || !(p.size > 0)) return p;
    p.normal = normalize(n);
    p.plane = {p.normal.x, p.normal.y, p.normal.z, -dot(p.normal, v[0])};
    p.valid = true;
    return p;
}

template <class T> V3<T> first_edge(const std::vector<V3<T>> &v)
{
    for (size_t i = 0; i + 1 < v.size(); ++i) {
        V3<T> e = sub(v[i + 1], v[i]);
        if (length(e) > 0) return normalize(e);
    }
    return {1, 0, 0};
}

template <class T> struct Steps {
    M4<T> reflection;
    V3<T> vcp;
    T distance;
    CameraSide side;
    V3<T> up;
    bool up_fallback;
    M4<T> rotation;
    T angle_x, angle_y;
    bool negated;
    V3<T> rotated_vcp;
    std::vector<V3<T>> camera_space;
    T min_x, max_x, min_y, max_y;
    M4<T> projection;
    M4<T> view;
    T far_plane;
};

// Step 2.
template <class T> M4<T> s2_reflection(P4<T> plane) { return reflect(plane); }
// Step 3.
template <class T> V3<T> s3_vcp(const M4<T> &reflection, V3<T> eye) { return transform_coord(eye, reflection); }
// Step 4.
template <class T> CameraSide s4_side(T d, T size)
{
    if (std::fabs(d) < T(kInPlaneEpsilon) * size) return CameraSide::in_plane;
    return d < 0 ? CameraSide::behind : CameraSide::front;
}
template <class T> T s4_distance(V3<T> eye, V3<T> vertex, V3<T> n) { return dot(sub(eye, vertex), n); }
// Shared up of steps 5 (basis) and 10.
template <class T> V3<T> s_up(V3<T> eye, V3<T> vcp, V3<T> world_up, V3<T> mirror_up, bool *fallback)
{
    V3<T> dir = normalize(sub(eye, vcp));
    V3<T> c = cross(normalize(world_up), dir);
    *fallback = !(length(c) >= T(kUpParallelSine));
    return *fallback ? mirror_up : world_up;
}
// Step 5, the article's way.
template <class T> void s5_article(const std::vector<V3<T>> &mirror, V3<T> n, Steps<T> *s)
{
    V3<T> left_to_right = first_edge(mirror);
    V3<T> mirror_up = normalize(cross(n, left_to_right));
    // acos of dot products with the axes (clamped: |dot| may round above 1).
    s->angle_x = std::acos(clamp_unit(mirror_up.y));    // mirror up . y axis
    s->angle_y = std::acos(clamp_unit(left_to_right.x)); // left-to-right . x axis (the text says y: wrong)
    s->rotation = multiply(rotation_y(s->angle_y), rotation_x(s->angle_x));
    s->negated = false;
    // The z-sign check: the virtual camera must face +z.
    if (transform_normal(n, s->rotation).z < 0) {
        s->angle_y = -s->angle_y;
        s->rotation = multiply(rotation_y(s->angle_y), rotation_x(s->angle_x));
        s->negated = true;
    }
}
// Step 5, the basis way: the rotation of LookAt(0, eye - vcp, up).
template <class T> M4<T> s5_basis(V3<T> eye, V3<T> vcp, V3<T> up)
{
    return look_at_lh(V3<T>{0, 0, 0}, sub(eye, vcp), up);
}
// Step 6.
template <class T> V3<T> s6_rotate(const M4<T> &rotation, V3<T> vcp) { return transform_coord(vcp, rotation); }
// Step 7.
template <class T>
std::vector<V3<T>> s7_translate(const std::vector<V3<T>> &mirror, const M4<T> &rotation, V3<T> rotated_vcp)
{
    std::vector<V3<T>> out;
    for (const V3<T> &v : mirror) out.push_back(sub(transform_coord(v, rotation), rotated_vcp));
    return out;
}
// Step 8.
template <class T> void s8_min_max(const std::vector<V3<T>> &cs, Steps<T> *s)
{
    s->min_x = s->max_x = cs[0].x;
    s->min_y = s->max_y = cs[0].y;
    for (const V3<T> &v : cs) {
        s->min_x = std::min(s->min_x, v.x);
        s->max_x = std::max(s->max_x, v.x);
        s->min_y = std::min(s->min_y, v.y);
        s->max_y = std::max(s->max_y, v.y);
    }
}
// Step 9.
template <class T> M4<T> s9_projection(const Steps<T> &s, T zn, T zf)
{
    return off_center_lh(s.min_x, s.max_x, s.min_y, s.max_y, zn, zf);
}
// Step 10.
template <class T> M4<T> s10_view(V3<T> vcp, V3<T> eye, V3<T> up) { return look_at_lh(vcp, eye, up); }

template <class T>
MirrorStatus run_steps(const std::vector<V3<T>> &mirror, V3<T> eye, V3<T> world_up, T far_plane, bool far_beyond_near,
                       Rotation rotation, const Plane<T> *given_plane, Plane<T> *plane_out, Steps<T> *s,
                       std::string *message)
{
    Plane<T> plane = given_plane ? *given_plane : plane_of(mirror);
    *plane_out = plane;
    if (!plane.valid) {
        *message = "compute_mirror_camera(): the mirror polygon has zero area in this precision";
        return MirrorStatus::degenerate_polygon;
    }
    s->reflection = s2_reflection(plane.plane);                       // step 2
    s->vcp = s3_vcp(s->reflection, eye);                               // step 3
    s->distance = s4_distance(eye, mirror[0], plane.normal);           // step 4
    s->side = s4_side(s->distance, plane.size);
    if (s->side == CameraSide::in_plane) {
        *message = "compute_mirror_camera(): the camera lies in the mirror plane; steps 5-11 skipped";
        return MirrorStatus::camera_in_plane;
    }
    if (s->side == CameraSide::behind) {
        *message = "compute_mirror_camera(): the camera is behind the mirror; steps 5-11 skipped";
        return MirrorStatus::camera_behind;
    }
    if (far_beyond_near) far_plane = s->distance + far_plane; // as deep as the real view reaches
    s->far_plane = far_plane;
    if (!(far_plane > s->distance)) {
        *message = "compute_mirror_camera(): far plane not beyond the near plane (camera distance)";
        return MirrorStatus::far_not_beyond_near;
    }
    V3<T> mirror_up = normalize(cross(plane.normal, first_edge(mirror)));
    s->up = s_up(eye, s->vcp, world_up, mirror_up, &s->up_fallback);
    if (rotation == Rotation::article) {                                // step 5
        s5_article(mirror, plane.normal, s);
    } else {
        s->rotation = s5_basis(eye, s->vcp, s->up);
        s->angle_x = s->angle_y = 0;
        s->negated = false;
    }
    s->rotated_vcp = s6_rotate(s->rotation, s->vcp);                  // step 6
    s->camera_space = s7_translate(mirror, s->rotation, s->rotated_vcp); // step 7
    s8_min_max(s->camera_space, s);                                   // step 8
    if (!(s->max_x > s->min_x) || !(s->max_y > s->min_y)) {
        *message = "compute_mirror_camera(): the mirror collapses to a line in the virtual camera's view";
        return MirrorStatus::degenerate_polygon;
    }
    s->projection = s9_projection(*s, s->distance, far_plane);        // step 9
    s->view = s10_view(s->vcp, eye, s->up);                           // step 10
    return MirrorStatus::ok;
}

template <class T> V3<T> v3(const Vec3d &v) { return {T(v.x), T(v.y), T(v.z)}; }
template <class T> D3DXVECTOR3 to_dx(V3<T> v) { return D3DXVECTOR3(float(v.x), float(v.y), float(v.z)); }
template <class T> D3DXMATRIX to_dx(const M4<T> &m)
{
    D3DXMATRIX r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = float(m.m[i][j]);
    return r;
}
bool finite(const D3DXMATRIX &m)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (!std::isfinite(m.m[i][j])) return false;
    return true;
}
bool finite(const Vec3d &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const D3DXVECTOR3 &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
// The view's 3x3 is a rotation (columns = camera axes) within 1e-3: float32
// normalisation of denormal-scale setups (a mirror ~1e-38 across) is not.
bool orthonormal_view(const D3DXMATRIX &m)
{
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double dot = 0;
            for (int k = 0; k < 3; ++k) dot += double(m.m[k][i]) * double(m.m[k][j]);
            if (!(std::fabs(dot - (i == j ? 1.0 : 0.0)) < 1e-3)) return false;
        }
    return true;
}

template <class T> void fill(MirrorCamera *out, MirrorStatus status, const Plane<T> &plane, const Steps<T> &s)
{
    out->status = status;
    if (!plane.valid) return;
    out->plane = D3DXPLANE(float(plane.plane.a), float(plane.plane.b), float(plane.plane.c), float(plane.plane.d));
    out->reflection = to_dx(s.reflection);
    out->vcp = to_dx(s.vcp);
    out->vcp_world = Vec3d{double(s.vcp.x) + out->origin.x, double(s.vcp.y) + out->origin.y,
                           double(s.vcp.z) + out->origin.z};
    out->distance.distance = float(s.distance);
    out->distance.side = s.side;
    if (status != MirrorStatus::ok) return;
    out->up.up = to_dx(s.up);
    out->up.fallback = s.up_fallback;
    out->rotation_step.rotation = to_dx(s.rotation);
    out->rotation_step.angle_x = float(s.angle_x);
    out->rotation_step.angle_y = float(s.angle_y);
    out->rotation_step.y_angle_negated = s.negated;
    out->rotated_vcp = to_dx(s.rotated_vcp);
    out->camera_space_mirror.clear();
    for (const V3<T> &v : s.camera_space) out->camera_space_mirror.push_back(to_dx(v));
    out->box = FrustumBox{float(s.min_x), float(s.max_x), float(s.min_y), float(s.max_y)};
    out->projection = to_dx(s.projection);
    out->view = to_dx(s.view);
}

void identity(D3DXMATRIX *m) { D3DXMatrixIdentity(m); }

} // namespace

const char *to_string(MirrorStatus s)
{
    switch (s) {
    case MirrorStatus::ok: return "ok";
    case MirrorStatus::camera_behind: return "camera behind the mirror";
    case MirrorStatus::camera_in_plane: return "camera in the mirror plane";
    case MirrorStatus::degenerate_polygon: return "degenerate mirror polygon";
    case MirrorStatus::non_planar_polygon: return "non-planar mirror polygon";
    case MirrorStatus::far_not_beyond_near: return "far plane not beyond near plane";
    case MirrorStatus::numerical_failure: return "numerical failure";
    case MirrorStatus::off_screen: return "mirror off screen";
    }
    return "?";
}
const char *to_string(Rotation r) { return r == Rotation::article ? "article" : "basis"; }
const char *to_string(Frustum f) { return f == Frustum::screen ? "screen" : "fitted"; }
bool parse_frustum(const std::string &text, Frustum *out)
{
    if (text == "screen") *out = Frustum::screen;
    else if (text == "fitted") *out = Frustum::fitted;
    else return false;
    return true;
}
const char *to_string(Precision p)
{
    switch (p) {
    case Precision::float32: return "float";
    case Precision::float64: return "double";
    case Precision::camera_relative: return "camera-relative";
    }
    return "?";
}
bool parse_rotation(const std::string &text, Rotation *out)
{
    if (text == "article") *out = Rotation::article;
    else if (text == "basis") *out = Rotation::basis;
    else return false;
    return true;
}
bool parse_precision(const std::string &text, Precision *out)
{
    if (text == "float") *out = Precision::float32;
    else if (text == "double") *out = Precision::float64;
    else if (text == "camera-relative") *out = Precision::camera_relative;
    else return false;
    return true;
}

PolygonPlane polygon_plane(const std::vector<Vec3d> &vertices)
{
    PolygonPlane out;
    for (const Vec3d &v : vertices)
        if (!finite(v)) return out;
    std::vector<V3<double>> v;
    double magnitude = 0;
    for (const Vec3d &p : vertices) {
        v.push_back({p.x, p.y, p.z});
        magnitude = std::max({magnitude, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    }
    Plane<double> p = plane_of(v);
    if (!p.valid) return out;
    // Area = |Newell sum| / 2, from a second pass (plane_of normalizes).
    V3<double> n{0, 0, 0};
    for (size_t i = 0; i < v.size(); ++i) {
        V3<double> a = sub(v[i], v[0]), b = sub(v[(i + 1) % v.size()], v[0]);
        V3<double> c = cross(a, b);
        n = {n.x + c.x, n.y + c.y, n.z + c.z};
    }
    out.area = 0.5 * length(n);
    out.size = p.size;
    // Zero area relative to the size: collinear or coincident vertices.
    if (!(out.area > 1e-12 * p.size * p.size)) return out;
    out.valid = true;
    out.normal = Vec3d{p.normal.x, p.normal.y, p.normal.z};
    out.d = p.plane.d;
    for (const V3<double> &q : v)
        out.planarity_error = std::max(out.planarity_error, std::fabs(dot(p.normal, sub(q, v[0]))));
    // Relative tolerance plus the rounding of float coordinates (files store floats).
    out.planarity_tolerance = kPlanarityTolerance * p.size + 4 * 6e-8 * magnitude;
    out.planar = out.planarity_error <= out.planarity_tolerance;
    return out;
}
PolygonPlane polygon_plane(const std::vector<D3DXVECTOR3> &vertices)
{
    std::vector<Vec3d> v;
    for (const D3DXVECTOR3 &p : vertices) v.push_back(to_vec3d(p));
    return polygon_plane(v);
}
D3DXPLANE mirror_plane(const std::vector<D3DXVECTOR3> &vertices)
{
    std::vector<V3<float>> v;
    for (const D3DXVECTOR3 &p : vertices) v.push_back(fv(p));
    Plane<float> p = plane_of(v);
    if (!p.valid) return D3DXPLANE(0, 0, 0, 0);
    return D3DXPLANE(p.plane.a, p.plane.b, p.plane.c, p.plane.d);
}

// ---- public float steps ----
D3DXMATRIX step2_reflection_matrix(const D3DXPLANE &plane)
{
    return dxm(s2_reflection(P4<float>{plane.a, plane.b, plane.c, plane.d}));
}
D3DXVECTOR3 step3_virtual_camera_position(const D3DXMATRIX &reflection, const D3DXVECTOR3 &eye)
{
    return dx(s3_vcp(fm(reflection), fv(eye)));
}
CameraDistance step4_camera_distance(const D3DXVECTOR3 &eye, const D3DXVECTOR3 &mirror_vertex,
                                     const D3DXVECTOR3 &unit_normal, float mirror_size)
{
    CameraDistance d;
    d.distance = s4_distance(fv(eye), fv(mirror_vertex), fv(unit_normal));
    d.side = s4_side(d.distance, mirror_size);
    return d;
}
ViewUp choose_view_up(const D3DXVECTOR3 &eye, const D3DXVECTOR3 &vcp, const D3DXVECTOR3 &world_up,
                      const D3DXVECTOR3 &mirror_up)
{
    ViewUp u;
    u.up = dx(s_up(fv(eye), fv(vcp), fv(world_up), fv(mirror_up), &u.fallback));
    return u;
}
MirrorRotation step5_rotation_article(const std::vector<D3DXVECTOR3> &mirror, const D3DXVECTOR3 &unit_normal)
{
    Steps<float> s{};
    std::vector<V3<float>> v;
    for (const D3DXVECTOR3 &p : mirror) v.push_back(fv(p));
    s5_article(v, fv(unit_normal), &s);
    MirrorRotation r;
    r.rotation = dxm(s.rotation);
    r.angle_x = s.angle_x;
    r.angle_y = s.angle_y;
    r.y_angle_negated = s.negated;
    return r;
}
MirrorRotation step5_rotation_basis(const D3DXVECTOR3 &eye, const D3DXVECTOR3 &vcp, const D3DXVECTOR3 &up)
{
    MirrorRotation r;
    r.rotation = dxm(s5_basis(fv(eye), fv(vcp), fv(up)));
    return r;
}
MirrorRotation step5_rotation(Rotation method, const std::vector<D3DXVECTOR3> &mirror, const D3DXVECTOR3 &unit_normal,
                              const D3DXVECTOR3 &eye, const D3DXVECTOR3 &vcp, const D3DXVECTOR3 &up)
{
    return method == Rotation::article ? step5_rotation_article(mirror, unit_normal)
                                       : step5_rotation_basis(eye, vcp, up);
}
D3DXVECTOR3 mirror_up_vector(const std::vector<D3DXVECTOR3> &mirror, const D3DXVECTOR3 &unit_normal)
{
    std::vector<V3<float>> v;
    for (const D3DXVECTOR3 &p : mirror) v.push_back(fv(p));
    return dx(normalize(cross(fv(unit_normal), first_edge(v))));
}
D3DXVECTOR3 step6_rotate_vcp(const D3DXMATRIX &rotation, const D3DXVECTOR3 &vcp)
{
    return dx(s6_rotate(fm(rotation), fv(vcp)));
}
std::vector<D3DXVECTOR3> step7_translate_mirror(const std::vector<D3DXVECTOR3> &mirror, const D3DXMATRIX &rotation,
                                                const D3DXVECTOR3 &rotated_vcp)
{
    std::vector<V3<float>> v;
    for (const D3DXVECTOR3 &p : mirror) v.push_back(fv(p));
    std::vector<D3DXVECTOR3> out;
    for (const V3<float> &p : s7_translate(v, fm(rotation), fv(rotated_vcp))) out.push_back(dx(p));
    return out;
}
FrustumBox step8_min_max(const std::vector<D3DXVECTOR3> &camera_space_mirror)
{
    FrustumBox b;
    if (camera_space_mirror.empty()) return b;
    Steps<float> s{};
    std::vector<V3<float>> v;
    for (const D3DXVECTOR3 &p : camera_space_mirror) v.push_back(fv(p));
    s8_min_max(v, &s);
    b.min_x = s.min_x;
    b.max_x = s.max_x;
    b.min_y = s.min_y;
    b.max_y = s.max_y;
    return b;
}
D3DXMATRIX step9_projection(const FrustumBox &box, float near_plane, float far_plane)
{
    Steps<float> s{};
    s.min_x = box.min_x;
    s.max_x = box.max_x;
    s.min_y = box.min_y;
    s.max_y = box.max_y;
    return dxm(s9_projection(s, near_plane, far_plane));
}
D3DXMATRIX step10_view(const D3DXVECTOR3 &vcp, const D3DXVECTOR3 &eye, const D3DXVECTOR3 &up)
{
    return dxm(s10_view(fv(vcp), fv(eye), fv(up)));
}

MirrorCamera compute_mirror_camera(const MirrorSetupInput &input)
{
    MirrorCamera out;
    out.rotation = input.rotation;
    out.precision = input.precision;
    identity(&out.reflection);
    identity(&out.projection);
    identity(&out.view);
    identity(&out.rotation_step.rotation);
    identity(&out.draw_view);
    identity(&out.draw_projection);
    identity(&out.real_view);
    identity(&out.real_projection);
    out.frustum = input.frustum;
    out.plane = D3DXPLANE(0, 0, 0, 0);
    out.vcp = out.rotated_vcp = D3DXVECTOR3(0, 0, 0);
    out.up.up = D3DXVECTOR3(0, 1, 0);

    if (!finite(input.eye) || !finite(input.world_up) || !(std::fabs(input.far_plane) <= FLT_MAX) ||
        (input.world_up.x == 0 && input.world_up.y == 0 && input.world_up.z == 0)) {
        out.status = MirrorStatus::degenerate_polygon;
        out.message = "compute_mirror_camera(): non-finite camera, far plane or zero world up";
        return out;
    }
    out.polygon = polygon_plane(input.mirror);
    if (!out.polygon.valid) {
        out.status = MirrorStatus::degenerate_polygon;
        out.message = "compute_mirror_camera(): the mirror needs >= 3 finite, non-collinear vertices (zero area)";
        return out;
    }
    if (!(out.polygon.size >= kMinFloatExtent)) {
        out.status = MirrorStatus::degenerate_polygon;
        out.message = "compute_mirror_camera(): the mirror is smaller than 1e-18 (float products underflow)";
        return out;
    }
    if (!out.polygon.planar) {
        out.status = MirrorStatus::non_planar_polygon;
        out.message = "compute_mirror_camera(): the mirror polygon is not planar (vertex " +
                      std::to_string(out.polygon.planarity_error) + " off its plane)";
        return out;
    }
    if (input.precision == Precision::camera_relative) out.origin = input.eye;
    const Vec3d &o = out.origin;
    auto rel = [&o](const Vec3d &p) { return Vec3d{p.x - o.x, p.y - o.y, p.z - o.z}; };
    for (const Vec3d &p : input.mirror) out.mirror.push_back(to_d3dx(rel(p)));

    MirrorStatus status;
    if (input.precision == Precision::float64) {
        std::vector<V3<double>> m;
        for (const Vec3d &p : input.mirror) m.push_back(v3<double>(rel(p)));
        Plane<double> plane;
        Steps<double> s{};
        status = run_steps<double>(m, v3<double>(rel(input.eye)), v3<double>(input.world_up), input.far_plane,
                                   input.far_beyond_near, input.rotation, nullptr, &plane, &s, &out.message);
        fill(&out, status, plane, s);
        out.near_plane = float(s.distance);
        out.far_plane = float(s.far_plane);
    } else {
        std::vector<V3<float>> m;
        for (const D3DXVECTOR3 &p : out.mirror) m.push_back(fv(p));
        // camera-relative: the plane comes from the unrounded relative vertices
        // (double), as an application keeps it with the mirror; rounding the far
        // mirror's vertices first would tilt its normal by ulp/size and move the
        // VCP by 2d times that.
        Plane<float> given{};
        if (input.precision == Precision::camera_relative) {
            std::vector<V3<double>> md;
            for (const Vec3d &p : input.mirror) md.push_back(v3<double>(rel(p)));
            Plane<double> pd = plane_of(md);
            given = Plane<float>{pd.valid,
                                 {float(pd.normal.x), float(pd.normal.y), float(pd.normal.z)},
                                 {float(pd.plane.a), float(pd.plane.b), float(pd.plane.c), float(pd.plane.d)},
                                 float(pd.size)};
        }
        Plane<float> plane;
        Steps<float> s{};
        status = run_steps<float>(m, v3<float>(rel(input.eye)), v3<float>(input.world_up), float(input.far_plane),
                                  input.far_beyond_near, input.rotation,
                                  input.precision == Precision::camera_relative ? &given : nullptr, &plane, &s,
                                  &out.message);
        fill(&out, status, plane, s);
        out.near_plane = s.distance;
        out.far_plane = s.far_plane;
    }
    if (status != MirrorStatus::ok) out.far_plane = float(input.far_beyond_near ? out.near_plane + input.far_plane
                                                                                : input.far_plane);
    if (status == MirrorStatus::ok && !(out.far_plane > out.near_plane)) {
        // far > near in double, equal once rounded to the float planes the camera reports
        status = out.status = MirrorStatus::far_not_beyond_near;
        out.message = "compute_mirror_camera(): far plane not beyond the near plane (camera distance) in float";
    }
    if (status == MirrorStatus::ok && !(out.near_plane >= float(kMinFloatExtent))) {
        status = out.status = MirrorStatus::camera_in_plane;
        out.message = "compute_mirror_camera(): the camera is closer than 1e-18 to the mirror plane; steps 5-11 skipped";
    }
    out.frustum = input.frustum;
    out.draw_view = out.view;
    out.draw_projection = out.projection;
    if (status == MirrorStatus::ok && input.frustum == Frustum::fitted) {
        // The test-only variations of the article's method (MirrorVariation).
        const MirrorVariation &var = input.variation;
        if (var.shift_projection_centre != 0) { // Figure 10: the centre of projection off
            FrustumBox b = out.box;
            const float shift = float(var.shift_projection_centre) * (b.max_x - b.min_x);
            b.min_x += shift;
            b.max_x += shift;
            out.draw_projection = step9_projection(b, out.near_plane, out.far_plane);
        }
        if (var.camera_up_in_step10) // the camera's up instead of world up
            out.draw_view = step10_view(out.vcp, to_d3dx(rel(input.eye)), input.view_up);
    }
    if (status == MirrorStatus::ok && input.frustum == Frustum::screen) {
        // The reflected eye with the real camera's image plane reflected, the
        // real projection cropped to the mirror's pixels.
        if (!(input.width > 0 && input.height > 0) || !finite(input.at) || !std::isfinite(input.fov_y_deg) ||
            !(input.fov_y_deg > 0 && input.fov_y_deg < 180) || !(input.real_near >= float(kMinFloatExtent)) ||
            !(double(input.real_near) < input.far_plane) || !finite(input.view_up)) {
            status = out.status = MirrorStatus::degenerate_polygon;
            out.message = "compute_mirror_camera(): the screen frustum needs a width x height, a field of view in "
                          "(0, 180) degrees, 1e-18 <= near < far and a finite real camera";
        } else {
            const RealCamera rc = real_camera(input.eye, input.at, input.view_up, input.fov_y_deg, input.width,
                                              input.height, input.real_near, float(input.far_plane), out.origin);
            out.real_view = rc.view;
            out.real_projection = rc.projection;
            out.rect = ScreenRect{};
            if (finite(rc.view) && finite(rc.projection)) {
                const MirrorFootprint f = mirror_footprint(out.mirror, rc.view, rc.projection, input.width, input.height);
                out.rect = mirror_screen_rect(f, input.width, input.height);
            }
            if (!out.rect.width() || !out.rect.height()) {
                status = out.status = MirrorStatus::off_screen;
                out.message = "compute_mirror_camera(): no pixel of the mirror is on screen (or the real camera is "
                              "degenerate)";
            } else {
                D3DXMatrixMultiply(&out.view, &out.reflection, &rc.view);
                ScreenRect mapped = out.rect;
                mapped.x0 += input.variation.crop_error_px;
                mapped.x1 += input.variation.crop_error_px;
                out.projection = crop_projection(rc.projection, mapped, input.width, input.height);
                out.draw_view = out.view;
                out.draw_projection = crop_projection(rc.projection, out.rect, input.width, input.height);
                out.near_plane = input.real_near;
                out.far_plane = float(input.far_plane);
                out.mirrored = true;
                out.clip_at_plane = !input.variation.no_clip_plane;
            }
        }
    }
    if (status == MirrorStatus::ok &&
        (!finite(out.view) || !orthonormal_view(out.view) || !finite(out.draw_view) || !finite(out.draw_projection) || !finite(out.projection) ||
         !finite(out.rotation_step.rotation) ||
         !finite(out.reflection) || !finite(out.vcp) || !(out.near_plane > 0))) {
        out.status = MirrorStatus::numerical_failure;
        out.message = "compute_mirror_camera(): a non-finite or non-orthonormal matrix (near plane " +
                      std::to_string(out.near_plane) +
                      ")";
    }
    if (out.status == MirrorStatus::ok) {
        // The texture transforms multiply view x projection (and more): keep it
        // well inside float range (found by fuzz_mirror_setup: a 6e-10 mirror seen
        // from 1.6e26 overflowed texture_transform to inf). The study's extremes
        // stay below 1e15.
        D3DXMATRIX vp;
        D3DXMatrixMultiply(&vp, &out.view, &out.projection);
        bool in_range = true;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) in_range = in_range && std::fabs(vp.m[i][j]) <= 1e30f;
        if (!in_range) {
            status = out.status = MirrorStatus::numerical_failure;
            out.message = "compute_mirror_camera(): view x projection leaves the float range (camera distance / "
                          "mirror size too large)";
        }
    }
    if (out.status != MirrorStatus::ok) {
        identity(&out.projection);
        identity(&out.view);
        out.draw_view = out.view;
        out.draw_projection = out.projection;
        out.mirrored = out.clip_at_plane = false;
    }
    return out;
}

RealCamera real_camera(const Vec3d &eye, const Vec3d &at, const D3DXVECTOR3 &up, double fov_y_deg, UINT width,
                       UINT height, float near_plane, float far_plane, const Vec3d &origin)
{
    RealCamera c;
    const D3DXVECTOR3 e = to_d3dx(Vec3d{eye.x - origin.x, eye.y - origin.y, eye.z - origin.z});
    const D3DXVECTOR3 a = to_d3dx(Vec3d{at.x - origin.x, at.y - origin.y, at.z - origin.z});
    D3DXMatrixLookAtLH(&c.view, &e, &a, &up);
    D3DXMatrixPerspectiveFovLH(&c.projection, D3DXToRadian(float(fov_y_deg)),
                               float(width) / float(height ? height : 1), near_plane, far_plane);
    return c;
}

ScreenRect mirror_screen_rect(const MirrorFootprint &f, UINT width, UINT height)
{
    ScreenRect r;
    if (f.visibility == Visibility::off_screen || !std::isfinite(f.min_x) || !std::isfinite(f.max_x) ||
        !std::isfinite(f.min_y) || !std::isfinite(f.max_y))
        return r;
    auto clampi = [](double v, UINT hi) { return int(std::max(0.0, std::min(double(hi), v))); };
    // Pixel i is covered when its centre, the integer i, lies on the mirror:
    // i in [ceil(min), floor(max)]; one more pixel each side for rounding.
    // The edges are rounded outward to even coordinates, so that the
    // texture's 2x2 pixel quads (where the rasterizer takes the derivatives
    // that pick the scene textures' mip level) are the screen's quads.
    auto even_down = [](double v) { return 2 * std::floor(v / 2); };
    auto even_up = [](double v) { return 2 * std::ceil(v / 2); };
    r.x0 = clampi(even_down(std::floor(f.min_x) - 1), width);
    r.x1 = clampi(even_up(std::ceil(f.max_x) + 2), width);
    r.y0 = clampi(even_down(std::floor(f.min_y) - 1), height);
    r.y1 = clampi(even_up(std::ceil(f.max_y) + 2), height);
    if (r.x1 <= r.x0 || r.y1 <= r.y0) r = ScreenRect{};
    return r;
}

D3DXMATRIX crop_projection(const D3DXMATRIX &projection, const ScreenRect &rect, UINT width, UINT height)
{
    // clip' = clip x C: x' = sx x + tx w, y' = sy y + ty w (D3D: screen y down,
    // clip y up), so that [x0, x1) x [y0, y1) fills the crop's clip square.
    const double w = double(rect.x1 - rect.x0), h = double(rect.y1 - rect.y0);
    const double sx = double(width) / w, tx = -(double(rect.x0) + double(rect.x1) - double(width)) / w;
    const double sy = double(height) / h, ty = (double(rect.y0) + double(rect.y1) - double(height)) / h;
    D3DXMATRIX out;
    for (int i = 0; i < 4; ++i) {
        const double x = projection.m[i][0], y = projection.m[i][1], z = projection.m[i][2], q = projection.m[i][3];
        out.m[i][0] = float(sx * x + tx * q);
        out.m[i][1] = float(sy * y + ty * q);
        out.m[i][2] = float(z);
        out.m[i][3] = float(q);
    }
    return out;
}

D3DXMATRIX to_setup_space(const D3DXMATRIX &world, const Vec3d &origin)
{
    D3DXMATRIX out = world;
    // Row vectors: the translation is row 3 (scaled by _44 for projective worlds).
    out._41 = float(double(world._41) - origin.x * double(world._44));
    out._42 = float(double(world._42) - origin.y * double(world._44));
    out._43 = float(double(world._43) - origin.z * double(world._44));
    return out;
}

// ---- projective texturing ----
D3DXMATRIX texture_transform(const MirrorCamera &camera, UINT tex_width, UINT tex_height)
{
    float bias_u = tex_width ? 0.5f / float(tex_width) : 0.0f;
    float bias_v = tex_height ? 0.5f / float(tex_height) : 0.0f;
    // NDC (x, y) -> (0.5 x + 0.5, -0.5 y + 0.5), applied before the divide by w.
    D3DXMATRIX to_texture(0.5f, 0, 0, 0,                 //
                          0, -0.5f, 0, 0,                //
                          0, 0, 1, 0,                    //
                          0.5f + bias_u, 0.5f + bias_v, 0, 1);
    D3DXMATRIX view_projection, out;
    D3DXMatrixMultiply(&view_projection, &camera.view, &camera.projection);
    D3DXMatrixMultiply(&out, &view_projection, &to_texture);
    return out;
}
D3DXMATRIX camera_space_texture_transform(const MirrorCamera &camera, const D3DXMATRIX &real_view, UINT tex_width,
                                          UINT tex_height)
{
    D3DXMATRIX inverse, out;
    if (camera.frustum == Frustum::screen) {
        D3DXMATRIX identity_view;
        D3DXMatrixIdentity(&identity_view);
        MirrorCamera c = camera;
        c.view = identity_view; // camera space = the real camera's; the reflection leaves the mirror's points
        return texture_transform(c, tex_width, tex_height);
    }
    if (!D3DXMatrixInverse(&inverse, NULL, &real_view)) {
        D3DXMatrixIdentity(&out);
        return out;
    }
    D3DXMATRIX t = texture_transform(camera, tex_width, tex_height);
    D3DXMatrixMultiply(&out, &inverse, &t);
    return out;
}
D3DXVECTOR2 project_to_texture(const MirrorCamera &camera, const D3DXVECTOR3 &point, UINT tex_width, UINT tex_height)
{
    D3DVIEWPORT8 viewport = {0, 0, tex_width ? tex_width : 1, tex_height ? tex_height : 1, 0.0f, 1.0f};
    D3DXVECTOR3 screen;
    D3DXVec3Project(&screen, &point, &viewport, &camera.projection, &camera.view, NULL);
    float bu = tex_width ? 0.5f : 0.0f, bv = tex_height ? 0.5f : 0.0f;
    return D3DXVECTOR2((screen.x + bu) / float(viewport.Width), (screen.y + bv) / float(viewport.Height));
}

// ---- footprint ----
MirrorFootprint mirror_footprint(const std::vector<D3DXVECTOR3> &mirror, const D3DXMATRIX &view,
                                 const D3DXMATRIX &projection, UINT width, UINT height, UINT max_size)
{
    MirrorFootprint f;
    if (mirror.size() < 3 || width == 0 || height == 0) return f;
    D3DXMATRIX vp;
    D3DXMatrixMultiply(&vp, &view, &projection);
    struct H {
        double x, y, z, w;
    };
    std::vector<H> poly;
    for (const D3DXVECTOR3 &p : mirror) {
        H h{0, 0, 0, 0};
        double in[4] = {p.x, p.y, p.z, 1};
        double *o[4] = {&h.x, &h.y, &h.z, &h.w};
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) *o[c] += in[r] * vp.m[r][c];
        poly.push_back(h);
    }
    // D3D clip volume: -w <= x,y <= w, 0 <= z <= w.
    auto plane_value = [](const H &h, int k) {
        switch (k) {
        case 0: return h.w + h.x;
        case 1: return h.w - h.x;
        case 2: return h.w + h.y;
        case 3: return h.w - h.y;
        case 4: return h.z;
        default: return h.w - h.z;
        }
    };
    bool clipped = false;
    for (int k = 0; k < 6 && !poly.empty(); ++k) {
        std::vector<H> next;
        for (size_t i = 0; i < poly.size(); ++i) {
            const H &a = poly[i], &b = poly[(i + 1) % poly.size()];
            double da = plane_value(a, k), db = plane_value(b, k);
            if (da >= 0) next.push_back(a);
            else clipped = true;
            if ((da >= 0) != (db >= 0)) {
                double t = da / (da - db);
                next.push_back(H{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z),
                                 a.w + t * (b.w - a.w)});
            }
        }
        poly.swap(next);
    }
    if (poly.size() < 3) return f;
    f.visibility = clipped ? Visibility::partial : Visibility::on_screen;
    double area2 = 0;
    std::vector<std::pair<double, double>> s;
    for (const H &h : poly) {
        double w = h.w > 0 ? h.w : 1e-30;
        s.emplace_back((1 + h.x / w) * width / 2.0, (1 - h.y / w) * height / 2.0);
    }
    f.min_x = f.max_x = float(s[0].first);
    f.min_y = f.max_y = float(s[0].second);
    for (size_t i = 0; i < s.size(); ++i) {
        const auto &a = s[i], &b = s[(i + 1) % s.size()];
        area2 += a.first * b.second - b.first * a.second;
        f.min_x = std::min(f.min_x, float(a.first));
        f.max_x = std::max(f.max_x, float(a.first));
        f.min_y = std::min(f.min_y, float(a.second));
        f.max_y = std::max(f.max_y, float(a.second));
    }
    f.pixel_area = std::fabs(area2) / 2;
    double side = std::max(f.max_x - f.min_x, f.max_y - f.min_y);
    UINT size = 1;
    while (size < max_size && double(size) < side) size *= 2;
    f.suggested_texture_size = std::min(size, std::max<UINT>(max_size, 1));
    return f;
}

TextureFit fit_texture_to_footprint(const std::vector<D3DXVECTOR3> &mirror, const D3DXVECTOR3 &unit_normal,
                                    const D3DXVECTOR3 &up, const D3DXMATRIX &view, const D3DXMATRIX &projection,
                                    UINT width, UINT height, double oversample, UINT max_size)
{
    TextureFit fit;
    if (mirror.size() < 3 || width == 0 || height == 0 || !(oversample > 0) || max_size == 0) return fit;
    // The texture's axes: step 10's view x and y (LookAtLH: x = unit(up x z), y = z x x, z = the normal).
    const V3<double> n{unit_normal.x, unit_normal.y, unit_normal.z}, u0{up.x, up.y, up.z};
    V3<double> ax = cross(u0, n);
    if (!(length(ax) > 0)) return fit;
    ax = {ax.x / length(ax), ax.y / length(ax), ax.z / length(ax)};
    const V3<double> ay = cross(n, ax);
    // The polygon in (x, y) plane coordinates and its extents along the axes.
    std::vector<std::pair<double, double>> poly;
    double x0 = DBL_MAX, x1 = -DBL_MAX, y0 = DBL_MAX, y1 = -DBL_MAX;
    V3<double> origin{mirror[0].x, mirror[0].y, mirror[0].z};
    for (const D3DXVECTOR3 &p : mirror) {
        const V3<double> d = sub(V3<double>{p.x, p.y, p.z}, origin);
        poly.emplace_back(dot(d, ax), dot(d, ay));
        x0 = std::min(x0, poly.back().first), x1 = std::max(x1, poly.back().first);
        y0 = std::min(y0, poly.back().second), y1 = std::max(y1, poly.back().second);
    }
    if (!(x1 > x0) || !(y1 > y0)) return fit;
    D3DXMATRIX vp;
    D3DXMatrixMultiply(&vp, &view, &projection);
    auto transform = [&vp](const V3<double> &p, double w, double h[4]) {
        for (int c = 0; c < 4; ++c) h[c] = p.x * vp.m[0][c] + p.y * vp.m[1][c] + p.z * vp.m[2][c] + w * vp.m[3][c];
    };
    auto inside = [&poly](double x, double y) { // crossing number: any simple polygon
        bool in = false;
        for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
            const auto &a = poly[i], &b = poly[j];
            if ((a.second > y) != (b.second > y) &&
                x < a.first + (y - a.second) * (b.first - a.first) / (b.second - a.second))
                in = !in;
        }
        return in;
    };
    // Screen pixels per metre along direction a at point p: d(screen)/dt of p + t a.
    auto density = [&](const double h[4], const V3<double> &a) {
        double g[4];
        transform(a, 0, g);
        const double sx = 0.5 * width * (g[0] * h[3] - h[0] * g[3]) / (h[3] * h[3]);
        const double sy = -0.5 * height * (g[1] * h[3] - h[1] * g[3]) / (h[3] * h[3]);
        return std::hypot(sx, sy);
    };
    const int n_grid = 32;
    std::vector<double> dx, dy;
    for (int j = 0; j < n_grid; ++j)
        for (int i = 0; i < n_grid; ++i) {
            const double x = x0 + (x1 - x0) * (i + 0.5) / n_grid, y = y0 + (y1 - y0) * (j + 0.5) / n_grid;
            if (!inside(x, y)) continue;
            const V3<double> p{origin.x + x * ax.x + y * ay.x, origin.y + x * ax.y + y * ay.y,
                               origin.z + x * ax.z + y * ay.z};
            double h[4];
            transform(p, 1, h);
            // visible: inside the D3D clip volume (-w <= x, y <= w, 0 <= z <= w)
            if (!(h[3] > 0) || std::fabs(h[0]) > h[3] || std::fabs(h[1]) > h[3] || h[2] < 0 || h[2] > h[3]) continue;
            dx.push_back(density(h, ax));
            dy.push_back(density(h, ay));
        }
    if (dx.empty()) return fit;
    auto median = [](std::vector<double> &v) {
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    };
    const double px = median(dx) * (x1 - x0), py = median(dy) * (y1 - y0); // the mirror's extent in pixels
    // Non-finite or zero extents (degenerate matrices, a mirror seen edge-on): no fit; the caller falls back.
    if (!std::isfinite(px) || !std::isfinite(py) || !(px > 0) || !(py > 0)) return fit;
    auto texels = [&](double pixels) {
        const double t = std::ceil(oversample * pixels - 1e-9);
        return UINT(std::max(1.0, std::min(double(max_size), t)));
    };
    fit.valid = true;
    fit.samples = int(dx.size());
    fit.pixels_x = px;
    fit.pixels_y = py;
    fit.width = texels(px);
    fit.height = texels(py);
    fit.texels_per_pixel = std::sqrt(fit.width / std::max(px, 1e-30) * (fit.height / std::max(py, 1e-30)));
    return fit;
}

} // namespace vcp
