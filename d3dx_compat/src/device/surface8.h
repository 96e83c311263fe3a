// Implements IDirect3DSurface8.
//
// A surface is one of:
//  - a level of a texture (storage: that GL texture's level, or system memory
//    for D3DPOOL_SYSTEMMEM); its refcount *is* the texture's (D3D8 forwards it);
//  - a standalone render target (GL texture, 1 level), depth-stencil surface
//    (GL renderbuffer) or image surface (system memory), which holds a
//    reference on the device;
//  - the device's implicit back buffer or auto depth-stencil: public refcount
//    starts at 0, never goes below 0, holds a device reference while > 0 and
//    is destroyed with the device (as D3D8 does).
// Rows are stored top row first in GL too (see bridge/gl_bridge.h).
#pragma once

#include <GL/glcorearb.h>

#include <cstdint>
#include <vector>

#include "bridge/gl_bridge.h"
#include "device/com_object.h"

namespace d3dx_compat {

class Device8;
class Texture8;

class Surface8 final : public ComObject<IDirect3DSurface8> {
public:
    enum class Role { texture_level, render_target, depth_stencil, image, implicit };
    enum class Storage { gl_texture, gl_renderbuffer, system_memory };

    // Texture level: the container owns it.
    static Surface8 *create_texture_level(Device8 *device, Texture8 *container, const D3DSURFACE_DESC &desc,
                                          GLuint gl_texture, GLint level);
    // Standalone surfaces (refcount 1, device AddRef'd). nullptr when GL fails.
    static Surface8 *create_standalone(Device8 *device, Role role, const D3DSURFACE_DESC &desc, bool lockable);
    // Implicit back buffer / auto depth-stencil (refcount 0).
    static Surface8 *create_implicit(Device8 *device, const D3DSURFACE_DESC &desc, bool lockable);
    // Destroys an implicit surface (device teardown) or a texture level (texture teardown).
    void destroy_owned();

    // IUnknown
    ULONG STDMETHODCALLTYPE AddRef() override;
    ULONG STDMETHODCALLTYPE Release() override;
    // IDirect3DSurface8
    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice8 **ppDevice) override;
    HRESULT STDMETHODCALLTYPE SetPrivateData(REFGUID refguid, CONST void *pData, DWORD SizeOfData,
                                             DWORD Flags) override;
    HRESULT STDMETHODCALLTYPE GetPrivateData(REFGUID refguid, void *pData, DWORD *pSizeOfData) override;
    HRESULT STDMETHODCALLTYPE FreePrivateData(REFGUID refguid) override;
    HRESULT STDMETHODCALLTYPE GetContainer(REFIID riid, void **ppContainer) override;
    HRESULT STDMETHODCALLTYPE GetDesc(D3DSURFACE_DESC *pDesc) override;
    HRESULT STDMETHODCALLTYPE LockRect(D3DLOCKED_RECT *pLockedRect, CONST RECT *pRect, DWORD Flags) override;
    HRESULT STDMETHODCALLTYPE UnlockRect() override;

    // --- internal API ---
    const D3DSURFACE_DESC &desc() const { return desc_; }
    Role role() const { return role_; }
    Storage storage() const { return storage_; }
    GLuint gl_name() const { return gl_name_; }
    GLint gl_level() const { return level_; }
    Texture8 *container() const { return container_; }
    Device8 *device() const { return device_; }
    bool is_render_target() const { return (desc_.Usage & D3DUSAGE_RENDERTARGET) != 0; }
    bool is_depth_stencil() const { return (desc_.Usage & D3DUSAGE_DEPTHSTENCIL) != 0; }
    bool is_locked() const { return locked_; }
    // Unique for the process lifetime (GL names are reused, serials are not).
    uint64_t serial() const { return serial_; }
    UINT pitch() const { return pitch_; }

    // Copies a rectangle between surfaces of one format (CopyRects, RTS).
    // Rectangles are already validated by the caller.
    static void copy_rect(Surface8 &src, const RECT &src_rect, Surface8 &dst, POINT dst_point);
    // Reads/writes pixels in D3D memory layout (top row first) with a given pitch.
    void read_pixels(LONG x, LONG y, LONG w, LONG h, void *dst, UINT dst_pitch);
    void write_pixels(LONG x, LONG y, LONG w, LONG h, const void *src, UINT src_pitch);

    // Internal refs forward to the container for texture levels.
    void add_binding_ref();
    void release_binding_ref();

protected:
    bool implements(REFIID riid) const override { return riid == IID_IDirect3DSurface8; }
    void on_orphaned() override;

private:
    Surface8(Device8 *device, Role role, const D3DSURFACE_DESC &desc);
    ~Surface8() override;
    bool allocate_storage();

    Device8 *device_;
    Role role_;
    Storage storage_ = Storage::system_memory;
    D3DSURFACE_DESC desc_;
    GlPixelFormat format_{};
    UINT pitch_ = 0;
    Texture8 *container_ = nullptr;
    GLuint gl_name_ = 0;
    GLint level_ = 0;
    bool owns_gl_name_ = false;
    bool lockable_ = false;
    bool holds_device_ref_ = false;
    bool tracked_ = false; // in the device's D3DPOOL_DEFAULT list (Reset)
    std::vector<unsigned char> system_memory_;
    PrivateData private_data_;
    uint64_t serial_;

    bool locked_ = false;
    RECT lock_rect_{};
    DWORD lock_flags_ = 0;
    std::vector<unsigned char> lock_buffer_;
};

} // namespace d3dx_compat
