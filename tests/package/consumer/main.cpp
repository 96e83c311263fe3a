// A legacy-style D3DX program: includes the Microsoft header names unchanged.
// It proves the installed package links (math, and the static GL device with
// its OSMesa/EGL dependencies) and renders: Clear, then read a pixel back;
// a D3DX shape is created and drawn.
#include <d3d8.h>
#include <d3dx8.h>
#include <d3dx8math.h>
#include <headless.h>

#include <cstdio>

static int check_device()
{
    IDirect3D8 *d3d = Direct3DCreate8(D3D_SDK_VERSION);
    if (!d3d) return 3;
    D3DPRESENT_PARAMETERS pp = {};
    pp.BackBufferWidth = 16;
    pp.BackBufferHeight = 16;
    pp.BackBufferFormat = D3DFMT_X8R8G8B8;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.Windowed = TRUE;
    IDirect3DDevice8 *device = nullptr;
    HRESULT hr = d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                                   &pp, &device);
    if (hr == D3DERR_NOTAVAILABLE) {
        std::printf("no GL device here (%s): device check skipped\n", D3DXCompatGetLastError());
        d3d->Release();
        return 0;
    }
    if (FAILED(hr)) return 4;
    int result = 5;
    IDirect3DSurface8 *bb = nullptr, *image = nullptr;
    if (SUCCEEDED(device->Clear(0, nullptr, D3DCLEAR_TARGET, D3DCOLOR_XRGB(0x12, 0x34, 0x56), 1.0f, 0)) &&
        SUCCEEDED(device->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb)) &&
        SUCCEEDED(device->CreateImageSurface(16, 16, D3DFMT_X8R8G8B8, &image)) &&
        SUCCEEDED(device->CopyRects(bb, nullptr, 0, image, nullptr))) {
        D3DLOCKED_RECT lr;
        if (SUCCEEDED(image->LockRect(&lr, nullptr, D3DLOCK_READONLY))) {
            const DWORD pixel = static_cast<const DWORD *>(lr.pBits)[0] & 0xffffff;
            std::printf("cleared pixel = %06x on %s\n", static_cast<unsigned>(pixel), D3DXCompatGetRendererString(device));
            result = pixel == 0x123456 ? 0 : 6;
            image->UnlockRect();
        }
    }
    // d3dx8mesh.h / d3dx8shape.h: a D3DX sphere has native's 2 + slices * (stacks - 1) vertices.
    ID3DXMesh *sphere = nullptr;
    if (result == 0 && (FAILED(D3DXCreateSphere(device, 1.0f, 8, 8, &sphere, nullptr)) ||
                        sphere->GetNumVertices() != 58 || FAILED(sphere->DrawSubset(0))))
        result = 7;
    if (sphere) sphere->Release();
    device->SetStreamSource(0, nullptr, 0);
    device->SetIndices(nullptr, 0);
    if (image) image->Release();
    if (bb) bb->Release();
    device->Release();
    d3d->Release();
    return result;
}

int main()
{
    // Reflection about the plane x = 0 flips x: diagonal (-1, 1, 1, 1).
    D3DXPLANE plane(1.0f, 0.0f, 0.0f, 0.0f);
    D3DXMATRIX reflect;
    if (D3DXMatrixReflect(&reflect, &plane) != &reflect) return 1;
    D3DXVECTOR3 eye(2.0f, 3.0f, -4.0f), vcp;
    D3DXVec3TransformCoord(&vcp, &eye, &reflect);
    std::printf("VCP = (%g, %g, %g)\n", vcp.x, vcp.y, vcp.z);
    if (!(vcp.x == -2.0f && vcp.y == 3.0f && vcp.z == -4.0f)) return 2;
    return check_device();
}
