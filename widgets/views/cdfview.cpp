#include "views/cdfview.h"

#include "document/document.h"
#include "plots/cdfplot.h"
#include "plots/plotdecimation.h"
#include "plots/plotlayout.h"
#include "views/legendtoggle.h"
#include "views/plotnavigation.h"
#include "views/plotredecimation.h"
#include "views/pointtooltip.h"

#include "plots/qcpinclude.h"
#include <QAction>
#include <QContextMenuEvent>
#include <QMenu>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace skytrace {

namespace {

const QString kPointItem = QStringLiteral("selection:point");
// The RF curves (which a filter edit leaves alone) and the estimator curves on buffered layers of
// their own: a filter edit redraws only the estimator layer. The items (max error, selection) above.
const QString kRfLayer = QStringLiteral("cdf:rf");
const QString kEstimatesLayer = QStringLiteral("cdf:estimates");
const QString kTopLayer = QStringLiteral("cdf:top");

} // namespace

CdfView::CdfView(Document *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_plot(new QCustomPlot(this))
    , m_logScale(new QAction(tr("Logarithmic error axis"), this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    m_plot->setObjectName(QStringLiteral("cdfPlot"));
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_plot->setStatusTip(tr("Wheel or Ctrl+drag: zoom the error axis · drag: pan · Home or double-click: "
                            "the clean region up to 1.5 × the max error (zoom out for the rest)"));
    m_plot->installEventFilter(this);
    m_navigation = new PlotNavigation(m_plot, Qt::Horizontal, [this] { rebuild(true); });
    m_redecimation = new PlotRedecimation(m_plot, [this] {
        if (const auto run = m_document->run(); run && run->result.paired > 0 && !m_firstBuild) {
            decimateCdfCurves(m_graphs, *run, plotOptions(*run, false));
            m_plot->replot(QCustomPlot::rpQueuedReplot);
        }
    });
    // A legend above the plot (many curves) takes as many columns as the new width holds.
    connect(m_plot, &QCustomPlot::afterLayout, this, [this] {
        if (m_plot->axisRectCount() == 1 && m_plot->plotLayout()->rowCount() > 1
            && fitLegendColumns(m_plot->legend, m_plot->width()))
            m_plot->replot(QCustomPlot::rpQueuedReplot);
    });
    m_legendToggle = new LegendToggle(m_plot);
    m_plot->addLayer(kRfLayer, m_plot->layer(QStringLiteral("main")), QCustomPlot::limAbove);
    m_plot->layer(kRfLayer)->setMode(QCPLayer::lmBuffered);
    m_plot->addLayer(kEstimatesLayer, m_plot->layer(kRfLayer), QCustomPlot::limAbove);
    m_plot->layer(kEstimatesLayer)->setMode(QCPLayer::lmBuffered);
    m_plot->addLayer(kTopLayer, m_plot->layer(kEstimatesLayer), QCustomPlot::limAbove);
    m_logScale->setCheckable(true);
    connect(m_logScale, &QAction::toggled, this, [this] { rebuild(true); });
    connect(document, &Document::analysisUpdated, this, &CdfView::refresh);
    connect(document, &Document::projectReplaced, this, [this] {
        // Another experiment: its own view, not the previous one's zoom and axis.
        const QSignalBlocker blocker(m_logScale);
        m_logScale->setChecked(false);
        m_legendToggle->clear();
        m_firstBuild = true;
        m_shownRun.reset();
    });
    connect(document->selection(), &LinkedSelection::pointChanged, this, [this] { updateHighlights(); });
}

void CdfView::refresh()
{
    const auto run = m_document->run();
    // Unzoomed, the range follows the run; a zoom is the user's and stays (issue #28 item 1: a
    // filter option ticked showed a new axis rect's 0–5 × 0–5).
    const bool follow = m_firstBuild || !zoomed();
    if (run && !m_firstBuild && refillEstimates(*run, follow)) {
        m_shownRun = run;
        m_shownStages = m_document->runStages();
        return;
    }
    rebuild(follow);
}

std::pair<double, double> CdfView::automaticRange(const AnalysisRun &run) const
{
    const double upper = cdfRescaleUpper(run.result, plotOptions(run, true));
    if (!m_logScale->isChecked())
        return { 0.0, upper };
    // Logarithmic: from just below the smallest positive error of the raw RF and clean EKF curves.
    double lo = 1e9;
    for (double x : run.result.cdfRfRaw.x)
        if (x > 0)
            lo = std::min(lo, x);
    const EmpiricalCdf &ekf = run.result.run(Estimator::EkfClean).cdf;
    if (!ekf.x.empty() && ekf.x.front() > 0)
        lo = std::min(lo, ekf.x.front());
    return { std::max(0.1, lo * 0.8), std::max(1.0, upper) };
}

bool CdfView::zoomed() const
{
    if (m_firstBuild || !m_emptyText.isEmpty() || !m_plot->xAxis)
        return false;
    const QCPRange range = m_plot->xAxis->range();
    return std::make_pair(range.lower, range.upper) != m_automaticRange;
}

bool CdfView::refillEstimates(const AnalysisRun &run, bool follow)
{
    // The RF curves read the data, the segments (which points are filtered) and the max error; which
    // curves there are, the filter options.
    if (!m_shownRun || !m_emptyText.isEmpty() || run.result.paired == 0
        || !m_shownStages.sameAs(
            m_document->runStages(), { Stage::Data, Stage::Segments, Stage::MaxError, Stage::Filter }))
        return false;
    const CdfPlotOptions options = plotOptions(run, false);
    if (!sameCdfLegend(m_shownRun->result, run.result, options))
        return false;
    // An estimator's largest error may move the curves' right end, and with it the RF curves' tails.
    const bool tails = cdfCurvesEnd(m_shownRun->result, options) != cdfCurvesEnd(run.result, options);
    // Unzoomed, the automatic range of this run (the curves' end may have moved it): every curve
    // decimated for it, and the axes redrawn.
    const std::pair<double, double> range = follow ? automaticRange(run) : m_automaticRange;
    const bool moved = follow && range != m_automaticRange;
    if (moved)
        m_plot->xAxis->setRange(range.first, range.second);
    if (!refillCdfCurves(m_graphs, run, options, tails || moved))
        return false;
    if (moved) {
        m_automaticRange = range;
        m_redecimation->markDecimated();
        m_plot->replot();
        return true;
    }
    if (tails)
        m_plot->layer(kRfLayer)->replot();
    m_plot->layer(kEstimatesLayer)->replot(); // a full replot if another layer's buffer is stale
    return true;
}

CdfPlotOptions CdfView::plotOptions(const AnalysisRun &run, bool rescale) const
{
    CdfPlotOptions options = cdfOptionsFor(run.project);
    options.rescale = rescale; // a rerun keeps the user's zoom
    options.focusOnClean = !m_logScale->isChecked(); // log-x shows the whole range anyway
    options.resolution = screenDecimationResolution(m_plot);
    options.decimationMargin = 0.5; // a pan shows the curves at once, the re-decimation their detail
    return options;
}

void CdfView::rebuild(bool rescale)
{
    const auto run = m_document->run();
    if (!run)
        return;
    m_emptyText.clear();
    if (run->result.paired == 0) {
        // Nothing to draw: say why instead of showing empty axes.
        m_emptyText = run->project.hasEstimates()
            ? tr("No RF estimate could be paired with the truth: no error CDF.")
            : tr("No RF estimates in this experiment (truth only).\nImport estimates, or use Tools ▸ "
                 "Simulate RF Estimates…, to see the error CDFs.");
        m_plot->clearPlottables();
        m_plot->clearItems();
        m_plot->legend->setVisible(false);
        m_shownRun = run;
        m_shownStages = m_document->runStages();
        auto *text = new QCPItemText(m_plot);
        text->setObjectName(QStringLiteral("emptyState"));
        text->position->setType(QCPItemPosition::ptAxisRectRatio);
        text->position->setCoords(0.5, 0.5);
        text->setText(m_emptyText);
        text->setColor(QColor(0x60, 0x60, 0x60));
        m_plot->replot();
        return;
    }
    const CdfPlotOptions options = plotOptions(*run, rescale);
    m_graphs = buildCdfPlot(m_plot, *run, PlotStyle::screen(), options);
    m_legendToggle->apply();
    m_navigation->apply();
    m_firstBuild = false;
    if (m_logScale->isChecked()) {
        m_plot->xAxis->setScaleType(QCPAxis::stLogarithmic);
        m_plot->xAxis->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
    } else {
        m_plot->xAxis->setScaleType(QCPAxis::stLinear);
    }
    if (rescale) {
        m_automaticRange = automaticRange(*run);
        m_plot->xAxis->setRange(m_automaticRange.first, m_automaticRange.second);
    }
    // The scale may have changed since the build decimated the curves.
    decimateCdfCurves(m_graphs, *run, options);
    m_redecimation->attach();
    auto *line = new QCPItemStraightLine(m_plot);
    line->setObjectName(kPointItem);
    m_pointLine = line;
    line->setPen(QPen(QColor(0x00, 0x60, 0xff), 1.5, Qt::DashLine));
    line->setSelectable(false);
    const std::vector<CdfCurve> curves = cdfCurves(run->result, options);
    for (std::size_t i = 0; i < curves.size() && i < m_graphs.size(); ++i)
        if (m_graphs[i])
            m_graphs[i]->setLayer(curves[i].rf ? kRfLayer : kEstimatesLayer);
    for (int i = 0; i < m_plot->itemCount(); ++i)
        m_plot->item(i)->setLayer(kTopLayer);
    m_shownRun = run;
    m_shownStages = m_document->runStages();
    updateHighlights(false);
    m_plot->replot();
}

void CdfView::updateHighlights(bool replot)
{
    const auto run = m_document->run();
    if (!run)
        return;
    QCPItemStraightLine *line = m_pointLine;
    if (!line)
        return;
    const int p = m_document->selection()->point();
    if (p >= 0 && std::size_t(p) < run->result.points.size()) {
        const double e = run->result.points[std::size_t(p)].rfError;
        line->setVisible(true);
        line->point1->setCoords(e, 0.0);
        line->point2->setCoords(e, 1.0);
    } else {
        line->setVisible(false);
    }
    if (replot)
        m_plot->replot(QCustomPlot::rpQueuedReplot);
}

QString CdfView::toolTipAt(const QPoint &pos) const
{
    if (!m_document->run() || !m_emptyText.isEmpty() || !m_plot->axisRect()->rect().contains(pos))
        return {};
    const double x = m_plot->xAxis->pixelToCoord(pos.x());
    QString html = tr("<b>Error %1 m</b><table>").arg(x, 0, 'f', 1);
    const std::vector<CdfCurve> curves
        = cdfCurves(m_document->run()->result, plotOptions(*m_document->run(), false));
    for (int i = 0; i < m_plot->graphCount(); ++i) {
        const QCPGraph *graph = m_plot->graph(i);
        if (!graph->visible() || graph->data()->isEmpty() || graph->name().isEmpty())
            continue;
        // The curves are left step functions: F at x is the value of the last sample at or before x,
        // read from the run's CDF (the graph holds it decimated to the pixels).
        const auto curve = std::find_if(
            curves.begin(), curves.end(), [&](const CdfCurve &c) { return c.name == graph->objectName(); });
        double f = 0.0;
        if (curve != curves.end()) {
            const auto &cx = curve->cdf->x;
            const auto it = std::upper_bound(cx.begin(), cx.end(), x);
            f = it == cx.begin() ? 0.0 : curve->cdf->f(std::size_t(it - cx.begin()) - 1);
        } else {
            const auto data = graph->data();
            auto it = std::upper_bound(data->constBegin(), data->constEnd(), x,
                [](double key, const QCPGraphData &d) { return key < d.key; });
            f = it == data->constBegin() ? 0.0 : std::prev(it)->value;
        }
        html += QStringLiteral("<tr><td>%1</td><td align=\"right\">F = %2</td></tr>")
                    .arg(graph->name().toHtmlEscaped())
                    .arg(f, 0, 'f', 3);
    }
    return html + QStringLiteral("</table>");
}

bool CdfView::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_plot
        && handleToolTipEvent(m_plot, event, [this](const QPoint &pos) { return toolTipAt(pos); }))
        return true;
    if (watched == m_plot && event->type() == QEvent::ContextMenu) {
        QMenu menu(this);
        menu.addAction(m_logScale);
        menu.exec(static_cast<QContextMenuEvent *>(event)->globalPos());
        return true;
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace skytrace
