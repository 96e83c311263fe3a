// stability.h - numerical stability model of the mirror-camera setup:
// scenarios at the extremes, an exact reference computed in long double from
// first principles (it shares no code with mirror_camera.cpp's steps), error
// metrics, and a CPU model of depth-buffer precision in the reflection pass.
// Used by stability_study (docs/stability.md) and by the tests that pin its bounds.
//
// DOES NOT: render. Errors are those of the SETUP (the matrices), evaluated in
// long double; the GPU's own float evaluation of world*view*proj is not modelled.
#ifndef VCP_MIRROR_STABILITY_H
#define VCP_MIRROR_STABILITY_H

#include "mirror_camera.h"

#include <string>
#include <vector>

namespace vcp {

// A width x height rectangle centred at `center` facing `normal` (the reflecting
// side), wound as mirror_camera.h wants: first edge along the virtual camera's
// x axis (world_up x normal; for normals parallel to world_up, world x projected
// into the plane).
std::vector<Vec3d> make_rect_mirror(const Vec3d &center, const Vec3d &normal, double width, double height,
                                    const Vec3d &world_up = Vec3d{0, 1, 0});

struct ScenarioParams {
    double size = 1;             // side of the square mirror
    double distance = 3;         // camera distance to the mirror centre, in mirror sizes
    double angle_deg = 27.3;     // camera direction from the mirror normal (not a round angle: no lucky exact floats)
    double offset = 0;           // whole scene translated by (offset, offset, offset)
    double far_over_near = 1e3;  // far = near * this
    Vec3d normal{-0.33682408883346515, 0.17364817766693033, -0.9254165783983234}; // yaw -20 deg, pitch 10 deg off -z
    Vec3d world_up{0, 1, 0};
};
MirrorSetupInput make_scenario(const ScenarioParams &p, Rotation rotation, Precision precision);

// The exact answer (long double): unit normal (Newell), VCP = eye - 2 d n, view
// frame x = unit(up x n), y = n x x, z = n (same up rule: world up, or the
// mirror's up n x first-edge when |up x n| < kUpParallelSine), box = min/max of
// the camera-space mirror.
struct ExactMirror {
    bool valid = false;
    long double normal[3], vcp[3], axis[3][3]; // axis[0..2] = x, y, z of the view frame
    long double distance;
    long double min_x, max_x, min_y, max_y;
    long double size;
};
// fallback: -1 decides by the rule above; 0 / 1 forces world up / the mirror's up
// (measure_setup follows the setup's own decision: near the threshold either
// choice is a valid frame, and the metrics compare like with like).
ExactMirror exact_mirror(const MirrorSetupInput &input, int fallback = -1);

struct SetupError {
    MirrorStatus status = MirrorStatus::ok;
    bool finite = true;          // every matrix/vector of the result is finite
    double vcp_error = 0;        // |centre of projection of the computed view - exact VCP| / mirror size
    double corner_px = 0;        // max over mirror vertices of |NDC(computed) - NDC(exact)| in pixels of width x height
    double reflection_px = 0;    // max |tex(P) - tex(M)| in pixels: P a point seen in the mirror at mirror point M
};
SetupError measure_setup(const MirrorSetupInput &input, UINT width = 1024, UINT height = 768);

// Depth precision of the reflection pass (a CPU model, not the GPU): two
// surfaces `separation` apart at view depths spread uniformly over
// [near, near + depth_range]; window depth computed in float from the
// D3DXMatrixPerspectiveOffCenterLH matrix (z*m22 + m32) / z, then quantized.
// Returns the fraction of samples whose nearer surface does not strictly win
// the depth test (tie or inverted): the z-fighting rate.
enum class DepthFormat { d16, d24, d32f, d32f_reversed };
const char *to_string(DepthFormat f);
double z_fight_rate(DepthFormat format, double near_plane, double far_plane, double separation, double depth_range,
                    int samples);

} // namespace vcp

#endif // VCP_MIRROR_STABILITY_H
