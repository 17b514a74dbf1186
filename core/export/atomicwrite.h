#pragma once

// Every output file is written atomically (QSaveFile: a temporary beside the target, renamed on
// success), so a failed or interrupted write never leaves a truncated file where a good one was.

#include "util/expected.h"

#include <QByteArray>
#include <QString>

namespace skytrace {

Status writeFileAtomically(const QString &path, const QByteArray &data);

} // namespace skytrace
