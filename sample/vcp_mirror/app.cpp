// app.cpp - the vcp_mirror renderer: a DX8 common-framework sample over the
// d3dx_compat shim. Only D3D8/D3DX calls; no GL here.
#include "app.h"

#include <d3dx8math.h>
#include <d3dx8tex.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace vcp {

namespace {

const DWORD kSceneFvf = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1; // vcp::Vertex
const float kRealNear = 0.05f; // the real camera's near plane
const D3DCOLOR kClearColor = D3DCOLOR_XRGB(16, 16, 24);
const D3DCOLOR kMirrorBackColor = D3DCOLOR_XRGB(46, 38, 32); // the mirror's dark back / frame
static_assert(sizeof(Vertex) == 32, "vcp::Vertex must match D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1");

template <class T> void release(T *&p)
{
    if (p) p->Release();
    p = nullptr;
}

D3DCOLORVALUE colour(const Color3 &c, float a = 1) { return D3DCOLORVALUE{c.r, c.g, c.b, a}; }

std::string hex(HRESULT hr)
{
    char b[16];
    std::snprintf(b, sizeof b, "0x%08X", unsigned(hr));
    return b;
}

double ms_since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Box-filters an RGBA8 level into the next (for the managed textures' mip chains).
std::vector<uint8_t> half_level(const std::vector<uint8_t> &src, UINT w, UINT h, UINT *nw, UINT *nh)
{
    *nw = std::max(1u, w / 2);
    *nh = std::max(1u, h / 2);
    std::vector<uint8_t> out(size_t(*nw) * *nh * 4);
    for (UINT y = 0; y < *nh; ++y)
        for (UINT x = 0; x < *nw; ++x)
            for (int c = 0; c < 4; ++c) {
                unsigned sum = 0;
                for (UINT dy = 0; dy < 2; ++dy)
                    for (UINT dx = 0; dx < 2; ++dx) {
                        UINT sx = std::min(w - 1, 2 * x + dx), sy = std::min(h - 1, 2 * y + dy);
                        sum += src[(size_t(sy) * w + sx) * 4 + c];
                    }
                out[(size_t(y) * *nw + x) * 4 + c] = uint8_t((sum + 2) / 4);
            }
    return out;
}

// Reversed-Z: the fitted off-centre projection (step 9) with near and far
// swapped in its z column - what D3DXMatrixPerspectiveOffCenterLH gives for
// (zf, zn) there, while x and y keep the window fitted at the near plane.
// Depth 1 at the near plane, 0 at the far plane.
D3DXMATRIX reversed_z_projection(const D3DXMATRIX &p, float zn, float zf)
{
    D3DXMATRIX r = p;
    r._33 = float(double(zn) / (double(zn) - double(zf)));
    r._43 = float(double(zn) * double(zf) / (double(zf) - double(zn)));
    return r;
}

D3DXMATRIX identity_matrix()
{
    D3DXMATRIX m;
    D3DXMatrixIdentity(&m);
    return m;
}

} // namespace

const char *to_string(Method m) { return m == Method::vcp ? "vcp" : "reference"; }

const char *to_string(DepthFormat f)
{
    switch (f) {
    case DepthFormat::d16: return "d16";
    case DepthFormat::d24s8: return "d24s8";
    case DepthFormat::d32f: return "d32f";
    case DepthFormat::d32f_reversed: return "d32f-reversed";
    }
    return "?";
}

bool parse_depth_format(const std::string &s, DepthFormat *out)
{
    for (DepthFormat f : {DepthFormat::d16, DepthFormat::d24s8, DepthFormat::d32f, DepthFormat::d32f_reversed})
        if (s == to_string(f)) {
            *out = f;
            return true;
        }
    return false;
}

D3DFORMAT d3d_format(DepthFormat f)
{
    switch (f) {
    case DepthFormat::d16: return D3DFMT_D16;
    case DepthFormat::d24s8: return D3DFMT_D24S8;
    case DepthFormat::d32f:
    case DepthFormat::d32f_reversed: return D3DFMT_D32F_LOCKABLE;
    }
    return D3DFMT_D24S8;
}

std::string FrameStats::line() const
{
    char texture[32] = "none";
    if (texture_size)
        std::snprintf(texture, sizeof texture, "%ux%u", texture_size, texture_height ? texture_height : texture_size);
    char b[256];
    std::snprintf(b, sizeof b, "frame %.2f ms, reflection %.2f ms, %u draws, texture %s, mirror %.*f px, %s", frame_ms,
                  reflection_ms, reflection_draw_calls, texture, footprint_px < 10 ? 2 : 0, footprint_px,
                  mirror.c_str());
    std::string out = b;
    if (mirrors > 1) {
        char more[96];
        std::snprintf(more, sizeof more, ", %u reflection passes%s, targets %.2f MiB", reflection_passes,
                      passes_capped ? " (capped)" : "", double(target_bytes) / (1024.0 * 1024.0));
        out += more;
    }
    return out;
}

PolygonPlane world_mirror_plane(const Scene &scene) { return polygon_plane(scene.mirror); }

MirrorSetupInput mirror_setup_input(const Scene &scene, const ViewSettings &view)
{
    MirrorSetupInput in;
    for (const D3DXVECTOR3 &p : scene.mirror) in.mirror.push_back(to_vec3d(p));
    in.eye = to_vec3d(view.eye);
    in.world_up = Vec3d{0, 1, 0};
    in.far_plane = view.far_plane;
    in.far_beyond_near = true; // fitted: as deep as the real view reaches beyond the mirror
    in.rotation = view.rotation;
    in.precision = view.precision;
    in.frustum = view.frustum;
    in.at = to_vec3d(view.at);
    in.view_up = view.up;
    in.fov_y_deg = view.fov_y_deg;
    in.width = view.width;
    in.height = view.height;
    in.real_near = kRealNear;
    in.variation = view.hooks.setup;
    return in;
}

ViewSettings fly_through_pose(const Scene &scene, const ViewSettings &base, int i, int n)
{
    // An arc in front of the mirror, from 35 degrees left to 35 degrees right,
    // rising and falling a little, always looking at the mirror's centre.
    D3DXVECTOR3 centre(0, 0, 0);
    for (const D3DXVECTOR3 &p : scene.mirror) centre += p / float(scene.mirror.size());
    const PolygonPlane plane = world_mirror_plane(scene);
    const D3DXVECTOR3 normal = to_d3dx(plane.normal);
    const D3DXVECTOR3 offset = scene.eye - centre;
    const float distance = std::max(0.5f, D3DXVec3Dot(&offset, &normal));
    const float t = n > 1 ? float(i) / float(n - 1) : 0.5f;
    const float angle = D3DXToRadian(-35.0f + 70.0f * t);
    D3DXVECTOR3 side;
    const D3DXVECTOR3 up(0, 1, 0);
    D3DXVec3Cross(&side, &up, &normal);
    if (D3DXVec3Length(&side) < 1e-3f) side = D3DXVECTOR3(1, 0, 0);
    D3DXVec3Normalize(&side, &side);
    ViewSettings v = base;
    const float r = distance * (0.8f + 0.4f * t);
    v.eye = centre + normal * (r * std::cos(angle)) + side * (r * std::sin(angle));
    v.eye.y = scene.eye.y + 0.4f * std::sin(6.2831853f * t);
    // Stay inside the room: clamp to the scene's bounds less 0.5 m when the
    // scene's own camera is inside them.
    D3DXVECTOR3 lo(1e30f, 1e30f, 1e30f), hi(-1e30f, -1e30f, -1e30f);
    for (const Mesh &m : scene.meshes)
        for (const Vertex &p : m.vertices) {
            D3DXVec3Minimize(&lo, &lo, &p.position);
            D3DXVec3Maximize(&hi, &hi, &p.position);
        }
    const D3DXVECTOR3 margin(0.5f, 0.5f, 0.5f);
    lo += margin;
    hi -= margin;
    const D3DXVECTOR3 &e = scene.eye;
    if (e.x > lo.x && e.y > lo.y && e.z > lo.z && e.x < hi.x && e.y < hi.y && e.z < hi.z) {
        D3DXVec3Maximize(&v.eye, &v.eye, &lo);
        D3DXVec3Minimize(&v.eye, &v.eye, &hi);
    }
    v.at = centre;
    return v;
}

MirrorApp::MirrorApp(Scene scene)
    : scene_(std::move(scene)), device_(m_pd3dDevice), width_(m_d3dsdBackBuffer.Width),
      height_(m_d3dsdBackBuffer.Height)
{
    m_strWindowTitle = _T("vcp_mirror");
    m_dwCreationWidth = 640;
    m_dwCreationHeight = 480;
    m_bUseDepthBuffer = TRUE;
    m_dwMinDepthBits = 24;
    m_dwMinStencilBits = 8; // the reference method's stencil mask: D3DFMT_D24S8
}
MirrorApp::~MirrorApp() { destroy(); }

bool MirrorApp::fail(const std::string &what, HRESULT hr)
{
    error_ = what + " failed (" + hex(hr) + ")";
    return false;
}

std::string MirrorApp::renderer() const
{
    if (!device_) return "";
    return std::string(D3DXCompatGetRendererString(device_)) + " | " + D3DXCompatGetVersionString(device_);
}

bool MirrorApp::create(const std::string &backend, UINT width, UINT height)
{
    destroy();
    error_.clear();
    if (backend == "osmesa") D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_OSMESA);
    else if (backend == "egl") D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_EGL);
    m_dwCreationWidth = width;
    m_dwCreationHeight = height;
    static int module_marker;
    const HRESULT hr = Create(reinterpret_cast<HINSTANCE>(&module_marker));
    if (SUCCEEDED(hr)) return true;
    const std::string why = error_;
    error_ = "CD3DApplication::Create failed (" + hex(hr) + ")" + (why.empty() ? std::string() : ": " + why);
    return false;
}

void MirrorApp::destroy() { D3DXCompatCleanup(); }

// ---- the DX8 common framework ----

HRESULT MirrorApp::OneTimeSceneInit()
{
    // The scene is plain data (scene.h); the mirror gets its own mesh.
    if (scene_.mirror.size() < 3) {
        error_ = "the scene has no mirror polygon";
        return E_FAIL;
    }
    mirror_mesh_ = mirror_mesh(scene_);
    // Several mirrors: Scene::mirror and the meshes named as mirrors (by name,
    // whatever loaded the scene); a named mesh that is no usable mirror stays
    // scene geometry (its status says why).
    mirrors_ = scene_mirrors(scene_);
    mesh_is_mirror_.assign(scene_.meshes.size(), false);
    for (const SceneMirror &m : mirrors_)
        if (m.mesh >= 0 && m.problem.empty()) mesh_is_mirror_[size_t(m.mesh)] = true;
    return S_OK;
}

HRESULT MirrorApp::InitDeviceObjects()
{
    HRESULT hr;
    // Textures: the scene's procedural ones (managed, full mip chain filled
    // by hand) and map_Kd files through D3DX.
    auto find_texture = [this](const std::string &name) -> IDirect3DTexture8 * {
        for (size_t i = 0; i < scene_.textures.size(); ++i)
            if (scene_.textures[i].name == name) return textures_[i];
        return nullptr;
    };
    for (const Texture &t : scene_.textures) {
        IDirect3DTexture8 *tex = nullptr;
        hr = device_->CreateTexture(t.width, t.height, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &tex);
        if (FAILED(hr)) return fail("CreateTexture(" + t.name + ")", hr), hr;
        textures_.push_back(tex);
        std::vector<uint8_t> level = t.rgba;
        UINT w = t.width, h = t.height;
        for (DWORD l = 0; l < tex->GetLevelCount(); ++l) {
            D3DLOCKED_RECT lr;
            hr = tex->LockRect(l, &lr, nullptr, 0);
            if (FAILED(hr)) return fail("IDirect3DTexture8::LockRect(" + t.name + ")", hr), hr;
            for (UINT y = 0; y < h; ++y) {
                DWORD *row = reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + size_t(y) * lr.Pitch);
                for (UINT x = 0; x < w; ++x) {
                    const uint8_t *p = &level[(size_t(y) * w + x) * 4];
                    row[x] = D3DCOLOR_ARGB(p[3], p[0], p[1], p[2]);
                }
            }
            tex->UnlockRect(l);
            UINT nw, nh;
            level = half_level(level, w, h, &nw, &nh);
            w = nw;
            h = nh;
        }
    }
    std::vector<std::pair<std::string, IDirect3DTexture8 *>> files;
    auto file_texture = [&](const std::string &path) -> IDirect3DTexture8 * {
        for (auto &f : files)
            if (f.first == path) return f.second;
        IDirect3DTexture8 *tex = nullptr;
        HRESULT h2 = D3DXCreateTextureFromFileExA(device_, path.c_str(), D3DX_DEFAULT, D3DX_DEFAULT, D3DX_DEFAULT, 0,
                                                  D3DFMT_UNKNOWN, D3DPOOL_MANAGED, D3DX_DEFAULT, D3DX_DEFAULT, 0,
                                                  nullptr, nullptr, &tex);
        if (FAILED(h2)) return nullptr;
        textures_.push_back(tex);
        files.emplace_back(path, tex);
        return tex;
    };

    // Vertex and index buffers, one pair per mesh.
    auto upload = [this](const Mesh &m, GpuMesh *g) -> HRESULT {
        g->mesh = &m;
        g->lo = g->hi = m.vertices.empty() ? D3DXVECTOR3(0, 0, 0) : m.vertices[0].position;
        for (const Vertex &v : m.vertices) { // world-space box, for reflection-pass culling
            D3DXVec3Minimize(&g->lo, &g->lo, &v.position);
            D3DXVec3Maximize(&g->hi, &g->hi, &v.position);
        }
        g->vertex_count = UINT(m.vertices.size());
        g->triangle_count = UINT(m.indices.size() / 3);
        // One plane, one facing? Then from behind it every triangle is culled
        // (D3DCULL_CCW; scene.h: (v1 - v0) x (v2 - v0) points to the front).
        g->planar = g->triangle_count > 0;
        D3DXVECTOR3 n0(0, 0, 0);
        for (UINT t = 0; t < g->triangle_count && g->planar; ++t) {
            const D3DXVECTOR3 &a = m.vertices[m.indices[3 * t]].position, &b = m.vertices[m.indices[3 * t + 1]].position,
                              &c = m.vertices[m.indices[3 * t + 2]].position;
            D3DXVECTOR3 e1 = b - a, e2 = c - a, n;
            D3DXVec3Cross(&n, &e1, &e2);
            if (D3DXVec3Length(&n) < 1e-12f) continue; // degenerate: draws nothing
            D3DXVec3Normalize(&n, &n);
            if (D3DXVec3Length(&n0) == 0) {
                n0 = n;
                g->front = D3DXPLANE(n.x, n.y, n.z, -D3DXVec3Dot(&n, &a));
            }
            g->planar = D3DXVec3Dot(&n, &n0) > 0.99999f;
        }
        const D3DXVECTOR3 diagonal = g->hi - g->lo;
        const float extent = D3DXVec3Length(&diagonal);
        for (const Vertex &v : m.vertices)
            g->planar = g->planar && std::fabs(D3DXPlaneDotCoord(&g->front, &v.position)) <= 1e-5f * (1 + extent);
        g->planar = g->planar && D3DXVec3Length(&n0) > 0;
        if (!g->vertex_count || !g->triangle_count) return S_OK;
        HRESULT h2 = device_->CreateVertexBuffer(UINT(m.vertices.size() * sizeof(Vertex)), D3DUSAGE_WRITEONLY,
                                                 kSceneFvf, D3DPOOL_MANAGED, &g->vb);
        if (FAILED(h2)) return fail("CreateVertexBuffer(" + m.name + ")", h2), h2;
        BYTE *p = nullptr;
        if (FAILED(h2 = g->vb->Lock(0, 0, &p, 0))) return fail("IDirect3DVertexBuffer8::Lock", h2), h2;
        std::memcpy(p, m.vertices.data(), m.vertices.size() * sizeof(Vertex));
        g->vb->Unlock();
        h2 = device_->CreateIndexBuffer(UINT(m.indices.size() * sizeof(uint32_t)), D3DUSAGE_WRITEONLY,
                                        D3DFMT_INDEX32, D3DPOOL_MANAGED, &g->ib);
        if (FAILED(h2)) return fail("CreateIndexBuffer(" + m.name + ")", h2), h2;
        if (FAILED(h2 = g->ib->Lock(0, 0, &p, 0))) return fail("IDirect3DIndexBuffer8::Lock", h2), h2;
        std::memcpy(p, m.indices.data(), m.indices.size() * sizeof(uint32_t));
        g->ib->Unlock();
        return S_OK;
    };
    meshes_.resize(scene_.meshes.size());
    for (size_t i = 0; i < scene_.meshes.size(); ++i) {
        const Mesh &m = scene_.meshes[i];
        if (!m.material.texture.empty()) {
            meshes_[i].texture = find_texture(m.material.texture);
            if (!meshes_[i].texture) meshes_[i].texture = file_texture(m.material.texture);
            if (!meshes_[i].texture) {
                error_ = "cannot load texture '" + m.material.texture + "' (material of '" + m.name + "')";
                return E_FAIL;
            }
        }
        if (FAILED(hr = upload(m, &meshes_[i]))) return hr;
    }
    return upload(mirror_mesh_, &mirror_gpu_);
}

HRESULT MirrorApp::RestoreDeviceObjects()
{
    // Render states every pass starts from. The reflection target (step 1) is
    // created per texture size in EnsureReflectionTarget().
    HRESULT hr;
    const struct {
        D3DRENDERSTATETYPE s;
        DWORD v;
    } states[] = {
        {D3DRS_ZENABLE, D3DZB_TRUE},
        {D3DRS_ZWRITEENABLE, TRUE},
        {D3DRS_ZFUNC, D3DCMP_LESSEQUAL},
        {D3DRS_CULLMODE, D3DCULL_CCW},
        {D3DRS_LIGHTING, TRUE},
        {D3DRS_NORMALIZENORMALS, TRUE},
        {D3DRS_SPECULARENABLE, FALSE},
        {D3DRS_AMBIENT, D3DCOLOR_COLORVALUE(scene_.ambient.r, scene_.ambient.g, scene_.ambient.b, 1.0f)},
        {D3DRS_STENCILENABLE, FALSE},
        {D3DRS_CLIPPLANEENABLE, 0},
        {D3DRS_COLORWRITEENABLE, 0xF},
    };
    for (const auto &s : states)
        if (FAILED(hr = device_->SetRenderState(s.s, s.v))) return fail("SetRenderState", hr), hr;
    const struct {
        D3DTEXTURESTAGESTATETYPE s;
        DWORD v;
    } stage0[] = {
        {D3DTSS_MAGFILTER, D3DTEXF_LINEAR}, {D3DTSS_MINFILTER, D3DTEXF_LINEAR}, {D3DTSS_MIPFILTER, D3DTEXF_LINEAR},
        {D3DTSS_COLORARG1, D3DTA_TEXTURE},  {D3DTSS_COLORARG2, D3DTA_DIFFUSE},  {D3DTSS_ALPHAOP, D3DTOP_SELECTARG1},
        {D3DTSS_ALPHAARG1, D3DTA_DIFFUSE},
    };
    for (const auto &s : stage0)
        if (FAILED(hr = device_->SetTextureStageState(0, s.s, s.v))) return fail("SetTextureStageState", hr), hr;
    if (FAILED(hr = device_->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_DISABLE)))
        return fail("SetTextureStageState", hr), hr;
    return S_OK;
}

HRESULT MirrorApp::InvalidateDeviceObjects()
{
    // D3DPOOL_DEFAULT objects: the reflection targets and their render-to-surfaces.
    ReleaseReflectionTargets();
    return S_OK;
}

HRESULT MirrorApp::DeleteDeviceObjects()
{
    for (GpuMesh &m : meshes_) {
        release(m.vb);
        release(m.ib);
    }
    meshes_.clear();
    release(mirror_gpu_.vb);
    release(mirror_gpu_.ib);
    for (IDirect3DTexture8 *&t : textures_) release(t);
    textures_.clear();
    return S_OK;
}

HRESULT MirrorApp::FinalCleanup() { return S_OK; }

HRESULT MirrorApp::FrameMove(const ViewSettings &view)
{
    // The real camera, in setup coordinates: the VCP method's default
    // precision (camera-relative) puts the origin at the eye, so every world
    // matrix is to_setup_space(world, origin) and the view is built from
    // eye - origin (docs/mirror-setup.md). The reference method uses world
    // coordinates as they are.
    view_ = view;
    const bool relative = view.method == Method::vcp && view.precision == Precision::camera_relative;
    origin_ = relative ? to_vec3d(view.eye) : Vec3d{};
    D3DXMATRIX identity;
    D3DXMatrixIdentity(&identity);
    world_ = to_setup_space(identity, origin_);
    const RealCamera real = real_camera(to_vec3d(view.eye), to_vec3d(view.at), view.up, view.fov_y_deg, width_,
                                        height_, kRealNear, view.far_plane, origin_);
    real_view_ = real.view;
    real_projection_ = real.projection;
    // The mirror on screen: culling, --rt-size auto, the per-frame line.
    std::vector<D3DXVECTOR3> mirror;
    for (const D3DXVECTOR3 &p : scene_.mirror)
        mirror.push_back(to_d3dx(Vec3d{p.x - origin_.x, p.y - origin_.y, p.z - origin_.z}));
    footprint_ = mirror_footprint(mirror, real_view_, real_projection_, width_, height_);
    stats_ = FrameStats{};
    stats_.footprint_px = footprint_.pixel_area;
    for (const GpuMesh &g : meshes_) stats_.scene_meshes += g.vb && g.ib ? 1 : 0;
    return S_OK;
}

HRESULT MirrorApp::FrameMove() { return FrameMove(view_); }

HRESULT MirrorApp::Render()
{
    if (!view_.draw_mirror) return RenderNoMirror();
    return view_.method == Method::vcp ? RenderMirror() : RenderReference();
}

// ---- drawing helpers ----

HRESULT MirrorApp::SetupLights(const D3DXMATRIX *reflect)
{
    // Lights are world-space D3DLIGHT8s, moved into setup space; the
    // reference method also reflects them (a reflected object must be lit
    // as the real one is).
    HRESULT hr;
    for (size_t i = 0; i < scene_.lights.size() && i < 8; ++i) {
        const Light &l = scene_.lights[i];
        D3DLIGHT8 d = {};
        d.Type = l.type == LightType::point ? D3DLIGHT_POINT : D3DLIGHT_DIRECTIONAL;
        d.Diffuse = colour(l.diffuse);
        d.Ambient = colour(l.ambient);
        D3DXVECTOR3 pos = to_d3dx(Vec3d{l.position.x - origin_.x, l.position.y - origin_.y, l.position.z - origin_.z});
        D3DXVECTOR3 dir = l.direction;
        if (reflect) {
            D3DXVec3TransformCoord(&pos, &pos, reflect);
            D3DXVec3TransformNormal(&dir, &dir, reflect);
        }
        d.Position = pos;
        d.Direction = dir;
        d.Range = l.range;
        d.Attenuation0 = l.attenuation0;
        d.Attenuation1 = l.attenuation1;
        d.Attenuation2 = l.attenuation2;
        if (FAILED(hr = device_->SetLight(DWORD(i), &d))) return fail("SetLight", hr), hr;
        if (FAILED(hr = device_->LightEnable(DWORD(i), TRUE))) return fail("LightEnable", hr), hr;
    }
    return S_OK;
}

HRESULT MirrorApp::SetMeshStates(const GpuMesh &g)
{
    HRESULT hr;
    const Material &mat = g.mesh->material;
    D3DMATERIAL8 m = {};
    m.Diffuse = colour(mat.diffuse);
    m.Ambient = colour(mat.ambient);
    m.Emissive = colour(mat.emissive);
    if (FAILED(hr = device_->SetMaterial(&m))) return fail("SetMaterial", hr), hr;
    if (FAILED(hr = device_->SetTexture(0, g.texture))) return fail("SetTexture", hr), hr;
    device_->SetTextureStageState(0, D3DTSS_COLOROP, g.texture ? D3DTOP_MODULATE : D3DTOP_SELECTARG2);
    const DWORD address = mat.texture_wraps ? D3DTADDRESS_WRAP : D3DTADDRESS_CLAMP;
    device_->SetTextureStageState(0, D3DTSS_ADDRESSU, address);
    device_->SetTextureStageState(0, D3DTSS_ADDRESSV, address);
    // Anisotropic minification keeps the grazing floor from aliasing on the
    // screen. Inside the mirror (both methods) reflection_anisotropy: the VCP
    // texture can take over a screen pixel's mip level (the LOD bias), not an
    // anisotropic footprint, so trilinear there by default (docs/sample.md).
    const DWORD anisotropy = in_reflection_ ? view_.reflection_anisotropy : view_.scene_anisotropy;
    const bool aniso = anisotropy > 1;
    device_->SetTextureStageState(0, D3DTSS_MINFILTER, aniso ? D3DTEXF_ANISOTROPIC : D3DTEXF_LINEAR);
    if (aniso) device_->SetTextureStageState(0, D3DTSS_MAXANISOTROPY, anisotropy);
    return S_OK;
}

HRESULT MirrorApp::DrawMesh(const GpuMesh &g)
{
    if (!g.vb || !g.ib) return S_OK;
    HRESULT hr;
    if (FAILED(hr = device_->SetStreamSource(0, g.vb, sizeof(Vertex)))) return fail("SetStreamSource", hr), hr;
    if (FAILED(hr = device_->SetIndices(g.ib, 0))) return fail("SetIndices", hr), hr;
    if (FAILED(hr = device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, g.vertex_count, 0, g.triangle_count)))
        return fail("DrawIndexedPrimitive(" + g.mesh->name + ")", hr), hr;
    return S_OK;
}

HRESULT MirrorApp::DrawScene(const D3DXMATRIX &world, const D3DXMATRIX *reflect, const std::vector<bool> *cull)
{
    HRESULT hr;
    D3DXMATRIX w = world;
    if (reflect) D3DXMatrixMultiply(&w, &world, reflect); // world x reflection
    if (FAILED(hr = device_->SetTransform(D3DTS_WORLD, &w))) return fail("SetTransform(WORLD)", hr), hr;
    if (FAILED(hr = device_->SetVertexShader(kSceneFvf))) return fail("SetVertexShader(FVF)", hr), hr;
    if (FAILED(hr = device_->SetRenderState(D3DRS_LIGHTING, TRUE))) return fail("SetRenderState(LIGHTING)", hr), hr;
    if (FAILED(hr = SetupLights(reflect))) return hr;
    for (size_t i = 0; i < meshes_.size(); ++i) {
        const GpuMesh &g = meshes_[i];
        if (cull && (*cull)[i]) continue;
        if (i < mesh_is_mirror_.size() && mesh_is_mirror_[i]) continue; // drawn as a mirror (DrawMirrorsInPass)
        if (FAILED(hr = SetMeshStates(g))) return hr;
        if (FAILED(hr = DrawMesh(g))) return hr;
    }
    device_->SetTexture(0, nullptr);
    return S_OK;
}

HRESULT MirrorApp::DrawMirror(const D3DXMATRIX &world, int mirror)
{
    HRESULT hr;
    if (FAILED(hr = device_->SetTransform(D3DTS_WORLD, &world))) return fail("SetTransform(WORLD)", hr), hr;
    if (FAILED(hr = device_->SetVertexShader(kSceneFvf))) return fail("SetVertexShader(FVF)", hr), hr;
    return DrawMesh(MirrorGpu(mirror));
}

HRESULT MirrorApp::DrawMirrorBack(const D3DXMATRIX &world, int mirror)
{
    // Seen from behind (or edge-on): the mirror's dark back, unlit, both faces.
    device_->SetRenderState(D3DRS_LIGHTING, FALSE);
    device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    device_->SetRenderState(D3DRS_TEXTUREFACTOR, kMirrorBackColor);
    device_->SetTexture(0, nullptr);
    device_->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    device_->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TFACTOR);
    HRESULT hr = DrawMirror(world, mirror);
    device_->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW);
    device_->SetRenderState(D3DRS_LIGHTING, TRUE);
    return hr;
}

// Step 1: a D3DUSAGE_RENDERTARGET texture and an ID3DXRenderToSurface of its
// size, with the requested depth format and multisampling: a free one of
// the pool (this frame's passes each take their own; a size that repeats
// from the frame before creates nothing), else a new one. It becomes
// reflection_texture_ / reflection_surface_ / render_to_surface_.
HRESULT MirrorApp::EnsureReflectionTarget(UINT width, UINT height, bool mips, DepthFormat depth,
                                          D3DMULTISAMPLE_TYPE samples)
{
    PooledTarget *slot = nullptr;
    for (PooledTarget &t : pool_)
        if (!t.used && t.width == width && t.height == height && t.mips == mips && t.depth == depth &&
            t.samples == samples) {
            slot = &t;
            break;
        }
    if (!slot) {
        PooledTarget t;
        HRESULT hr = device_->CreateTexture(width, height, mips ? 0 : 1, D3DUSAGE_RENDERTARGET, D3DFMT_X8R8G8B8,
                                            D3DPOOL_DEFAULT, &t.texture);
        if (FAILED(hr)) return fail("CreateTexture(D3DUSAGE_RENDERTARGET)", hr), hr;
        if (FAILED(hr = t.texture->GetSurfaceLevel(0, &t.surface))) {
            release(t.texture);
            return fail("GetSurfaceLevel", hr), hr;
        }
        if (FAILED(hr = D3DXCreateRenderToSurface(device_, width, height, D3DFMT_X8R8G8B8, TRUE, d3d_format(depth),
                                                  &t.render_to_surface))) {
            release(t.surface);
            release(t.texture);
            return fail(std::string("D3DXCreateRenderToSurface(depth ") + to_string(depth) + ")", hr), hr;
        }
        if (mips) D3DXCompatRenderToSurfaceAutoGenMips(t.render_to_surface, TRUE); // D3DX8 leaves lower levels stale
        if (samples != D3DMULTISAMPLE_NONE &&
            FAILED(hr = D3DXCompatRenderToSurfaceMultiSample(t.render_to_surface, samples))) {
            release(t.render_to_surface);
            release(t.surface);
            release(t.texture);
            return fail("D3DXCompatRenderToSurfaceMultiSample(" + std::to_string(int(samples)) + " samples)", hr), hr;
        }
        t.width = width;
        t.height = height;
        t.mips = mips;
        t.depth = depth;
        t.samples = samples;
        pool_.push_back(t);
        slot = &pool_.back();
    }
    slot->used = true;
    reflection_texture_ = slot->texture;
    reflection_surface_ = slot->surface;
    render_to_surface_ = slot->render_to_surface;
    reflection_size_ = width;
    reflection_height_ = height;
    reflection_mips_ = mips;
    reflection_depth_ = depth;
    reflection_samples_ = samples;
    return S_OK;
}

void MirrorApp::ReleaseReflectionTargets()
{
    for (PooledTarget &t : pool_) {
        release(t.render_to_surface);
        release(t.surface);
        release(t.texture);
    }
    pool_.clear();
    node_targets_.clear();
    reflection_texture_ = nullptr;
    reflection_surface_ = nullptr;
    render_to_surface_ = nullptr;
    reflection_size_ = 0;
}

// Reflection-pass culling. A mesh is skipped when its world-space box (moved
// into setup space) lies wholly behind the mirror plane - the virtual camera's
// near plane is the mirror plane, so nothing of it could be drawn - or when
// all eight corners are outside one plane of the virtual camera's frustum
// (clip space of view x projection). Both tests keep anything within
// `tolerance` (plane, world units) or 1e-4 w (frustum) of the boundary, so
// that culling never changes a pixel.
std::vector<bool> MirrorApp::CullReflection(const D3DXPLANE &plane, const D3DXMATRIX &view,
                                            const D3DXMATRIX &projection, const D3DXVECTOR3 &eye,
                                            double tolerance) const
{
    D3DXMATRIX m;
    D3DXMatrixMultiply(&m, &view, &projection);
    const double side = view_.hooks.cull_wrong_side ? -1.0 : 1.0; // test-only: keep what is behind instead
    std::vector<bool> cull(meshes_.size(), false);
    for (size_t i = 0; i < meshes_.size(); ++i) {
        const GpuMesh &g = meshes_[i];
        bool in_front = false;
        int outside[6] = {0, 0, 0, 0, 0, 0}; // x < -w, x > w, y < -w, y > w, z < 0, z > w
        for (int c = 0; c < 8; ++c) {
            const double x = double(c & 1 ? g.hi.x : g.lo.x) - origin_.x;
            const double y = double(c & 2 ? g.hi.y : g.lo.y) - origin_.y;
            const double z = double(c & 4 ? g.hi.z : g.lo.z) - origin_.z;
            const double distance = side * (plane.a * x + plane.b * y + plane.c * z + plane.d);
            if (distance > -tolerance) in_front = true;
            count_outside_clip_planes(m, x, y, z, outside);
        }
        cull[i] = !in_front;
        for (int k = 0; k < 6; ++k) cull[i] = cull[i] || outside[k] == 8;
        if (g.planar) { // the virtual camera behind a one-sided planar mesh: every triangle back-facing
            const D3DXPLANE &f = g.front;
            const double ex = double(eye.x) + origin_.x, ey = double(eye.y) + origin_.y, ez = double(eye.z) + origin_.z;
            cull[i] = cull[i] || f.a * ex + f.b * ey + f.c * ez + f.d < -tolerance;
        }
    }
    return cull;
}

// The frame without a mirror: the scene alone, no reflection pass, no mirror
// polygon (the baseline the mirror's cost is measured against).
HRESULT MirrorApp::RenderNoMirror()
{
    HRESULT hr;
    const auto t_frame = std::chrono::steady_clock::now();
    stats_.mirror = "no mirror (scene only)";
    if (FAILED(hr = device_->BeginScene())) return fail("BeginScene", hr), hr;
    device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, kClearColor, 1.0f, 0);
    device_->SetTransform(D3DTS_VIEW, &real_view_);
    device_->SetTransform(D3DTS_PROJECTION, &real_projection_);
    hr = DrawScene(world_, nullptr);
    device_->EndScene();
    if (FAILED(hr)) return hr;
    device_->Present(nullptr, nullptr, nullptr, nullptr);
    stats_.frame_ms = ms_since(t_frame);
    return S_OK;
}

// ---- the VCP mirror: the article's steps 1-11, in order ----
HRESULT MirrorApp::RenderMirror(IDirect3DTexture8 *given)
{
    HRESULT hr;
    const auto t_frame = std::chrono::steady_clock::now();
    const bool screen = view_.frustum == Frustum::screen;
    if (screen && view_.rt_size != 0) {
        error_ = "RenderMirror(): a fixed texture size (rt_size " + std::to_string(view_.rt_size) +
                 ") needs the fitted frustum; the screen frustum's texture is the mirror's screen rectangle";
        return D3DERR_INVALIDCALL;
    }

    // Steps 2-10, with their guards (minimum size, planarity, orthonormal
    // view, float range): compute_mirror_camera, the same code the tests and
    // the fuzz target run. Fitted: step 2 reflection, 3 VCP, 4 distance
    // (behind the mirror or in its plane: steps 5-11 skipped, the mirror's
    // dark back drawn), 5 rotation, 6 rotated VCP, 7 camera-space mirror, 8
    // min/max, 9 off-centre projection (near = step 4's distance, far = near +
    // the real view's far), 10 LookAt from the VCP with world up. Screen:
    // steps 2-4, then the reflected real camera cropped to the mirror's pixels.
    // Several mirrors: the same call once per visible mirror per level, on
    // the mirror as the levels above reflect it (build_reflection_tree).
    const int depth = given ? 1 : std::max(0, std::min(kMaxMirrorDepth, view_.mirror_depth));
    tree_ = build_reflection_tree(mirrors_, mirror_setup_input(scene_, view_), real_view_, real_projection_, depth);
    camera_ = tree_.direct[0];
    auto status_of = [&](size_t m) -> std::string {
        const MirrorCamera &camera = tree_.direct[m];
        const bool reflect = tree_.child(-1, int(m)) >= 0;
        if (!mirrors_[m].problem.empty()) return "skipped: degenerate mirror polygon (" + mirrors_[m].problem + ")";
        std::string s;
        switch (camera.status) {
        case MirrorStatus::ok: s = reflect || depth == 0 ? "ok" : "skipped: mirror off screen"; break;
        case MirrorStatus::off_screen: s = "skipped: mirror off screen"; break;
        case MirrorStatus::camera_behind: s = "skipped: camera behind the mirror"; break;
        case MirrorStatus::camera_in_plane: s = "skipped: camera in the mirror plane"; break;
        case MirrorStatus::degenerate_polygon:
        case MirrorStatus::non_planar_polygon: s = "skipped: degenerate mirror polygon"; break;
        default: s = "skipped: no finite virtual camera"; break;
        }
        if (reflect) {
            const MirrorFootprint &f = tree_.direct_footprint[m];
            if (f.pixel_area < 1) s = "ok (mirror smaller than a pixel)";
            else if (f.visibility == Visibility::partial) s = "ok (mirror partly off screen)";
        } else if (depth == 0 && camera.status == MirrorStatus::ok) {
            s = "ok (material: mirror depth 0)";
        }
        return s;
    };

    // Step 1: the render targets (pool_), one per node, sizes from
    // ReflectionSize; step 11 for every node, the deepest first (a pass
    // samples its children's targets). With `given`, the first mirror's
    // texture is the caller's (the test seam), its pass skipped.
    node_targets_.assign(tree_.nodes.size(), NodeTarget{});
    for (PooledTarget &t : pool_) t.used = false;
    for (size_t i = tree_.nodes.size(); i-- > 0;) {
        if (given && tree_.nodes[i].mirror == 0 && tree_.nodes[i].level == 1) {
            D3DSURFACE_DESC desc;
            if (FAILED(hr = given->GetLevelDesc(0, &desc))) return fail("GetLevelDesc(given texture)", hr), hr;
            node_targets_[i] = NodeTarget{given, desc.Width, desc.Height};
            continue;
        }
        if (FAILED(hr = RenderReflectionPass(int(i)))) return hr;
    }
    for (size_t i = 0; i < pool_.size();) { // targets unused for a while go back
        PooledTarget &t = pool_[i];
        t.idle_frames = t.used ? 0 : t.idle_frames + 1;
        if (t.idle_frames > 8) {
            release(t.render_to_surface);
            release(t.surface);
            release(t.texture);
            pool_.erase(pool_.begin() + long(i));
            continue;
        }
        if (t.used) stats_.target_bytes += size_t(t.width) * t.height * (4 + (t.depth == DepthFormat::d16 ? 2 : 4));
        ++i;
    }
    stats_.mirrors = UINT(mirrors_.size());
    stats_.reflection_passes = UINT(tree_.nodes.size()) - (given ? 1 : 0);
    stats_.passes_capped = tree_.capped;
    if (mirrors_.size() == 1) {
        stats_.mirror = status_of(0);
    } else {
        for (size_t m = 0; m < mirrors_.size(); ++m)
            stats_.mirror += (m ? "; " : "") + mirrors_[m].name + ": " + status_of(m);
    }
    for (size_t i = 0; i < tree_.nodes.size() && tree_.nodes[i].level == 1; ++i)
        if (!stats_.texture_size) {
            stats_.texture_size = node_targets_[i].width;
            stats_.texture_height = node_targets_[i].height;
        }

    if (FAILED(hr = device_->BeginScene())) return fail("BeginScene", hr), hr;
    device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, kClearColor, 1.0f, 0);
    device_->SetTransform(D3DTS_VIEW, &real_view_);
    device_->SetTransform(D3DTS_PROJECTION, &real_projection_);
    if (FAILED(hr = DrawScene(world_, nullptr))) return device_->EndScene(), hr;
    hr = DrawMirrorsInPass(-1, world_, real_view_, D3DCULL_CCW);
    device_->EndScene();
    if (FAILED(hr)) return hr;
    device_->Present(nullptr, nullptr, nullptr, nullptr);
    stats_.frame_ms = ms_since(t_frame);
    return S_OK;
}

// Step 1's size for a node. Screen: the mirror's screen rectangle (cropped to
// the parent's), one texel per pixel. Fitted: the requested size or, for
// --rt-size auto, auto_oversample texels per screen pixel along each of its
// axes (the virtual camera's x and y in the mirror plane, step 10's up).
bool MirrorApp::ReflectionSize(const ReflectionNode &node, UINT *size, UINT *size_h, double *texels_per_pixel) const
{
    const MirrorCamera &camera = node.camera;
    *texels_per_pixel = 1;
    if (view_.frustum == Frustum::screen) {
        *size = camera.rect.width();
        *size_h = camera.rect.height();
        return *size && *size_h;
    }
    const D3DXVECTOR3 normal(camera.plane.a, camera.plane.b, camera.plane.c);
    const D3DXVECTOR3 eye = to_d3dx(Vec3d{view_.eye.x - origin_.x, view_.eye.y - origin_.y, view_.eye.z - origin_.z});
    const UINT oversample = std::max(1u, view_.auto_oversample);
    const TextureFit fit = fit_texture_to_footprint(
        camera.mirror, normal,
        choose_view_up(eye, eye - normal, D3DXVECTOR3(0, 1, 0), mirror_up_vector(camera.mirror, normal)).up,
        real_view_, real_projection_, width_, height_, oversample, 4096);
    *size = *size_h = view_.rt_size;
    if (!view_.rt_size && fit.valid) *size = fit.width, *size_h = fit.height;
    else if (!view_.rt_size) { // no grid point visible (a sliver on screen): the bounding box's larger side
        const MirrorFootprint &f = node.footprint;
        const float side = std::max(1.0f, std::max(f.max_x - f.min_x, f.max_y - f.min_y));
        *size = *size_h = std::min(4096u, UINT(std::ceil(oversample * side)));
    }
    *texels_per_pixel = fit.valid ? std::sqrt(*size / fit.pixels_x * (*size_h / fit.pixels_y)) : oversample;
    return true;
}

// Reflection-pass culling for a node: CullReflection with the node's camera,
// moved back through the node's world W (level 1: W = identity, as is).
std::vector<bool> MirrorApp::CullForNode(const ReflectionNode &node, const D3DXMATRIX &projection) const
{
    const MirrorCamera &c = node.camera;
    const double tolerance = 1e-4 * (c.polygon.size + std::fabs(double(c.distance.distance)));
    if (node.level == 1) return CullReflection(c.plane, c.draw_view, projection, c.vcp, tolerance);
    const D3DXMATRIX w = mat4d_to_setup(node.world, origin_); // setup -> the pass's setup space
    D3DXMATRIX view, inverse;
    D3DXMatrixMultiply(&view, &w, &c.draw_view);
    const D3DXPLANE &p = c.plane; // plane(p w) as a plane of p
    const D3DXPLANE plane(w._11 * p.a + w._12 * p.b + w._13 * p.c, w._21 * p.a + w._22 * p.b + w._23 * p.c,
                          w._31 * p.a + w._32 * p.b + w._33 * p.c, w._41 * p.a + w._42 * p.b + w._43 * p.c + p.d);
    D3DXVECTOR3 eye = c.vcp;
    if (D3DXMatrixInverse(&inverse, nullptr, &w)) D3DXVec3TransformCoord(&eye, &c.vcp, &inverse);
    return CullReflection(plane, view, projection, eye, tolerance);
}

// Step 11's first half for one node: the scene through its virtual camera
// into its target (the mirrors it shows textured with its children's).
HRESULT MirrorApp::RenderReflectionPass(int index)
{
    HRESULT hr;
    const ReflectionNode &node = tree_.nodes[size_t(index)];
    const MirrorCamera &camera = node.camera;
    UINT size = 1, size_h = 1;
    double texels_per_pixel = 1;
    if (!ReflectionSize(node, &size, &size_h, &texels_per_pixel)) return S_OK; // nothing to draw (the mirror shows the clear colour)
    if (FAILED(hr = EnsureReflectionTarget(size, size_h, view_.reflection_mips, view_.reflection_depth,
                                           view_.reflection_multisample)))
        return hr;
    node_targets_[size_t(index)] = NodeTarget{reflection_texture_, size, size_h};
    const auto t_reflection = std::chrono::steady_clock::now();
    const UINT draws_before = D3DXCompatGetDrawCallCount(device_);
    // Reversed-Z: the same frustum, near and far swapped; depth cleared
    // to 0 (far) and the nearer fragment wins with GREATEREQUAL.
    const bool reversed = view_.reflection_depth == DepthFormat::d32f_reversed;
    D3DXMATRIX projection = camera.draw_projection;
    if (reversed) projection = reversed_z_projection(projection, camera.near_plane, camera.far_plane);
    // Culling: only the meshes the virtual camera can see through the mirror.
    std::vector<bool> cull;
    if (view_.reflection_culling) cull = CullForNode(node, projection);
    D3DVIEWPORT8 vp = {0, 0, size, size_h, 0.0f, 1.0f};
    if (FAILED(hr = render_to_surface_->BeginScene(reflection_surface_, &vp)))
        return fail("ID3DXRenderToSurface::BeginScene", hr), hr;
    device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kClearColor, reversed ? 0.0f : 1.0f, 0);
    if (reversed)
        device_->SetRenderState(D3DRS_ZFUNC, view_.hooks.reversed_z_lessequal ? D3DCMP_LESSEQUAL : D3DCMP_GREATEREQUAL);
    device_->SetTransform(D3DTS_VIEW, &camera.draw_view);
    device_->SetTransform(D3DTS_PROJECTION, &projection);
    // Screen frustum: the view mirrors (det -1), so front faces wind the
    // other way; its near plane is not the mirror's, so a user clip plane
    // (setup space, the space after D3DTS_WORLD) keeps what lies in front
    // of the mirror. The fitted frustum's near plane is the mirror plane.
    // Deeper levels: the world W reflects too (det (-1)^(level-1)).
    const bool odd_world = node.level > 1 && mat4d_det3(node.world) < 0;
    const DWORD cull_mode = camera.mirrored != odd_world ? D3DCULL_CW : D3DCULL_CCW;
    if (cull_mode != D3DCULL_CCW) device_->SetRenderState(D3DRS_CULLMODE, cull_mode);
    if (camera.clip_at_plane) {
        const float keep_front[4] = {camera.plane.a, camera.plane.b, camera.plane.c, camera.plane.d};
        device_->SetClipPlane(0, keep_front);
        device_->SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0);
    }
    // A texel covers 1/texels_per_pixel of a screen pixel: the LOD bias
    // makes the scene textures take the mip level the real view would
    // (screen: 1, no bias).
    const float lod_bias = view_.reflection_lod_match && texels_per_pixel > 0
                               ? float(std::min(16.0, std::max(-16.0, std::log2(texels_per_pixel))))
                               : 0.0f; // clamped: a degenerate density never gives inf
    DWORD bias_bits, zero_bits = 0;
    std::memcpy(&bias_bits, &lod_bias, sizeof bias_bits);
    device_->SetTextureStageState(0, D3DTSS_MIPMAPLODBIAS, bias_bits);
    in_reflection_ = true;
    const D3DXMATRIX w = mat4d_to_setup(node.world, origin_);
    hr = DrawScene(world_, node.level > 1 ? &w : nullptr, cull.empty() ? nullptr : &cull);
    if (SUCCEEDED(hr) && mirrors_.size() > 1) {
        // The other mirrors as this pass sees them; a child's texture maps
        // through this pass's camera space (fitted: back to the child's world
        // through this mirror's reflection).
        D3DXMATRIX pass_world = world_, texture_view;
        if (node.level > 1) D3DXMatrixMultiply(&pass_world, &world_, &w);
        D3DXMatrixMultiply(&texture_view, &camera.reflection, &camera.draw_view);
        hr = DrawMirrorsInPass(index, pass_world, texture_view, cull_mode);
    }
    in_reflection_ = false;
    device_->SetRenderState(D3DRS_CLIPPLANEENABLE, 0);
    device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW);
    if (reversed) device_->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
    device_->SetTextureStageState(0, D3DTSS_MIPMAPLODBIAS, zero_bits);
    const HRESULT end = render_to_surface_->EndScene();
    if (FAILED(hr)) return hr;
    if (FAILED(end)) return fail("ID3DXRenderToSurface::EndScene", end), end;
    stats_.reflection_ms += ms_since(t_reflection);
    stats_.reflection_draw_calls += D3DXCompatGetDrawCallCount(device_) - draws_before;
    return S_OK;
}

// The mirrors a pass shows (node -1: the real view), each as: textured with
// its child node's target; its material at the last level (or mirror depth
// 0, or past the pass cap); else its dark back (seen from behind, edge-on,
// off the pass's pixels - the single mirror's "skipped" cases).
HRESULT MirrorApp::DrawMirrorsInPass(int node, const D3DXMATRIX &world, const D3DXMATRIX &texture_view,
                                     DWORD cull_mode)
{
    HRESULT hr = S_OK;
    const int level = node < 0 ? 0 : tree_.nodes[size_t(node)].level;
    for (size_t m = 0; m < mirrors_.size() && SUCCEEDED(hr); ++m) {
        if ((node >= 0 && int(m) == tree_.nodes[size_t(node)].mirror) || !mirrors_[m].problem.empty()) continue;
        const int c = tree_.child(node, int(m));
        if (c >= 0 && node_targets_[size_t(c)].texture) {
            const NodeTarget &t = node_targets_[size_t(c)];
            hr = DrawMirrorTextured(int(m), world, tree_.nodes[size_t(c)].camera, t.width, t.height, t.texture,
                                    texture_view);
        } else if (c >= 0) {
            hr = DrawMirrorBack(world, int(m)); // no pixel to draw into: never reached for a visible mirror
        } else if (level >= tree_.depth || tree_.capped) {
            hr = DrawMirrorMaterial(int(m), world);
        } else {
            hr = DrawMirrorBack(world, int(m)); // behind / in the plane: its back; degenerate / off screen: a plain frame colour
        }
        device_->SetRenderState(D3DRS_CULLMODE, cull_mode);
    }
    return hr;
}

HRESULT MirrorApp::DrawMirrorTextured(int mirror, const D3DXMATRIX &world, const MirrorCamera &camera, UINT size,
                                      UINT size_h, IDirect3DTexture8 *texture, const D3DXMATRIX &texture_view)
{
    // The mirror, textured through the virtual camera: camera-space
    // position x D3DTS_TEXTURE0, divided by w (D3D8 projective texturing).
    const bool bias = !view_.hooks.no_texel_bias; // the device emulates D3D8 pixel centres (docs/fixed-function.md)
    const D3DXMATRIX tex = camera_space_texture_transform(camera, texture_view, bias ? size : 0, bias ? size_h : 0);
    device_->SetRenderState(D3DRS_LIGHTING, FALSE);
    device_->SetTexture(0, texture);
    device_->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    device_->SetTextureStageState(0, D3DTSS_ADDRESSU, D3DTADDRESS_CLAMP);
    device_->SetTextureStageState(0, D3DTSS_ADDRESSV, D3DTADDRESS_CLAMP);
    device_->SetTextureStageState(0, D3DTSS_MIPFILTER, view_.reflection_mips ? D3DTEXF_LINEAR : D3DTEXF_NONE);
    const DWORD filter = view_.reflection_bilinear ? D3DTEXF_LINEAR : D3DTEXF_POINT;
    const bool aniso = view_.reflection_mips && view_.scene_anisotropy > 1;
    device_->SetTextureStageState(0, D3DTSS_MINFILTER, aniso ? DWORD(D3DTEXF_ANISOTROPIC) : filter);
    if (aniso) device_->SetTextureStageState(0, D3DTSS_MAXANISOTROPY, view_.scene_anisotropy);
    device_->SetTextureStageState(0, D3DTSS_MAGFILTER, filter);
    device_->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, D3DTSS_TCI_CAMERASPACEPOSITION);
    device_->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT4 | D3DTTFF_PROJECTED);
    device_->SetTransform(D3DTS_TEXTURE0, &tex);
    const HRESULT hr = DrawMirror(world, mirror);
    device_->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE);
    device_->SetTextureStageState(0, D3DTSS_TEXCOORDINDEX, 0);
    device_->SetTextureStageState(0, D3DTSS_MIPFILTER, D3DTEXF_LINEAR);
    device_->SetTextureStageState(0, D3DTSS_MINFILTER, D3DTEXF_LINEAR);
    device_->SetTextureStageState(0, D3DTSS_MAGFILTER, D3DTEXF_LINEAR);
    device_->SetTexture(0, nullptr);
    device_->SetRenderState(D3DRS_LIGHTING, TRUE);
    return hr;
}

// A mirror that does not reflect (mirror depth 0, the last level): its own
// material, lit like any mesh (the lights of the pass it is drawn in).
HRESULT MirrorApp::DrawMirrorMaterial(int mirror, const D3DXMATRIX &world)
{
    HRESULT hr;
    device_->SetRenderState(D3DRS_LIGHTING, TRUE);
    if (FAILED(hr = SetMeshStates(MirrorGpu(mirror)))) return hr;
    hr = DrawMirror(world, mirror);
    device_->SetTexture(0, nullptr);
    return hr;
}

const MirrorApp::GpuMesh &MirrorApp::MirrorGpu(int mirror) const
{
    const int mesh = mirror > 0 && size_t(mirror) < mirrors_.size() ? mirrors_[size_t(mirror)].mesh : -1;
    return mesh >= 0 && size_t(mesh) < meshes_.size() ? meshes_[size_t(mesh)] : mirror_gpu_;
}

// ---- the reference: the classic reflected-world mirror, at screen resolution ----
HRESULT MirrorApp::RenderReference()
{
    HRESULT hr;
    const auto t_frame = std::chrono::steady_clock::now();
    const int depth = std::max(0, std::min(kMaxMirrorDepth, view_.mirror_depth));
    // The same tree as the VCP method's default (the screen frustum: the
    // reflected camera cropped to each mirror's pixels), in world coordinates:
    // which mirrors each level shows, and the meshes its cameras can see.
    ViewSettings v = view_;
    v.frustum = Frustum::screen;
    v.precision = Precision::float64; // origin 0: the reference's world coordinates
    v.rt_size = 0;
    v.hooks = TestHooks{};
    tree_ = build_reflection_tree(mirrors_, mirror_setup_input(scene_, v), real_view_, real_projection_, depth);
    node_targets_.clear();
    auto status_of = [&](size_t m) -> std::string {
        if (!mirrors_[m].problem.empty()) return "skipped: degenerate mirror polygon (" + mirrors_[m].problem + ")";
        const PolygonPlane p = polygon_plane(mirrors_[m].polygon); // double, world space
        const Vec3d n = p.normal;
        const double side = n.x * view_.eye.x + n.y * view_.eye.y + n.z * view_.eye.z + p.d;
        const bool front = p.valid && p.planar && side > kInPlaneEpsilon * p.size;
        const bool reflect = front && tree_.direct_footprint[m].visibility != Visibility::off_screen;
        return !p.valid || !p.planar ? "skipped: degenerate mirror polygon"
               : side < -kInPlaneEpsilon * p.size ? "skipped: camera behind the mirror"
               : !front                           ? "skipped: camera in the mirror plane"
               : !reflect                         ? "skipped: mirror off screen"
               : depth == 0                       ? "ok (reference, material: mirror depth 0)"
                                                  : "ok (reference)";
    };
    stats_.mirrors = UINT(mirrors_.size());
    stats_.reflection_passes = UINT(tree_.nodes.size());
    stats_.passes_capped = tree_.capped;
    if (mirrors_.size() == 1) {
        stats_.mirror = status_of(0);
    } else {
        for (size_t m = 0; m < mirrors_.size(); ++m)
            stats_.mirror += (m ? "; " : "") + mirrors_[m].name + ": " + status_of(m);
    }
    D3DXMATRIX identity;
    D3DXMatrixIdentity(&identity);

    if (FAILED(hr = device_->BeginScene())) return fail("BeginScene", hr), hr;
    device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, kClearColor, 1.0f, 0);
    device_->SetTransform(D3DTS_VIEW, &real_view_);
    device_->SetTransform(D3DTS_PROJECTION, &real_projection_);
    if (!tree_.nodes.empty()) {
        const auto t_reflection = std::chrono::steady_clock::now();
        const UINT draws_before = D3DXCompatGetDrawCallCount(device_);
        device_->SetRenderState(D3DRS_STENCILENABLE, TRUE);
        device_->SetRenderState(D3DRS_STENCILMASK, 0xFFFFFFFF);
        device_->SetRenderState(D3DRS_STENCILWRITEMASK, 0xFFFFFFFF);
        device_->SetRenderState(D3DRS_STENCILFAIL, D3DSTENCILOP_KEEP);
        device_->SetRenderState(D3DRS_STENCILZFAIL, D3DSTENCILOP_KEEP);
        hr = RenderReferenceLevel(-1, 0);
        device_->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW);
        device_->SetRenderState(D3DRS_CLIPPLANEENABLE, 0);
        device_->SetRenderState(D3DRS_STENCILENABLE, FALSE);
        device_->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
        device_->SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE);
        device_->SetRenderState(D3DRS_COLORWRITEENABLE, 0xF);
        device_->SetRenderState(D3DRS_LIGHTING, TRUE);
        if (FAILED(hr)) return device_->EndScene(), hr;
        stats_.reflection_ms = ms_since(t_reflection);
        stats_.reflection_draw_calls = D3DXCompatGetDrawCallCount(device_) - draws_before;
    }
    // The real scene, and the mirrors that do not reflect.
    if (FAILED(hr = DrawScene(identity, nullptr))) return device_->EndScene(), hr;
    for (size_t m = 0; m < mirrors_.size() && SUCCEEDED(hr); ++m) {
        if (!mirrors_[m].problem.empty() || tree_.child(-1, int(m)) >= 0) continue;
        hr = depth == 0 || tree_.capped ? DrawMirrorMaterial(int(m), identity) : DrawMirrorBack(identity, int(m));
    }
    device_->EndScene();
    if (FAILED(hr)) return hr;
    device_->Present(nullptr, nullptr, nullptr, nullptr);
    stats_.frame_ms = ms_since(t_frame);
    return S_OK;
}

// The stencil reference's levels below `node` (-1: the real view), whose
// pixels hold stencil value `stencil`; post-order, as the single mirror:
// for each mirror this level shows (far to near): 1. its polygon (as this
// level draws it) into the stencil, stencil + 1, no colour, no depth; 2. the
// levels below it; 3. its content - the scene with world W x reflection of
// its virtual mirror (composed down the levels), culling swapped with each
// reflection, clipped at its plane, only where the stencil is stencil + 1;
// 4. its polygon's depth written over its pixels and the stencil set back,
// so that this level's scene, drawn next by the caller, hides behind it.
HRESULT MirrorApp::RenderReferenceLevel(int node, DWORD stencil)
{
    HRESULT hr;
    std::vector<int> children;
    for (size_t i = 0; i < tree_.nodes.size(); ++i)
        if (tree_.nodes[i].parent == node) children.push_back(int(i));
    // Far to near (overlapping mirrors of one level: the nearer paints last).
    auto distance = [&](int c) {
        double d = 0;
        for (const Vec3d &p : tree_.nodes[size_t(c)].virtual_mirror)
            d += std::hypot(p.x - view_.eye.x, p.y - view_.eye.y, p.z - view_.eye.z);
        return d / double(tree_.nodes[size_t(c)].virtual_mirror.size());
    };
    std::stable_sort(children.begin(), children.end(), [&](int a, int b) { return distance(a) > distance(b); });
    const Mat4d level_world = node < 0 ? mat4d_identity() : tree_.nodes[size_t(node)].content;
    const D3DXMATRIX world = mat4d_to_setup(level_world, Vec3d{});
    const DWORD level_cull = mat4d_det3(level_world) < 0 ? D3DCULL_CW : D3DCULL_CCW;
    auto set_level_clip = [&](int n) {
        if (n < 0) {
            device_->SetRenderState(D3DRS_CLIPPLANEENABLE, 0);
            return;
        }
        const PolygonPlane p = polygon_plane(tree_.nodes[size_t(n)].virtual_mirror);
        const float keep_behind[4] = {-float(p.normal.x), -float(p.normal.y), -float(p.normal.z), -float(p.d)};
        device_->SetClipPlane(0, keep_behind);
        device_->SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0);
    };
    for (int c : children) {
        const ReflectionNode &child = tree_.nodes[size_t(c)];
        // 1. The mirror polygon into the stencil buffer (no colour, no depth).
        set_level_clip(node);
        device_->SetRenderState(D3DRS_CULLMODE, level_cull);
        device_->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
        device_->SetRenderState(D3DRS_STENCILREF, stencil);
        device_->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_INCR);
        device_->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE);
        device_->SetRenderState(D3DRS_COLORWRITEENABLE, 0);
        device_->SetRenderState(D3DRS_LIGHTING, FALSE);
        if (FAILED(hr = DrawMirror(world, child.mirror))) return hr;
        // 2. What it shows of the mirrors it shows.
        if (FAILED(hr = RenderReferenceLevel(c, stencil + 1))) return hr;
        // 3. The scene reflected (world x D3DXMatrixReflect of each level:
        //    det -1 per reflection, so the culling swaps), clipped at the
        //    mirror plane so that nothing behind the mirror shows, only where
        //    the stencil is this mirror's.
        device_->SetRenderState(D3DRS_COLORWRITEENABLE, 0xF);
        device_->SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE);
        device_->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
        device_->SetRenderState(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
        device_->SetRenderState(D3DRS_STENCILREF, stencil + 1);
        device_->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
        set_level_clip(c);
        const DWORD content_cull = mat4d_det3(child.content) < 0 ? D3DCULL_CW : D3DCULL_CCW;
        device_->SetRenderState(D3DRS_CULLMODE, content_cull);
        // The same reflection-pass culling as the VCP method's default: the
        // meshes the node's screen camera can see in front of its mirror; a
        // reflected mesh shows exactly where its original does through it.
        std::vector<bool> cull;
        if (view_.reflection_culling) cull = CullForNode(child, child.camera.draw_projection);
        D3DXMATRIX content = mat4d_to_setup(child.content, Vec3d{});
        if (child.level == 1) { // as the single mirror always did: D3DXMatrixReflect of the float plane
            const PolygonPlane p = polygon_plane(child.virtual_mirror);
            const D3DXPLANE plane(float(p.normal.x), float(p.normal.y), float(p.normal.z), float(p.d));
            D3DXMatrixReflect(&content, &plane);
        }
        in_reflection_ = true;
        hr = DrawScene(identity_matrix(), &content, cull.empty() ? nullptr : &cull);
        // The other mirrors at this level that do not reflect further.
        for (size_t m = 0; m < mirrors_.size() && SUCCEEDED(hr) && mirrors_.size() > 1; ++m) {
            if (int(m) == child.mirror || !mirrors_[m].problem.empty() || tree_.child(c, int(m)) >= 0) continue;
            hr = child.level >= tree_.depth || tree_.capped ? DrawMirrorMaterial(int(m), content)
                                                            : DrawMirrorBack(content, int(m));
            device_->SetRenderState(D3DRS_CULLMODE, content_cull);
        }
        in_reflection_ = false;
        if (FAILED(hr)) return hr;
        // 4. The mirror's depth over its pixels, the stencil back to this level's.
        set_level_clip(node);
        device_->SetRenderState(D3DRS_CULLMODE, level_cull);
        device_->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_DECR);
        device_->SetRenderState(D3DRS_ZFUNC, D3DCMP_ALWAYS);
        device_->SetRenderState(D3DRS_COLORWRITEENABLE, 0);
        device_->SetRenderState(D3DRS_LIGHTING, FALSE);
        hr = DrawMirror(world, child.mirror);
        device_->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
        device_->SetRenderState(D3DRS_COLORWRITEENABLE, 0xF);
        device_->SetRenderState(D3DRS_LIGHTING, TRUE);
        // The caller's content comes next, where the stencil is `stencil`.
        device_->SetRenderState(D3DRS_STENCILREF, stencil);
        device_->SetRenderState(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
        set_level_clip(node);
        if (FAILED(hr)) return hr;
    }
    return S_OK;
}

// ---- frames, masks, read-back ----

bool MirrorApp::render_view(const ViewSettings &view, FrameStats *stats)
{
    if (!device_) {
        error_ = "render_view(): no device";
        return false;
    }
    if (view.width != width_ || view.height != height_) {
        error_ = "render_view(): the view size differs from the device's";
        return false;
    }
    error_.clear();
    FrameMove(view);
    if (FAILED(MirrorApp::Render())) return false;
    if (stats) *stats = stats_;
    return true;
}

bool MirrorApp::render_view_with_texture(const ViewSettings &view, IDirect3DTexture8 *texture, FrameStats *stats)
{
    if (!device_ || !texture || view.method != Method::vcp || !view.draw_mirror || view.width != width_ ||
        view.height != height_) {
        error_ = "render_view_with_texture(): needs a device, a texture and a VCP view of the device's size";
        return false;
    }
    error_.clear();
    FrameMove(view);
    if (FAILED(RenderMirror(texture))) return false;
    if (stats) *stats = stats_;
    return true;
}

bool MirrorApp::render_mirror_mask(const ViewSettings &view, Image *mask)
{
    // The real scene into depth only, then the mirror in white where it is visible.
    if (!device_) return false;
    FrameMove(view);
    HRESULT hr;
    if (FAILED(hr = device_->BeginScene())) return fail("BeginScene", hr);
    device_->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0xFF000000u, 1.0f, 0);
    device_->SetTransform(D3DTS_VIEW, &real_view_);
    device_->SetTransform(D3DTS_PROJECTION, &real_projection_);
    device_->SetRenderState(D3DRS_COLORWRITEENABLE, 0);
    hr = DrawScene(world_, nullptr);
    device_->SetRenderState(D3DRS_COLORWRITEENABLE, 0xF);
    if (SUCCEEDED(hr)) {
        device_->SetRenderState(D3DRS_LIGHTING, FALSE);
        device_->SetRenderState(D3DRS_TEXTUREFACTOR, 0xFFFFFFFFu);
        device_->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
        device_->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TFACTOR);
        hr = DrawMirror(world_);
        device_->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        device_->SetRenderState(D3DRS_LIGHTING, TRUE);
    }
    device_->EndScene();
    if (FAILED(hr)) return false;
    return read_back_buffer(mask);
}

bool MirrorApp::read_back_buffer(Image *out)
{
    IDirect3DSurface8 *back = nullptr, *image = nullptr;
    HRESULT hr = device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &back);
    if (FAILED(hr)) return fail("GetBackBuffer", hr);
    hr = device_->CreateImageSurface(width_, height_, D3DFMT_X8R8G8B8, &image);
    if (SUCCEEDED(hr)) hr = device_->CopyRects(back, nullptr, 0, image, nullptr);
    D3DLOCKED_RECT lr;
    if (SUCCEEDED(hr)) hr = image->LockRect(&lr, nullptr, D3DLOCK_READONLY);
    if (SUCCEEDED(hr)) {
        out->width = width_;
        out->height = height_;
        out->argb.resize(size_t(width_) * height_);
        for (UINT y = 0; y < height_; ++y)
            std::memcpy(&out->argb[size_t(y) * width_], static_cast<const BYTE *>(lr.pBits) + size_t(y) * lr.Pitch,
                        width_ * 4);
        for (uint32_t &c : out->argb) c |= 0xFF000000u;
        image->UnlockRect();
    }
    release(image);
    release(back);
    return SUCCEEDED(hr) || fail("reading the back buffer", hr);
}

bool MirrorApp::save_back_buffer(const std::string &png_path)
{
    IDirect3DSurface8 *back = nullptr;
    HRESULT hr = device_->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &back);
    if (FAILED(hr)) return fail("GetBackBuffer", hr);
    hr = D3DXSaveSurfaceToFileA(png_path.c_str(), D3DXIFF_PNG, back, nullptr, nullptr);
    release(back);
    return SUCCEEDED(hr) || fail("D3DXSaveSurfaceToFileA(" + png_path + ")", hr);
}

bool MirrorApp::save_image(const Image &image, const std::string &png_path)
{
    IDirect3DSurface8 *surface = nullptr;
    HRESULT hr = device_->CreateImageSurface(image.width, image.height, D3DFMT_X8R8G8B8, &surface);
    if (FAILED(hr)) return fail("CreateImageSurface", hr);
    D3DLOCKED_RECT lr;
    if (SUCCEEDED(hr = surface->LockRect(&lr, nullptr, 0))) {
        for (UINT y = 0; y < image.height; ++y)
            std::memcpy(static_cast<BYTE *>(lr.pBits) + size_t(y) * lr.Pitch, &image.argb[size_t(y) * image.width],
                        image.width * 4);
        surface->UnlockRect();
        hr = D3DXSaveSurfaceToFileA(png_path.c_str(), D3DXIFF_PNG, surface, nullptr, nullptr);
    }
    release(surface);
    return SUCCEEDED(hr) || fail("D3DXSaveSurfaceToFileA(" + png_path + ")", hr);
}

} // namespace vcp
