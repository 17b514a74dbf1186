// The GUI of issue #15's automatic tools on the real main window (offscreen): the Parameters panel's
// "Estimate" next to the time offset applies the clock-offset estimate as one undo step with a
// status-bar message when its 95 % interval excludes 0 (else it sets 0 and says so), and Ctrl+Z takes
// it back; Segments ▸ Segment Automatically… proposes segments
// live from its penalty and minimum duration, and accepting installs them as ONE undo step that
// Ctrl+Z undoes; its second source (the RF estimates alone) proposes what autoSegmentFromRf does and
// compares it with the truth-based proposal; the Strategies panel compares the strategies over the
// same points on request and says when an edit has made its table old.

#include "actions.h"
#include "analysis/autosegmenter.h"
#include "analysis/rfsegmenter.h"
#include "analysis/strategies.h"
#include "dialogs/autosegmentdialog.h"
#include "document/commandids.h"
#include "document/document.h"
#include "mainwindow.h"
#include "panels/parameterspanel.h"
#include "panels/strategiespanel.h"

#include "mainwindowtest.h"
#include "workbenchhelpers.h"
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace skytrace;

namespace {

// What the dialog proposes with: the minimum durations raised to hold the clean estimates tuning
// needs (issue #28 item 3), as the project's own automatic segmentation does.
SegmentationSettings raised(const AnalysisRun &run, SegmentationSettings settings = {})
{
    return withMinimumPoints(
        settings, *run.data, run.project.maxErrorM, minimumAutoSegmentPoints(run.project));
}

} // namespace

class TestAutoTools : public skytrace::test::MainWindowTest
{
    Q_OBJECT

public:
    TestAutoTools()
        : MainWindowTest({ .desktopSize = true, .openDemo = true })
    { }

    // The estimate runs in the background (ParametersPanel::estimateClockOffset): until its result is
    // handled and the rerun it starts has published.
    void waitForOffsetEstimate(ParametersPanel *panel)
    {
        QTRY_VERIFY_WITH_TIMEOUT(!panel->isEstimatingOffset(), 30000);
        QVERIFY(m_document->waitForRerun());
    }

private slots:
    // The demo's clocks agree: the estimate's 95 % interval holds 0, so "Estimate" sets no offset of
    // its own but 0 (one undo step from a wrong one, none from 0) and says so (issue #28 item 7).
    void estimateSetsNoInsignificantOffset()
    {
        ParametersPanel *panel = m_window->panel<ParametersPanel>();
        panel->offsetSpinBox()->setValue(0.7); // a wrong offset first
        QCOMPARE(m_document->project().alignment.offsetS, 0.7);
        QCOMPARE(m_document->undoStack()->count(), 1);
        QVERIFY(panel->estimateOffsetButton()->isEnabled());
        QTest::mouseClick(panel->estimateOffsetButton(), Qt::LeftButton);
        waitForOffsetEstimate(panel);
        QCOMPARE(m_document->project().alignment.offsetS, 0.0);
        QCOMPARE(panel->offsetSpinBox()->value(), 0.0);
        QCOMPARE(m_document->undoStack()->count(), 2);
        QString message = m_window->statusBar()->currentMessage();
        qInfo("%s", qPrintable(message));
        QVERIFY2(message.startsWith(QStringLiteral("No significant clock offset: "))
                && message.contains(QStringLiteral("contains 0: offset set to 0 s")),
            qPrintable(message));
        // Again: nothing to change, no step.
        QTest::mouseClick(panel->estimateOffsetButton(), Qt::LeftButton);
        waitForOffsetEstimate(panel);
        QCOMPARE(m_document->undoStack()->count(), 2);
        message = m_window->statusBar()->currentMessage();
        QVERIFY2(message.endsWith(QStringLiteral("contains 0; the offset stays 0 s")), qPrintable(message));
        QTest::keyClick(m_window.get(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(m_document->project().alignment.offsetS, 0.7);
        QCOMPARE(panel->offsetSpinBox()->value(), 0.7);
    }

    // Estimates whose clock runs 1.2 s behind: the interval excludes 0, the estimate is applied as
    // one undo step, and Ctrl+Z takes it back.
    void estimateAppliesASignificantOffsetAsOneUndoStep()
    {
        QTemporaryDir dir;
        QFile in(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/estimates.csv"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QByteArray shifted = in.readLine(); // the header
        while (!in.atEnd()) {
            const QByteArray line = in.readLine();
            const qsizetype comma = line.indexOf(',');
            const QDateTime t
                = QDateTime::fromString(QString::fromLatin1(line.left(comma)), Qt::ISODateWithMs);
            QVERIFY(t.isValid());
            shifted += t.addMSecs(-1200).toString(Qt::ISODateWithMs).toLatin1() + line.mid(comma);
        }
        QFile out(dir.filePath(QStringLiteral("estimates.csv")));
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(shifted);
        out.close();
        auto project = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
        QVERIFY(project);
        project->estimates.path = out.fileName();
        QVERIFY(m_document->load(*project));

        ParametersPanel *panel = m_window->panel<ParametersPanel>();
        QCOMPARE(m_document->undoStack()->count(), 0);
        QTest::mouseClick(panel->estimateOffsetButton(), Qt::LeftButton);
        waitForOffsetEstimate(panel);
        const double estimated = m_document->project().alignment.offsetS;
        QVERIFY2(std::abs(std::abs(estimated) - 1.2) < 0.05, qPrintable(QString::number(estimated)));
        QCOMPARE(panel->offsetSpinBox()->value(), estimated);
        QCOMPARE(m_document->undoStack()->count(), 1);
        const QString message = m_window->statusBar()->currentMessage();
        qInfo("%s", qPrintable(message));
        QVERIFY2(message.startsWith(QStringLiteral("Clock offset "))
                && message.endsWith(QStringLiteral(": applied")),
            qPrintable(message));
        QTest::keyClick(m_window.get(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(m_document->project().alignment.offsetS, 0.0);
    }

    void segmentAutomaticallyIsOneUndoStep()
    {
        QAction *action = m_window->findChild<QAction *>(QStringLiteral("segmentAutomatically"));
        QVERIFY(action);
        const std::vector<Segment> before = m_document->project().segments;
        AutoSegmentDialog dialog(m_document, m_window.get());
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isProposing(), 20000);
        QTableWidget *table = dialog.table();
        const auto run = m_document->run();
        AutoSegmentSettings settings = raised(*run).settings;
        // The demo's ~0.85 clean estimates a second need far more than 3 s for 17 of them.
        QVERIFY2(settings.minDurationS > 15.0, qPrintable(QString::number(settings.minDurationS)));
        QCOMPARE(dialog.proposal().size(),
            autoSegment(run->data->truthT, run->data->truthX, run->data->truthY, settings).size());
        QCOMPARE(table->rowCount(), int(dialog.proposal().size()));
        const QString summary = dialog.findChild<QLabel *>(QStringLiteral("summary"))->text();
        QVERIFY2(summary.contains(QStringLiteral("EKF")), qPrintable(summary));
        QVERIFY2(
            summary.contains(QStringLiteral(" Minimum duration %1 s, not 3.0 s: the time in which the RF "
                                            "estimates give 17, the fewest a segment is tuned on.")
                                 .arg(settings.minDurationS, 0, 'f', 1)),
            qPrintable(summary));
        // Live controls: a far larger penalty proposes fewer segments at once.
        const int rows = table->rowCount();
        dialog.penaltySpinBox()->setValue(50.0);
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isProposing(), 20000);
        QVERIFY2(
            table->rowCount() < rows, qPrintable(QStringLiteral("%1 → %2").arg(rows).arg(table->rowCount())));
        settings.penalty = 50.0;
        QCOMPARE(table->rowCount(),
            int(autoSegment(run->data->truthT, run->data->truthX, run->data->truthY, settings).size()));
        dialog.minDurationSpinBox()->setValue(20.0);
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isProposing(), 20000);
        for (const Segment &s : dialog.proposal())
            QVERIFY(s.endS - s.startS >= 19.0 || s.name.startsWith(QStringLiteral("gap")));
        const std::vector<Segment> proposal = dialog.proposal();
        QVERIFY(m_document->undoStack()->count() == 0);
        QVERIFY(dialog.apply());
        QCOMPARE(m_document->undoStack()->count(), 1);
        QCOMPARE(m_document->undoStack()->command(0)->id(), int(ReplaceSegmentsCommandId));
        QCOMPARE(m_document->project().segments, proposal);
        QCOMPARE(int(m_document->run()->result.segments.size()), int(proposal.size()));
        QTest::keyClick(m_window.get(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(m_document->project().segments, before);
        m_window->actions()->redo->trigger();
        QCOMPARE(m_document->project().segments, proposal);
    }

    // The proposal is computed off the GUI thread: settings changed while one is computed cancel it,
    // and what arrives is the newest settings' proposal; Apply waits for it (issue #29).
    void proposalIsComputedInTheBackground()
    {
        AutoSegmentDialog dialog(m_document, m_window.get());
        QVERIFY(dialog.isProposing()); // the constructor started it and returned
        QVERIFY(!dialog.apply());
        for (const double penalty : { 2.0, 5.0, 20.0, 50.0 })
            dialog.penaltySpinBox()->setValue(penalty);
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isProposing(), 20000);
        const auto run = m_document->run();
        AutoSegmentSettings settings = raised(*run).settings;
        settings.penalty = 50.0;
        QCOMPARE(dialog.proposal(),
            autoSegment(run->data->truthT, run->data->truthX, run->data->truthY, settings));
        QCOMPARE(dialog.table()->rowCount(), int(dialog.proposal().size()));
        // Closed while computing: the destructor cancels and waits.
        {
            AutoSegmentDialog closing(m_document, m_window.get());
            closing.penaltySpinBox()->setValue(3.0);
        }
    }

    void rfSourceProposesFromTheEstimatesAlone()
    {
        AutoSegmentDialog dialog(m_document, m_window.get());
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isProposing(), 20000);
        QVERIFY(!dialog.hysteresisSpinBox()->isVisibleTo(&dialog));
        dialog.sourceComboBox()->setCurrentIndex(1);
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isProposing(), 20000);
        QVERIFY(dialog.hysteresisSpinBox()->isVisibleTo(&dialog));
        QVERIFY(!dialog.penaltySpinBox()->isVisibleTo(&dialog));
        QCOMPARE(dialog.minDurationSpinBox()->value(), RfSegmentSettings {}.minDurationS);
        const auto run = m_document->run();
        const RfSegmentation expected = autoSegmentFromRf(rfMeasurements(*run->data), raised(*run).rf);
        QCOMPARE(dialog.proposal(), expected.segments);
        QVERIFY(!dialog.proposal().empty());
        const QString summary = dialog.findChild<QLabel *>(QStringLiteral("summary"))->text();
        QVERIFY2(summary.contains(QStringLiteral("truth-based proposal")), qPrintable(summary));
        // Live: a larger hysteresis never proposes more segments, and the minimum duration is the
        // RF source's own (the truth's comes back when switching back).
        const int rows = dialog.table()->rowCount();
        dialog.hysteresisSpinBox()->setValue(0.9);
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isProposing(), 20000);
        QVERIFY(dialog.table()->rowCount() <= rows);
        dialog.minDurationSpinBox()->setValue(30.0);
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isProposing(), 20000);
        // Shorter only where the estimates stop (a block between two gaps is what it is).
        const std::vector<Segment> &p = dialog.proposal();
        const auto isGap
            = [&](std::size_t i) { return i < p.size() && p[i].name.startsWith(QStringLiteral("gap")); };
        for (std::size_t i = 0; i < p.size(); ++i)
            QVERIFY2(p[i].endS - p[i].startS >= 29.0 || isGap(i) || isGap(i + 1) || (i > 0 && isGap(i - 1)),
                qPrintable(p[i].name));
        dialog.sourceComboBox()->setCurrentIndex(0);
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isProposing(), 20000);
        QCOMPARE(dialog.minDurationSpinBox()->value(), AutoSegmentSettings {}.minDurationS);
        dialog.sourceComboBox()->setCurrentIndex(1);
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isProposing(), 20000);
        QCOMPARE(dialog.minDurationSpinBox()->value(), 30.0);
        QVERIFY(dialog.apply());
        QCOMPARE(m_document->undoStack()->count(), 1);
        QCOMPARE(m_document->project().segments, dialog.proposal());
    }

    void adaptiveRIsOneUndoStep()
    {
        auto *box = m_window->panel<ParametersPanel>()->findChild<QCheckBox *>(QStringLiteral("adaptiveR"));
        QVERIFY(box && box->isEnabled() && !box->isChecked());
        box->click();
        QVERIFY(m_document->project().filter.adaptiveR.enabled);
        QCOMPARE(m_document->undoStack()->count(), 1);
        int adapted = 0;
        for (const SegmentResult &s : m_document->run()->result.segments)
            adapted += s.rAdapted ? 1 : 0;
        QVERIFY(adapted > 0);
        QTest::keyClick(m_window.get(), Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(!m_document->project().filter.adaptiveR.enabled);
        QVERIFY(!box->isChecked());
    }

    void strategiesPanelComparesOnRequest()
    {
        StrategiesPanel *panel = m_window->panel<StrategiesPanel>();
        QVERIFY(panel);
        QCOMPARE(panel->table()->rowCount(), 0);
        QTest::mouseClick(panel->compareButton(), Qt::LeftButton);
        // On a worker: the button waits, the window does not.
        QVERIFY(panel->isComparing());
        QVERIFY(!panel->compareButton()->isEnabled());
        QVERIFY(!panel->compare()); // one at a time
        QTRY_VERIFY_WITH_TIMEOUT(!panel->isComparing(), 30000);
        QVERIFY(panel->compareButton()->isEnabled());
        QCOMPARE(panel->table()->rowCount(), int(strategies().size()));
        const auto run = m_document->run();
        const StrategyComparison c = compareStrategies(*run->data, run->project);
        for (int r = 0; r < panel->table()->rowCount(); ++r) {
            QCOMPARE(panel->table()->item(r, 0)->text(), strategyLabel(c.rows[std::size_t(r)].strategy));
            QCOMPARE(panel->table()->item(r, 1)->text(),
                QString::number(c.rows[std::size_t(r)].stats.mean, 'f', 2));
        }
        QVERIFY(panel->summary()->text().contains(QString::number(c.common)));
        // An edit: the table stays but says that it is old.
        ParametersPanel *parameters = m_window->panel<ParametersPanel>();
        parameters->offsetSpinBox()->setValue(0.2);
        QVERIFY2(
            panel->summary()->text().startsWith(QStringLiteral("⚠")), qPrintable(panel->summary()->text()));
        QTest::mouseClick(panel->compareButton(), Qt::LeftButton);
        // An edit while it runs: the result arrives marked as old.
        parameters->offsetSpinBox()->setValue(0.3);
        QTRY_VERIFY_WITH_TIMEOUT(!panel->isComparing(), 30000);
        QVERIFY2(
            panel->summary()->text().startsWith(QStringLiteral("⚠")), qPrintable(panel->summary()->text()));
        QTest::mouseClick(panel->compareButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!panel->isComparing(), 30000);
        QVERIFY(!panel->summary()->text().startsWith(QStringLiteral("⚠")));
    }
};

QTEST_MAIN(TestAutoTools)
#include "tst_autotools.moc"
