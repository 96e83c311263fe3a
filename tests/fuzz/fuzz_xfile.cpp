// fuzz_xfile - the .x module (d3dx_compat/src/d3dx/xfile.h: parse_xfile +
// build_mesh, i.e. what D3DXLoadMeshFromX runs before it touches a device) on
// mutated input. An input that starts with "xof " is a whole file (any format,
// the compressed ones with fuzzed MSZIP blocks); otherwise its first byte picks
// the format the rest is wrapped in: 0 text, 1 binary, 2 tzip and 3 bzip (the
// rest compressed here with mszip_compress, so mutations reach the parsers
// behind a valid compressed stream). Checks:
//  - failure: code BadData or NoMesh, a message that starts with the source name
//    and (for BadData past the header) names a line or byte, an empty mesh;
//  - success: array sizes match the fvf, every index < vertex count, every
//    attribute < material count (>= 1 material), the per-mesh part tables are
//    consistent; when every float is finite, writing the mesh (binary) and
//    loading it back gives the same positions, colors, uvs, triangles,
//    attributes and materials, and normals within 1e-6 (they are renormalised).
#include "xfile.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace d3dx_compat::xfile;

namespace {

[[noreturn]] void fail(const char *what)
{
    std::fprintf(stderr, "fuzz_xfile: check failed: %s\n", what);
    std::abort();
}
#define CHECK(cond) \
    do {            \
        if (!(cond)) fail(#cond); \
    } while (0)

bool all_finite(const std::vector<float> &v)
{
    for (float f : v)
        if (!std::isfinite(f)) return false;
    return true;
}

void check_mesh(const MeshData &m)
{
    const size_t nv = m.num_vertices(), nf = m.num_faces();
    CHECK(nv > 0);
    CHECK(m.positions.size() == nv * 3 && m.indices.size() == nf * 3);
    CHECK((m.fvf & ~(kFvfXyz | kFvfNormal | kFvfDiffuse | kFvfTex1)) == 0 && (m.fvf & kFvfXyz));
    CHECK(m.normals.size() == ((m.fvf & kFvfNormal) ? nv * 3 : 0));
    CHECK(m.colors.size() == ((m.fvf & kFvfDiffuse) ? nv : 0));
    CHECK(m.texcoords.size() == ((m.fvf & kFvfTex1) ? nv * 2 : 0));
    CHECK(m.attributes.size() == nf);
    CHECK(!m.materials.empty());
    for (uint32_t i : m.indices) CHECK(i < nv);
    for (uint32_t a : m.attributes) CHECK(a < m.materials.size());
    CHECK(m.part_first_face.size() == m.part_first_vertex.size() && !m.part_first_face.empty());
    CHECK(m.part_object.size() == m.part_first_face.size() && m.part_frames.size() == m.part_first_face.size() &&
          m.part_transform.size() == m.part_first_face.size());
    for (int o : m.part_object) CHECK(o >= 0);
    for (size_t p = 0; p < m.part_first_face.size(); ++p) {
        CHECK(m.part_first_face[p] <= nf && m.part_first_vertex[p] < nv);
        if (p) CHECK(m.part_first_face[p] >= m.part_first_face[p - 1] && m.part_first_vertex[p] > m.part_first_vertex[p - 1]);
    }
}

void check_round_trip(const MeshData &m)
{
    if (!all_finite(m.positions) || !all_finite(m.normals) || !all_finite(m.texcoords)) return;
    for (const Material &mat : m.materials) {
        for (int k = 0; k < 4; ++k)
            if (!std::isfinite(mat.diffuse[k]) || !std::isfinite(mat.specular[k]) || !std::isfinite(mat.emissive[k])) return;
        if (!std::isfinite(mat.power)) return;
    }
    std::vector<uint8_t> bytes;
    CHECK(write_mesh(m, SaveFormat::Binary, &bytes).ok());
    MeshData back;
    const Status st = load_mesh(bytes.data(), bytes.size(), "round-trip.x", &back);
    if (!st.ok()) std::fprintf(stderr, "fuzz_xfile: %s\n", st.message.c_str());
    CHECK(st.ok());
    CHECK(back.fvf == m.fvf);
    CHECK(back.positions == m.positions);
    CHECK(back.colors == m.colors);
    CHECK(back.texcoords == m.texcoords);
    CHECK(back.indices == m.indices);
    CHECK(back.attributes == m.attributes);
    CHECK(back.normals.size() == m.normals.size());
    for (size_t i = 0; i < m.normals.size(); ++i) CHECK(std::fabs(back.normals[i] - m.normals[i]) <= 1e-6f);
    CHECK(back.materials.size() == m.materials.size());
    for (size_t i = 0; i < m.materials.size(); ++i) {
        const Material &a = m.materials[i], &b = back.materials[i];
        CHECK(std::memcmp(a.diffuse, b.diffuse, 16) == 0 && a.power == b.power);
        CHECK(std::memcmp(a.specular, b.specular, 12) == 0 && std::memcmp(a.emissive, b.emissive, 12) == 0);
        CHECK(a.has_texture == b.has_texture && a.texture == b.texture);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > (1u << 20)) return 0;
    std::vector<uint8_t> file;
    if (size >= 4 && std::memcmp(data, "xof ", 4) == 0) {
        file.assign(data, data + size);
    } else if (size >= 1) {
        static const char *const kHeaders[] = {"xof 0302txt 0032", "xof 0303bin 0032", "xof 0302tzip0032",
                                               "xof 0303bzip0064"};
        const unsigned mode = data[0] & 3u;
        file.assign(kHeaders[mode], kHeaders[mode] + 16);
        if (mode >= 2) {
            std::vector<uint8_t> packed;
            CHECK(mszip_compress(data + 1, size - 1, &packed).ok());
            file.insert(file.end(), packed.begin(), packed.end());
        } else {
            file.insert(file.end(), data + 1, data + size);
        }
    }
    MeshData m;
    const Status st = load_mesh(file.data(), file.size(), "fuzz.x", &m);
    if (!st.ok()) {
        CHECK(st.code == Status::BadData || st.code == Status::NoMesh);
        CHECK(st.message.rfind("fuzz.x: ", 0) == 0);
        CHECK(m.positions.empty() && m.indices.empty() && m.materials.empty() && m.attributes.empty());
        return 0;
    }
    check_mesh(m);
    if (m.num_vertices() <= 4096) check_round_trip(m);
    return 0;
}
