#include "outputstage.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace skytrace {

namespace {

QString lastError() { return QString::fromLocal8Bit(std::strerror(errno)); }

// Best effort: makes renames durable (the files themselves were fsync'ed when written).
void syncFolder(const QString &folder)
{
    const int fd = ::open(QFile::encodeName(folder).constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

bool statPath(const QString &path, struct stat *st)
{
    return ::lstat(QFile::encodeName(path).constData(), st) == 0;
}

} // namespace

OutputStage::OutputStage(const QString &outDir)
    : m_out(QDir::cleanPath(QFileInfo(outDir).absoluteFilePath()))
{ }

bool OutputStage::isRunOutputName(const QString &name)
{
    // The figure stems are figureKindName()'s (tst_headless checks that they agree); spelled out
    // here because a build without the GUI writes no figures yet must still recognise them.
    static const QRegularExpression kFigure(
        QStringLiteral("^(trajectory|speed|cdf|segments)(-[0-9]+)?\\.(png|pdf|svg)$"));
    static const QStringList kFixed { QStringLiteral("report.json"), QStringLiteral("points.csv"),
        QStringLiteral("segments.csv"), QStringLiteral("overall.csv"), QStringLiteral("segments.md"),
        QStringLiteral("segments.tex"), QStringLiteral("tracks.gpx"), QStringLiteral("tracks.kml"),
        QStringLiteral("tracks.geojson"), QStringLiteral("strategies.csv"), QStringLiteral("strategies.md"),
        QStringLiteral("strategies.tex") };
    return kFixed.contains(name) || kFigure.match(name).hasMatch();
}

Status OutputStage::open()
{
    const QFileInfo out(m_out);
    if (out.exists() && !out.isDir())
        return makeError(
            QStringLiteral("cannot create the output folder: a file of that name exists"), m_out);
    m_fresh = !out.exists();
    const QString parent = out.absolutePath();
    if (m_fresh && !QDir().mkpath(parent))
        return makeError(QStringLiteral("cannot create the output folder"), m_out);

    // The swap needs the staging folder on --out's own file system, as its sibling: not possible
    // for a --out that is a symbolic link or a mount point.
    struct stat outStat
    { };
    struct stat parentStat
    { };
    // Nor for the folder the user is in (or one above it): swapped away, it would leave their shell
    // in a deleted folder.
    const QString cwd = QDir::currentPath();
    const bool holdsCwd = cwd == m_out || cwd.startsWith(m_out + QLatin1Char('/'));
    m_inside = !m_fresh
        && (out.isSymLink() || holdsCwd || !statPath(m_out, &outStat) || !statPath(parent, &parentStat)
            || outStat.st_dev != parentStat.st_dev);
    if (!m_inside) {
        m_stage.emplace(
            parent + QStringLiteral("/.") + out.fileName() + QStringLiteral(".skytrace-staging-XXXXXX"));
        if (!m_stage->isValid() && !m_fresh)
            m_inside = true; // e.g. the parent folder is not writable, --out is
    }
    if (m_inside)
        m_stage.emplace(m_out + QStringLiteral("/.skytrace-staging-XXXXXX"));
    if (!m_stage->isValid())
        return makeError(
            QStringLiteral("cannot create the output folder: %1").arg(m_stage->errorString()), m_out);
    if (m_fresh) {
        // QTemporaryDir makes it 0700; the folder it becomes gets what mkdir would give it.
        const mode_t mask = ::umask(0);
        ::umask(mask);
        ::chmod(QFile::encodeName(path()).constData(), 0777 & ~mask);
    } else if (!m_inside) {
        ::chmod(QFile::encodeName(path()).constData(), outStat.st_mode & 07777);
    }
    return Ok {};
}

Error OutputStage::named(Error e) const
{
    if (e.file.startsWith(path()))
        e.file = m_out + e.file.mid(path().size());
    return e;
}

Status OutputStage::commit(const QStringList &names, QStringList *warnings)
{
    if (m_fresh) {
        if (::rename(QFile::encodeName(path()).constData(), QFile::encodeName(m_out).constData()) != 0)
            return makeError(
                QStringLiteral("cannot move the outputs into place: %1").arg(lastError()), m_out);
        m_stage->setAutoRemove(false);
        syncFolder(QFileInfo(m_out).absolutePath());
        return Ok {};
    }
    if (!m_inside)
        return commitBySwap(names, warnings);
    return commitFileByFile(names);
}

Status OutputStage::commitBySwap(const QStringList &names, QStringList *warnings)
{
    // The user's own entries of --out: files hard-linked into the staging folder (so they are in
    // the new folder the moment it appears), folders moved back after the swap.
    const QDir out(m_out);
    QStringList folders;
    const QStringList entries
        = out.entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot);
    for (const QString &name : entries) {
        if (names.contains(name) || isRunOutputName(name)
            || name.startsWith(QLatin1String(".skytrace-staging-")))
            continue;
        const QString from = m_out + QLatin1Char('/') + name;
        struct stat st
        { };
        if (!statPath(from, &st))
            continue; // gone meanwhile
        if (S_ISDIR(st.st_mode)) {
            folders << name;
            continue;
        }
        const QByteArray to = QFile::encodeName(path() + QLatin1Char('/') + name);
        if (::linkat(AT_FDCWD, QFile::encodeName(from).constData(), AT_FDCWD, to.constData(), 0) != 0)
            return commitFileByFile(names); // no hard links here (e.g. a FAT stick): file by file
    }

    const QByteArray stage = QFile::encodeName(path());
    const QByteArray target = QFile::encodeName(m_out);
    if (::renameat2(AT_FDCWD, stage.constData(), AT_FDCWD, target.constData(), RENAME_EXCHANGE) != 0) {
        if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP || errno == EXDEV || errno == EBUSY)
            return commitFileByFile(names); // the file system cannot swap folders
        return makeError(QStringLiteral("cannot move the outputs into place: %1").arg(lastError()), m_out);
    }
    // The staging path now holds the previous folder: its user folders go back, the rest is removed.
    bool keepPrevious = false;
    for (const QString &name : folders) {
        const QByteArray from = QFile::encodeName(path() + QLatin1Char('/') + name);
        const QByteArray to = QFile::encodeName(m_out + QLatin1Char('/') + name);
        if (::rename(from.constData(), to.constData()) != 0) {
            keepPrevious = true;
            if (warnings)
                *warnings << QStringLiteral("%1: the folder \"%2\" could not be moved back (%3): it is in %4")
                                 .arg(m_out, name, lastError(), path());
        }
    }
    m_stage->setAutoRemove(!keepPrevious);
    syncFolder(QFileInfo(m_out).absolutePath());
    syncFolder(m_out);
    return Ok {};
}

Status OutputStage::commitFileByFile(const QStringList &names)
{
    const QByteArray stage = QFile::encodeName(path());
    const QByteArray out = QFile::encodeName(m_out);
    for (const QString &name : names) {
        const QByteArray from = stage + '/' + QFile::encodeName(name);
        const QByteArray to = out + '/' + QFile::encodeName(name);
        if (::rename(from.constData(), to.constData()) != 0)
            return makeError(QStringLiteral("cannot move into place: %1").arg(lastError()),
                m_out + QLatin1Char('/') + name);
    }
    syncFolder(m_out);
    return Ok {}; // the emptied staging folder is removed with m_stage
}

} // namespace skytrace
