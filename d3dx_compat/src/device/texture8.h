// Implements IDirect3DTexture8.
// D3DPOOL_DEFAULT / MANAGED: one immutable GL texture with every level
// (glTextureStorage2D); SYSTEMMEM: system memory only. Each level is a
// Surface8 owned by the texture whose refcount is the texture's.
#pragma once

#include <GL/glcorearb.h>

#include <vector>

#include "device/com_object.h"

namespace d3dx_compat {

class Device8;
class Surface8;

class Texture8 final : public ComObject<IDirect3DTexture8> {
public:
    // Arguments already validated by Device8::CreateTexture. nullptr if GL fails.
    static Texture8 *create(Device8 *device, UINT width, UINT height, UINT levels, DWORD usage, D3DFORMAT format,
                            D3DPOOL pool);

    // IDirect3DResource8
    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice8 **ppDevice) override;
    HRESULT STDMETHODCALLTYPE SetPrivateData(REFGUID refguid, CONST void *pData, DWORD SizeOfData,
                                             DWORD Flags) override;
    HRESULT STDMETHODCALLTYPE GetPrivateData(REFGUID refguid, void *pData, DWORD *pSizeOfData) override;
    HRESULT STDMETHODCALLTYPE FreePrivateData(REFGUID refguid) override;
    DWORD STDMETHODCALLTYPE SetPriority(DWORD PriorityNew) override;
    DWORD STDMETHODCALLTYPE GetPriority() override;
    void STDMETHODCALLTYPE PreLoad() override;
    D3DRESOURCETYPE STDMETHODCALLTYPE GetType() override;
    // IDirect3DBaseTexture8
    DWORD STDMETHODCALLTYPE SetLOD(DWORD LODNew) override;
    DWORD STDMETHODCALLTYPE GetLOD() override;
    DWORD STDMETHODCALLTYPE GetLevelCount() override;
    // IDirect3DTexture8
    HRESULT STDMETHODCALLTYPE GetLevelDesc(UINT Level, D3DSURFACE_DESC *pDesc) override;
    HRESULT STDMETHODCALLTYPE GetSurfaceLevel(UINT Level, IDirect3DSurface8 **ppSurfaceLevel) override;
    HRESULT STDMETHODCALLTYPE LockRect(UINT Level, D3DLOCKED_RECT *pLockedRect, CONST RECT *pRect,
                                       DWORD Flags) override;
    HRESULT STDMETHODCALLTYPE UnlockRect(UINT Level) override;
    HRESULT STDMETHODCALLTYPE AddDirtyRect(CONST RECT *pDirtyRect) override;

    // --- internal API (fixed-function drawing binds gl_name()) ---
    GLuint gl_name() const { return gl_name_; }
    D3DPOOL pool() const { return pool_; }
    DWORD usage() const { return usage_; }
    D3DFORMAT format() const { return format_; }
    Surface8 *level(UINT i) const { return levels_[i]; }
    Device8 *device() const { return device_; }
    // Regenerates levels 1.. from level 0 (opt-in RTS extension).
    void generate_mips();

    static UINT full_chain_levels(UINT width, UINT height);

protected:
    bool implements(REFIID riid) const override;
    void on_orphaned() override;

private:
    Texture8(Device8 *device, DWORD usage, D3DFORMAT format, D3DPOOL pool);
    ~Texture8() override;

    Device8 *device_;
    bool holds_device_ref_ = true;
    DWORD usage_;
    D3DFORMAT format_;
    D3DPOOL pool_;
    GLuint gl_name_ = 0;
    std::vector<Surface8 *> levels_;
    PrivateData private_data_;
    DWORD priority_ = 0;
    DWORD lod_ = 0;
};

} // namespace d3dx_compat
