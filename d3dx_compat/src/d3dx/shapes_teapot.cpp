// D3DXCreateTeapot (d3dx8shape.h): the Utah teapot from Martin Newell's 32
// bicubic Bezier patches (306 control points, 1975; public domain data).
//
// WHAT IT DOES: every patch is evaluated on a 7 x 7 grid of (u, v) (6 x 6
// quads, two faces each), so the mesh has 32 * 49 = 1568 vertices (patch
// seams are not welded) and 32 * 72 = 2304 faces. Newell's z-up data is turned
// y-up (x, z, y) and shifted so that the body's height is centred on y = 0;
// units are Newell's (the body's radius is 2). Normals are the patches'
// analytic normals (at a collapsed patch corner, the normal just inside the
// patch), oriented outward; faces are clockwise seen from outside, as D3D's
// front faces.
// DOES NOT: reproduce native D3DX's teapot vertex for vertex: native's
// tessellation (counts, order, scale) is not documented and no reference data
// of it was available, so the counts and positions differ from native's.
#include <cmath>
#include <vector>

#include "d3dx/mesh.h"
#include "d3dx8shape.h"
#include "device/diagnostics.h"

using namespace d3dx_compat;

namespace {

const unsigned short kPatches[32][16] = {
    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15},
    {3, 16, 17, 18, 7, 19, 20, 21, 11, 22, 23, 24, 15, 25, 26, 27},
    {18, 28, 29, 30, 21, 31, 32, 33, 24, 34, 35, 36, 27, 37, 38, 39},
    {30, 40, 41, 0, 33, 42, 43, 4, 36, 44, 45, 8, 39, 46, 47, 12},
    {12, 13, 14, 15, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59},
    {15, 25, 26, 27, 51, 60, 61, 62, 55, 63, 64, 65, 59, 66, 67, 68},
    {27, 37, 38, 39, 62, 69, 70, 71, 65, 72, 73, 74, 68, 75, 76, 77},
    {39, 46, 47, 12, 71, 78, 79, 48, 74, 80, 81, 52, 77, 82, 83, 56},
    {56, 57, 58, 59, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95},
    {59, 66, 67, 68, 87, 96, 97, 98, 91, 99, 100, 101, 95, 102, 103, 104},
    {68, 75, 76, 77, 98, 105, 106, 107, 101, 108, 109, 110, 104, 111, 112, 113},
    {77, 82, 83, 56, 107, 114, 115, 84, 110, 116, 117, 88, 113, 118, 119, 92},
    {120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135},
    {123, 136, 137, 120, 127, 138, 139, 124, 131, 140, 141, 128, 135, 142, 143, 132},
    {132, 133, 134, 135, 144, 145, 146, 147, 148, 149, 150, 151, 68, 152, 153, 154},
    {135, 142, 143, 132, 147, 155, 156, 144, 151, 157, 158, 148, 154, 159, 160, 68},
    {161, 162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176},
    {164, 177, 178, 161, 168, 179, 180, 165, 172, 181, 182, 169, 176, 183, 184, 173},
    {173, 174, 175, 176, 185, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196},
    {176, 183, 184, 173, 188, 197, 198, 185, 192, 199, 200, 189, 196, 201, 202, 193},
    {203, 203, 203, 203, 206, 207, 208, 209, 210, 210, 210, 210, 211, 212, 213, 214},
    {203, 203, 203, 203, 209, 216, 217, 218, 210, 210, 210, 210, 214, 219, 220, 221},
    {203, 203, 203, 203, 218, 223, 224, 225, 210, 210, 210, 210, 221, 226, 227, 228},
    {203, 203, 203, 203, 225, 229, 230, 206, 210, 210, 210, 210, 228, 231, 232, 211},
    {211, 212, 213, 214, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244},
    {214, 219, 220, 221, 236, 245, 246, 247, 240, 248, 249, 250, 244, 251, 252, 253},
    {221, 226, 227, 228, 247, 254, 255, 256, 250, 257, 258, 259, 253, 260, 261, 262},
    {228, 231, 232, 211, 256, 263, 264, 233, 259, 265, 266, 237, 262, 267, 268, 241},
    {269, 269, 269, 269, 278, 279, 280, 281, 274, 275, 276, 277, 270, 271, 272, 273},
    {269, 269, 269, 269, 281, 288, 289, 290, 277, 285, 286, 287, 273, 282, 283, 284},
    {269, 269, 269, 269, 290, 297, 298, 299, 287, 294, 295, 296, 284, 291, 292, 293},
    {269, 269, 269, 269, 299, 304, 305, 278, 296, 302, 303, 274, 293, 300, 301, 270}};

const float kPoints[306][3] = {{1.4f, 0.0f, 2.4f},
                               {1.4f, -0.784f, 2.4f},
                               {0.784f, -1.4f, 2.4f},
                               {0.0f, -1.4f, 2.4f},
                               {1.3375f, 0.0f, 2.53125f},
                               {1.3375f, -0.749f, 2.53125f},
                               {0.749f, -1.3375f, 2.53125f},
                               {0.0f, -1.3375f, 2.53125f},
                               {1.4375f, 0.0f, 2.53125f},
                               {1.4375f, -0.805f, 2.53125f},
                               {0.805f, -1.4375f, 2.53125f},
                               {0.0f, -1.4375f, 2.53125f},
                               {1.5f, 0.0f, 2.4f},
                               {1.5f, -0.84f, 2.4f},
                               {0.84f, -1.5f, 2.4f},
                               {0.0f, -1.5f, 2.4f},
                               {-0.784f, -1.4f, 2.4f},
                               {-1.4f, -0.784f, 2.4f},
                               {-1.4f, 0.0f, 2.4f},
                               {-0.749f, -1.3375f, 2.53125f},
                               {-1.3375f, -0.749f, 2.53125f},
                               {-1.3375f, 0.0f, 2.53125f},
                               {-0.805f, -1.4375f, 2.53125f},
                               {-1.4375f, -0.805f, 2.53125f},
                               {-1.4375f, 0.0f, 2.53125f},
                               {-0.84f, -1.5f, 2.4f},
                               {-1.5f, -0.84f, 2.4f},
                               {-1.5f, 0.0f, 2.4f},
                               {-1.4f, 0.784f, 2.4f},
                               {-0.784f, 1.4f, 2.4f},
                               {0.0f, 1.4f, 2.4f},
                               {-1.3375f, 0.749f, 2.53125f},
                               {-0.749f, 1.3375f, 2.53125f},
                               {0.0f, 1.3375f, 2.53125f},
                               {-1.4375f, 0.805f, 2.53125f},
                               {-0.805f, 1.4375f, 2.53125f},
                               {0.0f, 1.4375f, 2.53125f},
                               {-1.5f, 0.84f, 2.4f},
                               {-0.84f, 1.5f, 2.4f},
                               {0.0f, 1.5f, 2.4f},
                               {0.784f, 1.4f, 2.4f},
                               {1.4f, 0.784f, 2.4f},
                               {0.749f, 1.3375f, 2.53125f},
                               {1.3375f, 0.749f, 2.53125f},
                               {0.805f, 1.4375f, 2.53125f},
                               {1.4375f, 0.805f, 2.53125f},
                               {0.84f, 1.5f, 2.4f},
                               {1.5f, 0.84f, 2.4f},
                               {1.75f, 0.0f, 1.875f},
                               {1.75f, -0.98f, 1.875f},
                               {0.98f, -1.75f, 1.875f},
                               {0.0f, -1.75f, 1.875f},
                               {2.0f, 0.0f, 1.35f},
                               {2.0f, -1.12f, 1.35f},
                               {1.12f, -2.0f, 1.35f},
                               {0.0f, -2.0f, 1.35f},
                               {2.0f, 0.0f, 0.9f},
                               {2.0f, -1.12f, 0.9f},
                               {1.12f, -2.0f, 0.9f},
                               {0.0f, -2.0f, 0.9f},
                               {-0.98f, -1.75f, 1.875f},
                               {-1.75f, -0.98f, 1.875f},
                               {-1.75f, 0.0f, 1.875f},
                               {-1.12f, -2.0f, 1.35f},
                               {-2.0f, -1.12f, 1.35f},
                               {-2.0f, 0.0f, 1.35f},
                               {-1.12f, -2.0f, 0.9f},
                               {-2.0f, -1.12f, 0.9f},
                               {-2.0f, 0.0f, 0.9f},
                               {-1.75f, 0.98f, 1.875f},
                               {-0.98f, 1.75f, 1.875f},
                               {0.0f, 1.75f, 1.875f},
                               {-2.0f, 1.12f, 1.35f},
                               {-1.12f, 2.0f, 1.35f},
                               {0.0f, 2.0f, 1.35f},
                               {-2.0f, 1.12f, 0.9f},
                               {-1.12f, 2.0f, 0.9f},
                               {0.0f, 2.0f, 0.9f},
                               {0.98f, 1.75f, 1.875f},
                               {1.75f, 0.98f, 1.875f},
                               {1.12f, 2.0f, 1.35f},
                               {2.0f, 1.12f, 1.35f},
                               {1.12f, 2.0f, 0.9f},
                               {2.0f, 1.12f, 0.9f},
                               {2.0f, 0.0f, 0.45f},
                               {2.0f, -1.12f, 0.45f},
                               {1.12f, -2.0f, 0.45f},
                               {0.0f, -2.0f, 0.45f},
                               {1.5f, 0.0f, 0.225f},
                               {1.5f, -0.84f, 0.225f},
                               {0.84f, -1.5f, 0.225f},
                               {0.0f, -1.5f, 0.225f},
                               {1.5f, 0.0f, 0.15f},
                               {1.5f, -0.84f, 0.15f},
                               {0.84f, -1.5f, 0.15f},
                               {0.0f, -1.5f, 0.15f},
                               {-1.12f, -2.0f, 0.45f},
                               {-2.0f, -1.12f, 0.45f},
                               {-2.0f, 0.0f, 0.45f},
                               {-0.84f, -1.5f, 0.225f},
                               {-1.5f, -0.84f, 0.225f},
                               {-1.5f, 0.0f, 0.225f},
                               {-0.84f, -1.5f, 0.15f},
                               {-1.5f, -0.84f, 0.15f},
                               {-1.5f, 0.0f, 0.15f},
                               {-2.0f, 1.12f, 0.45f},
                               {-1.12f, 2.0f, 0.45f},
                               {0.0f, 2.0f, 0.45f},
                               {-1.5f, 0.84f, 0.225f},
                               {-0.84f, 1.5f, 0.225f},
                               {0.0f, 1.5f, 0.225f},
                               {-1.5f, 0.84f, 0.15f},
                               {-0.84f, 1.5f, 0.15f},
                               {0.0f, 1.5f, 0.15f},
                               {1.12f, 2.0f, 0.45f},
                               {2.0f, 1.12f, 0.45f},
                               {0.84f, 1.5f, 0.225f},
                               {1.5f, 0.84f, 0.225f},
                               {0.84f, 1.5f, 0.15f},
                               {1.5f, 0.84f, 0.15f},
                               {-1.6f, 0.0f, 2.025f},
                               {-1.6f, -0.3f, 2.025f},
                               {-1.5f, -0.3f, 2.25f},
                               {-1.5f, 0.0f, 2.25f},
                               {-2.3f, 0.0f, 2.025f},
                               {-2.3f, -0.3f, 2.025f},
                               {-2.5f, -0.3f, 2.25f},
                               {-2.5f, 0.0f, 2.25f},
                               {-2.7f, 0.0f, 2.025f},
                               {-2.7f, -0.3f, 2.025f},
                               {-3.0f, -0.3f, 2.25f},
                               {-3.0f, 0.0f, 2.25f},
                               {-2.7f, 0.0f, 1.8f},
                               {-2.7f, -0.3f, 1.8f},
                               {-3.0f, -0.3f, 1.8f},
                               {-3.0f, 0.0f, 1.8f},
                               {-1.5f, 0.3f, 2.25f},
                               {-1.6f, 0.3f, 2.025f},
                               {-2.5f, 0.3f, 2.25f},
                               {-2.3f, 0.3f, 2.025f},
                               {-3.0f, 0.3f, 2.25f},
                               {-2.7f, 0.3f, 2.025f},
                               {-3.0f, 0.3f, 1.8f},
                               {-2.7f, 0.3f, 1.8f},
                               {-2.7f, 0.0f, 1.575f},
                               {-2.7f, -0.3f, 1.575f},
                               {-3.0f, -0.3f, 1.35f},
                               {-3.0f, 0.0f, 1.35f},
                               {-2.5f, 0.0f, 1.125f},
                               {-2.5f, -0.3f, 1.125f},
                               {-2.65f, -0.3f, 0.9375f},
                               {-2.65f, 0.0f, 0.9375f},
                               {-2.0f, -0.3f, 0.9f},
                               {-1.9f, -0.3f, 0.6f},
                               {-1.9f, 0.0f, 0.6f},
                               {-3.0f, 0.3f, 1.35f},
                               {-2.7f, 0.3f, 1.575f},
                               {-2.65f, 0.3f, 0.9375f},
                               {-2.5f, 0.3f, 1.125f},
                               {-1.9f, 0.3f, 0.6f},
                               {-2.0f, 0.3f, 0.9f},
                               {1.7f, 0.0f, 1.425f},
                               {1.7f, -0.66f, 1.425f},
                               {1.7f, -0.66f, 0.6f},
                               {1.7f, 0.0f, 0.6f},
                               {2.6f, 0.0f, 1.425f},
                               {2.6f, -0.66f, 1.425f},
                               {3.1f, -0.66f, 0.825f},
                               {3.1f, 0.0f, 0.825f},
                               {2.3f, 0.0f, 2.1f},
                               {2.3f, -0.25f, 2.1f},
                               {2.4f, -0.25f, 2.025f},
                               {2.4f, 0.0f, 2.025f},
                               {2.7f, 0.0f, 2.4f},
                               {2.7f, -0.25f, 2.4f},
                               {3.3f, -0.25f, 2.4f},
                               {3.3f, 0.0f, 2.4f},
                               {1.7f, 0.66f, 0.6f},
                               {1.7f, 0.66f, 1.425f},
                               {3.1f, 0.66f, 0.825f},
                               {2.6f, 0.66f, 1.425f},
                               {2.4f, 0.25f, 2.025f},
                               {2.3f, 0.25f, 2.1f},
                               {3.3f, 0.25f, 2.4f},
                               {2.7f, 0.25f, 2.4f},
                               {2.8f, 0.0f, 2.475f},
                               {2.8f, -0.25f, 2.475f},
                               {3.525f, -0.25f, 2.49375f},
                               {3.525f, 0.0f, 2.49375f},
                               {2.9f, 0.0f, 2.475f},
                               {2.9f, -0.15f, 2.475f},
                               {3.45f, -0.15f, 2.5125f},
                               {3.45f, 0.0f, 2.5125f},
                               {2.8f, 0.0f, 2.4f},
                               {2.8f, -0.15f, 2.4f},
                               {3.2f, -0.15f, 2.4f},
                               {3.2f, 0.0f, 2.4f},
                               {3.525f, 0.25f, 2.49375f},
                               {2.8f, 0.25f, 2.475f},
                               {3.45f, 0.15f, 2.5125f},
                               {2.9f, 0.15f, 2.475f},
                               {3.2f, 0.15f, 2.4f},
                               {2.8f, 0.15f, 2.4f},
                               {0.0f, 0.0f, 3.15f},
                               {0.0f, -0.002f, 3.15f},
                               {0.002f, 0.0f, 3.15f},
                               {0.8f, 0.0f, 3.15f},
                               {0.8f, -0.45f, 3.15f},
                               {0.45f, -0.8f, 3.15f},
                               {0.0f, -0.8f, 3.15f},
                               {0.0f, 0.0f, 2.85f},
                               {0.2f, 0.0f, 2.7f},
                               {0.2f, -0.112f, 2.7f},
                               {0.112f, -0.2f, 2.7f},
                               {0.0f, -0.2f, 2.7f},
                               {-0.002f, 0.0f, 3.15f},
                               {-0.45f, -0.8f, 3.15f},
                               {-0.8f, -0.45f, 3.15f},
                               {-0.8f, 0.0f, 3.15f},
                               {-0.112f, -0.2f, 2.7f},
                               {-0.2f, -0.112f, 2.7f},
                               {-0.2f, 0.0f, 2.7f},
                               {0.0f, 0.002f, 3.15f},
                               {-0.8f, 0.45f, 3.15f},
                               {-0.45f, 0.8f, 3.15f},
                               {0.0f, 0.8f, 3.15f},
                               {-0.2f, 0.112f, 2.7f},
                               {-0.112f, 0.2f, 2.7f},
                               {0.0f, 0.2f, 2.7f},
                               {0.45f, 0.8f, 3.15f},
                               {0.8f, 0.45f, 3.15f},
                               {0.112f, 0.2f, 2.7f},
                               {0.2f, 0.112f, 2.7f},
                               {0.4f, 0.0f, 2.55f},
                               {0.4f, -0.224f, 2.55f},
                               {0.224f, -0.4f, 2.55f},
                               {0.0f, -0.4f, 2.55f},
                               {1.3f, 0.0f, 2.55f},
                               {1.3f, -0.728f, 2.55f},
                               {0.728f, -1.3f, 2.55f},
                               {0.0f, -1.3f, 2.55f},
                               {1.3f, 0.0f, 2.4f},
                               {1.3f, -0.728f, 2.4f},
                               {0.728f, -1.3f, 2.4f},
                               {0.0f, -1.3f, 2.4f},
                               {-0.224f, -0.4f, 2.55f},
                               {-0.4f, -0.224f, 2.55f},
                               {-0.4f, 0.0f, 2.55f},
                               {-0.728f, -1.3f, 2.55f},
                               {-1.3f, -0.728f, 2.55f},
                               {-1.3f, 0.0f, 2.55f},
                               {-0.728f, -1.3f, 2.4f},
                               {-1.3f, -0.728f, 2.4f},
                               {-1.3f, 0.0f, 2.4f},
                               {-0.4f, 0.224f, 2.55f},
                               {-0.224f, 0.4f, 2.55f},
                               {0.0f, 0.4f, 2.55f},
                               {-1.3f, 0.728f, 2.55f},
                               {-0.728f, 1.3f, 2.55f},
                               {0.0f, 1.3f, 2.55f},
                               {-1.3f, 0.728f, 2.4f},
                               {-0.728f, 1.3f, 2.4f},
                               {0.0f, 1.3f, 2.4f},
                               {0.224f, 0.4f, 2.55f},
                               {0.4f, 0.224f, 2.55f},
                               {0.728f, 1.3f, 2.55f},
                               {1.3f, 0.728f, 2.55f},
                               {0.728f, 1.3f, 2.4f},
                               {1.3f, 0.728f, 2.4f},
                               {0.0f, 0.0f, 0.0f},
                               {1.5f, 0.0f, 0.15f},
                               {1.5f, 0.84f, 0.15f},
                               {0.84f, 1.5f, 0.15f},
                               {0.0f, 1.5f, 0.15f},
                               {1.5f, 0.0f, 0.075f},
                               {1.5f, 0.84f, 0.075f},
                               {0.84f, 1.5f, 0.075f},
                               {0.0f, 1.5f, 0.075f},
                               {1.425f, 0.0f, 0.0f},
                               {1.425f, 0.798f, 0.0f},
                               {0.798f, 1.425f, 0.0f},
                               {0.0f, 1.425f, 0.0f},
                               {-0.84f, 1.5f, 0.15f},
                               {-1.5f, 0.84f, 0.15f},
                               {-1.5f, 0.0f, 0.15f},
                               {-0.84f, 1.5f, 0.075f},
                               {-1.5f, 0.84f, 0.075f},
                               {-1.5f, 0.0f, 0.075f},
                               {-0.798f, 1.425f, 0.0f},
                               {-1.425f, 0.798f, 0.0f},
                               {-1.425f, 0.0f, 0.0f},
                               {-1.5f, -0.84f, 0.15f},
                               {-0.84f, -1.5f, 0.15f},
                               {0.0f, -1.5f, 0.15f},
                               {-1.5f, -0.84f, 0.075f},
                               {-0.84f, -1.5f, 0.075f},
                               {0.0f, -1.5f, 0.075f},
                               {-1.425f, -0.798f, 0.0f},
                               {-0.798f, -1.425f, 0.0f},
                               {0.0f, -1.425f, 0.0f},
                               {0.84f, -1.5f, 0.15f},
                               {1.5f, -0.84f, 0.15f},
                               {0.84f, -1.5f, 0.075f},
                               {1.5f, -0.84f, 0.075f},
                               {0.798f, -1.425f, 0.0f},
                               {1.425f, -0.798f, 0.0f}};

constexpr int kSteps = 6; // quads per patch side

struct P3 {
    double x, y, z;
};
P3 operator+(P3 a, P3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
P3 operator*(double s, P3 a) { return {s * a.x, s * a.y, s * a.z}; }
P3 cross(P3 a, P3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double length(P3 a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }

void bernstein(double t, double b[4], double d[4])
{
    const double s = 1.0 - t;
    b[0] = s * s * s, b[1] = 3 * t * s * s, b[2] = 3 * t * t * s, b[3] = t * t * t;
    d[0] = -3 * s * s, d[1] = 3 * s * s - 6 * t * s, d[2] = 6 * t * s - 3 * t * t, d[3] = 3 * t * t;
}

// Control point (row r, column c) of a patch in D3D's y-up frame.
P3 control(int patch, int r, int c)
{
    const float *p = kPoints[kPatches[patch][r * 4 + c]];
    return {p[0], p[2] - 1.575, p[1]}; // (x, z, y): y up, height centred
}

// Position and (unnormalized) u x v normal of a patch at (u, v).
void evaluate(int patch, double u, double v, P3 *pos, P3 *normal)
{
    double bu[4], du[4], bv[4], dv[4];
    bernstein(u, bu, du);
    bernstein(v, bv, dv);
    P3 p{0, 0, 0}, pu{0, 0, 0}, pv{0, 0, 0};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            const P3 q = control(patch, r, c);
            p = p + (bu[r] * bv[c]) * q;
            pu = pu + (du[r] * bv[c]) * q;
            pv = pv + (bu[r] * dv[c]) * q;
        }
    *pos = p;
    *normal = cross(pu, pv);
}

} // namespace

extern "C" HRESULT WINAPI D3DXCreateTeapot(LPDIRECT3DDEVICE8 pDevice, LPD3DXMESH *ppMesh, LPD3DXBUFFER *ppAdjacency)
{
    static const char *const fn = "D3DXCreateTeapot";
    if (!pDevice || !ppMesh) return report_invalid_call(fn, "NULL pDevice or ppMesh");
    constexpr int n = kSteps + 1;
    std::vector<float> vertices;
    std::vector<DWORD> indices;
    vertices.reserve(32 * n * n * 6);
    // Newell's patches are consistently oriented; in this (y-up) frame u x v points outward.
    const double outward = 1.0;
    for (int patch = 0; patch < 32; ++patch) {
        const DWORD base = DWORD(vertices.size() / 6);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const double u = double(i) / kSteps, v = double(j) / kSteps;
                P3 p, nrm;
                evaluate(patch, u, v, &p, &nrm);
                if (length(nrm) < 1e-9) {
                    // A collapsed corner (lid knob, bottom centre): the normal just inside the patch.
                    P3 q;
                    evaluate(patch, u + (u < 0.5 ? 1e-4 : -1e-4), v + (v < 0.5 ? 1e-4 : -1e-4), &q, &nrm);
                }
                const double l = length(nrm);
                const P3 un = l > 0 ? (outward / l) * nrm : P3{0, 0, 0};
                const float vtx[6] = {float(p.x), float(p.y), float(p.z), float(un.x), float(un.y), float(un.z)};
                vertices.insert(vertices.end(), vtx, vtx + 6);
            }
        for (int i = 0; i < kSteps; ++i)
            for (int j = 0; j < kSteps; ++j) {
                const DWORD a = base + i * n + j, b = a + n, c = a + 1, d = b + 1;
                // b is the next u, c the next v: cross(b - a, c - a) ~ u x v, outward.
                indices.insert(indices.end(), {a, b, c, c, b, d});
            }
    }
    Mesh *m = nullptr;
    HRESULT hr = Mesh::create(fn, DWORD(indices.size() / 3), DWORD(vertices.size() / 6), D3DXMESH_MANAGED,
                              D3DFVF_XYZ | D3DFVF_NORMAL, pDevice, nullptr, &m);
    if (FAILED(hr)) return hr;
    hr = m->write_vertices(fn, reinterpret_cast<const BYTE *>(vertices.data()), vertices.size() * sizeof(float));
    if (SUCCEEDED(hr)) hr = m->write_indices(fn, indices);
    ID3DXBuffer *adjacency = nullptr;
    if (SUCCEEDED(hr) && ppAdjacency) {
        hr = create_buffer(DWORD(indices.size() * sizeof(DWORD)), &adjacency);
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
