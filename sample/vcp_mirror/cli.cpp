// cli.cpp - what the vcp_mirror executable does with its options (main.cpp
// only forwards argv here). Exit status: 0 success, 1 scene / device / file
// errors (nothing written), 2 bad arguments (usage on stderr).
#include "cli.h"

#include "options.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sys/stat.h>

namespace vcp {

namespace {

// The camera: the options over the scene's defaults. A degenerate camera is a
// bad command line when an option chose it (exit 2), a scene problem when the
// scene's defaults alone give it (exit 1, naming the scene).
bool prepare_view(const Scene &scene, const std::string &scene_name, Options *o, std::string *error, int *status)
{
    if (!o->eye_given) o->view.eye = scene.eye;
    if (!o->at_given) o->view.at = scene.at;
    if (!o->fov_given) o->view.fov_y_deg = scene.fov_y_deg;
    const bool scene_camera = !o->eye_given && !o->at_given;
    auto bad = [&](const std::string &option_problem, const std::string &scene_problem, bool scene_fault) {
        *status = scene_fault ? 1 : 2;
        *error = scene_fault ? "scene " + scene_name + ": " + scene_problem : option_problem;
        return false;
    };
    D3DXVECTOR3 dir = o->view.at - o->view.eye, side;
    if (D3DXVec3Length(&dir) < 1e-6f)
        return bad("--eye and --at are the same point", "its default camera's eye and target are the same point",
                   scene_camera);
    D3DXVec3Cross(&side, &o->view.up, &dir);
    if (D3DXVec3Length(&side) < 1e-6f * D3DXVec3Length(&dir) * D3DXVec3Length(&o->view.up))
        return bad("--up is parallel to the view direction",
                   "its default camera looks along world up (give --eye, --at or --up)", scene_camera && !o->up_given);
    return true;
}

void print_metrics(const char *what, const ImageDifference &d)
{
    std::printf("metrics %s: mirror_pixels=%zu mae=%.4f within16=%.5f max=%d (1/255 units)\n", what, d.pixels, d.mae,
                d.within16, d.max_difference);
}

} // namespace

int run_vcp_mirror(const std::vector<std::string> &args)
{
    Options o;
    std::string error;
    if (!parse_options(args, &o, &error)) {
        std::cerr << "vcp_mirror: " << error << "\n" << usage();
        return 2;
    }
    if (o.help) {
        std::cout << usage();
        return 0;
    }
    Scene scene;
    if (o.scene.empty()) {
        scene = default_scene();
    } else if (!builtin_scene(o.scene, &scene)) {
        SceneLoad load = load_obj_scene(o.scene);
        if (!load.ok) {
            std::cerr << "vcp_mirror: " << load.error << "\n";
            return 1;
        }
        scene = std::move(load.scene);
    }
    int status = 0;
    if (!prepare_view(scene, o.scene.empty() ? std::string(":room") : o.scene, &o, &error, &status)) {
        std::cerr << "vcp_mirror: " << error << "\n";
        if (status == 2) std::cerr << usage();
        return status;
    }
    MirrorApp app(scene);
    if (!app.create(o.backend, o.view.width, o.view.height)) {
        std::cerr << "vcp_mirror: " << app.error() << "\n";
        return 1;
    }
    auto render = [&](const ViewSettings &v, const char *label, FrameStats *stats) {
        if (!app.render_view(v, stats)) {
            std::cerr << "vcp_mirror: " << app.error() << "\n";
            return false;
        }
        std::printf("%s %s: %s\n", label, to_string(v.method), stats->line().c_str());
        return true;
    };

    FrameStats stats;
    if (o.frames > 0) {
        if (mkdir(o.out_dir.c_str(), 0777) != 0 && errno != EEXIST) {
            std::cerr << "vcp_mirror: cannot create --out-dir '" << o.out_dir << "': " << std::strerror(errno) << "\n";
            return 1;
        }
        for (int i = 0; i < o.frames; ++i) {
            const ViewSettings v = fly_through_pose(scene, o.view, i, o.frames);
            char label[32], name[32];
            std::snprintf(label, sizeof label, "frame %d", i);
            std::snprintf(name, sizeof name, "/frame_%04d.png", i);
            if (!render(v, label, &stats)) return 1;
            if (!app.save_back_buffer(o.out_dir + name)) {
                std::cerr << "vcp_mirror: " << app.error() << "\n";
                return 1;
            }
        }
        std::printf("wrote %d frames to %s\n", o.frames, o.out_dir.c_str());
        return 0;
    }

    const bool both = !o.compare.empty() || o.metrics;
    Image vcp_image, reference_image, mask;
    ViewSettings v = o.view;
    if (both) {
        v.method = Method::reference;
        if (!render(v, "frame 0", &stats) || !app.read_back_buffer(&reference_image)) return 1;
        v.method = Method::vcp;
        if (!render(v, "frame 0", &stats) || !app.read_back_buffer(&vcp_image)) return 1;
        if (!app.render_mirror_mask(v, &mask)) {
            std::cerr << "vcp_mirror: " << app.error() << "\n";
            return 1;
        }
        const ImageDifference d = compare_images(vcp_image, reference_image, mask);
        print_metrics("vcp-vs-reference", d);
    }
    if (!o.compare.empty()) {
        if (!app.save_image(side_by_side(vcp_image, reference_image), o.compare)) {
            std::cerr << "vcp_mirror: " << app.error() << "\n";
            return 1;
        }
        std::printf("wrote %s (vcp | reference | |difference| x 8)\n", o.compare.c_str());
        return 0;
    }
    if (!render(o.view, "frame 0", &stats)) return 1;
    if (!app.save_back_buffer(o.out)) {
        std::cerr << "vcp_mirror: " << app.error() << "\n";
        return 1;
    }
    std::printf("wrote %s\n", o.out.c_str());
    return 0;
}

} // namespace vcp
