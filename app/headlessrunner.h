#pragma once

// The headless run (DESIGN §9): project → analysis → report.json, points.csv, tables and figures in
// the output folder. Returns the process exit code; one line on `err` for bad input (naming the file,
// line and problem) or an output that cannot be written.

#include "commandline.h"

#include <QStringList>
#include <QTextStream>

namespace skytrace {

int runHeadless(const CommandLine &options, QTextStream &out, QTextStream &err);

// The written files as the run's "wrote …" line lists them: the pages of a figure written as several
// files ("segments.png", "segments.pdf", …, "segments-72.svg", in order) become one entry
// "segments.png … segments-72.svg (72 pages)", so that a long flight's line stays readable; every
// other name is listed as it is.
QString summarizeFileNames(const QStringList &names);

} // namespace skytrace
