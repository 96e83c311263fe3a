// file_write.cpp - see file_write.h.
#include "file_write.h"

#include "scene.h"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vcp {

bool write_file_atomic(const std::string &path, const std::string &text, std::string *error)
{
    std::string target = path;
    struct stat old;
    bool exists = false;
    if (::lstat(path.c_str(), &old) == 0) {
        exists = true;
        if (S_ISLNK(old.st_mode)) {
            char resolved[PATH_MAX];
            if (::realpath(path.c_str(), resolved)) {
                target = resolved;
                if (::stat(resolved, &old) != 0) {
                    *error = "cannot write " + path + ": " + std::strerror(errno);
                    return false;
                }
            } else if (errno == ENOENT) {  // dangling: create what it points at
                char link[PATH_MAX];
                const ssize_t n = ::readlink(path.c_str(), link, sizeof link - 1);
                if (n <= 0) {
                    *error = "cannot write " + path + ": " + std::strerror(n < 0 ? errno : ENOENT);
                    return false;
                }
                const std::string to(link, static_cast<size_t>(n));
                const size_t slash = path.rfind('/');
                target = to[0] == '/' || slash == std::string::npos ? to : path.substr(0, slash + 1) + to;
                exists = false;
            } else {
                *error = "cannot write " + path + ": " + std::strerror(errno);
                return false;
            }
        }
        if (exists && !S_ISREG(old.st_mode)) {
            *error = "cannot write " + path + (target != path ? " (-> " + target + ")" : std::string()) + ": it is " +
                     file_kind(old.st_mode) + ", not a regular file; refusing to replace it";
            return false;
        }
    } else if (errno != ENOENT) {
        *error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    const size_t slash = target.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : target.substr(0, slash));
    const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);
    std::string tmp;
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        tmp = dir + "/." + base + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(attempt);
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) {
        *error = "cannot create a temporary file next to " + target + ": " + std::strerror(errno);
        return false;
    }
    auto fail = [&](const char *what) {
        *error = "cannot write " + path + ": " + what + ": " + std::strerror(errno);
        if (fd >= 0) ::close(fd);
        ::unlink(tmp.c_str());
        return false;
    };
    if (exists) {
        struct stat now;
        if (::fstat(fd, &now) != 0) return fail("fstat");
        if ((now.st_uid != old.st_uid || now.st_gid != old.st_gid) && ::fchown(fd, old.st_uid, old.st_gid) != 0)
            return fail("cannot keep the owner");
        if (::fchmod(fd, old.st_mode & 07777) != 0) return fail("cannot keep the mode");
    }
    size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (n == 0) errno = EIO;
            return fail("write");
        }
        done += static_cast<size_t>(n);
    }
    if (::fsync(fd) != 0) return fail("fsync");
    const int rc = ::close(fd);
    fd = -1;
    if (rc != 0) return fail("close");
    if (::rename(tmp.c_str(), target.c_str()) != 0) return fail("rename");
    return true;
}

} // namespace vcp
