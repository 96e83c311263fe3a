// ffp_uniforms.cpp - filling FfpUniforms from D3D8 values.
#include "ffp_uniforms.h"

#include <cmath>
#include <cstring>
#include <utility>

namespace d3dx_compat {
namespace ffp {

// LightDesc / MaterialDesc are D3DLIGHT8 / D3DMATERIAL8 member for member.
#define D3DX_COMPAT_FFP_SAME(a, b, m) static_assert(offsetof(a, m) == offsetof(b, m), #a "::" #m)
static_assert(sizeof(LightDesc) == sizeof(D3DLIGHT8), "LightDesc layout");
static_assert(sizeof(MaterialDesc) == sizeof(D3DMATERIAL8), "MaterialDesc layout");
static_assert(sizeof(D3DLIGHTTYPE) == sizeof(uint32_t), "D3DLIGHTTYPE is a DWORD");
D3DX_COMPAT_FFP_SAME(LightDesc, D3DLIGHT8, Diffuse);
D3DX_COMPAT_FFP_SAME(LightDesc, D3DLIGHT8, Specular);
D3DX_COMPAT_FFP_SAME(LightDesc, D3DLIGHT8, Ambient);
D3DX_COMPAT_FFP_SAME(LightDesc, D3DLIGHT8, Position);
D3DX_COMPAT_FFP_SAME(LightDesc, D3DLIGHT8, Direction);
D3DX_COMPAT_FFP_SAME(LightDesc, D3DLIGHT8, Range);
D3DX_COMPAT_FFP_SAME(LightDesc, D3DLIGHT8, Falloff);
D3DX_COMPAT_FFP_SAME(LightDesc, D3DLIGHT8, Attenuation0);
D3DX_COMPAT_FFP_SAME(LightDesc, D3DLIGHT8, Attenuation2);
D3DX_COMPAT_FFP_SAME(LightDesc, D3DLIGHT8, Theta);
D3DX_COMPAT_FFP_SAME(LightDesc, D3DLIGHT8, Phi);
D3DX_COMPAT_FFP_SAME(MaterialDesc, D3DMATERIAL8, Diffuse);
D3DX_COMPAT_FFP_SAME(MaterialDesc, D3DMATERIAL8, Ambient);
D3DX_COMPAT_FFP_SAME(MaterialDesc, D3DMATERIAL8, Specular);
D3DX_COMPAT_FFP_SAME(MaterialDesc, D3DMATERIAL8, Emissive);
D3DX_COMPAT_FFP_SAME(MaterialDesc, D3DMATERIAL8, Power);
#undef D3DX_COMPAT_FFP_SAME

namespace {
void identity(float m[16])
{
    std::memset(m, 0, 16 * sizeof(float));
    m[0] = m[5] = m[10] = m[15] = 1.0f;
}
void copy4(float dst[4], const ColorValue &c)
{
    dst[0] = c.r;
    dst[1] = c.g;
    dst[2] = c.b;
    dst[3] = c.a;
}
} // namespace

void init_uniforms(FfpUniforms &u)
{
    std::memset(&u, 0, sizeof u);
    identity(u.world);
    identity(u.view);
    identity(u.projection);
    identity(u.texture_matrix[0]);
    identity(u.texture_matrix[1]);
    update_derived(u);
    color_from_argb(u.texture_factor, 0xFFFFFFFFu);
    u.fog_start = 0.0f;
    u.fog_end = 1.0f;
    u.y_flip = 1.0f;
    u.viewport[2] = u.viewport[3] = 1.0f;
}

void set_matrix(float dst[16], const D3DMATRIX &m) { std::memcpy(dst, &m.m[0][0], 16 * sizeof(float)); }

void update_derived(FfpUniforms &u)
{
    // world_view = world * view in D3D's row-vector convention: wv[r][c] = sum_k w[r][k] v[k][c].
    float wv[4][4];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            float s = 0.0f;
            for (int k = 0; k < 4; ++k) s += u.world[r * 4 + k] * u.view[k * 4 + c];
            wv[r][c] = s;
        }
    std::memcpy(u.world_view, wv, sizeof wv);
    // D3D transforms normals by the inverse transpose of the whole 4x4
    // world-view matrix M (the normal as (n, 0)): n' = n * N with N the upper
    // 3x3 of (M^-1)^T. For an affine M that equals the inverse transpose of M's
    // 3x3; a non-affine M (a projective last column) differs, and D3D8 lights
    // with the 4x4 form. A singular M falls back to the 3x3 cofactors.
    double m4[4][8];
    for (int r = 0; r < 4; ++r)
        for (int col = 0; col < 8; ++col) m4[r][col] = col < 4 ? wv[r][col] : (col - 4 == r ? 1.0 : 0.0);
    bool invertible = true;
    for (int col = 0; col < 4 && invertible; ++col) {
        int p = col;
        for (int r = col + 1; r < 4; ++r)
            if (std::fabs(m4[r][col]) > std::fabs(m4[p][col])) p = r;
        if (m4[p][col] == 0.0) {
            invertible = false;
            break;
        }
        for (int k = 0; k < 8; ++k) std::swap(m4[col][k], m4[p][k]);
        const double d = m4[col][col];
        for (int k = 0; k < 8; ++k) m4[col][k] /= d;
        for (int r = 0; r < 4; ++r)
            if (r != col) {
                const double f = m4[r][col];
                for (int k = 0; k < 8; ++k) m4[r][k] -= f * m4[col][k];
            }
    }
    if (invertible) {
        // N[r][col] = (M^-1)^T[r][col] = M^-1[col][r]; D3D-style rows stored as
        // std140 columns, so GLSL `N * n` equals `n * N`.
        for (int r = 0; r < 3; ++r) {
            for (int col = 0; col < 3; ++col) u.normal_matrix[r * 4 + col] = static_cast<float>(m4[col][4 + r]);
            u.normal_matrix[r * 4 + 3] = 0.0f;
        }
        return;
    }
    // The cofactor matrix C of the 3x3 A satisfies A^-1 = C^T / det, so N = C / det.
    const double a[3][3] = {
        {wv[0][0], wv[0][1], wv[0][2]}, {wv[1][0], wv[1][1], wv[1][2]}, {wv[2][0], wv[2][1], wv[2][2]}};
    double c[3][3];
    for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) {
            const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (col + 1) % 3, c2 = (col + 2) % 3;
            c[r][col] = a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1];
        }
    const double det = a[0][0] * c[0][0] + a[0][1] * c[0][1] + a[0][2] * c[0][2];
    const double inv = det != 0.0 ? 1.0 / det : 1.0;
    for (int r = 0; r < 3; ++r) {
        for (int col = 0; col < 3; ++col) u.normal_matrix[r * 4 + col] = static_cast<float>(c[r][col] * inv);
        u.normal_matrix[r * 4 + 3] = 0.0f;
    }
}

void color_from_argb(float dst[4], uint32_t argb)
{
    dst[0] = static_cast<float>((argb >> 16) & 0xFFu) / 255.0f;
    dst[1] = static_cast<float>((argb >> 8) & 0xFFu) / 255.0f;
    dst[2] = static_cast<float>(argb & 0xFFu) / 255.0f;
    dst[3] = static_cast<float>((argb >> 24) & 0xFFu) / 255.0f;
}

void set_light(FfpLightBlock &d, const LightDesc &l)
{
    std::memset(&d, 0, sizeof d);
    copy4(d.diffuse, l.Diffuse);
    copy4(d.specular, l.Specular);
    copy4(d.ambient, l.Ambient);
    d.position[0] = l.Position.x;
    d.position[1] = l.Position.y;
    d.position[2] = l.Position.z;
    d.position[3] = 1.0f;
    d.direction[0] = l.Direction.x;
    d.direction[1] = l.Direction.y;
    d.direction[2] = l.Direction.z;
    d.range = l.Range;
    d.falloff = l.Falloff;
    d.attenuation0 = l.Attenuation0;
    d.attenuation1 = l.Attenuation1;
    d.attenuation2 = l.Attenuation2;
    d.cos_half_theta = static_cast<float>(std::cos(0.5 * static_cast<double>(l.Theta)));
    d.cos_half_phi = static_cast<float>(std::cos(0.5 * static_cast<double>(l.Phi)));
}

void set_material(FfpMaterialBlock &d, const MaterialDesc &m)
{
    std::memset(&d, 0, sizeof d);
    copy4(d.diffuse, m.Diffuse);
    copy4(d.ambient, m.Ambient);
    copy4(d.specular, m.Specular);
    copy4(d.emissive, m.Emissive);
    d.power = m.Power;
}

void set_viewport(FfpUniforms &u, const D3DVIEWPORT8 &vp, float y_flip, float pixel_center)
{
    u.viewport[0] = static_cast<float>(vp.X);
    u.viewport[1] = static_cast<float>(vp.Y);
    u.viewport[2] = static_cast<float>(vp.Width);
    u.viewport[3] = static_cast<float>(vp.Height);
    u.y_flip = y_flip < 0.0f ? -1.0f : 1.0f;
    // D3D's pixel (i, j) centre is at integer (i, j); GL's at (i + .5, j + .5).
    // Shift +half a pixel in x; in y half a pixel towards D3D's row 0, which is
    // GL's top (y_flip +1, shift down) or GL's row 0 (y_flip -1, shift up).
    u.ndc_offset[0] = vp.Width ? pixel_center / static_cast<float>(vp.Width) : 0.0f;
    u.ndc_offset[1] = vp.Height ? -u.y_flip * pixel_center / static_cast<float>(vp.Height) : 0.0f;
    u.ndc_offset[2] = u.ndc_offset[3] = 0.0f;
}

} // namespace ffp
} // namespace d3dx_compat

namespace d3dx_compat {
namespace ffp {

void set_light(FfpLightBlock &dst, const D3DLIGHT8 &light)
{
    LightDesc l;
    std::memcpy(&l, &light, sizeof l);
    set_light(dst, l);
}

void set_material(FfpMaterialBlock &dst, const D3DMATERIAL8 &m)
{
    MaterialDesc d;
    std::memcpy(&d, &m, sizeof d);
    set_material(dst, d);
}

} // namespace ffp
} // namespace d3dx_compat
