// room_files.cpp - see room_files.h.
//
// Exactness: both loaders must end with the same floats. Positions: the .x
// holds position * (0.5 * R^-1) (R a rotation by k * 90 degrees: entries 0 and
// +-1), which D3DXLoadMeshFromX multiplies back by R * 2 exactly. Normals: both
// loaders normalise (OBJ: once; .x: on reading, then again after the inverse
// transpose of R * 2, which only permutes, negates and halves), so the normal
// written is one that D3DXVec3Normalize leaves unchanged in the room's frame
// and in the object's (a different summation order), found by normalising the
// room's normal until it is such a fixed point. OBJ's vt is flipped (v' = 1 - v)
// by the loader: the vt written is a float t with 1 - t == v exactly where one
// exists within 4 ulps of 1 - v. Every number is printed with 9 significant
// digits (a float round-trips).
#include "room_files.h"

#include "file_write.h"
#include "scene.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace vcp {
namespace {

std::string f9(float v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", double(v));
    return b;
}

// Row-vector 3x3 rotation about y by k * 90 degrees (D3DXMatrixRotationY's
// layout with cos/sin in {0, +-1}), as exact rows.
struct Rot {
    float m[3][3];
};
Rot rot_y(int k)
{
    static const float c[4] = {1, 0, -1, 0}, s[4] = {0, 1, 0, -1};
    const float co = c[k & 3], si = s[k & 3];
    return Rot{{{co, 0, si == 0 ? 0.0f : -si}, {0, 1, 0}, {si, 0, co}}}; // no -0 in the files
}
D3DXVECTOR3 apply(const D3DXVECTOR3 &v, const Rot &r, float scale = 1)
{
    // One non-zero term per column: exact.
    return D3DXVECTOR3((v.x * r.m[0][0] + v.y * r.m[1][0] + v.z * r.m[2][0]) * scale,
                       (v.x * r.m[0][1] + v.y * r.m[1][1] + v.z * r.m[2][1]) * scale,
                       (v.x * r.m[0][2] + v.y * r.m[1][2] + v.z * r.m[2][2]) * scale);
}

D3DXVECTOR3 normalized(const D3DXVECTOR3 &v)
{
    D3DXVECTOR3 out;
    D3DXVec3Normalize(&out, &v);
    return out;
}
bool same(const D3DXVECTOR3 &a, const D3DXVECTOR3 &b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// inv's inverse (its transpose: a rotation).
D3DXVECTOR3 apply_transposed(const D3DXVECTOR3 &v, const Rot &r)
{
    return D3DXVECTOR3(v.x * r.m[0][0] + v.y * r.m[0][1] + v.z * r.m[0][2],
                       v.x * r.m[1][0] + v.y * r.m[1][1] + v.z * r.m[1][2],
                       v.x * r.m[2][0] + v.y * r.m[2][1] + v.z * r.m[2][2]);
}

// A unit normal near n that D3DXVec3Normalize keeps, in the room's frame and
// rotated into the object's (inv: world -> object).
D3DXVECTOR3 stable_normal(const D3DXVECTOR3 &n, const Rot &inv)
{
    D3DXVECTOR3 u = normalized(n);
    for (int i = 0; i < 16; ++i) {
        const D3DXVECTOR3 local = apply(u, inv), kept = normalized(local);
        if (same(normalized(u), u) && same(kept, local)) return u;
        u = normalized(apply_transposed(kept, inv));
    }
    return u; // none found: the loaders may differ in this normal's last bit
}

// The OBJ vt for a D3D v: t with 1.0f - t == v.
float obj_vt(float v)
{
    const float t0 = 1.0f - v;
    float lo = t0, hi = t0;
    for (int i = 0; i <= 4; ++i) {
        if (1.0f - lo == v) return lo;
        if (1.0f - hi == v) return hi;
        lo = std::nextafter(lo, -INFINITY);
        hi = std::nextafter(hi, INFINITY);
    }
    return t0;
}

// A FrameTransformMatrix body: scale * r (3x3), w column (0,0,0,1). Entries
// are 0, +-1, +-2, written with a decimal point ("2.000000"): assimp 5.2
// reads a comma-separated "2,0" as one number (a decimal comma).
std::string matrix_text(float scale, const Rot &r)
{
    std::string out;
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) {
            const float e = row < 3 && col < 3 ? scale * r.m[row][col] : (row == col ? 1.0f : 0.0f);
            char b[32];
            std::snprintf(b, sizeof b, "%.6f", double(e == 0 ? 0.0f : e));
            out += b;
            out += row == 3 && col == 3 ? ";;" : ",";
        }
    return out;
}

std::string bmp_24(const Texture &t)
{
    const uint32_t row = (t.width * 3 + 3) & ~3u, data = row * t.height, size = 54 + data;
    std::string b(size, '\0');
    auto put16 = [&b](size_t at, uint32_t v) {
        b[at] = char(v & 0xFF);
        b[at + 1] = char((v >> 8) & 0xFF);
    };
    auto put32 = [&](size_t at, uint32_t v) {
        put16(at, v & 0xFFFF);
        put16(at + 2, v >> 16);
    };
    b[0] = 'B';
    b[1] = 'M';
    put32(2, size);
    put32(10, 54);
    put32(14, 40);
    put32(18, t.width);
    put32(22, t.height); // positive: bottom-up rows
    put16(26, 1);
    put16(28, 24);
    put32(34, data);
    put32(38, 2835); // 72 dpi
    put32(42, 2835);
    for (uint32_t y = 0; y < t.height; ++y) {
        const uint8_t *src = &t.rgba[size_t(t.height - 1 - y) * t.width * 4];
        char *dst = &b[54 + size_t(y) * row];
        for (uint32_t x = 0; x < t.width; ++x) {
            dst[3 * x] = char(src[4 * x + 2]);
            dst[3 * x + 1] = char(src[4 * x + 1]);
            dst[3 * x + 2] = char(src[4 * x]);
        }
    }
    return b;
}

} // namespace

RoomFiles make_room_files()
{
    const Scene s = default_scene();
    RoomFiles out;
    const char *kNote = "vcp_mirror's default room (default_scene()), written by room_files: do not edit";
    std::string &obj = out.obj, &mtl = out.mtl, &x = out.x;
    obj = std::string("# ") + kRoomObj + " - " + kNote + "\nmtllib " + kRoomMtl + "\n";
    mtl = std::string("# ") + kRoomMtl + " - " + kNote + "\n";
    x = std::string("xof 0302txt 0032\n// ") + kRoomX + " - " + kNote +
        ".\n// Frame 'room' scales by 2; each object's frame turns it by a multiple of 90 degrees about y.\n\n"
        "Frame room {\n FrameTransformMatrix {\n  " + matrix_text(2, rot_y(0)) + "\n }\n";
    size_t first = 1; // OBJ's next vertex number
    for (size_t i = 0; i <= s.meshes.size(); ++i) {
        const bool is_mirror = i == s.meshes.size();
        Mesh m;
        if (is_mirror) {
            m.name = "mirror";
            for (const D3DXVECTOR3 &p : s.mirror) m.vertices.push_back(Vertex{p, D3DXVECTOR3(0, 0, 0), D3DXVECTOR2(0, 0)});
        } else {
            m = s.meshes[i];
        }
        const int k = int(i % 4);
        const Rot to_local = rot_y(-k); // world -> frame (then halved: the room's scale 2)
        // OBJ
        obj += "\no " + m.name + "\n";
        if (!is_mirror) obj += "usemtl " + m.name + "\n";
        std::vector<D3DXVECTOR3> normals;
        for (const Vertex &v : m.vertices) {
            obj += "v " + f9(v.position.x) + " " + f9(v.position.y) + " " + f9(v.position.z) + "\n";
            normals.push_back(stable_normal(v.normal, to_local));
        }
        if (!is_mirror) {
            for (const Vertex &v : m.vertices) obj += "vt " + f9(v.uv.x) + " " + f9(obj_vt(v.uv.y)) + "\n";
            for (const D3DXVECTOR3 &n : normals) obj += "vn " + f9(n.x) + " " + f9(n.y) + " " + f9(n.z) + "\n";
            for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
                obj += "f";
                for (int c = 0; c < 3; ++c) {
                    const std::string n = std::to_string(first + m.indices[t + c]);
                    obj += " " + n + "/" + n + "/" + n;
                }
                obj += "\n";
            }
            const Material &mt = m.material;
            mtl += "\nnewmtl " + m.name + "\nKa " + f9(mt.ambient.r) + " " + f9(mt.ambient.g) + " " + f9(mt.ambient.b) +
                   "\nKd " + f9(mt.diffuse.r) + " " + f9(mt.diffuse.g) + " " + f9(mt.diffuse.b) + "\nKe " +
                   f9(mt.emissive.r) + " " + f9(mt.emissive.g) + " " + f9(mt.emissive.b) + "\n";
            if (!mt.texture.empty()) mtl += std::string("map_Kd ") + kRoomFloorBmp + "\n";
        } else {
            obj += "f";
            for (size_t c = 0; c < m.vertices.size(); ++c) obj += " " + std::to_string(first + c);
            obj += "\n";
        }
        first += m.vertices.size();

        // .x: the frame's matrix is R (world = local * R * 2).
        const Rot r = rot_y(k);
        x += "\n Frame " + m.name + " {\n  FrameTransformMatrix {\n   " + matrix_text(1, r) + "\n";
        x += "  }\n  Mesh {\n   " + std::to_string(m.vertices.size()) + ";\n";
        for (size_t v = 0; v < m.vertices.size(); ++v) {
            const D3DXVECTOR3 p = apply(m.vertices[v].position, to_local, 0.5f);
            x += "   " + f9(p.x) + ";" + f9(p.y) + ";" + f9(p.z) + (v + 1 < m.vertices.size() ? ";,\n" : ";;\n");
        }
        auto faces = [&]() {
            if (is_mirror) {
                std::string f = "   1;\n   " + std::to_string(m.vertices.size()) + ";";
                for (size_t c = 0; c < m.vertices.size(); ++c)
                    f += std::to_string(c) + (c + 1 < m.vertices.size() ? "," : ";;\n");
                return f;
            }
            std::string f = "   " + std::to_string(m.indices.size() / 3) + ";\n";
            for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
                f += "   3;" + std::to_string(m.indices[t]) + "," + std::to_string(m.indices[t + 1]) + "," +
                     std::to_string(m.indices[t + 2]) + (t + 3 < m.indices.size() ? ";,\n" : ";;\n");
            return f;
        };
        x += faces();
        if (!is_mirror) {
            x += "   MeshNormals {\n   " + std::to_string(normals.size()) + ";\n";
            for (size_t v = 0; v < normals.size(); ++v) {
                const D3DXVECTOR3 n = apply(normals[v], to_local);
                x += "   " + f9(n.x) + ";" + f9(n.y) + ";" + f9(n.z) + (v + 1 < normals.size() ? ";,\n" : ";;\n");
            }
            x += faces() + "   }\n   MeshTextureCoords {\n   " + std::to_string(m.vertices.size()) + ";\n";
            for (size_t v = 0; v < m.vertices.size(); ++v)
                x += "   " + f9(m.vertices[v].uv.x) + ";" + f9(m.vertices[v].uv.y) +
                     (v + 1 < m.vertices.size() ? ";,\n" : ";;\n");
            const Material &mt = m.material;
            x += "   }\n   MeshMaterialList {\n   1;\n   " + std::to_string(m.indices.size() / 3) + ";\n   ";
            for (size_t t = 0; t < m.indices.size() / 3; ++t) x += t + 1 < m.indices.size() / 3 ? "0," : "0;\n";
            x += "    Material " + m.name + "_material {\n     " + f9(mt.diffuse.r) + ";" + f9(mt.diffuse.g) + ";" +
                 f9(mt.diffuse.b) + ";1;;\n     0;\n     0;0;0;;\n     " + f9(mt.emissive.r) + ";" + f9(mt.emissive.g) +
                 ";" + f9(mt.emissive.b) + ";;\n";
            if (!mt.texture.empty()) x += std::string("     TextureFilename {\n      \"") + kRoomFloorBmp + "\";\n     }\n";
            x += "    }\n   }\n";
        }
        x += "  }\n }\n";
    }
    x += "}\n";
    out.floor_bmp = bmp_24(s.textures.at(0));
    return out;
}

bool write_room_files(const std::string &dir, std::string *error)
{
    const RoomFiles f = make_room_files();
    const std::string base = dir.empty() || dir.back() == '/' ? dir : dir + "/";
    return write_file_atomic(base + kRoomObj, f.obj, error) && write_file_atomic(base + kRoomMtl, f.mtl, error) &&
           write_file_atomic(base + kRoomX, f.x, error) && write_file_atomic(base + kRoomFloorBmp, f.floor_bmp, error);
}

} // namespace vcp
