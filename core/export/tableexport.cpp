#include "export/tableexport.h"

#include "export/csvtext.h"
#include "tracking/modelregistry.h"

#include <QStringList>

#include <cmath>
#include <tuple>

namespace skytrace {

namespace {

struct StatRow
{
    const char *label;
    double ErrorStatistics::*member;
};
constexpr StatRow kRows[] = { { "min", &ErrorStatistics::min }, { "max", &ErrorStatistics::max },
    { "mean", &ErrorStatistics::mean }, { "std", &ErrorStatistics::std } };

// Segments that appear in the tables: filtered (not excluded) ones.
std::vector<const SegmentResult *> tableSegments(const AnalysisResult &result)
{
    std::vector<const SegmentResult *> out;
    for (const SegmentResult &s : result.segments)
        if (s.model != SegmentModel::Excluded)
            out.push_back(&s);
    return out;
}

QString fmt(double v) { return std::isfinite(v) ? QString::number(v, 'f', 2) : QString(); }

// Marks of a segment in the tables: † its clean run (the numbers shown) lost track, ‡ its raw run (not
// shown here) did. The notes under the table give each finding (lost track, inconsistent).
struct DivergenceMarks
{
    bool clean = false;
    bool raw = false;
    bool any() const { return clean || raw; }
};
DivergenceMarks marksOf(const SegmentResult &s)
{
    return { s.consistencyClean.lost(), s.consistencyRaw.lost() };
}

// One line per finding: "S2 (clean run) lost track: innovations above … from k = 57",
// "S3 (raw run) inconsistent: mean NIS 3.10 > 2.41 …".
QStringList divergenceNotes(const std::vector<const SegmentResult *> &segs)
{
    QStringList notes;
    for (const SegmentResult *s : segs)
        for (const auto &[run, c] :
            { std::pair { "clean", &s->consistencyClean }, { "raw", &s->consistencyRaw } }) {
            if (c->lost())
                notes << QStringLiteral("%1 (%2 run) lost track: %3")
                             .arg(s->segment.name, QLatin1String(run), c->lostTrack.description());
            else if (c->inconsistent)
                notes << QStringLiteral("%1 (%2 run) inconsistent: %3")
                             .arg(s->segment.name, QLatin1String(run), c->inconsistent.description());
        }
    return notes;
}

// Bold the lower of the pair, compared at the printed precision (ties: neither).
std::pair<bool, bool> lowerOfPair(double rf, double ekf)
{
    if (!std::isfinite(rf) || !std::isfinite(ekf))
        return { false, false };
    const double a = std::round(rf * 100.0);
    const double b = std::round(ekf * 100.0);
    return { a < b, b < a };
}

// The registry's colour of the model (white for excluded segments), as LaTeX's xcolor HTML model.
QString modelColour(SegmentModel m)
{
    const ModelInfo *info = modelInfo(m);
    return QStringLiteral("%1").arg(info ? info->colour : 0xFFFFFFu, 6, 16, QLatin1Char('0')).toUpper();
}

} // namespace

// Segment names in a Markdown table cell: no line breaks, and the characters that would start
// emphasis, code, links, HTML or end the cell are backslash-escaped.
QString markdownEscape(const QString &text)
{
    QString out;
    out.reserve(text.size() + 4);
    for (const QChar c : text) {
        if (c == QLatin1Char('\n') || c == QLatin1Char('\r') || c == QLatin1Char('\t')) {
            out += QLatin1Char(' ');
            continue;
        }
        if (QStringView(u"\\`*_[]<>|#").contains(c))
            out += QLatin1Char('\\');
        out += c;
    }
    return out;
}

QString latexEscape(const QString &text)
{
    QString out;
    out.reserve(text.size() + 8);
    for (const QChar c : text) {
        switch (c.unicode()) {
        case '\\':
            out += QLatin1String("\\textbackslash{}");
            break;
        case '&':
        case '%':
        case '$':
        case '#':
        case '_':
        case '{':
        case '}':
            out += QLatin1Char('\\') + c;
            break;
        case '~':
            out += QLatin1String("\\textasciitilde{}");
            break;
        case '^':
            out += QLatin1String("\\textasciicircum{}");
            break;
        // In the default OT1 encoding these print as other glyphs (¡ ¿ —) outside math mode, and
        // \\textless is not available there: math mode works with any font encoding.
        case '<':
            out += QLatin1String("\\ensuremath{<}");
            break;
        case '>':
            out += QLatin1String("\\ensuremath{>}");
            break;
        case '|':
            out += QLatin1String("\\ensuremath{|}");
            break;
        case '\n':
        case '\r':
        case '\t':
            out += QLatin1Char(' '); // a blank line would end the paragraph inside a cell
            break;
        default:
            out += c;
        }
    }
    return out;
}

QByteArray segmentsCsv(const AnalysisResult &result)
{
    QStringList lines;
    QStringList header { QStringLiteral("segment"), QStringLiteral("model"), QStringLiteral("start_s"),
        QStringLiteral("end_s"), QStringLiteral("k_first"), QStringLiteral("k_last"), QStringLiteral("n"),
        QStringLiteral("n_clean") };
    for (const char *run : { "rf", "ekf" })
        for (const StatRow &r : kRows)
            header << QStringLiteral("%1_%2_m").arg(QLatin1String(run), QLatin1String(r.label));
    header << QStringLiteral("q_x") << QStringLiteral("q_y") << QStringLiteral("q_omega")
           << QStringLiteral("r_x_m2") << QStringLiteral("r_y_m2") << QStringLiteral("warning");
    lines << header.join(QLatin1Char(','));
    for (const SegmentResult &s : result.segments) {
        QStringList row { csvText(s.segment.name), segmentModelName(s.model), csvNumber(s.segment.startS, 3),
            csvNumber(s.segment.endS, 3), s.firstPoint >= 0 ? QString::number(s.firstPoint + 1) : QString(),
            s.lastPoint >= 0 ? QString::number(s.lastPoint + 1) : QString(), QString::number(s.n),
            QString::number(s.nClean) };
        for (const ErrorStatistics *st : { &s.rfClean, &s.statistics(Estimator::EkfClean) })
            for (const StatRow &r : kRows)
                row << csvNumber(st->*r.member, 3);
        const bool filtered = s.model != SegmentModel::Excluded;
        row << (filtered ? csvNumber(s.q.qx, 6) : QString()) << (filtered ? csvNumber(s.q.qy, 6) : QString())
            << (thirdParameter(s.model) ? csvNumber(s.q.third, 6) : QString())
            << (filtered ? csvNumber(s.r.rx, 4) : QString()) << (filtered ? csvNumber(s.r.ry, 4) : QString())
            << csvText(s.warning);
        lines << row.join(QLatin1Char(','));
    }
    return (lines.join(QLatin1Char('\n')) + QLatin1Char('\n')).toUtf8();
}

QByteArray overallCsv(const AnalysisResult &result)
{
    // rf_raw / rf_clean: every paired point (the paper's RF-only figures); then each comparison as a
    // pair of rows over the same points ("raw.rf", "raw.ekf", …), the only RF-vs-filter comparison.
    QStringList lines { QStringLiteral("set,points,n,min_m,max_m,mean_m,std_m,median_m,p90_m,rmse_m") };
    std::vector<std::tuple<QString, QString, const ErrorStatistics *>> sets {
        { QStringLiteral("rf_raw"), QStringLiteral("all_raw"), &result.rfRaw },
        { QStringLiteral("rf_clean"), QStringLiteral("all_clean"), &result.rfClean }
    };
    for (const Comparison &c : result.compared) {
        sets.emplace_back(c.key + QStringLiteral(".rf"), c.pointsKey, &c.rf);
        sets.emplace_back(c.key + QLatin1Char('.') + c.estimatorKey, c.pointsKey, &c.estimator);
    }
    for (const auto &[name, points, s] : sets)
        lines << QStringList { name, points, QString::number(s->n), csvNumber(s->min, 3),
            csvNumber(s->max, 3), csvNumber(s->mean, 3), csvNumber(s->std, 3), csvNumber(s->median, 3),
            csvNumber(s->p90, 3), csvNumber(s->rmse, 3) }
                     .join(QLatin1Char(','));
    return (lines.join(QLatin1Char('\n')) + QLatin1Char('\n')).toUtf8();
}

QByteArray segmentsMarkdown(const AnalysisResult &result)
{
    const auto segs = tableSegments(result);
    QString md = QStringLiteral(
        "Error statistics for each segment (clean data, error ≤ %1 m). Lower of RF/EKF in bold.\n\n")
                     .arg(result.maxErrorM);
    QStringList header { QStringLiteral("Err. stats.") };
    QStringList align { QStringLiteral(":--") };
    for (const SegmentResult *s : segs) {
        const DivergenceMarks marks = marksOf(*s);
        const QString name = markdownEscape(s->segment.name) + (marks.clean ? QStringLiteral("†") : QString())
            + (marks.raw ? QStringLiteral("‡") : QString());
        header << QStringLiteral("%1 (%2, n = %3) RF").arg(name, segmentModelName(s->model)).arg(s->nClean)
               << QStringLiteral("%1 EKF").arg(name);
        align << QStringLiteral("--:") << QStringLiteral("--:");
    }
    md += QLatin1String("| ") + header.join(QLatin1String(" | ")) + QLatin1String(" |\n");
    md += QLatin1String("|") + align.join(QLatin1String("|")) + QLatin1String("|\n");
    for (const StatRow &r : kRows) {
        QStringList cells { QStringLiteral("%1 (m)").arg(QLatin1String(r.label)) };
        for (const SegmentResult *s : segs) {
            const double a = s->rfClean.*r.member;
            const double b = s->statistics(Estimator::EkfClean).*r.member;
            const auto [boldA, boldB] = lowerOfPair(a, b);
            cells << (boldA ? QStringLiteral("**%1**").arg(fmt(a)) : fmt(a))
                  << (boldB ? QStringLiteral("**%1**").arg(fmt(b)) : fmt(b));
        }
        md += QLatin1String("| ") + cells.join(QLatin1String(" | ")) + QLatin1String(" |\n");
    }
    const QStringList notes = divergenceNotes(segs);
    if (!notes.isEmpty()) {
        md += QStringLiteral(
            "\n† the EKF lost track on the clean run shown; ‡ on the raw run. Findings:\n\n");
        for (const QString &note : notes)
            md += QStringLiteral("- %1\n").arg(markdownEscape(note));
    }
    return md.toUtf8();
}

QByteArray segmentsLatex(const AnalysisResult &result, int segmentsPerTable)
{
    const auto segs = tableSegments(result);
    segmentsPerTable = std::max(1, segmentsPerTable);
    QString tex = QStringLiteral("%% Generated by Skytrace. Needs \\usepackage{booktabs} and "
                                 "\\usepackage[table]{xcolor}.\n");
    const int tables
        = std::max(1, int((segs.size() + std::size_t(segmentsPerTable) - 1) / std::size_t(segmentsPerTable)));
    for (int t = 0; t < tables; ++t) {
        const std::size_t from = std::size_t(t * segmentsPerTable);
        const std::size_t to = std::min(segs.size(), from + std::size_t(segmentsPerTable));
        tex += QStringLiteral(
            "\\begin{table}[!t]\n\\centering\n\\caption{Error statistics for each segment (clean data, "
            "error $\\le$ %1\\,m)%2.}\n\\label{tab:skytrace-segments-%3}\n")
                   .arg(result.maxErrorM)
                   .arg(tables > 1 ? QStringLiteral(", part %1 of %2").arg(t + 1).arg(tables) : QString())
                   .arg(t + 1);
        tex += QStringLiteral("\\setlength{\\tabcolsep}{3pt}\n\\begin{tabular}{l%1}\n\\toprule\n")
                   .arg(QString(QStringLiteral("rr")).repeated(int(to - from)));
        // Laid out like the paper's Tables III/IV: segment names over RF | EKF, "Err. stats." below.
        QString names;
        QString rules;
        QString sub = QStringLiteral("\\textbf{Err. stats.}");
        for (std::size_t i = from; i < to; ++i) {
            const SegmentResult *s = segs[i];
            const DivergenceMarks marks = marksOf(*s);
            const QString mark = marks.any() ? QStringLiteral("\\textsuperscript{%1%2}")
                                                   .arg(marks.clean ? QStringLiteral("\\dag") : QString(),
                                                       marks.raw ? QStringLiteral("\\ddag") : QString())
                                             : QString();
            names
                += QStringLiteral(" & \\multicolumn{2}{c}{\\cellcolor[HTML]{%1}\\textbf{%2}%3 (%4, $n=%5$)}")
                       .arg(modelColour(s->model), latexEscape(s->segment.name), mark,
                           segmentModelName(s->model))
                       .arg(s->nClean);
            const int col = 2 + 2 * int(i - from);
            rules += QStringLiteral("\\cmidrule(lr){%1-%2}").arg(col).arg(col + 1);
            sub += QStringLiteral(" & \\textbf{RF} & \\textbf{EKF}");
        }
        tex += names + QStringLiteral(" \\\\\n") + rules + QLatin1Char('\n') + sub
            + QStringLiteral(" \\\\\n\\midrule\n");
        for (const StatRow &r : kRows) {
            QString line = QStringLiteral("\\textbf{%1 (m)}").arg(QLatin1String(r.label));
            for (std::size_t i = from; i < to; ++i) {
                const double a = segs[i]->rfClean.*r.member;
                const double b = segs[i]->statistics(Estimator::EkfClean).*r.member;
                const auto [boldA, boldB] = lowerOfPair(a, b);
                line += QStringLiteral(" & ") + (boldA ? QStringLiteral("\\textbf{%1}").arg(fmt(a)) : fmt(a));
                line += QStringLiteral(" & ") + (boldB ? QStringLiteral("\\textbf{%1}").arg(fmt(b)) : fmt(b));
            }
            tex += line + QStringLiteral(" \\\\\n");
        }
        tex += QStringLiteral("\\bottomrule\n\\end{tabular}\n");
        const QStringList notes = divergenceNotes(std::vector<const SegmentResult *>(
            segs.begin() + std::ptrdiff_t(from), segs.begin() + std::ptrdiff_t(to)));
        if (!notes.isEmpty()) {
            tex += QStringLiteral(
                "\\par\\smallskip{\\footnotesize \\dag{} the EKF lost track on the clean run "
                "shown; \\ddag{} on the raw run.");
            for (const QString &note : notes)
                tex += QStringLiteral(" %1.").arg(latexEscape(note));
            tex += QStringLiteral("\\par}\n");
        }
        tex += QStringLiteral("\\end{table}\n");
    }
    return tex.toUtf8();
}

} // namespace skytrace
