#include <fourveo/mesh/file_io.h>

#include <fourveo/mesh/message_text.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fourveo {

namespace {

// `what` is marked for "fourveo::mesh"; the system's reason (strerror) stays as the C library
// gives it.
bool fail(std::string *error, const std::string &path, const char *what, int err) {
    if (error) {
        *error = path + ": " + meshText(what);
        if (err != 0)
            *error += std::string(": ") + std::strerror(err);
    }
    return false;
}

} // namespace

InputFile::~InputFile() {
    if (m_fd >= 0)
        ::close(m_fd);
}

bool InputFile::open(const std::string &path, std::string *error) {
    m_path = path;
    // O_NONBLOCK: opening a FIFO without a writer returns at once instead of waiting for one.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) {
        const int err = errno;
        struct stat info {};
        // A socket cannot be opened at all (ENXIO): say what it is rather than the system's words.
        if (::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode) && !S_ISDIR(info.st_mode))
            return fail(error, path, QT_TRANSLATE_NOOP("fourveo::mesh", "is not a regular file"),
                        0);
        return fail(error, path, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot open"), err);
    }
    struct stat info {};
    if (::fstat(fd, &info) != 0) {
        const int err = errno;
        ::close(fd);
        return fail(error, path, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot read"), err);
    }
    if (!S_ISREG(info.st_mode)) {
        ::close(fd);
        return fail(error, path,
                    S_ISDIR(info.st_mode)
                        ? QT_TRANSLATE_NOOP("fourveo::mesh", "is a directory")
                        : QT_TRANSLATE_NOOP("fourveo::mesh", "is not a regular file"),
                    0);
    }
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    m_fd = fd;
    m_size = info.st_size > 0 ? static_cast<std::uint64_t>(info.st_size) : 0;
    return true;
}

std::ptrdiff_t InputFile::read(char *into, std::size_t size) {
    for (;;) {
        const ssize_t n = ::read(m_fd, into, size);
        if (n >= 0 || errno != EINTR)
            return n;
    }
}

std::ptrdiff_t InputFile::readAt(char *into, std::size_t size, std::uint64_t offset) {
    for (;;) {
        const ssize_t n = ::pread(m_fd, into, size, static_cast<off_t>(offset));
        if (n >= 0 || errno != EINTR)
            return n;
    }
}

std::string InputFile::readError(int err) {
    return meshText(QT_TRANSLATE_NOOP("fourveo::mesh", "cannot read")) + ": " + std::strerror(err);
}

namespace {

constexpr std::size_t kFirstChunk = std::size_t(1) << 20;

// The whole file into `out`; with `refuseNul`, stops at the first NUL byte and names its line.
bool readWhole(const std::string &path, std::string &out, std::string *error, bool refuseNul) {
    InputFile file;
    if (!file.open(path, error))
        return false;
    try {
        std::string data;
        // The size is a hint (the file may grow or shrink while it is read), and a text file is
        // first looked at in a small piece, so a huge binary one is refused before it is held.
        const std::size_t expected = static_cast<std::size_t>(file.size());
        data.resize(refuseNul ? std::min(expected, kFirstChunk) : expected);
        std::size_t used = 0;
        for (;;) {
            if (used == data.size())
                data.resize(used < expected ? expected : std::max(kFirstChunk, used * 2));
            const std::ptrdiff_t n = file.read(data.data() + used, data.size() - used);
            if (n < 0) {
                if (error)
                    *error = path + ": " + InputFile::readError(errno);
                return false;
            }
            if (n == 0)
                break;
            const char *piece = data.data() + used;
            used += static_cast<std::size_t>(n);
            if (refuseNul) {
                if (const void *nul = std::memchr(piece, '\0', static_cast<std::size_t>(n))) {
                    if (error) {
                        const char *at = static_cast<const char *>(nul);
                        const std::size_t line =
                            1 + static_cast<std::size_t>(
                                    std::count(static_cast<const char *>(data.data()), at, '\n'));
                        *error = path + ":" + std::to_string(line) + ": " +
                                 meshText(QT_TRANSLATE_NOOP(
                                     "fourveo::mesh",
                                     "the file contains a NUL byte (not a text file?)"));
                    }
                    return false;
                }
            }
        }
        data.resize(used);
        out = std::move(data);
        return true;
    } catch (const std::bad_alloc &) {
        return fail(error, path, QT_TRANSLATE_NOOP("fourveo::mesh", "out of memory"), 0);
    }
}

} // namespace

bool readFile(const std::string &path, std::string &out, std::string *error) {
    return readWhole(path, out, error, false);
}

bool readTextFile(const std::string &path, std::string &out, std::string *error) {
    return readWhole(path, out, error, true);
}

namespace {

/// Writes all of `data` to `fd`; 0, or the errno of the write that failed.
int writeAll(int fd, std::string_view data) {
    std::size_t written = 0;
    while (written < data.size()) {
        const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return errno;
        }
        written += static_cast<std::size_t>(n);
    }
    return 0;
}

/// Writes and closes `tmp` without flushing it; removes it on any failure.
bool writeTemporary(const std::string &tmp, std::string_view data, std::string *error) {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0)
        return fail(error, tmp, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot create"), errno);
    if (const int err = writeAll(fd, data)) {
        ::close(fd);
        ::unlink(tmp.c_str());
        return fail(error, tmp, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot write"), err);
    }
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        return fail(error, tmp, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot close"), err);
    }
    return true;
}

} // namespace

AtomicFileWriter::~AtomicFileWriter() {
    abandon();
}

void AtomicFileWriter::abandon() {
    if (m_fd < 0)
        return;
    ::close(m_fd);
    ::unlink(m_tmp.c_str());
    m_fd = -1;
}

bool AtomicFileWriter::open(const std::string &path, std::string *error) {
    abandon();
    // Through a symbolic link the file it points to is replaced, not the link; and the new file
    // keeps the old one's permissions (a scene kept private stays private).
    m_target = path;
    struct stat info {};
    if (::lstat(path.c_str(), &info) == 0 && S_ISLNK(info.st_mode)) {
        if (char *resolved = ::realpath(path.c_str(), nullptr)) {
            m_target = resolved;
            std::free(resolved);
        }
    }
    const bool replaces = ::stat(m_target.c_str(), &info) == 0 && S_ISREG(info.st_mode);
    m_tmp = m_target + ".tmp";
    m_fd = ::open(m_tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (m_fd < 0)
        return fail(error, m_tmp, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot create"), errno);
    // Best effort, as editors do: the file could be someone else's, whose mode we may not set.
    if (replaces)
        (void)::fchmod(m_fd, info.st_mode & 07777);
    return true;
}

bool AtomicFileWriter::write(std::string_view data, std::string *error) {
    if (m_fd < 0)
        return fail(error, m_tmp, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot write"), EBADF);
    if (const int err = writeAll(m_fd, data)) {
        abandon();
        return fail(error, m_tmp, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot write"), err);
    }
    return true;
}

bool AtomicFileWriter::commit(std::string *error) {
    if (m_fd < 0)
        return fail(error, m_tmp, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot write"), EBADF);
    // The data must be on disk before the rename makes it visible under the real name.
    if (::fsync(m_fd) != 0) {
        const int err = errno;
        abandon();
        return fail(error, m_tmp, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot flush"), err);
    }
    const int fd = std::exchange(m_fd, -1);
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(m_tmp.c_str());
        return fail(error, m_tmp, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot close"), err);
    }
    return renameIntoPlace(m_tmp, m_target, error);
}

bool writeFileAtomically(const std::string &path, std::string_view data, std::string *error) {
    AtomicFileWriter file;
    return file.open(path, error) && file.write(data, error) && file.commit(error);
}

bool writeUnflushedFile(const std::string &tmpPath, std::string_view data, std::string *error) {
    return writeTemporary(tmpPath, data, error);
}

bool flushFileSystem(const std::string &folder, std::string *error) {
    const std::string where = folder.empty() ? std::string(".") : folder;
    const int fd = ::open(where.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
        return fail(error, where, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot open"), errno);
#ifdef __linux__
    const bool flushed = ::syncfs(fd) == 0;
#else
    ::sync(); // flushes every file system; POSIX has nothing narrower
    const bool flushed = true;
#endif
    const int err = errno;
    ::close(fd);
    return flushed || fail(error, where, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot flush"), err);
}

bool renameIntoPlace(const std::string &tmpPath, const std::string &path, std::string *error) {
    if (::rename(tmpPath.c_str(), path.c_str()) == 0)
        return true;
    const int err = errno;
    ::unlink(tmpPath.c_str());
    return fail(error, path, QT_TRANSLATE_NOOP("fourveo::mesh", "cannot replace"), err);
}

} // namespace fourveo
