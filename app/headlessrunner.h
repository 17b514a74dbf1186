#pragma once

// The headless run (DESIGN §9): project → analysis → report.json, points.csv, tables and figures in
// the output folder. Returns the process exit code; one line on `err` for bad input (naming the file,
// line and problem) or an output that cannot be written.

#include "commandline.h"

#include <QTextStream>

namespace skytrace {

int runHeadless(const CommandLine &options, QTextStream &out, QTextStream &err);

} // namespace skytrace
