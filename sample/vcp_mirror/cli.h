// cli.h - the vcp_mirror program on the DX8.1 SDK framework: CMyD3DApplication
// (the sample's CD3DApplication, by way of MirrorApp) and what its WinMain
// (main.cpp) does.
#ifndef VCP_MIRROR_CLI_H
#define VCP_MIRROR_CLI_H

#include "app.h"
#include "options.h"

#include <string>

namespace vcp {

// The command line's application: FrameMove picks the frame's view (the
// options' camera, or pose i of the --frames N fly-through), Render draws it
// through MirrorApp, prints the per-frame line and writes --out or the
// --compare picture; the framework presents every frame and writes
// --out-dir's. A failure's message becomes the framework's error detail.
class CMyD3DApplication : public MirrorApp {
public:
    CMyD3DApplication(Scene scene, const Options &options);

protected:
    HRESULT OneTimeSceneInit() override;
    HRESULT InitDeviceObjects() override;
    HRESULT RestoreDeviceObjects() override;
    HRESULT FrameMove() override;
    HRESULT Render() override;

private:
    bool render(const ViewSettings &v); // render_view + the per-frame line
    HRESULT report(HRESULT hr);         // error() as the framework's error detail

    Options o_;
    ViewSettings frame_view_;
    int frame_ = 0;
    std::string label_ = "frame 0";
};

// WinMain's work: lpCmdLine (the framework's flags already taken out: they
// come from D3DXCompatGetFrameworkSettings) -> the exit status (0, 1 or 2).
int run_vcp_mirror(HINSTANCE instance, const char *cmdline);

} // namespace vcp

#endif // VCP_MIRROR_CLI_H
