// The status bar's summary says when an alignment edit could not be applied (prepareData() failed:
// the alignment pairs nothing), with the reason in its tooltip, and stops saying it after undo
// (issue #12). The document side is in tests/document/tst_valuecommands.cpp.

#include "document/document.h"
#include "document/valuecommands.h"
#include "panels/statussummary.h"

#include <QStandardPaths>
#include <QUndoStack>
#include <QtTest>

using namespace skytrace;

class TestStatusSummary : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setApplicationName(QStringLiteral("skytrace-tst-statussummary"));
    }

    void anAlignmentThatPairsNothingIsShown()
    {
        Document document;
        document.setSyncBudgetMs(1e9); // every rerun on this thread
        QVERIFY(document.open(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json")));
        StatusSummary summary(&document);
        QVERIFY(!summary.text().contains(QStringLiteral("⚠")));
        AlignmentSettings none = document.project().alignment;
        none.offsetS = 86400.0; // a day late: no estimate overlaps the truth
        document.undoStack()->push(new SetAlignmentCommand(&document, none));
        QVERIFY(document.preparationProblem());
        QVERIFY2(
            summary.text().startsWith(QStringLiteral("⚠ alignment not applied")), qPrintable(summary.text()));
        QVERIFY(summary.toolTip().contains(document.preparationProblem()->message));
        document.undoStack()->undo();
        QVERIFY(!summary.text().contains(QStringLiteral("⚠")));
    }
};

QTEST_MAIN(TestStatusSummary)
#include "tst_statussummary.moc"
