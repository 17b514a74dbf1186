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

// The lowest value of a statistic over the rows that have numbers (for the bold face).
double lowest(const StrategyComparison &c, double ErrorStatistics::*field)
{
    double best = std::numeric_limits<double>::infinity();
    for (const StrategyRow &row : c.rows)
        if (usable(row))
            best = std::min(best, row.stats.*field);
    return best;
}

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
        csv += QStringList { QString::fromLatin1(info(row.strategy).key),
            csvText(QString::fromLatin1(info(row.strategy).label)),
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
    const double bestMean = lowest(c, &ErrorStatistics::mean), bestP90 = lowest(c, &ErrorStatistics::p90),
                 bestMax = lowest(c, &ErrorStatistics::max);
    const auto cell = [](bool ok, double v, double best) {
        if (!ok)
            return QStringLiteral("–");
        const QString text = QString::number(v, 'f', 2);
        return v == best ? QStringLiteral("**%1**").arg(text) : text;
    };
    QString md = QStringLiteral("| Strategy | Uses the truth for | Segments | Mean (m) | p90 (m) | Max (m) | "
                                "Glitch precision (%) | Glitch recall (%) |\n"
                                "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    for (const StrategyRow &row : c.rows) {
        const bool ok = usable(row);
        md += QStringLiteral("| %1 | %2 | %3 | %4 | %5 | %6 | %7 | %8 |\n")
                  .arg(markdownEscape(strategyLabel(row.strategy)),
                      QString::fromLatin1(info(row.strategy).truthUse), QString::number(row.segments),
                      cell(ok, row.stats.mean, bestMean), cell(ok, row.stats.p90, bestP90),
                      cell(ok, row.stats.max, bestMax), percent(row.glitchPrecision),
                      percent(row.glitchRecall));
    }
    md += QLatin1Char('\n') + summaryLine(c) + QLatin1Char('\n');
    return md.toUtf8();
}

QByteArray strategiesLatex(const StrategyComparison &c)
{
    const double bestMean = lowest(c, &ErrorStatistics::mean), bestP90 = lowest(c, &ErrorStatistics::p90),
                 bestMax = lowest(c, &ErrorStatistics::max);
    const auto cell = [](bool ok, double v, double best) {
        if (!ok)
            return QStringLiteral("--");
        const QString text = QString::number(v, 'f', 2);
        return v == best ? QStringLiteral("\\textbf{%1}").arg(text) : text;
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
                   .arg(latexEscape(strategyLabel(row.strategy)), QString::number(row.segments),
                       cell(ok, row.stats.mean, bestMean), cell(ok, row.stats.p90, bestP90),
                       cell(ok, row.stats.max, bestMax), percent(row.glitchPrecision),
                       percent(row.glitchRecall));
    }
    tex += QStringLiteral("\\bottomrule\n\\end{tabular}\n\\end{table}\n");
    return tex.toUtf8();
}

} // namespace skytrace
