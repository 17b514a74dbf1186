#include "demolocator.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace skytrace {

QString findDemoProject()
{
    QStringList dirs;
    const QString env = qEnvironmentVariable("SKYTRACE_DEMO_DIR");
    if (!env.isEmpty())
        dirs << env;
    if (QCoreApplication::instance())
        dirs << QCoreApplication::applicationDirPath() + QStringLiteral("/../share/skytrace/demo");
    dirs << QStringLiteral(SKYTRACE_SOURCE_DEMO_DIR);
    for (const QString &dir : dirs) {
        const QString candidate = QDir(dir).absoluteFilePath(QStringLiteral("demo.skytrace.json"));
        if (QFileInfo::exists(candidate))
            return QDir::cleanPath(candidate);
    }
    return {};
}

} // namespace skytrace
