#include "backend/ffp_program_cache.h"

#include "backend/ffp_shader_gen.h"
#include "backend/gl_backend.h"

namespace d3dx_compat {

GLuint FfpProgramCache::get(GlBackend &backend, const ffp::FfpKey &key, std::string *error)
{
    auto it = programs_.find(key);
    if (it != programs_.end()) return it->second;
    const ffp::FfpShaderSource src = ffp::generate_shaders(key);
    std::string log;
    const GLuint program = backend.create_program(src.vertex.c_str(), src.fragment.c_str(), &log);
    if (!program) {
        if (error) *error = log;
        return 0;
    }
    programs_.emplace(key, program);
    return program;
}

void FfpProgramCache::clear(GlBackend &backend)
{
    for (auto &p : programs_) backend.delete_object(GlObjectKind::program, p.second);
    programs_.clear();
}

} // namespace d3dx_compat
