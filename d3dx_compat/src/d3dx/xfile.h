// xfile.h - internal, GL-free: DirectX .x files (the "xof" format) in text,
// binary and MSZIP-compressed form, and the mesh that D3DXLoadMeshFromX builds
// from one. Used by the d3dx8mesh.h functions (D3DXLoadMeshFromX,
// D3DXLoadMeshFromXInMemory, D3DXSaveMeshToX), the unit tests and the fuzzer.
//
// Two layers:
//  1. parse_xfile(): the generic format. The 16-byte header ("xof 0302txt 0032",
//     0303, "bin ", "tzip", "bzip", float size 0032/0064), the standard templates
//     (rmxftmpl: Mesh, MeshNormals, Material, Frame, ...) plus every template the
//     file declares, comments (// and #), data objects with nested children and
//     references ({ name }), parsed member by member against their template.
//  2. build_mesh(): D3DXLoadMeshFromX's semantics over the parsed document (see
//     docs/xfile.md): every Mesh reachable from the top level or through the
//     Frame hierarchy merged into one, each with its FrameTransformMatrix chain
//     applied; polygons triangulated as fans; MeshNormals' own face indices
//     (one vertex per position/normal pair); MeshTextureCoords; MeshVertexColors;
//     MeshMaterialList -> attribute ids (faces stably sorted by attribute within
//     each mesh); Material -> D3DXMATERIAL; TextureFilename.
//
// Bad input never crashes, leaks or allocates beyond a bound proportional to the
// input: every count is checked against the bytes left before anything is
// reserved, nesting is limited (kMaxDepth), references are expanded within an
// output budget, and every failure is a one-line message naming the source, the
// line (text) or byte offset (binary; of the decompressed stream for tzip/bzip)
// and the problem.
#ifndef D3DX_COMPAT_SRC_D3DX_XFILE_H
#define D3DX_COMPAT_SRC_D3DX_XFILE_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace d3dx_compat {
namespace xfile {

// Outcome: Ok; BadData (malformed or unsupported content, D3DXERR_INVALIDDATA);
// NoMesh (a well-formed file without any mesh with vertices: native returns E_FAIL).
struct Status {
    enum Code { Ok, BadData, NoMesh } code = Ok;
    std::string message;
    bool ok() const { return code == Ok; }
};

// Deepest nesting of data objects (and of references followed from frames) and
// of template members; deeper input is BadData.
constexpr int kMaxDepth = 128;

struct Guid {
    uint32_t d1 = 0;
    uint16_t d2 = 0, d3 = 0;
    uint8_t d4[8] = {};
    bool operator==(const Guid &o) const;
    bool operator!=(const Guid &o) const { return !(*this == o); }
    bool is_null() const;
};

enum class Encoding { Text, Binary };

// ---- Layer 1: the parsed document ----------------------------------------

enum class Prim : uint8_t { Word, Dword, Float, Double, Char, Uchar, Sword, Sdword, String, Struct };

struct Dim {
    uint32_t constant = 0; // used when member < 0
    int member = -1;       // index of an earlier scalar member of the same template
};

struct Member {
    Prim type = Prim::Dword;
    int tmpl = -1; // Prim::Struct: index into Document::templates
    std::string name;
    std::vector<Dim> dims; // empty: a single value
};

struct Template {
    std::string name;
    Guid guid;
    std::vector<Member> members;
    enum Openness { Closed, Open, Restricted } openness = Closed;
    std::vector<std::string> allowed; // Restricted: the child template names
    size_t min_words = 0;             // scalars one instance needs at least
};

struct Object;

// A child of a data object: a nested object or a reference to a named one
// (resolved to `object` once the whole file is read).
struct Child {
    int object = -1;
    bool reference = false;
};

struct Object {
    int tmpl = -1;
    std::string name;
    Guid guid;
    // Every scalar member in declaration order, one 32-bit word each: integers
    // as uint32 (signed ones two's complement), FLOAT and DOUBLE as float32
    // bits; a STRING member is the index of its text in `strings`.
    std::vector<uint32_t> words;
    std::vector<std::string> strings;
    std::vector<Child> children;
    uint64_t where = 0; // line (text) or byte offset (binary) of its start
};

struct Document {
    Encoding encoding = Encoding::Text;
    bool compressed = false;
    unsigned float_bits = 32;
    unsigned version = 302; // 302 or 303
    std::string source;     // shown in messages
    std::vector<Template> templates;
    std::vector<Object> objects; // every object; top-level ones in `top`
    std::vector<int> top;
    int find_template(const std::string &name) const; // -1 when unknown
    std::string where(uint64_t w) const;              // "line N" or "byte N"
};

// Parses `size` bytes. `source` names the input in messages (a path, or
// "<memory>"). On failure `doc` is left empty.
Status parse_xfile(const void *data, size_t size, const std::string &source, Document *doc);

// The standard templates every document starts with (rmxftmpl.x: Header,
// Vector, Mesh, MeshNormals, Material, Frame, AnimationSet, ..., and the DX8
// skinning templates XSkinMeshHeader, VertexDuplicationIndices, SkinWeights).
const std::vector<Template> &standard_templates();

// The standard templates' GUIDs (rmxfguid.h).
extern const Guid kTidMesh, kTidMeshNormals, kTidMeshTextureCoords, kTidMeshVertexColors, kTidMeshMaterialList,
    kTidMaterial, kTidTextureFilename, kTidFrame, kTidFrameTransformMatrix;

// ---- Layer 2: the merged mesh ----------------------------------------------

// D3DFVF bits used here (d3d8types.h values).
constexpr uint32_t kFvfXyz = 0x002, kFvfNormal = 0x010, kFvfDiffuse = 0x040, kFvfTex1 = 0x100;

// A D3DXMATERIAL's contents: D3DMATERIAL8 order (Diffuse, Ambient, Specular,
// Emissive as r,g,b,a; Power) and the texture file name.
struct Material {
    float diffuse[4] = {};
    float ambient[4] = {};
    float specular[4] = {};
    float emissive[4] = {};
    float power = 0.0f;
    bool has_texture = false;
    std::string texture;
};

// The default material native D3DX returns for a mesh without materials:
// Diffuse and Specular (0.5, 0.5, 0.5, 0), the rest 0.
Material default_material();

struct MeshData {
    uint32_t fvf = kFvfXyz;           // XYZ | NORMAL? | DIFFUSE? | TEX1?
    std::vector<float> positions;     // 3 per vertex
    std::vector<float> normals;       // 3 per vertex when fvf & NORMAL
    std::vector<uint32_t> colors;     // D3DCOLOR per vertex when fvf & DIFFUSE
    std::vector<float> texcoords;     // 2 per vertex when fvf & TEX1
    std::vector<uint32_t> indices;    // 3 per triangle
    std::vector<uint32_t> attributes; // per triangle
    std::vector<Material> materials;  // at least one (default_material())
    // Per source mesh, in merge order: its first triangle and first vertex.
    std::vector<uint32_t> part_first_face, part_first_vertex;
    // Per part, for callers that need the hierarchy D3DXLoadMeshFromX flattens
    // (the sample's scene loader finds its mirror by name): the Mesh object
    // (index into Document::objects), the names of the frames it sits in
    // (outermost first) and its FrameTransformMatrix chain (world = local * m,
    // row vectors; identity at the top level).
    std::vector<int> part_object;
    std::vector<std::vector<std::string>> part_frames;
    std::vector<std::array<float, 16>> part_transform;
    size_t num_vertices() const { return positions.size() / 3; }
    size_t num_faces() const { return indices.size() / 3; }
};

// D3DXLoadMeshFromX's mesh from a parsed document. NoMesh when the document
// holds no mesh with vertices.
Status build_mesh(const Document &doc, MeshData *out);

// parse_xfile + build_mesh.
Status load_mesh(const void *data, size_t size, const std::string &source, MeshData *out);

// ---- Writing ------------------------------------------------------------------

enum class SaveFormat { Text, Binary, CompressedText, CompressedBinary };

// Serialises `mesh` (positions, normals/colors/texcoords as its fvf says,
// triangles, attributes, materials) as one Mesh with MeshNormals (one normal
// per vertex), MeshTextureCoords, MeshVertexColors and MeshMaterialList, after
// the declarations of the templates it uses. Loading the result gives the same
// vertices, triangles (sorted by attribute) and materials (Ambient excepted:
// the format has none). BadData when the mesh is inconsistent (an index or
// attribute out of range, array sizes that do not match the fvf).
Status write_mesh(const MeshData &mesh, SaveFormat format, std::vector<uint8_t> *out);

// MSZIP framing used by tzip/bzip: `payload` (the bytes after the 16-byte
// header) -> DWORD total size (header included) + blocks of at most 32 KiB,
// each "CK" + raw deflate with the previous block as dictionary.
Status mszip_compress(const uint8_t *payload, size_t size, std::vector<uint8_t> *out);

} // namespace xfile
} // namespace d3dx_compat

#endif
