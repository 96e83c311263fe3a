// Vertex formats, primitive types and vertex/index buffers, through
// the public D3D8 API. Each test names in a comment the implementation mistake
// it catches.
#include "draw_fixture.h"

#include <cstring>
#include <functional>

using namespace d3dx_compat_test;

namespace {

// Writes D3D8 FVF vertices field by field, in the FVF's memory order.
struct VertexBytes {
    std::vector<BYTE> bytes;
    void f(float x) { put(&x, 4); }
    void c(DWORD x) { put(&x, 4); }
    void put(const void *p, size_t n)
    {
        const BYTE *b = static_cast<const BYTE *>(p);
        bytes.insert(bytes.end(), b, b + n);
    }
};

struct FvfCase {
    const char *name;
    DWORD fvf;
    DWORD diffuse, specular;  // vertex colours where the FVF has them
    float uv[2][2];           // constant per set
    DWORD expected;
    std::function<void(DrawTest &, std::vector<IDirect3DTexture8 *> &)> setup;
};

// A full-screen quad of `fvf` vertices: XYZ in clip space (identity transforms), XYZRHW in pixels.
std::vector<BYTE> fullscreen_quad(const FvfCase &c, UINT w, UINT h)
{
    VertexBytes vb;
    const float xyz[4][2] = {{-1, 1}, {1, 1}, {-1, -1}, {1, -1}};
    const float rhw[4][2] = {{0, 0}, {float(w), 0}, {0, float(h)}, {float(w), float(h)}};
    for (int i = 0; i < 4; ++i) {
        if ((c.fvf & D3DFVF_POSITION_MASK) == D3DFVF_XYZRHW) {
            vb.f(rhw[i][0]);
            vb.f(rhw[i][1]);
            vb.f(0.5f);
            vb.f(1.0f);
        } else {
            vb.f(xyz[i][0]);
            vb.f(xyz[i][1]);
            vb.f(0.5f);
        }
        if (c.fvf & D3DFVF_NORMAL) {
            vb.f(0);
            vb.f(0);
            vb.f(-1);  // towards the camera
        }
        if (c.fvf & D3DFVF_DIFFUSE) vb.c(c.diffuse);
        if (c.fvf & D3DFVF_SPECULAR) vb.c(c.specular);
        const UINT sets = (c.fvf & D3DFVF_TEXCOUNT_MASK) >> D3DFVF_TEXCOUNT_SHIFT;
        for (UINT s = 0; s < sets; ++s) {
            vb.f(c.uv[s][0]);
            vb.f(c.uv[s][1]);
        }
    }
    return vb.bytes;
}

// 2x2 textures: texel (x, y) at uv ((x + 0.5) / 2, (y + 0.5) / 2).
const std::vector<DWORD> kTexA = {rgb(0x80, 0, 0), rgb(0, 0xff, 0), rgb(0, 0, 0xff), rgb(0x20, 0x20, 0x20)};
const std::vector<DWORD> kTexB = {rgb(0, 0, 0x40), rgb(0x40, 0, 0x40), rgb(0x40, 0x40, 0), rgb(0, 0x80, 0)};

class FvfLayoutTest : public DrawTest, public ::testing::WithParamInterface<FvfCase> {
public:
    IDirect3DDevice8 *device() { return device_; }
    IDirect3DTexture8 *texture(const std::vector<DWORD> &t) { return make_texture(2, 2, t); }
    void set_rs(D3DRENDERSTATETYPE s, DWORD v) { rs(s, v); }
    void set_tss(DWORD st, D3DTEXTURESTAGESTATETYPE s, DWORD v) { tss(st, s, v); }
};

void lit_head_on(DrawTest &t, std::vector<IDirect3DTexture8 *> &)
{
    auto &f = static_cast<FvfLayoutTest &>(t);
    f.set_rs(D3DRS_LIGHTING, TRUE);
    D3DLIGHT8 l = {};
    l.Type = D3DLIGHT_DIRECTIONAL;
    l.Diffuse = {1, 1, 1, 1};
    l.Direction = {0, 0, 1};  // L = (0, 0, -1) = N: N.L = 1
    EXPECT_EQ(f.device()->SetLight(0, &l), D3D_OK);
    EXPECT_EQ(f.device()->LightEnable(0, TRUE), D3D_OK);
    D3DMATERIAL8 m = {};
    m.Diffuse = {0.25f, 0.5f, 0.75f, 1};
    EXPECT_EQ(f.device()->SetMaterial(&m), D3D_OK);
}

void specular_on(DrawTest &t, std::vector<IDirect3DTexture8 *> &)
{
    static_cast<FvfLayoutTest &>(t).set_rs(D3DRS_SPECULARENABLE, TRUE);
}

void one_texture(DrawTest &t, std::vector<IDirect3DTexture8 *> &textures)
{
    auto &f = static_cast<FvfLayoutTest &>(t);
    textures.push_back(f.texture(kTexA));
    EXPECT_EQ(f.device()->SetTexture(0, textures.back()), D3D_OK);
    f.set_tss(0, D3DTSS_MINFILTER, D3DTEXF_POINT);
    f.set_tss(0, D3DTSS_MAGFILTER, D3DTEXF_POINT);
}

// Stage 0: texel of A at set 0; stage 1: + texel of B at set 1.
void two_sets(DrawTest &t, std::vector<IDirect3DTexture8 *> &textures)
{
    auto &f = static_cast<FvfLayoutTest &>(t);
    textures.push_back(f.texture(kTexA));
    textures.push_back(f.texture(kTexB));
    for (DWORD s = 0; s < 2; ++s) {
        EXPECT_EQ(f.device()->SetTexture(s, textures[s]), D3D_OK);
        f.set_tss(s, D3DTSS_MINFILTER, D3DTEXF_POINT);
        f.set_tss(s, D3DTSS_MAGFILTER, D3DTEXF_POINT);
    }
    f.set_tss(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    f.set_tss(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    f.set_tss(1, D3DTSS_COLOROP, D3DTOP_ADD);
    f.set_tss(1, D3DTSS_COLORARG1, D3DTA_CURRENT);
    f.set_tss(1, D3DTSS_COLORARG2, D3DTA_TEXTURE);
    f.set_tss(1, D3DTSS_TEXCOORDINDEX, 1);
}

const FvfCase kFvfCases[] = {
    // Catches: a missing DIFFUSE not defaulting to opaque white (D3D8's default).
    {"Xyz", D3DFVF_XYZ, 0, 0, {}, kWhite, nullptr},
    {"XyzRhw", D3DFVF_XYZRHW, 0, 0, {}, kWhite, nullptr},
    // Catches: DIFFUSE read at the wrong offset or as RGBA instead of BGRA bytes.
    {"XyzDiffuse", D3DFVF_XYZ | D3DFVF_DIFFUSE, rgb(0xc0, 0x20, 0x40), 0, {}, rgb(0xc0, 0x20, 0x40), nullptr},
    {"XyzRhwDiffuse", D3DFVF_XYZRHW | D3DFVF_DIFFUSE, rgb(0x30, 0x90, 0xe0), 0, {}, rgb(0x30, 0x90, 0xe0), nullptr},
    // Catches: the normal not read (or not at offset 12): material diffuse x N.L with N.L = 1.
    {"XyzNormalLit", D3DFVF_XYZ | D3DFVF_NORMAL, 0, 0, {}, rgb(64, 128, 191), lit_head_on},
    // Catches: DIFFUSE after a NORMAL at the wrong offset (normal not skipped).
    {"XyzNormalDiffuse", D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE, rgb(0x10, 0xa0, 0x50), 0, {},
     rgb(0x10, 0xa0, 0x50), nullptr},
    // Catches: SPECULAR not added (SPECULARENABLE) or read in DIFFUSE's place.
    {"XyzDiffuseSpecular", D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_SPECULAR, rgb(0x60, 0x20, 0), rgb(0, 0x20, 0x80),
     {}, rgb(0x60, 0x40, 0x80), specular_on},
    {"XyzRhwDiffuseSpecular", D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR, rgb(0x60, 0x20, 0),
     rgb(0, 0x20, 0x80), {}, rgb(0x60, 0x40, 0x80), specular_on},
    // Catches: texture coordinates at the wrong offset; uv (0.75, 0.25) is texel (1, 0).
    {"XyzTex1", D3DFVF_XYZ | D3DFVF_TEX1, 0, 0, {{0.75f, 0.25f}}, rgb(0, 0xff, 0), one_texture},
    // Catches: the default MODULATE(TEXTURE, DIFFUSE) not modulating.
    {"XyzDiffuseTex1", D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX1, rgb(0x80, 0x80, 0x80), 0, {{0.75f, 0.25f}},
     rgb(0, 0x80, 0), one_texture},
    // Catches: the two coordinate sets swapped or TEXCOORDINDEX ignored: A(0,0) + B(1,1).
    {"XyzNormalDiffuseSpecularTex2", D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_SPECULAR | D3DFVF_TEX2,
     kWhite, 0, {{0.25f, 0.25f}, {0.75f, 0.75f}}, rgb(0x80, 0x80, 0), two_sets},
    {"XyzRhwDiffuseSpecularTex2", D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR | D3DFVF_TEX2, kWhite, 0,
     {{0.25f, 0.25f}, {0.75f, 0.75f}}, rgb(0x80, 0x80, 0), two_sets},
};

void PrintTo(const FvfCase &c, std::ostream *os) { *os << c.name; }

}  // namespace

TEST_P(FvfLayoutTest, FullScreenQuadHasTheExpectedColour)
{
    const FvfCase &c = GetParam();
    std::vector<IDirect3DTexture8 *> textures;
    if (c.setup) c.setup(*this, textures);
    const std::vector<BYTE> v = fullscreen_quad(c, width_, height_);
    ASSERT_EQ(device_->SetVertexShader(c.fvf), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v.data(), UINT(v.size() / 4)), D3D_OK);
    EXPECT_PIXEL(32, 32, c.expected, 2);
    EXPECT_PIXEL(0, 0, c.expected, 2) << " (the quad covers the corners)";
    EXPECT_PIXEL(63, 63, c.expected, 2);
    for (DWORD s = 0; s < 2; ++s) device_->SetTexture(s, nullptr);
    for (IDirect3DTexture8 *t : textures) EXPECT_EQ(t->Release(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Draw, FvfLayoutTest, ::testing::ValuesIn(kFvfCases),
                         [](const ::testing::TestParamInfo<FvfCase> &i) { return std::string(i.param.name); });

// ---------------------------------------------------------------------------
// Primitive types: one probe per primitive (XYZRHW, pixel coordinates).

class PrimitiveTest : public DrawTest {
protected:
    void draw(D3DPRIMITIVETYPE type, UINT count, const std::vector<RhwColorVertex> &v)
    {
        ASSERT_EQ(device_->SetVertexShader(kFvfRhwColor), D3D_OK);
        ASSERT_EQ(device_->DrawPrimitiveUP(type, count, v.data(), sizeof(RhwColorVertex)), D3D_OK);
    }
    static RhwColorVertex v(float x, float y, DWORD c) { return {x, y, 0.5f, 1, c}; }
};

// Catches: points not drawn, off by one pixel (pixel centres), or a wrong count.
TEST_F(PrimitiveTest, PointList)
{
    draw(D3DPT_POINTLIST, 3, {v(8, 8, kRed), v(24, 8, kGreen), v(40, 8, kBlue), v(56, 8, kWhite)});
    EXPECT_PIXEL(8, 8, kRed, 0);
    EXPECT_PIXEL(24, 8, kGreen, 0);
    EXPECT_PIXEL(40, 8, kBlue, 0);
    EXPECT_PIXEL(56, 8, kBlack, 0) << " (PrimitiveCount 3 draws three points)";
    EXPECT_PIXEL(9, 8, kBlack, 0);
    EXPECT_PIXEL(8, 9, kBlack, 0);
}

// Catches: lines drawn as a strip, or a line a row off.
TEST_F(PrimitiveTest, LineList)
{
    draw(D3DPT_LINELIST, 2, {v(4, 20, kRed), v(60, 20, kRed), v(4, 40, kGreen), v(60, 40, kGreen)});
    EXPECT_PIXEL(32, 20, kRed, 0);
    EXPECT_PIXEL(32, 40, kGreen, 0);
    EXPECT_PIXEL(32, 30, kBlack, 0) << " (a list does not join line 0 to line 1)";
    EXPECT_PIXEL(60, 30, kBlack, 0);
}

// Catches: a strip drawn as a list (the second segment missing).
TEST_F(PrimitiveTest, LineStrip)
{
    draw(D3DPT_LINESTRIP, 2, {v(4, 10, kYellow), v(60, 10, kYellow), v(60, 54, kYellow)});
    EXPECT_PIXEL(32, 10, kYellow, 0);
    EXPECT_PIXEL(60, 32, kYellow, 0);
    EXPECT_PIXEL(32, 32, kBlack, 0);
}

// Catches: PrimitiveCount read as a vertex count, or the list read as a strip.
TEST_F(PrimitiveTest, TriangleList)
{
    draw(D3DPT_TRIANGLELIST, 2,
         {v(4, 4, kRed), v(28, 4, kRed), v(4, 28, kRed), v(36, 36, kGreen), v(60, 36, kGreen), v(36, 60, kGreen)});
    EXPECT_PIXEL(12, 12, kRed, 0);
    EXPECT_PIXEL(44, 44, kGreen, 0);
    EXPECT_PIXEL(50, 12, kBlack, 0) << " (read as a strip, triangle 1 would cover it)";
}

// Catches: strip winding of odd triangles (the second culled by the default
// D3DCULL_CCW) and the flat-shading colour not being the triangle's first vertex.
TEST_F(PrimitiveTest, TriangleStripFlatShadedTakesEachTrianglesFirstVertex)
{
    rs(D3DRS_SHADEMODE, D3DSHADE_FLAT);
    draw(D3DPT_TRIANGLESTRIP, 2, {v(4, 4, kRed), v(60, 4, kGreen), v(4, 60, kBlue), v(60, 60, kWhite)});
    EXPECT_PIXEL(16, 16, kRed, 0) << " (triangle 0 = v0 v1 v2)";
    EXPECT_PIXEL(48, 48, kGreen, 0) << " (triangle 1 = v1 v2 v3, first vertex v1)";
}

// Catches: a missing triangle of a fan or a wrong count (the fourth is not drawn).
TEST_F(PrimitiveTest, TriangleFan)
{
    draw(D3DPT_TRIANGLEFAN, 3,
         {v(32, 32, kWhite), v(4, 4, kWhite), v(60, 4, kWhite), v(60, 60, kWhite), v(4, 60, kWhite), v(4, 4, kWhite)});
    EXPECT_PIXEL(32, 12, kWhite, 0) << " (top)";
    EXPECT_PIXEL(52, 32, kWhite, 0) << " (right)";
    EXPECT_PIXEL(32, 52, kWhite, 0) << " (bottom)";
    EXPECT_PIXEL(12, 32, kBlack, 0) << " (left: PrimitiveCount 3)";
}

// Catches: Gouraud shading not interpolating (or interpolating in the wrong direction).
TEST_F(PrimitiveTest, GouraudInterpolatesBetweenVertices)
{
    draw(D3DPT_TRIANGLESTRIP, 2, {v(0, 0, kRed), v(64, 0, kGreen), v(0, 64, kRed), v(64, 64, kGreen)});
    EXPECT_PIXEL(32, 32, rgb(127, 128, 0), 3);
    EXPECT_PIXEL(8, 32, rgb(223, 32, 0), 3);
}

// ---------------------------------------------------------------------------
// Indexed and non-indexed, UP and buffered.

namespace {
// Three quads side by side: x [0, 20), [22, 42), [44, 64), y [8, 56); red, green, blue.
std::vector<RhwColorVertex> three_quads()
{
    std::vector<RhwColorVertex> v;
    const float x0[3] = {0, 22, 44};
    const DWORD c[3] = {kRed, kGreen, kBlue};
    for (int q = 0; q < 3; ++q) {
        v.push_back({x0[q], 8, 0.5f, 1, c[q]});
        v.push_back({x0[q] + 20, 8, 0.5f, 1, c[q]});
        v.push_back({x0[q], 56, 0.5f, 1, c[q]});
        v.push_back({x0[q] + 20, 56, 0.5f, 1, c[q]});
    }
    return v;
}
const WORD kQuadIndices[6] = {0, 1, 2, 2, 1, 3};  // both triangles clockwise
}  // namespace

class BufferTest : public DrawTest {
protected:
    void expect_quads(DWORD left, DWORD middle, DWORD right)
    {
        EXPECT_PIXEL(10, 32, left, 0);
        EXPECT_PIXEL(32, 32, middle, 0);
        EXPECT_PIXEL(54, 32, right, 0);
    }
    IDirect3DVertexBuffer8 *make_vb(const std::vector<RhwColorVertex> &v, DWORD usage = D3DUSAGE_WRITEONLY,
                                    D3DPOOL pool = D3DPOOL_MANAGED)
    {
        IDirect3DVertexBuffer8 *vb = nullptr;
        const UINT size = UINT(v.size() * sizeof v[0]);
        EXPECT_EQ(device_->CreateVertexBuffer(size, usage, kFvfRhwColor, pool, &vb), D3D_OK);
        if (!vb) return nullptr;
        BYTE *p = nullptr;
        EXPECT_EQ(vb->Lock(0, size, &p, 0), D3D_OK);
        if (p) std::memcpy(p, v.data(), size);
        EXPECT_EQ(vb->Unlock(), D3D_OK);
        return vb;
    }
    template <typename Index>
    IDirect3DIndexBuffer8 *make_ib(const std::vector<Index> &indices)
    {
        IDirect3DIndexBuffer8 *ib = nullptr;
        const UINT size = UINT(indices.size() * sizeof(Index));
        EXPECT_EQ(device_->CreateIndexBuffer(size, D3DUSAGE_WRITEONLY, sizeof(Index) == 2 ? D3DFMT_INDEX16 : D3DFMT_INDEX32,
                                             D3DPOOL_MANAGED, &ib),
                  D3D_OK);
        if (!ib) return nullptr;
        BYTE *p = nullptr;
        EXPECT_EQ(ib->Lock(0, size, &p, 0), D3D_OK);
        if (p) std::memcpy(p, indices.data(), size);
        EXPECT_EQ(ib->Unlock(), D3D_OK);
        return ib;
    }
    void set_stream(IDirect3DVertexBuffer8 *vb)
    {
        ASSERT_EQ(device_->SetVertexShader(kFvfRhwColor), D3D_OK);
        ASSERT_EQ(device_->SetStreamSource(0, vb, sizeof(RhwColorVertex)), D3D_OK);
    }
    void unbind()
    {
        EXPECT_EQ(device_->SetStreamSource(0, nullptr, 0), D3D_OK);
        EXPECT_EQ(device_->SetIndices(nullptr, 0), D3D_OK);
    }
};

// Catches: MinVertexIndex/NumVertexIndices mishandled, 32-bit indices read as 16-bit.
TEST_F(BufferTest, DrawIndexedPrimitiveUP16And32)
{
    const std::vector<RhwColorVertex> v = three_quads();
    ASSERT_EQ(device_->SetVertexShader(kFvfRhwColor), D3D_OK);
    const WORD i16[6] = {4, 5, 6, 6, 5, 7};  // the middle quad
    ASSERT_EQ(device_->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 4, 4, 2, i16, D3DFMT_INDEX16, v.data(), sizeof v[0]),
              D3D_OK);
    expect_quads(kBlack, kGreen, kBlack);
    const DWORD i32[6] = {8, 9, 10, 10, 9, 11};  // the right quad
    ASSERT_EQ(device_->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 8, 4, 2, i32, D3DFMT_INDEX32, v.data(), sizeof v[0]),
              D3D_OK);
    expect_quads(kBlack, kGreen, kBlue);
    // A strip through indices: the left quad.
    const WORD strip[4] = {0, 1, 2, 3};
    ASSERT_EQ(device_->DrawIndexedPrimitiveUP(D3DPT_TRIANGLESTRIP, 0, 4, 2, strip, D3DFMT_INDEX16, v.data(), sizeof v[0]),
              D3D_OK);
    expect_quads(kRed, kGreen, kBlue);
}

// Catches: StartVertex ignored (or taken in bytes) for buffered non-indexed draws.
TEST_F(BufferTest, DrawPrimitiveFromAVertexBufferHonoursStartVertex)
{
    IDirect3DVertexBuffer8 *vb = make_vb(three_quads());
    ASSERT_NE(vb, nullptr);
    set_stream(vb);
    ASSERT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLESTRIP, 4, 2), D3D_OK);
    expect_quads(kBlack, kGreen, kBlack);
    ASSERT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLESTRIP, 8, 2), D3D_OK);
    expect_quads(kBlack, kGreen, kBlue);
    unbind();
    EXPECT_EQ(vb->Release(), 0u);
}

// Catches: BaseVertexIndex (SetIndices) or StartIndex ignored, 16-bit indices.
TEST_F(BufferTest, DrawIndexedPrimitiveBaseVertexIndexAndStartIndex16)
{
    IDirect3DVertexBuffer8 *vb = make_vb(three_quads());
    std::vector<WORD> idx(kQuadIndices, kQuadIndices + 6);
    idx.insert(idx.end(), kQuadIndices, kQuadIndices + 6);  // two copies: StartIndex 6 reads the second
    IDirect3DIndexBuffer8 *ib = make_ib(idx);
    ASSERT_TRUE(vb && ib);
    set_stream(vb);
    ASSERT_EQ(device_->SetIndices(ib, 4), D3D_OK);  // indices 0..3 -> vertices 4..7
    ASSERT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 4, 6, 2), D3D_OK);
    expect_quads(kBlack, kGreen, kBlack);
    ASSERT_EQ(device_->SetIndices(ib, 0), D3D_OK);
    ASSERT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 4, 0, 2), D3D_OK);
    expect_quads(kRed, kGreen, kBlack);
    UINT base = 99;
    IDirect3DIndexBuffer8 *got = nullptr;
    EXPECT_EQ(device_->GetIndices(&got, &base), D3D_OK);
    EXPECT_EQ(got, ib);
    EXPECT_EQ(base, 0u);
    if (got) got->Release();
    unbind();
    EXPECT_EQ(ib->Release(), 0u);
    EXPECT_EQ(vb->Release(), 0u);
}

// Catches: 32-bit index buffers read as 16-bit; MinIndex subtracted from the indices
// (it is only a hint: the indices address BaseVertexIndex + index).
TEST_F(BufferTest, DrawIndexedPrimitive32BitWithMinIndexAndBase)
{
    IDirect3DVertexBuffer8 *vb = make_vb(three_quads());
    const std::vector<DWORD> idx = {4, 5, 6, 6, 5, 7, 8, 9, 10, 10, 9, 11};
    IDirect3DIndexBuffer8 *ib = make_ib(idx);
    ASSERT_TRUE(vb && ib);
    set_stream(vb);
    ASSERT_EQ(device_->SetIndices(ib, 0), D3D_OK);
    ASSERT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 8, 4, 6, 2), D3D_OK);  // vertices 8..11
    expect_quads(kBlack, kBlack, kBlue);
    ASSERT_EQ(device_->SetIndices(ib, 4), D3D_OK);  // indices 4..7 + 4 -> vertices 8..11 again
    clear(kBlack);
    ASSERT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 4, 4, 0, 2), D3D_OK);
    expect_quads(kBlack, kBlack, kBlue);
    unbind();
    EXPECT_EQ(ib->Release(), 0u);
    EXPECT_EQ(vb->Release(), 0u);
}

// Catches: Lock(offset, size) returning the buffer start instead of start + offset;
// a partial update not reaching the GL buffer before the next draw.
TEST_F(BufferTest, PartialLockUpdatesOnlyThatRange)
{
    IDirect3DVertexBuffer8 *vb = make_vb(three_quads());
    ASSERT_NE(vb, nullptr);
    BYTE *p = nullptr;
    const UINT stride = sizeof(RhwColorVertex);
    ASSERT_EQ(vb->Lock(4 * stride, 4 * stride, &p, 0), D3D_OK);
    for (int i = 0; i < 4; ++i) reinterpret_cast<RhwColorVertex *>(p)[i].diffuse = kYellow;
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    set_stream(vb);
    for (UINT q = 0; q < 3; ++q) ASSERT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLESTRIP, 4 * q, 2), D3D_OK);
    expect_quads(kRed, kYellow, kBlue);
    unbind();
    EXPECT_EQ(vb->Release(), 0u);
}

// Catches: DISCARD/NOOVERWRITE locks of a dynamic buffer returning stale or
// shifted memory, or a DISCARD changing what an earlier draw already showed.
TEST_F(BufferTest, DynamicBufferDiscardAndNoOverwrite)
{
    IDirect3DVertexBuffer8 *vb = nullptr;
    const UINT stride = sizeof(RhwColorVertex);
    ASSERT_EQ(device_->CreateVertexBuffer(8 * stride, D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY, kFvfRhwColor,
                                          D3DPOOL_DEFAULT, &vb),
              D3D_OK);
    const std::vector<RhwColorVertex> q = three_quads();
    BYTE *p = nullptr;
    ASSERT_EQ(vb->Lock(0, 4 * stride, &p, D3DLOCK_DISCARD), D3D_OK);
    std::memcpy(p, &q[0], 4 * stride);  // left quad, red
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    set_stream(vb);
    ASSERT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2), D3D_OK);
    ASSERT_EQ(vb->Lock(4 * stride, 4 * stride, &p, D3DLOCK_NOOVERWRITE), D3D_OK);
    std::memcpy(p, &q[4], 4 * stride);  // middle quad, green, after the red one
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLESTRIP, 4, 2), D3D_OK);
    expect_quads(kRed, kGreen, kBlack);
    ASSERT_EQ(vb->Lock(0, 0, &p, D3DLOCK_DISCARD), D3D_OK);  // size 0: the whole buffer
    std::memcpy(p, &q[8], 4 * stride);                      // right quad, blue, at vertex 0
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    ASSERT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2), D3D_OK);
    expect_quads(kRed, kGreen, kBlue);
    unbind();
    EXPECT_EQ(vb->Release(), 0u);
}

// Catches: an index buffer Lock at an offset writing at the buffer start.
TEST_F(BufferTest, IndexBufferPartialLock)
{
    IDirect3DVertexBuffer8 *vb = make_vb(three_quads());
    std::vector<WORD> idx(12, 0);  // degenerate everywhere until patched
    IDirect3DIndexBuffer8 *ib = make_ib(idx);
    ASSERT_TRUE(vb && ib);
    BYTE *p = nullptr;
    ASSERT_EQ(ib->Lock(6 * sizeof(WORD), 6 * sizeof(WORD), &p, 0), D3D_OK);
    const WORD right[6] = {8, 9, 10, 10, 9, 11};
    std::memcpy(p, right, sizeof right);
    ASSERT_EQ(ib->Unlock(), D3D_OK);
    set_stream(vb);
    ASSERT_EQ(device_->SetIndices(ib, 0), D3D_OK);
    ASSERT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 12, 0, 4), D3D_OK);
    expect_quads(kBlack, kBlack, kBlue);
    unbind();
    EXPECT_EQ(ib->Release(), 0u);
    EXPECT_EQ(vb->Release(), 0u);
}

// Catches: SetStreamSource/SetIndices changing the public reference count (D3D8
// binds with an internal reference, as Wine's test_refcount checks), or a rebind
// to NULL and back losing the buffer.
TEST_F(BufferTest, BindingKeepsThePublicRefcount)
{
    IDirect3DVertexBuffer8 *vb = make_vb(three_quads());
    IDirect3DIndexBuffer8 *ib = make_ib(std::vector<WORD>(kQuadIndices, kQuadIndices + 6));
    ASSERT_TRUE(vb && ib);
    set_stream(vb);
    ASSERT_EQ(device_->SetIndices(ib, 8), D3D_OK);
    EXPECT_EQ(refcount(vb), 1u);
    EXPECT_EQ(refcount(ib), 1u);
    unbind();
    set_stream(vb);
    ASSERT_EQ(device_->SetIndices(ib, 8), D3D_OK);
    ASSERT_EQ(device_->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 4, 0, 2), D3D_OK);
    expect_quads(kBlack, kBlack, kBlue);
    unbind();
    EXPECT_EQ(ib->Release(), 0u);
    EXPECT_EQ(vb->Release(), 0u);
}

// Catches: DrawPrimitiveUP / DrawIndexedPrimitiveUP leaving stream 0 (and the
// indices) bound. D3D8: after a UP draw stream 0 is NULL (and the index buffer,
// after DrawIndexedPrimitiveUP), so the app must call SetStreamSource again.
TEST_F(BufferTest, UpDrawsResetStreamZeroAndIndices)
{
    IDirect3DVertexBuffer8 *vb = make_vb(three_quads());
    IDirect3DIndexBuffer8 *ib = make_ib(std::vector<WORD>(kQuadIndices, kQuadIndices + 6));
    ASSERT_TRUE(vb && ib);
    set_stream(vb);
    ASSERT_EQ(device_->SetIndices(ib, 0), D3D_OK);
    const std::vector<RhwColorVertex> v = three_quads();
    ASSERT_EQ(device_->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, v.data(), sizeof v[0]), D3D_OK);
    IDirect3DVertexBuffer8 *got_vb = reinterpret_cast<IDirect3DVertexBuffer8 *>(1);
    UINT stride = 99;
    EXPECT_EQ(device_->GetStreamSource(0, &got_vb, &stride), D3D_OK);
    EXPECT_EQ(got_vb, nullptr) << "DrawPrimitiveUP unsets stream 0";
    if (got_vb && got_vb != reinterpret_cast<IDirect3DVertexBuffer8 *>(1)) got_vb->Release();
    set_stream(vb);
    ASSERT_EQ(device_->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 4, 2, kQuadIndices, D3DFMT_INDEX16, v.data(),
                                              sizeof v[0]),
              D3D_OK);
    IDirect3DIndexBuffer8 *got_ib = reinterpret_cast<IDirect3DIndexBuffer8 *>(1);
    UINT base = 99;
    EXPECT_EQ(device_->GetIndices(&got_ib, &base), D3D_OK);
    EXPECT_EQ(got_ib, nullptr) << "DrawIndexedPrimitiveUP unsets the indices";
    if (got_ib && got_ib != reinterpret_cast<IDirect3DIndexBuffer8 *>(1)) got_ib->Release();
    // No stream 0 any more: D3D8 draws nothing and returns D3D_OK.
    const UINT drawn = D3DXCompatGetDrawCallCount(device_);
    EXPECT_EQ(device_->DrawPrimitive(D3DPT_TRIANGLESTRIP, 0, 2), D3D_OK) << "no stream 0 any more";
    EXPECT_EQ(D3DXCompatGetDrawCallCount(device_), drawn) << "a draw without stream 0 drew";
    unbind();
    EXPECT_EQ(ib->Release(), 0u);
    EXPECT_EQ(vb->Release(), 0u);
}
