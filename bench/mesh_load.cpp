// mesh_load: load time and peak memory of the .x loader (the GL-free part of
// D3DXLoadMeshFromX: read the file, parse, build the merged mesh) against
// assimp's importer (Assimp::Importer::ReadFile, no post-processing) on the
// same generated files, in one run. Results: docs/bench-mesh.md.
//
//   mesh_load [--dir DIR] [--runs N] [--quads-x N] [--quads-y N]
//     writes DIR/grid_text.x and DIR/grid_binary.x (a grid of 2*X*Y triangles
//     with normals, uvs and two materials; default 1000 x 500 = 1M triangles)
//     with the project's writer, then runs each (loader, file) N times (default
//     3), every run in a fresh child process so that its peak RSS (VmHWM) is its
//     own, and prints a Markdown table: median wall time, median CPU time
//     (user + system, less sensitive to a loaded machine), peak RSS above the
//     process's baseline, and the vertex/face counts each loader returns.
//   mesh_load --child ours|assimp FILE   (used by the above)
#include "xfile.h"

#ifdef D3DX_COMPAT_HAVE_ASSIMP
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

long status_kib(const char *key)
{
    FILE *f = std::fopen("/proc/self/status", "r");
    if (!f) return -1;
    char line[256];
    long v = -1;
    const size_t n = std::strlen(key);
    while (std::fgets(line, sizeof line, f))
        if (std::strncmp(line, key, n) == 0) v = std::atol(line + n);
    std::fclose(f);
    return v;
}

bool read_all(const char *path, std::vector<uint8_t> *out)
{
    FILE *f = std::fopen(path, "rb");
    if (!f) return false;
    std::fseek(f, 0, SEEK_END);
    const long n = std::ftell(f);
    std::fseek(f, 0, SEEK_SET);
    out->resize(static_cast<size_t>(n));
    const bool ok = std::fread(out->data(), 1, out->size(), f) == out->size();
    std::fclose(f);
    return ok;
}

double cpu_seconds()
{
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
}

// Child: one load, prints "wall_seconds cpu_seconds peak_kib vertices faces".
int child(const std::string &loader, const char *path)
{
    const long base = status_kib("VmHWM:");
    const double cpu0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    size_t nv = 0, nf = 0;
    if (loader == "ours") {
        std::vector<uint8_t> bytes;
        if (!read_all(path, &bytes)) {
            std::fprintf(stderr, "mesh_load: cannot read %s\n", path);
            return 2;
        }
        d3dx_compat::xfile::MeshData m;
        const d3dx_compat::xfile::Status st = d3dx_compat::xfile::load_mesh(bytes.data(), bytes.size(), path, &m);
        if (!st.ok()) {
            std::fprintf(stderr, "mesh_load: %s\n", st.message.c_str());
            return 2;
        }
        nv = m.num_vertices();
        nf = m.num_faces();
    } else {
#ifdef D3DX_COMPAT_HAVE_ASSIMP
        Assimp::Importer importer;
        const aiScene *scene = importer.ReadFile(path, 0);
        if (!scene) {
            std::fprintf(stderr, "mesh_load: assimp: %s\n", importer.GetErrorString());
            return 2;
        }
        for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
            nv += scene->mMeshes[i]->mNumVertices;
            nf += scene->mMeshes[i]->mNumFaces;
        }
#else
        std::fprintf(stderr, "mesh_load: built without assimp\n");
        return 2;
#endif
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%.6f %.6f %ld %zu %zu\n", s, cpu_seconds() - cpu0, status_kib("VmHWM:") - base, nv, nf);
    return 0;
}

bool run_child(const char *self, const char *loader, const std::string &file, double *sec, double *cpu, long *kib,
               size_t *nv, size_t *nf)
{
    int fds[2];
    if (pipe(fds) != 0) return false;
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(fds[1], 1);
        close(fds[0]);
        close(fds[1]);
        execl(self, self, "--child", loader, file.c_str(), static_cast<char *>(nullptr));
        _exit(127);
    }
    close(fds[1]);
    char buf[256] = {};
    size_t got = 0;
    ssize_t r;
    while ((r = read(fds[0], buf + got, sizeof buf - 1 - got)) > 0) got += static_cast<size_t>(r);
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return false;
    return std::sscanf(buf, "%lf %lf %ld %zu %zu", sec, cpu, kib, nv, nf) == 5;
}

d3dx_compat::xfile::MeshData make_grid(unsigned qx, unsigned qy)
{
    using namespace d3dx_compat::xfile;
    MeshData m;
    m.fvf = kFvfXyz | kFvfNormal | kFvfTex1;
    for (unsigned y = 0; y <= qy; ++y)
        for (unsigned x = 0; x <= qx; ++x) {
            const float fx = static_cast<float>(x) / qx, fy = static_cast<float>(y) / qy;
            m.positions.insert(m.positions.end(), {fx * 100.0f, 0.25f * (x % 7) + 0.1f * (y % 5), fy * 50.0f});
            m.normals.insert(m.normals.end(), {0.0f, 1.0f, 0.0f});
            m.texcoords.insert(m.texcoords.end(), {fx, fy});
        }
    for (unsigned y = 0; y < qy; ++y)
        for (unsigned x = 0; x < qx; ++x) {
            const uint32_t a = y * (qx + 1) + x, b = a + 1, c = a + qx + 1, d = c + 1;
            const uint32_t attr = x < qx / 2 ? 0 : 1;
            m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
            m.attributes.insert(m.attributes.end(), {attr, attr});
        }
    // Faces sorted by attribute, as a loaded mesh's are (so both loaders see the
    // same order a D3DX-saved file has).
    std::vector<uint32_t> order(m.attributes.size());
    for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](uint32_t i, uint32_t j) { return m.attributes[i] < m.attributes[j]; });
    std::vector<uint32_t> idx, att;
    for (uint32_t f : order) {
        idx.insert(idx.end(), {m.indices[f * 3], m.indices[f * 3 + 1], m.indices[f * 3 + 2]});
        att.push_back(m.attributes[f]);
    }
    m.indices.swap(idx);
    m.attributes.swap(att);
    Material red = default_material(), blue = default_material();
    red.diffuse[0] = 1.0f;
    blue.diffuse[2] = 1.0f;
    blue.has_texture = true;
    blue.texture = "blue.bmp";
    m.materials = {red, blue};
    return m;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc == 4 && std::strcmp(argv[1], "--child") == 0) return child(argv[2], argv[3]);
    std::string dir = "/tmp";
    int runs = 3;
    unsigned qx = 1000, qy = 500;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> const char * {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "mesh_load: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--dir") dir = next();
        else if (a == "--runs") runs = std::atoi(next());
        else if (a == "--quads-x") qx = static_cast<unsigned>(std::atoi(next()));
        else if (a == "--quads-y") qy = static_cast<unsigned>(std::atoi(next()));
        else {
            std::fprintf(stderr, "mesh_load: unknown argument '%s' (usage: mesh_load [--dir DIR] [--runs N] "
                                 "[--quads-x N] [--quads-y N])\n", a.c_str());
            return 2;
        }
    }
    if (runs < 1 || qx < 2 || qy < 1) {
        std::fprintf(stderr, "mesh_load: --runs >= 1, --quads-x >= 2, --quads-y >= 1\n");
        return 2;
    }
    const d3dx_compat::xfile::MeshData grid = make_grid(qx, qy);
    struct File {
        const char *label;
        std::string path;
        size_t bytes;
    } files[] = {{"text", dir + "/grid_text.x", 0}, {"binary", dir + "/grid_binary.x", 0}};
    for (File &f : files) {
        std::vector<uint8_t> bytes;
        const auto fmt = std::strcmp(f.label, "text") == 0 ? d3dx_compat::xfile::SaveFormat::Text
                                                           : d3dx_compat::xfile::SaveFormat::Binary;
        const d3dx_compat::xfile::Status st = d3dx_compat::xfile::write_mesh(grid, fmt, &bytes);
        if (!st.ok()) {
            std::fprintf(stderr, "mesh_load: %s\n", st.message.c_str());
            return 1;
        }
        FILE *out = std::fopen(f.path.c_str(), "wb");
        if (!out || std::fwrite(bytes.data(), 1, bytes.size(), out) != bytes.size() || std::fclose(out) != 0) {
            std::fprintf(stderr, "mesh_load: cannot write %s\n", f.path.c_str());
            return 1;
        }
        f.bytes = bytes.size();
    }
    std::printf("grid: %zu vertices, %zu triangles, 2 materials; %d runs each, median\n\n", grid.num_vertices(),
                grid.num_faces(), runs);
    std::printf("| file | size | loader | wall (s) | CPU (s) | peak RSS (MiB) | vertices | faces |\n"
                "|---|---:|---|---:|---:|---:|---:|---:|\n");
    const char *loaders[] = {"ours",
#ifdef D3DX_COMPAT_HAVE_ASSIMP
                             "assimp"
#endif
    };
    int status = 0;
    for (const File &f : files)
        for (const char *l : loaders) {
            std::vector<double> t, c;
            std::vector<long> k;
            size_t nv = 0, nf = 0;
            for (int r = 0; r < runs; ++r) {
                double s, cs;
                long kib;
                if (!run_child(argv[0], l, f.path, &s, &cs, &kib, &nv, &nf)) {
                    std::fprintf(stderr, "mesh_load: %s on %s failed\n", l, f.path.c_str());
                    status = 1;
                    break;
                }
                t.push_back(s);
                c.push_back(cs);
                k.push_back(kib);
            }
            if (t.empty()) continue;
            std::sort(t.begin(), t.end());
            std::sort(c.begin(), c.end());
            std::sort(k.begin(), k.end());
            std::printf("| %s | %.1f MiB | %s | %.3f | %.3f | %.1f | %zu | %zu |\n", f.label, f.bytes / 1048576.0,
                        std::strcmp(l, "ours") == 0 ? "d3dx_compat" : "assimp", t[t.size() / 2], c[c.size() / 2],
                        k[k.size() / 2] / 1024.0, nv, nf);
            std::fflush(stdout);
        }
    for (const File &f : files) std::remove(f.path.c_str());
    return status;
}
