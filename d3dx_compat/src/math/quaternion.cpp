// D3DX8 quaternion functions. Quaternions are (x, y, z, w) with w the real
// part. Every formula is the native one in its order of operations (see
// docs/math-accuracy.md for the budgets); inputs are read into locals before
// anything is written, so every output may alias any input.
#include "d3dx8math.h"

namespace {

D3DXQUATERNION make(FLOAT x, FLOAT y, FLOAT z, FLOAT w)
{
    D3DXQUATERNION q;
    q.x = x;
    q.y = y;
    q.z = z;
    q.w = w;
    return q;
}

FLOAT dot(const D3DXQUATERNION &a, const D3DXQUATERNION &b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }

D3DXQUATERNION neg(const D3DXQUATERNION &q) { return make(-q.x, -q.y, -q.z, -q.w); }

// D3DXQuaternionMultiply(q1, q2): the Hamilton product q2 q1.
D3DXQUATERNION mul(const D3DXQUATERNION &a, const D3DXQUATERNION &b)
{
    return make(b.w * a.x + b.x * a.w + b.y * a.z - b.z * a.y, b.w * a.y - b.x * a.z + b.y * a.w + b.z * a.x,
                b.w * a.z + b.x * a.y - b.y * a.x + b.z * a.w, b.w * a.w - b.x * a.x - b.y * a.y - b.z * a.z);
}

D3DXQUATERNION inverse(const D3DXQUATERNION &q)
{
    const FLOAT n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
    return make(-q.x / n, -q.y / n, -q.z / n, q.w / n);
}

D3DXQUATERNION qln(const D3DXQUATERNION &q)
{
    // acos(w)/sin(acos(w)) scales the vector part; w >= 1 or w == -1 take the scale 1.
    const FLOAT t = (q.w >= 1.0f || q.w == -1.0f) ? 1.0f : acosf(q.w) / sqrtf(1.0f - q.w * q.w);
    return make(t * q.x, t * q.y, t * q.z, 0.0f);
}

D3DXQUATERNION qexp(const D3DXQUATERNION &q)
{
    const FLOAT norm = sqrtf(q.x * q.x + q.y * q.y + q.z * q.z);
    if (norm == 0.0f) return make(0.0f, 0.0f, 0.0f, 1.0f);
    const FLOAT s = sinf(norm);
    return make(s * q.x / norm, s * q.y / norm, s * q.z / norm, cosf(norm));
}

D3DXQUATERNION slerp(const D3DXQUATERNION &a, const D3DXQUATERNION &b, FLOAT t)
{
    FLOAT k0 = 1.0f - t, k1 = t;
    FLOAT d = dot(a, b);
    if (d < 0.0f) { // the shorter arc: interpolate towards -b
        k1 = -k1;
        d = -d;
    }
    if (1.0f - d > 0.001f) { // otherwise nearly parallel: the linear weights
        const FLOAT theta = acosf(d), st = sinf(theta);
        k0 = sinf(theta * k0) / st;
        k1 = sinf(theta * k1) / st;
    }
    return make(k0 * a.x + k1 * b.x, k0 * a.y + k1 * b.y, k0 * a.z + k1 * b.z, k0 * a.w + k1 * b.w);
}

// exp(-(ln(inv * p) + ln(inv * n)) / 4), the Squad tangent term at the point whose inverse is inv.
D3DXQUATERNION squad_tangent(const D3DXQUATERNION &inv, const D3DXQUATERNION &p, const D3DXQUATERNION &n)
{
    const D3DXQUATERNION lp = qln(mul(inv, p)), ln_ = qln(mul(inv, n));
    return qexp(
        make((lp.x + ln_.x) * -0.25f, (lp.y + ln_.y) * -0.25f, (lp.z + ln_.z) * -0.25f, (lp.w + ln_.w) * -0.25f));
}

} // namespace

extern "C" {

void WINAPI D3DXQuaternionToAxisAngle(CONST D3DXQUATERNION *pQ, D3DXVECTOR3 *pAxis, FLOAT *pAngle)
{
    const D3DXQUATERNION q = *pQ;
    if (pAxis) {
        pAxis->x = q.x;
        pAxis->y = q.y;
        pAxis->z = q.z;
    }
    if (pAngle) *pAngle = 2.0f * acosf(q.w);
}

D3DXQUATERNION *WINAPI D3DXQuaternionRotationMatrix(D3DXQUATERNION *pOut, CONST D3DXMATRIX *pM)
{
    const D3DMATRIX &m = *pM;
    D3DXQUATERNION r;
    const FLOAT trace = m.m[0][0] + m.m[1][1] + m.m[2][2] + 1.0f;
    if (trace > 1.0f) {
        const FLOAT s = 2.0f * sqrtf(trace);
        r = make((m.m[1][2] - m.m[2][1]) / s, (m.m[2][0] - m.m[0][2]) / s, (m.m[0][1] - m.m[1][0]) / s, 0.25f * s);
    } else {
        // The largest diagonal element picks the best-conditioned component (first one on ties).
        int k = 0;
        if (m.m[1][1] > m.m[k][k]) k = 1;
        if (m.m[2][2] > m.m[k][k]) k = 2;
        if (k == 0) {
            const FLOAT s = 2.0f * sqrtf(1.0f + m.m[0][0] - m.m[1][1] - m.m[2][2]);
            r = make(0.25f * s, (m.m[0][1] + m.m[1][0]) / s, (m.m[0][2] + m.m[2][0]) / s, (m.m[1][2] - m.m[2][1]) / s);
        } else if (k == 1) {
            const FLOAT s = 2.0f * sqrtf(1.0f + m.m[1][1] - m.m[0][0] - m.m[2][2]);
            r = make((m.m[0][1] + m.m[1][0]) / s, 0.25f * s, (m.m[1][2] + m.m[2][1]) / s, (m.m[2][0] - m.m[0][2]) / s);
        } else {
            const FLOAT s = 2.0f * sqrtf(1.0f + m.m[2][2] - m.m[0][0] - m.m[1][1]);
            r = make((m.m[0][2] + m.m[2][0]) / s, (m.m[1][2] + m.m[2][1]) / s, 0.25f * s, (m.m[0][1] - m.m[1][0]) / s);
        }
    }
    *pOut = r;
    return pOut;
}

D3DXQUATERNION *WINAPI D3DXQuaternionRotationAxis(D3DXQUATERNION *pOut, CONST D3DXVECTOR3 *pV, FLOAT Angle)
{
    D3DXVECTOR3 n;
    D3DXVec3Normalize(&n, pV);
    const FLOAT s = sinf(Angle / 2.0f), c = cosf(Angle / 2.0f);
    *pOut = make(s * n.x, s * n.y, s * n.z, c);
    return pOut;
}

D3DXQUATERNION *WINAPI D3DXQuaternionRotationYawPitchRoll(D3DXQUATERNION *pOut, FLOAT Yaw, FLOAT Pitch, FLOAT Roll)
{
    const FLOAT sy = sinf(Yaw / 2.0f), cy = cosf(Yaw / 2.0f);
    const FLOAT sp = sinf(Pitch / 2.0f), cp = cosf(Pitch / 2.0f);
    const FLOAT sr = sinf(Roll / 2.0f), cr = cosf(Roll / 2.0f);
    *pOut = make(sy * cp * sr + cy * sp * cr, sy * cp * cr - cy * sp * sr, cy * cp * sr - sy * sp * cr,
                 cy * cp * cr + sy * sp * sr);
    return pOut;
}

D3DXQUATERNION *WINAPI D3DXQuaternionMultiply(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ1,
                                              CONST D3DXQUATERNION *pQ2)
{
    *pOut = mul(*pQ1, *pQ2);
    return pOut;
}

D3DXQUATERNION *WINAPI D3DXQuaternionNormalize(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ)
{
    const D3DXQUATERNION q = *pQ;
    const FLOAT len = sqrtf(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    *pOut = make(q.x / len, q.y / len, q.z / len, q.w / len);
    return pOut;
}

D3DXQUATERNION *WINAPI D3DXQuaternionInverse(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ)
{
    *pOut = inverse(*pQ);
    return pOut;
}

D3DXQUATERNION *WINAPI D3DXQuaternionLn(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ)
{
    *pOut = qln(*pQ);
    return pOut;
}

D3DXQUATERNION *WINAPI D3DXQuaternionExp(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ)
{
    *pOut = qexp(*pQ);
    return pOut;
}

D3DXQUATERNION *WINAPI D3DXQuaternionSlerp(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ1, CONST D3DXQUATERNION *pQ2,
                                           FLOAT t)
{
    *pOut = slerp(*pQ1, *pQ2, t);
    return pOut;
}

D3DXQUATERNION *WINAPI D3DXQuaternionSquad(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ1, CONST D3DXQUATERNION *pA,
                                           CONST D3DXQUATERNION *pB, CONST D3DXQUATERNION *pC, FLOAT t)
{
    *pOut = slerp(slerp(*pQ1, *pC, t), slerp(*pA, *pB, t), 2.0f * t * (1.0f - t));
    return pOut;
}

void WINAPI D3DXQuaternionSquadSetup(D3DXQUATERNION *pAOut, D3DXQUATERNION *pBOut, D3DXQUATERNION *pCOut,
                                     CONST D3DXQUATERNION *pQ0, CONST D3DXQUATERNION *pQ1, CONST D3DXQUATERNION *pQ2,
                                     CONST D3DXQUATERNION *pQ3)
{
    const D3DXQUATERNION q1 = *pQ1;
    // Each neighbour is flipped onto the hemisphere of the point before it.
    const D3DXQUATERNION q0 = dot(*pQ0, q1) < 0.0f ? neg(*pQ0) : *pQ0;
    const D3DXQUATERNION q2 = dot(q1, *pQ2) < 0.0f ? neg(*pQ2) : *pQ2;
    const D3DXQUATERNION q3 = dot(q2, *pQ3) < 0.0f ? neg(*pQ3) : *pQ3;
    const D3DXQUATERNION a = mul(q1, squad_tangent(inverse(q1), q0, q2));
    const D3DXQUATERNION b = mul(q2, squad_tangent(inverse(q2), q1, q3));
    *pAOut = a;
    *pBOut = b;
    *pCOut = q2;
}

D3DXQUATERNION *WINAPI D3DXQuaternionBaryCentric(D3DXQUATERNION *pOut, CONST D3DXQUATERNION *pQ1,
                                                 CONST D3DXQUATERNION *pQ2, CONST D3DXQUATERNION *pQ3, FLOAT f, FLOAT g)
{
    const FLOAT fg = f + g;
    *pOut = slerp(slerp(*pQ1, *pQ2, fg), slerp(*pQ1, *pQ3, fg), g / fg);
    return pOut;
}

} // extern "C"
