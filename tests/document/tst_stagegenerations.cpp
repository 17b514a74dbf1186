// Typed change events (issue #12): every undo command's redo and undo bump the generation of exactly
// the stage it changes (a q edit the segment noise, a moved boundary the segmentation, the threshold,
// the alignment the data, …) and no other; the run the document publishes carries the generations
// the project has then, on the synchronous and on the background path; a newly loaded experiment
// gets numbers no earlier run had.

#include "demofiles.h"
#include "document/document.h"
#include "document/editsegmentcommand.h"
#include "document/removesegmentcommand.h"
#include "document/splitsegmentcommand.h"
#include "document/stagegenerations.h"
#include "document/valuecommands.h"
#include "projecthelpers.h"

#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <functional>

using namespace skytrace;

Q_DECLARE_METATYPE(skytrace::Stage)

namespace {

// The stages whose generation differs between two snapshots.
QList<Stage> changedStages(const StageGenerations &a, const StageGenerations &b)
{
    QList<Stage> changed;
    for (int s = 0; s < kStageCount; ++s)
        if (a[Stage(s)] != b[Stage(s)])
            changed << Stage(s);
    return changed;
}

using MakeCommand = std::function<QUndoCommand *(Document *)>;

} // namespace

Q_DECLARE_METATYPE(MakeCommand)

class TestStageGenerations : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_project;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_project = test::copyDemo(m_dir);
        QVERIFY(!m_project.isEmpty());
    }

    void eachCommandBumpsItsStage_data()
    {
        QTest::addColumn<MakeCommand>("make");
        QTest::addColumn<Stage>("stage");
        QTest::newRow("q") << MakeCommand([](Document *d) {
            const int i = test::firstFilteredSegment(d->project());
            Segment s = d->project().segments[std::size_t(i)];
            s.q = ProcessNoise { 3.0, 3.0, 0.1 };
            return new EditSegmentCommand(d, i, s, QStringLiteral("q"));
        }) << Stage::SegmentNoise;
        QTest::newRow("r") << MakeCommand([](Document *d) {
            const int i = test::firstFilteredSegment(d->project());
            Segment s = d->project().segments[std::size_t(i)];
            s.r = MeasurementNoise { 40.0, 40.0 };
            return new EditSegmentCommand(d, i, s, QStringLiteral("r"));
        }) << Stage::SegmentNoise;
        QTest::newRow("model") << MakeCommand([](Document *d) {
            const int i = test::firstFilteredSegment(d->project());
            Segment s = d->project().segments[std::size_t(i)];
            s.model = s.model == SegmentModel(MotionModel::CA) ? MotionModel::CV : MotionModel::CA;
            return new EditSegmentCommand(d, i, s, QStringLiteral("model"));
        }) << Stage::Segments;
        QTest::newRow("rename") << MakeCommand([](Document *d) {
            Segment s = d->project().segments[0];
            s.name = QStringLiteral("renamed");
            return new EditSegmentCommand(d, 0, s, QStringLiteral("name"));
        }) << Stage::Segments;
        QTest::newRow("split") << MakeCommand([](Document *d) {
            const Segment &s = d->project().segments[0];
            return new SplitSegmentCommand(d, 0, 0.5 * (s.startS + s.endS));
        }) << Stage::Segments;
        QTest::newRow("remove") << MakeCommand([](Document *d) {
            return new RemoveSegmentCommand(d, int(d->project().segments.size()) - 1);
        }) << Stage::Segments;
        QTest::newRow("max error") << MakeCommand([](Document *d) {
            return new SetMaxErrorCommand(d, d->project().maxErrorM * 0.8);
        }) << Stage::MaxError;
        QTest::newRow("alignment") << MakeCommand([](Document *d) {
            AlignmentSettings a = d->project().alignment;
            a.offsetS += 0.2;
            return new SetAlignmentCommand(d, a);
        }) << Stage::Data;
        QTest::newRow("filter") << MakeCommand([](Document *d) {
            FilterConfig f = d->project().filter;
            f.smoother = !f.smoother;
            return new SetFilterConfigCommand(d, f, QStringLiteral("smoother"));
        }) << Stage::Filter;
        QTest::newRow("basemap") << MakeCommand([](Document *d) {
            BasemapSpec spec;
            spec.path = QStringLiteral("/nonexistent/basemap.tif");
            return new SetBasemapCommand(d, spec);
        }) << Stage::Basemap;
    }

    void eachCommandBumpsItsStage()
    {
        QFETCH(MakeCommand, make);
        QFETCH(Stage, stage);
        Document document;
        QVERIFY(document.open(m_project));
        const StageGenerations loaded = document.runStages();

        document.undoStack()->push(make(&document));
        QVERIFY(document.waitForRerun());
        const StageGenerations done = document.runStages();
        QCOMPARE(changedStages(loaded, done), QList<Stage> { stage });

        // Undo is a change of that stage too: a new number, never the old one back.
        document.undoStack()->undo();
        QVERIFY(document.waitForRerun());
        const StageGenerations undone = document.runStages();
        QCOMPARE(changedStages(done, undone), QList<Stage> { stage });
        QVERIFY(undone[stage] != loaded[stage]);
    }

    void theBackgroundRunCarriesTheStagesOfItsRequest()
    {
        Document document;
        QVERIFY(document.open(m_project));
        document.setSyncBudgetMs(-1.0); // every rerun on the worker
        const StageGenerations loaded = document.runStages();
        const int i = test::firstFilteredSegment(document.project());
        Segment s = document.project().segments[std::size_t(i)];
        s.q = ProcessNoise { 5.0, 5.0, 0.1 };
        document.undoStack()->push(new EditSegmentCommand(&document, i, s, QStringLiteral("q")));
        // Until the worker's run is published, the document's run and its stages are the old ones.
        QVERIFY(document.isRerunPending());
        QCOMPARE(document.runStages(), loaded);
        QVERIFY(document.waitForRerun());
        QCOMPARE(changedStages(loaded, document.runStages()), QList<Stage> { Stage::SegmentNoise });
        QCOMPARE(document.run()->project.segments[std::size_t(i)].q->qx, 5.0);
    }

    void aLoadGetsNewNumbersForEveryStage()
    {
        Document document;
        QVERIFY(document.open(m_project));
        const StageGenerations first = document.runStages();
        QVERIFY(document.open(m_project)); // the same file again: still another experiment
        const StageGenerations second = document.runStages();
        QCOMPARE(changedStages(first, second).size(), kStageCount);
        Document other;
        QVERIFY(other.open(m_project));
        QCOMPARE(changedStages(second, other.runStages()).size(), kStageCount);
    }
};

QTEST_GUILESS_MAIN(TestStageGenerations)
#include "tst_stagegenerations.moc"
