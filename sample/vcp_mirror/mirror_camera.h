// mirror_camera.h - the article's "Virtual Camera Position" mirror setup,
// steps 2-10, as pure functions (no GL, no device) returning plain structs.
//
// STEP BY STEP (the article's numbering; step 1, the render target, and step 11,
// drawing, belong to the renderer):
//   2 step2_reflection_matrix      D3DXMatrixReflect of the mirror plane
//   3 step3_virtual_camera_position the camera position transformed by step 2
//   4 step4_camera_distance        dot(camera - mirror vertex, unit normal)
//   5 step5_rotation               mirror plane -> parallel to x-y, virtual camera facing +z
//   6 step6_rotate_vcp             the VCP rotated by step 5
//   7 step7_translate_mirror       rotated mirror vertices translated by -(rotated VCP)
//   8 step8_min_max                min/max x and y of step 7
//   9 step9_projection             D3DXMatrixPerspectiveOffCenterLH(min/max, near = step 4, far)
//  10 step10_view                  D3DXMatrixLookAtLH(VCP, real camera, WORLD up)
// compute_mirror_camera() runs them in that order in one place.
//
// CONVENTIONS: D3D left-handed world, y up, row vectors (v' = v * M).
// The mirror polygon: >= 3 vertices, planar, wound CLOCKWISE as seen from its
// reflecting side (D3D's front face), so (v1-v0)x(v2-v0) points out of the
// mirror. Its first edge v0->v1 is the article's "left-to-right" vector as the
// VIRTUAL camera sees it (from behind the mirror; right-to-left for the viewer
// in front), i.e. the bottom edge of an upright mirror. The mirror's "up" is
// normal x left-to-right. Only `Rotation::article` and the horizontal-mirror
// fallback up (see choose_view_up) use the first edge.
//
// DOES NOT: render, clip, cull, or choose a texture size (mirror_footprint()
// measures what `--rt-size auto` needs). docs/mirror-setup.md explains the
// options; docs/stability.md measures them.
#ifndef VCP_MIRROR_MIRROR_CAMERA_H
#define VCP_MIRROR_MIRROR_CAMERA_H

#include <d3dx8math.h>

#include <cmath>
#include <string>
#include <vector>

namespace vcp {

struct Vec3d {
    double x = 0, y = 0, z = 0;
};
inline Vec3d to_vec3d(const D3DXVECTOR3 &v) { return Vec3d{v.x, v.y, v.z}; }
inline D3DXVECTOR3 to_d3dx(const Vec3d &v) { return D3DXVECTOR3((float)v.x, (float)v.y, (float)v.z); }

// Step 5, two ways (docs/mirror-setup.md, docs/stability.md).
enum class Rotation {
    article, // angles from acos of dot products + the z-sign check, as the article writes it
    basis,   // orthonormal basis from the view direction (mirror normal) and the view's up: same as step 10
};
// The virtual camera's frustum (docs/mirror-setup.md, "Two frusta").
enum class Frustum {
    // The reflected eye (the VCP) with the real camera's image plane reflected
    // in the mirror - view = step 2's reflection x the real view (det -1: the
    // reflection pass culls CW) - and the real projection cropped to the
    // mirror's screen rectangle (mirror_screen_rect): one texel per screen
    // pixel, each texel's centre on its pixel's centre; a user clip plane at
    // the mirror plane keeps what lies in front of it.
    screen,
    // The article's steps 5-10: the frustum fitted to the mirror's corners,
    // near plane = the mirror plane; the texture size is the caller's.
    fitted,
};
const char *to_string(Frustum f);
bool parse_frustum(const std::string &text, Frustum *out); // "screen" | "fitted"

// Arithmetic of the setup.
enum class Precision {
    float32,         // D3DX float calls, as the article
    float64,         // the same steps in double, results rounded to float at the end
    camera_relative, // the camera position subtracted (in double) from everything and the mirror
                     // plane taken in double, then the float32 steps
};

enum class MirrorStatus {
    ok,
    camera_behind,       // step 4 distance < 0: steps 5-11 skipped (the article)
    camera_in_plane,     // |distance| < kInPlaneEpsilon * mirror size: skipped
    degenerate_polygon,  // < 3 vertices, zero area, collinear, or non-finite input
    non_planar_polygon,  // a vertex off the plane by more than the planarity tolerance
    far_not_beyond_near, // far <= near: nothing to draw
    numerical_failure,   // a non-finite result (guard; the study never reaches it)
    off_screen,          // Frustum::screen: no pixel of the mirror on screen (nothing to render)
};
const char *to_string(MirrorStatus s);
const char *to_string(Rotation r);
const char *to_string(Precision p);
bool parse_rotation(const std::string &text, Rotation *out);   // "article" | "basis"
bool parse_precision(const std::string &text, Precision *out); // "float" | "double" | "camera-relative"

// |distance| below this many mirror sizes counts as "camera in the mirror plane".
// Far below the study's smallest distance (1e-6 sizes), above float noise of a
// camera-relative setup (~1e-7 relative is where float32 d loses its sign).
constexpr double kInPlaneEpsilon = 1e-7;
// Absolute floor for the mirror size and the camera distance (world units): the
// float setup multiplies two such lengths, and below sqrt(FLT_MIN) ~ 1.1e-19 the
// product is denormal or zero (found by fuzz_mirror_setup: a 1e-41 mirror gave an
// infinite texture coordinate). A smaller mirror is a degenerate polygon, a
// smaller distance counts as "camera in the mirror plane".
constexpr double kMinFloatExtent = 1e-18;
// A vertex farther than this many mirror sizes from the best plane (plus float
// rounding of the coordinates, see polygon_plane) makes the polygon non-planar.
constexpr double kPlanarityTolerance = 1e-4;
// World up counts as parallel to the view direction when |up x dir| (unit
// vectors) is below this: the horizontal-mirror fallback of steps 5 and 10.
constexpr float kUpParallelSine = 1e-4f;

// The polygon's plane from Newell's method in double: robust for any convex or
// concave polygon. normal is unit length, pointing out of the reflecting side.
struct PolygonPlane {
    bool valid = false;           // >= 3 finite vertices and non-zero area
    Vec3d normal;                 // unit
    double d = 0;                 // plane: dot(normal, p) + d = 0
    double size = 0;              // bounding-box diagonal (the "mirror size")
    double area = 0;
    double planarity_error = 0;   // max |distance| of a vertex from the plane
    double planarity_tolerance = 0;
    bool planar = false;
};
PolygonPlane polygon_plane(const std::vector<Vec3d> &vertices);
PolygonPlane polygon_plane(const std::vector<D3DXVECTOR3> &vertices);
// The same plane as a D3DXPLANE (float), the input of step 2.
D3DXPLANE mirror_plane(const std::vector<D3DXVECTOR3> &vertices);

// ---- the steps (float, D3DX, as the article) ----

// Step 2: the reflection matrix of the mirror plane.
D3DXMATRIX step2_reflection_matrix(const D3DXPLANE &plane);

// Step 3: the VCP, the real camera position transformed by the reflection.
D3DXVECTOR3 step3_virtual_camera_position(const D3DXMATRIX &reflection, const D3DXVECTOR3 &eye);

// Step 4: perpendicular distance of the real camera to the mirror plane.
enum class CameraSide { front, behind, in_plane };
struct CameraDistance {
    float distance = 0;          // dot(eye - mirror_vertex, unit_normal)
    CameraSide side = CameraSide::front;
};
CameraDistance step4_camera_distance(const D3DXVECTOR3 &eye, const D3DXVECTOR3 &mirror_vertex,
                                     const D3DXVECTOR3 &unit_normal, float mirror_size);

// The up vector steps 5 (basis) and 10 share: world up, unless it is parallel to
// the view direction (horizontal mirror), then the mirror's own up
// (normal x first edge), which makes the view's x axis the first edge.
struct ViewUp {
    D3DXVECTOR3 up;
    bool fallback = false;
};
ViewUp choose_view_up(const D3DXVECTOR3 &eye, const D3DXVECTOR3 &vcp, const D3DXVECTOR3 &world_up,
                      const D3DXVECTOR3 &mirror_up);

// Step 5: the rotation that makes the mirror plane parallel to x-y with the
// virtual camera facing +z.
struct MirrorRotation {
    D3DXMATRIX rotation;       // row-vector rotation, v' = v * rotation
    float angle_x = 0;         // article: acos(dot(mirror up, y axis))
    float angle_y = 0;         // article: +-acos(dot(left-to-right, x axis))
    bool y_angle_negated = false; // article: the z-sign check fired
};
// article: L = unit(v1 - v0), up = unit(n x L); ax = acos(up.y), ay = acos(L.x);
//   rotation = RotationY(ay) * RotationX(ax) (about y first: the order whose x
//   axis stays horizontal like step 10's LookAt); if (n * rotation).z < 0, ay = -ay.
//   Inherits the article's limits: acos loses the sign (mirrors facing down,
//   yaw in (-45 deg, 0) are wrong) and precision near 0/180 deg.
MirrorRotation step5_rotation_article(const std::vector<D3DXVECTOR3> &mirror, const D3DXVECTOR3 &unit_normal);
// basis: the rotation part of D3DXMatrixLookAtLH(0, eye - vcp, up): bit for bit
// the orientation step 10 gives the view, so steps 8-9 fit the view's frustum.
MirrorRotation step5_rotation_basis(const D3DXVECTOR3 &eye, const D3DXVECTOR3 &vcp, const D3DXVECTOR3 &up);

// Step 5, either way (basis uses `up` from choose_view_up, article ignores it).
MirrorRotation step5_rotation(Rotation method, const std::vector<D3DXVECTOR3> &mirror, const D3DXVECTOR3 &unit_normal,
                              const D3DXVECTOR3 &eye, const D3DXVECTOR3 &vcp, const D3DXVECTOR3 &up);
// The mirror's own up, normal x unit(first non-zero edge): choose_view_up's fallback.
D3DXVECTOR3 mirror_up_vector(const std::vector<D3DXVECTOR3> &mirror, const D3DXVECTOR3 &unit_normal);

// Step 6: the VCP rotated by the step-5 rotation.
D3DXVECTOR3 step6_rotate_vcp(const D3DXMATRIX &rotation, const D3DXVECTOR3 &vcp);

// Step 7: the mirror rotated by step 5 and translated by -(rotated VCP): camera space.
std::vector<D3DXVECTOR3> step7_translate_mirror(const std::vector<D3DXVECTOR3> &mirror, const D3DXMATRIX &rotation,
                                                const D3DXVECTOR3 &rotated_vcp);

// Step 8: min/max x and y of the camera-space mirror.
struct FrustumBox {
    float min_x = 0, max_x = 0, min_y = 0, max_y = 0;
};
FrustumBox step8_min_max(const std::vector<D3DXVECTOR3> &camera_space_mirror);

// Step 9: D3DXMatrixPerspectiveOffCenterLH(minx, maxx, miny, maxy, near, far).
D3DXMATRIX step9_projection(const FrustumBox &box, float near_plane, float far_plane);

// Step 10: D3DXMatrixLookAtLH(VCP, real camera position, up) with up from
// choose_view_up (world up; never the camera's up).
D3DXMATRIX step10_view(const D3DXVECTOR3 &vcp, const D3DXVECTOR3 &eye, const D3DXVECTOR3 &up);

// ---- the real camera and the screen frustum ----

// The main pass's camera in setup coordinates (world - origin, subtracted in
// double): LookAtLH(eye - origin, at - origin, up), PerspectiveFovLH(fov_y,
// width / height, near, far). The renderer's real view and the screen
// frustum's both come from here.
struct RealCamera {
    D3DXMATRIX view, projection;
};
RealCamera real_camera(const Vec3d &eye, const Vec3d &at, const D3DXVECTOR3 &up, double fov_y_deg, UINT width,
                       UINT height, float near_plane, float far_plane, const Vec3d &origin);

// A rectangle of whole screen pixels, [x0, x1) x [y0, y1).
struct ScreenRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    UINT width() const { return x1 > x0 ? UINT(x1 - x0) : 0; }
    UINT height() const { return y1 > y0 ? UINT(y1 - y0) : 0; }
};
// The pixels whose D3D centres (integer coordinates) can lie on the mirror:
// the footprint's clipped bounding box, floor/ceil, one pixel of margin
// against rounding, clamped to the screen. Empty when the mirror is off screen.
struct MirrorFootprint;
ScreenRect mirror_screen_rect(const MirrorFootprint &footprint, UINT width, UINT height);
// The projection cropped to rect: clip space scaled and shifted in x and y so
// that rect's pixels fill a rect.width() x rect.height() viewport; pixel
// (x, y) of the screen lands on pixel (x - x0, y - y0) of the crop.
D3DXMATRIX crop_projection(const D3DXMATRIX &projection, const ScreenRect &rect, UINT width, UINT height);

// Test-only variations of the setup: the verification tests' mutations, as
// parameters of compute_mirror_camera (the renderer has no branch for them).
// Each draws the reflection with a wrong camera (draw_view/draw_projection)
// or maps the texture with a wrong one (view/projection).
struct MirrorVariation {
    double shift_projection_centre = 0; // fitted: the drawn frustum's window shifted by this fraction of its width (Figure 10)
    bool camera_up_in_step10 = false;   // fitted: step 10 drawn with the camera's up (MirrorSetupInput::view_up)
    int crop_error_px = 0;              // screen: the texture mapping's crop rectangle this many pixels off in x
    bool no_clip_plane = false;         // screen: no clip at the mirror plane in the reflection pass
};

// ---- all steps in order ----

struct MirrorSetupInput {
    std::vector<Vec3d> mirror;  // world, see CONVENTIONS above
    Vec3d eye;                  // the real camera position, world
    Vec3d world_up{0, 1, 0};
    double far_plane = 1000;    // far clip of the virtual camera (its z, from the VCP)
    Rotation rotation = Rotation::basis;
    Precision precision = Precision::camera_relative;
    Frustum frustum = Frustum::fitted;
    // fitted: far = step 4's distance + far_plane (as deep as the real view
    // reaches beyond the mirror) instead of far_plane.
    bool far_beyond_near = false;
    // The real camera (Frustum::screen: its image plane and its pixels;
    // view_up also for MirrorVariation::camera_up_in_step10). far_plane is
    // then the real camera's far plane.
    Vec3d at{0, 0, 1};
    D3DXVECTOR3 view_up{0, 1, 0};
    double fov_y_deg = 60;
    UINT width = 640, height = 480;
    float real_near = 0.05f;
    MirrorVariation variation;
};

// Everything in "setup coordinates" = world - origin. origin is (0,0,0) except
// for Precision::camera_relative, where it is the camera position: the renderer
// then draws with world matrices translated by -origin (computed in double) and
// a real-camera view built from eye - origin (docs/mirror-setup.md).
struct MirrorCamera {
    MirrorStatus status = MirrorStatus::degenerate_polygon;
    std::string message;        // one line when status != ok
    Rotation rotation = Rotation::basis;
    Precision precision = Precision::camera_relative;
    Vec3d origin;
    PolygonPlane polygon;       // double-precision diagnostics of the input polygon
    std::vector<D3DXVECTOR3> mirror; // the polygon in setup coordinates (float)
    D3DXPLANE plane;            // unit plane, setup coordinates
    D3DXMATRIX reflection;      // step 2
    D3DXVECTOR3 vcp;            // step 3
    Vec3d vcp_world;            // step 3 in world coordinates (vcp + origin, double)
    CameraDistance distance;    // step 4
    ViewUp up;                  // shared by steps 5 (basis) and 10
    MirrorRotation rotation_step; // step 5
    D3DXVECTOR3 rotated_vcp;    // step 6
    std::vector<D3DXVECTOR3> camera_space_mirror; // step 7
    FrustumBox box;             // step 8
    float near_plane = 0, far_plane = 0;
    D3DXMATRIX projection;      // step 9 (screen: the cropped real projection)
    D3DXMATRIX view;            // step 10 (screen: reflection x real view)
    // view/projection map the texture onto the mirror; the reflection pass
    // draws with draw_view/draw_projection (equal but for a MirrorVariation).
    D3DXMATRIX draw_view, draw_projection;
    Frustum frustum = Frustum::fitted;
    bool mirrored = false;      // det(view) < 0 (screen): the reflection pass culls CW, not CCW
    bool clip_at_plane = false; // the reflection pass clips at `plane`, keeping its front (screen)
    D3DXMATRIX real_view, real_projection; // screen: the real camera (real_camera())
    ScreenRect rect;            // screen: the pixels the texture covers (its size: rect.width() x rect.height())
};
MirrorCamera compute_mirror_camera(const MirrorSetupInput &input);

// For Precision::camera_relative: an object's world matrix in setup coordinates
// (translation row minus origin, subtracted in double before rounding). The
// identity for origin (0,0,0). Use it for every object in both passes, and
// build the real camera's view from eye - origin.
D3DXMATRIX to_setup_space(const D3DXMATRIX &world, const Vec3d &origin);

// ---- projective texturing of the mirror (step 11) ----

// Setup-space position -> D3D texture space through the virtual camera:
// (x,y,z,1) * M = (u*w, v*w, z', w), u,v in [0,1], v = 0 at the top row.
// Use with D3DTTFF_COUNT4 | D3DTTFF_PROJECTED. tex_width/tex_height > 0 add
// D3D8's half-texel bias (pixel centres at integer screen coordinates: the texel
// rendered at screen x is sampled at u = (x + 0.5) / width); 0 means no bias.
D3DXMATRIX texture_transform(const MirrorCamera &camera, UINT tex_width, UINT tex_height);
// The same for D3DTSS_TCI_CAMERASPACEPOSITION: the input is the real camera's
// camera-space position, so the matrix is inverse(real_view) * texture_transform.
// Identity if real_view is singular. Frustum::screen: the mirror's points are
// fixed by the reflection, so their camera-space position goes straight
// through the cropped projection (projection x to-texture; real_view is
// camera.real_view and not used): the pixel at screen x lands at
// u = (x - x0 + 0.5) / width, its texel's centre.
D3DXMATRIX camera_space_texture_transform(const MirrorCamera &camera, const D3DXMATRIX &real_view,
                                          UINT tex_width, UINT tex_height);
// Per vertex, D3DXVec3Project-style: the texture coordinates of a setup-space
// point (a mirror vertex) through view * projection, same bias rule.
D3DXVECTOR2 project_to_texture(const MirrorCamera &camera, const D3DXVECTOR3 &point, UINT tex_width,
                               UINT tex_height);

// ---- the mirror on the real screen (culling, --rt-size auto) ----
enum class Visibility { off_screen, partial, on_screen };
struct MirrorFootprint {
    Visibility visibility = Visibility::off_screen;
    double pixel_area = 0;          // area of the clipped polygon on screen
    float min_x = 0, min_y = 0, max_x = 0, max_y = 0; // clipped screen bounding box (pixels)
    UINT suggested_texture_size = 1; // power of two >= the larger bbox side, clamped to [1, max_size]
};
// The polygon clipped to the real camera's frustum (homogeneous clipping, all 6
// planes) and mapped to a width x height viewport. A mirror smaller than a pixel
// gives a small area and texture size 1, never NaN.
MirrorFootprint mirror_footprint(const std::vector<D3DXVECTOR3> &mirror, const D3DXMATRIX &view,
                                 const D3DXMATRIX &projection, UINT width, UINT height, UINT max_size = 2048);

// --rt-size auto: the reflection texture's width and height matched to the
// mirror's on-screen pixel density along the texture's own axes (the virtual
// camera's x and -y, which lie in the mirror plane: x = unit(up x normal) with
// `up` from choose_view_up, as step 10's LookAt builds them). Over a 32 x 32
// grid of points of the polygon that are visible on screen, the median of the
// screen pixels per metre along each axis, times the mirror's extent along it,
// times `oversample` (texels per screen pixel), rounded up, clamped to
// [1, max_size]. texels_per_pixel is the density the clamped size gives
// (geometric mean of the two axes at those medians): log2 of it is the LOD bias
// that makes the scene textures in the reflection pass pick the mip level the
// real view would. valid = false (and 1 x 1) when no grid point is visible.
struct TextureFit {
    bool valid = false;
    UINT width = 1, height = 1;
    double texels_per_pixel = 0;
    double pixels_x = 0, pixels_y = 0; // the mirror's extent along the axes in screen pixels (at the medians)
    int samples = 0; // visible grid points used
};
TextureFit fit_texture_to_footprint(const std::vector<D3DXVECTOR3> &mirror, const D3DXVECTOR3 &unit_normal,
                                    const D3DXVECTOR3 &up, const D3DXMATRIX &view, const D3DXMATRIX &projection,
                                    UINT width, UINT height, double oversample, UINT max_size);

// Frustum culling's outcodes: adds 1 to outside[k] for each of the six clip
// planes (x < -w, x > w, y < -w, y > w, z < 0, z > w: D3D's clip depth [0, w],
// either direction of reversed-Z) that point (x, y, z) through view x
// projection `m` lies beyond, with a margin of 1e-4 |w|. A box or polygon is
// off screen when all its points are beyond one plane.
inline void count_outside_clip_planes(const D3DXMATRIX &m, double x, double y, double z, int outside[6])
{
    const double cx = x * m._11 + y * m._21 + z * m._31 + m._41;
    const double cy = x * m._12 + y * m._22 + z * m._32 + m._42;
    const double cz = x * m._13 + y * m._23 + z * m._33 + m._43;
    const double cw = x * m._14 + y * m._24 + z * m._34 + m._44;
    const double margin = 1e-4 * std::fabs(cw) + 1e-9;
    outside[0] += cx < -cw - margin;
    outside[1] += cx > cw + margin;
    outside[2] += cy < -cw - margin;
    outside[3] += cy > cw + margin;
    outside[4] += cz < -margin;
    outside[5] += cz > cw + margin;
}

} // namespace vcp

#endif // VCP_MIRROR_MIRROR_CAMERA_H
