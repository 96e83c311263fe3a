// Compile check: the public math header is usable from C++11.
#include <d3dx8math.h>

int d3dx_compat_header_cxx11_check()
{
    D3DXVECTOR3 a(1, 2, 3), b = a * 2.0f;
    D3DXMATRIX m;
    D3DXMatrixIdentity(&m);
    m *= m;
    D3DXMATRIXA16 m16(m);
    D3DXQUATERNION q(0, 0, 0, 1), r = q * q;
    D3DXCOLOR c(0xff336699u);
    const DWORD argb = c;
    LPD3DXMATRIXSTACK stack = nullptr;
    if (SUCCEEDED(D3DXCreateMatrixStack(0, &stack))) {
        stack->Push();
        stack->Release();
    }
    return (int)D3DXVec3Dot(&a, &b) + (m == m ? 0 : 1) + (m16 == m ? 0 : 1) + (r == q ? 0 : 1) + (int)(argb >> 31);
}
