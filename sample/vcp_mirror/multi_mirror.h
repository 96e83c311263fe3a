// multi_mirror.h - several mirrors and mirrors seen in mirrors (no GL): which
// meshes of a Scene are mirrors, the built-in two-mirror scenes, and the tree
// of reflection passes both methods draw (one node per visible mirror per
// level, each with the virtual camera compute_mirror_camera() gives for it).
//
// THE COMPOSITION. A node at level j (1 = the mirror seen directly) has a
// world transform W (double, world coordinates, row vectors): the product of
// the reflections of its ancestors' virtual mirrors; W = identity at level 1.
// Its virtual mirror is its mirror's polygon x W (winding reversed when det W
// < 0, so that it still faces its reflecting side), and its camera is
// compute_mirror_camera() of that polygon and the REAL camera - the same call,
// the same guards, as the single mirror. Its pass draws the scene with world
// W and that camera; a mirror B drawn in the pass is textured with B's node
// one level down, whose W is this W x reflection(virtual mirror). The stencil
// reference draws the same node's content with world W x reflection(virtual
// mirror) and the real camera.
//
// CULLING. A child exists only if its mirror is not the parent's own, its
// camera is ok (the real eye in front of its virtual mirror: the parent's
// virtual camera sees its front), and its polygon, drawn as the parent's pass
// draws it, is partly in front of the parent's mirror plane and inside the
// parent's frustum (the screen frustum: the parent's pixels, the child's
// rectangle is cropped to them). So the tree grows with what is visible, not
// as N (N-1)^(K-1).
//
// DOES NOT: render (app.cpp does), or handle mirrors that overlap each other
// on screen at one level beyond a far-to-near order (reference method).
#ifndef VCP_MIRROR_MULTI_MIRROR_H
#define VCP_MIRROR_MULTI_MIRROR_H

#include "mirror_camera.h"
#include "scene.h"

#include <string>
#include <vector>

namespace vcp {

// --mirror-depth's range and default: 0 = mirrors show their material, 1 =
// one reflection (other mirrors in it show their material), K = K levels.
constexpr int kMaxMirrorDepth = 8;
constexpr int kDefaultMirrorDepth = 2;
// At most this many reflection passes (nodes) per frame; the deepest levels
// beyond it show the mirror's material (FrameStats says "capped").
constexpr size_t kMaxReflectionPasses = 64;

// The names that make a mesh a mirror besides Scene::mirror: "mirror.NNN"
// (Blender's duplicates, digits) and "mirror_ANYTHING", case-insensitive, as
// any space-separated word of the mesh name before a '/' (the OBJ loader
// names a mesh "group/material"). "mirror" itself is Scene::mirror.
bool is_extra_mirror_name(const std::string &mesh_name);

struct SceneMirror {
    std::string name;                  // "mirror" for Scene::mirror, else the mesh's name
    std::vector<D3DXVECTOR3> polygon;  // convex outline, clockwise from the front, first edge left-to-right
    int mesh = -1;                     // Scene::meshes index (-1: Scene::mirror)
    std::string problem;               // non-empty: not usable as a mirror (drawn as a plain mesh, status says why)
};
// Scene::mirror first, then every mesh whose name is_extra_mirror_name, in
// mesh order. A mesh mirror's polygon is the convex outline of its vertices
// in its plane; it must be planar and its triangles must tile that outline
// (else `problem`). Format independent: any loader that names meshes gets it.
std::vector<SceneMirror> scene_mirrors(const Scene &scene);

// ":two-mirrors": the room with a second mirror "mirror.001" on the front
// wall facing the back mirror (the corridor of reflections). ":periscope": the
// room (hole closed) with two mirrors at 45 degrees to the view, "mirror"
// on the right facing the camera and "mirror.001" on the left facing it, so
// that the camera sees the far room through both.
Scene two_mirrors_scene();
Scene periscope_scene();

// 4x4 row-vector matrices in double.
struct Mat4d {
    double m[4][4];
};
Mat4d mat4d_identity();
Mat4d mat4d_multiply(const Mat4d &a, const Mat4d &b); // a then b
Mat4d mat4d_reflection(const Vec3d &unit_normal, double d); // of the plane n.p + d = 0
Vec3d mat4d_transform(const Vec3d &p, const Mat4d &m);
double mat4d_det3(const Mat4d &m); // of the upper 3x3
// m in setup coordinates (world - origin): T(origin) m T(-origin), rounded to float.
D3DXMATRIX mat4d_to_setup(const Mat4d &m, const Vec3d &origin);

struct ReflectionNode {
    int mirror = 0;           // scene_mirrors() index
    int level = 1;            // 1 = seen directly
    int parent = -1;          // node index, -1 = the real view
    Mat4d world;              // W (see above)
    Mat4d content;            // W x reflection(virtual mirror): the children's W, the reference's world
    std::vector<Vec3d> virtual_mirror; // world coordinates
    MirrorCamera camera;      // compute_mirror_camera(virtual mirror, the real camera); screen: rect cropped to the parent's
    MirrorFootprint footprint; // the virtual mirror on the real screen (setup coordinates)
    std::vector<int> children;
};
struct ReflectionTree {
    std::vector<ReflectionNode> nodes; // breadth first: parents before children, level by level
    std::vector<MirrorCamera> direct;  // per mirror: its level-1 camera (status for the per-frame line)
    std::vector<MirrorFootprint> direct_footprint;
    int depth = 0;
    bool capped = false;               // kMaxReflectionPasses stopped it
    // The child of `node` (-1: the real view) showing `mirror`, or -1.
    int child(int node, int mirror) const;
};
// All passes for this frame. `base` is the real view's setup input (mirror_setup_input:
// camera, frustum, precision, variation - the variation applies to level 1 only);
// `real_view`/`real_projection` the real camera in base's setup coordinates.
ReflectionTree build_reflection_tree(const std::vector<SceneMirror> &mirrors, const MirrorSetupInput &base,
                                     const D3DXMATRIX &real_view, const D3DXMATRIX &real_projection, int depth,
                                     size_t max_nodes = kMaxReflectionPasses);

// Does the polygon (setup coordinates, as drawn) reach in front of `plane`
// (within tolerance) and into the frustum of view x projection (clip space,
// 1e-4 w margin)? Conservative, like MirrorApp::CullReflection.
bool polygon_in_pass(const std::vector<D3DXVECTOR3> &polygon, const D3DXPLANE &plane, const D3DXMATRIX &view,
                     const D3DXMATRIX &projection, double tolerance);

} // namespace vcp

#endif // VCP_MIRROR_MULTI_MIRROR_H
