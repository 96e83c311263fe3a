#include "device/com_object.h"

#include "device/diagnostics.h"

namespace d3dx_compat {

HRESULT PrivateData::set(REFGUID guid, const void *data, DWORD size, DWORD flags, const char *function)
{
    if (flags & D3DSPD_IUNKNOWN) return report_unsupported(function, "D3DSPD_IUNKNOWN private data");
    if (!data && size) return report_invalid_call(function, "NULL data with a non-zero size");
    const unsigned char *bytes = static_cast<const unsigned char *>(data);
    entries_[guid] = std::vector<unsigned char>(bytes, bytes + size);
    return D3D_OK;
}

HRESULT PrivateData::get(REFGUID guid, void *data, DWORD *size) const
{
    if (!size) return D3DERR_INVALIDCALL;
    auto it = entries_.find(guid);
    if (it == entries_.end()) return D3DERR_NOTFOUND;
    const DWORD needed = static_cast<DWORD>(it->second.size());
    // D3D8 (Wine's d3d8 test_private_data): NULL pData asks for the size: D3D_OK.
    if (!data) {
        *size = needed;
        return D3D_OK;
    }
    if (*size < needed) {
        *size = needed;
        return D3DERR_MOREDATA;
    }
    *size = needed;
    if (needed) std::memcpy(data, it->second.data(), needed);
    return D3D_OK;
}

HRESULT PrivateData::free(REFGUID guid) { return entries_.erase(guid) ? D3D_OK : D3DERR_NOTFOUND; }

} // namespace d3dx_compat
