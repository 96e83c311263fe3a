// ffp_gl_context.cpp - an OSMesa 4.5 core context for the ffp GL tests, made
// directly (the device's platform layer is not used here). Only this file
// includes osmesa.h; everything else reaches GL through ffp_gl.h's table.
#include <GL/osmesa.h>

#include <string>

namespace ffp_test {

void* osmesa_proc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

namespace {
// One context for the whole process, deliberately never destroyed: tearing
// it down from an exit handler crashes inside Mesa after compute dispatches
// (llvmpipe's state is already half gone), and the process ends anyway.
struct ContextHolder {
  OSMesaContext ctx = nullptr;
  unsigned char buffer[4 * 4 * 4] = {};  // the 4x4 default framebuffer (we draw into FBOs)
};
}  // namespace

bool osmesa_make_context(std::string* why) {
  static ContextHolder holder;
  OSMesaContext& ctx = holder.ctx;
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
    else if (!OSMesaMakeCurrent(ctx, holder.buffer, GL_UNSIGNED_BYTE, 4, 4))
      failure = "OSMesaMakeCurrent failed";
  }
  if (why) *why = failure;
  return failure.empty();
}

}  // namespace ffp_test

// The context above, and 480 bytes libOSMesa leaks per process even after
// OSMesaDestroyContext (measured: create, make current, release, destroy).
// Suppress only allocations made inside libOSMesa, for this executable only;
// a no-op without LeakSanitizer.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
