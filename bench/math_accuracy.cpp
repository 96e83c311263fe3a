// math_accuracy: how far the float32 D3DX8 math is from the same formulas
// evaluated in double, on seeded random inputs; writes docs/math-accuracy.md.
//
//   math_accuracy [--out FILE] [--inputs N] [--check]
//
// For every function it reports, over N random inputs:
//   * scaled ULP error vs double: |float - double| in ULPs of the scale at which
//     the rounding happens: for sums of products the sum of |terms| (the
//     condition), otherwise the largest reference element of the same matrix
//     row / vector -- so near-zero results of cancellation do not blow it up;
//   * elementwise ULP error vs double rounded to float (strict, informative);
//   * ULP distance to an independent float evaluation of the same formula in
//     native order (math_reference.h): 0 means bit-identical to native order.
// --check exits 1 if any function's native-order distance exceeds its native
// budget, or its scaled error vs double exceeds max(budget, 8) ULPs (see the doc).
#include <d3dx8math.h>

#include "math_reference.h"

#ifdef D3DX_COMPAT_HAVE_GLM
#define GLM_FORCE_LEFT_HANDED 0
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>
#endif

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

using namespace d3dx_compat_ref;

namespace {

// ---- measurement ------------------------------------------------------------
uint64_t ulp_distance(float a, float b)
{
    if (std::isnan(a) || std::isnan(b)) return (std::isnan(a) && std::isnan(b)) ? 0 : UINT64_MAX;
    if (a == b) return 0;
    if ((a < 0) != (b < 0) && a != 0.0f && b != 0.0f) return UINT64_MAX;
    int32_t ia, ib;
    std::memcpy(&ia, &a, 4);
    std::memcpy(&ib, &b, 4);
    const int64_t la = ia < 0 ? -(int64_t)(ia & 0x7fffffff) : ia;
    const int64_t lb = ib < 0 ? -(int64_t)(ib & 0x7fffffff) : ib;
    return (uint64_t)(la > lb ? la - lb : lb - la);
}

// ULP of a float of magnitude |x| (x a double), for normal floats.
double float_ulp_at(double x)
{
    x = std::fabs(x);
    if (x < 1.1754943508222875e-38) return std::ldexp(1.0, -149);
    int e;
    std::frexp(x, &e);  // x = f * 2^e, f in [0.5, 1)
    return std::ldexp(1.0, e - 24);
}

struct Stat {
    std::string name;
    uint32_t budget;
    long inputs = 0;
    double scaled = 0;      // worst row-scaled ULP vs double
    uint64_t elem = 0;      // worst elementwise ULP vs double
    uint64_t model = 0;     // worst distance to the native-order float model
    std::string note;
    double chain_limit = 0;  // > 8: a longer rounding chain than the cofactor inverse's (stated in the note)
};

// n values in rows of `cols`; `scale_override` > 0 replaces the row scale (scalars).
void accumulate(Stat &s, const float *got, const double *ref, const float *model, int n, int cols,
                double scale_override = 0)
{
    for (int r = 0; r < n; r += cols) {
        double scale = scale_override;
        if (scale <= 0)
            for (int k = r; k < r + cols; ++k) scale = std::fmax(scale, std::fabs(ref[k]));
        for (int k = r; k < r + cols; ++k) {
            double e;
            if (scale == 0)
                e = got[k] == 0.0f ? 0.0 : INFINITY;
            else
                e = std::fabs((double)got[k] - ref[k]) / float_ulp_at(scale);
            if (!(e <= s.scaled)) s.scaled = e;
            const uint64_t u = ulp_distance(got[k], (float)ref[k]);
            if (u > s.elem) s.elem = u;
            const uint64_t m = ulp_distance(got[k], model[k]);
            if (m > s.model) s.model = m;
        }
    }
    ++s.inputs;
}

// Per-element scales (e.g. the sum of |terms| of a dot product: its condition).
void accumulate_each(Stat &s, const float *got, const double *ref, const float *model, int n, const double *scale)
{
    for (int k = 0; k < n; ++k) {
        const double sc = std::fmax(scale[k], std::fabs(ref[k]));
        double e;
        if (sc == 0)
            e = got[k] == 0.0f ? 0.0 : INFINITY;
        else
            e = std::fabs((double)got[k] - ref[k]) / float_ulp_at(sc);
        if (!(e <= s.scaled)) s.scaled = e;
        const uint64_t u = ulp_distance(got[k], (float)ref[k]);
        if (u > s.elem) s.elem = u;
        const uint64_t m = ulp_distance(got[k], model[k]);
        if (m > s.model) s.model = m;
    }
    ++s.inputs;
}

// ---- conversions --------------------------------------------------------------
template <class T> M4<T> to_m(const D3DMATRIX &m)
{
    M4<T> r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = (T)m.m[i][j];
    return r;
}
template <class T> V3<T> to_v(const D3DVECTOR &v) { return {(T)v.x, (T)v.y, (T)v.z}; }
M4<double> abs_m(const D3DMATRIX &m)
{
    M4<double> r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = std::fabs((double)m.m[i][j]);
    return r;
}
V3<double> abs_v(const D3DVECTOR &v) { return {std::fabs((double)v.x), std::fabs((double)v.y), std::fabs((double)v.z)}; }
template <class T> M4<T> to_t(const M4<float> &m)
{
    M4<T> r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = (T)m.m[i][j];
    return r;
}
void acc_m(Stat &s, const D3DMATRIX &got, const M4<double> &ref, const M4<float> &model)
{
    accumulate(s, &got.m[0][0], &ref.m[0][0], &model.m[0][0], 16, 4);
}

// ---- inputs -------------------------------------------------------------------
class Rng {
public:
    explicit Rng(uint32_t seed) : gen_(seed) {}
    float uniform(float lo, float hi)
    {
        const double u = (double)(gen_() >> 8) * (1.0 / 16777216.0);
        return (float)((double)lo + ((double)hi - (double)lo) * u);
    }
    D3DXVECTOR3 vec3(float lo, float hi) { return D3DXVECTOR3(uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)); }
    D3DXVECTOR3 direction()
    {
        for (;;) {
            D3DXVECTOR3 v = vec3(-1, 1);
            const float l = D3DXVec3Length(&v);
            if (l >= 0.25f && l <= 1.0f) return v;
        }
    }
    D3DXMATRIX matrix(float lo, float hi)
    {
        D3DXMATRIX m;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) m.m[i][j] = uniform(lo, hi);
        return m;
    }
    // Well-conditioned: scale*rotation*translation, or diagonally dominant.
    D3DXMATRIX well_conditioned(int kind)
    {
        if (kind == 0) {
            D3DXMATRIX s, r, t;
            D3DXMatrixScaling(&s, uniform(0.5f, 2), uniform(0.5f, 2), uniform(0.5f, 2));
            const D3DXVECTOR3 axis = direction();
            D3DXMatrixRotationAxis(&r, &axis, uniform(-3.14f, 3.14f));
            D3DXMatrixTranslation(&t, uniform(-10, 10), uniform(-10, 10), uniform(-10, 10));
            return s * r * t;
        }
        D3DXMATRIX m = matrix(-1, 1);
        for (int i = 0; i < 4; ++i) m.m[i][i] += 4.0f;
        return m;
    }
    void look_at_inputs(D3DXVECTOR3 *eye, D3DXVECTOR3 *at, D3DXVECTOR3 *up)
    {
        *eye = vec3(-100, 100);
        const D3DXVECTOR3 dir = direction();
        *at = *eye + dir * (uniform(0.1f, 100.0f) / D3DXVec3Length(&dir));
        D3DXVECTOR3 c;
        do {
            *up = direction() * uniform(0.5f, 4.0f);
            D3DXVec3Cross(&c, up, &dir);
        } while (D3DXVec3Length(&c) < 0.1f * D3DXVec3Length(up) * D3DXVec3Length(&dir));
    }

private:
    std::mt19937 gen_;
};

constexpr uint32_t kSeed = 20260513u;

// ---- the functions --------------------------------------------------------------
struct Ctx {
    long n;
    std::vector<Stat> stats;
    std::vector<std::string> glm_notes;
};

Stat &stat(Ctx &c, const char *name, uint32_t budget, const char *note = "")
{
    Stat s;
    s.name = name;
    s.budget = budget;
    s.note = note;
    c.stats.push_back(s);
    return c.stats.back();
}

void run_matrix(Ctx &c)
{
    {
        Stat &s = stat(c, "D3DXMatrixMultiply", 0, "entries in [-10,10]");
        Rng rng(kSeed);
        for (long i = 0; i < c.n; ++i) {
            const D3DXMATRIX a = rng.matrix(-10, 10), b = rng.matrix(-10, 10);
            D3DXMATRIX o;
            D3DXMatrixMultiply(&o, &a, &b);
            const M4<double> rd = multiply(to_m<double>(a), to_m<double>(b)), sc = multiply(abs_m(a), abs_m(b));
            const M4<float> rf = multiply(to_m<float>(a), to_m<float>(b));
            accumulate_each(s, &o.m[0][0], &rd.m[0][0], &rf.m[0][0], 16, &sc.m[0][0]);
        }
    }
    {
        Stat &s = stat(c, "D3DXMatrixMultiplyTranspose", 0, "entries in [-10,10]");
        Rng rng(kSeed + 1);
        for (long i = 0; i < c.n; ++i) {
            const D3DXMATRIX a = rng.matrix(-10, 10), b = rng.matrix(-10, 10);
            D3DXMATRIX o, ot;
            D3DXMatrixMultiplyTranspose(&o, &a, &b);
            D3DXMatrixTranspose(&ot, &o);  // compare in product layout
            const M4<double> rd = multiply(to_m<double>(a), to_m<double>(b)), sc = multiply(abs_m(a), abs_m(b));
            const M4<float> rf = multiply(to_m<float>(a), to_m<float>(b));
            accumulate_each(s, &ot.m[0][0], &rd.m[0][0], &rf.m[0][0], 16, &sc.m[0][0]);
        }
    }
    {
        Stat &s = stat(c, "D3DXMatrixTranspose", 0, "entries in [-10,10]");
        Rng rng(kSeed + 2);
        for (long i = 0; i < c.n; ++i) {
            const D3DXMATRIX a = rng.matrix(-10, 10);
            D3DXMATRIX o;
            D3DXMatrixTranspose(&o, &a);
            M4<double> rd;
            M4<float> rf;
            for (int r = 0; r < 4; ++r)
                for (int k = 0; k < 4; ++k) rd.m[r][k] = a.m[k][r], rf.m[r][k] = a.m[k][r];
            acc_m(s, o, rd, rf);
        }
    }
    {
        Stat &s = stat(c, "D3DXMatrixInverse", 1, "scale*rotation*translation and diagonally dominant");
        Stat &d = stat(c, "D3DXMatrixfDeterminant", 0, "same matrices; scale = largest |a0j*C0j|");
        Rng rng(kSeed + 3);
        for (long i = 0; i < c.n; ++i) {
            const D3DXMATRIX a = rng.well_conditioned((int)(i & 1));
            D3DXMATRIX o;
            float det = 0;
            D3DXMatrixInverse(&o, &det, &a);
            M4<double> rd;
            M4<float> rf;
            double dd;
            float df;
            inverse(to_m<double>(a), &rd, &dd);
            inverse(to_m<float>(a), &rf, &df);
            acc_m(s, o, rd, rf);
            const float dg = D3DXMatrixfDeterminant(&a);
            // Scale for a sum of four terms: the largest term (cancellation-proof).
            M4<double> ad = to_m<double>(a), tmp;
            double dscale = 0, ddet = 0;
            inverse(ad, &tmp, &ddet);
            for (int j = 0; j < 4; ++j) dscale = std::fmax(dscale, std::fabs(ad.m[0][j] * tmp.m[j][0] * ddet));
            accumulate(d, &dg, &dd, &df, 1, 1, dscale);
        }
    }
    {
        Stat &s = stat(c, "D3DXMatrixTranslation", 0, "offsets in [-100,100]");
        Stat &sc = stat(c, "D3DXMatrixScaling", 0, "factors in [-100,100]");
        Rng rng(kSeed + 4);
        for (long i = 0; i < c.n; ++i) {
            const float x = rng.uniform(-100, 100), y = rng.uniform(-100, 100), z = rng.uniform(-100, 100);
            D3DXMATRIX o;
            D3DXMatrixTranslation(&o, x, y, z);
            M4<double> rd = zero<double>();
            M4<float> rf = zero<float>();
            for (int k = 0; k < 4; ++k) rd.m[k][k] = rf.m[k][k] = 1;
            rd.m[3][0] = rf.m[3][0] = x;
            rd.m[3][1] = rf.m[3][1] = y;
            rd.m[3][2] = rf.m[3][2] = z;
            acc_m(s, o, rd, rf);
            D3DXMatrixScaling(&o, x, y, z);
            rd = zero<double>();
            rf = zero<float>();
            rd.m[0][0] = rf.m[0][0] = x;
            rd.m[1][1] = rf.m[1][1] = y;
            rd.m[2][2] = rf.m[2][2] = z;
            rd.m[3][3] = rf.m[3][3] = 1;
            acc_m(sc, o, rd, rf);
        }
    }
    const char *rot_names[3] = {"D3DXMatrixRotationX", "D3DXMatrixRotationY", "D3DXMatrixRotationZ"};
    for (int axis = 0; axis < 3; ++axis) {
        // Native budget for X/Y is 1; Z is listed with them here.
        Stat &s = stat(c, rot_names[axis], 1, "angle in [-2pi,2pi]; libm sinf/cosf vs sin/cos");
        Rng rng(kSeed + 5 + axis);
        for (long i = 0; i < c.n; ++i) {
            const float a = rng.uniform(-6.2831853f, 6.2831853f);
            D3DXMATRIX o;
            if (axis == 0) D3DXMatrixRotationX(&o, a);
            if (axis == 1) D3DXMatrixRotationY(&o, a);
            if (axis == 2) D3DXMatrixRotationZ(&o, a);
            acc_m(s, o, rotation<double>(axis, a), rotation<float>(axis, a));
        }
    }
    {
        Stat &s = stat(c, "D3DXMatrixRotationAxis", 32, "unnormalized axis, angle in [-2pi,2pi]");
        Rng rng(kSeed + 8);
        for (long i = 0; i < c.n; ++i) {
            const D3DXVECTOR3 v = rng.direction() * rng.uniform(0.1f, 10.0f);
            const float a = rng.uniform(-6.2831853f, 6.2831853f);
            D3DXMATRIX o;
            D3DXMatrixRotationAxis(&o, &v, a);
            acc_m(s, o, rotation_axis(to_v<double>(v), (double)a), rotation_axis(to_v<float>(v), a));
        }
    }
    {
        Stat &s = stat(c, "D3DXMatrixReflect", 32, "unnormalized normal, d in [-10,10]");
        Rng rng(kSeed + 9);
        for (long i = 0; i < c.n; ++i) {
            const D3DXVECTOR3 n = rng.direction() * rng.uniform(0.1f, 10.0f);
            const D3DXPLANE p(n.x, n.y, n.z, rng.uniform(-10, 10));
            D3DXMATRIX o;
            D3DXMatrixReflect(&o, &p);
            acc_m(s, o, reflect<double>(p.a, p.b, p.c, p.d), reflect<float>(p.a, p.b, p.c, p.d));
        }
    }
}

void run_view_projection(Ctx &c)
{
    for (int rh = 0; rh < 2; ++rh) {
        Stat &s = stat(c, rh ? "D3DXMatrixLookAtRH" : "D3DXMatrixLookAtLH", 32,
                       "eye in [-100,100]^3, |at-eye| in [0.1,100], up not near the view axis");
        Rng rng(kSeed + 10 + rh);
        for (long i = 0; i < c.n; ++i) {
            D3DXVECTOR3 eye, at, up;
            rng.look_at_inputs(&eye, &at, &up);
            D3DXMATRIX o;
            if (rh)
                D3DXMatrixLookAtRH(&o, &eye, &at, &up);
            else
                D3DXMatrixLookAtLH(&o, &eye, &at, &up);
            acc_m(s, o, look_at(to_v<double>(eye), to_v<double>(at), to_v<double>(up), rh != 0),
                  look_at(to_v<float>(eye), to_v<float>(at), to_v<float>(up), rh != 0));
        }
    }
    for (int rh = 0; rh < 2; ++rh) {
        Stat &s = stat(c, rh ? "D3DXMatrixPerspectiveOffCenterRH" : "D3DXMatrixPerspectiveOffCenterLH", 8,
                       "l,b in [-10,10], width/height in [0.1,20], zn in [0.1,10], zf-zn in [0.5,1000]");
        Rng rng(kSeed + 12 + rh);
        for (long i = 0; i < c.n; ++i) {
            const float l = rng.uniform(-10, 10), r = l + rng.uniform(0.1f, 20);
            const float b = rng.uniform(-10, 10), t = b + rng.uniform(0.1f, 20);
            const float zn = rng.uniform(0.1f, 10), zf = zn + rng.uniform(0.5f, 1000);
            D3DXMATRIX o;
            if (rh)
                D3DXMatrixPerspectiveOffCenterRH(&o, l, r, b, t, zn, zf);
            else
                D3DXMatrixPerspectiveOffCenterLH(&o, l, r, b, t, zn, zf);
            acc_m(s, o, perspective_off_center<double>(l, r, b, t, zn, zf, rh != 0),
                  perspective_off_center<float>(l, r, b, t, zn, zf, rh != 0));
        }
    }
    for (int rh = 0; rh < 2; ++rh) {
        Stat &s = stat(c, rh ? "D3DXMatrixPerspectiveRH" : "D3DXMatrixPerspectiveLH", 4,
                       "w,h in [0.1,10], zn in [0.1,10], zf-zn in [0.5,1000]");
        Rng rng(kSeed + 14 + rh);
        for (long i = 0; i < c.n; ++i) {
            const float w = rng.uniform(0.1f, 10), h = rng.uniform(0.1f, 10);
            const float zn = rng.uniform(0.1f, 10), zf = zn + rng.uniform(0.5f, 1000);
            D3DXMATRIX o;
            if (rh)
                D3DXMatrixPerspectiveRH(&o, w, h, zn, zf);
            else
                D3DXMatrixPerspectiveLH(&o, w, h, zn, zf);
            acc_m(s, o, perspective<double>(w, h, zn, zf, rh != 0), perspective<float>(w, h, zn, zf, rh != 0));
        }
    }
    for (int rh = 0; rh < 2; ++rh) {
        Stat &s = stat(c, rh ? "D3DXMatrixPerspectiveFovRH" : "D3DXMatrixPerspectiveFovLH", 4,
                       "fovy in [0.1,3], aspect in [0.5,3]; libm tanf vs tan");
        Rng rng(kSeed + 16 + rh);
        for (long i = 0; i < c.n; ++i) {
            const float fovy = rng.uniform(0.1f, 3.0f), asp = rng.uniform(0.5f, 3.0f);
            const float zn = rng.uniform(0.1f, 10), zf = zn + rng.uniform(0.5f, 1000);
            D3DXMATRIX o;
            if (rh)
                D3DXMatrixPerspectiveFovRH(&o, fovy, asp, zn, zf);
            else
                D3DXMatrixPerspectiveFovLH(&o, fovy, asp, zn, zf);
            acc_m(s, o, perspective_fov<double>(fovy, asp, zn, zf, rh != 0),
                  perspective_fov<float>(fovy, asp, zn, zf, rh != 0));
        }
    }
    for (int rh = 0; rh < 2; ++rh) {
        Stat &s = stat(c, rh ? "D3DXMatrixOrthoRH" : "D3DXMatrixOrthoLH", 16,
                       "w,h in [0.1,100], zn in [-10,10], zf-zn in [0.5,1000]");
        Rng rng(kSeed + 18 + rh);
        for (long i = 0; i < c.n; ++i) {
            const float w = rng.uniform(0.1f, 100), h = rng.uniform(0.1f, 100);
            const float zn = rng.uniform(-10, 10), zf = zn + rng.uniform(0.5f, 1000);
            D3DXMATRIX o;
            if (rh)
                D3DXMatrixOrthoRH(&o, w, h, zn, zf);
            else
                D3DXMatrixOrthoLH(&o, w, h, zn, zf);
            acc_m(s, o, ortho<double>(w, h, zn, zf, rh != 0), ortho<float>(w, h, zn, zf, rh != 0));
        }
    }
    for (int rh = 0; rh < 2; ++rh) {
        Stat &s = stat(c, rh ? "D3DXMatrixOrthoOffCenterRH" : "D3DXMatrixOrthoOffCenterLH", 32,
                       "l,b in [-100,100], width/height in [0.1,200], zn in [-10,10], zf-zn in [0.5,1000]");
        Rng rng(kSeed + 20 + rh);
        for (long i = 0; i < c.n; ++i) {
            const float l = rng.uniform(-100, 100), r = l + rng.uniform(0.1f, 200);
            const float b = rng.uniform(-100, 100), t = b + rng.uniform(0.1f, 200);
            const float zn = rng.uniform(-10, 10), zf = zn + rng.uniform(0.5f, 1000);
            D3DXMATRIX o;
            if (rh)
                D3DXMatrixOrthoOffCenterRH(&o, l, r, b, t, zn, zf);
            else
                D3DXMatrixOrthoOffCenterLH(&o, l, r, b, t, zn, zf);
            acc_m(s, o, ortho_off_center<double>(l, r, b, t, zn, zf, rh != 0),
                  ortho_off_center<float>(l, r, b, t, zn, zf, rh != 0));
        }
    }
}

void run_plane(Ctx &c)
{
    {
        Stat &s = stat(c, "D3DXPlaneFromPoints", 64,
                        "points in [-10,10]^3, triangle angles not skinny (|e1 x e2| >= |e1||e2|/4)");
        Rng rng(kSeed + 30);
        for (long i = 0; i < c.n;) {
            const D3DXVECTOR3 a = rng.vec3(-10, 10), b = rng.vec3(-10, 10), d = rng.vec3(-10, 10);
            D3DXVECTOR3 e1 = b - a, e2 = d - a, cr;
            D3DXVec3Cross(&cr, &e1, &e2);
            if (D3DXVec3Length(&cr) < 0.25f * D3DXVec3Length(&e1) * D3DXVec3Length(&e2) || D3DXVec3Length(&cr) < 1.0f)
                continue;
            ++i;
            D3DXPLANE o;
            D3DXPlaneFromPoints(&o, &a, &b, &d);
            const V4<double> rd = plane_from_points(to_v<double>(a), to_v<double>(b), to_v<double>(d));
            const V4<float> rf = plane_from_points(to_v<float>(a), to_v<float>(b), to_v<float>(d));
            // The unit normal at scale 1; d at the scale of its terms (|p1| |n|).
            const double sc[4] = {1, 1, 1, std::fabs((double)a.x * rd.x) + std::fabs((double)a.y * rd.y) + std::fabs((double)a.z * rd.z)};
            accumulate_each(s, &o.a, &rd.x, &rf.x, 4, sc);
        }
    }
    {
        Stat &s = stat(c, "D3DXPlaneFromPointNormal", 0, "point in [-10,10]^3, normal in [-1,1]^3");
        Rng rng(kSeed + 31);
        for (long i = 0; i < c.n; ++i) {
            const D3DXVECTOR3 p = rng.vec3(-10, 10), n = rng.vec3(-1, 1);
            D3DXPLANE o;
            D3DXPlaneFromPointNormal(&o, &p, &n);
            const double rd[4] = {n.x, n.y, n.z, -dot(to_v<double>(p), to_v<double>(n))};
            const float rf[4] = {n.x, n.y, n.z, -dot(to_v<float>(p), to_v<float>(n))};
            const double terms = std::fabs((double)p.x * n.x) + std::fabs((double)p.y * n.y) + std::fabs((double)p.z * n.z);
            accumulate(s, &o.a, rd, rf, 3, 1);
            accumulate(s, &o.d, rd + 3, rf + 3, 1, 1, terms);
            --s.inputs;
        }
    }
    {
        Stat &s = stat(c, "D3DXPlaneNormalize", 2, "normal in [0.1,10] length, d in [-100,100]");
        Rng rng(kSeed + 32);
        for (long i = 0; i < c.n; ++i) {
            const D3DXVECTOR3 n = rng.direction() * rng.uniform(0.1f, 10);
            const D3DXPLANE p(n.x, n.y, n.z, rng.uniform(-100, 100));
            D3DXPLANE o;
            D3DXPlaneNormalize(&o, &p);
            const V4<double> rd = plane_normalize(V4<double>{p.a, p.b, p.c, p.d});
            const V4<float> rf = plane_normalize(V4<float>{p.a, p.b, p.c, p.d});
            accumulate(s, &o.a, &rd.x, &rf.x, 3, 3);
            accumulate(s, &o.d, &rd.w, &rf.w, 1, 1);
            --s.inputs;
        }
    }
    {
        Stat &s = stat(c, "D3DXPlaneIntersectLine", 1, "unit plane, d in [-10,10], line ends in [-10,10]^3, crossing within 10");
        Rng rng(kSeed + 33);
        for (long i = 0; i < c.n;) {
            D3DXVECTOR3 n = rng.direction();
            D3DXVec3Normalize(&n, &n);
            const D3DXPLANE p(n.x, n.y, n.z, rng.uniform(-10, 10));
            const D3DXVECTOR3 v1 = rng.vec3(-10, 10), v2 = rng.vec3(-10, 10);
            V3<double> rd;
            V3<float> rf;
            const V4<double> pd = {p.a, p.b, p.c, p.d};
            if (!plane_intersect_line(pd, to_v<double>(v1), to_v<double>(v2), &rd)) continue;
            if (std::fabs(rd.x) > 10 || std::fabs(rd.y) > 10 || std::fabs(rd.z) > 10) continue;
            const V3<double> dv = sub(to_v<double>(v2), to_v<double>(v1));
            if (std::fabs(dot(V3<double>{pd.x, pd.y, pd.z}, dv)) < 0.25 * std::sqrt(dot(dv, dv))) continue;
            ++i;
            plane_intersect_line(V4<float>{p.a, p.b, p.c, p.d}, to_v<float>(v1), to_v<float>(v2), &rf);
            D3DXVECTOR3 o;
            D3DXPlaneIntersectLine(&o, &p, &v1, &v2);
            // Condition: t's numerator terms, amplified by |dir| / |n.dir|, plus |v1|.
            const V3<double> nd = {pd.x, pd.y, pd.z};
            const double num = std::fabs(pd.w) + std::fabs(nd.x * v1.x) + std::fabs(nd.y * v1.y) + std::fabs(nd.z * v1.z);
            const double amp = std::sqrt(dot(dv, dv)) / std::fabs(dot(nd, dv));
            const double k = num * amp + std::sqrt((double)v1.x * v1.x + (double)v1.y * v1.y + (double)v1.z * v1.z);
            const double sc[3] = {k, k, k};
            accumulate_each(s, &o.x, &rd.x, &rf.x, 3, sc);
        }
    }
    {
        Stat &s = stat(c, "D3DXPlaneTransform", 0, "plane and matrix entries in [-2,2]");
        Rng rng(kSeed + 34);
        for (long i = 0; i < c.n; ++i) {
            const D3DXPLANE p(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
            const D3DXMATRIX m = rng.matrix(-2, 2);
            D3DXPLANE o;
            D3DXPlaneTransform(&o, &p, &m);
            const V4<double> rd = transform4(V4<double>{p.a, p.b, p.c, p.d}, to_m<double>(m));
            const V4<float> rf = transform4(V4<float>{p.a, p.b, p.c, p.d}, to_m<float>(m));
            const V4<double> sc = transform4(V4<double>{std::fabs(p.a), std::fabs(p.b), std::fabs(p.c), std::fabs(p.d)}, abs_m(m));
            accumulate_each(s, &o.a, &rd.x, &rf.x, 4, &sc.x);
        }
    }
    {
        Stat &s = stat(c, "D3DXPlaneDot/DotCoord/DotNormal", 0, "entries in [-10,10]; scale = sum of |terms|");
        Rng rng(kSeed + 35);
        for (long i = 0; i < c.n; ++i) {
            const D3DXPLANE p(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10));
            const D3DXVECTOR4 v(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10));
            const D3DXVECTOR3 v3(v.x, v.y, v.z);
            const float got[3] = {D3DXPlaneDot(&p, &v), D3DXPlaneDotCoord(&p, &v3), D3DXPlaneDotNormal(&p, &v3)};
            const double n3 = (double)p.a * v.x + (double)p.b * v.y + (double)p.c * v.z;
            const double ref[3] = {n3 + (double)p.d * v.w, n3 + p.d, n3};
            const float f3 = p.a * v.x + p.b * v.y + p.c * v.z;
            const float model[3] = {f3 + p.d * v.w, f3 + p.d, f3};
            double sc = 0;
            const double t[5] = {(double)p.a * v.x, (double)p.b * v.y, (double)p.c * v.z, (double)p.d * v.w, p.d};
            for (double x : t) sc += std::fabs(x);  // Dot uses the first four; close enough for all three
            accumulate(s, got, ref, model, 3, 1, sc);
        }
    }
}

void run_vector(Ctx &c)
{
    {
        Stat &s = stat(c, "D3DXVec3Cross", 0, "components in [-10,10]; scale = sum of |terms|");
        Stat &d = stat(c, "D3DXVec3Dot", 0, "components in [-10,10]; scale = sum of |terms|");
        Stat &l = stat(c, "D3DXVec3Length/LengthSq", 0, "components in [-10,10]");
        Stat &nz = stat(c, "D3DXVec3Normalize", 1, "components in [-10,10]");
        Stat &lp = stat(c, "D3DXVec3Lerp", 0, "components in [-10,10], s in [0,1]; scale = largest |input|");
        Rng rng(kSeed + 40);
        for (long i = 0; i < c.n; ++i) {
            const D3DXVECTOR3 a = rng.vec3(-10, 10), b = rng.vec3(-10, 10);
            const float t = rng.uniform(0, 1);
            D3DXVECTOR3 o;
            D3DXVec3Cross(&o, &a, &b);
            const V3<double> cd = cross(to_v<double>(a), to_v<double>(b));
            const V3<float> cf = cross(to_v<float>(a), to_v<float>(b));
            const double csc[3] = {std::fabs((double)a.y * b.z) + std::fabs((double)a.z * b.y),
                                   std::fabs((double)a.z * b.x) + std::fabs((double)a.x * b.z),
                                   std::fabs((double)a.x * b.y) + std::fabs((double)a.y * b.x)};
            accumulate_each(s, &o.x, &cd.x, &cf.x, 3, csc);
            const float dg = D3DXVec3Dot(&a, &b);
            const double dd = dot(to_v<double>(a), to_v<double>(b));
            const float df = dot(to_v<float>(a), to_v<float>(b));
            const double dsc = std::fabs((double)a.x * b.x) + std::fabs((double)a.y * b.y) + std::fabs((double)a.z * b.z);
            accumulate(d, &dg, &dd, &df, 1, 1, dsc);
            const float lg[2] = {D3DXVec3Length(&a), D3DXVec3LengthSq(&a)};
            const double ld[2] = {std::sqrt(dot(to_v<double>(a), to_v<double>(a))), dot(to_v<double>(a), to_v<double>(a))};
            const float lf[2] = {std::sqrt(dot(to_v<float>(a), to_v<float>(a))), dot(to_v<float>(a), to_v<float>(a))};
            accumulate(l, lg, ld, lf, 2, 1);
            D3DXVec3Normalize(&o, &a);
            const V3<double> nd = normalize(to_v<double>(a));
            const V3<float> nf = normalize(to_v<float>(a));
            accumulate(nz, &o.x, &nd.x, &nf.x, 3, 3);
            D3DXVec3Lerp(&o, &a, &b, t);
            const double ldp[3] = {a.x + (double)t * ((double)b.x - a.x), a.y + (double)t * ((double)b.y - a.y),
                                   a.z + (double)t * ((double)b.z - a.z)};
            const float lfp[3] = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
            accumulate(lp, &o.x, ldp, lfp, 3, 3,
                       std::fmax(std::fmax(std::fabs(a.x), std::fabs(b.x)),
                                 std::fmax(std::fmax(std::fabs(a.y), std::fabs(b.y)), std::fmax(std::fabs(a.z), std::fabs(b.z)))));
            d.inputs = l.inputs = nz.inputs = lp.inputs = s.inputs;
        }
    }
    {
        Stat &t = stat(c, "D3DXVec3Transform", 0, "matrix in [-2,2] (m44 += 8), point in [-10,10]^3; scale = sum of |terms|");
        Stat &tc = stat(c, "D3DXVec3TransformCoord", 1, "same; w in [about 1, 15]");
        Stat &tn = stat(c, "D3DXVec3TransformNormal", 0, "same");
        Stat &t4 = stat(c, "D3DXVec4Transform", 0, "same, w in [-10,10]");
        Rng rng(kSeed + 41);
        for (long i = 0; i < c.n; ++i) {
            D3DXMATRIX m = rng.matrix(-2, 2);
            m._44 += 8;
            m._14 *= 0.1f;
            m._24 *= 0.1f;
            m._34 *= 0.1f;
            const D3DXVECTOR3 v = rng.vec3(-10, 10);
            const D3DXVECTOR4 v4(v.x, v.y, v.z, rng.uniform(-10, 10));
            const M4<double> md = to_m<double>(m);
            const M4<float> mf = to_m<float>(m);
            D3DXVECTOR4 o4;
            D3DXVec3Transform(&o4, &v, &m);
            const V4<double> hd = transform(to_v<double>(v), md);
            const V4<float> hf = transform(to_v<float>(v), mf);
            const V4<double> hs = transform(abs_v(v), abs_m(m));
            accumulate_each(t, &o4.x, &hd.x, &hf.x, 4, &hs.x);
            D3DXVECTOR3 o;
            D3DXVec3TransformCoord(&o, &v, &m);
            const V3<double> cd = transform_coord(to_v<double>(v), md);
            const V3<float> cf = transform_coord(to_v<float>(v), mf);
            // x/w: condition (sum|terms_x| + |x/w| sum|terms_w|) / |w|.
            const double cs[3] = {(hs.x + std::fabs(cd.x) * hs.w) / std::fabs(hd.w),
                                  (hs.y + std::fabs(cd.y) * hs.w) / std::fabs(hd.w),
                                  (hs.z + std::fabs(cd.z) * hs.w) / std::fabs(hd.w)};
            accumulate_each(tc, &o.x, &cd.x, &cf.x, 3, cs);
            D3DXVec3TransformNormal(&o, &v, &m);
            const V3<double> nd = transform_normal(to_v<double>(v), md);
            const V3<float> nf = transform_normal(to_v<float>(v), mf);
            const V3<double> ns = transform_normal(abs_v(v), abs_m(m));
            accumulate_each(tn, &o.x, &nd.x, &nf.x, 3, &ns.x);
            D3DXVec4Transform(&o4, &v4, &m);
            const V4<double> vd = transform4(V4<double>{v4.x, v4.y, v4.z, v4.w}, md);
            const V4<float> vf = transform4(V4<float>{v4.x, v4.y, v4.z, v4.w}, mf);
            const V4<double> vs = transform4(V4<double>{std::fabs(v4.x), std::fabs(v4.y), std::fabs(v4.z), std::fabs(v4.w)}, abs_m(m));
            accumulate_each(t4, &o4.x, &vd.x, &vf.x, 4, &vs.x);
        }
    }
    {
        Stat &p = stat(c, "D3DXVec3Project", 64, "LookAtLH + PerspectiveFovLH + 640x480 viewport, points in view");
        Stat &u = stat(c, "D3DXVec3Unproject", 32, "the same, from the projected points");
        Rng rng(kSeed + 42);
        D3DVIEWPORT8 vp = {0, 0, 640, 480, 0.0f, 1.0f};
        D3DXMATRIX proj;
        D3DXMatrixPerspectiveFovLH(&proj, 1.0471976f, 4.0f / 3.0f, 1.0f, 100.0f);
        for (long i = 0; i < c.n; ++i) {
            const D3DXVECTOR3 eye = rng.vec3(-5, 5), at = rng.vec3(-5, 5) + D3DXVECTOR3(0, 0, 20), up(0, 1, 0);
            D3DXMATRIX view, world;
            D3DXMatrixLookAtLH(&view, &eye, &at, &up);
            D3DXMatrixTranslation(&world, rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
            const D3DXVECTOR3 pt = at + rng.vec3(-2, 2);
            D3DXVECTOR3 o;
            D3DXVec3Project(&o, &pt, &vp, &proj, &view, &world);
            // Reference: the same pipeline in double (world*view*proj, divide, viewport).
            const M4<double> md = multiply(multiply(to_m<double>(world), to_m<double>(view)), to_m<double>(proj));
            const M4<float> mf = multiply(multiply(to_m<float>(world), to_m<float>(view)), to_m<float>(proj));
            V3<double> rd = transform_coord(to_v<double>(pt), md);
            V3<float> rf = transform_coord(to_v<float>(pt), mf);
            rd = {0 + (1 + rd.x) * 640 / 2, 0 + (1 - rd.y) * 480 / 2, 0 + rd.z * 1};
            rf = {0.0f + (1.0f + rf.x) * 640.0f / 2.0f, 0.0f + (1.0f - rf.y) * 480.0f / 2.0f, 0.0f + rf.z * (1.0f - 0.0f)};
            const double rowd[3] = {rd.x, rd.y, rd.z};
            const float rowf[3] = {rf.x, rf.y, rf.z};
            // Pixels: scale x,y by the viewport size; depth by 1.
            accumulate(p, &o.x, rowd, rowf, 2, 2, 640.0);
            accumulate(p, &o.z, rowd + 2, rowf + 2, 1, 1, 1.0);
            p.inputs -= 1;
            D3DXVECTOR3 back;
            D3DXVec3Unproject(&back, &o, &vp, &proj, &view, &world);
            M4<double> id;
            inverse(md, &id, (double *)nullptr);
            M4<float> ifl;
            inverse(mf, &ifl, (float *)nullptr);
            const V3<double> sd = {2 * ((double)o.x - 0) / 640 - 1, 1 - 2 * ((double)o.y - 0) / 480, ((double)o.z - 0) / 1};
            const V3<float> sf = {2.0f * (o.x - 0.0f) / 640.0f - 1.0f, 1.0f - 2.0f * (o.y - 0.0f) / 480.0f, (o.z - 0.0f) / (1.0f - 0.0f)};
            const V3<double> bd = transform_coord(sd, id);
            const V3<float> bf = transform_coord(sf, ifl);
            // Condition of the final transform by the (double) inverse, as for TransformCoord.
            const V4<double> hd = transform(sd, id);
            const V4<double> hs = transform(V3<double>{std::fabs(sd.x), std::fabs(sd.y), std::fabs(sd.z)}, [&] {
                M4<double> a = id;
                for (auto &row : a.m)
                    for (double &x : row) x = std::fabs(x);
                return a;
            }());
            const double us[3] = {(hs.x + std::fabs(bd.x) * hs.w) / std::fabs(hd.w), (hs.y + std::fabs(bd.y) * hs.w) / std::fabs(hd.w),
                                  (hs.z + std::fabs(bd.z) * hs.w) / std::fabs(hd.w)};
            accumulate_each(u, &back.x, &bd.x, &bf.x, 3, us);
        }
    }
}

// ---- DX8.1 additions ---------------------------------------------------------
template <class T> Q4<T> to_q(const D3DXQUATERNION &q) { return {(T)q.x, (T)q.y, (T)q.z, (T)q.w}; }
D3DXQUATERNION unit_quat(Rng &rng)
{
    for (;;) {
        D3DXQUATERNION q(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        const float l = D3DXQuaternionLength(&q);
        if (l < 0.25f || l > 1.0f) continue;
        D3DXQuaternionNormalize(&q, &q);
        return q;
    }
}
void acc_q(Stat &s, const D3DXQUATERNION &got, const Q4<double> &ref, const Q4<float> &model)
{
    accumulate(s, &got.x, &ref.x, &model.x, 4, 4);
}

void run_dx81(Ctx &c)
{
    {
        Stat &s = stat(c, "D3DXMatrixRotationQuaternion", 0, "unit quaternions");
        Stat &t = stat(c, "D3DXMatrixTransformation", 32,
                       "every argument: unit quaternions, scaling in [0.5,2], centres in [-5,5]^3, translation in "
                       "[-50,50]^3; model = the 4x4 product chain");
        Stat &a = stat(c, "D3DXMatrixAffineTransformation", 0,
                       "scaling in [0.5,2], unit quaternion, centre in [-5,5]^3, translation in [-50,50]^3; row 3 scale "
                       "= sum of |terms|");
        Rng rng(kSeed + 60);
        for (long i = 0; i < c.n; ++i) {
            const D3DXQUATERNION q = unit_quat(rng), r = unit_quat(rng);
            const D3DXVECTOR3 sv(rng.uniform(0.5f, 2), rng.uniform(0.5f, 2), rng.uniform(0.5f, 2));
            const D3DXVECTOR3 sc = rng.vec3(-5, 5), rc = rng.vec3(-5, 5), tr = rng.vec3(-50, 50);
            D3DXMATRIX o;
            D3DXMatrixRotationQuaternion(&o, &q);
            acc_m(s, o, rotation_quaternion(to_q<double>(q)), rotation_quaternion(to_q<float>(q)));
            D3DXMatrixTransformation(&o, &sc, &q, &sv, &rc, &r, &tr);
            acc_m(t, o,
                  transformation(to_v<double>(sc), to_q<double>(q), to_v<double>(sv), to_v<double>(rc),
                                 to_q<double>(r), to_v<double>(tr)),
                  transformation(to_v<float>(sc), to_q<float>(q), to_v<float>(sv), to_v<float>(rc), to_q<float>(r),
                                 to_v<float>(tr)));
            const float k = sv.x;
            D3DXMatrixAffineTransformation(&o, k, &rc, &q, &tr);
            // Reference: k R, translation rc (I - R) + t, in double; model: the same in float, native order.
            const M4<double> rd = rotation_quaternion(to_q<double>(q));
            const M4<float> rf = rotation_quaternion(to_q<float>(q));
            M4<double> ad = zero<double>(), sc_ = zero<double>();
            M4<float> af = zero<float>();
            const double cd[3] = {rc.x, rc.y, rc.z}, td[3] = {tr.x, tr.y, tr.z};
            for (int ii = 0; ii < 3; ++ii)
                for (int j = 0; j < 3; ++j) {
                    ad.m[ii][j] = (double)k * rd.m[ii][j];
                    af.m[ii][j] = k * rf.m[ii][j];
                }
            for (int ii = 0; ii < 3; ++ii)  // the 3x3 part: the largest element of its row, as acc_m
                for (int j = 0; j < 3; ++j)
                    sc_.m[ii][j] = std::fmax(std::fabs(ad.m[ii][0]), std::fmax(std::fabs(ad.m[ii][1]), std::fabs(ad.m[ii][2])));
            for (int j = 0; j < 3; ++j) {
                double v = td[j], sum = std::fabs(td[j]);
                for (int ii = 0; ii < 3; ++ii) {
                    const double term = cd[ii] * ((ii == j ? 1.0 : 0.0) - rd.m[ii][j]);
                    v += term;
                    sum += std::fabs(cd[ii]) * (std::fabs(rd.m[ii][j]) + (ii == j ? 1.0 : 0.0));
                }
                ad.m[3][j] = v;
                sc_.m[3][j] = sum;
            }
            const float cf[3] = {rc.x, rc.y, rc.z};
            af.m[3][0] = cf[0] * (1.0f - rf.m[0][0]) - cf[1] * rf.m[1][0] - cf[2] * rf.m[2][0] + tr.x;
            af.m[3][1] = cf[1] * (1.0f - rf.m[1][1]) - cf[0] * rf.m[0][1] - cf[2] * rf.m[2][1] + tr.y;
            af.m[3][2] = cf[2] * (1.0f - rf.m[2][2]) - cf[0] * rf.m[0][2] - cf[1] * rf.m[1][2] + tr.z;
            ad.m[3][3] = af.m[3][3] = 1;
            sc_.m[3][3] = 1;
            accumulate_each(a, &o.m[0][0], &ad.m[0][0], &af.m[0][0], 16, &sc_.m[0][0]);
        }
    }
    {
        Stat &s = stat(c, "D3DXMatrixRotationYawPitchRoll", 64, "angles in [-pi,pi]; libm sinf/cosf vs sin/cos");
        Stat &q = stat(c, "D3DXQuaternionRotationYawPitchRoll", 16, "angles in [-pi,pi]; libm sinf/cosf vs sin/cos");
        Rng rng(kSeed + 61);
        for (long i = 0; i < c.n; ++i) {
            const float y = rng.uniform(-3.14159f, 3.14159f), p = rng.uniform(-3.14159f, 3.14159f),
                        r = rng.uniform(-3.14159f, 3.14159f);
            D3DXMATRIX o;
            D3DXMatrixRotationYawPitchRoll(&o, y, p, r);
            acc_m(s, o, yaw_pitch_roll<double>(y, p, r), yaw_pitch_roll<float>(y, p, r));
            D3DXQUATERNION oq;
            D3DXQuaternionRotationYawPitchRoll(&oq, y, p, r);
            acc_q(q, oq, quat_yaw_pitch_roll<double>(y, p, r), quat_yaw_pitch_roll<float>(y, p, r));
        }
    }
    {
        Stat &s = stat(c, "D3DXMatrixShadow", 8,
                       "light in [-10,10]^4, unnormalized plane; scale = |P.L| + |p_i l_j| per element");
        Rng rng(kSeed + 62);
        for (long i = 0; i < c.n; ++i) {
            const D3DXVECTOR3 n = rng.direction() * rng.uniform(0.1f, 10.0f);
            const D3DXPLANE pl(n.x, n.y, n.z, rng.uniform(-10, 10));
            const D3DXVECTOR4 l(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-1, 1));
            D3DXMATRIX o;
            D3DXMatrixShadow(&o, &l, &pl);
            const V4<double> pd = plane_normalize(V4<double>{pl.a, pl.b, pl.c, pl.d});
            const V4<float> pf = plane_normalize(V4<float>{pl.a, pl.b, pl.c, pl.d});
            const double P[4] = {pd.x, pd.y, pd.z, pd.w}, L[4] = {l.x, l.y, l.z, l.w};
            const float Pf[4] = {pf.x, pf.y, pf.z, pf.w}, Lf[4] = {l.x, l.y, l.z, l.w};
            const double dd = P[0] * L[0] + P[1] * L[1] + P[2] * L[2] + P[3] * L[3];
            const double dsc = std::fabs(P[0] * L[0]) + std::fabs(P[1] * L[1]) + std::fabs(P[2] * L[2]) +
                               std::fabs(P[3] * L[3]);
            const float df = Pf[0] * Lf[0] + Pf[1] * Lf[1] + Pf[2] * Lf[2] + Pf[3] * Lf[3];
            M4<double> rd, sc;
            M4<float> rf;
            for (int ii = 0; ii < 4; ++ii)
                for (int j = 0; j < 4; ++j) {
                    rd.m[ii][j] = (ii == j ? dd : 0.0) - P[ii] * L[j];
                    rf.m[ii][j] = ii == j ? df - Pf[ii] * Lf[j] : -Pf[ii] * Lf[j];
                    sc.m[ii][j] = (ii == j ? dsc : 0.0) + std::fabs(P[ii] * L[j]);
                }
            accumulate_each(s, &o.m[0][0], &rd.m[0][0], &rf.m[0][0], 16, &sc.m[0][0]);
        }
    }
    {
        Stat &m = stat(c, "D3DXQuaternionMultiply", 0, "components in [-2,2]; scale = sum of |terms|");
        Stat &sl = stat(c, "D3DXQuaternionSlerp", 32, "unit quaternions, t in [0,1]; libm acosf/sinf vs acos/sin");
        Stat &rm = stat(c, "D3DXQuaternionRotationMatrix", 16,
                        "rotation matrices of unit quaternions (all four branches)");
        Stat &ln = stat(c, "D3DXQuaternionLn", 64, "unit quaternions with |w| <= 0.99 (1 - w^2 cancels as |w| -> 1)");
        Stat &ex = stat(c, "D3DXQuaternionExp", 16, "pure quaternions, |v| in [0.01,3]");
        Rng rng(kSeed + 63);
        for (long i = 0; i < c.n; ++i) {
            D3DXQUATERNION a(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
            D3DXQUATERNION b(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
            D3DXQUATERNION o;
            D3DXQuaternionMultiply(&o, &a, &b);
            const Q4<double> ad = to_q<double>(a), bd = to_q<double>(b);
            const Q4<double> md = quat_multiply(ad, bd);
            const Q4<float> mf = quat_multiply(to_q<float>(a), to_q<float>(b));
            const Q4<double> aa = {std::fabs(ad.x), std::fabs(ad.y), std::fabs(ad.z), std::fabs(ad.w)};
            const Q4<double> ba = {std::fabs(bd.x), std::fabs(bd.y), std::fabs(bd.z), std::fabs(bd.w)};
            const Q4<double> ms = {ba.w * aa.x + ba.x * aa.w + ba.y * aa.z + ba.z * aa.y,
                                   ba.w * aa.y + ba.x * aa.z + ba.y * aa.w + ba.z * aa.x,
                                   ba.w * aa.z + ba.x * aa.y + ba.y * aa.x + ba.z * aa.w,
                                   ba.w * aa.w + ba.x * aa.x + ba.y * aa.y + ba.z * aa.z};
            accumulate_each(m, &o.x, &md.x, &mf.x, 4, &ms.x);
            a = unit_quat(rng);
            b = unit_quat(rng);
            const float t = rng.uniform(0, 1);
            D3DXQuaternionSlerp(&o, &a, &b, t);
            acc_q(sl, o, quat_slerp(to_q<double>(a), to_q<double>(b), (double)t),
                  quat_slerp(to_q<float>(a), to_q<float>(b), t));
            D3DXMATRIX r;
            D3DXMatrixRotationQuaternion(&r, &a);
            D3DXQuaternionRotationMatrix(&o, &r);
            acc_q(rm, o, quat_rotation_matrix(to_m<double>(r)), quat_rotation_matrix(to_m<float>(r)));
            if (std::fabs(a.w) <= 0.99f) {
                D3DXQuaternionLn(&o, &a);
                acc_q(ln, o, quat_ln(to_q<double>(a)), quat_ln(to_q<float>(a)));
            }
            const D3DXVECTOR3 dir = rng.direction();
            const float len = rng.uniform(0.01f, 3.0f) / D3DXVec3Length(&dir);
            const D3DXQUATERNION p(dir.x * len, dir.y * len, dir.z * len, 0.0f);
            D3DXQuaternionExp(&o, &p);
            acc_q(ex, o, quat_exp(to_q<double>(p)), quat_exp(to_q<float>(p)));
        }
    }
    {
        Stat &h = stat(c, "D3DXVec3Hermite", 0, "points/tangents in [-10,10]^3, s in [0,1]; scale = sum of |terms|");
        Stat &cr = stat(c, "D3DXVec3CatmullRom", 0, "points in [-10,10]^3, s in [0,1]; scale = sum of |terms|");
        Stat &bc = stat(c, "D3DXVec3BaryCentric", 0, "points in [-10,10]^3, f,g in [0,1]; scale = sum of |terms|");
        Stat &x4 = stat(c, "D3DXVec4Cross", 0, "components in [-10,10]; scale = sum of |terms|");
        Rng rng(kSeed + 64);
        for (long i = 0; i < c.n; ++i) {
            const D3DXVECTOR3 v0 = rng.vec3(-10, 10), v1 = rng.vec3(-10, 10), v2 = rng.vec3(-10, 10),
                              v3 = rng.vec3(-10, 10);
            const float s = rng.uniform(0, 1), f = rng.uniform(0, 1), g = rng.uniform(0, 1);
            D3DXVECTOR3 o;
            const float *p0 = &v0.x, *p1 = &v1.x, *p2 = &v2.x, *p3 = &v3.x;
            double rd[3], sc[3];
            float rf[3];
            D3DXVec3Hermite(&o, &v0, &v1, &v2, &v3, s);
            for (int k = 0; k < 3; ++k) {
                rd[k] = hermite1<double>(p0[k], p1[k], p2[k], p3[k], s);
                rf[k] = hermite1<float>(p0[k], p1[k], p2[k], p3[k], s);
                const double sd = s;
                sc[k] = std::fabs(2 * sd * sd * sd - 3 * sd * sd + 1) * std::fabs(p0[k]) +
                        std::fabs(sd * sd * sd - 2 * sd * sd + sd) * std::fabs(p1[k]) +
                        std::fabs(-2 * sd * sd * sd + 3 * sd * sd) * std::fabs(p2[k]) +
                        std::fabs(sd * sd * sd - sd * sd) * std::fabs(p3[k]) + 3 * std::fabs(p0[k]) + std::fabs(p1[k]) +
                        3 * std::fabs(p2[k]) + std::fabs(p3[k]);  // plus the basis polynomials' own cancellation
            }
            accumulate_each(h, &o.x, rd, rf, 3, sc);
            D3DXVec3CatmullRom(&o, &v0, &v1, &v2, &v3, s);
            for (int k = 0; k < 3; ++k) {
                rd[k] = catmull_rom1<double>(p0[k], p1[k], p2[k], p3[k], s);
                rf[k] = catmull_rom1<float>(p0[k], p1[k], p2[k], p3[k], s);
                const double a = std::fabs(p0[k]), b = std::fabs(p1[k]), cc = std::fabs(p2[k]), d = std::fabs(p3[k]);
                sc[k] = 0.5 * (2 * b + (cc + a) * s + (2 * a + 5 * b + 4 * cc + d) * s * s + (d + 3 * cc + 3 * b + a) * s * s * s);
            }
            accumulate_each(cr, &o.x, rd, rf, 3, sc);
            D3DXVec3BaryCentric(&o, &v0, &v1, &v2, f, g);
            for (int k = 0; k < 3; ++k) {
                const double kd = 1.0 - (double)f - (double)g;
                const float kf = 1.0f - f - g;
                rd[k] = kd * p0[k] + (double)f * p1[k] + (double)g * p2[k];
                rf[k] = kf * p0[k] + f * p1[k] + g * p2[k];
                sc[k] = (1.0 + f + g) * std::fabs(p0[k]) + f * std::fabs(p1[k]) + g * std::fabs(p2[k]);
            }
            accumulate_each(bc, &o.x, rd, rf, 3, sc);
            const D3DXVECTOR4 a4(v0.x, v0.y, v0.z, v3.x), b4(v1.x, v1.y, v1.z, v3.y), c4(v2.x, v2.y, v2.z, v3.z);
            D3DXVECTOR4 o4;
            D3DXVec4Cross(&o4, &a4, &b4, &c4);
            const V4<double> ad{a4.x, a4.y, a4.z, a4.w}, bd{b4.x, b4.y, b4.z, b4.w}, cd{c4.x, c4.y, c4.z, c4.w};
            const V4<double> xd = vec4_cross(ad, bd, cd), xs = vec4_cross_abs(ad, bd, cd);
            const V4<float> xf = vec4_cross(V4<float>{a4.x, a4.y, a4.z, a4.w}, V4<float>{b4.x, b4.y, b4.z, b4.w},
                                            V4<float>{c4.x, c4.y, c4.z, c4.w});
            accumulate_each(x4, &o4.x, &xd.x, &xf.x, 4, &xs.x);
        }
    }
    {
        Stat &sa = stat(c, "D3DXColorAdjustSaturation", 16, "channels in [0,1], s in [0,2]; scale = sum of |terms|");
        Stat &ct = stat(c, "D3DXColorAdjustContrast", 0, "channels in [0,1], c in [0,2]; scale = sum of |terms|");
        Stat &fr = stat(c, "D3DXFresnelTerm", 1, "cos theta in [0.05,1], refraction index in [1.3,2.5]; vs-double limit 16 (a 14-operation rounding chain)");
        fr.chain_limit = 16;  // sqrt, 2 add/sub, 4 products, a division, +1, then 4 products and a division
        Rng rng(kSeed + 65);
        for (long i = 0; i < c.n; ++i) {
            const D3DXCOLOR col(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1));
            const float k = rng.uniform(0, 2);
            D3DXCOLOR o;
            D3DXColorAdjustSaturation(&o, &col, k);
            const float *cf = &col.r;
            const double gd = cf[0] * (double)0.2125f + cf[1] * (double)0.7154f + cf[2] * (double)0.0721f;
            const float gf = cf[0] * 0.2125f + cf[1] * 0.7154f + cf[2] * 0.0721f;
            double rd[4], sc[4];
            float rf[4];
            for (int j = 0; j < 3; ++j) {
                rd[j] = gd + k * (cf[j] - gd);
                rf[j] = gf + k * (cf[j] - gf);
                sc[j] = std::fabs(gd) + k * (std::fabs(cf[j]) + std::fabs(gd));
            }
            rd[3] = rf[3] = cf[3], sc[3] = std::fabs(cf[3]);
            accumulate_each(sa, &o.r, rd, rf, 4, sc);
            D3DXColorAdjustContrast(&o, &col, k);
            for (int j = 0; j < 3; ++j) {
                rd[j] = 0.5 + k * (cf[j] - 0.5);
                rf[j] = 0.5f + k * (cf[j] - 0.5f);
                sc[j] = 0.5 + k * (std::fabs(cf[j]) + 0.5);
            }
            accumulate_each(ct, &o.r, rd, rf, 4, sc);
            const float cth = rng.uniform(0.05f, 1.0f), n = rng.uniform(1.3f, 2.5f);
            const float fg = D3DXFresnelTerm(cth, n);
            const double fd = fresnel<double>(cth, n);
            const float ff = fresnel<float>(cth, n);
            accumulate(fr, &fg, &fd, &ff, 1, 1);
        }
    }
}

#ifdef D3DX_COMPAT_HAVE_GLM
void run_glm(Ctx &c)
{
    {
        Stat s, dist;
        s.name = "glm::lookAtLH (float)";
        s.budget = 32;
        Rng rng(kSeed + 10);
        uint64_t worst_vs_ours = 0;
        double worst_scaled_vs_ours = 0;
        for (long i = 0; i < c.n; ++i) {
            D3DXVECTOR3 eye, at, up;
            rng.look_at_inputs(&eye, &at, &up);
            const glm::mat4 g = glm::lookAtLH(glm::vec3(eye.x, eye.y, eye.z), glm::vec3(at.x, at.y, at.z),
                                              glm::vec3(up.x, up.y, up.z));
            const float *gp = glm::value_ptr(g);  // same memory layout as the D3DX matrix
            D3DXMATRIX ours;
            D3DXMatrixLookAtLH(&ours, &eye, &at, &up);
            const M4<double> rd = look_at(to_v<double>(eye), to_v<double>(at), to_v<double>(up), false);
            const M4<float> rf = look_at(to_v<float>(eye), to_v<float>(at), to_v<float>(up), false);
            accumulate(s, gp, &rd.m[0][0], &rf.m[0][0], 16, 4);
            for (int k = 0; k < 16; ++k) {
                worst_vs_ours = std::max(worst_vs_ours, ulp_distance(gp[k], (&ours._11)[k]));
                const double row_scale = std::fmax(std::fmax(std::fabs(rd.m[k / 4][0]), std::fabs(rd.m[k / 4][1])),
                                                   std::fmax(std::fabs(rd.m[k / 4][2]), std::fabs(rd.m[k / 4][3])));
                worst_scaled_vs_ours = std::fmax(worst_scaled_vs_ours, std::fabs((double)gp[k] - (&ours._11)[k]) /
                                                                           float_ulp_at(row_scale));
            }
        }
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "glm::lookAtLH (GLM %d.%d.%d, float) on the same %ld inputs as D3DXMatrixLookAtLH: "
                      "%.2f row-scaled ULP from the double D3DX formula (ours: see the D3DXMatrixLookAtLH row), "
                      "%.2f row-scaled / %s elementwise ULP from our result, and %s ULP from the native-order "
                      "float model. GLM normalizes x = up x z *before* forming y = z x x, and normalizes "
                      "with v * inversesqrt(dot(v, v)); D3DX forms y from the unnormalized x and divides by "
                      "the length.",
                      GLM_VERSION_MAJOR, GLM_VERSION_MINOR, GLM_VERSION_PATCH, c.n, s.scaled,
                      worst_scaled_vs_ours,
                      worst_vs_ours == UINT64_MAX ? "sign-mismatch" : std::to_string(worst_vs_ours).c_str(),
                      s.model == UINT64_MAX ? "sign-mismatch" : std::to_string(s.model).c_str());
        c.glm_notes.push_back(buf);
        // eye == at: D3DX gives a zero basis; GLM normalizes a zero vector.
        const glm::mat4 g0 = glm::lookAtLH(glm::vec3(1, 2, 3), glm::vec3(1, 2, 3), glm::vec3(0, 1, 0));
        std::snprintf(buf, sizeof buf,
                      "Degenerate eye == at: D3DXMatrixLookAtLH returns a zero 3x3 block (normalize(0) = 0); "
                      "glm::lookAtLH returns %s (m00 = %g).",
                      std::isnan(g0[0][0]) ? "NaN" : "finite values", (double)g0[0][0]);
        c.glm_notes.push_back(buf);
    }
    {
        // GLM's nearest equivalent of PerspectiveOffCenterLH: frustumLH_ZO. Map the near
        // rectangle's corner (l, b, zn) through both.
        const float l = -1, r = 3, b = -2, t = 2, zn = 1, zf = 5;
        const glm::mat4 g = glm::frustumLH_ZO(l, r, b, t, zn, zf);
        const glm::vec4 gc = g * glm::vec4(l, b, zn, 1);
        D3DXMATRIX d;
        D3DXMatrixPerspectiveOffCenterLH(&d, l, r, b, t, zn, zf);
        const D3DXVECTOR3 corner(l, b, zn);
        D3DXVECTOR3 dc;
        D3DXVec3TransformCoord(&dc, &corner, &d);
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "glm::frustumLH_ZO(l=-1, r=3, b=-2, t=2, 1, 5) (GLM %d.%d.%d) maps the near corner (l, b) to "
                      "NDC (%g, %g); D3DXMatrixPerspectiveOffCenterLH maps it to (%g, %g). GLM's m20/m21 are "
                      "(r+l)/(r-l) and (t+b)/(t-b), the opposite sign of D3DX's (l+r)/(l-r) and (t+b)/(b-t): "
                      "an off-centre frustum comes out mirrored about the centre -- the class of bug behind the "
                      "article's Figures 8-10. Do not substitute it for the D3DX function.",
                      GLM_VERSION_MAJOR, GLM_VERSION_MINOR, GLM_VERSION_PATCH, (double)(gc.x / gc.w),
                      (double)(gc.y / gc.w), (double)dc.x, (double)dc.y);
        c.glm_notes.push_back(buf);
    }
}
#endif

// ---- report -------------------------------------------------------------------------
// A function passes when its distance to the native-order model is within its native
// budget, and its error vs double stays within max(budget, 8) scaled ULPs.
double accuracy_limit(const Stat &s) { return std::fmax(std::fmax(8.0, (double)s.budget), s.chain_limit); }
bool passes(const Stat &s) { return s.model <= s.budget && s.scaled <= accuracy_limit(s); }

std::string u64(uint64_t v) { return v == UINT64_MAX ? std::string("inf") : std::to_string(v); }

// Markdown table cells: escape the pipes in |x| notation.
std::string cell(const std::string &s)
{
    std::string o;
    for (char ch : s) {
        if (ch == '|') o += '\\';
        o += ch;
    }
    return o;
}

std::string extremes();
std::string native_vectors();

std::string render(const Ctx &c)
{
    std::string o;
    char buf[1024];
    o += "# D3DX8 math accuracy\n\n";
    o += "Generated by `bench/math_accuracy.cpp` (`math_accuracy --out docs/math-accuracy.md`); do not edit by "
         "hand. Seeded inputs (`std::mt19937`, seed 20260513, portable uniform mapping), ";
    std::snprintf(buf, sizeof buf, "%ld inputs per function.\n\n", c.n);
    o += buf;
    o += "Columns:\n\n"
         "- **scaled ULP vs double**: worst |float - double| over all inputs and elements, in ULPs of the scale "
         "at which the rounding happens. For sums of products (Multiply, Transform*, Dot, Cross, PlaneTransform, "
         "PlaneDot*) that is the element's sum of |terms| (its condition); for TransformCoord/Unproject the "
         "condition of the final x/w; for PlaneIntersectLine the numerator's terms amplified by |dir|/|n.dir|; "
         "otherwise the largest reference element of the same matrix row / vector. This is the float32 "
         "formula's own rounding error: native D3DX, evaluating the same formula, has the same.\n"
         "- **elementwise ULP vs double**: the same error in ULPs of each element itself. Elements that come "
         "out near zero through cancellation (e.g. 1 - 2a^2 for a near 1/sqrt 2) make this large for any float "
         "implementation, native included; shown for honesty, not checked.\n"
         "- **ULP vs native order**: distance to an independent float evaluation of the documented formula in "
         "native D3DX order (`bench/math_reference.h`). 0 = bit-identical to that order, which is what makes "
         "our numbers native numbers. A reordered sum, an FMA contraction or -ffast-math shows up here.\n"
         "- **native budget**: the per-assertion ULP budget native conformance suites use for the distance "
         "between an implementation and native D3DX (Wine's d3dx9 math tests, which pass on Windows; 0 = exact).\n"
         "- **check**: `math_accuracy --check` (ctest `math.accuracy_within_budget`) requires "
         "ULP vs native order <= native budget, and scaled ULP vs double <= max(native budget, 8) (8 ULPs "
         "covers the cofactor inverse's rounding chain: 2x2 minor, 3-term sum, 4-term determinant, "
         "reciprocal, product); D3DXFresnelTerm, a longer chain, is allowed 16 (stated in its row).\n\n";
    o += "| function | scaled ULP vs double | elementwise ULP vs double | ULP vs native order | native budget | "
         "inputs | check | input ranges |\n";
    o += "|---|---:|---:|---:|---:|---:|:---:|---|\n";
    for (const Stat &s : c.stats) {
        std::snprintf(buf, sizeof buf, "| %s | %.2f | %s | %s | %u | %ld | %s | %s |\n", s.name.c_str(), s.scaled,
                      u64(s.elem).c_str(), u64(s.model).c_str(), s.budget, s.inputs, passes(s) ? "ok" : "**over**",
                      cell(s.note).c_str());
        o += buf;
    }
    o += "\nNotes:\n\n"
         "- Rotation, perspective-fov: the reference uses double sin/cos/tan of the same float angle, so the "
         "column includes libm's sinf/cosf/tanf error (glibc: < 1 ULP). Native D3DX uses the x87/SSE "
         "equivalents; the budget covers that.\n"
         "- Exact-budget functions (Multiply, Transform, ...) are exact *against native*, because the order of "
         "operations is the same (the ULP-vs-native-order column is 0); against the exact real result a "
         "4-term float dot product is of course off by up to a couple of ULPs.\n"
         "- Structural zeros are exactly zero in every function (pinned by the unit tests).\n"
         "- Quaternion Ln, Fresnel: the native formulas lose accuracy through cancellation near |w| = 1 "
         "(1 - w^2) and for refraction indices near 1 (g - cos theta); the input ranges stop short of those "
         "limits, and native D3DX, evaluating the same formulas, loses the same.\n";
    o += native_vectors();
    o += extremes();
    if (!c.glm_notes.empty()) {
        o += "\n## GLM comparison (\"GLM's lookAtLH orders operations differently\")\n\n";
        for (const std::string &n : c.glm_notes) o += "- " + n + "\n";
    }
    return o;
}

// The DX8.1 functions whose native numbers are pinned by tests/math with the
// vectors of Wine's d3dx9 math tests (recorded on Windows) and Wine's budgets.
std::string native_vectors()
{
    struct Row {
        const char *functions, *budget, *test;
    };
    static const Row rows[] = {
        {"D3DXMatrixTransformation (63 NULL/non-NULL argument combinations; integer scaling-rotation cases)",
         "0 / 8 / 32; 512 and 2048 for the three combinations where native treats the centres differently",
         "NativeTransformation.*"},
        {"D3DXMatrixAffineTransformation (every NULL combination)", "0", "NativeAffineTransformation.*"},
        {"D3DXMatrixRotationQuaternion (unnormalized q)", "0", "NativeRotationQuaternion.*"},
        {"D3DXMatrixRotationYawPitchRoll", "64", "NativeRotationYawPitchRoll.*"},
        {"D3DXMatrixShadow", "8", "NativeShadow.*"},
        {"D3DXQuaternionBaryCentric", "1", "NativeQuaternion.BaryCentric"},
        {"D3DXQuaternionExp (incl. the zero vector)", "0 / 8 / 16", "NativeQuaternion.ExpLnAndNormCases"},
        {"D3DXQuaternionLn (incl. w >= 1 and w == -1)", "0 / 1 / 32 / 64", "NativeQuaternion.ExpLnAndNormCases"},
        {"D3DXQuaternionInverse, Multiply, Normalize", "0, 0, 1", "NativeQuaternion.InverseMultiplyNormalize"},
        {"D3DXQuaternionRotationAxis (incl. zero axis), RotationYawPitchRoll", "64 / 8, 16",
         "NativeQuaternion.RotationAxisAndYawPitchRoll"},
        {"D3DXQuaternionRotationMatrix (all branches, traces 0.49 to 2.0)", "4 to 64",
         "NativeQuaternion.RotationMatrixAllBranches"},
        {"D3DXQuaternionSlerp (linear, shorter-arc and spherical branches)", "2 / 4 / 32", "NativeQuaternion.Slerp"},
        {"D3DXQuaternionSquad", "2", "NativeQuaternion.Squad"},
        {"D3DXQuaternionSquadSetup (incl. aliased outputs, hemisphere flips)", "0 / 4 / 16 / 32",
         "NativeQuaternion.SquadSetupWineVectorsAndAliasing"},
        {"D3DXQuaternionToAxisAngle (incl. NULL outputs)", "0 / 1", "NativeQuaternion.ToAxisAngle"},
        {"D3DXQuaternionLength, LengthSq, Dot, Identity, IsIdentity, Conjugate", "0",
         "NativeQuaternion.InlineHelpersAndNull"},
        {"D3DXVec2 Add, BaryCentric, CatmullRom, CCW, Dot, Hermite, Length, LengthSq, Lerp, Maximize, Minimize, "
         "Normalize, Scale, Subtract, Transform, TransformCoord, TransformNormal",
         "0 (TransformCoord 1)", "NativeVector2.AllFunctions"},
        {"D3DXVec3 BaryCentric, CatmullRom, Hermite", "0", "NativeVector3.SplinesAndBaryCentric"},
        {"D3DXVec4 Add, BaryCentric, CatmullRom, Cross, Dot, Hermite, Length, LengthSq, Lerp, Maximize, Minimize, "
         "Normalize, Scale, Subtract, Transform",
         "0 (Normalize 1)", "NativeVector4.AllFunctions"},
        {"D3DXColor Add, AdjustContrast, AdjustSaturation, Lerp, Modulate, Negative, Scale, Subtract",
         "0 / 1; AdjustSaturation 16; Lerp 1 (see below)", "NativeColor.AllFunctions"},
        {"D3DXFresnelTerm", "1", "NativeFresnel.WineVector"},
        {"ID3DXMatrixStack (Wine's push/pop/load sequence), D3DXCreateMatrixStack", "0 (bitwise)",
         "MatrixStack.*"},
    };
    std::string o = "\n## DX8.1 functions pinned to native vectors\n\n"
                    "tests/math checks these with the vectors of Wine's d3dx9 math tests (expected values recorded "
                    "on native Windows D3DX) and Wine's per-assertion ULP budgets; the random-input rows above "
                    "measure the same functions' rounding.\n\n"
                    "| functions | ULP budget (per case) | test |\n|---|---|---|\n";
    for (const Row &r : rows) o += std::string("| ") + r.functions + " | " + r.budget + " | `" + r.test + "` |\n";
    o += "\n- D3DXColorLerp and the other inline helpers are compiled from the header, so on Windows Wine's "
         "expectations come from Wine's header formula ((1-s)c1 + s c2 for ColorLerp). DX8.1 programs compile the "
         "SDK's d3dx8math.inl, whose c1 + s(c2 - c1) we keep: 1 ULP from Wine's value in one channel of Wine's "
         "vector.\n"
         "- D3DXMatrixTransformation: D3DX8 documents the nine-factor chain; a NULL scaling drops the scaling "
         "centre and scaling rotation, a NULL rotation drops the rotation centre.\n";
    return o;
}

// Behaviour at the ends of float range, computed live (pinned by tests/math/test_extremes.cpp).
std::string extremes()
{
    std::string o = "\n## At the extremes of float range\n\n"
                    "Native D3DX has no range safeguards; these follow from its float32 formulas and are "
                    "reproduced (tests/math/test_extremes.cpp pins them):\n\n";
    char buf[512];
    D3DXVECTOR3 v, r;
    v = D3DXVECTOR3(1e-22f, 0, 0);
    D3DXVec3Normalize(&r, &v);
    std::snprintf(buf, sizeof buf,
                  "- D3DXVec3Normalize: squared lengths below ~1.2e-38 are denormal: (1e-22, 0, 0) normalizes to "
                  "(%.6g, 0, 0). Below ~1e-23 (underflow to 0) and above ~1.8e19 (overflow to inf) the result is "
                  "the zero vector.\n",
                  (double)r.x);
    o += buf;
    D3DXMATRIX s, inv;
    float det = 0;
    D3DXMatrixScaling(&s, 1e-13f, 1e-13f, 1e-13f);
    D3DXMatrixInverse(&inv, &det, &s);
    std::snprintf(buf, sizeof buf,
                  "- D3DXMatrixInverse: only det == 0 is singular. Uniform scale 1e-13 has det = %g (denormal), "
                  "1/det overflows, and the returned \"inverse\" has m11 = %g and NaN off the diagonal; scale "
                  "1e13 has det = inf and returns a zero matrix. Both return success.\n",
                  (double)det, (double)inv._11);
    o += buf;
    D3DXMATRIX p;
    D3DXMatrixPerspectiveOffCenterLH(&p, -1e-3f, 1e-3f, -1e-3f, 1e-3f, 1e-3f, 1e6f);
    const D3DXVECTOR3 a(0, 0, 1e3f), b(0, 0, 1e5f);
    D3DXVECTOR3 pa, pb;
    D3DXVec3TransformCoord(&pa, &a, &p);
    D3DXVec3TransformCoord(&pb, &b, &p);
    std::snprintf(buf, sizeof buf,
                  "- D3DXMatrixPerspectiveOffCenterLH with zn = 1e-3, zf = 1e6: depth at z = 1e3 is %.9g, at "
                  "z = 1e5 already %.9g (= far). Keep zf/zn small in the reflection pass (article step 9).\n",
                  (double)pa.z, (double)pb.z);
    o += buf;
    const D3DXPLANE tiny(1e-23f, 0, 0, 0);
    D3DXMatrixReflect(&p, &tiny);
    std::snprintf(buf, sizeof buf,
                  "- D3DXMatrixReflect of a plane whose |n|^2 under- or overflows (e.g. (1e-23, 0, 0, 0)) is the "
                  "identity (%s): the plane normalizes to zero.\n",
                  D3DXMatrixIsIdentity(&p) ? "checked" : "NOT the identity?");
    o += buf;
    o += "- D3DXMatrixLookAtLH computes at - eye in float: at x = 1e7 (float spacing 1) a 0.3 sideways offset of "
         "the target is lost. Keep cameras and mirrors near the origin, or re-centre the scene.\n";
    return o;
}

bool write_atomically(const std::string &path, const std::string &text)
{
    const std::string tmp = path + ".tmp." + std::to_string((long)getpid());
    FILE *f = std::fopen(tmp.c_str(), "wb");
    if (!f) {
        std::fprintf(stderr, "math_accuracy: cannot write %s: %s\n", tmp.c_str(), std::strerror(errno));
        return false;
    }
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    if (std::fclose(f) != 0 || !ok) {
        std::fprintf(stderr, "math_accuracy: writing %s failed\n", tmp.c_str());
        std::remove(tmp.c_str());
        return false;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::fprintf(stderr, "math_accuracy: cannot rename %s to %s: %s\n", tmp.c_str(), path.c_str(),
                     std::strerror(errno));
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

void usage(FILE *f)
{
    std::fprintf(f,
                 "usage: math_accuracy [--out FILE] [--inputs N] [--check]\n"
                 "  --out FILE   write the Markdown report to FILE (atomically; default: print to stdout)\n"
                 "  --inputs N   random inputs per function (default 100000)\n"
                 "  --check      exit 1 if any function exceeds its budget\n");
}

}  // namespace

int main(int argc, char **argv)
{
    std::string out;
    bool check = false;
    long n = 100000;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--out" && i + 1 < argc) {
            out = argv[++i];
        } else if (a == "--inputs" && i + 1 < argc) {
            char *end = nullptr;
            n = std::strtol(argv[++i], &end, 10);
            if (!end || *end || n <= 0) {
                std::fprintf(stderr, "math_accuracy: --inputs needs a positive integer, got '%s'\n", argv[i]);
                return 2;
            }
        } else if (a == "--check") {
            check = true;
        } else if (a == "--help" || a == "-h") {
            usage(stdout);
            return 0;
        } else {
            std::fprintf(stderr, "math_accuracy: unknown or incomplete argument '%s'\n", a.c_str());
            usage(stderr);
            return 2;
        }
    }
    Ctx c;
    c.n = n;
    c.stats.reserve(128);  // Stat references stay valid while a section fills them
    run_matrix(c);
    run_view_projection(c);
    run_plane(c);
    run_vector(c);
    run_dx81(c);
#ifdef D3DX_COMPAT_HAVE_GLM
    run_glm(c);
#endif
    const std::string text = render(c);
    if (out.empty())
        std::fputs(text.c_str(), stdout);
    else if (!write_atomically(out, text))
        return 3;
    int over = 0;
    for (const Stat &s : c.stats)
        if (!passes(s)) {
            ++over;
            std::fprintf(stderr, "math_accuracy: %s over budget: %.2f scaled ULP vs double (limit %.0f), %s ULP vs native order (budget %u)\n",
                         s.name.c_str(), s.scaled, accuracy_limit(s), u64(s.model).c_str(), s.budget);
        }
    if (check && over) return 1;
    std::fprintf(stderr, "math_accuracy: %zu functions, %d over budget%s\n", c.stats.size(), over,
                 out.empty() ? "" : (", wrote " + out).c_str());
    return 0;
}
