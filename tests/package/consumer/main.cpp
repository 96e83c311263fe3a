// A legacy-style D3DX program: includes the Microsoft header name unchanged.
#include <d3dx8math.h>
#include <cstdio>

int main()
{
    // Reflection about the plane x = 0 flips x: diagonal (-1, 1, 1, 1).
    D3DXPLANE plane(1.0f, 0.0f, 0.0f, 0.0f);
    D3DXMATRIX reflect;
    if (D3DXMatrixReflect(&reflect, &plane) != &reflect) return 1;
    D3DXVECTOR3 eye(2.0f, 3.0f, -4.0f), vcp;
    D3DXVec3TransformCoord(&vcp, &eye, &reflect);
    std::printf("VCP = (%g, %g, %g)\n", vcp.x, vcp.y, vcp.z);
    return (vcp.x == -2.0f && vcp.y == 3.0f && vcp.z == -4.0f) ? 0 : 2;
}
