// Regression: a DX8 program that keeps its device in a global and releases it
// from a static destructor (after exit() has run Mesa's own atexit handlers).
// Before GlContext::process_exiting this segfaulted in OSMesaMakeCurrent from
// ~OsmesaContext; removing the process_exiting() check in the context
// destructors makes this test crash again (exit status 139 / SIGSEGV).
#include <d3d8.h>
#include <cstdio>

namespace {
struct GlobalDevice {
    IDirect3D8 *d3d = nullptr;
    IDirect3DDevice8 *device = nullptr;
    ~GlobalDevice()
    {
        if (device) device->Release();
        if (d3d) d3d->Release();
    }
} g_app;
} // namespace

int main()
{
    g_app.d3d = Direct3DCreate8(D3D_SDK_VERSION);
    if (!g_app.d3d) return 2;
    D3DPRESENT_PARAMETERS pp = {};
    pp.BackBufferWidth = 16;
    pp.BackBufferHeight = 16;
    pp.BackBufferFormat = D3DFMT_X8R8G8B8;
    pp.BackBufferCount = 1;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.Windowed = TRUE;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D24S8;
    // One device created and released first, one kept for the static destructor.
    IDirect3DDevice8 *first = nullptr;
    if (FAILED(g_app.d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr,
                                       D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &first))) {
        std::printf("no device: skipped\n");
        return 0;
    }
    first->Release();
    if (FAILED(g_app.d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr,
                                       D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &g_app.device)))
        return 3;
    IDirect3DTexture8 *texture = nullptr;
    if (FAILED(g_app.device->CreateTexture(8, 8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &texture))) return 4;
    texture->Release();
    return g_app.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff00ff00, 1.0f, 0) == D3D_OK ? 0 : 5;
}
