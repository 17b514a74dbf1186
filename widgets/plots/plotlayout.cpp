#include "plots/plotlayout.h"

#include <algorithm>
#include <vector>

#include "plots/qcpinclude.h"

namespace skytrace {

namespace {

const char kLayoutProperty[] = "skytraceLayout";

QString layoutTag(LegendPlacement placement)
{
    return placement == LegendPlacement::Top ? QStringLiteral("single-top") : QStringLiteral("single-inset");
}

} // namespace

QCPAxisRect *prepareSingleAxisRect(QCustomPlot *plot, LegendPlacement placement, Qt::Alignment insetAlignment)
{
    plot->clearPlottables();
    plot->clearItems();
    const QString tag = layoutTag(placement);
    QCPAxisRect *rect = plot->axisRectCount() == 1 ? plot->axisRect(0) : nullptr;
    if (!rect || !plot->legend || plot->property(kLayoutProperty).toString() != tag) {
        // Rebuild: the plot had another layout (a grid, or the other legend placement).
        plot->plotLayout()->clear(); // deletes axis rects and the legend; QCustomPlot nulls its pointers
        plot->plotLayout()->simplify();
        rect = new QCPAxisRect(plot, true);
        plot->xAxis = rect->axis(QCPAxis::atBottom);
        plot->yAxis = rect->axis(QCPAxis::atLeft);
        plot->xAxis2 = rect->axis(QCPAxis::atTop);
        plot->yAxis2 = rect->axis(QCPAxis::atRight);
        plot->legend = new QCPLegend;
        if (placement == LegendPlacement::Top) {
            plot->plotLayout()->addElement(0, 0, plot->legend);
            plot->plotLayout()->addElement(1, 0, rect);
            plot->plotLayout()->setRowStretchFactor(0, 0.001);
            plot->plotLayout()->setRowSpacing(0);
            plot->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
            plot->legend->setMargins(QMargins(0, 0, 0, 0));
        } else {
            plot->plotLayout()->addElement(0, 0, rect);
            rect->insetLayout()->addElement(plot->legend, insetAlignment);
            rect->insetLayout()->setMargins(QMargins(8, 8, 8, 8));
        }
        rect->setLayer(QStringLiteral("background"));
        for (QCPAxis *axis : rect->axes()) {
            axis->setLayer(QStringLiteral("axes"));
            axis->grid()->setLayer(QStringLiteral("grid"));
        }
        plot->legend->setLayer(QStringLiteral("legend"));
        plot->setProperty(kLayoutProperty, tag);
    }
    if (placement == LegendPlacement::Inset)
        rect->insetLayout()->setInsetAlignment(0, insetAlignment);
    plot->legend->clearItems();
    plot->legend->setVisible(true);
    plot->setCurrentLayer(QStringLiteral("main"));
    return rect;
}

void styleAxisRect(QCPAxisRect *rect, const PlotStyle &style)
{
    const QPen axisPen(Qt::black, style.print ? 0.8 : 1.0);
    const QPen gridPen(QColor(0, 0, 0, 40), style.print ? 0.5 : 1.0, Qt::DotLine);
    for (QCPAxis *axis : rect->axes()) {
        axis->setTickLabelFont(style.tickFont());
        axis->setLabelFont(style.labelFont());
        axis->setBasePen(axisPen);
        axis->setTickPen(axisPen);
        axis->setSubTickPen(axisPen);
        axis->setTickLengthIn(style.print ? 3 : 5);
        axis->setSubTickLengthIn(style.print ? 1 : 2);
        axis->setTickLabelPadding(style.print ? 2 : 5);
        axis->setLabelPadding(style.print ? 1 : 5);
        axis->grid()->setPen(gridPen);
        axis->grid()->setSubGridVisible(false);
        axis->grid()->setZeroLinePen(Qt::NoPen);
        axis->setScaleType(QCPAxis::stLinear);
        axis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
        axis->setLabel(QString());
    }
    // A box like the paper's matplotlib figures: top/right axes without labels.
    for (QCPAxis *axis : { rect->axis(QCPAxis::atTop), rect->axis(QCPAxis::atRight) }) {
        axis->setVisible(true);
        axis->setTickLabels(false);
        axis->setTicks(false);
        axis->grid()->setVisible(false);
    }
}

void styleLegend(QCPLegend *legend, const PlotStyle &style)
{
    legend->setFont(style.tickFont());
    legend->setSelectedFont(style.tickFont());
    legend->setBorderPen(QPen(QColor(0, 0, 0, 90), style.print ? 0.5 : 1.0));
    legend->setBrush(QColor(255, 255, 255, 220));
    legend->setIconSize(style.print ? QSize(16, 8) : QSize(24, 12));
    legend->setIconTextPadding(style.print ? 3 : 7);
    legend->setRowSpacing(style.print ? -2 : 0);
    legend->setColumnSpacing(style.print ? 6 : 8);
    legend->setMargins(style.print ? QMargins(4, 2, 4, 2) : QMargins(7, 5, 7, 4));
}

bool fitLegendColumns(QCPLegend *legend, int width)
{
    if (!legend)
        return false;
    std::vector<int> widths;
    for (int i = 0; i < legend->itemCount(); ++i)
        if (const QCPAbstractLegendItem *item = legend->item(i)) // cells of a wrapped grid may be empty
            widths.push_back(item->minimumOuterSizeHint().width());
    const int n = int(widths.size());
    if (n == 0)
        return false;
    const QMargins m = legend->margins();
    const int available = width - m.left() - m.right();
    int columns = 1;
    for (int c = n; c > 1; --c) {
        int total = (c - 1) * legend->columnSpacing();
        for (int j = 0; j < c; ++j) {
            int column = 0;
            for (int i = j; i < n; i += c)
                column = std::max(column, widths[std::size_t(i)]);
            total += column;
        }
        if (total <= available) {
            columns = c;
            break;
        }
    }
    if (legend->wrap() == columns && legend->columnCount() == std::min(columns, n)
        && legend->rowCount() == (n + columns - 1) / columns)
        return false;
    legend->setWrap(columns);
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
    return true;
}

} // namespace skytrace
