#pragma once
// File reads and atomic writes shared by every format.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace fourveo {

/// A regular file open for reading. Anything else is refused at open, at once: a FIFO with no
/// writer would block the reader forever, /dev/zero and /dev/urandom never end, and a socket or a
/// device holds no document.
class InputFile {
public:
    InputFile() = default;
    ~InputFile();
    InputFile(const InputFile &) = delete;
    InputFile &operator=(const InputFile &) = delete;

    /// On failure returns false and sets error to "<path>: <reason>" ("is not a regular file",
    /// "is a directory", "cannot open: <system reason>").
    bool open(const std::string &path, std::string *error);
    /// The size when it was opened; a hint, since the file may change while it is read.
    std::uint64_t size() const { return m_size; }
    const std::string &path() const { return m_path; }
    /// Reads up to `size` bytes; the count read, 0 at the end of the file, -1 on an error (errno
    /// says which).
    std::ptrdiff_t read(char *into, std::size_t size);
    /// Reads up to `size` bytes at `offset`, as read() does, without moving the position read()
    /// goes on from (a first pass over the file before the reading proper).
    std::ptrdiff_t readAt(char *into, std::size_t size, std::uint64_t offset);
    /// "cannot read: <the system's reason for err>", for a failed read().
    static std::string readError(int err);

private:
    int m_fd = -1;
    std::uint64_t m_size = 0;
    std::string m_path;
};

/// Reads a whole regular file. On failure returns false and sets error to "<path>: <reason>".
bool readFile(const std::string &path, std::string &out, std::string *error);
/// readFile for a text format that must hold no NUL byte: the reading stops at the first one with
/// "<path>:<line>: the file contains a NUL byte (not a text file?)", so a huge binary file (or
/// one of zeros) is refused at once instead of read whole into memory first.
bool readTextFile(const std::string &path, std::string &out, std::string *error);

/// Writes `path.tmp`, flushes it, then renames it over `path`, so readers never see a partial
/// file and a failed write leaves the old file as it was. The new file keeps the permissions of
/// the one it replaces; a `path` that is a symbolic link has the file it points to replaced
/// (through `<that file>.tmp`), the link staying a link.
bool writeFileAtomically(const std::string &path, std::string_view data, std::string *error);

/// writeFileAtomically in pieces, for a file too large to build whole in memory: open() creates
/// `path.tmp` (next to the file a symbolic link points to, with the permissions of the file it is
/// to replace), write() appends to it, commit() flushes it and renames it over `path`. A failed
/// step, or destruction before commit(), removes `path.tmp` and leaves the old file as it was.
class AtomicFileWriter {
public:
    AtomicFileWriter() = default;
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter &) = delete;
    AtomicFileWriter &operator=(const AtomicFileWriter &) = delete;

    bool open(const std::string &path, std::string *error);
    bool write(std::string_view data, std::string *error);
    bool commit(std::string *error);

private:
    void abandon();

    int m_fd = -1;
    std::string m_target; ///< the file replaced: `path`, or the file its link points to
    std::string m_tmp;
};

// Group commit, for writing many files at once (an OBJ sequence): a flush per file costs a
// journal commit each and serialises the writers, so each file is written to `path.tmp` without
// a flush, a whole batch is made durable with one flush of the file system, and only then is
// each renamed into place. Readers still never see a partial file, and a renamed file is on disk.

/// Writes `tmpPath` (created or truncated) without flushing it; removes it on failure.
bool writeUnflushedFile(const std::string &tmpPath, std::string_view data, std::string *error);
/// Flushes every written file of the file system that holds `folder` to the disk (syncfs).
bool flushFileSystem(const std::string &folder, std::string *error);
/// Renames `tmpPath` over `path`; removes `tmpPath` on failure.
bool renameIntoPlace(const std::string &tmpPath, const std::string &path, std::string *error);

} // namespace fourveo
