#pragma once

// Checks done before any reader touches a path (data files, the project, the basemap): it exists,
// is a regular file (never a FIFO, device or socket, which would block or never end), can be read.
// The Error names the path and says which of these is wrong.

#include "util/expected.h"

#include <QString>

namespace skytrace {

Status checkInputFile(const QString &path);

} // namespace skytrace
