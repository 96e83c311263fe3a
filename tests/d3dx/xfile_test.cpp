// The GL-free .x module (d3dx_compat/src/d3dx/xfile.h): the documents and
// expectations of Wine's d3dx9 test_LoadMeshFromX (which pass on Windows), the
// project's own documents (binary, compressed, frames with rotations and
// scales, shared and split normals, templates declared in the file, materials
// by reference), save/load round trips, and broken files.
#include "xfile.h"

#include "peak_rss.h"
#include "xfile_wine_docs.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace d3dx_compat::xfile;
using namespace xfile_wine;

namespace {

Status load(const std::string &text, MeshData *m, const std::string &source = "test.x")
{
    return load_mesh(text.data(), text.size(), source, m);
}

Status load(const std::vector<uint8_t> &bytes, MeshData *m, const std::string &source = "test.x")
{
    return load_mesh(bytes.data(), bytes.size(), source, m);
}

void expect_material(const Material &got, const float diffuse[4], float power, const float specular[4],
                     const float emissive[4], const float ambient[4], const char *texture, int line)
{
    SCOPED_TRACE("material at line " + std::to_string(line));
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(got.diffuse[k], diffuse[k]) << k;
        EXPECT_EQ(got.specular[k], specular[k]) << k;
        EXPECT_EQ(got.emissive[k], emissive[k]) << k;
        EXPECT_EQ(got.ambient[k], ambient[k]) << k;
    }
    EXPECT_EQ(got.power, power);
    EXPECT_EQ(got.has_texture, texture != nullptr);
    if (texture) {
        EXPECT_EQ(got.texture, texture);
    }
}

void expect_default_material(const Material &m, int line)
{
    const float half[4] = {0.5f, 0.5f, 0.5f, 0.0f}, zero[4] = {0, 0, 0, 0};
    expect_material(m, half, 0.0f, half, zero, zero, nullptr, line);
}

void expect_wine_box(const MeshData &m)
{
    ASSERT_EQ(m.fvf, kFvfXyz | kFvfNormal | kFvfDiffuse | kFvfTex1);
    ASSERT_EQ(m.num_vertices(), 24u);
    for (size_t v = 0; v < 24; ++v) {
        SCOPED_TRACE("vertex " + std::to_string(v));
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(m.positions[v * 3 + k], kBoxVertices[v].pos[k]);
            EXPECT_EQ(m.normals[v * 3 + k], kBoxVertices[v].normal[k]);
        }
        EXPECT_EQ(m.colors[v], kBoxVertices[v].diffuse);
        EXPECT_EQ(m.texcoords[v * 2], kBoxVertices[v].uv[0]);
        EXPECT_EQ(m.texcoords[v * 2 + 1], kBoxVertices[v].uv[1]);
    }
    ASSERT_EQ(m.indices, std::vector<uint32_t>(std::begin(kBoxIndices), std::end(kBoxIndices)));
    EXPECT_EQ(m.attributes, (std::vector<uint32_t>{0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1}));
    ASSERT_EQ(m.materials.size(), 2u);
    const float blue[4] = {0, 0, 1, 1}, white[4] = {1, 1, 1, 1}, black1[4] = {0, 0, 0, 1};
    expect_material(m.materials[0], blue, 0.5f, white, black1, black1, nullptr, __LINE__);
    expect_material(m.materials[1], white, 1.0f, white, black1, black1, "texture.jpg", __LINE__);
}

TEST(XFileWine, SimpleMeshHasOnlyPositionsAndTheDefaultMaterial)
{
    MeshData m;
    const Status st = load(kSimple, &m);
    ASSERT_TRUE(st.ok()) << st.message;
    EXPECT_EQ(m.fvf, kFvfXyz);
    EXPECT_EQ(m.positions, (std::vector<float>{0, 0, 0, 0, 1, 0, 1, 1, 0}));
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(m.attributes, (std::vector<uint32_t>{0}));
    ASSERT_EQ(m.materials.size(), 1u);
    expect_default_material(m.materials[0], __LINE__);
}

// Catches: quads not fanned from their first corner, normals matched by index
// instead of by value or duplicates appended in another order, vertex colours
// packed in another byte order or not rounded, Specular/Emissive alpha not 1.
TEST(XFileWine, BoxSplitsVerticesPerNormalAndReadsColorsUvsMaterials)
{
    MeshData m;
    const Status st = load(kBox, &m);
    ASSERT_TRUE(st.ok()) << st.message;
    expect_wine_box(m);
}

// Catches: FrameTransformMatrix applied to meshes before it, or not accumulated.
TEST(XFileWine, FramedMeshesAreMergedWithTheTransformsSoFar)
{
    MeshData m;
    const Status st = load(kFramed, &m);
    ASSERT_TRUE(st.ok()) << st.message;
    EXPECT_EQ(m.fvf, kFvfXyz);
    EXPECT_EQ(m.positions, (std::vector<float>{0, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 2, 0, 1, 2, 2, 1, 2,
                                                0, 0, 5, 0, 1, 5, 3, 1, 5}));
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
    ASSERT_EQ(m.materials.size(), 1u);
    expect_default_material(m.materials[0], __LINE__);
    EXPECT_EQ(m.part_first_face, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(m.part_first_vertex, (std::vector<uint32_t>{0, 3, 6}));
    // Per part: the (unnamed) frame and the chain; the second matrix of the
    // frame applies to the third mesh on top of the first (z 2 + 3).
    EXPECT_EQ(m.part_frames, (std::vector<std::vector<std::string>>{{""}, {""}, {""}}));
    ASSERT_EQ(m.part_transform.size(), 3u);
    EXPECT_EQ(m.part_transform[0][14], 0.0f);
    EXPECT_EQ(m.part_transform[1][14], 2.0f);
    EXPECT_EQ(m.part_transform[2][14], 5.0f);
    EXPECT_EQ(m.part_transform[2][0], 1.0f);
}

// What the sample's scene loader needs from the merged mesh: each part's Mesh
// object, its frames (outermost first) and its matrix chain.
TEST(XFileParts, PartsNameTheirMeshAndFrames)
{
    const std::string text = "xof 0302txt 0032\n"
                             "Frame outer { FrameTransformMatrix { 2,0,0,0,0,2,0,0,0,0,2,0,1,0,0,1;; }\n"
                             " Frame inner { FrameTransformMatrix { 1,0,0,0,0,1,0,0,0,0,1,0,0,3,0,1;; }\n"
                             "  Mesh m1 { 3; 0;0;0;, 0;1;0;, 1;1;0;; 1; 3;0,1,2;; } } }\n"
                             "Mesh top { 3; 0;0;0;, 0;1;0;, 1;1;0;; 1; 3;0,1,2;; }\n";
    Document doc;
    ASSERT_TRUE(parse_xfile(text.data(), text.size(), "parts.x", &doc).ok());
    MeshData m;
    ASSERT_TRUE(build_mesh(doc, &m).ok());
    ASSERT_EQ(m.part_object.size(), 2u);
    EXPECT_EQ(doc.objects[size_t(m.part_object[0])].name, "m1");
    EXPECT_EQ(doc.objects[size_t(m.part_object[1])].name, "top");
    EXPECT_EQ(m.part_frames, (std::vector<std::vector<std::string>>{{"outer", "inner"}, {}}));
    // world = local * inner * outer: (0,1,0) -> (0,4,0) -> (1,8,0).
    EXPECT_EQ(m.part_transform[0][0], 2.0f);
    EXPECT_EQ(m.part_transform[0][12], 1.0f);
    EXPECT_EQ(m.part_transform[0][13], 6.0f);
    EXPECT_EQ(m.positions[4], 8.0f);
    EXPECT_EQ(m.part_transform[1][0], 1.0f);
    EXPECT_EQ(m.part_transform[1][13], 0.0f);
}

TEST(XFileWine, HeaderOnlyFileHasNoMesh)
{
    MeshData m;
    const Status st = load(std::string("xof 0303txt 0032"), &m);
    EXPECT_EQ(st.code, Status::NoMesh);
    EXPECT_NE(st.message.find("test.x"), std::string::npos) << st.message;
}

// ---- Binary and compressed -----------------------------------------------------

struct BinWriter {
    std::vector<uint8_t> b;
    explicit BinWriter(const char *header) : b(header, header + 16) {}
    void u16(uint16_t v) { b.push_back(uint8_t(v)), b.push_back(uint8_t(v >> 8)); }
    void u32(uint32_t v)
    {
        for (int i = 0; i < 4; ++i) b.push_back(uint8_t(v >> (8 * i)));
    }
    void name(const std::string &n)
    {
        u16(1);
        u32(uint32_t(n.size()));
        b.insert(b.end(), n.begin(), n.end());
    }
    void ints(std::initializer_list<uint32_t> v)
    {
        u16(6);
        u32(uint32_t(v.size()));
        for (uint32_t x : v) u32(x);
    }
    void floats(std::initializer_list<double> v, bool doubles = false)
    {
        u16(7);
        u32(uint32_t(v.size()));
        for (double x : v) {
            if (doubles) {
                uint64_t w;
                std::memcpy(&w, &x, 8);
                u32(uint32_t(w));
                u32(uint32_t(w >> 32));
            } else {
                const float f = float(x);
                uint32_t w;
                std::memcpy(&w, &f, 4);
                u32(w);
            }
        }
    }
};

// Wine's simple mesh written by hand in binary tokens, with the integer and
// float lists split differently from the member boundaries, a declared
// template (binary TOKEN_TEMPLATE form) and an object of it as a Mesh child.
std::vector<uint8_t> binary_simple(bool doubles)
{
    BinWriter w(doubles ? "xof 0303bin 0064" : "xof 0303bin 0032");
    // template Extra { <01020304-0506-0708-090A-0B0C0D0E0F10> DWORD n; array FLOAT v[n]; }
    w.u16(31);
    w.name("Extra");
    w.u16(10);
    w.u16(5);
    w.u32(0x01020304);
    w.u16(0x0506);
    w.u16(0x0708);
    for (uint8_t c = 9; c <= 16; ++c) w.b.push_back(c);
    w.u16(41);
    w.name("n");
    w.u16(20);
    w.u16(52);
    w.u16(42);
    w.name("v");
    w.u16(14);
    w.name("n");
    w.u16(15);
    w.u16(20);
    w.u16(11);
    // Mesh { 3; vertices; 1; 3;0,1,2;; Extra { 2; 7.0, 8.0 } }
    w.name("Mesh");
    w.u16(10);
    w.ints({3});
    w.floats({0, 0, 0, 0, 1, 0}, doubles);
    w.floats({1, 1, 0}, doubles);
    w.ints({1, 3, 0});
    w.ints({1, 2});
    w.name("Extra");
    w.u16(10);
    w.ints({2});
    w.floats({7, 8}, doubles);
    w.u16(11);
    w.u16(11);
    return w.b;
}

TEST(XFileBinary, HandWrittenTokensGiveTheSimpleMesh)
{
    for (bool doubles : {false, true}) {
        SCOPED_TRACE(doubles ? "0064" : "0032");
        MeshData m;
        const Status st = load(binary_simple(doubles), &m);
        ASSERT_TRUE(st.ok()) << st.message;
        EXPECT_EQ(m.fvf, kFvfXyz);
        EXPECT_EQ(m.positions, (std::vector<float>{0, 0, 0, 0, 1, 0, 1, 1, 0}));
        EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
    }
}

// MSZIP framing written here with zlib directly (not with mszip_compress):
// blocks of `block` bytes, each deflated with the preceding output as its
// dictionary.
std::vector<uint8_t> mszip(const std::string &header, const std::string &payload, size_t block)
{
    std::vector<uint8_t> out(header.begin(), header.end());
    const uint32_t total = uint32_t(payload.size() + 16);
    for (int i = 0; i < 4; ++i) out.push_back(uint8_t(total >> (8 * i)));
    for (size_t pos = 0; pos < payload.size(); pos += block) {
        const size_t n = std::min(block, payload.size() - pos);
        z_stream zs{};
        EXPECT_EQ(deflateInit2(&zs, 6, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY), Z_OK);
        if (pos) {
            const size_t d = std::min<size_t>(pos, 32768);
            deflateSetDictionary(&zs, reinterpret_cast<const Bytef *>(payload.data() + pos - d), uInt(d));
        }
        std::vector<uint8_t> buf(deflateBound(&zs, uLong(n)) + 16);
        zs.next_in = reinterpret_cast<Bytef *>(const_cast<char *>(payload.data() + pos));
        zs.avail_in = uInt(n);
        zs.next_out = buf.data();
        zs.avail_out = uInt(buf.size());
        EXPECT_EQ(deflate(&zs, Z_FINISH), Z_STREAM_END);
        const size_t c = buf.size() - zs.avail_out;
        deflateEnd(&zs);
        out.push_back(uint8_t(n)), out.push_back(uint8_t(n >> 8));
        out.push_back(uint8_t(c + 2)), out.push_back(uint8_t((c + 2) >> 8));
        out.push_back('C'), out.push_back('K');
        out.insert(out.end(), buf.begin(), buf.begin() + long(c));
    }
    return out;
}

// Catches: each block inflated without the previous output as dictionary (the
// second block's back-references then fail), blocks misframed.
TEST(XFileCompressed, TzipOfTheWineBoxOverSeveralBlocks)
{
    // The box after 40 KB of comments: the mesh lies in the second block and
    // repeats text of the first (back-references across the block boundary).
    std::string payload;
    for (int i = 0; i < 800; ++i) payload += "// Mesh { 8; 0.0; 0.0; 0.0;, padding line " + std::to_string(i % 7) + "\n";
    payload += std::string(kBox + 16);
    ASSERT_GT(payload.size(), 32768u);
    MeshData m;
    const Status st = load(mszip("xof 0303tzip0032", payload, 32768), &m);
    ASSERT_TRUE(st.ok()) << st.message;
    expect_wine_box(m);
}

TEST(XFileCompressed, BzipOfHandWrittenBinary)
{
    const std::vector<uint8_t> bin = binary_simple(false);
    const std::string payload(bin.begin() + 16, bin.end());
    MeshData m;
    const Status st = load(mszip("xof 0303bzip0032", payload, 64), &m);
    ASSERT_TRUE(st.ok()) << st.message;
    EXPECT_EQ(m.positions, (std::vector<float>{0, 0, 0, 0, 1, 0, 1, 1, 0}));
}

// ---- The project's documents --------------------------------------------------

// Frame Outer (translate 10,0,0) { Frame Inner (rotate 90 degrees about z) { Mesh } }.
// D3DX row vectors: world = inner * outer, so (1,0,0) -> (0,1,0) -> (10,1,0);
// the opposite order (outer * inner, as Wine multiplies) gives (0,11,0).
// Normals go through the inverse transpose: a non-uniform scale (2,1,1) turns
// the normal (1,1,0)/sqrt2 into (1,2,0)/sqrt5, the plain matrix into (2,1,0)/sqrt5.
TEST(XFileFrames, NestedTransformsApplyInnerFirstAndNormalsUseTheInverseTranspose)
{
    const std::string doc = R"(xof 0302txt 0032
Frame Outer {
  FrameTransformMatrix { 1,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1;; }
  Frame Inner {
    FrameTransformMatrix { 0,1,0,0, -1,0,0,0, 0,0,1,0, 0,0,0,1;; }
    Mesh { 3; 1;0;0;, 0;1;0;, 0;0;1;; 1; 3;0,1,2;;
      MeshNormals { 1; 1;0;0;; 1; 3;0,0,0;; }
    }
  }
  Frame Scaled {
    FrameTransformMatrix { 2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1;; }
    Mesh { 3; 1;0;0;, 0;1;0;, 0;0;1;; 1; 3;0,1,2;;
      MeshNormals { 1; 1;1;0;; 1; 3;0,0,0;; }
    }
  }
}
)";
    MeshData m;
    const Status st = load(doc, &m);
    ASSERT_TRUE(st.ok()) << st.message;
    ASSERT_EQ(m.num_vertices(), 6u);
    const float eps = 1e-6f;
    EXPECT_NEAR(m.positions[0], 10.0f, eps);
    EXPECT_NEAR(m.positions[1], 1.0f, eps);
    EXPECT_NEAR(m.positions[2], 0.0f, eps);
    EXPECT_NEAR(m.normals[0], 0.0f, eps);
    EXPECT_NEAR(m.normals[1], 1.0f, eps);
    EXPECT_NEAR(m.positions[9], 12.0f, eps);  // (1,0,0) scaled by 2, then the outer translation
    EXPECT_NEAR(m.normals[9], 1.0f / std::sqrt(5.0f), eps);
    EXPECT_NEAR(m.normals[10], 2.0f / std::sqrt(5.0f), eps);
    EXPECT_NEAR(m.normals[11], 0.0f, eps);
}

// Two normal indices with the same value at one position give one vertex;
// an unused position keeps a zero normal; normals are normalised on load.
// Catches: comparing normal indices instead of values, skipping normalisation.
TEST(XFileNormals, SplitOnlyWhereNormalValuesDiffer)
{
    const std::string doc = R"(xof 0303txt 0032
Mesh {
  5; 0;0;0;, 1;0;0;, 1;1;0;, 0;1;0;, 9;9;9;;
  2; 3;0,1,2;, 3;0,2,3;;
  MeshNormals {
    3; 0;0;2;, 0;0;1;, 1;0;0;;
    2; 3;0,0,0;, 3;1,2,1;;
  }
}
)";
    MeshData m;
    const Status st = load(doc, &m);
    ASSERT_TRUE(st.ok()) << st.message;
    // Vertex 0 meets normals 0 and 1 (both (0,0,1) once normalised): one vertex.
    // Vertex 2 meets (0,0,1) then (1,0,0): split into a new vertex 5.
    ASSERT_EQ(m.num_vertices(), 6u);
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 5, 3}));
    EXPECT_EQ(m.normals[2], 1.0f);
    EXPECT_EQ(m.normals[5 * 3 + 0], 1.0f);
    EXPECT_EQ(m.positions[5 * 3 + 0], 1.0f);
    EXPECT_EQ(m.positions[5 * 3 + 1], 1.0f);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.normals[4 * 3 + k], 0.0f);  // position 4 is unused
}

// Materials declared at the top level and referenced by name, a texture name,
// faces sorted by material (stably), a mesh without materials merged with one
// that has them, comments of both kinds, templates declared in the file (also
// redeclaring a standard one), a custom child object the loader ignores,
// names with '.' and '-'.
TEST(XFileDocuments, ReferencesTemplatesCommentsAndMaterialSort)
{
    const std::string doc = R"(xof 0302txt 0064
# a comment
template Vector { <3D82AB5E-62DA-11CF-AB39-0020AF71E433> FLOAT x; FLOAT y; FLOAT z; } // redeclared
template Tag { <11111111-2222-3333-4444-555555555555> DWORD n; array STRING words[n]; }
Material Red { 1;0;0;1;; 8; 0.25;0.25;0.25;; 0.5;0;0;; TextureFilename { "red wall.bmp"; } }
Material Green { 0;1;0;1;; 2; 0;0;0;; 0;0;0;; }
Frame Room.001 {
  Mesh Plain-mesh { 3; 5;5;5;, 6;5;5;, 5;6;5;; 1; 3;0,1,2;; }
  Mesh Walls {
    4; 0;0;0;, 1;0;0;, 1;1;0;, 0;1;0;;
    4; 3;0,1,2;, 3;0,2,3;, 3;1,0,3;, 3;2,1,3;;
    Tag { 2; "a", "b"; }
    MeshMaterialList { 2; 4; 1, 0, 1, 0;; { Red } { Green } }
  }
}
)";
    MeshData m;
    const Status st = load(doc, &m);
    ASSERT_TRUE(st.ok()) << st.message;
    ASSERT_EQ(m.materials.size(), 3u);
    expect_default_material(m.materials[0], __LINE__);  // for the mesh without materials
    const float red[4] = {1, 0, 0, 1}, spec[4] = {0.25f, 0.25f, 0.25f, 1}, em[4] = {0.5f, 0, 0, 1},
                amb[4] = {0, 0, 0, 1};
    expect_material(m.materials[1], red, 8.0f, spec, em, amb, "red wall.bmp", __LINE__);
    EXPECT_EQ(m.materials[2].diffuse[1], 1.0f);
    EXPECT_FALSE(m.materials[2].has_texture);
    // Plain: face 0 (attribute 0). Walls: file faces with materials 1,0,1,0 ->
    // sorted Red(0) faces 1,3 then Green(1) faces 0,2; ids offset by 1.
    EXPECT_EQ(m.attributes, (std::vector<uint32_t>{0, 1, 1, 2, 2}));
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 3, 5, 6, 5, 4, 6, 3, 4, 5, 4, 3, 6}));
}

// ---- Round trips ------------------------------------------------------------------

void expect_same_mesh(const MeshData &a, const MeshData &b)
{
    EXPECT_EQ(a.fvf, b.fvf);
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.colors, b.colors);
    EXPECT_EQ(a.texcoords, b.texcoords);
    EXPECT_EQ(a.indices, b.indices);
    EXPECT_EQ(a.attributes, b.attributes);
    ASSERT_EQ(a.materials.size(), b.materials.size());
    for (size_t i = 0; i < a.materials.size(); ++i) {
        EXPECT_EQ(std::memcmp(a.materials[i].diffuse, b.materials[i].diffuse, 16), 0);
        EXPECT_EQ(std::memcmp(a.materials[i].specular, b.materials[i].specular, 16), 0);
        EXPECT_EQ(std::memcmp(a.materials[i].emissive, b.materials[i].emissive, 16), 0);
        EXPECT_EQ(a.materials[i].power, b.materials[i].power);
        EXPECT_EQ(a.materials[i].texture, b.materials[i].texture);
    }
}

// Catches: floats printed with too few digits, colours not read back to the
// same byte, a format's writer and reader disagreeing on any token.
TEST(XFileRoundTrip, EveryFormatReloadsBitExact)
{
    MeshData box;
    ASSERT_TRUE(load(kBox, &box).ok());
    // Values that need all nine significant digits.
    box.positions[0] = 0.1f;
    box.positions[1] = 1.0f / 3.0f;
    box.texcoords[3] = 123456.789f;
    for (SaveFormat f : {SaveFormat::Text, SaveFormat::Binary, SaveFormat::CompressedText, SaveFormat::CompressedBinary}) {
        SCOPED_TRACE(int(f));
        std::vector<uint8_t> bytes;
        const Status w = write_mesh(box, f, &bytes);
        ASSERT_TRUE(w.ok()) << w.message;
        MeshData back;
        const Status st = load(bytes, &back);
        ASSERT_TRUE(st.ok()) << st.message;
        expect_same_mesh(box, back);
    }
}

TEST(XFileRoundTrip, WriterRefusesInconsistentMeshes)
{
    MeshData box;
    ASSERT_TRUE(load(kBox, &box).ok());
    std::vector<uint8_t> bytes;
    MeshData bad = box;
    bad.indices[4] = 24;
    EXPECT_EQ(write_mesh(bad, SaveFormat::Text, &bytes).code, Status::BadData);
    bad = box;
    bad.attributes[0] = 2;
    EXPECT_EQ(write_mesh(bad, SaveFormat::Binary, &bytes).code, Status::BadData);
    bad = box;
    bad.materials[0].has_texture = true;
    bad.materials[0].texture = "a\"b";
    EXPECT_EQ(write_mesh(bad, SaveFormat::Text, &bytes).code, Status::BadData);
    EXPECT_TRUE(write_mesh(bad, SaveFormat::Binary, &bytes).ok());  // binary strings hold any byte
}

// ---- Bad input -------------------------------------------------------------------

struct BadCase {
    const char *what;
    std::string doc;
    const char *where;  // expected in the message
};

std::string mesh_doc(const std::string &body) { return "xof 0303txt 0032\n" + body; }

TEST(XFileBadInput, EachProblemIsInvalidDataWithFileAndLine)
{
    std::string deep = "xof 0303txt 0032\n";
    for (int i = 0; i < 300; ++i) deep += "Frame {\n";
    for (int i = 0; i < 300; ++i) deep += "}\n";
    const BadCase cases[] = {
        {"empty", "", "not a .x file"},
        {"garbage", "\x89PNG\r\n\x1a\n garbage garbage garbage", "no \"xof \" header"},
        {"wrong version", "xof 0401txt 0032 Mesh {}", "version"},
        {"wrong format", "xof 0303abc 0032 Mesh {}", "format"},
        {"wrong float size", "xof 0303txt 0016 Mesh {}", "float size"},
        {"truncated mesh", mesh_doc("Mesh {\n3;\n0;0;0;,\n1;0;"), "line"},
        {"huge vertex count", mesh_doc("Mesh {\n1000000000;\n0;0;0;;\n1;3;0,0,0;;\n}\n"), "line 3"},
        {"index out of range", mesh_doc("Mesh {\n3; 0;0;0;, 1;0;0;, 0;1;0;;\n1;\n3;0,1,3;;\n}\n"), "line 2"},
        {"two-corner face", mesh_doc("Mesh {\n3; 0;0;0;, 1;0;0;, 0;1;0;;\n1;\n2;0,1;;\n}\n"), "at least 3"},
        {"unknown template", mesh_doc("Mesh {\n3; 0;0;0;, 1;0;0;, 0;1;0;;\n1; 3;0,1,2;;\nBogus { 1; }\n}\n"),
         "line 5: unknown template 'Bogus'"},
        {"unbalanced braces", mesh_doc("Frame {\nMesh {\n3; 0;0;0;, 1;0;0;, 0;1;0;;\n1; 3;0,1,2;;\n}\n"), "not closed"},
        {"extra closing brace", mesh_doc("Mesh {\n3; 0;0;0;, 1;0;0;, 0;1;0;;\n1; 3;0,1,2;;\n}\n}\n"), "line 6"},
        {"NaN written by MSVC", mesh_doc("Mesh {\n3; 0;0;0;, 1.#QNAN0;0;0;, 0;1;0;;\n1; 3;0,1,2;;\n}\n"), "line 3: not a finite"},
        {"infinity", mesh_doc("Mesh {\n3; 0;0;0;, 1e999;0;0;, 0;1;0;;\n1; 3;0,1,2;;\n}\n"), "line 3"},
        {"float out of float range", mesh_doc("Mesh {\n3; 0;0;0;, 1e300;0;0;, 0;1;0;;\n1; 3;0,1,2;;\n}\n"), "line 3"},
        {"float for a count", mesh_doc("Mesh {\n3.5;\n}\n"), "line 3: expected an integer"},
        {"deep nesting", deep, "nested deeper"},
        {"normals for another face count",
         mesh_doc("Mesh {\n3; 0;0;0;, 1;0;0;, 0;1;0;;\n1; 3;0,1,2;;\nMeshNormals { 1; 0;0;1;; 2; 3;0,0,0;, 3;0,0,0;; }\n}\n"),
         "line 5"},
        {"normal index out of range",
         mesh_doc("Mesh {\n3; 0;0;0;, 1;0;0;, 0;1;0;;\n1; 3;0,1,2;;\nMeshNormals { 1; 0;0;1;; 1; 3;0,1,0;; }\n}\n"),
         "uses normal 1 of 1"},
        {"material index out of range",
         mesh_doc("Mesh {\n3; 0;0;0;, 1;0;0;, 0;1;0;;\n1; 3;0,1,2;;\nMeshMaterialList { 1; 1; 1;; Material { 1;1;1;1;; 0; 0;0;0;; 0;0;0;; } }\n}\n"),
         "uses material 1 of 1"},
        {"missing material",
         mesh_doc("Mesh {\n3; 0;0;0;, 1;0;0;, 0;1;0;;\n1; 3;0,1,2;;\nMeshMaterialList { 2; 1; 1;; Material { 1;1;1;1;; 0; 0;0;0;; 0;0;0;; } }\n}\n"),
         "1 Material objects for 2"},
        {"unknown reference", mesh_doc("Frame {\n{ Nowhere }\n}\n"), "line 3: reference to an unknown object 'Nowhere'"},
        {"reference cycle", mesh_doc("Frame Loop {\n{ Loop }\n}\n"), "nested deeper"},
        {"child of a closed template", mesh_doc("Header { 1; 0; 1; Frame { } }\n"), "does not allow"},
        {"vertex color index out of range",
         mesh_doc("Mesh {\n3; 0;0;0;, 1;0;0;, 0;1;0;;\n1; 3;0,1,2;;\nMeshVertexColors { 1; 3; 1;1;1;1;;; }\n}\n"),
         "for vertex 3 of 3"},
        {"unterminated string", mesh_doc("Material { 1;1;1;1;; 0; 0;0;0;; 0;0;0;; TextureFilename { \"abc; } }\n"),
         "unterminated string"},
        {"malformed GUID", mesh_doc("template T { <1234> DWORD a; }\n"), "malformed GUID"},
    };
    for (const BadCase &c : cases) {
        SCOPED_TRACE(c.what);
        MeshData m;
        const Status st = load(c.doc, &m, "broken.x");
        EXPECT_EQ(st.code, Status::BadData) << st.message;
        EXPECT_EQ(st.message.rfind("broken.x: ", 0), 0u) << st.message;
        EXPECT_NE(st.message.find(c.where), std::string::npos) << st.message;
        EXPECT_TRUE(m.positions.empty() && m.indices.empty() && m.materials.empty());
    }
}

TEST(XFileBadInput, BinaryProblemsNameTheByteOffset)
{
    std::vector<uint8_t> good = binary_simple(false);
    struct {
        const char *what;
        std::vector<uint8_t> bytes;
        const char *where;
    } cases[] = {
        {"truncated", std::vector<uint8_t>(good.begin(), good.begin() + 70), "byte "},
        {"list longer than the file", {}, "runs past the end"},
        {"unknown token", {}, "unknown binary token"},
        {"NaN float", {}, "not a finite number"},
    };
    // A float list claiming 2^30 floats, 10 bytes in.
    BinWriter w("xof 0303bin 0032");
    w.name("Mesh");
    w.u16(10);
    w.ints({1000000000});
    w.u16(7);
    w.u32(1u << 30);
    w.u32(0);
    cases[1].bytes = w.b;
    BinWriter u("xof 0303bin 0032");
    u.u16(999);
    cases[2].bytes = u.b;
    BinWriter n("xof 0303bin 0032");
    n.name("Mesh");
    n.u16(10);
    n.ints({1});
    n.u16(7);
    n.u32(3);
    n.u32(0x7FC00000u);
    n.u32(0);
    n.u32(0);
    cases[3].bytes = n.b;
    for (const auto &c : cases) {
        SCOPED_TRACE(c.what);
        MeshData m;
        const Status st = load(c.bytes, &m, "broken.x");
        EXPECT_EQ(st.code, Status::BadData) << st.message;
        EXPECT_NE(st.message.find(c.where), std::string::npos) << st.message;
        EXPECT_NE(st.message.find("byte "), std::string::npos) << st.message;
    }
}

TEST(XFileBadInput, CorruptCompressedData)
{
    std::vector<uint8_t> z = mszip("xof 0303tzip0032", std::string(kBox + 16), 32768);
    std::vector<uint8_t> noCK = z;
    noCK[16 + 4 + 4] = 'X';
    std::vector<uint8_t> flipped = z;
    for (size_t i = 30; i < flipped.size(); i += 7) flipped[i] ^= 0x5A;
    std::vector<uint8_t> sizeLie = z;
    sizeLie[16] = 0xFF;  // total size larger than the blocks hold
    for (const auto *bytes : {&noCK, &flipped, &sizeLie}) {
        MeshData m;
        const Status st = load(*bytes, &m, "broken.x");
        EXPECT_EQ(st.code, Status::BadData) << st.message;
        if (bytes != &flipped) {
            EXPECT_NE(st.message.find("byte "), std::string::npos) << st.message;
        }
    }
}

// Every prefix of a valid text and binary file: no crash, no partial mesh.
TEST(XFileBadInput, EveryTruncationFailsCleanly)
{
    MeshData box;
    ASSERT_TRUE(load(kBox, &box).ok());
    for (SaveFormat f : {SaveFormat::Text, SaveFormat::Binary, SaveFormat::CompressedBinary}) {
        std::vector<uint8_t> bytes;
        ASSERT_TRUE(write_mesh(box, f, &bytes).ok());
        size_t failures = 0;
        for (size_t n = 0; n + 1 < bytes.size(); n += (f == SaveFormat::Text ? 3 : 1)) {
            MeshData m;
            const Status st = load_mesh(bytes.data(), n, "cut.x", &m);
            if (!st.ok()) {
                ++failures;
                EXPECT_TRUE(m.positions.empty());
                EXPECT_FALSE(st.message.empty());
            }
        }
        EXPECT_GT(failures, 0u);
    }
}

// A 100-byte file claiming 10^9 vertices (and one claiming 10^9 faces) is
// refused before anything of that size is allocated: peak memory stays small.
TEST(XFileBadInput, HugeCountsAllocateNothingLarge)
{
    const std::string docs[] = {
        mesh_doc("Mesh {\n1000000000;\n0;0;0;,1;0;0;,0;1;0;;\n1;3;0,1,2;;\n}\n"),
        mesh_doc("Mesh {\n3;\n0;0;0;,1;0;0;,0;1;0;;\n1000000000;3;0,1,2;;\n}\n"),
        mesh_doc("Mesh {\n3;\n0;0;0;,1;0;0;,0;1;0;;\n1;3;0,1,2;;\nMeshNormals { 1000000000; 0;0;1;; 1; 3;0,0,0;; }\n}\n"),
    };
#ifndef D3DX_TEST_UNDER_ASAN
    const long before = d3dx_test::reset_peak_rss_kib();
#endif
    for (const std::string &d : docs) {
        ASSERT_LT(d.size(), 128u);
        MeshData m;
        const Status st = load(d, &m);
        EXPECT_EQ(st.code, Status::BadData) << st.message;
        EXPECT_NE(st.message.find("more than"), std::string::npos) << st.message;
    }
#ifndef D3DX_TEST_UNDER_ASAN
    if (before > 0) {
        EXPECT_LT(d3dx_test::peak_rss_kib() - before, 8 * 1024) << "KiB";
    }
#endif
}

// Frames referencing the previous one twice, 40 levels deep: 2^40 meshes if
// expanded. Refused within the output budget.
TEST(XFileBadInput, ExponentialReferencesAreBounded)
{
    std::string doc = "xof 0303txt 0032\nMesh M0 { 3; 0;0;0;, 1;0;0;, 0;1;0;; 1; 3;0,1,2;; }\n";
    doc += "Frame F0 { { M0 } { M0 } }\n";
    for (int i = 1; i < 40; ++i)
        doc += "Frame F" + std::to_string(i) + " { { F" + std::to_string(i - 1) + " } { F" + std::to_string(i - 1) + " } }\n";
    MeshData m;
    const Status st = load(doc, &m);
    EXPECT_EQ(st.code, Status::BadData);
    EXPECT_NE(st.message.find("references expand"), std::string::npos) << st.message;
}

}  // namespace
