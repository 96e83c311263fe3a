#include "device/index_buffer8.h"

#include <cstring>

namespace d3dx_compat {

IndexBuffer8 *IndexBuffer8::create(Device8 *device, UINT length, DWORD usage, D3DFORMAT format, D3DPOOL pool)
{
    IndexBuffer8 *b = new IndexBuffer8(device, length, usage, format, pool);
    if (!b->gl_name()) {
        b->Release();
        return nullptr;
    }
    return b;
}

IndexBuffer8::IndexBuffer8(Device8 *device, UINT length, DWORD usage, D3DFORMAT format, D3DPOOL pool)
    : BufferResource(device, length, usage, pool), format_(format)
{}

HRESULT STDMETHODCALLTYPE IndexBuffer8::GetDesc(D3DINDEXBUFFER_DESC *pDesc)
{
    if (!pDesc) return report_invalid_call("IDirect3DIndexBuffer8::GetDesc", "NULL pDesc");
    pDesc->Format = format_;
    pDesc->Type = D3DRTYPE_INDEXBUFFER;
    pDesc->Usage = usage_;
    pDesc->Pool = pool_;
    pDesc->Size = size();
    return D3D_OK;
}

const char *IndexBuffer8::name(const char *method) const
{
    static const char *const names[][2] = {{"GetDevice", "IDirect3DIndexBuffer8::GetDevice"},
                                           {"SetPrivateData", "IDirect3DIndexBuffer8::SetPrivateData"},
                                           {"Lock", "IDirect3DIndexBuffer8::Lock"},
                                           {"Unlock", "IDirect3DIndexBuffer8::Unlock"}};
    for (const auto &n : names)
        if (std::strcmp(n[0], method) == 0) return n[1];
    return "IDirect3DIndexBuffer8";
}

} // namespace d3dx_compat
