// vcp_mirror - the article's Virtual Camera Position mirror, rendered headlessly
// on the DX8.1 SDK framework: the framework's main() takes its flags (--frames,
// --fixed-step, --size, --out-dir, --backend) out of the command line and
// calls this WinMain with the rest. `vcp_mirror --help` lists the options;
// docs/sample.md shows the pictures.
#include "cli.h"

INT WINAPI WinMain(HINSTANCE hInst, HINSTANCE, LPSTR lpCmdLine, INT) { return vcp::run_vcp_mirror(hInst, lpCmdLine); }
