// OSMesa context creation: a 4.5 core context via OSMesaCreateContextAttribs.
// OSMesa needs a bound colour buffer to make a context current; a 1x1 one is
// enough because all rendering goes to FBOs.
#include "platform/gl_context.h"

#include <GL/osmesa.h>

namespace d3dx_compat {
namespace {

class OsmesaContext final : public GlContext {
public:
    explicit OsmesaContext(OSMesaContext ctx) : ctx_(ctx) {}
    ~OsmesaContext() override
    {
        forget_current();
        if (process_exiting()) return; // see GlContext::process_exiting
        if (OSMesaGetCurrentContext() == ctx_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(ctx_);
    }
    bool do_make_current() override { return OSMesaMakeCurrent(ctx_, pixel_, GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE; }
    void do_release_current() override { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }
    GlProc get_proc_address(const char *name) override { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); }
    BackendKind kind() const override { return BackendKind::osmesa; }

private:
    OSMesaContext ctx_;
    unsigned char pixel_[4] = {};
};

} // namespace

std::unique_ptr<GlContext> create_osmesa_context(std::string *error)
{
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           4,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           5,
                           0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) {
        if (error) *error = "OSMesaCreateContextAttribs failed to create an OpenGL 4.5 core context";
        return nullptr;
    }
    std::unique_ptr<GlContext> result(new OsmesaContext(ctx));
    if (!result->make_current()) {
        if (error) *error = "OSMesaMakeCurrent failed";
        return nullptr;
    }
    return result;
}

} // namespace d3dx_compat
