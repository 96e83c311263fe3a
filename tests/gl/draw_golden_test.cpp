// Golden images of small composite scenes, drawn through the public
// D3D8 API as a DX8 program would. tests/gl/golden/<scene>.ppm (binary PPM,
// 128x128) with renderer.txt ("GL_RENDERER | GL_VERSION" of the machine that
// wrote them) beside them: an exact match is required on that renderer, a
// tolerance (mean |diff| <= 2, >= 98% of the pixels within 16) elsewhere.
//
// Regenerate: D3DX_COMPAT_UPDATE_GOLDEN=1 ./d3dx_compat_draw_tests --gtest_filter='Golden*'
// (or pass --update-golden). Files are written atomically (temp file + rename).
// Catches: any visible regression of the combined pipeline (lighting, texture,
// culling under reflection, stencil, clip planes, blending, alpha test, mips)
// that the unit-style tests miss.
#include "draw_fixture.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace d3dx_compat_test;

namespace {

struct LitTexVertex {  // D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1
    float x, y, z, nx, ny, nz, u, v;
};
constexpr DWORD kFvfLitTex = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1;

bool update_requested()
{
    const char *env = std::getenv("D3DX_COMPAT_UPDATE_GOLDEN");
    if (env && std::string(env) == "1") return true;
    for (const std::string &a : ::testing::internal::GetArgvs())  // gtest keeps unknown flags
        if (a == "--update-golden") return true;
    return false;
}

std::string golden_dir() { return D3DX_COMPAT_DRAW_GOLDEN_DIR; }

bool write_atomically(const std::string &path, const std::string &bytes)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) return false;
        f.write(bytes.data(), std::streamsize(bytes.size()));
        if (!f) return false;
    }
    return std::rename(tmp.c_str(), path.c_str()) == 0;
}

std::string to_ppm(const Image &img)
{
    std::string out = "P6\n" + std::to_string(img.width) + " " + std::to_string(img.height) + "\n255\n";
    for (DWORD p : img.pixels) {
        out.push_back(char((p >> 16) & 0xff));
        out.push_back(char((p >> 8) & 0xff));
        out.push_back(char(p & 0xff));
    }
    return out;
}

bool read_ppm(const std::string &path, Image *img)
{
    std::ifstream f(path, std::ios::binary);
    std::string magic;
    int maxval = 0;
    if (!(f >> magic >> img->width >> img->height >> maxval) || magic != "P6" || maxval != 255) return false;
    f.get();
    img->pixels.resize(size_t(img->width) * img->height);
    for (DWORD &p : img->pixels) {
        unsigned char c[3];
        if (!f.read(reinterpret_cast<char *>(c), 3)) return false;
        p = 0xff000000u | (DWORD(c[0]) << 16) | (DWORD(c[1]) << 8) | c[2];
    }
    return true;
}

std::string read_line(const std::string &path)
{
    std::ifstream f(path);
    std::string line;
    std::getline(f, line);
    return line;
}

class GoldenTest : public DrawTest {
protected:
    void SetUp() override { SetUpSize(128, 128); }

    std::string renderer()
    {
        return std::string(D3DXCompatGetRendererString(device_)) + " | " + D3DXCompatGetVersionString(device_);
    }

    void check_golden(const char *scene)
    {
        const Image now = grab();
        ASSERT_EQ(now.width, width_);
        const std::string path = golden_dir() + "/" + scene + ".ppm";
        if (update_requested()) {
            std::error_code ec;
            std::filesystem::create_directories(golden_dir(), ec);
            ASSERT_TRUE(write_atomically(path, to_ppm(now))) << path;
            ASSERT_TRUE(write_atomically(golden_dir() + "/renderer.txt", renderer() + "\n"));
            std::printf("[golden] wrote %s\n", path.c_str());
            return;
        }
        Image golden;
        ASSERT_TRUE(read_ppm(path, &golden)) << "cannot read " << path << " (D3DX_COMPAT_UPDATE_GOLDEN=1 writes it)";
        ASSERT_EQ(golden.width, now.width);
        ASSERT_EQ(golden.height, now.height);
        const std::string stored = read_line(golden_dir() + "/renderer.txt");
        double sum = 0;
        int max_diff = 0;
        size_t within16 = 0;
        for (size_t i = 0; i < now.pixels.size(); ++i) {
            int m = 0;
            for (int s = 0; s < 24; s += 8) {
                const int d = std::abs(int((now.pixels[i] >> s) & 0xff) - int((golden.pixels[i] >> s) & 0xff));
                sum += d;
                m = std::max(m, d);
            }
            max_diff = std::max(max_diff, m);
            within16 += m <= 16;
        }
        const double mae = sum / (3.0 * now.pixels.size());
        const double frac16 = double(within16) / now.pixels.size();
        const bool exact = stored == renderer();
        std::printf("[golden] %s: %s, MAE %.4f, max %d, within 16: %.4f\n", scene,
                    exact ? "reference renderer: exact" : "other renderer: tolerance", mae, max_diff, frac16);
        if (exact) {
            EXPECT_EQ(max_diff, 0) << scene << " differs on the reference renderer " << stored;
        } else {
            EXPECT_LE(mae, 2.0) << scene << " on " << renderer() << " (golden from " << stored << ")";
            EXPECT_GE(frac16, 0.98) << scene;
        }
        if (HasFailure()) {
            const std::string out = ::testing::TempDir() + scene + ".actual.ppm";
            if (write_atomically(out, to_ppm(now))) std::printf("[golden] actual image: %s\n", out.c_str());
        }
    }

    // A cube of half-size h: 24 vertices (outward normals, uv 0..1 per face), 36
    // 16-bit indices, every face clockwise seen from outside.
    void make_cube(float h, IDirect3DVertexBuffer8 **vb, IDirect3DIndexBuffer8 **ib)
    {
        const float n[6][3] = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
        const float up[6][3] = {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
        std::vector<LitTexVertex> v;
        std::vector<WORD> idx;
        for (int f = 0; f < 6; ++f) {
            const float d[3] = {-n[f][0], -n[f][1], -n[f][2]};  // viewing direction onto the face
            const float *u = up[f];
            const float r[3] = {u[1] * d[2] - u[2] * d[1], u[2] * d[0] - u[0] * d[2], u[0] * d[1] - u[1] * d[0]};
            const float su[4] = {-1, 1, -1, 1}, sv[4] = {1, 1, -1, -1};
            for (int k = 0; k < 4; ++k) {
                LitTexVertex p;
                p.x = h * (n[f][0] + su[k] * r[0] + sv[k] * u[0]);
                p.y = h * (n[f][1] + su[k] * r[1] + sv[k] * u[1]);
                p.z = h * (n[f][2] + su[k] * r[2] + sv[k] * u[2]);
                p.nx = n[f][0];
                p.ny = n[f][1];
                p.nz = n[f][2];
                p.u = (su[k] + 1) / 2;
                p.v = (1 - sv[k]) / 2;
                v.push_back(p);
            }
            for (WORD i : {0, 1, 2, 2, 1, 3}) idx.push_back(WORD(4 * f + i));
        }
        ASSERT_EQ(device_->CreateVertexBuffer(UINT(v.size() * sizeof v[0]), D3DUSAGE_WRITEONLY, kFvfLitTex,
                                              D3DPOOL_MANAGED, vb),
                  D3D_OK);
        ASSERT_EQ(device_->CreateIndexBuffer(UINT(idx.size() * 2), D3DUSAGE_WRITEONLY, D3DFMT_INDEX16, D3DPOOL_MANAGED,
                                             ib),
                  D3D_OK);
        BYTE *p = nullptr;
        ASSERT_EQ((*vb)->Lock(0, 0, &p, 0), D3D_OK);
        std::memcpy(p, v.data(), v.size() * sizeof v[0]);
        (*vb)->Unlock();
        ASSERT_EQ((*ib)->Lock(0, 0, &p, 0), D3D_OK);
        std::memcpy(p, idx.data(), idx.size() * 2);
        (*ib)->Unlock();
    }
};

}  // namespace

// A lit, textured cube standing on a floor mirror: the reflected copy is drawn
// through a stencil mask of the floor with a det -1 world, CULLMODE swapped, and
// a world-space clip plane at the floor; the floor is blended over it.
TEST_F(GoldenTest, MirrorCube)
{
    IDirect3DVertexBuffer8 *vb = nullptr;
    IDirect3DIndexBuffer8 *ib = nullptr;
    make_cube(0.5f, &vb, &ib);
    ASSERT_TRUE(vb && ib);
    std::vector<DWORD> checker(64);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) checker[y * 8 + x] = ((x + y) & 1) ? rgb(0xff, 0x90, 0x20) : rgb(0x30, 0x60, 0xe0);
    IDirect3DTexture8 *tex = make_texture(8, 8, checker);
    ASSERT_NE(tex, nullptr);

    D3DXMATRIX view, proj, rot, trans, world, reflect, reflected_world;
    const D3DXVECTOR3 eye(0, 1.6f, -3.2f), at(0, 0.2f, 0), up(0, 1, 0);
    D3DXMatrixLookAtLH(&view, &eye, &at, &up);
    D3DXMatrixPerspectiveFovLH(&proj, D3DX_PI / 4, 1, 0.5f, 20);
    D3DXMatrixRotationY(&rot, 0.5f);
    D3DXMatrixTranslation(&trans, 0, 0.4f, 0);  // the bottom face at y = -0.1: cut by the floor
    world = rot * trans;
    const D3DXPLANE floor_plane(0, 1, 0, 0);
    D3DXMatrixReflect(&reflect, &floor_plane);
    reflected_world = world * reflect;
    transform(D3DTS_VIEW, view);
    transform(D3DTS_PROJECTION, proj);

    clear(rgb(0x20, 0x30, 0x40), 1.0f, 0);
    rs(D3DRS_LIGHTING, TRUE);
    rs(D3DRS_AMBIENT, 0x00303030);
    D3DLIGHT8 l = {};
    l.Type = D3DLIGHT_DIRECTIONAL;
    l.Diffuse = {1, 1, 1, 1};
    l.Direction = {-0.5f, -1, 0.7f};
    ASSERT_EQ(device_->SetLight(0, &l), D3D_OK);
    ASSERT_EQ(device_->LightEnable(0, TRUE), D3D_OK);
    D3DMATERIAL8 m = {};
    m.Diffuse = {1, 1, 1, 1};
    m.Ambient = {1, 1, 1, 1};
    ASSERT_EQ(device_->SetMaterial(&m), D3D_OK);
    ASSERT_EQ(device_->SetTexture(0, tex), D3D_OK);
    tss(0, D3DTSS_MINFILTER, D3DTEXF_LINEAR);
    tss(0, D3DTSS_MAGFILTER, D3DTEXF_LINEAR);
    ASSERT_EQ(device_->SetVertexShader(kFvfLitTex), D3D_OK);
    ASSERT_EQ(device_->SetStreamSource(0, vb, sizeof(LitTexVertex)), D3D_OK);
    ASSERT_EQ(device_->SetIndices(ib, 0), D3D_OK);

    // 1. The cube (the part below the floor is clipped away: plane keeps y >= 0).
    const float above[4] = {0, 1, 0, 0}, below[4] = {0, -1, 0, 0};
    ASSERT_EQ(device_->SetClipPlane(0, above), D3D_OK);
    rs(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0);
    transform(D3DTS_WORLD, world);
    ASSERT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 24, 0, 12), D3D_OK);

    // 2. Stencil mask of the floor quad (x, z in [-1.2, 1.2]), no colour, no depth.
    const ColorVertex floor_quad[4] = {{-1.2f, 0, 1.2f, argb(0x90, 0x50, 0x50, 0x70)},
                                       {1.2f, 0, 1.2f, argb(0x90, 0x50, 0x50, 0x70)},
                                       {-1.2f, 0, -1.2f, argb(0x90, 0x50, 0x50, 0x70)},
                                       {1.2f, 0, -1.2f, argb(0x90, 0x50, 0x50, 0x70)}};
    D3DXMATRIX identity;
    D3DXMatrixIdentity(&identity);
    auto draw_floor = [&] {
        transform(D3DTS_WORLD, identity);
        EXPECT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
        rs(D3DRS_LIGHTING, FALSE);
        EXPECT_EQ(device_->SetVertexShader(kFvfColor), D3D_OK);
        EXPECT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, floor_quad, sizeof floor_quad[0]), D3D_OK);
    };
    rs(D3DRS_CLIPPLANEENABLE, 0);
    rs(D3DRS_STENCILENABLE, TRUE);
    rs(D3DRS_STENCILFUNC, D3DCMP_ALWAYS);
    rs(D3DRS_STENCILREF, 1);
    rs(D3DRS_STENCILPASS, D3DSTENCILOP_REPLACE);
    rs(D3DRS_COLORWRITEENABLE, 0);
    rs(D3DRS_ZWRITEENABLE, FALSE);
    draw_floor();

    // 3. The reflected cube through the mask: det -1 world, cull mode swapped,
    //    clip plane keeps y <= 0 (nothing of the reflection above the floor).
    rs(D3DRS_COLORWRITEENABLE, 0xf);
    rs(D3DRS_ZWRITEENABLE, TRUE);
    rs(D3DRS_STENCILFUNC, D3DCMP_EQUAL);
    rs(D3DRS_STENCILPASS, D3DSTENCILOP_KEEP);
    rs(D3DRS_CULLMODE, D3DCULL_CW);
    ASSERT_EQ(device_->SetClipPlane(0, below), D3D_OK);
    rs(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE0);
    rs(D3DRS_LIGHTING, TRUE);
    ASSERT_EQ(device_->SetTexture(0, tex), D3D_OK);
    ASSERT_EQ(device_->SetVertexShader(kFvfLitTex), D3D_OK);
    // D3D8: DrawPrimitiveUP (the floor mask) left stream 0 unset.
    ASSERT_EQ(device_->SetStreamSource(0, vb, sizeof(LitTexVertex)), D3D_OK);
    ASSERT_EQ(device_->SetIndices(ib, 0), D3D_OK);
    transform(D3DTS_WORLD, reflected_world);
    ASSERT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 24, 0, 12), D3D_OK);

    // 4. The floor blended over the reflection.
    rs(D3DRS_CULLMODE, D3DCULL_CCW);
    rs(D3DRS_CLIPPLANEENABLE, 0);
    rs(D3DRS_STENCILENABLE, FALSE);
    rs(D3DRS_ALPHABLENDENABLE, TRUE);
    rs(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
    rs(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
    rs(D3DRS_ZWRITEENABLE, FALSE);
    tss(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
    tss(0, D3DTSS_ALPHAARG1, D3DTA_DIFFUSE);
    draw_floor();

    check_golden("mirror_cube");
    EXPECT_EQ(device_->SetStreamSource(0, nullptr, 0), D3D_OK);
    EXPECT_EQ(device_->SetIndices(nullptr, 0), D3D_OK);
    EXPECT_EQ(ib->Release(), 0u);
    EXPECT_EQ(vb->Release(), 0u);
    EXPECT_EQ(tex->Release(), 0u);
}

// Pre-transformed 2D work: a minified mip-mapped texture (MIPFILTER LINEAR),
// two stages (texture x diffuse, + TFACTOR), a Gouraud fan, alpha-tested
// cut-outs, lines and points.
TEST_F(GoldenTest, StagesAndPrimitives)
{
    const UINT size = 64;
    IDirect3DTexture8 *mip = nullptr;
    ASSERT_EQ(device_->CreateTexture(size, size, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &mip), D3D_OK);
    for (UINT level = 0; level < mip->GetLevelCount(); ++level) {
        D3DSURFACE_DESC d;
        mip->GetLevelDesc(level, &d);
        D3DLOCKED_RECT lr;
        ASSERT_EQ(mip->LockRect(level, &lr, nullptr, 0), D3D_OK);
        for (UINT y = 0; y < d.Height; ++y) {
            DWORD *row = reinterpret_cast<DWORD *>(static_cast<BYTE *>(lr.pBits) + y * lr.Pitch);
            for (UINT x = 0; x < d.Width; ++x) {
                const bool on = ((x / 4) + (y / 4)) & 1;
                const int a = int(255 * x / (d.Width > 1 ? d.Width - 1 : 1));
                row[x] = argb(a, on ? 0xff : 0x40 * int(level % 4), (level * 50) & 0xff, on ? 0x20 : 0xc0);
            }
        }
        mip->UnlockRect(level);
    }
    clear(rgb(0x10, 0x10, 0x10));
    // Minified, trilinear, modulated with a diffuse gradient, plus TFACTOR on stage 1.
    ASSERT_EQ(device_->SetTexture(0, mip), D3D_OK);
    tss(0, D3DTSS_MINFILTER, D3DTEXF_LINEAR);
    tss(0, D3DTSS_MAGFILTER, D3DTEXF_LINEAR);
    tss(0, D3DTSS_MIPFILTER, D3DTEXF_LINEAR);
    tss(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    tss(1, D3DTSS_COLOROP, D3DTOP_ADD);
    tss(1, D3DTSS_COLORARG1, D3DTA_CURRENT);
    tss(1, D3DTSS_COLORARG2, D3DTA_TFACTOR);
    tss(1, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
    tss(1, D3DTSS_ALPHAARG1, D3DTA_CURRENT);
    rs(D3DRS_TEXTUREFACTOR, 0x00201000);
    const RhwColorTexVertex quad[4] = {{4, 4, 0.5f, 1, kWhite, 0, 0},
                                       {60, 4, 0.5f, 1, kYellow, 3, 0},
                                       {4, 60, 0.5f, 1, kCyan, 0, 3},
                                       {60, 60, 0.5f, 1, kMagenta, 3, 3}};
    ASSERT_EQ(device_->SetVertexShader(kFvfRhwColorTex), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof quad[0]), D3D_OK);
    // Alpha-tested magnified copy (texture alpha runs 0..255 left to right).
    tss(1, D3DTSS_COLOROP, D3DTOP_DISABLE);
    tss(1, D3DTSS_ALPHAOP, D3DTOP_DISABLE);
    tss(0, D3DTSS_MIPFILTER, D3DTEXF_NONE);
    rs(D3DRS_ALPHATESTENABLE, TRUE);
    rs(D3DRS_ALPHAREF, 0x40);
    rs(D3DRS_ALPHAFUNC, D3DCMP_GREATER);
    rhw_tex_quad(68, 4, 124, 60, 0.1f, 0.1f, 0.4f, 0.4f);
    rs(D3DRS_ALPHATESTENABLE, FALSE);
    ASSERT_EQ(device_->SetTexture(0, nullptr), D3D_OK);
    // A Gouraud fan.
    std::vector<RhwColorVertex> fan = {{32, 96, 0.5f, 1, kWhite}};
    const DWORD ring[4] = {kRed, kGreen, kBlue, kYellow};
    for (int i = 0; i <= 8; ++i) {
        const float a = float(i) * D3DX_PI / 4;
        fan.push_back({32 + 26 * std::cos(a), 96 + 26 * std::sin(a), 0.5f, 1, ring[i % 4]});
    }
    ASSERT_EQ(device_->SetVertexShader(kFvfRhwColor), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLEFAN, 8, fan.data(), sizeof fan[0]), D3D_OK);
    // Lines and points.
    std::vector<RhwColorVertex> lines;
    for (int i = 0; i < 6; ++i) {
        lines.push_back({68, 70 + 9.0f * i, 0.5f, 1, ring[i % 4]});
        lines.push_back({124, 66 + 10.0f * i, 0.5f, 1, ring[(i + 1) % 4]});
    }
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_LINELIST, 6, lines.data(), sizeof lines[0]), D3D_OK);
    std::vector<RhwColorVertex> points;
    for (int i = 0; i < 16; ++i) points.push_back({70 + 3.0f * i, 124, 0.5f, 1, ring[i % 4]});
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_POINTLIST, 16, points.data(), sizeof points[0]), D3D_OK);
    check_golden("stages_primitives");
    EXPECT_EQ(mip->Release(), 0u);
}
