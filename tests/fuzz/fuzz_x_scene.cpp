// fuzz_x_scene - vcp::load_x_scene_text (sample/vcp_mirror/scene_x.cpp: the
// .x parser D3DXLoadMeshFromX runs, then frames/meshes split by name, the
// mirror's raw polygons, the shared mirror checks) on mutated .x files (text,
// binary, compressed). Checks:
//  - !ok: a non-empty error naming the file and an empty scene (no partial state);
//  - ok: a mirror of >= 3 finite vertices, every mesh a triangle list whose
//    indices are in range, every vertex position/normal/uv finite.
#include "scene.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

[[noreturn]] void fail(const char *what)
{
    std::fprintf(stderr, "fuzz_x_scene: check failed: %s\n", what);
    std::abort();
}
#define CHECK(cond) \
    do {            \
        if (!(cond)) fail(#cond); \
    } while (0)

bool finite(const D3DXVECTOR3 &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 64 * 1024) return 0; // keep each input fast
    const std::string bytes(reinterpret_cast<const char *>(data), size);
    const vcp::SceneLoad load = vcp::load_x_scene_text("/fuzz/scene.x", bytes);
    if (!load.ok) {
        CHECK(load.error.find("/fuzz/scene.x") != std::string::npos);
        CHECK(load.scene.meshes.empty());
        CHECK(load.scene.mirror.empty());
        return 0;
    }
    CHECK(load.scene.mirror.size() >= 3);
    for (const auto &v : load.scene.mirror) CHECK(finite(v));
    for (const auto &m : load.scene.meshes) {
        CHECK(m.indices.size() % 3 == 0);
        for (uint32_t i : m.indices) CHECK(i < m.vertices.size());
        for (const auto &v : m.vertices) {
            CHECK(finite(v.position));
            CHECK(finite(v.normal));
            CHECK(std::isfinite(v.uv.x) && std::isfinite(v.uv.y));
        }
    }
    return 0;
}
