// ffp_gl_context.cpp - an OSMesa 4.5 core context for the ffp GL tests, made
// directly (the device's platform layer is not used here). Only this file
// includes osmesa.h; everything else reaches GL through ffp_gl.h's table.
#include <GL/osmesa.h>

#include <string>
#include <vector>

namespace ffp_test {

void* osmesa_proc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

bool osmesa_make_context(std::string* why) {
  static OSMesaContext ctx = nullptr;
  static std::vector<unsigned char> buffer(4 * 4 * 4);
  static std::string failure;
  static bool tried = false;
  if (!tried) {
    tried = true;
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 4,
                           OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx)
      failure = "OSMesaCreateContextAttribs(core 4.5) returned NULL";
    else if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 4, 4))
      failure = "OSMesaMakeCurrent failed";
  }
  if (why) *why = failure;
  return failure.empty();
}

}  // namespace ffp_test
