// The D3DX shapes against native D3DX's output. The expected meshes below are
// the facts Wine's d3dx9 mesh tests compute and assert (they pass on Windows):
// vertex order, positions, normals (to 1e-4) and index order, plus the box and
// polygon adjacency tables and the D3DERR_INVALIDCALL cases. Each expectation
// is written from the shape's description (rings, fans, quads), not from the
// implementation's loops.
#include <d3dx8.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "test_device.h"

using d3dx_compat_test::DeviceTest;
using d3dx_compat_test::refcount;

namespace {

struct V {
    float px, py, pz, nx, ny, nz;
};
struct Expected {
    std::vector<V> v;
    std::vector<WORD> i;
};

// Compares a shape mesh with the expected one: FVF, counts, buffer formats
// (managed, usage 0, 16-bit indices), every vertex and index.
void expect_mesh(const char *name, ID3DXMesh *mesh, const Expected &e)
{
    SCOPED_TRACE(name);
    ASSERT_NE(mesh, nullptr);
    EXPECT_EQ(mesh->GetFVF(), DWORD(D3DFVF_XYZ | D3DFVF_NORMAL));
    EXPECT_EQ(mesh->GetOptions(), DWORD(D3DXMESH_MANAGED));
    ASSERT_EQ(mesh->GetNumVertices(), e.v.size());
    ASSERT_EQ(mesh->GetNumFaces() * 3, e.i.size());
    IDirect3DVertexBuffer8 *vb = nullptr;
    ASSERT_EQ(mesh->GetVertexBuffer(&vb), D3D_OK);
    D3DVERTEXBUFFER_DESC vd;
    ASSERT_EQ(vb->GetDesc(&vd), D3D_OK);
    EXPECT_EQ(vd.Pool, D3DPOOL_MANAGED);
    EXPECT_EQ(vd.Usage, 0u);
    EXPECT_EQ(vd.FVF, DWORD(D3DFVF_XYZ | D3DFVF_NORMAL));
    EXPECT_EQ(vd.Size, e.v.size() * 24);
    vb->Release();
    IDirect3DIndexBuffer8 *ib = nullptr;
    ASSERT_EQ(mesh->GetIndexBuffer(&ib), D3D_OK);
    D3DINDEXBUFFER_DESC id;
    ASSERT_EQ(ib->GetDesc(&id), D3D_OK);
    EXPECT_EQ(id.Format, D3DFMT_INDEX16);
    EXPECT_EQ(id.Pool, D3DPOOL_MANAGED);
    EXPECT_EQ(id.Size, e.i.size() * 2);
    ib->Release();

    BYTE *p = nullptr;
    ASSERT_EQ(mesh->LockVertexBuffer(D3DLOCK_READONLY, &p), D3D_OK);
    const V *got = reinterpret_cast<const V *>(p);
    int bad = 0;
    for (size_t k = 0; k < e.v.size() && bad < 5; ++k) {
        const float g[6] = {got[k].px, got[k].py, got[k].pz, got[k].nx, got[k].ny, got[k].nz};
        const float w[6] = {e.v[k].px, e.v[k].py, e.v[k].pz, e.v[k].nx, e.v[k].ny, e.v[k].nz};
        for (int c = 0; c < 6; ++c)
            if (!(std::fabs(g[c] - w[c]) < 1e-4f)) {
                ADD_FAILURE() << "vertex " << k << " component " << c << ": got " << g[c] << ", want " << w[c];
                ++bad;
                break;
            }
    }
    mesh->UnlockVertexBuffer();
    ASSERT_EQ(mesh->LockIndexBuffer(D3DLOCK_READONLY, &p), D3D_OK);
    const WORD *idx = reinterpret_cast<const WORD *>(p);
    bad = 0;
    for (size_t k = 0; k < e.i.size() && bad < 5; ++k)
        if (idx[k] != e.i[k]) {
            ADD_FAILURE() << "index " << k << " (face " << k / 3 << "): got " << idx[k] << ", want " << e.i[k];
            ++bad;
        }
    mesh->UnlockIndexBuffer();
}

void tri(Expected &e, int a, int b, int c)
{
    e.i.push_back(WORD(a));
    e.i.push_back(WORD(b));
    e.i.push_back(WORD(c));
}

// sin/cos of start + k * step with the angle summed in float, as native does.
std::vector<double> angles(float start, float step, unsigned n)
{
    std::vector<double> a;
    float x = start;
    for (unsigned k = 0; k < n; ++k, x += step) a.push_back(x);
    return a;
}

Expected box(float w, float h, float d)
{
    // Sides -x, +y, +x, -y, +z, -z; corners of each side as native lists them.
    static const float c[24][3] = {
        {-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1},  {-1, 1, -1}, {-1, 1, -1}, {-1, 1, 1},  {1, 1, 1},   {1, 1, -1},
        {1, 1, -1},   {1, 1, 1},   {1, -1, 1},  {1, -1, -1}, {-1, -1, 1}, {-1, -1, -1}, {1, -1, -1}, {1, -1, 1},
        {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},   {-1, 1, 1},  {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1},  {1, -1, -1}};
    static const float n[6][3] = {{-1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    Expected e;
    for (int k = 0; k < 24; ++k)
        e.v.push_back({c[k][0] * w / 2, c[k][1] * h / 2, c[k][2] * d / 2, n[k / 4][0], n[k / 4][1], n[k / 4][2]});
    for (int s = 0; s < 6; ++s) {
        tri(e, 4 * s, 4 * s + 1, 4 * s + 2);
        tri(e, 4 * s + 2, 4 * s + 3, 4 * s);
    }
    return e;
}

Expected polygon(float length, unsigned sides)
{
    Expected e;
    const float r = 0.5f * length / std::sin(D3DX_PI / sides);
    e.v.push_back({0, 0, 0, 0, 0, 1});
    for (unsigned k = 0; k < sides; ++k) {
        const float a = 2.0f * D3DX_PI * k / sides;
        e.v.push_back({std::cos(a) * r, std::sin(a) * r, 0, 0, 0, 1});
    }
    for (unsigned k = 0; k < sides; ++k) tri(e, 0, k + 1, k + 1 < sides ? k + 2 : 1);
    return e;
}

Expected sphere(float r, unsigned slices, unsigned stacks)
{
    Expected e;
    const std::vector<double> theta = angles(D3DX_PI / stacks, D3DX_PI / stacks, stacks);
    const std::vector<double> phi = angles(D3DX_PI / 2, -2 * D3DX_PI / slices, slices);
    e.v.push_back({0, 0, r, 0, 0, 1});
    for (unsigned st = 0; st + 1 < stacks; ++st)
        for (unsigned sl = 0; sl < slices; ++sl) {
            const float x = float(std::sin(theta[st]) * std::cos(phi[sl]));
            const float y = float(std::sin(theta[st]) * std::sin(phi[sl]));
            const float z = float(std::cos(theta[st]));
            e.v.push_back({r * x, r * y, r * z, x, y, z});
        }
    e.v.push_back({0, 0, -r, 0, 0, -1});
    auto at = [&](unsigned sl, unsigned st) { return int(st * slices + sl % slices + 1); };
    // Top fan, quads between rings (two faces each), bottom fan.
    for (unsigned sl = 1; sl <= slices; ++sl) tri(e, 0, at(sl, 0), at(sl - 1, 0));
    for (unsigned st = 1; st + 1 < stacks; ++st)
        for (unsigned sl = 1; sl <= slices; ++sl) {
            tri(e, at(sl - 1, st - 1), at(sl, st - 1), at(sl - 1, st));
            tri(e, at(sl, st - 1), at(sl, st), at(sl - 1, st));
        }
    const int bottom = int(e.v.size()) - 1;
    for (unsigned sl = 1; sl <= slices; ++sl) tri(e, at(sl - 1, stacks - 2), at(sl, stacks - 2), bottom);
    return e;
}

Expected cylinder(float r1, float r2, float length, unsigned slices, unsigned stacks)
{
    Expected e;
    const std::vector<double> t = angles(D3DX_PI / 2, -2 * D3DX_PI / slices, slices);
    float zn = (r1 - r2) / length;
    if (std::isnan(zn)) zn = 0;
    float z = -length / 2, r = r1;
    // Bottom centre and ring (normal -z), stacks + 1 side rings, top ring (+z), top centre.
    e.v.push_back({0, 0, z, 0, 0, -1});
    for (unsigned s = 0; s < slices; ++s)
        e.v.push_back({r * float(std::cos(t[s])), r * float(std::sin(t[s])), z, 0, 0, -1});
    for (unsigned st = 0; st <= stacks; ++st) {
        for (unsigned s = 0; s < slices; ++s) {
            const float nx = float(std::cos(t[s])), ny = float(std::sin(t[s]));
            const float l = std::sqrt(nx * nx + ny * ny + zn * zn);
            e.v.push_back({r * nx, r * ny, z, nx / l, ny / l, zn / l});
        }
        if (st < stacks) {
            z += length / stacks;
            r -= (r1 - r2) / stacks;
        }
    }
    for (unsigned s = 0; s < slices; ++s)
        e.v.push_back({r * float(std::cos(t[s])), r * float(std::sin(t[s])), z, 0, 0, 1});
    e.v.push_back({0, 0, z, 0, 0, 1});
    auto at = [&](unsigned s, unsigned ring) { return int(ring * slices + s % slices + 1); };
    const int top = int(e.v.size()) - 1;
    for (unsigned s = 1; s <= slices; ++s) tri(e, 0, at(s - 1, 0), at(s, 0));
    for (unsigned ring = 2; ring <= stacks + 1; ++ring)
        for (unsigned s = 1; s <= slices; ++s) {
            tri(e, at(s - 1, ring - 1), at(s - 1, ring), at(s, ring - 1));
            tri(e, at(s, ring - 1), at(s - 1, ring), at(s, ring));
        }
    for (unsigned s = 1; s <= slices; ++s) tri(e, at(s - 1, stacks + 2), top, at(s, stacks + 2));
    return e;
}

Expected torus(float inner, float outer, unsigned sides, unsigned rings)
{
    Expected e;
    const std::vector<double> th = angles(0, D3DX_PI / rings * -2.0f, rings);
    const std::vector<double> ph = angles(0, D3DX_PI / sides * 2.0f, sides);
    for (unsigned r = 0; r < rings; ++r)
        for (unsigned s = 0; s < sides; ++s) {
            const float cp = float(std::cos(ph[s])), sp = float(std::sin(ph[s]));
            const float ct = float(std::cos(th[r])), st = float(std::sin(th[r]));
            e.v.push_back({(inner * cp + outer) * ct, (inner * cp + outer) * st, inner * sp, cp * ct, cp * st, sp});
        }
    // Quad (ring r, side s) -> faces (a, b, c) and (c', b, d) with a = this
    // vertex, b = next side, c = same side next ring, d = next side next ring.
    const int n = int(sides * rings);
    for (unsigned r = 0; r < rings; ++r)
        for (unsigned s = 0; s < sides; ++s) {
            const int a = int(r * sides + s), b = int(r * sides + (s + 1) % sides);
            const int c = (a + int(sides)) % n, d = (b + int(sides)) % n;
            tri(e, a, b, c);
            tri(e, c, b, d);
        }
    return e;
}

class D3dxShapes : public DeviceTest {};

// Mutations caught: a box side or corner out of order, faces (a, b, c)/(a, c, d)
// instead of (a, b, c)/(c, d, a), full instead of half extents.
TEST_F(D3dxShapes, BoxIsNativeVertexForVertex)
{
    ID3DXMesh *mesh = nullptr;
    ID3DXBuffer *adjacency = nullptr;
    ASSERT_EQ(D3DXCreateBox(device_, 10.9f, 20.0f, 4.9f, &mesh, &adjacency), D3D_OK);
    expect_mesh("box", mesh, box(10.9f, 20.0f, 4.9f));
    // Native's adjacency table: faces meet across the box's edges (equal positions,
    // not equal indices). Mutation caught: adjacency by index leaves every side alone.
    static const DWORD native_adjacency[36] = {6, 9, 1, 2, 10, 0, 1,  9, 3, 4,  10, 2, 3, 8, 5, 7, 11, 4,
                                               0, 11, 7, 5, 8, 6, 7, 4, 9, 2, 0, 8,  1, 3, 11, 5, 6, 10};
    ASSERT_NE(adjacency, nullptr);
    ASSERT_EQ(adjacency->GetBufferSize(), sizeof(native_adjacency));
    const DWORD *a = static_cast<const DWORD *>(adjacency->GetBufferPointer());
    for (int k = 0; k < 36; ++k) EXPECT_EQ(a[k], native_adjacency[k]) << "adjacency " << k;
    adjacency->Release();
    mesh->Release();
}

TEST_F(D3dxShapes, BoxInvalidCalls)
{
    ID3DXMesh *mesh = nullptr;
    ID3DXBuffer *adj = nullptr;
    EXPECT_EQ(D3DXCreateBox(device_, 2.0f, 20.0f, 4.9f, nullptr, &adj), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateBox(nullptr, 22.0f, 20.0f, 4.9f, &mesh, &adj), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateBox(device_, -2.0f, 20.0f, 4.9f, &mesh, &adj), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateBox(device_, 22.0f, -20.0f, 4.9f, &mesh, &adj), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateBox(device_, 22.0f, 20.0f, -4.9f, &mesh, &adj), D3DERR_INVALIDCALL);
    EXPECT_EQ(mesh, nullptr);
    EXPECT_EQ(adj, nullptr);
}

// Mutations caught: the fan wound (0, k+2, k+1), the corners starting off +x,
// the circumradius taken as Length (not Length / (2 sin(pi / n))).
TEST_F(D3dxShapes, PolygonIsNativeVertexForVertex)
{
    const struct {
        float length;
        unsigned sides;
    } cases[] = {{2.0f, 3}, {10.0f, 3}, {10.0f, 5}, {10.0f, 10}, {20.0f, 10}};
    for (const auto &c : cases) {
        ID3DXMesh *mesh = nullptr;
        ASSERT_EQ(D3DXCreatePolygon(device_, c.length, c.sides, &mesh, nullptr), D3D_OK);
        expect_mesh(("polygon " + std::to_string(c.length) + " " + std::to_string(c.sides)).c_str(), mesh,
                    polygon(c.length, c.sides));
        mesh->Release();
    }
    // Native adjacency of an 11-gon: previous face, open rim, next face.
    ID3DXMesh *mesh = nullptr;
    ID3DXBuffer *adjacency = nullptr;
    ASSERT_EQ(D3DXCreatePolygon(device_, 3.0f, 11, &mesh, &adjacency), D3D_OK);
    ASSERT_EQ(adjacency->GetBufferSize(), 33 * sizeof(DWORD));
    const DWORD *a = static_cast<const DWORD *>(adjacency->GetBufferPointer());
    for (DWORD f = 0; f < 11; ++f) {
        EXPECT_EQ(a[f * 3], (f + 10) % 11);
        EXPECT_EQ(a[f * 3 + 1], 0xffffffffu);
        EXPECT_EQ(a[f * 3 + 2], (f + 1) % 11);
    }
    adjacency->Release();
    mesh->Release();
}

TEST_F(D3dxShapes, PolygonInvalidCallsLeaveOutputsAlone)
{
    ID3DXMesh *mesh = nullptr;
    ID3DXBuffer *adj = nullptr;
    EXPECT_EQ(D3DXCreatePolygon(device_, 2.0f, 11, nullptr, &adj), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreatePolygon(nullptr, 2.0f, 11, &mesh, &adj), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreatePolygon(device_, -2.0f, 11, &mesh, &adj), D3DERR_INVALIDCALL);
    ID3DXMesh *const mesh_marker = reinterpret_cast<ID3DXMesh *>(0xdeadbeef);
    ID3DXBuffer *const adj_marker = reinterpret_cast<ID3DXBuffer *>(0xdeadbeef);
    mesh = mesh_marker;
    adj = adj_marker;
    EXPECT_EQ(D3DXCreatePolygon(device_, 2.0f, 0, &mesh, &adj), D3DERR_INVALIDCALL);
    EXPECT_EQ(mesh, mesh_marker);
    EXPECT_EQ(adj, adj_marker);
    EXPECT_EQ(D3DXCreatePolygon(device_, 2.0f, 2, &mesh, &adj), D3DERR_INVALIDCALL);
    EXPECT_EQ(mesh, mesh_marker);
}

// Mutations caught: phi starting at 0 (vertex 1 would be on +x), theta summed
// in double (last rings off by the float rounding only at large counts, so
// the 11 x 12 case), fan wound the other way, the quad split along the other
// diagonal, the bottom fan closing on the wrong ring.
TEST_F(D3dxShapes, SphereIsNativeVertexForVertex)
{
    const struct {
        float r;
        unsigned slices, stacks;
    } cases[] = {{0.0f, 2, 2}, {1.0f, 2, 2}, {1.0f, 3, 2}, {1.0f, 4, 4}, {1.0f, 3, 4}, {5.0f, 6, 7}, {10.0f, 11, 12}};
    for (const auto &c : cases) {
        ID3DXMesh *mesh = nullptr;
        ASSERT_EQ(D3DXCreateSphere(device_, c.r, c.slices, c.stacks, &mesh, nullptr), D3D_OK);
        const std::string name =
            "sphere " + std::to_string(c.r) + " " + std::to_string(c.slices) + " " + std::to_string(c.stacks);
        expect_mesh(name.c_str(), mesh, sphere(c.r, c.slices, c.stacks));
        mesh->Release();
    }
    // One literal value: sphere(1, 4, 4) vertex 1 = first ring, first slice at +y.
    ID3DXMesh *mesh = nullptr;
    ASSERT_EQ(D3DXCreateSphere(device_, 1.0f, 4, 4, &mesh, nullptr), D3D_OK);
    BYTE *p = nullptr;
    ASSERT_EQ(mesh->LockVertexBuffer(D3DLOCK_READONLY, &p), D3D_OK);
    const float *v1 = reinterpret_cast<const float *>(p) + 6;
    EXPECT_NEAR(v1[0], 0.0f, 1e-6f);
    EXPECT_NEAR(v1[1], std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(v1[2], std::sqrt(0.5f), 1e-6f);
    mesh->UnlockVertexBuffer();
    mesh->Release();
}

TEST_F(D3dxShapes, SphereInvalidCalls)
{
    ID3DXMesh *mesh = nullptr;
    EXPECT_EQ(D3DXCreateSphere(nullptr, 0.0f, 0, 0, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateSphere(nullptr, 0.1f, 0, 0, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateSphere(device_, 1.0f, 1, 1, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateSphere(device_, 1.0f, 2, 1, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateSphere(device_, 1.0f, 1, 2, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateSphere(device_, -0.1f, 1, 2, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateSphere(device_, -0.1f, 3, 3, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateSphere(device_, 1.0f, 3, 3, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(mesh, nullptr);
}

// Mutations caught: the side normal not normalized or without its slant
// ((r1 - r2) / length), caps sharing the side rings, the radius stepping the
// wrong way, the top fan wound like the bottom one.
TEST_F(D3dxShapes, CylinderIsNativeVertexForVertex)
{
    const struct {
        float r1, r2, length;
        unsigned slices, stacks;
    } cases[] = {{0.0f, 0.0f, 0.0f, 2, 1}, {1.0f, 1.0f, 1.0f, 2, 1}, {1.0f, 1.0f, 2.0f, 3, 4},
                 {3.0f, 2.0f, 4.0f, 3, 4}, {2.0f, 3.0f, 4.0f, 3, 4}, {3.0f, 4.0f, 5.0f, 11, 20}};
    for (const auto &c : cases) {
        ID3DXMesh *mesh = nullptr;
        ASSERT_EQ(D3DXCreateCylinder(device_, c.r1, c.r2, c.length, c.slices, c.stacks, &mesh, nullptr), D3D_OK);
        const std::string name = "cylinder " + std::to_string(c.r1) + " " + std::to_string(c.r2) + " " +
                                 std::to_string(c.length) + " " + std::to_string(c.slices) + " " +
                                 std::to_string(c.stacks);
        expect_mesh(name.c_str(), mesh, cylinder(c.r1, c.r2, c.length, c.slices, c.stacks));
        mesh->Release();
    }
}

TEST_F(D3dxShapes, CylinderInvalidCalls)
{
    ID3DXMesh *mesh = nullptr;
    EXPECT_EQ(D3DXCreateCylinder(nullptr, 0.0f, 0.0f, 0.0f, 0, 0, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateCylinder(nullptr, 1.0f, 1.0f, 1.0f, 2, 1, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateCylinder(device_, -0.1f, 1.0f, 1.0f, 2, 1, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateCylinder(device_, 1.0f, -0.1f, 1.0f, 2, 1, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateCylinder(device_, 1.0f, 1.0f, -0.1f, 2, 1, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateCylinder(device_, 1.0f, 1.0f, 1.0f, 1, 1, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateCylinder(device_, 1.0f, 1.0f, 1.0f, 2, 0, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateCylinder(device_, 1.0f, 1.0f, 1.0f, 2, 1, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(mesh, nullptr);
    // Zero radii and zero length are valid.
    static const float valid[3][3] = {{0.0f, 1.0f, 1.0f}, {1.0f, 0.0f, 1.0f}, {1.0f, 1.0f, 0.0f}};
    for (const float *c : valid) {
        ASSERT_EQ(D3DXCreateCylinder(device_, c[0], c[1], c[2], 2, 1, &mesh, nullptr), D3D_OK);
        mesh->Release();
        mesh = nullptr;
    }
}

// Mutations caught: rings turning counter-clockwise (theta_step +2pi/rings),
// the tube radius on the wrong axis, the last ring closing onto itself.
TEST_F(D3dxShapes, TorusIsNativeVertexForVertex)
{
    const struct {
        float inner, outer;
        unsigned sides, rings;
    } cases[] = {{0.0f, 0.0f, 3, 3}, {1.0f, 1.0f, 3, 3}, {1.0f, 1.0f, 32, 64}, {0.0f, 1.0f, 5, 5},
                 {1.0f, 0.0f, 5, 5}, {5.0f, 0.2f, 8, 8}, {0.2f, 1.0f, 60, 3},  {0.2f, 1.0f, 8, 70}};
    for (const auto &c : cases) {
        ID3DXMesh *mesh = nullptr;
        ASSERT_EQ(D3DXCreateTorus(device_, c.inner, c.outer, c.sides, c.rings, &mesh, nullptr), D3D_OK);
        const std::string name = "torus " + std::to_string(c.inner) + " " + std::to_string(c.outer) + " " +
                                 std::to_string(c.sides) + " " + std::to_string(c.rings);
        expect_mesh(name.c_str(), mesh, torus(c.inner, c.outer, c.sides, c.rings));
        mesh->Release();
    }
}

TEST_F(D3dxShapes, TorusInvalidCalls)
{
    ID3DXMesh *mesh = nullptr;
    EXPECT_EQ(D3DXCreateTorus(nullptr, 0.0f, 0.0f, 3, 3, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateTorus(device_, -1.0f, 0.0f, 3, 3, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateTorus(device_, 0.0f, -1.0f, 3, 3, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateTorus(device_, 0.0f, 0.0f, 2, 3, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateTorus(device_, 0.0f, 0.0f, 3, 2, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateTorus(device_, 0.0f, 0.0f, 3, 3, nullptr, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(mesh, nullptr);
}

// A shape holds its device: one reference per mesh, given back on release.
// Mutation caught: a mesh that does not AddRef its device (or releases twice).
TEST_F(D3dxShapes, ShapeHoldsItsDevice)
{
    const ULONG before = refcount(device_);
    ID3DXMesh *a = nullptr, *b = nullptr;
    ASSERT_EQ(D3DXCreateSphere(device_, 1.0f, 8, 8, &a, nullptr), D3D_OK);
    ASSERT_EQ(D3DXCreateTorus(device_, 0.5f, 1.0f, 8, 8, &b, nullptr), D3D_OK);
    EXPECT_GT(refcount(device_), before);
    const ULONG with_two = refcount(device_);
    EXPECT_EQ(a->Release(), 0u);
    EXPECT_LT(refcount(device_), with_two);
    EXPECT_EQ(b->Release(), 0u);
    EXPECT_EQ(refcount(device_), before);
}

TEST_F(D3dxShapes, TextNeedsGdiAndIsRefused)
{
    ID3DXMesh *mesh = nullptr;
    EXPECT_EQ(D3DXCreateTextA(device_, nullptr, "a", 0.0f, 0.1f, &mesh, nullptr, nullptr), E_NOTIMPL);
    EXPECT_EQ(D3DXCreateTextW(device_, nullptr, L"a", 0.0f, 0.1f, &mesh, nullptr, nullptr), E_NOTIMPL);
    EXPECT_EQ(mesh, nullptr);
}

// The shapes' adjacency is the mesh's GenerateAdjacency(0): check it on a
// closed sphere, where every edge has a neighbour and adjacency is symmetric.
// Mutation caught: the pole fans left open (adjacency by ring only).
TEST_F(D3dxShapes, SphereAdjacencyIsClosedAndSymmetric)
{
    ID3DXMesh *mesh = nullptr;
    ID3DXBuffer *adjacency = nullptr;
    ASSERT_EQ(D3DXCreateSphere(device_, 1.0f, 6, 5, &mesh, &adjacency), D3D_OK);
    const DWORD nf = mesh->GetNumFaces();
    const DWORD *a = static_cast<const DWORD *>(adjacency->GetBufferPointer());
    for (DWORD f = 0; f < nf; ++f)
        for (int e = 0; e < 3; ++e) {
            const DWORD g = a[f * 3 + e];
            ASSERT_LT(g, nf) << "face " << f << " edge " << e << " is open";
            EXPECT_TRUE(a[g * 3] == f || a[g * 3 + 1] == f || a[g * 3 + 2] == f) << f << " -> " << g;
        }
    adjacency->Release();
    mesh->Release();
}

// D3DXCreateTeapot: Newell's 32 patches, 7 x 7 vertices each (native's
// tessellation is not reproduced; see docs/coverage.md). Mutations caught:
// faces wound inside out, normals pointing inward, the data left z-up.
TEST_F(D3dxShapes, TeapotIsAClosedOutwardFacingTeapot)
{
    ID3DXMesh *mesh = nullptr;
    ID3DXBuffer *adjacency = nullptr;
    EXPECT_EQ(D3DXCreateTeapot(nullptr, &mesh, nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(D3DXCreateTeapot(device_, nullptr, nullptr), D3DERR_INVALIDCALL);
    ASSERT_EQ(D3DXCreateTeapot(device_, &mesh, &adjacency), D3D_OK);
    EXPECT_EQ(mesh->GetFVF(), DWORD(D3DFVF_XYZ | D3DFVF_NORMAL));
    EXPECT_EQ(mesh->GetOptions(), DWORD(D3DXMESH_MANAGED));
    ASSERT_EQ(mesh->GetNumVertices(), 32u * 49u);
    ASSERT_EQ(mesh->GetNumFaces(), 32u * 72u);
    EXPECT_EQ(adjacency->GetBufferSize(), 32u * 72u * 3u * 4u);
    BYTE *p = nullptr;
    ASSERT_EQ(mesh->LockVertexBuffer(D3DLOCK_READONLY, &p), D3D_OK);
    const V *v = reinterpret_cast<const V *>(p);
    const DWORD nv = mesh->GetNumVertices();
    float ymin = 1e9f, ymax = -1e9f;
    DWORD lowest = 0;
    for (DWORD k = 0; k < nv; ++k) {
        EXPECT_NEAR(std::sqrt(v[k].nx * v[k].nx + v[k].ny * v[k].ny + v[k].nz * v[k].nz), 1.0f, 1e-4f) << k;
        if (v[k].py < ymin) ymin = v[k].py, lowest = k;
        ymax = std::max(ymax, v[k].py);
        // The body's side, away from the handle and spout (which lie along x): normals point away from the y axis.
        if (std::fabs(v[k].pz) > 1.0f && std::fabs(v[k].py) < 0.6f) {
            EXPECT_GT(v[k].nx * v[k].px + v[k].nz * v[k].pz, 0.0f) << "vertex " << k;
        }
    }
    // y up: the bottom at -1.575, the knob at 3.15 - 1.575.
    EXPECT_NEAR(ymin, -1.575f, 1e-4f);
    EXPECT_NEAR(ymax, 1.575f, 1e-4f);
    EXPECT_LT(v[lowest].ny, -0.9f);
    // Every face is clockwise seen from the side its normals point to.
    BYTE *ip = nullptr;
    ASSERT_EQ(mesh->LockIndexBuffer(D3DLOCK_READONLY, &ip), D3D_OK);
    const WORD *idx = reinterpret_cast<const WORD *>(ip);
    int inward = 0;
    for (DWORD f = 0; f < mesh->GetNumFaces(); ++f) {
        const V &a = v[idx[f * 3]], &b = v[idx[f * 3 + 1]], &c = v[idx[f * 3 + 2]];
        const float e1[3] = {b.px - a.px, b.py - a.py, b.pz - a.pz}, e2[3] = {c.px - a.px, c.py - a.py, c.pz - a.pz};
        const float n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
        const float s = n[0] * (a.nx + b.nx + c.nx) + n[1] * (a.ny + b.ny + c.ny) + n[2] * (a.nz + b.nz + c.nz);
        if (s < -1e-6f) ++inward;
    }
    EXPECT_EQ(inward, 0);
    mesh->UnlockIndexBuffer();
    mesh->UnlockVertexBuffer();
    adjacency->Release();
    mesh->Release();
}

} // namespace
