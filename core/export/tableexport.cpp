#include "export/tableexport.h"

#include "export/csvtext.h"
#include "tracking/modelregistry.h"

#include <QRegularExpression>
#include <QStringList>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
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

// ---- The width of a part ------------------------------------------------------------------------
// The tables are set in Computer Modern at 8 pt (\footnotesize of a 10 pt paper, fixed with \fontsize so
// that 11 and 12 pt papers get the same tables). With the fonts' character widths a part's natural
// width is known before TeX sets it, and each part takes as many segments as fit one column.

// Natural widths in pt of the characters ! to ~ in cmr8 and cmbx8 (their TFM files, through tftopl).
constexpr double kCmr8[94] = { 2.36, 4.25, 7.08, 4.25, 7.08, 6.61, 2.36, 3.31, 3.31, 4.25, 6.61, 2.36, 2.83,
    2.36, 4.25, 4.25, 4.25, 4.25, 4.25, 4.25, 4.25, 4.25, 4.25, 4.25, 4.25, 2.36, 2.36, 2.36, 6.61, 4.01,
    4.01, 6.61, 6.37, 6.02, 6.14, 6.49, 5.78, 5.54, 6.67, 6.37, 3.06, 4.36, 6.60, 5.31, 7.78, 6.37, 6.61,
    5.78, 6.61, 6.25, 4.72, 6.14, 6.37, 6.37, 8.73, 6.37, 6.37, 5.19, 2.36, 4.25, 2.36, 4.25, 2.36, 2.36,
    4.25, 4.72, 3.78, 4.72, 3.78, 2.60, 4.25, 4.72, 2.36, 2.60, 4.49, 2.36, 7.08, 4.72, 4.25, 4.72, 4.49,
    3.31, 3.35, 3.31, 4.72, 4.49, 6.14, 4.49, 4.49, 3.78, 4.25, 8.50, 4.25, 4.25 };
constexpr double kCmbx8[94] = { 2.98, 5.09, 8.17, 4.90, 8.17, 7.62, 2.72, 3.81, 3.81, 4.90, 7.62, 2.72, 3.27,
    2.72, 4.90, 4.90, 4.90, 4.90, 4.90, 4.90, 4.90, 4.90, 4.90, 4.90, 4.90, 2.72, 2.72, 2.98, 7.62, 4.63,
    4.63, 7.62, 7.38, 6.96, 7.08, 7.50, 6.42, 6.15, 7.70, 7.64, 3.67, 5.05, 7.65, 5.88, 9.27, 7.64, 7.36,
    6.68, 7.36, 7.32, 5.44, 6.82, 7.51, 7.38, 10.10, 7.38, 7.38, 5.99, 2.72, 5.09, 2.72, 4.90, 2.72, 2.72,
    4.76, 5.44, 4.36, 5.44, 4.49, 2.99, 4.90, 5.44, 2.72, 2.99, 5.17, 2.72, 8.17, 5.44, 4.90, 5.44, 5.17,
    4.05, 3.87, 3.81, 5.44, 5.17, 7.08, 5.17, 5.17, 4.36, 4.90, 9.80, 4.90, 4.90 };
constexpr double kSpaceCmr8 = 2.83;
constexpr double kSpaceCmbx8 = 3.27;
// The extra space after a sentence's end (\nonfrenchspacing), taken after every . ? ! and :.
constexpr double kExtraSpaceCmr8 = 0.94;
constexpr double kExtraSpaceCmbx8 = 1.09;
// Characters latexEscape() writes as commands or in math mode, and anything beyond ASCII (each UTF-16
// unit): the widest glyph, cmbx8's W.
constexpr double kWidestPt = 10.10;
constexpr double kTabColSepPt = 2.5;
// A dagger of the marks (cmsy6, in the superscript) and \scriptspace after them.
constexpr double kDaggerPt = 3.44;
constexpr double kScriptSpacePt = 0.5;
// "n=" in math: cmmi8's n, two \thickmuskip (5 mu of cmsy8's 8.5 pt quad) and cmr8's "=".
constexpr double kNEqualsPt = 5.16 + 2 * 2.36 + 6.61;
// What the estimate leaves out (kerns, a few tenths of a point) stays inside this margin.
constexpr double kMarginPt = 2.0;

double textWidthPt(QStringView text, bool bold)
{
    double w = 0;
    QChar previous;
    for (const QChar c : text) {
        const char16_t u = c.unicode();
        if (u == u' ' || u == u'\n' || u == u'\r' || u == u'\t') {
            w += bold ? kSpaceCmbx8 : kSpaceCmr8;
            if (QStringView(u".?!:").contains(previous))
                w += bold ? kExtraSpaceCmbx8 : kExtraSpaceCmr8;
        } else if (u > u' ' && u < 127 && !QStringView(u"\\~^<>|_{}").contains(c)) {
            w += (bold ? kCmbx8 : kCmr8)[u - 33];
        } else {
            w += kWidestPt;
        }
        previous = c;
    }
    return w;
}

// The cells of one statistic of a segment: RF and EKF, printed and whether bold.
struct StatCell
{
    QString text;
    bool bold = false;
};
std::array<StatCell, 2> statCells(const SegmentResult &s, const StatRow &row)
{
    const double a = s.rfClean.*row.member;
    const double b = s.statistics(Estimator::EkfClean).*row.member;
    const auto [boldA, boldB] = lowerOfPair(a, b);
    return { StatCell { fmt(a), boldA }, StatCell { fmt(b), boldB } };
}

QString statLabel(const StatRow &row) { return QStringLiteral("%1 (m)").arg(QLatin1String(row.label)); }

// The first column ("Err. stats.", "mean (m)", …, bold) with its two \tabcolsep.
double labelColumnPt()
{
    double w = textWidthPt(u"Err. stats.", true);
    for (const StatRow &r : kRows)
        w = std::max(w, textWidthPt(statLabel(r), true));
    return w + 2 * kTabColSepPt;
}

double columnBudgetPt() { return kSegmentsColumnWidthPt - kMarginPt; }

// A segment name wider than this is set in a \parbox of this width, so that two such segments still
// share a part; words in it wider than the box may break anywhere. (In 0.1 pt, less the rounding up
// of segmentColumns().)
double nameCapPt()
{
    return std::floor(((columnBudgetPt() - labelColumnPt()) / 2 - 2 * kTabColSepPt - 0.2) * 10) / 10;
}

double nameWidthPt(const SegmentResult &s)
{
    const DivergenceMarks marks = marksOf(s);
    const int daggers = int(marks.clean) + int(marks.raw);
    return textWidthPt(s.segment.name, true) + (daggers > 0 ? daggers * kDaggerPt + kScriptSpacePt : 0.0);
}

// "CT, $n=21$" under the name.
double modelWidthPt(const SegmentResult &s)
{
    return textWidthPt(QStringLiteral("%1, ").arg(segmentModelName(s.model)), false) + kNEqualsPt
        + textWidthPt(QString::number(s.nClean), false);
}

// A segment's RF and EKF columns: their contents' natural widths, or, under a header wider than both
// (a long name, "Singer, n = 1234"), half the difference more each, set by \makebox on the RF and EKF
// headings (a \multicolumn alone would give it all to the EKF column).
struct SegmentColumns
{
    double rfPt = 0;
    double ekfPt = 0;
    bool widened = false;
    double widthPt() const { return rfPt + ekfPt + 4 * kTabColSepPt; }
};
SegmentColumns segmentColumns(const SegmentResult &s)
{
    SegmentColumns c { textWidthPt(u"RF", true), textWidthPt(u"EKF", true) };
    for (const StatRow &r : kRows) {
        const auto cells = statCells(s, r);
        c.rfPt = std::max(c.rfPt, textWidthPt(cells[0].text, cells[0].bold));
        c.ekfPt = std::max(c.ekfPt, textWidthPt(cells[1].text, cells[1].bold));
    }
    const double header = std::max(std::min(nameWidthPt(s), nameCapPt()), modelWidthPt(s));
    const double extra = header + 2 * kTabColSepPt - c.widthPt();
    if (extra > 0) {
        // Rounded up to the 0.1 pt written into the fragment.
        c.rfPt = std::ceil((c.rfPt + extra / 2) * 10) / 10;
        c.ekfPt = std::ceil((c.ekfPt + extra / 2) * 10) / 10;
        c.widened = true;
    }
    return c;
}

// One part of the tables: segments [from, to) of tableSegments(), and its natural width.
struct TablePart
{
    std::size_t from = 0;
    std::size_t to = 0;
    double widthPt = 0;
};

// The fewest parts that fit the column (and hold at most maxPerPart when > 0), as even as the widths
// allow: sizes that differ by one at most, larger first (the demo's eleven: 3 + 3 + 3 + 2; the paper's,
// in a wider layout: 6 + 5), else filled in order up to the smallest size that needs no more parts.
std::vector<TablePart> tableParts(const std::vector<const SegmentResult *> &segs, int maxPerPart)
{
    std::vector<double> widths;
    widths.reserve(segs.size());
    for (const SegmentResult *s : segs)
        widths.push_back(segmentColumns(*s).widthPt());
    const double label = labelColumnPt();
    const auto part = [&](std::size_t from, std::size_t to) {
        return TablePart { from, to,
            std::accumulate(
                widths.begin() + std::ptrdiff_t(from), widths.begin() + std::ptrdiff_t(to), label) };
    };
    // Parts filled in order: each takes the next segment while it fits and holds fewer than `most`.
    const auto fill = [&](std::size_t most) {
        std::vector<TablePart> parts;
        for (std::size_t from = 0; from < segs.size();) {
            TablePart p = part(from, from + 1);
            while (p.to < segs.size() && p.to - p.from < most && p.widthPt + widths[p.to] <= columnBudgetPt())
                p.widthPt += widths[p.to++];
            parts.push_back(p);
            from = p.to;
        }
        if (parts.empty())
            parts.push_back(part(0, 0));
        return parts;
    };
    const std::size_t most = maxPerPart > 0 ? std::size_t(maxPerPart) : std::max<std::size_t>(1, segs.size());
    const std::vector<TablePart> fewest = fill(most); // filling in order gives the fewest parts
    const std::size_t count = fewest.size();
    std::vector<TablePart> even;
    for (std::size_t p = 0, from = 0; p < count; ++p) {
        const std::size_t to = from + segs.size() / count + (p < segs.size() % count ? 1 : 0);
        even.push_back(part(from, to));
        from = to;
    }
    if (std::all_of(even.begin(), even.end(),
            [&](const TablePart &p) { return p.to - p.from <= 1 || p.widthPt <= columnBudgetPt(); }))
        return even;
    for (std::size_t size = (segs.size() + count - 1) / count; size < most; ++size) {
        std::vector<TablePart> parts = fill(size);
        if (parts.size() == count)
            return parts;
    }
    return fewest;
}

// latexEscape() where every word fits capPt; a longer word (a pasted path as a segment name) may break
// between any two characters.
QString latexBreakable(const QString &text, double capPt, bool bold)
{
    static const QRegularExpression space(QStringLiteral("[ \\t\\r\\n]"));
    const QStringList words = text.split(space);
    if (std::none_of(
            words.begin(), words.end(), [&](const QString &w) { return textWidthPt(w, bold) > capPt; }))
        return latexEscape(text);
    QStringList out;
    for (const QString &w : words) {
        if (textWidthPt(w, bold) <= capPt) {
            out << latexEscape(w);
            continue;
        }
        QStringList pieces;
        for (qsizetype i = 0; i < w.size(); ++i) {
            const qsizetype len = w[i].isHighSurrogate() && i + 1 < w.size() ? 2 : 1;
            pieces << latexEscape(w.mid(i, len));
            i += len - 1;
        }
        out << pieces.join(QLatin1String("\\allowbreak{}"));
    }
    return out.join(QLatin1Char(' '));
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

QByteArray segmentsMarkdown(const AnalysisResult &result, int maxSegmentsPerTable)
{
    const auto segs = tableSegments(result);
    const std::vector<TablePart> parts = tableParts(segs, maxSegmentsPerTable);
    QString md = QStringLiteral(
        "Error statistics for each segment (clean data, error ≤ %1 m). Lower of RF/EKF in bold.\n")
                     .arg(result.maxErrorM);
    for (std::size_t p = 0; p < parts.size(); ++p) {
        const TablePart &part = parts[p];
        md += QLatin1Char('\n');
        if (parts.size() > 1)
            md += QStringLiteral("**Part %1 of %2**\n\n").arg(p + 1).arg(parts.size());
        QStringList header { QStringLiteral("Err. stats.") };
        QStringList align { QStringLiteral(":--") };
        for (std::size_t i = part.from; i < part.to; ++i) {
            const SegmentResult *s = segs[i];
            const DivergenceMarks marks = marksOf(*s);
            const QString name = markdownEscape(s->segment.name)
                + (marks.clean ? QStringLiteral("†") : QString())
                + (marks.raw ? QStringLiteral("‡") : QString());
            header << QStringLiteral("%1 (%2, n = %3) RF")
                          .arg(name, segmentModelName(s->model), QString::number(s->nClean))
                   << QStringLiteral("%1 EKF").arg(name);
            align << QStringLiteral("--:") << QStringLiteral("--:");
        }
        md += QLatin1String("| ") + header.join(QLatin1String(" | ")) + QLatin1String(" |\n");
        md += QLatin1String("|") + align.join(QLatin1String("|")) + QLatin1String("|\n");
        for (const StatRow &r : kRows) {
            QStringList cells { statLabel(r) };
            for (std::size_t i = part.from; i < part.to; ++i)
                for (const StatCell &c : statCells(*segs[i], r))
                    cells << (c.bold ? QStringLiteral("**%1**").arg(c.text) : c.text);
            md += QLatin1String("| ") + cells.join(QLatin1String(" | ")) + QLatin1String(" |\n");
        }
        const QStringList notes = divergenceNotes(std::vector<const SegmentResult *>(
            segs.begin() + std::ptrdiff_t(part.from), segs.begin() + std::ptrdiff_t(part.to)));
        if (!notes.isEmpty()) {
            md += QStringLiteral(
                "\n† the EKF lost track on the clean run shown; ‡ on the raw run. Findings:\n\n");
            for (const QString &note : notes)
                md += QStringLiteral("- %1\n").arg(markdownEscape(note));
        }
    }
    return md.toUtf8();
}

QByteArray segmentsLatex(const AnalysisResult &result, int maxSegmentsPerTable)
{
    const auto segs = tableSegments(result);
    const std::vector<TablePart> parts = tableParts(segs, maxSegmentsPerTable);
    QString tex = QStringLiteral(
        "%% Generated by Skytrace. Needs \\usepackage{booktabs} and \\usepackage[table]{xcolor}.\n"
        "%% Each part fits one column of a two-column paper (\\columnwidth of %1pt or more: article, "
        "IEEEtran).\n")
                      .arg(kSegmentsColumnWidthPt);
    for (std::size_t p = 0; p < parts.size(); ++p) {
        const TablePart &part = parts[p];
        // Only a single segment with very long numbers can be wider than a column.
        const bool wide = part.widthPt > columnBudgetPt();
        const QString env = wide ? QStringLiteral("table*") : QStringLiteral("table");
        tex += QStringLiteral("%% Part %1 of %2: %3 of %4, %5pt wide.\n")
                   .arg(p + 1)
                   .arg(parts.size())
                   .arg(part.to - part.from == 1
                           ? QStringLiteral("segment %1").arg(part.to)
                           : QStringLiteral("segments %1-%2").arg(part.from + 1).arg(part.to))
                   .arg(segs.size())
                   .arg(part.widthPt, 0, 'f', 1);
        tex += QStringLiteral(
            "\\begin{%1}[!t]\n\\centering\n\\caption{Error statistics for each segment (clean data, "
            "error $\\le$ %2\\,m)%3.}\n\\label{tab:skytrace-segments-%4}\n")
                   .arg(env)
                   .arg(result.maxErrorM)
                   .arg(parts.size() > 1 ? QStringLiteral(", part %1 of %2").arg(p + 1).arg(parts.size())
                                         : QString())
                   .arg(p + 1);
        tex += QStringLiteral("\\fontsize{8}{9.5}\\selectfont\n\\setlength{\\tabcolsep}{%1pt}\n"
                              "\\begin{tabular}{l%2}\n\\toprule\n")
                   .arg(kTabColSepPt)
                   .arg(QString(QStringLiteral("rr")).repeated(int(part.to - part.from)));
        // Laid out like the paper's Tables III/IV: each segment's name (and under it its model and n)
        // over its RF | EKF columns, in the model's colour; "Err. stats." below.
        QString names;
        QString models;
        QString rules;
        QString sub = QStringLiteral("\\textbf{Err. stats.}");
        for (std::size_t i = part.from; i < part.to; ++i) {
            const SegmentResult *s = segs[i];
            const DivergenceMarks marks = marksOf(*s);
            const QString mark = marks.any() ? QStringLiteral("$^{%1%2}$")
                                                   .arg(marks.clean ? QStringLiteral("\\dagger") : QString(),
                                                       marks.raw ? QStringLiteral("\\ddagger") : QString())
                                             : QString();
            const QString colour = modelColour(s->model);
            const double cap = nameCapPt();
            QString name
                = QStringLiteral("\\textbf{%1}%2").arg(latexBreakable(s->segment.name, cap, true), mark);
            if (nameWidthPt(*s) > cap)
                name = QStringLiteral("\\parbox[t]{%1pt}{\\centering %2}").arg(cap, 0, 'f', 1).arg(name);
            names += QStringLiteral(" & \\multicolumn{2}{c}{\\cellcolor[HTML]{%1}%2}").arg(colour, name);
            models += QStringLiteral(" & \\multicolumn{2}{c}{\\cellcolor[HTML]{%1}%2, $n=%3$}")
                          .arg(colour, segmentModelName(s->model))
                          .arg(s->nClean);
            const int col = 2 + 2 * int(i - part.from);
            rules += QStringLiteral("\\cmidrule(lr){%1-%2}").arg(col).arg(col + 1);
            const SegmentColumns columns = segmentColumns(*s);
            if (columns.widened)
                sub += QStringLiteral(
                    " & \\makebox[%1pt][r]{\\textbf{RF}} & \\makebox[%2pt][r]{\\textbf{EKF}}")
                           .arg(columns.rfPt, 0, 'f', 1)
                           .arg(columns.ekfPt, 0, 'f', 1);
            else
                sub += QStringLiteral(" & \\textbf{RF} & \\textbf{EKF}");
        }
        tex += names + QStringLiteral(" \\\\\n") + models + QStringLiteral(" \\\\\n") + rules
            + QLatin1Char('\n') + sub + QStringLiteral(" \\\\\n\\midrule\n");
        for (const StatRow &r : kRows) {
            QString line = QStringLiteral("\\textbf{%1}").arg(statLabel(r));
            for (std::size_t i = part.from; i < part.to; ++i)
                for (const StatCell &c : statCells(*segs[i], r))
                    line += QStringLiteral(" & ")
                        + (c.bold ? QStringLiteral("\\textbf{%1}").arg(c.text) : c.text);
            tex += line + QStringLiteral(" \\\\\n");
        }
        tex += QStringLiteral("\\bottomrule\n\\end{tabular}\n");
        const QStringList notes = divergenceNotes(std::vector<const SegmentResult *>(
            segs.begin() + std::ptrdiff_t(part.from), segs.begin() + std::ptrdiff_t(part.to)));
        if (!notes.isEmpty()) {
            tex += QStringLiteral("\\par\\smallskip{\\raggedright $\\dagger$ the EKF lost track on the clean "
                                  "run shown; $\\ddagger$ on the raw run.");
            for (const QString &note : notes)
                tex += QStringLiteral(" %1.").arg(latexBreakable(note, columnBudgetPt(), false));
            tex += QStringLiteral("\\par}\n");
        }
        tex += QStringLiteral("\\end{%1}\n").arg(env);
    }
    return tex.toUtf8();
}

} // namespace skytrace
