#pragma once

// An OpenImageIO output proxy over an AtomicFile, so that image encoders
// write straight into the temporary file and every write is checked.
// OpenImageIO's own file proxy writes through a FILE* and does not check
// fclose(), and its PNG and JPEG writers ignore short writes: on a full disk
// they "succeed" with a truncated file. Through this proxy, the first failed
// write is kept in the AtomicFile, and the caller refuses to commit.
//
// Private to the image and export code (it includes OpenImageIO).

#include "image/AtomicFile.h"

#include <OpenImageIO/filesystem.h>

namespace ts {

class AtomicFileProxy final : public OIIO::Filesystem::IOProxy
{
public:
    explicit AtomicFileProxy(AtomicFile &file)
        : IOProxy(file.temporaryPath(), Write)
        , m_file(file)
    { }
    const char *proxytype() const override { return "texsketch-atomic"; }
    void close() override { } // the owner commits or abandons
    bool opened() const override { return m_file.isOpen(); }
    int64_t tell() override { return static_cast<int64_t>(m_file.position()); }
    bool seek(int64_t offset) override
    {
        if (offset < 0)
            return false;
        m_file.seek(static_cast<std::uint64_t>(offset));
        return true;
    }
    size_t write(const void *buf, size_t size) override { return m_file.write(buf, size) ? size : 0; }
    size_t pwrite(const void *buf, size_t size, int64_t offset) override
    {
        return offset >= 0 && m_file.writeAt(buf, size, static_cast<std::uint64_t>(offset)) ? size : 0;
    }
    size_t read(void *buf, size_t size) override
    {
        const size_t n = m_file.readAt(buf, size, m_file.position());
        m_file.seek(m_file.position() + n);
        return n;
    }
    size_t pread(void *buf, size_t size, int64_t offset) override
    {
        return offset >= 0 ? m_file.readAt(buf, size, static_cast<std::uint64_t>(offset)) : 0;
    }
    size_t size() const override { return static_cast<size_t>(m_file.size()); }
    void flush() const override { }

private:
    AtomicFile &m_file;
};

} // namespace ts
