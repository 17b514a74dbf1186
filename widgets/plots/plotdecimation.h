#pragma once

// The plot builders' side of util/polylinedecimation (issue #13): long polylines go to QCustomPlot
// decimated to the resolution of the axis rect they are drawn in, so that what QCustomPlot stores and
// draws is bounded by the output's pixels, not by the samples (a ten-hour flight is 356 k truth
// samples). The resolution is in samples per logical pixel (the plot's layout unit, 1/96 in in an
// exported figure): a path's cells are 1/resolution logical pixels, a series has resolution columns
// per logical pixel. The screen uses half-pixel cells at the device pixel ratio, an export the finest
// of its formats (half a PNG pixel at its DPI, 4 samples a point for PDF and SVG). 0 disables
// decimation: every sample is handed over as before.

#include <QSizeF>

#include <span>

class QCPAxisRect;
class QCPCurve;
class QCPGraph;
class QWidget;

namespace skytrace {

// Half-pixel cells on the widget's screen.
double screenDecimationResolution(const QWidget *widget);

// PNG at dpi (half a pixel) and, with vector output, PDF/SVG at 4 samples per point.
double exportDecimationResolution(bool png, int dpi, bool vector);

// The pixel size to decimate for: the axis rect's once laid out, else the plot widget's (which the
// rect will fit in, so the cells are never coarser than the final ones).
QSizeF decimationPixels(const QCPAxisRect *rect);

// Sets a QCPCurve (index-sorted) to the path x(t), y(t) decimated to the axes' current ranges,
// extended by `margin` times their size on each side (a view pans into it before it re-decimates);
// a step in t longer than maxStepS (or NaN in x, y) breaks the line. resolution <= 0: every sample.
// Returns the number of points set.
int setDecimatedPath(QCPCurve *curve, std::span<const double> x, std::span<const double> y,
    std::span<const double> t, double maxStepS, double resolution, double margin = 0.0,
    bool skipCoveredCells = true);

// Sets a QCPGraph to keys/values (keys sorted; NaN values break the line) with M4 decimation over
// the key axis's current range extended by `margin` on each side; with decimation the graph's own
// adaptive sampling (per logical pixel) is turned off. Returns the number of points set.
int setDecimatedSeries(QCPGraph *graph, std::span<const double> keys, std::span<const double> values,
    double resolution, double margin = 0.0);

} // namespace skytrace
