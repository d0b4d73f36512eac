#include "image/AtomicFile.h"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ts {
namespace {

/// The folder of `path` ("." for a bare name) and its last component.
void splitPath(const std::string &path, std::string &folder, std::string &name)
{
    const std::size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) {
        folder = ".";
        name = path;
    } else {
        folder = slash == 0 ? "/" : path.substr(0, slash);
        name = path.substr(slash + 1);
    }
}

/// A symbolic link is replaced through: the file it points to gets the new
/// content, and the link stays.
std::string resolveLink(const std::string &path)
{
    struct stat st { };
    if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode))
        return path;
    char resolved[PATH_MAX];
    if (::realpath(path.c_str(), resolved))
        return resolved;
    return path; // a dangling link: replaced by the file
}

} // namespace

AtomicFile::AtomicFile(std::string path)
    : m_path(resolveLink(path))
{ }

AtomicFile::~AtomicFile()
{
    if (!m_committed)
        abandon();
}

bool AtomicFile::fail(const char *step, int error)
{
    if (m_error.empty())
        m_error = std::string(step) + ": " + std::strerror(error);
    return false;
}

bool AtomicFile::open()
{
    if (m_fd >= 0 || failed())
        return !failed();
    std::string folder, name;
    splitPath(m_path, folder, name);
    if (name.empty())
        return fail("cannot create the file", EISDIR);
    struct stat st { };
    if (::stat(m_path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        return fail("cannot create the file", EISDIR);
    std::string pattern = (folder == "/" ? std::string() : folder) + "/." + name + "-XXXXXX";
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    const int fd = ::mkostemp(buffer.data(), O_CLOEXEC);
    if (fd < 0)
        return fail("cannot create the file", errno);
    m_fd = fd;
    m_temp = buffer.data();
    m_pos = m_size = 0;
    return true;
}

bool AtomicFile::write(const void *data, std::size_t size)
{
    if (!writeAt(data, size, m_pos))
        return false;
    m_pos += size;
    return true;
}

bool AtomicFile::writeAt(const void *data, std::size_t size, std::uint64_t offset)
{
    if (failed())
        return false;
    if (m_fd < 0)
        return fail("cannot write the file", EBADF);
    const auto *p = static_cast<const char *>(data);
    std::size_t done = 0;
    while (done < size) {
        const ssize_t n = ::pwrite(m_fd, p + done, size - done, static_cast<off_t>(offset + done));
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return fail("cannot write the file", errno);
        }
        if (n == 0)
            return fail("cannot write the file", ENOSPC);
        done += static_cast<std::size_t>(n);
    }
    if (offset + size > m_size)
        m_size = offset + size;
    return true;
}

std::size_t AtomicFile::readAt(void *data, std::size_t size, std::uint64_t offset) const
{
    if (m_fd < 0)
        return 0;
    auto *p = static_cast<char *>(data);
    std::size_t done = 0;
    while (done < size) {
        const ssize_t n = ::pread(m_fd, p + done, size - done, static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            break;
        done += static_cast<std::size_t>(n);
    }
    return done;
}

bool AtomicFile::checkRoom()
{
    if (failed() || m_fd < 0)
        return !failed();
    struct stat st { };
    if (::fstat(m_fd, &st) != 0)
        return true;
    const std::vector<char> zeros(64 * 1024, 0);
    const bool ok = writeAt(zeros.data(), zeros.size(), static_cast<std::uint64_t>(st.st_size));
    if (::ftruncate(m_fd, st.st_size) != 0 && ok)
        return fail("cannot write the file", errno);
    return ok;
}

bool AtomicFile::commit()
{
    if (failed() || m_committed)
        return !failed();
    if (m_fd < 0)
        return fail("cannot write the file", EBADF);
    // The permissions of the file it replaces; a new file gets rw-r--r--
    // (the temporary is private until now).
    struct stat st { };
    const mode_t mode = ::stat(m_path.c_str(), &st) == 0 ? (st.st_mode & 07777) : 0644;
    if (::fsync(m_fd) != 0 && errno != EINVAL && errno != EROFS) {
        const int e = errno;
        abandon();
        return fail("cannot write the file", e);
    }
    ::fchmod(m_fd, mode); // best effort: some file systems have no permissions
    const int fd = m_fd;
    m_fd = -1;
    if (::close(fd) != 0 && errno != EINTR) {
        const int e = errno;
        abandon();
        return fail("cannot write the file", e);
    }
    if (::rename(m_temp.c_str(), m_path.c_str()) != 0) {
        const int e = errno;
        abandon();
        return fail("cannot replace the file", e);
    }
    m_committed = true;
    m_temp.clear();
    // The rename is in the folder: flush it too, so that it survives a power
    // cut. The new file is in place already, so a failure here changes nothing.
    std::string folder, name;
    splitPath(m_path, folder, name);
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return true;
}

void AtomicFile::abandon()
{
    if (m_fd >= 0) {
        ::close(m_fd);
        m_fd = -1;
    }
    if (!m_temp.empty()) {
        ::unlink(m_temp.c_str());
        m_temp.clear();
    }
}

Expected<void> writeFileAtomically(const std::string &path, std::span<const std::uint8_t> bytes)
{
    AtomicFile file(path);
    if (!file.open() || !file.write(bytes.data(), bytes.size()) || !file.commit())
        return Error::failed(file.error());
    return {};
}

AtomicFile &AtomicFileSet::add(std::string path)
{
    m_files.push_back(std::make_unique<AtomicFile>(std::move(path)));
    return *m_files.back();
}

bool AtomicFileSet::commitAll()
{
    for (auto &file : m_files)
        if (!file->commit()) {
            m_error = file->error();
            m_files.clear(); // abandons the rest
            return false;
        }
    m_files.clear();
    return true;
}

} // namespace ts
