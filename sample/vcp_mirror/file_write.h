// file_write.h - vcp_mirror_core's atomic file write (the stability study's
// report, the room files); the tools that use it link no D3DX.
#ifndef VCP_MIRROR_FILE_WRITE_H
#define VCP_MIRROR_FILE_WRITE_H

#include <string>

namespace vcp {

// Written as D3DXSaveSurfaceToFileA writes images (the rules of
// d3dx_compat's write_file_atomic; these tools link no D3DX): only regular files
// are replaced - a directory, device node, FIFO or socket at `path` (or at a
// symlink's target) is refused; a symlink is written through (temporary file +
// rename in the target's directory); an existing file keeps its mode and
// owner; a new one gets 0666 & ~umask. A temporary file (O_EXCL, unique name)
// is written, fsync'ed and renamed; on failure it is removed and `path` is untouched.
// false + *error ("cannot write PATH: why").
bool write_file_atomic(const std::string &path, const std::string &text, std::string *error);

} // namespace vcp

#endif
