// D3DX8 plane functions. Inputs are read into locals first, so pOut may alias
// any input, except the native PlaneFromPointNormal quirk reproduced below.
#include "d3dx8math.h"
#include "math_internal.h"

using namespace d3dx_compat::math_detail;

extern "C" {

D3DXPLANE *WINAPI D3DXPlaneFromPointNormal(D3DXPLANE *pOut, CONST D3DXVECTOR3 *pPoint, CONST D3DXVECTOR3 *pNormal)
{
    const FLOAT nx = pNormal->x, ny = pNormal->y, nz = pNormal->z;
    FLOAT px = pPoint->x, py = pPoint->y, pz = pPoint->z;
    // D3DX8: native writes a,b,c before computing d, so with pOut == (D3DXPLANE *)pPoint
    // the point read for d is the normal just written. Reproduced explicitly.
    if ((const void *)pOut == (const void *)pPoint) {
        px = nx;
        py = ny;
        pz = nz;
    }
    pOut->a = nx;
    pOut->b = ny;
    pOut->c = nz;
    pOut->d = -(px * nx + py * ny + pz * nz);
    return pOut;
}

D3DXPLANE *WINAPI D3DXPlaneFromPoints(D3DXPLANE *pOut, CONST D3DXVECTOR3 *pV1, CONST D3DXVECTOR3 *pV2,
                                      CONST D3DXVECTOR3 *pV3)
{
    // n = normalize((v2 - v1) x (v3 - v1)), then PlaneFromPointNormal(v1, n); all
    // inputs are read before pOut is written, so pOut may overlap any of them.
    const float x1 = pV1->x, y1 = pV1->y, z1 = pV1->z;
    const float e1x = pV2->x - x1, e1y = pV2->y - y1, e1z = pV2->z - z1;
    const float e2x = pV3->x - x1, e2y = pV3->y - y1, e2z = pV3->z - z1;
    float nx, ny, nz;
    cross3(e1x, e1y, e1z, e2x, e2y, e2z, nx, ny, nz);
    normalize3(nx, ny, nz); // collinear points: zero normal, zero plane
    const float d = -(x1 * nx + y1 * ny + z1 * nz);
    pOut->a = nx;
    pOut->b = ny;
    pOut->c = nz;
    pOut->d = d;
    return pOut;
}

D3DXPLANE *WINAPI D3DXPlaneNormalize(D3DXPLANE *pOut, CONST D3DXPLANE *pP)
{
    const FLOAT a = pP->a, b = pP->b, c = pP->c, d = pP->d;
    const FLOAT len = sqrtf(a * a + b * b + c * c);
    if (len == 0.0f) { // D3DX8: zero normal gives the all-zero plane
        pOut->a = pOut->b = pOut->c = pOut->d = 0.0f;
        return pOut;
    }
    pOut->a = a / len;
    pOut->b = b / len;
    pOut->c = c / len;
    pOut->d = d / len;
    return pOut;
}

D3DXVECTOR3 *WINAPI D3DXPlaneIntersectLine(D3DXVECTOR3 *pOut, CONST D3DXPLANE *pP, CONST D3DXVECTOR3 *pV1,
                                           CONST D3DXVECTOR3 *pV2)
{
    const FLOAT a = pP->a, b = pP->b, c = pP->c, d = pP->d;
    const FLOAT x1 = pV1->x, y1 = pV1->y, z1 = pV1->z;
    const FLOAT dx = pV2->x - x1, dy = pV2->y - y1, dz = pV2->z - z1;
    const FLOAT dot = a * dx + b * dy + c * dz;
    if (dot == 0.0f) return NULL; // D3DX8: line parallel to the plane, pOut untouched
    const FLOAT t = (d + (a * x1 + b * y1 + c * z1)) / dot;
    pOut->x = x1 - t * dx;
    pOut->y = y1 - t * dy;
    pOut->z = z1 - t * dz;
    return pOut;
}

D3DXPLANE *WINAPI D3DXPlaneTransform(D3DXPLANE *pOut, CONST D3DXPLANE *pP, CONST D3DXMATRIX *pM)
{
    const FLOAT a = pP->a, b = pP->b, c = pP->c, d = pP->d;
    const D3DMATRIX &m = *pM;
    D3DXPLANE r;
    r.a = m.m[0][0] * a + m.m[1][0] * b + m.m[2][0] * c + m.m[3][0] * d;
    r.b = m.m[0][1] * a + m.m[1][1] * b + m.m[2][1] * c + m.m[3][1] * d;
    r.c = m.m[0][2] * a + m.m[1][2] * b + m.m[2][2] * c + m.m[3][2] * d;
    r.d = m.m[0][3] * a + m.m[1][3] * b + m.m[2][3] * c + m.m[3][3] * d;
    *pOut = r;
    return pOut;
}

} // extern "C"
