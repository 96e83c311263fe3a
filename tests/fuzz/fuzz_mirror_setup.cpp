// fuzz_mirror_setup - vcp::compute_mirror_camera (sample/vcp_mirror, steps 2-10)
// on arbitrary mirror polygons, cameras, up vectors, far planes, rotation and
// precision modes. Checks:
//  - status is one of the documented MirrorStatus values; != ok carries a message;
//  - status ok: near > 0, far > near, every float of reflection, VCP, box,
//    projection, view, texture transforms (with and without half-texel bias,
//    camera-space variant) and the projected mirror vertices is finite; the
//    view's 3x3 is orthonormal within 1e-3 and its last column is (0,0,0,1);
//    project_to_texture is finite for vertices in front of the VCP;
//    mirror_footprint of the setup never yields NaN and a texture size in [1, max];
//    fit_texture_to_footprint: valid only with finite positive extents, sizes in [1, max];
//  - the screen frustum (the renderer's default, from a trailing mode byte;
//    inputs without it are the fitted frustum as before): ok means a non-empty
//    crop rectangle inside the screen, a mirrored view (CW culling), the clip
//    plane unless the variation drops it, finite draw and texture matrices;
//  - the test-only variations (Figure-10 shift, camera up, crop error, no clip
//    plane) never give a non-finite camera. vcp_mirror's renderer calls this
//    same compute_mirror_camera (mirror_setup_input in app.h).
#include "mirror_camera.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

struct Reader {
    const uint8_t *data;
    size_t size;
    size_t pos = 0;
    uint8_t byte() { return pos < size ? data[pos++] : 0; }
    // Mostly float bit patterns widened to double (the D3DX inputs), sometimes raw doubles.
    double num(bool wide)
    {
        if (wide) {
            uint64_t b = 0;
            for (int i = 0; i < 8; ++i) b = (b << 8) | byte();
            double d;
            std::memcpy(&d, &b, sizeof d);
            return d;
        }
        uint32_t b = 0;
        for (int i = 0; i < 4; ++i) b = (b << 8) | byte();
        float f;
        std::memcpy(&f, &b, sizeof f);
        return f;
    }
    vcp::Vec3d vec(bool wide)
    {
        vcp::Vec3d v;
        v.x = num(wide);
        v.y = num(wide);
        v.z = num(wide);
        return v;
    }
};

const vcp::MirrorSetupInput *g_input = nullptr;
const vcp::MirrorCamera *g_camera = nullptr;

[[noreturn]] void fail(const char *what)
{
    std::fprintf(stderr, "fuzz_mirror_setup: check failed: %s\n", what);
    if (g_input) {
        const vcp::MirrorSetupInput &in = *g_input;
        std::fprintf(stderr, "  rotation %s precision %s far %.9g\n  eye %.9g %.9g %.9g up %.9g %.9g %.9g\n",
                     vcp::to_string(in.rotation), vcp::to_string(in.precision), in.far_plane, in.eye.x, in.eye.y,
                     in.eye.z, in.world_up.x, in.world_up.y, in.world_up.z);
        for (const auto &v : in.mirror) std::fprintf(stderr, "  mirror %.9g %.9g %.9g\n", v.x, v.y, v.z);
    }
    if (g_camera) {
        const vcp::MirrorCamera &c = *g_camera;
        std::fprintf(stderr, "  status %s near %.9g far %.9g\n", vcp::to_string(c.status), c.near_plane, c.far_plane);
        for (int i = 0; i < 4; ++i)
            std::fprintf(stderr, "  view %.9g %.9g %.9g %.9g\n", c.view.m[i][0], c.view.m[i][1], c.view.m[i][2],
                         c.view.m[i][3]);
    }
    std::abort();
}
#define CHECK(cond) \
    do {            \
        if (!(cond)) fail(#cond); \
    } while (0)

bool finite(float f) { return std::isfinite(f); }
bool finite(const D3DXMATRIX &m)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (!std::isfinite(m.m[i][j])) return false;
    return true;
}
bool finite(const D3DXVECTOR3 &v) { return finite(v.x) && finite(v.y) && finite(v.z); }

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    Reader r{data, size};
    const uint8_t flags = r.byte();
    const bool wide = flags & 1;
    vcp::MirrorSetupInput in;
    in.rotation = (flags & 2) ? vcp::Rotation::article : vcp::Rotation::basis;
    switch ((flags >> 2) % 3) {
    case 0: in.precision = vcp::Precision::float32; break;
    case 1: in.precision = vcp::Precision::float64; break;
    default: in.precision = vcp::Precision::camera_relative; break;
    }
    const size_t n = r.byte() % 9; // 0..8 vertices: < 3 is a documented degenerate case
    in.mirror.resize(n);
    for (auto &v : in.mirror) v = r.vec(wide);
    in.eye = r.vec(wide);
    if (flags & 16) in.world_up = r.vec(wide);
    if (flags & 32) in.far_plane = r.num(wide);
    const uint32_t tex = 1u << (r.byte() % 13); // 1..4096
    // Trailing mode byte (absent in older inputs: 0, the fitted frustum).
    const uint8_t mode = r.byte();
    if (mode & 1) {
        in.frustum = vcp::Frustum::screen;
        in.at = r.vec(wide);
        const vcp::Vec3d up = r.vec(wide);
        in.view_up = D3DXVECTOR3(float(up.x), float(up.y), float(up.z));
        in.fov_y_deg = r.num(wide);
        in.width = 1u + r.byte() * 8u;
        in.height = 1u + r.byte() * 8u;
        in.real_near = float(r.num(wide));
    }
    in.far_beyond_near = mode & 2;
    if (mode & 4) in.variation.shift_projection_centre = 0.1;
    if (mode & 8) in.variation.camera_up_in_step10 = true;
    if (mode & 16) in.variation.crop_error_px = 1;
    if (mode & 32) in.variation.no_clip_plane = true;

    g_input = &in;
    const vcp::MirrorCamera cam = vcp::compute_mirror_camera(in);
    g_camera = &cam;
    switch (cam.status) {
    case vcp::MirrorStatus::ok:
    case vcp::MirrorStatus::camera_behind:
    case vcp::MirrorStatus::camera_in_plane:
    case vcp::MirrorStatus::degenerate_polygon:
    case vcp::MirrorStatus::non_planar_polygon:
    case vcp::MirrorStatus::far_not_beyond_near:
    case vcp::MirrorStatus::numerical_failure:
    case vcp::MirrorStatus::off_screen:
        break;
    default:
        fail("status outside MirrorStatus");
    }
    CHECK(vcp::to_string(cam.status) != nullptr);
    if (cam.status != vcp::MirrorStatus::ok) {
        CHECK(!cam.message.empty());
        g_input = nullptr;
        g_camera = nullptr;
        return 0;
    }

    CHECK(cam.near_plane > 0.0f);
    CHECK(cam.far_plane > cam.near_plane);
    CHECK(finite(cam.far_plane));
    CHECK(finite(cam.reflection));
    CHECK(finite(cam.vcp));
    CHECK(finite(cam.rotated_vcp));
    CHECK(finite(cam.box.min_x) && finite(cam.box.max_x) && finite(cam.box.min_y) && finite(cam.box.max_y));
    CHECK(finite(cam.projection));
    CHECK(finite(cam.view));
    CHECK(finite(cam.rotation_step.rotation));
    for (const auto &v : cam.camera_space_mirror) CHECK(finite(v));
    // View: rows 0..2 of the 3x3 (columns are the camera axes) orthonormal.
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            double dot = 0;
            for (int k = 0; k < 3; ++k) dot += (double)cam.view.m[k][i] * cam.view.m[k][j];
            CHECK(std::fabs(dot - (i == j ? 1.0 : 0.0)) < 1e-3);
        }
        CHECK(cam.view.m[i][3] == 0.0f);
    }
    CHECK(cam.view.m[3][3] == 1.0f);

    CHECK(finite(cam.draw_view));
    CHECK(finite(cam.draw_projection));
    CHECK(cam.frustum == in.frustum);
    if (in.frustum == vcp::Frustum::screen) {
        CHECK(cam.rect.x0 >= 0 && cam.rect.y0 >= 0 && cam.rect.x1 <= int(in.width) && cam.rect.y1 <= int(in.height));
        CHECK(cam.rect.width() >= 1 && cam.rect.height() >= 1);
        CHECK(cam.mirrored);
        CHECK(cam.clip_at_plane == !in.variation.no_clip_plane);
        CHECK(finite(cam.real_view) && finite(cam.real_projection));
        CHECK(finite(vcp::camera_space_texture_transform(cam, cam.real_view, cam.rect.width(), cam.rect.height())));
    } else {
        CHECK(!cam.mirrored && !cam.clip_at_plane);
    }
    CHECK(finite(vcp::texture_transform(cam, 0, 0)));
    CHECK(finite(vcp::texture_transform(cam, tex, tex)));
    // The real camera's view in setup coordinates: looking at the mirror's first vertex.
    const D3DXVECTOR3 eye = vcp::to_d3dx(vcp::Vec3d{in.eye.x - cam.origin.x, in.eye.y - cam.origin.y,
                                                    in.eye.z - cam.origin.z});
    D3DXMATRIX real_view, real_proj;
    D3DXVECTOR3 at = cam.mirror[0];
    const D3DXVECTOR3 up(0, 1, 0);
    D3DXMatrixLookAtLH(&real_view, &eye, &at, &up);
    if (finite(real_view)) {
        CHECK(finite(vcp::camera_space_texture_transform(cam, real_view, tex, tex)));
        D3DXMatrixPerspectiveFovLH(&real_proj, 0.8f, 4.0f / 3.0f, 0.1f, 1000.0f);
        const vcp::MirrorFootprint fp = vcp::mirror_footprint(cam.mirror, real_view, real_proj, 640, 480, 2048);
        CHECK(!std::isnan(fp.pixel_area));
        CHECK(!std::isnan(fp.min_x) && !std::isnan(fp.max_x) && !std::isnan(fp.min_y) && !std::isnan(fp.max_y));
        CHECK(fp.suggested_texture_size >= 1 && fp.suggested_texture_size <= 2048);
        // fit_texture_to_footprint (--rt-size auto): valid -> sizes in [1, max], positive finite extents and a
        // texels-per-pixel ratio that is not NaN (it becomes the reflection pass's LOD bias).
        const vcp::TextureFit fit = vcp::fit_texture_to_footprint(cam.mirror, D3DXVECTOR3(cam.plane.a, cam.plane.b, cam.plane.c), cam.up.up,
                                                                  real_view, real_proj, 640, 480, 4.0, 4096);
        if (fit.valid) {
            CHECK(fit.width >= 1 && fit.width <= 4096 && fit.height >= 1 && fit.height <= 4096);
            CHECK(std::isfinite(fit.pixels_x) && fit.pixels_x > 0 && std::isfinite(fit.pixels_y) && fit.pixels_y > 0);
            CHECK(!std::isnan(fit.texels_per_pixel) && fit.texels_per_pixel > 0);
            CHECK(fit.samples > 0);
        }
    }
    // project_to_texture divides by w like D3DXVec3Project: finite wherever the
    // vertex is in front of the VCP (a vertex within the planarity tolerance may
    // sit at w <= 0; the renderer itself uses the projective texture_transform).
    D3DXMATRIX view_proj;
    D3DXMatrixMultiply(&view_proj, &cam.view, &cam.projection);
    for (const auto &v : cam.mirror) {
        D3DXVECTOR4 h;
        D3DXVec3Transform(&h, &v, &view_proj);
        const D3DXVECTOR2 t = vcp::project_to_texture(cam, v, tex, tex);
        if (h.w >= 0.5f * cam.near_plane) CHECK(finite(t.x) && finite(t.y));
    }
    g_input = nullptr;
    g_camera = nullptr;
    return 0;
}
