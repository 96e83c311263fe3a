// ffp_gl.h - the GL functions the ffp tests call, loaded through
// OSMesaGetProcAddress (never linked from libGL/libOpenGL: the link-order trap
// in docs/conventions.md), plus small drawing helpers that set up
// a VAO from ffp::fvf_layout() and the FfpUniforms block by hand, as the
// device will.
#ifndef D3DX_COMPAT_TESTS_FFP_GL_H
#define D3DX_COMPAT_TESTS_FFP_GL_H

#include <GL/glcorearb.h>

#include <cstdint>
#include <string>
#include <vector>

#include "ffp_key.h"
#include "ffp_shader_gen.h"
#include "ffp_uniforms.h"

#define FFP_TEST_GL_FUNCTIONS(X)                                   \
  X(PFNGLGETSTRINGPROC, GetString)                                 \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                             \
  X(PFNGLGETERRORPROC, GetError)                                   \
  X(PFNGLCREATESHADERPROC, CreateShader)                           \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                           \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                         \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                             \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                   \
  X(PFNGLDELETESHADERPROC, DeleteShader)                           \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                         \
  X(PFNGLATTACHSHADERPROC, AttachShader)                           \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                             \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                           \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                 \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                         \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                               \
  X(PFNGLGETUNIFORMBLOCKINDEXPROC, GetUniformBlockIndex)           \
  X(PFNGLGETACTIVEUNIFORMBLOCKIVPROC, GetActiveUniformBlockiv)     \
  X(PFNGLGETUNIFORMINDICESPROC, GetUniformIndices)                 \
  X(PFNGLGETACTIVEUNIFORMSIVPROC, GetActiveUniformsiv)             \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                     \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                     \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)               \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                               \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                               \
  X(PFNGLBUFFERDATAPROC, BufferData)                               \
  X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                       \
  X(PFNGLGETBUFFERSUBDATAPROC, GetBufferSubData)                   \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                         \
  X(PFNGLVERTEXATTRIBFORMATPROC, VertexAttribFormat)               \
  X(PFNGLVERTEXATTRIBBINDINGPROC, VertexAttribBinding)             \
  X(PFNGLBINDVERTEXBUFFERPROC, BindVertexBuffer)                   \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)     \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                     \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                     \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)           \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)       \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)               \
  X(PFNGLGENTEXTURESPROC, GenTextures)                             \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                             \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                               \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                         \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                         \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                       \
  X(PFNGLVIEWPORTPROC, Viewport)                                   \
  X(PFNGLCLEARCOLORPROC, ClearColor)                               \
  X(PFNGLCLEARPROC, Clear)                                         \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                               \
  X(PFNGLREADPIXELSPROC, ReadPixels)                               \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                             \
  X(PFNGLENABLEPROC, Enable)                                       \
  X(PFNGLDISABLEPROC, Disable)                                     \
  X(PFNGLPROVOKINGVERTEXPROC, ProvokingVertex)                     \
  X(PFNGLCLIPCONTROLPROC, ClipControl)                             \
  X(PFNGLFRONTFACEPROC, FrontFace)                                 \
  X(PFNGLCULLFACEPROC, CullFace)                                   \
  X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute)                     \
  X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)

namespace ffp_test {

struct GlApi {
#define FFP_TEST_DECLARE(type, name) type name;
  FFP_TEST_GL_FUNCTIONS(FFP_TEST_DECLARE)
#undef FFP_TEST_DECLARE
};
extern GlApi gl;

// Creates (once) an OSMesa 4.5 core context, loads `gl`, sets D3D's clip-space
// depth (glClipControl LOWER_LEFT, ZERO_TO_ONE) and the first-vertex
// provoking convention. false with the reason when no context can be had.
bool ensure_context(std::string* why);
std::string renderer_string();

// Compiles and links; 0 with *log filled on failure.
GLuint build_program(const std::string& vs, const std::string& fs, std::string* log);
GLuint build_compute(const std::string& cs, std::string* log);

// A w x h RGBA8 colour target in an FBO (no depth), viewport set to it.
struct Target {
  GLuint fbo = 0, tex = 0;
  int w = 0, h = 0;
  Target(int width, int height);
  ~Target();
  void clear(uint32_t argb);
  // Pixel at GL row `gl_row` (0 = bottom of GL's window = OSMesa/GL memory row 0).
  uint32_t argb_at(int x, int gl_row) const;
};

// 1..n x m RGBA texture from D3DCOLOR texels, top row first (D3D memory order;
// uploaded as GL rows 0.. so D3D's v = 0 is GL's t = 0). Point filtering, clamp.
GLuint make_texture(int w, int h, const std::vector<uint32_t>& argb_texels);

// Draws `vertex_bytes` (FVF memory layout) with the generated program for
// `key`, the uniform block `u` and up to two textures. Returns false (with
// *error) if the program does not build.
bool draw(const d3dx_compat::ffp::FfpKey& key, const d3dx_compat::ffp::FfpUniforms& u,
          const std::vector<unsigned char>& vertex_bytes, GLenum mode, int count, const GLuint textures[2],
          std::string* error);

}  // namespace ffp_test

#endif
