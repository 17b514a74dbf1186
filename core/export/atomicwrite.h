#pragma once

// Every output file (projects, autosave, headless outputs, exports) is written atomically: the bytes
// go to a new temporary file beside the target, every write() is checked, the file is fsync'ed and
// its size compared with what was meant to be written, and only then is it renamed over the target
// and the folder fsync'ed. On any failure the temporary is removed, the target is left exactly as it
// was (a good file is never replaced by a short or empty one) and the Error names the target and the
// system's reason ("No space left on device").
// Not QSaveFile: on Qt 6.4 it buffers writes under 16 KiB and commit() does not see an ENOSPC of the
// final flush, so a full disk turned a good project into an empty file while reporting success.

#include "util/expected.h"

#include <QByteArray>
#include <QString>

namespace skytrace {

Status writeFileAtomically(const QString &path, const QByteArray &data);

} // namespace skytrace
