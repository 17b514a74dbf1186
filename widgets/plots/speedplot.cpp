#include "plots/speedplot.h"

#include "plots/piecewiselines.h"
#include "plots/plotdecimation.h"
#include "plots/plotlayout.h"
#include "plots/segmentcolors.h"

#include "data/track.h"
#include "tracking/modelregistry.h"

#include "plots/qcpinclude.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace skytrace {

namespace {

constexpr double kMaxStepS = 1.0; // a longer step between GPS fixes is a dropout: no speed across it

} // namespace

std::vector<double> truthSpeed(const PreparedData &data)
{
    const std::size_t n = data.truthT.size();
    std::vector<double> v(n, kNaN);
    const auto &t = data.truthT;
    const auto &x = data.truthX;
    const auto &y = data.truthY;
    for (std::size_t i = 0; i < n; ++i) {
        const bool back = i > 0 && t[i] - t[i - 1] > 0 && t[i] - t[i - 1] <= kMaxStepS;
        const bool fwd = i + 1 < n && t[i + 1] - t[i] > 0 && t[i + 1] - t[i] <= kMaxStepS;
        const std::size_t a = back ? i - 1 : i;
        const std::size_t b = fwd ? i + 1 : i;
        if (a == b)
            continue;
        v[i] = std::hypot(x[b] - x[a], y[b] - y[a]) / (t[b] - t[a]);
    }
    return v;
}

namespace {

const char kStripName[] = "immStrip";

// Removes the IMM strip a previous build added, so that prepareSingleAxisRect finds (and keeps, with
// its zoom) the one main axis rect.
void removeImmStrip(QCustomPlot *plot)
{
    for (int i = plot->axisRectCount() - 1; i >= 0; --i) {
        QCPAxisRect *rect = plot->axisRect(i);
        if (rect->objectName() == QLatin1String(kStripName)) {
            // Its legend's items first, then the graphs on its axes, then the rect with its axes.
            for (QCPLayoutElement *element : rect->insetLayout()->elements(false))
                if (auto *legend = qobject_cast<QCPLegend *>(element))
                    legend->clearItems();
            for (QCPGraph *graph : rect->graphs())
                plot->removeGraph(graph);
            plot->plotLayout()->remove(rect);
            plot->plotLayout()->simplify();
        }
    }
}

// The IMM's mode probabilities in a strip of their own under the speed plot (issue #11 item 12: drawn
// over the bands and the speed trace they were unreadable), sharing its time axis: 0–1 against the
// strip's left axis, the strip's bottom axis carries the time labels.
void addImmStrip(QCustomPlot *plot, QCPAxisRect *main, const AnalysisResult &result, const PlotStyle &style)
{
    auto *strip = new QCPAxisRect(plot, true);
    strip->setObjectName(QLatin1String(kStripName));
    // Under the main rect (row 0, or row 1 under a legend row).
    const int row = plot->plotLayout()->rowCount();
    plot->plotLayout()->addElement(row, 0, strip);
    plot->plotLayout()->setRowStretchFactor(row - 1, 3.0);
    plot->plotLayout()->setRowStretchFactor(row, 1.0);
    strip->setLayer(QStringLiteral("background"));
    for (QCPAxis *axis : strip->axes()) {
        axis->setLayer(QStringLiteral("axes"));
        axis->grid()->setLayer(QStringLiteral("grid"));
    }
    styleAxisRect(strip, style);
    // Left and right margins shared with the main rect so that the time axes line up.
    auto *group = plot->findChild<QCPMarginGroup *>(QLatin1String(kStripName));
    if (!group) {
        group = new QCPMarginGroup(plot);
        group->setObjectName(QLatin1String(kStripName));
    }
    main->setMarginGroup(QCP::msLeft | QCP::msRight, group);
    strip->setMarginGroup(QCP::msLeft | QCP::msRight, group);
    strip->setMargins(QMargins(0, 0, 0, 0));
    strip->setAutoMargins(QCP::msLeft | QCP::msRight | QCP::msBottom);

    QCPAxis *mainX = main->axis(QCPAxis::atBottom);
    QCPAxis *xa = strip->axis(QCPAxis::atBottom);
    QCPAxis *pa = strip->axis(QCPAxis::atLeft);
    xa->setLabel(mainX->label());
    mainX->setLabel(QString());
    mainX->setTickLabels(false);
    xa->setRange(mainX->range());
    QObject::connect(mainX, qOverload<const QCPRange &>(&QCPAxis::rangeChanged), xa,
        qOverload<const QCPRange &>(&QCPAxis::setRange));
    strip->axis(QCPAxis::atTop)->setRange(mainX->range());
    QObject::connect(mainX, qOverload<const QCPRange &>(&QCPAxis::rangeChanged), strip->axis(QCPAxis::atTop),
        qOverload<const QCPRange &>(&QCPAxis::setRange));
    pa->setLabel(QStringLiteral("IMM P"));
    pa->setRange(-0.04, 1.04);
    pa->ticker()->setTickCount(2);
    strip->axis(QCPAxis::atRight)->setRange(pa->range());

    auto *legend = new QCPLegend;
    strip->insetLayout()->addElement(legend, Qt::AlignRight | Qt::AlignVCenter);
    styleLegend(legend, style);
    legend->setLayer(QStringLiteral("legend"));
    for (const ModelInfo &mode : motionModels()) {
        if (!mode.inImm)
            continue;
        const std::size_t m = std::size_t(mode.id);
        QVector<double> t, p;
        for (const PointResult &point : result.points)
            if (std::isfinite(point.immProbability[m])) {
                t.push_back(point.tS);
                p.push_back(point.immProbability[m]);
            }
        QCPGraph *graph = addGraph(xa, pa);
        graph->setObjectName(QStringLiteral("imm") + QLatin1String(mode.name));
        graph->setName(QStringLiteral("P(%1)").arg(QLatin1String(mode.name)));
        // The model's band colour, darkened to read as a line on white (CV's yellow most of all).
        graph->setPen(QPen(segmentModelColor(mode.id, style.segmentPalette).darker(135), style.lineWidth));
        graph->setData(t, p, true);
        graph->setAntialiased(true);
        graph->removeFromLegend();
        graph->addToLegend(legend);
    }
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    legend->setWrap(3);
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
}

// The legend of the band colours (issue #11 item 10): one entry per model the segments use, in the
// registry's order, then excluded and diverged if present. Each entry is an empty QCPBars with the
// band's brush (objectName "bandLegend:<model name>"), which QCustomPlot draws as a filled swatch.
void addBandLegend(QCustomPlot *plot, QCPAxis *xa, QCPAxis *ya, const std::vector<SegmentResult> &segments,
    SegmentPalette palette)
{
    const auto uses = [&](SegmentModel model) {
        return std::any_of(
            segments.begin(), segments.end(), [&](const SegmentResult &s) { return s.model == model; });
    };
    const auto add = [&](const QString &key, const QString &name, const QBrush &brush, const QPen &pen) {
        auto *swatch = new QCPBars(xa, ya);
        swatch->setObjectName(QStringLiteral("bandLegend:") + key);
        swatch->setName(name);
        swatch->setBrush(brush);
        swatch->setPen(pen);
        swatch->setSelectable(QCP::stNone);
    };
    const QPen edge(QColor(0, 0, 0, 90), 0.5);
    for (const ModelInfo &model : motionModels())
        if (uses(model.id))
            add(QLatin1String(model.name), QLatin1String(model.name), segmentBandColor(model.id, palette),
                edge);
    if (uses(SegmentModel::Excluded))
        add(QStringLiteral("excluded"), QStringLiteral("excluded"),
            segmentBandColor(SegmentModel::Excluded, palette), edge);
    if (std::any_of(segments.begin(), segments.end(), [](const SegmentResult &s) { return s.lostTrack(); }))
        add(QStringLiteral("diverged"), QStringLiteral("filter lost track"),
            QBrush(QColor(60, 60, 60, 140), Qt::BDiagPattern), edge);
    fitLegendColumns(plot->legend, plot->width());
}

} // namespace

int decimateSpeedCurve(QCustomPlot *plot, const AnalysisRun &run, const SpeedPlotOptions &options)
{
    for (int i = 0; i < plot->graphCount(); ++i)
        if (plot->graph(i)->objectName() == QLatin1String("speed"))
            return setDecimatedSeries(plot->graph(i), run.data->truthT, truthSpeed(*run.data),
                options.resolution, options.decimationMargin);
    return -1;
}

namespace {

// The horizontal pixel extent half-width of a segment label: half its widest line across a wide band,
// half a line height when it runs down a narrow band (rotated).
double labelHalfWidth(const QCPItemText *label)
{
    const QFontMetricsF fm(label->font());
    if (label->rotation() != 0)
        return 0.5 * fm.height();
    double widest = 0;
    for (const QString &line : label->text().split(QLatin1Char('\n')))
        widest = std::max(widest, fm.horizontalAdvance(line));
    return 0.5 * widest;
}

// Hides every segment label that would overlap the last one kept to its left (left to right), with
// toPixel mapping a time to a pixel column. Returns whether any label changed visibility.
bool hideOverlappingLabels(QCustomPlot *plot, const std::function<double(double)> &toPixel)
{
    std::vector<std::pair<double, QCPItemText *>> labels;
    for (int i = 0; i < plot->itemCount(); ++i)
        if (auto *label = qobject_cast<QCPItemText *>(plot->item(i));
            label && label->objectName().startsWith(QLatin1String("label:")))
            labels.emplace_back(label->position->coords().x(), label);
    std::sort(labels.begin(), labels.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
    constexpr double kGapPx = 1.0;
    double lastRight = -std::numeric_limits<double>::infinity();
    bool changed = false;
    for (const auto &[t, label] : labels) {
        const double centre = toPixel(t);
        const double half = labelHalfWidth(label);
        const bool fits = centre - half >= lastRight + kGapPx;
        if (fits)
            lastRight = centre + half;
        if (label->visible() != fits) {
            label->setVisible(fits);
            changed = true;
        }
    }
    return changed;
}

} // namespace

bool fitSpeedLabels(QCustomPlot *plot)
{
    QCPAxisRect *rect = plot->axisRect();
    if (!rect || rect->width() <= 10)
        return false;
    QCPAxis *x = rect->axis(QCPAxis::atBottom);
    return hideOverlappingLabels(plot, [x](double t) { return x->coordToPixel(t); });
}

namespace {

// A segment's band: a QCPItemRect that leaves out its outline where it is narrower than
// kMinOutlinedBandPx logical pixels at the scale it is drawn: there the outlines of neighbouring
// bands would merge into a grey wash over the bands' colours (a ten-hour flight's 1,715 bands across
// a figure), and stroking them was most of that figure's PNG time. Decided when drawn, so a view
// zoomed in outlines the bands again, and a figure looks the same in every format (logical pixels).
class BandRect : public QCPItemRect
{
public:
    using QCPItemRect::QCPItemRect;
    static constexpr double kMinOutlinedBandPx = 2.0;

protected:
    void draw(QCPPainter *painter) override
    {
        // QCPItemRect::draw, with the pen left out on narrow bands.
        const QPointF p1 = topLeft->pixelPosition();
        const QPointF p2 = bottomRight->pixelPosition();
        if (p1.toPoint() == p2.toPoint())
            return;
        const QRectF rect = QRectF(p1, p2).normalized();
        const double clipPad = mainPen().widthF();
        if (!rect.adjusted(-clipPad, -clipPad, clipPad, clipPad).intersects(clipRect()))
            return;
        painter->setPen(rect.width() < kMinOutlinedBandPx ? QPen(Qt::NoPen) : mainPen());
        painter->setBrush(mainBrush());
        painter->drawRect(rect);
    }
};

} // namespace

void buildSpeedPlot(
    QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, const SpeedPlotOptions &options)
{
    removeImmStrip(plot);
    // The band legend in a row above the plot: inside, it would cover the labels or the curve.
    QCPAxisRect *rect = prepareSingleAxisRect(plot,
        options.showBands ? LegendPlacement::Top : LegendPlacement::Inset, Qt::AlignRight | Qt::AlignBottom);
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, nullptr);
    styleAxisRect(rect, style);
    styleLegend(plot->legend, style);
    QCPAxis *xa = rect->axis(QCPAxis::atBottom);
    QCPAxis *ya = rect->axis(QCPAxis::atLeft);
    xa->setLabel(QStringLiteral("Time (s)"));
    xa->setTickLabels(true); // an IMM strip, if any, takes them (addImmStrip)
    ya->setLabel(QStringLiteral("Speed (m/s)"));
    plot->legend->setVisible(options.showBands);

    const PreparedData &data = *run.data;
    const std::vector<double> speed = truthSpeed(data);
    double vmax = 0;
    for (const double v : speed)
        if (std::isfinite(v))
            vmax = std::max(vmax, v);
    QCPGraph *graph = addGraph(xa, ya);
    graph->setObjectName(QStringLiteral("speed"));
    graph->setName(QStringLiteral("GPS speed"));
    graph->setPen(QPen(style.truthColor, style.lineWidth * 0.8));
    graph->setAntialiased(true);
    if (options.showBands)
        addBandLegend(plot, xa, ya, run.result.segments, style.segmentPalette);
    else
        graph->removeFromLegend();

    const double t0 = data.truthT.empty() ? 0.0 : data.truthT.front();
    const double t1 = data.truthT.empty() ? 1.0 : data.truthT.back();
    if (options.rescale)
        xa->setRange(t0, std::max(t1, t0 + 1.0));
    // The data once the time range is known: decimated to it.
    setDecimatedSeries(graph, data.truthT, speed, options.resolution, options.decimationMargin);

    if (!plot->layer(QStringLiteral("bands")))
        plot->addLayer(QStringLiteral("bands"), plot->layer(QStringLiteral("grid")), QCustomPlot::limBelow);

    // Space per second, to decide whether a label fits across its band or must be turned; before the
    // first layout the axis rect has no size, so estimate it from the widget.
    const double rectW = rect->width() > 10 ? rect->width() : std::max(100, plot->width() - 60);
    const double rectH = rect->height() > 10 ? rect->height() : std::max(80, plot->height() - 40);
    const double pxPerS = rectW / xa->range().size();
    const QFontMetricsF fm(style.smallFont());
    const auto labelStats = [](const SegmentResult &s) {
        return std::isfinite(s.meanSpeed)
            ? QStringLiteral("%1 ± %2").arg(s.meanSpeed, 0, 'f', 1).arg(s.stdSpeed, 0, 'f', 1)
            : QString();
    };
    const auto fitsAcross = [&](const SegmentResult &s) {
        return fm.horizontalAdvance(labelStats(s)) + 2 <= (s.segment.endS - s.segment.startS) * pxPerS;
    };

    // Head room above the curve for the labels: two lines across, or the length of a turned label.
    const auto &segments = run.result.segments;
    double labelPx = 0;
    if (options.showAnnotations)
        for (const SegmentResult &s : segments) {
            if (s.model == SegmentModel::Excluded)
                continue;
            labelPx = std::max(labelPx,
                fitsAcross(s) ? 2.2 * fm.height()
                              : fm.horizontalAdvance(s.segment.name + QLatin1Char(' ') + labelStats(s)));
        }
    const double headroom = std::clamp((labelPx + 0.03 * rectH + 4) / rectH, 0.05, 0.6);
    if (options.rescale)
        ya->setRange(0, std::max(1.0, vmax) * 1.03 / (1.0 - headroom));
    rect->axis(QCPAxis::atTop)->setRange(xa->range());
    rect->axis(QCPAxis::atRight)->setRange(ya->range());
    if (options.showImm && run.project.filter.imm.enabled)
        addImmStrip(plot, rect, run.result, style);

    // A full-height rectangle over a segment's time span on the bands layer.
    const auto bandRect = [&](const QString &name, const SegmentResult &s) {
        auto *item = new BandRect(plot);
        item->setObjectName(name);
        item->setLayer(QStringLiteral("bands"));
        item->setClipAxisRect(rect);
        for (QCPItemPosition *p : { item->topLeft, item->bottomRight }) {
            p->setAxes(xa, ya);
            p->setAxisRect(rect);
            p->setTypeX(QCPItemPosition::ptPlotCoords);
            p->setTypeY(QCPItemPosition::ptAxisRectRatio);
        }
        item->topLeft->setCoords(s.segment.startS, 0);
        item->bottomRight->setCoords(s.segment.endS, 1);
        return item;
    };
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const SegmentResult &s = segments[i];
        if (options.showBands) {
            QCPItemRect *band = bandRect(QStringLiteral("band:%1").arg(i), s);
            band->setBrush(segmentBandColor(s.model, style.segmentPalette));
            band->setPen(s.model == SegmentModel::Excluded ? Qt::NoPen : QPen(QColor(0, 0, 0, 60), 0.5));
            band->setSelectable(false);
            if (s.lostTrack()) {
                // A run of this segment lost track (RunConsistency): hatch the band over its colour.
                QCPItemRect *hatch = bandRect(QStringLiteral("diverged:%1").arg(i), s);
                hatch->setBrush(QBrush(QColor(60, 60, 60, 110), Qt::BDiagPattern));
                hatch->setPen(Qt::NoPen);
                hatch->setSelectable(false);
            }
        }
        if (options.showAnnotations && s.model != SegmentModel::Excluded) {
            const QString name = s.segment.name;
            const QString stats = labelStats(s);
            const bool across = fitsAcross(s);
            auto *label = new QCPItemText(plot);
            label->setObjectName(QStringLiteral("label:%1").arg(i));
            label->setClipToAxisRect(true);
            label->setClipAxisRect(rect);
            label->position->setAxes(xa, ya);
            label->position->setAxisRect(rect);
            label->position->setTypeX(QCPItemPosition::ptPlotCoords);
            label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
            label->position->setCoords(0.5 * (s.segment.startS + s.segment.endS), 0.015);
            label->setFont(style.smallFont());
            label->setColor(Qt::black);
            label->setPadding(QMargins(0, 0, 0, 0));
            label->setSelectable(false);
            if (across) {
                label->setText(stats.isEmpty() ? name : name + QLatin1Char('\n') + stats);
                label->setTextAlignment(Qt::AlignHCenter);
                label->setPositionAlignment(Qt::AlignHCenter | Qt::AlignTop);
            } else {
                // Narrow band: the label runs down the band (rotated text reads top to bottom).
                label->setText(stats.isEmpty() ? name : name + QLatin1Char(' ') + stats);
                label->setRotation(90);
                label->setPositionAlignment(Qt::AlignLeft | Qt::AlignVCenter);
            }
        }
    }
    // Labels of neighbouring narrow bands must not overlap: the ones that do not fit are hidden, at
    // the scale the plot has (or, before its first layout, the estimate the labels were turned by).
    if (options.showAnnotations) {
        const double lower = xa->range().lower;
        hideOverlappingLabels(plot, [&](double t) { return rect->left() + (t - lower) * pxPerS; });
    }
}

} // namespace skytrace
