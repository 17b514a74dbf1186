// Golden outputs: the headless run's tables and report of three experiments — the demo as shipped,
// the demo with every option on (gating, smoother, IMM), and the real air-2s flight with simulated RF
// estimates and a mix of CV/CT/CA/excluded segments — compared against files committed before the
// estimator/model refactor of issue #12. A refactor must not change a number: the text is compared
// exactly and every number to a relative 1e-9 (round-off of an equivalent formula or of another
// optimisation level changes the last of 17 digits, a changed result changes far more).
//
// Normalised before comparing: absolute paths (source tree and output folder) and the version string in
// report.json. points.csv is compared by column prefix: the DESIGN §9 columns come first and stay
// unchanged; columns added later (documented in CHANGELOG.md) may follow them.
//
// After a deliberate change of the outputs: SKYTRACE_UPDATE_GOLDEN=1 ctest -R golden rewrites the
// expected files; review the diff before committing it.

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

namespace {

const QString kBinary = QStringLiteral(SKYTRACE_BINARY_DIR "/app/skytrace");
const QString kSource = QStringLiteral(SKYTRACE_SOURCE_DIR);
const QString kGolden = QStringLiteral(SKYTRACE_TEST_DATA_DIR "/golden/");
const QStringList kCompared { QStringLiteral("report.json"), QStringLiteral("overall.csv"),
    QStringLiteral("segments.csv"), QStringLiteral("segments.md"), QStringLiteral("segments.tex"),
    QStringLiteral("points.csv") };

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QByteArray normalised(QByteArray text, const QString &outDir)
{
    text.replace(QDir(outDir).canonicalPath().toUtf8(), "@OUT@");
    text.replace(QDir(kSource).canonicalPath().toUtf8(), "@SRC@");
    static const QRegularExpression version(QStringLiteral("\"skytrace_version\": \"[^\"]*\""));
    return QString::fromUtf8(text).replace(version, QStringLiteral("\"skytrace_version\": \"@\"")).toUtf8();
}

// The same text with the same numbers, each to a relative kTolerance.
constexpr double kTolerance = 1e-9;

bool sameLine(const QByteArray &expected, const QByteArray &actual)
{
    if (expected == actual)
        return true;
    static const QRegularExpression number(QStringLiteral(R"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)"));
    const QString e = QString::fromUtf8(expected), a = QString::fromUtf8(actual);
    auto ie = number.globalMatch(e), ia = number.globalMatch(a);
    qsizetype pe = 0, pa = 0;
    while (ie.hasNext() && ia.hasNext()) {
        const QRegularExpressionMatch me = ie.next(), ma = ia.next();
        if (QStringView(e).mid(pe, me.capturedStart() - pe)
            != QStringView(a).mid(pa, ma.capturedStart() - pa))
            return false;
        const double x = me.captured().toDouble(), y = ma.captured().toDouble();
        if (!(std::abs(x - y) <= kTolerance * std::max(std::abs(x), std::abs(y)) + 1e-300))
            return false;
        pe = me.capturedEnd();
        pa = ma.capturedEnd();
    }
    return !ie.hasNext() && !ia.hasNext() && QStringView(e).mid(pe) == QStringView(a).mid(pa);
}

// `actual` starts with the comma-separated fields of `expected` (columns added later may follow).
bool samePrefixColumns(const QByteArray &expected, const QByteArray &actual)
{
    const QList<QByteArray> e = expected.split(','), a = actual.split(',');
    if (a.size() < e.size())
        return false;
    for (qsizetype i = 0; i < e.size(); ++i)
        if (!sameLine(e[i], a[i]))
            return false;
    return true;
}

// The first line where the two differ, for the failure message.
QString firstDifference(const QByteArray &expected, const QByteArray &actual, bool columnPrefix)
{
    const QList<QByteArray> e = expected.split('\n'), a = actual.split('\n');
    if (e.size() != a.size())
        return QStringLiteral("%1 lines expected, %2 written").arg(e.size()).arg(a.size());
    for (qsizetype i = 0; i < e.size(); ++i) {
        const bool same = columnPrefix ? samePrefixColumns(e[i], a[i]) : sameLine(e[i], a[i]);
        if (!same)
            return QStringLiteral("line %1: expected «%2», written «%3»")
                .arg(i + 1)
                .arg(QString::fromUtf8(e[i].left(200)), QString::fromUtf8(a[i].left(200)));
    }
    return {};
}

} // namespace

class TestGolden : public QObject
{
    Q_OBJECT
private slots:
    void outputsUnchanged_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("project");
        QTest::newRow("demo") << QStringLiteral("demo")
                              << kSource + QStringLiteral("/resources/demo/demo.skytrace.json");
        QTest::newRow("demo-all") << QStringLiteral("demo-all")
                                  << kGolden + QStringLiteral("demo-all/project.skytrace.json");
        QTest::newRow("air2s-sim") << QStringLiteral("air2s-sim")
                                   << kGolden + QStringLiteral("air2s-sim/project.skytrace.json");
    }

    void outputsUnchanged()
    {
        QFETCH(QString, name);
        QFETCH(QString, project);
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const QString out = tmp.filePath(QStringLiteral("out"));
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        env.insert(QStringLiteral("SKYTRACE_LANG"), QStringLiteral("en"));
        p.setProcessEnvironment(env);
        p.start(kBinary,
            { QStringLiteral("--headless"), QStringLiteral("--project"), project, QStringLiteral("--out"),
                out, QStringLiteral("--formats"), QStringLiteral("png"), QStringLiteral("--dpi"),
                QStringLiteral("50") });
        QVERIFY(p.waitForFinished(120000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());

        const QString expectedDir = kGolden + name + QStringLiteral("/expected/");
        const bool update = qEnvironmentVariableIntValue("SKYTRACE_UPDATE_GOLDEN") == 1;
        if (update)
            QVERIFY(QDir().mkpath(expectedDir));
        for (const QString &file : kCompared) {
            const QByteArray actual = normalised(readAll(out + QLatin1Char('/') + file), out);
            QVERIFY2(!actual.isEmpty(), qPrintable(file + QStringLiteral(" not written")));
            if (update) {
                QFile f(expectedDir + file);
                QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
                QCOMPARE(f.write(actual), actual.size());
                continue;
            }
            const QByteArray expected = readAll(expectedDir + file);
            QVERIFY2(!expected.isEmpty(), qPrintable(expectedDir + file + QStringLiteral(" missing")));
            const QString diff = firstDifference(expected, actual, file == QLatin1String("points.csv"));
            QVERIFY2(diff.isEmpty(), qPrintable(QStringLiteral("%1/%2: %3").arg(name, file, diff)));
        }
        if (update)
            qWarning("golden files of %s rewritten in %s", qPrintable(name), qPrintable(expectedDir));
    }
};

QTEST_GUILESS_MAIN(TestGolden)
#include "tst_golden.moc"
