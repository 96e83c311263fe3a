#include "device/texture8.h"

#include "bridge/gl_bridge.h"
#include "device/device8.h"
#include "device/diagnostics.h"
#include "device/surface8.h"

namespace d3dx_compat {

UINT Texture8::full_chain_levels(UINT width, UINT height)
{
    UINT levels = 1;
    for (UINT size = width > height ? width : height; size > 1; size >>= 1) ++levels;
    return levels;
}

Texture8::Texture8(Device8 *device, DWORD usage, D3DFORMAT format, D3DPOOL pool)
    : device_(device), usage_(usage), format_(format), pool_(pool)
{
    device_->AddRef();
    if (pool_ == D3DPOOL_DEFAULT)
        device_->track_default_pool(this, "a texture",
                                    [](const void *t) { return static_cast<const Texture8 *>(t)->public_refcount(); });
}

Texture8::~Texture8()
{
    if (pool_ == D3DPOOL_DEFAULT) device_->untrack_default_pool(this);
    for (Surface8 *s : levels_) s->destroy_owned();
    if (gl_name_) {
        device_->make_current();
        device_->renderer().delete_texture(gl_name_);
    }
    if (holds_device_ref_) device_->Release();
}

Texture8 *Texture8::create(Device8 *device, UINT width, UINT height, UINT levels, DWORD usage, D3DFORMAT format,
                           D3DPOOL pool)
{
    GlPixelFormat f;
    if (!gl_pixel_format_from_d3d(format, &f)) return nullptr;
    Texture8 *t = new Texture8(device, usage, format, pool);
    if (pool != D3DPOOL_SYSTEMMEM) {
        t->gl_name_ = device->renderer().create_texture(static_cast<GLsizei>(levels), f.internal_format,
                                                        static_cast<GLsizei>(width), static_cast<GLsizei>(height));
        if (!t->gl_name_) {
            t->Release();
            return nullptr;
        }
    }
    for (UINT i = 0; i < levels; ++i) {
        D3DSURFACE_DESC d = {};
        d.Format = format;
        d.Type = D3DRTYPE_SURFACE;
        d.Usage = usage;
        d.Pool = pool;
        d.MultiSampleType = D3DMULTISAMPLE_NONE;
        d.Width = width > 1 ? width >> i : 1;
        d.Height = height > 1 ? height >> i : 1;
        if (d.Width == 0) d.Width = 1;
        if (d.Height == 0) d.Height = 1;
        t->levels_.push_back(Surface8::create_texture_level(device, t, d, t->gl_name_, static_cast<GLint>(i)));
    }
    return t;
}

bool Texture8::implements(REFIID riid) const
{
    return riid == IID_IDirect3DTexture8 || riid == IID_IDirect3DBaseTexture8 || riid == IID_IDirect3DResource8;
}

void Texture8::on_orphaned()
{
    if (holds_device_ref_) {
        holds_device_ref_ = false;
        device_->Release();
    }
}

HRESULT STDMETHODCALLTYPE Texture8::GetDevice(IDirect3DDevice8 **ppDevice)
{
    if (!ppDevice) return report_invalid_call("IDirect3DTexture8::GetDevice", "NULL ppDevice");
    device_->AddRef();
    *ppDevice = device_;
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Texture8::SetPrivateData(REFGUID refguid, CONST void *pData, DWORD SizeOfData, DWORD Flags)
{
    return private_data_.set(refguid, pData, SizeOfData, Flags, "IDirect3DTexture8::SetPrivateData");
}

HRESULT STDMETHODCALLTYPE Texture8::GetPrivateData(REFGUID refguid, void *pData, DWORD *pSizeOfData)
{
    return private_data_.get(refguid, pData, pSizeOfData);
}

HRESULT STDMETHODCALLTYPE Texture8::FreePrivateData(REFGUID refguid) { return private_data_.free(refguid); }

// D3D8: priorities only steer the resource manager's eviction, and nothing is
// ever evicted here; they apply to MANAGED textures only (others report 0).
DWORD STDMETHODCALLTYPE Texture8::SetPriority(DWORD PriorityNew)
{
    if (pool_ != D3DPOOL_MANAGED) return 0;
    const DWORD old = priority_;
    priority_ = PriorityNew;
    return old;
}

DWORD STDMETHODCALLTYPE Texture8::GetPriority() { return pool_ == D3DPOOL_MANAGED ? priority_ : 0; }

// Everything is resident already.
void STDMETHODCALLTYPE Texture8::PreLoad() {}

D3DRESOURCETYPE STDMETHODCALLTYPE Texture8::GetType() { return D3DRTYPE_TEXTURE; }

// D3D8: SetLOD works on MANAGED textures only and returns the previous LOD;
// it becomes GL_TEXTURE_BASE_LEVEL.
DWORD STDMETHODCALLTYPE Texture8::SetLOD(DWORD LODNew)
{
    if (pool_ != D3DPOOL_MANAGED) return 0;
    const DWORD old = lod_;
    lod_ = LODNew < levels_.size() ? LODNew : static_cast<DWORD>(levels_.size() - 1);
    device_->make_current();
    device_->renderer().set_texture_base_level(gl_name_, static_cast<GLint>(lod_));
    return old;
}

DWORD STDMETHODCALLTYPE Texture8::GetLOD() { return pool_ == D3DPOOL_MANAGED ? lod_ : 0; }

DWORD STDMETHODCALLTYPE Texture8::GetLevelCount() { return static_cast<DWORD>(levels_.size()); }

HRESULT STDMETHODCALLTYPE Texture8::GetLevelDesc(UINT Level, D3DSURFACE_DESC *pDesc)
{
    if (Level >= levels_.size()) return report_invalid_call("IDirect3DTexture8::GetLevelDesc", "Level out of range");
    return levels_[Level]->GetDesc(pDesc);
}

HRESULT STDMETHODCALLTYPE Texture8::GetSurfaceLevel(UINT Level, IDirect3DSurface8 **ppSurfaceLevel)
{
    static const char *const fn = "IDirect3DTexture8::GetSurfaceLevel";
    if (!ppSurfaceLevel) return report_invalid_call(fn, "NULL ppSurfaceLevel");
    if (Level >= levels_.size()) return report_invalid_call(fn, "Level out of range");
    // D3D8: AddRefs the texture (the surface's count is the texture's).
    AddRef();
    *ppSurfaceLevel = levels_[Level];
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Texture8::LockRect(UINT Level, D3DLOCKED_RECT *pLockedRect, CONST RECT *pRect, DWORD Flags)
{
    if (Level >= levels_.size()) return report_invalid_call("IDirect3DTexture8::LockRect", "Level out of range");
    return levels_[Level]->LockRect(pLockedRect, pRect, Flags);
}

HRESULT STDMETHODCALLTYPE Texture8::UnlockRect(UINT Level)
{
    if (Level >= levels_.size()) return report_invalid_call("IDirect3DTexture8::UnlockRect", "Level out of range");
    return levels_[Level]->UnlockRect();
}

// Every UnlockRect uploads at once, so there is never a pending dirty region.
HRESULT STDMETHODCALLTYPE Texture8::AddDirtyRect(CONST RECT *) { return D3D_OK; }

void Texture8::generate_mips()
{
    if (!gl_name_ || levels_.size() < 2) return;
    device_->make_current();
    device_->renderer().generate_mipmaps(gl_name_);
}

} // namespace d3dx_compat
