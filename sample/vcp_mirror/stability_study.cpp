// stability_study - numerical stability of the VCP mirror setup at the extremes
// (the numerical extremes). Writes docs/stability.md: for each extreme, the error of the VCP
// and of the fitted frustum for float / double / camera-relative setup and
// article / basis rotation against an exact long-double reference
// (stability.h), plus a CPU model of depth precision in the reflection pass.
//
//   stability_study [--out FILE] [--check]
//     --out FILE  where to write (default docs/stability.md), atomically
//     --check     compute and verify the bounds the tests pin; write nothing
#include "file_write.h"
#include "scene.h"
#include "stability.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

using namespace vcp;

const Precision kPrecisions[] = {Precision::float32, Precision::float64, Precision::camera_relative};
const Rotation kRotations[] = {Rotation::article, Rotation::basis};
constexpr double kPi = 3.14159265358979323846;

std::string label(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

std::string num(double v)
{
    if (std::isinf(v)) return "fail";
    if (std::isnan(v)) return "NaN";
    if (v == 0) return "0";
    char b[32];
    std::snprintf(b, sizeof b, "%.2g", v);
    return b;
}

struct Row {
    std::string label;
    SetupError e[3][2]; // [precision][rotation]
};

struct Sweep {
    std::string title, what;
    std::vector<Row> rows;
};

// Worst values over everything, per [precision][rotation].
struct Worst {
    double corner[3][2] = {}, reflection[3][2] = {}, vcp[3][2] = {};
    double corner_not_close[3][2] = {}; // excluding cameras closer than 1e-4 mirror sizes
    bool all_finite = true;
    int not_ok[3] = {};
    std::vector<std::string> not_ok_where;
};

Row measure_row(const std::string &label, const ScenarioParams &p, Worst *w)
{
    Row r;
    r.label = label;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 2; ++j) {
            SetupError e = measure_setup(make_scenario(p, kRotations[j], kPrecisions[i]));
            r.e[i][j] = e;
            if (!e.finite) w->all_finite = false;
            if (e.status != MirrorStatus::ok) {
                ++w->not_ok[i];
                w->not_ok_where.push_back(std::string(to_string(kPrecisions[i])) + "/" + to_string(kRotations[j]) +
                                          " (" + to_string(e.status) + ")");
            }
            if (p.distance >= 1e-4) w->corner_not_close[i][j] = std::max(w->corner_not_close[i][j], e.corner_px);
            w->corner[i][j] = std::max(w->corner[i][j], e.corner_px);
            w->reflection[i][j] = std::max(w->reflection[i][j], e.reflection_px);
            w->vcp[i][j] = std::max(w->vcp[i][j], e.vcp_error);
        }
    return r;
}

Vec3d rotate_from(const Vec3d &axis_a, const Vec3d &axis_b, double angle)
{
    return Vec3d{axis_a.x * std::cos(angle) + axis_b.x * std::sin(angle),
                 axis_a.y * std::cos(angle) + axis_b.y * std::sin(angle),
                 axis_a.z * std::cos(angle) + axis_b.z * std::sin(angle)};
}

std::vector<Sweep> run_sweeps(Worst *w)
{
    std::vector<Sweep> sweeps;
    const ScenarioParams base;
    {
        Sweep s{"Camera distance", "camera distance to the mirror centre, in mirror sizes (27.3 deg off the normal)", {}};
        for (double d : {1e-6, 1e-4, 1e-2, 1.0, 1e2, 1e4}) {
            ScenarioParams p = base;
            p.distance = d;
            s.rows.push_back(measure_row(label(d), p, w));
        }
        sweeps.push_back(s);
    }
    {
        Sweep s{"Viewing angle", "camera direction from the mirror normal, degrees (3 sizes away)", {}};
        for (double a : {0.0, 45.0, 80.0, 89.0, 89.9, 89.99}) {
            ScenarioParams p = base;
            p.angle_deg = a;
            s.rows.push_back(measure_row(label(a), p, w));
        }
        sweeps.push_back(s);
    }
    {
        Sweep s{"Scene offset", "whole scene translated by (o, o, o)", {}};
        for (double o : {0.0, 1e3, 1e5, 1e7}) {
            ScenarioParams p = base;
            p.offset = o;
            s.rows.push_back(measure_row(label(o), p, w));
        }
        sweeps.push_back(s);
    }
    {
        Sweep s{"Mirror size", "side of the square mirror (camera 3 sizes away)", {}};
        for (double m : {1e-3, 1e-1, 1.0, 1e1, 1e3}) {
            ScenarioParams p = base;
            p.size = m;
            s.rows.push_back(measure_row(label(m), p, w));
        }
        sweeps.push_back(s);
    }
    {
        Sweep s{"Far/near ratio", "far = near * ratio (near = the camera distance)", {}};
        for (double f : {2.0, 1e3, 1e6, 1e9}) {
            ScenarioParams p = base;
            p.far_over_near = f;
            s.rows.push_back(measure_row(label(f), p, w));
        }
        sweeps.push_back(s);
    }
    {
        Sweep s{"Floor mirror", "normal tilted this many radians from world up (+y), toward -z; camera above", {}};
        for (double t : {0.0, 1e-7, 1e-5, 1e-4, 1e-3, 1e-1}) {
            ScenarioParams p = base;
            p.normal = rotate_from(Vec3d{0, 1, 0}, Vec3d{0, 0, -1}, t);
            s.rows.push_back(measure_row(label(t), p, w));
        }
        sweeps.push_back(s);
    }
    {
        Sweep s{"Normal near -z", "wall mirror, normal yawed this many radians from -z (b near 180 deg)", {}};
        for (double t : {-1e-3, -1e-5, -1e-7, 0.0, 1e-7, 1e-5, 1e-3}) {
            ScenarioParams p = base;
            p.normal = rotate_from(Vec3d{0, 0, -1}, Vec3d{1, 0, 0}, t);
            s.rows.push_back(measure_row(label(t), p, w));
        }
        sweeps.push_back(s);
    }
    {
        Sweep s{"Normal near +x", "wall mirror, normal yawed this many radians from +x (b near -90 deg)", {}};
        for (double t : {-1e-3, -1e-7, 0.0, 1e-7, 1e-3}) {
            ScenarioParams p = base;
            p.normal = rotate_from(Vec3d{1, 0, 0}, Vec3d{0, 0, 1}, t);
            s.rows.push_back(measure_row(label(t), p, w));
        }
        sweeps.push_back(s);
    }
    {
        Sweep s{"Normal near +z", "wall mirror, normal yawed this many radians from +z (b near 0 deg)", {}};
        for (double t : {-1e-3, -1e-5, -1e-7, 0.0, 1e-7, 1e-5, 1e-3}) {
            ScenarioParams p = base;
            p.normal = rotate_from(Vec3d{0, 0, 1}, Vec3d{1, 0, 0}, t);
            s.rows.push_back(measure_row(label(t), p, w));
        }
        sweeps.push_back(s);
    }
    return sweeps;
}

// The article's rotation over all yaws (sign loss), upright and tilted.
struct YawRow {
    double yaw_deg;
    double article, basis, article_down, basis_down;
};
std::vector<YawRow> run_yaw()
{
    std::vector<YawRow> rows;
    for (int deg = -180; deg < 180; deg += 15) {
        YawRow r{double(deg), 0, 0, 0, 0};
        double a = deg * kPi / 180;
        for (int k = 0; k < 2; ++k) {
            double pitch = k == 0 ? 0.0 : -20 * kPi / 180; // k = 1: mirror facing 20 deg down
            ScenarioParams p;
            p.angle_deg = 10;
            p.normal = Vec3d{std::sin(a) * std::cos(pitch), std::sin(pitch), -std::cos(a) * std::cos(pitch)};
            double ea = measure_setup(make_scenario(p, Rotation::article, Precision::float64)).corner_px;
            double eb = measure_setup(make_scenario(p, Rotation::basis, Precision::float64)).corner_px;
            (k == 0 ? r.article : r.article_down) = ea;
            (k == 0 ? r.basis : r.basis_down) = eb;
        }
        rows.push_back(r);
    }
    return rows;
}

struct DepthRow {
    double near_plane, ratio;
    double rate[4];
};
const DepthFormat kFormats[] = {DepthFormat::d16, DepthFormat::d24, DepthFormat::d32f, DepthFormat::d32f_reversed};
std::vector<DepthRow> run_depth()
{
    std::vector<DepthRow> rows;
    for (double n : {1e-2, 1.0})
        for (double ratio : {1e2, 1e4, 1e6, 1e9}) {
            DepthRow r{n, ratio, {}};
            for (int f = 0; f < 4; ++f) r.rate[f] = z_fight_rate(kFormats[f], n, n * ratio, 1e-4, 10.0, 20000);
            rows.push_back(r);
        }
    return rows;
}

// The bounds the tests pin (tests/sample/test_stability.cpp). Returns failures.
std::vector<std::string> check_bounds(const Worst &w)
{
    std::vector<std::string> f;
    auto P = [](Precision p) { return int(p); };
    const int cr = P(Precision::camera_relative), fl = P(Precision::float32), db = P(Precision::float64);
    if (!w.all_finite) f.push_back("a non-finite value in some result");
    if (w.not_ok[cr] || w.not_ok[db]) f.push_back("a double or camera-relative setup did not return ok");
    if (w.not_ok[fl] > 2) f.push_back("float failed beyond the 1e7 offset");
    if (!(w.corner_not_close[cr][1] < 0.5)) f.push_back("basis + camera-relative corner error >= 0.5 px");
    if (!(w.corner[cr][1] < 10)) f.push_back("basis + camera-relative corner error >= 10 px (close camera)");
    if (!(w.reflection[cr][1] < 0.01)) f.push_back("camera-relative reflection error >= 0.01 px");
    if (!(w.corner[fl][1] > 0.5) || !(w.corner[db][1] > 0.5))
        f.push_back("float or double no longer breaks (update the study's text)");
    return f;
}

std::string markdown(const std::vector<Sweep> &sweeps, const Worst &w, const std::vector<YawRow> &yaw,
                     const std::vector<DepthRow> &depth)
{
    std::ostringstream o;
    o << "# Numerical stability of the VCP mirror setup\n\n"
         "Generated by `stability_study` (sample/vcp_mirror/stability_study.cpp); do not edit by hand.\n"
         "Re-run: `build/<dir>/sample/vcp_mirror/stability_study --out docs/stability.md`.\n\n"
         "## What is measured\n\n"
         "The article's steps 2-10 (`compute_mirror_camera`, sample/vcp_mirror/mirror_camera.h) at the extremes\n"
         "(camera distance, viewing angle, scene offset, mirror size, far/near ratio, mirror normals), for each setup precision (`float` = D3DX float calls as the article; `double` = the same steps in\n"
         "double, matrices rounded to float at the end; `camera-relative` = the camera position subtracted in double\n"
         "first and the mirror plane taken in double, then the float steps) and each step-5 rotation (`article` = acos angles + z-sign check; `basis` =\n"
         "the LookAt basis of step 10). The reference is exact: long double, written from first principles\n"
         "(stability.cpp: Newell normal, VCP = eye - 2dn, frame from world up, box of the camera-space mirror),\n"
         "sharing no code with the steps. Base case: a 1 x 1 mirror yawed -20 deg and pitched 10 deg from facing -z,\n"
         "camera 3 sizes away, 27.3 deg off the normal, far = 1000 near; each table varies one thing.\n\n"
         "- **corner px**: the mirror's vertices projected with the computed view x projection (evaluated in long\n"
         "  double on the float matrices) against the exact fitted frustum, max over vertices, in pixels of a\n"
         "  1024 x 768 reflection target. With fixed texture coordinates (the article) this is how far the\n"
         "  reflection slides on the mirror; with projective texturing it is how far the fit misses (texels wasted\n"
         "  or mirror edges sampled outside the texture).\n"
         "- **refl px**: for points P in front of the mirror seen at mirror points M (same ray from the exact VCP),\n"
         "  |tex(P) - tex(M)| through the computed camera, in pixels: the error a viewer sees with projective\n"
         "  texturing. It depends only on the centre of projection, so it is the same for both rotations.\n"
         "- **VCP err**: distance of the computed view's centre of projection from the exact VCP, in mirror sizes.\n\n"
         "Errors are of the setup only: the GPU's own float evaluation of world x view x projection is not\n"
         "modelled (with absolute float world coordinates at a 1e7 offset no setup can help it; camera-relative\n"
         "world matrices do).\n\n";

    const char *pn[3] = {"float", "double", "camera-relative"};
    o << "## Summary: worst case over every table below\n\n"
         "| setup | corner px, article | corner px, basis | corner px, basis, camera >= 1e-4 sizes away | refl px | "
         "VCP err (sizes) |\n|---|---|---|---|---|---|\n";
    for (int i = 0; i < 3; ++i)
        o << "| " << pn[i] << " | " << num(w.corner[i][0]) << " | " << num(w.corner[i][1]) << " | "
          << num(w.corner_not_close[i][1]) << " | " << num(std::max(w.reflection[i][0], w.reflection[i][1])) << " | "
          << num(std::max(w.vcp[i][0], w.vcp[i][1])) << " |\n";
    o << "\n`fail` = the setup did not return `ok`. Every result is finite (no NaN, no inf): "
      << (w.all_finite ? "yes" : "NO") << ". Not `ok`:";
    for (const std::string &s : w.not_ok_where) o << " " << s << ";";
    if (w.not_ok_where.empty()) o << " none";
    o << " (at the 1e7 offset the float-rounded vertices of the 1 x 1 mirror collapse: a defined\n"
         "`degenerate_polygon`, not a NaN).\n\n"
         "### Findings\n\n";
    // The numbers quoted here are looked up in the tables, so the text cannot drift from them.
    auto at = [&sweeps](const std::string &title, const std::string &row, int precision, int rotation) {
        for (const Sweep &s : sweeps)
            if (s.title == title)
                for (const Row &r : s.rows)
                    if (r.label == row) return r.e[precision][rotation];
        return SetupError{MirrorStatus::numerical_failure, false, NAN, NAN, NAN};
    };
    const int F = 0, D = 1, C = 2, ART = 0, BAS = 1;
    o << "- **Scene offset**: `float` and `double` both break (" << num(at("Scene offset", "100000", F, BAS).corner_px)
      << " and " << num(at("Scene offset", "100000", D, BAS).corner_px) << " px at 1e5; "
      << num(at("Scene offset", "1e+07", F, BAS).corner_px) << " and "
      << num(at("Scene offset", "1e+07", D, BAS).corner_px)
      << " px at 1e7): the float view matrix cannot hold an absolute\n"
         "  translation of 1e5..1e7 to better than its ulp. `camera-relative` is offset-independent ("
      << num(at("Scene offset", "0", C, BAS).corner_px) << " px at 0, " << num(at("Scene offset", "1e+07", C, BAS).corner_px)
      << " px at 1e7).\n"
         "- **Grazing angles**: LookAt's direction `eye - VCP` = 2dn is the difference of two nearly equal float\n"
         "  positions when d is small, so the `float` view tilts by ulp/d: "
      << num(at("Viewing angle", "89.9", F, BAS).corner_px) << " px at 89.9 deg, "
      << num(at("Viewing angle", "89.99", F, BAS).corner_px)
      << " px at 89.99 deg.\n"
         "  `camera-relative` has eye = 0 and VCP = -2dn from a double plane: "
      << num(at("Viewing angle", "89.99", C, BAS).corner_px)
      << " px at 89.99 deg.\n"
         "- **Very close cameras** (< 1e-4 sizes): any float view matrix's rotation rounding (~6e-8 rad) tilts the\n"
         "  near plane against the mirror by more than d at the mirror's edge: corner fit "
      << num(at("Camera distance", "1e-06", D, BAS).corner_px) << " (double) to "
      << num(at("Camera distance", "1e-06", F, BAS).corner_px) << " (float) px at 1e-6 sizes ("
      << num(at("Camera distance", "1e-06", C, BAS).corner_px) << " camera-relative), while refl px stays "
      << num(std::max({at("Camera distance", "1e-06", F, BAS).reflection_px,
                       at("Camera distance", "1e-06", D, BAS).reflection_px,
                       at("Camera distance", "1e-06", C, BAS).reflection_px}))
      << "\n  (the centre of projection is right). With projective texturing the viewer sees refl px; the corner\n"
         "  error only shifts the fit by a few texels (keep a texel of border / clamp addressing).\n"
         "- **The article's rotation**: acos near 0/180 deg and the sign loss: "
      << num(at("Normal near -z", "0.001", F, ART).corner_px) << " px for a normal 1e-3 rad from -z (basis "
      << num(at("Normal near -z", "0.001", F, BAS).corner_px) << "), "
      << num(at("Normal near +z", "-1e-05", F, ART).corner_px) << " px at 1e-5 rad from +z in float (basis "
      << num(at("Normal near +z", "-1e-05", F, BAS).corner_px)
      << "), and\n  thousands of px for whole ranges of yaw and for mirrors facing down (table below); near a\n"
         "  horizontal mirror it disagrees with LookAt's roll ("
      << num(at("Floor mirror", "0.0001", D, ART).corner_px) << " px at 1e-4 rad from up, basis "
      << num(at("Floor mirror", "0.0001", D, BAS).corner_px)
      << ").\n"
         "- **Far/near** does not affect the xy fit (identical rows); it is a depth-precision question (last table).\n\n";
    o << "### Defaults chosen from this study\n\n"
         "- **`--rotation basis`**: it is step 10's own orientation by construction, so the fitted frustum matches\n"
         "  the view to float rounding at every extreme; the article's rotation loses the angle's sign (wrong\n"
         "  frustum for whole ranges of orientations, table *Article rotation over all yaws*) and precision near\n"
         "  0/180 deg and near horizontal mirrors.\n"
         "- **precision `camera-relative`**: the only setup accurate everywhere: corner fit at most "
      << num(w.corner_not_close[C][BAS])
      << " px in every row\n"
         "  with the camera at least 1e-4 mirror sizes away (offsets to 1e7, grazing to 89.99 deg, sizes 1e-3..1e3,\n"
         "  far/near to 1e9, normals within 1e-7 rad of the axes), "
      << num(w.corner[C][BAS])
      << " px closer, and the reflection error a viewer\n"
         "  sees (refl px) at most "
      << num(w.reflection[C][BAS])
      << " px in every row. It asks the renderer to draw with world matrices translated\n"
         "  by -origin (in double): docs/mirror-setup.md.\n\n";

    for (const Sweep &s : sweeps) {
        o << "## " << s.title << "\n\n" << s.what << ".\n\n";
        o << "| value | corner px float art. | float basis | double art. | double basis | cam-rel art. | cam-rel basis "
             "| refl px float | double | cam-rel | VCP err float | double | cam-rel |\n"
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const Row &r : s.rows) {
            o << "| " << r.label;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 2; ++j) o << " | " << num(r.e[i][j].corner_px);
            for (int i = 0; i < 3; ++i) o << " | " << num(r.e[i][1].reflection_px);
            for (int i = 0; i < 3; ++i) o << " | " << num(r.e[i][1].vcp_error);
            o << " |\n";
        }
        o << "\n";
    }

    o << "## Article rotation over all yaws (sign loss)\n\n"
         "Corner px (double setup, so only the method's error shows) for a wall mirror yawed from facing -z, upright\n"
         "and facing 20 deg down. acos returns |angle|: the z-sign check repairs the y angle only where\n"
         "|cos 2b| < 0 (b the virtual camera's yaw, |b| in (45, 135) deg), and nothing repairs the x angle of a\n"
         "mirror facing down.\n\n"
         "| yaw deg | article upright | basis upright | article facing down | basis facing down |\n|---|---|---|---|---|\n";
    for (const YawRow &r : yaw)
        o << "| " << r.yaw_deg << " | " << num(r.article) << " | " << num(r.basis) << " | " << num(r.article_down)
          << " | " << num(r.basis_down) << " |\n";

    o << "\n## Depth precision in the reflection pass (CPU model)\n\n"
         "A CPU model, not a GPU measurement: two surfaces 1e-4 apart at view depths spread uniformly over the first\n"
         "10 units behind the near plane (the mirror); window depth computed in float from the\n"
         "D3DXMatrixPerspectiveOffCenterLH matrix, then quantized to D16 / D24 unorm or kept as D32F; reversed-Z\n"
         "swaps near and far in the projection and tests GREATER. Cell: the fraction of samples where the nearer\n"
         "surface does not strictly win (z-fighting rate).\n\n"
         "| near | far/near | D16 | D24 | D32F | D32F reversed-Z |\n|---|---|---|---|---|---|\n";
    for (const DepthRow &r : depth) {
        o << "| " << num(r.near_plane) << " | " << num(r.ratio);
        for (double v : r.rate) o << " | " << num(v);
        o << " |\n";
    }
    o << "\nNear is the camera's distance to the mirror (step 4), so it shrinks as the camera approaches the\n"
         "mirror and the depth range behind it is spent in the first few near-distances. D16 fights almost\n"
         "everywhere at this separation; standard D32F is no better than D24 (window depth near 1 is a float\n"
         "with a 24-bit significand, the same step as D24); reversed-Z D32F does not fight in any row, since the\n"
         "float's exponent then follows 1/z. For the reflection pass of a close camera: D32F reversed-Z, or D24\n"
         "with the near plane kept >= 1/100 of the reflection's depth.\n";
    return o.str();
}

int usage(FILE *to, int code)
{
    std::fprintf(to, "usage: stability_study [--out FILE] [--check]\n"
                     "  --out FILE  write the report there (default docs/stability.md), atomically\n"
                     "  --check     compute and verify the pinned bounds; write nothing; exit 1 on failure\n");
    return code;
}

} // namespace

int main(int argc, char **argv)
{
    std::string out = "docs/stability.md";
    bool check = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
        else if (!std::strcmp(argv[i], "--check")) check = true;
        else if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) return usage(stdout, 0);
        else return usage(stderr, 2);
    }
    if (out.empty()) return usage(stderr, 2);
    Worst worst;
    std::vector<Sweep> sweeps = run_sweeps(&worst);
    std::vector<std::string> failures = check_bounds(worst);
    for (const std::string &f : failures) std::fprintf(stderr, "stability_study: bound violated: %s\n", f.c_str());
    if (check) {
        std::printf("stability_study: %s\n", failures.empty() ? "all bounds hold" : "bounds violated");
        return failures.empty() ? 0 : 1;
    }
    std::string text = markdown(sweeps, worst, run_yaw(), run_depth());
    std::string error;
    if (!write_file_atomic(out, text, &error)) {
        std::fprintf(stderr, "stability_study: %s\n", error.c_str());
        return 1;
    }
    std::printf("stability_study: wrote %s\n", out.c_str());
    return failures.empty() ? 0 : 1;
}
