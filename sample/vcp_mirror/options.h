// options.h - vcp_mirror's own command line (CLI11, no GL); the framework's
// flags (--frames, --out-dir, --size, --backend, --fixed-step) are the
// framework's. Bad arguments -> parse_options() returns false with a one-line
// reason naming the option; WinMain prints it and usage() to stderr and exits
// with status 2.
#ifndef VCP_MIRROR_OPTIONS_H
#define VCP_MIRROR_OPTIONS_H

#include "app.h"

#include <string>
#include <vector>

namespace vcp {

struct Options {
    ViewSettings view;
    bool eye_given = false, at_given = false, fov_given = false; // else the scene's camera
    bool up_given = false;              // --up (else 0,1,0; the scene's camera is chosen for it)
    std::string out = "vcp_mirror.png"; // --out (one frame)
    // The framework's flags (main() takes them out of the command line;
    // D3DXCompatGetFrameworkSettings): set before parse_options checks them.
    std::string out_dir;                // --out-dir (with --frames)
    int frames = 0;                     // --frames N: a fly-through (0: not given)
    std::string compare;                // --compare FILE.png
    std::string scene;                  // --scene FILE.obj ("" = the built-in room)
    bool metrics = false;               // --metrics (hidden): VCP vs reference numbers over the mirror
    bool help = false;
};

bool parse_options(const std::vector<std::string> &args, Options *out, std::string *error);
std::string usage();

} // namespace vcp

#endif // VCP_MIRROR_OPTIONS_H
