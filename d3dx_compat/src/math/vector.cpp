// D3DX8 vector functions: normalize, transforms, project/unproject.
// Order of operations follows native D3DX8 (docs/math-accuracy.md); every
// function reads its inputs into locals first, so pOut may alias any input.
#include "d3dx8math.h"

extern "C" {

D3DXVECTOR3 *WINAPI D3DXVec3Normalize(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV)
{
    const FLOAT x = pV->x, y = pV->y, z = pV->z;
    const FLOAT len = sqrtf(x * x + y * y + z * z);
    if (len == 0.0f) { // D3DX8: a zero vector normalizes to zero, not NaN
        pOut->x = pOut->y = pOut->z = 0.0f;
        return pOut;
    }
    pOut->x = x / len;
    pOut->y = y / len;
    pOut->z = z / len;
    return pOut;
}

D3DXVECTOR4 *WINAPI D3DXVec3Transform(D3DXVECTOR4 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DXMATRIX *pM)
{
    const FLOAT x = pV->x, y = pV->y, z = pV->z;
    const D3DMATRIX &m = *pM;
    D3DXVECTOR4 r;
    r.x = m.m[0][0] * x + m.m[1][0] * y + m.m[2][0] * z + m.m[3][0];
    r.y = m.m[0][1] * x + m.m[1][1] * y + m.m[2][1] * z + m.m[3][1];
    r.z = m.m[0][2] * x + m.m[1][2] * y + m.m[2][2] * z + m.m[3][2];
    r.w = m.m[0][3] * x + m.m[1][3] * y + m.m[2][3] * z + m.m[3][3];
    *pOut = r;
    return pOut;
}

D3DXVECTOR3 *WINAPI D3DXVec3TransformCoord(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DXMATRIX *pM)
{
    const FLOAT x = pV->x, y = pV->y, z = pV->z;
    const D3DMATRIX &m = *pM;
    // D3DX8: no guard for w == 0; the division yields inf/NaN.
    const FLOAT w = m.m[0][3] * x + m.m[1][3] * y + m.m[2][3] * z + m.m[3][3];
    const FLOAT rx = (m.m[0][0] * x + m.m[1][0] * y + m.m[2][0] * z + m.m[3][0]) / w;
    const FLOAT ry = (m.m[0][1] * x + m.m[1][1] * y + m.m[2][1] * z + m.m[3][1]) / w;
    const FLOAT rz = (m.m[0][2] * x + m.m[1][2] * y + m.m[2][2] * z + m.m[3][2]) / w;
    pOut->x = rx;
    pOut->y = ry;
    pOut->z = rz;
    return pOut;
}

D3DXVECTOR3 *WINAPI D3DXVec3TransformNormal(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DXMATRIX *pM)
{
    const FLOAT x = pV->x, y = pV->y, z = pV->z;
    const D3DMATRIX &m = *pM;
    const FLOAT rx = m.m[0][0] * x + m.m[1][0] * y + m.m[2][0] * z;
    const FLOAT ry = m.m[0][1] * x + m.m[1][1] * y + m.m[2][1] * z;
    const FLOAT rz = m.m[0][2] * x + m.m[1][2] * y + m.m[2][2] * z;
    pOut->x = rx;
    pOut->y = ry;
    pOut->z = rz;
    return pOut;
}

D3DXVECTOR4 *WINAPI D3DXVec4Transform(D3DXVECTOR4 *pOut, CONST D3DXVECTOR4 *pV, CONST D3DXMATRIX *pM)
{
    const FLOAT x = pV->x, y = pV->y, z = pV->z, w = pV->w;
    const D3DMATRIX &m = *pM;
    D3DXVECTOR4 r;
    r.x = m.m[0][0] * x + m.m[1][0] * y + m.m[2][0] * z + m.m[3][0] * w;
    r.y = m.m[0][1] * x + m.m[1][1] * y + m.m[2][1] * z + m.m[3][1] * w;
    r.z = m.m[0][2] * x + m.m[1][2] * y + m.m[2][2] * z + m.m[3][2] * w;
    r.w = m.m[0][3] * x + m.m[1][3] * y + m.m[2][3] * z + m.m[3][3] * w;
    *pOut = r;
    return pOut;
}

// M = world * view * proj, each NULL matrix skipped.
static void d3dx_compat_combine(D3DXMATRIX *m, CONST D3DXMATRIX *pProjection, CONST D3DXMATRIX *pView,
                                CONST D3DXMATRIX *pWorld)
{
    D3DXMatrixIdentity(m);
    if (pWorld) D3DXMatrixMultiply(m, m, pWorld);
    if (pView) D3DXMatrixMultiply(m, m, pView);
    if (pProjection) D3DXMatrixMultiply(m, m, pProjection);
}

D3DXVECTOR3 *WINAPI D3DXVec3Project(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DVIEWPORT8 *pViewport,
                                    CONST D3DXMATRIX *pProjection, CONST D3DXMATRIX *pView, CONST D3DXMATRIX *pWorld)
{
    D3DXMATRIX m;
    d3dx_compat_combine(&m, pProjection, pView, pWorld);
    D3DXVECTOR3 p;
    D3DXVec3TransformCoord(&p, pV, &m);
    if (pViewport) {
        const D3DVIEWPORT8 &vp = *pViewport;
        p.x = (FLOAT)vp.X + (1.0f + p.x) * (FLOAT)vp.Width / 2.0f;
        p.y = (FLOAT)vp.Y + (1.0f - p.y) * (FLOAT)vp.Height / 2.0f;
        p.z = vp.MinZ + p.z * (vp.MaxZ - vp.MinZ);
    }
    *pOut = p;
    return pOut;
}

D3DXVECTOR3 *WINAPI D3DXVec3Unproject(D3DXVECTOR3 *pOut, CONST D3DXVECTOR3 *pV, CONST D3DVIEWPORT8 *pViewport,
                                      CONST D3DXMATRIX *pProjection, CONST D3DXMATRIX *pView, CONST D3DXMATRIX *pWorld)
{
    D3DXMATRIX m;
    d3dx_compat_combine(&m, pProjection, pView, pWorld);
    // D3DX8: a singular combined matrix is left as is (Inverse writes nothing).
    D3DXMatrixInverse(&m, NULL, &m);
    D3DXVECTOR3 p = *pV;
    if (pViewport) {
        const D3DVIEWPORT8 &vp = *pViewport;
        p.x = 2.0f * (p.x - (FLOAT)vp.X) / (FLOAT)vp.Width - 1.0f;
        p.y = 1.0f - 2.0f * (p.y - (FLOAT)vp.Y) / (FLOAT)vp.Height;
        p.z = (p.z - vp.MinZ) / (vp.MaxZ - vp.MinZ);
    }
    D3DXVec3TransformCoord(pOut, &p, &m);
    return pOut;
}

} // extern "C"
