/* Compile check: the math header's C declarations and inline helpers compile as C11. */
#include <d3dx8math.h>

float d3dx_compat_header_c11_check(void)
{
    D3DXVECTOR3 v = {1.0f, 2.0f, 3.0f};
    D3DXVECTOR2 v2 = {3.0f, 4.0f};
    D3DXVECTOR4 v4 = {1.0f, 2.0f, 4.0f, 10.0f};
    D3DXQUATERNION q = {0.0f, 0.0f, 0.0f, 1.0f};
    D3DXCOLOR c = {0.25f, 0.5f, 0.75f, 1.0f}, c2;
    D3DXMATRIX m;
    D3DXMATRIXA16 a;
    LPD3DXMATRIXSTACK stack = NULL;
    D3DXMatrixIdentity(&m);
    D3DXMatrixIdentity(&a);
    D3DXColorNegative(&c2, &c);
    return D3DXVec3Length(&v) + (float)D3DXMatrixIsIdentity(&m) + D3DXVec2Length(&v2) + D3DXVec4Dot(&v4, &v4) +
           D3DXQuaternionLength(&q) + c2.r + (float)(stack == NULL);
}
