#include "util/atomicwrite.h"

#include <QFileInfo>

#ifdef Q_OS_UNIX
#include <QRandomGenerator>

#include <cerrno>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#else
#include <QSaveFile>
#endif

namespace skytrace {

namespace {

Error writeError(const QString &path, const QString &why)
{
    return makeError(
        QStringLiteral("cannot write: %1 (the previous file, if any, is unchanged)").arg(why), path);
}

} // namespace

#ifdef Q_OS_UNIX

namespace {

QString systemReason(int error) { return QString::fromLocal8Bit(std::strerror(error)); }

// Closes the descriptor and removes the temporary unless released (after the rename).
class TemporaryFile
{
public:
    ~TemporaryFile()
    {
        if (m_fd >= 0)
            ::close(m_fd);
        if (!m_name.isEmpty())
            ::unlink(m_name.constData());
    }
    // O_EXCL on a fresh random name: never follows or reuses an existing file; 0666 minus the umask.
    int create(const QByteArray &target)
    {
        for (int attempt = 0; attempt < 100; ++attempt) {
            const QByteArray name
                = target + ".tmp-" + QByteArray::number(QRandomGenerator::global()->generate64(), 36);
            m_fd = ::open(name.constData(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
            if (m_fd >= 0) {
                m_name = name;
                return 0;
            }
            if (errno != EEXIST)
                return errno;
        }
        return EEXIST;
    }
    int fd() const noexcept { return m_fd; }
    const QByteArray &name() const noexcept { return m_name; }
    int close() noexcept
    {
        const int rc = ::close(m_fd);
        m_fd = -1;
        return rc == 0 ? 0 : errno;
    }
    void release() noexcept { m_name.clear(); }

private:
    int m_fd = -1;
    QByteArray m_name;
};

int writeAll(int fd, const char *p, qint64 size) noexcept
{
    while (size > 0) {
        const ssize_t n = ::write(fd, p, size_t(std::min<qint64>(size, qint64(1) << 30)));
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return errno;
        }
        if (n == 0)
            return ENOSPC;
        p += n;
        size -= n;
    }
    return 0;
}

constexpr qsizetype kBufferSize = qsizetype(1) << 20;

} // namespace

struct AtomicFile::Impl
{
    QString path;
    QByteArray target;
    TemporaryFile tmp;
    std::string buffer;
    qint64 appended = 0;
    bool open = false;
    int error = 0; // the first failing write's errno

    void writeOut(const char *p, qsizetype n)
    {
        if (error == 0)
            error = writeAll(tmp.fd(), p, n);
    }
    void flush()
    {
        writeOut(buffer.data(), qsizetype(buffer.size()));
        buffer.clear();
    }
};

AtomicFile::AtomicFile(const QString &path)
    : m_impl(std::make_unique<Impl>())
{
    m_impl->path = path;
}

AtomicFile::~AtomicFile() = default;

Status AtomicFile::open()
{
    Impl &d = *m_impl;
    const QFileInfo info(d.path);
    if (info.exists() && !info.isFile())
        return writeError(d.path, QStringLiteral("not a regular file"));
    d.target = QFile::encodeName(info.absoluteFilePath());
    if (const int e = d.tmp.create(d.target))
        return writeError(d.path, systemReason(e));
    // Keep the permissions of the file being replaced.
    struct stat old;
    if (::stat(d.target.constData(), &old) == 0)
        ::fchmod(d.tmp.fd(), old.st_mode & 07777);
    d.buffer.reserve(std::size_t(kBufferSize));
    d.open = true;
    return Ok {};
}

void AtomicFile::append(const char *data, qsizetype size)
{
    Impl &d = *m_impl;
    if (!d.open || d.error != 0 || size <= 0)
        return;
    d.appended += size;
    if (qsizetype(d.buffer.size()) + size > kBufferSize)
        d.flush();
    if (size >= kBufferSize)
        d.writeOut(data, size); // a large block goes straight to the file
    else
        d.buffer.append(data, std::size_t(size));
}

qint64 AtomicFile::size() const noexcept { return m_impl->appended; }

Status AtomicFile::commit()
{
    Impl &d = *m_impl;
    const QString &path = d.path;
    if (!d.open)
        return writeError(path, QStringLiteral("the file was not opened"));
    d.open = false;
    d.flush();
    if (d.error != 0)
        return writeError(path, systemReason(d.error));
    if (::fsync(d.tmp.fd()) != 0)
        return writeError(path, systemReason(errno));
    struct stat written;
    if (::fstat(d.tmp.fd(), &written) != 0)
        return writeError(path, systemReason(errno));
    if (qint64(written.st_size) != d.appended)
        return writeError(path,
            QStringLiteral("only %1 of %2 bytes reached the disk")
                .arg(qint64(written.st_size))
                .arg(d.appended));
    if (const int e = d.tmp.close())
        return writeError(path, systemReason(e));
    if (::rename(d.tmp.name().constData(), d.target.constData()) != 0)
        return writeError(path, systemReason(errno));
    d.tmp.release();
    // The rename is durable only once the folder is on disk too. Some file systems cannot sync a
    // folder (EINVAL); the file itself is complete either way.
    const QByteArray folder = QFile::encodeName(QFileInfo(path).absolutePath());
    const int dirFd = ::open(folder.constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirFd >= 0) {
        const int rc = ::fsync(dirFd);
        const int e = errno;
        ::close(dirFd);
        if (rc != 0 && e != EINVAL && e != EROFS)
            return makeError(
                QStringLiteral("written, but the folder could not be synced: %1").arg(systemReason(e)), path);
    }
    return Ok {};
}

#else

// Elsewhere QSaveFile, every write and the final flush checked.
struct AtomicFile::Impl
{
    QString path;
    std::unique_ptr<QSaveFile> file;
    qint64 appended = 0;
    bool failed = false;
};

AtomicFile::AtomicFile(const QString &path)
    : m_impl(std::make_unique<Impl>())
{
    m_impl->path = path;
}

AtomicFile::~AtomicFile()
{
    if (m_impl->file)
        m_impl->file->cancelWriting();
}

Status AtomicFile::open()
{
    m_impl->file = std::make_unique<QSaveFile>(m_impl->path);
    if (!m_impl->file->open(QIODevice::WriteOnly))
        return writeError(m_impl->path, m_impl->file->errorString());
    return Ok {};
}

void AtomicFile::append(const char *data, qsizetype size)
{
    Impl &d = *m_impl;
    if (!d.file || d.failed || size <= 0)
        return;
    d.appended += size;
    d.failed = d.file->write(data, size) != size;
}

qint64 AtomicFile::size() const noexcept { return m_impl->appended; }

Status AtomicFile::commit()
{
    Impl &d = *m_impl;
    if (!d.file)
        return writeError(d.path, QStringLiteral("the file was not opened"));
    const std::unique_ptr<QSaveFile> file = std::move(d.file);
    if (d.failed || !file->flush() || file->size() != d.appended) {
        const QString why = file->errorString();
        file->cancelWriting();
        return writeError(d.path, why);
    }
    if (!file->commit())
        return writeError(d.path, file->errorString());
    return Ok {};
}

#endif

Status writeFileAtomically(const QString &path, const QByteArray &data)
{
    AtomicFile file(path);
    if (Status s = file.open(); !s)
        return s;
    file.append(data.constData(), data.size());
    return file.commit();
}

} // namespace skytrace
