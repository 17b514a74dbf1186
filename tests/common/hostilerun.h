#pragma once

// What the hostile-input tests share (tests/hostile/tst_*.cpp): running the real `skytrace --headless`
// binary with a time limit, a small good experiment written at test time (a straight 60 s flight near
// Raleigh) and the bad-input contract of DESIGN §9 checked on a run's stderr.

#include <QByteArray>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QTest>

namespace skytrace::test {

inline const QString kBinary = QStringLiteral(SKYTRACE_BINARY_DIR "/app/skytrace");

struct Run
{
    int exitCode = -1; // -1: did not finish within the time limit (killed), -2: crashed
    QString err;
    qint64 ms = 0;
};

// Runs `program` (offscreen) with a time limit.
inline Run runProgram(const QString &program, const QStringList &args, int timeoutMs = 60000)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    p.setProcessEnvironment(env);
    QElapsedTimer timer;
    timer.start();
    p.start(program, args);
    Run r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        r.err = QString::fromUtf8(p.readAllStandardError());
        return r;
    }
    r.ms = timer.elapsed();
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

inline Run runSkytrace(const QStringList &args, int timeoutMs = 60000)
{
    return runProgram(kBinary, args, timeoutMs);
}

inline void writeFile(const QString &path, const QByteArray &data)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(data) != data.size())
        qFatal("cannot write %s", qPrintable(path));
}

// A straight 60 s flight near Raleigh, truth at 10 Hz, estimates at 1 Hz (as tst_headless).
inline QByteArray truthCsv(int badRows = 0, const QByteArray &badTime = {})
{
    QByteArray csv = "time,lat,lon,alt\n";
    for (int i = 0; i <= 600; ++i) {
        const double t = i * 0.1;
        const QByteArray time = i >= 300 && i < 300 + badRows
            ? badTime
            : QStringLiteral("2024-05-14T14:00:%1Z").arg(t, 6, 'f', 3, QLatin1Char('0')).toUtf8();
        csv += time + ",35.77," + QByteArray::number(-78.66 + t * 10.0 / 90000.0, 'f', 9) + ",100\n";
    }
    return csv;
}

inline QByteArray estimatesCsv()
{
    QByteArray csv = "time,lat,lon\n";
    for (int i = 1; i < 60; ++i) {
        const double t = i + 0.05;
        csv += QStringLiteral("2024-05-14T14:00:%1Z,35.7701,%2\n")
                   .arg(t, 6, 'f', 3, QLatin1Char('0'))
                   .arg(-78.66 + t * 10.0 / 90000.0, 0, 'f', 9)
                   .toUtf8();
    }
    return csv;
}

// `truth` is a path, or a whole JSON object when it starts with '{'.
inline QByteArray projectJson(const QString &truth, const QString &extra = {})
{
    const QString truthJson
        = truth.startsWith(QLatin1Char('{')) ? truth : QStringLiteral(R"({"path": "%1"})").arg(truth);
    return QStringLiteral(R"({"skytrace": 1, "truth": %1, "estimates": {"path": "rf.csv"},
        "sensors": [{"name": "A", "lat": 35.769, "lon": -78.661}, {"name": "B", "lat": 35.771, "lon": -78.659}]%2})")
        .arg(truthJson, extra)
        .toUtf8();
}

// Checks the bad-input contract on one run's stderr.
inline void checkOneLine(const Run &r, const QString &file, const QString &problem)
{
    const QStringList lines = r.err.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QVERIFY2(
        lines.size() == 1, qPrintable(QStringLiteral("%1 lines: %2").arg(lines.size()).arg(r.err.left(600))));
    const QString &line = lines.front();
    QVERIFY2(r.err.endsWith(QLatin1Char('\n')) && r.err.count(QLatin1Char('\n')) == 1,
        qPrintable(r.err.left(600)));
    QVERIFY2(line.size() <= 300,
        qPrintable(QStringLiteral("%1 characters: %2").arg(line.size()).arg(line.left(400))));
    for (const QChar c : line)
        QVERIFY2(c.unicode() >= 0x20 && c.unicode() != 0x7f, qPrintable(line));
    QVERIFY2(line.contains(file), qPrintable(QStringLiteral("does not name %1: %2").arg(file, line)));
    QVERIFY2(line.contains(problem, Qt::CaseInsensitive),
        qPrintable(QStringLiteral("does not say %1: %2").arg(problem, line)));
}

// Numbered folders for the cases of one test, under one temporary folder: each holds the good truth
// (gps.csv) and estimates (rf.csv) of the 60 s test flight.
class CaseFolders
{
public:
    bool isValid() const { return m_root.isValid(); }
    QString filePath(const QString &name) const { return m_root.filePath(name); }
    QString next()
    {
        const QString dir = m_root.filePath(QString::number(++m_case));
        QDir().mkpath(dir);
        writeFile(dir + QStringLiteral("/gps.csv"), truthCsv());
        writeFile(dir + QStringLiteral("/rf.csv"), estimatesCsv());
        return dir;
    }

private:
    QTemporaryDir m_root;
    int m_case = 0;
};

// The bytes of a file; empty when it cannot be read.
inline QByteArray readFileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A run that succeeded with a warning: exit 0 and a stderr line starting "warning: " that names
// `file` and says `problem`.
inline void checkWarning(const Run &r, const QString &file, const QString &problem)
{
    QVERIFY2(r.exitCode == 0, qPrintable(QStringLiteral("exit %1: %2").arg(r.exitCode).arg(r.err.left(600))));
    const QStringList lines = r.err.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    for (const QString &line : lines)
        if (line.startsWith(QLatin1String("warning: ")) && line.contains(file)
            && line.contains(problem, Qt::CaseInsensitive))
            return;
    QFAIL(qPrintable(
        QStringLiteral("no warning naming %1 and saying %2: %3").arg(file, problem, r.err.left(600))));
}

} // namespace skytrace::test
