// fuzz_math - every d3dx8math.h function on arbitrary float bit patterns
// (NaN, inf, denormals, huge). Checks, besides "no crash / no UB / no hang":
//  - every function returns pOut (Inverse / PlaneIntersectLine: pOut or NULL);
//  - D3DXMatrixInverse returns NULL exactly when D3DXMatrixfDeterminant == 0, and
//    then writes neither *pOut nor *pDeterminant; otherwise *pDeterminant is that
//    determinant, bit for bit (shared adjugate);
//  - PlaneIntersectLine returns NULL (pOut untouched) exactly when the line is
//    parallel (plane normal . (v2 - v1) == 0);
//  - every function whose pOut may alias an input (all but the documented
//    PlaneFromPointNormal point-aliasing quirk) gives in place the same bits it
//    gives out of place.
#include <d3dx8math.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

struct Pool {
    const uint8_t *data;
    size_t size;
    size_t pos = 0;
    float f()
    {
        uint32_t bits = 0;
        for (int i = 0; i < 4; ++i) bits = (bits << 8) | (pos < size ? data[pos++] : 0u);
        float v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    }
    D3DXVECTOR3 v3() { float x = f(), y = f(), z = f(); return D3DXVECTOR3(x, y, z); }
    D3DXVECTOR4 v4() { float x = f(), y = f(), z = f(), w = f(); return D3DXVECTOR4(x, y, z, w); }
    D3DXPLANE pl() { float a = f(), b = f(), c = f(), d = f(); return D3DXPLANE(a, b, c, d); }
    D3DXMATRIX m()
    {
        D3DXMATRIX r;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) r.m[i][j] = f();
        return r;
    }
};

[[noreturn]] void fail(const char *what)
{
    std::fprintf(stderr, "fuzz_math: semantic check failed: %s\n", what);
    std::abort();
}
#define CHECK(cond) \
    do {            \
        if (!(cond)) fail(#cond); \
    } while (0)

template <class T> bool same_bits(const T &a, const T &b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }
template <class T> T poison()
{
    T t;
    std::memset(&t, 0xA5, sizeof t);
    return t;
}

// Out of place vs in place (pOut aliasing the input `which`), both must return pOut.
#define UNARY_ALIAS(T, call_out, call_in) \
    do { \
        T out = poison<T>(); \
        CHECK((call_out) == &out); \
        CHECK((call_in) == &in); \
        CHECK(same_bits(out, in)); \
    } while (0)

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    Pool p{data, size};
    const D3DXMATRIX M1 = p.m(), M2 = p.m();
    const D3DXVECTOR3 A = p.v3(), B = p.v3(), C = p.v3();
    const D3DXVECTOR4 V4 = p.v4();
    const D3DXPLANE P = p.pl();
    const float s = p.f(), t = p.f(), u = p.f(), w = p.f(), zn = p.f(), zf = p.f();
    D3DVIEWPORT8 vp;
    {
        // Viewport fields are DWORDs: any bits, min/max Z any floats.
        uint32_t x = 0, y = 0, wd = 0, ht = 0;
        for (int i = 0; i < 4; ++i) {
            x = (x << 8) | (p.pos < size ? data[p.pos++] : 0u);
        }
        y = x * 2654435761u, wd = x ^ 0x5bd1e995u, ht = (x >> 7) | 1u;
        vp.X = x; vp.Y = y; vp.Width = wd; vp.Height = ht;
        vp.MinZ = p.f(); vp.MaxZ = p.f();
    }

    // ---- inline vector helpers ----
    (void)D3DXVec3Length(&A);
    (void)D3DXVec3LengthSq(&A);
    (void)D3DXVec3Dot(&A, &B);
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(), in = A; CHECK(D3DXVec3Cross(&o, &A, &B) == &o); CHECK(D3DXVec3Cross(&in, &in, &B) == &in); CHECK(same_bits(o, in)); }
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(), in = B; CHECK(D3DXVec3Cross(&o, &A, &B) == &o); CHECK(D3DXVec3Cross(&in, &A, &in) == &in); CHECK(same_bits(o, in)); }
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(), in = A; CHECK(D3DXVec3Add(&o, &A, &B) == &o); CHECK(D3DXVec3Add(&in, &in, &B) == &in); CHECK(same_bits(o, in)); }
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(), in = A; CHECK(D3DXVec3Subtract(&o, &A, &B) == &o); CHECK(D3DXVec3Subtract(&in, &in, &B) == &in); CHECK(same_bits(o, in)); }
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(), in = A; CHECK(D3DXVec3Minimize(&o, &A, &B) == &o); CHECK(D3DXVec3Minimize(&in, &in, &B) == &in); CHECK(same_bits(o, in)); }
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(), in = A; CHECK(D3DXVec3Maximize(&o, &A, &B) == &o); CHECK(D3DXVec3Maximize(&in, &in, &B) == &in); CHECK(same_bits(o, in)); }
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(), in = A; CHECK(D3DXVec3Scale(&o, &A, s) == &o); CHECK(D3DXVec3Scale(&in, &in, s) == &in); CHECK(same_bits(o, in)); }
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(), in = B; CHECK(D3DXVec3Lerp(&o, &A, &B, s) == &o); CHECK(D3DXVec3Lerp(&in, &A, &in, s) == &in); CHECK(same_bits(o, in)); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixIdentity(&o) == &o); CHECK(D3DXMatrixIsIdentity(&o)); }
    (void)D3DXMatrixIsIdentity(&M1);
    (void)D3DXPlaneDot(&P, &V4);
    (void)D3DXPlaneDotCoord(&P, &A);
    (void)D3DXPlaneDotNormal(&P, &A);

    // ---- vectors ----
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(), in = A; CHECK(D3DXVec3Normalize(&o, &A) == &o); CHECK(D3DXVec3Normalize(&in, &in) == &in); CHECK(same_bits(o, in)); }
    { D3DXVECTOR4 o = poison<D3DXVECTOR4>(); CHECK(D3DXVec3Transform(&o, &A, &M1) == &o); }
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(), in = A; CHECK(D3DXVec3TransformCoord(&o, &A, &M1) == &o); CHECK(D3DXVec3TransformCoord(&in, &in, &M1) == &in); CHECK(same_bits(o, in)); }
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(), in = A; CHECK(D3DXVec3TransformNormal(&o, &A, &M1) == &o); CHECK(D3DXVec3TransformNormal(&in, &in, &M1) == &in); CHECK(same_bits(o, in)); }
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(), in = A; CHECK(D3DXVec3Project(&o, &A, &vp, &M1, &M2, &M1) == &o); CHECK(D3DXVec3Project(&in, &in, &vp, &M1, &M2, &M1) == &in); CHECK(same_bits(o, in)); }
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(), in = A; CHECK(D3DXVec3Unproject(&o, &A, &vp, &M1, &M2, &M1) == &o); CHECK(D3DXVec3Unproject(&in, &in, &vp, &M1, &M2, &M1) == &in); CHECK(same_bits(o, in)); }
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(); CHECK(D3DXVec3Project(&o, &A, &vp, nullptr, nullptr, nullptr) == &o); }
    { D3DXVECTOR3 o = poison<D3DXVECTOR3>(); CHECK(D3DXVec3Unproject(&o, &A, &vp, nullptr, nullptr, nullptr) == &o); }
    { D3DXVECTOR4 o = poison<D3DXVECTOR4>(), in = V4; CHECK(D3DXVec4Transform(&o, &V4, &M1) == &o); CHECK(D3DXVec4Transform(&in, &in, &M1) == &in); CHECK(same_bits(o, in)); }

    // ---- matrices ----
    const float det = D3DXMatrixfDeterminant(&M1);
    { D3DXMATRIX o = poison<D3DXMATRIX>(), in = M1; CHECK(D3DXMatrixTranspose(&o, &M1) == &o); CHECK(D3DXMatrixTranspose(&in, &in) == &in); CHECK(same_bits(o, in)); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(), in = M1; CHECK(D3DXMatrixMultiply(&o, &M1, &M2) == &o); CHECK(D3DXMatrixMultiply(&in, &in, &M2) == &in); CHECK(same_bits(o, in)); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(), in = M2; CHECK(D3DXMatrixMultiply(&o, &M1, &M2) == &o); CHECK(D3DXMatrixMultiply(&in, &M1, &in) == &in); CHECK(same_bits(o, in)); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(), in = M1; CHECK(D3DXMatrixMultiply(&o, &M1, &M1) == &o); CHECK(D3DXMatrixMultiply(&in, &in, &in) == &in); CHECK(same_bits(o, in)); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(), in = M1; CHECK(D3DXMatrixMultiplyTranspose(&o, &M1, &M2) == &o); CHECK(D3DXMatrixMultiplyTranspose(&in, &in, &M2) == &in); CHECK(same_bits(o, in)); }
    {
        D3DXMATRIX o = poison<D3DXMATRIX>();
        float d = -12345.0f;
        D3DXMATRIX *r = D3DXMatrixInverse(&o, &d, &M1);
        if (det == 0.0f) {
            CHECK(r == nullptr);
            CHECK(same_bits(o, poison<D3DXMATRIX>()));
            CHECK(d == -12345.0f);
            D3DXMATRIX in = M1;
            CHECK(D3DXMatrixInverse(&in, nullptr, &in) == nullptr);
            CHECK(same_bits(in, M1));
        } else {
            CHECK(r == &o);
            CHECK(same_bits(d, det));
            D3DXMATRIX in = M1;
            CHECK(D3DXMatrixInverse(&in, nullptr, &in) == &in);
            CHECK(same_bits(o, in));
        }
    }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixScaling(&o, s, t, u) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixTranslation(&o, s, t, u) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixRotationX(&o, s) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixRotationY(&o, s) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixRotationZ(&o, s) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixRotationAxis(&o, &A, s) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixLookAtRH(&o, &A, &B, &C) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixLookAtLH(&o, &A, &B, &C) == &o); }
    {
        // pOut aliasing the memory of the eye/at/up vectors (test_view_projection's case).
        D3DXMATRIX o = poison<D3DXMATRIX>();
        D3DXMatrixLookAtLH(&o, &A, &B, &C);
        D3DXMATRIX in;
        std::memset(&in, 0, sizeof in);
        D3DXVECTOR3 *e = reinterpret_cast<D3DXVECTOR3 *>(&in.m[0][0]);
        D3DXVECTOR3 *a = reinterpret_cast<D3DXVECTOR3 *>(&in.m[1][0]);
        D3DXVECTOR3 *up = reinterpret_cast<D3DXVECTOR3 *>(&in.m[2][0]);
        *e = A; *a = B; *up = C;
        CHECK(D3DXMatrixLookAtLH(&in, e, a, up) == &in);
        CHECK(same_bits(o, in));
    }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixPerspectiveRH(&o, s, t, zn, zf) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixPerspectiveLH(&o, s, t, zn, zf) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixPerspectiveFovRH(&o, s, t, zn, zf) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixPerspectiveFovLH(&o, s, t, zn, zf) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixPerspectiveOffCenterRH(&o, s, t, u, w, zn, zf) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixPerspectiveOffCenterLH(&o, s, t, u, w, zn, zf) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixOrthoRH(&o, s, t, zn, zf) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixOrthoLH(&o, s, t, zn, zf) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixOrthoOffCenterRH(&o, s, t, u, w, zn, zf) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixOrthoOffCenterLH(&o, s, t, u, w, zn, zf) == &o); }
    { D3DXMATRIX o = poison<D3DXMATRIX>(); CHECK(D3DXMatrixReflect(&o, &P) == &o); }
    {
        // Reflect reading a plane that lives inside pOut.
        D3DXMATRIX o = poison<D3DXMATRIX>();
        D3DXMatrixReflect(&o, &P);
        D3DXMATRIX in = poison<D3DXMATRIX>();
        D3DXPLANE *pp = reinterpret_cast<D3DXPLANE *>(&in.m[1][0]);
        *pp = P;
        CHECK(D3DXMatrixReflect(&in, pp) == &in);
        CHECK(same_bits(o, in));
    }

    // ---- planes ----
    { D3DXPLANE o = poison<D3DXPLANE>(); CHECK(D3DXPlaneFromPointNormal(&o, &A, &B) == &o); }
    { D3DXPLANE o = poison<D3DXPLANE>(); CHECK(D3DXPlaneFromPoints(&o, &A, &B, &C) == &o); }
    { D3DXPLANE o = poison<D3DXPLANE>(), in = P; CHECK(D3DXPlaneNormalize(&o, &P) == &o); CHECK(D3DXPlaneNormalize(&in, &in) == &in); CHECK(same_bits(o, in)); }
    { D3DXPLANE o = poison<D3DXPLANE>(), in = P; CHECK(D3DXPlaneTransform(&o, &P, &M1) == &o); CHECK(D3DXPlaneTransform(&in, &in, &M1) == &in); CHECK(same_bits(o, in)); }
    {
        D3DXVECTOR3 o = poison<D3DXVECTOR3>();
        const float dot = P.a * (B.x - A.x) + P.b * (B.y - A.y) + P.c * (B.z - A.z);
        D3DXVECTOR3 *r = D3DXPlaneIntersectLine(&o, &P, &A, &B);
        D3DXVECTOR3 in = A;
        D3DXVECTOR3 *ri = D3DXPlaneIntersectLine(&in, &P, &in, &B);
        if (dot == 0.0f) {
            CHECK(r == nullptr && ri == nullptr);
            CHECK(same_bits(o, poison<D3DXVECTOR3>()));
            CHECK(same_bits(in, A));
        } else {
            CHECK(r == &o && ri == &in);
            CHECK(same_bits(o, in));
        }
    }

    // ---- classes: constructors, casts, operators ----
    {
        D3DXVECTOR3 v = A;
        v += B; v -= C; v *= s; v /= t;
        D3DXVECTOR3 r = -(A + B) - C * s + s * B;
        r = r / t;
        (void)(r == v); (void)(r != v);
        D3DXMATRIX m = M1 * M2;
        m *= M2; m += M1; m -= M2; m *= s; m /= t;
        D3DXMATRIX m2 = -m + M1 - M2;
        m2 = m2 * s; m2 = s * m2; m2 = m2 / t;
        (void)(m2 == m); (void)(m2 != m);
        (void)m2(1, 2);
        const FLOAT *fp = M1;
        (void)fp[15];
        D3DXPLANE pl = P;
        (void)(pl == P); (void)(pl != P);
        D3DXVECTOR4 v4 = V4;
        v4 += V4; v4 -= V4; v4 *= s; v4 /= t;
        (void)(v4 == V4);
        D3DXVECTOR2 v2(s, t);
        v2 += D3DXVECTOR2(u, w); v2 -= D3DXVECTOR2(w, u); v2 *= u; v2 /= w;
        (void)(v2 == D3DXVECTOR2(s, t));
    }
    return 0;
}
