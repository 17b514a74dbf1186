#include "export/strategytables.h"

#include "export/csvtext.h"
#include "export/tableexport.h"

#include <QStringList>

#include <cmath>
#include <limits>

namespace skytrace {

namespace {

const StrategyInfo &info(Strategy s) { return strategies()[std::size_t(s)]; }

bool usable(const StrategyRow &row) { return row.problem.isEmpty() && row.stats.n > 0; }

// The lowest mean, p90 and max over the rows that have numbers: those cells are set in bold.
struct Bests
{
    double mean, p90, max;
};
Bests bests(const StrategyComparison &c)
{
    Bests b { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::infinity() };
    for (const StrategyRow &row : c.rows)
        if (usable(row)) {
            b.mean = std::min(b.mean, row.stats.mean);
            b.p90 = std::min(b.p90, row.stats.p90);
            b.max = std::min(b.max, row.stats.max);
        }
    return b;
}

// A statistic's cell: `missing` without numbers, `bold` (with %1) for the best value.
QString statCell(bool ok, double v, double best, const QString &bold, const QString &missing)
{
    if (!ok)
        return missing;
    const QString text = QString::number(v, 'f', 2);
    return v == best ? bold.arg(text) : text;
}

// The tables are files for a paper: in English, whatever the user interface's language.
QString label(Strategy s) { return QString::fromLatin1(info(s).label); }

QString percent(const std::optional<double> &v)
{
    return v ? QString::number(100.0 * *v, 'f', 1) : QString();
}

QString summaryLine(const StrategyComparison &c)
{
    return QStringLiteral("Errors over the %1 of %2 paired points that every strategy estimates; glitch "
                          "precision and recall against the oracle (RF error > %3 m, %4 glitches).")
        .arg(c.common)
        .arg(c.paired)
        .arg(c.maxErrorM, 0, 'g', 6)
        .arg(c.glitches);
}

} // namespace

QByteArray strategiesCsv(const StrategyComparison &c)
{
    QString csv = QStringLiteral("strategy,label,uses_truth_for,segments,n,mean_m,p90_m,max_m,rejected,"
                                 "glitch_precision,glitch_recall\n");
    for (const StrategyRow &row : c.rows) {
        const bool ok = usable(row);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        csv += QStringList { QString::fromLatin1(info(row.strategy).key), csvText(label(row.strategy)),
            csvText(QString::fromLatin1(info(row.strategy).truthUse)), QString::number(row.segments),
            QString::number(row.stats.n), csvNumber(ok ? row.stats.mean : nan, 3),
            csvNumber(ok ? row.stats.p90 : nan, 3), csvNumber(ok ? row.stats.max : nan, 3),
            info(row.strategy).findsGlitches ? QString::number(row.rejected) : QString(),
            csvNumber(row.glitchPrecision.value_or(nan), 4), csvNumber(row.glitchRecall.value_or(nan), 4) }
                   .join(QLatin1Char(','))
            + QLatin1Char('\n');
    }
    return csv.toUtf8();
}

QByteArray strategiesMarkdown(const StrategyComparison &c)
{
    const Bests best = bests(c);
    const auto cell = [](bool ok, double v, double b) {
        return statCell(ok, v, b, QStringLiteral("**%1**"), QStringLiteral("–"));
    };
    QString md = QStringLiteral("| Strategy | Uses the truth for | Segments | Mean (m) | p90 (m) | Max (m) | "
                                "Glitch precision (%) | Glitch recall (%) |\n"
                                "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    for (const StrategyRow &row : c.rows) {
        const bool ok = usable(row);
        md += QStringLiteral("| %1 | %2 | %3 | %4 | %5 | %6 | %7 | %8 |\n")
                  .arg(markdownEscape(label(row.strategy)), QString::fromLatin1(info(row.strategy).truthUse),
                      QString::number(row.segments), cell(ok, row.stats.mean, best.mean),
                      cell(ok, row.stats.p90, best.p90), cell(ok, row.stats.max, best.max),
                      percent(row.glitchPrecision), percent(row.glitchRecall));
    }
    md += QLatin1Char('\n') + summaryLine(c) + QLatin1Char('\n');
    return md.toUtf8();
}

QByteArray strategiesLatex(const StrategyComparison &c)
{
    const Bests best = bests(c);
    const auto cell = [](bool ok, double v, double b) {
        return statCell(ok, v, b, QStringLiteral("\\textbf{%1}"), QStringLiteral("--"));
    };
    QString tex = QStringLiteral(
        "% Skytrace strategy comparison (needs booktabs)\n"
        "\\begin{table}[t]\n\\centering\n\\caption{%1}\n"
        "\\begin{tabular}{lrrrrrr}\n\\toprule\n"
        "Strategy & Segments & Mean (m) & p90 (m) & Max (m) & Prec.\\ (\\%) & Rec.\\ (\\%) \\\\\n"
        "\\midrule\n")
                      .arg(latexEscape(summaryLine(c)));
    for (const StrategyRow &row : c.rows) {
        const bool ok = usable(row);
        tex += QStringLiteral("%1 & %2 & %3 & %4 & %5 & %6 & %7 \\\\\n")
                   .arg(latexEscape(label(row.strategy)), QString::number(row.segments),
                       cell(ok, row.stats.mean, best.mean), cell(ok, row.stats.p90, best.p90),
                       cell(ok, row.stats.max, best.max), percent(row.glitchPrecision),
                       percent(row.glitchRecall));
    }
    tex += QStringLiteral("\\bottomrule\n\\end{tabular}\n\\end{table}\n");
    return tex.toUtf8();
}

} // namespace skytrace
