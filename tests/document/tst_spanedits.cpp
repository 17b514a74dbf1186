// The span edits of document/spanedits.h on the demo experiment, without widgets: splitting at a
// span's ends and setting a model over it are one undo step each, make the splits that are possible
// and change exactly the segments inside; nothing to do pushes nothing.

#include "document/document.h"
#include "document/spanedits.h"

#include "demofiles.h"

#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <memory>

using namespace skytrace;

class TestSpanEdits : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_project;
    std::unique_ptr<Document> m_document;

    const std::vector<Segment> &segments() const { return m_document->project().segments; }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_project = test::copyDemo(m_dir);
        QVERIFY(!m_project.isEmpty());
    }

    void init()
    {
        m_document = std::make_unique<Document>();
        m_document->setSyncBudgetMs(1e9);
        QVERIFY(m_document->open(m_project));
    }

    void cleanup() { m_document.reset(); }

    void splitAtBothEndsIsOneStep()
    {
        const std::vector<Segment> before = segments();
        // Inside the first filtered segment S1, well away from its boundaries.
        const auto s1 = std::find_if(
            before.begin(), before.end(), [](const Segment &s) { return s.name == QLatin1String("S1"); });
        QVERIFY(s1 != before.end());
        const double a = s1->startS + 0.3 * (s1->endS - s1->startS);
        const double b = s1->startS + 0.7 * (s1->endS - s1->startS);
        QCOMPARE(possibleSpanSplits(before, a, b), 2);
        QCOMPARE(splitAtSpanEnds(m_document.get(), a, b), 2);
        QCOMPARE(segments().size(), before.size() + 2);
        QCOMPARE(m_document->undoStack()->count(), 1);
        int inside = 0;
        for (const Segment &s : segments())
            inside += insideSpan(s, a, b) ? 1 : 0;
        QCOMPARE(inside, 1);
        m_document->undoStack()->undo();
        QCOMPARE(segments(), before);
        // Ends outside every segment's interior: nothing pushed.
        QCOMPARE(splitAtSpanEnds(m_document.get(), s1->startS, s1->startS + 0.1), 0);
        QCOMPARE(m_document->undoStack()->index(), 0);
    }

    void setModelOverASpan()
    {
        const std::vector<Segment> before = segments();
        const double a = before[2].startS + 0.5 * (before[2].endS - before[2].startS);
        const double b = before[4].startS + 0.5 * (before[4].endS - before[4].startS);
        const int changed = setModelForSpan(m_document.get(), a, b, MotionModel::CA);
        QVERIFY(changed >= 1);
        QCOMPARE(m_document->undoStack()->count(), 1);
        QVERIFY(m_document->undoStack()->undoText().contains(QStringLiteral("CA")));
        // Everything inside is CA now; everything outside kept its model.
        for (const Segment &s : segments()) {
            if (insideSpan(s, a, b))
                QCOMPARE(s.model, SegmentModel(MotionModel::CA));
        }
        QCOMPARE(segments().front().model, before.front().model);
        QCOMPARE(segments().back().model, before.back().model);
        // Again: nothing left to change, nothing pushed.
        QCOMPARE(setModelForSpan(m_document.get(), a, b, MotionModel::CA), -1);
        QCOMPARE(m_document->undoStack()->count(), 1);
        m_document->undoStack()->undo();
        QCOMPARE(segments(), before);
    }
};

QTEST_MAIN(TestSpanEdits)
#include "tst_spanedits.moc"
