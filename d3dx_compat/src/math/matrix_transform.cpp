// D3DX8 composite transforms: rotation from a quaternion and from yaw/pitch/
// roll, the scale/rotate/translate compositions (Transformation,
// AffineTransformation) and the planar shadow. Results are computed into locals
// and written last, so pOut may alias any input.
#include "d3dx8math.h"

namespace {

// The upper 3x3 of D3DXMatrixRotationQuaternion (q used as given, not normalized).
struct Rot3 {
    FLOAT m[3][3];
};

Rot3 rotation_of(FLOAT x, FLOAT y, FLOAT z, FLOAT w)
{
    Rot3 r;
    r.m[0][0] = 1.0f - 2.0f * (y * y + z * z);
    r.m[0][1] = 2.0f * (x * y + z * w);
    r.m[0][2] = 2.0f * (x * z - y * w);
    r.m[1][0] = 2.0f * (x * y - z * w);
    r.m[1][1] = 1.0f - 2.0f * (x * x + z * z);
    r.m[1][2] = 2.0f * (y * z + x * w);
    r.m[2][0] = 2.0f * (x * z + y * w);
    r.m[2][1] = 2.0f * (y * z - x * w);
    r.m[2][2] = 1.0f - 2.0f * (x * x + y * y);
    return r;
}

// An affine matrix: rows 0-2 the 3x3 part, row 3 the translation; the last
// column is implicitly (0, 0, 0, 1).
struct Affine {
    FLOAT m[4][3];
};

// a * (R with zero translation), element (i,j) = a_i0 r_0j + a_i1 r_1j + a_i2 r_2j: the terms
// D3DXMatrixMultiply sums, less the exact-zero products with the zero last row/column.
void mul_rot(Affine &a, const Rot3 &r)
{
    for (int i = 0; i < 4; ++i) {
        const FLOAT a0 = a.m[i][0], a1 = a.m[i][1], a2 = a.m[i][2];
        for (int j = 0; j < 3; ++j) a.m[i][j] = a0 * r.m[0][j] + a1 * r.m[1][j] + a2 * r.m[2][j];
    }
}

void write(D3DXMATRIX *pOut, const Affine &a)
{
    for (int i = 0; i < 4; ++i) {
        pOut->m[i][0] = a.m[i][0];
        pOut->m[i][1] = a.m[i][1];
        pOut->m[i][2] = a.m[i][2];
        pOut->m[i][3] = i == 3 ? 1.0f : 0.0f;
    }
}

} // namespace

extern "C" {

D3DXMATRIX *WINAPI D3DXMatrixRotationQuaternion(D3DXMATRIX *pOut, CONST D3DXQUATERNION *pQ)
{
    // The rotation_of() expressions with the shared products formed once (same operations).
    const FLOAT x = pQ->x, y = pQ->y, z = pQ->z, w = pQ->w;
    const FLOAT xx = x * x, yy = y * y, zz = z * z, xy = x * y, xz = x * z, yz = y * z, xw = x * w, yw = y * w,
                zw = z * w;
    D3DMATRIX r;
    r.m[0][0] = 1.0f - 2.0f * (yy + zz);
    r.m[0][1] = 2.0f * (xy + zw);
    r.m[0][2] = 2.0f * (xz - yw);
    r.m[0][3] = 0.0f;
    r.m[1][0] = 2.0f * (xy - zw);
    r.m[1][1] = 1.0f - 2.0f * (xx + zz);
    r.m[1][2] = 2.0f * (yz + xw);
    r.m[1][3] = 0.0f;
    r.m[2][0] = 2.0f * (xz + yw);
    r.m[2][1] = 2.0f * (yz - xw);
    r.m[2][2] = 1.0f - 2.0f * (xx + yy);
    r.m[2][3] = 0.0f;
    r.m[3][0] = r.m[3][1] = r.m[3][2] = 0.0f;
    r.m[3][3] = 1.0f;
    *static_cast<D3DMATRIX *>(pOut) = r;
    return pOut;
}

// Rz(roll) * Rx(pitch) * Ry(yaw) expanded into its closed form.
D3DXMATRIX *WINAPI D3DXMatrixRotationYawPitchRoll(D3DXMATRIX *pOut, FLOAT Yaw, FLOAT Pitch, FLOAT Roll)
{
    const FLOAT sr = sinf(Roll), cr = cosf(Roll);
    const FLOAT sp = sinf(Pitch), cp = cosf(Pitch);
    const FLOAT sy = sinf(Yaw), cy = cosf(Yaw);
    const FLOAT srsp = sr * sp, crsp = cr * sp; // the left-to-right partial products, formed once
    D3DMATRIX r;
    r.m[0][0] = srsp * sy + cr * cy;
    r.m[0][1] = sr * cp;
    r.m[0][2] = srsp * cy - cr * sy;
    r.m[0][3] = 0.0f;
    r.m[1][0] = crsp * sy - sr * cy;
    r.m[1][1] = cr * cp;
    r.m[1][2] = crsp * cy + sr * sy;
    r.m[1][3] = 0.0f;
    r.m[2][0] = cp * sy;
    r.m[2][1] = -sp;
    r.m[2][2] = cp * cy;
    r.m[2][3] = 0.0f;
    r.m[3][0] = r.m[3][1] = r.m[3][2] = 0.0f;
    r.m[3][3] = 1.0f;
    *static_cast<D3DMATRIX *>(pOut) = r;
    return pOut;
}

// The product chain Msc^-1 Msr^-1 Ms Msr Msc Mrc^-1 Mr Mrc Mt, left to right, each
// factor present only when its argument is. Every factor is affine, so each step
// is the D3DXMatrixMultiply sum without its terms that are exactly zero (products
// with the zero last column) or exactly the input (products with 1): a translation
// adds to row 3, a scaling scales the columns, a rotation is a 4x3 times 3x3 product.
D3DXMATRIX *WINAPI D3DXMatrixTransformation(D3DXMATRIX *pOut, CONST D3DXVECTOR3 *pScalingCenter,
                                            CONST D3DXQUATERNION *pScalingRotation, CONST D3DXVECTOR3 *pScaling,
                                            CONST D3DXVECTOR3 *pRotationCenter, CONST D3DXQUATERNION *pRotation,
                                            CONST D3DXVECTOR3 *pTranslation)
{
    Affine a = {{{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 0.0f}}};
    if (pScaling) {
        const FLOAT sx = pScaling->x, sy = pScaling->y, sz = pScaling->z;
        FLOAT cx = 0.0f, cy = 0.0f, cz = 0.0f;
        if (pScalingCenter) cx = pScalingCenter->x, cy = pScalingCenter->y, cz = pScalingCenter->z;
        a.m[3][0] = -cx;
        a.m[3][1] = -cy;
        a.m[3][2] = -cz;
        if (pScalingRotation) {
            const D3DXQUATERNION q = *pScalingRotation;
            mul_rot(a, rotation_of(-q.x, -q.y, -q.z, q.w)); // Msr^-1: the conjugate's rotation
            for (int i = 0; i < 4; ++i) a.m[i][0] *= sx, a.m[i][1] *= sy, a.m[i][2] *= sz;
            mul_rot(a, rotation_of(q.x, q.y, q.z, q.w));
        } else {
            for (int i = 0; i < 4; ++i) a.m[i][0] *= sx, a.m[i][1] *= sy, a.m[i][2] *= sz;
        }
        a.m[3][0] += cx;
        a.m[3][1] += cy;
        a.m[3][2] += cz;
    }
    if (pRotation) {
        FLOAT cx = 0.0f, cy = 0.0f, cz = 0.0f;
        if (pRotationCenter) cx = pRotationCenter->x, cy = pRotationCenter->y, cz = pRotationCenter->z;
        a.m[3][0] -= cx;
        a.m[3][1] -= cy;
        a.m[3][2] -= cz;
        mul_rot(a, rotation_of(pRotation->x, pRotation->y, pRotation->z, pRotation->w));
        a.m[3][0] += cx;
        a.m[3][1] += cy;
        a.m[3][2] += cz;
    }
    if (pTranslation) {
        a.m[3][0] += pTranslation->x;
        a.m[3][1] += pTranslation->y;
        a.m[3][2] += pTranslation->z;
    }
    write(pOut, a);
    return pOut;
}

// Scaling * R(q) in the 3x3 part; with a centre c the translation is c (I - R) evaluated
// as c_x (1 - r_x0) - c_y r_10 - c_z r_20 per column; then + translation.
D3DXMATRIX *WINAPI D3DXMatrixAffineTransformation(D3DXMATRIX *pOut, FLOAT Scaling, CONST D3DXVECTOR3 *pRotationCenter,
                                                  CONST D3DXQUATERNION *pRotation, CONST D3DXVECTOR3 *pTranslation)
{
    Affine a = {{{Scaling, 0.0f, 0.0f}, {0.0f, Scaling, 0.0f}, {0.0f, 0.0f, Scaling}, {0.0f, 0.0f, 0.0f}}};
    if (pRotation) {
        const Rot3 r = rotation_of(pRotation->x, pRotation->y, pRotation->z, pRotation->w);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) a.m[i][j] = Scaling * r.m[i][j];
        if (pRotationCenter) {
            const FLOAT x = pRotationCenter->x, y = pRotationCenter->y, z = pRotationCenter->z;
            a.m[3][0] = x * (1.0f - r.m[0][0]) - y * r.m[1][0] - z * r.m[2][0];
            a.m[3][1] = y * (1.0f - r.m[1][1]) - x * r.m[0][1] - z * r.m[2][1];
            a.m[3][2] = z * (1.0f - r.m[2][2]) - x * r.m[0][2] - y * r.m[1][2];
        }
    }
    if (pTranslation) {
        a.m[3][0] += pTranslation->x;
        a.m[3][1] += pTranslation->y;
        a.m[3][2] += pTranslation->z;
    }
    write(pOut, a);
    return pOut;
}

D3DXMATRIX *WINAPI D3DXMatrixShadow(D3DXMATRIX *pOut, CONST D3DXVECTOR4 *pLight, CONST D3DXPLANE *pPlane)
{
    D3DXPLANE p;
    D3DXPlaneNormalize(&p, pPlane);
    const D3DXVECTOR4 l = *pLight;
    const FLOAT d = p.a * l.x + p.b * l.y + p.c * l.z + p.d * l.w;
    const FLOAT pc[4] = {p.a, p.b, p.c, p.d};
    const FLOAT lc[4] = {l.x, l.y, l.z, l.w};
    D3DMATRIX r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = i == j ? d - pc[i] * lc[j] : -pc[i] * lc[j];
    *static_cast<D3DMATRIX *>(pOut) = r;
    return pOut;
}

} // extern "C"
