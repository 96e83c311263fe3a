// clip_mirror_test.cpp - sample/clip_mirror (an SDK-style program on the
// headless framework) checked against the scene computed independently here,
// in double precision, by ray casting: a ray from the eye through each pixel
// that meets the mirror quad is reflected there (the law of reflection, not
// the sample's D3DXMatrixReflect) and goes on into the room. No clip plane is
// involved: where the picture must show the reflection, the mirror's tinted
// background, the floor or the letters follows from the geometry alone. The
// mesh is read from the sample's own letter_f.x by a reader of this file.
//
// Runs on OSMesa and EGL (EGL skips with the reason where it gives no device).
#include "framework_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

using namespace fwtest;

namespace {

// ---- The sample's scene, stated again (clip_mirror.cpp) ----
struct V3 {
    double x, y, z;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V3 normalize(V3 a) { return a * (1.0 / std::sqrt(dot(a, a))); }

const V3 kEye{1.0, 1.2, -3.6}, kLookAt{-0.25, 0.75, 0.0}, kUp{0.0, 1.0, 0.0};
const double kFovY = 3.14159265358979323846 / 4;
// The mirror: x -0.5 .. 0.5, y 0.35 .. 1.3, z = 0, seen from -z.
const double kMirrorLeft = -0.5, kMirrorRight = 0.5, kMirrorBottom = 0.35, kMirrorTop = 1.3;
const double kMirrorAlpha = 0x40 / 255.0;
const double kMirrorTint[3] = {0xc0, 0xd0, 0xe0};
const V3 kObjectPos{-0.62, 0.0, -0.9};
const double kObjectSpin = 0.6; // rad/s about the letter's own y axis
const V3 kBehindPos{0.35, 0.1, 0.7};
const double kBehindColour[3] = {0.0, 1.0, 1.0};
// The floor: 0.5 tiles over x -2.5 .. 2.5, z -3 .. 0; tile (i, k) counted
// from x = -2.5, z = -3 is light (0x90) when i + k is even, else dark (0x58).
const double kFloorX0 = -2.5, kFloorX1 = 2.5, kFloorZ0 = -3.0, kFloorZ1 = 0.0, kTile = 0.5;
const double kFloorLight = 0x90, kFloorDark = 0x58;
const double kBackground[3] = {0x00, 0x00, 0x60};
// Lighting of the letters: ambient 0x4c plus two directional lights (the
// direction the light travels, and its diffuse level); material ambient =
// diffuse (CD3DMesh, D3DUtil_InitMaterial), no specular, no emissive.
const double kAmbient = 0x4c / 255.0;
const V3 kLightDir[2] = {{-0.4, -0.6, 0.7}, {0.5, -0.5, -0.7}};
const double kLightDiffuse[2] = {0.45, 0.25};

// ---- letter_f.x, read here ----
struct Mesh {
    std::vector<V3> v;
    std::vector<std::array<int, 3>> tri;
    std::vector<int> tri_material;
    std::vector<std::array<double, 3>> material; // diffuse r, g, b
    V3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
};

// Tokens of a text .x file: comments dropped, ';' and ',' as blanks.
std::vector<std::string> x_tokens(const std::string &text)
{
    std::vector<std::string> t;
    std::string cur;
    auto flush = [&] {
        if (!cur.empty()) t.push_back(cur);
        cur.clear();
    };
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if ((c == '/' && i + 1 < text.size() && text[i + 1] == '/') || c == '#') {
            while (i < text.size() && text[i] != '\n') ++i;
            flush();
        } else if (c == ';' || c == ',' || std::isspace(static_cast<unsigned char>(c))) {
            flush();
        } else if (c == '{' || c == '}') {
            flush();
            t.push_back(std::string(1, c));
        } else {
            cur += c;
        }
    }
    flush();
    return t;
}

bool read_letter_mesh(const std::string &path, Mesh *m, std::string *why)
{
    const std::vector<std::string> t = x_tokens(read_text(path));
    size_t i = 0;
    auto find = [&](const char *word) {
        while (i < t.size() && t[i] != word) ++i;
        while (i < t.size() && t[i] != "{") ++i;
        return i++ < t.size();
    };
    auto num = [&]() { return i < t.size() ? std::strtod(t[i++].c_str(), nullptr) : 0.0; };
    if (t.empty() || t[0].compare(0, 3, "xof") != 0) return *why = path + ": not a text .x file", false;
    if (!find("Mesh")) return *why = "no Mesh", false;
    const int nv = static_cast<int>(num());
    for (int k = 0; k < nv; ++k) {
        V3 p;
        p.x = num();
        p.y = num();
        p.z = num();
        m->v.push_back(p);
        m->lo = {std::min(m->lo.x, p.x), std::min(m->lo.y, p.y), std::min(m->lo.z, p.z)};
        m->hi = {std::max(m->hi.x, p.x), std::max(m->hi.y, p.y), std::max(m->hi.z, p.z)};
    }
    const int nf = static_cast<int>(num());
    for (int k = 0; k < nf; ++k) {
        const int n = static_cast<int>(num());
        std::vector<int> idx;
        for (int j = 0; j < n; ++j) idx.push_back(static_cast<int>(num()));
        for (int j = 1; j + 1 < n; ++j) { // fans
            m->tri.push_back({idx[0], idx[j], idx[j + 1]});
            m->tri_material.push_back(k); // face index for now
        }
    }
    if (!find("MeshMaterialList")) return *why = "no MeshMaterialList", false;
    const int nm = static_cast<int>(num());
    const int nfi = static_cast<int>(num());
    std::vector<int> face_mat;
    for (int k = 0; k < nfi; ++k) face_mat.push_back(static_cast<int>(num()));
    for (int k = 0; k < nm; ++k) {
        if (!find("Material")) return *why = "missing Material", false;
        m->material.push_back({num(), num(), num()});
    }
    for (int &fm : m->tri_material) {
        fm = face_mat.empty() ? 0 : face_mat[std::min<size_t>(fm, face_mat.size() - 1)];
        if (fm < 0 || fm >= nm) return *why = "material index out of range", false;
    }
    if (nv < 3 || m->tri.empty()) return *why = "empty mesh", false;
    return true;
}

// ---- The ray caster ----
enum Object { kNone = 0, kLetter = 1, kBehind = 2, kFloor = 3 };
struct Hit {
    double t = 1e30;
    int object = kNone;
    int material = 0; // the letter's material, or the floor tile's parity
    V3 normal{0, 0, 0}; // a letter's face normal, world space
};

// Möller-Trumbore, both sides; t > 1e-9.
bool hit_triangle(V3 o, V3 d, V3 a, V3 b, V3 c, double *t)
{
    const V3 e1 = b - a, e2 = c - a, p = cross(d, e2);
    const double det = dot(e1, p);
    if (std::fabs(det) < 1e-14) return false;
    const double inv = 1.0 / det;
    const V3 s = o - a;
    const double u = dot(s, p) * inv;
    if (u < 0 || u > 1) return false;
    const V3 q = cross(s, e1);
    const double v = dot(d, q) * inv;
    if (v < 0 || u + v > 1) return false;
    *t = dot(e2, q) * inv;
    return *t > 1e-9;
}

struct Scene {
    Mesh mesh;
    double angle = 0; // the letter's rotation about y

    // The letter at pos turned by a (the sample: RotationY(a) * Translation(pos)).
    void hit_letter(V3 o, V3 d, V3 pos, double a, int object, Hit *best) const
    {
        const double c = std::cos(a), s = std::sin(a);
        // World from object: x' = x c + z s, z' = -x s + z c (row vectors, D3DX's RotationY); invert.
        auto to_object = [&](V3 w) { return V3{w.x * c - w.z * s, w.y, w.x * s + w.z * c}; };
        const V3 oo = to_object(o - pos), od = to_object(d);
        auto to_world = [&](V3 v) { return V3{v.x * c + v.z * s, v.y, -v.x * s + v.z * c}; };
        // Bounding box first.
        double t0 = 0, t1 = 1e30;
        const double lo[3] = {mesh.lo.x, mesh.lo.y, mesh.lo.z}, hi[3] = {mesh.hi.x, mesh.hi.y, mesh.hi.z};
        const double op[3] = {oo.x, oo.y, oo.z}, dp[3] = {od.x, od.y, od.z};
        for (int k = 0; k < 3; ++k) {
            if (std::fabs(dp[k]) < 1e-15) {
                if (op[k] < lo[k] || op[k] > hi[k]) return;
                continue;
            }
            double a0 = (lo[k] - op[k]) / dp[k], a1 = (hi[k] - op[k]) / dp[k];
            if (a0 > a1) std::swap(a0, a1);
            t0 = std::max(t0, a0);
            t1 = std::min(t1, a1);
        }
        if (t0 > t1 || t0 > best->t) return; // misses the box, or enters it beyond the nearest hit
        for (size_t k = 0; k < mesh.tri.size(); ++k) {
            double t;
            if (hit_triangle(oo, od, mesh.v[mesh.tri[k][0]], mesh.v[mesh.tri[k][1]], mesh.v[mesh.tri[k][2]], &t) &&
                t < best->t) {
                best->t = t;
                best->object = object;
                best->material = object == kLetter ? mesh.tri_material[k] : 0;
                // Faces are clockwise seen from outside: (b - a) x (c - a) points out.
                const V3 a0 = mesh.v[mesh.tri[k][0]];
                best->normal = to_world(normalize(cross(mesh.v[mesh.tri[k][1]] - a0, mesh.v[mesh.tri[k][2]] - a0)));
            }
        }
    }

    void hit_floor(V3 o, V3 d, Hit *best) const
    {
        if (std::fabs(d.y) < 1e-15) return;
        const double t = -o.y / d.y;
        if (t <= 1e-9 || t >= best->t) return;
        const V3 p = o + d * t;
        if (p.x < kFloorX0 || p.x > kFloorX1 || p.z < kFloorZ0 || p.z > kFloorZ1) return;
        const int i = static_cast<int>(std::floor((p.x - kFloorX0) / kTile));
        const int k = static_cast<int>(std::floor((p.z - kFloorZ0) / kTile));
        best->t = t;
        best->object = kFloor;
        best->material = (i + k) & 1;
    }

    // What the room shows along a ray (the mirror not included).
    Hit room(V3 o, V3 d, bool with_behind) const
    {
        Hit h;
        hit_floor(o, d, &h);
        hit_letter(o, d, kObjectPos, angle, kLetter, &h);
        if (with_behind) hit_letter(o, d, kBehindPos, 0.0, kBehind, &h);
        return h;
    }
};

// What one pixel must show.
struct Sample {
    Hit hit;            // what is seen (in the mirror when via_mirror)
    bool via_mirror = false;
    // For the clip-plane checks: where the ray meets the mirror's plane, and
    // what the unclipped reflected room (or the reflected object behind the
    // mirror) would put there.
    double mx = 0, my = 0; // the ray's point in the plane z = 0
    bool plane_ahead = false;
    Hit reflected_unclipped;  // the reflected room beyond the mirror's plane
    Hit behind_reflected;     // the reflection of the object behind the mirror, in front of it
    double t_mirror_plane = 0;
};

struct Camera {
    V3 xaxis, yaxis, zaxis;
    double tan_half, aspect;
    unsigned w, h;
    Camera(unsigned width, unsigned height) : w(width), h(height)
    {
        zaxis = normalize(kLookAt - kEye);
        xaxis = normalize(cross(kUp, zaxis));
        yaxis = cross(zaxis, xaxis);
        tan_half = std::tan(kFovY / 2);
        aspect = static_cast<double>(w) / h;
    }
    V3 ray(double sx, double sy) const // screen position in pixels, y down
    {
        const double nx = sx / w * 2 - 1, ny = 1 - sy / h * 2;
        return normalize(zaxis + xaxis * (nx * tan_half * aspect) + yaxis * (ny * tan_half));
    }
};

Sample cast(const Scene &scene, const Camera &cam, double sx, double sy)
{
    Sample s;
    const V3 d = cam.ray(sx, sy);
    const Hit direct = scene.room(kEye, d, true);
    if (d.z > 0) {
        const double t = -kEye.z / d.z;
        const V3 p = kEye + d * t;
        s.plane_ahead = true;
        s.mx = p.x;
        s.my = p.y;
        s.t_mirror_plane = t;
        const V3 r{d.x, d.y, -d.z}; // the law of reflection at a mirror facing -z
        Hit beyond = scene.room(p, r, false);
        if (beyond.object != kNone) beyond.t += t;
        s.reflected_unclipped = beyond;
        // The object behind the mirror, reflected: the eye's ray against the room mirrored in z = 0.
        const V3 eye_m{kEye.x, kEye.y, -kEye.z}, d_m{d.x, d.y, -d.z};
        Hit b;
        scene.hit_letter(eye_m, d_m, kBehindPos, 0.0, kBehind, &b);
        s.behind_reflected = b;
        const bool in_mirror = p.x > kMirrorLeft && p.x < kMirrorRight && p.y > kMirrorBottom && p.y < kMirrorTop;
        if (in_mirror && t < direct.t) {
            s.via_mirror = true;
            s.hit = beyond;
            return s;
        }
    }
    s.hit = direct;
    return s;
}

// ---- Colour expectations ----
const double *material_colour(const Scene &scene, const Hit &h, double tmp[3])
{
    if (h.object == kLetter) {
        for (int i = 0; i < 3; ++i) tmp[i] = scene.mesh.material[h.material][i];
        return tmp;
    }
    return kBehindColour;
}

// Does pixel p show what s says? A letter's colour is k * material, k the
// lighting of the face computed here (in the mirror the same as for the face
// itself: the reflection keeps the angles between normals and lights). The
// floor and the background are exact. The mirror blends its tint over the
// reflection.
bool matches(const Scene &scene, const Sample &s, const unsigned char *p, std::string *why)
{
    double q[3];
    for (int i = 0; i < 3; ++i)
        q[i] = s.via_mirror ? (p[i] - kMirrorAlpha * kMirrorTint[i]) / (1 - kMirrorAlpha) : p[i];
    const double tol = s.via_mirror ? 7.0 : 3.0;
    char buf[160];
    std::snprintf(buf, sizeof buf, "pixel (%u, %u, %u), unblended (%.0f, %.0f, %.0f)", p[0], p[1], p[2], q[0], q[1],
                  q[2]);
    *why = buf;
    if (s.hit.object == kNone || s.hit.object == kFloor) {
        double want[3];
        for (int i = 0; i < 3; ++i)
            want[i] = s.hit.object == kNone ? kBackground[i] : (s.hit.material ? kFloorDark : kFloorLight);
        for (int i = 0; i < 3; ++i)
            if (std::fabs(q[i] - want[i]) > tol) return false;
        return true;
    }
    double tmp[3];
    const double *c = material_colour(scene, s.hit, tmp);
    double k = kAmbient;
    for (int l = 0; l < 2; ++l)
        k += kLightDiffuse[l] * std::max(0.0, -dot(s.hit.normal, normalize(kLightDir[l])));
    for (int i = 0; i < 3; ++i)
        if (std::fabs(q[i] - k * 255.0 * c[i]) > tol) return false;
    return true;
}

std::string describe(const Sample &s)
{
    static const char *const names[] = {"background", "letter", "letter behind the mirror", "floor"};
    std::string d = std::string(s.via_mirror ? "in the mirror: " : "") + names[s.hit.object];
    if (s.hit.object == kLetter) d += " material " + std::to_string(s.hit.material);
    return d;
}

bool same_class(const Sample &a, const Sample &b)
{
    return a.via_mirror == b.via_mirror && a.hit.object == b.hit.object && a.hit.material == b.hit.material;
}

// Everything one frame is checked for, and the counts that show the frame
// exercises each clip plane.
struct FrameCheck {
    unsigned decisive = 0, mismatches = 0;
    unsigned letter_in_mirror = 0, green_back_in_mirror = 0;
    unsigned beyond_edge[4] = {0, 0, 0, 0}; // left, top, right, bottom
    unsigned behind_in_front = 0;
    unsigned text_ink = 0;
    std::string first_mismatches;
};

FrameCheck check_frame(const Scene &scene, const Image &img)
{
    FrameCheck fc;
    const Camera cam(img.width, img.height);
    std::vector<Sample> samples(static_cast<size_t>(img.width) * img.height);
    for (unsigned y = 0; y < img.height; ++y)
        for (unsigned x = 0; x < img.width; ++x) // D3D8's pixel centres: integer screen coordinates
            samples[y * img.width + x] = cast(scene, cam, x, y);
    const int r = 2; // a pixel is decided when its 5 x 5 neighbourhood agrees
    // The statistics (two lines of 12-point text from the top) cover rows 0 .. 39.
    const unsigned text_rows = 40;
    for (unsigned y = 0; y < text_rows && y < img.height; ++y)
        for (unsigned x = 0; x < img.width; ++x) {
            const unsigned char *p = img.at(x, y);
            fc.text_ink += p[0] > 200 && p[1] > 200 && p[2] < 120; // the yellow text
        }
    for (unsigned y = text_rows + r; y + r < img.height; ++y)
        for (unsigned x = r; x + r < img.width; ++x) {
            const Sample &s = samples[y * img.width + x];
            bool uniform = true;
            for (int dy = -r; dy <= r && uniform; ++dy)
                for (int dx = -r; dx <= r && uniform; ++dx)
                    uniform = same_class(s, samples[(y + dy) * img.width + (x + dx)]);
            if (!uniform) continue;
            ++fc.decisive;
            std::string why;
            if (!matches(scene, s, img.at(x, y), &why)) {
                if (++fc.mismatches <= 8)
                    fc.first_mismatches += "  (" + std::to_string(x) + ", " + std::to_string(y) + ") must show " +
                                           describe(s) + ": " + why + "\n";
            }
            if (s.via_mirror && s.hit.object == kLetter) {
                ++fc.letter_in_mirror;
                // The letter's green back (material 1): with the wrong faces
                // culled the mirror would show the far side, its red front.
                fc.green_back_in_mirror += s.hit.material == 1;
            }
            // Outside the mirror, where the reflected room would be seen if a
            // clip plane were missing, and would differ from what is there.
            if (!s.via_mirror && s.plane_ahead && s.reflected_unclipped.object != kNone &&
                s.reflected_unclipped.t < s.hit.t) {
                const bool differs = s.hit.object != s.reflected_unclipped.object ||
                                     s.hit.material != s.reflected_unclipped.material ||
                                     s.hit.object == kLetter;
                if (differs) {
                    fc.beyond_edge[0] += s.mx < kMirrorLeft;
                    fc.beyond_edge[1] += s.my > kMirrorTop;
                    fc.beyond_edge[2] += s.mx > kMirrorRight;
                    fc.beyond_edge[3] += s.my < kMirrorBottom;
                }
            }
            // In the mirror, where the reflection of the letter behind it
            // would stand in front of the mirror without the mirror's plane.
            if (s.via_mirror && s.behind_reflected.object == kBehind && s.behind_reflected.t < s.t_mirror_plane)
                ++fc.behind_in_front;
        }
    return fc;
}

// ---- Running the sample ----
class ClipMirror : public ::testing::TestWithParam<const char *>
{
protected:
    TempDir tmp;
    std::string skip_reason;

    RunResult run(std::vector<std::string> args, const std::string &media_dir)
    {
        args.insert(args.begin(), {"--backend", GetParam()});
        RunResult r = run_app(tmp.path, args, "D3DX_COMPAT_MEDIA_PATH=" + shell_quote(media_dir));
        if (r.exit_code != 0 && r.err.find("CreateDevice failed") != std::string::npos) skip_reason = r.err;
        return r;
    }
};

#define SKIP_IF_NO_DEVICE()                                                                    \
    do {                                                                                       \
        if (!skip_reason.empty()) GTEST_SKIP() << GetParam() << ": no device: " << skip_reason; \
    } while (0)

// Frames 0 and 2 (the letter turned by 0 and 0.6 rad) against the ray-cast
// scene: every pixel whose 5 x 5 neighbourhood shows one thing must show it
// (the reflection where the mirror shows the letter or the floor, cut exactly
// at the mirror's edges; the mirror's tinted background; the letters, the
// floor and the background outside it), and the stats text is drawn.
// Mutations caught (each applied to clip_mirror.cpp and seen to fail here):
//  - a clip plane with its sign flipped (any of the four edges: the whole
//    reflection disappears) or the mirror's plane not negated (the same);
//  - an edge plane missing (CLIPPLANEENABLE without one of bits 0..3): the
//    reflected letter or floor shows beyond that edge - beyond_edge counts
//    that each edge has such pixels;
//  - the mirror's plane missing (bit 4): the reflection of the letter behind
//    the mirror stands in front of it (behind_in_front counts those pixels);
//  - the reflection matrix not applied: nothing in the mirror;
//  - the cull mode not swapped: the letter's far side (red front) shows in
//    the mirror where its green back must;
//  - the mirror drawn without writing depth: the letter behind it shows through;
//  - the lights' directions not reflected for the mirror pass: the letter's
//    back, lit by the fill light, would be lit by the key light;
//  - the statistics not drawn (text_ink).
TEST_P(ClipMirror, PictureMatchesRayTracedReflection)
{
    Scene scene;
    std::string why;
    ASSERT_TRUE(read_letter_mesh(std::string(CLIP_MIRROR_MEDIA) + "/letter_f.x", &scene.mesh, &why)) << why;
    ASSERT_EQ(scene.mesh.material.size(), 3u);
    const std::string out = tmp.path + "/frames";
    RunResult r = run({"--frames", "3", "--fixed-step", "0.5", "--size", "256x192", "--out-dir", out},
                      CLIP_MIRROR_MEDIA);
    SKIP_IF_NO_DEVICE();
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (int frame : {0, 2}) {
        SCOPED_TRACE("frame " + std::to_string(frame));
        scene.angle = frame * 0.5 * kObjectSpin;
        Image img;
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%04d.png", frame);
        ASSERT_TRUE(read_png(out + name, &img));
        ASSERT_EQ(img.width, 256u);
        ASSERT_EQ(img.height, 192u);
        const FrameCheck fc = check_frame(scene, img);
        std::printf("frame %d: %u decided pixels, letter in the mirror %u (green back %u), beyond the edges "
                    "%u/%u/%u/%u, behind-object reflection %u, text %u\n",
                    frame, fc.decisive, fc.letter_in_mirror, fc.green_back_in_mirror, fc.beyond_edge[0],
                    fc.beyond_edge[1], fc.beyond_edge[2], fc.beyond_edge[3], fc.behind_in_front, fc.text_ink);
        EXPECT_EQ(fc.mismatches, 0u) << fc.mismatches << " of " << fc.decisive << " pixels differ:\n"
                                     << fc.first_mismatches;
        EXPECT_GT(fc.decisive, 256u * 192u / 2);
        EXPECT_GT(fc.letter_in_mirror, 150u);
        EXPECT_GT(fc.green_back_in_mirror, 100u);
        for (int e = 0; e < 4; ++e) EXPECT_GT(fc.beyond_edge[e], 50u) << "edge " << e;
        EXPECT_GT(fc.behind_in_front, 300u);
        EXPECT_GT(fc.text_ink, 300u);
    }
}

// A missing media file: CD3DMesh::Create fails, InitDeviceObjects returns
// D3DAPPERR_MEDIANOTFOUND; its message on stderr names letter_f.x, the exit
// status is non-zero although WinMain returns 0, no frame is written.
// Mutation caught: InitDeviceObjects ignoring the failed Create (exit 0, frames).
TEST_P(ClipMirror, MissingMediaFails)
{
    const std::string out = tmp.path + "/frames";
    RunResult r = run({"--frames", "2", "--size", "64x48", "--out-dir", out}, tmp.path);
    SKIP_IF_NO_DEVICE();
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("ClipMirror: Using D3D Clip Planes: D3DAPPERR_MEDIANOTFOUND"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'letter_f.x'"), std::string::npos) << r.err;
    EXPECT_FALSE(exists(out));
}

INSTANTIATE_TEST_SUITE_P(Backends, ClipMirror, ::testing::Values("osmesa", "egl"));

} // namespace
