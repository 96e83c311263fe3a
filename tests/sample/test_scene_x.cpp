// The .x scene loader and the room files (no GL): the checked-in room files
// are room_files' output; the room loaded from room.x is the room loaded from
// room.obj float for float (and the built-in room's geometry); frames'
// transforms are applied; bad .x scenes are refused naming the file.
#include "room_files.h"
#include "scene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace {

const std::string kDir = VCP_ROOM_DATA_DIR; // sample/vcp_mirror/data

std::string slurp(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// One mesh as a triangle soup (what the renderer draws: the vertices of each
// triangle in index order), with its material.
struct Soup {
    vcp::Material material;
    std::vector<vcp::Vertex> corners;
};
std::vector<Soup> soups(const vcp::Scene &s)
{
    std::vector<Soup> out;
    for (const vcp::Mesh &m : s.meshes) {
        Soup p;
        p.material = m.material;
        for (uint32_t i : m.indices) p.corners.push_back(m.vertices.at(i));
        out.push_back(p);
    }
    return out;
}
bool eq(const D3DXVECTOR3 &a, const D3DXVECTOR3 &b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
bool eq(const vcp::Color3 &a, const vcp::Color3 &b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

// "" when the two scenes draw the same floats, else the first difference.
std::string first_difference(const vcp::Scene &a, const vcp::Scene &b, bool materials = true)
{
    const std::vector<Soup> sa = soups(a), sb = soups(b);
    if (sa.size() != sb.size()) return std::to_string(sa.size()) + " vs " + std::to_string(sb.size()) + " meshes";
    for (size_t m = 0; m < sa.size(); ++m) {
        const std::string name = a.meshes[m].name + " / " + b.meshes[m].name;
        if (materials && (!eq(sa[m].material.diffuse, sb[m].material.diffuse) ||
                          !eq(sa[m].material.ambient, sb[m].material.ambient) ||
                          !eq(sa[m].material.emissive, sb[m].material.emissive) ||
                          sa[m].material.texture != sb[m].material.texture))
            return name + ": materials differ";
        if (sa[m].corners.size() != sb[m].corners.size()) return name + ": corner counts differ";
        for (size_t c = 0; c < sa[m].corners.size(); ++c) {
            const vcp::Vertex &p = sa[m].corners[c], &q = sb[m].corners[c];
            if (!eq(p.position, q.position)) return name + ": corner " + std::to_string(c) + " position";
            if (!eq(p.normal, q.normal)) return name + ": corner " + std::to_string(c) + " normal";
            if (p.uv.x != q.uv.x || p.uv.y != q.uv.y) return name + ": corner " + std::to_string(c) + " uv";
        }
    }
    if (a.mirror.size() != b.mirror.size()) return "mirror vertex counts differ";
    for (size_t i = 0; i < a.mirror.size(); ++i)
        if (!eq(a.mirror[i], b.mirror[i])) return "mirror vertex " + std::to_string(i);
    return "";
}

vcp::Scene load_or_fail(const vcp::SceneLoad &l)
{
    EXPECT_TRUE(l.ok) << l.error;
    return l.scene;
}

TEST(RoomFiles, CheckedInFilesAreTheGeneratorsOutput)
{
    const vcp::RoomFiles f = vcp::make_room_files();
    EXPECT_TRUE(slurp(kDir + "/" + vcp::kRoomObj) == f.obj) << "rerun: room_files sample/vcp_mirror/data";
    EXPECT_TRUE(slurp(kDir + "/" + vcp::kRoomMtl) == f.mtl) << "rerun: room_files sample/vcp_mirror/data";
    EXPECT_TRUE(slurp(kDir + "/" + vcp::kRoomX) == f.x) << "rerun: room_files sample/vcp_mirror/data";
    EXPECT_TRUE(slurp(kDir + "/" + vcp::kRoomFloorBmp) == f.floor_bmp) << "rerun: room_files sample/vcp_mirror/data";
    EXPECT_EQ(f.floor_bmp.size(), 54u + 256u * 256u * 3u);
}

// The comparison the render test builds on: both files load to the same
// floats (positions, normals, uv, materials, mirror, camera, light).
// Mutations caught (checked): dropping a frame's FrameTransformMatrix (the
// tests below), the .x loader's ambient = diffuse left out ("ceiling:
// materials differ"). (room_files' normal and vt picks change nothing in
// today's room - its files are the same without them - so no mutation of
// theirs shows here; this test is what would catch a room that needs them.)
TEST(XScene, RoomFromXIsRoomFromObjFloatForFloat)
{
    const vcp::Scene obj = load_or_fail(vcp::load_obj_scene(kDir + "/room.obj"));
    const vcp::Scene x = load_or_fail(vcp::load_x_scene(kDir + "/room.x"));
    EXPECT_EQ(first_difference(obj, x), "");
    EXPECT_TRUE(eq(obj.eye, x.eye) && eq(obj.at, x.at));
    ASSERT_EQ(obj.lights.size(), 1u);
    ASSERT_EQ(x.lights.size(), 1u);
    EXPECT_TRUE(eq(obj.lights[0].position, x.lights[0].position));
    EXPECT_EQ(obj.lights[0].range, x.lights[0].range);
    // The .x scene's meshes are named after the frames (the OBJ's "object/material").
    ASSERT_EQ(x.meshes.size(), 11u);
    EXPECT_EQ(x.meshes[0].name, "floor");
    EXPECT_EQ(x.meshes[10].name, "marker");
    EXPECT_EQ(obj.meshes[10].name, "marker/marker");
    EXPECT_EQ(x.meshes[0].material.texture, kDir + "/room_floor.bmp");
}

// The files are the built-in room: its positions and mirror exactly (the
// frames' matrices are exact), its normals within 2 ulps (re-normalised), uv exactly.
TEST(XScene, RoomFromXIsTheBuiltInRoomsGeometry)
{
    const vcp::Scene x = load_or_fail(vcp::load_x_scene(kDir + "/room.x"));
    const vcp::Scene room = vcp::default_scene();
    const std::vector<Soup> sx = soups(x), sr = soups(room);
    ASSERT_EQ(sx.size(), sr.size());
    for (size_t m = 0; m < sx.size(); ++m) {
        EXPECT_EQ(x.meshes[m].name, room.meshes[m].name);
        EXPECT_TRUE(eq(sx[m].material.diffuse, sr[m].material.diffuse) && eq(sx[m].material.emissive, sr[m].material.emissive));
        ASSERT_EQ(sx[m].corners.size(), sr[m].corners.size()) << room.meshes[m].name;
        for (size_t c = 0; c < sx[m].corners.size(); ++c) {
            const vcp::Vertex &p = sx[m].corners[c], &q = sr[m].corners[c];
            ASSERT_TRUE(eq(p.position, q.position)) << room.meshes[m].name << " corner " << c;
            EXPECT_NEAR(p.normal.x, q.normal.x, 2.5e-7f);
            EXPECT_NEAR(p.normal.y, q.normal.y, 2.5e-7f);
            EXPECT_NEAR(p.normal.z, q.normal.z, 2.5e-7f);
            EXPECT_TRUE(p.uv.x == q.uv.x && p.uv.y == q.uv.y) << room.meshes[m].name << " corner " << c;
        }
    }
    ASSERT_EQ(x.mirror.size(), room.mirror.size());
    for (size_t i = 0; i < x.mirror.size(); ++i) EXPECT_TRUE(eq(x.mirror[i], room.mirror[i])) << i;
}

std::string replaced(std::string s, const std::string &from, const std::string &to)
{
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
}

// The mutation the comparison must catch: a frame's transform dropped (the
// room's scale 2, or one object's quarter turn) loads, but not as the OBJ.
TEST(XScene, ADroppedFrameTransformIsCaught)
{
    const std::string text = slurp(kDir + "/room.x");
    const vcp::Scene obj = load_or_fail(vcp::load_obj_scene(kDir + "/room.obj"));
    const std::string identity = "1.000000,0.000000,0.000000,0.000000,0.000000,1.000000,0.000000,0.000000,0.000000,0.000000,1.000000,0.000000,0.000000,0.000000,0.000000,1.000000;;";
    // The room's own scale: everything half size (the mirror too).
    const vcp::SceneLoad no_scale = vcp::load_x_scene_text(kDir + "/room.x", replaced(text, "2.000000,0.000000,0.000000,0.000000,0.000000,2.000000,0.000000,0.000000,0.000000,0.000000,2.000000,0.000000,0.000000,0.000000,0.000000,1.000000;;", identity));
    ASSERT_TRUE(no_scale.ok) << no_scale.error;
    EXPECT_NE(first_difference(obj, no_scale.scene), "");
    // The ceiling's quarter turn (the second object frame: k = 1).
    const vcp::SceneLoad no_turn = vcp::load_x_scene_text(kDir + "/room.x", replaced(text, "0.000000,0.000000,-1.000000,0.000000,0.000000,1.000000,0.000000,0.000000,1.000000,0.000000,0.000000,0.000000,0.000000,0.000000,0.000000,1.000000;;", identity));
    ASSERT_TRUE(no_turn.ok) << no_turn.error;
    EXPECT_EQ(first_difference(obj, no_turn.scene).rfind("ceiling", 0), 0u) << first_difference(obj, no_turn.scene);
}

const char *kFloor = "xof 0302txt 0032\n"
                     "Frame floor {\n Mesh {\n  4; -2;0;-2;, 2;0;-2;, 2;0;2;, -2;0;2;;\n  1; 4;0,3,2,1;;\n }\n}\n";

TEST(XScene, MirrorIsAFrameOrAMeshNamedMirrorWithItsTransforms)
{
    // A Mesh named "Mirror" (case ignored) at the top level.
    const std::string by_mesh = std::string(kFloor) + "Mesh Mirror {\n 4; 1;0;2;, -1;0;2;, -1;2;2;, 1;2;2;;\n 1; 4;0,1,2,3;;\n}\n";
    vcp::SceneLoad a = vcp::load_x_scene_text("mesh.x", by_mesh);
    ASSERT_TRUE(a.ok) << a.error;
    ASSERT_EQ(a.scene.mirror.size(), 4u);
    EXPECT_TRUE(eq(a.scene.mirror[0], D3DXVECTOR3(1, 0, 2)));
    ASSERT_EQ(a.scene.meshes.size(), 1u);
    EXPECT_EQ(a.scene.meshes[0].name, "floor");
    EXPECT_EQ(a.scene.meshes[0].indices.size(), 6u); // the quad as a fan
    // Without MeshNormals: face normals (also when another Mesh has MeshNormals,
    // where D3DXLoadMeshFromX gives this one zero normals).
    const std::string with_normals = by_mesh + "Mesh post { 3; 0;0;0;, 0;1;0;, 0;0;1;; 1; 3;0,1,2;;\n"
                                               " MeshNormals { 1; -1;0;0;; 1; 3;0,0,0;; } }\n";
    for (const std::string &text : {by_mesh, with_normals}) {
        vcp::SceneLoad l = vcp::load_x_scene_text("normals.x", text);
        ASSERT_TRUE(l.ok) << l.error;
        for (const vcp::Vertex &v : l.scene.meshes[0].vertices) EXPECT_TRUE(eq(v.normal, D3DXVECTOR3(0, 1, 0)));
        if (l.scene.meshes.size() == 2) {
            EXPECT_EQ(l.scene.meshes[1].vertices.size(), 3u); // shared by position/normal, as D3DX does
            EXPECT_TRUE(eq(l.scene.meshes[1].vertices[0].normal, D3DXVECTOR3(-1, 0, 0)));
        }
    }
    // An unnamed Mesh in a Frame "mirror" inside a translated frame: the chain applies.
    const std::string by_frame = std::string(kFloor) +
                                 "Frame back {\n FrameTransformMatrix { 1,0,0,0,0,1,0,0,0,0,1,0,0,0,3,1;; }\n"
                                 " Frame mirror {\n  FrameTransformMatrix { 1,0,0,0,0,1,0,0,0,0,1,0,0,1,0,1;; }\n"
                                 "  Mesh { 4; 1;0;2;, -1;0;2;, -1;2;2;, 1;2;2;; 1; 4;0,1,2,3;; }\n }\n}\n";
    vcp::SceneLoad b = vcp::load_x_scene_text("frame.x", by_frame);
    ASSERT_TRUE(b.ok) << b.error;
    ASSERT_EQ(b.scene.mirror.size(), 4u);
    EXPECT_TRUE(eq(b.scene.mirror[0], D3DXVECTOR3(1, 1, 5))) << b.scene.mirror[0].x << "," << b.scene.mirror[0].y << "," << b.scene.mirror[0].z;
}

TEST(XScene, BadScenesAreRefusedNamingTheFile)
{
    auto refused = [](const std::string &path, const std::string &text, const std::string &says) {
        const vcp::SceneLoad l = vcp::load_x_scene_text(path, text);
        EXPECT_FALSE(l.ok) << path;
        EXPECT_NE(l.error.find("load_x_scene(): " + path + ": "), std::string::npos) << l.error;
        EXPECT_NE(l.error.find(says), std::string::npos) << l.error;
        EXPECT_TRUE(l.scene.meshes.empty() && l.scene.mirror.empty());
    };
    refused("none.x", kFloor, "no Frame or Mesh named 'mirror'");
    refused("cut.x", std::string(kFloor).substr(0, 60), "malformed .x file: cut.x: line ");
    refused("header.x", "xof 0302zip 0032\n", "malformed .x file: header.x");
    refused("empty.x", "xof 0302txt 0032\nFrame a {}\n", "no Mesh with vertices");
    refused("concave.x",
            std::string(kFloor) + "Mesh mirror { 6; 1;0;2;, -1;0;2;, -1;2;2;, 0;2;2;, 0;1;2;, 1;1;2;; 1; 6;0,1,2,3,4,5;; }\n",
            "line 8: Mesh 'mirror' face 0: the 'mirror' polygon is not convex");
    refused("huge.x", std::string(kFloor) + "Mesh mirror { 4; 1e30;0;2;, -1;0;2;, -1;2;2;, 1;2;2;; 1; 4;0,1,2,3;; }\n",
            "not finite or beyond 1e18");
    const vcp::SceneLoad missing = vcp::load_x_scene("/nonexistent/room.x");
    EXPECT_FALSE(missing.ok);
    EXPECT_NE(missing.error.find("/nonexistent/room.x: cannot open the file"), std::string::npos) << missing.error;
}

TEST(XScene, SceneFileDispatchesOnTheExtension)
{
    EXPECT_NE(vcp::load_scene_file("/nonexistent/a.X").error.find("load_x_scene(): "), std::string::npos);
    EXPECT_NE(vcp::load_scene_file("/nonexistent/a.obj").error.find("load_obj_scene(): "), std::string::npos);
    EXPECT_NE(vcp::load_scene_file("/nonexistent/a.xobj").error.find("load_obj_scene(): "), std::string::npos);
}

TEST(RoomFiles, WritesTheFourFilesAtomically)
{
    char tmpl[] = "/tmp/room_files_XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    const std::string dir = tmpl;
    std::string error;
    ASSERT_TRUE(vcp::write_room_files(dir, &error)) << error;
    const vcp::RoomFiles f = vcp::make_room_files();
    EXPECT_TRUE(slurp(dir + "/room.x") == f.x);
    EXPECT_TRUE(slurp(dir + "/room_floor.bmp") == f.floor_bmp);
    // A directory where a file goes: refused, nothing replaced.
    for (const char *n : {"room.obj", "room.mtl", "room.x", "room_floor.bmp"}) std::remove((dir + "/" + n).c_str());
    ASSERT_EQ(::mkdir((dir + "/room.x").c_str(), 0755), 0);
    EXPECT_FALSE(vcp::write_room_files(dir, &error));
    EXPECT_NE(error.find(dir + "/room.x"), std::string::npos) << error;
    ::rmdir((dir + "/room.x").c_str());
    for (const char *n : {"room.obj", "room.mtl", "room.x", "room_floor.bmp"}) std::remove((dir + "/" + n).c_str());
    EXPECT_EQ(::rmdir(dir.c_str()), 0) << "a temporary file was left behind";
}

} // namespace
