// Tests of the scene description, the default room and the OBJ/MTL loader
// (sample/vcp_mirror/scene.h), no GL. Mutations caught are named per test.
#include <gtest/gtest.h>

#include "mirror_camera.h"
#include "scene.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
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

// ---- hostile input ----

// Loads `path` in a forked child (gtest death-test machinery) with a 30 s alarm:
// a loader that blocks on a FIFO or reads /dev/zero forever dies of SIGALRM and
// the test fails instead of hanging. The child exits 0 when the load is refused
// with a message containing `expect` and `name`.
void expect_refused_quickly(const std::string &path, const std::string &expect, const std::string &name)
{
    EXPECT_EXIT(
        {
            alarm(30);
            vcp::SceneLoad r = vcp::load_obj_scene(path);
            const bool good = !r.ok && r.error.find(expect) != std::string::npos &&
                              r.error.find(name) != std::string::npos && r.scene.meshes.empty();
            if (!good) std::fprintf(stderr, "ok=%d error: %s\n", int(r.ok), r.error.c_str());
            _exit(good ? 0 : 1);
        },
        ::testing::ExitedWithCode(0), "")
        << path;
}

// Mutation caught: std::ifstream / tinyobjloader's file reader instead of
// read_regular_file (a FIFO blocks in open, /dev/zero is read until memory runs out).
TEST_F(ObjFiles, InputsThatAreNotRegularFilesAreRefused)
{
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const std::string fifo = (dir_ / "pipe.obj").string();
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    expect_refused_quickly(fifo, "not a regular file (a FIFO)", fifo);
    expect_refused_quickly("/dev/zero", "not a regular file (a character device)", "/dev/zero");
    expect_refused_quickly(dir_.string(), "not a regular file (a directory)", dir_.string());
    // mtllib: the same checks, with the OBJ's line.
    const std::string mtl_fifo = (dir_ / "pipe.mtl").string();
    ASSERT_EQ(mkfifo(mtl_fifo.c_str(), 0600), 0);
    std::string obj = kObj;
    obj.replace(obj.find("mtllib room.mtl"), 15, "# materials\nmtllib pipe.mtl");
    expect_refused_quickly(write("fifo_mtl.obj", obj), "mtllib 'pipe.mtl' (line 2): " + mtl_fifo + ": not a regular file (a FIFO)",
                           "fifo_mtl.obj");
    obj = kObj;
    obj.replace(obj.find("mtllib room.mtl"), 15, "mtllib /dev/zero");
    expect_refused_quickly(write("zero_mtl.obj", obj), "mtllib '/dev/zero' (line 1): /dev/zero: not a regular file",
                           "zero_mtl.obj");
}

// Mutation caught: no size check (the whole sparse file would be read and parsed).
TEST_F(ObjFiles, FilesAboveTheSizeLimitAreRefused)
{
    const std::string big = write("big.obj", "");
    ASSERT_EQ(truncate(big.c_str(), off_t(vcp::kMaxSceneFileBytes + 1)), 0);
    vcp::SceneLoad r = vcp::load_obj_scene(big);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find(big + ": 268435457 bytes, larger than the limit of 268435456"), std::string::npos) << r.error;
    std::string text, error;
    const std::string small = write("small.txt", "0123456789A");
    EXPECT_FALSE(vcp::read_regular_file(small, 10, &text, &error));
    EXPECT_NE(error.find("larger than the limit of 10"), std::string::npos) << error;
    ASSERT_TRUE(vcp::read_regular_file(small, 11, &text, &error)) << error;
    EXPECT_EQ(text, "0123456789A");
    write("room.mtl", kMtl);
    const std::string obj = write("room.obj", kObj);
    // The MTL is read with the same limit: refused when the MTL alone is too big.
    ASSERT_EQ(truncate((dir_ / "room.mtl").c_str(), off_t(vcp::kMaxSceneFileBytes + 1)), 0);
    r = vcp::load_obj_scene(obj);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("mtllib 'room.mtl' (line 1)"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("larger than the limit"), std::string::npos) << r.error;
}

// The OBJ with its mirror face replaced by `mirror_face` (extra vertices appended
// after the 8 of kObj: the first is v 9).
std::string obj_with_mirror(const std::string &extra_vertices, const std::string &mirror_face)
{
    std::string obj = kObj;
    obj.replace(obj.find("vt 0 0\n"), 0, extra_vertices);
    obj.replace(obj.find("f 8 7 6 5"), 9, mirror_face);
    return obj;
}

// A regular n-gon at z = 2 facing -z (clockwise seen from -z = OBJ's order).
std::string ngon(size_t n, std::string *face)
{
    std::string v;
    *face = "f";
    for (size_t i = 0; i < n; ++i) {
        const double a = -2 * M_PI * double(i) / double(n);
        v += "v " + std::to_string(std::cos(a)) + " " + std::to_string(1 + std::sin(a)) + " 2\n";
        *face += " " + std::to_string(9 + i);
    }
    return v;
}

// Mutation caught: without the > 255 check tinyobjloader's 8-bit count cuts a
// 1000-vertex mirror to 232 vertices (1000 mod 256) and it loads "ok" as an arc.
TEST_F(ObjFiles, FacesOfMoreThan255VerticesAreRefusedWithTheLine)
{
    write("room.mtl", kMtl);
    std::string face;
    std::string v = ngon(255, &face);
    vcp::SceneLoad r = vcp::load_obj_scene(write("n255.obj", obj_with_mirror(v, face)));
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.scene.mirror.size(), 255u);
    v = ngon(1000, &face);
    const std::string path = write("n1000.obj", obj_with_mirror(v, face));
    r = vcp::load_obj_scene(path);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find(path + ": line 1020: a face with 1000 vertices (at most 255"), std::string::npos) << r.error;
}

// Mutation caught: tinyobjloader's own number / index parsing (nan -> 0,
// 4294967301 -> 5, "1.5x" -> 1.5, "0x1p3" -> 0), or a scan that skips vn/vt/f.
TEST_F(ObjFiles, NonFiniteNumbersAndBadIndicesAreRefusedWithTheLine)
{
    write("room.mtl", kMtl);
    struct Case {
        std::string from, to, expect;
    } cases[] = {
        {"v 1 1 2", "v 1 nan 2", "line 8: 'nan' is not a finite number (in 'v')"},
        {"v 1 1 2", "v 1 inf 2", "line 8: 'inf' is not a finite number"},
        {"v 1 1 2", "v 1 -INF 2", "line 8: '-INF' is not a finite number"},
        {"v 1 1 2", "v 1 1e999 2", "line 8: '1e999' is not a finite number"},
        {"v 1 1 2", "v 1 1.5x 2", "line 8: '1.5x' is not a finite number"},
        {"v 1 1 2", "v 1 0x1p3 2", "line 8: '0x1p3' is not a finite number"},
        {"v 1 1 2", "v 1 1", "line 8: 'v' wants 3 to 7 numbers, got 2"},
        {"vn 0 1 0", "vn 0 nan 0", "line 14: 'nan' is not a finite number (in 'vn')"},
        {"vn 0 1 0", "vn 0 1", "line 14: 'vn' wants 3 numbers, got 2"},
        {"vt 1 1\n", "vt 1 inf\n", "line 12: 'inf' is not a finite number (in 'vt')"},
        {"f 8 7 6 5", "f 8 7 6 4294967301", "line 20: face vertex index 4294967301 is out of range (8 in the file)"},
        {"f 8 7 6 5", "f 8 7 6 5x", "line 20: face vertex index '5x' is not an integer"},
        {"f 8 7 6 5", "f 8 7 6 0", "line 20: face vertex index 0"},
        {"f 8 7 6 5", "f 8 7 6 -9", "line 20: face vertex index -9 is out of range (8 so far)"},
        {"f 8 7 6 5", "f 8 7 6 5/", "line 20: face vertex '5/' is not"},
        {"f 8 7 6 5", "f 8 7 6 5/1/1/1", "line 20: face vertex '5/1/1/1' is not"},
        {"f 8 7 6 5", "f 8 7 6 5/5", "line 20: face texture coordinate index 5 is out of range (4 in the file)"},
        {"f 8 7 6 5", "f 8 7 6 5//2", "line 20: face normal index 2 is out of range (1 in the file)"},
        {"f 8 7 6 5", "f 8 7", "line 20: a face with 2 vertices (at least 3)"},
        {"o floor", std::string("o fl\0or", 7), "line 15: a NUL byte (not an OBJ text file)"},
    };
    for (const Case &c : cases) {
        std::string obj = kObj;
        ASSERT_NE(obj.find(c.from), std::string::npos) << c.from;
        obj.replace(obj.find(c.from), c.from.size(), c.to);
        const std::string path = write("bad.obj", obj);
        vcp::SceneLoad r = vcp::load_obj_scene(path);
        EXPECT_FALSE(r.ok) << c.to;
        EXPECT_NE(r.error.find(path + ": " + c.expect), std::string::npos) << c.to << " -> " << r.error;
        EXPECT_TRUE(r.scene.meshes.empty() && r.scene.mirror.empty());
    }
    // What stays accepted: relative indices, i/j and i//k, exponents, signs, "1.", ".5",
    // a comment after the numbers of a 'v'.
    std::string obj = kObj;
    obj.replace(obj.find("f 8 7 6 5"), 9, "f -1 -2 -3 -4");
    obj.replace(obj.find("v 1 1 2"), 7, "v +1. .1e1 2.0E+0 # top right");
    obj.replace(obj.find("f 1/1/1 4/4/1 3/3/1 2/2/1"), 25, "f 1/1 4//1 3/3/1 -7/2/-1");
    vcp::SceneLoad r = vcp::load_obj_scene(write("good.obj", obj));
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.scene.mirror.size(), 4u);
    // MTL colours too.
    std::string mtl = kMtl;
    mtl.replace(mtl.find("Kd 0.4 0.5 0.6"), 14, "Kd 0.4 nan 0.6");
    write("room.mtl", mtl);
    const std::string path = write("nan_mtl.obj", kObj);
    r = vcp::load_obj_scene(path);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find(path + ": MTL problem: mtllib 'room.mtl' (line 1): " + (dir_ / "room.mtl").string() +
                           ": line 3: 'nan' is not a finite number (in 'Kd')"),
              std::string::npos)
        << r.error;
}

// Mutation caught: no convexity check (a notched mirror loads "ok" and both
// methods fill the notch alike), or the triangulated mirror's hull taken without
// comparing its area with the faces'.
TEST_F(ObjFiles, ConcaveMirrorsAreRefused)
{
    write("room.mtl", kMtl);
    // An L: 2 x 2 with the top-right 1 x 1 cut out, at z = 2, OBJ order.
    const std::string l_vertices = "v 1 0 2\nv -1 0 2\nv -1 2 2\nv 0 2 2\nv 0 1 2\nv 1 1 2\n";
    std::string path = write("l.obj", obj_with_mirror(l_vertices, "f 9 10 11 12 13 14"));
    vcp::SceneLoad r = vcp::load_obj_scene(path);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find(path + ": line 26: the 'mirror' polygon is not convex"), std::string::npos) << r.error;
    // A pentagram: every turn the same way, but twice round.
    std::string star, face = "f";
    for (int i = 0; i < 5; ++i) {
        const double a = -2 * M_PI * (2 * i) / 5.0;
        star += "v " + std::to_string(std::cos(a)) + " " + std::to_string(1 + std::sin(a)) + " 2\n";
        face += " " + std::to_string(9 + i);
    }
    path = write("star.obj", obj_with_mirror(star, face));
    r = vcp::load_obj_scene(path);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("not convex"), std::string::npos) << r.error;
    // The L as 4 triangles: their hull would fill the notch.
    path = write("l_tris.obj", obj_with_mirror(l_vertices, "f 9 10 14\nf 10 13 14\nf 10 11 13\nf 11 12 13"));
    r = vcp::load_obj_scene(path);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find(path + ": the triangulated 'mirror' is not convex or its faces overlap"), std::string::npos)
        << r.error;
    // A square with a vertex in the middle of an edge is convex.
    r = vcp::load_obj_scene(write("mid.obj", obj_with_mirror("v 0 0 2\n", "f 8 7 6 9 5")));
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.scene.mirror.size(), 5u);
}

// Mutation caught: fan triangulation of concave scene faces (the fan's
// triangles cover the notch), or a wrong winding from the ear clipper.
TEST_F(ObjFiles, ConcaveSceneFacesAreEarClipped)
{
    write("room.mtl", kMtl);
    std::string obj = kObj;
    // The floor quad becomes an L (facing +y): the notch is x > 0, z > 0.
    obj.replace(obj.find("vt 0 0\n"), 0, "v 0 0 2\nv 0 0 0\nv 2 0 0\n");
    obj.replace(obj.find("f 1/1/1 4/4/1 3/3/1 2/2/1"), 25, "f 9 10 11 2 1 4"); // a fan from (0, 0, 2) crosses the notch
    vcp::SceneLoad r = vcp::load_obj_scene(write("l_floor.obj", obj));
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.meshes.size(), 1u);
    const vcp::Mesh &floor = r.scene.meshes[0];
    ASSERT_EQ(floor.indices.size(), 12u);
    expect_clockwise_front_faces(floor);
    double area = 0;
    for (size_t i = 0; i < floor.indices.size(); i += 3) {
        const D3DXVECTOR3 &a = floor.vertices[floor.indices[i]].position, &b = floor.vertices[floor.indices[i + 1]].position,
                          &c = floor.vertices[floor.indices[i + 2]].position;
        D3DXVECTOR3 e1 = b - a, e2 = c - a, n;
        D3DXVec3Cross(&n, &e1, &e2);
        area += D3DXVec3Length(&n) / 2;
        const D3DXVECTOR3 centre = (a + b + c) / 3;
        EXPECT_FALSE(centre.x > 0 && centre.z > 0) << "triangle " << i / 3 << " lies in the notch";
    }
    EXPECT_NEAR(area, 12.0, 1e-5); // 4 x 4 less the 2 x 2 notch
    // A self-intersecting face that no ear clipping can triangulate is refused with its line.
    obj = kObj;
    obj.replace(obj.find("vt 0 0\n"), 0, "v 0 0 3\nv 3 0 1\nv -3 0 1\nv 0 0 -3\nv 1 0 3\n");
    obj.replace(obj.find("f 1/1/1 4/4/1 3/3/1 2/2/1"), 25, "f 9 10 11 12 13 2");
    const std::string path = write("knot.obj", obj);
    r = vcp::load_obj_scene(path);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find(path + ": line 22: a self-intersecting face in 'floor'"), std::string::npos) << r.error;
}

// Mutation caught: the default camera along a vertical normal (cli then fails
// with "--up is parallel to the view direction"), or no size check (a 1e-20
// mirror's camera coincides with its centre: "--eye and --at are the same point").
TEST_F(ObjFiles, HorizontalAndTinyMirrors)
{
    write("room.mtl", kMtl);
    for (const char *face : {"f 9 10 11 12", "f 12 11 10 9"}) { // facing up, facing down
        const std::string obj = obj_with_mirror("v -1 1 1\nv 1 1 1\nv 1 1 3\nv -1 1 3\n", face);
        vcp::SceneLoad r = vcp::load_obj_scene(write("floor_mirror.obj", obj));
        ASSERT_TRUE(r.ok) << r.error;
        vcp::PolygonPlane p = vcp::polygon_plane(r.scene.mirror);
        ASSERT_NEAR(std::fabs(p.normal.y), 1.0, 1e-9);
        D3DXVECTOR3 dir = r.scene.at - r.scene.eye, up(0, 1, 0), side;
        D3DXVec3Normalize(&dir, &dir);
        D3DXVec3Cross(&side, &up, &dir);
        EXPECT_GT(D3DXVec3Length(&side), 0.5f) << face << ": world up far from the view direction";
        vcp::MirrorSetupInput in;
        for (const D3DXVECTOR3 &v : r.scene.mirror) in.mirror.push_back(vcp::to_vec3d(v));
        in.eye = vcp::to_vec3d(r.scene.eye);
        EXPECT_EQ(vcp::compute_mirror_camera(in).status, vcp::MirrorStatus::ok) << face;
    }
    std::string path = write("tiny.obj", obj_with_mirror("v 1e-20 0 2\nv -1e-20 0 2\nv -1e-20 2e-20 2\nv 1e-20 2e-20 2\n",
                                                         "f 9 10 11 12"));
    vcp::SceneLoad r = vcp::load_obj_scene(path);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find(path + ": line 24: mirror too small (size 2.82843e-20, at least 1e-06)"), std::string::npos) << r.error;
    path = write("far.obj", obj_with_mirror("v 100000 0 2\nv 99999.96 0 2\nv 99999.96 0.03 2\nv 100000 0.03 2\n",
                                            "f 9 10 11 12"));
    r = vcp::load_obj_scene(path);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("mirror too small for its distance from the origin"), std::string::npos) << r.error;
}

// The from-memory entry point: the same checks, MTLs from the callback.
TEST(ObjText, FromMemoryWithMtlCallback)
{
    std::vector<std::string> asked;
    auto read = [&asked](const std::string &path, std::string *text, std::string *) {
        asked.push_back(path);
        *text = kMtl;
        return true;
    };
    vcp::SceneLoad r = vcp::load_obj_scene_text("/scenes/room.obj", kObj, read);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(asked.size(), 1u);
    EXPECT_EQ(asked[0], "/scenes/room.mtl");
    EXPECT_EQ(r.scene.meshes[0].material.texture, "/scenes/tiles.png");
    auto refuse = [](const std::string &path, std::string *, std::string *error) {
        *error = path + ": nope";
        return false;
    };
    r = vcp::load_obj_scene_text("/scenes/room.obj", kObj, refuse);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("/scenes/room.obj: MTL problem: mtllib 'room.mtl' (line 1): /scenes/room.mtl: nope"),
              std::string::npos)
        << r.error;
    EXPECT_EQ(vcp::builtin_scene_names(), (std::vector<std::string>{":room", ":floor-mirror", ":tilted-mirror",
                                                                   ":two-mirrors", ":periscope"}));
}

} // namespace
