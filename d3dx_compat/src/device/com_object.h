// The shared COM plumbing: AddRef/Release/QueryInterface for every d3dx_compat
// object, plus the internal references the device holds on bound objects.
//
// Public refcount: what AddRef/Release return, exactly as D3D8 reports it.
// Internal refs: the device's hold on its current render target and
// depth-stencil surface (D3D8 does not count those publicly). The object is
// destroyed when both reach zero; when only the public count reaches zero,
// on_orphaned() runs (a resource drops its device reference there).
#pragma once

#include <cstring>
#include <map>
#include <vector>

#include "d3d8.h"

namespace d3dx_compat {

template <class Interface>
class ComObject : public Interface {
public:
    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **object) override
    {
        if (!object) return E_POINTER;
        if (riid == IID_IUnknown || implements(riid)) {
            this->AddRef();
            *object = static_cast<Interface *>(this);
            return S_OK;
        }
        *object = nullptr;
        return E_NOINTERFACE;
    }
    ULONG STDMETHODCALLTYPE AddRef() override { return ++refcount_; }
    ULONG STDMETHODCALLTYPE Release() override
    {
        if (refcount_ == 0) return 0;
        const ULONG left = --refcount_;
        if (left == 0) {
            if (internal_refs_ == 0)
                destroy();
            else
                on_orphaned();
        }
        return left;
    }

    void add_internal_ref() { ++internal_refs_; }
    void release_internal_ref()
    {
        if (--internal_refs_ == 0 && refcount_ == 0) destroy();
    }
    ULONG public_refcount() const { return refcount_; }

protected:
    ComObject() = default;
    virtual ~ComObject() = default;
    ComObject(const ComObject &) = delete;
    ComObject &operator=(const ComObject &) = delete;

    // The interface IDs (besides IUnknown) QueryInterface answers for.
    virtual bool implements(REFIID riid) const = 0;
    virtual void destroy() { delete this; }
    virtual void on_orphaned() {}

    ULONG refcount_ = 1;
    ULONG internal_refs_ = 0;
};

// IDirect3DResource8/IDirect3DSurface8 private data (plain bytes only).
class PrivateData {
public:
    HRESULT set(REFGUID guid, const void *data, DWORD size, DWORD flags, const char *function);
    HRESULT get(REFGUID guid, void *data, DWORD *size) const;
    HRESULT free(REFGUID guid);

private:
    struct Less {
        bool operator()(const GUID &a, const GUID &b) const { return std::memcmp(&a, &b, sizeof(GUID)) < 0; }
    };
    std::map<GUID, std::vector<unsigned char>, Less> entries_;
};

} // namespace d3dx_compat
