// fuzz_obj_loader - vcp::load_obj_scene_text (sample/vcp_mirror, the strict
// scan + tinyobjloader; load_obj_scene reads the file and calls it) on mutated
// OBJ + MTL text. The input is split at the first line "@@MTL@@": before it is
// the OBJ (named /fuzz/scene.obj), after it the MTL ("mtllib scene.mtl" in the
// OBJ finds it; any other mtllib is refused, as a missing file is). Checks:
//  - !ok: a non-empty error and an empty scene (no partial state);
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
    std::fprintf(stderr, "fuzz_obj_loader: check failed: %s\n", what);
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
    const std::string text(reinterpret_cast<const char *>(data), size);
    const std::string marker = "@@MTL@@\n";
    const size_t at = text.find(marker);
    const std::string obj = at == std::string::npos ? text : text.substr(0, at);
    const std::string mtl = at == std::string::npos ? std::string() : text.substr(at + marker.size());
    const vcp::MtlReader read_mtl = [&mtl](const std::string &path, std::string *out, std::string *error) {
        if (path != "/fuzz/scene.mtl") {
            *error = path + ": no such file";
            return false;
        }
        *out = mtl;
        return true;
    };
    const vcp::SceneLoad load = vcp::load_obj_scene_text("/fuzz/scene.obj", obj, read_mtl);
    if (!load.ok) {
        CHECK(!load.error.empty());
        CHECK(load.scene.meshes.empty());
        CHECK(load.scene.mirror.empty());
        CHECK(load.scene.textures.empty());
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
