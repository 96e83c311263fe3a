// Shared by the sample's GL tests (test_render.cpp, test_knobs.cpp).
#ifndef VCP_MIRROR_TESTS_DRAWING_AVAILABLE_H
#define VCP_MIRROR_TESTS_DRAWING_AVAILABLE_H

#include <d3d8.h>
#include <headless.h>

#include <string>

namespace vcp_test {

// Why this machine's device cannot draw (fixed-function drawing); empty when it can.
inline std::string drawing_unavailable_reason()
{
    static std::string reason = [] {
        IDirect3D8 *d3d = Direct3DCreate8(D3D_SDK_VERSION);
        if (!d3d) return std::string("Direct3DCreate8 failed");
        D3DPRESENT_PARAMETERS pp = {};
        pp.BackBufferWidth = pp.BackBufferHeight = 16;
        pp.BackBufferFormat = D3DFMT_X8R8G8B8;
        pp.BackBufferCount = 1;
        pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
        pp.Windowed = TRUE;
        pp.EnableAutoDepthStencil = TRUE;
        pp.AutoDepthStencilFormat = D3DFMT_D24S8;
        IDirect3DDevice8 *dev = nullptr;
        std::string why;
        if (FAILED(d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr, D3DCREATE_SOFTWARE_VERTEXPROCESSING,
                                     &pp, &dev))) {
            why = std::string("no D3D8 device: ") + D3DXCompatGetLastError();
        } else {
            if (FAILED(dev->SetRenderState(D3DRS_LIGHTING, TRUE)) || FAILED(dev->SetVertexShader(D3DFVF_XYZ)))
                why = "the device cannot draw (fixed-function drawing unavailable)";
            dev->Release();
        }
        d3d->Release();
        return why;
    }();
    return reason;
}

} // namespace vcp_test

#endif
