// scene_detail.h - internal to vcp_mirror_core: what the OBJ loader (scene.cpp)
// and the .x loader (scene_x.cpp) share.
#ifndef VCP_MIRROR_SCENE_DETAIL_H
#define VCP_MIRROR_SCENE_DETAIL_H

#include "scene.h"

#include <string>
#include <vector>

namespace vcp {
namespace detail {

// The rest of a loaded scene once its geometry is in `scene.meshes`: the mirror
// polygon from the faces of the objects named "mirror" (one face, or coplanar
// faces that tile their convex outline; start rotated to the virtual camera's
// left-to-right), its checks (degenerate, planar, convex, size; scene.h's
// REFUSES), the default camera (2 mirror sizes in front of it along its
// normal) and one point light above the box lo..hi of all the file's
// positions. mirror_face_lines[k] prefixes messages about face k ("line 14: ").
// Errors read "load_obj_scene(): PATH: ...".
SceneLoad finish_mirror_scene(const std::string &path, Scene scene,
                              const std::vector<std::vector<D3DXVECTOR3>> &mirror_faces,
                              const std::vector<std::string> &mirror_face_lines, const D3DXVECTOR3 &lo,
                              const D3DXVECTOR3 &hi);

} // namespace detail
} // namespace vcp

#endif
