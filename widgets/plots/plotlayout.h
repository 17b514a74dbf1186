#pragma once

// Shared plumbing of the plot builders: bring a QCustomPlot to a known layout (one axis rect, the
// legend inside it or in a row above it) while reusing the existing axis rect when the layout is
// already the requested one (so views keep their axis connections across live reruns), and apply a
// PlotStyle to axes and legends. Not part of the public builder API.

#include "plots/plotstyle.h"

class QCustomPlot;
class QCPAxisRect;
class QCPLegend;

namespace skytrace {

enum class LegendPlacement
{
    Inset,
    Top
};

// Clears plottables and items, and returns the single axis rect (created if the plot had another
// layout, e.g. the segment grid). The legend is plot->legend, empty, visible.
QCPAxisRect *prepareSingleAxisRect(
    QCustomPlot *plot, LegendPlacement placement, Qt::Alignment insetAlignment);

void styleAxisRect(QCPAxisRect *rect, const PlotStyle &style);
void styleLegend(QCPLegend *legend, const PlotStyle &style);

// Lays a legend out in rows (items in columns first) with as many columns as fit in `width` pixels,
// measured from the items' own size hints (text and icon), so no entry is squeezed into its
// neighbour. Returns true if the number of columns changed.
bool fitLegendColumns(QCPLegend *legend, int width);

} // namespace skytrace
