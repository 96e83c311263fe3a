#include "device/resource_limits.h"

#include <string>

#include "bridge/gl_bridge.h"
#include "device/diagnostics.h"

namespace d3dx_compat {

HRESULT check_resource_bytes(const char *fn, const char *what, uint64_t bytes, HRESULT over_budget)
{
    if (bytes > 0xFFFFFFFFull) {
        const std::string why =
            std::string(what) + " needs " + std::to_string(bytes) + " bytes, more than a DWORD can describe";
        return report_invalid_call(fn, why.c_str());
    }
    if (bytes > kResourceBudgetBytes) {
        const std::string why = std::string(what) + " needs " + std::to_string(bytes) + " bytes, above the " +
                                std::to_string(kResourceBudgetBytes >> 20) +
                                " MiB a single resource may have (GetAvailableTextureMem)";
        return report_invalid_call(fn, why.c_str(), over_budget);
    }
    return D3D_OK;
}

uint64_t d3d_texture_bytes(D3DFORMAT format, UINT width, UINT height, UINT levels)
{
    uint64_t total = 0;
    for (UINT i = 0; i < levels && i < 32; ++i) {
        const uint64_t w = width >> i ? width >> i : 1, h = height >> i ? height >> i : 1;
        const uint64_t b = d3d_surface_bytes(format, w, h);
        if (b > UINT64_MAX - total) return UINT64_MAX;
        total += b;
    }
    return total;
}

} // namespace d3dx_compat
