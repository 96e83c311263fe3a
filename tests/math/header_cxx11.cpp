// Compile check: the public math header is usable from C++11.
#include <d3dx8math.h>

int d3dx_compat_header_cxx11_check()
{
    D3DXVECTOR3 a(1, 2, 3), b = a * 2.0f;
    D3DXMATRIX m;
    D3DXMatrixIdentity(&m);
    m *= m;
    return (int)D3DXVec3Dot(&a, &b) + (m == m ? 0 : 1);
}
