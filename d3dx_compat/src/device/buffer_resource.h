// What IDirect3DVertexBuffer8 and IDirect3DIndexBuffer8 share: a CPU shadow
// copy of the contents, one GL buffer object, Lock/Unlock with D3D8's
// offset/size rules and flags, and the IDirect3DResource8 plumbing. Each
// interface has its own class (vertex_buffer8.h, index_buffer8.h) deriving
// from this template.
//
// Lock hands out a pointer into the shadow copy; Unlock uploads the locked
// range (glNamedBufferSubData), or the whole buffer into fresh storage
// (orphaning, glNamedBufferData) after D3DLOCK_DISCARD. READONLY locks upload
// nothing. Pools DEFAULT, MANAGED and SYSTEMMEM behave alike here.
// DOES NOT: map GL memory, or keep the contents undefined after DISCARD (they
// stay as they were, which D3D8 allows).
#pragma once

#include <GL/glcorearb.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

#include "device/com_object.h"
#include "device/device8.h"
#include "device/diagnostics.h"

namespace d3dx_compat {

template <class Interface>
class BufferResource : public ComObject<Interface> {
public:
    // IDirect3DResource8
    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice8 **ppDevice) override
    {
        if (!ppDevice) return report_invalid_call(name("GetDevice"), "NULL ppDevice");
        device_->AddRef();
        *ppDevice = device_;
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE SetPrivateData(REFGUID refguid, CONST void *pData, DWORD SizeOfData, DWORD Flags) override
    {
        return private_data_.set(refguid, pData, SizeOfData, Flags, name("SetPrivateData"));
    }
    HRESULT STDMETHODCALLTYPE GetPrivateData(REFGUID refguid, void *pData, DWORD *pSizeOfData) override
    {
        return private_data_.get(refguid, pData, pSizeOfData);
    }
    HRESULT STDMETHODCALLTYPE FreePrivateData(REFGUID refguid) override { return private_data_.free(refguid); }
    DWORD STDMETHODCALLTYPE SetPriority(DWORD PriorityNew) override
    {
        if (pool_ != D3DPOOL_MANAGED) return 0;
        const DWORD old = priority_;
        priority_ = PriorityNew;
        return old;
    }
    DWORD STDMETHODCALLTYPE GetPriority() override { return pool_ == D3DPOOL_MANAGED ? priority_ : 0; }
    void STDMETHODCALLTYPE PreLoad() override {}

    // IDirect3DVertexBuffer8 / IDirect3DIndexBuffer8
    HRESULT STDMETHODCALLTYPE Lock(UINT OffsetToLock, UINT SizeToLock, BYTE **ppbData, DWORD Flags) override
    {
        const char *fn = name("Lock");
        if (!ppbData) return report_invalid_call(fn, "NULL ppbData");
        *ppbData = nullptr;
        // D3D8 (Wine's d3d8 test_vb_lock_flags, which passes on Windows): no
        // flag combination is an error. Unknown bits are ignored; READONLY wins
        // over DISCARD / NOOVERWRITE (nothing is uploaded or orphaned).
        if ((Flags & D3DLOCK_READONLY) && (Flags & (D3DLOCK_DISCARD | D3DLOCK_NOOVERWRITE)))
            Flags &= ~DWORD(D3DLOCK_DISCARD | D3DLOCK_NOOVERWRITE);
        const UINT size = static_cast<UINT>(shadow_.size());
        // D3D8: SizeToLock 0 locks from OffsetToLock to the end.
        if (OffsetToLock > size || static_cast<uint64_t>(OffsetToLock) + SizeToLock > size)
            return report_invalid_call(fn, "OffsetToLock + SizeToLock is beyond the buffer");
        const UINT end = SizeToLock ? OffsetToLock + SizeToLock : size;
        if (lock_count_ == 0) {
            lock_begin_ = OffsetToLock;
            lock_end_ = end;
            lock_writes_ = false;
            lock_discard_ = false;
        } else {
            lock_begin_ = std::min(lock_begin_, OffsetToLock);
            lock_end_ = std::max(lock_end_, end);
        }
        if (!(Flags & D3DLOCK_READONLY)) lock_writes_ = true;
        if (Flags & D3DLOCK_DISCARD) lock_discard_ = true;
        ++lock_count_;
        *ppbData = shadow_.data() + OffsetToLock;
        return D3D_OK;
    }
    HRESULT STDMETHODCALLTYPE Unlock() override
    {
        if (lock_count_ == 0) return report_invalid_call(name("Unlock"), "the buffer is not locked");
        if (--lock_count_ > 0) return D3D_OK;
        if (!lock_writes_) return D3D_OK;
        device_->make_current();
        GlRenderer &r = device_->renderer();
        if (lock_discard_) {
            // Orphan: the draws still queued keep the old storage.
            r.buffer_data(gl_name_, static_cast<GLsizeiptr>(shadow_.size()), shadow_.data(), gl_usage());
        } else if (lock_end_ > lock_begin_) {
            r.buffer_sub_data(gl_name_, static_cast<GLintptr>(lock_begin_),
                              static_cast<GLsizeiptr>(lock_end_ - lock_begin_), shadow_.data() + lock_begin_);
        }
        ++generation_;
        return D3D_OK;
    }

    // --- internal API ---
    GLuint gl_name() const { return gl_name_; }
    bool is_locked() const { return lock_count_ > 0; }
    UINT size() const { return static_cast<UINT>(shadow_.size()); }
    const unsigned char *data() const { return shadow_.data(); }
    DWORD usage() const { return usage_; }
    D3DPOOL pool() const { return pool_; }
    Device8 *device() const { return device_; }
    // Unique for the process lifetime (GL names are reused, serials are not):
    // the device's VAO binding cache keys on it.
    uint64_t serial() const { return serial_; }

protected:
    BufferResource(Device8 *device, UINT size, DWORD usage, D3DPOOL pool)
        : device_(device), usage_(usage), pool_(pool), serial_(next_serial())
    {
        device_->AddRef();
        shadow_.assign(size, 0);
        gl_name_ = device_->renderer().create_buffer(static_cast<GLsizeiptr>(size), shadow_.data(), gl_usage());
        if (pool_ == D3DPOOL_DEFAULT)
            device_->track_default_pool(this, "a vertex or index buffer", [](const void *b) {
                return static_cast<const BufferResource *>(b)->public_refcount();
            });
    }
    ~BufferResource() override
    {
        if (pool_ == D3DPOOL_DEFAULT) device_->untrack_default_pool(this);
        if (gl_name_) {
            device_->make_current();
            device_->renderer().delete_buffer(gl_name_);
        }
        if (holds_device_ref_) device_->Release();
    }
    void on_orphaned() override
    {
        // Still bound to the device (SetStreamSource / SetIndices): it lives on
        // without keeping the device alive, as D3D8 resources do.
        if (holds_device_ref_) {
            holds_device_ref_ = false;
            device_->Release();
        }
    }
    virtual const char *name(const char *method) const = 0;
    GLenum gl_usage() const { return (usage_ & D3DUSAGE_DYNAMIC) ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW; }

    Device8 *device_;
    bool holds_device_ref_ = true;
    DWORD usage_;
    D3DPOOL pool_;
    GLuint gl_name_ = 0;
    std::vector<unsigned char> shadow_;
    PrivateData private_data_;
    DWORD priority_ = 0;
    UINT lock_count_ = 0, lock_begin_ = 0, lock_end_ = 0;
    bool lock_writes_ = false, lock_discard_ = false;
    uint64_t generation_ = 0;
    uint64_t serial_;

private:
    static uint64_t next_serial()
    {
        static std::atomic<uint64_t> counter{1};
        return counter.fetch_add(1);
    }
};

} // namespace d3dx_compat
