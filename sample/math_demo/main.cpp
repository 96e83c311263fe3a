// math_demo: the VCP article's steps 2-4 in numbers, for one mirror and one camera.
// The interim "main job" until sample/vcp_mirror renders the whole scene.
//
//   math_demo [--camera X Y Z] [--help]
//
// Step 2: the mirror's reflection matrix (D3DXMatrixReflect of its plane).
// Step 3: the Virtual Camera Position, the camera transformed by that matrix.
// Step 4: the camera's signed distance to the mirror; negative = behind it,
//         and a renderer would skip the reflection pass (steps 5-11).
#include <d3dx8math.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

// A 4 x 3 wall mirror in the plane z = 10, facing the camera (normal -z).
// Vertices in clockwise order as seen from the front (D3D's front-face winding).
const D3DXVECTOR3 kMirror[4] = {
    D3DXVECTOR3(-2.0f, 0.0f, 10.0f), D3DXVECTOR3(-2.0f, 3.0f, 10.0f),
    D3DXVECTOR3(2.0f, 3.0f, 10.0f), D3DXVECTOR3(2.0f, 0.0f, 10.0f)};

struct MirrorSteps {
    D3DXPLANE plane;      // unit plane through the mirror
    D3DXMATRIX reflect;   // step 2
    D3DXVECTOR3 vcp;      // step 3
    float distance;       // step 4
};

// Step 2: the reflection matrix of the mirror's plane.
void step2_reflection(MirrorSteps *s)
{
    D3DXPlaneFromPoints(&s->plane, &kMirror[0], &kMirror[1], &kMirror[2]);
    D3DXMatrixReflect(&s->reflect, &s->plane);
}

// Step 3: the VCP is the camera position transformed by the reflection matrix.
void step3_vcp(MirrorSteps *s, const D3DXVECTOR3 &camera) { D3DXVec3TransformCoord(&s->vcp, &camera, &s->reflect); }

// Step 4: perpendicular distance = (camera - mirror vertex) . unit normal.
void step4_distance(MirrorSteps *s, const D3DXVECTOR3 &camera)
{
    const D3DXVECTOR3 n(s->plane.a, s->plane.b, s->plane.c);
    const D3DXVECTOR3 rel = camera - kMirror[0];
    s->distance = D3DXVec3Dot(&rel, &n);
}

void print_matrix(const char *name, const D3DXMATRIX &m)
{
    std::printf("%s =\n", name);
    for (int r = 0; r < 4; ++r)
        std::printf("  [%9.4g %9.4g %9.4g %9.4g]\n", m.m[r][0] + 0.0f, m.m[r][1] + 0.0f, m.m[r][2] + 0.0f, m.m[r][3] + 0.0f);  // print -0 as 0
}

void usage(FILE *f)
{
    std::fprintf(f,
                 "usage: math_demo [--camera X Y Z] [--help]\n"
                 "Prints the VCP article's steps 2-4 (reflection matrix, virtual camera position,\n"
                 "distance to the mirror) for a 4x3 wall mirror in the plane z = 10.\n"
                 "  --camera X Y Z   camera position (default 1 1.5 2)\n");
}

bool parse_float(const char *s, float *out)
{
    char *end = nullptr;
    *out = std::strtof(s, &end);
    return end != s && *end == '\0';
}

}  // namespace

int main(int argc, char **argv)
{
    D3DXVECTOR3 camera(1.0f, 1.5f, 2.0f);
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return 0;
        }
        if (std::strcmp(argv[i], "--camera") == 0 && i + 3 < argc && parse_float(argv[i + 1], &camera.x) &&
            parse_float(argv[i + 2], &camera.y) && parse_float(argv[i + 3], &camera.z)) {
            i += 3;
            continue;
        }
        std::fprintf(stderr, "math_demo: unknown or incomplete argument '%s'\n", argv[i]);
        usage(stderr);
        return 2;
    }

    MirrorSteps s;
    std::printf("mirror: (%g, %g, %g) (%g, %g, %g) (%g, %g, %g) (%g, %g, %g)\n", kMirror[0].x, kMirror[0].y,
                kMirror[0].z, kMirror[1].x, kMirror[1].y, kMirror[1].z, kMirror[2].x, kMirror[2].y, kMirror[2].z,
                kMirror[3].x, kMirror[3].y, kMirror[3].z);
    std::printf("camera = (%g, %g, %g)\n\n", camera.x, camera.y, camera.z);

    step2_reflection(&s);
    std::printf("step 2: mirror plane = (%g, %g, %g, %g)  (D3DXPlaneFromPoints)\n", s.plane.a, s.plane.b, s.plane.c,
                s.plane.d);
    print_matrix("        reflection (D3DXMatrixReflect)", s.reflect);
    std::printf("        determinant = %g (a mirror flips winding)\n\n", D3DXMatrixfDeterminant(&s.reflect));

    step3_vcp(&s, camera);
    std::printf("step 3: VCP = (%g, %g, %g)\n\n", s.vcp.x, s.vcp.y, s.vcp.z);

    step4_distance(&s, camera);
    std::printf("step 4: distance to mirror = %g\n", s.distance);
    if (s.distance < 0.0f)
        std::printf("        the camera is behind the mirror: skip steps 5-11\n");
    else
        std::printf("        in front: the near plane of the reflection pass is %g from the VCP\n", s.distance);
    return 0;
}
