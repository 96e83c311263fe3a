/* Compile check: the math header's C declarations and inline helpers compile as C11. */
#include <d3dx8math.h>

float d3dx_compat_header_c11_check(void)
{
    D3DXVECTOR3 v = {1.0f, 2.0f, 3.0f};
    D3DXMATRIX m;
    D3DXMatrixIdentity(&m);
    return D3DXVec3Length(&v) + (float)D3DXMatrixIsIdentity(&m);
}
