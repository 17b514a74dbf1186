#include "export/atomicwrite.h"

#include <QFileInfo>

#ifdef Q_OS_UNIX
#include <QRandomGenerator>

#include <cerrno>
#include <cstring>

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

} // namespace

Status writeFileAtomically(const QString &path, const QByteArray &data)
{
    const QFileInfo info(path);
    if (info.exists() && !info.isFile())
        return writeError(path, QStringLiteral("not a regular file"));
    const QByteArray target = QFile::encodeName(info.absoluteFilePath());
    const QByteArray folder = QFile::encodeName(info.absolutePath());

    TemporaryFile tmp;
    if (const int e = tmp.create(target))
        return writeError(path, systemReason(e));
    // Keep the permissions of the file being replaced.
    struct stat old;
    if (::stat(target.constData(), &old) == 0)
        ::fchmod(tmp.fd(), old.st_mode & 07777);
    if (const int e = writeAll(tmp.fd(), data.constData(), data.size()))
        return writeError(path, systemReason(e));
    if (::fsync(tmp.fd()) != 0)
        return writeError(path, systemReason(errno));
    struct stat written;
    if (::fstat(tmp.fd(), &written) != 0)
        return writeError(path, systemReason(errno));
    if (qint64(written.st_size) != qint64(data.size()))
        return writeError(path,
            QStringLiteral("only %1 of %2 bytes reached the disk")
                .arg(qint64(written.st_size))
                .arg(data.size()));
    if (const int e = tmp.close())
        return writeError(path, systemReason(e));
    if (::rename(tmp.name().constData(), target.constData()) != 0)
        return writeError(path, systemReason(errno));
    tmp.release();
    // The rename is durable only once the folder is on disk too. Some file systems cannot sync a
    // folder (EINVAL); the file itself is complete either way.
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

Status writeFileAtomically(const QString &path, const QByteArray &data)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return writeError(path, file.errorString());
    if (file.write(data) != data.size() || !file.flush() || file.size() != data.size()) {
        const QString why = file.errorString();
        file.cancelWriting();
        return writeError(path, why);
    }
    if (!file.commit())
        return writeError(path, file.errorString());
    return Ok {};
}

#endif

} // namespace skytrace
