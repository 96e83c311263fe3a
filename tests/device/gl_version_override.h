// Test support: makes the GL contexts the device creates report another GL
// version (glGetIntegerv(GL_MAJOR/MINOR_VERSION), glGetString(GL_VERSION)),
// by interposing OSMesaGetProcAddress and eglGetProcAddress in the test
// executable. The library itself has no test hook. 0, 0 reports the real one.
#pragma once

namespace d3dx_compat_test {

void override_gl_version(int major, int minor);

} // namespace d3dx_compat_test
