// ffp_gl.cpp - GL table loading and drawing helpers for the ffp tests.
#include "ffp_gl.h"

#include <cstring>
#include <map>
#include <memory>

namespace ffp_test {

void* osmesa_proc(const char* name);
bool osmesa_make_context(std::string* why);

GlApi gl;

bool ensure_context(std::string* why) {
  static bool loaded = false;
  static std::string failure;
  if (!loaded) {
    loaded = true;
    if (!osmesa_make_context(&failure)) {
      if (why) *why = failure;
      return false;
    }
#define FFP_TEST_LOAD(type, name) gl.name = reinterpret_cast<type>(osmesa_proc("gl" #name));
    FFP_TEST_GL_FUNCTIONS(FFP_TEST_LOAD)
#undef FFP_TEST_LOAD
    // OSMesaGetProcAddress returns non-NULL for any name: check the version.
    GLint major = 0, minor = 0;
    gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 45) {
      failure = "OSMesa context is GL " + std::to_string(major) + "." + std::to_string(minor) + ", need 4.5 core";
    } else {
      gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
      gl.ProvokingVertex(GL_FIRST_VERTEX_CONVENTION);  // D3D flat shading uses the first vertex
      GLuint vao = 0;
      gl.GenVertexArrays(1, &vao);
      gl.BindVertexArray(vao);
    }
  }
  if (why) *why = failure;
  return failure.empty();
}

std::string renderer_string() {
  const GLubyte* r = gl.GetString(GL_RENDERER);
  const GLubyte* v = gl.GetString(GL_VERSION);
  return std::string(r ? reinterpret_cast<const char*>(r) : "?") + " / " +
         (v ? reinterpret_cast<const char*>(v) : "?");
}

namespace {
GLuint compile(GLenum type, const std::string& src, std::string* log) {
  GLuint sh = gl.CreateShader(type);
  const char* p = src.c_str();
  gl.ShaderSource(sh, 1, &p, nullptr);
  gl.CompileShader(sh);
  GLint ok = 0;
  gl.GetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char buf[4096] = {0};
    gl.GetShaderInfoLog(sh, sizeof buf, nullptr, buf);
    if (log) *log += std::string("compile: ") + buf + "\n--- source ---\n" + src;
    gl.DeleteShader(sh);
    return 0;
  }
  return sh;
}
GLuint link(const std::vector<GLuint>& shaders, std::string* log) {
  GLuint prog = gl.CreateProgram();
  for (GLuint s : shaders) gl.AttachShader(prog, s);
  gl.LinkProgram(prog);
  for (GLuint s : shaders) gl.DeleteShader(s);
  GLint ok = 0;
  gl.GetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok) {
    char buf[4096] = {0};
    gl.GetProgramInfoLog(prog, sizeof buf, nullptr, buf);
    if (log) *log += std::string("link: ") + buf;
    gl.DeleteProgram(prog);
    return 0;
  }
  return prog;
}
}  // namespace

GLuint build_program(const std::string& vs, const std::string& fs, std::string* log) {
  GLuint v = compile(GL_VERTEX_SHADER, vs, log);
  if (!v) return 0;
  GLuint f = compile(GL_FRAGMENT_SHADER, fs, log);
  if (!f) {
    gl.DeleteShader(v);
    return 0;
  }
  return link({v, f}, log);
}

GLuint build_compute(const std::string& cs, std::string* log) {
  GLuint c = compile(GL_COMPUTE_SHADER, cs, log);
  return c ? link({c}, log) : 0;
}

Target::Target(int width, int height) : w(width), h(height) {
  gl.GenTextures(1, &tex);
  gl.BindTexture(GL_TEXTURE_2D, tex);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.GenFramebuffers(1, &fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
  gl.Viewport(0, 0, w, h);
}

Target::~Target() {
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.DeleteFramebuffers(1, &fbo);
  gl.DeleteTextures(1, &tex);
}

void Target::clear(uint32_t argb) {
  gl.ClearColor(((argb >> 16) & 0xFF) / 255.0f, ((argb >> 8) & 0xFF) / 255.0f, (argb & 0xFF) / 255.0f,
                ((argb >> 24) & 0xFF) / 255.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
}

uint32_t Target::argb_at(int x, int gl_row) const {
  unsigned char p[4] = {0, 0, 0, 0};
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(x, gl_row, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  return (uint32_t(p[3]) << 24) | (uint32_t(p[0]) << 16) | (uint32_t(p[1]) << 8) | p[2];
}

GLuint make_texture(int w, int h, const std::vector<uint32_t>& argb) {
  std::vector<unsigned char> rgba(static_cast<size_t>(w) * h * 4);
  for (size_t i = 0; i < argb.size() && i < rgba.size() / 4; ++i) {
    rgba[i * 4 + 0] = (argb[i] >> 16) & 0xFF;
    rgba[i * 4 + 1] = (argb[i] >> 8) & 0xFF;
    rgba[i * 4 + 2] = argb[i] & 0xFF;
    rgba[i * 4 + 3] = (argb[i] >> 24) & 0xFF;
  }
  GLuint t = 0;
  gl.GenTextures(1, &t);
  gl.BindTexture(GL_TEXTURE_2D, t);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

bool draw(const d3dx_compat::ffp::FfpKey& key, const d3dx_compat::ffp::FfpUniforms& u,
          const std::vector<unsigned char>& bytes, GLenum mode, int count, const GLuint textures[2],
          std::string* error) {
  using namespace d3dx_compat::ffp;
  // Program cache keyed by FfpKey, as GlRenderer keeps one.
  static std::map<std::string, GLuint> cache;
  const FfpKey ck = canonical_key(key);
  const std::string cache_key(reinterpret_cast<const char*>(&ck), sizeof ck);
  GLuint prog = 0;
  auto it = cache.find(cache_key);
  if (it != cache.end()) {
    prog = it->second;
  } else {
    const FfpShaderSource src = generate_shaders(key);
    std::string log;
    prog = build_program(src.vertex, src.fragment, &log);
    if (!prog) {
      if (error) *error = log;
      return false;
    }
    cache[cache_key] = prog;
  }
  static GLuint vbo = 0, ubo = 0, vao = 0;
  if (!vbo) {
    gl.GenBuffers(1, &vbo);
    gl.GenBuffers(1, &ubo);
    gl.GenVertexArrays(1, &vao);
  }
  gl.BindVertexArray(vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes.size()), bytes.data(), GL_STREAM_DRAW);
  gl.BindBuffer(GL_UNIFORM_BUFFER, ubo);
  gl.BufferData(GL_UNIFORM_BUFFER, sizeof(FfpUniforms), &u, GL_STREAM_DRAW);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, kFfpUniformBinding, ubo);

  // VAO from the FVF layout, exactly as the device is meant to.
  const FvfLayout l = fvf_layout(key.fvf);
  struct Attr { const FvfElement* e; int loc; };
  const Attr attrs[] = {{&l.position, kAttribPosition}, {&l.normal, kAttribNormal}, {&l.diffuse, kAttribDiffuse},
                        {&l.specular, kAttribSpecular}, {&l.texcoord[0], kAttribTexCoord0},
                        {&l.texcoord[1], kAttribTexCoord1}};
  for (const Attr& a : attrs) {
    if (!a.e->present) continue;
    if (a.e->is_color)
      gl.VertexAttribFormat(a.loc, GL_BGRA, GL_UNSIGNED_BYTE, GL_TRUE, a.e->offset);
    else
      gl.VertexAttribFormat(a.loc, a.e->components, GL_FLOAT, GL_FALSE, a.e->offset);
    gl.VertexAttribBinding(a.loc, 0);
    gl.EnableVertexAttribArray(a.loc);
  }
  gl.BindVertexBuffer(0, vbo, 0, static_cast<GLsizei>(l.stride));
  for (int s = 0; s < 2; ++s) {
    gl.ActiveTexture(GL_TEXTURE0 + s);
    gl.BindTexture(GL_TEXTURE_2D, textures ? textures[s] : 0);
  }
  gl.ActiveTexture(GL_TEXTURE0);
  for (int i = 0; i < kMaxClipPlanes; ++i) {
    if (ck.clip_plane_mask & (1u << i))
      gl.Enable(GL_CLIP_DISTANCE0 + i);
    else
      gl.Disable(GL_CLIP_DISTANCE0 + i);
  }
  gl.UseProgram(prog);
  gl.DrawArrays(mode, 0, count);
  gl.BindVertexArray(0);
  gl.DeleteVertexArrays(1, &vao);  // fresh VAO each draw: no stale enabled attributes
  vao = 0;
  gl.GenVertexArrays(1, &vao);
  const GLenum err = gl.GetError();
  if (err != GL_NO_ERROR) {
    if (error) *error = "GL error " + std::to_string(err);
    return false;
  }
  return true;
}

}  // namespace ffp_test
