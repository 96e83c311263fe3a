// main.cpp - the headless entry point of a DX8.1 SDK-framework program: takes
// the framework's flags out of argv (CLI11, unknown arguments allowed through),
// builds lpCmdLine from the rest and calls the program's WinMain. Kept alone in its object file so that only a program
// without main() pulls it from the static library.
#include "dx8_win32.h"
#include "framework_internal.h"

#include <d3dx_compat/headless.h>

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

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
        if (c == '"')
            q.append(backslashes * 2 + 1, '\\');
        else
            q.append(backslashes, '\\');
        backslashes = 0;
        q += c;
    }
    q.append(backslashes * 2, '\\');
    q += '"';
    return q;
}

// The framework's flags. Each check returns the problem ("" when the value is
// good); each apply sets the value (run for every occurrence, in order: the
// last one wins).
struct FrameworkFlag {
    const char *name;
    std::string (*check)(const std::string &);
    void (*apply)(const std::string &);
};

std::string check_frames(const std::string &v)
{
    unsigned long n = 0;
    return parse_uint(v, 1000000, &n) && n > 0 ? "" : "--frames: '" + v + "' is not a whole number from 1 to 1000000";
}
void apply_frames(const std::string &v)
{
    unsigned long n = 0;
    parse_uint(v, 1000000, &n);
    d3dx_compat_framework::settings().frames = static_cast<unsigned>(n);
    d3dx_compat_framework::settings().frames_given = true;
}

bool parse_step(const std::string &v, double *out)
{
    errno = 0;
    char *end = nullptr;
    const double d = v.empty() ? NAN : std::strtod(v.c_str(), &end);
    if (v.empty() || errno != 0 || *end != '\0' || !std::isfinite(d) || d < 0.0 || d > 3600.0) return false;
    *out = d;
    return true;
}
std::string check_step(const std::string &v)
{
    double d = 0;
    return parse_step(v, &d) ? "" : "--fixed-step: '" + v + "' is not a finite number of seconds from 0 to 3600";
}
void apply_step(const std::string &v)
{
    double d = 0;
    parse_step(v, &d);
    d3dx_compat_framework::settings().fixed_step = static_cast<float>(d);
}

bool parse_size(const std::string &v, unsigned long *w, unsigned long *h)
{
    const size_t x = v.find('x');
    return x != std::string::npos && parse_uint(v.substr(0, x), 16384, w) && parse_uint(v.substr(x + 1), 16384, h) &&
           *w > 0 && *h > 0;
}
std::string check_size(const std::string &v)
{
    unsigned long w = 0, h = 0;
    return parse_size(v, &w, &h) ? "" : "--size: '" + v + "' is not WxH with W and H from 1 to 16384";
}
void apply_size(const std::string &v)
{
    unsigned long w = 0, h = 0;
    parse_size(v, &w, &h);
    d3dx_compat_framework::settings().width = static_cast<unsigned>(w);
    d3dx_compat_framework::settings().height = static_cast<unsigned>(h);
}

std::string check_out_dir(const std::string &v) { return v.empty() ? "--out-dir: empty directory name" : ""; }
void apply_out_dir(const std::string &v) { d3dx_compat_framework::settings().out_dir = v; }

std::string check_backend(const std::string &v)
{
    return v == "osmesa" || v == "egl" ? "" : "--backend: '" + v + "' is not osmesa or egl";
}
void apply_backend(const std::string &v)
{
    D3DXCompatSetBackend(v == "egl" ? D3DX_COMPAT_BACKEND_EGL : D3DX_COMPAT_BACKEND_OSMESA);
}

const FrameworkFlag kFlags[] = {
    {"--frames", check_frames, apply_frames},    {"--fixed-step", check_step, apply_step},
    {"--size", check_size, apply_size},          {"--out-dir", check_out_dir, apply_out_dir},
    {"--backend", check_backend, apply_backend},
};

} // namespace

int main(int argc, char **argv)
{
    const char *prog = program_name(argc > 0 ? argv[0] : nullptr);
    const std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
    // CLI11 reads "--out-dir=" (nothing after '=') as "--out-dir" and takes
    // the next argument as its value: an empty value is the flag's problem.
    for (const std::string &a : args) {
        if (a == "--") break;
        for (const FrameworkFlag &f : kFlags)
            if (a == std::string(f.name) + "=") return usage(prog, f.check(""));
    }
    // The framework's flags out, everything else (unknown options, their
    // values, positionals, all after "--") into CLI11's remaining() in order.
    CLI::App app(prog);
    app.set_help_flag(); // --help is the program's
    app.allow_extras();
    std::vector<std::vector<std::string>> values(sizeof kFlags / sizeof kFlags[0]);
    for (size_t i = 0; i < sizeof kFlags / sizeof kFlags[0]; ++i)
        app.add_option(kFlags[i].name, values[i])->allow_extra_args(false); // one value per occurrence
    try {
        app.parse(std::vector<std::string>(args.rbegin(), args.rend())); // CLI11 takes them last first
    } catch (const CLI::ParseError &e) {
        return usage(prog, e.what()); // a flag without its value: "--frames: 1 required TEXT missing"
    }
    // Every value checked before any takes effect (--backend selects the GL backend).
    for (size_t i = 0; i < values.size(); ++i)
        for (const std::string &v : values[i]) {
            const std::string why = kFlags[i].check(v);
            if (!why.empty()) return usage(prog, why);
        }
    for (size_t i = 0; i < values.size(); ++i)
        for (const std::string &v : values[i]) kFlags[i].apply(v);
    std::string cmdline;
    bool marker_dropped = false;
    for (const std::string &a : app.remaining()) {
        if (a == "--" && !marker_dropped) { // the first "--" is CLI11's end-of-options mark: dropped
            marker_dropped = true;
            continue;
        }
        if (!cmdline.empty()) cmdline += ' ';
        cmdline += quote_arg(a);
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
