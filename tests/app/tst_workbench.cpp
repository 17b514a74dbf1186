// Widget tests of the workbench gestures of issue #11 on the real main window, under the offscreen
// platform, with synthesised events (QTest mouse and key events, QWheelEvent via sendEvent):
// timeline click selects / double-click and S split (items 1, 14), the demo as an untitled copy and
// where dialogs start (3), selection by segment identity (4), shortcuts and Escape in fields (5), the
// wheel over unfocused fields and nothing editable without an experiment (6), zoom along one axis
// that survives reruns, Home / double-click reset and box zoom (7), no state carried over from the
// previous experiment (9), hover read-outs, legend toggling, the CDF threshold and the band legend
// (10), the empty state, Export disabled, the Help menu and the Segments table's keys (13, 14).

#include "actions.h"
#include "dialogs/exportdialog.h"
#include "document/autosaver.h"
#include "document/document.h"
#include "guiapp.h"
#include "helpdialogs.h"
#include "mainwindow.h"
#include "panels/parameterspanel.h"
#include "panels/segmentspanel.h"
#include "tablemodels/segmentsmodel.h"
#include "tracking/modelregistry.h"
#include "views/cdfview.h"
#include "views/legendtoggle.h"
#include "views/messagebar.h"
#include "views/timelineview.h"
#include "views/trajectoryview.h"
#include "welcomepage.h"
#include "windowlayout.h"

#include "mainwindowtest.h"
#include "workbenchhelpers.h"
#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QScrollArea>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace skytrace;
using skytrace::test::demoProject;
using skytrace::test::pixelAt;
using skytrace::test::segmentIndex;

namespace {

// A wheel notch (120 eighths of a degree) over `widget` at `pos`, delivered like the platform's.
bool sendWheel(QWidget *widget, QPoint pos, int notches = 1)
{
    QWheelEvent wheel(QPointF(pos), QPointF(widget->mapToGlobal(pos)), QPoint(), QPoint(0, 120 * notches),
        Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(widget, &wheel);
    return wheel.isAccepted();
}

QString parametersTitle(MainWindow &window)
{
    return window.panel<ParametersPanel>()->findChild<QGroupBox *>()->title();
}

QAction *panelAction(QWidget *panel, const QString &text)
{
    for (QAction *action : panel->findChildren<QAction *>())
        if (action->text() == text)
            return action;
    return nullptr;
}

} // namespace

class TestWorkbench : public skytrace::test::MainWindowTest
{
    Q_OBJECT

private slots:
    // ---- item 1: the timeline's click selects, double-click / S / menu split ----

    void clickOnS2SelectsItAndSplitsNothing()
    {
        openDemo();
        const int s2 = segmentIndex(*m_document, QStringLiteral("S2"));
        const Segment seg = m_document->project().segments[std::size_t(s2)];
        const std::size_t count = m_document->project().segments.size();
        QCustomPlot *plot = m_window->timelineView()->plot();
        QTest::mouseClick(plot, Qt::LeftButton, {}, pixelAt(plot, (seg.startS + seg.endS) / 2));
        QCOMPARE(m_document->project().segments.size(), count);
        QCOMPARE(m_document->undoStack()->count(), 0);
        QCOMPARE(m_document->selection()->segment(), s2);
        QCOMPARE(m_window->panel<SegmentsPanel>()->view()->currentIndex().row(), s2);
        QVERIFY(parametersTitle(*m_window).contains(QStringLiteral("S2")));
        QVERIFY(m_document->selection()->point() >= 0);
        QVERIFY(!m_window->isWindowModified());

        // A click within grabbing distance of the S3 boundary selects too; the boundary stays.
        const int s3 = s2 + 1;
        const double s3Start = m_document->project().segments[std::size_t(s3)].startS;
        const QPoint nearBoundary = pixelAt(plot, s3Start) + QPoint(2, 0);
        QTest::mouseClick(plot, Qt::LeftButton, {}, nearBoundary);
        QCOMPARE(m_document->project().segments[std::size_t(s3)].startS, s3Start);
        QCOMPARE(m_document->undoStack()->count(), 0);
        QCOMPARE(m_document->selection()->segment(), s3);
    }

    void doubleClickSplitsAndSaysHowToUndo()
    {
        openDemo();
        const int s2 = segmentIndex(*m_document, QStringLiteral("S2"));
        const Segment seg = m_document->project().segments[std::size_t(s2)];
        QCustomPlot *plot = m_window->timelineView()->plot();
        const QPoint at = pixelAt(plot, seg.startS + 11.2);
        const double t = plot->xAxis->pixelToCoord(at.x());
        // A real double-click: press, release, double-click, release (QTest::mouseDClick sends only
        // the double-click event).
        QTest::mouseClick(plot, Qt::LeftButton, {}, at);
        QTest::mouseDClick(plot, Qt::LeftButton, {}, at);
        QTest::mouseRelease(plot, Qt::LeftButton, {}, at);
        QCOMPARE(m_document->undoStack()->count(), 1);
        QCOMPARE(m_document->project().segments[std::size_t(s2)].name, QStringLiteral("S2"));
        QCOMPARE(m_document->project().segments[std::size_t(s2 + 1)].name, QStringLiteral("S2.1"));
        QCOMPARE(m_document->project().segments[std::size_t(s2 + 1)].startS, t);
        // S2 (the first part) stays selected, and the highlighted span shrinks to it.
        QCOMPARE(m_document->selection()->segment(), s2);
        QVERIFY(m_document->selection()->span()
            == std::make_pair(seg.startS, m_document->project().segments[std::size_t(s2)].endS));
        const QString message = m_window->statusBar()->currentMessage();
        QVERIFY2(
            message.startsWith(QStringLiteral("Split S2 at %1 s").arg(t, 0, 'f', 1)), qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("Ctrl+Z to undo")), qPrintable(message));
    }

    void sKeySplitsAtThePointerWithReadableNames()
    {
        openDemo();
        const int s2 = segmentIndex(*m_document, QStringLiteral("S2"));
        const Segment seg = m_document->project().segments[std::size_t(s2)];
        // No click: the pointer alone says where.
        pressSAt(seg.startS + 8.0);
        QVERIFY2(m_document->undoStack()->count() == 1, qPrintable(m_window->statusBar()->currentMessage()));
        QCOMPARE(m_document->project().segments[std::size_t(s2 + 1)].name, QStringLiteral("S2.1"));
        // Splitting the new part again: S2.2, not S2.1.1 or S2bb.
        pressSAt(seg.startS + 16.0);
        QCOMPARE(m_document->undoStack()->count(), 2);
        QCOMPARE(m_document->project().segments[std::size_t(s2 + 2)].name, QStringLiteral("S2.2"));

        // Renumber: S… names in time order, user-named segments untouched, one undo step.
        QAction *renumber = panelAction(m_window->panel<SegmentsPanel>(), QStringLiteral("Renumber"));
        QVERIFY(renumber && renumber->isEnabled());
        renumber->trigger();
        QCOMPARE(m_document->undoStack()->count(), 3);
        const auto &segments = m_document->project().segments;
        QCOMPARE(segments[std::size_t(s2)].name, QStringLiteral("S2"));
        QCOMPARE(segments[std::size_t(s2 + 1)].name, QStringLiteral("S3"));
        QCOMPARE(segments[std::size_t(s2 + 2)].name, QStringLiteral("S4"));
        QCOMPARE(segments.front().name, QStringLiteral("take-off"));
        QCOMPARE(segments.back().name, QStringLiteral("landing"));
        QCOMPARE(segmentIndex(*m_document, QStringLiteral("S13")), int(segments.size()) - 2);
        QVERIFY(!renumber->isEnabled()); // nothing left to renumber
        m_document->undoStack()->undo();
        QCOMPARE(m_document->project().segments[std::size_t(s2 + 2)].name, QStringLiteral("S2.2"));
    }

    // ---- item 4: selection by identity ----

    void undoOfASplitKeepsTheSelectedSegment()
    {
        openDemo();
        const int s4 = segmentIndex(*m_document, QStringLiteral("S4"));
        QTableView *table = m_window->panel<SegmentsPanel>()->view();
        QTest::mouseClick(table->viewport(), Qt::LeftButton, {},
            table->visualRect(table->model()->index(s4, SegmentsModel::NameColumn)).center());
        QCOMPARE(m_document->selection()->segment(), s4);

        // Split S2 (before S4) with the S key: S4 moves down a row and stays selected.
        const int s2 = segmentIndex(*m_document, QStringLiteral("S2"));
        const Segment seg = m_document->project().segments[std::size_t(s2)];
        pressSAt((seg.startS + seg.endS) / 2);
        const auto selectedName = [this] {
            const int index = m_document->selection()->segment();
            return index < 0 ? QString() : m_document->project().segments[std::size_t(index)].name;
        };
        QCOMPARE(selectedName(), QStringLiteral("S4"));
        QCOMPARE(table->currentIndex().row(), s4 + 1);
        m_document->undoStack()->undo();
        QCOMPARE(selectedName(), QStringLiteral("S4"));
        QCOMPARE(table->currentIndex().row(), s4);
        QVERIFY(parametersTitle(*m_window).contains(QStringLiteral("S4")));
        m_document->undoStack()->redo();
        QCOMPARE(selectedName(), QStringLiteral("S4"));

        // A rename keeps it, and so does the rerun of a parameter edit.
        const QModelIndex name
            = table->model()->index(m_document->selection()->segment(), SegmentsModel::NameColumn);
        QVERIFY(table->model()->setData(name, QStringLiteral("cruise")));
        QCOMPARE(selectedName(), QStringLiteral("cruise"));
        m_window->panel<ParametersPanel>()->spinBox(ParametersPanel::Rx)->setValue(55.0);
        QCOMPARE(selectedName(), QStringLiteral("cruise"));
        QCOMPARE(m_document->project().segments[std::size_t(m_document->selection()->segment())].r->rx, 55.0);
        // The edit went to the selected segment, not to the one now at its old row.
        QVERIFY(!m_document->project().segments[std::size_t(s4)].r);
    }

    void undoingTheSplitThatMadeTheSelectionSelectsTheWhole()
    {
        openDemo();
        const int s2 = segmentIndex(*m_document, QStringLiteral("S2"));
        const Segment seg = m_document->project().segments[std::size_t(s2)];
        QCustomPlot *plot = m_window->timelineView()->plot();
        pressSAt(seg.startS + 10.0);
        // Select the new second part, then undo the split that made it: S2 takes over.
        QTest::mouseClick(plot, Qt::LeftButton, {}, pixelAt(plot, seg.startS + 15.0));
        QCOMPARE(m_document->selection()->segment(), s2 + 1);
        m_document->undoStack()->undo();
        QCOMPARE(m_document->selection()->segment(), s2);
        QCOMPARE(m_window->panel<SegmentsPanel>()->view()->currentIndex().row(), s2);
    }

    // ---- item 3: the demo is an untitled copy; dialogs start in a sensible folder ----

    void demoOpensAsAnUntitledCopy()
    {
        QFile demo(demoProject());
        QVERIFY(demo.open(QIODevice::ReadOnly));
        const QByteArray shipped = demo.readAll();
        demo.close();

        QSignalSpy loaded(m_document, &Document::loadSucceeded);
        m_window->actions()->openDemo->trigger();
        QVERIFY(loaded.wait(20000));
        QVERIFY(m_document->hasProject());
        QVERIFY(m_document->filePath().isEmpty());
        QVERIFY2(m_window->windowTitle().startsWith(QStringLiteral("Untitled")),
            qPrintable(m_window->windowTitle()));
        const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
        QCOMPARE(m_window->startFolder(), documents);
        ExportDialog exportDialog(m_document->run(), m_window.get());
        QVERIFY2(exportDialog.outputFolder().startsWith(documents), qPrintable(exportDialog.outputFolder()));

        m_window->panel<ParametersPanel>()->maxErrorSpinBox()->setValue(80.0);
        QVERIFY(m_window->isWindowModified());
        QTemporaryDir dir;
        QString suggested;
        const QString chosen = dir.filePath(QStringLiteral("mine.skytrace.json"));
        m_window->setSavePathProvider([&](const QString &path) {
            suggested = path;
            return chosen;
        });
        m_window->actions()->save->trigger(); // Save asks for a place
        QVERIFY2(QFileInfo(suggested).absolutePath() == documents, qPrintable(suggested));
        // Named after the flight (its truth file, the demo's truth.csv), not "Untitled" (issue #28).
        QCOMPARE(QFileInfo(suggested).fileName(), QStringLiteral("truth.skytrace.json"));
        QVERIFY(QFileInfo::exists(chosen));
        QCOMPARE(m_document->filePath(), chosen);
        QVERIFY(!m_window->isWindowModified());
        QCOMPARE(m_window->startFolder(), dir.path());
        QVERIFY(demo.open(QIODevice::ReadOnly));
        QCOMPARE(demo.readAll(), shipped); // the shipped project is untouched
        Expected<Project> saved = loadProject(chosen);
        QVERIFY(saved && saved->maxErrorM == 80.0);
    }

    // ---- item 5: shortcuts in fields, Escape, commits ----

    void ctrlZInASpinBoxUndoesTheDocument()
    {
        openDemo();
        QDoubleSpinBox *threshold = m_window->panel<ParametersPanel>()->maxErrorSpinBox();
        threshold->setValue(100.0);
        QCOMPARE(m_document->undoStack()->count(), 1);
        threshold->setFocus();
        QVERIFY(threshold->hasFocus());
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(m_document->project().maxErrorM, 60.0);
        QCOMPARE(m_document->undoStack()->index(), 0);
        QCOMPARE(threshold->value(), 60.0);
        QTest::keySequence(QApplication::focusWidget(), m_window->actions()->redo->shortcut());
        QCOMPARE(m_document->project().maxErrorM, 100.0);
    }

    void ctrlEFromASpinBoxCommitsTheTypingAndExports()
    {
        openDemo();
        QAction *exportFiles = m_window->actions()->exportFiles;
        exportFiles->disconnect(m_window.get()); // the dialog itself is not what this checks
        QSignalSpy exported(exportFiles, &QAction::triggered);
        QDoubleSpinBox *threshold = m_window->panel<ParametersPanel>()->maxErrorSpinBox();
        threshold->setFocus();
        threshold->selectAll();
        QTest::keyClicks(QApplication::focusWidget(), QStringLiteral("77"));
        QCOMPARE(m_document->undoStack()->count(), 0); // typing is not an edit yet
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_E, Qt::ControlModifier);
        QCOMPARE(exported.size(), 1);
        QCOMPARE(m_document->project().maxErrorM, 77.0); // committed first, as one step
        QCOMPARE(m_document->undoStack()->count(), 1);
    }

    void ctrlZOverTypingRevertsTheTypingFirst()
    {
        openDemo();
        QDoubleSpinBox *threshold = m_window->panel<ParametersPanel>()->maxErrorSpinBox();
        const QString shown = threshold->text();
        threshold->setFocus();
        threshold->selectAll();
        QTest::keyClicks(QApplication::focusWidget(), QStringLiteral("5"));
        QVERIFY(threshold->text() != shown);
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(threshold->text(), shown);
        QCOMPARE(m_document->undoStack()->count(), 0);
        QCOMPARE(m_document->project().maxErrorM, 60.0);
    }

    void escapeLeavesAFieldWithoutEditing()
    {
        openDemo();
        QDoubleSpinBox *threshold = m_window->panel<ParametersPanel>()->maxErrorSpinBox();
        const QString shown = threshold->text();
        threshold->setFocus();
        threshold->selectAll();
        QTest::keyClicks(QApplication::focusWidget(), QStringLiteral("123"));
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Escape);
        QVERIFY(!threshold->hasFocus());
        QCOMPARE(threshold->text(), shown);
        QCOMPARE(m_document->undoStack()->count(), 0);
        QCOMPARE(m_document->project().maxErrorM, 60.0);
    }

    void enterAndFocusOutCommitOneStepEach()
    {
        openDemo();
        QDoubleSpinBox *offset
            = m_window->panel<ParametersPanel>()->findChild<QDoubleSpinBox *>(QStringLiteral("offset"));
        QVERIFY(offset);
        offset->setFocus();
        offset->selectAll();
        QTest::keyClicks(QApplication::focusWidget(), QStringLiteral("0.5"));
        QCOMPARE(m_document->undoStack()->count(), 0); // not per keystroke
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Return);
        QCOMPARE(m_document->project().alignment.offsetS, 0.5);
        QCOMPARE(m_document->undoStack()->count(), 1);
        QVERIFY(offset->hasFocus());

        QDoubleSpinBox *threshold = m_window->panel<ParametersPanel>()->maxErrorSpinBox();
        threshold->setFocus();
        threshold->selectAll();
        QTest::keyClicks(QApplication::focusWidget(), QStringLiteral("90"));
        m_window->timelineView()->plot()->setFocus(); // focus-out commits
        QCOMPARE(m_document->project().maxErrorM, 90.0);
        QCOMPARE(m_document->undoStack()->count(), 2);
        m_document->undoStack()->undo();
        QCOMPARE(m_document->project().maxErrorM, 60.0);
        QCOMPARE(m_document->project().alignment.offsetS, 0.5);
    }

    // ---- item 6: the wheel over unfocused fields; nothing editable without an experiment ----

    void wheelOverAnUnfocusedSpinBoxChangesNothing()
    {
        openDemo();
        m_document->selection()->setSegment(segmentIndex(*m_document, QStringLiteral("S3")));
        ParametersPanel *panel = m_window->panel<ParametersPanel>();
        QDoubleSpinBox *qx = panel->spinBox(ParametersPanel::Qx);
        QDoubleSpinBox *offset = panel->findChild<QDoubleSpinBox *>(QStringLiteral("offset"));
        auto *pairing = panel->findChild<QComboBox *>(QStringLiteral("pairing"));
        QVERIFY(qx && offset && pairing);
        const double q = qx->value();
        const int mode = pairing->currentIndex();
        m_window->timelineView()->plot()->setFocus();
        for (QWidget *field : std::initializer_list<QWidget *> { qx, offset, pairing }) {
            QCOMPARE(field->focusPolicy(), Qt::StrongFocus);
            sendWheel(field, field->rect().center(), -2);
            QVERIFY(!field->hasFocus());
        }
        QCOMPARE(qx->value(), q);
        QCOMPARE(offset->value(), 0.0);
        QCOMPARE(pairing->currentIndex(), mode);
        QCOMPARE(m_document->undoStack()->count(), 0);
        QVERIFY(!m_window->isWindowModified());

        // A focused field does take the wheel: the events above were real ones.
        offset->setFocus();
        sendWheel(offset, offset->rect().center());
        QVERIFY(offset->value() != 0.0);
        QCOMPARE(m_document->undoStack()->count(), 1);
    }

    void nothingIsEditableWithoutAnExperiment()
    {
        QVERIFY(!m_document->hasProject());
        ParametersPanel *panel = m_window->panel<ParametersPanel>();
        QVERIFY(!panel->isEnabled());
        QVERIFY(!m_window->panel<SegmentsPanel>()->isEnabled());
        QDoubleSpinBox *offset = panel->findChild<QDoubleSpinBox *>(QStringLiteral("offset"));
        QVERIFY(offset->text().isEmpty());
        QVERIFY(panel->maxErrorSpinBox()->text().isEmpty());
        sendWheel(offset, offset->rect().center());
        QTest::keyClick(offset, Qt::Key_Up);
        QCOMPARE(m_document->undoStack()->count(), 0);
        QVERIFY(!m_window->isWindowModified());
        QVERIFY(m_window->windowTitle().startsWith(QStringLiteral("Untitled[*]")));
    }

    // ---- item 7: zoom ----

    void timelineWheelZoomsTimeOnly()
    {
        openDemo();
        QCustomPlot *plot = m_window->timelineView()->plot();
        const QCPRange x = plot->xAxis->range(), y = plot->yAxis->range();
        sendWheel(plot, plot->axisRect()->center(), 2);
        QVERIFY(plot->xAxis->range().size() < x.size() * 0.95);
        QCOMPARE(plot->yAxis->range(), y);
        QCOMPARE(m_document->undoStack()->count(), 0);
    }

    void cdfWheelZoomsErrorOnlyAndSurvivesReruns()
    {
        openDemo();
        QCustomPlot *plot = m_window->cdfView()->plot();
        const QCPRange x = plot->xAxis->range(), y = plot->yAxis->range();
        sendWheel(plot, plot->axisRect()->center(), 2);
        const QCPRange zoomed = plot->xAxis->range();
        QVERIFY(zoomed.size() < x.size() * 0.95);
        QCOMPARE(plot->yAxis->range(), y);
        // An edit reruns the analysis and redraws the curves, inside the same window.
        m_window->panel<ParametersPanel>()->maxErrorSpinBox()->setValue(100.0);
        QCOMPARE(m_document->run()->project.maxErrorM, 100.0);
        QCOMPARE(plot->xAxis->range(), zoomed);
        QCOMPARE(plot->yAxis->range(), y);
        // The same for the timeline.
        QCustomPlot *timeline = m_window->timelineView()->plot();
        sendWheel(timeline, timeline->axisRect()->center(), 2);
        const QCPRange timeZoom = timeline->xAxis->range();
        m_window->panel<ParametersPanel>()->maxErrorSpinBox()->setValue(120.0);
        QCOMPARE(timeline->xAxis->range(), timeZoom);
    }

    void homeAndDoubleClickOnEmptySpaceReset()
    {
        openDemo();
        // CDF: Home, and a double-click anywhere on the plot.
        QCustomPlot *cdf = m_window->cdfView()->plot();
        const QCPRange cdfFull = cdf->xAxis->range();
        sendWheel(cdf, cdf->axisRect()->center(), 3);
        QVERIFY(cdf->xAxis->range() != cdfFull);
        QTest::keyClick(cdf, Qt::Key_Home);
        QCOMPARE(cdf->xAxis->range(), cdfFull);
        sendWheel(cdf, cdf->axisRect()->center(), 3);
        QTest::mouseDClick(cdf, Qt::LeftButton, {}, cdf->axisRect()->center());
        QTest::mouseRelease(cdf, Qt::LeftButton, {}, cdf->axisRect()->center());
        QCOMPARE(cdf->xAxis->range(), cdfFull);

        // Timeline: Home, and a double-click outside the segments (on the axis) — not a split.
        QCustomPlot *timeline = m_window->timelineView()->plot();
        const QCPRange timeFull = timeline->xAxis->range();
        const std::size_t count = m_document->project().segments.size();
        sendWheel(timeline, timeline->axisRect()->center(), 3);
        QVERIFY(timeline->xAxis->range() != timeFull);
        QTest::keyClick(timeline, Qt::Key_Home);
        QCOMPARE(timeline->xAxis->range(), timeFull);
        sendWheel(timeline, timeline->axisRect()->center(), 3);
        const QPoint onAxis(timeline->axisRect()->left() / 2, timeline->height() / 2);
        QTest::mouseDClick(timeline, Qt::LeftButton, {}, onAxis);
        QTest::mouseRelease(timeline, Qt::LeftButton, {}, onAxis);
        QCOMPARE(timeline->xAxis->range(), timeFull);
        QCOMPARE(m_document->project().segments.size(), count);

        // Trajectory: Home fits again.
        QCustomPlot *trajectory = m_window->trajectoryView()->plot();
        const QCPRange trajFull = trajectory->xAxis->range();
        sendWheel(trajectory, trajectory->axisRect()->center(), 3);
        QVERIFY(trajectory->xAxis->range().size() < trajFull.size() * 0.9);
        QTest::keyClick(trajectory, Qt::Key_Home);
        QVERIFY(std::abs(trajectory->xAxis->range().size() / trajFull.size() - 1.0) < 0.02);
    }

    void ctrlDragZoomsToABoxAlongTime()
    {
        openDemo();
        QCustomPlot *plot = m_window->timelineView()->plot();
        const QCPRange y = plot->yAxis->range();
        const std::size_t count = m_document->project().segments.size();
        const QPoint from = pixelAt(plot, 60.0), to = pixelAt(plot, 120.0) + QPoint(0, 30);
        const double t0 = plot->xAxis->pixelToCoord(from.x()), t1 = plot->xAxis->pixelToCoord(to.x());
        QTest::mousePress(plot, Qt::LeftButton, Qt::ControlModifier, from);
        QTest::mouseMove(plot, (from + to) / 2);
        QTest::mouseMove(plot, to);
        QTest::mouseRelease(plot, Qt::LeftButton, Qt::ControlModifier, to);
        QVERIFY2(std::abs(plot->xAxis->range().lower - t0) < 0.5
                && std::abs(plot->xAxis->range().upper - t1) < 0.5,
            qPrintable(
                QStringLiteral("%1..%2").arg(plot->xAxis->range().lower).arg(plot->xAxis->range().upper)));
        QCOMPARE(plot->yAxis->range(), y);
        QCOMPARE(m_document->project().segments.size(), count);
        QCOMPARE(m_document->undoStack()->count(), 0);
        QVERIFY(!m_document->selection()->span());
    }

    // ---- item 9: nothing carried over from the previous experiment ----

    void anotherExperimentStartsFromItsOwnState()
    {
        openDemo();
        QList<QAction *> toggles = m_window->trajectoryView()->viewActions();
        QAction *ekfRaw = toggles.at(0);
        QVERIFY(!ekfRaw->isChecked());
        ekfRaw->setChecked(true);
        m_window->cdfView()->logScaleAction()->setChecked(true);
        m_document->selection()->setSegment(segmentIndex(*m_document, QStringLiteral("S3")));
        QDoubleSpinBox *qx = m_window->panel<ParametersPanel>()->spinBox(ParametersPanel::Qx);
        QVERIFY(!qx->text().isEmpty());

        QVERIFY(m_window->openProject(demoProject(), true)); // another experiment (the same files)
        QVERIFY(!ekfRaw->isChecked());
        QVERIFY(!m_window->cdfView()->logScaleAction()->isChecked());
        QCOMPARE(m_window->cdfView()->plot()->xAxis->scaleType(), QCPAxis::stLinear);
        QCOMPARE(m_document->selection()->segment(), -1);
        QVERIFY2(qx->text().isEmpty(), qPrintable(qx->text())); // not the previous segment's q
        QVERIFY(m_window->panel<ParametersPanel>()->spinBox(ParametersPanel::Rx)->text().isEmpty());
    }

    void anExcludedSegmentShowsNoNoiseValues()
    {
        openDemo();
        m_document->selection()->setSegment(segmentIndex(*m_document, QStringLiteral("take-off")));
        for (ParametersPanel::Field field : { ParametersPanel::Qx, ParametersPanel::Qy, ParametersPanel::Rx })
            QVERIFY2(m_window->panel<ParametersPanel>()->spinBox(field)->text().isEmpty(),
                qPrintable(m_window->panel<ParametersPanel>()->spinBox(field)->text())); // not "1e-06"
        m_document->selection()->setSegment(segmentIndex(*m_document, QStringLiteral("S3")));
        QVERIFY(!m_window->panel<ParametersPanel>()->spinBox(ParametersPanel::Qx)->text().isEmpty());
    }

    // ---- issue #12: the motion-model registry reaches the GUI ----

    // Every model of the registry (and Excluded) is offered by the segment table's combo box; setting a
    // segment to it filters the segment, and the Parameters panel shows exactly the model's third q
    // parameter with the registry's label and unit. Iterates the registry, so a model added later is
    // covered without editing this test.
    void everyRegistryModelIsOfferedAndItsParametersShown()
    {
        openDemo();
        const int s3 = segmentIndex(*m_document, QStringLiteral("S3"));
        m_document->selection()->setSegment(s3);
        QTableView *view = m_window->panel<SegmentsPanel>()->view();
        const QModelIndex cell = view->model()->index(s3, SegmentsModel::ModelColumn);
        std::unique_ptr<QWidget> editor(
            view->itemDelegateForColumn(SegmentsModel::ModelColumn)->createEditor(view, {}, cell));
        auto *combo = qobject_cast<QComboBox *>(editor.get());
        QVERIFY(combo);
        QCOMPARE(combo->count(), int(segmentModelChoices().size()));
        QDoubleSpinBox *third = m_window->panel<ParametersPanel>()->spinBox(ParametersPanel::Third);
        auto *form = qobject_cast<QFormLayout *>(third->parentWidget()->layout());
        QVERIFY(form);
        for (const SegmentModel model : segmentModelChoices()) {
            const QString name = segmentModelName(model);
            QVERIFY2(combo->findText(name) >= 0, qPrintable(name));
            QVERIFY(view->model()->setData(cell, name, Qt::EditRole));
            QCOMPARE(m_document->project().segments[std::size_t(s3)].model, model);
            QVERIFY(m_document->run());
            const SegmentResult &sr = m_document->run()->result.segments[std::size_t(s3)];
            QCOMPARE(sr.filtered(), !model.isExcluded());
            if (!model.isExcluded())
                QVERIFY2(sr.statistics(Estimator::EkfClean).n > 0
                        && std::isfinite(sr.statistics(Estimator::EkfClean).mean),
                    qPrintable(name));
            const ModelParameter *parameter = thirdParameter(model);
            QCOMPARE(third->isVisibleTo(m_window.get()), parameter != nullptr);
            if (parameter) {
                QCOMPARE(qobject_cast<QLabel *>(form->labelForField(third))->text(),
                    QCoreApplication::translate("MotionModel", parameter->label));
                QCOMPARE(third->suffix(),
                    QLatin1Char(' ') + modelInfo(model)->thirdUnit(m_document->project().filter.noise));
            }
        }
    }

    // ---- item 8: a layout that fits laptop and desktop screens ----

    // At 1366×768, 1600×1000 and 1920×1080 (and after going down to 1366×768 from 1920×1080): no two
    // docks overlap each other or the plots, no dock is squeezed below its minimum size, and inside
    // each dock no two visible fields overlap (the Parameters and Point panels scroll instead). The
    // first size fits the screen.
    void layoutHasNoOverlapAtLaptopAndDesktopSizes()
    {
        QCOMPARE(WindowLayout::initialSize(QSize(1366, 740)), QSize(1284, 695));
        QCOMPARE(WindowLayout::initialSize(QSize(2560, 1400)), QSize(1600, 1000));
        openDemo();
        m_document->selection()->setSegment(segmentIndex(*m_document, QStringLiteral("S3")));
        for (const QSize size :
            { QSize(1366, 768), QSize(1600, 1000), QSize(1920, 1080), QSize(1366, 768) }) {
            m_window->resize(size);
            QTest::qWait(50);
            QCoreApplication::processEvents();
            const QString where = QStringLiteral("%1×%2").arg(size.width()).arg(size.height());
            // The window takes the size: its docks' and plots' minimum sizes fit in it.
            QVERIFY2(m_window->size() == size,
                qPrintable(where
                    + QStringLiteral(": the window's minimum size is %1×%2")
                          .arg(m_window->minimumSizeHint().width())
                          .arg(m_window->minimumSizeHint().height())));
            QList<QDockWidget *> docks;
            // Docks behind another one's tab are moved outside the window by Qt: only the shown ones.
            for (QDockWidget *dock : m_window->findChildren<QDockWidget *>())
                if (dock->isVisible() && !dock->isFloating() && m_window->rect().intersects(dock->geometry()))
                    docks << dock;
            QVERIFY(docks.size() >= 4);
            const QRect central = m_window->centralWidget()->geometry();
            for (qsizetype i = 0; i < docks.size(); ++i) {
                const QRect a = docks[i]->geometry();
                QVERIFY2(
                    !a.intersects(central), qPrintable(where + QLatin1Char(' ') + docks[i]->objectName()));
                QVERIFY2(a.width() >= docks[i]->minimumSizeHint().width() - 1
                        && a.height() >= docks[i]->minimumSizeHint().height() - 1,
                    qPrintable(where + QStringLiteral(" squeezed: ") + docks[i]->objectName()));
                for (qsizetype j = i + 1; j < docks.size(); ++j)
                    QVERIFY2(!a.intersects(docks[j]->geometry())
                            || m_window->tabifiedDockWidgets(docks[i]).contains(docks[j]),
                        qPrintable(where + QLatin1Char(' ') + docks[i]->objectName() + QStringLiteral(" / ")
                            + docks[j]->objectName()));
                // A scrolling panel (no horizontal scroll bar) keeps its fields inside the
                // viewport: their right edge must not be cut off.
                if (auto *scroll = qobject_cast<QScrollArea *>(docks[i]->widget()))
                    for (QWidget *w : scroll->widget()->findChildren<QWidget *>()) {
                        const bool field = qobject_cast<QAbstractSpinBox *>(w) || qobject_cast<QComboBox *>(w)
                            || qobject_cast<QAbstractButton *>(w);
                        if (!field || !w->isVisibleTo(m_window.get()))
                            continue;
                        const int right = w->mapTo(scroll->viewport(), QPoint(w->width(), 0)).x();
                        QVERIFY2(right <= scroll->viewport()->width(),
                            qPrintable(where + QStringLiteral(" cut off: ") + w->objectName()
                                + QLatin1Char(':') + QLatin1String(w->metaObject()->className())
                                + QStringLiteral(" ends at %1 of %2")
                                      .arg(right)
                                      .arg(scroll->viewport()->width())));
                    }
                // Visible fields of one dock, in window coordinates, must not overlap.
                QList<QPair<QWidget *, QRect>> fields;
                for (QWidget *w : docks[i]->widget()->findChildren<QWidget *>()) {
                    const bool field = qobject_cast<QLabel *>(w) || qobject_cast<QAbstractSpinBox *>(w)
                        || qobject_cast<QAbstractButton *>(w) || qobject_cast<QComboBox *>(w);
                    if (field && w->isVisibleTo(m_window.get()) && !w->visibleRegion().isEmpty())
                        fields.append({ w, QRect(w->mapTo(m_window.get(), QPoint(0, 0)), w->size()) });
                }
                for (qsizetype f = 0; f < fields.size(); ++f)
                    for (qsizetype g = f + 1; g < fields.size(); ++g) {
                        if (fields[f].first->isAncestorOf(fields[g].first)
                            || fields[g].first->isAncestorOf(fields[f].first))
                            continue;
                        QVERIFY2(!fields[f].second.intersects(fields[g].second),
                            qPrintable(
                                QStringLiteral("%1 %2: %3 overlaps %4")
                                    .arg(where, docks[i]->objectName(),
                                        fields[f].first->objectName() + QLatin1Char(':')
                                            + QLatin1String(fields[f].first->metaObject()->className()),
                                        fields[g].first->objectName() + QLatin1Char(':')
                                            + QLatin1String(fields[g].first->metaObject()->className()))));
                    }
            }
        }
        // View ▸ Reset Layout is there and brings the window back to a size that fits its screen.
        QAction *reset = m_window->findChild<QAction *>(QStringLiteral("resetLayout"));
        QVERIFY(reset);
        reset->trigger();
        const QSize fit = WindowLayout::initialSize(m_window->screen()->availableGeometry().size());
        QCOMPARE(m_window->size(), fit);
    }

    // ---- items 13, 14 ----

    void emptyStateSaysHowToStartAndExportIsDisabled()
    {
        QVERIFY(m_window->welcomePage()->isVisible());
        QVERIFY(!m_window->timelineView()->isVisible());
        QVERIFY(!m_window->actions()->exportFiles->isEnabled());
        QStringList buttons;
        for (QToolButton *button : m_window->welcomePage()->findChildren<QToolButton *>())
            buttons << button->text()
                           .remove(QLatin1Char('&'))
                           .remove(QStringLiteral("…"))
                           .remove(QStringLiteral("..."));
        QVERIFY2(buttons.contains(QStringLiteral("Open")) && buttons.contains(QStringLiteral("Import Data"))
                && buttons.contains(QStringLiteral("Open Demo")),
            qPrintable(buttons.join(QStringLiteral(", "))));
        openDemo();
        QVERIFY(!m_window->welcomePage()->isVisible());
        QVERIFY(m_window->timelineView()->isVisible());
        QVERIFY(m_window->actions()->exportFiles->isEnabled());
    }

    void helpMenuListsAboutAndTheShortcuts()
    {
        QMenu *help = nullptr;
        for (QAction *action : m_window->menuBar()->actions())
            if (action->text().remove(QLatin1Char('&')) == QStringLiteral("Help"))
                help = action->menu();
        QVERIFY(help);
        QVERIFY(help->actions().contains(m_window->actions()->about));
        QVERIFY(help->actions().contains(m_window->actions()->keyboardShortcuts));
        const QString text = keyboardShortcutsText(m_window.get());
        for (const char *keys : { "Ctrl+Z", "Ctrl+E", "Ctrl+O", "Home", "Escape", "Delete" })
            QVERIFY2(text.contains(QString::fromLatin1(keys)), keys);
    }

    void segmentsTableDeleteAndEscapeKeys()
    {
        openDemo();
        const int s3 = segmentIndex(*m_document, QStringLiteral("S3"));
        const std::size_t count = m_document->project().segments.size();
        QTableView *table = m_window->panel<SegmentsPanel>()->view();
        table->setFocus();
        table->selectRow(s3);
        QCOMPARE(m_document->selection()->segment(), s3);
        // A letter does not start a rename.
        QTest::keyClick(table, Qt::Key_X);
        QCOMPARE(QApplication::focusWidget(), table); // no editor took the key
        QCOMPARE(m_document->project().segments[std::size_t(s3)].name, QStringLiteral("S3"));
        QTest::keyClick(table, Qt::Key_Delete);
        QCOMPARE(m_document->project().segments.size(), count - 1);
        QCOMPARE(segmentIndex(*m_document, QStringLiteral("S3")), -1);
        QCOMPARE(m_document->undoStack()->count(), 1);
        table->selectRow(s3);
        QVERIFY(m_document->selection()->segment() >= 0);
        QTest::keyClick(table, Qt::Key_Escape);
        QCOMPARE(m_document->selection()->segment(), -1);
        QVERIFY(!m_document->selection()->span());
    }

    // ---- item 10: plots answer questions ----

    void hoverReadOutsOnEveryView()
    {
        openDemo();
        const auto run = m_document->run();
        QVERIFY(run);
        // A point well inside S2.
        const int s2 = segmentIndex(*m_document, QStringLiteral("S2"));
        const SegmentResult &seg = run->result.segments[std::size_t(s2)];
        const int p = (seg.firstPoint + seg.lastPoint) / 2;
        const PointResult &pr = run->result.points[std::size_t(p)];

        // Timeline: the segment under the pointer, and the point when the pointer is on its time.
        QCustomPlot *timeline = m_window->timelineView()->plot();
        const QString overPoint = m_window->timelineView()->toolTipAt(pixelAt(timeline, pr.tS));
        QVERIFY2(overPoint.contains(QStringLiteral("<b>S2</b>")), qPrintable(overPoint));
        QVERIFY2(overPoint.contains(QStringLiteral("k = %1").arg(pr.k)), qPrintable(overPoint));
        QVERIFY(overPoint.contains(QStringLiteral("%1 m").arg(pr.rfError, 0, 'f', 1)));
        QVERIFY(overPoint.contains(QStringLiteral("%1 m").arg(pr.error(Estimator::EkfClean), 0, 'f', 1)));
        QVERIFY(m_window->timelineView()->toolTipAt(QPoint(1, 1)).isEmpty()); // outside the plot

        // Trajectory: the RF estimate under the pointer.
        QCustomPlot *trajectory = m_window->trajectoryView()->plot();
        const QPoint atRf(int(std::lround(trajectory->xAxis->coordToPixel(pr.rf.x()))),
            int(std::lround(trajectory->yAxis->coordToPixel(pr.rf.y()))));
        const QString overRf = m_window->trajectoryView()->toolTipAt(atRf);
        QVERIFY2(overRf.contains(QStringLiteral("t = ")), qPrintable(overRf));
        QVERIFY(overRf.contains(QStringLiteral("RF error")));

        // CDF: every curve's F at the pointer's error, checked against the data for RF clean.
        QCustomPlot *cdf = m_window->cdfView()->plot();
        const double x = 10.0;
        const QPoint atX(int(std::lround(cdf->xAxis->coordToPixel(x))), cdf->axisRect()->center().y());
        const double xShown = cdf->xAxis->pixelToCoord(atX.x());
        const QString overCdf = m_window->cdfView()->toolTipAt(atX);
        const auto &errors = run->result.cdfRfClean.x; // the all-paired clean RF errors, sorted
        const double f = double(std::upper_bound(errors.begin(), errors.end(), xShown) - errors.begin())
            / double(errors.size());
        QVERIFY2(overCdf.contains(QStringLiteral("F = %1").arg(f, 0, 'f', 3)), qPrintable(overCdf));
        QVERIFY(overCdf.contains(QStringLiteral("RF clean, all paired")));
    }

    void errorVectorOfTheSelectedPoint()
    {
        openDemo();
        QCustomPlot *plot = m_window->trajectoryView()->plot();
        const auto item = [&](const char *name) -> QCPAbstractItem * {
            for (int i = 0; i < plot->itemCount(); ++i)
                if (plot->item(i)->objectName() == QLatin1String(name))
                    return plot->item(i);
            return nullptr;
        };
        auto *vector = qobject_cast<QCPItemLine *>(item("selection:errorVector"));
        auto *label = qobject_cast<QCPItemText *>(item("selection:errorLabel"));
        QVERIFY(vector && label);
        QVERIFY(!vector->visible()); // nothing selected yet
        const int p = 42;
        m_document->selection()->setPoint(p);
        QCoreApplication::processEvents();
        const PointResult &pr = m_document->run()->result.points[std::size_t(p)];
        QVERIFY(vector->visible() && label->visible());
        QCOMPARE(vector->start->coords(), QPointF(pr.truth.x(), pr.truth.y()));
        QCOMPARE(vector->end->coords(), QPointF(pr.rf.x(), pr.rf.y()));
        // The label is the vector's length.
        const double length = std::hypot(pr.rf.x() - pr.truth.x(), pr.rf.y() - pr.truth.y());
        QCOMPARE(label->text(), QStringLiteral("%1 m").arg(length, 0, 'f', 1));
        m_document->selection()->setPoint(-1);
        QCoreApplication::processEvents();
        QVERIFY(!vector->visible());
    }

    // ---- item 13: each field's valid range in its tooltip ----

    void fieldTooltipsGiveTheValidRange()
    {
        openDemo();
        m_document->selection()->setSegment(segmentIndex(*m_document, QStringLiteral("S2")));
        QCoreApplication::processEvents();
        for (const char *name : { "qx", "qy", "qThird", "rx", "ry", "maxError", "offset" }) {
            auto *spin = m_window->panel<ParametersPanel>()->findChild<QDoubleSpinBox *>(QLatin1String(name));
            QVERIFY2(spin, name);
            const QString expected = QStringLiteral("Valid range: %1 to %2%3")
                                         .arg(QLocale().toString(spin->minimum(), 'g', 6),
                                             QLocale().toString(spin->maximum(), 'g', 6), spin->suffix());
            QVERIFY2(spin->toolTip().contains(expected),
                qPrintable(spin->toolTip() + QStringLiteral(" / ") + expected));
        }
    }

    // ---- item 13: a basemap error in a message bar, not painted into the plot ----

    void basemapErrorInAMessageBar()
    {
        openDemo();
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString broken = dir.filePath(QStringLiteral("broken.tif"));
        {
            QFile f(broken);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("this is not a GeoTIFF\n");
        }
        TrajectoryView *view = m_window->trajectoryView();
        m_document->setSyncBudgetMs(1e9); // the edit's own run at once, also on a sanitizer build
        view->setBasemapFile(broken);
        MessageBar *bar = view->messageBar();
        // Read in the background (its outcome arrives through the event loop): said while it is.
        QVERIFY(m_document->isRerunPending());
        QCOMPARE(bar->text(), QStringLiteral("Reading the basemap broken.tif…"));
        QVERIFY(m_document->waitForRerun());
        QCoreApplication::processEvents();
        QVERIFY(bar->isVisible());
        QVERIFY2(bar->text().contains(QStringLiteral("broken.tif")), qPrintable(bar->text()));
        for (int i = 0; i < view->plot()->itemCount(); ++i)
            QVERIFY(view->plot()->item(i)->objectName() != QLatin1String("basemap:error"));
        // The bar offers what to do; Remove Basemap (one undo step) clears it.
        QToolButton *remove = nullptr;
        for (QToolButton *button : bar->findChildren<QToolButton *>())
            if (button->defaultAction()
                && button->defaultAction()->text() == QStringLiteral("Remove Basemap"))
                remove = button;
        QVERIFY(remove);
        remove->click();
        QVERIFY(m_document->waitForRerun()); // the basemap is read in the background
        QVERIFY(!m_document->project().basemap);
        QVERIFY(!bar->isVisible());
        m_document->undoStack()->undo(); // the broken basemap again: the bar again
        QVERIFY(m_document->waitForRerun()); // the basemap is read in the background
        QVERIFY(bar->isVisible());
    }

    void legendClickHidesACurveAcrossReruns()
    {
        openDemo();
        QCustomPlot *cdf = m_window->cdfView()->plot();
        cdf->replot();
        auto *ekfClean
            = qobject_cast<QCPGraph *>(skytrace::test::plottableNamed(cdf, QStringLiteral("ekfClean")));
        QVERIFY(ekfClean && ekfClean->visible());
        QCPPlottableLegendItem *entry = cdf->legend->itemWithPlottable(ekfClean);
        QVERIFY(entry);
        QTest::mouseClick(cdf, Qt::LeftButton, {}, entry->rect().center());
        QVERIFY(!ekfClean->visible());
        // A rerun rebuilds the curves: the hidden one stays hidden.
        m_document->setMaxError(55.0);
        QCoreApplication::processEvents();
        ekfClean = qobject_cast<QCPGraph *>(skytrace::test::plottableNamed(cdf, QStringLiteral("ekfClean")));
        QVERIFY(ekfClean && !ekfClean->visible());
        QVERIFY(m_window->cdfView()->legendToggle()->isHidden(QStringLiteral("ekfClean")));
        cdf->replot();
        entry = cdf->legend->itemWithPlottable(ekfClean);
        QTest::mouseClick(cdf, Qt::LeftButton, {}, entry->rect().center());
        QVERIFY(ekfClean->visible());
    }

    void cdfShowsTheThresholdAndTheCleanRegion()
    {
        openDemo();
        QCustomPlot *cdf = m_window->cdfView()->plot();
        QCPItemStraightLine *threshold = nullptr;
        for (int i = 0; i < cdf->itemCount(); ++i)
            if (cdf->item(i)->objectName() == QLatin1String("maxError"))
                threshold = qobject_cast<QCPItemStraightLine *>(cdf->item(i));
        QVERIFY(threshold);
        const double maxError = m_document->project().maxErrorM;
        QCOMPARE(threshold->point1->coords().x(), maxError);
        // The view opens on the clean region (the demo's raw errors reach ~200 m).
        QCOMPARE(cdf->xAxis->range().upper, 1.5 * maxError);
        QVERIFY(m_document->run()->result.cdfRfRaw.x.back() > 1.5 * maxError);
    }

    void timelineHasABandLegend()
    {
        openDemo();
        QCustomPlot *timeline = m_window->timelineView()->plot();
        for (const char *model : { "CV", "CA", "CT" }) {
            QCPAbstractPlottable *swatch = skytrace::test::plottableNamed(
                timeline, QStringLiteral("bandLegend:") + QLatin1String(model));
            QVERIFY2(swatch, model);
            QVERIFY(timeline->legend->itemWithPlottable(swatch));
        }
        QVERIFY(timeline->legend->visible());
        timeline->replot();
        // Above the plot, so that it covers neither the labels nor the curve.
        QVERIFY(timeline->legend->outerRect().bottom() <= timeline->axisRect()->rect().top());
    }

private:
    // The S key with the pointer over the timeline at time t (no click).
    void pressSAt(double t)
    {
        QCustomPlot *plot = m_window->timelineView()->plot();
        QTest::mouseMove(plot, pixelAt(plot, t));
        QTest::keyClick(plot, Qt::Key_S);
    }
};

QTEST_MAIN(TestWorkbench)
#include "tst_workbench.moc"
