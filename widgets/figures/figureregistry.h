#pragma once

// The figure registry: how each figure of core/export/figurenames.h is built, one row each
// (figureregistry.cpp). FigureExporter reads nothing else about a figure: a new figure is its
// builder in plots/, its name row in core, its row here and a test (docs/ARCHITECTURE.md).
//
// A row's functions, in the order the exporter calls them for one page:
//   build      fills the plot for the page at the plot's current (final, logical) size;
//   settle     optional: after the first layout at `logical`, what depends on pixel sizes (equal
//              scale, labels that fit their bands), leaving the plot laid out (layOutFigure);
//   redecimate optional: the long polylines again for the final ranges and axis rect sizes (only
//              when the export decimates at all);
// and, for the export as a whole: pages (default one), pageSize (default the requested size) and
// skip (a figure left out of "all figures" for this run, such as the CDF without paired estimates).

#include "analysis/analysisrun.h"
#include "export/figurenames.h"
#include "plots/plotstyle.h"

#include <QList>
#include <QSize>
#include <QSizeF>
#include <QString>

class QCustomPlot;

namespace skytrace {

inline constexpr double kFigureLogicalDpi = 96.0; // figures are laid out in 1/96 in units, fonts in points

struct FigureInfo
{
    FigureKind kind;
    int (*pages)(const AnalysisRun &) = nullptr;
    QSizeF (*pageSize)(const AnalysisRun &, QSizeF requested, int page) = nullptr;
    void (*build)(QCustomPlot *, const AnalysisRun &, const PlotStyle &, int page, double resolution)
        = nullptr;
    void (*settle)(QCustomPlot *, const AnalysisRun &, const PlotStyle &, QSize logical, double resolution)
        = nullptr;
    void (*redecimate)(QCustomPlot *, const AnalysisRun &, double resolution) = nullptr;
    bool (*skip)(const AnalysisRun &) = nullptr;
};

// The row of a figure (every FigureKind has one: tst_figureexport checks it).
const FigureInfo &figureInfo(FigureKind kind);

// Lays the plot out at a logical size (the viewport and the layout's margins), as painting will.
void layOutFigure(QCustomPlot *plot, const QSize &logical);

// Size presets of the export dialog.
struct FigureSizePreset
{
    QString name; // "IEEE single column (3.5 in)"
    QSizeF inches; // width × height
};
QList<FigureSizePreset> figureSizePresets(); // single column, double column (custom = any size)

} // namespace skytrace
