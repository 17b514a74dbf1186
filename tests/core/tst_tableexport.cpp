// The tables of DESIGN §9: CSV neutralised against formula injection with numbers left plain, LaTeX
// escaping, the LaTeX fragment compiled by pdflatex (when installed) with the bold cells checked
// against the lower value of each RF/EKF pair taken from the results, and the long table split.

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

#include <cmath>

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
        if (line.startsWith(QLatin1String("\\begin{table}")))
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

QString demoProjectPath() { return QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"); }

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
    // Every table line has the same number of cells (no name broke the table).
    int cells = -1;
    for (const QString &line : md.split(QLatin1Char('\n'))) {
        if (!line.startsWith(QLatin1Char('|')))
            continue;
        const int n = int(line.count(QRegularExpression(QStringLiteral("(?<!\\\\)\\|"))));
        if (cells < 0)
            cells = n;
        QCOMPARE(n, cells);
    }
    QCOMPARE(cells, 2 + 2 * 5);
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
    r.segments.resize(11); // like the paper: 6 + 5
    const QString tex = QString::fromUtf8(segmentsLatex(r));
    QCOMPARE(tex.count(QLatin1String("\\begin{table}")), 2);
    QCOMPARE(tex.count(QLatin1String("\\end{table}")), 2);
    const auto tables = parseTexTables(tex);
    QCOMPARE(tables.size(), std::size_t(2));
    QCOMPARE(tables[0].at(QStringLiteral("mean")).size(), std::size_t(12));
    QCOMPARE(tables[1].at(QStringLiteral("mean")).size(), std::size_t(10));
    QCOMPARE(QString::fromUtf8(segmentsLatex(r, 11)).count(QLatin1String("\\begin{table}")), 1);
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
    QProcess p;
    p.setWorkingDirectory(dir.path());
    p.start(pdflatex,
        { QStringLiteral("-interaction=nonstopmode"), QStringLiteral("-halt-on-error"),
            QStringLiteral("paper.tex") });
    QVERIFY(p.waitForFinished(120000));
    const QByteArray log = p.readAllStandardOutput();
    QVERIFY2(p.exitCode() == 0, log.right(2000).constData());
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
    QVERIFY2(
        text.contains(QLatin1String("=HYPERLINK(\"x\")")) || text.contains(QStringLiteral("=HYPERLINK(”x”)")),
        qPrintable(text));
    QVERIFY2(text.contains(QLatin1String("a\\b")), qPrintable(text));
    QVERIFY2(text.contains(QLatin1String("d<e>|f")), qPrintable(text));
}

QTEST_GUILESS_MAIN(TestTableExport)
#include "tst_tableexport.moc"
