// Document on the demo experiment (copied to a temporary folder), without widgets: an edit pushes
// one undo command and a rerun publishes a new run with the edited value (on this thread and through
// the rerun worker), undo restores the previous value in a newer run, and a background result that a
// newer edit has overtaken is dropped — only the newest edit's run is ever published. The basemap is
// read by a background job, not by the edit that sets it, and shared by the runs after it.

#include "document/document.h"
#include "document/loadtask.h"
#include "document/moveboundarycommand.h"
#include "document/splitsegmentcommand.h"
#include "document/valuecommands.h"

#include "demofiles.h"
#include "geotiff.h"

#include <QFile>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <memory>

using namespace skytrace;

class TestDocument : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_project;
    std::unique_ptr<Document> m_document;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        m_project = test::copyDemo(m_dir);
        QVERIFY(!m_project.isEmpty());
    }

    void init()
    {
        m_document = std::make_unique<Document>();
        const Status opened = m_document->open(m_project);
        QVERIFY2(opened, opened ? "" : qPrintable(opened.error().toString()));
        QVERIFY(m_document->hasProject());
        QVERIFY(m_document->run()->result.paired > 0);
        QCOMPARE(m_document->undoStack()->count(), 0);
        QVERIFY(!m_document->isModified());
    }

    void cleanup() { m_document.reset(); }

    void anEditIsOneCommandAndANewRun()
    {
        m_document->setSyncBudgetMs(1e9); // on this thread
        const auto before = m_document->run();
        const double start = m_document->project().maxErrorM;
        QVERIFY(start != 20.0);
        QSignalSpy updated(m_document.get(), &Document::analysisUpdated);
        m_document->undoStack()->push(new SetMaxErrorCommand(m_document.get(), 20.0));
        QCOMPARE(m_document->undoStack()->count(), 1);
        QVERIFY(m_document->isModified());
        QCOMPARE(updated.count(), 1);
        const auto edited = m_document->run();
        QVERIFY(edited != before);
        QCOMPARE(edited->project.maxErrorM, 20.0);
        QCOMPARE(edited->result.maxErrorM, 20.0);
        // A parameter edit reruns analyze() only: the inputs are shared with the previous run.
        QCOMPARE(edited->experiment, before->experiment);
        QCOMPARE(edited->data, before->data);
        // A lower threshold cleans away more points.
        QVERIFY(edited->result.cleanedAway > before->result.cleanedAway);

        m_document->undoStack()->undo();
        QCOMPARE(updated.count(), 2);
        QCOMPARE(m_document->project().maxErrorM, start);
        QVERIFY(m_document->run() != edited);
        QCOMPARE(m_document->run()->result.maxErrorM, start);
        QCOMPARE(m_document->run()->result.cleanedAway, before->result.cleanedAway);
        QVERIFY(!m_document->isModified());
    }

    void aBackgroundRerunPublishesLater()
    {
        m_document->setSyncBudgetMs(-1.0); // every rerun goes to the worker
        const auto before = m_document->run();
        QSignalSpy updated(m_document.get(), &Document::analysisUpdated);
        m_document->undoStack()->push(new SetMaxErrorCommand(m_document.get(), 20.0));
        QCOMPARE(m_document->project().maxErrorM, 20.0);
        QVERIFY(m_document->isRerunPending());
        QCOMPARE(m_document->run(), before); // the run lags the project until the worker is done
        QCOMPARE(updated.count(), 0);
        QVERIFY(m_document->waitForRerun());
        QCOMPARE(updated.count(), 1);
        QCOMPARE(m_document->run()->result.maxErrorM, 20.0);

        m_document->undoStack()->undo();
        QVERIFY(m_document->waitForRerun());
        QCOMPARE(updated.count(), 2);
        QCOMPARE(m_document->run()->result.maxErrorM, before->result.maxErrorM);
        QCOMPARE(m_document->run()->result.cleanedAway, before->result.cleanedAway);
    }

    // Three edits before the event loop runs: the first one's job starts, the second waits and is
    // replaced by the third. The first result comes back overtaken (its generation is not the newest)
    // and is dropped; only the third edit's run is published.
    void anOvertakenResultIsDropped()
    {
        m_document->setSyncBudgetMs(-1.0);
        QList<double> published;
        connect(m_document.get(), &Document::analysisUpdated, this,
            [&] { published << m_document->run()->result.maxErrorM; });
        QSignalSpy reruns(m_document.get(), &Document::rerunFinished);
        QUndoStack *stack = m_document->undoStack();
        // Consecutive threshold edits merge into one undo step, but each one is an edit (a rerun).
        for (const double v : { 50.0, 45.0, 40.0 })
            stack->push(new SetMaxErrorCommand(m_document.get(), v));
        QCOMPARE(stack->count(), 1);
        QVERIFY(m_document->waitForRerun());
        QTest::qWait(50); // anything still on its way would arrive now
        QCOMPARE(published, QList<double> { 40.0 });
        QCOMPARE(reruns.count(), 1);
        QCOMPARE(m_document->run()->project.maxErrorM, 40.0);
    }

    // Setting a basemap does not read it: the edit's run has none, the background job's run has it
    // (with the opacity applied), and the runs after that share it until the file, frame or opacity
    // change. Removing it is at once. The newest of two quick edits wins.
    void theBasemapIsReadInTheBackground()
    {
        const GeoPoint origin = m_document->run()->data->frame->origin();
        test::TestRaster raster;
        raster.crs = QStringLiteral("EPSG:4326");
        raster.geoTransform = { origin.lon - 0.004, 4e-5, 0.0, origin.lat + 0.003, 0.0, -4e-5 };
        const QString tif = m_dir.filePath(QStringLiteral("ortho.tif"));
        QVERIFY(test::writeGeoTiff(tif, raster));
        const quint64 loaded = m_document->runStages()[Stage::Basemap];

        m_document->undoStack()->push(new SetBasemapCommand(m_document.get(), BasemapSpec { tif, 0.5 }));
        QVERIFY(!m_document->run()->basemap); // the edit's own run has not read it
        QCOMPARE(m_document->basemapLoading(), tif);
        QVERIFY(m_document->isRerunPending());
        QVERIFY(m_document->waitForRerun());
        const auto basemap = m_document->run()->basemap;
        QVERIFY(basemap);
        QVERIFY2(!basemap->error, basemap->error ? qPrintable(basemap->error->toString()) : "");
        QVERIFY(basemap->map.width > 0 && basemap->map.height > 0);
        QCOMPARE(int(basemap->map.pixel(basemap->map.width / 2, basemap->map.height / 2) >> 24), 128);
        QVERIFY(m_document->runStages()[Stage::Basemap] != loaded);

        // A q edit shares the one already read.
        const quint64 withMap = m_document->runStages()[Stage::Basemap];
        m_document->undoStack()->push(new SetMaxErrorCommand(m_document.get(), 45.0));
        QVERIFY(m_document->waitForRerun());
        QCOMPARE(m_document->run()->basemap, basemap);
        QCOMPARE(m_document->runStages()[Stage::Basemap], withMap);

        // Two quick edits (other opacities): the last one's basemap is the one published.
        m_document->undoStack()->push(new SetBasemapCommand(m_document.get(), BasemapSpec { tif, 0.2 }));
        m_document->undoStack()->push(new SetBasemapCommand(m_document.get(), BasemapSpec { tif, 1.0 }));
        QVERIFY(m_document->waitForRerun());
        QVERIFY(m_document->run()->basemap && m_document->run()->basemap != basemap);
        const Basemap &opaque = m_document->run()->basemap->map;
        QCOMPARE(int(opaque.pixel(opaque.width / 2, opaque.height / 2) >> 24), 255);

        // Removed: nothing to read (the edit's rerun may still go to the worker on a slow build).
        m_document->undoStack()->push(new SetBasemapCommand(m_document.get(), std::nullopt));
        QVERIFY(m_document->basemapLoading().isEmpty());
        QVERIFY(m_document->waitForRerun());
        QVERIFY(!m_document->run()->basemap);

        // One that cannot be read is one with an error that names the file, not a failed edit.
        const QString missing = m_dir.filePath(QStringLiteral("missing.tif"));
        m_document->undoStack()->push(new SetBasemapCommand(m_document.get(), BasemapSpec { missing, 0.8 }));
        QVERIFY(m_document->waitForRerun());
        QVERIFY(m_document->run()->basemap && m_document->run()->basemap->error);
        QVERIFY(m_document->run()->basemap->error->toString().contains(QStringLiteral("missing.tif")));

        // Gone with a job still running: nothing arrives at a destroyed document.
        m_document->undoStack()->push(new SetBasemapCommand(m_document.get(), BasemapSpec { tif, 0.7 }));
        QVERIFY(m_document->isRerunPending());
        m_document.reset();
    }

    // A load that fails (here: prepareData() pairs nothing) leaves the document as it was, and the
    // failure is an Error, not silence.
    void aFailedLoadChangesNothing()
    {
        const auto before = m_document->run();
        QJsonObject json = test::demoJson();
        QJsonObject alignment = json[QStringLiteral("alignment")].toObject();
        alignment[QStringLiteral("offset_s")] = 86400; // a day late: no estimate overlaps the truth
        json[QStringLiteral("alignment")] = alignment;
        const QString path = test::writeProject(m_dir, QStringLiteral("late.skytrace.json"), json);
        QVERIFY(!path.isEmpty());
        const Status opened = m_document->open(path);
        QVERIFY(!opened);
        QVERIFY(!opened.error().message.isEmpty());
        QCOMPARE(m_document->run(), before);
        QCOMPARE(m_document->filePath(), m_project);
    }

    // A new experiment from the import dialog starts as one CV segment over the whole flight, made by
    // the document as one undo step (issue #30: the rule was in MainWindow and bypassed undo); opening
    // a project keeps what it has, and an experiment that has segments gets none added.
    void anImportStartsAsOneUndoableSegment()
    {
        Expected<Project> project = loadProject(m_project);
        QVERIFY(project);
        project->segments.clear();
        project->filePath.clear();
        LoadTask *task = m_document->importAsync(*project);
        QSignalSpy succeeded(task, &LoadTask::succeeded);
        QTRY_COMPARE_WITH_TIMEOUT(succeeded.count(), 1, 30000);
        QVERIFY(m_document->waitForRerun());
        QCOMPARE(int(m_document->project().segments.size()), 1);
        const Segment &whole = m_document->project().segments.front();
        QCOMPARE(whole.name, QStringLiteral("S1"));
        QCOMPARE(whole.model, SegmentModel(MotionModel::CV));
        QCOMPARE(whole.startS, 0.0);
        QCOMPARE(whole.endS, m_document->preparedData()->truthT.back());
        QCOMPARE(m_document->undoStack()->count(), 1);
        QCOMPARE(m_document->undoStack()->undoText(), QStringLiteral("Whole flight as S1"));
        QVERIFY(m_document->isModified());
        m_document->undoStack()->undo();
        QVERIFY(m_document->project().segments.empty());
        QVERIFY(m_document->addWholeFlightSegment()); // again, by hand
        QVERIFY(m_document->waitForRerun());
        QCOMPARE(int(m_document->project().segments.size()), 1);
        // With segments: nothing added.
        QVERIFY(!m_document->addWholeFlightSegment());
        QCOMPARE(int(m_document->project().segments.size()), 1);
    }

    // A dragged boundary and a split keep the 1 ms gap as the decimal it is, in memory and in the
    // saved file: 49.599 and 74.599, not 49.599000000000004 (48.5 − 48.499 is 0.000999999999997669)
    // and 74.59899999999999 (issue #28 item 7).
    void boundariesAreTheirDecimals()
    {
        m_document->setSyncBudgetMs(1e9);
        const auto index = [this](const QString &name) {
            const auto &segments = m_document->project().segments;
            for (std::size_t i = 0; i < segments.size(); ++i)
                if (segments[i].name == name)
                    return int(i);
            return -1;
        };
        const int s2 = index(QStringLiteral("S2")), s3 = index(QStringLiteral("S3"));
        QVERIFY(s2 > 0 && s3 > 0);
        QCOMPARE(m_document->project().segments[std::size_t(s2 - 1)].endS, 48.499);
        QCOMPARE(m_document->project().segments[std::size_t(s2)].startS, 48.5);
        QVERIFY(49.6 - (48.5 - 48.499) != 49.599); // what the arithmetic alone gives
        QVERIFY(74.6 - 0.001 != 74.599);

        m_document->undoStack()->push(new MoveBoundaryCommand(m_document.get(), s2, 49.6, 1));
        QCOMPARE(m_document->project().segments[std::size_t(s2)].startS, 49.6);
        QCOMPARE(m_document->project().segments[std::size_t(s2 - 1)].endS, 49.599);
        m_document->undoStack()->push(new SplitSegmentCommand(m_document.get(), s3, 74.6));
        QCOMPARE(m_document->project().segments[std::size_t(s3)].endS, 74.599);
        QCOMPARE(m_document->project().segments[std::size_t(s3 + 1)].startS, 74.6);

        const QString path = m_dir.filePath(QStringLiteral("dragged.skytrace.json"));
        QVERIFY(m_document->saveAs(path));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray text = file.readAll();
        for (const char *expected :
            { "\"end_s\": 49.599,", "\"start_s\": 49.6\n", "\"end_s\": 74.599,", "\"start_s\": 74.6\n" })
            QVERIFY2(text.contains(expected), expected);
        QVERIFY2(!text.contains("0000000") && !text.contains("9999999"), text.constData()); // no noise
        Document reopened;
        QVERIFY(reopened.open(path));
        QCOMPARE(reopened.project().segments[std::size_t(s2 - 1)].endS, 49.599);
        QCOMPARE(reopened.project().segments[std::size_t(s3)].endS, 74.599);
    }
};

QTEST_GUILESS_MAIN(TestDocument)
#include "tst_document.moc"
