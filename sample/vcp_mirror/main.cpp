// vcp_mirror - the article's Virtual Camera Position mirror, rendered headlessly.
// `vcp_mirror --help` lists the options; docs/sample.md shows the pictures.
#include "cli.h"

int main(int argc, char **argv) { return vcp::run_vcp_mirror(std::vector<std::string>(argv + 1, argv + argc)); }
