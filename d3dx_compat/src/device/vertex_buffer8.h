// Implements IDirect3DVertexBuffer8 (shadow copy + GL buffer: see buffer_resource.h).
#pragma once

#include "device/buffer_resource.h"

namespace d3dx_compat {

class VertexBuffer8 final : public BufferResource<IDirect3DVertexBuffer8> {
public:
    // Arguments already validated by Device8::CreateVertexBuffer. nullptr if GL fails.
    static VertexBuffer8 *create(Device8 *device, UINT length, DWORD usage, DWORD fvf, D3DPOOL pool);

    D3DRESOURCETYPE STDMETHODCALLTYPE GetType() override { return D3DRTYPE_VERTEXBUFFER; }
    HRESULT STDMETHODCALLTYPE GetDesc(D3DVERTEXBUFFER_DESC *pDesc) override;

    // --- internal API ---
    DWORD fvf() const { return fvf_; }

protected:
    bool implements(REFIID riid) const override
    {
        return riid == IID_IDirect3DVertexBuffer8 || riid == IID_IDirect3DResource8;
    }
    const char *name(const char *method) const override;

private:
    VertexBuffer8(Device8 *device, UINT length, DWORD usage, DWORD fvf, D3DPOOL pool);
    DWORD fvf_;
};

} // namespace d3dx_compat
