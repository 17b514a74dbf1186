#include "views/trajectoryview.h"

#include "document/document.h"
#include "document/valuecommands.h"
#include "plots/basemaplayer.h"
#include "plots/plotdecimation.h"
#include "plots/plotlayout.h"
#include "plots/segmentcolors.h"
#include "plots/trajectoryplot.h"
#include "views/distancemeasure.h"
#include "views/legendtoggle.h"
#include "views/messagebar.h"
#include "views/plotnavigation.h"
#include "views/plotredecimation.h"
#include "views/pointtooltip.h"

#include "plots/qcpinclude.h"
#include <QAction>
#include <QContextMenuEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QUndoStack>
#include <QVBoxLayout>

#include <limits>

namespace skytrace {

namespace {

const QString kRfLayer = QStringLiteral("rf");
const QString kEstimatesLayer = QStringLiteral("estimates");
const QString kTopLayer = QStringLiteral("top");
constexpr int kColourStride = 5;
// The decimated paths reach half the visible ranges beyond each side: a pan shows them at once,
// the re-decimation after it the detail.
constexpr double kDecimationMargin = 0.5;
const char kDefaultProperty[] = "skytraceDefault"; // a toggle's state for a newly opened experiment

} // namespace

TrajectoryView::TrajectoryView(Document *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_plot(new QCustomPlot(this))
    , m_messageBar(new MessageBar(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_messageBar);
    layout->addWidget(m_plot);
    m_plot->setObjectName(QStringLiteral("trajectoryPlot"));
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_legendToggle = new LegendToggle(m_plot);
    m_plot->setStatusTip(tr("Click: select the nearest RF estimate · wheel or Ctrl+drag: zoom · drag: pan · "
                            "Shift+drag: measure a distance (Escape clears) · Home or double-click on empty "
                            "space: fit the trajectory"));
    m_plot->installEventFilter(this);
    m_navigation = new PlotNavigation(m_plot, Qt::Horizontal | Qt::Vertical, [this] {
        if (m_document->run())
            fitAll();
    });
    m_navigation->setOccupiedAt([this](const QPoint &pos) { return nearestPoint(pos) >= 0; });
    m_redecimation = new PlotRedecimation(m_plot, [this] { redecimate(); });
    m_measure = new DistanceMeasure(m_plot); // last: it sees the Shift press before the pan
    // Equal scale for whatever size the layout gives the axis rect (resizes, docks moving): once
    // laid out, widen one range if needed and draw again with the corrected ticks.
    connect(m_plot, &QCustomPlot::afterLayout, this, [this] {
        if (!m_document->run())
            return;
        // The legend row takes as many columns as the new width holds.
        if (fitLegendColumns(m_plot->legend, m_plot->width()))
            m_plot->replot(QCustomPlot::rpQueuedReplot);
        const QCPRange x = m_plot->xAxis->range();
        const QCPRange y = m_plot->yAxis->range();
        applyEqualScale(m_plot->axisRect());
        if (x != m_plot->xAxis->range() || y != m_plot->yAxis->range())
            m_plot->replot(QCustomPlot::rpQueuedReplot);
    });
    m_plot->setContextMenuPolicy(Qt::DefaultContextMenu);
    // The segment colouring goes under everything the builder draws on "main".
    m_plot->addLayer(
        QStringLiteral("segments"), m_plot->layer(QStringLiteral("main")), QCustomPlot::limBelow);
    // The RF points (thousands of markers, the costliest series to draw) and the EKF curves (the only
    // series a filter edit changes) on buffered layers of their own, so that a filter edit redraws
    // only the EKF; what the builder draws after them (sensors, markers) and the highlights go on a
    // layer above.
    m_plot->addLayer(kRfLayer, m_plot->layer(QStringLiteral("main")), QCustomPlot::limAbove);
    m_plot->layer(kRfLayer)->setMode(QCPLayer::lmBuffered);
    m_plot->addLayer(kEstimatesLayer, m_plot->layer(kRfLayer), QCustomPlot::limAbove);
    m_plot->layer(kEstimatesLayer)->setMode(QCPLayer::lmBuffered);
    m_plot->addLayer(kTopLayer, m_plot->layer(kEstimatesLayer), QCustomPlot::limAbove);

    auto makeToggle = [this](const QString &text, bool checked) {
        auto *action = new QAction(text, this);
        action->setCheckable(true);
        action->setChecked(checked);
        action->setProperty(kDefaultProperty, checked);
        connect(action, &QAction::toggled, this, [this] { rebuild(false); });
        return action;
    };
    m_showEkfRaw = makeToggle(tr("EKF on raw data"), false);
    m_showEkfClean = makeToggle(tr("EKF on clean data"), true);
    m_colourBySegment = makeToggle(tr("Colour truth by segment"), true);
    m_fit = new QAction(tr("Fit trajectory"), this);
    connect(m_fit, &QAction::triggered, this, &TrajectoryView::fitAll);
    m_chooseBasemap = new QAction(tr("Basemap…"), this);
    m_chooseBasemap->setStatusTip(tr("Draw a georeferenced raster (GeoTIFF, any CRS) under the trajectory"));
    connect(m_chooseBasemap, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Basemap"), QString(),
            tr("Georeferenced rasters (*.tif *.tiff *.jp2 *.png *.jpg *.vrt *.img);;All files (*)"));
        if (!path.isEmpty())
            setBasemapFile(path);
    });
    m_removeBasemap = new QAction(tr("Remove Basemap"), this);
    m_removeBasemap->setEnabled(false);
    connect(m_removeBasemap, &QAction::triggered, this, [this] { setBasemapFile(QString()); });
    connect(document, &Document::projectChanged, this,
        [this] { m_removeBasemap->setEnabled(m_document->project().basemap.has_value()); });

    connect(document, &Document::analysisUpdated, this, &TrajectoryView::refresh);
    connect(document, &Document::projectReplaced, this, [this] {
        // Another experiment starts from the view's defaults, not from the previous one's toggles.
        for (QAction *toggle : { m_showEkfRaw, m_showEkfClean, m_colourBySegment }) {
            const QSignalBlocker blocker(toggle);
            toggle->setChecked(toggle->property(kDefaultProperty).toBool());
        }
        m_legendToggle->clear();
        m_firstBuild = true;
    });
    connect(document->selection(), &LinkedSelection::pointChanged, this, [this] { updateHighlights(); });
    connect(document->selection(), &LinkedSelection::spanChanged, this, [this] { updateHighlights(); });
    connect(document->selection(), &LinkedSelection::centreRequested, this, &TrajectoryView::centreOn);
}

QList<QAction *> TrajectoryView::viewActions() const
{
    return { m_showEkfRaw, m_showEkfClean, m_colourBySegment, m_fit, m_chooseBasemap, m_removeBasemap };
}

void TrajectoryView::setBasemapFile(const QString &path)
{
    std::optional<BasemapSpec> spec;
    if (!path.isEmpty()) {
        spec = m_document->project().basemap.value_or(BasemapSpec {});
        spec->path = QFileInfo(path).absoluteFilePath();
    }
    if (spec != m_document->project().basemap)
        m_document->undoStack()->push(new SetBasemapCommand(m_document, spec));
}

void TrajectoryView::refresh()
{
    const auto run = m_document->run();
    if (run && !m_firstBuild && sameStaticContent()) {
        const TrajectoryPlotOptions options = plotOptions();
        // The same data, segments, max error and basemap: only the EKF changed.
        if (refillTrajectoryEstimates(m_plot, m_curves, *run, options, false)) {
            m_shownStages = m_document->runStages();
            m_plot->layer(kEstimatesLayer)->replot(); // a full replot if other buffers are stale
            return;
        }
    }
    rebuild(m_firstBuild);
}

bool TrajectoryView::sameStaticContent() const
{
    return m_shownStages
        && m_shownStages->sameAs(
            m_document->runStages(), { Stage::Data, Stage::Segments, Stage::MaxError, Stage::Basemap });
}

void TrajectoryView::fitAll() { rebuild(true); }

TrajectoryPlotOptions TrajectoryView::plotOptions() const
{
    TrajectoryPlotOptions options;
    options.showEkfRaw = m_showEkfRaw->isChecked();
    options.showEkfClean = m_showEkfClean->isChecked();
    options.resolution = screenDecimationResolution(m_plot);
    options.decimationMargin = kDecimationMargin;
    return options;
}

void TrajectoryView::redecimate()
{
    const auto run = m_document->run();
    if (!run || m_firstBuild || !m_plot->axisRect())
        return;
    decimateTrajectoryCurves(m_plot->axisRect(), m_curves, *run, plotOptions());
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void TrajectoryView::rebuild(bool rescale)
{
    const auto run = m_document->run();
    if (!run)
        return;
    TrajectoryPlotOptions options = plotOptions();
    options.rescale = rescale;
    m_curves = buildTrajectoryPlot(m_plot, *run, PlotStyle::screen(), options);
    showBasemapProblem(*run);
    m_navigation->apply();
    if (m_colourBySegment->isChecked())
        addSegmentColouring(*run);
    addHighlights(*run);
    m_measure->restore();
    m_legendToggle->apply();
    for (int i = 0; i < m_plot->plottableCount(); ++i) {
        QCPAbstractPlottable *p = m_plot->plottable(i);
        if (p->layer() != m_plot->layer(QStringLiteral("main")) || p == m_curves.truth)
            continue;
        const bool rf = p == m_curves.rfClean || p == m_curves.rfGlitch;
        const bool ekf = p == m_curves.ekfRaw || p == m_curves.ekfClean;
        p->setLayer(rf ? kRfLayer : ekf ? kEstimatesLayer : kTopLayer);
    }
    m_shownStages = m_document->runStages();
    if (rescale)
        applyEqualScale(m_plot->axisRect());
    m_firstBuild = false;
    // Decimated for the ranges the build set; the equal scale (or the first layout) may widen them,
    // and then the curves are decimated again.
    m_redecimation->attach();
    if (rescale) {
        decimateTrajectoryCurves(m_plot->axisRect(), m_curves, *run, options);
        m_redecimation->markDecimated();
    }
    m_plot->replot();
}

void TrajectoryView::showBasemapProblem(const AnalysisRun &run)
{
    // A basemap that cannot be drawn: said in the message bar with what to do, not painted into the
    // plot (the builder's "basemap:error" item is for exported figures).
    const QString error = basemapError(run);
    for (int i = m_plot->itemCount() - 1; i >= 0; --i)
        if (m_plot->item(i)->objectName() == QLatin1String("basemap:error"))
            m_plot->removeItem(i);
    if (const QString loading = m_document->basemapLoading(); error.isEmpty() && !loading.isEmpty())
        m_messageBar->showMessage(tr("Reading the basemap %1…").arg(QFileInfo(loading).fileName()));
    else if (error.isEmpty())
        m_messageBar->clear();
    else
        m_messageBar->showMessage(
            tr("The basemap cannot be drawn: %1").arg(error), { m_chooseBasemap, m_removeBasemap });
}

void TrajectoryView::addSegmentColouring(const AnalysisRun &run)
{
    // The truth inside each filtered segment, in the segment's model colour, under the other series.
    const PreparedData &data = *run.data;
    for (const SegmentResult &sr : run.result.segments) {
        if (sr.model == SegmentModel::Excluded)
            continue;
        const auto [first, last] = truthRange(data, sr.segment.startS, sr.segment.endS);
        if (last - first < 2)
            continue;
        auto *curve = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
        curve->setObjectName(QStringLiteral("segmentTruth"));
        curve->removeFromLegend();
        QVector<double> t, x, y;
        t.reserve(last - first);
        x.reserve(last - first);
        y.reserve(last - first);
        // Every kColourStride-th truth sample (and the last): a wide translucent stroke is the costly
        // part of a replot, and 2 Hz is finer than a pixel at any useful zoom.
        for (int i = first; i < last; i += kColourStride) {
            t << data.truthT[std::size_t(i)];
            x << data.truthX[std::size_t(i)];
            y << data.truthY[std::size_t(i)];
        }
        t << data.truthT[std::size_t(last - 1)];
        x << data.truthX[std::size_t(last - 1)];
        y << data.truthY[std::size_t(last - 1)];
        curve->setData(t, x, y, true);
        QColor colour = segmentModelColor(sr.model);
        colour.setAlpha(150);
        curve->setPen(QPen(colour, 5.0));
        curve->setSelectable(QCP::stNone);
        curve->setLayer(QStringLiteral("segments"));
    }
}

void TrajectoryView::addHighlights(const AnalysisRun &run)
{
    Q_UNUSED(run);
    auto *span = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
    m_spanCurve = span;
    span->setObjectName(QStringLiteral("selection:span"));
    span->removeFromLegend();
    span->setPen(QPen(QColor(0x00, 0x60, 0xff, 170), 4.0));
    span->setSelectable(QCP::stNone);

    auto *point = new QCPGraph(m_plot->xAxis, m_plot->yAxis);
    m_pointMarkers = point;
    point->setObjectName(QStringLiteral("selection:point"));
    point->removeFromLegend();
    point->setLineStyle(QCPGraph::lsNone);
    point->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(0x00, 0x60, 0xff), 2.0), Qt::NoBrush, 14));
    point->setSelectable(QCP::stNone);

    // The error vector of the selected point: an arrow from the truth to the RF estimate, labelled
    // with its length (issue #11 item 10).
    auto *vector = new QCPItemLine(m_plot);
    m_errorVector = vector;
    vector->setObjectName(QStringLiteral("selection:errorVector"));
    vector->setPen(QPen(QColor(0x00, 0x60, 0xff), 1.5));
    vector->setHead(QCPLineEnding(QCPLineEnding::esSpikeArrow, 10, 12));
    vector->setSelectable(false);
    vector->setLayer(kTopLayer);
    auto *label = new QCPItemText(m_plot);
    m_errorLabel = label;
    label->setObjectName(QStringLiteral("selection:errorLabel"));
    label->setColor(QColor(0x00, 0x40, 0xc0));
    label->setBrush(QColor(255, 255, 255, 210));
    label->setPadding(QMargins(3, 1, 3, 1));
    label->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
    label->setSelectable(false);
    label->setLayer(kTopLayer);
    updateHighlights(false);
}

void TrajectoryView::updateHighlights(bool replot)
{
    const auto run = m_document->run();
    if (!run)
        return;
    QCPCurve *span = m_spanCurve;
    QCPGraph *point = m_pointMarkers;
    if (!span || !point)
        return;
    const LinkedSelection *selection = m_document->selection();
    QVector<double> t, x, y;
    if (const auto s = selection->span()) {
        const auto [first, last] = truthRange(*run->data, s->first, s->second);
        for (int i = first; i < last; ++i) {
            t << run->data->truthT[std::size_t(i)];
            x << run->data->truthX[std::size_t(i)];
            y << run->data->truthY[std::size_t(i)];
        }
    }
    span->setData(t, x, y, true);
    const int p = selection->point();
    QCPItemLine *vector = m_errorVector;
    QCPItemText *label = m_errorLabel;
    const bool selected = p >= 0 && std::size_t(p) < run->result.points.size();
    if (selected) {
        const PointResult &pr = run->result.points[std::size_t(p)];
        point->setData({ pr.rf.x(), pr.truth.x() }, { pr.rf.y(), pr.truth.y() });
        if (vector && label) {
            vector->start->setCoords(pr.truth.x(), pr.truth.y());
            vector->end->setCoords(pr.rf.x(), pr.rf.y());
            label->position->setCoords(0.5 * (pr.truth.x() + pr.rf.x()), 0.5 * (pr.truth.y() + pr.rf.y()));
            label->setText(tr("%1 m").arg(pr.rfError, 0, 'f', 1));
        }
    } else {
        point->data()->clear();
    }
    if (vector && label) {
        vector->setVisible(selected);
        label->setVisible(selected);
    }
    if (replot)
        m_plot->replot(QCustomPlot::rpQueuedReplot);
}

QString TrajectoryView::toolTipAt(const QPoint &pos) const
{
    const auto run = m_document->run();
    const int p = nearestPoint(pos);
    return run && p >= 0 ? pointToolTip(*run, p) : QString();
}

int TrajectoryView::nearestPoint(const QPoint &pixel) const
{
    const auto run = m_document->run();
    if (!run)
        return -1;
    int best = -1;
    double bestD2 = 12.0 * 12.0; // pick radius in pixels
    for (std::size_t i = 0; i < run->result.points.size(); ++i) {
        const PointResult &pr = run->result.points[i];
        const double px = m_plot->xAxis->coordToPixel(pr.rf.x()) - pixel.x();
        const double py = m_plot->yAxis->coordToPixel(pr.rf.y()) - pixel.y();
        const double d2 = px * px + py * py;
        if (d2 < bestD2) {
            bestD2 = d2;
            best = int(i);
        }
    }
    return best;
}

void TrajectoryView::centreOn(int pointIndex)
{
    const auto run = m_document->run();
    if (!run || pointIndex < 0 || std::size_t(pointIndex) >= run->result.points.size())
        return;
    const PointResult &pr = run->result.points[std::size_t(pointIndex)];
    m_plot->xAxis->setRange(pr.rf.x(), m_plot->xAxis->range().size(), Qt::AlignCenter);
    m_plot->yAxis->setRange(pr.rf.y(), m_plot->yAxis->range().size(), Qt::AlignCenter);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

bool TrajectoryView::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_plot) {
        if (handleToolTipEvent(m_plot, event, [this](const QPoint &pos) { return toolTipAt(pos); }))
            return true;
        if (event->type() == QEvent::MouseButtonPress) {
            m_pressPos = static_cast<QMouseEvent *>(event)->position().toPoint();
        } else if (event->type() == QEvent::MouseButtonRelease) {
            const auto *mouse = static_cast<QMouseEvent *>(event);
            // A click (not a pan) picks the nearest RF estimate.
            if (mouse->button() == Qt::LeftButton
                && (mouse->position().toPoint() - m_pressPos).manhattanLength() < 4) {
                const int p = nearestPoint(mouse->position().toPoint());
                if (p >= 0)
                    m_document->selection()->setPoint(p);
            }
        } else if (event->type() == QEvent::ContextMenu) {
            QMenu menu(this);
            menu.addActions(viewActions());
            menu.exec(static_cast<QContextMenuEvent *>(event)->globalPos());
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace skytrace
