#pragma once

// Replacing a file so that no moment of a save can lose it. Every file
// TexSketch writes (projects, image exports, layered exports, maps) goes
// through this class:
//
//   1. the new content goes into a temporary file in the target's folder
//      (".NAME-XXXXXX", created with mkstemp, mode 0600), and every write
//      is checked: a full disk (ENOSPC), a file-size limit (EFBIG) or an I/O
//      error is the error of the save, with the system's own words;
//   2. commit() flushes it to the disk (fsync), gives it the permissions of
//      the file it replaces (a new file gets rw-r--r--), closes it (checked
//      too), renames it over the target (atomic on POSIX file systems) and
//      flushes the folder, so the rename itself survives a power cut;
//   3. anything short of a successful commit() removes the temporary, and
//      the target is never opened for writing.
//
// So a crash, a kill or a full disk at any moment leaves at the target
// either the old file, whole, or the new one, whole. A kill (SIGKILL, power
// loss) can leave the hidden temporary behind, never a broken target.

#include "model/Expected.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace ts {

class AtomicFile
{
public:
    explicit AtomicFile(std::string path);
    ~AtomicFile(); ///< abandon() unless committed
    AtomicFile(const AtomicFile &) = delete;
    AtomicFile &operator=(const AtomicFile &) = delete;

    /// Creates the temporary file. False on failure, with error() set
    /// (e.g. "Permission denied" for a folder that cannot be written).
    bool open();
    /// Writes at the current position, or at `offset` (for encoders that
    /// seek back). False on failure; the first error is kept and every later
    /// call fails too.
    bool write(const void *data, std::size_t size);
    bool writeAt(const void *data, std::size_t size, std::uint64_t offset);
    /// Reads back what was written (some encoders read their own output).
    std::size_t readAt(void *data, std::size_t size, std::uint64_t offset) const;
    void seek(std::uint64_t offset) { m_pos = offset; }
    std::uint64_t position() const { return m_pos; }
    std::uint64_t size() const { return m_size; }

    /// For a temporary that a library wrote by name and whose error lost
    /// the system's reason: tries to write 64 KiB more at its end (then cuts
    /// them off again). On a full disk or past a file-size limit this fails,
    /// and error() says why. Returns false then.
    bool checkRoom();

    /// Makes the new content the target's (steps 2 above). False on failure,
    /// with error() set; the target is then as it was.
    bool commit();
    /// Removes the temporary; the target stays as it was.
    void abandon();

    bool isOpen() const { return m_fd >= 0; }
    bool failed() const { return !m_error.empty(); }
    /// What went wrong, in the system's words ("No space left on device"),
    /// prefixed with the step ("cannot write the file: ...").
    const std::string &error() const { return m_error; }
    const std::string &path() const { return m_path; }
    const std::string &temporaryPath() const { return m_temp; }

private:
    bool fail(const char *step, int error);

    std::string m_path;
    std::string m_temp;
    std::string m_error;
    int m_fd = -1;
    std::uint64_t m_pos = 0;
    std::uint64_t m_size = 0;
    bool m_committed = false;
};

/// Several files replaced together (an export of several maps): each is
/// written to its own temporary, and commitAll() renames them over their
/// targets only once every one is complete. Until then no target is
/// touched; destroying the set without commitAll() removes the temporaries
/// and leaves every target as it was. (The renames themselves are one after
/// the other: a failure among them, which a full disk cannot cause since
/// the data are already on it, leaves the earlier targets replaced.)
class AtomicFileSet
{
public:
    /// A new member for `path`, to open() and write; owned by the set.
    AtomicFile &add(std::string path);
    /// Commits every member in order; false at the first failure, with
    /// error() set (the later members are then abandoned).
    bool commitAll();
    const std::string &error() const { return m_error; }
    std::size_t size() const { return m_files.size(); }

private:
    std::vector<std::unique_ptr<AtomicFile>> m_files;
    std::string m_error;
};

/// All of `bytes` to `path` through an AtomicFile. On failure the error's
/// message is AtomicFile::error().
Expected<void> writeFileAtomically(const std::string &path, std::span<const std::uint8_t> bytes);

} // namespace ts
