// xfile_tokens.h - the token ids of the .x format's binary encoding, shared by
// the parser (xfile_parse.cpp) and the writer (xfile_write.cpp).
#ifndef D3DX_COMPAT_XFILE_TOKENS_H
#define D3DX_COMPAT_XFILE_TOKENS_H

#include <cstdint>

namespace d3dx_compat {
namespace xfile {

enum : uint16_t {
    kTokName = 1,
    kTokString = 2,
    kTokInteger = 3,
    kTokGuid = 5,
    kTokIntegerList = 6,
    kTokFloatList = 7,
    kTokOBrace = 10,
    kTokCBrace = 11,
    kTokOParen = 12,
    kTokCParen = 13,
    kTokOBracket = 14,
    kTokCBracket = 15,
    kTokOAngle = 16,
    kTokCAngle = 17,
    kTokDot = 18,
    kTokComma = 19,
    kTokSemicolon = 20,
    kTokTemplate = 31,
    kTokWord = 40,
    kTokDword = 41,
    kTokFloat = 42,
    kTokDouble = 43,
    kTokChar = 44,
    kTokUchar = 45,
    kTokSword = 46,
    kTokSdword = 47,
    kTokVoid = 48,
    kTokLpstr = 49,
    kTokUnicode = 50,
    kTokCstring = 51,
    kTokArray = 52,
};

} // namespace xfile
} // namespace d3dx_compat

#endif
