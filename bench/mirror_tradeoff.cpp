// mirror_tradeoff - the speed/accuracy trade of the VCP mirror, measured
// through vcp_mirror_app's public API only (MirrorApp::render_view, FrameStats,
// render_mirror_mask, read_back_buffer, the image helpers).
//
// Two camera paths: the article's room seen along fly_through_pose() (the
// mirror a small part of the screen), and a path close to the mirror (it fills
// most of the screen). For each configuration (reflection texture size,
// filtering, setup precision, step-5 rotation) the median frame time over the
// path (and the FrameStats frame and reflection times) is reported with the
// mirror pixels' error
// against the reference method (the classic reflected-world mirror, exact at
// screen resolution), over render_mirror_mask()'s pixels, and the draw calls
// of the reflection pass (FrameStats::reflection_draw_calls). Around the
// default, one factor at a time: reflection-pass culling off, the depth
// format (D16, D32F, reversed-Z D32F), 4x multisampling of the reflection
// target (also at two fixed sizes). In the same run: the reference
// method's frames and the frame without a mirror (ViewSettings::draw_mirror =
// false: no reflection pass, no mirror polygon), the ratios' denominator; and
// how many meshes the mirror really shows (the reference method drawing a
// copy of the scene in flat ID colours). Timing rounds are interleaved over
// the configurations; each timed frame starts idle and ends when finished (a
// 1x1 read-back).
//
// Writes (atomically, temp + rename) DIR/tradeoff.csv, DIR/tradeoff.md and
// DIR/tradeoff.png (gnuplot, when it is installed).
//
// DOES NOT: vary more than one new knob at a time (except MSAA x size), or
// measure depth precision itself (docs/stability.md's z-fighting study).
#include "app.h"
#include "image.h"
#include "multi_mirror.h"
#include "scene.h"

#include <d3d8.h>
#include <headless.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

using vcp::FrameStats;
using vcp::Image;
using vcp::MirrorApp;
using vcp::Precision;
using vcp::Rotation;
using vcp::ViewSettings;

enum class Filter { point, bilinear, trilinear, aniso16 };
const char *filter_name(Filter f)
{
    switch (f) {
    case Filter::point: return "point";
    case Filter::bilinear: return "bilinear";
    case Filter::trilinear: return "trilinear";
    case Filter::aniso16: return "aniso16";
    }
    return "?";
}
const char *precision_name(Precision p)
{
    switch (p) {
    case Precision::float32: return "float";
    case Precision::float64: return "double";
    case Precision::camera_relative: return "camera_relative";
    }
    return "?";
}
const char *rotation_name(Rotation r) { return r == Rotation::article ? "article" : "basis"; }

// trilinear: the reflection texture's mip chain with LINEAR minification,
// which in vcp_mirror_app means scene_anisotropy <= 1 - the scene textures
// become LINEAR too, so those rows are measured against a reference drawn with
// the same scene textures. aniso16: the mip chain with ANISOTROPIC 16x.
void apply_filter(Filter f, ViewSettings *v)
{
    v->reflection_bilinear = f != Filter::point;
    v->reflection_mips = f == Filter::trilinear || f == Filter::aniso16;
    v->scene_anisotropy = f == Filter::trilinear ? 1 : 16;
}

enum class Kind { vcp, reference, no_mirror, matte_wall };

int samples_of(D3DMULTISAMPLE_TYPE t) { return t == D3DMULTISAMPLE_NONE ? 0 : int(t); }

struct Config {
    std::string group; // size_filter | precision | rotation | culling | depth | msaa | baseline
    Kind kind = Kind::vcp;
    vcp::Frustum frustum = vcp::Frustum::fitted; // screen: the default (one texel per pixel, no rt_size)
    UINT rt_size = 0;
    Filter filter = Filter::bilinear;
    Precision precision = Precision::camera_relative;
    Rotation rotation = Rotation::basis;
    DWORD scene_anisotropy = 16; // reference / no-mirror rows
    bool culling = ViewSettings{}.reflection_culling;
    vcp::DepthFormat depth = ViewSettings{}.reflection_depth;
    D3DMULTISAMPLE_TYPE msaa = ViewSettings{}.reflection_multisample;
    // The previous --rt-size auto default (before the per-pixel fit): the
    // power of two >= the mirror's on-screen box (MirrorFootprint's
    // suggested_texture_size), bilinear, no LOD bias, the scene's anisotropic
    // filter inside the mirror too - for a vcp row; for a reference row, the
    // reference drawn with anisotropic scene textures inside the mirror (the
    // old auto row's error is measured against that one).
    bool old_auto = false;
    std::string name() const
    {
        char b[200];
        if (kind == Kind::vcp && old_auto) return "vcp auto (old: power of two, bilinear, x1)";
        switch (kind) {
        case Kind::reference:
            return scene_anisotropy > 1 ? "reference" : "reference (scene textures LINEAR)";
        case Kind::no_mirror:
            return scene_anisotropy > 1 ? "no mirror" : "no mirror (scene textures LINEAR)";
        case Kind::matte_wall: return "no mirror, matte wall in its place";
        case Kind::vcp: break;
        }
        char size[16] = "auto";
        if (frustum == vcp::Frustum::screen) std::snprintf(size, sizeof size, "screen");
        else if (rt_size) std::snprintf(size, sizeof size, "%u", rt_size);
        std::snprintf(b, sizeof b, "vcp %s %s %s %s", size, filter_name(filter), precision_name(precision),
                      rotation_name(rotation));
        std::string n = b;
        const ViewSettings d;
        if (culling != d.reflection_culling) n += culling ? " cull-on" : " cull-off";
        if (depth != d.reflection_depth) n += std::string(" ") + vcp::to_string(depth);
        if (msaa != d.reflection_multisample) n += " msaa" + std::to_string(samples_of(msaa)) + "x";
        return n;
    }
    // The default knobs (culling, depth, MSAA) as ViewSettings has them.
    bool default_knobs() const
    {
        const ViewSettings d;
        return culling == d.reflection_culling && depth == d.reflection_depth && msaa == d.reflection_multisample;
    }
};

struct Result {
    Config config;
    std::string status = "ok";
    size_t frames = 0;
    double frame_ms = NAN;      // median wall time of render_view + a 1x1 read-back (the frame finished)
    double stats_frame_ms = NAN; // median FrameStats::frame_ms
    double reflection_ms = NAN;  // median FrameStats::reflection_ms
    double overhead_ms = NAN;    // frame_ms - the no-mirror frame_ms
    UINT texture_min = 0, texture_max = 0;
    bool has_error = false;
    double mae = NAN, psnr = NAN, pct_off16 = NAN, mae_3x3 = NAN;
    int max_diff = 0;
    double vs_no_mirror = NAN, vs_reference = NAN;
    bool pareto = false;
    std::vector<UINT> pose_texture;                        // per pose, from the error pass
    std::vector<double> pose_draws;                        // reflection-pass draw calls per pose (error pass)
    double draws = NAN, draws_min = NAN, draws_max = NAN;  // median, min, max of pose_draws
    std::vector<double> wall, stats_frame, stats_reflection; // per timed frame
};

struct PathSpec {
    std::string name;     // "room_path" | "close_path"
    std::string describe; // for the md
    std::vector<ViewSettings> poses;
};

struct PathData {
    PathSpec spec;
    double coverage = 0;                  // mean mirror fraction of the screen
    double coverage_min = 0, coverage_max = 0;
    std::vector<Image> masks;             // per pose
    std::vector<double> visible_meshes;   // per pose: meshes with a pixel in the mirror (reference, ID colours)
    size_t scene_meshes = 0;
    std::map<DWORD, std::vector<Image>> reference_images; // per reference_key()
    std::vector<UINT> old_auto_size;      // per pose: the previous auto default's power of two
    std::vector<Result> results;
};

double median(std::vector<double> v)
{
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The error over a mask's white pixels: sums so that a path pools its poses.
struct ErrorSums {
    size_t pixels = 0, off16 = 0;
    double abs_sum = 0, sq_sum = 0; // over pixels x 3 channels, in 1/255 units
    int max_diff = 0;
    void add(const Image &a, const Image &b, const Image &mask)
    {
        for (size_t i = 0; i < a.argb.size(); ++i) {
            if ((mask.argb[i] & 0xFFFFFFu) == 0) continue;
            const uint32_t p = a.argb[i], q = b.argb[i];
            const int d[3] = {std::abs(vcp::red(p) - vcp::red(q)), std::abs(vcp::green(p) - vcp::green(q)),
                              std::abs(vcp::blue(p) - vcp::blue(q))};
            const int m = std::max(d[0], std::max(d[1], d[2]));
            ++pixels;
            if (m > 16) ++off16;
            max_diff = std::max(max_diff, m);
            for (int c : d) {
                abs_sum += c;
                sq_sum += double(c) * c;
            }
        }
    }
};

std::string fmt(double v, int digits = 2)
{
    if (std::isnan(v)) return "";
    if (std::isinf(v)) return "inf";
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

std::string hr_name(HRESULT hr)
{
    if (hr == D3D_OK) return "D3D_OK";
    if (hr == D3DERR_NOTAVAILABLE) return "D3DERR_NOTAVAILABLE";
    if (hr == D3DERR_INVALIDCALL) return "D3DERR_INVALIDCALL";
    char b[32];
    std::snprintf(b, sizeof b, "0x%08X", unsigned(hr));
    return b;
}

// ---- progress bar on stderr ----
struct Progress {
    size_t total = 1, done = 0;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    bool tty = false;
    void step(const std::string &what)
    {
        ++done;
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double eta = done ? s / double(done) * double(total - std::min(done, total)) : 0;
        const int width = 30, fill = int(double(width) * double(done) / double(total));
        std::string bar(size_t(std::min(fill, width)), '#');
        bar.resize(size_t(width), '.');
        std::fprintf(stderr, "%s[%s] %3zu/%zu %5.0fs eta %4.0fs  %-60.60s%s", tty ? "\r" : "", bar.c_str(), done,
                     total, s, eta, what.c_str(), tty ? "" : "\n");
        std::fflush(stderr);
    }
    void finish()
    {
        if (tty) std::fprintf(stderr, "\n");
    }
};

// ---- options ----
struct Options {
    bool quick = false;
    std::string out_dir = "docs";
    UINT width = 640, height = 480;
    int poses = 6;
    int repeats = 5; // timing rounds
    bool depth_only = false; // --depth-only: only the several-mirrors rows, to DIR/tradeoff-depth.md
};

void usage(FILE *f)
{
    std::fprintf(f,
                 "usage: mirror_tradeoff [--quick] [--depth-only] [--out-dir DIR] [--size WxH] [--help]\n"
                 "  Measures the default VCP camera (the screen frustum: one texel per pixel) and its\n"
                 "  knobs, and sweeps the article's fitted frustum: texture size (64..2048, auto), filtering\n"
                 "  (point, bilinear, trilinear, anisotropic 16x), setup precision (float, double,\n"
                 "  camera-relative) and step-5 rotation (article, basis) on a path through the\n"
                 "  default room and on a path where the mirror fills most of the screen; times\n"
                 "  each against the frame without a mirror and the reference method, and measures\n"
                 "  the mirror pixels' error against the reference; then, one at a time around the\n"
                 "  default, reflection-pass culling off, the depth format (D16, D24S8, D32F,\n"
                 "  reversed-Z D32F) and 4x multisampling of the reflection target (also x size),\n"
                 "  with the reflection pass's draw calls; and --mirror-depth 0..4 on :two-mirrors\n"
                 "  (frame time, reflection passes, draw calls, render-target memory).\n"
                 "  --quick       a small subset (CI, < 1 minute)\n"
                 "  --depth-only  only the --mirror-depth rows, written to DIR/tradeoff-depth.md\n"
                 "  --out-dir DIR where tradeoff.csv, tradeoff.md, tradeoff.png go (default docs)\n"
                 "  --size WxH    the frame size (default 640x480; --quick: 320x240)\n");
}

bool parse_size(const char *s, UINT *w, UINT *h)
{
    unsigned a = 0, b = 0;
    char tail = 0;
    if (std::sscanf(s, "%ux%u%c", &a, &b, &tail) != 2) return false;
    if (a < 16 || b < 16 || a > 4096 || b > 4096) return false;
    *w = a;
    *h = b;
    return true;
}

// ---- writing files atomically ----
bool write_atomically(const std::string &path, const std::string &text)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) return false;
        f << text;
        if (!f.flush()) return false;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

// ---- the paths ----
D3DXVECTOR3 mirror_centre(const vcp::Scene &scene)
{
    D3DXVECTOR3 c(0, 0, 0);
    for (const D3DXVECTOR3 &p : scene.mirror) c += p / float(scene.mirror.size());
    return c;
}

ViewSettings base_view(const vcp::Scene &scene, const Options &o)
{
    ViewSettings v;
    v.eye = scene.eye;
    v.at = scene.at;
    v.fov_y_deg = scene.fov_y_deg;
    v.width = o.width;
    v.height = o.height;
    return v;
}

PathSpec room_path(const vcp::Scene &scene, const Options &o)
{
    PathSpec p;
    p.name = "room_path";
    char b[200];
    std::snprintf(b, sizeof b,
                  "the default room, %d poses of `fly_through_pose()` (an arc 35° left to 35° right of the mirror, "
                  "looking at its centre)",
                  o.poses);
    p.describe = b;
    const ViewSettings base = base_view(scene, o);
    for (int i = 0; i < o.poses; ++i) p.poses.push_back(vcp::fly_through_pose(scene, base, i, o.poses));
    return p;
}

PathSpec close_path(const vcp::Scene &scene, const Options &o)
{
    // In front of the mirror at 2.0 .. 2.8 m from its centre, sliding 0.5 m
    // left to right, looking at the centre: the mirror fills most of the screen.
    PathSpec p;
    p.name = "close_path";
    char b[200];
    std::snprintf(b, sizeof b,
                  "the default room, %d poses 2.0–2.8 m in front of the mirror's centre, 0.5 m left to right, "
                  "looking at the centre",
                  o.poses);
    p.describe = b;
    const D3DXVECTOR3 centre = mirror_centre(scene);
    const vcp::PolygonPlane plane = vcp::world_mirror_plane(scene);
    const D3DXVECTOR3 normal(float(plane.normal.x), float(plane.normal.y), float(plane.normal.z));
    D3DXVECTOR3 side;
    const D3DXVECTOR3 up(0, 1, 0);
    D3DXVec3Cross(&side, &up, &normal);
    D3DXVec3Normalize(&side, &side);
    const ViewSettings base = base_view(scene, o);
    for (int i = 0; i < o.poses; ++i) {
        const float t = o.poses > 1 ? float(i) / float(o.poses - 1) : 0.5f;
        ViewSettings v = base;
        v.eye = centre + normal * (2.0f + 0.8f * t) + side * (0.5f * (2 * t - 1));
        v.eye.y = centre.y + 0.2f * std::sin(6.2831853f * t);
        v.at = centre;
        p.poses.push_back(v);
    }
    return p;
}

// ---- the configurations ----
std::vector<Config> configs(const Options &o)
{
    std::vector<Config> c;
    auto add_vcp = [&](const std::string &group, UINT size, Filter f, Precision p, Rotation r) {
        Config k;
        k.group = group;
        k.rt_size = size;
        k.filter = f;
        k.precision = p;
        k.rotation = r;
        k.scene_anisotropy = f == Filter::trilinear ? 1 : 16;
        c.push_back(k);
    };
    Config ref;
    ref.group = "baseline";
    ref.kind = Kind::reference;
    c.push_back(ref);
    Config none = ref;
    none.kind = Kind::no_mirror;
    c.push_back(none);
    Config wall = ref;
    wall.kind = Kind::matte_wall;
    c.push_back(wall);
    if (!o.quick) {
        Config ref_linear = ref;
        ref_linear.scene_anisotropy = 1;
        c.push_back(ref_linear);
        Config none_linear = none;
        none_linear.scene_anisotropy = 1;
        c.push_back(none_linear);
    }
    const std::vector<UINT> sizes = o.quick ? std::vector<UINT>{256, 0} : std::vector<UINT>{64, 128, 256, 512, 1024, 2048, 0};
    const std::vector<Filter> filters =
        o.quick ? std::vector<Filter>{Filter::point}
                : std::vector<Filter>{Filter::point, Filter::bilinear, Filter::trilinear, Filter::aniso16};
    for (Filter f : filters)
        for (UINT s : sizes) add_vcp("size_filter", s, f, Precision::camera_relative, Rotation::basis);
    // The default: the screen frustum (one texel per screen pixel), point
    // sampled, and the knobs one at a time around it.
    auto screen = [&](const std::string &group, Filter f) -> Config & {
        add_vcp(group, 0, f, Precision::camera_relative, Rotation::basis);
        c.back().frustum = vcp::Frustum::screen;
        return c.back();
    };
    screen("screen", Filter::point);
    screen("screen", Filter::bilinear);
    screen("screen_culling", Filter::point).culling = !ViewSettings{}.reflection_culling;
    screen("screen_precision", Filter::point).precision = Precision::float32;
    screen("screen_depth", Filter::point).depth = vcp::DepthFormat::d32f_reversed;
    if (!o.quick) screen("screen_msaa", Filter::point).msaa = D3DMULTISAMPLE_4_SAMPLES;
    // The previous auto default, for the trade of the new one (accuracy vs time).
    add_vcp("old_auto", 0, Filter::bilinear, Precision::camera_relative, Rotation::basis);
    c.back().old_auto = true;
    const Filter def = ViewSettings{}.reflection_bilinear ? Filter::bilinear : Filter::point;
    add_vcp("precision", 0, def, Precision::float32, Rotation::basis);
    if (!o.quick) add_vcp("precision", 0, def, Precision::float64, Rotation::basis);
    if (!o.quick) add_vcp("rotation", 0, def, Precision::camera_relative, Rotation::article);
    // The reflection-pass knobs, one at a time around the default (auto, point).
    auto knob = [&](const std::string &group) -> Config & {
        add_vcp(group, 0, def, Precision::camera_relative, Rotation::basis);
        return c.back();
    };
    knob("culling").culling = !ViewSettings{}.reflection_culling;
    for (vcp::DepthFormat f : {vcp::DepthFormat::d16, vcp::DepthFormat::d24s8, vcp::DepthFormat::d32f,
                               vcp::DepthFormat::d32f_reversed}) {
        if (f == ViewSettings{}.reflection_depth || (o.quick && f != vcp::DepthFormat::d32f_reversed)) continue;
        knob("depth").depth = f;
    }
    const D3DMULTISAMPLE_TYPE other_msaa = ViewSettings{}.reflection_multisample == D3DMULTISAMPLE_NONE
                                               ? D3DMULTISAMPLE_4_SAMPLES
                                               : D3DMULTISAMPLE_NONE;
    knob("msaa").msaa = other_msaa;
    if (!o.quick)
        for (UINT size : {256u, 512u}) { // MSAA x size (1024 and up: too slow for the 10-minute budget)
            Config &k = knob("msaa");
            k.rt_size = size;
            k.msaa = other_msaa;
        }
    return c;
}

// The D3D8 API's own answer to a 4x multisampled render target (the
// reflection's MSAA goes through the shim's D3DXCompatRenderToSurfaceMultiSample).
std::string probe_msaa(MirrorApp *app)
{
    IDirect3D8 *d3d = Direct3DCreate8(D3D_SDK_VERSION);
    HRESULT check = E_FAIL;
    if (d3d) {
        check = d3d->CheckDeviceMultiSampleType(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, D3DFMT_X8R8G8B8, TRUE,
                                                D3DMULTISAMPLE_4_SAMPLES);
        d3d->Release();
    }
    IDirect3DSurface8 *s = nullptr;
    const HRESULT create =
        app->device()->CreateRenderTarget(256, 256, D3DFMT_X8R8G8B8, D3DMULTISAMPLE_4_SAMPLES, FALSE, &s);
    if (s) s->Release();
    return "CheckDeviceMultiSampleType(4x) -> " + hr_name(check) + ", CreateRenderTarget(4x) -> " + hr_name(create);
}

// The scene with its mirror moved 1000 m below the floor: off screen at every
// pose, so the app skips the reflection pass and draws the same meshes. With
// `matte`, a plain lit grey quad of the mirror's own polygon takes its place
// (the frame costs what a wall there would); without, the back wall's hole
// shows the clear colour.
vcp::Scene without_mirror(vcp::Scene s, bool matte)
{
    if (matte) {
        vcp::Mesh quad = vcp::mirror_mesh(s);
        quad.name = "matte mirror stand-in";
        quad.material = vcp::Material{};
        quad.material.diffuse = vcp::Color3{0.6f, 0.6f, 0.6f};
        quad.material.ambient = vcp::Color3{0.6f, 0.6f, 0.6f};
        s.meshes.push_back(quad);
    }
    for (D3DXVECTOR3 &p : s.mirror) p.y -= 1000.0f;
    return s;
}

// The scene in flat ID colours: mesh i emissive (16 (i + 1), 255 - 16 i, 96),
// no texture, no ambient or diffuse reflectance - every pixel is exactly one
// mesh's colour. The reference method's mirror pixels then say which meshes
// the mirror shows (at screen resolution).
const int kMaxIdMeshes = 15;
uint32_t id_colour(size_t i) { return 0xFF000000u | uint32_t(16 * (i + 1)) << 16 | uint32_t(255 - 16 * i) << 8 | 96u; }
vcp::Scene id_scene(vcp::Scene s)
{
    for (size_t i = 0; i < s.meshes.size() && i < size_t(kMaxIdMeshes); ++i) {
        vcp::Material &m = s.meshes[i].material;
        const uint32_t c = id_colour(i);
        m = vcp::Material{};
        m.ambient = m.diffuse = vcp::Color3{0, 0, 0};
        m.emissive = vcp::Color3{float(vcp::red(c)) / 255.0f, float(vcp::green(c)) / 255.0f, float(vcp::blue(c)) / 255.0f};
    }
    return s;
}

// Per pose: how many meshes have a pixel in the mirror (within 3/255 of their ID colour).
bool count_visible_meshes(MirrorApp *ids, PathData *path, std::string *error)
{
    const size_t n = ids->scene().meshes.size();
    path->scene_meshes = n;
    if (n > size_t(kMaxIdMeshes)) return true; // not measured
    for (size_t i = 0; i < path->spec.poses.size(); ++i) {
        ViewSettings v = path->spec.poses[i];
        v.method = vcp::Method::reference;
        Image img;
        if (!ids->render_view(v, nullptr) || !ids->read_back_buffer(&img)) return *error = ids->error(), false;
        std::vector<bool> seen(n, false);
        const Image &mask = path->masks[i];
        for (size_t p = 0; p < img.argb.size(); ++p) {
            if ((mask.argb[p] & 0xFFFFFFu) == 0) continue;
            const uint32_t c = img.argb[p];
            for (size_t m = 0; m < n; ++m) {
                const uint32_t id = id_colour(m);
                if (std::abs(vcp::red(c) - vcp::red(id)) <= 3 && std::abs(vcp::green(c) - vcp::green(id)) <= 3 &&
                    std::abs(vcp::blue(c) - vcp::blue(id)) <= 3)
                    seen[m] = true;
            }
        }
        path->visible_meshes.push_back(double(std::count(seen.begin(), seen.end(), true)));
    }
    return true;
}

// Waits until the back buffer's rendering is finished: a 1x1 copy out of it,
// locked (llvmpipe rasterizes asynchronously, and FrameStats's clock stops
// before all of the frame's work is done).
bool finish_frame(MirrorApp *app, IDirect3DSurface8 *pixel)
{
    IDirect3DSurface8 *back = nullptr;
    if (FAILED(app->device()->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &back))) return false;
    const RECT r = {0, 0, 1, 1};
    const POINT at = {0, 0};
    HRESULT hr = app->device()->CopyRects(back, &r, 1, pixel, &at);
    back->Release();
    D3DLOCKED_RECT lr;
    if (SUCCEEDED(hr)) hr = pixel->LockRect(&lr, nullptr, D3DLOCK_READONLY);
    if (SUCCEEDED(hr)) pixel->UnlockRect();
    return SUCCEEDED(hr);
}

// old_size: the pose's power of two for an old_auto row.
ViewSettings configure(const Config &k, ViewSettings v, UINT old_size = 0)
{
    v.method = k.kind == Kind::reference ? vcp::Method::reference : vcp::Method::vcp;
    v.draw_mirror = k.kind != Kind::no_mirror;
    // Every row keeps vcp_mirror_app's defaults for the LOD bias
    // (reflection_lod_match) and the scene filter inside the mirror
    // (reflection_anisotropy, both methods), except the old-auto rows.
    if (k.kind == Kind::vcp) {
        v.frustum = k.frustum;
        v.rt_size = k.rt_size;
        apply_filter(k.filter, &v);
        v.precision = k.precision;
        v.rotation = k.rotation;
        v.reflection_culling = k.culling;
        v.reflection_depth = k.depth;
        v.reflection_multisample = k.msaa;
        if (k.old_auto) {
            v.rt_size = std::max(1u, old_size);
            v.reflection_bilinear = true;
            v.reflection_mips = false;
        }
    } else {
        v.scene_anisotropy = k.scene_anisotropy;
    }
    if (k.old_auto) {
        v.reflection_lod_match = false;
        v.reflection_anisotropy = v.scene_anisotropy;
    }
    return v;
}

// Which reference images a vcp row is measured against.
DWORD reference_key(const Config &k) { return k.scene_anisotropy * 2 + (k.old_auto ? 1 : 0); }

// ---- several mirrors: cost against --mirror-depth (:two-mirrors) ----
// Depth 0..4, both methods, on poses walking down the corridor scene:
// the median frame time (each frame finished, as the timing rounds), its ratio
// to depth 1, the reflection passes, the reflection draw calls and (VCP) the
// render targets' bytes, per frame.
struct DepthRow {
    vcp::Method method = vcp::Method::vcp;
    int depth = 0;
    std::vector<double> times;
    double frame_ms = NAN, vs_depth1 = NAN;
    double passes = 0, draws = 0, target_mib = 0;
};

bool depth_rows(const Options &o, std::vector<DepthRow> *rows, std::string *error)
{
    const vcp::Scene scene = vcp::two_mirrors_scene();
    MirrorApp app(scene);
    if (!app.create("", o.width, o.height)) return *error = app.error(), false;
    IDirect3DSurface8 *pixel = nullptr;
    if (FAILED(app.device()->CreateImageSurface(1, 1, D3DFMT_X8R8G8B8, &pixel)))
        return *error = "CreateImageSurface(1x1) failed", false;
    ViewSettings base;
    base.eye = scene.eye;
    base.at = scene.at;
    base.fov_y_deg = scene.fov_y_deg;
    base.width = o.width;
    base.height = o.height;
    const int poses = std::max(2, o.poses);
    rows->clear();
    for (vcp::Method m : {vcp::Method::vcp, vcp::Method::reference})
        for (int d = 0; d <= 4; ++d) {
            DepthRow r;
            r.method = m;
            r.depth = d;
            rows->push_back(r);
        }
    bool ok = true;
    for (int round = 0; round <= o.repeats && ok; ++round) // round 0: warm-up and the counts
        for (size_t j = 0; j < rows->size() && ok; ++j) {
            DepthRow &r = (*rows)[round % 2 ? rows->size() - 1 - j : j];
            for (int i = 0; i < poses && ok; ++i) {
                // Down the corridor toward the back mirror, looking along it.
                const float t = float(i) / float(poses - 1);
                ViewSettings v = base;
                v.eye = D3DXVECTOR3(0.8f - 0.6f * t, 1.7f - 0.3f * t, -4.0f + 5.0f * t);
                v.method = r.method;
                v.mirror_depth = r.depth;
                FrameStats s;
                const auto t0 = std::chrono::steady_clock::now();
                ok = app.render_view(v, &s) && finish_frame(&app, pixel);
                const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                if (!ok) *error = app.error();
                if (round == 0) {
                    r.passes += double(s.reflection_passes) / poses;
                    r.draws += double(s.reflection_draw_calls) / poses;
                    r.target_mib += double(s.target_bytes) / (1024.0 * 1024.0) / poses;
                } else {
                    r.times.push_back(ms);
                }
            }
        }
    pixel->Release();
    for (DepthRow &r : *rows) r.frame_ms = median(r.times);
    for (DepthRow &r : *rows)
        for (const DepthRow &one : *rows)
            if (one.method == r.method && one.depth == 1) r.vs_depth1 = r.frame_ms / one.frame_ms;
    return ok;
}

std::string depth_md(const std::vector<DepthRow> &rows, const Options &o)
{
    std::ostringstream s;
    double load = NAN;
    if (getloadavg(&load, 1) != 1) load = NAN;
    s << "## Several mirrors: cost against `--mirror-depth`\n\n"
      << "`:two-mirrors` (the room with a second mirror on the front wall, facing the back one: the "
         "corridor of reflections), "
      << std::max(2, o.poses) << " poses walking down the corridor from z = -4 to z = 1, looking at the back mirror, " << o.width << "x" << o.height
      << ", median of " << o.repeats << " rounds (interleaved, each frame finished). Passes: reflection "
         "passes per frame (VCP: render targets drawn; reference: stencil levels); draws: the reflection "
         "passes' Draw* calls; targets: the VCP render targets' colour + depth bytes. Load average "
      << (std::isnan(load) ? std::string("unknown") : fmt(load, 1))
      << " when written (a shared machine: differences of 10-20 % between rows are within its noise).\n\n"
      << "| method | depth | frame ms | vs depth 1 | passes | draws | targets MiB |\n"
      << "|---|---|---|---|---|---|---|\n";
    for (const DepthRow &r : rows)
        s << "| " << vcp::to_string(r.method) << " | " << r.depth << " | " << fmt(r.frame_ms) << " | "
          << fmt(r.vs_depth1) << " | " << fmt(r.passes, 1) << " | " << fmt(r.draws, 0) << " | "
          << (r.method == vcp::Method::vcp ? fmt(r.target_mib, 2) : std::string("-")) << " |\n";
    const DepthRow *v1 = nullptr, *v4 = nullptr, *r4 = nullptr;
    for (const DepthRow &r : rows) {
        if (r.method == vcp::Method::vcp && r.depth == 1) v1 = &r;
        if (r.method == vcp::Method::vcp && r.depth == 4) v4 = &r;
        if (r.method == vcp::Method::reference && r.depth == 4) r4 = &r;
    }
    if (v1 && v4 && r4)
        s << "\n**How cost grows with depth:** with culling by the parent's plane and pixels, each level adds "
             "only the mirrors visible through the level above - here one - so the passes grow linearly ("
          << fmt(v1->passes, 1) << " at depth 1, " << fmt(v4->passes, 1) << " at depth 4, not 2^depth), "
             "and the frame time by what those passes draw (depth 4 / depth 1: VCP "
          << fmt(v4->vs_depth1) << ", reference " << fmt(r4->vs_depth1)
          << "; a deeper VCP pass rasterizes only into its small target, the reference draws each "
             "level's scene at screen size and the stencil discards what lies outside it); each deeper pass also covers fewer pixels (its target is cropped "
             "to its parent's), so the target memory grows more slowly than the passes ("
          << fmt(v1->target_mib, 2) << " MiB to " << fmt(v4->target_mib, 2) << " MiB).\n";
    return s.str();
}

// The error pass: each pose rendered once and read back (also the warm-up);
// records the texture size each pose uses.
bool error_pass(MirrorApp *app, const Config &k, PathData *path, Result *r, std::string *error)
{
    ErrorSums sums;
    double nb_abs = 0;
    size_t nb_pixels = 0;
    const bool compare = k.kind == Kind::vcp;
    const std::vector<Image> *refs = compare ? &path->reference_images.at(reference_key(k)) : nullptr;
    for (size_t i = 0; i < path->spec.poses.size(); ++i) {
        FrameStats st;
        if (!app->render_view(configure(k, path->spec.poses[i], path->old_auto_size[i]), &st)) {
            if (k.kind == Kind::vcp && k.msaa != D3DMULTISAMPLE_NONE) { // the device may refuse multisampling
                r->status = "unsupported: " + app->error();
                return true;
            }
            return *error = app->error(), false;
        }
        if ((k.kind == Kind::no_mirror || k.kind == Kind::matte_wall) && st.texture_size != 0) {
            *error = "the no-mirror frame still rendered a reflection";
            return false;
        }
        r->pose_texture.push_back(st.texture_size);
        r->pose_draws.push_back(st.reflection_draw_calls);
        if (st.texture_size) {
            r->texture_min = r->texture_min ? std::min(r->texture_min, st.texture_size) : st.texture_size;
            r->texture_max = std::max(r->texture_max, st.texture_size);
        }
        if (compare) {
            Image img;
            if (!app->read_back_buffer(&img)) return *error = app->error(), false;
            sums.add(img, (*refs)[i], path->masks[i]);
            const vcp::ImageDifference nb = vcp::compare_images_neighbourhood(img, (*refs)[i], path->masks[i], 1);
            nb_abs += nb.mae * double(nb.pixels);
            nb_pixels += nb.pixels;
        }
    }
    r->draws = median(r->pose_draws);
    if (!r->pose_draws.empty()) {
        r->draws_min = *std::min_element(r->pose_draws.begin(), r->pose_draws.end());
        r->draws_max = *std::max_element(r->pose_draws.begin(), r->pose_draws.end());
    }
    if (compare && sums.pixels) {
        r->has_error = true;
        const double n = double(sums.pixels) * 3;
        r->mae = sums.abs_sum / n;
        const double mse = sums.sq_sum / n;
        r->psnr = mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : INFINITY;
        r->pct_off16 = 100.0 * double(sums.off16) / double(sums.pixels);
        r->mae_3x3 = nb_pixels ? nb_abs / double(nb_pixels) : NAN;
        r->max_diff = sums.max_diff;
    } else if (k.kind == Kind::reference) {
        r->has_error = true; // the reference against itself
        r->mae = 0;
        r->psnr = INFINITY;
        r->pct_off16 = 0;
        r->mae_3x3 = 0;
    }
    return true;
}

// One timing round of a configuration: every pose once, each frame started
// with the device idle and ended when its rendering is finished, after an
// untimed frame of the same pose and configuration (every row alike).
struct Timer {
    MirrorApp *app = nullptr;
    IDirect3DSurface8 *pixel = nullptr;
};
bool timing_round(Timer *t, const Config &k, const PathData &path, Result *r, std::string *error)
{
    for (size_t i = 0; i < path.spec.poses.size(); ++i) {
        const ViewSettings v = configure(k, path.spec.poses[i], path.old_auto_size[i]);
        FrameStats st;
        // Every row alike: an untimed frame of the same pose and configuration
        // first, so that render-target re-creation is never timed and every
        // timed frame follows the same frame (before, only rows whose texture
        // width changed got one: those were timed warm, the reference and
        // no-mirror rows cold, and a height-only change was timed).
        if (!t->app->render_view(v, &st)) return *error = t->app->error(), false;
        if (!finish_frame(t->app, t->pixel)) return *error = "the 1x1 read-back failed", false; // start idle
        const auto t0 = std::chrono::steady_clock::now();
        if (!t->app->render_view(v, &st)) return *error = t->app->error(), false;
        if (!finish_frame(t->app, t->pixel)) return *error = "the 1x1 read-back failed", false;
        r->wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        r->stats_frame.push_back(st.frame_ms);
        r->stats_reflection.push_back(st.reflection_ms);
    }
    r->frames = r->wall.size();
    r->frame_ms = median(r->wall);
    r->stats_frame_ms = median(r->stats_frame);
    r->reflection_ms = median(r->stats_reflection);
    return true;
}

// Masks and reference images per pose (and the path's mirror coverage).
bool prepare(MirrorApp *app, PathData *path, const std::vector<Config> &cs, std::string *error)
{
    const size_t screen = size_t(path->spec.poses[0].width) * path->spec.poses[0].height;
    double sum = 0;
    path->coverage_min = 1;
    path->coverage_max = 0;
    for (const ViewSettings &v : path->spec.poses) {
        Image mask;
        if (!app->render_mirror_mask(v, &mask)) return *error = app->error(), false;
        const double c = double(vcp::mask_pixels(mask)) / double(screen);
        sum += c;
        path->coverage_min = std::min(path->coverage_min, c);
        path->coverage_max = std::max(path->coverage_max, c);
        path->masks.push_back(std::move(mask));
        path->old_auto_size.push_back(app->footprint().suggested_texture_size);
    }
    path->coverage = sum / double(path->spec.poses.size());
    for (const Config &k : cs) {
        if (k.kind != Kind::vcp || path->reference_images.count(reference_key(k))) continue;
        std::vector<Image> &refs = path->reference_images[reference_key(k)];
        Config rk;
        rk.kind = Kind::reference;
        rk.scene_anisotropy = k.scene_anisotropy;
        rk.old_auto = k.old_auto;
        for (const ViewSettings &v0 : path->spec.poses) {
            Image img;
            if (!app->render_view(configure(rk, v0), nullptr) || !app->read_back_buffer(&img))
                return *error = app->error(), false;
            refs.push_back(std::move(img));
        }
    }
    return true;
}

void mark_pareto(std::vector<Result> *rs)
{
    for (Result &a : *rs) {
        if (!a.has_error || std::isnan(a.frame_ms) || a.config.old_auto) continue; // own reference
        a.pareto = true;
        for (const Result &b : *rs) {
            // Only within a scene-texture family: the trilinear rows (LINEAR scene textures) are measured
            // against a different reference and draw a cheaper scene.
            if (&a == &b || !b.has_error || std::isnan(b.frame_ms) || b.config.old_auto) continue;
            if ((a.config.scene_anisotropy > 1) != (b.config.scene_anisotropy > 1)) continue;
            if (b.frame_ms <= a.frame_ms && b.mae <= a.mae && (b.frame_ms < a.frame_ms || b.mae < a.mae)) {
                a.pareto = false;
                break;
            }
        }
    }
}

const Result *find(const PathData &p, const std::string &name)
{
    for (const Result &r : p.results)
        if (r.config.name() == name) return &r;
    return nullptr;
}

std::string csv_text(const std::vector<PathData> &paths, const Options &o)
{
    std::ostringstream s;
    s << "path,config,group,method,rt_size,filter,precision,rotation,culling,depth,msaa,status,poses,frames,width,"
         "height,coverage_pct,texture_min,texture_max,frame_ms_median,stats_frame_ms_median,"
         "stats_reflection_ms_median,reflection_draws_median,reflection_draws_min,reflection_draws_max,"
         "mirror_overhead_ms,"
         "frame_vs_no_mirror,frame_vs_reference,mae,psnr_db,pct_off16,mae_3x3,max_diff,pareto\n";
    for (const PathData &p : paths)
        for (const Result &r : p.results) {
            const Config &k = r.config;
            const char *method = k.kind == Kind::reference        ? "reference"
                                 : k.kind == Kind::no_mirror      ? "no_mirror"
                                 : k.kind == Kind::matte_wall     ? "matte_wall"
                                                                  : "vcp";
            std::string size = k.kind == Kind::vcp ? (k.rt_size ? std::to_string(k.rt_size) : "auto") : "";
            s << p.spec.name << ',' << '"' << k.name() << '"' << ',' << k.group << ',' << method << ',' << size << ','
              << (k.kind == Kind::vcp ? filter_name(k.filter) : "") << ','
              << (k.kind == Kind::vcp ? precision_name(k.precision) : "") << ','
              << (k.kind == Kind::vcp ? rotation_name(k.rotation) : "") << ','
              << (k.kind == Kind::vcp ? (k.culling ? "on" : "off") : "") << ','
              << (k.kind == Kind::vcp ? vcp::to_string(k.depth) : "") << ','
              << (k.kind == Kind::vcp ? (k.msaa ? std::to_string(samples_of(k.msaa)) + "x" : std::string("off")) : "")
              << ',' << '"' << r.status
              << '"' << ',' << p.spec.poses.size() << ',' << r.frames << ',' << o.width << ',' << o.height << ','
              << fmt(100 * p.coverage, 1) << ',' << (r.texture_min ? std::to_string(r.texture_min) : "") << ','
              << (r.texture_max ? std::to_string(r.texture_max) : "") << ',' << fmt(r.frame_ms, 3) << ','
              << fmt(r.stats_frame_ms, 3) << ',' << fmt(r.reflection_ms, 3) << ',' << fmt(r.draws, 1) << ','
              << fmt(r.draws_min, 0) << ',' << fmt(r.draws_max, 0) << ',' << fmt(r.overhead_ms, 3) << ','
              << fmt(r.vs_no_mirror, 3) << ','
              << fmt(r.vs_reference, 3) << ',' << (r.has_error ? fmt(r.mae, 3) : "") << ','
              << (r.has_error ? fmt(r.psnr, 2) : "") << ',' << (r.has_error ? fmt(r.pct_off16, 2) : "") << ','
              << (r.has_error ? fmt(r.mae_3x3, 3) : "") << ','
              << (r.has_error && k.kind == Kind::vcp ? std::to_string(r.max_diff) : "") << ','
              << (r.pareto ? 1 : 0) << '\n';
        }
    return s.str();
}

std::string texture_cell(const Result &r)
{
    if (!r.texture_max) return r.config.kind == Kind::vcp ? "" : "—";
    if (r.texture_min == r.texture_max) return std::to_string(r.texture_min);
    return std::to_string(r.texture_min) + "–" + std::to_string(r.texture_max);
}

std::string range_text(double median_v, double lo, double hi)
{
    if (std::isnan(median_v)) return "";
    std::string t = fmt(median_v, median_v == std::floor(median_v) ? 0 : 1);
    if (lo != hi) t += " (" + fmt(lo, 0) + "–" + fmt(hi, 0) + ")";
    return t;
}
std::string draws_cell(const Result &r)
{
    if (r.config.kind == Kind::no_mirror || r.config.kind == Kind::matte_wall) return "0";
    return range_text(r.draws, r.draws_min, r.draws_max);
}

std::string md_table(const PathData &p)
{
    std::ostringstream s;
    s << "| config | texture | frame ms | overhead ms | FrameStats frame / reflection ms | refl. draws | × no mirror | "
         "× reference | MAE /255 | PSNR dB | % off > 16 | 3×3 MAE | Pareto |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Result &r : p.results) {
        if (r.status != "ok") {
            s << "| " << r.config.name() << " | " << r.status << " |||||||||||\n";
            continue;
        }
        s << "| " << r.config.name() << " | " << texture_cell(r) << " | " << fmt(r.frame_ms) << " | "
          << fmt(r.overhead_ms) << " | " << fmt(r.stats_frame_ms) << " / " << fmt(r.reflection_ms) << " | "
          << draws_cell(r) << " | " << fmt(r.vs_no_mirror) << " | " << fmt(r.vs_reference) << " | "
          << (r.has_error ? fmt(r.mae) : "") << " | " << (r.has_error ? fmt(r.psnr, 1) : "") << " | "
          << (r.has_error ? fmt(r.pct_off16) : "") << " | " << (r.has_error ? fmt(r.mae_3x3) : "") << " | "
          << (r.pareto ? "●" : "") << " |\n";
    }
    return s.str();
}

// Where we stand against the goals.
std::string goals_text(const std::vector<PathData> &paths)
{
    std::ostringstream s;
    // The default (screen frustum): MAE <= 0.25/255 against the reference, <= 1.10x its frame time with equal
    // culling, <= 1.3x the no-mirror frame where the mirror covers <= 25 % of the screen.
    for (const PathData &p : paths) {
        const Result *def = find(p, "vcp screen point camera_relative basis");
        const Result *ref = find(p, "reference");
        if (!def || !ref || !def->has_error) continue;
        const bool acc = def->mae <= 0.25, fast = def->vs_reference <= 1.10, cheap = def->vs_no_mirror <= 1.3;
        s << "- **Default, " << p.spec.name << "** (`screen`: the reflected real camera cropped to the mirror's "
          << "pixels, one texel per pixel, point): MAE " << fmt(def->mae, 3) << "/255 against the reference ("
          << (acc ? "≤" : ">") << " 0.25: " << (acc ? "met" : "**not met**") << "), " << fmt(def->pct_off16, 3)
          << " % of the mirror's pixels off by > 16/255; frame " << fmt(def->frame_ms) << " ms = "
          << fmt(def->vs_reference) << "× the reference's " << fmt(ref->frame_ms) << " ms with equal culling ("
          << (fast ? "≤" : ">") << " 1.10: " << (fast ? "met" : "**not met**") << "; reflection draws "
          << draws_cell(*def) << " vs the reference's " << draws_cell(*ref) << "), " << fmt(def->vs_no_mirror)
          << "× the no-mirror frame (";
        if (p.coverage > 0.25) s << "the 1.3× goal applies only where the mirror covers ≤ 25 % of the screen)";
        else s << (cheap ? "≤" : ">") << " 1.3: " << (cheap ? "met" : "**not met**") << ")";
        if (const Result *autor = find(p, "vcp auto point camera_relative basis"))
            s << ". The article's fitted frustum at its best default (`auto`, 4 texels per pixel per axis) costs "
              << fmt(autor->frame_ms / def->frame_ms) << "× the default's frame time (" << fmt(autor->frame_ms)
              << " ms) for MAE " << fmt(autor->mae) << "/255";
        s << ".\n";
    }
    for (const PathData &p : paths) {
        const Result *autor = find(p, "vcp auto point camera_relative basis");
        s << "- *The fitted frustum*: ";
        // Noise: rows that differ only in the setup arithmetic draw the same pixels.
        std::vector<double> same;
        for (const Result &r : p.results)
            if (r.config.kind == Kind::vcp && r.config.frustum == vcp::Frustum::fitted && r.config.rt_size == 0 &&
                r.config.filter == Filter::point && !r.config.old_auto && r.config.msaa == D3DMULTISAMPLE_NONE &&
                r.status == "ok" && r.config.culling)
                same.push_back(r.frame_ms);
        // Their spread, relative to their median: a time ratio closer to 1 than this is within the noise.
        const double noise = same.size() > 1 ? (*std::max_element(same.begin(), same.end()) -
                                                *std::min_element(same.begin(), same.end())) /
                                                   median(same)
                                             : 0;
        s << "**" << p.spec.name << "** (mirror " << fmt(100 * p.coverage, 1) << " % of the screen on average, "
          << fmt(100 * p.coverage_min, 1) << "–" << fmt(100 * p.coverage_max, 1) << " %): ";
        if (autor) {
            const bool acc = autor->mae <= 2.0, fast = autor->vs_no_mirror <= 1.3;
            s << "`auto` (fitted per axis, 4 texels per pixel, point, LOD bias, trilinear inside) MAE " << fmt(autor->mae) << "/255 (" << (acc ? "≤" : ">")
              << " 2: " << (acc ? "met" : "**not met**") << "), frame " << fmt(autor->vs_no_mirror)
              << "× the no-mirror frame (";
            if (p.coverage > 0.25) s << "the 1.3× goal applies only where the mirror covers ≤ 25 % of the screen)";
            else
                s << (fast ? "≤" : ">") << " 1.3: " << (fast ? "met" : "**not met**")
                  << (std::fabs(autor->vs_no_mirror / 1.3 - 1) < noise ? ", within the noise of the same-pixel rows below"
                                                                      : "")
                  << ")";
            s << "; " << fmt(autor->vs_reference) << "× the reference's frame time";
            if (const Result *old = find(p, "vcp auto (old: power of two, bilinear, x1)"))
                s << " (the previous auto default: MAE " << fmt(old->mae) << " against its own reference, "
                  << fmt(old->frame_ms) << " ms vs " << fmt(autor->frame_ms) << " ms now, "
                  << fmt(old->vs_no_mirror) << "× the no-mirror frame)";
            s << ". Speed at equal accuracy: ";
        }
        // The fastest VCP configuration at the reference's accuracy bound (MAE <= 2/255), per scene-texture
        // family, against the reference drawn with the same scene textures.
        for (int family = 0; family < 2; ++family) {
            const bool linear = family == 1;
            const Result *fref = find(p, linear ? "reference (scene textures LINEAR)" : "reference");
            if (!fref) continue;
            const Result *best = nullptr;
            for (const Result &r : p.results)
                if (r.config.kind == Kind::vcp && !r.config.old_auto && (r.config.scene_anisotropy <= 1) == linear && r.has_error &&
                    r.mae <= 2.0 && (!best || r.frame_ms < best->frame_ms))
                    best = &r;
            s << (linear ? " With LINEAR scene textures (the trilinear rows): " : "");
            if (best)
                s << "the fastest VCP configuration with MAE ≤ 2/255 is `" << best->config.name() << "` at "
                  << fmt(best->frame_ms) << " ms vs the reference's " << fmt(fref->frame_ms) << " ms ("
                  << (best->frame_ms < fref->frame_ms ? "faster" : "**not faster**") << ", "
                  << fmt(best->vs_reference) << "× its time"
                  << (std::fabs(best->frame_ms / fref->frame_ms - 1) < noise ? ", within the noise below" : "")
                  << ").";
            else
                s << "no VCP configuration reaches MAE ≤ 2/255, so \"faster than the reference at equal accuracy\" "
                     "is **not met**.";
        }
        if (same.size() > 1)
            s << " (Noise: the " << same.size() << " auto/point rows that differ only in setup arithmetic, depth "
              << "format or "
              << "rotation, i.e. draw the same pixels, span " << fmt(*std::min_element(same.begin(), same.end()))
              << "–" << fmt(*std::max_element(same.begin(), same.end())) << " ms";
        if (same.size() > 1)
            if (const Result *none = find(p, "no mirror"))
                s << ", " << fmt(*std::min_element(same.begin(), same.end()) / none->frame_ms) << "–"
                  << fmt(*std::max_element(same.begin(), same.end()) / none->frame_ms) << "× the no-mirror frame";
        if (same.size() > 1) s << ".)";
        s << "\n";
    }
    // Culling: what the pass draws against what the mirror shows.
    for (const PathData &p : paths) {
        const Result *on = nullptr, *off = nullptr;
        for (const Result &r : p.results)
            if (r.config.kind == Kind::vcp && r.config.frustum == ViewSettings{}.frustum && r.config.rt_size == 0 &&
                r.config.filter == Filter::point && !r.config.old_auto &&
                r.config.precision == Precision::camera_relative && r.config.rotation == Rotation::basis &&
                r.config.depth == ViewSettings{}.reflection_depth && r.config.msaa == ViewSettings{}.reflection_multisample) {
                if (r.config.culling) on = &r;
                else off = &r;
            }
        if (!on || !off) continue;
        s << "- **Culling, " << p.spec.name << "**: the reflection pass draws " << draws_cell(*on) << " of the "
          << p.scene_meshes << " meshes with culling (median over the poses, range), " << draws_cell(*off)
          << " without";
        if (!p.visible_meshes.empty()) {
            const double vis = median(p.visible_meshes);
            const double vlo = *std::min_element(p.visible_meshes.begin(), p.visible_meshes.end());
            const double vhi = *std::max_element(p.visible_meshes.begin(), p.visible_meshes.end());
            size_t exact = 0;
            for (size_t i = 0; i < p.visible_meshes.size() && i < on->pose_draws.size(); ++i)
                exact += on->pose_draws[i] == p.visible_meshes[i];
            s << "; the mirror shows " << range_text(vis, vlo, vhi)
              << " meshes (the reference method's mirror pixels, scene drawn in flat ID colours). \"Cuts its draw "
                 "calls to what the mirror can see\": "
              << (exact == p.visible_meshes.size() ? "**met**" : "**partly**") << " — equal at " << exact << " of "
              << p.visible_meshes.size() << " poses";
            if (exact != p.visible_meshes.size())
                s << " (the test is conservative, per mesh and per box: the four walls are one mesh whose box always "
                     "meets the frustum, the broken back wall's box spans the mirror's hole, and a mesh whose box "
                     "meets the frustum may still show no pixel - hidden, back-facing or outside the mirror's "
                     "polygon)";
        }
        s << ". Frame " << fmt(on->frame_ms) << " ms with culling, " << fmt(off->frame_ms) << " ms without; MAE "
          << fmt(on->mae) << " / " << fmt(off->mae)
          << " (the same pixels: tests/sample/test_exactness.cpp, test_knobs.cpp for the fitted frustum).\n";
    }
    // The other knobs against the default row, per path.
    for (const PathData &p : paths) {
        const Result *def = find(p, "vcp auto point camera_relative basis");
        if (!def) continue;
        s << "- **Depth format and MSAA, " << p.spec.name << "** (fitted frustum, against its `auto` row: "
          << vcp::to_string(ViewSettings{}.reflection_depth) << ", MSAA "
          << (ViewSettings{}.reflection_multisample ? "on" : "off") << ", MAE " << fmt(def->mae) << ", "
          << fmt(def->frame_ms) << " ms):";
        bool any = false;
        for (const Result &r : p.results) {
            if (r.config.group != "depth" && r.config.group != "msaa") continue;
            s << (any ? ";" : "") << " `" << r.config.name().substr(4) << "` ";
            any = true;
            if (r.status != "ok") {
                s << r.status;
                continue;
            }
            s << "MAE " << fmt(r.mae) << " (3×3 " << fmt(r.mae_3x3) << "), " << fmt(r.frame_ms) << " ms";
            if (r.config.rt_size) {
                char plain[96];
                std::snprintf(plain, sizeof plain, "vcp %u point camera_relative basis", r.config.rt_size);
                if (const Result *q = find(p, plain))
                    s << " (without MSAA: MAE " << fmt(q->mae) << ", " << fmt(q->frame_ms) << " ms)";
            }
        }
        s << ".\n";
    }
    return s.str();
}

std::string md_text(const std::vector<PathData> &paths, const Options &o, const std::string &renderer,
                    const std::string &msaa, double seconds, bool plotted, const std::string &load)
{
    std::ostringstream s;
    s << "# The VCP mirror's speed/accuracy trade\n\n"
      << "Written by `bench/mirror_tradeoff" << (o.quick ? " --quick" : "") << "` (" << fmt(seconds, 0)
      << " s); do not edit by hand. Renderer: " << renderer
      << (std::getenv("LP_NUM_THREADS") ? std::string(" with LP_NUM_THREADS=") + std::getenv("LP_NUM_THREADS")
                                          : std::string())
      << ", " << o.width << "×" << o.height
      << ". Raw numbers: `tradeoff.csv`; plot: `tradeoff.png`.\n\n"
      << "## Method\n\n"
      << "- Paths: ";
    for (size_t i = 0; i < paths.size(); ++i)
        s << (i ? "; " : "") << "`" << paths[i].spec.name << "` — " << paths[i].spec.describe << " (mirror "
          << fmt(100 * paths[i].coverage, 1) << " % of the screen on average)";
    s << ".\n"
      << "- Per configuration: an error pass (each pose once, read back), then " << o.repeats
      << " timing rounds interleaved over all configurations (order reversed every other round, so that load on "
         "the shared cores spreads evenly); in each round every pose is drawn once, started with the device idle "
         "and ended when the frame is finished (a 1×1 read-back of the back buffer); each pose "
         "and configuration is drawn twice, untimed then timed (render-target re-creation is never timed, and "
         "every row's timed frame follows the same frame). "
         "**frame ms** is the median of those wall times over the path and rounds; **FrameStats frame / "
         "reflection ms** the medians of the app's own `FrameStats::frame_ms` and `reflection_ms` for the same "
         "frames. **overhead ms** = frame ms − the no-mirror frame ms; **× no mirror** and **× reference** are "
         "ratios of the medians of the same run (trilinear rows: against the LINEAR-scene reference and no-mirror "
         "frames).\n"
      << "- **No mirror** (the ratios' denominator): `ViewSettings::draw_mirror = false` — the same app, scene and "
         "poses drawn without the reflection pass and without the mirror polygon (the back wall's hole shows the "
         "clear colour; tests/sample/test_knobs.cpp checks that every other pixel equals the mirror frame's). The "
         "row **no mirror, matte wall in its place** (the mirror moved 1000 m below the floor, a plain lit grey "
         "quad of its polygon in its place) is what a wall there would cost, for comparison only. Neither is a pose "
         "looking away from the mirror.\n"
      << "- **Two virtual cameras** (`ViewSettings::frustum`): **screen** (the default, `vcp screen …` rows) — "
         "the reflected eye with the real camera's image plane reflected in the mirror (view = reflection × real "
         "view, det −1, so the pass culls CW), the real projection cropped to the mirror's screen rectangle (one "
         "texel per screen pixel, each texel's centre on its pixel's centre), a user clip plane at the mirror, "
         "the texture point-sampled through the projective texture transform; and **fitted** (every other `vcp` "
         "row) — the article's steps 5–10, the frustum fitted to the mirror's corners with a texture of "
         "`--rt-size` texels (`auto`: 4 per screen pixel per axis, with a LOD bias of log2 4). The screen rows "
         "sweep the knobs around the default one at a time too (bilinear, culling off, float setup, reversed-Z, "
         "4x MSAA).\n"
      << "- **Equal culling**: the reference method's reflected-scene pass skips the same meshes as the default "
         "VCP pass (`MirrorApp::CullReflection` against the screen frustum: boxes wholly behind the mirror plane "
         "or outside the cropped frustum, one-sided planar meshes facing away from the reflected eye), so its "
         "row's **refl. draws** is the default's + 2 (its stencil and mirror-depth draws) and **× reference** "
         "compares the methods, not the culling.\n"
      << "- **Reflection-pass knobs**, one at a time around the fitted `auto` point row: culling "
         "(`reflection_culling`, default on: world-space boxes of the meshes against the mirror plane and the "
         "virtual camera's frustum), the depth format (`reflection_depth`: D16, D24S8, D32F = "
         "D3DFMT_D32F_LOCKABLE, reversed-Z D32F = near/far swapped in the fitted projection, depth cleared to 0, "
         "GREATEREQUAL), 4x multisampling of the reflection target (`reflection_multisample`, through the shim's "
         "`D3DXCompatRenderToSurfaceMultiSample`; the D3D8 API itself: " << msaa << "), also at fixed sizes "
         "256 and 512 (MSAA × size). **refl. draws**: `FrameStats::reflection_draw_calls` (the shim's "
         "`D3DXCompatGetDrawCallCount` around the pass), median over the poses (range); the reference rows count "
         "their stencil, reflected-scene and mirror-depth draws.\n"
      << "- **Error**: the VCP frame against the reference method's frame (same pose, same scene-texture filter) "
         "over `render_mirror_mask()`'s pixels, pooled over the path: MAE and PSNR over r,g,b in 1/255 units, "
         "% of pixels whose largest channel difference exceeds 16/255, and the 3×3-neighbourhood MAE "
         "(`compare_images_neighbourhood`, a one-pixel tolerance, as docs/sample.md). The reference rows are "
         "exact by definition (0). **Pareto**: no other row drawing the same scene textures is both faster and "
         "more accurate (frame ms, MAE); the LINEAR-scene rows (trilinear) form their own front.\n"
      << "- Filters: point = `reflection_bilinear=false` (the default); bilinear = `reflection_bilinear=true`; trilinear = `reflection_mips` "
         "with `scene_anisotropy=1` — vcp_mirror_app ties the reflection's trilinear/anisotropic choice to the "
         "scene textures' filter, so these rows use LINEAR scene textures (much cheaper on llvmpipe than its "
         "software anisotropic filtering) and are compared with a reference and a no-mirror frame drawn the same "
         "way; aniso16 = `reflection_mips` with ANISOTROPIC, MAXANISOTROPY 16 (the default scene filter). Every row "
         "(both methods) keeps vcp_mirror_app's defaults for the reflection pass's LOD bias "
         "(`reflection_lod_match`: log2 of the texels per pixel) and the scene textures inside the mirror "
         "(`reflection_anisotropy` = 1, trilinear), except **vcp auto (old: power of two, bilinear, x1)**: the "
         "previous auto default (the power of two >= the mirror's on-screen box, about 1 texel per pixel, "
         "bilinear, no LOD bias, 16x anisotropic scene textures inside the mirror too), whose error is measured "
         "against a reference drawn with 16x inside the mirror as well (its ratios: against this run's reference "
         "and no-mirror rows; not on the Pareto fronts).\n"
      << "- Timing notes: `FrameStats::frame_ms` ends after `Present` and agrees with the finished-frame wall "
         "time; `FrameStats::reflection_ms` ends at `ID3DXRenderToSurface::EndScene`, before llvmpipe has "
         "rasterized the pass, so for point/bilinear it is mostly submission time (with mips it includes the mip "
         "generation, which waits for the pass) — **overhead ms** is the honest cost of the mirror. The 2 CPU "
         "cores are shared with other work (1-minute load average " << load << " during this run), so single numbers "
         "can carry noise of tens of percent; compare neighbours, not digits.\n\n";
    s << "## Where we stand\n\n" << goals_text(paths) << "\n";
    for (const PathData &p : paths) s << "## " << p.spec.name << "\n\n" << md_table(p) << "\n";
    s << "## Not measured\n\n";
    bool msaa_refused = false;
    for (const PathData &p : paths)
        for (const Result &r : p.results) msaa_refused = msaa_refused || (r.config.group == "msaa" && r.status != "ok");
    if (msaa_refused)
        s << "- **Multisampling of the reflection target**: refused on this build/device (the rows' status says "
             "why).\n";
    s << "- Knob combinations beyond one factor at a time (and MSAA × size); depth *precision* itself (z-fighting "
         "of close surfaces) is docs/stability.md's subject — here the depth format only shows in the mirror's "
         "pixels.\n"
      << "- `auto` rows use vcp_mirror_app's auto size (`fit_texture_to_footprint`, `auto_oversample` = 4 texels "
         "per pixel per axis, clamped at 4096) with the row's filter; other `auto_oversample` values are in "
         "docs/sample.md's variant table, not here.\n"
      << "- The frame-time goals of the default, read against a run like this one and with what stands in their "
         "way, are in docs/tradeoff-goals.md (written by hand).\n";
    if (!plotted) s << "- `tradeoff.png`: gnuplot was not found; the plot was not drawn.\n";
    return s.str();
}

// The plot: MAE against median frame time per path, the Pareto front joined.
bool plot(const std::vector<PathData> &paths, const std::string &png_path)
{
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) return false;
    struct Series {
        std::string filter, title, style;
    };
    const Series series[] = {
        {"point", "point", "pt 4 ps 1.3 lc rgb '#1f77b4'"},
        {"bilinear", "bilinear", "pt 6 ps 1.3 lc rgb '#ff7f0e'"},
        {"trilinear", "trilinear", "pt 8 ps 1.3 lc rgb '#2ca02c'"},
        {"aniso16", "aniso16", "pt 12 ps 1.3 lc rgb '#9467bd'"},
    };
    std::ostringstream g;
    std::vector<std::vector<std::string>> plots(paths.size()); // per path: plot elements
    for (size_t pi = 0; pi < paths.size(); ++pi) {
        const PathData &p = paths[pi];
        const std::string base = "$" + p.spec.name;
        for (int family = 0; family < 2; ++family) {
            std::vector<const Result *> front;
            for (const Result &r : p.results)
                if (r.pareto && (r.config.scene_anisotropy <= 1) == (family == 1)) front.push_back(&r);
            std::sort(front.begin(), front.end(),
                      [](const Result *a, const Result *b) { return a->frame_ms < b->frame_ms; });
            if (front.empty()) continue;
            const std::string name = base + (family ? "_pareto_linear" : "_pareto");
            g << name << " << EOD\n";
            for (const Result *r : front) g << fmt(r->frame_ms, 3) << ' ' << fmt(r->mae, 3) << '\n';
            g << "EOD\n";
            plots[pi].push_back(name + (family ? " with linespoints lw 2 dt 2 pt 7 ps 0.6 lc rgb '#2ca02c' title "
                                                 "'Pareto, LINEAR scene'"
                                               : " with linespoints lw 2 pt 7 ps 0.6 lc rgb '#000000' title "
                                                 "'Pareto, default scene'"));
        }
        for (const Series &se : series) {
            std::ostringstream d;
            size_t n = 0;
            for (const Result &r : p.results)
                if (r.config.kind == Kind::vcp && r.has_error && se.filter == filter_name(r.config.filter) &&
                    r.config.group == "size_filter") {
                    d << fmt(r.frame_ms, 3) << ' ' << fmt(r.mae, 3) << " \""
                      << (r.config.rt_size ? std::to_string(r.config.rt_size) : std::string("auto")) << "\"\n";
                    ++n;
                }
            if (!n) continue;
            g << base << "_" << se.filter << " << EOD\n" << d.str() << "EOD\n";
            plots[pi].push_back(base + "_" + se.filter + " using 1:2 with points " + se.style + " title '" + se.title + "'");
            if (se.filter == "point")
                plots[pi].push_back(base + "_point using 1:2:3 with labels offset 0,0.8 font 'sans,8' notitle");
        }
        std::ostringstream d;
        size_t n = 0;
        for (const Result &r : p.results)
            if (r.config.kind == Kind::vcp && r.has_error && r.config.group != "size_filter") {
                d << fmt(r.frame_ms, 3) << ' ' << fmt(r.mae, 3) << '\n';
                ++n;
            }
        if (n) {
            g << base << "_other << EOD\n" << d.str() << "EOD\n";
            plots[pi].push_back(base + "_other using 1:2 with points pt 2 ps 1.5 lc rgb '#d62728' title "
                                       "'other knobs (auto, or MSAA x size; old auto labelled)'");
        }
    }
    const std::string tmp = png_path + ".tmp.png";
    g << "set terminal pngcairo size 1400,720 font 'sans,10' noenhanced\nset output '" << tmp << "'\n"
      << "set multiplot layout 1," << paths.size() << "\nset grid\nset key below horizontal maxcols 3 width -2\n"
      << "set xlabel 'median frame time (ms, log scale)'\nset ylabel 'mirror pixels MAE vs reference (1/255)'\n"
      << "set logscale x\nset xtics add (2, 3, 5, 20, 30, 50, 200, 300, 500)\nset yrange [0:*]\n";
    for (size_t pi = 0; pi < paths.size(); ++pi) {
        const PathData &p = paths[pi];
        const Result *ref = find(p, "reference");
        const Result *none = find(p, "no mirror");
        g << "unset arrow\nunset label\n";
        double lo = INFINITY, hi = 0;
        for (const Result &r : p.results)
            if (!std::isnan(r.frame_ms) && r.frame_ms > 0) {
                lo = std::min(lo, r.frame_ms);
                hi = std::max(hi, r.frame_ms);
            }
        if (hi > 0) g << "set xrange [" << fmt(lo * 0.8, 3) << ":" << fmt(hi * 1.25, 3) << "]\n";
        if (ref)
            g << "set arrow from " << fmt(ref->frame_ms, 3) << ", graph 0 to " << fmt(ref->frame_ms, 3)
              << ", graph 1 nohead dt 2 lc rgb '#aa0000'\nset label 'reference (MAE 0)' at " << fmt(ref->frame_ms, 3)
              << ", graph 0.97 left offset 0.5,0 tc rgb '#aa0000'\n";
        if (none)
            g << "set arrow from " << fmt(none->frame_ms, 3) << ", graph 0 to " << fmt(none->frame_ms, 3)
              << ", graph 1 nohead dt 3 lc rgb '#555555'\nset label 'no mirror' at " << fmt(none->frame_ms, 3)
              << ", graph 0.92 left offset 0.5,0 tc rgb '#555555'\n";
        g << "set arrow from graph 0, first 2 to graph 1, first 2 nohead dt 4 lc rgb '#008800'\n"
          << "set label 'MAE 2/255' at graph 0.01, first 2 offset 0,0.6 tc rgb '#008800'\n";
        char title[200];
        std::snprintf(title, sizeof title, "%s (mirror %.1f%% of the screen)", p.spec.name.c_str(), 100 * p.coverage);
        g << "set title '" << title << "'\n";
        if (const Result *old = find(p, "vcp auto (old: power of two, bilinear, x1)"))
            if (old->has_error && !std::isnan(old->frame_ms))
                g << "set label 'old auto' at " << fmt(old->frame_ms, 3) << ", " << fmt(old->mae, 3)
                  << " right offset -0.8,0 font 'sans,8' tc rgb '#d62728'\n";
        if (plots[pi].empty()) {
            g << "plot 2 notitle\n";
            continue;
        }
        g << "plot ";
        for (size_t i = 0; i < plots[pi].size(); ++i) g << (i ? ", " : "") << plots[pi][i];
        g << "\n";
    }
    g << "unset multiplot\nset output\n";
    const std::string script = png_path + ".tmp.gp";
    if (!write_atomically(script, g.str())) return false;
    const std::string cmd = "gnuplot '" + script + "'";
    const int rc = std::system(cmd.c_str());
    std::remove(script.c_str());
    if (rc != 0 || std::rename(tmp.c_str(), png_path.c_str()) != 0) {
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

} // namespace

int main(int argc, char **argv)
{
    Options o;
    bool size_given = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            usage(stdout);
            return 0;
        } else if (a == "--quick") {
            o.quick = true;
        } else if (a == "--depth-only") {
            o.depth_only = true;
        } else if (a == "--out-dir" && i + 1 < argc) {
            o.out_dir = argv[++i];
        } else if (a == "--size" && i + 1 < argc && parse_size(argv[i + 1], &o.width, &o.height)) {
            ++i;
            size_given = true;
        } else {
            std::fprintf(stderr, "mirror_tradeoff: bad argument '%s'\n", a.c_str());
            usage(stderr);
            return 2;
        }
    }
    if (o.quick) {
        o.poses = 2;
        o.repeats = 1;
        if (!size_given) {
            o.width = 320;
            o.height = 240;
        }
    }
    if (o.out_dir.empty()) o.out_dir = ".";
    if (o.depth_only) {
        std::vector<DepthRow> rows;
        std::string error;
        if (!depth_rows(o, &rows, &error)) {
            std::fprintf(stderr, "mirror_tradeoff: depth rows: %s\n", error.c_str());
            return 1;
        }
        std::error_code ec;
        std::filesystem::create_directories(o.out_dir, ec);
        const std::string md = depth_md(rows, o);
        if (!write_atomically(o.out_dir + "/tradeoff-depth.md", md)) {
            std::fprintf(stderr, "mirror_tradeoff: cannot write %s/tradeoff-depth.md\n", o.out_dir.c_str());
            return 1;
        }
        std::fputs(md.c_str(), stdout);
        return 0;
    }
    const auto start = std::chrono::steady_clock::now();
    double load_start = NAN;
    if (getloadavg(&load_start, 1) != 1) load_start = NAN;

    const vcp::Scene room = vcp::default_scene();
    auto app = std::make_unique<MirrorApp>(room);
    auto bare = std::make_unique<MirrorApp>(without_mirror(room, true));
    auto ids = std::make_unique<MirrorApp>(id_scene(room));
    if (!app->create("", o.width, o.height)) {
        std::fprintf(stderr, "mirror_tradeoff: %s\n", app->error().c_str());
        return 1;
    }
    for (MirrorApp *a : {bare.get(), ids.get()})
        if (!a->create("", o.width, o.height)) {
            std::fprintf(stderr, "mirror_tradeoff: %s\n", a->error().c_str());
            return 1;
        }
    const std::string renderer = app->renderer();
    const std::string msaa = probe_msaa(app.get());

    const std::vector<Config> cs = configs(o);
    std::vector<PathData> paths(2);
    paths[0].spec = room_path(room, o);
    paths[1].spec = close_path(room, o);

    std::vector<Timer> timers(2);
    MirrorApp *apps[2] = {app.get(), bare.get()};
    for (size_t i = 0; i < 2; ++i) {
        timers[i].app = apps[i];
        if (FAILED(apps[i]->device()->CreateImageSurface(1, 1, D3DFMT_X8R8G8B8, &timers[i].pixel))) {
            std::fprintf(stderr, "mirror_tradeoff: CreateImageSurface(1x1) failed\n");
            return 1;
        }
    }
    auto timer_for = [&](const Config &k) -> Timer * {
        return k.kind == Kind::matte_wall ? &timers[1] : &timers[0];
    };

    Progress progress;
    progress.tty = isatty(fileno(stderr));
    progress.total = paths.size() * (1 + cs.size() * size_t(1 + o.repeats));
    for (PathData &p : paths) {
        std::string error;
        if (!prepare(app.get(), &p, cs, &error) || !count_visible_meshes(ids.get(), &p, &error)) {
            progress.finish();
            std::fprintf(stderr, "mirror_tradeoff: %s: %s\n", p.spec.name.c_str(), error.c_str());
            return 1;
        }
        progress.step(p.spec.name + ": masks and reference images");
        for (const Config &k : cs) {
            Result r;
            r.config = k;
            if (!error_pass(timer_for(k)->app, k, &p, &r, &error)) {
                progress.finish();
                std::fprintf(stderr, "mirror_tradeoff: %s, %s: %s\n", p.spec.name.c_str(), k.name().c_str(),
                             error.c_str());
                return 1;
            }
            p.results.push_back(r);
            progress.step(p.spec.name + ": error of " + k.name());
        }
        // Timing rounds, interleaved over the configurations (the order reversed
        // every other round), so that load on the shared cores spreads evenly.
        for (int round = 0; round < o.repeats; ++round)
            for (size_t j = 0; j < p.results.size(); ++j) {
                Result &r = p.results[round % 2 ? p.results.size() - 1 - j : j];
                if (r.status == "ok" && !timing_round(timer_for(r.config), r.config, p, &r, &error)) {
                    progress.finish();
                    std::fprintf(stderr, "mirror_tradeoff: %s, %s: %s\n", p.spec.name.c_str(),
                                 r.config.name().c_str(), error.c_str());
                    return 1;
                }
                progress.step(p.spec.name + ": timing round " + std::to_string(round + 1) + ", " + r.config.name());
            }
        // Ratios against the same run's no-mirror and reference frames with the same scene filter.
        for (Result &r : p.results) {
            const bool linear = r.config.scene_anisotropy <= 1;
            const Result *none = find(p, linear ? "no mirror (scene textures LINEAR)" : "no mirror");
            const Result *ref = find(p, linear ? "reference (scene textures LINEAR)" : "reference");
            if (!none) none = find(p, "no mirror");
            if (!ref) ref = find(p, "reference");
            if (none && r.status == "ok") r.vs_no_mirror = r.frame_ms / none->frame_ms;
            if (none && r.status == "ok" && r.config.kind != Kind::no_mirror && r.config.kind != Kind::matte_wall)
                r.overhead_ms = r.frame_ms - none->frame_ms;
            if (ref && r.status == "ok") r.vs_reference = r.frame_ms / ref->frame_ms;
        }
        mark_pareto(&p.results);
    }
    std::vector<DepthRow> depth;
    {
        std::string error;
        if (!depth_rows(o, &depth, &error)) {
            progress.finish();
            std::fprintf(stderr, "mirror_tradeoff: depth rows: %s\n", error.c_str());
            return 1;
        }
    }
    progress.finish();
    for (Timer &t : timers) t.pixel->Release();
    ids.reset();
    bare.reset();
    app.reset();

    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double load_end = NAN;
    if (getloadavg(&load_end, 1) != 1) load_end = NAN;
    const std::string load = std::isnan(load_start) ? "unknown" : fmt(load_start, 1) + " at the start, " + fmt(load_end, 1) + " at the end";
    const std::string dir = o.out_dir;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec); // an existing directory is fine
    if (!write_atomically(dir + "/tradeoff.csv", csv_text(paths, o))) {
        std::fprintf(stderr, "mirror_tradeoff: cannot write %s/tradeoff.csv\n", dir.c_str());
        return 1;
    }
    const bool plotted = plot(paths, dir + "/tradeoff.png");
    if (!plotted) std::fprintf(stderr, "mirror_tradeoff: tradeoff.png not drawn (gnuplot missing or failed)\n");
    if (!write_atomically(dir + "/tradeoff.md", md_text(paths, o, renderer, msaa, seconds, plotted, load) + "\n" + depth_md(depth, o))) {
        std::fprintf(stderr, "mirror_tradeoff: cannot write %s/tradeoff.md\n", dir.c_str());
        return 1;
    }
    std::printf("mirror_tradeoff: %zu configurations x %zu paths in %.0f s -> %s/tradeoff.{csv,md%s}\n", cs.size(),
                paths.size(), seconds, dir.c_str(), plotted ? ",png" : "");
    return 0;
}
