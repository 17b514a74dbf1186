#include "util/folders.h"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace skytrace {

namespace {

// Absolute and clean; canonical when the path exists (links resolved).
QString resolved(const QString &path)
{
    const QFileInfo info(path);
    const QString canonical = info.canonicalFilePath();
    return canonical.isEmpty() ? QDir::cleanPath(info.absoluteFilePath()) : canonical;
}

} // namespace

QStringList temporaryFolders()
{
    QStringList out;
    for (const QString &folder :
        { QDir::tempPath(), QStandardPaths::writableLocation(QStandardPaths::TempLocation) }) {
        if (folder.isEmpty())
            continue;
        const QString r = resolved(folder);
        if (!out.contains(r))
            out << r;
    }
    return out;
}

bool isInsideFolder(const QString &path, const QString &folder)
{
    if (path.isEmpty() || folder.isEmpty())
        return false;
    const QString p = resolved(path), f = resolved(folder);
    if (p == f)
        return true;
    return p.startsWith(f.endsWith(QLatin1Char('/')) ? f : f + QLatin1Char('/'));
}

std::optional<QString> temporaryFolderHolding(const QString &path)
{
    for (const QString &folder : temporaryFolders())
        if (isInsideFolder(path, folder))
            return folder;
    return std::nullopt;
}

} // namespace skytrace
