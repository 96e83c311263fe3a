// xfile_write.cpp - a MeshData as a .x file: text, binary, or either MSZIP
// compressed (see xfile.h).
#include "xfile.h"
#include "xfile_tokens.h"

#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstring>

namespace d3dx_compat {
namespace xfile {
namespace {

const char *prim_keyword(Prim p)
{
    switch (p) {
    case Prim::Word: return "WORD";
    case Prim::Dword: return "DWORD";
    case Prim::Float: return "FLOAT";
    case Prim::Double: return "DOUBLE";
    case Prim::Char: return "CHAR";
    case Prim::Uchar: return "UCHAR";
    case Prim::Sword: return "SWORD";
    case Prim::Sdword: return "SDWORD";
    case Prim::String: return "STRING";
    case Prim::Struct: break;
    }
    return "";
}

uint16_t prim_token(Prim p)
{
    switch (p) {
    case Prim::Word: return kTokWord;
    case Prim::Dword: return kTokDword;
    case Prim::Float: return kTokFloat;
    case Prim::Double: return kTokDouble;
    case Prim::Char: return kTokChar;
    case Prim::Uchar: return kTokUchar;
    case Prim::Sword: return kTokSword;
    case Prim::Sdword: return kTokSdword;
    case Prim::String: return kTokLpstr;
    case Prim::Struct: break;
    }
    return 0;
}

std::string guid_text(const Guid &g)
{
    char b[40];
    std::snprintf(b, sizeof b, "%08X-%04X-%04X-%02X%02X-%02X%02X%02X%02X%02X%02X", static_cast<unsigned>(g.d1), g.d2,
                  g.d3, g.d4[0], g.d4[1], g.d4[2], g.d4[3], g.d4[4], g.d4[5], g.d4[6], g.d4[7]);
    return b;
}

// Shortest text that reads back as the same float (locale-independent).
void put_float(std::string *s, float f)
{
    char b[32];
    const auto r = std::to_chars(b, b + sizeof b, f);
    s->append(b, r.ptr);
}

void put_uint(std::string *s, uint32_t v)
{
    char b[16];
    const auto r = std::to_chars(b, b + sizeof b, v);
    s->append(b, r.ptr);
}

class Bin {
public:
    std::vector<uint8_t> bytes;
    void u16(uint16_t v)
    {
        bytes.push_back(static_cast<uint8_t>(v));
        bytes.push_back(static_cast<uint8_t>(v >> 8));
    }
    void u32(uint32_t v)
    {
        for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<uint8_t>(v >> (8 * i)));
    }
    void tok(uint16_t t) { u16(t); }
    void name(const std::string &n)
    {
        tok(kTokName);
        u32(static_cast<uint32_t>(n.size()));
        bytes.insert(bytes.end(), n.begin(), n.end());
    }
    void string(const std::string &n)
    {
        tok(kTokString);
        u32(static_cast<uint32_t>(n.size()));
        bytes.insert(bytes.end(), n.begin(), n.end());
        tok(kTokSemicolon);
    }
    void guid(const Guid &g)
    {
        tok(kTokGuid);
        u32(g.d1);
        u16(g.d2);
        u16(g.d3);
        bytes.insert(bytes.end(), g.d4, g.d4 + 8);
    }
    void ints(const std::vector<uint32_t> &v)
    {
        tok(kTokIntegerList);
        u32(static_cast<uint32_t>(v.size()));
        for (uint32_t x : v) u32(x);
    }
    void floats(const float *f, size_t n)
    {
        tok(kTokFloatList);
        u32(static_cast<uint32_t>(n));
        for (size_t i = 0; i < n; ++i) {
            uint32_t w;
            std::memcpy(&w, &f[i], 4);
            u32(w);
        }
    }
};

const Template &find_std(const char *name)
{
    const std::vector<Template> &t = standard_templates();
    for (const Template &x : t)
        if (x.name == name) return x;
    std::abort(); // the names below are all standard
}

void text_template(std::string *s, const Template &t)
{
    const std::vector<Template> &all = standard_templates();
    *s += "template " + t.name + " {\n <" + guid_text(t.guid) + ">\n";
    for (const Member &m : t.members) {
        *s += " ";
        if (!m.dims.empty()) *s += "array ";
        *s += m.type == Prim::Struct ? all[m.tmpl].name : prim_keyword(m.type);
        if (!m.name.empty()) *s += " " + m.name;
        for (const Dim &d : m.dims)
            *s += "[" + (d.member >= 0 ? t.members[d.member].name : std::to_string(d.constant)) + "]";
        *s += ";\n";
    }
    if (t.openness == Template::Open) *s += " [...]\n";
    if (t.openness == Template::Restricted) {
        *s += " [";
        for (size_t i = 0; i < t.allowed.size(); ++i) *s += (i ? ", " : "") + t.allowed[i];
        *s += "]\n";
    }
    *s += "}\n\n";
}

void bin_template(Bin *b, const Template &t)
{
    const std::vector<Template> &all = standard_templates();
    b->tok(kTokTemplate);
    b->name(t.name);
    b->tok(kTokOBrace);
    b->guid(t.guid);
    for (const Member &m : t.members) {
        if (!m.dims.empty()) b->tok(kTokArray);
        if (m.type == Prim::Struct)
            b->name(all[m.tmpl].name);
        else
            b->tok(prim_token(m.type));
        if (!m.name.empty()) b->name(m.name);
        for (const Dim &d : m.dims) {
            b->tok(kTokOBracket);
            if (d.member >= 0) {
                b->name(t.members[d.member].name);
            } else {
                b->tok(kTokInteger);
                b->u32(d.constant);
            }
            b->tok(kTokCBracket);
        }
        b->tok(kTokSemicolon);
    }
    if (t.openness == Template::Open) {
        b->tok(kTokOBracket);
        for (int i = 0; i < 3; ++i) b->tok(kTokDot);
        b->tok(kTokCBracket);
    } else if (t.openness == Template::Restricted) {
        b->tok(kTokOBracket);
        for (size_t i = 0; i < t.allowed.size(); ++i) {
            if (i) b->tok(kTokComma);
            b->name(t.allowed[i]);
        }
        b->tok(kTokCBracket);
    }
    b->tok(kTokCBrace);
}

Status check(const MeshData &m)
{
    auto bad = [](const std::string &s) { return Status{Status::BadData, s}; };
    const size_t nv = m.num_vertices(), nf = m.num_faces();
    if (m.positions.size() != nv * 3 || m.indices.size() != nf * 3)
        return bad("position or index array of the wrong size");
    if ((m.fvf & kFvfNormal) && m.normals.size() != nv * 3) return bad("normal array of the wrong size");
    if ((m.fvf & kFvfDiffuse) && m.colors.size() != nv) return bad("color array of the wrong size");
    if ((m.fvf & kFvfTex1) && m.texcoords.size() != nv * 2) return bad("texture coordinate array of the wrong size");
    if (!m.attributes.empty() && m.attributes.size() != nf) return bad("attribute array of the wrong size");
    if (nv > 0xFFFFFFFFu || nf > 0x3FFFFFFFu) return bad("mesh too large for the .x format");
    for (uint32_t i : m.indices)
        if (i >= nv) return bad("index " + std::to_string(i) + " out of range (" + std::to_string(nv) + " vertices)");
    for (uint32_t a : m.attributes)
        if (!m.materials.empty() && a >= m.materials.size())
            return bad("attribute " + std::to_string(a) + " has no material (" + std::to_string(m.materials.size()) +
                       " given)");
    return Status{};
}

std::vector<uint32_t> face_list(const MeshData &m, bool with_count)
{
    std::vector<uint32_t> v;
    v.reserve(1 + m.num_faces() * 4);
    if (with_count) v.push_back(static_cast<uint32_t>(m.num_faces()));
    for (size_t f = 0; f < m.num_faces(); ++f) {
        v.push_back(3);
        for (int k = 0; k < 3; ++k) v.push_back(m.indices[f * 3 + k]);
    }
    return v;
}

void color_floats(uint32_t c, float out[4])
{
    out[0] = static_cast<float>((c >> 16) & 0xFF) / 255.0f;
    out[1] = static_cast<float>((c >> 8) & 0xFF) / 255.0f;
    out[2] = static_cast<float>(c & 0xFF) / 255.0f;
    out[3] = static_cast<float>(c >> 24) / 255.0f;
}

const char *const kUsedTemplates[] = {
    "Header",    "Vector",       "MeshFace",         "Mesh",     "MeshNormals",     "Coords2d", "MeshTextureCoords",
    "ColorRGBA", "IndexedColor", "MeshVertexColors", "ColorRGB", "TextureFilename", "Material", "MeshMaterialList"};

Status write_text(const MeshData &m, std::string *s)
{
    for (const Material &mat : m.materials)
        if (mat.has_texture && mat.texture.find('"') != std::string::npos)
            return Status{Status::BadData,
                          "texture name '" + mat.texture + "' contains '\"', which text .x files cannot hold"};
    for (const char *t : kUsedTemplates) text_template(s, find_std(t));
    *s += "Header {\n 1;\n 0;\n 1;\n}\n\n";
    const size_t nv = m.num_vertices(), nf = m.num_faces();
    auto vec_list = [&](const std::vector<float> &v, size_t n, int dim) {
        for (size_t i = 0; i < n; ++i) {
            *s += " ";
            for (int k = 0; k < dim; ++k) {
                put_float(s, v[i * dim + k]);
                *s += ";";
            }
            *s += i + 1 < n ? ",\n" : ";\n";
        }
    };
    auto faces = [&]() {
        put_uint(s, static_cast<uint32_t>(nf));
        *s += ";\n";
        for (size_t f = 0; f < nf; ++f) {
            *s += " 3;";
            for (int k = 0; k < 3; ++k) {
                put_uint(s, m.indices[f * 3 + k]);
                *s += k < 2 ? "," : ";";
            }
            *s += f + 1 < nf ? ",\n" : ";\n";
        }
        if (nf == 0) *s += ";\n";
    };
    *s += "Mesh {\n ";
    put_uint(s, static_cast<uint32_t>(nv));
    *s += ";\n";
    vec_list(m.positions, nv, 3);
    *s += " ";
    faces();
    if (m.fvf & kFvfNormal) {
        *s += "\n MeshNormals {\n ";
        put_uint(s, static_cast<uint32_t>(nv));
        *s += ";\n";
        vec_list(m.normals, nv, 3);
        *s += " ";
        faces();
        *s += " }\n";
    }
    if (m.fvf & kFvfTex1) {
        *s += "\n MeshTextureCoords {\n ";
        put_uint(s, static_cast<uint32_t>(nv));
        *s += ";\n";
        vec_list(m.texcoords, nv, 2);
        *s += " }\n";
    }
    if (m.fvf & kFvfDiffuse) {
        *s += "\n MeshVertexColors {\n ";
        put_uint(s, static_cast<uint32_t>(nv));
        *s += ";\n";
        for (size_t i = 0; i < nv; ++i) {
            float c[4];
            color_floats(m.colors[i], c);
            *s += " ";
            put_uint(s, static_cast<uint32_t>(i));
            *s += ";";
            for (float x : c) {
                put_float(s, x);
                *s += ";";
            }
            *s += i + 1 < nv ? ";,\n" : ";;\n";
        }
        *s += " }\n";
    }
    if (!m.materials.empty()) {
        *s += "\n MeshMaterialList {\n ";
        put_uint(s, static_cast<uint32_t>(m.materials.size()));
        *s += ";\n ";
        put_uint(s, static_cast<uint32_t>(nf));
        *s += ";\n";
        for (size_t f = 0; f < nf; ++f) {
            *s += " ";
            put_uint(s, m.attributes.empty() ? 0u : m.attributes[f]);
            *s += f + 1 < nf ? ",\n" : ";\n";
        }
        if (nf == 0) *s += " ;\n";
        for (const Material &mat : m.materials) {
            *s += "\n  Material {\n   ";
            for (float x : mat.diffuse) {
                put_float(s, x);
                *s += ";";
            }
            *s += ";\n   ";
            put_float(s, mat.power);
            *s += ";\n   ";
            for (int k = 0; k < 3; ++k) {
                put_float(s, mat.specular[k]);
                *s += ";";
            }
            *s += ";\n   ";
            for (int k = 0; k < 3; ++k) {
                put_float(s, mat.emissive[k]);
                *s += ";";
            }
            *s += ";\n";
            if (mat.has_texture) *s += "   TextureFilename {\n    \"" + mat.texture + "\";\n   }\n";
            *s += "  }\n";
        }
        *s += " }\n";
    }
    *s += "}\n";
    return Status{};
}

void write_binary(const MeshData &m, Bin *b)
{
    for (const char *t : kUsedTemplates) bin_template(b, find_std(t));
    b->name("Header");
    b->tok(kTokOBrace);
    b->ints({1, 0, 1});
    b->tok(kTokCBrace);
    const size_t nv = m.num_vertices();
    b->name("Mesh");
    b->tok(kTokOBrace);
    b->ints({static_cast<uint32_t>(nv)});
    b->floats(m.positions.data(), m.positions.size());
    b->ints(face_list(m, true));
    if (m.fvf & kFvfNormal) {
        b->name("MeshNormals");
        b->tok(kTokOBrace);
        b->ints({static_cast<uint32_t>(nv)});
        b->floats(m.normals.data(), m.normals.size());
        b->ints(face_list(m, true));
        b->tok(kTokCBrace);
    }
    if (m.fvf & kFvfTex1) {
        b->name("MeshTextureCoords");
        b->tok(kTokOBrace);
        b->ints({static_cast<uint32_t>(nv)});
        b->floats(m.texcoords.data(), m.texcoords.size());
        b->tok(kTokCBrace);
    }
    if (m.fvf & kFvfDiffuse) {
        b->name("MeshVertexColors");
        b->tok(kTokOBrace);
        b->ints({static_cast<uint32_t>(nv)});
        for (size_t i = 0; i < nv; ++i) {
            float c[4];
            color_floats(m.colors[i], c);
            b->ints({static_cast<uint32_t>(i)});
            b->floats(c, 4);
        }
        b->tok(kTokCBrace);
    }
    if (!m.materials.empty()) {
        b->name("MeshMaterialList");
        b->tok(kTokOBrace);
        std::vector<uint32_t> v;
        v.push_back(static_cast<uint32_t>(m.materials.size()));
        v.push_back(static_cast<uint32_t>(m.num_faces()));
        for (size_t f = 0; f < m.num_faces(); ++f) v.push_back(m.attributes.empty() ? 0u : m.attributes[f]);
        b->ints(v);
        for (const Material &mat : m.materials) {
            b->name("Material");
            b->tok(kTokOBrace);
            float f[11];
            std::memcpy(f, mat.diffuse, 16);
            f[4] = mat.power;
            std::memcpy(f + 5, mat.specular, 12);
            std::memcpy(f + 8, mat.emissive, 12);
            b->floats(f, 11);
            if (mat.has_texture) {
                b->name("TextureFilename");
                b->tok(kTokOBrace);
                b->string(mat.texture);
                b->tok(kTokCBrace);
            }
            b->tok(kTokCBrace);
        }
        b->tok(kTokCBrace);
    }
    b->tok(kTokCBrace);
}

} // namespace

Status mszip_compress(const uint8_t *payload, size_t size, std::vector<uint8_t> *out)
{
    if (size > 0xFFFFFFFFu - 16) return Status{Status::BadData, "file too large for the compressed .x format"};
    out->clear();
    const uint32_t total = static_cast<uint32_t>(size + 16);
    for (int i = 0; i < 4; ++i) out->push_back(static_cast<uint8_t>(total >> (8 * i)));
    std::vector<uint8_t> buf;
    for (size_t pos = 0; pos < size;) {
        const size_t n = std::min<size_t>(32768, size - pos);
        z_stream zs{};
        if (deflateInit2(&zs, Z_BEST_COMPRESSION, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
            return Status{Status::BadData, "zlib deflateInit2 failed"};
        if (pos > 0) {
            const size_t dict = std::min<size_t>(pos, 32768);
            deflateSetDictionary(&zs, payload + pos - dict, static_cast<uInt>(dict));
        }
        buf.resize(deflateBound(&zs, static_cast<uLong>(n)) + 16);
        zs.next_in = const_cast<Bytef *>(payload + pos);
        zs.avail_in = static_cast<uInt>(n);
        zs.next_out = buf.data();
        zs.avail_out = static_cast<uInt>(buf.size());
        const int rc = deflate(&zs, Z_FINISH);
        const size_t clen = buf.size() - zs.avail_out;
        deflateEnd(&zs);
        if (rc != Z_STREAM_END || clen + 2 > 0xFFFF) return Status{Status::BadData, "zlib deflate failed"};
        const uint16_t usize = static_cast<uint16_t>(n), csize = static_cast<uint16_t>(clen + 2);
        out->push_back(static_cast<uint8_t>(usize));
        out->push_back(static_cast<uint8_t>(usize >> 8));
        out->push_back(static_cast<uint8_t>(csize));
        out->push_back(static_cast<uint8_t>(csize >> 8));
        out->push_back('C');
        out->push_back('K');
        out->insert(out->end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(clen));
        pos += n;
    }
    return Status{};
}

Status write_mesh(const MeshData &mesh, SaveFormat format, std::vector<uint8_t> *out)
{
    out->clear();
    Status st = check(mesh);
    if (!st.ok()) return st;
    const bool text = format == SaveFormat::Text || format == SaveFormat::CompressedText;
    const bool zip = format == SaveFormat::CompressedText || format == SaveFormat::CompressedBinary;
    std::vector<uint8_t> body;
    if (text) {
        std::string s;
        st = write_text(mesh, &s);
        if (!st.ok()) return st;
        body.assign(s.begin(), s.end());
    } else {
        Bin b;
        write_binary(mesh, &b);
        body = std::move(b.bytes);
    }
    const char *header =
        text ? (zip ? "xof 0302tzip0032" : "xof 0302txt 0032") : (zip ? "xof 0302bzip0032" : "xof 0302bin 0032");
    out->assign(header, header + 16);
    if (text && !zip) out->push_back('\n');
    if (!zip) {
        out->insert(out->end(), body.begin(), body.end());
        return Status{};
    }
    std::vector<uint8_t> packed;
    st = mszip_compress(body.data(), body.size(), &packed);
    if (!st.ok()) return st;
    out->insert(out->end(), packed.begin(), packed.end());
    return Status{};
}

} // namespace xfile
} // namespace d3dx_compat
