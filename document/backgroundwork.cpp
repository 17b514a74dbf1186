#include "document/backgroundwork.h"

#include <QThread>
#include <QThreadPool>

#include <algorithm>

namespace skytrace {

QThreadPool *backgroundPool()
{
    static QThreadPool *const pool = [] {
        auto *p = new QThreadPool; // never deleted: jobs are waited for by their owners, not at exit
        p->setObjectName(QStringLiteral("skytrace-background"));
        p->setMaxThreadCount(std::max(8, QThread::idealThreadCount()));
        return p;
    }();
    return pool;
}

} // namespace skytrace
