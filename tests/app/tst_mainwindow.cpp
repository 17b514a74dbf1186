// Widget tests of the workbench on the demo experiment, driving the real widgets under the offscreen
// platform: boundary drags with synthesised mouse events, model edits through the table's combo box,
// q spin-box edits (merged into one undo step), exact undo/redo, save and reopen, linked selection,
// and bad input (an invalid project, a broken file in the import dialog) that leaves the work intact.

#include "actions.h"
#include "analysis/tuning.h"
#include "dialogs/importdialog.h"
#include "document/autosaver.h"
#include "document/document.h"
#include "guiapp.h"
#include "helpdialogs.h"
#include "mainwindow.h"
#include "panels/glitchespanel.h"
#include "panels/inspectorpanel.h"
#include "panels/panelregistry.h"
#include "panels/parameterspanel.h"
#include "panels/segmentspanel.h"
#include "panels/statisticspanel.h"
#include "segmentactions.h"
#include "tablemodels/segmentsmodel.h"
#include "tablemodels/statisticsmodel.h"
#include "tracking/modelregistry.h"
#include "views/cdfview.h"
#include "views/timelineview.h"
#include "views/trajectoryview.h"

#include "geotiff.h"
#include "mainwindowtest.h"
#include "plots/qcpinclude.h"
#include "smalltmpfs.h"
#include "statisticsnumbers.h"
#include "workbenchhelpers.h"
#include <QAbstractItemModelTester>
#include <QComboBox>
#include <QDockWidget>
#include <QMenu>
#include <QScrollArea>
#include <QStatusBar>
#include <QTableView>
#include <QTableWidget>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace skytrace;
using skytrace::test::demoProject;
using skytrace::test::plottableNamed;
using skytrace::test::sameNumbers;
using skytrace::test::segmentIndex;
using skytrace::test::SmallTmpfs;
using skytrace::test::statisticsNumbers;

namespace {

int statisticsRow(const StatisticsModel &model, const QString &name)
{
    for (int row = 0; row < model.rowCount(); ++row)
        if (model.data(model.index(row, StatisticsModel::SegmentColumn)).toString() == name)
            return row;
    return -1;
}

int dataCount(QCPAbstractPlottable *p)
{
    if (auto *g = qobject_cast<QCPGraph *>(p))
        return g->dataCount();
    if (auto *c = qobject_cast<QCPCurve *>(p))
        return c->dataCount();
    return p ? p->interface1D() ? p->interface1D()->dataCount() : 0 : 0;
}

bool saneRange(const QCPRange &range)
{
    return std::isfinite(range.lower) && std::isfinite(range.upper) && range.size() > 0 && range.size() < 1e7;
}

// Points of the run inside [start, end] — counted directly, independently of the analysis.
int pointsInside(const AnalysisRun &run, double start, double end)
{
    int n = 0;
    for (const PointResult &p : run.result.points)
        n += p.tS >= start && p.tS <= end;
    return n;
}

} // namespace

class TestMainWindow : public skytrace::test::MainWindowTest
{
    Q_OBJECT

public:
    TestMainWindow()
        : MainWindowTest({ .desktopSize = false, .openDemo = true })
    { }

protected slots:
    // The base's, plus the two tables checked by QAbstractItemModelTester through every test.
    void init()
    {
        MainWindowTest::init();
        if (QTest::currentTestFailed())
            return;
        m_segmentsTester
            = std::make_unique<QAbstractItemModelTester>(m_window->panel<SegmentsPanel>()->model(),
                QAbstractItemModelTester::FailureReportingMode::QtTest);
        m_statisticsTester
            = std::make_unique<QAbstractItemModelTester>(m_window->panel<StatisticsPanel>()->model(),
                QAbstractItemModelTester::FailureReportingMode::QtTest);
    }

    void cleanup()
    {
        m_segmentsTester.reset();
        m_statisticsTester.reset();
        MainWindowTest::cleanup();
    }

private slots:
    // The docks come from the panel registry: one per row, named after it, holding the row's panel
    // (directly or in its scroll area), with the row's translated title; panel<T>() finds each.
    void everyRegisteredPanelHasItsDock()
    {
        const auto registry = panelRegistry();
        QCOMPARE(m_window->panels().size(), qsizetype(registry.size()));
        for (std::size_t i = 0; i < registry.size(); ++i) {
            const PanelInfo &info = registry[i];
            auto *dock = m_window->findChild<QDockWidget *>(panelDockName(info));
            QVERIFY2(dock, info.id);
            QCOMPARE(dock->windowTitle(), panelTitle(info));
            QWidget *panel = m_window->panels().at(qsizetype(i));
            QVERIFY2(dock->isAncestorOf(panel), info.id);
            QCOMPARE(m_window->dockWidgetArea(dock), info.area);
            QCOMPARE(info.scrolls, qobject_cast<QScrollArea *>(dock->widget()) != nullptr);
        }
        QVERIFY(m_window->panel<ParametersPanel>() && m_window->panel<SegmentsPanel>()
            && m_window->panel<StatisticsPanel>() && m_window->panel<GlitchesPanel>()
            && m_window->panel<InspectorPanel>());
        // Tabbed rows share their tab bar with the row they name; the raised one is visible.
        auto *statistics = m_window->findChild<QDockWidget *>(QStringLiteral("statisticsDock"));
        auto *strategies = m_window->findChild<QDockWidget *>(QStringLiteral("strategiesDock"));
        QVERIFY(m_window->tabifiedDockWidgets(statistics).contains(strategies));
        // A panel's message reaches the status bar without the window naming the panel.
        QMetaObject::invokeMethod(m_window->panel<ParametersPanel>(), "message",
            Q_ARG(QString, QStringLiteral("hello from a panel")));
        QCOMPARE(m_window->statusBar()->currentMessage(), QStringLiteral("hello from a panel"));
    }

    void demoOpensWithDataInEveryView()
    {
        QCOMPARE(m_window->windowTitle(), QStringLiteral("demo[*] — Skytrace"));
        QVERIFY(!m_window->isWindowModified());
        const auto run = m_document->run();
        QVERIFY(run);
        QVERIFY(run->result.paired > 200);

        QCustomPlot *trajectory = m_window->trajectoryView()->plot();
        for (const char *name : { "truth", "rfClean", "rfGlitch", "ekfClean", "sensors" })
            QVERIFY2(dataCount(plottableNamed(trajectory, QString::fromLatin1(name))) > 0, name);
        QCOMPARE(dataCount(plottableNamed(trajectory, QStringLiteral("sensors"))), 4);
        QVERIFY(saneRange(trajectory->xAxis->range()) && saneRange(trajectory->yAxis->range()));
        // Equal scale: metres per pixel the same on both axes (within 2 %).
        const QRect rect = trajectory->axisRect()->rect();
        const double mx = trajectory->xAxis->range().size() / rect.width();
        const double my = trajectory->yAxis->range().size() / rect.height();
        QVERIFY2(std::abs(mx / my - 1.0) < 0.02, qPrintable(QStringLiteral("%1 vs %2").arg(mx).arg(my)));
        // The whole truth path is in view.
        const auto [xMin, xMax] = std::minmax_element(run->data->truthX.begin(), run->data->truthX.end());
        QVERIFY(trajectory->xAxis->range().contains(*xMin) && trajectory->xAxis->range().contains(*xMax));

        QCustomPlot *timeline = m_window->timelineView()->plot();
        QVERIFY(dataCount(plottableNamed(timeline, QStringLiteral("speed"))) > 1000);
        QVERIFY(saneRange(timeline->xAxis->range()) && saneRange(timeline->yAxis->range()));
        QVERIFY(timeline->xAxis->range().contains(run->data->truthT.back() - 1.0));
        int bands = 0;
        for (int i = 0; i < timeline->itemCount(); ++i)
            bands += timeline->item(i)->objectName().startsWith(QStringLiteral("band:"));
        QCOMPARE(bands, int(m_document->project().segments.size()));

        QCustomPlot *cdf = m_window->cdfView()->plot();
        for (const char *name : { "rfRaw", "rfClean", "ekfRaw", "ekfClean" })
            QVERIFY2(dataCount(plottableNamed(cdf, QString::fromLatin1(name))) > 10, name);
        QVERIFY(saneRange(cdf->xAxis->range()));
        QVERIFY(cdf->yAxis->range().lower <= 0.0 && cdf->yAxis->range().upper >= 1.0);
        QVERIFY(cdf->yAxis->range().upper < 1.2);

        QVERIFY(m_window->panel<SegmentsPanel>()->model()->rowCount()
            == int(m_document->project().segments.size()));
        QVERIFY(m_window->panel<StatisticsPanel>()->model()->rowCount() >= 3);
        QVERIFY(m_window->panel<GlitchesPanel>()->table()->rowCount() > 0);
    }

    void draggingABoundaryMovesTheSegmentStart()
    {
        const int s2 = segmentIndex(*m_document, QStringLiteral("S2"));
        QVERIFY(s2 > 0);
        const double oldStart = m_document->project().segments[std::size_t(s2)].startS;
        StatisticsModel *stats = m_window->panel<StatisticsPanel>()->model();
        const int s1Row = statisticsRow(*stats, QStringLiteral("S1"));
        const int s2Row = statisticsRow(*stats, QStringLiteral("S2"));
        const double s1N = stats->value(s1Row, StatisticsModel::NColumn);
        const double s2N = stats->value(s2Row, StatisticsModel::NColumn);
        const double s2Mean = stats->value(s2Row, StatisticsModel::RfMeanColumn);
        const auto before = statisticsNumbers(*stats);

        QCustomPlot *plot = m_window->timelineView()->plot();
        const int y = plot->axisRect()->center().y();
        const QPoint from(int(std::lround(plot->xAxis->coordToPixel(oldStart))), y);
        const QPoint to(int(std::lround(plot->xAxis->coordToPixel(oldStart + 7.0))), y);
        const QPoint mid((from.x() + to.x()) / 2, y);
        QTest::mousePress(plot, Qt::LeftButton, {}, from);
        QTest::mouseMove(plot, mid);
        QTest::mouseMove(plot, to);
        QTest::mouseRelease(plot, Qt::LeftButton, {}, to);

        const double expected = plot->xAxis->pixelToCoord(to.x());
        const Segment &moved = m_document->project().segments[std::size_t(s2)];
        QVERIFY2(std::abs(moved.startS - expected) < 1e-9, qPrintable(QString::number(moved.startS)));
        QVERIFY(moved.startS > oldStart + 6.0);
        // The previous segment's end followed (adjacent segments keep their 1 ms gap).
        QVERIFY(std::abs(m_document->project().segments[std::size_t(s2 - 1)].endS - (moved.startS - 0.001))
            < 1e-6);
        // One drag = one undo step.
        QCOMPARE(m_document->undoStack()->count(), 1);
        QVERIFY(m_window->isWindowModified());

        // The statistics table follows: S1 gained the points S2 lost, counted independently.
        const auto run = m_document->run();
        const Segment &s1 = m_document->project().segments[std::size_t(s2 - 1)];
        QVERIFY(stats->value(s1Row, StatisticsModel::NColumn) > s1N);
        QVERIFY(stats->value(s2Row, StatisticsModel::NColumn) < s2N);
        QCOMPARE(int(stats->value(s2Row, StatisticsModel::NColumn)),
            pointsInside(*run, moved.startS, moved.endS)
                - int(std::count_if(
                    run->result.points.begin(), run->result.points.end(), [&](const PointResult &p) {
                        return p.tS >= moved.startS && p.tS <= moved.endS && !p.clean;
                    })));
        QCOMPARE(run->result.segments[std::size_t(s2 - 1)].n, pointsInside(*run, s1.startS, s1.endS));
        QVERIFY(stats->value(s2Row, StatisticsModel::RfMeanColumn) != s2Mean);

        m_document->undoStack()->undo();
        QCOMPARE(m_document->project().segments[std::size_t(s2)].startS, oldStart);
        QVERIFY(sameNumbers(statisticsNumbers(*stats), before));
    }

    void clickSelectsDoubleClickSplits()
    {
        // Issue #11 item 1 reversed the earlier click-to-split: a click selects, a double-click splits.
        const int s3 = segmentIndex(*m_document, QStringLiteral("S3"));
        const Segment original = m_document->project().segments[std::size_t(s3)];
        const std::size_t count = m_document->project().segments.size();
        QCustomPlot *plot = m_window->timelineView()->plot();
        const double t = (original.startS + original.endS) / 2;
        const QPoint at(int(std::lround(plot->xAxis->coordToPixel(t))), plot->axisRect()->center().y());
        const double tClick = plot->xAxis->pixelToCoord(at.x());

        // A plain click (and a Ctrl+click) selects S3 and the nearest point and leaves the segments alone.
        for (const Qt::KeyboardModifiers modifiers :
            { Qt::KeyboardModifiers {}, Qt::KeyboardModifiers { Qt::ControlModifier } }) {
            m_document->selection()->clear();
            QTest::mouseClick(plot, Qt::LeftButton, modifiers, at);
            QCOMPARE(m_document->project().segments.size(), count);
            QCOMPARE(m_document->undoStack()->count(), 0);
        }
        QTest::mouseClick(plot, Qt::LeftButton, {}, at);
        QCOMPARE(m_document->selection()->segment(), s3);
        const int selected = m_document->selection()->point();
        QVERIFY(selected >= 0);
        const auto &points = m_document->run()->result.points;
        for (const PointResult &p : points)
            QVERIFY(std::abs(p.tS - tClick) >= std::abs(points[std::size_t(selected)].tS - tClick) - 1e-9);

        // A double-click is one split at the clicked time. A real one arrives as press, release,
        // double-click, release; QTest::mouseDClick sends only the double-click event.
        QTest::mouseClick(plot, Qt::LeftButton, {}, at);
        QTest::mouseDClick(plot, Qt::LeftButton, {}, at);
        QTest::mouseRelease(plot, Qt::LeftButton, {}, at);
        QCOMPARE(m_document->project().segments.size(), count + 1);
        QCOMPARE(m_document->undoStack()->count(), 1);
        const Segment &first = m_document->project().segments[std::size_t(s3)];
        const Segment &second = m_document->project().segments[std::size_t(s3 + 1)];
        QCOMPARE(first.name, original.name);
        QCOMPARE(second.name, original.name + QStringLiteral(".1"));
        QVERIFY(std::abs(first.endS - tClick) < 0.01 || std::abs(second.startS - tClick) < 0.01);
        QCOMPARE(first.startS, original.startS);
        QCOMPARE(second.endS, original.endS);
        QCOMPARE(m_window->panel<SegmentsPanel>()->model()->rowCount(), int(count + 1));
        QCOMPARE(m_document->run()->result.segments.size(), count + 1);
        m_document->undoStack()->undo();
        QCOMPARE(m_document->project().segments.size(), count);
        QVERIFY(m_document->project().segments[std::size_t(s3)] == original);
    }

    void changingTheModelInTheTableRerunsTheFilter()
    {
        const int s3 = segmentIndex(*m_document, QStringLiteral("S3"));
        const ErrorStatistics before
            = m_document->run()->result.segments[std::size_t(s3)].statistics(Estimator::EkfClean);
        QTableView *view = m_window->panel<SegmentsPanel>()->view();
        const QModelIndex index = view->model()->index(s3, SegmentsModel::ModelColumn);
        view->setCurrentIndex(index);
        view->edit(index);
        auto *combo = view->findChild<QComboBox *>();
        QVERIFY(combo);
        const int ca = combo->findText(QStringLiteral("CA"));
        combo->setCurrentIndex(ca);
        emit combo->activated(ca);
        QCoreApplication::processEvents();
        const SegmentResult &after = m_document->run()->result.segments[std::size_t(s3)];
        QCOMPARE(m_document->project().segments[std::size_t(s3)].model, MotionModel::CA);
        QCOMPARE(after.model, MotionModel::CA);
        QVERIFY(after.filtered());
        QVERIFY(after.statistics(Estimator::EkfClean).mean != before.mean);
        QCOMPARE(view->model()->data(index).toString(), QStringLiteral("CA"));
        m_document->undoStack()->undo();
        QCOMPARE(m_document->run()->result.segments[std::size_t(s3)].statistics(Estimator::EkfClean).mean,
            before.mean);
    }

    void qSpinBoxEditsChangeTheEkfAndUndoExactly()
    {
        const int s3 = segmentIndex(*m_document, QStringLiteral("S3"));
        m_document->selection()->setSegment(s3);
        StatisticsModel *stats = m_window->panel<StatisticsPanel>()->model();
        const auto before = statisticsNumbers(*stats);
        const int row = statisticsRow(*stats, QStringLiteral("S3"));
        const double ekfMean = stats->value(row, StatisticsModel::EkfMeanColumn);
        const double rfMean = stats->value(row, StatisticsModel::RfMeanColumn);

        QDoubleSpinBox *qx = m_window->panel<ParametersPanel>()->spinBox(ParametersPanel::Qx);
        QVERIFY(qx->isEnabled());
        const double q0 = qx->value();
        for (int i = 0; i < 5; ++i)
            qx->stepBy(4); // ×10^0.4 each: 100× in total
        QVERIFY(std::abs(qx->value() / q0 - 100.0) < 1e-6 * 100.0 || qx->value() == qx->maximum());
        QCOMPARE(m_document->undoStack()->count(), 1); // consecutive spins merged
        QVERIFY(m_document->project().segments[std::size_t(s3)].q.has_value());
        QCOMPARE(m_document->project().segments[std::size_t(s3)].q->qx, qx->value());
        const auto after = statisticsNumbers(*stats);
        QVERIFY(stats->value(row, StatisticsModel::EkfMeanColumn) != ekfMean);
        QCOMPARE(stats->value(row, StatisticsModel::RfMeanColumn), rfMean); // RF does not depend on q

        m_document->undoStack()->undo();
        QVERIFY(sameNumbers(statisticsNumbers(*stats), before));
        QVERIFY(!m_document->project().segments[std::size_t(s3)].q.has_value());
        QCOMPARE(qx->value(), q0);
        m_document->undoStack()->redo();
        QVERIFY(sameNumbers(statisticsNumbers(*stats), after));
    }

    void estimateFromTruthSetsExplicitDefaults()
    {
        const int s4 = segmentIndex(*m_document, QStringLiteral("S4"));
        m_document->selection()->setSegment(s4);
        const auto before = statisticsNumbers(*m_window->panel<StatisticsPanel>()->model());
        const SegmentResult used = m_document->run()->result.segments[std::size_t(s4)];
        m_window->panel<ParametersPanel>()->estimateButton()->click();
        const Segment &seg = m_document->project().segments[std::size_t(s4)];
        QVERIFY(seg.q && seg.r);
        // Explicit values equal to the data defaults: same numbers as before.
        QCOMPARE(seg.q->qx, used.q.qx);
        QCOMPARE(seg.r->ry, used.r.ry);
        QVERIFY(sameNumbers(statisticsNumbers(*m_window->panel<StatisticsPanel>()->model()), before));
    }

    // Tune this segment / Tune all (issue #15): real clicks; one undo step each; the fitted values
    // are explicit, lower the EKF clean mean against the truth, and undo restores the defaults. A
    // segment with fewer clean points than the fit needs (2 + 5 per value, issue #28 item 3) is left
    // alone and the message says why; against the truth only q is fitted.
    // Tuning runs in the background with progress and Cancel (issue #30): a cancelled tuning changes
    // nothing; one overtaken by an edit applies nothing and says so.
    void tuningCanBeCancelledAndIsNotAppliedToAnEditedProject()
    {
        ParametersPanel *panel = m_window->panel<ParametersPanel>();
        QSignalSpy messages(panel, &ParametersPanel::message);
        m_document->selection()->setSegment(segmentIndex(*m_document, QStringLiteral("S1")));
        QTest::mouseClick(panel->tuneAllButton(), Qt::LeftButton);
        QVERIFY(panel->isTuning());
        QVERIFY(panel->cancelTuneButton()->isVisible());
        QVERIFY(panel->tuneProgressBar()->isVisible());
        QTest::mouseClick(panel->cancelTuneButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!panel->isTuning(), 30000);
        QCOMPARE(messages.last().first().toString(), QStringLiteral("Tuning cancelled: nothing changed"));
        QCOMPARE(m_document->undoStack()->count(), 0);
        QVERIFY(!panel->cancelTuneButton()->isVisible());

        // An edit while it runs: the fits are of the project before it.
        QTest::mouseClick(panel->tuneAllButton(), Qt::LeftButton);
        QVERIFY(panel->isTuning());
        panel->maxErrorSpinBox()->setValue(55.0);
        QTRY_VERIFY_WITH_TIMEOUT(!panel->isTuning(), 30000);
        QCOMPARE(messages.last().first().toString(),
            QStringLiteral("The project changed while tuning: nothing applied (tune again)"));
        QCOMPARE(m_document->undoStack()->count(), 1); // the max error alone
        for (const Segment &seg : m_document->project().segments)
            QVERIFY(!seg.q && !seg.r);
    }

    void tuningFromTheParametersPanel()
    {
        ParametersPanel *panel = m_window->panel<ParametersPanel>();
        QComboBox *objective = panel->tuneObjectiveBox();
        QCOMPARE(objective->currentData().toInt(), int(TuningObjective::Oracle));
        const double meanBefore = m_document->run()->result.run(Estimator::EkfClean).stats.mean;
        QSignalSpy messages(panel, &ParametersPanel::message);

        // S4 (CA) has 10 clean points, its q 12: not tuned, and no undo step.
        const int s4 = segmentIndex(*m_document, QStringLiteral("S4"));
        m_document->selection()->setSegment(s4);
        QTest::mouseClick(panel->tuneSegmentButton(), Qt::LeftButton);
        // In the background (document/tunejob.h): the buttons are off until it ends.
        QVERIFY(panel->isTuning());
        QVERIFY(!panel->tuneAllButton()->isEnabled());
        QTRY_COMPARE_WITH_TIMEOUT(messages.count(), 1, 30000);
        QVERIFY(!panel->isTuning());
        QVERIFY(panel->tuneAllButton()->isEnabled());
        QCOMPARE(m_document->undoStack()->count(), 0);
        QCOMPARE(messages.last().first().toString(),
            QStringLiteral("S4 was not tuned: 10 clean points, 12 needed to fit 2 values"));

        // S1 (CT, 21 clean points, 17 needed for q.x, q.y, q ω).
        const int s1 = segmentIndex(*m_document, QStringLiteral("S1"));
        m_document->selection()->setSegment(s1);
        const double s1Before
            = m_document->run()->result.segments[std::size_t(s1)].statistics(Estimator::EkfClean).mean;
        QTest::mouseClick(panel->tuneSegmentButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(messages.count(), 2, 30000);
        QVERIFY(m_document->waitForRerun());
        QCOMPARE(m_document->undoStack()->count(), 1);
        QVERIFY(m_document->project().segments[std::size_t(s1)].q);
        QVERIFY(!m_document->project().segments[std::size_t(s1)].r); // the truth does not fit r
        QVERIFY(m_document->run()->result.segments[std::size_t(s1)].statistics(Estimator::EkfClean).mean
            < s1Before);
        QVERIFY2(messages.last().first().toString().startsWith(QStringLiteral("Tuned S1: mean error")),
            qPrintable(messages.last().first().toString()));

        QTest::mouseClick(panel->tuneAllButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(messages.count(), 3, 30000);
        QVERIFY(m_document->waitForRerun());
        QCOMPARE(m_document->undoStack()->count(), 2);
        const auto &fits = m_document->run()->result.segments;
        QStringList tooFew;
        for (std::size_t i = 0; i < m_document->project().segments.size(); ++i) {
            const Segment &seg = m_document->project().segments[i];
            const auto model = toMotionModel(seg.model);
            const int needed = model ? minimumTuningPoints(tunedParameters(*model, false)) : 0;
            const bool enough = model && fits[i].statistics(Estimator::EkfClean).n >= needed;
            QVERIFY2(seg.q.has_value() == enough, qPrintable(seg.name));
            if (model && !enough)
                tooFew << seg.name;
        }
        QCOMPARE(tooFew,
            QStringList(
                { QStringLiteral("S3"), QStringLiteral("S4"), QStringLiteral("S6"), QStringLiteral("S10") }));
        const QString all = messages.last().first().toString();
        QVERIFY2(all.startsWith(QStringLiteral("Tuned 7 segment(s): mean error")), qPrintable(all));
        QVERIFY2(all.contains(QStringLiteral(" · Not tuned: S3: 10 clean points, 12 needed to fit 2 values; "
                                             "S4: 10 clean points, 12 needed to fit 2 values; S6: 4 clean "
                                             "points, 12 needed to fit 2 values; S10: 11 clean points, 12 "
                                             "needed to fit 2 values")),
            qPrintable(all));
        const double meanAfter = m_document->run()->result.run(Estimator::EkfClean).stats.mean;
        QVERIFY2(
            meanAfter < meanBefore, qPrintable(QStringLiteral("%1 vs %2").arg(meanAfter).arg(meanBefore)));
        QCOMPARE(m_document->selection()->segment(), s1); // the selection stays on S1

        // Without the truth: q and r by the innovations, 22 (27 for CT) clean points each, more than
        // any demo segment has: nothing tuned, no step, and the message says why.
        objective->setCurrentIndex(objective->findData(int(TuningObjective::InnovationLikelihood)));
        QTest::mouseClick(panel->tuneAllButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(messages.count(), 4, 30000);
        QCOMPARE(m_document->undoStack()->count(), 2);
        QVERIFY2(messages.last().first().toString().startsWith(
                     QStringLiteral("No segment could be tuned: S1: 21 clean points, 27 needed to fit 5 "
                                    "values; S2: 17 clean points, 27 needed to fit 5 values;")),
            qPrintable(messages.last().first().toString()));
        QVERIFY(messages.last().first().toString().endsWith(QStringLiteral("; 7 more")));

        for (int i = 0; i < 2; ++i)
            m_document->undoStack()->undo();
        for (const Segment &seg : m_document->project().segments)
            QVERIFY(!seg.q && !seg.r);
        QCOMPARE(m_document->run()->result.run(Estimator::EkfClean).stats.mean, meanBefore);
    }

    // Segments ▸ Split Segment / Merge with Next / Set Model act on the selected segment from the
    // keyboard, through the commands the timeline's menu pushes; each is one undo step, and the
    // shortcuts are in Help ▸ Keyboard Shortcuts (issue #28 item 7).
    void segmentsMenuEditsTheSelectedSegment()
    {
        QMenu *menu = m_window->findChild<QMenu *>(QStringLiteral("segmentsMenu"));
        QVERIFY(menu);
        SegmentActions *actions = m_window->segmentActions();
        QVERIFY(menu->actions().contains(actions->split()));
        QVERIFY(menu->actions().contains(actions->merge()));
        QVERIFY(menu->findChild<QMenu *>(QStringLiteral("setModelMenu")));
        QCOMPARE(actions->models().size(), segmentModelChoices().size());
        m_document->selection()->setSegment(-1);
        QVERIFY(!actions->split()->isEnabled() && !actions->merge()->isEnabled());
        QTest::keyClick(m_window.get(), Qt::Key_I, Qt::ControlModifier); // nothing selected: nothing
        QCOMPARE(m_document->undoStack()->count(), 0);

        // Split S2 at the selected point inside it.
        const int s2 = segmentIndex(*m_document, QStringLiteral("S2"));
        const Segment before = m_document->project().segments[std::size_t(s2)];
        const auto &points = m_document->run()->result.points;
        int point = -1;
        for (std::size_t i = 0; i < points.size() && point < 0; ++i)
            if (points[i].tS > before.startS + 5.0 && points[i].tS < before.endS - 5.0)
                point = int(i);
        QVERIFY(point >= 0);
        const double at = points[std::size_t(point)].tS;
        m_document->selection()->setSegment(s2);
        m_document->selection()->setPoint(point);
        QVERIFY(actions->split()->isEnabled());
        const std::size_t count = m_document->project().segments.size();
        QTest::keyClick(m_window.get(), Qt::Key_I, Qt::ControlModifier);
        QCOMPARE(m_document->undoStack()->count(), 1);
        QCOMPARE(m_document->project().segments.size(), count + 1);
        QCOMPARE(m_document->project().segments[std::size_t(s2) + 1].startS, at);
        QVERIFY2(m_window->statusBar()->currentMessage().startsWith(QStringLiteral("Split S2 at")),
            qPrintable(m_window->statusBar()->currentMessage()));
        m_document->undoStack()->undo();
        QCOMPARE(m_document->project().segments[std::size_t(s2)], before);

        // Without a point inside it: in its middle.
        m_document->selection()->setPoint(-1);
        m_document->selection()->setSegment(s2);
        actions->split()->trigger();
        QCOMPARE(
            m_document->project().segments[std::size_t(s2) + 1].startS, 0.5 * (before.startS + before.endS));
        m_document->undoStack()->undo();

        // Merge S2 with S3.
        const Segment next = m_document->project().segments[std::size_t(s2) + 1];
        m_document->selection()->setSegment(s2);
        QVERIFY(actions->merge()->isEnabled());
        QTest::keyClick(m_window.get(), Qt::Key_J, Qt::ControlModifier);
        QCOMPARE(m_document->project().segments.size(), count - 1);
        QCOMPARE(m_document->project().segments[std::size_t(s2)].startS, before.startS);
        QCOMPARE(m_document->project().segments[std::size_t(s2)].endS, next.endS);
        QVERIFY2(m_window->statusBar()->currentMessage().startsWith(QStringLiteral("Merged S2 with S3")),
            qPrintable(m_window->statusBar()->currentMessage()));
        m_document->undoStack()->undo();
        QCOMPARE(m_document->project().segments.size(), count);

        // Set model: Ctrl+1 … for the registry's models in order, Ctrl+0 excludes; the menu shows the
        // model the segment has.
        m_document->selection()->setSegment(s2);
        const std::vector<SegmentModel> choices = segmentModelChoices();
        QCOMPARE(choices.front(), SegmentModel(MotionModel::CV));
        QVERIFY(before.model != choices.front());
        const int steps = m_document->undoStack()->index();
        QTest::keyClick(m_window.get(), Qt::Key_1, Qt::ControlModifier);
        QCOMPARE(m_document->project().segments[std::size_t(s2)].model, choices.front());
        QVERIFY(actions->models().front()->isChecked());
        QTest::keyClick(m_window.get(), Qt::Key_0, Qt::ControlModifier);
        QCOMPARE(m_document->project().segments[std::size_t(s2)].model, SegmentModel(SegmentModel::Excluded));
        QVERIFY(actions->models().back()->isChecked());
        QCOMPARE(m_document->undoStack()->index(), steps + 2);
        m_document->undoStack()->undo();
        m_document->undoStack()->undo();
        QCOMPARE(m_document->project().segments[std::size_t(s2)], before);

        const QString help = keyboardShortcutsText(m_window.get());
        for (const QString &expected : { QStringLiteral("Split Segment"), QStringLiteral("Merge with Next") })
            QVERIFY2(help.contains(expected), qPrintable(help));
        QVERIFY(help.contains(QKeySequence(Qt::CTRL | Qt::Key_I).toString(QKeySequence::NativeText)));
    }

    void thresholdEditsMergeAndUndo()
    {
        const int cleanedBefore = m_document->run()->result.cleanedAway;
        QDoubleSpinBox *threshold = m_window->panel<ParametersPanel>()->maxErrorSpinBox();
        threshold->setValue(100.0);
        threshold->setValue(150.0);
        QCOMPARE(m_document->undoStack()->count(), 1);
        QCOMPARE(m_document->project().maxErrorM, 150.0);
        QVERIFY(m_document->run()->result.cleanedAway < cleanedBefore);
        m_document->undoStack()->undo();
        QCOMPARE(m_document->run()->result.cleanedAway, cleanedBefore);
        QCOMPARE(threshold->value(), 60.0);
    }

    void savingAndReopeningGivesTheSameStatistics()
    {
        const int s3 = segmentIndex(*m_document, QStringLiteral("S3"));
        m_document->selection()->setSegment(s3);
        m_window->panel<ParametersPanel>()->spinBox(ParametersPanel::Rx)->setValue(123.0);
        QVERIFY(m_window->isWindowModified());
        const auto numbers = statisticsNumbers(*m_window->panel<StatisticsPanel>()->model());

        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("edited.skytrace.json"));
        QVERIFY(m_document->saveAs(path));
        QVERIFY(!m_window->isWindowModified());
        QCOMPARE(m_window->windowTitle(), QStringLiteral("edited[*] — Skytrace"));

        Document reopened;
        const Status status = reopened.open(path);
        QVERIFY2(status, status ? "" : qPrintable(status.error().toString()));
        StatisticsModel model;
        model.setResult(std::shared_ptr<const AnalysisResult>(reopened.run(), &reopened.run()->result));
        QVERIFY(sameNumbers(statisticsNumbers(model), numbers));
        QCOMPARE(reopened.project().segments[std::size_t(s3)].r->rx, 123.0);
    }

    void invalidProjectKeepsTheOpenWork()
    {
        const auto numbers = statisticsNumbers(*m_window->panel<StatisticsPanel>()->model());
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("broken.skytrace.json"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("{\n  \"skytrace\": 1,\n  \"segments\": [ oops ]\n}\n");
        file.close();
        QVERIFY(!m_window->openProject(path));
        QVERIFY2(m_window->lastError().contains(QStringLiteral("broken.skytrace.json")),
            qPrintable(m_window->lastError()));
        QVERIFY2(m_window->lastError().contains(QStringLiteral(":3")), qPrintable(m_window->lastError()));
        QCOMPARE(m_window->windowTitle(), QStringLiteral("demo[*] — Skytrace"));
        QVERIFY(sameNumbers(statisticsNumbers(*m_window->panel<StatisticsPanel>()->model()), numbers));
        QCOMPARE(m_document->project().segments.size(), std::size_t(18));
    }

    void importDialogShowsProblemsInline()
    {
        QTemporaryDir dir;
        const QString broken = dir.filePath(QStringLiteral("truth.csv"));
        QFile file(broken);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("foo,bar\n1,2\n");
        file.close();
        ImportDialog dialog;
        dialog.setFile(InputRole::Truth, broken);
        QVERIFY2(dialog.problem(InputRole::Truth).contains(QStringLiteral("truth.csv")),
            qPrintable(dialog.problem(InputRole::Truth)));
        QVERIFY(!dialog.isAcceptable());
        const QString demoDir = QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/");
        dialog.setFiles({ demoDir + QStringLiteral("truth.csv"), demoDir + QStringLiteral("estimates.csv"),
            demoDir + QStringLiteral("sensors.csv") });
        QVERIFY2(dialog.isAcceptable(),
            qPrintable(dialog.problem(InputRole::Truth) + dialog.problem(InputRole::Estimates)
                + dialog.problem(InputRole::Sensors)));
        const Project project = dialog.project();
        QVERIFY(project.truth.path.endsWith(QStringLiteral("resources/demo/truth.csv")));
        Document document;
        QVERIFY(document.load(project, true));
        QCOMPARE(document.run()->result.paired, m_document->run()->result.paired);
    }

    void glitchSelectionIsLinkedEverywhere()
    {
        QTableWidget *glitches = m_window->panel<GlitchesPanel>()->table();
        QVERIFY(glitches->rowCount() > 0);
        glitches->selectRow(0);
        const int point = glitches->item(0, 0)->data(Qt::UserRole).toInt();
        QCOMPARE(m_document->selection()->point(), point);
        const PointResult &p = m_document->run()->result.points[std::size_t(point)];
        QVERIFY(!p.clean);
        QVERIFY(m_window->panel<InspectorPanel>()->text().contains(QString::number(p.k)));
        // The trajectory is centred on it.
        QCustomPlot *trajectory = m_window->trajectoryView()->plot();
        QVERIFY(std::abs(trajectory->xAxis->range().center() - p.rf.x()) < 1e-6);
        QVERIFY(std::abs(m_window->timelineView()->plot()->xAxis->range().center() - p.tS) < 1e-6);
    }

    void backgroundRerunKeepsOnlyTheNewestEdit()
    {
        m_document->setSyncBudgetMs(-1.0); // force the worker
        const int s3 = segmentIndex(*m_document, QStringLiteral("S3"));
        Segment seg = m_document->project().segments[std::size_t(s3)];
        QSignalSpy updates(m_document, &Document::analysisUpdated);
        for (int i = 1; i <= 20; ++i) {
            seg.q = ProcessNoise { double(i), double(i), 0.01 };
            m_document->setSegment(s3, seg);
        }
        QVERIFY(m_document->isRerunPending());
        QVERIFY(m_document->waitForRerun());
        QVERIFY(updates.size() < 20); // stale runs were dropped or never started
        QCOMPARE(m_document->run()->project.segments[std::size_t(s3)].q->qx, 20.0);
        QVERIFY(m_document->run()->result.segments[std::size_t(s3)].segment == seg);
    }

    void basemapIsOneUndoStepAndSaved()
    {
        const auto basemapItem = [this]() -> QCPItemPixmap * {
            QCustomPlot *plot = m_window->trajectoryView()->plot();
            for (int i = 0; i < plot->itemCount(); ++i)
                if (plot->item(i)->objectName() == QLatin1String("basemap"))
                    return qobject_cast<QCPItemPixmap *>(plot->item(i));
            return nullptr;
        };
        QTemporaryDir dir;
        const GeoPoint origin = m_document->run()->data->frame->origin();
        skytrace::test::TestRaster raster;
        raster.crs = QStringLiteral("EPSG:4326");
        raster.geoTransform = { origin.lon - 0.004, 4e-5, 0.0, origin.lat + 0.003, 0.0, -4e-5 };
        const QString tif = dir.filePath(QStringLiteral("ortho.tif"));
        QVERIFY(skytrace::test::writeGeoTiff(tif, raster));
        const auto before = statisticsNumbers(*m_window->panel<StatisticsPanel>()->model());

        QVERIFY(!basemapItem());
        m_window->trajectoryView()->setBasemapFile(tif);
        QVERIFY(m_document->waitForRerun()); // the basemap is read in the background
        QVERIFY(m_document->project().basemap);
        QCOMPARE(m_document->project().basemap->path, tif);
        QVERIFY(basemapItem());
        QCOMPARE(m_document->undoStack()->count(), 1);
        QVERIFY(m_window->isWindowModified());
        // The numbers do not depend on the picture.
        QVERIFY(sameNumbers(statisticsNumbers(*m_window->panel<StatisticsPanel>()->model()), before));

        // Saved with the project (relative path) and back on reopening.
        const QString saved = dir.filePath(QStringLiteral("with-basemap.skytrace.json"));
        QVERIFY(m_document->saveAs(saved));
        Expected<Project> reread = loadProject(saved);
        QVERIFY(reread && reread->basemap && reread->basemap->path == tif);

        m_document->undoStack()->undo();
        QVERIFY(m_document->waitForRerun()); // the basemap is read in the background
        QVERIFY(!m_document->project().basemap);
        QVERIFY(!basemapItem());
        m_document->undoStack()->redo();
        QVERIFY(m_document->waitForRerun()); // the basemap is read in the background
        QVERIFY(basemapItem());
        m_window->trajectoryView()->setBasemapFile(QString()); // "Remove Basemap"
        QVERIFY(m_document->waitForRerun()); // the basemap is read in the background
        QVERIFY(!basemapItem());
        QCOMPARE(m_document->undoStack()->count(), 2);
    }

    void autosaveWritesARecoverableCopy()
    {
        const int s3 = segmentIndex(*m_document, QStringLiteral("S3"));
        m_document->selection()->setSegment(s3);
        m_window->panel<ParametersPanel>()->spinBox(ParametersPanel::Ry)->setValue(77.0);
        Autosaver *autosaver = m_window->autosaver();
        autosaver->saveNow();
        auto recovered = Autosaver::readCopy(autosaver->copyPath()); // what a crash now would leave
        QVERIFY(recovered);
        QCOMPARE(recovered->segments[std::size_t(s3)].r->ry, 77.0);
        QCOMPARE(recovered->filePath, m_document->filePath());
        QVERIFY(!Autosaver::pendingRecovery()); // this instance runs: its copy is not an orphan
        Document document;
        QVERIFY(document.load(std::move(recovered).value(), true));
        QVERIFY(document.isModified());
        m_document->undoStack()->setClean(); // as if saved: the copy goes away
        QVERIFY(!QFile::exists(autosaver->copyPath()));
    }

    // A full disk (a real 64 KiB tmpfs; root only) during Save and autosave: the previous project
    // file and the previous autosave copy are intact, the user is told, and the document stays
    // unsaved (issue #14 item 1).
    void fullDiskKeepsThePreviousFiles()
    {
        const SmallTmpfs disk("size=64k");
        if (!disk.mounted())
            QSKIP("cannot mount a tmpfs here (needs root)");
        const QString path = disk.path() + QStringLiteral("/experiment.skytrace.json");
        QVERIFY(m_document->saveAs(path)); // the demo's inputs, now referred to by absolute paths
        QFile saved(path);
        QVERIFY(saved.open(QIODevice::ReadOnly));
        const QByteArray previous = saved.readAll();
        saved.close();
        disk.fill();

        const int s3 = segmentIndex(*m_document, QStringLiteral("S3"));
        m_document->selection()->setSegment(s3);
        m_window->panel<ParametersPanel>()->spinBox(ParametersPanel::Ry)->setValue(77.0);
        QVERIFY(m_document->isModified());
        m_window->actions()->save->trigger(); // File ▸ Save
        QVERIFY2(m_window->lastError().contains(QString::fromLocal8Bit(strerror(ENOSPC))),
            qPrintable(m_window->lastError()));
        QVERIFY2(m_window->lastError().contains(path), qPrintable(m_window->lastError()));
        QVERIFY(m_document->isModified());
        QVERIFY(m_window->windowTitle().contains(QLatin1Char('*')));
        QVERIFY(saved.open(QIODevice::ReadOnly));
        QCOMPARE(saved.readAll(), previous);
        saved.close();

        // Autosave into a full folder: the earlier copy stays, failed() is told once.
        const SmallTmpfs autosaveDisk("size=64k", Autosaver::folder());
        QVERIFY(autosaveDisk.mounted());
        Autosaver *autosaver = m_window->autosaver();
        QSignalSpy failed(autosaver, &Autosaver::failed);
        QSignalSpy recovered(autosaver, &Autosaver::recovered);
        autosaver->saveNow(); // the copy with ry = 77
        QCOMPARE(failed.count(), 0);
        const QString copy = autosaver->copyPath();
        QFile copyFile(copy);
        QVERIFY(copyFile.open(QIODevice::ReadOnly));
        const QByteArray copyBefore = copyFile.readAll();
        copyFile.close();
        autosaveDisk.fill();
        m_window->panel<ParametersPanel>()->spinBox(ParametersPanel::Ry)->setValue(66.0);
        autosaver->saveNow();
        autosaver->saveNow();
        QCOMPARE(failed.count(), 1); // told once, not every interval
        QVERIFY2(autosaver->lastError().contains(QString::fromLocal8Bit(strerror(ENOSPC))),
            qPrintable(autosaver->lastError()));
        QVERIFY2(m_window->lastError().contains(QStringLiteral("could not be backed up")),
            qPrintable(m_window->lastError()));
        QVERIFY(copyFile.open(QIODevice::ReadOnly));
        QCOMPARE(copyFile.readAll(), copyBefore);
        copyFile.close();
        auto recoveredProject = Autosaver::readCopy(copy);
        QVERIFY(recoveredProject);
        QCOMPARE(recoveredProject->segments[std::size_t(s3)].r->ry, 77.0);
        // Room again: the next autosave succeeds and says so.
        QVERIFY(QFile::remove(autosaveDisk.path() + QStringLiteral("/filler")));
        autosaver->saveNow();
        QCOMPARE(recovered.count(), 1);
        QVERIFY(autosaver->lastError().isEmpty());
        autosaver->discard();
    }

    // Not a check: writes the README screenshot when SKYTRACE_SCREENSHOT names a PNG file.
    void screenshot()
    {
        const QString out = qEnvironmentVariable("SKYTRACE_SCREENSHOT");
        if (out.isEmpty())
            QSKIP("set SKYTRACE_SCREENSHOT=<file.png> to write a screenshot of the demo");
        m_window->resize(1600, 1000);
        m_document->selection()->setSegment(segmentIndex(*m_document, QStringLiteral("S4")));
        QTableWidget *glitches = m_window->panel<GlitchesPanel>()->table();
        if (glitches->rowCount() > 3)
            m_document->selection()->setPoint(glitches->item(3, 0)->data(Qt::UserRole).toInt());
        QTest::qWait(200);
        QVERIFY(m_window->grab().save(out));
    }

private:
    std::unique_ptr<QAbstractItemModelTester> m_segmentsTester;
    std::unique_ptr<QAbstractItemModelTester> m_statisticsTester;
};

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
