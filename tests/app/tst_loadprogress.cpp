// Background loads of the document (Document::openAsync, LoadTask) and their progress dialog
// (LoadProgress), starting from the demo: a cancelled load of a large project, a failing one and a
// superseded one leave the demo exactly as it was; a successful one installs the same experiment,
// with the same signals, as the synchronous open(); the dialog of the main window shows up for a
// load that takes long (a test hook holds the worker at "Reading slow_truth.csv" until the test lets
// it go; a FIFO can no longer stand in, readers refuse non-regular files) and its Cancel button
// cancels. Waits are QTRY_* on states, never on durations.

#include "dialogs/loadprogress.h"
#include "document/document.h"
#include "document/loadtask.h"
#include "document/valuecommands.h"
#include "mainwindow.h"
#include "tablemodels/statisticsmodel.h"

#include "statisticsnumbers.h"
#include "testfiles.h"
#include "workbenchhelpers.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMimeData>
#include <QProgressDialog>
#include <QPushButton>
#include <QTimer>
#include <QUndoStack>
#include <QUrl>
#include <QtTest>
#include <condition_variable>
#include <mutex>

#include <cmath>
#include <cstdio>
#include <memory>

using namespace skytrace;
using skytrace::test::demoProject;
using skytrace::test::sameNumbers;
using skytrace::test::writeTestFile;

namespace {

QString demoDir() { return QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/"); }

// Every number of the statistics of a run (exact values, compared with ==).
std::vector<double> statisticsNumbers(const std::shared_ptr<const AnalysisRun> &run)
{
    StatisticsModel model;
    model.setResult(std::shared_ptr<const AnalysisResult>(run, &run->result));
    return skytrace::test::statisticsNumbers(model);
}

// The demo's project file with its inputs at `truth` (and the demo's estimates and sensors) and
// `changes` applied to the JSON.
QByteArray projectJson(const QString &truth, const QJsonObject &changes = {})
{
    QFile demo(demoProject());
    if (!demo.open(QIODevice::ReadOnly))
        qFatal("cannot read the demo project");
    QJsonObject json = QJsonDocument::fromJson(demo.readAll()).object();
    json[QStringLiteral("truth")] = QJsonObject { { QStringLiteral("path"), truth } };
    json[QStringLiteral("estimates")]
        = QJsonObject { { QStringLiteral("path"), demoDir() + QStringLiteral("estimates.csv") } };
    json[QStringLiteral("sensors")]
        = QJsonObject { { QStringLiteral("path"), demoDir() + QStringLiteral("sensors.csv") } };
    for (auto it = changes.begin(); it != changes.end(); ++it)
        json[it.key()] = it.value();
    return QJsonDocument(json).toJson();
}

// Hours of 10 Hz truth around the demo field, starting with the demo flight's first second.
QByteArray largeTruthCsv(int rows)
{
    QByteArray csv = "time,lat,lon,alt\n";
    csv.reserve(rows * 56);
    char line[128];
    for (int i = 0; i < rows; ++i) {
        const int ms = i * 100;
        const int s = 5 + ms / 1000; // the demo starts at 14:00:05
        const int n = std::snprintf(line, sizeof line, "2024-05-14T%02d:%02d:%02d.%03dZ,%.8f,%.8f,%.2f\n",
            14 + s / 3600, s / 60 % 60, s % 60, ms % 1000, 35.7708 + 1e-3 * std::sin(i * 1e-3),
            -78.6565 + 1e-3 * std::cos(i * 1e-3), 93.0);
        csv.append(line, n);
    }
    return csv;
}

// Drags `path` onto the window and drops it there (the drop goes to the widget that accepted the
// drag's enter event).
void dropFile(QWidget *window, const QString &path)
{
    QMimeData mime;
    mime.setUrls({ QUrl::fromLocalFile(path) });
    QDragEnterEvent enter(QPoint(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window, &enter);
    QDropEvent drop(QPointF(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window, &drop);
}

// Records the signals a document emits when a project is installed, in order.
struct SignalLog
{
    QStringList names;
    void attach(Document *d)
    {
        auto log = [this](const char *name) { return [this, name] { names << QLatin1String(name); }; };
        QObject::connect(d, &Document::projectReplaced, d, log("projectReplaced"));
        QObject::connect(d, &Document::filePathChanged, d, log("filePathChanged"));
        QObject::connect(d, &Document::projectChanged, d, log("projectChanged"));
        QObject::connect(d, &Document::segmentsChanged, d, log("segmentsChanged"));
        QObject::connect(d, &Document::analysisUpdated, d, log("analysisUpdated"));
        QObject::connect(d, &Document::modifiedChanged, d, log("modifiedChanged"));
        QObject::connect(d, &Document::rerunFinished, d, log("rerunFinished"));
    }
};

// What must not change when a background load does not succeed.
struct Snapshot
{
    QString filePath;
    std::shared_ptr<const AnalysisRun> run;
    std::vector<double> statistics;
    std::size_t segments = 0;
    double maxErrorM = 0.0;
    bool modified = false;
    int undoSteps = 0;

    explicit Snapshot(const Document &d)
        : filePath(d.filePath())
        , run(d.run())
        , statistics(statisticsNumbers(d.run()))
        , segments(d.project().segments.size())
        , maxErrorM(d.project().maxErrorM)
        , modified(d.isModified())
        , undoSteps(d.undoStack()->count())
    { }

    bool unchangedIn(const Document &d) const
    {
        return d.filePath() == filePath && d.run() == run
            && sameNumbers(statisticsNumbers(d.run()), statistics) && d.project().segments.size() == segments
            && d.project().maxErrorM == maxErrorM && d.isModified() == modified
            && d.undoStack()->count() == undoSteps;
    }
};

} // namespace

class TestLoadProgress : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_large; // 300,000 truth rows
    QString m_other; // the demo's inputs with another threshold
    QString m_broken; // a truth file without the time column
    std::unique_ptr<Document> m_document;

private slots:
    void initTestCase()
    {
        QVERIFY2(skytrace::test::setUpMainWindowTests(), "the demo experiment is missing");
        QVERIFY(m_dir.isValid());
        const QString truth = writeTestFile(m_dir, QStringLiteral("large_truth.csv"), largeTruthCsv(300000));
        m_large = writeTestFile(m_dir, QStringLiteral("large.skytrace.json"),
            projectJson(truth, { { QStringLiteral("segments"), QJsonArray() } }));
        m_other = writeTestFile(m_dir, QStringLiteral("other.skytrace.json"),
            projectJson(demoDir() + QStringLiteral("truth.csv"),
                { { QStringLiteral("cleaning"), QJsonObject { { QStringLiteral("max_error_m"), 25 } } } }));
        const QString broken
            = writeTestFile(m_dir, QStringLiteral("broken_truth.csv"), "foo,lat,lon\n1,2,3\n");
        m_broken = writeTestFile(m_dir, QStringLiteral("broken.skytrace.json"), projectJson(broken));
    }

    void init()
    {
        m_document = std::make_unique<Document>();
        const Status opened = m_document->open(demoProject());
        QVERIFY2(opened, opened ? "" : qPrintable(opened.error().toString()));
        m_document->setSyncBudgetMs(1e9); // every rerun on this thread
        // An edit, so that "modified" and the undo stack have something to keep.
        m_document->undoStack()->push(new SetMaxErrorCommand(m_document.get(), 50.0));
        QVERIFY(m_document->isModified());
    }

    void cleanup() { m_document.reset(); }

    void cancelledLoadLeavesTheOpenWorkIntact()
    {
        const Snapshot before(*m_document);
        QSignalSpy replaced(m_document.get(), &Document::projectReplaced);
        QSignalSpy cancelled(m_document.get(), &Document::loadCancelled);
        QSignalSpy succeeded(m_document.get(), &Document::loadSucceeded);
        QSignalSpy failed(m_document.get(), &Document::loadFailed);
        QString startedName;
        connect(
            m_document.get(), &Document::loadStarted, this, [&](const QString &name) { startedName = name; });
        // Cancel at the first progress report (the document hears it on the GUI thread).
        connect(m_document.get(), &Document::loadProgress, this, [this] { m_document->cancelLoad(); });

        QPointer<LoadTask> task = m_document->openAsync(m_large);
        QVERIFY(task);
        QVERIFY(m_document->isLoading());
        QCOMPARE(startedName, QStringLiteral("large.skytrace.json"));
        QVERIFY(before.unchangedIn(*m_document)); // nothing changes while loading
        QTRY_COMPARE_WITH_TIMEOUT(cancelled.count(), 1, 30000);
        QVERIFY(!m_document->isLoading());
        // The task is gone once its thread has ended; its result was never installed.
        QTRY_VERIFY_WITH_TIMEOUT(task.isNull(), 30000);
        QCoreApplication::processEvents();
        QCOMPARE(cancelled.count(), 1);
        QCOMPARE(succeeded.count(), 0);
        QCOMPARE(failed.count(), 0);
        QCOMPARE(replaced.count(), 0);
        QVERIFY(before.unchangedIn(*m_document));
        // The open work goes on as before.
        m_document->undoStack()->undo();
        QCOMPARE(m_document->project().maxErrorM, 60.0);
    }

    void successfulLoadMatchesTheSynchronousOpen()
    {
        SignalLog asyncLog;
        asyncLog.attach(m_document.get());
        std::vector<double> fractions;
        QStringList stages;
        connect(m_document.get(), &Document::loadProgress, this, [&](double fraction, const QString &stage) {
            fractions.push_back(fraction);
            if (stages.isEmpty() || stages.back() != stage)
                stages << stage;
        });
        QSignalSpy succeeded(m_document.get(), &Document::loadSucceeded);
        QPointer<LoadTask> task = m_document->openAsync(m_other);
        QSignalSpy taskSucceeded(task.data(), &LoadTask::succeeded);
        QTRY_COMPARE_WITH_TIMEOUT(succeeded.count(), 1, 30000);
        QCOMPARE(taskSucceeded.count(), 1);
        QVERIFY(!m_document->isLoading());
        QTRY_VERIFY(task.isNull());

        // The same open, synchronously, from the same state (the demo with one edit).
        Document reference;
        QVERIFY(reference.open(demoProject()));
        reference.undoStack()->push(new SetMaxErrorCommand(&reference, 50.0));
        SignalLog syncLog;
        syncLog.attach(&reference);
        const Status opened = reference.open(m_other);
        QVERIFY2(opened, opened ? "" : qPrintable(opened.error().toString()));

        QVERIFY(!asyncLog.names.isEmpty());
        QCOMPARE(asyncLog.names, syncLog.names);
        QCOMPARE(m_document->filePath(), reference.filePath());
        QCOMPARE(m_document->project().maxErrorM, 25.0);
        QCOMPARE(m_document->project().segments.size(), reference.project().segments.size());
        QCOMPARE(m_document->run()->result.paired, reference.run()->result.paired);
        QCOMPARE(m_document->run()->result.cleanedAway, reference.run()->result.cleanedAway);
        QVERIFY(sameNumbers(statisticsNumbers(m_document->run()), statisticsNumbers(reference.run())));
        QVERIFY(!m_document->isModified());
        QCOMPARE(m_document->undoStack()->count(), 0);

        // Progress: never decreasing, within [0, 1], ending at 1, through every stage.
        QVERIFY(!fractions.empty());
        for (std::size_t i = 0; i < fractions.size(); ++i) {
            QVERIFY(fractions[i] >= 0.0 && fractions[i] <= 1.0);
            if (i > 0)
                QVERIFY(fractions[i] >= fractions[i - 1]);
        }
        QCOMPARE(fractions.back(), 1.0);
        QCOMPARE(stages,
            QStringList({ QStringLiteral("Reading other.skytrace.json"), QStringLiteral("Reading truth.csv"),
                QStringLiteral("Reading estimates.csv"), QStringLiteral("Reading sensors.csv"),
                QStringLiteral("Pairing the estimates with the truth"),
                QStringLiteral("Running the filter") }));
    }

    void failedLoadNamesTheFileAndKeepsTheOpenWork()
    {
        const Snapshot before(*m_document);
        QSignalSpy replaced(m_document.get(), &Document::projectReplaced);
        QSignalSpy cancelled(m_document.get(), &Document::loadCancelled);
        std::optional<Error> error;
        connect(m_document.get(), &Document::loadFailed, this, [&](const Error &e) { error = e; });
        m_document->openAsync(m_broken);
        QTRY_VERIFY_WITH_TIMEOUT(error.has_value(), 30000);
        QVERIFY2(
            error->toString().contains(QStringLiteral("broken_truth.csv")), qPrintable(error->toString()));
        QVERIFY(error->line > 0);
        QVERIFY(!error->cancelled);
        QVERIFY(!m_document->isLoading());
        QCOMPARE(cancelled.count(), 0);
        QCOMPARE(replaced.count(), 0);
        QVERIFY(before.unchangedIn(*m_document));

        // A project file that is not there: the same, before any input is read.
        error.reset();
        m_document->openAsync(m_dir.filePath(QStringLiteral("missing.skytrace.json")));
        QTRY_VERIFY_WITH_TIMEOUT(error.has_value(), 30000);
        QVERIFY2(error->toString().contains(QStringLiteral("missing.skytrace.json")),
            qPrintable(error->toString()));
        QVERIFY(before.unchangedIn(*m_document));
    }

    void newLoadCancelsTheRunningOne()
    {
        QSignalSpy cancelled(m_document.get(), &Document::loadCancelled);
        QSignalSpy succeeded(m_document.get(), &Document::loadSucceeded);
        QPointer<LoadTask> first = m_document->openAsync(m_large);
        QSignalSpy firstCancelled(first.data(), &LoadTask::cancelled);
        QPointer<LoadTask> second = m_document->openAsync(m_other);
        QCOMPARE(cancelled.count(), 1); // at once
        QCOMPARE(firstCancelled.count(), 1);
        QVERIFY(m_document->isLoading());
        QTRY_COMPARE_WITH_TIMEOUT(succeeded.count(), 1, 30000);
        QTRY_VERIFY_WITH_TIMEOUT(first.isNull() && second.isNull(), 30000);
        QCoreApplication::processEvents();
        QCOMPARE(succeeded.count(), 1);
        QCOMPARE(cancelled.count(), 1);
        QCOMPARE(m_document->filePath(), QFileInfo(m_other).absoluteFilePath());
        QCOMPARE(m_document->project().maxErrorM, 25.0);
    }

    void synchronousOpenCancelsABackgroundLoad()
    {
        QSignalSpy cancelled(m_document.get(), &Document::loadCancelled);
        QPointer<LoadTask> task = m_document->openAsync(m_large);
        QVERIFY(m_document->open(m_other));
        QCOMPARE(cancelled.count(), 1);
        QVERIFY(!m_document->isLoading());
        QTRY_VERIFY_WITH_TIMEOUT(task.isNull(), 30000);
        QCOMPARE(m_document->project().maxErrorM, 25.0);
    }

    void destroyingTheDocumentWhileLoadingStopsTheLoad()
    {
        m_document->openAsync(m_large);
        m_document.reset(); // cancels and joins the worker; must neither hang nor crash
        QVERIFY(!m_document);
    }

    void progressDialogShowsForASlowLoadAndCancels()
    {
        // The worker is held at its "Reading slow_truth.csv" report until the test releases it.
        const QString truth = m_dir.filePath(QStringLiteral("slow_truth.csv"));
        QVERIFY(QFile::copy(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/truth.csv"), truth));
        const QString slow = writeTestFile(m_dir, QStringLiteral("slow.skytrace.json"), projectJson(truth));
        struct Gate
        {
            std::mutex mutex;
            std::condition_variable cv;
            bool open = false;
            bool held = false;
            void release()
            {
                std::lock_guard lock(mutex);
                open = true;
                cv.notify_all();
            }
        };
        auto gate = std::make_shared<Gate>();
        LoadTask::setStageHookForTesting([gate](const QString &stage) {
            if (!stage.contains(QStringLiteral("slow_truth.csv")))
                return;
            std::unique_lock lock(gate->mutex);
            gate->held = true;
            gate->cv.wait_for(lock, std::chrono::seconds(30), [&] { return gate->open; });
        });
        // However the test ends, the worker must not stay held (the window's destructor joins it).
        struct Release
        {
            std::shared_ptr<Gate> gate;
            ~Release()
            {
                gate->release();
                LoadTask::setStageHookForTesting({});
            }
        };
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY2(window.openProject(demoProject(), true), qPrintable(window.lastError()));
        Document *document = window.document();
        const Snapshot before(*document);
        Release release { gate };

        // Dropping a project file on the window opens it in the background.
        dropFile(&window, slow);
        QVERIFY(document->isLoading());
        const auto dialog
            = [&window] { return window.findChild<QProgressDialog *>(QStringLiteral("loadProgressDialog")); };
        QVERIFY(dialog());
        QVERIFY(!dialog()->isVisible()); // not before its time: short loads never flash it
        // It is due after 400 ms (QProgressDialog's show timer, a child of the dialog).
        bool showTimer = false;
        for (const QTimer *timer : dialog()->findChildren<QTimer *>())
            showTimer = showTimer || (timer->isActive() && timer->interval() == LoadProgress::kShowAfterMs);
        QVERIFY(showTimer);
        QTRY_VERIFY_WITH_TIMEOUT(dialog() && dialog()->isVisible(), 10000);
        QVERIFY(dialog()->windowModality() == Qt::WindowModal);
        QTRY_VERIFY_WITH_TIMEOUT(
            dialog()->labelText().contains(QStringLiteral("Reading slow_truth.csv")), 10000);
        QVERIFY2(dialog()->labelText().contains(QStringLiteral("Loading slow.skytrace.json")),
            qPrintable(dialog()->labelText()));

        QPushButton *cancel = dialog()->findChild<QPushButton *>();
        QVERIFY(cancel);
        QCOMPARE(cancel->text(), QStringLiteral("Cancel"));
        QTest::mouseClick(cancel, Qt::LeftButton);
        QVERIFY(!document->isLoading());
        QTRY_VERIFY(!dialog());
        QVERIFY(before.unchangedIn(*document));
        QVERIFY(window.lastError().isEmpty()); // a cancel is not an error
        QCOMPARE(window.windowTitle(), QStringLiteral("demo[*] — Skytrace"));

        // Let the worker go on; the task then ends without touching the document.
        QVERIFY(gate->held);
        gate->release();
        QTRY_VERIFY_WITH_TIMEOUT(document->findChildren<LoadTask *>().isEmpty(), 10000);
        QVERIFY(before.unchangedIn(*document));

        // The same window opens a project in the background and shows a failure as before.
        dropFile(&window, m_broken);
        QTRY_VERIFY_WITH_TIMEOUT(!window.lastError().isEmpty(), 30000);
        QVERIFY2(
            window.lastError().contains(QStringLiteral("broken_truth.csv")), qPrintable(window.lastError()));
        QVERIFY(before.unchangedIn(*document));
        QTRY_VERIFY(!dialog());
    }
};

QTEST_MAIN(TestLoadProgress)
#include "tst_loadprogress.moc"
