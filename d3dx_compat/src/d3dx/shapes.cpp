// The D3DX shapes (d3dx8shape.h): native D3DX's vertex order, positions,
// normals and index order, as Wine's d3dx9 mesh tests compute and assert them
// (and they pass on Windows). Every shape is a D3DXMESH_MANAGED
// D3DFVF_XYZ | D3DFVF_NORMAL mesh with 16-bit indices and attribute id 0.
// Angles advance by repeated float addition as native's do, so the last
// slices carry the same rounding.
//
// *ppAdjacency is the mesh's GenerateAdjacency(0.0f): faces meet where their
// edge positions are equal, so a box's sides are adjacent across its edges
// and a cylinder's caps to its side. That reproduces native's box and polygon
// adjacency exactly (the tables Wine's tests hold).
#include <cmath>
#include <cstdint>
#include <vector>

#include "d3dx/mesh.h"
#include "d3dx8shape.h"
#include "device/diagnostics.h"

using namespace d3dx_compat;

namespace {

struct Vertex {
    float px, py, pz, nx, ny, nz;
};

struct Shape {
    std::vector<Vertex> v;
    std::vector<DWORD> i;
    void vertex(float px, float py, float pz, float nx, float ny, float nz) { v.push_back({px, py, pz, nx, ny, nz}); }
    void face(DWORD a, DWORD b, DWORD c)
    {
        i.push_back(a);
        i.push_back(b);
        i.push_back(c);
    }
};

// Mesh and adjacency from a built shape; *ppMesh / *ppAdjacency only on success.
HRESULT finish(const char *fn, IDirect3DDevice8 *device, const Shape &s, LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)
{
    Mesh *m = nullptr;
    HRESULT hr = Mesh::create(fn, DWORD(s.i.size() / 3), DWORD(s.v.size()), D3DXMESH_MANAGED,
                              D3DFVF_XYZ | D3DFVF_NORMAL, device, nullptr, &m);
    if (FAILED(hr)) return hr;
    hr = m->write_vertices(fn, reinterpret_cast<const BYTE *>(s.v.data()), s.v.size() * sizeof(Vertex));
    if (SUCCEEDED(hr)) hr = m->write_indices(fn, s.i);
    ID3DXBuffer *adjacency = nullptr;
    if (SUCCEEDED(hr) && ppAdjacency) {
        hr = create_buffer(DWORD(s.i.size() * sizeof(DWORD)), &adjacency);
        if (SUCCEEDED(hr)) hr = m->GenerateAdjacency(0.0f, static_cast<DWORD *>(adjacency->GetBufferPointer()));
    }
    if (FAILED(hr)) {
        if (adjacency) adjacency->Release();
        m->Release();
        return hr;
    }
    *ppMesh = m;
    if (ppAdjacency) *ppAdjacency = adjacency;
    return D3D_OK;
}

// sin/cos of angles start, start + step, ... accumulated in float.
void sincos_table(float start, float step, UINT n, std::vector<float> &s, std::vector<float> &c)
{
    s.resize(n);
    c.resize(n);
    float angle = start;
    for (UINT k = 0; k < n; ++k) {
        s[k] = float(std::sin(double(angle)));
        c[k] = float(std::cos(double(angle)));
        angle += step;
    }
}

// Shapes past 16-bit indices cannot be built (native's shapes have 16-bit indices).
HRESULT check_size(const char *fn, uint64_t vertices, uint64_t faces)
{
    if (vertices > 0x10000 || faces > 0x55555555u)
        return report_invalid_call(fn, "the shape would need more than 65536 vertices (16-bit indices)");
    return D3D_OK;
}

} // namespace

extern "C" HRESULT WINAPI D3DXCreatePolygon(LPDIRECT3DDEVICE8 pDevice, FLOAT Length, UINT Sides, LPD3DXMESH *ppMesh,
                                            LPD3DXBUFFER *ppAdjacency)
{
    static const char *const fn = "D3DXCreatePolygon";
    if (!pDevice || !ppMesh) return report_invalid_call(fn, "NULL pDevice or ppMesh");
    if (!(Length >= 0.0f)) return report_invalid_call(fn, "Length is negative");
    if (Sides < 3) return report_invalid_call(fn, "fewer than 3 Sides");
    HRESULT hr = check_size(fn, uint64_t(Sides) + 1, Sides);
    if (FAILED(hr)) return hr;
    Shape s;
    // Centre, then the corners counter-clockwise from +x; a fan of faces.
    const float scale = 0.5f * Length / std::sin(D3DX_PI / float(Sides));
    s.vertex(0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    for (UINT k = 0; k < Sides; ++k) {
        const float a = 2.0f * D3DX_PI * float(k) / float(Sides);
        s.vertex(std::cos(a) * scale, std::sin(a) * scale, 0.0f, 0.0f, 0.0f, 1.0f);
        s.face(0, k + 1, k + 1 == Sides ? 1 : k + 2);
    }
    return finish(fn, pDevice, s, ppMesh, ppAdjacency);
}

extern "C" HRESULT WINAPI D3DXCreateBox(LPDIRECT3DDEVICE8 pDevice, FLOAT Width, FLOAT Height, FLOAT Depth,
                                        LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)
{
    static const char *const fn = "D3DXCreateBox";
    if (!pDevice || !ppMesh) return report_invalid_call(fn, "NULL pDevice or ppMesh");
    if (!(Width >= 0.0f) || !(Height >= 0.0f) || !(Depth >= 0.0f))
        return report_invalid_call(fn, "Width, Height or Depth is negative");
    // Four corners per side, sides in the order -x, +y, +x, -y, +z, -z; each
    // side two faces (a, b, c) and (c, d, a).
    static const signed char corners[24][3] = {
        {-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}, {-1, 1, -1},  {-1, 1, 1},   {1, 1, 1},   {1, 1, -1},
        {1, 1, -1},   {1, 1, 1},   {1, -1, 1}, {1, -1, -1}, {-1, -1, 1},  {-1, -1, -1}, {1, -1, -1}, {1, -1, 1},
        {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1},  {-1, -1, -1}, {-1, 1, -1},  {1, 1, -1},  {1, -1, -1}};
    static const signed char normals[6][3] = {{-1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const float hw = Width / 2.0f, hh = Height / 2.0f, hd = Depth / 2.0f;
    Shape s;
    for (int k = 0; k < 24; ++k) {
        const signed char *n = normals[k / 4];
        s.vertex(hw * corners[k][0], hh * corners[k][1], hd * corners[k][2], n[0], n[1], n[2]);
    }
    for (DWORD side = 0; side < 6; ++side) {
        const DWORD b = side * 4;
        s.face(b, b + 1, b + 2);
        s.face(b + 2, b + 3, b);
    }
    return finish(fn, pDevice, s, ppMesh, ppAdjacency);
}

extern "C" HRESULT WINAPI D3DXCreateSphere(LPDIRECT3DDEVICE8 pDevice, FLOAT Radius, UINT Slices, UINT Stacks,
                                           LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)
{
    static const char *const fn = "D3DXCreateSphere";
    if (!pDevice || !ppMesh) return report_invalid_call(fn, "NULL pDevice or ppMesh");
    if (!(Radius >= 0.0f)) return report_invalid_call(fn, "Radius is negative");
    if (Slices < 2 || Stacks < 2) return report_invalid_call(fn, "fewer than 2 Slices or Stacks");
    HRESULT hr = check_size(fn, 2 + uint64_t(Slices) * (Stacks - 1), 2 * uint64_t(Slices) * (Stacks - 1));
    if (FAILED(hr)) return hr;
    // theta: from +z down (stacks); phi: around z, from +y clockwise seen from +z (slices).
    std::vector<float> ts, tc, ps, pc;
    sincos_table(D3DX_PI / float(Stacks), D3DX_PI / float(Stacks), Stacks, ts, tc);
    sincos_table(D3DX_PI / 2.0f, -2.0f * D3DX_PI / float(Slices), Slices, ps, pc);
    auto ring = [&](UINT slice, UINT stack) { return DWORD(stack * Slices + slice + 1); };
    Shape s;
    s.vertex(0.0f, 0.0f, Radius, 0.0f, 0.0f, 1.0f);
    for (UINT stack = 0; stack + 1 < Stacks; ++stack) {
        for (UINT slice = 0; slice < Slices; ++slice) {
            const float nx = ts[stack] * pc[slice], ny = ts[stack] * ps[slice], nz = tc[stack];
            s.vertex(Radius * nx, Radius * ny, Radius * nz, nx, ny, nz);
        }
        // Top stack: a fan around vertex 0; the others: two faces per slice.
        for (UINT slice = 1; slice <= Slices; ++slice) {
            const UINT cur = slice == Slices ? 0 : slice;
            if (stack == 0) {
                s.face(0, slice == Slices ? 1 : slice + 1, slice);
            } else {
                s.face(ring(slice - 1, stack - 1), ring(cur, stack - 1), ring(slice - 1, stack));
                s.face(ring(cur, stack - 1), ring(cur, stack), ring(slice - 1, stack));
            }
        }
    }
    const DWORD bottom = DWORD(s.v.size());
    s.vertex(0.0f, 0.0f, -Radius, 0.0f, 0.0f, -1.0f);
    const UINT last = Stacks - 2;
    for (UINT slice = 1; slice <= Slices; ++slice)
        s.face(ring(slice - 1, last), ring(slice == Slices ? 0 : slice, last), bottom);
    return finish(fn, pDevice, s, ppMesh, ppAdjacency);
}

extern "C" HRESULT WINAPI D3DXCreateCylinder(LPDIRECT3DDEVICE8 pDevice, FLOAT Radius1, FLOAT Radius2, FLOAT Length,
                                             UINT Slices, UINT Stacks, LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)
{
    static const char *const fn = "D3DXCreateCylinder";
    if (!pDevice || !ppMesh) return report_invalid_call(fn, "NULL pDevice or ppMesh");
    if (!(Radius1 >= 0.0f) || !(Radius2 >= 0.0f) || !(Length >= 0.0f))
        return report_invalid_call(fn, "Radius1, Radius2 or Length is negative");
    if (Slices < 2 || Stacks < 1) return report_invalid_call(fn, "fewer than 2 Slices or 1 Stack");
    const uint64_t nv = 2 + uint64_t(Slices) * (uint64_t(Stacks) + 3);
    HRESULT hr = check_size(fn, nv, 2 * uint64_t(Slices) * (uint64_t(Stacks) + 1));
    if (FAILED(hr)) return hr;
    // Along z from -Length/2 (Radius1) to +Length/2 (Radius2); slices from +y clockwise seen from +z.
    std::vector<float> ts, tc;
    sincos_table(D3DX_PI / 2.0f, -2.0f * D3DX_PI / float(Slices), Slices, ts, tc);
    const float delta = Radius1 - Radius2;
    float radius = Radius1;
    const float radius_step = delta / float(Stacks);
    float z = -Length / 2.0f;
    const float z_step = Length / float(Stacks);
    float z_normal = delta / Length;
    if (std::isnan(z_normal)) z_normal = 0.0f;
    auto ring = [&](UINT slice, UINT stack) { return DWORD(stack * Slices + slice + 1); };
    Shape s;
    // Bottom cap: centre, ring, fan.
    s.vertex(0.0f, 0.0f, z, 0.0f, 0.0f, -1.0f);
    for (UINT slice = 0; slice < Slices; ++slice) {
        s.vertex(radius * tc[slice], radius * ts[slice], z, 0.0f, 0.0f, -1.0f);
        if (slice > 0) s.face(0, slice, slice + 1);
    }
    s.face(0, Slices, 1);
    // Side: Stacks + 1 rings with the slanted normal.
    for (UINT stack = 1; stack <= Stacks + 1; ++stack) {
        for (UINT slice = 0; slice < Slices; ++slice) {
            float nx = tc[slice], ny = ts[slice], nz = z_normal;
            const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
            if (std::isinf(z_normal)) {
                nx = 0.0f, ny = 0.0f, nz = z_normal > 0.0f ? 1.0f : -1.0f;
            } else if (len > 0.0f) {
                nx /= len, ny /= len, nz /= len;
            }
            s.vertex(radius * tc[slice], radius * ts[slice], z, nx, ny, nz);
        }
        if (stack > 1) {
            for (UINT slice = 1; slice <= Slices; ++slice) {
                const UINT cur = slice == Slices ? 0 : slice;
                s.face(ring(slice - 1, stack - 1), ring(slice - 1, stack), ring(cur, stack - 1));
                s.face(ring(cur, stack - 1), ring(slice - 1, stack), ring(cur, stack));
            }
        }
        if (stack < Stacks + 1) {
            z += z_step;
            radius -= radius_step;
        }
    }
    // Top cap: ring, fan, centre (the last vertex).
    const UINT top = Stacks + 2;
    const DWORD centre = DWORD(nv - 1);
    for (UINT slice = 0; slice < Slices; ++slice) {
        s.vertex(radius * tc[slice], radius * ts[slice], z, 0.0f, 0.0f, 1.0f);
        if (slice > 0) s.face(ring(slice - 1, top), centre, ring(slice, top));
    }
    s.face(ring(Slices - 1, top), centre, ring(0, top));
    s.vertex(0.0f, 0.0f, z, 0.0f, 0.0f, 1.0f);
    return finish(fn, pDevice, s, ppMesh, ppAdjacency);
}

extern "C" HRESULT WINAPI D3DXCreateTorus(LPDIRECT3DDEVICE8 pDevice, FLOAT InnerRadius, FLOAT OuterRadius, UINT Sides,
                                          UINT Rings, LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)
{
    static const char *const fn = "D3DXCreateTorus";
    if (!pDevice || !ppMesh) return report_invalid_call(fn, "NULL pDevice or ppMesh");
    if (!(InnerRadius >= 0.0f) || !(OuterRadius >= 0.0f))
        return report_invalid_call(fn, "InnerRadius or OuterRadius is negative");
    if (Sides < 3 || Rings < 3) return report_invalid_call(fn, "fewer than 3 Sides or Rings");
    const uint64_t nv = uint64_t(Sides) * Rings;
    HRESULT hr = check_size(fn, nv, 2 * nv);
    if (FAILED(hr)) return hr;
    // Rings around z (clockwise seen from +z, from +x); sides around each ring's tube.
    const float phi_step = D3DX_PI / float(Sides) * 2.0f;
    const float theta_step = D3DX_PI / float(Rings) * -2.0f;
    Shape s;
    float theta = 0.0f;
    for (UINT r = 0; r < Rings; ++r) {
        const float ct = float(std::cos(double(theta))), st = float(std::sin(double(theta)));
        float phi = 0.0f;
        for (UINT k = 0; k < Sides; ++k) {
            const float cp = float(std::cos(double(phi))), sp = float(std::sin(double(phi)));
            const float d = InnerRadius * cp + OuterRadius;
            s.vertex(d * ct, d * st, InnerRadius * sp, cp * ct, cp * st, sp);
            phi += phi_step;
        }
        theta += theta_step;
    }
    // Two faces per (ring, side): face 2q and 2q + 1 of quad q = r * Sides + k;
    // the last ring closes onto the first.
    const DWORD nf = DWORD(2 * nv), sides = Sides;
    DWORD f = 0;
    for (; f < nf - sides * 2; ++f) {
        const DWORD q = f / 2;
        s.face(f % 2 ? q + sides : q, (q + 1) % sides ? q + 1 : q + 1 - sides,
               (f + 1) % (sides * 2) ? (f + 1) / 2 + sides : (f + 1) / 2);
    }
    for (DWORD j = 0; f < nf; ++f, ++j) {
        const DWORD q = f / 2;
        s.face(f % 2 ? j / 2 : q, (q + 1) % sides ? q + 1 : q + 1 - sides, f == nf - 1 ? 0 : (j + 1) / 2);
    }
    return finish(fn, pDevice, s, ppMesh, ppAdjacency);
}

extern "C" HRESULT WINAPI D3DXCreateTextA(LPDIRECT3DDEVICE8, HDC, LPCSTR, FLOAT, FLOAT, LPD3DXMESH *, LPD3DXBUFFER *,
                                          LPGLYPHMETRICSFLOAT)
{
    return report_unsupported("D3DXCreateTextA", "text meshes (they outline a GDI font on an HDC)", E_NOTIMPL);
}

extern "C" HRESULT WINAPI D3DXCreateTextW(LPDIRECT3DDEVICE8, HDC, LPCWSTR, FLOAT, FLOAT, LPD3DXMESH *, LPD3DXBUFFER *,
                                          LPGLYPHMETRICSFLOAT)
{
    return report_unsupported("D3DXCreateTextW", "text meshes (they outline a GDI font on an HDC)", E_NOTIMPL);
}
