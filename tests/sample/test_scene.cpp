// Tests of the scene description, the default room and the OBJ/MTL loader
// (sample/vcp_mirror/scene.h), no GL. Mutations caught are named per test.
#include <gtest/gtest.h>

#include "mirror_camera.h"
#include "scene.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

const vcp::Mesh *find_mesh(const vcp::Scene &s, const std::string &name)
{
    for (const vcp::Mesh &m : s.meshes)
        if (m.name.rfind(name, 0) == 0) return &m;
    return nullptr;
}

// Every triangle is clockwise seen from its normal's side (D3D front faces).
// Mutation caught: reversing add_grid's index order, or not reversing OBJ winding.
void expect_clockwise_front_faces(const vcp::Mesh &m)
{
    ASSERT_EQ(m.indices.size() % 3, 0u) << m.name;
    for (size_t i = 0; i < m.indices.size(); i += 3) {
        ASSERT_LT(m.indices[i + 2], m.vertices.size());
        const vcp::Vertex &a = m.vertices[m.indices[i]], &b = m.vertices[m.indices[i + 1]],
                          &c = m.vertices[m.indices[i + 2]];
        D3DXVECTOR3 e1 = b.position - a.position, e2 = c.position - a.position, n;
        D3DXVec3Cross(&n, &e1, &e2);
        EXPECT_GT(D3DXVec3Dot(&n, &a.normal), 0.0f) << m.name << " triangle " << i / 3;
    }
}

TEST(DefaultScene, TheArticlesRoom)
{
    vcp::Scene s = vcp::default_scene();
    for (const char *name : {"floor", "walls", "broken_wall", "door", "red_box", "green_column", "blue_pyramid",
                             "marker", "ceiling"})
        EXPECT_NE(find_mesh(s, name), nullptr) << name;
    for (const vcp::Mesh &m : s.meshes) expect_clockwise_front_faces(m);
    ASSERT_EQ(s.mirror.size(), 4u);
    vcp::PolygonPlane p = vcp::polygon_plane(s.mirror);
    ASSERT_TRUE(p.valid && p.planar);
    EXPECT_NEAR(p.normal.z, -1.0, 1e-9) << "the mirror faces the room (-z)";
    float min_y = 1e9f;
    for (const D3DXVECTOR3 &v : s.mirror) min_y = std::min(min_y, v.y);
    EXPECT_EQ(min_y, 0.0f) << "the mirror stands on the floor (the article's Figure 8 tell)";
    // The first edge is the virtual camera's left-to-right: world up x normal = -x.
    EXPECT_LT(s.mirror[1].x, s.mirror[0].x);
    EXPECT_EQ(s.mirror[1].y, s.mirror[0].y);
    // Everything but the wall pieces and floor/ceiling stands in front of the mirror.
    for (const char *name : {"red_box", "green_column", "blue_pyramid", "marker"}) {
        const vcp::Mesh *m = find_mesh(s, name);
        for (const vcp::Vertex &v : m->vertices)
            EXPECT_GT(p.normal.x * v.position.x + p.normal.y * v.position.y + p.normal.z * v.position.z + p.d, 0.0)
                << name;
    }
    ASSERT_FALSE(s.lights.empty());
    // The default camera sees a valid mirror camera.
    vcp::MirrorSetupInput in;
    for (const D3DXVECTOR3 &v : s.mirror) in.mirror.push_back(vcp::to_vec3d(v));
    in.eye = vcp::to_vec3d(s.eye);
    EXPECT_EQ(vcp::compute_mirror_camera(in).status, vcp::MirrorStatus::ok);
    vcp::Mesh mm = vcp::mirror_mesh(s);
    EXPECT_EQ(mm.indices.size(), 6u);
    expect_clockwise_front_faces(mm);
}

// The floor texture's orientation makes a wrong reflection obvious: it equals
// none of its flips, and the floor's v decreases toward the mirror (+z), so the
// tiles' tops point at it. Mutation caught: a symmetric pattern (plain checker),
// or a floor uv with v growing toward +z.
TEST(DefaultScene, FloorTileTextureIsAsymmetricAndOriented)
{
    vcp::Texture t = vcp::make_floor_tile_texture(256);
    ASSERT_EQ(t.width, 256u);
    ASSERT_EQ(t.rgba.size(), 256u * 256u * 4u);
    auto px = [&t](uint32_t x, uint32_t y) { return &t.rgba[(size_t(y) * t.width + x) * 4]; };
    size_t diff_h = 0, diff_v = 0, diff_t = 0;
    for (uint32_t y = 0; y < 256; ++y)
        for (uint32_t x = 0; x < 256; ++x) {
            diff_h += px(x, y)[0] != px(255 - x, y)[0];
            diff_v += px(x, y)[0] != px(x, 255 - y)[0];
            diff_t += px(x, y)[0] != px(y, x)[0];
        }
    EXPECT_GT(diff_h, 2000u);
    EXPECT_GT(diff_v, 2000u);
    EXPECT_GT(diff_t, 2000u);
    EXPECT_EQ(px(5, 5)[0], 220); // red wedge at the top-left of a cell
    vcp::Scene s = vcp::default_scene();
    const vcp::Mesh *floor = find_mesh(s, "floor");
    ASSERT_NE(floor, nullptr);
    EXPECT_EQ(floor->material.texture, "floor_tiles");
    const vcp::Vertex *near_v = nullptr, *far_v = nullptr;
    for (const vcp::Vertex &v : floor->vertices) {
        if (v.position.x != -5 || v.position.y != 0) continue;
        if (!near_v || v.position.z < near_v->position.z) near_v = &v;
        if (!far_v || v.position.z > far_v->position.z) far_v = &v;
    }
    ASSERT_TRUE(near_v && far_v);
    EXPECT_LT(far_v->uv.y, near_v->uv.y);
}

class ObjFiles : public ::testing::Test {
protected:
    void SetUp() override
    {
        static int counter = 0;
        dir_ = fs::temp_directory_path() / ("vcp_scene_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++));
        fs::create_directories(dir_);
    }
    void TearDown() override
    {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    std::string write(const std::string &name, const std::string &text)
    {
        std::ofstream(dir_ / name) << text;
        return (dir_ / name).string();
    }
    fs::path dir_;
};

const char *kMtl = "newmtl tiles\nKa 0.1 0.2 0.3\nKd 0.4 0.5 0.6\nKe 0.7 0.8 0.9\nmap_Kd tiles.png\n"
                   "newmtl glass\nKd 1 1 1\n";
// A floor quad facing +y and a mirror at z = 2 facing -z, in the order whose
// (v1-v0)x(v2-v0) points out of the front (OBJ's CCW front = D3D's CW front).
const char *kObj = "mtllib room.mtl\n"
                   "v -2 0 -2\nv 2 0 -2\nv 2 0 2\nv -2 0 2\n"
                   "v -1 0 2\nv 1 0 2\nv 1 1 2\nv -1 1 2\n"
                   "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                   "vn 0 1 0\n"
                   "o floor\nusemtl tiles\nf 1/1/1 4/4/1 3/3/1 2/2/1\n"
                   "o mirror\nusemtl glass\nf 8 7 6 5\n";

// Mutations caught: flipping an axis on load, not flipping v, reversing
// the winding, ignoring Ke or map_Kd, not resolving map_Kd against the OBJ dir.
TEST_F(ObjFiles, LoadsGeometryMaterialsAndMirror)
{
    write("room.mtl", kMtl);
    vcp::SceneLoad r = vcp::load_obj_scene(write("room.obj", kObj));
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.meshes.size(), 1u);
    const vcp::Mesh &floor = r.scene.meshes[0];
    EXPECT_EQ(floor.material.ambient.g, 0.2f);
    EXPECT_EQ(floor.material.diffuse.b, 0.6f);
    EXPECT_EQ(floor.material.emissive.r, 0.7f);
    EXPECT_EQ(floor.material.texture, (dir_ / "tiles.png").string());
    EXPECT_EQ(floor.indices.size(), 6u);
    expect_clockwise_front_faces(floor);
    for (const vcp::Vertex &v : floor.vertices) {
        EXPECT_EQ(v.normal.y, 1.0f);
        // vt (0,0) belongs to (-2,0,-2): D3D v = 1 - 0 = 1.
        if (v.position.x == -2 && v.position.z == -2) {
            EXPECT_EQ(v.uv.x, 0.0f);
            EXPECT_EQ(v.uv.y, 1.0f);
        }
    }
    ASSERT_EQ(r.scene.mirror.size(), 4u);
    vcp::PolygonPlane p = vcp::polygon_plane(r.scene.mirror);
    EXPECT_NEAR(p.normal.z, -1.0, 1e-9);
    EXPECT_NEAR(p.d, 2.0, 1e-9) << "positions used as they are";
    // First edge along the virtual camera's left-to-right (-x for a -z facing mirror).
    EXPECT_LT(r.scene.mirror[1].x, r.scene.mirror[0].x);
    EXPECT_EQ(r.scene.mirror[1].y, r.scene.mirror[0].y);
}

TEST_F(ObjFiles, TriangulatedConvexMirrorIsAccepted)
{
    write("room.mtl", kMtl);
    std::string obj = kObj;
    obj.replace(obj.find("f 8 7 6 5"), 9, "f 8 7 6\nf 8 6 5");
    vcp::SceneLoad r = vcp::load_obj_scene(write("tri.obj", obj));
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.scene.mirror.size(), 4u);
    EXPECT_NEAR(vcp::polygon_plane(r.scene.mirror).normal.z, -1.0, 1e-9);
}

// Errors name the problem and never return a partial scene.
TEST_F(ObjFiles, ErrorsNameTheProblem)
{
    write("room.mtl", kMtl);
    struct Case {
        std::string obj, expect;
    } cases[] = {
        {std::string(kObj).replace(std::string(kObj).find("o mirror"), 8, "o window"), "no object or group named 'mirror'"},
        {std::string(kObj).replace(std::string(kObj).find("v 1 1 2"), 7, "v 1 1 2.5"), "not planar"},
        {std::string(kObj).replace(std::string(kObj).find("f 8 7 6 5"), 9, "f 8 7 6 9"), "out of range"},
        {std::string(kObj).replace(std::string(kObj).find("f 8 7 6 5"), 9, "f 5 6 5"), "degenerate"},
        {std::string(kObj).replace(std::string(kObj).find("room.mtl"), 8, "none.mtl"), "MTL"},
        // fuzz_obj_loader: 1e97 overflows float to inf; 1e19 is finite but its products are not.
        {std::string(kObj).replace(std::string(kObj).find("v 1 1 2"), 7, "v 1 1e97 2"), "not finite or beyond 1e18"},
        {std::string(kObj).replace(std::string(kObj).find("v 1 1 2"), 7, "v 1 1e19 2"), "not finite or beyond 1e18"},
    };
    int i = 0;
    for (const Case &c : cases) {
        std::string path = write("bad" + std::to_string(i++) + ".obj", c.obj);
        vcp::SceneLoad r = vcp::load_obj_scene(path);
        EXPECT_FALSE(r.ok) << c.expect;
        EXPECT_NE(r.error.find(c.expect), std::string::npos) << r.error;
        EXPECT_NE(r.error.find(path), std::string::npos) << r.error;
        EXPECT_TRUE(r.scene.meshes.empty() && r.scene.mirror.empty());
    }
    vcp::SceneLoad missing = vcp::load_obj_scene((dir_ / "missing.obj").string());
    EXPECT_FALSE(missing.ok);
    EXPECT_NE(missing.error.find("cannot open"), std::string::npos);
}

} // namespace
