// The public D3D8/D3DX8 headers compile as C++11 with -Wall -Wextra and in
// any order, as legacy code includes them.
#include <d3dx8.h>
#include <headless.h>
#include <d3d8caps.h>
#include <d3d8types.h>
#include <d3d8.h>
#include <d3dx8core.h>
#include <d3dx8shape.h>
#include <d3dx8mesh.h>

int main()
{
    // A few SDK spellings legacy code uses.
    LPDIRECT3D8 d3d = nullptr;
    LPDIRECT3DDEVICE8 device = nullptr;
    LPDIRECT3DTEXTURE8 texture = nullptr;
    LPD3DXRENDERTOSURFACE rts = nullptr;
    LPD3DXMESH mesh = nullptr;
    LPD3DXBUFFER buffer = nullptr;
    D3DXATTRIBUTERANGE range = {};
    D3DCAPS8 caps = {};
    D3DXRTS_DESC desc = {};
    (void)d3d;
    (void)mesh;
    (void)buffer;
    (void)range;
    (void)device;
    (void)texture;
    (void)rts;
    return static_cast<int>(caps.MaxTextureWidth + desc.Width) + (D3DERR_INVALIDCALL == MAKE_D3DHRESULT(2156) ? 0 : 1);
}
