#include "internal_draw.h"

#include <cstddef>
#include <string>

#include "bridge/gl_bridge.h"
#include "device/device8.h"
#include "device/diagnostics.h"
#include "device/texture8.h"

namespace d3dx_compat {
namespace {

const char *const kVertexShader = R"(#version 450 core
layout(location = 0) in vec4 in_position;
layout(location = 1) in vec2 in_uv;
layout(location = 2) in vec4 in_diffuse;
uniform mat4 u_transform;
uniform vec2 u_pixel_offset;
out vec2 v_uv;
out vec4 v_diffuse;
void main()
{
    vec4 p = u_transform * in_position;
    p.xy += u_pixel_offset * p.w;
    gl_Position = p;
    v_uv = in_uv;
    v_diffuse = in_diffuse;
}
)";

const char *const kFragmentShader = R"(#version 450 core
in vec2 v_uv;
in vec4 v_diffuse;
uniform sampler2D u_texture;
uniform int u_use_texture;
out vec4 out_color;
void main()
{
    out_color = u_use_texture != 0 ? texture(u_texture, v_uv) : v_diffuse;
}
)";

} // namespace

HRESULT internal_draw_triangles(Device8 &device, const InternalVertex *vertices, UINT vertex_count,
                                const InternalDrawOptions &options)
{
    static const char *const fn = "d3dx_compat::internal_draw_triangles";
    if (!vertices || vertex_count % 3) return report_invalid_call(fn, "vertex count is not a multiple of 3");
    device.bind_render_targets();
    GlRenderer &renderer = device.renderer();
    GlBackend &backend = renderer.backend();
    const GlFunctions &gl = backend.gl();
    // Objects of this draw only: made here, deleted before returning.
    struct Objects {
        GlBackend &backend;
        GLuint program = 0, vao = 0, vbo = 0, sampler = 0;
        ~Objects()
        {
            backend.delete_object(GlObjectKind::program, program);
            backend.delete_object(GlObjectKind::vertex_array, vao);
            backend.delete_object(GlObjectKind::buffer, vbo);
            backend.delete_object(GlObjectKind::sampler, sampler);
        }
    } r{backend};
    std::string log;
    r.program = backend.create_program(kVertexShader, kFragmentShader, &log);
    if (!r.program) return report_invalid_call(fn, ("shader build failed: " + log).c_str(), E_FAIL);
    r.vao = backend.create_vertex_array();
    r.vbo = backend.create_buffer();
    r.sampler = backend.create_sampler();
    gl.SamplerParameteri(r.sampler, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.SamplerParameteri(r.sampler, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.SamplerParameteri(r.sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.SamplerParameteri(r.sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.VertexArrayVertexBuffer(r.vao, 0, r.vbo, 0, sizeof(InternalVertex));
    gl.EnableVertexArrayAttrib(r.vao, 0);
    gl.EnableVertexArrayAttrib(r.vao, 1);
    gl.EnableVertexArrayAttrib(r.vao, 2);
    gl.VertexArrayAttribFormat(r.vao, 0, 4, GL_FLOAT, GL_FALSE, offsetof(InternalVertex, x));
    gl.VertexArrayAttribFormat(r.vao, 1, 2, GL_FLOAT, GL_FALSE, offsetof(InternalVertex, u));
    // D3DCOLOR is 0xAARRGGBB: bytes B, G, R, A -> GL's BGRA vertex size.
    gl.VertexArrayAttribFormat(r.vao, 2, GL_BGRA, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(InternalVertex, diffuse));
    for (GLuint a = 0; a < 3; ++a) gl.VertexArrayAttribBinding(r.vao, a, 0);
    gl.NamedBufferData(r.vbo, static_cast<GLsizeiptr>(sizeof(InternalVertex) * vertex_count), vertices, GL_STREAM_DRAW);

    static const D3DMATRIX identity = {{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}};
    const D3DMATRIX &m = options.transform ? *options.transform : identity;
    gl.ProgramUniformMatrix4fv(r.program, gl.GetUniformLocation(r.program, "u_transform"), 1,
                               gl_transpose_from_d3d_matrix(), &m.m[0][0]);
    float offset[2] = {0.0f, 0.0f};
    if (options.d3d_pixel_centers)
        gl_clip_offset_from_d3d_pixel_centers(device.viewport().Width, device.viewport().Height, offset);
    gl.ProgramUniform2f(r.program, gl.GetUniformLocation(r.program, "u_pixel_offset"), offset[0], offset[1]);
    gl.ProgramUniform1i(r.program, gl.GetUniformLocation(r.program, "u_use_texture"), options.texture ? 1 : 0);
    gl.ProgramUniform1i(r.program, gl.GetUniformLocation(r.program, "u_texture"), 0);
    if (options.texture) {
        gl.BindTextureUnit(0, static_cast<Texture8 *>(options.texture)->gl_name());
        gl.BindSampler(0, r.sampler);
    }
    if (options.cull_counter_clockwise) {
        // Front = clockwise (bridge); cull the back = counter-clockwise faces.
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(GL_BACK);
    }
    if (options.depth_test_less) {
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_LESS);
        gl.DepthMask(GL_TRUE);
    }
    gl.UseProgram(r.program);
    gl.BindVertexArray(r.vao);
    gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertex_count));
    gl.BindVertexArray(0);
    gl.UseProgram(0);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_DEPTH_TEST);
    if (options.texture) {
        gl.BindTextureUnit(0, 0);
        gl.BindSampler(0, 0);
    }
    // GL no longer holds what the renderer's cache says: it sends everything again.
    renderer.invalidate_state_cache();
    return D3D_OK;
}

} // namespace d3dx_compat
