#include "views/timelineview.h"

#include "document/document.h"
#include "document/editsegmentcommand.h"
#include "document/mergesegmentscommand.h"
#include "document/moveboundarycommand.h"
#include "document/removesegmentcommand.h"
#include "document/renumbersegmentscommand.h"
#include "document/spanedits.h"
#include "document/splitsegmentcommand.h"
#include "plots/plotdecimation.h"
#include "plots/plotlayout.h"
#include "plots/speedplot.h"
#include "tracking/modelregistry.h"
#include "views/legendtoggle.h"
#include "views/plotnavigation.h"
#include "views/plotredecimation.h"
#include "views/pointtooltip.h"

#include "plots/qcpinclude.h"
#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QUndoStack>
#include <QVBoxLayout>

#include "analysis/analysisrun.h"

#include <cmath>

namespace skytrace {

namespace {

const QString kSpanItem = QStringLiteral("selection:span");
const QString kPointItem = QStringLiteral("selection:point");
constexpr int kClickPixels = 4; // a press and release closer than this is a click, not a drag

} // namespace

TimelineView::TimelineView(Document *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_plot(new QCustomPlot(this))
    , m_navigation(nullptr)
    , m_redecimation(nullptr)
    , m_legendToggle(new LegendToggle(m_plot))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    m_plot->setObjectName(QStringLiteral("timelinePlot"));
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_plot->setMouseTracking(true);
    m_plot->setStatusTip(tr("Click: select the segment and the nearest point · double-click or S: split "
                            "there · drag a boundary: move it · drag: select a time span · right-click: "
                            "model, split, merge, delete · wheel or Ctrl+drag: zoom time · Shift+drag: pan "
                            "· Home: whole flight"));
    m_plot->installEventFilter(this);
    // Installed after this view's filter, so it sees the events first.
    m_navigation = new PlotNavigation(m_plot, Qt::Horizontal, [this] {
        if (m_document->run())
            rebuild(true);
    });
    m_redecimation = new PlotRedecimation(m_plot, [this] {
        if (const auto run = m_document->run(); run && !m_firstBuild) {
            decimateSpeedCurve(m_plot, *run, plotOptions());
            fitSpeedLabels(m_plot);
            m_plot->replot(QCustomPlot::rpQueuedReplot);
        }
    });
    // The band legend above the plot takes as many columns as the new width holds.
    // The segment labels that would overlap at the new scale are hidden (issue #11 item 8).
    connect(m_plot, &QCustomPlot::afterLayout, this, [this] {
        if (!m_document->run())
            return;
        const bool legend = fitLegendColumns(m_plot->legend, m_plot->width());
        const bool labels = fitSpeedLabels(m_plot);
        if (legend || labels)
            m_plot->replot(QCustomPlot::rpQueuedReplot);
    });
    // A double-click on a segment splits it, on a legend entry it is a legend click: neither resets
    // the view.
    m_navigation->setOccupiedAt([this](const QPoint &pos) {
        return onLegendItem(pos)
            || (m_plot->axisRect()->rect().contains(pos)
                && segmentAt(m_plot->xAxis->pixelToCoord(pos.x())) >= 0);
    });

    connect(document, &Document::analysisUpdated, this, &TimelineView::refresh);
    connect(document, &Document::projectReplaced, this, [this] {
        m_firstBuild = true;
        m_legendToggle->clear();
    });
    connect(document->selection(), &LinkedSelection::pointChanged, this, [this] { updateHighlights(); });
    connect(document->selection(), &LinkedSelection::spanChanged, this, [this] { updateHighlights(); });
    connect(document->selection(), &LinkedSelection::centreRequested, this, &TimelineView::centreOn);
}

void TimelineView::refresh()
{
    const auto run = m_document->run();
    if (run && !m_firstBuild && showsSameAs(*run)) {
        m_shownRun = run; // what the highlights read from now on
        m_shownStages = m_document->runStages();
        return;
    }
    rebuild(m_firstBuild);
}

bool TimelineView::showsSameAs(const AnalysisRun &run) const
{
    // What buildSpeedPlot and the highlights read: the truth and the point times (data), the
    // segments' bounds, models and names (segments), the geometry the labels were fitted to and the
    // segments that lost track; with the IMM on (in either run) also its mode probabilities, which
    // every filter input moves.
    if (!m_shownRun || m_plot->axisRect()->rect() != m_shownRect
        || m_plot->xAxis->range().lower != m_shownRangeLower
        || m_plot->xAxis->range().upper != m_shownRangeUpper)
        return false;
    const StageGenerations &now = m_document->runStages();
    if (!m_shownStages.sameAs(now, { Stage::Data, Stage::Segments }))
        return false;
    // Which bands are hatched ("filter lost track") follows the filter's verdict, which every
    // filter input moves: compared as the few flags it is, so that a q edit keeps the plot.
    const auto &a = m_shownRun->result.segments;
    const auto &b = run.result.segments;
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].lostTrack() != b[i].lostTrack())
            return false;
    const bool imm = m_shownRun->project.filter.imm.enabled || run.project.filter.imm.enabled;
    return !imm || m_shownStages.sameAs(now, { Stage::SegmentNoise, Stage::MaxError, Stage::Filter });
}

void TimelineView::rebuild(bool rescale)
{
    const auto run = m_document->run();
    if (!run)
        return;
    SpeedPlotOptions options = plotOptions();
    options.rescale = rescale;
    buildSpeedPlot(m_plot, *run, PlotStyle::screen(), options);
    m_legendToggle->apply(); // the IMM curves hidden by a legend click stay hidden
    m_navigation->apply();
    m_redecimation->attach();
    addHighlights();
    m_firstBuild = false;
    m_shownRun = run;
    m_shownStages = m_document->runStages();
    m_shownRect = m_plot->axisRect()->rect();
    m_shownRangeLower = m_plot->xAxis->range().lower;
    m_shownRangeUpper = m_plot->xAxis->range().upper;
    m_plot->replot();
}

SpeedPlotOptions TimelineView::plotOptions() const
{
    SpeedPlotOptions options;
    options.resolution = screenDecimationResolution(m_plot);
    options.decimationMargin = 0.5; // a pan shows the curve at once, the re-decimation its detail
    return options;
}

void TimelineView::addHighlights()
{
    auto *span = new QCPItemRect(m_plot);
    span->setObjectName(kSpanItem);
    m_spanItem = span;
    span->setPen(QPen(QColor(0x00, 0x60, 0xff, 180), 1.0));
    span->setBrush(QColor(0x00, 0x60, 0xff, 40));
    span->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
    span->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
    span->setSelectable(false);
    auto *line = new QCPItemStraightLine(m_plot);
    line->setObjectName(kPointItem);
    m_pointLine = line;
    line->setPen(QPen(QColor(0x00, 0x60, 0xff), 1.5, Qt::DashLine));
    line->setSelectable(false);
    updateHighlights(false);
}

void TimelineView::updateHighlights(bool replot)
{
    const auto run = m_document->run();
    if (!run)
        return;
    QCPItemRect *span = m_spanItem;
    QCPItemStraightLine *line = m_pointLine;
    if (!span || !line)
        return;
    const LinkedSelection *selection = m_document->selection();
    if (const auto s = selection->span()) {
        span->setVisible(true);
        span->topLeft->setCoords(s->first, 0.0);
        span->bottomRight->setCoords(s->second, 1.0);
    } else {
        span->setVisible(false);
    }
    const int p = selection->point();
    if (p >= 0 && std::size_t(p) < run->result.points.size()) {
        const double t = run->result.points[std::size_t(p)].tS;
        line->setVisible(true);
        line->point1->setCoords(t, 0.0);
        line->point2->setCoords(t, 1.0);
    } else {
        line->setVisible(false);
    }
    if (replot)
        m_plot->replot(QCustomPlot::rpQueuedReplot);
}

TimelineView::Grab TimelineView::boundaryAt(double pixelX) const
{
    const auto &segments = m_document->project().segments;
    Grab best;
    double bestDistance = kGrabPixels + 0.5;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const double start = std::abs(m_plot->xAxis->coordToPixel(segments[i].startS) - pixelX);
        if (start < bestDistance) {
            bestDistance = start;
            best = { int(i), Edge::Start };
        }
        // An end that touches the next start is the same boundary (grabbed as that start).
        const bool touchesNext = i + 1 < segments.size()
            && segments[i + 1].startS - segments[i].endS <= MoveBoundaryCommand::kAdjacentS;
        if (touchesNext)
            continue;
        const double end = std::abs(m_plot->xAxis->coordToPixel(segments[i].endS) - pixelX);
        if (end < bestDistance) {
            bestDistance = end;
            best = { int(i), Edge::End };
        }
    }
    return best;
}

int TimelineView::segmentAt(double timeS) const
{
    const auto &segments = m_document->project().segments;
    for (std::size_t i = 0; i < segments.size(); ++i)
        if (segments[i].contains(timeS))
            return int(i);
    return -1;
}

QString TimelineView::toolTipAt(const QPoint &pos) const
{
    const auto run = m_document->run();
    if (!run || !m_plot->axisRect()->rect().contains(pos))
        return {};
    const double t = m_plot->xAxis->pixelToCoord(pos.x());
    QString text = segmentToolTip(*run, segmentAt(t));
    const int p = nearestPointAt(t);
    if (p >= 0
        && std::abs(m_plot->xAxis->coordToPixel(run->result.points[std::size_t(p)].tS) - pos.x())
            <= kPointPixels)
        text += (text.isEmpty() ? QString() : QStringLiteral("<hr>")) + pointToolTip(*run, p);
    return text;
}

int TimelineView::nearestPointAt(double timeS) const
{
    const auto run = m_document->run();
    if (!run || run->result.points.empty())
        return -1;
    const auto &points = run->result.points;
    auto it = std::lower_bound(
        points.begin(), points.end(), timeS, [](const PointResult &p, double t) { return p.tS < t; });
    int index = int(it - points.begin());
    if (index >= int(points.size()))
        index = int(points.size()) - 1;
    if (index > 0
        && std::abs(points[std::size_t(index - 1)].tS - timeS)
            < std::abs(points[std::size_t(index)].tS - timeS))
        --index;
    return index;
}

void TimelineView::dragTo(double timeS)
{
    const Project &project = m_document->project();
    if (m_drag.segment < 0 || std::size_t(m_drag.segment) >= project.segments.size())
        return;
    if (m_drag.edge == Edge::Start) {
        const double clamped = MoveBoundaryCommand::clampedStart(project, m_drag.segment, timeS);
        if (clamped == project.segments[std::size_t(m_drag.segment)].startS)
            return;
        m_document->undoStack()->push(new MoveBoundaryCommand(m_document, m_drag.segment, timeS, m_dragId));
    } else {
        Segment seg = project.segments[std::size_t(m_drag.segment)];
        double hi = 1e12;
        if (std::size_t(m_drag.segment) + 1 < project.segments.size())
            hi = project.segments[std::size_t(m_drag.segment) + 1].startS - 0.001;
        const double end
            = std::clamp(timeS, seg.startS + MoveBoundaryCommand::kMinLengthS, std::max(hi, seg.startS));
        if (end == seg.endS)
            return;
        seg.endS = end;
        m_document->undoStack()->push(
            new EditSegmentCommand(m_document, m_drag.segment, seg, tr("Move end of %1").arg(seg.name),
                SegmentMergeKey { .kind = SegmentEditMerge::EndDrag, .drag = m_dragId }));
    }
}

bool TimelineView::splitAt(double timeS)
{
    const int index = segmentAt(timeS);
    if (index < 0) {
        emit message(tr("No segment at %1 s to split").arg(timeS, 0, 'f', 1));
        return false;
    }
    const Segment &segment = m_document->project().segments[std::size_t(index)];
    if (!SplitSegmentCommand::canSplit(segment, timeS)) {
        emit message(tr("Cannot split %1 at %2 s: both parts must be at least 0.5 s long")
                         .arg(segment.name)
                         .arg(timeS, 0, 'f', 1));
        return false;
    }
    const QString name = segment.name;
    const std::pair<double, double> bounds { segment.startS, segment.endS };
    auto *command = new SplitSegmentCommand(m_document, index, timeS);
    const QString secondName = command->secondName();
    m_document->undoStack()->push(command);
    // The highlighted span was the whole segment: it now shows the part that stays selected.
    LinkedSelection *selection = m_document->selection();
    if (selection->span() == bounds) {
        if (const int selected = selection->segment(); selected >= 0) {
            const Segment &part = m_document->project().segments[std::size_t(selected)];
            selection->setSpan(part.startS, part.endS);
        } else {
            selection->clearSpan();
        }
    }
    emit message(tr("Split %1 at %2 s: new segment %3 — Ctrl+Z to undo")
                     .arg(name)
                     .arg(timeS, 0, 'f', 1)
                     .arg(secondName));
    return true;
}

void TimelineView::splitAtCursor()
{
    // At the pointer if it is over the plot, else at the selected point (the dashed line).
    if (m_hoverPos && m_plot->axisRect()->rect().contains(*m_hoverPos)) {
        splitAt(m_plot->xAxis->pixelToCoord(m_hoverPos->x()));
        return;
    }
    const auto run = m_document->run();
    const int p = m_document->selection()->point();
    if (run && p >= 0 && std::size_t(p) < run->result.points.size())
        splitAt(run->result.points[std::size_t(p)].tS);
    else
        emit message(tr("Point at a segment (or select a point) to split there"));
}

void TimelineView::setModel(int segment, int model)
{
    Segment seg = m_document->project().segments.at(std::size_t(segment));
    seg.model = SegmentModel::fromIndex(model);
    m_document->undoStack()->push(new EditSegmentCommand(
        m_document, segment, seg, tr("Set %1 to %2").arg(seg.name, segmentModelName(seg.model))));
}

void TimelineView::showContextMenu(const QPoint &pos, const QPoint &globalPos)
{
    const double t = m_plot->xAxis->pixelToCoord(pos.x());
    const int index = segmentAt(t);
    QMenu menu(this);
    if (const auto span = draggedSpan(); span && t >= span->first && t <= span->second)
        addSpanActions(&menu, span->first, span->second);
    if (index >= 0) {
        const Segment &seg = m_document->project().segments[std::size_t(index)];
        menu.addSection(seg.name);
        for (const SegmentModel m : segmentModelChoices()) {
            QAction *action = menu.addAction(segmentModelTitle(m));
            action->setCheckable(true);
            action->setChecked(seg.model == m);
            connect(action, &QAction::triggered, this,
                [this, index, model = m.index()] { setModel(index, model); });
        }
        menu.addSeparator();
        QAction *split = menu.addAction(tr("Split here"));
        split->setShortcut(QKeySequence(Qt::Key_S));
        split->setEnabled(SplitSegmentCommand::canSplit(seg, t));
        connect(split, &QAction::triggered, this, [this, t] { splitAt(t); });
        QAction *merge = menu.addAction(tr("Merge with next"));
        merge->setEnabled(std::size_t(index) + 1 < m_document->project().segments.size());
        connect(merge, &QAction::triggered, this,
            [this, index] { m_document->undoStack()->push(new MergeSegmentsCommand(m_document, index)); });
        QAction *remove = menu.addAction(tr("Delete segment"));
        connect(remove, &QAction::triggered, this,
            [this, index] { m_document->undoStack()->push(new RemoveSegmentCommand(m_document, index)); });
    } else {
        menu.addSection(tr("No segment here"));
    }
    menu.addSeparator();
    QAction *renumber = menu.addAction(tr("Renumber segments"));
    renumber->setEnabled(RenumberSegmentsCommand::changesAnything(m_document->project().segments));
    connect(renumber, &QAction::triggered, this,
        [this] { m_document->undoStack()->push(new RenumberSegmentsCommand(m_document)); });
    QAction *fit = menu.addAction(tr("Show whole flight"));
    fit->setShortcut(QKeySequence(Qt::Key_Home));
    connect(fit, &QAction::triggered, m_navigation, &PlotNavigation::resetView);
    menu.exec(globalPos);
}

std::optional<std::pair<double, double>> TimelineView::draggedSpan() const
{
    if (m_draggedSpan && m_document->selection()->span() == m_draggedSpan)
        return m_draggedSpan;
    return std::nullopt;
}

void TimelineView::addSpanActions(QMenu *menu, double fromS, double toS)
{
    menu->addSection(tr("Span %1–%2 s").arg(fromS, 0, 'f', 1).arg(toS, 0, 'f', 1));
    QAction *zoom = menu->addAction(tr("Zoom to span"));
    zoom->setObjectName(QStringLiteral("zoomToSpan"));
    connect(zoom, &QAction::triggered, this, [this, fromS, toS] { zoomToSpan(fromS, toS); });
    QAction *split = menu->addAction(tr("Split at both ends"));
    split->setObjectName(QStringLiteral("splitAtSpanEnds"));
    connect(split, &QAction::triggered, this, [this, fromS, toS] { splitAtSpanEnds(fromS, toS); });
    QMenu *models = menu->addMenu(tr("Set model for the span"));
    models->setObjectName(QStringLiteral("setModelForSpan"));
    for (const SegmentModel m : segmentModelChoices()) {
        QAction *action = models->addAction(segmentModelTitle(m));
        action->setObjectName(QStringLiteral("spanModel:") + segmentModelName(m));
        connect(action, &QAction::triggered, this,
            [this, fromS, toS, model = m.index()] { setModelForSpan(fromS, toS, model); });
    }
}

bool TimelineView::zoomToSpan(double fromS, double toS)
{
    if (!(toS > fromS) || !m_document->run())
        return false;
    m_plot->xAxis->setRange(fromS, toS);
    rebuild(false); // the labels are fitted to the new scale
    return true;
}

bool TimelineView::splitAtSpanEnds(double fromS, double toS)
{
    const int splits = skytrace::splitAtSpanEnds(m_document, fromS, toS);
    if (splits == 0) {
        emit message(tr("Nothing to split: the span's ends are not inside segments, or too close to their "
                        "boundaries"));
        return false;
    }
    emit message(tr("Split at %1 s and %2 s (%n split(s)) — Ctrl+Z to undo", nullptr, splits)
                     .arg(fromS, 0, 'f', 1)
                     .arg(toS, 0, 'f', 1));
    return true;
}

bool TimelineView::setModelForSpan(double fromS, double toS, int model)
{
    const SegmentModel target = SegmentModel::fromIndex(model);
    const int changed = skytrace::setModelForSpan(m_document, fromS, toS, target);
    if (changed < 0) {
        emit message(tr("Nothing to change: no segment in %1–%2 s, or all are %3 already")
                         .arg(fromS, 0, 'f', 1)
                         .arg(toS, 0, 'f', 1)
                         .arg(segmentModelName(target)));
        return false;
    }
    emit message(tr("%n segment(s) in %1–%2 s set to %3 — Ctrl+Z to undo", nullptr, changed)
                     .arg(fromS, 0, 'f', 1)
                     .arg(toS, 0, 'f', 1)
                     .arg(segmentModelName(target)));
    return true;
}

void TimelineView::selectAt(double timeS)
{
    // A click selects: the segment there (and its span) and the nearest point; it never edits.
    LinkedSelection *selection = m_document->selection();
    const int index = segmentAt(timeS);
    selection->setPoint(nearestPointAt(timeS));
    selection->setSegment(index);
    if (index >= 0) {
        const Segment &seg = m_document->project().segments[std::size_t(index)];
        selection->setSpan(seg.startS, seg.endS);
    } else {
        selection->clearSpan();
    }
}

void TimelineView::centreOn(int pointIndex)
{
    const auto run = m_document->run();
    if (!run || pointIndex < 0 || std::size_t(pointIndex) >= run->result.points.size())
        return;
    const double t = run->result.points[std::size_t(pointIndex)].tS;
    m_plot->xAxis->setRange(t, m_plot->xAxis->range().size(), Qt::AlignCenter);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

bool TimelineView::handleMouse(QEvent *event)
{
    auto *mouse = static_cast<QMouseEvent *>(event);
    const QPoint pos = mouse->position().toPoint();
    const double t = m_plot->xAxis->pixelToCoord(pos.x());
    switch (event->type()) {
    case QEvent::MouseButtonPress:
        // Shift+drag pans (QCustomPlot's range drag), Ctrl+drag zooms to a box (PlotNavigation).
        if (mouse->button() != Qt::LeftButton
            || (mouse->modifiers() & (Qt::ShiftModifier | Qt::ControlModifier)) || onLegendItem(pos))
            return false;
        m_pressPos = pos;
        m_drag = boundaryAt(pos.x());
        if (m_drag.segment >= 0) {
            ++m_dragId;
        } else {
            m_selectingSpan = true;
            m_spanStartS = t;
        }
        return true;
    case QEvent::MouseMove:
        m_hoverPos = pos;
        if (m_drag.segment >= 0) {
            // A boundary moves only once the pointer has really moved: a click near it is a click.
            m_dragMoved = m_dragMoved || (pos - m_pressPos).manhattanLength() >= kClickPixels;
            if (m_dragMoved)
                dragTo(t);
            return true;
        }
        if (m_selectingSpan) {
            if ((pos - m_pressPos).manhattanLength() >= kClickPixels)
                m_document->selection()->setSpan(m_spanStartS, t);
            return true;
        }
        m_plot->setCursor(boundaryAt(pos.x()).segment >= 0 ? Qt::SizeHorCursor : Qt::ArrowCursor);
        return false;
    case QEvent::MouseButtonRelease:
        if (m_drag.segment >= 0) {
            const bool dragged = m_dragMoved || (pos - m_pressPos).manhattanLength() >= kClickPixels;
            if (dragged)
                dragTo(t);
            else
                selectAt(t);
            m_drag = {};
            m_dragMoved = false;
            return true;
        }
        if (m_selectingSpan) {
            m_selectingSpan = false;
            if ((pos - m_pressPos).manhattanLength() < kClickPixels) {
                selectAt(t);
            } else {
                m_document->selection()->setSpan(m_spanStartS, t);
                m_draggedSpan = m_document->selection()->span();
                if (m_draggedSpan)
                    emit message(
                        tr("Span %1–%2 s: right-click inside it to zoom to it, split at both ends or "
                           "set a model for it")
                            .arg(m_draggedSpan->first, 0, 'f', 1)
                            .arg(m_draggedSpan->second, 0, 'f', 1));
            }
            return true;
        }
        return false;
    case QEvent::MouseButtonDblClick:
        // The first click has selected; the double-click splits (PlotNavigation has taken those
        // outside the segments, which reset the zoom).
        if (mouse->button() != Qt::LeftButton || onLegendItem(pos))
            return false;
        splitAt(t);
        return true;
    default:
        return false;
    }
}

bool TimelineView::onLegendItem(const QPoint &pos) const
{
    return qobject_cast<QCPAbstractLegendItem *>(m_plot->layoutElementAt(pos)) != nullptr;
}

bool TimelineView::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_plot && m_document->run()) {
        switch (event->type()) {
        case QEvent::MouseButtonPress:
        case QEvent::MouseMove:
        case QEvent::MouseButtonRelease:
        case QEvent::MouseButtonDblClick:
            if (handleMouse(event))
                return true;
            break;
        case QEvent::Leave:
            m_hoverPos.reset();
            break;
        case QEvent::ToolTip:
            return handleToolTipEvent(m_plot, event, [this](const QPoint &pos) { return toolTipAt(pos); });
        case QEvent::KeyPress: {
            const auto *key = static_cast<QKeyEvent *>(event);
            if (key->key() == Qt::Key_S && key->modifiers() == Qt::NoModifier) {
                splitAtCursor();
                return true;
            }
            break;
        }
        case QEvent::ContextMenu: {
            auto *menuEvent = static_cast<QContextMenuEvent *>(event);
            showContextMenu(menuEvent->pos(), menuEvent->globalPos());
            return true;
        }
        default:
            break;
        }
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace skytrace
