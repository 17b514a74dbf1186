// Figures and views with their long polylines decimated to the output's pixels (issue #13), on a
// simulated one-hour racetrack flight (36,000 truth samples, the benchmarks' flight): each figure
// rendered to a real PNG with and without decimation at the same size and DPI looks the same (every
// pixel that differs has a pixel of the same colour within one pixel in the other image), while a
// deliberately coarse decimation does not (the comparison can fail); the decimated trajectory hands
// QCustomPlot a fraction of the truth samples; zooming the trajectory and timeline views in
// decimates again for the visible range, which then holds every sample there.

#include "../bench/benchflight.h"
#include "imagecompare.h"

#include "analysis/analysisrun.h"
#include "document/document.h"
#include "figures/figureexporter.h"
#include "plots/plotdecimation.h"
#include "plots/qcpinclude.h"
#include "plots/trajectoryplot.h"
#include "project/project.h"
#include "views/plotredecimation.h"
#include "views/timelineview.h"
#include "views/trajectoryview.h"

#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>
#include <set>

using namespace skytrace;
using test::differingPixels;
using test::unmatchedPixels;

namespace {

template<typename T>
T *findPlottable(QCustomPlot *plot, const QString &name)
{
    for (int i = 0; i < plot->plottableCount(); ++i)
        if (plot->plottable(i)->objectName() == name)
            return qobject_cast<T *>(plot->plottable(i));
    return nullptr;
}

} // namespace

class TestDecimatedPlots : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void figuresLookTheSame_data();
    void figuresLookTheSame();
    void decimatedTrajectoryHoldsFewerPoints();
    void zoomingTheTrajectoryViewDecimatesAgain();
    void zoomingTheTimelineDecimatesAgain();

private:
    QTemporaryDir m_dir;
    QString m_project;
    std::unique_ptr<AnalysisRun> m_run;
};

void TestDecimatedPlots::initTestCase()
{
    QVERIFY(m_dir.isValid());
    // The rendered PNGs can be looked at: SKYTRACE_KEEP_TEST_FILES=1 keeps them.
    if (qEnvironmentVariableIsSet("SKYTRACE_KEEP_TEST_FILES")) {
        m_dir.setAutoRemove(false);
        qInfo("files in %s", qPrintable(m_dir.path()));
    }
    m_project = bench::writeRacetrackFlight(m_dir.path(), 3600.0, QStringLiteral("flight1h.skytrace.json"));
    auto project = loadProject(m_project);
    QVERIFY2(project, project ? "" : qPrintable(project.error().toString()));
    auto run = runAnalysis(*project);
    QVERIFY2(run, run ? "" : qPrintable(run.error().toString()));
    m_run = std::make_unique<AnalysisRun>(std::move(run).value());
    QVERIFY(m_run->data->truthCount() > 35000);
}

void TestDecimatedPlots::figuresLookTheSame_data()
{
    QTest::addColumn<FigureKind>("kind");
    QTest::addColumn<int>("dpi");
    QTest::newRow("trajectory 300 dpi") << FigureKind::Trajectory << 300;
    QTest::newRow("trajectory 96 dpi") << FigureKind::Trajectory << 96;
    QTest::newRow("speed 300 dpi") << FigureKind::Speed << 300;
    QTest::newRow("cdf 300 dpi") << FigureKind::Cdf << 300;
    QTest::newRow("segments 150 dpi") << FigureKind::Segments << 150;
}

void TestDecimatedPlots::figuresLookTheSame()
{
    QFETCH(FigureKind, kind);
    QFETCH(int, dpi);
    const QSizeF size(7.16, 4.0);
    const auto render = [&](const QString &name, double resolution) {
        const QString path = m_dir.filePath(name);
        const Status s
            = FigureExporter::exportFigure(kind, *m_run, path, FigureFormat::Png, size, dpi, 0, resolution);
        if (!s)
            qWarning("%s", qPrintable(s.error().toString()));
        return QImage(path).convertToFormat(QImage::Format_RGB32);
    };
    const QString stem = QStringLiteral("%1-%2").arg(figureKindName(kind)).arg(dpi);
    // The reference draws every sample exactly: 1,000 samples a logical pixel keep every one (and
    // turn off QCustomPlot's own adaptive sampling of the graphs, which resolution 0 leaves on, as
    // before issue #13; it merges samples per 96-dpi logical pixel).
    const QImage full = render(stem + QStringLiteral("-full.png"), 1000.0);
    const QImage decimated
        = render(stem + QStringLiteral("-decimated.png"), FigureExporter::kAutomaticResolution);
    QVERIFY(!full.isNull() && !decimated.isNull());
    QCOMPARE(decimated.size(), full.size());
    const qint64 pixels = qint64(full.width()) * full.height();
    const qint64 unmatched = unmatchedPixels(full, decimated);
    qInfo("%s: %lld of %lld pixels differ, %lld with no match within 1 px", qPrintable(stem),
        differingPixels(full, decimated), pixels, unmatched);
    // At most 0.1 % (the dashed CDF curves' dash phase moves a little where the steps are merged).
    QVERIFY2(unmatched <= pixels / 1000, qPrintable(QString::number(unmatched)));

    if (kind == FigureKind::Trajectory) {
        // The paths had no adaptive sampling: resolution 0 is the figure as it was before, the same
        // as the reference.
        const QImage before = render(stem + QStringLiteral("-before.png"), 0);
        const qint64 differ = differingPixels(full, before);
        qInfo("%s: resolution 0 and 1,000 differ in %lld pixels", qPrintable(stem), differ);
        const qint64 beforeUnmatched = unmatchedPixels(full, before);
        qInfo("%s: %lld of them with no match within 1 px", qPrintable(stem), beforeUnmatched);
        // Not zero: long lines are stroked in pieces (plots/piecewiselines.h), and the two point
        // lists put the pieces' shared segments, whose antialiased fringe is blended twice, at
        // different vertices (49 pixels of 2.6 M at 300 dpi).
        QVERIFY(beforeUnmatched <= pixels / 20000);
    }
    if (kind == FigureKind::Trajectory || kind == FigureKind::Speed) {
        // Cells of eight logical pixels: visibly different, and the comparison says so.
        const QImage coarse = render(stem + QStringLiteral("-coarse.png"), 0.125);
        const qint64 coarseUnmatched = unmatchedPixels(full, coarse);
        qInfo("%s with 8-pixel cells: %lld with no match within 1 px", qPrintable(stem), coarseUnmatched);
        QVERIFY(coarseUnmatched > 4 * (pixels / 1000));
    }
}

void TestDecimatedPlots::decimatedTrajectoryHoldsFewerPoints()
{
    const auto truthPoints = [&](double resolution) {
        QCustomPlot plot;
        plot.resize(687, 384); // 7.16 × 4 in at 96 logical dpi, as the exporter lays it out
        FigureExporter::renderFigure(
            FigureKind::Trajectory, *m_run, &plot, PlotStyle::printStyle(7.16), 0, resolution);
        QCPCurve *truth = findPlottable<QCPCurve>(&plot, QStringLiteral("truth"));
        return truth ? truth->dataCount() : -1;
    };
    const int full = truthPoints(0);
    const int fine = truthPoints(1000.0);
    qInfo("at 1,000 samples a logical pixel: %d", fine);
    QVERIFY(fine >= full * 97 / 100); // all but samples collinear to a thousandth of a pixel
    const int decimated = truthPoints(exportDecimationResolution(true, 300, true));
    qInfo("truth points handed to QCustomPlot: %d without, %d with decimation (300 dpi)", full, decimated);
    QVERIFY(full >= m_run->data->truthCount());
    QVERIFY(decimated > 0);
    QVERIFY2(decimated * 4 < full, qPrintable(QString::number(decimated)));
}

void TestDecimatedPlots::zoomingTheTrajectoryViewDecimatesAgain()
{
    Document document;
    QVERIFY(document.open(m_project));
    TrajectoryView view(&document);
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.refresh();
    QCoreApplication::processEvents();
    QCustomPlot *plot = view.plot();
    const PreparedData &data = *document.run()->data;
    QCPCurve *truth = findPlottable<QCPCurve>(plot, QStringLiteral("truth"));
    QVERIFY(truth);
    const int overview = truth->dataCount();
    QVERIFY2(overview < data.truthCount() / 2, qPrintable(QString::number(overview)));

    // The overview's points, to measure them at the zoomed scale below.
    std::vector<std::pair<double, double>> overviewPoints;
    for (auto it = truth->data()->constBegin(); it != truth->data()->constEnd(); ++it)
        overviewPoints.emplace_back(it->key, it->value);

    // Zoom into 30 m around a sample in the middle of the flight: ~0.04 m a pixel.
    const std::size_t mid = data.truthT.size() / 2;
    const int before = view.redecimation()->count();
    plot->xAxis->setRange(data.truthX[mid], 30.0, Qt::AlignCenter);
    plot->yAxis->setRange(
        data.truthY[mid], 30.0 * plot->axisRect()->height() / plot->axisRect()->width(), Qt::AlignCenter);
    plot->replot();
    QTRY_VERIFY(view.redecimation()->count() > before);
    truth = findPlottable<QCPCurve>(plot, QStringLiteral("truth"));
    QVERIFY(truth);
    std::vector<std::pair<double, double>> zoomedPoints;
    for (auto it = truth->data()->constBegin(); it != truth->data()->constEnd(); ++it)
        zoomedPoints.emplace_back(it->key, it->value);

    // The farthest visible truth sample from a polyline, in pixels of the zoomed view.
    const QCPRange xr = plot->xAxis->range(), yr = plot->yAxis->range();
    const auto farthest = [&](const std::vector<std::pair<double, double>> &line) {
        std::vector<QPointF> px;
        for (const auto &[x, y] : line)
            px.emplace_back(plot->xAxis->coordToPixel(x), plot->yAxis->coordToPixel(y));
        double worst = 0;
        for (std::size_t i = 0; i < data.truthT.size(); ++i) {
            if (!xr.contains(data.truthX[i]) || !yr.contains(data.truthY[i]))
                continue;
            const QPointF p(
                plot->xAxis->coordToPixel(data.truthX[i]), plot->yAxis->coordToPixel(data.truthY[i]));
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t k = 1; k < px.size(); ++k) {
                const QPointF a = px[k - 1], b = px[k];
                if (std::isnan(a.x()) || std::isnan(b.x()))
                    continue;
                const QPointF d = b - a;
                const double len2 = QPointF::dotProduct(d, d);
                const double s = len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, d) / len2, 0.0, 1.0) : 0.0;
                const QPointF e = p - (a + s * d);
                best = std::min(best, std::hypot(e.x(), e.y()));
            }
            worst = std::max(worst, best);
        }
        return worst;
    };
    const double overviewError = farthest(overviewPoints);
    const double zoomedError = farthest(zoomedPoints);
    qInfo("overview %d points of %d: %.1f px from a visible sample at the zoom; re-decimated %d "
          "points: %.2f px",
        overview, data.truthCount(), overviewError, truth->dataCount(), zoomedError);
    // Half-pixel cells: within half a cell plus a cell diagonal (0.96 px) of every sample.
    QVERIFY2(zoomedError <= 1.0, qPrintable(QString::number(zoomedError)));
    QVERIFY(overviewError > 3.0);
    // The other laps, outside the zoom and its margin, are left out.
    QVERIFY(truth->dataCount() < overview * 2);
}

void TestDecimatedPlots::zoomingTheTimelineDecimatesAgain()
{
    Document document;
    QVERIFY(document.open(m_project));
    TimelineView view(&document);
    view.resize(900, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.refresh();
    QCoreApplication::processEvents();
    QCustomPlot *plot = view.plot();
    const PreparedData &data = *document.run()->data;
    QCPGraph *speed = findPlottable<QCPGraph>(plot, QStringLiteral("speed"));
    QVERIFY(speed);
    const int overview = speed->dataCount();
    QVERIFY2(overview < data.truthCount() / 2, qPrintable(QString::number(overview)));

    const int before = view.redecimation()->count();
    plot->xAxis->setRange(1800.0, 1860.0); // a minute: 600 samples in ~800 pixels
    plot->replot();
    QTRY_VERIFY(view.redecimation()->count() > before);
    speed = findPlottable<QCPGraph>(plot, QStringLiteral("speed"));
    int visible = 0, kept = 0;
    for (std::size_t i = 0; i < data.truthT.size(); ++i)
        if (data.truthT[i] >= 1800.0 && data.truthT[i] <= 1860.0) {
            ++visible;
            const auto it = speed->data()->findBegin(data.truthT[i], false);
            kept += it != speed->data()->constEnd() && it->key == data.truthT[i] ? 1 : 0;
        }
    qInfo("timeline overview %d points of %d; zoomed: %d of %d visible samples", overview, data.truthCount(),
        kept, visible);
    QVERIFY(visible >= 590);
    QCOMPARE(kept, visible);
}

QTEST_MAIN(TestDecimatedPlots)
#include "tst_decimatedplots.moc"
