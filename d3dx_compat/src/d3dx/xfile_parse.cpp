// xfile_parse.cpp - the generic DirectX .x format (text, binary, MSZIP
// compressed) into an xfile::Document. See xfile.h and docs/xfile.md.
#include "xfile.h"
#include "xfile_tokens.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

namespace d3dx_compat {
namespace xfile {

bool Guid::operator==(const Guid &o) const
{
    return d1 == o.d1 && d2 == o.d2 && d3 == o.d3 && std::memcmp(d4, o.d4, 8) == 0;
}

bool Guid::is_null() const { return *this == Guid(); }

namespace {

constexpr Guid make_guid(uint32_t a, uint16_t b, uint16_t c, uint8_t d0, uint8_t d1_, uint8_t d2_, uint8_t d3_,
                         uint8_t e0, uint8_t e1, uint8_t e2, uint8_t e3)
{
    Guid g;
    g.d1 = a;
    g.d2 = b;
    g.d3 = c;
    g.d4[0] = d0;
    g.d4[1] = d1_;
    g.d4[2] = d2_;
    g.d4[3] = d3_;
    g.d4[4] = e0;
    g.d4[5] = e1;
    g.d4[6] = e2;
    g.d4[7] = e3;
    return g;
}

} // namespace

const Guid kTidMesh = make_guid(0x3D82AB44, 0x62DA, 0x11CF, 0xAB, 0x39, 0x00, 0x20, 0xAF, 0x71, 0xE4, 0x33);
const Guid kTidMeshNormals = make_guid(0xF6F23F43, 0x7686, 0x11CF, 0x8F, 0x52, 0x00, 0x40, 0x33, 0x35, 0x94, 0xA3);
const Guid kTidMeshTextureCoords =
    make_guid(0xF6F23F40, 0x7686, 0x11CF, 0x8F, 0x52, 0x00, 0x40, 0x33, 0x35, 0x94, 0xA3);
const Guid kTidMeshVertexColors = make_guid(0x1630B821, 0x7842, 0x11CF, 0x8F, 0x52, 0x00, 0x40, 0x33, 0x35, 0x94, 0xA3);
const Guid kTidMeshMaterialList = make_guid(0xF6F23F42, 0x7686, 0x11CF, 0x8F, 0x52, 0x00, 0x40, 0x33, 0x35, 0x94, 0xA3);
const Guid kTidMaterial = make_guid(0x3D82AB4D, 0x62DA, 0x11CF, 0xAB, 0x39, 0x00, 0x20, 0xAF, 0x71, 0xE4, 0x33);
const Guid kTidTextureFilename = make_guid(0xA42790E1, 0x7810, 0x11CF, 0x8F, 0x52, 0x00, 0x40, 0x33, 0x35, 0x94, 0xA3);
const Guid kTidFrame = make_guid(0x3D82AB46, 0x62DA, 0x11CF, 0xAB, 0x39, 0x00, 0x20, 0xAF, 0x71, 0xE4, 0x33);
const Guid kTidFrameTransformMatrix =
    make_guid(0xF6F23F41, 0x7686, 0x11CF, 0x8F, 0x52, 0x00, 0x40, 0x33, 0x35, 0x94, 0xA3);

int Document::find_template(const std::string &name) const
{
    // Latest declaration wins (a file may redeclare a standard template).
    for (size_t i = templates.size(); i-- > 0;)
        if (templates[i].name == name) return static_cast<int>(i);
    return -1;
}

std::string Document::where(uint64_t w) const
{
    if (encoding == Encoding::Text) return "line " + std::to_string(w);
    if (compressed) return "byte " + std::to_string(w) + " of the decompressed data";
    return "byte " + std::to_string(w + 16);
}

namespace {

// The standard templates (DirectX retained-mode rmxftmpl.x, plus the DX8 skinning
// ones), parsed with the same parser as any file's declarations.
const char kStandardTemplates[] = R"(xof 0302txt 0032
template Header { <3D82AB43-62DA-11CF-AB39-0020AF71E433> WORD major; WORD minor; DWORD flags; }
template Vector { <3D82AB5E-62DA-11CF-AB39-0020AF71E433> FLOAT x; FLOAT y; FLOAT z; }
template Coords2d { <F6F23F44-7686-11CF-8F52-0040333594A3> FLOAT u; FLOAT v; }
template Matrix4x4 { <F6F23F45-7686-11CF-8F52-0040333594A3> array FLOAT matrix[16]; }
template ColorRGBA { <35FF44E0-6C7C-11CF-8F52-0040333594A3> FLOAT red; FLOAT green; FLOAT blue; FLOAT alpha; }
template ColorRGB { <D3E16E81-7835-11CF-8F52-0040333594A3> FLOAT red; FLOAT green; FLOAT blue; }
template IndexedColor { <1630B820-7842-11CF-8F52-0040333594A3> DWORD index; ColorRGBA indexColor; }
template Boolean { <4885AE61-78E8-11CF-8F52-0040333594A3> WORD truefalse; }
template Boolean2d { <4885AE63-78E8-11CF-8F52-0040333594A3> Boolean u; Boolean v; }
template MaterialWrap { <4885AE60-78E8-11CF-8F52-0040333594A3> Boolean u; Boolean v; }
template TextureFilename { <A42790E1-7810-11CF-8F52-0040333594A3> STRING filename; }
template Material { <3D82AB4D-62DA-11CF-AB39-0020AF71E433> ColorRGBA faceColor; FLOAT power;
  ColorRGB specularColor; ColorRGB emissiveColor; [...] }
template MeshFace { <3D82AB5F-62DA-11CF-AB39-0020AF71E433> DWORD nFaceVertexIndices;
  array DWORD faceVertexIndices[nFaceVertexIndices]; }
template MeshFaceWraps { <4885AE62-78E8-11CF-8F52-0040333594A3> DWORD nFaceWrapValues; Boolean2d faceWrapValues; }
template MeshTextureCoords { <F6F23F40-7686-11CF-8F52-0040333594A3> DWORD nTextureCoords;
  array Coords2d textureCoords[nTextureCoords]; }
template MeshMaterialList { <F6F23F42-7686-11CF-8F52-0040333594A3> DWORD nMaterials; DWORD nFaceIndexes;
  array DWORD faceIndexes[nFaceIndexes]; [Material <3D82AB4D-62DA-11CF-AB39-0020AF71E433>] }
template MeshNormals { <F6F23F43-7686-11CF-8F52-0040333594A3> DWORD nNormals; array Vector normals[nNormals];
  DWORD nFaceNormals; array MeshFace faceNormals[nFaceNormals]; }
template MeshVertexColors { <1630B821-7842-11CF-8F52-0040333594A3> DWORD nVertexColors;
  array IndexedColor vertexColors[nVertexColors]; }
template Mesh { <3D82AB44-62DA-11CF-AB39-0020AF71E433> DWORD nVertices; array Vector vertices[nVertices];
  DWORD nFaces; array MeshFace faces[nFaces]; [...] }
template FrameTransformMatrix { <F6F23F41-7686-11CF-8F52-0040333594A3> Matrix4x4 frameMatrix; }
template Frame { <3D82AB46-62DA-11CF-AB39-0020AF71E433> [...] }
template FloatKeys { <10DD46A9-775B-11CF-8F52-0040333594A3> DWORD nValues; array FLOAT values[nValues]; }
template TimedFloatKeys { <F406B180-7B3B-11CF-8F52-0040333594A3> DWORD time; FloatKeys tfkeys; }
template AnimationKey { <10DD46A8-775B-11CF-8F52-0040333594A3> DWORD keyType; DWORD nKeys;
  array TimedFloatKeys keys[nKeys]; }
template AnimationOptions { <E2BF56C0-840F-11CF-8F52-0040333594A3> DWORD openclosed; DWORD positionquality; }
template Animation { <3D82AB4F-62DA-11CF-AB39-0020AF71E433> [...] }
template AnimationSet { <3D82AB50-62DA-11CF-AB39-0020AF71E433> [Animation <3D82AB4F-62DA-11CF-AB39-0020AF71E433>] }
template XSkinMeshHeader { <3CF169CE-FF7C-44AB-93C0-F78F62D172E2> WORD nMaxSkinWeightsPerVertex;
  WORD nMaxSkinWeightsPerFace; WORD nBones; }
template VertexDuplicationIndices { <B8D65549-D7C9-4995-89CF-53A9A8B031E3> DWORD nIndices;
  DWORD nOriginalVertices; array DWORD indices[nIndices]; }
template SkinWeights { <6F0D123B-BAD2-4167-A0D0-80224F25FABB> STRING transformNodeName; DWORD nWeights;
  array DWORD vertexIndices[nWeights]; array FLOAT weights[nWeights]; Matrix4x4 matrixOffset; }
)";

enum class Tok {
    End,
    Name,
    String,
    Integer,
    Float,
    GuidTok,
    LBrace,
    RBrace,
    LBracket,
    RBracket,
    LParen,
    RParen,
    LAngle,
    RAngle,
    Dot,
    Comma,
    Semicolon,
    Template,
    Array,
    PrimType,
};

const char *tok_name(Tok t)
{
    switch (t) {
    case Tok::End: return "the end of the file";
    case Tok::Name: return "a name";
    case Tok::String: return "a string";
    case Tok::Integer: return "an integer";
    case Tok::Float: return "a float";
    case Tok::GuidTok: return "a GUID";
    case Tok::LBrace: return "'{'";
    case Tok::RBrace: return "'}'";
    case Tok::LBracket: return "'['";
    case Tok::RBracket: return "']'";
    case Tok::LParen: return "'('";
    case Tok::RParen: return "')'";
    case Tok::LAngle: return "'<'";
    case Tok::RAngle: return "'>'";
    case Tok::Dot: return "'.'";
    case Tok::Comma: return "','";
    case Tok::Semicolon: return "';'";
    case Tok::Template: return "'template'";
    case Tok::Array: return "'array'";
    case Tok::PrimType: return "a type keyword";
    }
    return "a token";
}

struct Token {
    Tok kind = Tok::End;
    std::string text;  // Name, String
    uint64_t uval = 0; // Integer: magnitude
    bool negative = false;
    double fval = 0.0; // Float (and Integer, converted)
    Guid guid;
    Prim prim = Prim::Dword;
    uint64_t where = 0;
};

struct ParseError {
    uint64_t where;
    std::string message;
};

bool ident_start(unsigned char c) { return std::isalpha(c) || c == '_'; }
// Names: a letter or '_' first, then letters, digits, '_', '-' and '.' (exporters
// write names like "Cube.001" and "Box01-mesh").
bool ident_char(unsigned char c) { return std::isalnum(c) || c == '_' || c == '-' || c == '.'; }

bool iequals(const char *a, size_t n, const char *b)
{
    if (std::strlen(b) != n) return false;
    for (size_t i = 0; i < n; ++i)
        if (std::toupper(static_cast<unsigned char>(a[i])) != b[i]) return false;
    return true;
}

int hexval(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// Parses "XXXXXXXX-XXXX-XXXX-XXXX-XXXXXXXXXXXX" (36 chars).
bool parse_guid_text(const char *s, size_t n, Guid *g)
{
    if (n != 36 || s[8] != '-' || s[13] != '-' || s[18] != '-' || s[23] != '-') return false;
    uint8_t bytes[16];
    size_t bi = 0;
    for (size_t i = 0; i < 36 && bi < 16; ++i) {
        if (s[i] == '-') continue;
        const int hi = hexval(s[i]), lo = i + 1 < 36 ? hexval(s[i + 1]) : -1;
        if (hi < 0 || lo < 0) return false;
        bytes[bi++] = static_cast<uint8_t>(hi * 16 + lo);
        ++i;
    }
    if (bi != 16) return false;
    g->d1 = (uint32_t(bytes[0]) << 24) | (uint32_t(bytes[1]) << 16) | (uint32_t(bytes[2]) << 8) | bytes[3];
    g->d2 = static_cast<uint16_t>((bytes[4] << 8) | bytes[5]);
    g->d3 = static_cast<uint16_t>((bytes[6] << 8) | bytes[7]);
    std::memcpy(g->d4, bytes + 8, 8);
    return true;
}

uint32_t rd32(const uint8_t *p)
{
    return uint32_t(p[0]) | (uint32_t(p[1]) << 8) | (uint32_t(p[2]) << 16) | (uint32_t(p[3]) << 24);
}
uint16_t rd16(const uint8_t *p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }

// One-token-lookahead lexer over the bytes after the header, text or binary.
class Lexer {
public:
    Lexer(const uint8_t *data, size_t size, Encoding enc, unsigned float_bits, uint64_t first_line)
        : p_(data), begin_(data), end_(data + size), enc_(enc), float_bytes_(float_bits / 8), line_(first_line)
    {}

    const Token &peek()
    {
        if (!have_) {
            if (enc_ == Encoding::Text)
                lex_text(&tok_);
            else
                lex_binary(&tok_);
            have_ = true;
        }
        return tok_;
    }
    Token take()
    {
        peek();
        have_ = false;
        return std::move(tok_);
    }
    // Bytes not yet read (a bound on how many more values the input can hold).
    size_t remaining() const { return static_cast<size_t>(end_ - p_); }
    uint64_t here() { return peek().where; }
    Encoding encoding() const { return enc_; }

private:
    [[noreturn]] void fail(uint64_t where, std::string m) { throw ParseError{where, std::move(m)}; }

    uint64_t offset() const { return static_cast<uint64_t>(p_ - begin_); }

    void skip_space_and_comments()
    {
        while (p_ < end_) {
            const unsigned char c = *p_;
            if (c == '\n') {
                ++line_;
                ++p_;
            } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || c == 0x1A) {
                ++p_;
            } else if (c == '#' || (c == '/' && p_ + 1 < end_ && p_[1] == '/')) {
                while (p_ < end_ && *p_ != '\n') ++p_;
            } else {
                break;
            }
        }
    }

    void lex_text(Token *t)
    {
        skip_space_and_comments();
        t->text.clear();
        t->where = line_;
        if (p_ >= end_) {
            t->kind = Tok::End;
            return;
        }
        const char c = static_cast<char>(*p_);
        switch (c) {
        case '{':
            ++p_;
            t->kind = Tok::LBrace;
            return;
        case '}':
            ++p_;
            t->kind = Tok::RBrace;
            return;
        case '[':
            ++p_;
            t->kind = Tok::LBracket;
            return;
        case ']':
            ++p_;
            t->kind = Tok::RBracket;
            return;
        case '(':
            ++p_;
            t->kind = Tok::LParen;
            return;
        case ')':
            ++p_;
            t->kind = Tok::RParen;
            return;
        case ',':
            ++p_;
            t->kind = Tok::Comma;
            return;
        case ';':
            ++p_;
            t->kind = Tok::Semicolon;
            return;
        case '>':
            ++p_;
            t->kind = Tok::RAngle;
            return;
        default: break;
        }
        if (c == '<') {
            // <XXXXXXXX-XXXX-XXXX-XXXX-XXXXXXXXXXXX>, spaces allowed inside the brackets.
            const uint8_t *q = p_ + 1;
            while (q < end_ && (*q == ' ' || *q == '\t')) ++q;
            const uint8_t *s = q;
            while (q < end_ && (hexval(static_cast<char>(*q)) >= 0 || *q == '-')) ++q;
            const uint8_t *e = q;
            while (q < end_ && (*q == ' ' || *q == '\t')) ++q;
            if (q >= end_ || *q != '>' ||
                !parse_guid_text(reinterpret_cast<const char *>(s), static_cast<size_t>(e - s), &t->guid))
                fail(line_, "malformed GUID (expected <XXXXXXXX-XXXX-XXXX-XXXX-XXXXXXXXXXXX>)");
            p_ = q + 1;
            t->kind = Tok::GuidTok;
            return;
        }
        if (c == '"') {
            const uint8_t *q = p_ + 1;
            const uint64_t start_line = line_;
            while (q < end_ && *q != '"') {
                if (*q == '\n') ++line_;
                ++q;
            }
            if (q >= end_) fail(start_line, "unterminated string");
            t->text.assign(reinterpret_cast<const char *>(p_ + 1), static_cast<size_t>(q - p_ - 1));
            p_ = q + 1;
            t->kind = Tok::String;
            t->where = start_line;
            return;
        }
        if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.') {
            if (c == '.' && !(p_ + 1 < end_ && p_[1] >= '0' && p_[1] <= '9')) {
                ++p_;
                t->kind = Tok::Dot;
                return;
            }
            lex_number(t);
            return;
        }
        if (ident_start(static_cast<unsigned char>(c))) {
            const uint8_t *q = p_;
            while (q < end_ && ident_char(*q)) ++q;
            const char *s = reinterpret_cast<const char *>(p_);
            const size_t n = static_cast<size_t>(q - p_);
            p_ = q;
            if (iequals(s, n, "TEMPLATE")) {
                t->kind = Tok::Template;
                return;
            }
            if (iequals(s, n, "ARRAY")) {
                t->kind = Tok::Array;
                return;
            }
            static const struct {
                const char *kw;
                Prim prim;
            } kPrims[] = {
                {"WORD", Prim::Word},      {"DWORD", Prim::Dword},   {"FLOAT", Prim::Float},  {"DOUBLE", Prim::Double},
                {"CHAR", Prim::Char},      {"UCHAR", Prim::Uchar},   {"BYTE", Prim::Uchar},   {"SWORD", Prim::Sword},
                {"SDWORD", Prim::Sdword},  {"STRING", Prim::String}, {"LPSTR", Prim::String}, {"CSTRING", Prim::String},
                {"UNICODE", Prim::String},
            };
            for (const auto &k : kPrims)
                if (iequals(s, n, k.kw)) {
                    t->kind = Tok::PrimType;
                    t->prim = k.prim;
                    return;
                }
            t->kind = Tok::Name;
            t->text.assign(s, n);
            return;
        }
        fail(line_, std::string("unexpected character ") + (std::isprint(static_cast<unsigned char>(c))
                                                                ? std::string("'") + c + "'"
                                                                : "0x" + to_hex(static_cast<unsigned char>(c))));
    }

    static std::string to_hex(unsigned v)
    {
        char b[8];
        std::snprintf(b, sizeof b, "%02X", v);
        return b;
    }

    void lex_number(Token *t)
    {
        const uint8_t *s = p_, *q = p_;
        bool is_float = false;
        if (q < end_ && (*q == '-' || *q == '+')) ++q;
        const uint8_t *digits = q;
        while (q < end_ && *q >= '0' && *q <= '9') ++q;
        const bool int_digits = q > digits;
        bool frac_digits = false;
        if (q < end_ && *q == '.') {
            is_float = true;
            ++q;
            const uint8_t *f = q;
            while (q < end_ && *q >= '0' && *q <= '9') ++q;
            frac_digits = q > f;
        }
        if (!int_digits && !frac_digits) fail(line_, "malformed number");
        if (q < end_ && (*q == 'e' || *q == 'E')) {
            const uint8_t *e = q + 1;
            if (e < end_ && (*e == '-' || *e == '+')) ++e;
            if (e < end_ && *e >= '0' && *e <= '9') {
                while (e < end_ && *e >= '0' && *e <= '9') ++e;
                q = e;
                is_float = true;
            }
        }
        if (q < end_ && *q == '#') fail(line_, "not a finite number (NaN or infinity written as 1.#...)");
        if (q < end_ && ident_start(*q) && !is_float && *s >= '0' && *s <= '9') {
            // A name that starts with digits ("1stFloor").
            while (q < end_ && ident_char(*q)) ++q;
            t->kind = Tok::Name;
            t->text.assign(reinterpret_cast<const char *>(s), static_cast<size_t>(q - s));
            p_ = q;
            return;
        }
        const char *b = reinterpret_cast<const char *>(*s == '+' ? s + 1 : s);
        const char *e = reinterpret_cast<const char *>(q);
        p_ = q;
        if (is_float) {
            double v = 0.0;
            const auto r = std::from_chars(b, e, v);
            if (r.ec == std::errc::result_out_of_range) fail(t->where, "number out of range");
            if (r.ec != std::errc() || r.ptr != e) fail(t->where, "malformed number");
            if (!std::isfinite(v)) fail(t->where, "not a finite number");
            t->kind = Tok::Float;
            t->fval = v;
            return;
        }
        const char *mag = b;
        t->negative = false;
        if (*mag == '-') {
            t->negative = true;
            ++mag;
        }
        uint64_t v = 0;
        const auto r = std::from_chars(mag, e, v);
        if (r.ec != std::errc() || r.ptr != e) fail(t->where, "integer out of range");
        t->kind = Tok::Integer;
        t->uval = v;
        t->fval = t->negative ? -static_cast<double>(v) : static_cast<double>(v);
    }

    void need(size_t n, uint64_t at, const char *what)
    {
        if (static_cast<size_t>(end_ - p_) < n) fail(at, std::string("truncated ") + what);
    }

    void lex_binary(Token *t)
    {
        t->text.clear();
        if (list_left_ > 0) {
            t->where = offset();
            if (list_is_float_) {
                if (float_bytes_ == 8) {
                    double d;
                    std::memcpy(&d, p_, 8);
                    t->fval = d;
                } else {
                    float f;
                    std::memcpy(&f, p_, 4);
                    t->fval = f;
                }
                p_ += float_bytes_;
                if (!std::isfinite(t->fval)) fail(t->where, "not a finite number");
                t->kind = Tok::Float;
            } else {
                const uint32_t v = rd32(p_);
                p_ += 4;
                t->kind = Tok::Integer;
                t->uval = v;
                t->negative = false;
                t->fval = v;
            }
            --list_left_;
            return;
        }
        t->where = offset();
        if (p_ >= end_) {
            t->kind = Tok::End;
            return;
        }
        need(2, t->where, "token");
        const uint16_t id = rd16(p_);
        p_ += 2;
        switch (id) {
        case kTokName:
        case kTokString: {
            need(4, t->where, id == kTokName ? "name" : "string");
            const uint32_t n = rd32(p_);
            p_ += 4;
            need(n, t->where, id == kTokName ? "name" : "string");
            t->text.assign(reinterpret_cast<const char *>(p_), n);
            p_ += n;
            t->kind = id == kTokName ? Tok::Name : Tok::String;
            if (id == kTokString && end_ - p_ >= 2) {
                const uint16_t term = rd16(p_);
                if (term == kTokSemicolon || term == kTokComma) p_ += 2;
            }
            return;
        }
        case kTokInteger:
            need(4, t->where, "integer");
            t->uval = rd32(p_);
            t->negative = false;
            t->fval = static_cast<double>(t->uval);
            p_ += 4;
            t->kind = Tok::Integer;
            return;
        case kTokGuid:
            need(16, t->where, "GUID");
            t->guid.d1 = rd32(p_);
            t->guid.d2 = rd16(p_ + 4);
            t->guid.d3 = rd16(p_ + 6);
            std::memcpy(t->guid.d4, p_ + 8, 8);
            p_ += 16;
            t->kind = Tok::GuidTok;
            return;
        case kTokIntegerList:
        case kTokFloatList: {
            need(4, t->where, "list");
            const uint32_t n = rd32(p_);
            p_ += 4;
            const size_t elem = id == kTokFloatList ? float_bytes_ : 4;
            if (static_cast<uint64_t>(n) * elem > static_cast<uint64_t>(end_ - p_))
                fail(t->where, "list of " + std::to_string(n) + " values runs past the end of the file");
            list_left_ = n;
            list_is_float_ = id == kTokFloatList;
            lex_binary(t); // first element, or the next token for an empty list
            return;
        }
        case kTokOBrace: t->kind = Tok::LBrace; return;
        case kTokCBrace: t->kind = Tok::RBrace; return;
        case kTokOParen: t->kind = Tok::LParen; return;
        case kTokCParen: t->kind = Tok::RParen; return;
        case kTokOBracket: t->kind = Tok::LBracket; return;
        case kTokCBracket: t->kind = Tok::RBracket; return;
        case kTokOAngle: t->kind = Tok::LAngle; return;
        case kTokCAngle: t->kind = Tok::RAngle; return;
        case kTokDot: t->kind = Tok::Dot; return;
        case kTokComma: t->kind = Tok::Comma; return;
        case kTokSemicolon: t->kind = Tok::Semicolon; return;
        case kTokTemplate: t->kind = Tok::Template; return;
        case kTokArray: t->kind = Tok::Array; return;
        case kTokWord:
            t->kind = Tok::PrimType;
            t->prim = Prim::Word;
            return;
        case kTokDword:
            t->kind = Tok::PrimType;
            t->prim = Prim::Dword;
            return;
        case kTokFloat:
            t->kind = Tok::PrimType;
            t->prim = Prim::Float;
            return;
        case kTokDouble:
            t->kind = Tok::PrimType;
            t->prim = Prim::Double;
            return;
        case kTokChar:
            t->kind = Tok::PrimType;
            t->prim = Prim::Char;
            return;
        case kTokUchar:
            t->kind = Tok::PrimType;
            t->prim = Prim::Uchar;
            return;
        case kTokSword:
            t->kind = Tok::PrimType;
            t->prim = Prim::Sword;
            return;
        case kTokSdword:
            t->kind = Tok::PrimType;
            t->prim = Prim::Sdword;
            return;
        case kTokLpstr:
        case kTokUnicode:
        case kTokCstring:
            t->kind = Tok::PrimType;
            t->prim = Prim::String;
            return;
        case kTokVoid: fail(t->where, "VOID members are not supported");
        default: fail(t->where, "unknown binary token " + std::to_string(id));
        }
    }

    const uint8_t *p_, *begin_, *end_;
    Encoding enc_;
    size_t float_bytes_;
    uint64_t line_;
    size_t list_left_ = 0;
    bool list_is_float_ = false;
    Token tok_;
    bool have_ = false;
};

struct PendingRef {
    int parent;
    size_t child;
    std::string name;
    Guid guid;
    uint64_t where;
};

class Parser {
public:
    Parser(Lexer *lex, Document *doc, size_t input_size) : lex_(*lex), doc_(*doc), budget_(input_size * 4 + 65536) {}

    void parse_all()
    {
        for (;;) {
            const Token &t = lex_.peek();
            if (t.kind == Tok::End) break;
            if (t.kind == Tok::Template) {
                parse_template();
            } else if (t.kind == Tok::Name) {
                const int obj = parse_object(0);
                doc_.top.push_back(obj);
            } else if (t.kind == Tok::Semicolon || t.kind == Tok::Comma) {
                lex_.take();
            } else {
                fail(t.where, std::string("expected a template or a data object, found ") + tok_name(t.kind));
            }
        }
        resolve_references();
    }

private:
    [[noreturn]] void fail(uint64_t where, std::string m) { throw ParseError{where, std::move(m)}; }

    Token expect(Tok kind, const char *context)
    {
        Token t = lex_.take();
        if (t.kind != kind)
            fail(t.where, std::string("expected ") + tok_name(kind) + " " + context + ", found " + tok_name(t.kind));
        return t;
    }

    void parse_template()
    {
        const uint64_t start = lex_.take().where; // 'template'
        Template tp;
        tp.name = expect(Tok::Name, "after 'template'").text;
        expect(Tok::LBrace, ("after template " + tp.name).c_str());
        tp.guid = expect(Tok::GuidTok, ("at the start of template " + tp.name).c_str()).guid;
        for (;;) {
            Token t = lex_.take();
            if (t.kind == Tok::RBrace) break;
            if (t.kind == Tok::LBracket) {
                parse_restrictions(&tp);
                expect(Tok::RBrace, ("after the restrictions of template " + tp.name).c_str());
                break;
            }
            Member m;
            const bool is_array = t.kind == Tok::Array;
            if (is_array) t = lex_.take();
            if (t.kind == Tok::PrimType) {
                m.type = t.prim;
            } else if (t.kind == Tok::Name) {
                if (t.text == tp.name) fail(t.where, "template " + tp.name + " contains itself");
                m.type = Prim::Struct;
                m.tmpl = doc_.find_template(t.text);
                if (m.tmpl < 0) fail(t.where, "unknown template '" + t.text + "' in template " + tp.name);
            } else {
                fail(t.where, std::string("expected a member of template ") + tp.name + ", found " + tok_name(t.kind));
            }
            if (lex_.peek().kind == Tok::Name) m.name = lex_.take().text;
            if (is_array) {
                if (lex_.peek().kind != Tok::LBracket)
                    fail(lex_.here(), "array member '" + m.name + "' of template " + tp.name + " has no dimension");
                while (lex_.peek().kind == Tok::LBracket) {
                    lex_.take();
                    Token d = lex_.take();
                    Dim dim;
                    if (d.kind == Tok::Integer && !d.negative && d.uval <= 0xFFFFFFFFu) {
                        dim.constant = static_cast<uint32_t>(d.uval);
                    } else if (d.kind == Tok::Name) {
                        for (size_t i = 0; i < tp.members.size(); ++i)
                            if (tp.members[i].name == d.text) dim.member = static_cast<int>(i);
                        if (dim.member < 0 || !tp.members[dim.member].dims.empty() ||
                            tp.members[dim.member].type == Prim::Struct ||
                            tp.members[dim.member].type == Prim::String || tp.members[dim.member].type == Prim::Float ||
                            tp.members[dim.member].type == Prim::Double)
                            fail(d.where, "array dimension '" + d.text +
                                              "' is not an earlier integer member of template " + tp.name);
                    } else {
                        fail(d.where, "malformed array dimension in template " + tp.name);
                    }
                    m.dims.push_back(dim);
                    expect(Tok::RBracket, "after an array dimension");
                }
            }
            expect(Tok::Semicolon, ("after a member of template " + tp.name).c_str());
            tp.members.push_back(std::move(m));
        }
        size_t minw = 0;
        for (const Member &m : tp.members) {
            uint64_t per = m.type == Prim::Struct ? doc_.templates[m.tmpl].min_words : 1;
            for (const Dim &d : m.dims) per = d.member >= 0 ? 0 : per * d.constant;
            minw = static_cast<size_t>(std::min<uint64_t>(minw + per, uint64_t(1) << 40));
        }
        tp.min_words = minw;
        if (doc_.templates.size() >= 65536) fail(start, "too many templates");
        doc_.templates.push_back(std::move(tp));
    }

    void parse_restrictions(Template *tp)
    {
        if (lex_.peek().kind == Tok::Dot) {
            for (int i = 0; i < 3; ++i) expect(Tok::Dot, "in '[...]'");
            expect(Tok::RBracket, "after '[...'");
            tp->openness = Template::Open;
            return;
        }
        tp->openness = Template::Restricted;
        for (;;) {
            Token t = lex_.take();
            if (t.kind == Tok::RBracket) break;
            if (t.kind == Tok::Comma || t.kind == Tok::GuidTok) continue;
            if (t.kind != Tok::Name)
                fail(t.where, std::string("expected a template name in the restrictions of ") + tp->name + ", found " +
                                  tok_name(t.kind));
            tp->allowed.push_back(t.text);
        }
    }

    // Reads one scalar of type `prim` into obj.words (or obj.strings).
    void read_scalar(Prim prim, int obj_index, int64_t *value_out)
    {
        Token t = lex_.take();
        while (t.kind == Tok::Semicolon || t.kind == Tok::Comma) t = lex_.take();
        Object &obj = doc_.objects[obj_index];
        const std::string &tn = doc_.templates[obj.tmpl].name;
        if (prim == Prim::String) {
            if (t.kind != Tok::String)
                fail(t.where, std::string("expected a string in ") + tn + ", found " + tok_name(t.kind));
            obj.words.push_back(static_cast<uint32_t>(obj.strings.size()));
            obj.strings.push_back(std::move(t.text));
            return;
        }
        if (prim == Prim::Float || prim == Prim::Double) {
            if (t.kind != Tok::Float && t.kind != Tok::Integer)
                fail(t.where, std::string("expected a number in ") + tn + ", found " + tok_name(t.kind));
            if (t.kind == Tok::Integer && lex_.encoding() == Encoding::Binary)
                fail(t.where, std::string("expected a float in ") + tn + ", found an integer");
            const float f = static_cast<float>(t.fval);
            if (!std::isfinite(f)) fail(t.where, "number out of the float range in " + tn);
            uint32_t w;
            std::memcpy(&w, &f, 4);
            obj.words.push_back(w);
            return;
        }
        if (t.kind != Tok::Integer)
            fail(t.where, std::string("expected an integer in ") + tn + ", found " + tok_name(t.kind));
        int64_t lo = 0, hi = 0;
        switch (prim) {
        case Prim::Word: hi = 0xFFFF; break;
        case Prim::Dword: hi = 0xFFFFFFFFll; break;
        case Prim::Char:
            lo = -128;
            hi = 127;
            break;
        case Prim::Uchar: hi = 255; break;
        case Prim::Sword:
            lo = -32768;
            hi = 32767;
            break;
        case Prim::Sdword:
            lo = -2147483648ll;
            hi = 2147483647ll;
            break;
        default: break;
        }
        if (t.uval > 0xFFFFFFFFull) fail(t.where, "integer out of range in " + tn);
        int64_t v = t.negative ? -static_cast<int64_t>(t.uval) : static_cast<int64_t>(t.uval);
        // Binary integers are raw DWORDs: reinterpret them for the signed types.
        if (lex_.encoding() == Encoding::Binary) {
            if (prim == Prim::Sdword) v = static_cast<int32_t>(static_cast<uint32_t>(v));
            if (prim == Prim::Sword || prim == Prim::Char) v = static_cast<int16_t>(static_cast<uint16_t>(v));
            if (prim == Prim::Char) v = static_cast<int8_t>(static_cast<uint8_t>(v));
        }
        if (v < lo || v > hi) fail(t.where, "integer " + std::to_string(v) + " out of range in " + tn);
        obj.words.push_back(static_cast<uint32_t>(v));
        if (value_out) *value_out = v;
    }

    void read_template_data(int tmpl_index, int obj_index, int depth)
    {
        if (depth > kMaxDepth) fail(lex_.here(), "templates nested deeper than " + std::to_string(kMaxDepth));
        const Template &tp = doc_.templates[tmpl_index];
        std::vector<int64_t> locals(tp.members.size(), 0);
        for (size_t mi = 0; mi < tp.members.size(); ++mi) {
            const Member &m = tp.members[mi];
            uint64_t count = 1;
            for (const Dim &d : m.dims) {
                const uint64_t n = d.member >= 0 ? static_cast<uint64_t>(locals[d.member]) : d.constant;
                count *= n;
                if (count > 0xFFFFFFFFull) fail(lex_.here(), "array '" + m.name + "' of " + tp.name + " is too large");
            }
            const uint64_t per = m.type == Prim::Struct ? doc_.templates[m.tmpl].min_words : 1;
            const size_t bytes_per_value = lex_.encoding() == Encoding::Binary ? 4 : 1;
            if (!m.dims.empty() && per > 0 && count * per > lex_.remaining() / bytes_per_value)
                fail(lex_.here(), tp.name + " claims " + std::to_string(count) + " elements in '" + m.name +
                                      "', more than the rest of the file can hold");
            if (!m.dims.empty()) {
                // Geometric growth (an exact reserve per small array would be quadratic).
                std::vector<uint32_t> &w = doc_.objects[obj_index].words;
                const size_t need = w.size() + static_cast<size_t>(count * per);
                if (need > w.capacity()) w.reserve(std::max(need, w.capacity() * 2));
            }
            for (uint64_t i = 0; i < count; ++i) {
                if (budget_-- == 0) fail(lex_.here(), "too many (empty) array elements for the size of the file");
                if (m.type == Prim::Struct)
                    read_template_data(m.tmpl, obj_index, depth + 1);
                else
                    read_scalar(m.type, obj_index, m.dims.empty() ? &locals[mi] : nullptr);
            }
        }
    }

    bool child_allowed(const Template &parent, const Template &child) const
    {
        if (parent.openness == Template::Open) return true;
        if (parent.openness == Template::Closed) return false;
        return std::find(parent.allowed.begin(), parent.allowed.end(), child.name) != parent.allowed.end();
    }

    int parse_object(int depth)
    {
        Token head = lex_.take(); // template name
        if (depth > kMaxDepth) fail(head.where, "data objects nested deeper than " + std::to_string(kMaxDepth));
        const int tmpl = doc_.find_template(head.text);
        if (tmpl < 0) fail(head.where, "unknown template '" + head.text + "'");
        Object o;
        o.tmpl = tmpl;
        o.where = head.where;
        if (lex_.peek().kind == Tok::Name) o.name = lex_.take().text;
        if (lex_.peek().kind == Tok::GuidTok) o.guid = lex_.take().guid;
        expect(Tok::LBrace, ("after " + head.text + (o.name.empty() ? "" : " " + o.name)).c_str());
        if (lex_.peek().kind == Tok::GuidTok) o.guid = lex_.take().guid;
        const int index = static_cast<int>(doc_.objects.size());
        doc_.objects.push_back(std::move(o));
        read_template_data(tmpl, index, depth);
        if (!doc_.objects[index].name.empty()) names_.emplace(doc_.objects[index].name, index);
        for (;;) {
            const Token &t = lex_.peek();
            if (t.kind == Tok::RBrace) {
                lex_.take();
                break;
            }
            if (t.kind == Tok::Semicolon || t.kind == Tok::Comma) {
                lex_.take();
                continue;
            }
            const Template &ptp = doc_.templates[tmpl];
            if (t.kind == Tok::LBrace) {
                const uint64_t at = lex_.take().where;
                PendingRef r{index, doc_.objects[index].children.size(), std::string(), Guid(), at};
                if (lex_.peek().kind == Tok::Name) r.name = lex_.take().text;
                if (lex_.peek().kind == Tok::GuidTok) r.guid = lex_.take().guid;
                if (r.name.empty() && r.guid.is_null()) fail(at, "empty reference '{ }' in " + ptp.name);
                expect(Tok::RBrace, "after a reference");
                if (ptp.openness == Template::Closed)
                    fail(at, "template " + ptp.name + " is closed: it takes no child objects");
                doc_.objects[index].children.push_back(Child{-1, true});
                refs_.push_back(std::move(r));
                continue;
            }
            if (t.kind == Tok::Name) {
                const int ct = doc_.find_template(t.text);
                if (ct >= 0 && !child_allowed(ptp, doc_.templates[ct]))
                    fail(t.where, "template " + ptp.name + " does not allow a " + t.text + " child");
                const int child = parse_object(depth + 1);
                doc_.objects[index].children.push_back(Child{child, false});
                continue;
            }
            if (t.kind == Tok::End)
                fail(doc_.objects[index].where, "unbalanced braces: " + ptp.name + " is not closed");
            fail(t.where, std::string("unexpected ") + tok_name(t.kind) + " in " + ptp.name +
                              " (more data than its template declares?)");
        }
        return index;
    }

    void resolve_references()
    {
        for (const PendingRef &r : refs_) {
            int target = -1;
            if (!r.name.empty()) {
                const auto it = names_.find(r.name);
                if (it != names_.end()) target = it->second;
            } else {
                for (size_t i = 0; i < doc_.objects.size() && target < 0; ++i)
                    if (doc_.objects[i].guid == r.guid) target = static_cast<int>(i);
            }
            if (target < 0)
                fail(r.where,
                     "reference to an unknown object" + (r.name.empty() ? std::string() : " '" + r.name + "'"));
            const Object &parent = doc_.objects[r.parent];
            const Template &ptp = doc_.templates[parent.tmpl];
            if (!child_allowed(ptp, doc_.templates[doc_.objects[target].tmpl]))
                fail(r.where, "template " + ptp.name + " does not allow a " +
                                  doc_.templates[doc_.objects[target].tmpl].name + " child");
            doc_.objects[r.parent].children[r.child].object = target;
        }
    }

    Lexer &lex_;
    Document &doc_;
    uint64_t budget_;
    std::vector<PendingRef> refs_;
    std::unordered_multimap<std::string, int> names_;
};

// tzip/bzip payload -> the decompressed bytes after the header.
Status mszip_decompress(const uint8_t *p, size_t n, const std::string &source, std::vector<uint8_t> *out)
{
    auto bad = [&](size_t at, const std::string &m) {
        return Status{Status::BadData, source + ": byte " + std::to_string(at + 16) + ": " + m};
    };
    if (n < 4) return bad(0, "truncated compressed header");
    const uint32_t total = rd32(p);
    if (total < 16) return bad(0, "compressed size field " + std::to_string(total) + " is smaller than the header");
    // Each block (4-byte sizes, "CK", >= 2 deflate bytes) decompresses to at
    // most 32 KiB: reserve no more than the input can produce.
    const uint64_t max_out = (static_cast<uint64_t>(n) / 8 + 1) * 32768;
    out->clear();
    out->reserve(static_cast<size_t>(std::min<uint64_t>(total - 16, max_out)));
    size_t pos = 4;
    while (pos < n) {
        if (n - pos < 4) return bad(pos, "truncated compressed block header");
        const uint16_t usize = rd16(p + pos), csize = rd16(p + pos + 2);
        if (usize == 0 || usize > 32768)
            return bad(pos, "compressed block of " + std::to_string(usize) + " bytes (MSZIP allows 1..32768)");
        if (csize < 3 || csize > n - pos - 4) return bad(pos, "compressed block runs past the end of the file");
        if (p[pos + 4] != 'C' || p[pos + 5] != 'K')
            return bad(pos + 4, "compressed block without the MSZIP 'CK' signature");
        if (out->size() + usize > static_cast<uint64_t>(total) - 16)
            return bad(pos,
                       "compressed blocks hold more than the " + std::to_string(total) + " bytes the header gives");
        z_stream zs{};
        if (inflateInit2(&zs, -15) != Z_OK) return bad(pos, "zlib inflateInit2 failed");
        int rc = Z_OK;
        if (!out->empty()) {
            // The window: the last 32 KiB decompressed (the previous block when
            // blocks are full-sized, as MSZIP writers make them).
            const size_t dict = std::min<size_t>(out->size(), 32768);
            rc = inflateSetDictionary(&zs, out->data() + out->size() - dict, static_cast<uInt>(dict));
        }
        const size_t old = out->size();
        out->resize(old + usize);
        if (rc == Z_OK) {
            zs.next_in = const_cast<Bytef *>(p + pos + 6);
            zs.avail_in = csize - 2u;
            zs.next_out = out->data() + old;
            zs.avail_out = usize;
            rc = inflate(&zs, Z_FINISH);
        }
        const bool full = zs.avail_out == 0;
        inflateEnd(&zs);
        if (!full || !(rc == Z_STREAM_END || rc == Z_OK || rc == Z_BUF_ERROR))
            return bad(pos, "corrupt compressed block (zlib: " +
                                std::string(rc == Z_DATA_ERROR ? "invalid deflate data" : "short data") + ")");
        pos += 4 + csize;
    }
    if (out->size() != static_cast<size_t>(total - 16))
        return bad(pos, "the compressed blocks hold " + std::to_string(out->size()) + " bytes, the header gives " +
                            std::to_string(total - 16));
    return Status{};
}

Status parse_impl(const uint8_t *bytes, size_t size, const std::string &source, const std::vector<Template> *base,
                  Document *doc)
{
    *doc = Document();
    doc->source = source;
    auto bad = [&](const std::string &m) { return Status{Status::BadData, source + ": " + m}; };
    if (!bytes || size < 16) return bad("not a .x file (shorter than the 16-byte \"xof \" header)");
    if (std::memcmp(bytes, "xof ", 4) != 0) return bad("not a .x file (no \"xof \" header)");
    if (std::memcmp(bytes + 4, "0302", 4) == 0)
        doc->version = 302;
    else if (std::memcmp(bytes + 4, "0303", 4) == 0)
        doc->version = 303;
    else
        return bad("unsupported .x version \"" + std::string(reinterpret_cast<const char *>(bytes + 4), 4) +
                   "\" (0302 and 0303 are read)");
    const std::string kind(reinterpret_cast<const char *>(bytes + 8), 4);
    if (kind == "txt ") {
        doc->encoding = Encoding::Text;
    } else if (kind == "bin ") {
        doc->encoding = Encoding::Binary;
    } else if (kind == "tzip") {
        doc->encoding = Encoding::Text;
        doc->compressed = true;
    } else if (kind == "bzip") {
        doc->encoding = Encoding::Binary;
        doc->compressed = true;
    } else {
        return bad("unknown .x format \"" + kind + "\" (txt, bin, tzip and bzip are read)");
    }
    if (std::memcmp(bytes + 12, "0032", 4) == 0)
        doc->float_bits = 32;
    else if (std::memcmp(bytes + 12, "0064", 4) == 0)
        doc->float_bits = 64;
    else
        return bad("unknown float size \"" + std::string(reinterpret_cast<const char *>(bytes + 12), 4) +
                   "\" (0032 and 0064 are read)");
    std::vector<uint8_t> inflated;
    const uint8_t *body = bytes + 16;
    size_t body_size = size - 16;
    if (doc->compressed) {
        Status st = mszip_decompress(body, body_size, source, &inflated);
        if (!st.ok()) {
            *doc = Document();
            return st;
        }
        body = inflated.data();
        body_size = inflated.size();
    }
    if (base) doc->templates = *base;
    const Encoding enc = doc->encoding;
    const bool compressed = doc->compressed;
    try {
        Lexer lex(body, body_size, enc, doc->float_bits, 1);
        Parser parser(&lex, doc, body_size);
        parser.parse_all();
    } catch (const ParseError &e) {
        const std::string where = enc == Encoding::Text ? "line " + std::to_string(e.where)
                                                        : "byte " + std::to_string(e.where + (compressed ? 0 : 16)) +
                                                              (compressed ? " of the decompressed data" : "");
        *doc = Document();
        return bad(where + ": " + e.message);
    } catch (const std::bad_alloc &) {
        *doc = Document();
        return bad("out of memory");
    } catch (const std::length_error &) {
        *doc = Document();
        return bad("out of memory");
    }
    return Status{};
}

} // namespace

const std::vector<Template> &standard_templates()
{
    static const std::vector<Template> kTemplates = [] {
        Document d;
        const Status st = parse_impl(reinterpret_cast<const uint8_t *>(kStandardTemplates),
                                     sizeof kStandardTemplates - 1, "<standard templates>", nullptr, &d);
        if (!st.ok()) {
            std::fprintf(stderr, "d3dx_compat: internal error: %s\n", st.message.c_str());
            std::abort();
        }
        return d.templates;
    }();
    return kTemplates;
}

Status parse_xfile(const void *data, size_t size, const std::string &source, Document *doc)
{
    return parse_impl(static_cast<const uint8_t *>(data), size, source, &standard_templates(), doc);
}

} // namespace xfile
} // namespace d3dx_compat
