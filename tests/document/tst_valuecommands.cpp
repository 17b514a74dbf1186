// The value-change undo template (document/valuecommands.h) on a real document: undo and redo set
// the value through the document (and rerun), consecutive edits with one merge key are one step,
// edits with different keys or NoMerge stay separate, an edit brought back to its start leaves no
// step, and two kinds of value never merge into each other.

#include "document/document.h"
#include "document/valuecommands.h"

#include <QSignalSpy>
#include <QStandardPaths>
#include <QUndoStack>
#include <QtTest>

using namespace skytrace;

namespace {

const QString kDemo = QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json");

AlignmentSettings withOffset(const Document &document, double offsetS)
{
    AlignmentSettings a = document.project().alignment;
    a.offsetS = offsetS;
    return a;
}

} // namespace

class TestValueCommands : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setApplicationName(QStringLiteral("skytrace-tst-valuecommands"));
    }

    void init()
    {
        m_document = std::make_unique<Document>();
        m_document->setSyncBudgetMs(1e9); // every rerun on this thread (a slow build would defer it)
        QVERIFY(m_document->open(kDemo));
        QCOMPARE(m_document->undoStack()->count(), 0);
    }

    void cleanup() { m_document.reset(); }

    void consecutiveEditsOfOneFieldAreOneStep()
    {
        QUndoStack *stack = m_document->undoStack();
        const double start = m_document->project().maxErrorM;
        for (const double v : { 50.0, 45.0, 40.0 })
            stack->push(new SetMaxErrorCommand(m_document.get(), v));
        QCOMPARE(stack->count(), 1);
        QCOMPARE(m_document->project().maxErrorM, 40.0);
        QCOMPARE(m_document->run()->result.maxErrorM, 40.0); // the document reran
        stack->undo();
        QCOMPARE(m_document->project().maxErrorM, start);
        QCOMPARE(m_document->run()->result.maxErrorM, start);
        stack->redo();
        QCOMPARE(m_document->project().maxErrorM, 40.0);
    }

    void anEditBackToItsStartLeavesNoStep()
    {
        QUndoStack *stack = m_document->undoStack();
        const double start = m_document->project().maxErrorM;
        stack->push(new SetMaxErrorCommand(m_document.get(), start + 5));
        stack->push(new SetMaxErrorCommand(m_document.get(), start));
        QCOMPARE(stack->count(), 0);
        QCOMPARE(m_document->project().maxErrorM, start);
    }

    void mergeKeysKeepFieldsApart()
    {
        QUndoStack *stack = m_document->undoStack();
        constexpr int OffsetKey = 1, OtherKey = 2;
        stack->push(new SetAlignmentCommand(m_document.get(), withOffset(*m_document, 0.1), OffsetKey));
        stack->push(new SetAlignmentCommand(m_document.get(), withOffset(*m_document, 0.2), OffsetKey));
        QCOMPARE(stack->count(), 1);
        AlignmentSettings tolerance = m_document->project().alignment;
        tolerance.toleranceS = 0.7;
        stack->push(new SetAlignmentCommand(m_document.get(), tolerance, OtherKey));
        QCOMPARE(stack->count(), 2);
        // NoMerge (a button, not a spin box): always its own step.
        stack->push(new SetAlignmentCommand(m_document.get(), withOffset(*m_document, 0.3)));
        stack->push(new SetAlignmentCommand(m_document.get(), withOffset(*m_document, 0.4)));
        QCOMPARE(stack->count(), 4);
        QCOMPARE(m_document->project().alignment.offsetS, 0.4);
        stack->setIndex(1);
        QCOMPARE(m_document->project().alignment.offsetS, 0.2);
        QCOMPARE(m_document->project().alignment.toleranceS, withOffset(*m_document, 0).toleranceS);
        stack->setIndex(0);
        QCOMPARE(m_document->project().alignment.offsetS, 0.0);
    }

    void twoKindsNeverMerge()
    {
        QUndoStack *stack = m_document->undoStack();
        FilterConfig filter = m_document->project().filter;
        filter.smoother = true;
        stack->push(new SetMaxErrorCommand(m_document.get(), 50.0));
        stack->push(new SetFilterConfigCommand(m_document.get(), filter, QStringLiteral("smoother"), 0));
        stack->push(new SetMaxErrorCommand(m_document.get(), 45.0));
        QCOMPARE(stack->count(), 3);
        QCOMPARE(stack->command(1)->id(), int(SetFilterConfigCommandId));
        QCOMPARE(stack->command(0)->id(), int(SetMaxErrorCommandId));
        stack->undo();
        stack->undo();
        QVERIFY(!m_document->project().filter.smoother);
        QCOMPARE(m_document->project().maxErrorM, 50.0);
    }

    void basemapSetAndRemoved()
    {
        QUndoStack *stack = m_document->undoStack();
        QVERIFY(!m_document->project().basemap);
        BasemapSpec spec;
        spec.path = QStringLiteral("/nonexistent/map.tif");
        stack->push(new SetBasemapCommand(m_document.get(), spec));
        QCOMPARE(stack->text(0), QStringLiteral("Set basemap"));
        QVERIFY(m_document->project().basemap);
        stack->push(new SetBasemapCommand(m_document.get(), std::nullopt));
        QCOMPARE(stack->count(), 2); // never merges
        QCOMPARE(stack->text(1), QStringLiteral("Remove basemap"));
        stack->undo();
        QCOMPARE(m_document->project().basemap->path, spec.path);
    }

    // An alignment that pairs nothing cannot be applied (prepareData() fails): the run keeps the
    // previous pairing, and the document says so — preparationProblem() and its signal, which the
    // status bar shows (tests/widgets/tst_statussummary.cpp) — instead of showing the old numbers
    // under the new settings (issue #12: "an alignment edit that fails keeps the old pairing
    // silently"). Undo clears it.
    void anAlignmentThatPairsNothingIsSaid()
    {
        QSignalSpy changed(m_document.get(), &Document::preparationProblemChanged);
        const int paired = m_document->run()->result.paired;
        QVERIFY(paired > 0);
        QVERIFY(!m_document->preparationProblem());
        AlignmentSettings none = m_document->project().alignment;
        none.offsetS = 86400.0; // a day late: no estimate overlaps the truth
        m_document->undoStack()->push(new SetAlignmentCommand(m_document.get(), none));
        QVERIFY(m_document->preparationProblem());
        QVERIFY(!m_document->preparationProblem()->message.isEmpty());
        QCOMPARE(changed.count(), 1);
        QCOMPARE(m_document->run()->result.paired, paired); // the previous pairing, still shown
        m_document->undoStack()->undo();
        QVERIFY(!m_document->preparationProblem());
        QCOMPARE(changed.count(), 2);
    }

private:
    std::unique_ptr<Document> m_document;
};

QTEST_GUILESS_MAIN(TestValueCommands)
#include "tst_valuecommands.moc"
