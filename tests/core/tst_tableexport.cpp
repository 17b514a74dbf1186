// The tables of DESIGN §9: CSV neutralised against formula injection with numbers left plain, LaTeX
// escaping, the LaTeX fragment compiled by pdflatex (when installed) with the bold cells checked
// against the lower value of each RF/EKF pair taken from the results, the long table split, and every
// part of the demo's and of a 48-segment flight's tables compiled into two-column papers (article on
// letter and A4 paper, IEEEtran) with no overfull box, the first page rendered.

#include "analysis/analysisrun.h"
#include "export/csvtext.h"
#include "export/pointscsv.h"
#include "export/tableexport.h"

#include <QDateTime>
#include <QProcess>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace skytrace;

namespace {

ErrorStatistics stats(double min, double max, double mean, double std)
{
    ErrorStatistics s;
    s.n = 10;
    s.min = min;
    s.max = max;
    s.mean = mean;
    s.std = std;
    return s;
}

// A small result with hostile segment names and negative coordinates.
AnalysisResult syntheticResult()
{
    AnalysisResult r;
    r.maxErrorM = 60;
    const QStringList names { QStringLiteral("S_1 & 50% $#{}"), QStringLiteral("=HYPERLINK(\"x\")"),
        QStringLiteral("-2+3"), QStringLiteral("@sum"), QStringLiteral("a\\b~c^d<e>|f") };
    const SegmentModel models[]
        = { MotionModel::CT, MotionModel::CA, MotionModel::CV, MotionModel::CV, MotionModel::CA };
    for (int i = 0; i < names.size(); ++i) {
        SegmentResult s;
        s.segment.name = names[i];
        s.segment.startS = 10.0 * i;
        s.segment.endS = 10.0 * i + 9.9;
        s.model = models[i];
        s.segment.model = models[i];
        s.firstPoint = 3 * i;
        s.lastPoint = 3 * i + 2;
        s.n = s.nClean = 3;
        s.rfClean = stats(1.0 + i, 14.0, 7.7, 3.64);
        s.statistics(Estimator::EkfClean) = stats(0.5 + 2 * i, 13.88, 8.0, 3.49);
        r.segments.push_back(s);
    }
    for (int k = 1; k <= 6; ++k) {
        PointResult p;
        p.k = k;
        p.t = 1'715'680'000'000'000'000LL + k * 1'000'000'000LL;
        p.tS = k;
        p.truth = { -100.5 * k, -20.25 };
        p.rf = { -101.0 * k, 5.0 };
        p.rfError = 3.5;
        p.clean = true;
        p.segment = (k - 1) / 3;
        // EKF raw on every point, EKF clean on all but the second; RTS raw and IMM clean (enabled
        // below) on some: the columns and empty cells of points.csv.
        p.setOutput(Estimator::EkfRaw, p.truth + Eigen::Vector2d(1.0 * k, -2.0));
        if (k != 2)
            p.setOutput(Estimator::EkfClean, p.truth + Eigen::Vector2d(-0.5, 0.25 * k));
        if (k % 2 == 1)
            p.setOutput(Estimator::SmoothRaw, p.truth + Eigen::Vector2d(3.0, 4.0));
        if (k > 3)
            p.setOutput(Estimator::ImmClean, p.truth + Eigen::Vector2d(0.0, -1.5));
        r.points.push_back(p);
    }
    for (const Estimator e :
        { Estimator::EkfRaw, Estimator::EkfClean, Estimator::SmoothRaw, Estimator::ImmClean }) {
        r.run(e).estimator = e;
        r.run(e).enabled = true;
    }
    return r;
}

QStringList csvLines(const QByteArray &csv)
{
    QStringList lines = QString::fromUtf8(csv).split(QLatin1Char('\n'));
    if (!lines.isEmpty() && lines.back().isEmpty())
        lines.removeLast();
    return lines;
}

// Minimal RFC 4180 split (quotes, doubled quotes), enough for our files.
QStringList splitCsv(const QString &line)
{
    QStringList cells;
    QString cell;
    bool quoted = false;
    for (qsizetype i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (quoted) {
            if (c == QLatin1Char('"') && i + 1 < line.size() && line[i + 1] == QLatin1Char('"')) {
                cell += c;
                ++i;
            } else if (c == QLatin1Char('"'))
                quoted = false;
            else
                cell += c;
        } else if (c == QLatin1Char('"'))
            quoted = true;
        else if (c == QLatin1Char(',')) {
            cells << cell;
            cell.clear();
        } else
            cell += c;
    }
    cells << cell;
    return cells;
}

struct TexCell
{
    double value = NAN;
    bool bold = false;
};

// The data rows of every table in the fragment: label → cells (RF, EKF, RF, EKF, ...), per table.
std::vector<std::map<QString, std::vector<TexCell>>> parseTexTables(const QString &tex)
{
    std::vector<std::map<QString, std::vector<TexCell>>> tables;
    const QRegularExpression rowRe(
        QStringLiteral("^\\\\textbf\\{(min|max|mean|std) \\(m\\)\\}(.*)\\\\\\\\$"));
    const QRegularExpression boldRe(QStringLiteral("^\\\\textbf\\{([-0-9.]+)\\}$"));
    for (const QString &line : tex.split(QLatin1Char('\n'))) {
        if (line.startsWith(QLatin1String("\\begin{table"))) // table or table*
            tables.emplace_back();
        const auto m = rowRe.match(line.trimmed());
        if (!m.hasMatch() || tables.empty())
            continue;
        std::vector<TexCell> cells;
        const QStringList parts = m.captured(2).split(QLatin1Char('&'));
        for (qsizetype i = 1; i < parts.size(); ++i) {
            const QString t = parts[i].trimmed();
            TexCell c;
            const auto b = boldRe.match(t);
            c.bold = b.hasMatch();
            c.value = c.bold ? b.captured(1).toDouble() : (t.isEmpty() ? NAN : t.toDouble());
            cells.push_back(c);
        }
        tables.back()[m.captured(1)] = cells;
    }
    return tables;
}

// A long flight's result: 48 segments of every model, names from "S7" to a pasted path, numbers from
// 0.05 to 59.99 m, bold on either side, and findings (lost track, inconsistent) on some runs.
AnalysisResult longFlightResult()
{
    AnalysisResult r;
    r.maxErrorM = 60;
    const SegmentModel models[] = { MotionModel::CV, MotionModel::CA, MotionModel::CT, MotionModel::Singer };
    for (int i = 0; i < 48; ++i) {
        SegmentResult s;
        s.segment.name = QStringLiteral("S%1").arg(i + 1);
        if (i == 4)
            s.segment.name = QStringLiteral("Hover over field 3");
        else if (i == 11)
            s.segment.name = QStringLiteral("S_1 & 50% $#{}");
        else if (i == 20)
            s.segment.name
                = QStringLiteral("/home/pilot/flights/2024-05-14/approach_from_the_north_segment.csv");
        else if (i == 27)
            s.segment.name = QStringLiteral("Loop %1 %3"); // not a placeholder
        else if (i == 33)
            s.segment.name = QStringLiteral("Return to home (RTH) after the low-battery warning");
        s.segment.startS = 20.0 * i;
        s.segment.endS = 20.0 * i + 19.9;
        s.model = models[i % 4];
        s.segment.model = s.model;
        s.firstPoint = 20 * i;
        s.lastPoint = 20 * i + 19;
        s.n = i == 40 ? 1234 : 8 + (37 * i) % 150;
        s.nClean = s.n - i % 3;
        const double k = 1.0 + 0.37 * (i % 11);
        s.rfClean = stats(0.05 * k, 59.99 - k, 9.5 * k, 5.25 + k);
        s.statistics(Estimator::EkfClean) = stats(0.04 * k + (i % 2) * 0.1, 55.3 + k / 3, 10.84 - k, 4.8 + k);
        if (i % 7 == 3) {
            s.consistencyClean.lostTrack.reason = DivergenceReason::Speed;
            s.consistencyClean.lostTrack.bound = 40;
            s.consistencyClean.lostTrack.firstK = 20 * i + 7;
        }
        if (i % 5 == 2) {
            s.consistencyRaw.lostTrack.reason = DivergenceReason::Innovations;
            s.consistencyRaw.lostTrack.bound = 20;
            s.consistencyRaw.lostTrack.firstK = 20 * i + 3;
        }
        if (i % 6 == 1) {
            s.consistencyRaw.inconsistent.reason = DivergenceReason::NisMeanLow;
            s.consistencyRaw.inconsistent.value = 0.7;
            s.consistencyRaw.inconsistent.bound = 0.95;
        }
        r.segments.push_back(s);
        if (i % 9 == 8) { // an excluded stretch: not in the tables
            SegmentResult gap;
            gap.segment.name = QStringLiteral("gap %1").arg(i);
            gap.model = SegmentModel::Excluded;
            r.segments.push_back(gap);
        }
    }
    return r;
}

QString demoProjectPath() { return QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"); }

// pdflatex on paper.tex in dir, without stopping for input and halting on the first error: whether it
// succeeded, and what it printed.
std::pair<bool, QByteArray> runPdflatex(const QString &pdflatex, const QString &dir)
{
    QProcess p;
    p.setWorkingDirectory(dir);
    p.start(pdflatex,
        { QStringLiteral("-interaction=nonstopmode"), QStringLiteral("-halt-on-error"),
            QStringLiteral("paper.tex") });
    const bool finished = p.waitForFinished(120000);
    return { finished && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0,
        p.readAllStandardOutput() };
}

bool kpsewhichFinds(const QString &file)
{
    if (QStandardPaths::findExecutable(QStringLiteral("kpsewhich")).isEmpty())
        return false;
    QProcess k;
    k.start(QStringLiteral("kpsewhich"), { file });
    return k.waitForFinished(30000) && k.exitCode() == 0 && !k.readAllStandardOutput().trimmed().isEmpty();
}

// The segments of each table of a Markdown or LaTeX output: the number of RF columns per table.
std::vector<int> markdownTableSegments(const QString &md)
{
    std::vector<int> out;
    for (const QString &line : md.split(QLatin1Char('\n')))
        if (line.startsWith(QLatin1String("| Err. stats. |")))
            out.push_back(int(line.count(QLatin1String(" RF |"))));
    return out;
}
std::vector<int> latexTableSegments(const QString &tex)
{
    std::vector<int> out;
    for (const auto &table : parseTexTables(tex))
        out.push_back(int(table.at(QStringLiteral("mean")).size() / 2));
    return out;
}

} // namespace

class TestTableExport : public QObject
{
    Q_OBJECT

private slots:
    void csvTextNeutralisesFormulas_data();
    void csvTextNeutralisesFormulas();
    void csvNumbersStayPlain();
    void segmentsCsvNeutralisesNames();
    void pointsCsvColumnsAndNumbers();
    void headersCarryUnits();
    void pointsCsvMatchesTheCellFormatters();
    void fastUtcTimeMatchesQDateTime();
    void latexEscape_data();
    void latexEscape();
    void markdownEscapesNames();
    void latexBoldIsLowerOfPair();
    void latexSplitsLongTables();
    void latexCompiles();
    void latexFitsTwoColumnPapers_data();
    void latexFitsTwoColumnPapers();
    void markdownSplitsLikeLatex();
};

void TestTableExport::csvTextNeutralisesFormulas_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("plain") << QStringLiteral("S1") << QStringLiteral("S1");
    QTest::newRow("equals") << QStringLiteral("=1+2") << QStringLiteral("'=1+2");
    QTest::newRow("plus") << QStringLiteral("+1") << QStringLiteral("'+1");
    QTest::newRow("minus") << QStringLiteral("-1") << QStringLiteral("'-1");
    QTest::newRow("at") << QStringLiteral("@A1") << QStringLiteral("'@A1");
    QTest::newRow("tab") << QStringLiteral("\tx") << QStringLiteral("'\tx");
    QTest::newRow("comma quoted") << QStringLiteral("=a,b") << QStringLiteral("\"'=a,b\"");
    QTest::newRow("quotes doubled") << QStringLiteral("say \"hi\"") << QStringLiteral("\"say \"\"hi\"\"\"");
    QTest::newRow("inner equals") << QStringLiteral("a=b") << QStringLiteral("a=b");
}

void TestTableExport::csvTextNeutralisesFormulas()
{
    QFETCH(QString, text);
    QFETCH(QString, expected);
    QCOMPARE(csvText(text), expected);
}

void TestTableExport::csvNumbersStayPlain()
{
    QCOMPARE(csvNumber(-3.5, 2), QStringLiteral("-3.50"));
    QCOMPARE(csvNumber(12.0, 1), QStringLiteral("12.0"));
    QCOMPARE(csvNumber(-0.0001, 3), QStringLiteral("0.000"));
    QCOMPARE(csvNumber(std::nan(""), 3), QString());
    QCOMPARE(csvNumber(INFINITY, 3), QString());
}

void TestTableExport::segmentsCsvNeutralisesNames()
{
    const AnalysisResult r = syntheticResult();
    const QStringList lines = csvLines(segmentsCsv(r));
    QCOMPARE(lines.size(), 1 + int(r.segments.size()));
    const QStringList header = splitCsv(lines[0]);
    for (int i = 0; i < int(r.segments.size()); ++i) {
        const QStringList cells = splitCsv(lines[i + 1]);
        QCOMPARE(cells.size(), header.size());
        const QString name = cells[0];
        const QString original = r.segments[std::size_t(i)].segment.name;
        const bool dangerous = QStringLiteral("=+-@").contains(original.front());
        QCOMPARE(name, dangerous ? QLatin1Char('\'') + original : original);
        // Numbers are never prefixed.
        QCOMPARE(cells[header.indexOf(QStringLiteral("rf_min_m"))].toDouble(),
            r.segments[std::size_t(i)].rfClean.min);
    }
}

void TestTableExport::pointsCsvColumnsAndNumbers()
{
    const AnalysisResult r = syntheticResult();
    const QStringList lines = csvLines(pointsCsv(r));
    const QStringList columns = pointsCsvColumns(r);
    QCOMPARE(splitCsv(lines[0]), columns);
    // DESIGN §9's columns first and unchanged, then every other enabled estimator in Estimator order.
    const QStringList design = QStringLiteral("k,t_s,time_utc,segment,model,gps_x_m,gps_y_m,rf_x_m,rf_y_m,"
                                              "rf_err_m,clean,ekf_raw_x_m,ekf_raw_y_m,ekf_raw_err_m,"
                                              "ekf_clean_x_m,ekf_clean_y_m,ekf_clean_err_m,gated")
                                   .split(QLatin1Char(','));
    QCOMPARE(columns.mid(0, design.size()), design);
    QCOMPARE(columns.mid(design.size()),
        QStringLiteral("smoother_raw_x_m,smoother_raw_y_m,smoother_raw_err_m,imm_clean_x_m,imm_clean_y_m,"
                       "imm_clean_err_m")
            .split(QLatin1Char(',')));
    QCOMPARE(lines.size(), 1 + int(r.points.size()));
    const QStringList first = splitCsv(lines[1]);
    QCOMPARE(first[columns.indexOf(QStringLiteral("gps_x_m"))], QStringLiteral("-100.500"));
    QCOMPARE(first[columns.indexOf(QStringLiteral("segment"))], QStringLiteral("S_1 & 50% $#{}"));
    const QStringList fourth = splitCsv(lines[4]);
    QCOMPARE(fourth[columns.indexOf(QStringLiteral("segment"))], QStringLiteral("'=HYPERLINK(\"x\")"));
    QCOMPARE(fourth[columns.indexOf(QStringLiteral("rf_x_m"))], QStringLiteral("-404.000"));
    QCOMPARE(first[columns.indexOf(QStringLiteral("time_utc"))].size(), 24);
    QCOMPARE(first[columns.indexOf(QStringLiteral("smoother_raw_err_m"))], QStringLiteral("5.000"));
    QCOMPARE(first[columns.indexOf(QStringLiteral("imm_clean_y_m"))], QString()); // no output there
    QCOMPARE(fourth[columns.indexOf(QStringLiteral("imm_clean_err_m"))], QStringLiteral("1.500"));
    QCOMPARE(splitCsv(lines[2])[columns.indexOf(QStringLiteral("ekf_clean_x_m"))], QString());
}

// points.csv is written with std::to_chars into bytes; every cell must be what the documented
// formatters (csvNumber, formatUtcMs through QDateTime, csvText) give, on values chosen to hit the
// edges: negative zero after rounding, halves, NaN, large values, absent filter outputs.
void TestTableExport::pointsCsvMatchesTheCellFormatters()
{
    AnalysisResult r = syntheticResult();
    const double values[] = { -0.0004, 0.0005, -0.0005, 1234567.8915, -1e-12, 0.0, -0.0, 2.5e9, NAN, 1.0005,
        -99.9995, 123.4565 };
    std::size_t n = 0;
    for (PointResult &p : r.points) {
        p.truth.x() = values[n++ % std::size(values)];
        p.rf.y() = values[n++ % std::size(values)];
        p.rfError = values[n++ % std::size(values)];
        p.tS = values[n++ % std::size(values)];
        for (const Estimator e : { Estimator::EkfClean, Estimator::SmoothRaw })
            if (const OptionalPoint &o = p.output(e))
                p.setOutput(e, Eigen::Vector2d(values[n++ % std::size(values)], o->y()));
    }
    const auto cell = [](double v) { return csvNumber(v, 3); };
    const QStringList lines = csvLines(pointsCsv(r));
    QCOMPARE(lines.size(), 1 + int(r.points.size()));
    for (std::size_t i = 0; i < r.points.size(); ++i) {
        const PointResult &p = r.points[i];
        const SegmentResult *seg = p.segment >= 0 ? &r.segments[std::size_t(p.segment)] : nullptr;
        QStringList expected { QString::number(p.k), cell(p.tS),
            QDateTime::fromMSecsSinceEpoch(p.t / 1'000'000, Qt::UTC)
                .toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzzZ")),
            seg ? csvText(seg->segment.name) : QString(), seg ? segmentModelName(seg->model) : QString(),
            cell(p.truth.x()), cell(p.truth.y()), cell(p.rf.x()), cell(p.rf.y()), cell(p.rfError),
            QString::number(p.clean ? 1 : 0) };
        const auto estimator = [&](Estimator e) {
            const OptionalPoint &o = p.output(e);
            expected << (o ? cell(o->x()) : QString()) << (o ? cell(o->y()) : QString())
                     << (o ? cell(p.error(e)) : QString());
        };
        estimator(Estimator::EkfRaw);
        estimator(Estimator::EkfClean);
        expected << QString::number(p.gated ? 1 : 0);
        estimator(Estimator::SmoothRaw);
        estimator(Estimator::ImmClean);
        QCOMPARE(lines[int(i) + 1], expected.join(QLatin1Char(',')));
    }
}

void TestTableExport::fastUtcTimeMatchesQDateTime()
{
    // Every day boundary, leap years (1900 no, 2000 yes), and random instants 1900–2099.
    const auto reference = [](TimeNs t) {
        TimeNs ms = t / 1'000'000;
        if (t % 1'000'000 < 0)
            --ms;
        return QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC)
            .toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzzZ"));
    };
    QRandomGenerator random(7);
    const TimeNs lo = -2'208'988'800'000'000'000; // 1900-01-01
    const TimeNs hi = 4'102'444'800'000'000'000; // 2100-01-01
    for (int i = 0; i < 20000; ++i) {
        const TimeNs t = lo + TimeNs(random.bounded(double(hi - lo)));
        char buf[24];
        QCOMPARE(formatUtcMs(t, buf), std::size_t(24));
        QCOMPARE(QString::fromLatin1(buf, 24), reference(t));
    }
    for (const TimeNs t :
        { lo, hi - 1, TimeNs(0), TimeNs(-1), TimeNs(951'782'400'000'000'000) /* 2000-02-29 */,
            TimeNs(-2'203'891'200'000'000'000) /* 1900-03-01 */ }) {
        char buf[24];
        QCOMPARE(formatUtcMs(t, buf), std::size_t(24));
        QCOMPARE(QString::fromLatin1(buf, 24), reference(t));
        QCOMPARE(formatUtcMs(t), reference(t));
    }
}

void TestTableExport::headersCarryUnits()
{
    const AnalysisResult r = syntheticResult();
    const QStringList seg = splitCsv(csvLines(segmentsCsv(r))[0]);
    for (const QString &h : seg)
        if (h.startsWith(QLatin1String("rf_")) || h.startsWith(QLatin1String("ekf_")))
            QVERIFY2(h.endsWith(QLatin1String("_m")), qPrintable(h));
    QVERIFY(seg.contains(QStringLiteral("start_s")));
    const QStringList overall = splitCsv(csvLines(overallCsv(r))[0]);
    QCOMPARE(overall.mid(3),
        QStringList({ QStringLiteral("min_m"), QStringLiteral("max_m"), QStringLiteral("mean_m"),
            QStringLiteral("std_m"), QStringLiteral("median_m"), QStringLiteral("p90_m"),
            QStringLiteral("rmse_m") }));
    QVERIFY(QString::fromUtf8(segmentsMarkdown(r)).contains(QLatin1String("mean (m)")));
    QVERIFY(QString::fromUtf8(segmentsLatex(r)).contains(QLatin1String("mean (m)")));
}

void TestTableExport::latexEscape_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("plain") << QStringLiteral("S1") << QStringLiteral("S1");
    QTest::newRow("backslash") << QStringLiteral("a\\b") << QStringLiteral("a\\textbackslash{}b");
    QTest::newRow("amp percent dollar hash") << QStringLiteral("&%$#") << QStringLiteral("\\&\\%\\$\\#");
    QTest::newRow("underscore braces") << QStringLiteral("_{}") << QStringLiteral("\\_\\{\\}");
    QTest::newRow("tilde caret") << QStringLiteral("~^")
                                 << QStringLiteral("\\textasciitilde{}\\textasciicircum{}");
    QTest::newRow("less greater bar")
        << QStringLiteral("<>|") << QStringLiteral("\\ensuremath{<}\\ensuremath{>}\\ensuremath{|}");
    QTest::newRow("newline") << QStringLiteral("a\n\nb") << QStringLiteral("a  b");
}

void TestTableExport::latexEscape()
{
    QFETCH(QString, text);
    QFETCH(QString, expected);
    QCOMPARE(skytrace::latexEscape(text), expected);
}

void TestTableExport::markdownEscapesNames()
{
    const QString md = QString::fromUtf8(segmentsMarkdown(syntheticResult()));
    QVERIFY(md.contains(QLatin1String("S\\_1 & 50% $\\#{}")));
    QVERIFY(md.contains(QLatin1String("a\\\\b~c^d\\<e\\>\\|f")));
    // Every line of a table has the same number of cells (no name broke the table), and the tables
    // hold the five segments between them.
    int cells = -1;
    int segments = 0;
    for (const QString &line : md.split(QLatin1Char('\n'))) {
        if (!line.startsWith(QLatin1Char('|'))) {
            cells = -1;
            continue;
        }
        const int n = int(line.count(QRegularExpression(QStringLiteral("(?<!\\\\)\\|"))));
        if (cells < 0) {
            cells = n;
            QCOMPARE(n % 2, 0);
            segments += (n - 2) / 2;
        }
        QCOMPARE(n, cells);
    }
    QCOMPARE(segments, 5);
}

void TestTableExport::latexBoldIsLowerOfPair()
{
    auto project = loadProject(demoProjectPath());
    QVERIFY2(project, project ? "" : qPrintable(project.error().toString()));
    auto run = runAnalysis(*project);
    QVERIFY2(run, run ? "" : qPrintable(run.error().toString()));
    const AnalysisResult &r = run->result;
    std::vector<const SegmentResult *> segs;
    for (const SegmentResult &s : r.segments)
        if (s.model != SegmentModel::Excluded)
            segs.push_back(&s);
    QVERIFY(segs.size() >= 8);

    const auto tables = parseTexTables(QString::fromUtf8(segmentsLatex(r)));
    std::size_t seg = 0;
    int boldCells = 0;
    const std::pair<const char *, double ErrorStatistics::*> rows[]
        = { { "min", &ErrorStatistics::min }, { "max", &ErrorStatistics::max },
              { "mean", &ErrorStatistics::mean }, { "std", &ErrorStatistics::std } };
    for (const auto &table : tables) {
        QCOMPARE(table.size(), std::size_t(4));
        const std::size_t inTable = table.begin()->second.size() / 2;
        for (const auto &[label, member] : rows) {
            const auto &cells = table.at(QLatin1String(label));
            QCOMPARE(cells.size(), 2 * inTable);
            for (std::size_t j = 0; j < inTable; ++j) {
                const SegmentResult &s = *segs[seg + j];
                const double rf = s.rfClean.*member;
                const double ekf = s.statistics(Estimator::EkfClean).*member;
                const TexCell &a = cells[2 * j];
                const TexCell &b = cells[2 * j + 1];
                if (!std::isfinite(rf) || !std::isfinite(ekf)) {
                    QVERIFY(!a.bold && !b.bold);
                    continue;
                }
                QCOMPARE(a.value, std::round(rf * 100) / 100);
                QCOMPARE(b.value, std::round(ekf * 100) / 100);
                // Independent of the exporter: the lower printed value is bold, the other not.
                if (a.value < b.value) {
                    QVERIFY2(a.bold && !b.bold,
                        qPrintable(QStringLiteral("%1 %2").arg(s.segment.name, QLatin1String(label))));
                } else if (b.value < a.value) {
                    QVERIFY2(b.bold && !a.bold,
                        qPrintable(QStringLiteral("%1 %2").arg(s.segment.name, QLatin1String(label))));
                } else {
                    QVERIFY(!a.bold && !b.bold);
                }
                boldCells += int(a.bold) + int(b.bold);
            }
        }
        seg += inTable;
    }
    QCOMPARE(seg, segs.size());
    QVERIFY(boldCells > int(segs.size())); // the demo has bold cells on both sides
}

void TestTableExport::latexSplitsLongTables()
{
    AnalysisResult r = syntheticResult();
    const auto base = r.segments;
    for (int i = 0; i < 2; ++i)
        r.segments.insert(r.segments.end(), base.begin(), base.end()); // 15 segments
    r.segments.resize(11);
    // As many a part as fit a column, the parts as even as that allows (the names are wide: 2 a part).
    const QString tex = QString::fromUtf8(segmentsLatex(r));
    const std::vector<int> parts = latexTableSegments(tex);
    QCOMPARE(parts, std::vector<int>({ 2, 2, 2, 2, 2, 1 }));
    QCOMPARE(tex.count(QLatin1String("\\begin{table}")), 6);
    QCOMPARE(tex.count(QLatin1String("\\end{table}")), 6);
    QVERIFY(tex.contains(QLatin1String("part 6 of 6.}")));
    QCOMPARE(latexTableSegments(QString::fromUtf8(segmentsLatex(r, 1))), std::vector<int>(11, 1));
    // A larger maximum than fits changes nothing; a smaller one splits further.
    QCOMPARE(segmentsLatex(r, 11), segmentsLatex(r));
    r.segments = base;
    for (SegmentResult &s : r.segments)
        s.segment.name = QStringLiteral("S%1").arg(&s - r.segments.data() + 1);
    QCOMPARE(latexTableSegments(QString::fromUtf8(segmentsLatex(r))), std::vector<int>({ 3, 2 }));
    QCOMPARE(latexTableSegments(QString::fromUtf8(segmentsLatex(r, 2))), std::vector<int>({ 2, 2, 1 }));
    // No segment at all: one empty table, as before.
    r.segments.clear();
    QCOMPARE(latexTableSegments(QString::fromUtf8(segmentsLatex(r))), std::vector<int>({ 0 }));
}

void TestTableExport::latexCompiles()
{
    const QString pdflatex = QStandardPaths::findExecutable(QStringLiteral("pdflatex"));
    if (pdflatex.isEmpty())
        QSKIP("pdflatex not installed");
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const AnalysisResult r = syntheticResult();
    {
        QFile f(dir.filePath(QStringLiteral("segments.tex")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(segmentsLatex(r, 3));
        QFile doc(dir.filePath(QStringLiteral("paper.tex")));
        QVERIFY(doc.open(QIODevice::WriteOnly));
        // The paper's preamble; multirow only where installed (the fragment does not need it).
        const bool multirow = !QStandardPaths::findExecutable(QStringLiteral("kpsewhich")).isEmpty() && [] {
            QProcess k;
            k.start(QStringLiteral("kpsewhich"), { QStringLiteral("multirow.sty") });
            return k.waitForFinished(30000) && k.exitCode() == 0;
        }();
        doc.write("\\documentclass{article}\n\\usepackage{booktabs}\n");
        if (multirow)
            doc.write("\\usepackage{multirow}\n");
        doc.write("\\usepackage[table]{xcolor}\n\\begin{document}\n\\input{segments.tex}\n\\end{document}\n");
    }
    const auto [compiled, log] = runPdflatex(pdflatex, dir.path());
    QVERIFY2(compiled, log.right(2000).constData());
    QVERIFY(QFileInfo(dir.filePath(QStringLiteral("paper.pdf"))).size() > 1000);
    QVERIFY(!log.contains("Undefined control sequence"));
    QVERIFY(!log.contains("Missing character"));

    // The hostile names print as themselves.
    const QString pdftotext = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
    if (pdftotext.isEmpty())
        return;
    QProcess t;
    t.start(pdftotext, { dir.filePath(QStringLiteral("paper.pdf")), QStringLiteral("-") });
    QVERIFY(t.waitForFinished(60000));
    const QString text = QString::fromUtf8(t.readAllStandardOutput());
    // (OT1 draws \\_ as a rule, which pdftotext reads as a space.)
    QVERIFY2(text.contains(QRegularExpression(QStringLiteral("S[_ ]1 & 50% \\$#\\{\\}"))), qPrintable(text));
    // (A name too long for its share of the column wraps: compared without the line breaks.)
    const QString squeezed = QString(text).remove(QRegularExpression(QStringLiteral("\\s")));
    QVERIFY2(squeezed.contains(QLatin1String("=HYPERLINK(\"x\")"))
            || squeezed.contains(QStringLiteral("=HYPERLINK(”x”)")),
        qPrintable(text));
    QVERIFY2(text.contains(QLatin1String("a\\b")), qPrintable(text));
    QVERIFY2(text.contains(QLatin1String("d<e>|f")), qPrintable(text));
}

// Each part of segments.tex fits one column of a two-column paper: compiled as it is written (the demo's
// and a 48-segment flight's) in article on letter and A4 paper and in IEEEtran, pdflatex reports no
// overfull box; each part's natural width, measured by TeX, is within the column and close to what
// the exporter computed; the first page renders with ink on it.
void TestTableExport::latexFitsTwoColumnPapers_data()
{
    QTest::addColumn<QString>("flight");
    QTest::addColumn<QString>("documentClass");
    QTest::addColumn<QString>("classFile");
    for (const char *flight : { "demo", "48 segments" }) {
        QTest::addRow("%s, article", flight)
            << QString::fromLatin1(flight) << QStringLiteral("\\documentclass[twocolumn]{article}")
            << QStringLiteral("article.cls");
        QTest::addRow("%s, article a4", flight)
            << QString::fromLatin1(flight) << QStringLiteral("\\documentclass[a4paper,twocolumn]{article}")
            << QStringLiteral("article.cls");
        QTest::addRow("%s, IEEEtran", flight)
            << QString::fromLatin1(flight) << QStringLiteral("\\documentclass[conference]{IEEEtran}")
            << QStringLiteral("IEEEtran.cls");
    }
}

void TestTableExport::latexFitsTwoColumnPapers()
{
    QFETCH(QString, flight);
    QFETCH(QString, documentClass);
    QFETCH(QString, classFile);
    const QString pdflatex = QStandardPaths::findExecutable(QStringLiteral("pdflatex"));
    if (pdflatex.isEmpty())
        QSKIP("pdflatex not installed");
    if (classFile != QLatin1String("article.cls") && !kpsewhichFinds(classFile))
        QSKIP(qPrintable(classFile + QStringLiteral(" not installed (Debian: texlive-publishers)")));

    AnalysisResult r;
    if (flight == QLatin1String("demo")) {
        auto project = loadProject(demoProjectPath());
        QVERIFY2(project, project ? "" : qPrintable(project.error().toString()));
        auto run = runAnalysis(*project);
        QVERIFY2(run, run ? "" : qPrintable(run.error().toString()));
        r = std::move(run->result);
    } else {
        r = longFlightResult();
    }
    const QByteArray fragment = segmentsLatex(r);
    const QString tex = QString::fromUtf8(fragment);
    QVERIFY(!tex.contains(QLatin1String("resizebox")));

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    {
        QFile f(dir.filePath(QStringLiteral("segments.tex")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(fragment);
        QFile doc(dir.filePath(QStringLiteral("paper.tex")));
        QVERIFY(doc.open(QIODevice::WriteOnly));
        const QByteArray text
            = "Passive RF localisation of small drones is judged against the GPS log of the "
              "flight, segment by segment, with the filter tuned to each manoeuvre. ";
        QByteArray paragraphs;
        for (int i = 0; i < 6; ++i)
            paragraphs += text.repeated(6) + "\n\n";
        // The paper's preamble and body, with the tabular environment wrapped so that TeX reports the
        // natural width of each part (the box it sets is the same).
        doc.write(documentClass.toUtf8()
            + "\n\\usepackage{booktabs}\n\\usepackage[table]{xcolor}\n\\begin{document}\n"
              "\\title{Skytrace tables}\\author{Test}\\maketitle\n"
              "\\newsavebox\\partbox\n\\let\\plaintabular\\tabular\n\\let\\endplaintabular\\endtabular\n"
              "\\renewenvironment{tabular}{\\begin{lrbox}{\\partbox}\\plaintabular}"
              "{\\endplaintabular\\end{lrbox}\\typeout{part-width=\\the\\wd\\partbox}\\usebox\\partbox}\n"
              "\\typeout{column-width=\\the\\columnwidth}\n"
            + paragraphs.left(paragraphs.indexOf("\n\n") + 2) + "\\input{segments.tex}\n"
            + paragraphs.repeated(3) + "\\end{document}\n");
    }
    // SKYTRACE_TEST_KEEP=DIR keeps the fragment, the paper and its first page to look at.
    const QString keepDir = qEnvironmentVariable("SKYTRACE_TEST_KEEP");
    const auto keep = [&](const QString &file) {
        if (keepDir.isEmpty())
            return;
        QDir().mkpath(keepDir);
        const QString to = QDir(keepDir).filePath(
            QString::fromLatin1(QTest::currentDataTag())
                .replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9]+")), QStringLiteral("-"))
            + QLatin1Char('-') + file);
        QFile::remove(to);
        QFile::copy(dir.filePath(file), to);
    };
    const auto [compiled, output] = runPdflatex(pdflatex, dir.path());
    QVERIFY2(compiled, output.right(2000).constData());
    keep(QStringLiteral("segments.tex"));
    keep(QStringLiteral("paper.pdf"));
    QFile logFile(dir.filePath(QStringLiteral("paper.log")));
    QVERIFY(logFile.open(QIODevice::ReadOnly));
    const QString log = QString::fromUtf8(logFile.readAll());

    // No overfull box at all (the table running over the other column), no float TeX could not place.
    QStringList overfull;
    for (const QString &line : log.split(QLatin1Char('\n')))
        if (line.startsWith(QLatin1String("Overfull \\hbox")))
            overfull << line;
    QVERIFY2(overfull.isEmpty(), qPrintable(overfull.join(QLatin1Char('\n'))));
    QVERIFY(!log.contains(QLatin1String("Float too large")));
    QVERIFY(!log.contains(QLatin1String("Too many unprocessed floats")));

    // Each part within the column, and the exporter's width within a point of TeX's.
    const auto column = QRegularExpression(QStringLiteral("column-width=([0-9.]+)pt")).match(log);
    QVERIFY(column.hasMatch());
    const double columnWidth = column.captured(1).toDouble();
    std::vector<double> measured;
    for (auto it = QRegularExpression(QStringLiteral("part-width=([0-9.]+)pt")).globalMatch(log);
         it.hasNext();)
        measured.push_back(it.next().captured(1).toDouble());
    std::vector<double> computed;
    for (auto it = QRegularExpression(QStringLiteral("^%% Part \\d+ of \\d+: .*, ([0-9.]+)pt wide\\.$"),
             QRegularExpression::MultilineOption)
                       .globalMatch(tex);
         it.hasNext();)
        computed.push_back(it.next().captured(1).toDouble());
    const std::vector<int> parts = latexTableSegments(tex);
    QCOMPARE(measured.size(), parts.size());
    QCOMPARE(computed.size(), parts.size());
    QCOMPARE(std::accumulate(parts.begin(), parts.end(), 0),
        int(std::count_if(r.segments.begin(), r.segments.end(),
            [](const SegmentResult &s) { return s.model != SegmentModel::Excluded; })));
    QVERIFY(parts.size() > 1);
    QCOMPARE(tex.count(QLatin1String("\\begin{table*}")), 0); // no part needs both columns here
    for (std::size_t i = 0; i < parts.size(); ++i) {
        qInfo("part %d: %d segments, %.2f pt (computed %.1f pt) of a %.1f pt column", int(i + 1), parts[i],
            measured[i], computed[i], columnWidth);
        QVERIFY(measured[i] <= columnWidth);
        QVERIFY(measured[i] <= kSegmentsColumnWidthPt);
        // Never wider than computed; in Computer Modern (article) within 3 pt of it (ligatures and
        // kerns the exporter leaves out). IEEEtran sets Times, narrower.
        const QString message = QStringLiteral("part %1: TeX %2 pt, computed %3 pt")
                                    .arg(i + 1)
                                    .arg(measured[i])
                                    .arg(computed[i]);
        QVERIFY2(measured[i] <= computed[i] + 0.3, qPrintable(message));
        if (classFile == QLatin1String("article.cls"))
            QVERIFY2(computed[i] - measured[i] <= 3.0, qPrintable(message));
    }

    // The first page, rendered: a PNG with ink on it.
    const QString pdftoppm = QStandardPaths::findExecutable(QStringLiteral("pdftoppm"));
    if (pdftoppm.isEmpty())
        QSKIP("pdftoppm not installed: the page was not rendered");
    // pdftoppm on the first page into <stem>.<format>.
    const auto render = [&](const QStringList &options, const QString &stem) {
        QProcess r;
        r.setWorkingDirectory(dir.path());
        r.start(pdftoppm,
            QStringList { QStringLiteral("-f"), QStringLiteral("1"), QStringLiteral("-l"),
                QStringLiteral("1"), QStringLiteral("-singlefile") }
                + options + QStringList { QStringLiteral("paper.pdf"), stem });
        return r.waitForFinished(60000) && r.exitStatus() == QProcess::NormalExit && r.exitCode() == 0;
    };
    QVERIFY(render(
        { QStringLiteral("-r"), QStringLiteral("110"), QStringLiteral("-png") }, QStringLiteral("page")));
    QFile png(dir.filePath(QStringLiteral("page.png")));
    QVERIFY(png.open(QIODevice::ReadOnly));
    keep(QStringLiteral("page.png"));
    const QByteArray pngBytes = png.readAll();
    QVERIFY(pngBytes.startsWith("\x89PNG\r\n\x1a\n"));
    QVERIFY2(pngBytes.size() > 20000, qPrintable(QString::number(pngBytes.size())));
    // The same page as a PPM (a text header, then RGB bytes): text and the models' colours of the
    // table's header on it.
    QVERIFY(render({ QStringLiteral("-r"), QStringLiteral("30") }, QStringLiteral("small")));
    QFile ppm(dir.filePath(QStringLiteral("small.ppm")));
    QVERIFY(ppm.open(QIODevice::ReadOnly));
    const QByteArray small = ppm.readAll();
    const auto header = QRegularExpression(QStringLiteral("^P6\\s+(\\d+)\\s+(\\d+)\\s+255\\s"))
                            .match(QString::fromLatin1(small.left(64)));
    QVERIFY(header.hasMatch());
    const qsizetype pixels = header.captured(1).toLongLong() * header.captured(2).toLongLong();
    QVERIFY(small.size() >= 3 * pixels + header.capturedLength());
    qsizetype dark = 0;
    qsizetype coloured = 0;
    for (qsizetype i = small.size() - 3 * pixels; i < small.size(); i += 3) {
        const int r = uchar(small[i]), g = uchar(small[i + 1]), b = uchar(small[i + 2]);
        dark += std::max({ r, g, b }) < 200;
        coloured += std::max({ r, g, b }) - std::min({ r, g, b }) > 60;
    }
    QVERIFY2(dark > pixels / 50, qPrintable(QStringLiteral("%1 dark of %2").arg(dark).arg(pixels)));
    QVERIFY2(
        coloured > pixels / 1000, qPrintable(QStringLiteral("%1 coloured of %2").arg(coloured).arg(pixels)));
}

// segments.md is split as segments.tex is: the same segments in each part, each part a table of its
// own with the notes of its segments under it.
void TestTableExport::markdownSplitsLikeLatex()
{
    const AnalysisResult r = longFlightResult();
    const QString md = QString::fromUtf8(segmentsMarkdown(r));
    const QString tex = QString::fromUtf8(segmentsLatex(r));
    const std::vector<int> parts = markdownTableSegments(md);
    QVERIFY(parts.size() > 1);
    QCOMPARE(parts, latexTableSegments(tex));
    QCOMPARE(markdownTableSegments(QString::fromUtf8(segmentsMarkdown(r, 2))),
        latexTableSegments(QString::fromUtf8(segmentsLatex(r, 2))));
    // Each part: "**Part i of n**", its table, then the findings of its own segments.
    const QStringList chunks
        = md.split(QRegularExpression(QStringLiteral("\\n\\*\\*Part \\d+ of \\d+\\*\\*\\n")));
    QCOMPARE(chunks.size(), qsizetype(parts.size()) + 1);
    QVERIFY(md.contains(QStringLiteral("**Part %1 of %1**").arg(parts.size())));
    const QStringList texParts = tex.split(QRegularExpression(QStringLiteral("\\\\begin\\{table\\*?\\}")));
    QCOMPARE(texParts.size(), qsizetype(parts.size()) + 1);
    int findings = 0;
    for (qsizetype i = 1; i < chunks.size(); ++i) {
        const QString &chunk = chunks[i];
        // The table's lines: a header, the alignment row and the four statistics, with equal cell counts.
        QStringList table;
        for (const QString &line : chunk.split(QLatin1Char('\n')))
            if (line.startsWith(QLatin1Char('|')))
                table << line;
        QCOMPARE(table.size(), qsizetype(6));
        for (const QString &line : table)
            QCOMPARE(line.count(QLatin1Char('|')), table[0].count(QLatin1Char('|')));
        // The same findings as the LaTeX part (one "- " line each, one sentence each there).
        const qsizetype notes = chunk.count(QRegularExpression(
            QStringLiteral("^- .*(lost track|inconsistent)"), QRegularExpression::MultilineOption));
        QCOMPARE(notes,
            texParts[i].count(QRegularExpression(QStringLiteral("run\\) (lost track|inconsistent):"))));
        QCOMPARE(chunk.contains(QStringLiteral("Findings:")), notes > 0);
        findings += int(notes);
    }
    QVERIFY(findings > 10);
    QVERIFY(md.contains(QStringLiteral("| Loop %1 %3‡ (Singer, n = ")));
    QVERIFY(tex.contains(QLatin1String("\\textbf{Loop \\%1 \\%3}")));
    QCOMPARE(
        md.count(QLatin1String("Findings:")), tex.count(QLatin1String("the EKF lost track on the clean")));
}

QTEST_GUILESS_MAIN(TestTableExport)
#include "tst_tableexport.moc"
