// d3dx_call.h - what the D3DX file functions (texture_file.cpp, xfile_d3dx.cpp)
// share: the one-line failure message and a COM pointer released on scope exit.
#pragma once

#include <cstdio>
#include <string>

#include "d3d8.h"

namespace d3dx_compat {

// Prints "d3dx_compat: <function>: <why>" on stderr and returns hr.
inline HRESULT d3dx_fail(const char *function, HRESULT hr, const std::string &why)
{
    std::fprintf(stderr, "d3dx_compat: %s: %s\n", function, why.c_str());
    return hr;
}

// Releases a COM pointer on scope exit.
template <class T>
struct ComRef {
    T *p = nullptr;
    ComRef() = default;
    ComRef(const ComRef &) = delete;
    ComRef &operator=(const ComRef &) = delete;
    ~ComRef()
    {
        if (p) p->Release();
    }
    T **out() { return &p; }
    T *operator->() const { return p; }
    T *detach()
    {
        T *t = p;
        p = nullptr;
        return t;
    }
};

} // namespace d3dx_compat
