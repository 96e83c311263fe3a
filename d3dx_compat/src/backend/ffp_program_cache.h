// FfpProgramCache: one linked GL program per canonical FfpKey, built on first
// use from generate_shaders() and kept until the renderer goes.
// DOES NOT: canonicalize or check keys (pass canonical_key() of a key that
// check_key() accepted), or bind anything.
#pragma once

#include <GL/glcorearb.h>

#include <string>
#include <unordered_map>

#include "backend/ffp_key.h"

namespace d3dx_compat {

class GlBackend;

class FfpProgramCache {
public:
    // The program for `key`, or 0 with *error = the compiler/linker log.
    GLuint get(GlBackend &backend, const ffp::FfpKey &key, std::string *error);
    // Deletes every program (the context must be current).
    void clear(GlBackend &backend);
    size_t size() const { return programs_.size(); }

private:
    std::unordered_map<ffp::FfpKey, GLuint, ffp::FfpKeyHash> programs_;
};

} // namespace d3dx_compat
