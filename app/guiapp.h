#pragma once

// The GUI entry point called by main(): creates the QApplication (also for --headless, whose figure
// rendering needs one), sets the organisation and application names used by QSettings and the
// autosave folder, then either runs the headless batch or shows the main window with the demo, the
// given project or nothing (offering crash recovery first).

#include "commandline.h"

namespace skytrace {

int runGuiApplication(int argc, char *argv[], const CommandLine &cl);

// The names of QCoreApplication for QSettings/QStandardPaths (shared with tests).
void setApplicationNames();

} // namespace skytrace
