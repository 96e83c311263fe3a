#include "options.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace vcp {

namespace {

// A plain decimal number, nothing around it: strtod alone would take " 1" (leading
// space), "inf", "nan" and hexadecimal floats.
bool parse_number(const std::string &s, double *out)
{
    if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
    errno = 0;
    char *end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (errno != 0 || end != s.c_str() + s.size() || !std::isfinite(v) || std::fabs(v) > 1e30) return false;
    *out = v;
    return true;
}

bool parse_float(const std::string &s, float *out)
{
    double v = 0;
    if (!parse_number(s, &v)) return false;
    *out = float(v);
    return true;
}

bool parse_uint(const std::string &s, unsigned long max, unsigned long *out)
{
    if (s.empty() || s.size() > 9) return false;
    for (char c : s)
        if (c < '0' || c > '9') return false;
    const unsigned long v = std::strtoul(s.c_str(), nullptr, 10);
    if (v > max) return false;
    *out = v;
    return true;
}

// x,y,z: three numbers, two commas, no spaces.
bool parse_vec3d(const std::string &s, double v[3])
{
    size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        const size_t comma = s.find(',', start);
        if ((i < 2) != (comma != std::string::npos)) return false;
        if (!parse_number(s.substr(start, i < 2 ? comma - start : std::string::npos), &v[i])) return false;
        start = comma + 1;
    }
    return true;
}

bool parse_vec3(const std::string &s, D3DXVECTOR3 *out)
{
    double v[3];
    if (!parse_vec3d(s, v)) return false;
    *out = D3DXVECTOR3(float(v[0]), float(v[1]), float(v[2]));
    return true;
}

// A direction: normalised in double, so 1e-30,1e-30,0 (whose float length
// underflows to 0) is the unit vector it points along; only 0,0,0 is refused.
bool parse_direction(const std::string &s, D3DXVECTOR3 *out)
{
    double v[3];
    if (!parse_vec3d(s, v)) return false;
    const double m = std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
    if (m == 0) return false;
    const double x = v[0] / m, y = v[1] / m, z = v[2] / m, l = std::sqrt(x * x + y * y + z * z);
    *out = D3DXVECTOR3(float(x / l), float(y / l), float(z / l));
    return true;
}

} // namespace

std::string usage()
{
    return "usage: vcp_mirror [options]\n"
           "  Renders the article's Virtual Camera Position mirror headlessly into PNG files.\n"
           "  Coordinates are D3D left-handed world coordinates, y up; x,y,z is three plain decimals, no spaces.\n"
           "  --eye x,y,z           camera position (default: the scene's)\n"
           "  --at x,y,z            point looked at (default: the scene's)\n"
           "  --up x,y,z            camera up (default 0,1,0; the reflection always uses world up)\n"
           "  --fov DEG             vertical field of view in degrees, aspect = W/H (default: the scene's)\n"
           "  --size WxH            image size (default 640x480; the framework's flag)\n"
           "  --frustum screen|fitted  the virtual camera: the reflected real camera cropped to the mirror's\n"
           "                        pixels, one texel each (default), or the article's frustum fitted to the\n"
           "                        mirror's corners (steps 5-10)\n"
           "  --rt-size N|auto      the fitted frustum's texture size (auto: 4 texels per screen pixel per axis);\n"
           "                        implies --frustum fitted\n"
           "  --method vcp|reference  VCP (the article) or the classic reflected-world + stencil\n"
           "  --rotation article|basis  step 5 as the article writes it, or an orthonormal basis (default)\n"
           "  --reflection-culling on|off  draw only the meshes in front of the mirror and inside the\n"
           "                        virtual camera's frustum in the reflection pass (default on; same picture)\n"
           "  --reflection-msaa off|2x|4x|8x  multisample the reflection target (default off)\n"
           "  --reflection-depth d16|d24s8|d32f|d32f-reversed  the reflection pass's depth buffer\n"
           "                        (default d24s8; d32f-reversed: reversed-Z, GREATEREQUAL)\n"
           "  --mirror-depth K      mirrors seen in mirrors to K levels, 0..8 (default 2; 0: mirrors show their\n"
           "                        material; the last level's mirrors show their material)\n"
           "  --no-mirror           draw the scene without the mirror (no reflection pass, no mirror polygon)\n"
           "  --out FILE.png        one frame (default vcp_mirror.png)\n"
           "  --frames N --out-dir DIR  N frames of a fly-through into DIR/frame_NNNN.png (the framework's\n"
           "                        flags: all frames or none)\n"
           "  --compare FILE.png    vcp | reference | amplified difference, side by side\n"
           "  --scene FILE.obj      a Wavefront OBJ (+MTL); the mirror is the object/group 'mirror', more mirrors\n"
           "                        are those named mirror.NNN or mirror_*\n"
           "  --scene FILE.x        a DirectX .x file (text, binary or compressed); the mirror is the Frame or Mesh 'mirror'\n"
           "  --scene :room|:floor-mirror|:tilted-mirror|:two-mirrors|:periscope  a built-in scene (default :room)\n"
           "  --backend osmesa|egl  GL backend (default: $D3DX_COMPAT_BACKEND, else osmesa; the framework's flag)\n"
           "  --fixed-step S        the framework's frame time step (the scene does not move)\n"
           "  --help                this text\n"
           "Prints one line per frame: frame time, reflection-pass time, its draw calls, texture size, mirror footprint.\n";
}

namespace {

// An option with a value; every occurrence's value goes to `apply` in command
// order (the last one wins), which throws CLI::ValidationError with the
// problem. One value per occurrence: "--eye 1,2,3 extra" leaves "extra" for
// the extras check.
template <class F> CLI::Option *value_option(CLI::App &app, const std::string &name, F apply)
{
    return app
        .add_option_function<std::vector<std::string>>(
            name, [apply](const std::vector<std::string> &values) { for (const std::string &v : values) apply(v); })
        ->allow_extra_args(false);
}

[[noreturn]] void refuse(const std::string &why) { throw CLI::ValidationError(why); }

} // namespace

bool parse_options(const std::vector<std::string> &args, Options *o, std::string *error)
{
    auto bad = [error](const std::string &why) {
        *error = why;
        return false;
    };
    bool out_given = false, frustum_given = false, rt_size_given = false;
    CLI::App app("vcp_mirror");
    app.set_help_flag(); // --help / -h are an option of ours (the usage text is usage())
    app.add_flag("--help,-h", o->help);
    app.add_flag("--metrics", o->metrics)->group(""); // hidden
    app.add_flag_callback("--no-mirror", [o] { o->view.draw_mirror = false; });
    value_option(app, "--eye", [o](const std::string &v) {
        if (!parse_vec3(v, &o->view.eye)) refuse("--eye wants x,y,z, got '" + v + "'");
        o->eye_given = true;
    });
    value_option(app, "--at", [o](const std::string &v) {
        if (!parse_vec3(v, &o->view.at)) refuse("--at wants x,y,z, got '" + v + "'");
        o->at_given = true;
    });
    value_option(app, "--up", [o](const std::string &v) {
        D3DXVECTOR3 up;
        if (!parse_vec3(v, &up)) refuse("--up wants x,y,z, got '" + v + "'");
        if (!parse_direction(v, &o->view.up)) refuse("--up wants a non-zero x,y,z, got '" + v + "'");
        o->up_given = true;
    });
    value_option(app, "--fov", [o](const std::string &v) {
        if (!parse_float(v, &o->view.fov_y_deg) || !(o->view.fov_y_deg > 0.5f && o->view.fov_y_deg < 179.5f))
            refuse("--fov wants degrees in (0.5, 179.5), got '" + v + "'");
        o->fov_given = true;
    });
    value_option(app, "--frustum", [o, &frustum_given](const std::string &v) {
        if (!parse_frustum(v, &o->view.frustum)) refuse("--frustum wants screen or fitted, got '" + v + "'");
        frustum_given = true;
    });
    value_option(app, "--rt-size", [o, &rt_size_given](const std::string &v) {
        rt_size_given = true;
        unsigned long n = 0;
        if (v == "auto") o->view.rt_size = 0;
        else if (parse_uint(v, 8192, &n) && n >= 1) o->view.rt_size = UINT(n);
        else refuse("--rt-size wants N (1..8192) or auto, got '" + v + "'");
    });
    value_option(app, "--method", [o](const std::string &v) {
        if (v == "vcp") o->view.method = Method::vcp;
        else if (v == "reference") o->view.method = Method::reference;
        else refuse("--method wants vcp or reference, got '" + v + "'");
    });
    value_option(app, "--rotation", [o](const std::string &v) {
        if (!parse_rotation(v, &o->view.rotation)) refuse("--rotation wants article or basis, got '" + v + "'");
    });
    value_option(app, "--out", [o, &out_given](const std::string &v) {
        if (v.empty()) refuse("--out wants a file name");
        o->out = v;
        out_given = true;
    });
    value_option(app, "--compare", [o](const std::string &v) {
        if (v.empty()) refuse("--compare wants a file name");
        o->compare = v;
    });
    value_option(app, "--scene", [o](const std::string &v) {
        if (v.empty()) refuse("--scene wants a file name");
        const std::vector<std::string> &names = builtin_scene_names();
        if (v[0] == ':' && std::find(names.begin(), names.end(), v) == names.end()) {
            std::string list;
            for (const std::string &n : names) list += (list.empty() ? "" : ", ") + n;
            refuse("--scene: unknown built-in scene '" + v + "' (the built-ins: " + list +
                   "; a file whose name starts with ':' is ./" + v + ")");
        }
        o->scene = v;
    });
    value_option(app, "--reflection-culling", [o](const std::string &v) {
        if (v == "on") o->view.reflection_culling = true;
        else if (v == "off") o->view.reflection_culling = false;
        else refuse("--reflection-culling wants on or off, got '" + v + "'");
    });
    value_option(app, "--reflection-msaa", [o](const std::string &v) {
        if (v == "off") o->view.reflection_multisample = D3DMULTISAMPLE_NONE;
        else if (v == "2x") o->view.reflection_multisample = D3DMULTISAMPLE_2_SAMPLES;
        else if (v == "4x") o->view.reflection_multisample = D3DMULTISAMPLE_4_SAMPLES;
        else if (v == "8x") o->view.reflection_multisample = D3DMULTISAMPLE_8_SAMPLES;
        else refuse("--reflection-msaa wants off, 2x, 4x or 8x, got '" + v + "'");
    });
    value_option(app, "--reflection-depth", [o](const std::string &v) {
        if (!parse_depth_format(v, &o->view.reflection_depth))
            refuse("--reflection-depth wants d16, d24s8, d32f or d32f-reversed, got '" + v + "'");
    });
    value_option(app, "--mirror-depth", [o](const std::string &v) {
        unsigned long n = 0;
        if (!parse_uint(v, kMaxMirrorDepth, &n))
            refuse("--mirror-depth wants 0.." + std::to_string(kMaxMirrorDepth) + ", got '" + v + "'");
        o->view.mirror_depth = int(n);
    });
    try {
        std::vector<std::string> reversed(args.rbegin(), args.rend()); // CLI11 takes them last first
        app.parse(reversed);
    } catch (const CLI::ParseError &e) {
        // A value refused above, an option without its value ("--eye: 1
        // required TEXT missing"), an unknown option or a stray argument
        // ("The following argument was not expected: --bogus").
        return bad(e.what());
    }
    if (rt_size_given) {
        if (frustum_given && o->view.frustum == Frustum::screen)
            return bad("--rt-size sizes the fitted frustum's texture; the screen frustum's is the mirror's screen "
                       "rectangle (drop --rt-size or use --frustum fitted)");
        o->view.frustum = Frustum::fitted;
    }
    if (o->frames > 0 && o->out_dir.empty()) return bad("--frames needs --out-dir");
    if (!o->out_dir.empty() && o->frames == 0) return bad("--out-dir needs --frames");
    if (o->frames > 0 && (out_given || !o->compare.empty())) return bad("--frames does not combine with --out or --compare");
    if (!o->compare.empty() && out_given) return bad("--compare writes its own picture; drop --out");
    if (!o->view.draw_mirror && (!o->compare.empty() || o->metrics))
        return bad("--no-mirror has no mirror to compare; drop --compare/--metrics");
    return true;
}

} // namespace vcp
