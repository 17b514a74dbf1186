// The strategy comparison (analysis/strategies, export/strategytables) on the demo: every strategy
// is measured over the same points, and those are exactly the clean points that lie in a filtered
// segment of the manual, the truth-based and the RF-based segmentation (recomputed here from the
// segmentations, not from the runs' outputs); the paper's row is the EKF clean over them; the
// gating row's glitch precision and recall are those of an independent gated analysis; the RF-only
// strategy takes nothing from the truth (its segments, q and r do not change when the truth is
// moved); the CSV, Markdown and LaTeX tables hold the rows, and the LaTeX compiles.

#include "analysis/analysisrun.h"
#include "analysis/autosegmenter.h"
#include "analysis/rfsegmenter.h"
#include "analysis/strategies.h"
#include "export/strategytables.h"

#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace skytrace;

namespace {

bool inFilteredSegment(const std::vector<Segment> &segments, double t)
{
    for (const Segment &s : segments)
        if (s.contains(t))
            return s.model != SegmentModel::Excluded;
    return false;
}

const StrategyRow &row(const StrategyComparison &c, Strategy s)
{
    for (const StrategyRow &r : c.rows)
        if (r.strategy == s)
            return r;
    qFatal("strategy missing");
}

} // namespace

class TestStrategies : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        auto project = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
        QVERIFY(project);
        auto run = runAnalysis(*project);
        QVERIFY(run);
        m_project = *project;
        m_run = std::make_shared<AnalysisRun>(std::move(*run));
        m_comparison = compareStrategies(*m_run->data, m_project);
        for (const StrategyRow &r : m_comparison.rows)
            qInfo("%-50s n %d mean %.3f p90 %.3f max %.3f segments %d precision %s recall %s",
                qPrintable(strategyLabel(r.strategy)), r.stats.n, r.stats.mean, r.stats.p90, r.stats.max,
                r.segments, r.glitchPrecision ? qPrintable(QString::number(*r.glitchPrecision, 'f', 3)) : "-",
                r.glitchRecall ? qPrintable(QString::number(*r.glitchRecall, 'f', 3)) : "-");
    }

    void everyStrategyOverTheSamePoints()
    {
        const StrategyComparison &c = m_comparison;
        QCOMPARE(int(c.rows.size()), int(strategies().size()));
        QVERIFY(c.common > 0);
        const std::vector<Segment> truthSegments = autoSegment(
            m_run->data->truthT, m_run->data->truthX, m_run->data->truthY, m_project.segmentation.settings);
        const std::vector<Segment> rfSegments
            = autoSegmentFromRf(rfMeasurements(*m_run->data), m_project.segmentation.rf).segments;
        int common = 0;
        std::vector<double> paperErrors;
        for (const PointResult &p : m_run->result.points) {
            if (p.clean && inFilteredSegment(m_project.segments, p.tS)
                && inFilteredSegment(truthSegments, p.tS) && inFilteredSegment(rfSegments, p.tS)) {
                ++common;
                paperErrors.push_back(p.error(Estimator::EkfClean));
            }
        }
        QCOMPARE(c.common, common);
        QCOMPARE(c.paired, int(m_run->result.points.size()));
        for (const StrategyRow &r : c.rows) {
            QCOMPARE(r.stats.n, common);
            QVERIFY2(r.problem.isEmpty(), qPrintable(r.problem));
            QVERIFY(std::isfinite(r.stats.mean) && r.stats.mean > 0 && r.stats.p90 <= r.stats.max);
        }
        const ErrorStatistics paper = computeErrorStatistics(paperErrors);
        QCOMPARE(row(c, Strategy::Paper).stats.mean, paper.mean);
        QCOMPARE(row(c, Strategy::Paper).stats.max, paper.max);
        // The strategies are different runs: not all the same numbers.
        QVERIFY(row(c, Strategy::Imm).stats.mean != paper.mean);
        QVERIFY(row(c, Strategy::AutoRf).stats.mean != paper.mean);
    }

    void gatingPrecisionAndRecallAgainstTheOracle()
    {
        Project gated = m_project;
        gated.filter.gating.enabled = true;
        const AnalysisResult r = analyze(*m_run->data, gated);
        int tp = 0, rejected = 0, glitches = 0;
        for (const PointResult &p : r.points) {
            if (!inFilteredSegment(m_project.segments, p.tS))
                continue;
            rejected += p.gated;
            glitches += !p.clean;
            tp += p.gated && !p.clean;
        }
        QVERIFY(glitches > 0 && rejected > 0);
        const StrategyRow &g = row(m_comparison, Strategy::Gating);
        QVERIFY(g.glitchPrecision && g.glitchRecall);
        QCOMPARE(*g.glitchPrecision, double(tp) / rejected);
        QCOMPARE(*g.glitchRecall, double(tp) / glitches);
        QCOMPARE(g.rejected, rejected);
        // Only the truth-free ones report glitch detection.
        QVERIFY(!row(m_comparison, Strategy::Paper).glitchPrecision);
        QVERIFY(row(m_comparison, Strategy::AutoRf).glitchRecall);
    }

    void rfOnlyStrategyTakesNothingFromTheTruth()
    {
        // Move the truth by 50 m: the RF-only segments do not change (the oracle ones would).
        PreparedData shifted = *m_run->data;
        for (double &x : shifted.truthX)
            x += 50.0;
        for (PairedPoint &p : shifted.alignment.pairs)
            p.truth.x() += 50.0;
        const auto before = autoSegmentFromRf(rfMeasurements(*m_run->data), m_project.segmentation.rf);
        const auto after = autoSegmentFromRf(rfMeasurements(shifted), m_project.segmentation.rf);
        QCOMPARE(after.segments, before.segments);
        QCOMPARE(after.r.rx, before.r.rx);
    }

    // The online strategy is truth-free: its outputs are the same whatever the truth (only its
    // errors move), and it reports its refusals against the oracle.
    void onlineStrategyTakesNothingFromTheTruth()
    {
        const StrategyRow &online = row(m_comparison, Strategy::Online);
        QVERIFY(online.problem.isEmpty());
        QCOMPARE(online.segments, 0);
        QVERIFY(online.glitchPrecision && online.glitchRecall);
        QCOMPARE(strategyTruthUse(Strategy::Online), QStringLiteral("nothing"));
        qInfo("online: mean %.2f m against the paper's %.2f m over %d common points; glitch precision %.2f, "
              "recall %.2f",
            online.stats.mean, row(m_comparison, Strategy::Paper).stats.mean, m_comparison.common,
            *online.glitchPrecision, *online.glitchRecall);
        // Shift the truth by 50 m: the common points and every error move by about 50 m, the online
        // estimates do not (its mean error over the same points changes by the shift, not by a refit).
        PreparedData shifted = *m_run->data;
        for (double &x : shifted.truthX)
            x += 50.0;
        for (PairedPoint &p : shifted.alignment.pairs)
            p.truth.x() += 50.0;
        const StrategyComparison moved = compareStrategies(shifted, m_project);
        QVERIFY(row(moved, Strategy::Online).stats.mean > online.stats.mean + 20.0);
        QCOMPARE(row(moved, Strategy::Online).rejected, online.rejected);
    }

    // A project without segments (a flight just opened): the strategies on its own segments say so
    // and the others are still compared, over their common points.
    void withoutSegmentsTheOthersAreCompared()
    {
        Project bare = m_project;
        bare.segments.clear();
        const StrategyComparison c = compareStrategies(*m_run->data, bare);
        QVERIFY(c.common > 0);
        for (const StrategyRow &r : c.rows) {
            const bool own = r.strategy == Strategy::Paper || r.strategy == Strategy::Gating
                || r.strategy == Strategy::Smoother || r.strategy == Strategy::Tuned;
            QVERIFY2(own == !r.problem.isEmpty(), qPrintable(strategyLabel(r.strategy)));
            QCOMPARE(r.stats.n, own ? 0 : c.common);
        }
        QVERIFY(QString::fromUtf8(strategiesMarkdown(c)).contains(QStringLiteral("–")));
    }

    void tablesHoldTheRows()
    {
        const QString csv = QString::fromUtf8(strategiesCsv(m_comparison));
        const QStringList lines = csv.trimmed().split(QLatin1Char('\n'));
        QCOMPARE(lines.size(), 1 + int(strategies().size()));
        QVERIFY(lines[0].startsWith(
            QStringLiteral("strategy,label,uses_truth_for,segments,n,mean_m,p90_m,max_m")));
        QVERIFY(lines[1].startsWith(QStringLiteral("paper,")));
        QVERIFY(lines[1].contains(QString::number(row(m_comparison, Strategy::Paper).stats.mean, 'f', 3)));
        const QString md = QString::fromUtf8(strategiesMarkdown(m_comparison));
        QVERIFY(md.contains(QStringLiteral("**")));
        QCOMPARE(md.count(QStringLiteral("\n|")), 1 + int(strategies().size()));
        const QString tex = QString::fromUtf8(strategiesLatex(m_comparison));
        QVERIFY(tex.contains(QStringLiteral("\\textbf{")));
        QVERIFY(tex.contains(QStringLiteral("Prec.\\ (\\%)")));

        const QString pdflatex = QStandardPaths::findExecutable(QStringLiteral("pdflatex"));
        if (pdflatex.isEmpty())
            QSKIP("pdflatex not installed");
        QTemporaryDir dir;
        QFile f(dir.filePath(QStringLiteral("strategies.tex")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(strategiesLatex(m_comparison));
        f.close();
        QFile doc(dir.filePath(QStringLiteral("paper.tex")));
        QVERIFY(doc.open(QIODevice::WriteOnly));
        doc.write(
            "\\documentclass{article}\n\\usepackage{booktabs}\n\\begin{document}\n\\input{strategies.tex}\n"
            "\\end{document}\n");
        doc.close();
        QProcess p;
        p.setWorkingDirectory(dir.path());
        p.start(pdflatex,
            { QStringLiteral("-interaction=nonstopmode"), QStringLiteral("-halt-on-error"),
                QStringLiteral("paper.tex") });
        QVERIFY(p.waitForFinished(120000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardOutput().right(2000).constData());
    }

private:
    Project m_project;
    std::shared_ptr<AnalysisRun> m_run;
    StrategyComparison m_comparison;
};

QTEST_GUILESS_MAIN(TestStrategies)
#include "tst_strategies.moc"
