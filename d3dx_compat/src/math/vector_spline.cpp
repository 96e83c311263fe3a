// D3DX8 2D/4D vector functions and the Hermite, Catmull-Rom and barycentric
// interpolations of all three vector sizes. Each formula is evaluated per
// component in the native order (left to right, as written in the comments);
// inputs are read into locals first, so pOut may alias any input.
#include "d3dx8math.h"

#include <string.h>

namespace {

// The component views shared by D3DXVECTOR2/3/4: N consecutive floats.
template <int N>
struct Comp {
    FLOAT v[N];
};
// D3DXVECTOR2/3/4 are exactly N floats (static_assert), copied as bytes.
template <int N, class V>
Comp<N> load(const V *p)
{
    static_assert(sizeof(V) == sizeof(Comp<N>), "vector layout");
    Comp<N> c;
    memcpy(c.v, p, sizeof c.v);
    return c;
}
template <int N, class V>
V *store(V *p, const Comp<N> &c)
{
    static_assert(sizeof(V) == sizeof(Comp<N>), "vector layout");
    memcpy(p, c.v, sizeof c.v);
    return p;
}

// h1 v1 + h2 t1 + h3 v2 + h4 t2 with
// h1 = 2s^3 - 3s^2 + 1, h2 = s^3 - 2s^2 + s, h3 = -2s^3 + 3s^2, h4 = s^3 - s^2.
template <int N, class V>
V *hermite(V *pOut, const V *pV1, const V *pT1, const V *pV2, const V *pT2, FLOAT s)
{
    const Comp<N> v1 = load<N>(pV1), t1 = load<N>(pT1), v2 = load<N>(pV2), t2 = load<N>(pT2);
    const FLOAT h1 = 2.0f * s * s * s - 3.0f * s * s + 1.0f;
    const FLOAT h2 = s * s * s - 2.0f * s * s + s;
    const FLOAT h3 = -2.0f * s * s * s + 3.0f * s * s;
    const FLOAT h4 = s * s * s - s * s;
    Comp<N> r;
    for (int i = 0; i < N; ++i) r.v[i] = h1 * v1.v[i] + h2 * t1.v[i] + h3 * v2.v[i] + h4 * t2.v[i];
    return store<N>(pOut, r);
}

// 0.5 (2 v1 + (v2 - v0) s + (2 v0 - 5 v1 + 4 v2 - v3) s^2 + (v3 - 3 v2 + 3 v1 - v0) s^3)
template <int N, class V>
V *catmull_rom(V *pOut, const V *pV0, const V *pV1, const V *pV2, const V *pV3, FLOAT s)
{
    const Comp<N> v0 = load<N>(pV0), v1 = load<N>(pV1), v2 = load<N>(pV2), v3 = load<N>(pV3);
    Comp<N> r;
    for (int i = 0; i < N; ++i) {
        const FLOAT a = v0.v[i], b = v1.v[i], c = v2.v[i], d = v3.v[i];
        r.v[i] = 0.5f * (2.0f * b + (c - a) * s + (2.0f * a - 5.0f * b + 4.0f * c - d) * s * s +
                         (d - 3.0f * c + 3.0f * b - a) * s * s * s);
    }
    return store<N>(pOut, r);
}

// (1 - f - g) v1 + f v2 + g v3
template <int N, class V>
V *bary_centric(V *pOut, const V *pV1, const V *pV2, const V *pV3, FLOAT f, FLOAT g)
{
    const Comp<N> v1 = load<N>(pV1), v2 = load<N>(pV2), v3 = load<N>(pV3);
    const FLOAT k = 1.0f - f - g;
    Comp<N> r;
    for (int i = 0; i < N; ++i) r.v[i] = k * v1.v[i] + f * v2.v[i] + g * v3.v[i];
    return store<N>(pOut, r);
}

// v / |v|; the zero vector stays zero.
template <int N, class V>
V *normalize(V *pOut, const V *pV)
{
    const Comp<N> v = load<N>(pV);
    FLOAT sq = v.v[0] * v.v[0];
    for (int i = 1; i < N; ++i) sq = sq + v.v[i] * v.v[i];
    const FLOAT len = sqrtf(sq);
    Comp<N> r;
    for (int i = 0; i < N; ++i) r.v[i] = len == 0.0f ? 0.0f : v.v[i] / len;
    return store<N>(pOut, r);
}

} // namespace

extern "C" {

// ---- 2D ----
D3DXVECTOR2 *WINAPI D3DXVec2Normalize(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV) { return normalize<2>(pOut, pV); }

D3DXVECTOR2 *WINAPI D3DXVec2Hermite(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV1, CONST D3DXVECTOR2 *pT1,
                                    CONST D3DXVECTOR2 *pV2, CONST D3DXVECTOR2 *pT2, FLOAT s)
{
    return hermite<2>(pOut, pV1, pT1, pV2, pT2, s);
}

D3DXVECTOR2 *WINAPI D3DXVec2CatmullRom(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV0, CONST D3DXVECTOR2 *pV1,
                                       CONST D3DXVECTOR2 *pV2, CONST D3DXVECTOR2 *pV3, FLOAT s)
{
    return catmull_rom<2>(pOut, pV0, pV1, pV2, pV3, s);
}

D3DXVECTOR2 *WINAPI D3DXVec2BaryCentric(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV1, CONST D3DXVECTOR2 *pV2,
                                        CONST D3DXVECTOR2 *pV3, FLOAT f, FLOAT g)
{
    return bary_centric<2>(pOut, pV1, pV2, pV3, f, g);
}

D3DXVECTOR4 *WINAPI D3DXVec2Transform(D3DXVECTOR4 *pOut, CONST D3DXVECTOR2 *pV, CONST D3DXMATRIX *pM)
{
    const FLOAT x = pV->x, y = pV->y;
    const D3DMATRIX &m = *pM;
    D3DXVECTOR4 r;
    r.x = m.m[0][0] * x + m.m[1][0] * y + m.m[3][0];
    r.y = m.m[0][1] * x + m.m[1][1] * y + m.m[3][1];
    r.z = m.m[0][2] * x + m.m[1][2] * y + m.m[3][2];
    r.w = m.m[0][3] * x + m.m[1][3] * y + m.m[3][3];
    *pOut = r;
    return pOut;
}

D3DXVECTOR2 *WINAPI D3DXVec2TransformCoord(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV, CONST D3DXMATRIX *pM)
{
    const FLOAT x = pV->x, y = pV->y;
    const D3DMATRIX &m = *pM;
    const FLOAT w = m.m[0][3] * x + m.m[1][3] * y + m.m[3][3]; // no guard for w == 0, as native
    const FLOAT rx = (m.m[0][0] * x + m.m[1][0] * y + m.m[3][0]) / w;
    const FLOAT ry = (m.m[0][1] * x + m.m[1][1] * y + m.m[3][1]) / w;
    pOut->x = rx;
    pOut->y = ry;
    return pOut;
}

D3DXVECTOR2 *WINAPI D3DXVec2TransformNormal(D3DXVECTOR2 *pOut, CONST D3DXVECTOR2 *pV, CONST D3DXMATRIX *pM)
{
    const FLOAT x = pV->x, y = pV->y;
    const D3DMATRIX &m = *pM;
    const FLOAT rx = m.m[0][0] * x + m.m[1][0] * y;
    const FLOAT ry = m.m[0][1] * x + m.m[1][1] * y;
    pOut->x = rx;
    pOut->y = ry;
    return pOut;
}

// ---- 3D ----
D3DXVECTOR3 *WINAPI D3DXVec3Hermite(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pT1,
                                    CONST D3DXVECTOR3 *pV2, CONST D3DXVECTOR3 *pT2, FLOAT s)
{
    return hermite<3>(pOut, pV1, pT1, pV2, pT2, s);
}

D3DXVECTOR3 *WINAPI D3DXVec3CatmullRom(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV0, CONST D3DXVECTOR3 *pV1,
                                       CONST D3DXVECTOR3 *pV2, CONST D3DXVECTOR3 *pV3, FLOAT s)
{
    return catmull_rom<3>(pOut, pV0, pV1, pV2, pV3, s);
}

D3DXVECTOR3 *WINAPI D3DXVec3BaryCentric(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2,
                                        CONST D3DXVECTOR3 *pV3, FLOAT f, FLOAT g)
{
    return bary_centric<3>(pOut, pV1, pV2, pV3, f, g);
}

// ---- 4D ----
// Each component is a signed 3x3 determinant of the other three columns of (V1; V2; V3),
// expanded along V1 with the 2x2 minors of V2 and V3.
D3DXVECTOR4 *WINAPI D3DXVec4Cross(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV1, CONST D3DXVECTOR4 *pV2,
                                  CONST D3DXVECTOR4 *pV3)
{
    const D3DXVECTOR4 a = *pV1, b = *pV2, c = *pV3;
    D3DXVECTOR4 r;
    r.x = a.y * (b.z * c.w - c.z * b.w) - a.z * (b.y * c.w - c.y * b.w) + a.w * (b.y * c.z - b.z * c.y);
    r.y = -(a.x * (b.z * c.w - c.z * b.w) - a.z * (b.x * c.w - c.x * b.w) + a.w * (b.x * c.z - c.x * b.z));
    r.z = a.x * (b.y * c.w - c.y * b.w) - a.y * (b.x * c.w - c.x * b.w) + a.w * (b.x * c.y - c.x * b.y);
    r.w = -(a.x * (b.y * c.z - c.y * b.z) - a.y * (b.x * c.z - c.x * b.z) + a.z * (b.x * c.y - c.x * b.y));
    *pOut = r;
    return pOut;
}

D3DXVECTOR4 *WINAPI D3DXVec4Normalize(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV) { return normalize<4>(pOut, pV); }

D3DXVECTOR4 *WINAPI D3DXVec4Hermite(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV1, CONST D3DXVECTOR4 *pT1,
                                    CONST D3DXVECTOR4 *pV2, CONST D3DXVECTOR4 *pT2, FLOAT s)
{
    return hermite<4>(pOut, pV1, pT1, pV2, pT2, s);
}

D3DXVECTOR4 *WINAPI D3DXVec4CatmullRom(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV0, CONST D3DXVECTOR4 *pV1,
                                       CONST D3DXVECTOR4 *pV2, CONST D3DXVECTOR4 *pV3, FLOAT s)
{
    return catmull_rom<4>(pOut, pV0, pV1, pV2, pV3, s);
}

D3DXVECTOR4 *WINAPI D3DXVec4BaryCentric(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV1, CONST D3DXVECTOR4 *pV2,
                                        CONST D3DXVECTOR4 *pV3, FLOAT f, FLOAT g)
{
    return bary_centric<4>(pOut, pV1, pV2, pV3, f, g);
}

} // extern "C"
