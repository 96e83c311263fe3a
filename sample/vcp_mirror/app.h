// app.h - vcp_mirror's renderer, a DirectX 8.1 SDK-framework application:
// MirrorApp derives from the framework's CD3DApplication (d3dapp.h), which
// creates the device offscreen and calls its OneTimeSceneInit,
// InitDeviceObjects, RestoreDeviceObjects, FrameMove, Render,
// InvalidateDeviceObjects, DeleteDeviceObjects and FinalCleanup; the program
// itself (CMyD3DApplication and WinMain, cli.h / main.cpp) derives from it.
// Only the shim's D3D8/D3DX API and the framework.
//
// STEP BY STEP: MirrorApp::RenderMirror() (app.cpp) is the article's mirror
// pass, steps 1-11 in order; the pure steps 2-10 come from mirror_camera.h.
// --method reference draws the same reflection the classic way (reflected
// world, swapped culling, a clip plane at the mirror, a stencil mask) and
// shares none of steps 4-10 (RenderReference()).
//
// The library vcp_mirror_app is this class plus the command line (options.h,
// cli.h) and image helpers (image.h); main.cpp is the program's WinMain, and
// tests and benchmarks call create() (the framework's Create) and
// render_view() directly, without the framework's main() and Run().
//
// SEVERAL MIRRORS: Scene::mirror and every mesh scene_mirrors() names a mirror
// (multi_mirror.h), reflected to ViewSettings::mirror_depth levels by both
// methods from one build_reflection_tree() per frame.
//
// DOES NOT: open a window or animate objects.
#ifndef VCP_MIRROR_APP_H
#define VCP_MIRROR_APP_H

#include "image.h"
#include "mirror_camera.h"
#include "multi_mirror.h"
#include "scene.h"

#include <d3d8.h>
#include <d3dapp.h>
#include <d3dx8core.h>
#include <headless.h>

#include <string>
#include <vector>

namespace vcp {

enum class Method { vcp, reference };
const char *to_string(Method m);

// Internal, test-only fault injection (never a user flag), so that the
// verification tests can show they catch what they guard. `setup` goes into
// compute_mirror_camera (MirrorVariation: the article's Figure-10 shift and
// camera-up bug, the screen frustum's crop error and missing clip plane); the
// renderer draws whatever camera that returns, with no branch of its own.
struct TestHooks {
    MirrorVariation setup;
    bool no_texel_bias = false;         // texture transform without D3D8's half-texel bias
    bool cull_wrong_side = false;       // reflection-pass culling keeps objects BEHIND the mirror plane instead
    bool reversed_z_lessequal = false;  // reversed-Z reflection pass with D3DCMP_LESSEQUAL (nothing passes)
};

// The reflection pass's depth buffer (ID3DXRenderToSurface's depth-stencil
// format). d32f_reversed: D3DFMT_D32F_LOCKABLE with near/far swapped in the
// fitted off-centre projection, Clear Z to 0 and D3DRS_ZFUNC GREATEREQUAL
// (the device's clip depth is D3D's [0, 1], so reversed-Z keeps float's
// precision where depth is far from the camera).
enum class DepthFormat { d16, d24s8, d32f, d32f_reversed };
const char *to_string(DepthFormat f);
bool parse_depth_format(const std::string &s, DepthFormat *out); // "d16", "d24s8", "d32f", "d32f-reversed"
D3DFORMAT d3d_format(DepthFormat f);

struct ViewSettings {
    D3DXVECTOR3 eye{0, 1.7f, -3}, at{0, 1.2f, 5}, up{0, 1, 0};
    float fov_y_deg = 60;
    UINT width = 640, height = 480;
    // The virtual camera (Frustum in mirror_camera.h): screen (default) = the
    // reflected real camera cropped to the mirror's pixels, one texel per
    // pixel; fitted = the article's steps 5-10 with a texture of rt_size.
    Frustum frustum = Frustum::screen;
    UINT rt_size = 0; // fitted only: 0 = auto (the mirror's footprint); screen: must be 0
    Method method = Method::vcp;
    Rotation rotation = Rotation::basis;
    Precision precision = Precision::camera_relative;
    float far_plane = 100;
    bool reflection_bilinear = false; // the reflection texture's MIN/MAGFILTER: LINEAR, else POINT (the nearest texel)
    bool reflection_mips = false;    // a mip chain for the reflection texture (d3dx_compat extension), trilinear
    UINT auto_oversample = 4;        // --rt-size auto: texels per screen pixel along each texture axis
                                     // (fit_texture_to_footprint)
    bool reflection_lod_match = true; // the reflection pass biases the scene textures' LOD by log2(texels per pixel)
    DWORD scene_anisotropy = 16;     // the scene textures' MINFILTER ANISOTROPIC with this MAXANISOTROPY (<= 1: LINEAR)
    // Reflection-pass culling: draw only the meshes whose world-space box
    // (computed once at load) is partly in front of the mirror plane and
    // inside the virtual camera's frustum. Conservative: the picture is the
    // same as without (tests/sample/test_knobs.cpp), so it is on by default.
    bool reflection_culling = true;
    // The reflection target's multisampling (the shim's
    // D3DXCompatRenderToSurfaceMultiSample; D3D8 itself has no way to resolve
    // a multisampled target into a texture).
    D3DMULTISAMPLE_TYPE reflection_multisample = D3DMULTISAMPLE_NONE;
    DepthFormat reflection_depth = DepthFormat::d24s8;
    // false: the frame without a mirror - the scene alone, no reflection pass
    // and no mirror polygon (the hole it sits in shows the clear colour).
    bool draw_mirror = true;
    DWORD reflection_anisotropy = 1; // the same inside the mirror, both methods (docs/sample.md: why 1 = trilinear)
    // Mirrors seen in mirrors (--mirror-depth, 0..kMaxMirrorDepth): 0 = every
    // mirror shows its own material; K = K levels of reflection, the last
    // level's mirrors show their material. One mirror: 1 and more look the same.
    int mirror_depth = kDefaultMirrorDepth;
    TestHooks hooks;
};

// What one frame did (the per-frame line).
struct FrameStats {
    double frame_ms = 0;
    double reflection_ms = 0;
    UINT texture_size = 0;      // width; 0: no reflection texture this frame
    UINT texture_height = 0;
    double footprint_px = 0;    // the mirror's on-screen area
    UINT reflection_draw_calls = 0; // Draw* calls in the reflection pass (D3DXCompatGetDrawCallCount before/after)
    UINT scene_meshes = 0;      // meshes in the scene (what the pass draws without culling)
    std::string mirror;         // "ok", "skipped: camera behind the mirror", ...; several mirrors: "NAME: status; ..."
    UINT mirrors = 1;           // mirrors in the scene
    UINT reflection_passes = 0; // reflection passes (VCP: render targets drawn; reference: stencil levels drawn)
    bool passes_capped = false; // kMaxReflectionPasses stopped the tree
    size_t target_bytes = 0;    // VCP: colour + depth bytes of the render targets this frame used
    std::string line() const;   // one line for stdout
};

class MirrorApp : public CD3DApplication {
public:
    // m_strWindowTitle "vcp_mirror", 640 x 480, a depth buffer with 24 depth
    // and 8 stencil bits (D3DFMT_D24S8: the reference method's stencil mask).
    explicit MirrorApp(Scene scene);
    ~MirrorApp() override;
    MirrorApp(const MirrorApp &) = delete;
    MirrorApp &operator=(const MirrorApp &) = delete;

    // The framework's device creation without its main() (tests, benchmarks):
    // selects the backend ("" = default, "osmesa", "egl"), sets
    // m_dwCreationWidth x m_dwCreationHeight and calls CD3DApplication::Create,
    // which creates the device and runs OneTimeSceneInit, InitDeviceObjects,
    // RestoreDeviceObjects. false + error() (the framework also reports it on stderr).
    bool create(const std::string &backend, UINT width, UINT height);
    // CD3DApplication::D3DXCompatCleanup: InvalidateDeviceObjects,
    // DeleteDeviceObjects, the device released, FinalCleanup.
    void destroy();

    // One frame with these settings (size must match create()); the picture
    // stays in the back buffer. false + error() on a D3D failure.
    bool render_view(const ViewSettings &view, FrameStats *stats);
    // Test seam for the texel-for-pixel test: the frame as render_view draws
    // it, but the mirror textured with `texture` (the reflection pass skipped;
    // its size must be the one the frame would render: mirror_camera().rect
    // for Frustum::screen).
    bool render_view_with_texture(const ViewSettings &view, IDirect3DTexture8 *texture, FrameStats *stats);
    const MirrorCamera &mirror_camera() const { return camera_; } // the last VCP frame's (steps 2-10)
    const std::vector<SceneMirror> &mirrors() const { return mirrors_; } // scene_mirrors(scene())
    const ReflectionTree &reflection_tree() const { return tree_; }      // the last frame's passes (either method)
    size_t reflection_target_count() const { return pool_.size(); }      // render targets held (the pool)
    // A mask of the mirror's visible pixels for the current view (white = mirror).
    bool render_mirror_mask(const ViewSettings &view, Image *mask);
    bool read_back_buffer(Image *out);
    bool save_back_buffer(const std::string &png_path);
    bool save_image(const Image &image, const std::string &png_path); // atomic PNG (D3DX)

    const std::string &error() const { return error_; }
    const Scene &scene() const { return scene_; }
    const MirrorFootprint &footprint() const { return footprint_; } // the last FrameMove's
    IDirect3DDevice8 *device() const { return device_; }
    std::string renderer() const;

    // ---- the DX8 common framework (CD3DApplication's overridables) ----
    HRESULT OneTimeSceneInit() override;
    HRESULT InitDeviceObjects() override;
    HRESULT RestoreDeviceObjects() override;
    HRESULT FrameMove(const ViewSettings &view); // this frame's camera and settings
    HRESULT FrameMove() override;                // the framework's per-frame call: the view set last
    // The pass for view_ (RenderMirror, RenderReference or RenderNoMirror).
    // The passes end with their own Present, so that render_view() alone
    // leaves a presented frame; under Run() the framework's Present follows,
    // a second copy of the same back buffer.
    HRESULT Render() override;
    HRESULT InvalidateDeviceObjects() override;
    HRESULT DeleteDeviceObjects() override;
    HRESULT FinalCleanup() override;

private:
    struct GpuMesh {
        IDirect3DVertexBuffer8 *vb = nullptr;
        IDirect3DIndexBuffer8 *ib = nullptr;
        UINT vertex_count = 0, triangle_count = 0;
        IDirect3DTexture8 *texture = nullptr; // not owned (textures_)
        const Mesh *mesh = nullptr;
        D3DXVECTOR3 lo{0, 0, 0}, hi{0, 0, 0}; // world-space bounding box (InitDeviceObjects)
        bool planar = false;                  // all triangles in one plane, facing one way (a wall):
        D3DXPLANE front{0, 0, 0, 0};          // their front side (dot >= 0: front faces visible)
    };

    // Drawing helpers.
    HRESULT SetupLights(const D3DXMATRIX *reflect);
    HRESULT SetMeshStates(const GpuMesh &m);
    HRESULT DrawMesh(const GpuMesh &m);
    // cull (optional): one flag per meshes_ entry, true = skip it.
    HRESULT DrawScene(const D3DXMATRIX &world, const D3DXMATRIX *reflect, const std::vector<bool> *cull = nullptr);
    HRESULT DrawMirror(const D3DXMATRIX &world, int mirror = 0); // a mirror's mesh (mirrors_ index) with the current states

    // The passes.
    HRESULT RenderMirror(IDirect3DTexture8 *given = nullptr); // the article's steps 1-11 (the VCP method)
    HRESULT RenderReference();  // reflected world + clip plane + stencil
    HRESULT RenderNoMirror();   // the scene alone (ViewSettings::draw_mirror = false)
    // Reflection-pass culling: which meshes lie wholly behind the mirror
    // plane (setup space), outside the frustum of view x projection, or are
    // planar and face away from the virtual camera at eye (setup space).
    std::vector<bool> CullReflection(const D3DXPLANE &plane, const D3DXMATRIX &view, const D3DXMATRIX &projection,
                                     const D3DXVECTOR3 &eye, double tolerance) const;
    HRESULT DrawMirrorBack(const D3DXMATRIX &world, int mirror = 0);
    // Several mirrors (multi_mirror.h): one VCP reflection pass for tree node
    // `node`; the mirrors a pass (node, -1 = the real view) shows; a mirror
    // textured through a node's camera, or with its own material; the
    // stencil reference's levels below `node`; mesh culling for a node's pass.
    HRESULT RenderReflectionPass(int node);
    HRESULT DrawMirrorsInPass(int node, const D3DXMATRIX &world, const D3DXMATRIX &texture_view, DWORD cull_mode);
    HRESULT DrawMirrorTextured(int mirror, const D3DXMATRIX &world, const MirrorCamera &camera, UINT size, UINT size_h,
                               IDirect3DTexture8 *texture, const D3DXMATRIX &texture_view);
    HRESULT DrawMirrorMaterial(int mirror, const D3DXMATRIX &world);
    HRESULT RenderReferenceLevel(int node, DWORD stencil);
    std::vector<bool> CullForNode(const ReflectionNode &node, const D3DXMATRIX &projection) const;
    bool ReflectionSize(const ReflectionNode &node, UINT *size, UINT *size_h, double *texels_per_pixel) const;
    const GpuMesh &MirrorGpu(int mirror) const;
    void ReleaseReflectionTargets();
    HRESULT EnsureReflectionTarget(UINT width, UINT height, bool mips, DepthFormat depth,
                                   D3DMULTISAMPLE_TYPE samples); // step 1

    bool fail(const std::string &what, HRESULT hr);

    Scene scene_;
    Mesh mirror_mesh_;
    std::string error_;
    // The framework's device and back-buffer size (CD3DApplication's
    // m_pd3dDevice and m_d3dsdBackBuffer), under the names the renderer uses.
    IDirect3DDevice8 *&device_;
    const UINT &width_, &height_;

    std::vector<IDirect3DTexture8 *> textures_;
    std::vector<GpuMesh> meshes_;
    GpuMesh mirror_gpu_;

    // Several mirrors: scene_mirrors(scene_), which meshes_ are mirrors (not
    // drawn as scene geometry), this frame's tree, and per node its target.
    std::vector<SceneMirror> mirrors_;
    std::vector<bool> mesh_is_mirror_;
    ReflectionTree tree_;
    struct NodeTarget {
        IDirect3DTexture8 *texture = nullptr; // not owned (pool_)
        UINT width = 0, height = 0;
    };
    std::vector<NodeTarget> node_targets_;
    // The render targets, reused across frames (a size that repeats creates
    // nothing); one unused for kPoolIdleFrames frames is released.
    struct PooledTarget {
        IDirect3DTexture8 *texture = nullptr;
        IDirect3DSurface8 *surface = nullptr;
        ID3DXRenderToSurface *render_to_surface = nullptr;
        UINT width = 0, height = 0;
        bool mips = false;
        DepthFormat depth = DepthFormat::d24s8;
        D3DMULTISAMPLE_TYPE samples = D3DMULTISAMPLE_NONE;
        bool used = false;
        int idle_frames = 0;
    };
    std::vector<PooledTarget> pool_;

    // Step 1's objects: a render-target texture and its ID3DXRenderToSurface
    // (the pool_ entry EnsureReflectionTarget last handed out; not owned).
    IDirect3DTexture8 *reflection_texture_ = nullptr;
    IDirect3DSurface8 *reflection_surface_ = nullptr;
    ID3DXRenderToSurface *render_to_surface_ = nullptr;
    UINT reflection_size_ = 0, reflection_height_ = 0;
    bool reflection_mips_ = false;
    DepthFormat reflection_depth_ = DepthFormat::d24s8;
    D3DMULTISAMPLE_TYPE reflection_samples_ = D3DMULTISAMPLE_NONE;

    // Per frame (FrameMove).
    ViewSettings view_;
    bool in_reflection_ = false; // drawing the reflected scene (either method): reflection_anisotropy
    Vec3d origin_;              // setup-space origin (the eye for camera-relative)
    D3DXMATRIX world_;          // to_setup_space(identity, origin)
    D3DXMATRIX real_view_, real_projection_;
    MirrorFootprint footprint_;
    MirrorCamera camera_;       // RenderMirror's steps 2-10
    FrameStats stats_;
};

// The input of steps 2-10 for a view of the scene (world coordinates in
// double, the view's camera, precision, rotation, frustum and test
// variation): what RenderMirror passes to compute_mirror_camera, so that tests
// and the fuzz target run the renderer's own setup.
MirrorSetupInput mirror_setup_input(const Scene &scene, const ViewSettings &view);

// The mirror's plane in double, world coordinates (for the reference method
// and the analytic tests; Newell's method via polygon_plane).
PolygonPlane world_mirror_plane(const Scene &scene);

// A fly-through pose i of n through the article's room (always in front of the mirror).
ViewSettings fly_through_pose(const Scene &scene, const ViewSettings &base, int i, int n);

} // namespace vcp

#endif // VCP_MIRROR_APP_H
