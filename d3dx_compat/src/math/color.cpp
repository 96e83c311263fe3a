// D3DX8 colour adjustments and the Fresnel term (native formulas and order).
#include "d3dx8math.h"

extern "C" {

D3DXCOLOR *WINAPI D3DXColorAdjustSaturation(D3DXCOLOR *pOut, CONST D3DXCOLOR *pC, FLOAT s)
{
    const D3DXCOLOR c = *pC;
    // The luminance weights native D3DX uses (ITU-R BT.709).
    const FLOAT grey = c.r * 0.2125f + c.g * 0.7154f + c.b * 0.0721f;
    pOut->r = grey + s * (c.r - grey);
    pOut->g = grey + s * (c.g - grey);
    pOut->b = grey + s * (c.b - grey);
    pOut->a = c.a;
    return pOut;
}

D3DXCOLOR *WINAPI D3DXColorAdjustContrast(D3DXCOLOR *pOut, CONST D3DXCOLOR *pC, FLOAT c)
{
    const D3DXCOLOR k = *pC;
    pOut->r = 0.5f + c * (k.r - 0.5f);
    pOut->g = 0.5f + c * (k.g - 0.5f);
    pOut->b = 0.5f + c * (k.b - 0.5f);
    pOut->a = k.a;
    return pOut;
}

// The unpolarized Fresnel reflectance with g = sqrt(n^2 + c^2 - 1), a = g + c, d = g - c:
// 0.5 (d/a)^2 (1 + ((c a - 1)/(c d + 1))^2).
FLOAT WINAPI D3DXFresnelTerm(FLOAT CosTheta, FLOAT RefractionIndex)
{
    const FLOAT c = CosTheta, n = RefractionIndex;
    const FLOAT g = sqrtf(n * n + c * c - 1.0f);
    const FLOAT a = g + c, d = g - c;
    FLOAT result = (c * a - 1.0f) * (c * a - 1.0f) / ((c * d + 1.0f) * (c * d + 1.0f)) + 1.0f;
    result *= 0.5f * d * d / (a * a);
    return result;
}

} // extern "C"
