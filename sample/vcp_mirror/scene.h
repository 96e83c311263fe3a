// scene.h - the plain scene description vcp_mirror draws: meshes, materials,
// the mirror polygon, lights. The default scene is the article's room, built in
// code; load_obj_scene() reads any Wavefront OBJ + MTL (tinyobjloader).
//
// CONVENTIONS: D3D left-handed world, y up; triangle lists wound CLOCKWISE as
// seen from the front (D3D's default D3DCULL_CCW keeps them); texture
// coordinates D3D style, v = 0 at the top row. Vertex layout matches
// D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1. The mirror polygon follows
// mirror_camera.h (clockwise from the reflecting side, first edge = the
// virtual camera's left-to-right).
// DOES NOT: load images (Material::texture names a Scene::textures entry or a
// file path for the renderer), animate, or read OBJ lights/cameras (there are none).
#ifndef VCP_MIRROR_SCENE_H
#define VCP_MIRROR_SCENE_H

#include <d3dx8math.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace vcp {

struct Color3 {
    float r = 0, g = 0, b = 0;
};

struct Vertex { // D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1
    D3DXVECTOR3 position;
    D3DXVECTOR3 normal;
    D3DXVECTOR2 uv; // D3D: v = 0 at the top row
};

struct Material {
    Color3 ambient{1, 1, 1};  // MTL Ka
    Color3 diffuse{1, 1, 1};  // MTL Kd
    Color3 emissive{0, 0, 0}; // MTL Ke
    std::string texture;      // MTL map_Kd: a Scene::textures name, or a file path ("" = none)
    bool texture_wraps = true; // D3DTADDRESS_WRAP (the floor tiles repeat)
};

struct Mesh {
    std::string name;
    Material material;
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices; // triangle list, clockwise front faces
};

struct Texture { // RGBA8, row 0 = top (v = 0)
    std::string name;
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

enum class LightType { point, directional };
struct Light { // maps onto D3DLIGHT8
    LightType type = LightType::point;
    D3DXVECTOR3 position{0, 0, 0};
    D3DXVECTOR3 direction{0, -1, 0};
    Color3 diffuse{1, 1, 1};
    Color3 ambient{0, 0, 0};
    float range = 100;
    float attenuation0 = 1, attenuation1 = 0, attenuation2 = 0;
};

struct Scene {
    std::vector<Mesh> meshes;          // everything but the mirror
    std::vector<D3DXVECTOR3> mirror;   // the mirror polygon (>= 3 vertices, planar)
    std::string mirror_name = "mirror"; // its object/frame name (a scene without a 'mirror' promotes its first mirror.NNN / mirror_*)
    std::vector<Light> lights;
    std::vector<Texture> textures;     // procedural textures, looked up by Material::texture
    Color3 ambient{0.2f, 0.2f, 0.2f};  // D3DRS_AMBIENT
    // A camera that shows the mirror (the defaults of --eye/--at/--fov).
    D3DXVECTOR3 eye{0, 1.7f, -3}, at{0, 1.2f, 5};
    float fov_y_deg = 60;
};

// The floor tile: a checker of 64x64-texel cells, each with an "F" and a red
// corner wedge at its top-left, so a mirrored, flipped or rotated reflection of
// the floor is obvious. v = 0 (row 0) is the top.
Texture make_floor_tile_texture(uint32_t size = 256);

// The article's room: 10 x 3 x 10 m, floor (tiled, v = 0 toward +z), walls,
// ceiling, the back wall z = 5 broken by a 3 x 2.5 m hole with the mirror in it
// (standing on the floor, facing -z), a door on the left wall, a red box, a
// green column, a blue pyramid and a small emissive yellow marker in front of
// the mirror, a point light under the ceiling.
Scene default_scene();

// Variants of the room (the hole in the back wall closed): a 2 x 2 m floor
// mirror (horizontal: the world-up fallback of steps 5 and 10) under the blue
// pyramid, and a free-standing mirror yawed 35 and pitched 15 degrees.
Scene floor_mirror_scene();
Scene tilted_mirror_scene();
// ":room", ":floor-mirror", ":tilted-mirror" -> the scenes above, ":two-mirrors",
// ":periscope" -> multi_mirror.h's (--scene NAME).
bool builtin_scene(const std::string &name, Scene *out);
// Those names, in that order (for messages).
const std::vector<std::string> &builtin_scene_names();

// The mirror as a drawable mesh (fan-triangulated; uv from the polygon's bounding
// rectangle in its own plane; the renderer replaces uv by projective texturing).
Mesh mirror_mesh(const Scene &scene);

// OBJ/MTL import. The mirror is the object or group named "mirror" (one planar,
// convex polygon with >= 3 vertices; a triangulated mirror is accepted when its
// faces tile their convex outline); all other faces are scene geometry (convex
// faces fan-triangulated, concave ones ear-clipped). Positions are used
// as they are, as D3D left-handed world coordinates (no axis flip). Face order
// is kept: OBJ's counter-clockwise front in a right-handed view is D3D's
// clockwise front in a left-handed one ((v1-v0)x(v2-v0) toward the viewer in
// both). OBJ's vt has v = 0 at the bottom, so v becomes 1 - v. Ka, Kd, Ke,
// map_Kd are honoured (map_Kd resolved against the OBJ's directory). The
// mirror polygon's start is rotated so that its first edge runs along the
// virtual camera's left-to-right (world up x normal) as closely as possible. No light
// in OBJ: one point light is placed above the scene. The default camera looks
// at the mirror's centre from 2 mirror sizes in front of it, along its normal;
// for a mirror within 30 degrees of horizontal it is tilted toward -z so that
// world up is not along the view direction.
//
// REFUSES (SceneLoad::error names the file, and the line where there is one):
// an OBJ or MTL that is not a regular file (FIFO, device, directory) or is larger
// than kMaxSceneFileBytes, or holds a NUL byte; a v/vn/vt number that is not a
// plain finite decimal (nan, inf, 0x1p3, 1e999, "1.5x"), a v with fewer than 3
// numbers, a vn without exactly 3, a vt without 1 to 3; a face with fewer than 3 or more
// than kMaxFaceVertices vertices, a face index that is not an integer, is 0, or
// is out of range (positive: beyond the file's count; negative: beyond the
// count so far); a Ka/Kd/Ke that is not finite numbers; a missing or unreadable
// MTL; a concave or self-intersecting mirror; a mirror smaller than
// kMinMirrorSize or than kMinMirrorRelativeSize times its distance from the origin
// (float cannot place the camera); a scene face that is self-intersecting
// (no ear to clip).
constexpr uint64_t kMaxSceneFileBytes = uint64_t(256) << 20; // 256 MiB, OBJ and each MTL
constexpr size_t kMaxFaceVertices = 255;                      // tinyobjloader's 8-bit count
constexpr double kMinMirrorSize = 1e-6;                       // bounding-box diagonal
constexpr double kMinMirrorRelativeSize = 1e-6;               // ... over max |coordinate|
struct SceneLoad {
    bool ok = false;
    std::string error; // names the file and the problem when !ok
    Scene scene;       // empty when !ok (never a partial scene)
};
SceneLoad load_obj_scene(const std::string &path);

// Reads `path` whole: opened O_RDONLY | O_NONBLOCK | O_CLOEXEC (a FIFO does not
// block), refused unless fstat says a regular file of at most `limit` bytes, and
// never more than `limit` bytes read. false + *error ("PATH: why").
bool read_regular_file(const std::string &path, uint64_t limit, std::string *text, std::string *error);

// What a file that is not a regular one is, from its st_mode, for messages:
// "a directory", "a FIFO", "a character device", "a block device", "a socket".
const char *file_kind(mode_t mode);

// The loader on OBJ text in memory: `path` names it in messages and is the base
// of mtllib and map_Kd; each mtllib file (resolved against path's directory)
// comes from read_mtl (load_obj_scene passes read_regular_file with
// kMaxSceneFileBytes; false + *error refuses the scene).
using MtlReader = std::function<bool(const std::string &path, std::string *text, std::string *error)>;
SceneLoad load_obj_scene_text(const std::string &path, const std::string &obj_text, const MtlReader &read_mtl);

// DirectX .x import (text, binary or MSZIP-compressed; the project's .x parser,
// the code D3DXLoadMeshFromX runs, so every Mesh is what D3DXLoadMeshFromX
// would merge: MeshNormals split vertices, polygons as fans, the
// FrameTransformMatrix chain applied). Each Mesh becomes one scene Mesh per
// material, named after the Mesh object, else its innermost Frame. The mirror
// is every Mesh named "mirror" or inside a Frame named "mirror" (case
// ignored), its raw polygons transformed by the frame chain; then as for OBJ
// (the same checks, default camera and light). Materials: faceColor ->
// diffuse and ambient (the DX8 framework's CD3DMesh convention; the format has
// no ambient), emissiveColor -> emissive, TextureFilename resolved against
// the file's directory; specular, power, alpha and MeshVertexColors unused (the
// renderer has no such state). A Mesh without MeshNormals gets face normals,
// without MeshTextureCoords uv (0, 0).
// REFUSES (SceneLoad::error names the file, and the line or byte offset where
// there is one): what read_regular_file refuses, anything D3DXLoadMeshFromX
// refuses (the parser's message), a file without a mesh, without a "mirror",
// non-finite or beyond-1e18 positions, and the mirror problems listed above.
SceneLoad load_x_scene(const std::string &path);
SceneLoad load_x_scene_text(const std::string &path, const std::string &bytes);

// --scene FILE: a name ending in ".x" (case ignored) -> load_x_scene, else load_obj_scene.
SceneLoad load_scene_file(const std::string &path);

} // namespace vcp

#endif // VCP_MIRROR_SCENE_H
