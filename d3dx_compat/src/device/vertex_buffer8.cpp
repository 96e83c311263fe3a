#include "device/vertex_buffer8.h"

#include <cstring>

namespace d3dx_compat {

VertexBuffer8 *VertexBuffer8::create(Device8 *device, UINT length, DWORD usage, DWORD fvf, D3DPOOL pool)
{
    VertexBuffer8 *b = new VertexBuffer8(device, length, usage, fvf, pool);
    if (!b->gl_name()) {
        b->Release();
        return nullptr;
    }
    return b;
}

VertexBuffer8::VertexBuffer8(Device8 *device, UINT length, DWORD usage, DWORD fvf, D3DPOOL pool)
    : BufferResource(device, length, usage, pool), fvf_(fvf)
{}

HRESULT STDMETHODCALLTYPE VertexBuffer8::GetDesc(D3DVERTEXBUFFER_DESC *pDesc)
{
    if (!pDesc) return report_invalid_call("IDirect3DVertexBuffer8::GetDesc", "NULL pDesc");
    pDesc->Format = D3DFMT_VERTEXDATA;
    pDesc->Type = D3DRTYPE_VERTEXBUFFER;
    pDesc->Usage = usage_;
    pDesc->Pool = pool_;
    pDesc->Size = size();
    pDesc->FVF = fvf_;
    return D3D_OK;
}

const char *VertexBuffer8::name(const char *method) const
{
    static const char *const names[][2] = {{"GetDevice", "IDirect3DVertexBuffer8::GetDevice"},
                                           {"SetPrivateData", "IDirect3DVertexBuffer8::SetPrivateData"},
                                           {"Lock", "IDirect3DVertexBuffer8::Lock"},
                                           {"Unlock", "IDirect3DVertexBuffer8::Unlock"}};
    for (const auto &n : names)
        if (std::strcmp(n[0], method) == 0) return n[1];
    return "IDirect3DVertexBuffer8";
}

} // namespace d3dx_compat
