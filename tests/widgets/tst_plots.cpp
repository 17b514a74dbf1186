// The plot builders shared by the GUI views and the exported figures: what they put into the
// QCustomPlot (named plottables, bands, panels), that rebuilding replaces instead of accumulating
// and keeps the axis rect, equal scale, and the truth speed against a closed form.

#include "geotiff.h"
#include "plots/cdfplot.h"
#include "plots/qcpinclude.h"
#include "plots/segmentcolors.h"
#include "plots/segmentgridplot.h"
#include "plots/speedplot.h"
#include "plots/trajectoryplot.h"
#include "tracking/modelregistry.h"

#include <QElapsedTimer>
#include <QPaintEngine>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

using namespace skytrace;

namespace {

// A paint device that records the rectangles drawn on it with the pen each had.
class RectRecorder : public QPaintDevice
{
public:
    struct Rect
    {
        QRectF rect;
        Qt::PenStyle pen;
    };
    QList<Rect> rects;

    QPaintEngine *paintEngine() const override { return &m_engine; }

protected:
    int metric(PaintDeviceMetric m) const override
    {
        switch (m) {
        case PdmWidth:
            return 1000;
        case PdmHeight:
            return 400;
        case PdmDpiX:
        case PdmDpiY:
        case PdmPhysicalDpiX:
        case PdmPhysicalDpiY:
            return 96;
        case PdmDepth:
            return 32;
        default:
            return QPaintDevice::metric(m);
        }
    }

private:
    class Engine : public QPaintEngine
    {
    public:
        explicit Engine(RectRecorder *owner)
            : QPaintEngine(QPaintEngine::AllFeatures)
            , m_owner(owner)
        { }
        bool begin(QPaintDevice *) override { return true; }
        bool end() override { return true; }
        void updateState(const QPaintEngineState &state) override
        {
            if (state.state() & DirtyPen)
                m_pen = state.pen().style();
        }
        void drawRects(const QRectF *rects, int count) override
        {
            for (int i = 0; i < count; ++i)
                m_owner->rects.append({ rects[i], m_pen });
        }
        void drawPixmap(const QRectF &, const QPixmap &, const QRectF &) override { }
        void drawPolygon(const QPointF *, int, PolygonDrawMode) override { }
        Type type() const override { return QPaintEngine::User; }

    private:
        RectRecorder *m_owner;
        Qt::PenStyle m_pen = Qt::SolidLine;
    };
    mutable Engine m_engine { this };
};

template<typename T>
T *findPlottable(QCustomPlot &plot, const QString &name)
{
    for (int i = 0; i < plot.plottableCount(); ++i)
        if (plot.plottable(i)->objectName() == name)
            return qobject_cast<T *>(plot.plottable(i));
    return nullptr;
}

int itemsNamed(QCustomPlot &plot, const QString &prefix)
{
    int n = 0;
    for (int i = 0; i < plot.itemCount(); ++i)
        n += plot.item(i)->objectName().startsWith(prefix) ? 1 : 0;
    return n;
}

void layOut(QCustomPlot &plot)
{
    plot.setViewport(QRect(0, 0, plot.width(), plot.height()));
    plot.replot(QCustomPlot::rpImmediateRefresh);
}

} // namespace

class TestPlots : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void segmentColours();
    void truthSpeedOfUniformCircle();
    void trajectoryHasNamedSeries();
    void trajectoryEqualScale();
    void trajectoryLegendEntriesNeverOverlap_data();
    void trajectoryLegendEntriesNeverOverlap();
    void rebuildReplacesAndKeepsAxisRect();
    void speedHasBandsAndAnnotations();
    void narrowBandsHaveNoOutline();
    void cdfCurvesEndAtOne();
    void cdfVariantsFollowTheProject();
    void cdfComparesLikeWithLike();
    void immProbabilitiesOnTheSpeedPlot();
    void basemapUnderTheTrajectory();
    void segmentGridHasOnePanelPerSegment();
    void switchingBuildersOnOnePlot();
    void buildCost();

private:
    std::unique_ptr<AnalysisRun> m_run;
};

void TestPlots::initTestCase()
{
    auto project = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
    QVERIFY2(project, project ? "" : qPrintable(project.error().toString()));
    auto run = runAnalysis(*project);
    QVERIFY2(run, run ? "" : qPrintable(run.error().toString()));
    m_run = std::make_unique<AnalysisRun>(std::move(*run));
}

void TestPlots::segmentColours()
{
    // Okabe–Ito in the plots (tst_palette checks they stay apart); the LaTeX tables keep the paper's.
    QCOMPARE(segmentModelColor(MotionModel::CT), QColor(0x00, 0x72, 0xB2));
    QCOMPARE(segmentModelColor(MotionModel::CA), QColor(0x00, 0x9E, 0x73));
    QCOMPARE(segmentModelColor(MotionModel::CV), QColor(0xF0, 0xE4, 0x42));
    QCOMPARE(modelInfo(MotionModel::CT).colour, 0xFD6864u);
    QCOMPARE(segmentModelColor(SegmentModel::Excluded), QColor(Qt::white));
    QVERIFY(segmentBandColor(MotionModel::CV).alpha() < 255);
}

void TestPlots::truthSpeedOfUniformCircle()
{
    // r = 50 m, ω = 0.3 rad/s at 10 Hz: |v| = 15 m/s; the central difference of a chord gives
    // 2 r sin(ω h) / (2 h) exactly.
    PreparedData d;
    const double r = 50, w = 0.3, h = 0.1;
    for (int i = 0; i < 200; ++i) {
        if (i >= 100 && i < 120)
            continue; // a 2 s dropout
        d.truthT.push_back(i * h);
        d.truthX.push_back(r * std::cos(w * i * h));
        d.truthY.push_back(r * std::sin(w * i * h));
    }
    const std::vector<double> v = truthSpeed(d);
    QCOMPARE(v.size(), d.truthT.size());
    const double chord = 2 * r * std::sin(w * h) / (2 * h);
    for (std::size_t i = 1; i + 1 < v.size(); ++i) {
        const bool edge = std::abs(d.truthT[i] - 9.9) < 1e-9 || std::abs(d.truthT[i] - 12.0) < 1e-9;
        const double expected = edge ? 2 * r * std::sin(w * h / 2) / h : chord; // one-sided at the dropout
        QVERIFY2(std::abs(v[i] - expected) < 1e-9,
            qPrintable(QStringLiteral("%1: %2 vs %3").arg(i).arg(v[i]).arg(expected)));
    }
    QVERIFY(std::abs(chord - 15.0) < 0.01);
}

void TestPlots::trajectoryHasNamedSeries()
{
    QCustomPlot plot;
    plot.resize(700, 500);
    TrajectoryPlotOptions o;
    o.showEkfRaw = true;
    buildTrajectoryPlot(&plot, *m_run, PlotStyle::screen(), o);
    for (const char *name :
        { "truth", "rfClean", "rfGlitch", "ekfRaw", "ekfClean", "sensors", "start", "end" })
        QVERIFY2(findPlottable<QCPCurve>(plot, QLatin1String(name)), name);
    const auto *truth = findPlottable<QCPCurve>(plot, QStringLiteral("truth"));
    QVERIFY(truth->dataCount() >= m_run->data->truthCount());
    const auto *sensors = findPlottable<QCPCurve>(plot, QStringLiteral("sensors"));
    QCOMPARE(sensors->dataCount(), int(m_run->data->sensorsLocal.size()));
    QCOMPARE(sensors->scatterStyle().shape(), QCPScatterStyle::ssSquare);
    // Glitches are the points over the threshold, the rest are clean.
    int over = 0;
    for (const PointResult &p : m_run->result.points)
        over += p.rfError > m_run->result.maxErrorM ? 1 : 0;
    QVERIFY(over > 0);
    QCOMPARE(findPlottable<QCPCurve>(plot, QStringLiteral("rfGlitch"))->dataCount(), over);
    QCOMPARE(findPlottable<QCPCurve>(plot, QStringLiteral("rfClean"))->dataCount(),
        int(m_run->result.points.size()) - over);
}

void TestPlots::trajectoryLegendEntriesNeverOverlap_data()
{
    QTest::addColumn<int>("width");
    QTest::addColumn<bool>("oneRow");
    QTest::newRow("narrow view") << 420 << false;
    QTest::newRow("view at 1600x1000") << 586 << false;
    QTest::newRow("wide") << 1600 << true;
}

void TestPlots::trajectoryLegendEntriesNeverOverlap()
{
    // Each entry gets at least its own width (icon and text) and stays inside the plot; the legend
    // takes as many columns as fit.
    QFETCH(int, width);
    QFETCH(bool, oneRow);
    QCustomPlot plot;
    plot.resize(width, 600);
    TrajectoryPlotOptions o;
    o.showEkfRaw = true;
    buildTrajectoryPlot(&plot, *m_run, PlotStyle::screen(), o);
    layOut(plot);
    QCPLegend *legend = plot.legend;
    int items = 0;
    for (int row = 0; row < legend->rowCount(); ++row) {
        int right = -1;
        for (int column = 0; column < legend->columnCount(); ++column) {
            if (!legend->hasElement(row, column))
                continue;
            auto *item = qobject_cast<QCPAbstractLegendItem *>(legend->element(row, column));
            QVERIFY(item);
            ++items;
            const QRect r = item->outerRect();
            QVERIFY2(
                r.width() >= item->minimumOuterSizeHint().width(), qPrintable(QString::number(r.width())));
            QVERIFY(r.left() >= right);
            QVERIFY2(r.right() <= width, qPrintable(QString::number(r.right())));
            right = r.right();
        }
    }
    int entries = 0; // truth, RF, glitches, EKF raw, EKF, sensors, start, end: none lost in the layout
    for (int i = 0; i < plot.plottableCount(); ++i)
        entries += legend->itemWithPlottable(plot.plottable(i)) ? 1 : 0;
    QCOMPARE(entries, 8);
    QCOMPARE(items, entries);
    QCOMPARE(legend->rowCount() == 1, oneRow);
}

void TestPlots::trajectoryEqualScale()
{
    QCustomPlot plot;
    plot.resize(900, 400);
    buildTrajectoryPlot(&plot, *m_run, PlotStyle::screen());
    layOut(plot);
    applyEqualScale(plot.axisRect());
    layOut(plot);
    applyEqualScale(plot.axisRect());
    const QCPAxisRect *rect = plot.axisRect();
    const double mx = plot.xAxis->range().size() / rect->width();
    const double my = plot.yAxis->range().size() / rect->height();
    QVERIFY2(std::abs(mx / my - 1.0) < 0.01, qPrintable(QStringLiteral("%1 vs %2").arg(mx).arg(my)));
    // The truth still fits.
    for (int i = 0; i < m_run->data->truthCount(); i += 50) {
        QVERIFY(plot.xAxis->range().contains(m_run->data->truthX[std::size_t(i)]));
        QVERIFY(plot.yAxis->range().contains(m_run->data->truthY[std::size_t(i)]));
    }
}

void TestPlots::rebuildReplacesAndKeepsAxisRect()
{
    QCustomPlot plot;
    plot.resize(600, 400);
    buildTrajectoryPlot(&plot, *m_run, PlotStyle::screen());
    const int plottables = plot.plottableCount();
    const int legendItems = plot.legend->itemCount();
    QCPAxisRect *rect = plot.axisRect();
    QCPAxis *x = plot.xAxis;
    TrajectoryPlotOptions keep;
    keep.rescale = false;
    plot.xAxis->setRange(-10, 10);
    buildTrajectoryPlot(&plot, *m_run, PlotStyle::screen(), keep);
    QCOMPARE(plot.plottableCount(), plottables);
    QCOMPARE(plot.legend->itemCount(), legendItems);
    QCOMPARE(plot.axisRect(), rect);
    QCOMPARE(plot.xAxis, x);
    QCOMPARE(plot.xAxis->range(), QCPRange(-10, 10)); // the zoom survives a live rerun
}

// A band is outlined where it is at least 2 logical pixels wide at the scale it is drawn, and only
// filled where it is narrower (the outlines would merge into a wash over the colours): decided when
// drawn, so zooming out drops the outlines and zooming in brings them back.
void TestPlots::narrowBandsHaveNoOutline()
{
    QCustomPlot plot;
    plot.resize(1000, 400);
    SpeedPlotOptions options;
    options.showAnnotations = false;
    buildSpeedPlot(&plot, *m_run, PlotStyle::screen(), options);
    plot.replot(); // lays out
    const auto outlinedBands = [&plot] {
        RectRecorder recorder;
        {
            QCPPainter painter(&recorder);
            plot.toPainter(&painter, 1000, 400);
        }
        int outlined = 0, filled = 0;
        for (const RectRecorder::Rect &r : recorder.rects)
            if (r.rect.height() > 100) { // the full-height bands (not the legend's swatches)
                ++filled;
                outlined += r.pen != Qt::NoPen ? 1 : 0;
            }
        return std::pair(outlined, filled);
    };
    const auto [outlinedWide, drawnWide] = outlinedBands();
    QVERIFY2(drawnWide > 5 && outlinedWide > 5,
        qPrintable(QStringLiteral("%1 %2").arg(outlinedWide).arg(drawnWide)));
    QCPAxis *time = plot.axisRect()->axis(QCPAxis::atBottom);
    const QCPRange whole = time->range();
    time->setRange(whole.lower, whole.lower + whole.size() * 200); // every band below 2 px
    const auto [outlinedNarrow, drawnNarrow] = outlinedBands();
    QVERIFY(drawnNarrow > 5);
    QCOMPARE(outlinedNarrow, 0);
    time->setRange(whole);
    QCOMPARE(outlinedBands().first, outlinedWide);
}

void TestPlots::speedHasBandsAndAnnotations()
{
    QCustomPlot plot;
    plot.resize(1000, 400);
    buildSpeedPlot(&plot, *m_run, PlotStyle::screen());
    const auto &segs = m_run->result.segments;
    QCOMPARE(itemsNamed(plot, QStringLiteral("band:")), int(segs.size()));
    int annotated = 0;
    for (const SegmentResult &s : segs)
        annotated += s.model != SegmentModel::Excluded ? 1 : 0;
    QCOMPARE(itemsNamed(plot, QStringLiteral("label:")), annotated);
    int hatched = 0;
    for (int i = 0; i < plot.itemCount(); ++i) {
        auto *band = qobject_cast<QCPItemRect *>(plot.item(i));
        if (band && band->objectName().startsWith(QLatin1String("diverged:"))) {
            // A hatch over the band of a segment whose filter run lost track.
            const int index = band->objectName().mid(9).toInt();
            QVERIFY(segs[std::size_t(index)].lostTrack());
            QCOMPARE(band->brush().style(), Qt::BDiagPattern);
            ++hatched;
            continue;
        }
        if (!band)
            continue;
        const int index = band->objectName().mid(5).toInt();
        QCOMPARE(band->brush().color().rgb(), segmentModelColor(segs[std::size_t(index)].model).rgb());
        QCOMPARE(band->topLeft->coords().x(), segs[std::size_t(index)].segment.startS);
    }
    int diverged = 0;
    for (const SegmentResult &s : segs)
        diverged += s.lostTrack() ? 1 : 0;
    QCOMPARE(hatched, diverged);
    QVERIFY(diverged > 0); // the demo's S2 raw run loses track
    // The labels carry the segment's mean ± std.
    for (int i = 0; i < plot.itemCount(); ++i)
        if (auto *label = qobject_cast<QCPItemText *>(plot.item(i))) {
            const SegmentResult &s = segs[std::size_t(label->objectName().mid(6).toInt())];
            QVERIFY(label->text().startsWith(s.segment.name));
            QVERIFY2(label->text().contains(
                         QStringLiteral("%1 ± %2").arg(s.meanSpeed, 0, 'f', 1).arg(s.stdSpeed, 0, 'f', 1)),
                qPrintable(label->text()));
        }
    auto *graph = findPlottable<QCPGraph>(plot, QStringLiteral("speed"));
    QVERIFY(graph);
    QCOMPARE(graph->dataCount(), m_run->data->truthCount());
    QVERIFY(plot.yAxis->range().upper > 10);
}

void TestPlots::cdfCurvesEndAtOne()
{
    QCustomPlot plot;
    buildCdfPlot(&plot, *m_run, PlotStyle::screen());
    for (const char *name : { "rfRaw", "rfClean", "ekfRaw", "ekfClean" }) {
        auto *g = findPlottable<QCPGraph>(plot, QLatin1String(name));
        QVERIFY2(g, name);
        QVERIFY(g->dataCount() > 10);
        QCOMPARE(g->data()->at(0)->value, 0.0);
        QCOMPARE((g->data()->end() - 1)->value, 1.0);
        QCOMPARE(g->lineStyle(), QCPGraph::lsStepLeft);
        const bool ekf = QByteArray(name).startsWith("ekf");
        QCOMPARE(g->pen().style(), ekf ? Qt::CustomDashLine : Qt::SolidLine);
    }
    // RF raw has the glitches: its largest error is beyond the clean threshold.
    QVERIFY(plot.xAxis->range().upper > m_run->result.maxErrorM);
}

void TestPlots::cdfVariantsFollowTheProject()
{
    Project project = m_run->project;
    QVERIFY(!cdfOptionsFor(project).showGated && !cdfOptionsFor(project).showSmoother);
    project.filter.gating.enabled = true;
    project.filter.smoother = true;
    const CdfPlotOptions options = cdfOptionsFor(project);
    QVERIFY(options.showGated && options.showSmoother);
    auto run = runAnalysis(project);
    QVERIFY2(run, run ? "" : qPrintable(run.error().toString()));
    QCustomPlot plot;
    buildCdfPlot(&plot, *run, PlotStyle::screen(), options);
    for (const char *name : { "smoothRaw", "smoothClean", "ekfGated" }) {
        auto *g = findPlottable<QCPGraph>(plot, QLatin1String(name));
        QVERIFY2(g, name);
        QVERIFY(g->dataCount() > 10);
        QCOMPARE((g->data()->end() - 1)->value, 1.0);
        QCOMPARE(g->pen().style(), Qt::CustomDashLine);
    }
    auto *gated = findPlottable<QCPGraph>(plot, QStringLiteral("ekfGated"));
    QVERIFY(gated->name().startsWith(
        QStringLiteral("EKF gated (n = %1)").arg(run->result.run(Estimator::EkfGated).stats.n)));
    // Without the options the plot has the paper's curves only: RF raw / clean over the filtered
    // points beside EKF raw / clean, and the RF-only curves over every paired point.
    buildCdfPlot(&plot, *run, PlotStyle::screen());
    QCOMPARE(plot.graphCount(), 6);
    QVERIFY(!findPlottable<QCPGraph>(plot, QStringLiteral("ekfGated")));
}

void TestPlots::cdfComparesLikeWithLike()
{
    // Every estimator curve is paired with the RF curve over the same points: equal n, in the curve
    // list and in the legend text of the graphs built from it (demo, then everything enabled).
    Project project = m_run->project;
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 1) {
            project.filter.gating.enabled = true;
            project.filter.smoother = true;
            project.filter.imm.enabled = true;
        }
        auto run = runAnalysis(project);
        QVERIFY2(run, run ? "" : qPrintable(run.error().toString()));
        const CdfPlotOptions options = cdfOptionsFor(project);
        const std::vector<CdfCurve> curves = cdfCurves(run->result, options);
        QCustomPlot plot;
        buildCdfPlot(&plot, *run, PlotStyle::screen(), options);
        QCOMPARE(plot.graphCount(), int(curves.size()));
        int pairs = 0;
        for (const CdfCurve &c : curves) {
            if (c.rf)
                continue;
            const auto rf = std::find_if(
                curves.begin(), curves.end(), [&](const CdfCurve &o) { return o.name == c.pairedWith; });
            QVERIFY2(rf != curves.end() && rf->rf, qPrintable(c.name));
            QCOMPARE(rf->pointsKey, c.pointsKey);
            QVERIFY2(rf->cdf->x.size() == c.cdf->x.size(), qPrintable(c.name));
            auto *g = findPlottable<QCPGraph>(plot, c.name);
            auto *gRf = findPlottable<QCPGraph>(plot, rf->name);
            QVERIFY(g && gRf);
            const QString n = QStringLiteral("(n = %1)").arg(c.cdf->x.size());
            QVERIFY2(g->name().endsWith(n) && gRf->name().endsWith(n),
                qPrintable(g->name() + QStringLiteral(" / ") + gRf->name()));
            ++pairs;
        }
        QCOMPARE(pairs, pass == 0 ? 2 : 7);
        // The paper's RF-only curves, over every paired point, are there and labelled as such.
        auto *all = findPlottable<QCPGraph>(plot, QStringLiteral("rfAllRaw"));
        QVERIFY(all);
        QVERIFY(
            all->name().startsWith(QStringLiteral("RF raw, all paired (n = %1)").arg(run->result.paired)));
    }
}

void TestPlots::immProbabilitiesOnTheSpeedPlot()
{
    QCustomPlot plot;
    plot.resize(900, 400);
    buildSpeedPlot(&plot, *m_run, PlotStyle::screen());
    QVERIFY(!findPlottable<QCPGraph>(plot, QStringLiteral("immCT"))); // IMM off in the demo
    QVERIFY(!plot.yAxis2->tickLabels());

    Project project = m_run->project;
    project.filter.imm.enabled = true;
    auto run = runAnalysis(project);
    QVERIFY2(run, run ? "" : qPrintable(run.error().toString()));
    buildSpeedPlot(&plot, *run, PlotStyle::screen());
    const int clean = run->result.paired - run->result.cleanedAway;
    // In a strip of their own under the speed plot (issue #11 item 12), not over the bands.
    QCOMPARE(plot.axisRectCount(), 2);
    QCPAxisRect *strip = plot.axisRect(1);
    QCOMPARE(strip->objectName(), QStringLiteral("immStrip"));
    for (const char *name : { "immCV", "immCA", "immCT" }) {
        auto *g = findPlottable<QCPGraph>(plot, QLatin1String(name));
        QVERIFY2(g, name);
        QCOMPARE(g->dataCount(), clean);
        QCOMPARE(g->valueAxis(), strip->axis(QCPAxis::atLeft));
        QCOMPARE(g->keyAxis(), strip->axis(QCPAxis::atBottom));
        for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it)
            QVERIFY(it->value >= 0.0 && it->value <= 1.0);
    }
    QVERIFY(!plot.yAxis2->tickLabels());
    QVERIFY(strip->axis(QCPAxis::atLeft)->range().contains(1.0));
    plot.replot();
    QVERIFY(strip->rect().top() >= plot.axisRect(0)->rect().bottom());
    QCOMPARE(strip->rect().left(), plot.axisRect(0)->rect().left()); // time axes line up
    QCOMPARE(strip->rect().right(), plot.axisRect(0)->rect().right());
    // The strip follows the timeline's zoom; the time labels are on the strip.
    plot.xAxis->setRange(50, 80);
    QCOMPARE(strip->axis(QCPAxis::atBottom)->range().lower, 50.0);
    QCOMPARE(strip->axis(QCPAxis::atBottom)->range().upper, 80.0);
    QVERIFY(!plot.xAxis->tickLabels());
    // Rebuilt without a rescale (a rerun), the zoom is kept and there is still one strip.
    SpeedPlotOptions keep;
    keep.rescale = false;
    buildSpeedPlot(&plot, *run, PlotStyle::screen(), keep);
    QCOMPARE(plot.axisRectCount(), 2);
    QCOMPARE(plot.xAxis->range().lower, 50.0);
    QCOMPARE(plot.axisRect(1)->axis(QCPAxis::atBottom)->range().upper, 80.0);
    // The CDF gets the IMM curves too.
    buildCdfPlot(&plot, *run, PlotStyle::screen(), cdfOptionsFor(project));
    QVERIFY(findPlottable<QCPGraph>(plot, QStringLiteral("immRaw")));
    QVERIFY(findPlottable<QCPGraph>(plot, QStringLiteral("immClean"))->dataCount() >= clean + 1); // + (0, 0)
    // Eight curves: the legend is above the plot, not over the curves (issue #11 item 12), and fits.
    QVERIFY(plot.legend->itemCount() > kMaxInsetLegendEntries);
    plot.replot();
    QVERIFY(plot.legend->outerRect().bottom() <= plot.axisRect()->rect().top());
    QVERIFY(plot.rect().contains(plot.legend->outerRect()));
    QVERIFY(plot.legend->rowCount() < plot.legend->itemCount()); // in columns
    // Rebuilt without the IMM, the strip is gone and the time labels are back.
    buildSpeedPlot(&plot, *m_run, PlotStyle::screen());
    QCOMPARE(plot.axisRectCount(), 1);
    QVERIFY(plot.xAxis->tickLabels());
    QVERIFY(!plot.yAxis2->tickLabels());
    QVERIFY(!findPlottable<QCPGraph>(plot, QStringLiteral("immCV")));
}

void TestPlots::basemapUnderTheTrajectory()
{
    // A 1e-5° WGS84 raster around the demo's frame origin.
    QTemporaryDir dir;
    const GeoPoint origin = m_run->data->frame->origin();
    skytrace::test::TestRaster raster;
    raster.width = 800;
    raster.height = 600;
    raster.crs = QStringLiteral("EPSG:4326");
    raster.geoTransform = { origin.lon - 0.004, 1e-5, 0.0, origin.lat + 0.003, 0.0, -1e-5 };
    const QString path = dir.filePath(QStringLiteral("ortho.tif"));
    QVERIFY(skytrace::test::writeGeoTiff(path, raster));

    AnalysisRun run = *m_run;
    run.project.basemap = BasemapSpec { path, 0.5 };
    run.basemap = loadRunBasemap(run.project, *run.data);
    QCustomPlot plot;
    plot.resize(700, 500);
    buildTrajectoryPlot(&plot, run, PlotStyle::screen());
    QCPItemPixmap *map = nullptr;
    for (int i = 0; i < plot.itemCount(); ++i)
        if (plot.item(i)->objectName() == QLatin1String("basemap"))
            map = qobject_cast<QCPItemPixmap *>(plot.item(i));
    QVERIFY(map);
    QCOMPARE(map->layer()->name(), QStringLiteral("basemap"));
    QVERIFY(map->layer()->index() < plot.layer(QStringLiteral("grid"))->index());
    // The north-west corner of the raster is where the frame puts it (within a pixel).
    const Eigen::Vector2d nw = run.data->frame->toLocal(origin.lat + 0.003, origin.lon - 0.004);
    QVERIFY(std::abs(map->topLeft->coords().x() - nw.x()) < 1.5);
    QVERIFY(std::abs(map->topLeft->coords().y() - nw.y()) < 1.5);
    // Opacity 0.5 on an opaque raster.
    const QImage image = map->pixmap().toImage();
    QVERIFY(std::abs(qAlpha(image.pixel(image.width() / 2, image.height() / 2)) - 128) <= 1);
    // The trajectory's series are all still there, above it.
    QVERIFY(findPlottable<QCPCurve>(plot, QStringLiteral("truth")));
    // A rebuild of the same plot (a segment edit) draws the pixmap it already made.
    const qint64 pixels = map->pixmap().cacheKey();
    buildTrajectoryPlot(&plot, run, PlotStyle::screen());
    map = nullptr;
    for (int i = 0; i < plot.itemCount(); ++i)
        if (plot.item(i)->objectName() == QLatin1String("basemap"))
            map = qobject_cast<QCPItemPixmap *>(plot.item(i));
    QVERIFY(map);
    QCOMPARE(map->pixmap().cacheKey(), pixels);

    // A broken basemap is a message in the plot, not a failed figure.
    run.project.basemap = BasemapSpec { dir.filePath(QStringLiteral("missing.tif")), 0.8 };
    run.basemap = loadRunBasemap(run.project, *run.data);
    buildTrajectoryPlot(&plot, run, PlotStyle::screen());
    QCPItemText *error = nullptr;
    for (int i = 0; i < plot.itemCount(); ++i)
        if (plot.item(i)->objectName() == QLatin1String("basemap:error"))
            error = qobject_cast<QCPItemText *>(plot.item(i));
    QVERIFY(error);
    QVERIFY(error->text().contains(QStringLiteral("missing.tif")));
    QVERIFY(findPlottable<QCPCurve>(plot, QStringLiteral("truth")));
    // The builder reads no file: a run without a loaded basemap draws none, whatever its project says.
    run.basemap.reset();
    buildTrajectoryPlot(&plot, run, PlotStyle::screen());
    for (int i = 0; i < plot.itemCount(); ++i)
        QVERIFY(!plot.item(i)->objectName().startsWith(QLatin1String("basemap")));
}

void TestPlots::segmentGridHasOnePanelPerSegment()
{
    QCustomPlot plot;
    plot.resize(900, 700);
    buildSegmentGridPlot(&plot, *m_run, PlotStyle::screen());
    int filtered = 0;
    for (const SegmentResult &s : m_run->result.segments)
        filtered += s.model != SegmentModel::Excluded ? 1 : 0;
    QCOMPARE(plot.axisRectCount(), filtered);
    // Each panel holds exactly its segment's truth samples, RF points and EKF points (sliced by
    // bisection and index range; counted here by scanning everything).
    std::map<QString, QCPAxisRect *> rectByTitle; // each panel's cell: its title above its rect
    for (QCPAxisRect *rect : plot.axisRects()) {
        auto *cell = qobject_cast<QCPLayoutGrid *>(rect->layout());
        QVERIFY(cell);
        rectByTitle[qobject_cast<QCPTextElement *>(cell->element(0, 0))->text()] = rect;
    }
    for (const SegmentResult &s : m_run->result.segments) {
        if (s.model == SegmentModel::Excluded)
            continue;
        QCPAxisRect *rect = rectByTitle[segmentPanelTitle(s)];
        QVERIFY(rect);
        int truth = 0, rf = 0, ekf = 0;
        for (std::size_t i = 0; i < m_run->data->truthT.size(); ++i)
            truth += s.segment.contains(m_run->data->truthT[i]) ? 1 : 0;
        for (const PointResult &p : m_run->result.points)
            if (p.tS >= s.segment.startS && p.tS <= s.segment.endS) {
                rf += 1;
                ekf += p.output(Estimator::EkfClean) ? 1 : 0;
            }
        std::map<QString, int> shown; // finite points per curve of this panel
        for (int i = 0; i < plot.plottableCount(); ++i) {
            auto *curve = qobject_cast<QCPCurve *>(plot.plottable(i));
            if (!curve || curve->keyAxis()->axisRect() != rect)
                continue;
            for (auto it = curve->data()->constBegin(); it != curve->data()->constEnd(); ++it)
                shown[curve->objectName()] += std::isnan(it->key) ? 0 : 1;
        }
        QCOMPARE(shown[QStringLiteral("truth")], truth);
        QCOMPARE(shown[QStringLiteral("rfClean")] + shown[QStringLiteral("rfGlitch")], rf);
        QCOMPARE(shown[QStringLiteral("ekfClean")], ekf);
    }
    QCOMPARE(segmentGridColumns(11), 4);
    QCOMPARE(segmentGridColumns(3), 3);
    QCOMPARE(segmentGridColumns(11, 3), 3);
    SegmentResult s;
    s.segment.name = QStringLiteral("S4");
    s.model = MotionModel::CA;
    s.firstPoint = 40;
    s.lastPoint = 51;
    QCOMPARE(segmentPanelTitle(s), QStringLiteral("S4 · CA · k 41–52"));
    layOut(plot); // draws without crashing
}

void TestPlots::switchingBuildersOnOnePlot()
{
    QCustomPlot plot;
    plot.resize(800, 500);
    buildSegmentGridPlot(&plot, *m_run, PlotStyle::screen());
    buildTrajectoryPlot(&plot, *m_run, PlotStyle::screen());
    QCOMPARE(plot.axisRectCount(), 1);
    QVERIFY(plot.legend);
    QVERIFY(plot.xAxis && plot.yAxis);
    buildSpeedPlot(&plot, *m_run, PlotStyle::screen());
    QCOMPARE(plot.axisRectCount(), 1);
    QCOMPARE(plot.xAxis->label(), QStringLiteral("Time (s)"));
    buildCdfPlot(&plot, *m_run, PlotStyle::printStyle(3.5));
    QCOMPARE(plot.plottableCount(), 6);
    QCOMPARE(plot.itemCount(), 2); // the threshold line and its label, nothing of the speed plot
    for (int i = 0; i < plot.itemCount(); ++i)
        QVERIFY(plot.item(i)->objectName().startsWith(QLatin1String("maxError")));
    layOut(plot);
}

void TestPlots::buildCost()
{
    // Not a timed assertion (benchmarks measure), a record of the cost per live rerun.
    QCustomPlot plot;
    plot.resize(800, 500);
    QElapsedTimer t;
    const auto measure = [&](const char *what, auto &&build) {
        build();
        t.start();
        for (int i = 0; i < 20; ++i)
            build();
        qInfo("%s: %.2f ms per build (%d truth samples, %zu points)", what, t.nsecsElapsed() / 20e6,
            m_run->data->truthCount(), m_run->result.points.size());
    };
    measure("trajectory", [&] { buildTrajectoryPlot(&plot, *m_run, PlotStyle::screen()); });
    measure("speed", [&] { buildSpeedPlot(&plot, *m_run, PlotStyle::screen()); });
    measure("cdf", [&] { buildCdfPlot(&plot, *m_run, PlotStyle::screen()); });
    measure("segments", [&] { buildSegmentGridPlot(&plot, *m_run, PlotStyle::screen()); });
    QVERIFY(plot.axisRectCount() > 1);
}

QTEST_MAIN(TestPlots)
#include "tst_plots.moc"
