// Widget tests of the remaining workbench items of issue #11 on the real main window, under the
// offscreen platform, with synthesised events: export in the background with progress, a status
// message naming the folder and a prompt before replacing files (item 13); an inline message when a
// typed parameter is refused (13); span actions on the timeline (14); the distance gesture on the
// trajectory (10). Only generic look-ups (object names, widget types) where the behaviour is new, so
// that the tests compile against the code before and fail there.

#include "actions.h"
#include "document/document.h"
#include "document/valuecommands.h"
#include "mainwindow.h"
#include "panels/parameterspanel.h"
#include "panels/segmentspanel.h"
#include "tracking/modelregistry.h"
#include "views/timelineview.h"
#include "views/trajectoryview.h"

#include "mainwindowtest.h"
#include "workbenchhelpers.h"
#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QCheckBox>
#include <QDialog>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <functional>
#include <memory>

using namespace skytrace;
using skytrace::test::demoProject;
using skytrace::test::pixelAt;
using skytrace::test::segmentIndex;

namespace {

// Calls `act` once with the first modal widget of type T that shows up (polling from the event
// loop, so it also runs inside a nested exec()).
template<typename T>
void whenModal(std::function<void(T *)> act, int timeoutMs = 20000)
{
    auto *timer = new QTimer;
    timer->setInterval(10);
    auto elapsed = std::make_shared<QElapsedTimer>();
    elapsed->start();
    QObject::connect(timer, &QTimer::timeout, [timer, act, elapsed, timeoutMs] {
        if (auto *w = qobject_cast<T *>(QApplication::activeModalWidget()); w && w->isVisible()) {
            timer->stop();
            timer->deleteLater();
            act(w);
        } else if (elapsed->elapsed() > timeoutMs) {
            timer->stop();
            timer->deleteLater();
        }
    });
    timer->start();
}

// Calls `act` with the first popup menu that shows up.
void whenPopup(std::function<void(QMenu *)> act, int timeoutMs = 20000)
{
    auto *timer = new QTimer;
    timer->setInterval(10);
    auto elapsed = std::make_shared<QElapsedTimer>();
    elapsed->start();
    QObject::connect(timer, &QTimer::timeout, [timer, act, elapsed, timeoutMs] {
        if (auto *menu = qobject_cast<QMenu *>(QApplication::activePopupWidget());
            menu && menu->isVisible()) {
            timer->stop();
            timer->deleteLater();
            act(menu);
        } else if (elapsed->elapsed() > timeoutMs) {
            timer->stop();
            timer->deleteLater();
        }
    });
    timer->start();
}

QString modelAt(const Document &document, double t)
{
    for (const Segment &seg : document.project().segments)
        if (seg.contains(t))
            return segmentModelName(seg.model);
    return {};
}

QAbstractButton *buttonWithText(QWidget *parent, const QString &text)
{
    for (QAbstractButton *b : parent->findChildren<QAbstractButton *>())
        if (b->text().remove(QLatin1Char('&')) == text)
            return b;
    return nullptr;
}

// In the export dialog: the folder, only `figures` (titles) and `formats` (PNG, PDF, SVG) checked,
// tables on or off.
void fillExportDialog(QDialog *dialog, const QString &folder, const QStringList &figures,
    const QStringList &formats, bool tables)
{
    for (QLineEdit *edit : dialog->findChildren<QLineEdit *>())
        if (!qobject_cast<QAbstractSpinBox *>(edit->parentWidget()))
            edit->setText(folder);
    for (QCheckBox *box : dialog->findChildren<QCheckBox *>()) {
        const QString text = box->text();
        if (text.startsWith(QStringLiteral("Also tables")))
            box->setChecked(tables);
        else if (text == QStringLiteral("PNG") || text == QStringLiteral("PDF")
            || text == QStringLiteral("SVG"))
            box->setChecked(formats.contains(text));
        else
            box->setChecked(figures.contains(text));
    }
}

void writeFile(const QString &path, const QByteArray &data)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(data);
}

QByteArray readFile(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestWorkbenchFeedback : public skytrace::test::MainWindowTest
{
    Q_OBJECT

private slots:
    // ---- item 13: export in the background, progress, the folder named, a prompt to replace ----

    // What reading the inputs left out reaches the GUI as it reaches the headless run (issue #29):
    // a sensor at 0, 0 is dropped, and the status summary says so and lists it in its tooltip.
    void inputWarningsReachTheStatusBar()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString demo = QFileInfo(demoProject()).absolutePath();
        QFile::copy(demo + QStringLiteral("/truth.csv"), dir.filePath(QStringLiteral("gps.csv")));
        QFile::copy(demo + QStringLiteral("/estimates.csv"), dir.filePath(QStringLiteral("rf.csv")));
        QFile sensors(demo + QStringLiteral("/sensors.csv"));
        QVERIFY(sensors.open(QIODevice::ReadOnly));
        writeFile(dir.filePath(QStringLiteral("sensors.csv")), sensors.readAll() + "Z,0,0,0\n");
        writeFile(dir.filePath(QStringLiteral("p.skytrace.json")),
            R"({"skytrace": 1, "truth": {"path": "gps.csv"}, "estimates": {"path": "rf.csv"},
                "sensors": {"path": "sensors.csv"}})");
        QVERIFY2(m_window->openProject(dir.filePath(QStringLiteral("p.skytrace.json")), true),
            qPrintable(m_window->lastError()));
        QCoreApplication::processEvents();
        auto *summary = m_window->findChild<QLabel *>(QStringLiteral("statusSummary"));
        QVERIFY(summary);
        QVERIFY2(
            summary->text().startsWith(QStringLiteral("⚠ 1 input warning")), qPrintable(summary->text()));
        QVERIFY2(summary->toolTip().contains(QStringLiteral("sensors.csv")), qPrintable(summary->toolTip()));
        QVERIFY2(summary->toolTip().contains(QStringLiteral("at 0, 0")), qPrintable(summary->toolTip()));
        // The demo itself reads without a note.
        openDemo();
        QVERIFY2(!summary->text().contains(QStringLiteral("input warning")), qPrintable(summary->text()));
    }

    void exportRunsInTheBackgroundAndNamesTheFolder()
    {
        openDemo();
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("figures"));
        whenModal<QDialog>([&](QDialog *dialog) {
            fillExportDialog(dialog, folder,
                { QStringLiteral("Trajectory"), QStringLiteral("Speed and segments"),
                    QStringLiteral("Error CDF"), QStringLiteral("Segment grid") },
                { QStringLiteral("PNG"), QStringLiteral("PDF"), QStringLiteral("SVG") }, true);
            buttonWithText(dialog, QStringLiteral("Export"))->click();
        });
        // A timer that must keep firing while the files are written: the window does not freeze.
        int ticksWhileExporting = 0;
        int sawPartialProgress = 0;
        QTimer ticker;
        ticker.setInterval(1);
        connect(&ticker, &QTimer::timeout, this, [&] {
            auto *progress = m_window->statusBar()->findChild<QWidget *>(QStringLiteral("exportProgress"));
            if (!progress || !progress->isVisible())
                return;
            ++ticksWhileExporting;
            if (auto *bar = progress->findChild<QProgressBar *>();
                bar && bar->value() > 0 && bar->value() < bar->maximum())
                ++sawPartialProgress;
        });
        ticker.start();
        m_window->actions()->exportFiles->trigger(); // returns once the dialog has closed
        auto *progress = m_window->statusBar()->findChild<QWidget *>(QStringLiteral("exportProgress"));
        QVERIFY2(progress && progress->isVisible(), "no export progress in the status bar after Export");
        QVERIFY(progress->findChild<QAbstractButton *>()); // Cancel
        QTRY_VERIFY_WITH_TIMEOUT(!progress->isVisible(), 120000);
        ticker.stop();
        QVERIFY2(ticksWhileExporting >= 5, qPrintable(QString::number(ticksWhileExporting)));
        QVERIFY(sawPartialProgress > 0);
        // Everything is there, and the message names the folder and the number of files in it.
        const QStringList files = QDir(folder).entryList(QDir::Files);
        for (const char *name : { "trajectory.png", "trajectory.pdf", "trajectory.svg", "speed.png",
                 "speed.pdf", "speed.svg", "cdf.png", "cdf.pdf", "cdf.svg", "segments.png", "segments.pdf",
                 "segments.svg", "report.json", "points.csv", "segments.csv", "overall.csv", "segments.md",
                 "segments.tex", "tracks.gpx", "tracks.kml", "tracks.geojson" })
            QVERIFY2(files.contains(QLatin1String(name)), name);
        QVERIFY(!QImage(QDir(folder).filePath(QStringLiteral("speed.png"))).isNull());
        const QString message = m_window->statusBar()->currentMessage();
        QVERIFY2(
            message.contains(QDir::toNativeSeparators(QDir(folder).absolutePath())), qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("Exported %1 file").arg(files.size())), qPrintable(message));
    }

    void exportAsksBeforeReplacingFiles()
    {
        openDemo();
        QTemporaryDir dir;
        writeFile(dir.filePath(QStringLiteral("speed.png")), "old speed");
        writeFile(dir.filePath(QStringLiteral("points.csv")), "old points");
        writeFile(dir.filePath(QStringLiteral("notes.txt")), "mine");
        QString question;
        bool dialogStayedOpen = false;
        // First time: the question names the two files; Cancel keeps them and the dialog open.
        whenModal<QDialog>([&](QDialog *dialog) {
            fillExportDialog(dialog, dir.path(), { QStringLiteral("Speed and segments") },
                { QStringLiteral("PNG") }, true);
            whenModal<QMessageBox>([&, dialog](QMessageBox *box) {
                question = box->text();
                box->button(QMessageBox::Cancel)->click();
                QTimer::singleShot(50, dialog, [&, dialog] {
                    dialogStayedOpen = dialog->isVisible();
                    dialog->reject();
                });
            });
            buttonWithText(dialog, QStringLiteral("Export"))->click();
        });
        m_window->actions()->exportFiles->trigger();
        QVERIFY2(question.contains(QStringLiteral("2 file")), qPrintable(question));
        QVERIFY(question.contains(QStringLiteral("speed.png")));
        QVERIFY(question.contains(QStringLiteral("points.csv")));
        QVERIFY(!question.contains(QStringLiteral("notes.txt")));
        QVERIFY(dialogStayedOpen);
        QCoreApplication::processEvents();
        QTest::qWait(100);
        QCOMPARE(readFile(dir.filePath(QStringLiteral("speed.png"))), QByteArray("old speed"));
        QCOMPARE(readFile(dir.filePath(QStringLiteral("points.csv"))), QByteArray("old points"));

        // Second time: Replace writes them; the user's other file stays.
        whenModal<QDialog>([&](QDialog *dialog) {
            fillExportDialog(dialog, dir.path(), { QStringLiteral("Speed and segments") },
                { QStringLiteral("PNG") }, true);
            whenModal<QMessageBox>(
                [](QMessageBox *box) { buttonWithText(box, QStringLiteral("Replace"))->click(); });
            buttonWithText(dialog, QStringLiteral("Export"))->click();
        });
        m_window->actions()->exportFiles->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(
            m_window->statusBar()->currentMessage().startsWith(QStringLiteral("Exported")), 60000);
        QVERIFY(!QImage(dir.filePath(QStringLiteral("speed.png"))).isNull());
        QVERIFY(readFile(dir.filePath(QStringLiteral("points.csv"))).startsWith("k,t_s"));
        QCOMPARE(readFile(dir.filePath(QStringLiteral("notes.txt"))), QByteArray("mine"));
    }

    void cancelStopsTheExportAndSaysWhatWasWritten()
    {
        openDemo();
        QTemporaryDir dir;
        whenModal<QDialog>([&](QDialog *dialog) {
            fillExportDialog(dialog, dir.path(),
                { QStringLiteral("Trajectory"), QStringLiteral("Speed and segments"),
                    QStringLiteral("Error CDF"), QStringLiteral("Segment grid") },
                { QStringLiteral("PNG"), QStringLiteral("PDF"), QStringLiteral("SVG") }, false);
            buttonWithText(dialog, QStringLiteral("Export"))->click();
        });
        m_window->actions()->exportFiles->trigger();
        auto *progress = m_window->statusBar()->findChild<QWidget *>(QStringLiteral("exportProgress"));
        QVERIFY(progress && progress->isVisible());
        auto *bar = progress->findChild<QProgressBar *>();
        QTRY_VERIFY_WITH_TIMEOUT(bar->value() >= 1, 60000);
        QTest::mouseClick(buttonWithText(progress, QStringLiteral("Cancel")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!progress->isVisible(), 60000);
        const int files = int(QDir(dir.path()).entryList(QDir::Files).size());
        QVERIFY2(files >= 1 && files < 12, qPrintable(QString::number(files)));
        const QString message = m_window->statusBar()->currentMessage();
        QVERIFY2(message.contains(QStringLiteral("cancelled")), qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("%1 file").arg(files)), qPrintable(message));
    }

    // ---- item 13: a refused value is told under its field until the next valid edit ----

    void refusedParameterIsToldUnderTheField()
    {
        openDemo();
        m_document->selection()->setSegment(segmentIndex(*m_document, QStringLiteral("S1")));
        QCoreApplication::processEvents();
        ParametersPanel *panel = m_window->panel<ParametersPanel>();
        QDoubleSpinBox *qx = panel->spinBox(ParametersPanel::Qx);
        const double before = qx->value();
        QVERIFY(before > 0);
        QCOMPARE(visibleNotices(panel).size(), 0);
        qx->setFocus();
        qx->selectAll();
        QTest::keyClicks(QApplication::focusWidget(), QStringLiteral("1e9"));
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Return);
        QCOMPARE(qx->value(), before); // refused, as before
        QCOMPARE(m_document->undoStack()->count(), 0);
        const QList<QLabel *> notices = visibleNotices(panel);
        QCOMPARE(notices.size(), 1);
        const QString text = notices.front()->text();
        const auto number = [](double v) { return QLocale().toString(v, 'g', 6); };
        for (const QString &part : { QStringLiteral("q x"), QStringLiteral("1e9"), number(qx->minimum()),
                 number(qx->maximum()), qx->suffix().trimmed() })
            QVERIFY2(text.contains(part), qPrintable(text + QStringLiteral(" lacks ") + part));
        QCOMPARE(m_window->statusBar()->currentMessage(), text);
        // Right under the field.
        const QRect field(qx->mapTo(panel, QPoint(0, 0)), qx->size());
        const QRect notice(notices.front()->mapTo(panel, QPoint(0, 0)), notices.front()->size());
        QVERIFY(notice.top() >= field.bottom());
        QVERIFY(notice.top() - field.bottom() < field.height());

        // The next valid edit takes it away.
        qx->selectAll();
        QTest::keyClicks(QApplication::focusWidget(), QStringLiteral("0.5"));
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Return);
        QCOMPARE(qx->value(), 0.5);
        QCOMPARE(m_document->undoStack()->count(), 1);
        QCOMPARE(visibleNotices(panel).size(), 0);

        // A key the threshold's validator refuses (above 10000 m) is told too, naming the field.
        QDoubleSpinBox *threshold = panel->maxErrorSpinBox();
        threshold->setFocus();
        threshold->selectAll();
        QTest::keyClicks(QApplication::focusWidget(), QStringLiteral("99999"));
        const QList<QLabel *> thresholdNotices = visibleNotices(panel);
        QCOMPARE(thresholdNotices.size(), 1);
        QVERIFY2(thresholdNotices.front()->text().contains(QStringLiteral("Max error")),
            qPrintable(thresholdNotices.front()->text()));
        QVERIFY(thresholdNotices.front()->text().contains(number(threshold->maximum())));
    }

    // ---- item 14: span actions on the timeline, each one undo step ----

    void spanDragOffersZoomSplitAndModel()
    {
        openDemo();
        QCustomPlot *plot = m_window->timelineView()->plot();
        const std::vector<Segment> original = m_document->project().segments;

        // Split at both ends of a span inside S1 (26–48.5 s, CT).
        const auto [a, b] = dragSpan(30.0, 40.0);
        QVERIFY(m_document->selection()->span() == std::make_pair(a, b));
        QVERIFY2(m_window->statusBar()->currentMessage().contains(QStringLiteral("right-click")),
            qPrintable(m_window->statusBar()->currentMessage()));
        QVERIFY(chooseFromSpanMenu(0.5 * (a + b), QStringLiteral("splitAtSpanEnds")));
        QCOMPARE(m_document->project().segments.size(), original.size() + 2);
        QCOMPARE(m_document->undoStack()->count(), 1);
        bool startsAtA = false, startsAtB = false;
        for (const Segment &seg : m_document->project().segments) {
            startsAtA = startsAtA || seg.startS == a;
            startsAtB = startsAtB || seg.startS == b;
        }
        QVERIFY(startsAtA && startsAtB);
        m_document->undoStack()->undo();
        QVERIFY(m_document->project().segments == original);

        // Set a model for a span across the S4/S5 boundary (92.5–104.5–116.5 s, both CA).
        const auto [c, d] = dragSpan(98.0, 110.0);
        QVERIFY(chooseFromSpanMenu(0.5 * (c + d), QStringLiteral("spanModel:CT")));
        QCOMPARE(m_document->undoStack()->count(), 1); // one step (the undone split is dropped)
        QCOMPARE(modelAt(*m_document, 100.0), QStringLiteral("CT"));
        QCOMPARE(modelAt(*m_document, 107.0), QStringLiteral("CT"));
        QCOMPARE(modelAt(*m_document, 95.0), QStringLiteral("CA"));
        QCOMPARE(modelAt(*m_document, 113.0), QStringLiteral("CA"));
        m_document->undoStack()->undo();
        QVERIFY(m_document->project().segments == original);

        // Zoom to the span: the time axis shows it, nothing is edited.
        const auto [e, f] = dragSpan(150.0, 190.0);
        const int steps = m_document->undoStack()->index();
        QVERIFY(chooseFromSpanMenu(0.5 * (e + f), QStringLiteral("zoomToSpan")));
        QCOMPARE(plot->xAxis->range().lower, e);
        QCOMPARE(plot->xAxis->range().upper, f);
        QCOMPARE(m_document->undoStack()->index(), steps);
    }

    // ---- item 8: Segments table columns follow their contents after edits and reruns ----

    void segmentColumnsWidenToTheirContents()
    {
        openDemo();
        QTableView *table = m_window->panel<SegmentsPanel>()->view();
        const QAbstractItemView *view = table; // sizeHintForColumn is protected in QTableView
        QCoreApplication::processEvents();
        const int s3 = segmentIndex(*m_document, QStringLiteral("S3"));
        const QString longName = QStringLiteral("S3 — the long straight leg along the river");
        QVERIFY(table->fontMetrics().horizontalAdvance(longName) > table->columnWidth(0));
        QVERIFY(table->model()->setData(table->model()->index(s3, 0), longName)); // as the editor commits
        QCoreApplication::processEvents();
        QCOMPARE(m_document->project().segments[std::size_t(s3)].name, longName);
        QVERIFY2(table->columnWidth(0) >= view->sizeHintForColumn(0),
            qPrintable(QStringLiteral("%1 < %2").arg(table->columnWidth(0)).arg(view->sizeHintForColumn(0))));
        // No column of the table elides after the rerun, the last (stretching) one included.
        for (int c = 0; c < table->model()->columnCount(); ++c)
            QVERIFY2(table->columnWidth(c) >= view->sizeHintForColumn(c), qPrintable(QString::number(c)));
    }

    // ---- item 10: a distance gesture on the trajectory ----

    // ---- item 10: legend toggling on the timeline too ----

    // A click on an IMM mode's entry in the strip's legend hides that curve (and greys the entry),
    // survives a rerun, and is no gesture: no split, no new selection, nothing on the undo stack.
    void timelineLegendClickTogglesACurve()
    {
        openDemo();
        FilterConfig filter = m_document->project().filter;
        filter.imm.enabled = true;
        m_document->undoStack()->push(
            new SetFilterConfigCommand(m_document, filter, QStringLiteral("IMM on")));
        QCoreApplication::processEvents();
        QCustomPlot *plot = m_window->timelineView()->plot();
        plot->replot();
        // The curve and its entry are looked up again after every action: a rebuild replaces them.
        const auto curve = [plot]() -> QCPGraph * {
            for (int i = 0; i < plot->graphCount(); ++i)
                if (plot->graph(i)->objectName() == QStringLiteral("immCT"))
                    return plot->graph(i);
            return nullptr;
        };
        const auto entry = [plot, &curve]() -> QCPPlottableLegendItem * {
            for (QCPLegend *legend : plot->findChildren<QCPLegend *>())
                if (QCPPlottableLegendItem *item = curve() ? legend->itemWithPlottable(curve()) : nullptr)
                    return item;
            return nullptr;
        };
        QVERIFY(curve() && entry());
        const QPoint at = entry()->rect().center();
        const std::size_t segments = m_document->project().segments.size();
        const int steps = m_document->undoStack()->count();
        const int selected = m_document->selection()->segment();
        const QCPRange range = plot->xAxis->range();
        QVERIFY(curve()->visible());

        QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, at);
        QVERIFY(!curve()->visible());
        QCOMPARE(entry()->textColor(), QColor(0x99, 0x99, 0x99));
        // Not a gesture: no split, no selection, no zoom reset, nothing on the undo stack.
        QTest::mouseDClick(plot, Qt::LeftButton, Qt::NoModifier, at);
        QCOMPARE(m_document->project().segments.size(), segments);
        QCOMPARE(m_document->undoStack()->count(), steps);
        QCOMPARE(m_document->selection()->segment(), selected);
        QCOMPARE(plot->xAxis->range(), range);
        QVERIFY(!curve()->visible());

        // A rerun rebuilds the plot: the curve stays hidden; a second click shows it again.
        filter.imm.pStay = 0.9;
        m_document->undoStack()->push(
            new SetFilterConfigCommand(m_document, filter, QStringLiteral("p_stay")));
        QCoreApplication::processEvents();
        plot->replot();
        QVERIFY(curve() && !curve()->visible());
        QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, entry()->rect().center());
        QVERIFY(curve()->visible());
    }

    void shiftDragMeasuresADistanceInMetres()
    {
        openDemo();
        QCustomPlot *plot = m_window->trajectoryView()->plot();
        plot->replot();
        const QCPRange x0 = plot->xAxis->range(), y0 = plot->yAxis->range();
        const QRect rect = plot->axisRect()->rect();
        const QPoint from = rect.center() - QPoint(rect.width() / 5, rect.height() / 6);
        const QPoint to = rect.center() + QPoint(rect.width() / 6, rect.height() / 5);
        QTest::mousePress(plot, Qt::LeftButton, Qt::ShiftModifier, from);
        QTest::mouseMove(plot, (from + to) / 2);
        QTest::mouseMove(plot, to);
        QTest::mouseRelease(plot, Qt::LeftButton, Qt::ShiftModifier, to);
        // The plot's own scale, independently: metres between the two pixels.
        const double dx = plot->xAxis->pixelToCoord(to.x()) - plot->xAxis->pixelToCoord(from.x());
        const double dy = plot->yAxis->pixelToCoord(to.y()) - plot->yAxis->pixelToCoord(from.y());
        const double expected = std::sqrt(dx * dx + dy * dy);
        QVERIFY(expected > 10.0);
        QCPItemText *label = measureLabel(plot);
        QVERIFY2(label, "no distance label after Shift+drag");
        QVERIFY2(label->text().startsWith(QString::number(expected, 'f', 1) + QStringLiteral(" m")),
            qPrintable(label->text()));
        QCOMPARE(plot->xAxis->range().lower, x0.lower); // measuring did not pan
        QCOMPARE(plot->yAxis->range().upper, y0.upper);

        // It stays through a rerun that rebuilds the plot.
        m_window->panel<ParametersPanel>()->maxErrorSpinBox()->setValue(70.0);
        QCoreApplication::processEvents();
        QVERIFY(measureLabel(plot));

        // Escape clears it; so does a plain click after measuring again.
        plot->setFocus();
        QTest::keyClick(plot, Qt::Key_Escape);
        QVERIFY(!measureLabel(plot));
        QTest::mousePress(plot, Qt::LeftButton, Qt::ShiftModifier, from);
        QTest::mouseMove(plot, to);
        QTest::mouseRelease(plot, Qt::LeftButton, Qt::ShiftModifier, to);
        QVERIFY(measureLabel(plot));
        QTest::mouseClick(plot, Qt::LeftButton, {}, rect.center());
        QVERIFY(!measureLabel(plot));
    }

private:
    static QCPItemText *measureLabel(QCustomPlot *plot)
    {
        for (int i = 0; i < plot->itemCount(); ++i)
            if (auto *text = qobject_cast<QCPItemText *>(plot->item(i));
                text && text->visible() && text->text().contains(QStringLiteral(" m (Δx")))
                return text;
        return nullptr;
    }

    // The labels of the Parameters panel shown now whose text is a refusal ("… — kept …" or
    // "only values from …").
    static QList<QLabel *> visibleNotices(QWidget *panel)
    {
        QList<QLabel *> shown;
        for (QLabel *label : panel->findChildren<QLabel *>())
            if (label->isVisible()
                && (label->text().contains(QStringLiteral("kept"))
                    || label->text().contains(QStringLiteral("only values"))))
                shown << label;
        return shown;
    }

    // A left-button drag on the timeline from time a to time b; returns the span's times as the
    // pixels give them.
    std::pair<double, double> dragSpan(double a, double b)
    {
        QCustomPlot *plot = m_window->timelineView()->plot();
        const QPoint from = pixelAt(plot, a), to = pixelAt(plot, b);
        QTest::mousePress(plot, Qt::LeftButton, {}, from);
        QTest::mouseMove(plot, (from + to) / 2);
        QTest::mouseMove(plot, to);
        QTest::mouseRelease(plot, Qt::LeftButton, {}, to);
        return { plot->xAxis->pixelToCoord(from.x()), plot->xAxis->pixelToCoord(to.x()) };
    }

    // Right-click on the timeline at time t and trigger the action (or the submenu's action) named
    // `name`; false if the menu does not have it.
    bool chooseFromSpanMenu(double t, const QString &name)
    {
        QCustomPlot *plot = m_window->timelineView()->plot();
        bool found = false;
        whenPopup([&](QMenu *menu) {
            for (QAction *action : menu->findChildren<QAction *>())
                if (action->objectName() == name) {
                    found = true;
                    menu->close();
                    action->trigger();
                    return;
                }
            menu->close();
        });
        const QPoint pos = pixelAt(plot, t);
        QContextMenuEvent event(QContextMenuEvent::Mouse, pos, plot->mapToGlobal(pos));
        QApplication::sendEvent(plot, &event);
        QCoreApplication::processEvents();
        return found;
    }
};

QTEST_MAIN(TestWorkbenchFeedback)
#include "tst_workbenchfeedback.moc"
