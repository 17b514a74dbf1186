#include "export/atomicwrite.h"

#include <QSaveFile>

namespace skytrace {

Status writeFileAtomically(const QString &path, const QByteArray &data)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return makeError(QStringLiteral("cannot write: %1").arg(file.errorString()), path);
    if (file.write(data) != data.size()) {
        const QString why = file.errorString();
        file.cancelWriting();
        return makeError(QStringLiteral("cannot write: %1").arg(why), path);
    }
    if (!file.commit())
        return makeError(QStringLiteral("cannot write: %1").arg(file.errorString()), path);
    return Ok {};
}

} // namespace skytrace
