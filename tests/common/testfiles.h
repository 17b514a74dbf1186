#pragma once

// Helpers shared by the test programs: real files on disk in a temporary folder.

#include <QByteArray>
#include <QFile>
#include <QTemporaryDir>
#include <QtGlobal>

namespace skytrace::test {

// Writes `content` to `name` inside `dir` and returns the path; a test cannot go on without it.
inline QString writeTestFile(const QTemporaryDir &dir, const QString &name, const QByteArray &content)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(content) != content.size())
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

} // namespace skytrace::test
