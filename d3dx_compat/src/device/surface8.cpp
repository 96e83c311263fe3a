#include "device/surface8.h"

#include <atomic>

#include "device/device8.h"
#include "device/diagnostics.h"
#include "device/texture8.h"

namespace d3dx_compat {
namespace {
std::atomic<uint64_t> g_next_serial{1};
}

Surface8::Surface8(Device8 *device, Role role, const D3DSURFACE_DESC &desc)
    : device_(device), role_(role), desc_(desc), serial_(g_next_serial++)
{
    gl_pixel_format_from_d3d(desc.Format, &format_);
    pitch_ = d3d_pitch_from_width(desc.Format, desc.Width);
    desc_.Size = pitch_ * desc.Height;
}

Surface8::~Surface8()
{
    if (tracked_) device_->untrack_default_pool(this);
    if (owns_gl_name_ && gl_name_) {
        device_->make_current();
        if (storage_ == Storage::gl_renderbuffer)
            device_->renderer().delete_renderbuffer(gl_name_);
        else
            device_->renderer().delete_texture(gl_name_);
    }
    if (holds_device_ref_) device_->Release();
}

Surface8 *Surface8::create_texture_level(Device8 *device, Texture8 *container, const D3DSURFACE_DESC &desc,
                                         GLuint gl_texture, GLint level)
{
    Surface8 *s = new Surface8(device, Role::texture_level, desc);
    s->container_ = container;
    s->refcount_ = 0; // the container's count is reported instead
    s->gl_name_ = gl_texture;
    s->level_ = level;
    s->storage_ = gl_texture ? Storage::gl_texture : Storage::system_memory;
    if (!gl_texture) s->system_memory_.assign(s->desc_.Size, 0);
    // D3D8: render-target textures cannot be locked; everything else can.
    s->lockable_ = !(desc.Usage & D3DUSAGE_RENDERTARGET);
    return s;
}

Surface8 *Surface8::create_standalone(Device8 *device, Role role, const D3DSURFACE_DESC &desc, bool lockable)
{
    Surface8 *s = new Surface8(device, role, desc);
    s->lockable_ = lockable;
    if (!s->allocate_storage()) {
        s->owns_gl_name_ = false;
        delete s;
        return nullptr;
    }
    device->AddRef();
    s->holds_device_ref_ = true;
    if (role == Role::render_target || role == Role::depth_stencil) {
        s->tracked_ = true;
        device->track_default_pool(s, role == Role::render_target ? "a render target" : "a depth-stencil surface",
                                   [](const void *p) { return static_cast<const Surface8 *>(p)->public_refcount(); });
    }
    return s;
}

Surface8 *Surface8::create_implicit(Device8 *device, const D3DSURFACE_DESC &desc, bool lockable)
{
    const Role storage_role = (desc.Usage & D3DUSAGE_DEPTHSTENCIL) ? Role::depth_stencil : Role::render_target;
    Surface8 *s = new Surface8(device, storage_role, desc);
    s->lockable_ = lockable;
    if (!s->allocate_storage()) {
        delete s;
        return nullptr;
    }
    s->role_ = Role::implicit;
    s->refcount_ = 0;
    return s;
}

bool Surface8::allocate_storage()
{
    GlRenderer &r = device_->renderer();
    switch (role_) {
    case Role::image:
        storage_ = Storage::system_memory;
        system_memory_.assign(desc_.Size, 0);
        return true;
    case Role::depth_stencil:
        storage_ = Storage::gl_renderbuffer;
        gl_name_ = r.create_renderbuffer(format_.internal_format, static_cast<GLsizei>(desc_.Width),
                                         static_cast<GLsizei>(desc_.Height));
        if (!gl_name_) return false;
        owns_gl_name_ = true;
        return true;
    case Role::render_target:
        storage_ = Storage::gl_texture;
        gl_name_ = r.create_texture(1, format_.internal_format, static_cast<GLsizei>(desc_.Width),
                                    static_cast<GLsizei>(desc_.Height));
        if (!gl_name_) return false;
        owns_gl_name_ = true;
        return true;
    default: return false;
    }
}

void Surface8::destroy_owned() { delete this; }

void Surface8::on_orphaned()
{
    // Still bound as the device's render target / depth-stencil: let the device go.
    if (holds_device_ref_) {
        holds_device_ref_ = false;
        device_->Release();
    }
}

ULONG STDMETHODCALLTYPE Surface8::AddRef()
{
    if (container_) return container_->AddRef();
    if (role_ == Role::implicit) {
        if (refcount_++ == 0) device_->AddRef();
        return refcount_;
    }
    return ComObject::AddRef();
}

ULONG STDMETHODCALLTYPE Surface8::Release()
{
    if (container_) return container_->Release();
    if (role_ == Role::implicit) {
        // D3D8: implicit surfaces start at 0, stay at 0 and live as long as the device.
        if (refcount_ == 0) return 0;
        if (--refcount_ == 0) {
            device_->Release();
            return 0;
        }
        return refcount_;
    }
    return ComObject::Release();
}

void Surface8::add_binding_ref()
{
    if (container_)
        container_->add_internal_ref();
    else if (role_ != Role::implicit)
        add_internal_ref();
}

void Surface8::release_binding_ref()
{
    if (container_)
        container_->release_internal_ref();
    else if (role_ != Role::implicit)
        release_internal_ref();
}

HRESULT STDMETHODCALLTYPE Surface8::GetDevice(IDirect3DDevice8 **ppDevice)
{
    if (!ppDevice) return report_invalid_call("IDirect3DSurface8::GetDevice", "NULL ppDevice");
    device_->AddRef();
    *ppDevice = device_;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Surface8::SetPrivateData(REFGUID refguid, CONST void *pData, DWORD SizeOfData, DWORD Flags)
{
    return private_data_.set(refguid, pData, SizeOfData, Flags, "IDirect3DSurface8::SetPrivateData");
}

HRESULT STDMETHODCALLTYPE Surface8::GetPrivateData(REFGUID refguid, void *pData, DWORD *pSizeOfData)
{
    return private_data_.get(refguid, pData, pSizeOfData);
}

HRESULT STDMETHODCALLTYPE Surface8::FreePrivateData(REFGUID refguid) { return private_data_.free(refguid); }

HRESULT STDMETHODCALLTYPE Surface8::GetContainer(REFIID riid, void **ppContainer)
{
    if (!ppContainer) return report_invalid_call("IDirect3DSurface8::GetContainer", "NULL ppContainer");
    // D3D8: a texture level's container is its texture, anything else's is the device.
    if (container_) return container_->QueryInterface(riid, ppContainer);
    return device_->QueryInterface(riid, ppContainer);
}

HRESULT STDMETHODCALLTYPE Surface8::GetDesc(D3DSURFACE_DESC *pDesc)
{
    if (!pDesc) return report_invalid_call("IDirect3DSurface8::GetDesc", "NULL pDesc");
    *pDesc = desc_;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Surface8::LockRect(D3DLOCKED_RECT *pLockedRect, CONST RECT *pRect, DWORD Flags)
{
    static const char *const fn = "IDirect3DSurface8::LockRect";
    if (!pLockedRect) return report_invalid_call(fn, "NULL pLockedRect");
    // D3D8: a lock of a standalone surface that fails leaves pBits NULL and
    // Pitch 0; a texture level's failed lock leaves *pLockedRect as it was.
    if (!container_) {
        pLockedRect->pBits = nullptr;
        pLockedRect->Pitch = 0;
    }
    // D3D8's surface lock flags; anything else is refused (0xFFFFFFFF used to pass).
    const DWORD known =
        D3DLOCK_READONLY | D3DLOCK_DISCARD | D3DLOCK_NOOVERWRITE | D3DLOCK_NOSYSLOCK | D3DLOCK_NO_DIRTY_UPDATE;
    if (Flags & ~known) return report_invalid_call(fn, "unknown Flags");
    if (locked_) return report_invalid_call(fn, "the surface is already locked");
    if (storage_ == Storage::gl_renderbuffer) return report_unsupported(fn, "locking a depth-stencil surface");
    if (!lockable_)
        return report_invalid_call(fn, "the surface is not lockable (render-target texture, or a render target / "
                                       "back buffer created without Lockable)");
    RECT r = {0, 0, static_cast<LONG>(desc_.Width), static_cast<LONG>(desc_.Height)};
    if (pRect) {
        if (pRect->left < 0 || pRect->top < 0 || pRect->left >= pRect->right || pRect->top >= pRect->bottom ||
            pRect->right > r.right || pRect->bottom > r.bottom)
            return report_invalid_call(fn, "pRect is empty or outside the surface");
        r = *pRect;
    }
    const size_t left_bytes = static_cast<size_t>(r.left) * format_.bytes_per_pixel;
    unsigned char *bits;
    if (storage_ == Storage::system_memory) {
        bits = system_memory_.data() + static_cast<size_t>(r.top) * pitch_ + left_bytes;
    } else {
        // GL storage: a buffer of the locked rows only (at the surface's pitch),
        // so a caller that locks a band of rows at a time holds only that band
        // besides the GL texture (a full-size copy per lock tripled
        // the memory of loading a large texture).
        lock_buffer_.resize(static_cast<size_t>(r.bottom - r.top) * pitch_);
        bits = lock_buffer_.data() + left_bytes;
        if (!(Flags & D3DLOCK_DISCARD)) read_pixels(r.left, r.top, r.right - r.left, r.bottom - r.top, bits, pitch_);
    }
    locked_ = true;
    lock_rect_ = r;
    lock_flags_ = Flags;
    pLockedRect->Pitch = static_cast<INT>(pitch_);
    pLockedRect->pBits = bits;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Surface8::UnlockRect()
{
    // D3D8: unlocking a texture level that is not locked is D3D_OK (a no-op);
    // a standalone surface refuses it.
    if (!locked_ && container_) return D3D_OK;
    if (!locked_) return report_invalid_call("IDirect3DSurface8::UnlockRect", "the surface is not locked");
    locked_ = false;
    if (storage_ == Storage::gl_texture && !(lock_flags_ & D3DLOCK_READONLY)) {
        const RECT &r = lock_rect_;
        write_pixels(r.left, r.top, r.right - r.left, r.bottom - r.top,
                     lock_buffer_.data() + static_cast<size_t>(r.left) * format_.bytes_per_pixel, pitch_);
    }
    if (storage_ == Storage::gl_texture) {
        lock_buffer_.clear();
        lock_buffer_.shrink_to_fit();
    }
    return D3D_OK;
}

void Surface8::read_pixels(LONG x, LONG y, LONG w, LONG h, void *dst, UINT dst_pitch)
{
    const UINT bpp = format_.bytes_per_pixel;
    if (storage_ == Storage::system_memory) {
        for (LONG row = 0; row < h; ++row)
            std::memcpy(static_cast<unsigned char *>(dst) + static_cast<size_t>(row) * dst_pitch,
                        system_memory_.data() + static_cast<size_t>(y + row) * pitch_ + static_cast<size_t>(x) * bpp,
                        static_cast<size_t>(w) * bpp);
        return;
    }
    device_->make_current();
    device_->renderer().texture_read_back(gl_name_, level_, x, y, w, h, format_.format, format_.type,
                                          static_cast<GLint>(dst_pitch / bpp),
                                          static_cast<size_t>(dst_pitch) * static_cast<size_t>(h), dst);
}

void Surface8::write_pixels(LONG x, LONG y, LONG w, LONG h, const void *src, UINT src_pitch)
{
    const UINT bpp = format_.bytes_per_pixel;
    if (storage_ == Storage::system_memory) {
        for (LONG row = 0; row < h; ++row)
            std::memcpy(system_memory_.data() + static_cast<size_t>(y + row) * pitch_ + static_cast<size_t>(x) * bpp,
                        static_cast<const unsigned char *>(src) + static_cast<size_t>(row) * src_pitch,
                        static_cast<size_t>(w) * bpp);
        return;
    }
    device_->make_current();
    device_->renderer().texture_upload(gl_name_, level_, x, y, w, h, format_.format, format_.type,
                                       static_cast<GLint>(src_pitch / bpp), src);
}

void Surface8::copy_rect(Surface8 &src, const RECT &r, Surface8 &dst, POINT p)
{
    const LONG w = r.right - r.left, h = r.bottom - r.top;
    if (src.storage_ == Storage::gl_texture && dst.storage_ == Storage::gl_texture) {
        src.device_->make_current();
        src.device_->renderer().copy_texture(src.gl_name_, src.level_, r.left, r.top, dst.gl_name_, dst.level_, p.x,
                                             p.y, w, h);
        return;
    }
    const UINT pitch = d3d_pitch_from_width(src.desc_.Format, static_cast<UINT>(w));
    std::vector<unsigned char> rows(static_cast<size_t>(pitch) * static_cast<size_t>(h));
    src.read_pixels(r.left, r.top, w, h, rows.data(), pitch);
    dst.write_pixels(p.x, p.y, w, h, rows.data(), pitch);
}

} // namespace d3dx_compat
