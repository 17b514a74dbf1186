#pragma once

// Finds the shipped demo experiment: $SKYTRACE_DEMO_DIR, <prefix>/share/skytrace/demo next to the
// installed binary, or the source tree's resources/demo (for a build tree).

#include <QString>

namespace skytrace {

// Path of demo.skytrace.json, or empty if no demo is found.
QString findDemoProject();

} // namespace skytrace
