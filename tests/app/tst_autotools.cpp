// The GUI of issue #15's automatic tools on the real main window (offscreen): the Parameters panel's
// "Estimate" next to the time offset applies the clock-offset estimate as one undo step with a
// status-bar message, and Ctrl+Z takes it back; Segments ▸ Segment Automatically… proposes segments
// live from its penalty and minimum duration, and accepting installs them as ONE undo step that
// Ctrl+Z undoes.

#include "actions.h"
#include "analysis/autosegmenter.h"
#include "dialogs/autosegmentdialog.h"
#include "document/commandids.h"
#include "document/document.h"
#include "mainwindow.h"
#include "panels/parameterspanel.h"

#include "workbenchhelpers.h"
#include <QAction>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTableWidget>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace skytrace;

class TestAutoTools : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY2(skytrace::test::setUpMainWindowTests(), "the demo experiment is missing");
    }

    void init()
    {
        m_window = std::make_unique<MainWindow>();
        m_window->resize(1600, 1000);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        m_window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
        m_document = m_window->document();
        m_document->setSyncBudgetMs(1e9); // every rerun on this thread
        QVERIFY2(
            m_window->openProject(skytrace::test::demoProject(), true), qPrintable(m_window->lastError()));
        QCoreApplication::processEvents();
    }

    void cleanup()
    {
        m_document->undoStack()->setClean();
        m_window.reset();
    }

    void estimateAppliesTheClockOffsetAsOneUndoStep()
    {
        ParametersPanel *panel = m_window->parametersPanel();
        // A wrong offset first (the demo's clocks agree), then the estimate corrects it.
        panel->offsetSpinBox()->setValue(0.7);
        QCOMPARE(m_document->project().alignment.offsetS, 0.7);
        QCOMPARE(m_document->undoStack()->count(), 1);
        QVERIFY(panel->estimateOffsetButton()->isEnabled());
        QTest::mouseClick(panel->estimateOffsetButton(), Qt::LeftButton);
        const double estimated = m_document->project().alignment.offsetS;
        QVERIFY2(std::abs(estimated) < 0.05, qPrintable(QString::number(estimated)));
        QCOMPARE(panel->offsetSpinBox()->value(), estimated);
        QCOMPARE(m_document->undoStack()->count(), 2);
        const QString message = m_window->statusBar()->currentMessage();
        QVERIFY2(message.contains(QStringLiteral("Clock offset")) && message.contains(QStringLiteral("±")),
            qPrintable(message));
        QTest::keyClick(m_window.get(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(m_document->project().alignment.offsetS, 0.7);
        QCOMPARE(panel->offsetSpinBox()->value(), 0.7);
    }

    void segmentAutomaticallyIsOneUndoStep()
    {
        QAction *action = m_window->findChild<QAction *>(QStringLiteral("segmentAutomatically"));
        QVERIFY(action);
        const std::vector<Segment> before = m_document->project().segments;
        AutoSegmentDialog dialog(m_document, m_window.get());
        QTableWidget *table = dialog.table();
        const auto run = m_document->run();
        AutoSegmentSettings settings;
        QCOMPARE(dialog.proposal().size(),
            autoSegment(run->data->truthT, run->data->truthX, run->data->truthY, settings).size());
        QCOMPARE(table->rowCount(), int(dialog.proposal().size()));
        QVERIFY(
            dialog.findChild<QLabel *>(QStringLiteral("summary"))->text().contains(QStringLiteral("EKF")));
        // Live controls: a far larger penalty proposes fewer segments at once.
        const int rows = table->rowCount();
        dialog.penaltySpinBox()->setValue(50.0);
        QVERIFY2(
            table->rowCount() < rows, qPrintable(QStringLiteral("%1 → %2").arg(rows).arg(table->rowCount())));
        settings.penalty = 50.0;
        QCOMPARE(table->rowCount(),
            int(autoSegment(run->data->truthT, run->data->truthX, run->data->truthY, settings).size()));
        dialog.minDurationSpinBox()->setValue(20.0);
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

private:
    std::unique_ptr<MainWindow> m_window;
    Document *m_document = nullptr;
};

QTEST_MAIN(TestAutoTools)
#include "tst_autotools.moc"
