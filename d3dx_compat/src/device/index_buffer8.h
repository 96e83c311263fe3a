// Implements IDirect3DIndexBuffer8 (shadow copy + GL buffer: see buffer_resource.h).
#pragma once

#include "device/buffer_resource.h"

namespace d3dx_compat {

class IndexBuffer8 final : public BufferResource<IDirect3DIndexBuffer8> {
public:
    // Arguments already validated by Device8::CreateIndexBuffer. nullptr if GL fails.
    static IndexBuffer8 *create(Device8 *device, UINT length, DWORD usage, D3DFORMAT format, D3DPOOL pool);

    D3DRESOURCETYPE STDMETHODCALLTYPE GetType() override { return D3DRTYPE_INDEXBUFFER; }
    HRESULT STDMETHODCALLTYPE GetDesc(D3DINDEXBUFFER_DESC *pDesc) override;

    // --- internal API ---
    D3DFORMAT format() const { return format_; }

protected:
    bool implements(REFIID riid) const override
    {
        return riid == IID_IDirect3DIndexBuffer8 || riid == IID_IDirect3DResource8;
    }
    const char *name(const char *method) const override;

private:
    IndexBuffer8(Device8 *device, UINT length, DWORD usage, D3DFORMAT format, D3DPOOL pool);
    D3DFORMAT format_;
};

} // namespace d3dx_compat
