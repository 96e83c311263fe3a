// main.cpp - the headless entry point of a DX8.1 SDK-framework program: takes
// the framework's flags out of argv, builds lpCmdLine from the rest and calls
// the program's WinMain. Kept alone in its object file so that only a program
// without main() pulls it from the static library.
#include "dx8_win32.h"
#include "framework_internal.h"

#include <d3dx_compat/headless.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

const char *program_name(const char *argv0)
{
    const char *slash = argv0 ? std::strrchr(argv0, '/') : nullptr;
    return slash ? slash + 1 : (argv0 ? argv0 : "program");
}

int usage(const char *prog, const std::string &why)
{
    std::fprintf(stderr, "%s: %s\n", prog, why.c_str());
    std::fprintf(stderr,
                 "usage: %s [--frames N] [--fixed-step S] [--size WxH] [--out-dir DIR] [--backend osmesa|egl] "
                 "[program arguments...]\n",
                 prog);
    return 2;
}

bool parse_uint(const std::string &s, unsigned long max, unsigned long *out)
{
    if (s.empty() || s[0] < '0' || s[0] > '9') return false;
    errno = 0;
    char *end = nullptr;
    const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
    if (errno != 0 || *end != '\0' || v > max) return false;
    *out = static_cast<unsigned long>(v);
    return true;
}

// Windows passes the command line after the program name as one string; an
// argument with white space or quotes is quoted the way CommandLineToArgvW reads it.
std::string quote_arg(const std::string &a)
{
    if (!a.empty() && a.find_first_of(" \t\n\v\"") == std::string::npos) return a;
    std::string q = "\"";
    size_t backslashes = 0;
    for (char c : a) {
        if (c == '\\') {
            ++backslashes;
            continue;
        }
        if (c == '"') q.append(backslashes * 2 + 1, '\\');
        else q.append(backslashes, '\\');
        backslashes = 0;
        q += c;
    }
    q.append(backslashes * 2, '\\');
    q += '"';
    return q;
}

} // namespace

int main(int argc, char **argv)
{
    using d3dx_compat_framework::settings;
    const char *prog = program_name(argc > 0 ? argv[0] : nullptr);
    d3dx_compat_framework::Settings &s = settings();
    std::string cmdline;
    bool passthrough_only = false;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (passthrough_only || arg.compare(0, 2, "--") != 0) {
            if (!cmdline.empty()) cmdline += ' ';
            cmdline += quote_arg(arg);
            continue;
        }
        if (arg == "--") { // everything after is the program's, unchanged
            passthrough_only = true;
            continue;
        }
        std::string name = arg, value;
        bool has_value = false;
        const size_t eq = arg.find('=');
        if (eq != std::string::npos) {
            name = arg.substr(0, eq);
            value = arg.substr(eq + 1);
            has_value = true;
        }
        const bool ours = name == "--frames" || name == "--fixed-step" || name == "--size" || name == "--out-dir" ||
                          name == "--backend";
        if (!ours) { // the program's own flag
            if (!cmdline.empty()) cmdline += ' ';
            cmdline += quote_arg(arg);
            continue;
        }
        if (!has_value) {
            if (i + 1 >= argc) return usage(prog, name + " needs a value");
            value = argv[++i];
        }
        if (name == "--frames") {
            unsigned long n = 0;
            if (!parse_uint(value, 1000000, &n) || n == 0)
                return usage(prog, "--frames: '" + value + "' is not a whole number from 1 to 1000000");
            s.frames = static_cast<unsigned>(n);
            s.frames_given = true;
        } else if (name == "--fixed-step") {
            errno = 0;
            char *end = nullptr;
            const double v = value.empty() ? NAN : std::strtod(value.c_str(), &end);
            if (value.empty() || errno != 0 || *end != '\0' || !std::isfinite(v) || v < 0.0 || v > 3600.0)
                return usage(prog, "--fixed-step: '" + value + "' is not a finite number of seconds from 0 to 3600");
            s.fixed_step = static_cast<float>(v);
        } else if (name == "--size") {
            const size_t x = value.find('x');
            unsigned long w = 0, h = 0;
            if (x == std::string::npos || !parse_uint(value.substr(0, x), 16384, &w) ||
                !parse_uint(value.substr(x + 1), 16384, &h) || w == 0 || h == 0)
                return usage(prog, "--size: '" + value + "' is not WxH with W and H from 1 to 16384");
            s.width = static_cast<unsigned>(w);
            s.height = static_cast<unsigned>(h);
        } else if (name == "--out-dir") {
            if (value.empty()) return usage(prog, "--out-dir: empty directory name");
            s.out_dir = value;
        } else { // --backend
            if (value == "osmesa") D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_OSMESA);
            else if (value == "egl") D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_EGL);
            else return usage(prog, "--backend: '" + value + "' is not osmesa or egl");
        }
    }
    static int module_marker;
    HINSTANCE instance = reinterpret_cast<HINSTANCE>(&module_marker);
    std::string mutable_cmdline = cmdline;
    const int rc = WinMain(instance, NULL, &mutable_cmdline[0], SW_SHOWDEFAULT);
    std::fflush(stdout);
    // SDK samples return 0 from WinMain after a failed Create: the framework's
    // own record of a fatal error decides.
    if (d3dx_compat_framework::fatal()) return 1;
    return rc;
}
