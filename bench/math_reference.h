// The D3DX8 math formulas written once as templates over the scalar type, in
// native order of operations. Instantiated with double they are the reference
// the accuracy tool measures against; with float they are an independent
// "native-order" model of what the library must produce bit for bit.
#ifndef D3DX_COMPAT_BENCH_MATH_REFERENCE_H
#define D3DX_COMPAT_BENCH_MATH_REFERENCE_H

#include <cmath>

namespace d3dx_compat_ref {

template <class T> struct V3 { T x, y, z; };
template <class T> struct V4 { T x, y, z, w; };
template <class T> struct M4 { T m[4][4]; };

template <class T> V3<T> sub(const V3<T> &a, const V3<T> &b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> T dot(const V3<T> &a, const V3<T> &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> V3<T> cross(const V3<T> &a, const V3<T> &b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T> V3<T> normalize(const V3<T> &v)
{
    const T l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (l == T(0)) return {T(0), T(0), T(0)};
    return {v.x / l, v.y / l, v.z / l};
}
template <class T> M4<T> zero()
{
    M4<T> r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = T(0);
    return r;
}
template <class T> M4<T> multiply(const M4<T> &a, const M4<T> &b)
{
    M4<T> r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j] + a.m[i][3] * b.m[3][j];
    return r;
}
// Exact-in-the-limit inverse by cofactors (det along row 0), times 1/det.
template <class T> bool inverse(const M4<T> &m, M4<T> *out, T *det_out)
{
    const T(&a)[4][4] = m.m;
    const T s01 = a[2][0] * a[3][1] - a[2][1] * a[3][0], s02 = a[2][0] * a[3][2] - a[2][2] * a[3][0];
    const T s03 = a[2][0] * a[3][3] - a[2][3] * a[3][0], s12 = a[2][1] * a[3][2] - a[2][2] * a[3][1];
    const T s13 = a[2][1] * a[3][3] - a[2][3] * a[3][1], s23 = a[2][2] * a[3][3] - a[2][3] * a[3][2];
    const T t01 = a[0][0] * a[1][1] - a[0][1] * a[1][0], t02 = a[0][0] * a[1][2] - a[0][2] * a[1][0];
    const T t03 = a[0][0] * a[1][3] - a[0][3] * a[1][0], t12 = a[0][1] * a[1][2] - a[0][2] * a[1][1];
    const T t13 = a[0][1] * a[1][3] - a[0][3] * a[1][1], t23 = a[0][2] * a[1][3] - a[0][3] * a[1][2];
    T c[4][4];
    c[0][0] = (a[1][1] * s23 - a[1][2] * s13 + a[1][3] * s12);
    c[0][1] = -(a[1][0] * s23 - a[1][2] * s03 + a[1][3] * s02);
    c[0][2] = (a[1][0] * s13 - a[1][1] * s03 + a[1][3] * s01);
    c[0][3] = -(a[1][0] * s12 - a[1][1] * s02 + a[1][2] * s01);
    c[1][0] = -(a[0][1] * s23 - a[0][2] * s13 + a[0][3] * s12);
    c[1][1] = (a[0][0] * s23 - a[0][2] * s03 + a[0][3] * s02);
    c[1][2] = -(a[0][0] * s13 - a[0][1] * s03 + a[0][3] * s01);
    c[1][3] = (a[0][0] * s12 - a[0][1] * s02 + a[0][2] * s01);
    c[2][0] = (a[3][1] * t23 - a[3][2] * t13 + a[3][3] * t12);
    c[2][1] = -(a[3][0] * t23 - a[3][2] * t03 + a[3][3] * t02);
    c[2][2] = (a[3][0] * t13 - a[3][1] * t03 + a[3][3] * t01);
    c[2][3] = -(a[3][0] * t12 - a[3][1] * t02 + a[3][2] * t01);
    c[3][0] = -(a[2][1] * t23 - a[2][2] * t13 + a[2][3] * t12);
    c[3][1] = (a[2][0] * t23 - a[2][2] * t03 + a[2][3] * t02);
    c[3][2] = -(a[2][0] * t13 - a[2][1] * t03 + a[2][3] * t01);
    c[3][3] = (a[2][0] * t12 - a[2][1] * t02 + a[2][2] * t01);
    const T det = a[0][0] * c[0][0] + a[0][1] * c[0][1] + a[0][2] * c[0][2] + a[0][3] * c[0][3];
    if (det_out) *det_out = det;
    if (det == T(0)) return false;
    const T inv = T(1) / det;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) out->m[i][j] = c[j][i] * inv;
    return true;
}
template <class T> M4<T> reflect(T a, T b, T c, T d)
{
    const T l = std::sqrt(a * a + b * b + c * c);
    if (l != T(0)) { a = a / l; b = b / l; c = c / l; d = d / l; } else { a = b = c = d = T(0); }
    M4<T> r = zero<T>();
    r.m[0][0] = T(1) - T(2) * a * a; r.m[0][1] = T(-2) * a * b; r.m[0][2] = T(-2) * a * c;
    r.m[1][0] = T(-2) * a * b; r.m[1][1] = T(1) - T(2) * b * b; r.m[1][2] = T(-2) * b * c;
    r.m[2][0] = T(-2) * a * c; r.m[2][1] = T(-2) * b * c; r.m[2][2] = T(1) - T(2) * c * c;
    r.m[3][0] = T(-2) * d * a; r.m[3][1] = T(-2) * d * b; r.m[3][2] = T(-2) * d * c; r.m[3][3] = T(1);
    return r;
}
template <class T> M4<T> look_at(const V3<T> &eye, const V3<T> &at, const V3<T> &up, bool rh)
{
    const V3<T> z = normalize(sub(at, eye));
    const V3<T> x0 = cross(up, z);
    const V3<T> y = normalize(cross(z, x0));
    const V3<T> x = normalize(x0);
    const T sx = rh ? T(-1) : T(1);
    M4<T> r = zero<T>();
    r.m[0][0] = sx * x.x; r.m[1][0] = sx * x.y; r.m[2][0] = sx * x.z;
    r.m[0][1] = y.x; r.m[1][1] = y.y; r.m[2][1] = y.z;
    r.m[0][2] = sx * z.x; r.m[1][2] = sx * z.y; r.m[2][2] = sx * z.z;
    r.m[3][0] = rh ? dot(x, eye) : -dot(x, eye);
    r.m[3][1] = -dot(y, eye);
    r.m[3][2] = rh ? dot(z, eye) : -dot(z, eye);
    r.m[3][3] = T(1);
    return r;
}
template <class T> M4<T> perspective_off_center(T l, T r, T b, T t, T zn, T zf, bool rh)
{
    M4<T> m = zero<T>();
    m.m[0][0] = T(2) * zn / (r - l);
    m.m[1][1] = T(2) * zn / (t - b);
    m.m[2][0] = rh ? T(1) + T(2) * l / (r - l) : T(-1) - T(2) * l / (r - l);
    m.m[2][1] = rh ? T(-1) - T(2) * t / (b - t) : T(1) + T(2) * t / (b - t);
    m.m[2][2] = rh ? zf / (zn - zf) : zf / (zf - zn);
    m.m[2][3] = rh ? T(-1) : T(1);
    m.m[3][2] = zn * zf / (zn - zf);
    return m;
}
template <class T> M4<T> perspective(T w, T h, T zn, T zf, bool rh)
{
    M4<T> m = zero<T>();
    m.m[0][0] = T(2) * zn / w;
    m.m[1][1] = T(2) * zn / h;
    m.m[2][2] = rh ? zf / (zn - zf) : zf / (zf - zn);
    m.m[2][3] = rh ? T(-1) : T(1);
    m.m[3][2] = zn * zf / (zn - zf);
    return m;
}
template <class T> M4<T> perspective_fov(T fovy, T aspect, T zn, T zf, bool rh)
{
    const T tn = std::tan(fovy / T(2));
    M4<T> m = zero<T>();
    m.m[0][0] = T(1) / (aspect * tn);
    m.m[1][1] = T(1) / tn;
    m.m[2][2] = rh ? zf / (zn - zf) : zf / (zf - zn);
    m.m[2][3] = rh ? T(-1) : T(1);
    m.m[3][2] = zf * zn / (zn - zf);
    return m;
}
template <class T> M4<T> ortho(T w, T h, T zn, T zf, bool rh)
{
    M4<T> m = zero<T>();
    m.m[0][0] = T(2) / w;
    m.m[1][1] = T(2) / h;
    m.m[2][2] = rh ? T(1) / (zn - zf) : T(1) / (zf - zn);
    m.m[3][2] = zn / (zn - zf);
    m.m[3][3] = T(1);
    return m;
}
template <class T> M4<T> ortho_off_center(T l, T r, T b, T t, T zn, T zf, bool rh)
{
    M4<T> m = zero<T>();
    m.m[0][0] = T(2) / (r - l);
    m.m[1][1] = T(2) / (t - b);
    m.m[2][2] = rh ? T(1) / (zn - zf) : T(1) / (zf - zn);
    m.m[3][0] = T(-1) - T(2) * l / (r - l);
    m.m[3][1] = T(1) + T(2) * t / (b - t);
    m.m[3][2] = zn / (zn - zf);
    m.m[3][3] = T(1);
    return m;
}
template <class T> M4<T> rotation_axis(const V3<T> &v, T angle)
{
    const V3<T> n = normalize(v);
    const T s = std::sin(angle), c = std::cos(angle), k = T(1) - c;
    M4<T> r = zero<T>();
    r.m[0][0] = k * n.x * n.x + c; r.m[0][1] = k * n.y * n.x + s * n.z; r.m[0][2] = k * n.z * n.x - s * n.y;
    r.m[1][0] = k * n.x * n.y - s * n.z; r.m[1][1] = k * n.y * n.y + c; r.m[1][2] = k * n.z * n.y + s * n.x;
    r.m[2][0] = k * n.x * n.z + s * n.y; r.m[2][1] = k * n.y * n.z - s * n.x; r.m[2][2] = k * n.z * n.z + c;
    r.m[3][3] = T(1);
    return r;
}
// RotationX/Y/Z (axis 0/1/2) from cos/sin of the float angle.
template <class T> M4<T> rotation(int axis, float angle)
{
    const T c = (T)std::cos((T)angle), s = (T)std::sin((T)angle);
    M4<T> r = zero<T>();
    for (int k = 0; k < 4; ++k) r.m[k][k] = T(1);
    const int i = axis == 0 ? 1 : axis == 1 ? 2 : 0, j = axis == 0 ? 2 : axis == 1 ? 0 : 1;
    r.m[i][i] = c; r.m[i][j] = s; r.m[j][i] = -s; r.m[j][j] = c;
    return r;
}
template <class T> V4<T> plane_from_points(const V3<T> &p1, const V3<T> &p2, const V3<T> &p3)
{
    const V3<T> n = normalize(cross(sub(p2, p1), sub(p3, p1)));
    return {n.x, n.y, n.z, -dot(p1, n)};
}
template <class T> V4<T> plane_normalize(const V4<T> &p)
{
    const T l = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (l == T(0)) return {T(0), T(0), T(0), T(0)};
    return {p.x / l, p.y / l, p.z / l, p.w / l};
}
template <class T> bool plane_intersect_line(const V4<T> &p, const V3<T> &v1, const V3<T> &v2, V3<T> *out)
{
    const V3<T> n = {p.x, p.y, p.z};
    const V3<T> d = sub(v2, v1);
    const T dd = dot(n, d);
    if (dd == T(0)) return false;
    const T t = (p.w + dot(n, v1)) / dd;
    *out = {v1.x - t * d.x, v1.y - t * d.y, v1.z - t * d.z};
    return true;
}
template <class T> V4<T> transform4(const V4<T> &v, const M4<T> &m)
{
    V4<T> r;
    r.x = m.m[0][0] * v.x + m.m[1][0] * v.y + m.m[2][0] * v.z + m.m[3][0] * v.w;
    r.y = m.m[0][1] * v.x + m.m[1][1] * v.y + m.m[2][1] * v.z + m.m[3][1] * v.w;
    r.z = m.m[0][2] * v.x + m.m[1][2] * v.y + m.m[2][2] * v.z + m.m[3][2] * v.w;
    r.w = m.m[0][3] * v.x + m.m[1][3] * v.y + m.m[2][3] * v.z + m.m[3][3] * v.w;
    return r;
}
template <class T> V4<T> transform(const V3<T> &v, const M4<T> &m)
{
    V4<T> r;
    r.x = m.m[0][0] * v.x + m.m[1][0] * v.y + m.m[2][0] * v.z + m.m[3][0];
    r.y = m.m[0][1] * v.x + m.m[1][1] * v.y + m.m[2][1] * v.z + m.m[3][1];
    r.z = m.m[0][2] * v.x + m.m[1][2] * v.y + m.m[2][2] * v.z + m.m[3][2];
    r.w = m.m[0][3] * v.x + m.m[1][3] * v.y + m.m[2][3] * v.z + m.m[3][3];
    return r;
}
template <class T> V3<T> transform_coord(const V3<T> &v, const M4<T> &m)
{
    const V4<T> h = transform(v, m);
    return {h.x / h.w, h.y / h.w, h.z / h.w};
}
template <class T> V3<T> transform_normal(const V3<T> &v, const M4<T> &m)
{
    return {m.m[0][0] * v.x + m.m[1][0] * v.y + m.m[2][0] * v.z, m.m[0][1] * v.x + m.m[1][1] * v.y + m.m[2][1] * v.z,
            m.m[0][2] * v.x + m.m[1][2] * v.y + m.m[2][2] * v.z};
}


// ---- the DX8.1 additions: quaternions, composite transforms, splines, colour ----
template <class T> struct Q4 { T x, y, z, w; };

template <class T> M4<T> rotation_quaternion(const Q4<T> &q)
{
    M4<T> r = zero<T>();
    r.m[0][0] = T(1) - T(2) * (q.y * q.y + q.z * q.z);
    r.m[0][1] = T(2) * (q.x * q.y + q.z * q.w);
    r.m[0][2] = T(2) * (q.x * q.z - q.y * q.w);
    r.m[1][0] = T(2) * (q.x * q.y - q.z * q.w);
    r.m[1][1] = T(1) - T(2) * (q.x * q.x + q.z * q.z);
    r.m[1][2] = T(2) * (q.y * q.z + q.x * q.w);
    r.m[2][0] = T(2) * (q.x * q.z + q.y * q.w);
    r.m[2][1] = T(2) * (q.y * q.z - q.x * q.w);
    r.m[2][2] = T(1) - T(2) * (q.x * q.x + q.y * q.y);
    r.m[3][3] = T(1);
    return r;
}
template <class T> M4<T> translation(T x, T y, T z)
{
    M4<T> r = zero<T>();
    for (int i = 0; i < 4; ++i) r.m[i][i] = T(1);
    r.m[3][0] = x, r.m[3][1] = y, r.m[3][2] = z;
    return r;
}
template <class T> M4<T> scaling(T x, T y, T z)
{
    M4<T> r = zero<T>();
    r.m[0][0] = x, r.m[1][1] = y, r.m[2][2] = z, r.m[3][3] = T(1);
    return r;
}
// D3DXMatrixRotationYawPitchRoll's closed form of Rz(roll) Rx(pitch) Ry(yaw).
template <class T> M4<T> yaw_pitch_roll(float yaw, float pitch, float roll)
{
    const T sr = (T)std::sin((T)roll), cr = (T)std::cos((T)roll), sp = (T)std::sin((T)pitch),
            cp = (T)std::cos((T)pitch), sy = (T)std::sin((T)yaw), cy = (T)std::cos((T)yaw);
    M4<T> r = zero<T>();
    r.m[0][0] = sr * sp * sy + cr * cy;
    r.m[0][1] = sr * cp;
    r.m[0][2] = sr * sp * cy - cr * sy;
    r.m[1][0] = cr * sp * sy - sr * cy;
    r.m[1][1] = cr * cp;
    r.m[1][2] = cr * sp * cy + sr * sy;
    r.m[2][0] = cp * sy;
    r.m[2][1] = -sp;
    r.m[2][2] = cp * cy;
    r.m[3][3] = T(1);
    return r;
}
// D3DXMatrixTransformation with every argument: the full 4x4 product chain
// Msc^-1 Msr^-1 Ms Msr Msc Mrc^-1 Mr Mrc Mt, left to right.
template <class T> M4<T> transformation(const V3<T> &sc, const Q4<T> &sr, const V3<T> &s, const V3<T> &rc,
                                        const Q4<T> &r, const V3<T> &t)
{
    M4<T> m = translation(-sc.x, -sc.y, -sc.z);
    m = multiply(m, rotation_quaternion(Q4<T>{-sr.x, -sr.y, -sr.z, sr.w}));
    m = multiply(m, scaling(s.x, s.y, s.z));
    m = multiply(m, rotation_quaternion(sr));
    m = multiply(m, translation(sc.x, sc.y, sc.z));
    m = multiply(m, translation(-rc.x, -rc.y, -rc.z));
    m = multiply(m, rotation_quaternion(r));
    m = multiply(m, translation(rc.x, rc.y, rc.z));
    return multiply(m, translation(t.x, t.y, t.z));
}
template <class T> Q4<T> quat_multiply(const Q4<T> &a, const Q4<T> &b)  // D3DX order: b a
{
    return {b.w * a.x + b.x * a.w + b.y * a.z - b.z * a.y, b.w * a.y - b.x * a.z + b.y * a.w + b.z * a.x,
            b.w * a.z + b.x * a.y - b.y * a.x + b.z * a.w, b.w * a.w - b.x * a.x - b.y * a.y - b.z * a.z};
}
template <class T> Q4<T> quat_slerp(const Q4<T> &a, const Q4<T> &b, T t)
{
    T k0 = T(1) - t, k1 = t, d = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
    if (d < T(0)) k1 = -k1, d = -d;
    if (T(1) - d > T(0.001)) {
        const T th = std::acos(d), st = std::sin(th);
        k0 = std::sin(th * k0) / st;
        k1 = std::sin(th * k1) / st;
    }
    return {k0 * a.x + k1 * b.x, k0 * a.y + k1 * b.y, k0 * a.z + k1 * b.z, k0 * a.w + k1 * b.w};
}
template <class T> Q4<T> quat_rotation_matrix(const M4<T> &mm)
{
    const T(&m)[4][4] = mm.m;
    const T trace = m[0][0] + m[1][1] + m[2][2] + T(1);
    if (trace > T(1)) {
        const T s = T(2) * std::sqrt(trace);
        return {(m[1][2] - m[2][1]) / s, (m[2][0] - m[0][2]) / s, (m[0][1] - m[1][0]) / s, T(0.25) * s};
    }
    int k = 0;
    if (m[1][1] > m[k][k]) k = 1;
    if (m[2][2] > m[k][k]) k = 2;
    if (k == 0) {
        const T s = T(2) * std::sqrt(T(1) + m[0][0] - m[1][1] - m[2][2]);
        return {T(0.25) * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] - m[2][1]) / s};
    }
    if (k == 1) {
        const T s = T(2) * std::sqrt(T(1) + m[1][1] - m[0][0] - m[2][2]);
        return {(m[0][1] + m[1][0]) / s, T(0.25) * s, (m[1][2] + m[2][1]) / s, (m[2][0] - m[0][2]) / s};
    }
    const T s = T(2) * std::sqrt(T(1) + m[2][2] - m[0][0] - m[1][1]);
    return {(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, T(0.25) * s, (m[0][1] - m[1][0]) / s};
}
template <class T> Q4<T> quat_ln(const Q4<T> &q)
{
    const T t = (q.w >= T(1) || q.w == T(-1)) ? T(1) : std::acos(q.w) / std::sqrt(T(1) - q.w * q.w);
    return {t * q.x, t * q.y, t * q.z, T(0)};
}
template <class T> Q4<T> quat_exp(const Q4<T> &q)
{
    const T n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    if (n == T(0)) return {T(0), T(0), T(0), T(1)};
    const T s = std::sin(n);
    return {s * q.x / n, s * q.y / n, s * q.z / n, std::cos(n)};
}
template <class T> Q4<T> quat_yaw_pitch_roll(float yaw, float pitch, float roll)
{
    const T sy = std::sin((T)yaw / T(2)), cy = std::cos((T)yaw / T(2)), sp = std::sin((T)pitch / T(2)),
            cp = std::cos((T)pitch / T(2)), sr = std::sin((T)roll / T(2)), cr = std::cos((T)roll / T(2));
    return {sy * cp * sr + cy * sp * cr, sy * cp * cr - cy * sp * sr, cy * cp * sr - sy * sp * cr,
            cy * cp * cr + sy * sp * sr};
}
// Hermite and Catmull-Rom of one component, in native order.
template <class T> T hermite1(T v1, T t1, T v2, T t2, T s)
{
    const T h1 = T(2) * s * s * s - T(3) * s * s + T(1), h2 = s * s * s - T(2) * s * s + s;
    const T h3 = T(-2) * s * s * s + T(3) * s * s, h4 = s * s * s - s * s;
    return h1 * v1 + h2 * t1 + h3 * v2 + h4 * t2;
}
template <class T> T catmull_rom1(T a, T b, T c, T d, T s)
{
    return T(0.5) * (T(2) * b + (c - a) * s + (T(2) * a - T(5) * b + T(4) * c - d) * s * s +
                     (d - T(3) * c + T(3) * b - a) * s * s * s);
}
template <class T> V4<T> vec4_cross(const V4<T> &a, const V4<T> &b, const V4<T> &c)
{
    return {a.y * (b.z * c.w - c.z * b.w) - a.z * (b.y * c.w - c.y * b.w) + a.w * (b.y * c.z - b.z * c.y),
            -(a.x * (b.z * c.w - c.z * b.w) - a.z * (b.x * c.w - c.x * b.w) + a.w * (b.x * c.z - c.x * b.z)),
            a.x * (b.y * c.w - c.y * b.w) - a.y * (b.x * c.w - c.x * b.w) + a.w * (b.x * c.y - c.x * b.y),
            -(a.x * (b.y * c.z - c.y * b.z) - a.y * (b.x * c.z - c.x * b.z) + a.z * (b.x * c.y - c.x * b.y))};
}
// The same expansion with every term's magnitude added: the condition of each component.
inline V4<double> vec4_cross_abs(const V4<double> &a, const V4<double> &b, const V4<double> &c)
{
    auto m = [](double p, double q, double r, double s) { return std::fabs(p * q) + std::fabs(r * s); };
    return {std::fabs(a.y) * m(b.z, c.w, c.z, b.w) + std::fabs(a.z) * m(b.y, c.w, c.y, b.w) +
                std::fabs(a.w) * m(b.y, c.z, b.z, c.y),
            std::fabs(a.x) * m(b.z, c.w, c.z, b.w) + std::fabs(a.z) * m(b.x, c.w, c.x, b.w) +
                std::fabs(a.w) * m(b.x, c.z, c.x, b.z),
            std::fabs(a.x) * m(b.y, c.w, c.y, b.w) + std::fabs(a.y) * m(b.x, c.w, c.x, b.w) +
                std::fabs(a.w) * m(b.x, c.y, c.x, b.y),
            std::fabs(a.x) * m(b.y, c.z, c.y, b.z) + std::fabs(a.y) * m(b.x, c.z, c.x, b.z) +
                std::fabs(a.z) * m(b.x, c.y, c.x, b.y)};
}
template <class T> T fresnel(T c, T n)
{
    const T g = std::sqrt(n * n + c * c - T(1)), a = g + c, d = g - c;
    T r = (c * a - T(1)) * (c * a - T(1)) / ((c * d + T(1)) * (c * d + T(1))) + T(1);
    r *= T(0.5) * d * d / (a * a);
    return r;
}

}  // namespace d3dx_compat_ref

#endif
