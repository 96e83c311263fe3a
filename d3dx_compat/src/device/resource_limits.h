// The sizes a resource may have, checked by every Create* call before it
// allocates anything (32-bit size arithmetic overflowed and huge
// requests were attempted).
//
// - What a DWORD cannot describe is refused with D3DERR_INVALIDCALL: a
//   surface whose pitch * height (D3DSURFACE_DESC::Size) or a texture whose
//   levels add up to 2^32 bytes or more.
// - A single resource larger than kResourceBudgetBytes, the figure
//   GetAvailableTextureMem reports, can never fit: D3DERR_OUTOFVIDEOMEMORY for
//   GL resources (D3DPOOL_DEFAULT / MANAGED, render targets, depth-stencils,
//   back buffers), E_OUTOFMEMORY for system memory (image surfaces,
//   D3DPOOL_SYSTEMMEM), as D3D8 names the two failures.
// - GL's limits: render targets and depth-stencils above GL_MAX_TEXTURE_SIZE /
//   GL_MAX_RENDERBUFFER_SIZE are D3DERR_INVALIDCALL (as CreateTexture above
//   MaxTextureWidth/Height).
// After these checks every width, height, pitch and size fits in 28 bits, so
// LONG/int arithmetic on them cannot overflow.
#pragma once

#include <cstdint>

#include "d3d8.h"

namespace d3dx_compat {

// 256 MiB: GetAvailableTextureMem's figure and the largest single resource.
constexpr uint64_t kResourceBudgetBytes = uint64_t(256) << 20;

// D3D_OK, or the refusal named above, reported with `fn` and `what`
// ("a 65536x65536 A8R8G8B8 surface") in the message.
HRESULT check_resource_bytes(const char *fn, const char *what, uint64_t bytes, HRESULT over_budget);

// Bytes of a texture's mip chain (levels 1..n of width x height), exact in 64 bits.
uint64_t d3d_texture_bytes(D3DFORMAT format, UINT width, UINT height, UINT levels);

} // namespace d3dx_compat
