#pragma once

// Helpers of the main-window tests (tests/app): the common set-up (used by MainWindowTest, the base
// class in mainwindowtest.h, and by tests that make their own windows), the demo project, finding a
// segment by name, a time's pixel on the timeline and a plot's series by objectName, on the real
// document and views.

#include "document/autosaver.h"
#include "document/document.h"
#include "guiapp.h"

#include "plots/qcpinclude.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QPoint>
#include <QStandardPaths>
#include <QString>

#include <cmath>

namespace skytrace::test {

inline QString demoProject()
{
    return QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json");
}

// For initTestCase(): QStandardPaths' test mode (the user's settings and autosave copies stay
// untouched), no modal message boxes, the application's names (QSettings) with the test's own
// suffix, no recovery copy left by an earlier run. False if the demo experiment is missing.
// The suffix gives every test executable its own autosave folder and settings: ctest runs them in
// parallel (autosave copies are per instance anyway, tests/widgets/tst_autosaver.cpp).
inline bool setUpMainWindowTests()
{
    QStandardPaths::setTestModeEnabled(true);
    qputenv("SKYTRACE_NO_DIALOGS", "1");
    setApplicationNames();
    QCoreApplication::setApplicationName(QCoreApplication::applicationName() + QStringLiteral("-")
        + QFileInfo(QCoreApplication::applicationFilePath()).baseName());
    Autosaver::discardOrphans();
    return QFileInfo::exists(demoProject());
}

inline int segmentIndex(const Document &document, const QString &name)
{
    const auto &segments = document.project().segments;
    for (std::size_t i = 0; i < segments.size(); ++i)
        if (segments[i].name == name)
            return int(i);
    return -1;
}

// The pixel of time t on a plot whose x axis is time (the timeline), halfway up its axis rect.
inline QPoint pixelAt(QCustomPlot *plot, double t)
{
    return { int(std::lround(plot->xAxis->coordToPixel(t))), plot->axisRect()->center().y() };
}

inline QCPAbstractPlottable *plottableNamed(QCustomPlot *plot, const QString &name)
{
    for (int i = 0; i < plot->plottableCount(); ++i)
        if (plot->plottable(i)->objectName() == name)
            return plot->plottable(i);
    return nullptr;
}

} // namespace skytrace::test
