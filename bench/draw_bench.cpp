// draw_bench: draw-call overhead of the D3D8 fixed-function path.
//
// 10,000 small DrawIndexedPrimitive calls (an 8x8-pixel textured quad from a
// vertex and an index buffer) with state changes between them (the stage-0
// COLOROP alternates MODULATE/ADD and the world matrix cycles through four),
// against the same work issued as raw GL 4.5 in the same run, on an OSMesa
// context of our own: two programs (the two ops), one uniform matrix upload
// and one glDrawElementsBaseVertex per draw. Each iteration ends with a 1x1
// read-back so the GPU (llvmpipe) work is inside the timing on both sides.
//
// GL calls are counted by interposing OSMesaGetProcAddress: every GL entry
// point either side loads (the device through its function table) comes back
// as a counting wrapper, so both sides pay the same wrapper cost.
//
// DOES NOT: measure EGL, a GPU, or Present; link libGL.
//
// Both wall-clock and CPU time (the process's, which with LP_NUM_THREADS=0
// includes llvmpipe's rasterization) are recorded; each case keeps its fastest
// repetition (5 by default, the cases' repetitions randomly interleaved). The ratios use CPU time: on a shared machine wall-clock time is
// mostly waiting for a core. The last line of the output is
// "draw overhead: X.XXx raw GL (worst case)", the larger of the two cases' ratios.
//
// Usage: draw_bench [--gl-breakdown] [benchmark flags]; LP_NUM_THREADS=0 for stable
// llvmpipe numbers on a shared machine. docs/bench-draw.md has results.
#include <benchmark/benchmark.h>

#include <GL/glcorearb.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <d3d8.h>
#include <d3dx8math.h>
#include <headless.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

constexpr int kDraws = 10000;

// ---------------------------------------------------------------------------
// Counting wrappers for every function of the backend's table.

unsigned long long g_gl_calls = 0;

template <typename F, typename Tag>
struct Wrap;
template <typename R, typename... A, typename Tag>
struct Wrap<R (*)(A...), Tag> {
    static inline R (*real)(A...) = nullptr;
    static inline unsigned long long calls = 0;
    static R call(A... a)
    {
        ++calls;
        ++g_gl_calls;
        return real(a...);
    }
    static void set(OSMESAproc p) { real = reinterpret_cast<R (*)(A...)>(p); }
    static OSMESAproc wrapper() { return reinterpret_cast<OSMESAproc>(&call); }
};

#define D3DX_COMPAT_GL_FN(type, name) struct Tag_##name {};
#include "backend/gl_functions.inc"
#undef D3DX_COMPAT_GL_FN

struct Entry {
    const char *name;
    void (*set)(OSMESAproc);
    OSMESAproc (*wrapper)();
    unsigned long long *calls;
};
#define D3DX_COMPAT_GL_FN(type, name) \
    {"gl" #name, &Wrap<type, Tag_##name>::set, &Wrap<type, Tag_##name>::wrapper, &Wrap<type, Tag_##name>::calls},
const Entry kEntries[] = {
#include "backend/gl_functions.inc"
};
#undef D3DX_COMPAT_GL_FN

std::map<std::string, unsigned long long> snapshot_calls()
{
    std::map<std::string, unsigned long long> m;
    for (const Entry &e : kEntries) m[e.name] = *e.calls;
    return m;
}

}  // namespace

// The interposer: the static d3dx_compat_gl library and the raw side below
// both resolve OSMesaGetProcAddress to this definition.
extern "C" GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *name)
{
    using Fn = OSMESAproc (*)(const char *);
    static const Fn next = reinterpret_cast<Fn>(dlsym(RTLD_NEXT, "OSMesaGetProcAddress"));
    const OSMESAproc p = next ? next(name) : nullptr;
    if (!p) return p;
    for (const Entry &e : kEntries) {
        if (std::strcmp(e.name, name) == 0) {
            e.set(p);
            return e.wrapper();
        }
    }
    return p;
}

namespace {

// Four world matrices the draws cycle through (translations inside the 64x64 target).
void world_matrices(D3DXMATRIX m[4])
{
    const float t[4][2] = {{-0.5f, 0.5f}, {0.5f, 0.5f}, {-0.5f, -0.5f}, {0.5f, -0.5f}};
    for (int i = 0; i < 4; ++i) D3DXMatrixTranslation(&m[i], t[i][0], t[i][1], 0);
}

struct QuadVertex {  // D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1
    float x, y, z;
    DWORD c;
    float u, v;
};
constexpr DWORD kFvf = D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1;
// An 8x8-pixel quad at the centre of a 64x64 target (clip space ±0.125), clockwise.
const QuadVertex kQuad[4] = {{-0.125f, 0.125f, 0.5f, 0xff80c0ff, 0, 0},
                             {0.125f, 0.125f, 0.5f, 0xff80c0ff, 1, 0},
                             {-0.125f, -0.125f, 0.5f, 0xff80c0ff, 0, 1},
                             {0.125f, -0.125f, 0.5f, 0xff80c0ff, 1, 1}};
const WORD kIndices[6] = {0, 1, 2, 2, 1, 3};

struct Result {
    double seconds_per_draw = 0;      // wall clock
    double cpu_seconds_per_draw = 0;  // process CPU time
    double gl_calls_per_draw = 0;
};
std::map<std::string, Result> g_results;  // fastest repetition of each benchmark

void keep_fastest(const std::string &name, const Result &r)
{
    auto it = g_results.find(name);
    if (it == g_results.end()) {
        g_results[name] = r;
        return;
    }
    it->second.seconds_per_draw = std::min(it->second.seconds_per_draw, r.seconds_per_draw);
    it->second.cpu_seconds_per_draw = std::min(it->second.cpu_seconds_per_draw, r.cpu_seconds_per_draw);
    it->second.gl_calls_per_draw = r.gl_calls_per_draw;
}

double process_cpu_seconds()
{
    timespec t = {};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

// ---------------------------------------------------------------------------
// D3D8 side.

struct D3DScene {
    IDirect3D8 *d3d = nullptr;
    IDirect3DDevice8 *dev = nullptr;
    IDirect3DVertexBuffer8 *vb = nullptr;
    IDirect3DIndexBuffer8 *ib = nullptr;
    IDirect3DTexture8 *tex = nullptr;
    IDirect3DSurface8 *bb = nullptr, *probe = nullptr;
    std::string error;

    bool create()
    {
        D3DXCompatSetBackend(D3DX_COMPAT_BACKEND_OSMESA);
        d3d = Direct3DCreate8(D3D_SDK_VERSION);
        D3DPRESENT_PARAMETERS pp = {};
        pp.BackBufferWidth = pp.BackBufferHeight = 64;
        pp.BackBufferFormat = D3DFMT_X8R8G8B8;
        pp.BackBufferCount = 1;
        pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
        pp.Windowed = TRUE;
        pp.EnableAutoDepthStencil = TRUE;
        pp.AutoDepthStencilFormat = D3DFMT_D24S8;
        if (!d3d || FAILED(d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr,
                                             D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev))) {
            error = std::string("no device: ") + D3DXCompatGetLastError();
            return false;
        }
        BYTE *p = nullptr;
        if (FAILED(dev->CreateVertexBuffer(sizeof kQuad, D3DUSAGE_WRITEONLY, kFvf, D3DPOOL_MANAGED, &vb)) ||
            FAILED(vb->Lock(0, 0, &p, 0))) return fail("vertex buffer");
        std::memcpy(p, kQuad, sizeof kQuad);
        vb->Unlock();
        if (FAILED(dev->CreateIndexBuffer(sizeof kIndices, D3DUSAGE_WRITEONLY, D3DFMT_INDEX16, D3DPOOL_MANAGED, &ib)) ||
            FAILED(ib->Lock(0, 0, &p, 0))) return fail("index buffer");
        std::memcpy(p, kIndices, sizeof kIndices);
        ib->Unlock();
        if (FAILED(dev->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &tex))) return fail("texture");
        D3DLOCKED_RECT lr;
        tex->LockRect(0, &lr, nullptr, 0);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x)
                reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + y * lr.Pitch)[x] =
                    ((x + y) & 1) ? 0xff404040 : 0xffc0c0c0;
        tex->UnlockRect(0);
        D3DXMATRIX identity;
        D3DXMatrixIdentity(&identity);
        dev->SetTransform(D3DTS_VIEW, &identity);
        dev->SetTransform(D3DTS_PROJECTION, &identity);
        dev->SetRenderState(D3DRS_LIGHTING, FALSE);
        dev->SetTexture(0, tex);
        dev->SetVertexShader(kFvf);
        dev->SetStreamSource(0, vb, sizeof(QuadVertex));
        dev->SetIndices(ib, 0);
        dev->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb);
        if (FAILED(dev->CreateImageSurface(64, 64, D3DFMT_X8R8G8B8, &probe))) return fail("image surface");
        return true;
    }
    bool fail(const char *what)
    {
        error = std::string("setup failed: ") + what;
        return false;
    }
    // Like glReadPixels of one pixel: waits for the rendering.
    DWORD read_one_pixel()
    {
        const RECT r = {32, 32, 33, 33};
        const POINT at = {0, 0};
        dev->CopyRects(bb, &r, 1, probe, &at);
        D3DLOCKED_RECT lr;
        DWORD v = 0;
        if (probe->LockRect(&lr, nullptr, D3DLOCK_READONLY) == D3D_OK) {
            v = *static_cast<DWORD *>(lr.pBits);
            probe->UnlockRect();
        }
        return v;
    }
    ~D3DScene()
    {
        if (dev) {
            dev->SetTexture(0, nullptr);
            dev->SetStreamSource(0, nullptr, 0);
            dev->SetIndices(nullptr, 0);
        }
        for (IUnknown *u : std::initializer_list<IUnknown *>{probe, bb, tex, ib, vb, dev, d3d})
            if (u) u->Release();
    }
};

void BM_D3D8DrawIndexedPrimitive(benchmark::State &state)
{
    const bool changes = state.range(0) != 0;
    D3DScene s;
    if (!s.create()) {
        state.SkipWithError(s.error.c_str());
        return;
    }
    D3DXMATRIX world[4];
    world_matrices(world);
    const DWORD ops[2] = {D3DTOP_MODULATE, D3DTOP_ADD};
    // Warm the program cache (both keys) outside the timing.
    s.dev->BeginScene();
    for (int i = 0; i < 2; ++i) {
        s.dev->SetTextureStageState(0, D3DTSS_COLOROP, ops[i]);
        s.dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 4, 0, 2);
    }
    s.dev->EndScene();
    s.read_one_pixel();
    unsigned long long calls = 0;
    long failures = 0;
    double seconds = 0, cpu_seconds = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        const double cpu0 = process_cpu_seconds();
        const unsigned long long c0 = g_gl_calls;
        s.dev->BeginScene();
        for (int i = 0; i < kDraws; ++i) {
            if (changes || i == 0) {
                s.dev->SetTextureStageState(0, D3DTSS_COLOROP, ops[i & 1]);
                s.dev->SetTransform(D3DTS_WORLD, &world[i & 3]);
            }
            failures += s.dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 4, 0, 2) != D3D_OK;
        }
        s.dev->EndScene();
        calls += g_gl_calls - c0;  // the draws only, not the read-back
        benchmark::DoNotOptimize(s.read_one_pixel());
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        cpu_seconds += process_cpu_seconds() - cpu0;
    }
    if (failures) state.SkipWithError("DrawIndexedPrimitive failed");
    const double draws = double(state.iterations()) * kDraws;
    state.SetItemsProcessed(int64_t(draws));
    state.counters["gl_calls_per_draw"] = double(calls) / draws;
    keep_fastest(changes ? "d3d8" : "d3d8_nochange", {seconds / draws, cpu_seconds / draws, double(calls) / draws});
}

// ---------------------------------------------------------------------------
// Raw GL side: our own OSMesa 4.5 core context, functions loaded by name.

#define RAW_GL_FUNCTIONS(X)                                                                                           \
    X(PFNGLCREATESHADERPROC, CreateShader) X(PFNGLSHADERSOURCEPROC, ShaderSource)                                     \
    X(PFNGLCOMPILESHADERPROC, CompileShader) X(PFNGLGETSHADERIVPROC, GetShaderiv)                                     \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram) X(PFNGLATTACHSHADERPROC, AttachShader)                                   \
    X(PFNGLLINKPROGRAMPROC, LinkProgram) X(PFNGLGETPROGRAMIVPROC, GetProgramiv) X(PFNGLDELETESHADERPROC, DeleteShader) \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram) X(PFNGLUSEPROGRAMPROC, UseProgram)                                       \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation) X(PFNGLPROGRAMUNIFORMMATRIX4FVPROC, ProgramUniformMatrix4fv)   \
    X(PFNGLCREATEBUFFERSPROC, CreateBuffers) X(PFNGLNAMEDBUFFERDATAPROC, NamedBufferData)                             \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers) X(PFNGLCREATEVERTEXARRAYSPROC, CreateVertexArrays)                       \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays) X(PFNGLVERTEXARRAYVERTEXBUFFERPROC, VertexArrayVertexBuffer)   \
    X(PFNGLVERTEXARRAYELEMENTBUFFERPROC, VertexArrayElementBuffer)                                                    \
    X(PFNGLVERTEXARRAYATTRIBFORMATPROC, VertexArrayAttribFormat)                                                      \
    X(PFNGLVERTEXARRAYATTRIBBINDINGPROC, VertexArrayAttribBinding)                                                    \
    X(PFNGLENABLEVERTEXARRAYATTRIBPROC, EnableVertexArrayAttrib) X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)         \
    X(PFNGLCREATETEXTURESPROC, CreateTextures) X(PFNGLTEXTURESTORAGE2DPROC, TextureStorage2D)                         \
    X(PFNGLTEXTURESUBIMAGE2DPROC, TextureSubImage2D) X(PFNGLTEXTUREPARAMETERIPROC, TextureParameteri)                 \
    X(PFNGLBINDTEXTUREUNITPROC, BindTextureUnit) X(PFNGLDELETETEXTURESPROC, DeleteTextures)                           \
    X(PFNGLCREATEFRAMEBUFFERSPROC, CreateFramebuffers) X(PFNGLCREATERENDERBUFFERSPROC, CreateRenderbuffers)           \
    X(PFNGLNAMEDRENDERBUFFERSTORAGEPROC, NamedRenderbufferStorage)                                                    \
    X(PFNGLNAMEDFRAMEBUFFERRENDERBUFFERPROC, NamedFramebufferRenderbuffer)                                            \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers) X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)           \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer) X(PFNGLVIEWPORTPROC, Viewport) X(PFNGLENABLEPROC, Enable)             \
    X(PFNGLDEPTHFUNCPROC, DepthFunc) X(PFNGLCLIPCONTROLPROC, ClipControl) X(PFNGLFRONTFACEPROC, FrontFace)            \
    X(PFNGLCLEARNAMEDFRAMEBUFFERFVPROC, ClearNamedFramebufferfv) X(PFNGLREADPIXELSPROC, ReadPixels)                   \
    X(PFNGLDRAWELEMENTSBASEVERTEXPROC, DrawElementsBaseVertex) X(PFNGLGETSTRINGPROC, GetString)                     \
    X(PFNGLNAMEDBUFFERSUBDATAPROC, NamedBufferSubData) X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)

struct RawGl {
#define RAW_GL_MEMBER(type, name) type name = nullptr;
    RAW_GL_FUNCTIONS(RAW_GL_MEMBER)
#undef RAW_GL_MEMBER
    OSMesaContext ctx = nullptr;
    unsigned char pixel[4] = {};
    GLuint prog[2] = {}, vbo = 0, ibo = 0, ubo = 0, vao = 0, tex = 0, fbo = 0, rb[2] = {};
    GLint world_loc[2] = {};
    std::string error;

    // use_ubo: the world matrix in a uniform block (glNamedBufferSubData, as the
    // device does) instead of a plain uniform (glProgramUniformMatrix4fv).
    bool create(bool use_ubo)
    {
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                               OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 4,
                               OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
        ctx = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!ctx || !OSMesaMakeCurrent(ctx, pixel, GL_UNSIGNED_BYTE, 1, 1)) {
            error = "no OSMesa 4.5 core context";
            return false;
        }
#define RAW_GL_LOAD(type, name) name = reinterpret_cast<type>(OSMesaGetProcAddress("gl" #name));
        RAW_GL_FUNCTIONS(RAW_GL_LOAD)
#undef RAW_GL_LOAD
        // The same fixed state the device sets: D3D clip space and front faces.
        ClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE);
        FrontFace(GL_CW);
        const std::string vs_text = std::string("#version 450 core\n"
                                                "layout(location = 0) in vec3 pos; layout(location = 1) in vec4 col;\n"
                                                "layout(location = 2) in vec2 uv;\n") +
                                    (use_ubo ? "layout(std140, binding = 0) uniform W { mat4 world; };\n"
                                             : "uniform mat4 world;\n") +
                                    "out vec4 v_col; out vec2 v_uv;\n"
                                    "void main() { gl_Position = world * vec4(pos, 1.0); v_col = col; v_uv = uv; }\n";
        const char *vs = vs_text.c_str();
        const char *fs[2] = {"#version 450 core\n"
                             "layout(binding = 0) uniform sampler2D t; in vec4 v_col; in vec2 v_uv; out vec4 o;\n"
                             "void main() { o = texture(t, v_uv) * v_col; }\n",
                             "#version 450 core\n"
                             "layout(binding = 0) uniform sampler2D t; in vec4 v_col; in vec2 v_uv; out vec4 o;\n"
                             "void main() { o = min(texture(t, v_uv) + v_col, vec4(1.0)); }\n"};
        for (int i = 0; i < 2; ++i) {
            prog[i] = link(vs, fs[i]);
            if (!prog[i]) return false;
            world_loc[i] = GetUniformLocation(prog[i], "world");
        }
        CreateBuffers(1, &vbo);
        NamedBufferData(vbo, sizeof kQuad, kQuad, GL_STATIC_DRAW);
        CreateBuffers(1, &ibo);
        NamedBufferData(ibo, sizeof kIndices, kIndices, GL_STATIC_DRAW);
        if (use_ubo) {
            CreateBuffers(1, &ubo);
            NamedBufferData(ubo, 64, nullptr, GL_DYNAMIC_DRAW);
            BindBufferBase(GL_UNIFORM_BUFFER, 0, ubo);
        }
        CreateVertexArrays(1, &vao);
        VertexArrayVertexBuffer(vao, 0, vbo, 0, sizeof(QuadVertex));
        VertexArrayElementBuffer(vao, ibo);
        VertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
        VertexArrayAttribFormat(vao, 1, GL_BGRA, GL_UNSIGNED_BYTE, GL_TRUE, 12);
        VertexArrayAttribFormat(vao, 2, 2, GL_FLOAT, GL_FALSE, 16);
        for (GLuint a = 0; a < 3; ++a) {
            VertexArrayAttribBinding(vao, a, 0);
            EnableVertexArrayAttrib(vao, a);
        }
        BindVertexArray(vao);
        CreateTextures(GL_TEXTURE_2D, 1, &tex);
        TextureStorage2D(tex, 1, GL_RGBA8, 4, 4);
        std::vector<unsigned> texels(16);
        for (int i = 0; i < 16; ++i) texels[i] = (((i % 4) + (i / 4)) & 1) ? 0xff404040u : 0xffc0c0c0u;
        TextureSubImage2D(tex, 0, 0, 0, 4, 4, GL_BGRA, GL_UNSIGNED_BYTE, texels.data());
        TextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        TextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        BindTextureUnit(0, tex);
        CreateFramebuffers(1, &fbo);
        CreateRenderbuffers(2, rb);
        NamedRenderbufferStorage(rb[0], GL_RGBA8, 64, 64);
        NamedRenderbufferStorage(rb[1], GL_DEPTH24_STENCIL8, 64, 64);
        NamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
        NamedFramebufferRenderbuffer(fbo, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
        BindFramebuffer(GL_FRAMEBUFFER, fbo);
        Viewport(0, 0, 64, 64);
        Enable(GL_DEPTH_TEST);
        DepthFunc(GL_LEQUAL);
        const float black[4] = {0, 0, 0, 1};
        ClearNamedFramebufferfv(fbo, GL_COLOR, 0, black);
        return true;
    }
    GLuint link(const char *vs, const char *fs)
    {
        const GLuint p = CreateProgram();
        const char *src[2] = {vs, fs};
        const GLenum type[2] = {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER};
        for (int i = 0; i < 2; ++i) {
            const GLuint s = CreateShader(type[i]);
            ShaderSource(s, 1, &src[i], nullptr);
            CompileShader(s);
            GLint ok = 0;
            GetShaderiv(s, GL_COMPILE_STATUS, &ok);
            if (!ok) {
                error = "shader compile failed";
                return 0;
            }
            AttachShader(p, s);
            DeleteShader(s);
        }
        LinkProgram(p);
        GLint ok = 0;
        GetProgramiv(p, GL_LINK_STATUS, &ok);
        if (!ok) error = "program link failed";
        return ok ? p : 0;
    }
    unsigned read_one_pixel()
    {
        unsigned v = 0;
        ReadPixels(32, 32, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &v);
        return v;
    }
    ~RawGl()
    {
        if (!ctx) return;
        if (DeleteProgram) {
            for (GLuint p : prog) DeleteProgram(p);
            DeleteBuffers(1, &vbo);
            DeleteBuffers(1, &ibo);
            if (ubo) DeleteBuffers(1, &ubo);
            DeleteVertexArrays(1, &vao);
            DeleteTextures(1, &tex);
            DeleteFramebuffers(1, &fbo);
            DeleteRenderbuffers(2, rb);
        }
        // Leave no context current: the device's per-thread tracking must not
        // believe its own context is still bound (see platform/gl_context.h).
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(ctx);
    }
};

void BM_RawGLDrawElements(benchmark::State &state)
{
    const bool changes = state.range(0) != 0, use_ubo = state.range(1) != 0;
    RawGl g;
    if (!g.create(use_ubo)) {
        state.SkipWithError(g.error.c_str());
        return;
    }
    D3DXMATRIX world[4];
    world_matrices(world);
    unsigned long long calls = 0;
    double seconds = 0, cpu_seconds = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        const double cpu0 = process_cpu_seconds();
        const unsigned long long c0 = g_gl_calls;
        for (int i = 0; i < kDraws; ++i) {
            const int p = changes ? (i & 1) : 0;
            if (changes || i == 0) {
                g.UseProgram(g.prog[p]);
                // D3D memory untransposed: GLSL's world * v is D3D's v * World.
                if (use_ubo)
                    g.NamedBufferSubData(g.ubo, 0, 64, &world[i & 3].m[0][0]);
                else
                    g.ProgramUniformMatrix4fv(g.prog[p], g.world_loc[p], 1, GL_FALSE, &world[i & 3].m[0][0]);
            }
            g.DrawElementsBaseVertex(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, nullptr, 0);
        }
        calls += g_gl_calls - c0;
        benchmark::DoNotOptimize(g.read_one_pixel());
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        cpu_seconds += process_cpu_seconds() - cpu0;
    }
    const double draws = double(state.iterations()) * kDraws;
    state.SetItemsProcessed(int64_t(draws));
    state.counters["gl_calls_per_draw"] = double(calls) / draws;
    keep_fastest(std::string(changes ? "gl" : "gl_nochange") + (use_ubo ? "_ubo" : "_uniform"),
                 {seconds / draws, cpu_seconds / draws, double(calls) / draws});
}

// The GL functions one D3D8 draw calls, averaged over 1,000 draws, with and
// without the state changes.
void print_gl_breakdown(bool changes)
{
    D3DScene s;
    if (!s.create()) {
        std::printf("breakdown: %s\n", s.error.c_str());
        return;
    }
    D3DXMATRIX world[4];
    world_matrices(world);
    const DWORD ops[2] = {D3DTOP_MODULATE, D3DTOP_ADD};
    s.dev->BeginScene();
    for (int i = 0; i < 2; ++i) {
        s.dev->SetTextureStageState(0, D3DTSS_COLOROP, ops[i]);
        s.dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 4, 0, 2);
    }
    const auto before = snapshot_calls();
    const int n = 1000;
    for (int i = 0; i < n; ++i) {
        if (changes) {
            s.dev->SetTextureStageState(0, D3DTSS_COLOROP, ops[i & 1]);
            s.dev->SetTransform(D3DTS_WORLD, &world[i & 3]);
        }
        s.dev->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 4, 0, 2);
    }
    const auto after = snapshot_calls();
    s.dev->EndScene();
    std::printf("GL calls per D3D8 draw (%s):\n", changes ? "COLOROP + world change each draw" : "no state change");
    for (const auto &kv : after) {
        const unsigned long long d = kv.second - before.at(kv.first);
        if (d) std::printf("  %-28s %.2f\n", kv.first.c_str(), double(d) / n);
    }
}

}  // namespace

BENCHMARK(BM_D3D8DrawIndexedPrimitive)->Arg(1)->Arg(0)->ArgName("state_changes")->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RawGLDrawElements)
    ->ArgsProduct({{1, 0}, {0, 1}})
    ->ArgNames({"state_changes", "ubo"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

int main(int argc, char **argv)
{
    bool breakdown = false, repetitions = false, interleaving = false;
    std::vector<char *> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--gl-breakdown") == 0) {
            breakdown = true;
            continue;
        }
        repetitions = repetitions || std::strncmp(argv[i], "--benchmark_repetitions", 23) == 0;
        interleaving = interleaving || std::strncmp(argv[i], "--benchmark_enable_random_interleaving", 38) == 0;
        args.push_back(argv[i]);
    }
    // Defaults: 5 repetitions of each case, run in random interleaved order,
    // so that the D3D8 and raw GL repetitions share the machine's load over
    // the same minutes (consecutive repetitions of one case, Google
    // Benchmark's default, let a quiet or a busy minute fall on one side).
    static char default_repetitions[] = "--benchmark_repetitions=5";
    static char default_interleaving[] = "--benchmark_enable_random_interleaving=true";
    if (!repetitions) args.push_back(default_repetitions);
    if (!interleaving) args.push_back(default_interleaving);
    int n = int(args.size());
    benchmark::Initialize(&n, args.data());
    if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    // The ratio against the faster raw-GL variant (plain uniform or uniform
    // block), in CPU time (wall-clock time alongside).
    double worst = 0;
    bool complete = true;
    auto report = [&](const char *what, const std::string &d3d, const std::string &gl) {
        if (!g_results.count(d3d) || !g_results.count(gl + "_ubo") || !g_results.count(gl + "_uniform")) {
            complete = false;
            return;
        }
        const Result &a = g_results[d3d], &u = g_results[gl + "_uniform"], &b = g_results[gl + "_ubo"];
        const Result &best = b.cpu_seconds_per_draw < u.cpu_seconds_per_draw ? b : u;
        const double ratio = a.cpu_seconds_per_draw / best.cpu_seconds_per_draw;
        const double wall = a.seconds_per_draw / std::min(u.seconds_per_draw, b.seconds_per_draw);
        worst = std::max(worst, ratio);
        std::printf("%s: D3D8 %.2f us/draw CPU, %.2f wall (%.2f GL calls/draw); raw GL %.2f / %.2f us/draw CPU "
                    "with a uniform / a uniform block (%.2f GL calls/draw); ratio to the faster raw GL %.2fx CPU "
                    "(wall clock %.2fx)\n",
                    what, a.cpu_seconds_per_draw * 1e6, a.seconds_per_draw * 1e6, a.gl_calls_per_draw,
                    u.cpu_seconds_per_draw * 1e6, b.cpu_seconds_per_draw * 1e6, best.gl_calls_per_draw, ratio, wall);
    };
    report("with state changes", "d3d8", "gl");
    report("without state changes", "d3d8_nochange", "gl_nochange");
    if (breakdown) {
        print_gl_breakdown(true);
        print_gl_breakdown(false);
    }
    if (complete)
        std::printf("draw overhead: %.2fx raw GL (worst case)\n", worst);
    else
        std::printf("draw overhead: not measured (a benchmark was filtered out or skipped)\n");
    return 0;
}
