#pragma once

// Checks done before any reader touches a path: it exists, is a regular file, can be read.
// The Error names the path and says which of these is wrong.

#include "util/expected.h"

#include <QString>

namespace skytrace {

Status checkInputFile(const QString &path);

} // namespace skytrace
