#include "data/timestamp.h"

#include <QDateTime>

namespace skytrace {

QString formatUtcMs(TimeNs t)
{
    TimeNs ms = t / kNsPerMs;
    if (t % kNsPerMs < 0)
        --ms; // floor for times before 1970
    return QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC).toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzzZ"));
}

} // namespace skytrace
