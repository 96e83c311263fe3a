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

}  // namespace d3dx_compat_ref

#endif
