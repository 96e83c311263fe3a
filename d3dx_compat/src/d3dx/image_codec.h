// image_codec.h - internal: PNG and BMP files <-> top-down RGBA8 images, and
// atomic file writes.
//
// PNG goes through libpng (every colour type and bit depth, tRNS, interlacing,
// CRC checking; 16-bit channels are rounded to 8 bits, not truncated). BMP is
// read by stb_image after our own header and size check (stb zero-fills
// truncated pixel data instead of failing) and written by hand.
//
// DOES NOT: apply gamma/colour-profile chunks, read JPG/TGA/DDS/PPM/DIB, write
// anything but 8-bit RGB(A) PNG and 24/32-bit uncompressed BMP.
#ifndef D3DX_COMPAT_SRC_D3DX_IMAGE_CODEC_H
#define D3DX_COMPAT_SRC_D3DX_IMAGE_CODEC_H

#include "image_convert.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace d3dx_compat {

enum class ImageFileKind { Unknown, Png, Bmp };

// Largest width or height we decode (D3D8 textures are far smaller).
constexpr uint32_t kMaxImageDimension = 16384;

// Decode budget: the most RGBA8 bytes one decode may produce, 256 MiB (8192 x
// 8192 texels, or any other shape of at most 64 Mi texels), which is what the
// device reports as GetAvailableTextureMem. Larger images are refused with
// BadData after the header is read, before any pixel memory is allocated;
// probe_image still reports their size.
constexpr uint64_t kMaxDecodedBytes = uint64_t(256) << 20;

// Largest image file read_file_bytes reads, 256 MiB (a PNG or BMP inside the
// decode budget is smaller, bar pathological uncompressed padding).
constexpr uint64_t kMaxImageFileBytes = uint64_t(256) << 20;

// Header facts, as D3DXGetImageInfoFromFile reports them.
struct ImageFileInfo {
    ImageFileKind kind = ImageFileKind::Unknown;
    uint32_t width = 0;
    uint32_t height = 0;
    bool has_alpha = false; // the file stores an alpha channel or transparency
};

// Outcome of codec and file calls: `ok`, or a one-line message, and whether the
// failure was the file's content (corrupt / unsupported data) or reaching it
// (missing, unreadable, unwritable), or, for writes only, that the target is
// something that must not be replaced (BadTarget: a directory, device node,
// FIFO or socket).
struct ImageStatus {
    enum Code { Ok, BadData, IoError, BadTarget } code = Ok;
    std::string message;

    bool ok() const { return code == Ok; }
    static ImageStatus success() { return ImageStatus(); }
    static ImageStatus bad_data(std::string m) { return ImageStatus{BadData, std::move(m)}; }
    static ImageStatus io_error(std::string m) { return ImageStatus{IoError, std::move(m)}; }
    static ImageStatus bad_target(std::string m) { return ImageStatus{BadTarget, std::move(m)}; }
};

ImageFileKind sniff_image_kind(const uint8_t *data, size_t size);

// Reads a whole regular file. Anything else (directory, FIFO, device node,
// socket) is refused at once with IoError naming the path and what it is: the
// open is non-blocking, so a FIFO without a writer does not hang. Files over
// kMaxImageFileBytes are refused (BadData) before anything is read, and at most
// the size fstat reported is read (a file that shrinks meanwhile is IoError).
ImageStatus read_file_bytes(const std::string &path, std::vector<uint8_t> *out);

ImageStatus probe_image(const uint8_t *data, size_t size, ImageFileInfo *info);
ImageStatus decode_image(const uint8_t *data, size_t size, ImageRgba8 *out, ImageFileInfo *info);
ImageStatus decode_image_file(const std::string &path, ImageRgba8 *out, ImageFileInfo *info);

// with_alpha false: 8-bit RGB PNG / 24-bit BMP; true: RGBA PNG / 32-bit BMP
// (BI_RGB, alpha in the fourth byte, as D3DX writes A8R8G8B8).
ImageStatus encode_png(const ImageRgba8 &image, bool with_alpha, std::vector<uint8_t> *out);
ImageStatus encode_bmp(const ImageRgba8 &image, bool with_alpha, std::vector<uint8_t> *out);

// Test hook for write_file_atomic: make it fail at a given step.
enum class AtomicWriteFault { None, AfterTempWrite };

// Writes `size` bytes to `path` atomically: a temporary file in the same
// directory, fsync, rename over `path`. On any failure the temporary file is
// removed and an existing `path` is left untouched.
// Only regular files are written or replaced:
// - a symbolic link (chain) is followed and its final target is replaced (the
//   temporary file goes in the target's directory); the link stays a link;
// - an existing directory, device node, FIFO or socket (directly or as a link's
//   target) is refused with BadTarget, the message naming the path and what it is;
// - an existing file keeps its permission bits (st_mode & 07777) and its owner
//   and group; if the owner cannot be kept (not root, someone else's file) the
//   write fails with IoError and the file is left as it was. A new file is
//   created with 0666 & ~umask.
// Hard links to a replaced file keep the old contents (rename semantics).
ImageStatus write_file_atomic(const std::string &path, const void *data, size_t size,
                              AtomicWriteFault fault = AtomicWriteFault::None);

} // namespace d3dx_compat

#endif
