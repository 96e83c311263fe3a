// cli.cpp - what the vcp_mirror executable does with its options (main.cpp
// only forwards argv here). Exit status: 0 success, 1 scene / device / file
// errors (nothing written), 2 bad arguments (usage on stderr).
#include "cli.h"

#include "options.h"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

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

// Where frame file `path` is finally renamed to: itself, or an existing
// symlink's regular-file target on the same file system as the staging
// directory (the same rules as D3DXSaveSurfaceToFileA). False + message for
// anything that is not a regular file.
bool frame_destination(const std::string &path, dev_t staging_dev, std::string *dest, struct stat *old,
                       bool *exists, std::string *error)
{
    *dest = path;
    *exists = false;
    struct stat lst;
    if (::lstat(path.c_str(), &lst) != 0) {
        if (errno == ENOENT) return true;
        *error = "cannot write '" + path + "': " + std::strerror(errno);
        return false;
    }
    if (S_ISLNK(lst.st_mode)) {
        char resolved[PATH_MAX];
        if (!::realpath(path.c_str(), resolved) || ::stat(resolved, old) != 0) {
            *error = "cannot write '" + path + "': it is a symbolic link whose target cannot be resolved (" +
                     std::strerror(errno) + ")";
            return false;
        }
        if (!S_ISREG(old->st_mode)) {
            *error = "'" + path + "' (-> '" + resolved + "') is " + file_kind(old->st_mode) +
                     ", not a regular file; refusing to replace it";
            return false;
        }
        if (old->st_dev != staging_dev) {
            *error = "cannot write '" + path + "': it links to '" + resolved +
                     "' on another file system (a frame is moved into place by rename)";
            return false;
        }
        *dest = resolved;
        *exists = true;
        return true;
    }
    if (!S_ISREG(lst.st_mode)) {
        *error = "'" + path + "' is " + file_kind(lst.st_mode) + ", not a regular file; refusing to replace it";
        return false;
    }
    *old = lst;
    *exists = true;
    return true;
}

// --frames N --out-dir DIR: all frames or none. Every frame is rendered and
// saved into a hidden staging directory made inside DIR (same file system);
// only when all N succeeded are they renamed over DIR/frame_NNNN.png (existing
// frame files keep their mode and owner). On any failure the staging directory
// - and DIR, if this run created it - is removed, existing frame files are
// untouched, and the message names the failing path.
int write_frames(MirrorApp &app, const Scene &scene, const Options &o,
                 const std::function<bool(const ViewSettings &, const char *, FrameStats *)> &render, FrameStats *stats)
{
    bool created = false;
    if (::mkdir(o.out_dir.c_str(), 0777) == 0) {
        created = true;
    } else if (errno != EEXIST) {
        std::cerr << "vcp_mirror: cannot create --out-dir '" << o.out_dir << "': " << std::strerror(errno) << "\n";
        return 1;
    }
    auto frame_path = [&](int i) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%04d.png", i);
        return o.out_dir + name;
    };
    std::string staging = o.out_dir + "/.vcp_mirror-frames-XXXXXX";
    if (!::mkdtemp(&staging[0])) {
        std::cerr << "vcp_mirror: cannot write '" << frame_path(0) << "': cannot create the staging directory '"
                  << staging << "': " << std::strerror(errno) << "\n";
        if (created) ::rmdir(o.out_dir.c_str());
        return 1;
    }
    std::vector<std::string> staged;
    auto give_up = [&](const std::string &why) {
        for (const std::string &f : staged) ::unlink(f.c_str());
        ::rmdir(staging.c_str());
        if (created) ::rmdir(o.out_dir.c_str());
        std::cerr << "vcp_mirror: " << why << "; no frame written to '" << o.out_dir << "'\n";
        return 1;
    };
    struct stat sst;
    if (::stat(staging.c_str(), &sst) != 0) return give_up("cannot stat '" + staging + "': " + std::strerror(errno));
    // Targets first: a frame name that is a directory, device node, FIFO, ...
    // would fail at the end, after every frame was rendered.
    std::vector<std::string> dests(o.frames);
    std::vector<struct stat> olds(o.frames);
    std::vector<char> existed(o.frames, 0);
    for (int i = 0; i < o.frames; ++i) {
        std::string error;
        bool exists = false;
        if (!frame_destination(frame_path(i), sst.st_dev, &dests[i], &olds[i], &exists, &error)) return give_up(error);
        existed[i] = exists;
    }
    for (int i = 0; i < o.frames; ++i) {
        const ViewSettings v = fly_through_pose(scene, o.view, i, o.frames);
        char label[32], name[32];
        std::snprintf(label, sizeof label, "frame %d", i);
        std::snprintf(name, sizeof name, "/frame_%04d.png", i);
        if (!render(v, label, stats)) return give_up("frame " + std::to_string(i) + " failed");
        const std::string tmp = staging + name;
        if (!app.save_back_buffer(tmp)) {
            ::unlink(tmp.c_str());
            return give_up("cannot write '" + frame_path(i) + "': " + app.error());
        }
        staged.push_back(tmp);
        // An existing frame file keeps its mode and owner.
        if (existed[i]) {
            struct stat now;
            const struct stat &was = olds[i];
            if (::stat(tmp.c_str(), &now) != 0 ||
                ((now.st_uid != was.st_uid || now.st_gid != was.st_gid) &&
                 ::chown(tmp.c_str(), was.st_uid, was.st_gid) != 0) ||
                ::chmod(tmp.c_str(), was.st_mode & 07777) != 0)
                return give_up("cannot keep the mode and owner of '" + frame_path(i) + "': " + std::strerror(errno));
        }
    }
    for (int i = 0; i < o.frames; ++i) {
        if (::rename(staged[i].c_str(), dests[i].c_str()) != 0) {
            // Only a change to DIR while we ran gets here: say exactly what is where.
            const int err = errno;
            std::cerr << "vcp_mirror: cannot rename '" << staged[i] << "' to '" << dests[i] << "': "
                      << std::strerror(err) << "; frames 0.." << i - 1 << " are in place, " << i << ".."
                      << o.frames - 1 << " are in '" << staging << "'\n";
            return 1;
        }
    }
    ::rmdir(staging.c_str());
    std::printf("wrote %d frames to %s\n", o.frames, o.out_dir.c_str());
    return 0;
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
        SceneLoad load = load_scene_file(o.scene); // FILE.x or FILE.obj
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
    if (o.frames > 0) return write_frames(app, scene, o, render, &stats);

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
