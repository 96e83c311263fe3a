// image_codec.cpp - see image_codec.h.
//
// libpng reports errors by longjmp. Every function below that calls libpng
// between a setjmp and its return holds no C++ object with a destructor, so the
// longjmp skips no destructor: C++ buffers are allocated by the callers, and
// libpng callbacks never let an exception escape into C frames.
#include "image_codec.h"

#include <png.h>
#include <stb_image.h>

#include <atomic>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <new>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace d3dx_compat {

ImageFileKind sniff_image_kind(const uint8_t *data, size_t size)
{
    static const uint8_t png_sig[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    if (size >= 8 && std::memcmp(data, png_sig, 8) == 0) return ImageFileKind::Png;
    if (size >= 2 && data[0] == 'B' && data[1] == 'M') return ImageFileKind::Bmp;
    return ImageFileKind::Unknown;
}

namespace {

// What a non-regular file is, for messages.
const char *file_kind(mode_t mode)
{
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

std::string mib(uint64_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

// The decode budget (kMaxDecodedBytes), checked before pixel memory is allocated.
ImageStatus check_decode_budget(const char *kind, uint32_t width, uint32_t height)
{
    const uint64_t bytes = static_cast<uint64_t>(width) * height * 4u;
    if (bytes <= kMaxDecodedBytes) return ImageStatus::success();
    return ImageStatus::bad_data(std::string(kind) + ": " + std::to_string(width) + "x" + std::to_string(height) +
                                 " decodes to " + std::to_string((bytes + (1u << 20) - 1) >> 20) +
                                 " MiB of RGBA8, over the " + mib(kMaxDecodedBytes) +
                                 " decode budget (e.g. 8192x8192)");
}

} // namespace

ImageStatus read_file_bytes(const std::string &path, std::vector<uint8_t> *out)
{
    // O_NONBLOCK: opening a FIFO that has no writer returns at once instead of
    // waiting for one; it does nothing for the regular files that are read.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return ImageStatus::io_error("cannot open '" + path + "': " + std::strerror(errno));
    struct stat st;
    if (::fstat(fd, &st) != 0) {
        const int err = errno;
        ::close(fd);
        return ImageStatus::io_error("cannot stat '" + path + "': " + std::strerror(err));
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(fd);
        return ImageStatus::io_error("'" + path + "' is " + file_kind(st.st_mode) +
                                     ", not a regular file; image files are read from regular files only");
    }
    if (static_cast<uint64_t>(st.st_size) > kMaxImageFileBytes) {
        ::close(fd);
        return ImageStatus::bad_data("'" + path + "' is " + std::to_string(st.st_size) + " bytes, over the " +
                                     mib(kMaxImageFileBytes) + " limit for image files");
    }
    out->resize(static_cast<size_t>(st.st_size));
    size_t done = 0;
    while (done < out->size()) { // never more than the size fstat reported
        const ssize_t n = ::read(fd, out->data() + done, out->size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int err = errno;
            ::close(fd);
            out->clear();
            if (n == 0)
                return ImageStatus::io_error("cannot read '" + path + "': it shrank while being read (" +
                                             std::to_string(done) + " of " + std::to_string(st.st_size) + " bytes)");
            return ImageStatus::io_error("cannot read '" + path + "': " + std::strerror(err));
        }
        done += static_cast<size_t>(n);
    }
    ::close(fd);
    return ImageStatus::success();
}

// --- PNG ---------------------------------------------------------------------

namespace {

struct PngContext { // plain data: it survives a longjmp
    const uint8_t *data;
    size_t size;
    size_t pos;
    std::vector<uint8_t> *sink; // encoder output
    char message[256];
};

void png_error_cb(png_structp png, png_const_charp msg)
{
    PngContext *ctx = static_cast<PngContext *>(png_get_error_ptr(png));
    std::snprintf(ctx->message, sizeof ctx->message, "%s", msg ? msg : "unknown libpng error");
    png_longjmp(png, 1);
}

void png_warning_cb(png_structp, png_const_charp) {} // ancillary problems are not failures

void png_read_cb(png_structp png, png_bytep out, png_size_t n)
{
    PngContext *ctx = static_cast<PngContext *>(png_get_io_ptr(png));
    if (n > ctx->size - ctx->pos) png_error(png, "file is truncated");
    std::memcpy(out, ctx->data + ctx->pos, n);
    ctx->pos += n;
}

void png_write_cb(png_structp png, png_bytep in, png_size_t n)
{
    PngContext *ctx = static_cast<PngContext *>(png_get_io_ptr(png));
    bool failed = false;
    try {
        ctx->sink->insert(ctx->sink->end(), in, in + n);
    } catch (...) {
        failed = true;
    }
    if (failed) png_error(png, "out of memory");
}

void png_flush_cb(png_structp) {}

struct PngHeader {
    uint32_t width;
    uint32_t height;
    bool has_alpha;
    size_t rowbytes;
};

// Reads the header and sets up the transforms to 8-bit RGBA. No destructors here.
bool png_read_header(png_structp png, png_infop info, bool expand, PngHeader *h)
{
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_user_limits(png, kMaxImageDimension, kMaxImageDimension);
    png_read_info(png, info);
    h->width = png_get_image_width(png, info);
    h->height = png_get_image_height(png, info);
    const int color = png_get_color_type(png, info);
    const int depth = png_get_bit_depth(png, info);
    const bool trns = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
    h->has_alpha = (color & PNG_COLOR_MASK_ALPHA) != 0 || trns;
    if (!expand) return true;
    if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (trns) png_set_tRNS_to_alpha(png);
    if (depth == 16) png_set_scale_16(png); // rounds: (v * 255 + 32767) / 65535
    if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    if (!h->has_alpha) png_set_filler(png, 0xFF, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    h->rowbytes = png_get_rowbytes(png, info);
    return true;
}

bool png_read_rows(png_structp png, png_infop info, png_bytepp rows)
{
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    png_read_end(png, info);
    return true;
}

bool png_write_all(png_structp png, png_infop info, uint32_t w, uint32_t h, bool with_alpha, png_bytepp rows)
{
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_IHDR(png, info, w, h, 8, with_alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    if (!with_alpha) png_set_filler(png, 0, PNG_FILLER_AFTER); // drop the A byte of each RGBA texel
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    return true;
}

struct PngReadGuard {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngReadGuard() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

struct PngWriteGuard {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngWriteGuard() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

ImageStatus png_decode(const uint8_t *data, size_t size, ImageRgba8 *out, ImageFileInfo *info_out)
{
    PngContext ctx{data, size, 0, nullptr, {0}};
    PngReadGuard g;
    g.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, png_error_cb, png_warning_cb);
    if (!g.png) return ImageStatus::bad_data("PNG: cannot create the libpng reader");
    g.info = png_create_info_struct(g.png);
    if (!g.info) return ImageStatus::bad_data("PNG: cannot create the libpng info");
    png_set_read_fn(g.png, &ctx, png_read_cb);

    PngHeader h{};
    if (!png_read_header(g.png, g.info, out != nullptr, &h))
        return ImageStatus::bad_data(std::string("PNG: ") + ctx.message);
    info_out->kind = ImageFileKind::Png;
    info_out->width = h.width;
    info_out->height = h.height;
    info_out->has_alpha = h.has_alpha;
    if (!out) return ImageStatus::success();
    const ImageStatus budget = check_decode_budget("PNG", h.width, h.height);
    if (!budget.ok()) return budget;
    if (h.rowbytes != static_cast<size_t>(h.width) * 4u)
        return ImageStatus::bad_data("PNG: unexpected row size after conversion to RGBA8");

    ImageRgba8 img;
    std::vector<png_bytep> rows;
    try {
        img.pixels.resize(static_cast<size_t>(h.width) * h.height * 4u);
        rows.resize(h.height);
    } catch (const std::bad_alloc &) {
        return ImageStatus::bad_data("PNG: out of memory for a " + std::to_string(h.width) + "x" +
                                     std::to_string(h.height) + " image");
    }
    img.width = h.width;
    img.height = h.height;
    for (uint32_t y = 0; y < h.height; ++y) rows[y] = img.row(y);
    if (!png_read_rows(g.png, g.info, rows.data())) return ImageStatus::bad_data(std::string("PNG: ") + ctx.message);
    *out = std::move(img);
    return ImageStatus::success();
}

// --- BMP ---------------------------------------------------------------------

inline uint32_t le16(const uint8_t *p) { return p[0] | (p[1] << 8); }
inline uint32_t le32(const uint8_t *p)
{
    return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

// Validates what stb_image does not: header sizes, dimensions, compression and
// that the pixel array is complete.
ImageStatus bmp_check(const uint8_t *data, size_t size, ImageFileInfo *info)
{
    if (size < 14 + 12) return ImageStatus::bad_data("BMP: file is truncated (no complete header)");
    const uint32_t offset = le32(data + 10), hsz = le32(data + 14);
    if (hsz != 12 && hsz != 40 && hsz != 56 && hsz != 108 && hsz != 124)
        return ImageStatus::bad_data("BMP: unsupported header size " + std::to_string(hsz));
    if (size < 14 + hsz) return ImageStatus::bad_data("BMP: file is truncated (no complete header)");
    int64_t width, height;
    uint32_t planes, bpp, compression = 0;
    if (hsz == 12) {
        width = le16(data + 18);
        height = le16(data + 20);
        planes = le16(data + 22);
        bpp = le16(data + 24);
    } else {
        width = static_cast<int32_t>(le32(data + 18));
        height = static_cast<int32_t>(le32(data + 22));
        planes = le16(data + 26);
        bpp = le16(data + 28);
        compression = le32(data + 30);
    }
    const int64_t abs_height = height < 0 ? -height : height;
    if (width <= 0 || abs_height == 0 || width > kMaxImageDimension || abs_height > kMaxImageDimension)
        return ImageStatus::bad_data("BMP: bad dimensions " + std::to_string(width) + "x" + std::to_string(height));
    if (planes != 1) return ImageStatus::bad_data("BMP: bad plane count " + std::to_string(planes));
    const bool rgb_ok = compression == 0 && (bpp == 1 || bpp == 4 || bpp == 8 || bpp == 16 || bpp == 24 || bpp == 32);
    const bool fields_ok = compression == 3 && (bpp == 16 || bpp == 32);
    if (!rgb_ok && !fields_ok)
        return ImageStatus::bad_data("BMP: unsupported bit depth " + std::to_string(bpp) + " / compression " +
                                     std::to_string(compression) + " (RLE and embedded JPEG/PNG are not read)");
    const uint64_t stride = ((static_cast<uint64_t>(width) * bpp + 31) / 32) * 4;
    if (offset < 14 + hsz || offset > size || stride * abs_height > size - offset)
        return ImageStatus::bad_data("BMP: file is truncated (pixel data incomplete)");
    // stb_image sizes the palette from the gap before the pixels (its formula) and
    // indexes it with every pixel value, leaving entries past it uninitialised:
    // refuse a pixel whose index is outside the file's palette.
    if (compression == 0 && bpp <= 8) {
        const int64_t entries =
            hsz == 12 ? (static_cast<int64_t>(offset) - 14 - 24) / 3 : (static_cast<int64_t>(offset) - 14 - hsz) / 4;
        if (entries <= 0) return ImageStatus::bad_data("BMP: palette missing");
        for (int64_t y = 0; y < abs_height; ++y) {
            const uint8_t *row = data + offset + static_cast<uint64_t>(y) * stride;
            for (int64_t x = 0; x < width; ++x) {
                uint32_t index;
                if (bpp == 8)
                    index = row[x];
                else if (bpp == 4)
                    index = (row[x >> 1] >> ((x & 1) ? 0 : 4)) & 15u;
                else
                    index = (row[x >> 3] >> (7 - (x & 7))) & 1u;
                if (index >= entries)
                    return ImageStatus::bad_data("BMP: pixel index " + std::to_string(index) + " outside the " +
                                                 std::to_string(entries) + "-entry palette");
            }
        }
    }
    info->kind = ImageFileKind::Bmp;
    info->width = static_cast<uint32_t>(width);
    info->height = static_cast<uint32_t>(abs_height);
    info->has_alpha = bpp == 32;
    return ImageStatus::success();
}

// `file`, when given, owns `data`: it is freed as soon as stb_image has decoded
// it, so the file, stb's buffer and our copy are never all held at once
// (peak: the larger of file + decoded and 2 x decoded).
ImageStatus bmp_decode(const uint8_t *data, size_t size, ImageRgba8 *out, ImageFileInfo *info,
                       std::vector<uint8_t> *file)
{
    ImageStatus st = bmp_check(data, size, info);
    if (!st.ok() || !out) return st;
    st = check_decode_budget("BMP", info->width, info->height);
    if (!st.ok()) return st;
    int w = 0, h = 0, comp = 0;
    // D3DX8: rows come out top-down whichever way the file stores them.
    stbi_uc *pixels = stbi_load_from_memory(data, static_cast<int>(size), &w, &h, &comp, 4);
    if (!pixels) return ImageStatus::bad_data(std::string("BMP: ") + stbi_failure_reason());
    if (file) std::vector<uint8_t>().swap(*file); // `data` is not read again
    if (static_cast<uint32_t>(w) != info->width || static_cast<uint32_t>(h) != info->height) {
        stbi_image_free(pixels);
        return ImageStatus::bad_data("BMP: decoder disagrees with the header about the size");
    }
    ImageRgba8 img;
    img.width = info->width;
    img.height = info->height;
    try {
        img.pixels.assign(pixels, pixels + static_cast<size_t>(w) * h * 4u);
    } catch (const std::bad_alloc &) {
        stbi_image_free(pixels);
        return ImageStatus::bad_data("BMP: out of memory");
    }
    stbi_image_free(pixels);
    *out = std::move(img);
    return ImageStatus::success();
}

void put16(std::vector<uint8_t> &v, uint32_t x)
{
    v.push_back(static_cast<uint8_t>(x));
    v.push_back(static_cast<uint8_t>(x >> 8));
}
void put32(std::vector<uint8_t> &v, uint32_t x)
{
    put16(v, x & 0xFFFFu);
    put16(v, x >> 16);
}

ImageStatus decode_any(const uint8_t *data, size_t size, ImageRgba8 *out, ImageFileInfo *info,
                       std::vector<uint8_t> *file = nullptr)
{
    *info = ImageFileInfo();
    switch (sniff_image_kind(data, size)) {
    case ImageFileKind::Png: return png_decode(data, size, out, info);
    case ImageFileKind::Bmp: return bmp_decode(data, size, out, info, file);
    case ImageFileKind::Unknown: break;
    }
    return ImageStatus::bad_data(size == 0 ? "empty file" : "not a PNG or BMP file (only those formats are read)");
}

} // namespace

ImageStatus probe_image(const uint8_t *data, size_t size, ImageFileInfo *info)
{
    return decode_any(data, size, nullptr, info);
}

ImageStatus decode_image(const uint8_t *data, size_t size, ImageRgba8 *out, ImageFileInfo *info)
{
    return decode_any(data, size, out, info);
}

ImageStatus decode_image_file(const std::string &path, ImageRgba8 *out, ImageFileInfo *info)
{
    std::vector<uint8_t> bytes;
    ImageStatus st = read_file_bytes(path, &bytes);
    if (!st.ok()) return st;
    st = decode_any(bytes.data(), bytes.size(), out, info, &bytes);
    if (!st.ok()) st.message = "'" + path + "': " + st.message;
    return st;
}

ImageStatus encode_png(const ImageRgba8 &image, bool with_alpha, std::vector<uint8_t> *out)
{
    if (image.width == 0 || image.height == 0) return ImageStatus::bad_data("PNG: cannot write an empty image");
    std::vector<uint8_t> bytes;
    std::vector<png_bytep> rows(image.height);
    for (uint32_t y = 0; y < image.height; ++y) rows[y] = const_cast<png_bytep>(image.row(y));
    PngContext ctx{nullptr, 0, 0, &bytes, {0}};
    PngWriteGuard g;
    g.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx, png_error_cb, png_warning_cb);
    if (!g.png) return ImageStatus::bad_data("PNG: cannot create the libpng writer");
    g.info = png_create_info_struct(g.png);
    if (!g.info) return ImageStatus::bad_data("PNG: cannot create the libpng info");
    png_set_write_fn(g.png, &ctx, png_write_cb, png_flush_cb);
    if (!png_write_all(g.png, g.info, image.width, image.height, with_alpha, rows.data()))
        return ImageStatus::bad_data(std::string("PNG: ") + ctx.message);
    *out = std::move(bytes);
    return ImageStatus::success();
}

ImageStatus encode_bmp(const ImageRgba8 &image, bool with_alpha, std::vector<uint8_t> *out)
{
    if (image.width == 0 || image.height == 0) return ImageStatus::bad_data("BMP: cannot write an empty image");
    const uint32_t bpp = with_alpha ? 32 : 24;
    const uint32_t stride = ((image.width * bpp + 31) / 32) * 4;
    const uint32_t pixel_bytes = stride * image.height;
    std::vector<uint8_t> v;
    v.reserve(54 + pixel_bytes);
    // BITMAPFILEHEADER
    v.push_back('B');
    v.push_back('M');
    put32(v, 54 + pixel_bytes);
    put32(v, 0);
    put32(v, 54);
    // BITMAPINFOHEADER, bottom-up rows (positive height) as most writers emit
    put32(v, 40);
    put32(v, image.width);
    put32(v, image.height);
    put16(v, 1);
    put16(v, bpp);
    put32(v, 0); // BI_RGB
    put32(v, pixel_bytes);
    put32(v, 2835); // 72 dpi
    put32(v, 2835);
    put32(v, 0);
    put32(v, 0);
    for (uint32_t y = image.height; y-- > 0;) {
        const uint8_t *s = image.row(y);
        const size_t start = v.size();
        for (uint32_t x = 0; x < image.width; ++x, s += 4) {
            v.push_back(s[2]);
            v.push_back(s[1]);
            v.push_back(s[0]);
            if (with_alpha) v.push_back(s[3]);
        }
        while (v.size() - start < stride) v.push_back(0);
    }
    *out = std::move(v);
    return ImageStatus::success();
}

// --- atomic write ------------------------------------------------------------

namespace {

std::string dir_of(const std::string &path)
{
    const size_t slash = path.rfind('/');
    return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

// Follows symbolic links in the last component of `path` (a dangling link
// resolves to the file it would create). Sets *exists and *st for the final file.
ImageStatus resolve_target(const std::string &path, std::string *target, bool *exists, struct stat *st)
{
    std::string t = path;
    for (int hops = 0;; ++hops) {
        if (::lstat(t.c_str(), st) != 0) {
            if (errno != ENOENT)
                return ImageStatus::io_error("cannot write '" + path + "': " + t + ": " + std::strerror(errno));
            *exists = false;
            break;
        }
        if (!S_ISLNK(st->st_mode)) {
            *exists = true;
            break;
        }
        if (hops == 40) return ImageStatus::io_error("cannot write '" + path + "': " + std::strerror(ELOOP));
        std::vector<char> link(static_cast<size_t>(st->st_size > 0 ? st->st_size : 255) + 2);
        const ssize_t n = ::readlink(t.c_str(), link.data(), link.size());
        if (n < 0 || static_cast<size_t>(n) >= link.size())
            return ImageStatus::io_error("cannot write '" + path + "': readlink " + t + ": " +
                                         std::strerror(n < 0 ? errno : ENAMETOOLONG));
        const std::string to(link.data(), static_cast<size_t>(n));
        t = (to.empty() || to[0] == '/') ? to : dir_of(t) + "/" + to;
    }
    if (!t.empty() && t.back() == '/') return ImageStatus::io_error("'" + path + "' names a directory");
    *target = t;
    return ImageStatus::success();
}

} // namespace

ImageStatus write_file_atomic(const std::string &path, const void *data, size_t size, AtomicWriteFault fault)
{
    if (path.empty()) return ImageStatus::io_error("empty file name");
    if (path.back() == '/') return ImageStatus::io_error("'" + path + "' names a directory");
    std::string target;
    bool exists = false;
    struct stat old {};
    ImageStatus resolved = resolve_target(path, &target, &exists, &old);
    if (!resolved.ok()) return resolved;
    const std::string shown = target == path ? "'" + path + "'" : "'" + path + "' (-> '" + target + "')";
    // Only regular files are replaced: renaming over a device node, FIFO or
    // socket would destroy it (as root, /dev/null would become a PNG).
    if (exists && !S_ISREG(old.st_mode))
        return ImageStatus::bad_target(shown + " is " + file_kind(old.st_mode) +
                                       ", not a regular file; refusing to replace it");
    const size_t slash = target.rfind('/');
    const std::string dir = dir_of(target);
    const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);

    static std::atomic<unsigned> counter{0};
    std::string tmp;
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        tmp = dir + "/." + base + ".tmp-" + std::to_string(::getpid()) + "-" +
              std::to_string(counter.fetch_add(1u, std::memory_order_relaxed));
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0)
        return ImageStatus::io_error("cannot create a temporary file next to " + shown + ": " + std::strerror(errno));

    auto fail = [&](const std::string &what, int err) {
        if (fd >= 0) ::close(fd);
        ::unlink(tmp.c_str());
        return ImageStatus::io_error("cannot write " + shown + ": " + what + ": " + std::strerror(err));
    };
    // An existing file keeps its owner and permissions (a new one gets 0666 & ~umask).
    // Owner first: chown clears set-user/group-ID bits, the chmod restores them.
    if (exists) {
        struct stat now;
        if (::fstat(fd, &now) != 0) return fail("fstat", errno);
        if ((now.st_uid != old.st_uid || now.st_gid != old.st_gid) && ::fchown(fd, old.st_uid, old.st_gid) != 0)
            return fail("cannot keep the owner " + std::to_string(old.st_uid) + ":" + std::to_string(old.st_gid),
                        errno);
        if (::fchmod(fd, old.st_mode & 07777) != 0) return fail("cannot keep the mode", errno);
    }
    const uint8_t *p = static_cast<const uint8_t *>(data);
    size_t done = 0;
    while (done < size) {
        const ssize_t n = ::write(fd, p + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return fail("write", n < 0 ? errno : EIO);
        done += static_cast<size_t>(n);
    }
    if (fault == AtomicWriteFault::AfterTempWrite) return fail("injected fault", EIO);
    if (::fsync(fd) != 0) return fail("fsync", errno);
    const int rc = ::close(fd);
    fd = -1;
    if (rc != 0) return fail("close", errno);
    if (::rename(tmp.c_str(), target.c_str()) != 0) return fail("rename", errno);
    // Make the rename itself durable; failure here leaves a complete file, so it is ignored.
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        (void)::fsync(dfd);
        ::close(dfd);
    }
    return ImageStatus::success();
}

} // namespace d3dx_compat
