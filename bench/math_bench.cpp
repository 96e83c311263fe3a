// math_bench: the article-path D3DX8 functions against GLM's nearest equivalent,
// in the same run, with the ratio ours/GLM printed after the run.
//
//   math_bench [--md_out=FILE] [Google Benchmark flags]
//
// Each benchmark walks a ring of 1024 precomputed random inputs so nothing
// constant-folds, and passes every result through benchmark::DoNotOptimize.
// Both sides are compiled with the same flags (-O2, -ffp-contract=off, no
// fast-math). D3DX functions are out-of-line calls into the static library (as
// in a real port); GLM is header-only and inlines.
#include <d3dx8math.h>

#include <benchmark/benchmark.h>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/euler_angles.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#ifndef D3DX_COMPAT_BUILD_TYPE
#define D3DX_COMPAT_BUILD_TYPE "unknown"
#endif

namespace {

constexpr size_t kRing = 1024;

struct Inputs {
    std::vector<D3DXMATRIX> m1, m2;
    std::vector<glm::mat4> g1, g2;
    std::vector<D3DXVECTOR3> a, b, c;
    std::vector<D3DXPLANE> planes;
    std::vector<float> l, r, bo, t, zn, zf;
};

float uniform(std::mt19937 &g, float lo, float hi)
{
    return (float)((double)lo + ((double)hi - (double)lo) * ((double)(g() >> 8) * (1.0 / 16777216.0)));
}

const Inputs &inputs()
{
    static const Inputs in = [] {
        Inputs x;
        std::mt19937 g(20260513u);
        for (size_t i = 0; i < kRing; ++i) {
            D3DXMATRIX m, n;
            for (int k = 0; k < 16; ++k) (&m._11)[k] = uniform(g, -1, 1), (&n._11)[k] = uniform(g, -1, 1);
            for (int k = 0; k < 4; ++k) m.m[k][k] += 4.0f, n.m[k][k] += 4.0f;  // invertible
            x.m1.push_back(m);
            x.m2.push_back(n);
            glm::mat4 gm, gn;
            std::memcpy(&gm[0][0], &m._11, sizeof m);  // same memory layout
            std::memcpy(&gn[0][0], &n._11, sizeof n);
            x.g1.push_back(gm);
            x.g2.push_back(gn);
            const D3DXVECTOR3 eye(uniform(g, -10, 10), uniform(g, -10, 10), uniform(g, -10, 10));
            x.a.push_back(eye);
            x.b.push_back(eye + D3DXVECTOR3(uniform(g, 1, 5), uniform(g, -1, 1), uniform(g, 1, 5)));
            x.c.push_back(D3DXVECTOR3(uniform(g, -0.2f, 0.2f), 1.0f, uniform(g, -0.2f, 0.2f)));
            x.planes.push_back(D3DXPLANE(uniform(g, -1, 1), uniform(g, 0.5f, 1), uniform(g, -1, 1), uniform(g, -5, 5)));
            const float l = uniform(g, -2, 0), b = uniform(g, -2, 0);
            x.l.push_back(l);
            x.r.push_back(l + uniform(g, 0.5f, 3));
            x.bo.push_back(b);
            x.t.push_back(b + uniform(g, 0.5f, 3));
            x.zn.push_back(uniform(g, 0.5f, 2));
            x.zf.push_back(uniform(g, 50, 500));
        }
        return x;
    }();
    return in;
}

glm::vec3 gv(const D3DXVECTOR3 &v) { return glm::vec3(v.x, v.y, v.z); }

// Inputs of the quaternion / composite-transform benchmarks (a separate seed, so
// the inputs of the benchmarks above are unchanged).
struct QInputs {
    std::vector<D3DXQUATERNION> q1, q2;
    std::vector<glm::quat> g1, g2;
    std::vector<D3DXVECTOR3> scale, center, center2, trans;
    std::vector<float> yaw, pitch, roll, t;
};

D3DXQUATERNION unit_quat(std::mt19937 &g)
{
    D3DXQUATERNION q(uniform(g, -1, 1), uniform(g, -1, 1), uniform(g, -1, 1), uniform(g, -1, 1));
    D3DXQuaternionNormalize(&q, &q);
    return q;
}

const QInputs &qinputs()
{
    static const QInputs in = [] {
        QInputs x;
        std::mt19937 g(20260514u);
        for (size_t i = 0; i < kRing; ++i) {
            const D3DXQUATERNION a = unit_quat(g), b = unit_quat(g);
            x.q1.push_back(a);
            x.q2.push_back(b);
            x.g1.push_back(glm::quat(a.w, a.x, a.y, a.z));
            x.g2.push_back(glm::quat(b.w, b.x, b.y, b.z));
            x.scale.push_back(D3DXVECTOR3(uniform(g, 0.5f, 2), uniform(g, 0.5f, 2), uniform(g, 0.5f, 2)));
            x.center.push_back(D3DXVECTOR3(uniform(g, -5, 5), uniform(g, -5, 5), uniform(g, -5, 5)));
            x.center2.push_back(D3DXVECTOR3(uniform(g, -5, 5), uniform(g, -5, 5), uniform(g, -5, 5)));
            x.trans.push_back(D3DXVECTOR3(uniform(g, -50, 50), uniform(g, -50, 50), uniform(g, -50, 50)));
            x.yaw.push_back(uniform(g, -3.14f, 3.14f));
            x.pitch.push_back(uniform(g, -1.5f, 1.5f));
            x.roll.push_back(uniform(g, -3.14f, 3.14f));
            x.t.push_back(uniform(g, 0, 1));
        }
        return x;
    }();
    return in;
}

// ---- Reflect: GLM has no plane-reflection matrix; this is the GLM-idiomatic
// version of the same formula (normalize the plane, I - 2nn^T, translation -2dn).
glm::mat4 glm_reflect(const glm::vec4 &plane)
{
    const float len = glm::length(glm::vec3(plane));
    const glm::vec4 p = len != 0.0f ? plane / len : glm::vec4(0.0f);
    const glm::vec3 n(p);
    glm::mat4 r(glm::mat3(1.0f) - 2.0f * glm::outerProduct(n, n));
    r[3] = glm::vec4(-2.0f * p.w * n, 1.0f);
    return r;
}

void BM_Reflect_d3dx(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    D3DXMATRIX o;
    for (auto _ : st) {
        benchmark::DoNotOptimize(D3DXMatrixReflect(&o, &in.planes[i]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}
void BM_Reflect_glm(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    for (auto _ : st) {
        const D3DXPLANE &p = in.planes[i];
        glm::mat4 o = glm_reflect(glm::vec4(p.a, p.b, p.c, p.d));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}

void BM_PerspectiveOffCenterLH_d3dx(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    D3DXMATRIX o;
    for (auto _ : st) {
        benchmark::DoNotOptimize(
            D3DXMatrixPerspectiveOffCenterLH(&o, in.l[i], in.r[i], in.bo[i], in.t[i], in.zn[i], in.zf[i]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}
void BM_PerspectiveOffCenterLH_glm(benchmark::State &st)  // glm::frustumLH_ZO (see math-accuracy.md: sign differs)
{
    const Inputs &in = inputs();
    size_t i = 0;
    for (auto _ : st) {
        glm::mat4 o = glm::frustumLH_ZO(in.l[i], in.r[i], in.bo[i], in.t[i], in.zn[i], in.zf[i]);
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}

void BM_LookAtLH_d3dx(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    D3DXMATRIX o;
    for (auto _ : st) {
        benchmark::DoNotOptimize(D3DXMatrixLookAtLH(&o, &in.a[i], &in.b[i], &in.c[i]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}
void BM_LookAtLH_glm(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    for (auto _ : st) {
        glm::mat4 o = glm::lookAtLH(gv(in.a[i]), gv(in.b[i]), gv(in.c[i]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}
void BM_LookAtRH_d3dx(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    D3DXMATRIX o;
    for (auto _ : st) {
        benchmark::DoNotOptimize(D3DXMatrixLookAtRH(&o, &in.a[i], &in.b[i], &in.c[i]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}
void BM_LookAtRH_glm(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    for (auto _ : st) {
        glm::mat4 o = glm::lookAtRH(gv(in.a[i]), gv(in.b[i]), gv(in.c[i]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}

void BM_Multiply_d3dx(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    D3DXMATRIX o;
    for (auto _ : st) {
        benchmark::DoNotOptimize(D3DXMatrixMultiply(&o, &in.m1[i], &in.m2[(i + 7) & (kRing - 1)]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}
void BM_Multiply_glm(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    for (auto _ : st) {
        // D3DX row-vector A*B has the memory of GLM column-vector B*A.
        glm::mat4 o = in.g2[(i + 7) & (kRing - 1)] * in.g1[i];
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}

void BM_Inverse_d3dx(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    D3DXMATRIX o;
    float det;
    for (auto _ : st) {
        benchmark::DoNotOptimize(D3DXMatrixInverse(&o, &det, &in.m1[i]));
        benchmark::DoNotOptimize(o);
        benchmark::DoNotOptimize(det);
        i = (i + 1) & (kRing - 1);
    }
}
void BM_Inverse_glm(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    for (auto _ : st) {
        glm::mat4 o = glm::inverse(in.g1[i]);
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}

void BM_Vec3TransformCoord_d3dx(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    D3DXVECTOR3 o;
    for (auto _ : st) {
        benchmark::DoNotOptimize(D3DXVec3TransformCoord(&o, &in.a[i], &in.m1[(i + 3) & (kRing - 1)]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}
void BM_Vec3TransformCoord_glm(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    for (auto _ : st) {
        const glm::vec4 h = in.g1[(i + 3) & (kRing - 1)] * glm::vec4(gv(in.a[i]), 1.0f);
        glm::vec3 o = glm::vec3(h) / h.w;
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}

void BM_PlaneFromPoints_d3dx(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    D3DXPLANE o;
    for (auto _ : st) {
        benchmark::DoNotOptimize(D3DXPlaneFromPoints(&o, &in.a[i], &in.b[i], &in.c[i]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}
void BM_PlaneFromPoints_glm(benchmark::State &st)
{
    const Inputs &in = inputs();
    size_t i = 0;
    for (auto _ : st) {
        const glm::vec3 a = gv(in.a[i]);
        const glm::vec3 n = glm::normalize(glm::cross(gv(in.b[i]) - a, gv(in.c[i]) - a));
        glm::vec4 o(n, -glm::dot(a, n));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}

// ---- QuaternionSlerp: glm::slerp (also the shorter arc, linear when nearly parallel).
void BM_QuaternionSlerp_d3dx(benchmark::State &st)
{
    const QInputs &in = qinputs();
    size_t i = 0;
    D3DXQUATERNION o;
    for (auto _ : st) {
        benchmark::DoNotOptimize(D3DXQuaternionSlerp(&o, &in.q1[i], &in.q2[i], in.t[i]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}
void BM_QuaternionSlerp_glm(benchmark::State &st)
{
    const QInputs &in = qinputs();
    size_t i = 0;
    for (auto _ : st) {
        glm::quat o = glm::slerp(in.g1[i], in.g2[i], in.t[i]);
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}

// ---- RotationYawPitchRoll: glm::yawPitchRoll (the same Y, X, Z angles).
void BM_RotationYawPitchRoll_d3dx(benchmark::State &st)
{
    const QInputs &in = qinputs();
    size_t i = 0;
    D3DXMATRIX o;
    for (auto _ : st) {
        benchmark::DoNotOptimize(D3DXMatrixRotationYawPitchRoll(&o, in.yaw[i], in.pitch[i], in.roll[i]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}
void BM_RotationYawPitchRoll_glm(benchmark::State &st)
{
    const QInputs &in = qinputs();
    size_t i = 0;
    for (auto _ : st) {
        glm::mat4 o = glm::yawPitchRoll(in.yaw[i], in.pitch[i], in.roll[i]);
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}

// ---- Transformation (every argument given): GLM has no single call; this is the
// GLM-idiomatic composition of the same factors (column vectors, so right to left):
// T(t) T(rc) R T(-rc) T(sc) Rs S Rs^-1 T(-sc).
glm::mat4 glm_transformation(const glm::vec3 &sc, const glm::quat &sr, const glm::vec3 &s, const glm::vec3 &rc,
                             const glm::quat &r, const glm::vec3 &t)
{
    glm::mat4 m = glm::translate(glm::mat4(1.0f), t + rc);
    m = m * glm::mat4_cast(r);
    m = glm::translate(m, sc - rc);
    m = m * glm::mat4_cast(sr);
    m = glm::scale(m, s);
    m = m * glm::mat4_cast(glm::conjugate(sr));
    return glm::translate(m, -sc);
}
void BM_Transformation_d3dx(benchmark::State &st)
{
    const QInputs &in = qinputs();
    size_t i = 0;
    D3DXMATRIX o;
    for (auto _ : st) {
        benchmark::DoNotOptimize(D3DXMatrixTransformation(&o, &in.center[i], &in.q1[i], &in.scale[i], &in.center2[i],
                                                          &in.q2[i], &in.trans[i]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}
void BM_Transformation_glm(benchmark::State &st)
{
    const QInputs &in = qinputs();
    size_t i = 0;
    for (auto _ : st) {
        glm::mat4 o = glm_transformation(gv(in.center[i]), in.g1[i], gv(in.scale[i]), gv(in.center2[i]), in.g2[i],
                                         gv(in.trans[i]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}

// ---- RotationQuaternion: glm::mat4_cast.
void BM_RotationQuaternion_d3dx(benchmark::State &st)
{
    const QInputs &in = qinputs();
    size_t i = 0;
    D3DXMATRIX o;
    for (auto _ : st) {
        benchmark::DoNotOptimize(D3DXMatrixRotationQuaternion(&o, &in.q1[i]));
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}
void BM_RotationQuaternion_glm(benchmark::State &st)
{
    const QInputs &in = qinputs();
    size_t i = 0;
    for (auto _ : st) {
        glm::mat4 o = glm::mat4_cast(in.g1[i]);
        benchmark::DoNotOptimize(o);
        i = (i + 1) & (kRing - 1);
    }
}

#define PAIR(name)                       \
    BENCHMARK(BM_##name##_d3dx)->Name(#name "/d3dx"); \
    BENCHMARK(BM_##name##_glm)->Name(#name "/glm")

PAIR(Reflect);
PAIR(PerspectiveOffCenterLH);
PAIR(LookAtLH);
PAIR(LookAtRH);
PAIR(Multiply);
PAIR(Inverse);
PAIR(Vec3TransformCoord);
PAIR(PlaneFromPoints);
PAIR(QuaternionSlerp);
PAIR(RotationYawPitchRoll);
PAIR(Transformation);
PAIR(RotationQuaternion);

const char *const kPairs[] = {"Reflect",         "PerspectiveOffCenterLH", "LookAtLH",
                              "LookAtRH",        "Multiply",               "Inverse",
                              "Vec3TransformCoord", "PlaneFromPoints",     "QuaternionSlerp",
                              "RotationYawPitchRoll", "Transformation",    "RotationQuaternion"};
const char *const kGlmName[] = {"glm_reflect (GLM ops, same formula)",
                                "glm::frustumLH_ZO",
                                "glm::lookAtLH",
                                "glm::lookAtRH",
                                "glm::mat4 operator*",
                                "glm::inverse",
                                "mat4 * vec4, divide by w",
                                "normalize(cross), -dot",
                                "glm::slerp",
                                "glm::yawPitchRoll",
                                "glm_transformation (translate/mat4_cast/scale, same factors)",
                                "glm::mat4_cast"};
constexpr int kPairCount = (int)(sizeof kPairs / sizeof kPairs[0]);

// Collects per-run times while printing the normal console output. The ratio
// uses the fastest repetition of each benchmark: on a shared, loaded machine the
// minimum is the best estimate of the uncontended cost (run with
// --benchmark_repetitions=N --benchmark_enable_random_interleaving=true).
class RatioReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run> &runs) override
    {
        ConsoleReporter::ReportRuns(runs);
        for (const Run &r : runs) {
            if (r.run_type == Run::RT_Aggregate) continue;
            const std::string name = r.run_name.function_name;
            const double t = r.GetAdjustedCPUTime();  // CPU time: robust to being descheduled
            auto it = min_.find(name);
            if (it == min_.end() || t < it->second) min_[name] = t;
        }
    }
    double time(const std::string &name) const
    {
        auto i = min_.find(name);
        return i == min_.end() ? -1 : i->second;
    }

private:
    std::map<std::string, double> min_;
};

std::string table(const RatioReporter &rep, int *over)
{
    std::string o = "| function | d3dx_compat (ns) | GLM equivalent | GLM (ns) | ratio ours/GLM | goal <= 1.25 |\n"
                    "|---|---:|---|---:|---:|:---:|\n";
    char buf[512];
    *over = 0;
    for (size_t k = 0; k < sizeof kPairs / sizeof kPairs[0]; ++k) {
        const double d = rep.time(std::string(kPairs[k]) + "/d3dx"), g = rep.time(std::string(kPairs[k]) + "/glm");
        if (d < 0 || g < 0) continue;  // filtered out
        const double ratio = d / g;
        if (ratio > 1.25) ++*over;
        std::snprintf(buf, sizeof buf, "| D3DXMatrix%s | %.2f | %s | %.2f | %.2f | %s |\n", kPairs[k], d,
                      kGlmName[k], g, ratio, ratio <= 1.25 ? "yes" : "**no**");
        std::string line = buf;
        if (std::strncmp(kPairs[k], "Vec3", 4) == 0 || std::strncmp(kPairs[k], "Plane", 5) == 0 ||
            std::strncmp(kPairs[k], "Quaternion", 10) == 0)
            line.replace(line.find("D3DXMatrix"), 10, "D3DX");
        o += line;
    }
    return o;
}

std::string notes()
{
    std::string n = "\nNotes:\n\n";
    char host[256] = "unknown";
    if (FILE *f = std::fopen("/proc/cpuinfo", "r")) {
        char line[512];
        while (std::fgets(line, sizeof line, f))
            if (std::strncmp(line, "model name", 10) == 0) {
                const char *c = std::strchr(line, ':');
                if (c) std::snprintf(host, sizeof host, "%s", c + 2);
                host[std::strcspn(host, "\n")] = 0;
                break;
            }
        std::fclose(f);
    }
    double load = -1;
    if (FILE *f = std::fopen("/proc/loadavg", "r")) {
        if (std::fscanf(f, "%lf", &load) != 1) load = -1;
        std::fclose(f);
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "- CPU: %s, %ld online cores, 1-minute load average %.1f at the end of the run (a shared "
                  "machine: hence CPU time and the fastest repetition). Build type %s; both sides use the project "
                  "flags (-ffp-contract=off, no fast-math, no -march).\n",
                  host, sysconf(_SC_NPROCESSORS_ONLN), load, D3DX_COMPAT_BUILD_TYPE);
    n += line;
    n += "- D3DX functions are out-of-line calls into the static library, as a ported program calls them; GLM is "
         "header-only and inlined into the benchmark loop.\n";
    n += "- LookAt: D3DX normalizes three vectors (z, x, y); glm::lookAt normalizes two (f, s) and multiplies by "
         "inversesqrt instead of dividing. The native formula needs the third normalization and the divisions; "
         "we keep them (ULP parity) and instead group the divider work into packed lanes (one division for z, one square "
         "root for |x| and |y|, two divisions for x and y: 5 divider operations instead of 8).\n";
    n += "- Inverse and Multiply evaluate each element's native expression in 4-wide lanes (GCC/Clang vector "
         "extensions): the same IEEE operations per element, bit-identical results (math_accuracy's native-order "
         "column stays 0).\n";
    n += "- PerspectiveOffCenterLH's GLM counterpart glm::frustumLH_ZO has the opposite sign on m20/m21 (GLM 0.9.9; "
         "see math-accuracy.md): the timing is comparable, the result is not.\n";
    n += "- Transformation: GLM has no single call; its row is the GLM-idiomatic composition of the same factors "
         "(glm::translate, glm::mat4_cast, glm::scale, three 4x4 products). D3DX8's chain has nine factors; every one "
         "is affine, so we evaluate each product as a 4x3 times 3x3 (rotations) or a row update (translations, "
         "scaling), dropping only terms that are exact zeros or exact copies (the unit tests pin Wine's native "
         "vectors).\n";
    n += "- QuaternionSlerp: both take the shorter arc and fall back to linear weights for nearly parallel inputs "
         "(D3DX: 1 - |dot| <= 0.001); inputs are random unit quaternions, t in [0, 1].\n";
    n += "- RotationYawPitchRoll / RotationQuaternion: the closed forms, with the shared products formed once "
         "(the same IEEE operations as the written-out native expressions).\n";
    n += "- One run on a shared, loaded machine: the few-nanosecond rows move by up to about 15% between runs "
         "(D3DXMatrixMultiply, unchanged code, has measured 1.19 and 1.33 in consecutive runs); compare ratios "
         "within a run, and rerun before reading a single row above 1.25 as a regression.\n";
    return n;
}

bool write_atomically(const std::string &path, const std::string &text)
{
    const std::string tmp = path + ".tmp." + std::to_string((long)getpid());
    FILE *f = std::fopen(tmp.c_str(), "wb");
    if (!f) {
        std::fprintf(stderr, "math_bench: cannot write %s: %s\n", tmp.c_str(), std::strerror(errno));
        return false;
    }
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    if (std::fclose(f) != 0 || !ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::fprintf(stderr, "math_bench: writing %s failed\n", path.c_str());
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char **argv)
{
    std::string md_out;
    std::vector<char *> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strncmp(argv[i], "--md_out=", 9) == 0)
            md_out = argv[i] + 9;
        else
            args.push_back(argv[i]);
    }
    int n = (int)args.size();
    benchmark::Initialize(&n, args.data());
    if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;
    RatioReporter rep;
    benchmark::RunSpecifiedBenchmarks(&rep);
    benchmark::Shutdown();
    int over = 0;
    const std::string t = table(rep, &over);
    std::printf("\nRatio ours/GLM (fastest repetition of each):\n\n%s\n%d of %d pairs above 1.25x\n",
                t.c_str(), over, kPairCount);
    if (!md_out.empty()) {
        std::string doc;
        doc += "# D3DX8 math benchmark: d3dx_compat vs GLM\n\n";
        doc += "Generated by `bench/math_bench.cpp` (`math_bench --md_out=docs/bench-math.md "
               "--benchmark_repetitions=10 --benchmark_enable_random_interleaving=true`); do not edit the table by "
               "hand. Times are CPU time per call (robust to a loaded machine), the fastest of the interleaved repetitions.\n\n";
        doc += t;
        doc += notes();
        if (!write_atomically(md_out, doc)) return 3;
    }
    return 0;
}
