#include "io/inputfile.h"

#include <QFileInfo>

namespace skytrace {

Status checkInputFile(const QString &path)
{
    if (path.isEmpty())
        return makeError(QStringLiteral("no input file given"));
    if (path.contains(QChar(0)))
        return makeError(QStringLiteral("the path contains a NUL character"), path);
    const QFileInfo info(path);
    if (!info.exists())
        return makeError(QStringLiteral("file not found"), path);
    if (info.isDir())
        return makeError(QStringLiteral("is a directory, not a file"), path);
    // A FIFO blocks the reader forever and a device (/dev/zero) never ends: only regular files
    // (or links to them) are read.
    if (!info.isFile())
        return makeError(QStringLiteral("is not a regular file (a device, pipe or socket)"), path);
    if (!info.isReadable())
        return makeError(QStringLiteral("cannot be read (permission denied)"), path);
    return Ok {};
}

} // namespace skytrace
