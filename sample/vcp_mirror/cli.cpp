// cli.cpp - what the vcp_mirror program does with its options: the scene and
// camera, then CMyD3DApplication's Create and Run (the framework creates the
// device, runs the frames and writes --out-dir's frame files). Exit status: 0
// success, 1 scene / device / file errors (nothing written), 2 bad arguments
// (usage on stderr; the framework's own flags: its usage line).
#include "cli.h"

#include "options.h"

#include <cstdio>
#include <iostream>
#include <string>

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

// ---- CMyD3DApplication: the framework application the command line drives ----

CMyD3DApplication::CMyD3DApplication(Scene scene, const Options &options) : MirrorApp(std::move(scene)), o_(options)
{
    m_dwCreationWidth = o_.view.width;
    m_dwCreationHeight = o_.view.height;
}

HRESULT CMyD3DApplication::report(HRESULT hr)
{
    if (!error().empty()) SetErrorDetail("%s", error().c_str());
    return FAILED(hr) ? hr : E_FAIL;
}

HRESULT CMyD3DApplication::OneTimeSceneInit()
{
    const HRESULT hr = MirrorApp::OneTimeSceneInit();
    return FAILED(hr) ? report(hr) : hr;
}

HRESULT CMyD3DApplication::InitDeviceObjects()
{
    const HRESULT hr = MirrorApp::InitDeviceObjects();
    return FAILED(hr) ? report(hr) : hr;
}

HRESULT CMyD3DApplication::RestoreDeviceObjects()
{
    const HRESULT hr = MirrorApp::RestoreDeviceObjects();
    return FAILED(hr) ? report(hr) : hr;
}

// The animation: --frames N is a fly-through, frame i at pose i of N
// (fly_through_pose); otherwise the one view of the options.
HRESULT CMyD3DApplication::FrameMove()
{
    frame_view_ = o_.frames > 0 ? fly_through_pose(scene(), o_.view, frame_, o_.frames) : o_.view;
    label_ = "frame " + std::to_string(frame_);
    ++frame_;
    return MirrorApp::FrameMove(frame_view_);
}

bool CMyD3DApplication::render(const ViewSettings &v)
{
    FrameStats stats;
    if (!render_view(v, &stats)) return false;
    std::printf("%s %s: %s\n", label_.c_str(), to_string(v.method), stats.line().c_str());
    return true;
}

// The frame the framework presents (and, with --out-dir, writes). With
// --compare / --metrics the frame is the comparison: the reference and the
// VCP method over the mirror's mask, then the picture or the --out frame.
HRESULT CMyD3DApplication::Render()
{
    if (o_.compare.empty() && !o_.metrics) {
        if (!render(frame_view_)) return report(E_FAIL);
        if (o_.frames > 0) return S_OK; // the framework writes DIR/frame_NNNN.png
        if (!save_back_buffer(o_.out)) return report(E_FAIL);
        std::printf("wrote %s\n", o_.out.c_str());
        return S_OK;
    }
    Image vcp_image, reference_image, mask;
    ViewSettings v = frame_view_;
    v.method = Method::reference;
    if (!render(v) || !read_back_buffer(&reference_image)) return report(E_FAIL);
    v.method = Method::vcp;
    if (!render(v) || !read_back_buffer(&vcp_image)) return report(E_FAIL);
    if (!render_mirror_mask(v, &mask)) return report(E_FAIL);
    print_metrics("vcp-vs-reference", compare_images(vcp_image, reference_image, mask));
    if (!o_.compare.empty()) {
        if (!save_image(side_by_side(vcp_image, reference_image), o_.compare)) return report(E_FAIL);
        std::printf("wrote %s (vcp | reference | |difference| x 8)\n", o_.compare.c_str());
        return S_OK;
    }
    if (!render(frame_view_) || !save_back_buffer(o_.out)) return report(E_FAIL);
    std::printf("wrote %s\n", o_.out.c_str());
    return S_OK;
}

int run_vcp_mirror(HINSTANCE instance, const char *cmdline)
{
    // The framework's flags, as main() parsed them.
    const D3DXCompatFrameworkSettings *fw = D3DXCompatGetFrameworkSettings();
    Options o;
    if (fw->framesGiven) o.frames = int(fw->frames);
    o.out_dir = fw->outDir;
    if (fw->width && fw->height) {
        o.view.width = fw->width;
        o.view.height = fw->height;
    }
    std::string error;
    if (!parse_options(D3DXCompatSplitCommandLine(cmdline), &o, &error)) {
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
    // The SDK sample's WinMain: Create, then Run (the framework reports a
    // failure on stderr and main() exits non-zero).
    CMyD3DApplication app(std::move(scene), o);
    if (FAILED(app.Create(instance))) return 1;
    return app.Run();
}

} // namespace vcp
