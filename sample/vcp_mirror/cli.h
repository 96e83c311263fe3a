// cli.h - the vcp_mirror program as a function (the tests run it in-process too).
#ifndef VCP_MIRROR_CLI_H
#define VCP_MIRROR_CLI_H

#include <string>
#include <vector>

namespace vcp {
// args without the program name; returns the exit status (0, 1 or 2).
int run_vcp_mirror(const std::vector<std::string> &args);
} // namespace vcp

#endif // VCP_MIRROR_CLI_H
