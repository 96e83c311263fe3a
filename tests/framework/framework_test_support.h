// framework_test_support.h - running sdk_style_app, reading its PNG frames.
#pragma once

#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace fwtest {

inline std::string shell_quote(const std::string &s)
{
    std::string q = "'";
    for (char c : s) {
        if (c == '\'') q += "'\\''";
        else q += c;
    }
    return q + "'";
}

inline std::string read_text(const std::string &path)
{
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

inline bool exists(const std::string &path)
{
    struct stat st;
    return ::lstat(path.c_str(), &st) == 0;
}

struct TempDir {
    std::string path;
    TempDir()
    {
        char t[] = "/tmp/dx8fw-XXXXXX";
        path = ::mkdtemp(t) ? t : "";
    }
    ~TempDir()
    {
        if (!path.empty()) std::system(("rm -rf " + shell_quote(path)).c_str());
    }
};

struct RunResult {
    int exit_code = -1;
    std::string out, err;
};

// Runs `env sdk_style_app args...` with stdout/stderr captured.
inline RunResult run_app(const std::string &dir, const std::vector<std::string> &args, const std::string &env = "")
{
    std::string cmd = env.empty() ? "" : env + " ";
    cmd += shell_quote(SDK_STYLE_APP);
    for (const std::string &a : args) cmd += " " + shell_quote(a);
    cmd += " >" + shell_quote(dir + "/stdout") + " 2>" + shell_quote(dir + "/stderr");
    RunResult r;
    const int st = std::system(cmd.c_str());
    r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    r.out = read_text(dir + "/stdout");
    r.err = read_text(dir + "/stderr");
    return r;
}

struct Image {
    unsigned width = 0, height = 0;
    std::vector<unsigned char> rgba;
    const unsigned char *at(unsigned x, unsigned y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

inline bool read_png(const std::string &path, Image *img)
{
    png_image im;
    std::memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&im, path.c_str())) return false;
    im.format = PNG_FORMAT_RGBA;
    img->width = im.width;
    img->height = im.height;
    img->rgba.resize(PNG_IMAGE_SIZE(im));
    const bool ok = png_image_finish_read(&im, nullptr, img->rgba.data(), 0, nullptr) != 0;
    png_image_free(&im);
    return ok;
}

inline bool write_png(const std::string &path, unsigned w, unsigned h, const std::vector<unsigned char> &rgba)
{
    png_image im;
    std::memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    im.width = w;
    im.height = h;
    im.format = PNG_FORMAT_RGBA;
    return png_image_write_to_file(&im, path.c_str(), 0, rgba.data(), 0, nullptr) != 0;
}

inline std::vector<std::string> lines(const std::string &text)
{
    std::vector<std::string> v;
    std::stringstream ss(text);
    std::string l;
    while (std::getline(ss, l)) v.push_back(l);
    return v;
}

inline std::vector<std::string> lines_starting(const std::string &text, const std::string &prefix)
{
    std::vector<std::string> v;
    for (const std::string &l : lines(text))
        if (l.compare(0, prefix.size(), prefix) == 0) v.push_back(l);
    return v;
}

} // namespace fwtest
