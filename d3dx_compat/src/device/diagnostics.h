// One place for the one-line messages d3dx_compat prints: calls outside the
// supported subset and invalid calls, each message printed once per process.
// Every message names the D3D function.
#pragma once

#include <string>
#include <vector>

#include "d3d8.h"

namespace d3dx_compat {

// "d3dx_compat: <function>: <what> is not supported; returning D3DERR_INVALIDCALL"
HRESULT report_unsupported(const char *function, const char *what, HRESULT hr = D3DERR_INVALIDCALL);
// "d3dx_compat: <function>: <why>; returning D3DERR_INVALIDCALL"
HRESULT report_invalid_call(const char *function, const char *why, HRESULT hr = D3DERR_INVALIDCALL);

// CreateDevice failure cause for D3DXCompatGetLastError().
void set_last_error(const std::string &message);

// Test hooks: the messages reported so far (also the ones not printed again;
// the latest 2,048 to 4,096 of them: the record is bounded).
std::vector<std::string> reported_messages();
void clear_reported_messages();

} // namespace d3dx_compat
