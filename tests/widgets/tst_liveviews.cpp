// The live path (issue #13): after a filter edit the views update what changed in place instead of
// rebuilding. On the demo in a real Document: the CDF view keeps its RF curves (the same graphs, the
// same data) and refills its estimator curves with the new run's CDFs; an edit that changes the RF
// side (the max error) rebuilds it; the trajectory keeps its truth and refills the EKF curve,
// and rebuilds when a boundary moves; the timeline's "lost track" hatching follows the verdict. The
// truth-noise memo of the prepared data gives what the truth gives without it.

#include "projecthelpers.h"

#include "analysis/analysis.h"
#include "analysis/analysisrun.h"
#include "document/document.h"
#include "document/editsegmentcommand.h"
#include "document/valuecommands.h"
#include "plots/cdfplot.h"
#include "plots/qcpinclude.h"
#include "tracking/noisedefaults.h"
#include "views/cdfview.h"
#include "views/plotnavigation.h"
#include "views/timelineview.h"
#include "views/trajectoryview.h"

#include <QUndoStack>
#include <QtTest>

#include <algorithm>
#include <map>

using namespace skytrace;

namespace {

const QString kDemo = QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json");

QCPGraph *graphNamed(QCustomPlot *plot, const QString &name)
{
    for (int i = 0; i < plot->graphCount(); ++i)
        if (plot->graph(i)->objectName() == name)
            return plot->graph(i);
    return nullptr;
}

std::vector<std::pair<double, double>> pointsOf(const QCPGraph *graph)
{
    std::vector<std::pair<double, double>> points;
    for (auto it = graph->data()->constBegin(); it != graph->data()->constEnd(); ++it)
        points.emplace_back(it->key, it->value);
    return points;
}

// Whether every point of a graph lies on the left step function of a CDF (F = 0 before its first
// sample): what the curve of that CDF holds, decimated or not.
bool liesOn(const std::vector<std::pair<double, double>> &points, const EmpiricalCdf &cdf)
{
    for (const auto &[x, f] : points) {
        const auto it = std::upper_bound(cdf.x.begin(), cdf.x.end(), x);
        const double expected = it == cdf.x.begin() ? 0.0 : cdf.f(std::size_t(it - cdf.x.begin()) - 1);
        if (expected != f)
            return false;
    }
    return true;
}

// A view shown at about its size in the main window, built for the document's run.
template<typename View>
bool show(View &view, QSize size = QSize(700, 450))
{
    view.resize(size);
    view.show();
    if (!QTest::qWaitForWindowExposed(&view))
        return false;
    view.refresh();
    QCoreApplication::processEvents();
    return true;
}

} // namespace

class TestLiveViews : public QObject
{
    Q_OBJECT

private slots:
    void filterEditRefillsOnlyTheEstimatorCurves()
    {
        Document document;
        QVERIFY(document.open(kDemo));
        CdfView view(&document);
        QVERIFY(show(view));
        QCustomPlot *plot = view.plot();
        // Guarded: a rebuild deletes them.
        QPointer<QCPGraph> rf = graphNamed(plot, QStringLiteral("rfClean"));
        QPointer<QCPGraph> ekf = graphNamed(plot, QStringLiteral("ekfClean"));
        QVERIFY(rf && ekf);
        const auto ekfBefore = pointsOf(ekf);
        rf->setProperty("drawnBeforeTheEdit", true); // a rebuilt curve would not carry it
        const std::shared_ptr<const AnalysisRun> before = document.run();
        QVERIFY(liesOn(ekfBefore, before->result.run(Estimator::EkfClean).cdf));

        // A much larger q: other EKF errors, the same RF errors.
        const int index = test::firstFilteredSegment(document.project());
        QVERIFY(index >= 0);
        Segment segment = document.project().segments[std::size_t(index)];
        segment.q = ProcessNoise { 50.0, 50.0, 0.5 };
        document.undoStack()->push(new EditSegmentCommand(&document, index, segment, QStringLiteral("q")));
        QVERIFY(document.waitForRerun());
        QCoreApplication::processEvents();
        const std::shared_ptr<const AnalysisRun> after = document.run();
        QVERIFY(after != before);

        // The same graphs (nothing rebuilt), the RF curve unchanged, the EKF curve the new run's.
        QVERIFY(rf && ekf);
        QCOMPARE(graphNamed(plot, QStringLiteral("rfClean")), rf.data());
        QCOMPARE(graphNamed(plot, QStringLiteral("ekfClean")), ekf.data());
        QVERIFY(rf->property("drawnBeforeTheEdit").toBool());
        // Still the RF errors (a zoom or resize may have re-decimated it meanwhile, so not compared
        // point by point with before).
        const auto clean = std::find_if(after->result.compared.begin(), after->result.compared.end(),
            [](const Comparison &c) { return c.id == Estimator::EkfClean; });
        QVERIFY(clean != after->result.compared.end());
        QVERIFY(liesOn(pointsOf(rf), clean->cdfRf));
        const auto ekfAfter = pointsOf(ekf);
        QVERIFY(ekfAfter != ekfBefore);
        QVERIFY(liesOn(ekfAfter, after->result.run(Estimator::EkfClean).cdf));
        QVERIFY(!liesOn(ekfAfter, before->result.run(Estimator::EkfClean).cdf));
        // Every estimator curve on its own layer above the RF curves.
        QVERIFY(ekf->layer() != rf->layer());
        QVERIFY(ekf->layer()->index() > rf->layer()->index());
        QCOMPARE(ekf->layer()->mode(), QCPLayer::lmBuffered);
    }

    void trajectoryFilterEditRefillsOnlyTheEkf()
    {
        Document document;
        QVERIFY(document.open(kDemo));
        TrajectoryView view(&document);
        QVERIFY(show(view, QSize(800, 600)));
        QCustomPlot *plot = view.plot();
        const auto curve = [plot](const QString &name) -> QCPCurve * {
            for (int i = 0; i < plot->plottableCount(); ++i)
                if (plot->plottable(i)->objectName() == name)
                    return qobject_cast<QCPCurve *>(plot->plottable(i));
            return nullptr;
        };
        // Guarded: a rebuild deletes them.
        QPointer<QCPCurve> truth = curve(QStringLiteral("truth"));
        document.setSyncBudgetMs(-1.0); // the reruns on the worker, as on a long flight
        QPointer<QCPCurve> ekf = curve(QStringLiteral("ekfClean"));
        QVERIFY(truth && ekf);
        truth->setProperty("drawnBeforeTheEdit", true);
        std::vector<double> ekfBefore;
        for (auto it = ekf->data()->constBegin(); it != ekf->data()->constEnd(); ++it)
            ekfBefore.push_back(it->key);

        const int index = test::firstFilteredSegment(document.project());
        Segment segment = document.project().segments[std::size_t(index)];
        segment.q = ProcessNoise { 50.0, 50.0, 0.5 };
        document.undoStack()->push(new EditSegmentCommand(&document, index, segment, QStringLiteral("q")));
        QVERIFY(document.waitForRerun());
        QCoreApplication::processEvents();
        // The truth is the curve drawn before (not rebuilt), the EKF curve holds the new run.
        QVERIFY(truth && ekf);
        QCOMPARE(curve(QStringLiteral("truth")), truth.data());
        QVERIFY(truth->property("drawnBeforeTheEdit").toBool());
        std::vector<double> ekfAfter;
        for (auto it = ekf->data()->constBegin(); it != ekf->data()->constEnd(); ++it)
            ekfAfter.push_back(it->key);
        QVERIFY(ekfAfter != ekfBefore);

        // A moved boundary is a segmentation change: the plot is built again.
        Segment moved = document.project().segments[std::size_t(index)];
        moved.endS -= 1.0;
        document.undoStack()->push(new EditSegmentCommand(&document, index, moved, QStringLiteral("end")));
        QVERIFY(document.waitForRerun());
        QCoreApplication::processEvents();
        QCPCurve *rebuilt = curve(QStringLiteral("truth"));
        QVERIFY(rebuilt);
        QVERIFY(!rebuilt->property("drawnBeforeTheEdit").toBool());
    }

    // Whether a band is hatched ("filter lost track") follows the filter's verdict: a q edit that
    // changes it redraws the hatch, though the segments are the same.
    void timelineHatchFollowsTheVerdict()
    {
        Document document;
        QVERIFY(document.open(kDemo));
        TimelineView view(&document);
        QVERIFY(show(view, QSize(900, 300)));
        const auto hatched = [&view] {
            QSet<QString> names;
            for (int i = 0; i < view.plot()->itemCount(); ++i)
                if (view.plot()->item(i)->objectName().startsWith(QLatin1String("diverged:")))
                    names << view.plot()->item(i)->objectName();
            return names;
        };
        const auto verdicts = [&document] {
            QSet<QString> names;
            const auto &segments = document.run()->result.segments;
            for (std::size_t i = 0; i < segments.size(); ++i)
                if (segments[i].lostTrack())
                    names << QStringLiteral("diverged:%1").arg(i);
            return names;
        };
        QCOMPARE(hatched(), verdicts());
        // A q for each filtered segment in turn, far from its own, until one changes a verdict.
        bool flipped = false;
        for (std::size_t i = 0; i < document.project().segments.size() && !flipped; ++i) {
            const Segment original = document.project().segments[i];
            if (original.model == SegmentModel::Excluded)
                continue;
            for (const double q : { 1e-6, 1e4 }) {
                const QSet<QString> before = verdicts();
                Segment edited = original;
                edited.q = ProcessNoise { q, q, q };
                document.undoStack()->push(
                    new EditSegmentCommand(&document, int(i), edited, QStringLiteral("q")));
                QVERIFY(document.waitForRerun());
                QCoreApplication::processEvents();
                QCOMPARE(hatched(), verdicts());
                if (verdicts() != before) {
                    flipped = true;
                    break;
                }
                document.undoStack()->undo();
                QVERIFY(document.waitForRerun());
            }
        }
        QVERIFY2(flipped, "no q edit changed a segment's verdict: the test shows nothing");
    }

    void thresholdEditRebuildsTheCurves()
    {
        Document document;
        QVERIFY(document.open(kDemo));
        CdfView view(&document);
        QVERIFY(show(view));
        QCustomPlot *plot = view.plot();
        const auto rfBefore = pointsOf(graphNamed(plot, QStringLiteral("rfClean")));

        document.undoStack()->push(new SetMaxErrorCommand(&document, document.project().maxErrorM * 0.5));
        QVERIFY(document.waitForRerun());
        QCoreApplication::processEvents();
        QCPGraph *rf = graphNamed(plot, QStringLiteral("rfClean"));
        QVERIFY(rf);
        const auto rfAfter = pointsOf(rf);
        QVERIFY(rfAfter != rfBefore);
        const std::shared_ptr<const AnalysisRun> run = document.run();
        const auto clean = std::find_if(run->result.compared.begin(), run->result.compared.end(),
            [](const Comparison &c) { return c.id == Estimator::EkfClean; });
        QVERIFY(clean != run->result.compared.end());
        QVERIFY(liesOn(rfAfter, clean->cdfRf));
        // The legend's n follows the new clean set.
        QVERIFY2(
            rf->name().contains(QStringLiteral("n = %1").arg(clean->cdfRf.x.size())), qPrintable(rf->name()));
    }

    // Ticking or unticking a filter option changes the curves (and, past kMaxInsetLegendEntries, the
    // layout: the legend moves above the plot in a new axis rect). Unzoomed, the range follows the
    // data: the automatic one of the new run. Zoomed, the user's zoom stays. Never QCustomPlot's
    // default 0–5 × 0–5 of a new axis rect (issue #28 item 1).
    void filterOptionTogglesKeepTheCdfRange()
    {
        Document document;
        QVERIFY(document.open(kDemo));
        CdfView view(&document);
        QVERIFY(show(view));
        QCustomPlot *plot = view.plot();
        const QCPRange automatic = plot->xAxis->range();
        const double maxError = document.project().maxErrorM;
        QCOMPARE(automatic.lower, 0.0);
        QVERIFY2(automatic.upper > maxError, qPrintable(QString::number(automatic.upper)));
        QCOMPARE(plot->yAxis->range(), QCPRange(0, 1.02));
        const auto toggle = [&document](auto change) {
            FilterConfig filter = document.project().filter;
            change(filter);
            document.undoStack()->push(
                new SetFilterConfigCommand(&document, filter, QStringLiteral("toggle")));
            if (!document.waitForRerun())
                return false;
            QCoreApplication::processEvents();
            return true;
        };
        const auto smoother = [](FilterConfig &f) { f.smoother = !f.smoother; };
        const auto gating = [](FilterConfig &f) { f.gating.enabled = !f.gating.enabled; };
        const auto imm = [](FilterConfig &f) { f.imm.enabled = !f.imm.enabled; };

        // Unzoomed: every toggle shows the automatic range, on and off.
        QVERIFY(toggle(smoother));
        QCOMPARE(plot->xAxis->range(), automatic);
        QCOMPARE(plot->yAxis->range(), QCPRange(0, 1.02));
        QVERIFY(toggle(gating));
        QVERIFY(toggle(imm));
        QCOMPARE(plot->xAxis->range(), automatic);
        QCOMPARE(plot->yAxis->range(), QCPRange(0, 1.02));
        QVERIFY(toggle(smoother));
        QVERIFY(toggle(gating));
        QVERIFY(toggle(imm));
        QCOMPARE(plot->xAxis->range(), automatic);
        QCOMPARE(plot->yAxis->range(), QCPRange(0, 1.02));
        QVERIFY(plot->legend->itemCount() <= kMaxInsetLegendEntries);

        // Zoomed in: the zoom survives the option toggles (and the layout changes they make).
        const QCPRange zoom(5.0, 25.0);
        plot->xAxis->setRange(zoom);
        QVERIFY(toggle(gating));
        QCOMPARE(plot->xAxis->range(), zoom);
        QCOMPARE(plot->yAxis->range(), QCPRange(0, 1.02));
        QVERIFY(toggle(gating));
        QCOMPARE(plot->xAxis->range(), zoom);
        QCOMPARE(plot->yAxis->range(), QCPRange(0, 1.02));
        // Wheel and drag still reach the axis of the (possibly new) axis rect.
        QCOMPARE(plot->axisRect()->rangeZoomAxis(Qt::Horizontal), plot->xAxis);

        // Home: the automatic range again, which the next toggle follows.
        view.navigation()->resetView();
        QCOMPARE(plot->xAxis->range(), automatic);
        QVERIFY(toggle(imm));
        QCOMPARE(plot->xAxis->range(), automatic);
    }

    void rememberedTruthNoiseIsTheTruths()
    {
        Document document;
        QVERIFY(document.open(kDemo));
        const PreparedData &data = *document.run()->data;
        for (const Segment &segment : document.project().segments) {
            const auto [first, last] = truthRange(data, segment.startS, segment.endS);
            const std::size_t n = std::size_t(std::max(0, last - first));
            const auto slice = [&](const std::vector<double> &v) {
                return std::span<const double>(v).subspan(std::size_t(first), n);
            };
            const MotionModel model = toMotionModel(segment.model).value_or(MotionModel::CV);
            const ProcessNoise direct
                = defaultProcessNoise(model, slice(data.truthT), slice(data.truthX), slice(data.truthY));
            // Asked twice: computed, then remembered; both the truth's.
            for (int pass = 0; pass < 2; ++pass) {
                const ProcessNoise q = defaultProcessNoiseFor(data, segment);
                QCOMPARE(q.qx, direct.qx);
                QCOMPARE(q.qy, direct.qy);
                QCOMPARE(q.third, direct.third);
            }
        }
        // A copy (made to be changed) remembers nothing: moved truth gives its own noise.
        PreparedData moved = data;
        for (std::size_t i = 0; i < moved.truthX.size(); ++i)
            moved.truthX[i] += 0.5 * moved.truthT[i] * moved.truthT[i]; // an added acceleration of 1 m/s²
        const Segment &segment
            = document.project().segments[std::size_t(test::firstFilteredSegment(document.project()))];
        QVERIFY(defaultProcessNoiseFor(moved, segment).qx != defaultProcessNoiseFor(data, segment).qx
            || toMotionModel(segment.model) == MotionModel::CV);
    }
};

QTEST_MAIN(TestLiveViews)
#include "tst_liveviews.moc"
