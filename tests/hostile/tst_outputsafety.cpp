// Nothing of the user's is ever lost to the outputs of a headless run (issue #29): an output never
// replaces one of the run's inputs; files and folders that merely look like outputs, and files that
// other programs write into --out during the run, stay; the folder keeps its owner, group and mode;
// SIGTERM leaves no staging folder and a killed run's staging folder goes with the next run;
// symbolic links in --out and impossible figure sizes are refused before any work.

#include "hostilerun.h"
#include "smalltmpfs.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRandomGenerator>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <atomic>
#include <csignal>
#include <thread>

#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/xattr.h>
#include <unistd.h>

using namespace skytrace::test;

namespace {

QStringList entries(const QString &folder)
{
    return QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot);
}

QStringList runArgs(
    const QString &project, const QString &out, const QString &formats = QStringLiteral("svg"))
{
    return { QStringLiteral("--headless"), QStringLiteral("--project"), project, QStringLiteral("--out"), out,
        QStringLiteral("--formats"), formats };
}

// A pid no process has now.
pid_t unusedPid()
{
    for (pid_t pid = 4'000'000;; --pid)
        if (::kill(pid, 0) != 0 && errno == ESRCH)
            return pid;
}

QStringList stagingFolders(const QString &folder)
{
    return QDir(folder).entryList({ QStringLiteral("*skytrace-staging-*") }, QDir::Dirs | QDir::Hidden);
}

} // namespace

class TestOutputSafety : public QObject
{
    Q_OBJECT
    CaseFolders m_root;

    // A fresh folder with a good truth and estimates file and a project over them.
    QString caseDir()
    {
        const QString dir = m_root.next();
        writeFile(dir + QStringLiteral("/p.skytrace.json"), projectJson(QStringLiteral("gps.csv")));
        return dir;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_root.isValid());
        QVERIFY2(QFile::exists(kBinary), qPrintable(kBinary));
    }

    // --out set to the inputs' own folder: an input that shares an output's name is not replaced.
    void outputNeverReplacesAnInput_data()
    {
        QTest::addColumn<QString>("truthName");
        QTest::addColumn<QString>("projectName");
        QTest::addColumn<QString>("named"); // the line names this file in --out
        QTest::addColumn<QString>("role");
        QTest::newRow("truth named points.csv") << "points.csv"
                                                << "p.skytrace.json"
                                                << "points.csv"
                                                << "truth";
        QTest::newRow("truth named segments.csv") << "segments.csv"
                                                  << "p.skytrace.json"
                                                  << "segments.csv"
                                                  << "truth";
        QTest::newRow("project named report.json") << "gps.csv"
                                                   << "report.json"
                                                   << "report.json"
                                                   << "project";
    }
    void outputNeverReplacesAnInput()
    {
        QFETCH(QString, truthName);
        QFETCH(QString, projectName);
        QFETCH(QString, named);
        QFETCH(QString, role);
        const QString d = caseDir();
        writeFile(d + QLatin1Char('/') + truthName, truthCsv());
        const QByteArray project = projectJson(truthName);
        writeFile(d + QLatin1Char('/') + projectName, project);
        const QStringList before = entries(d);
        const Run r = runSkytrace(runArgs(d + QLatin1Char('/') + projectName, d));
        QCOMPARE(r.exitCode, 3);
        checkOneLine(r, d + QLatin1Char('/') + named, role + QStringLiteral(" input"));
        QCOMPARE(entries(d), before);
        QCOMPARE(readFileBytes(d + QLatin1Char('/') + truthName), truthCsv());
        QCOMPARE(readFileBytes(d + QLatin1Char('/') + projectName), project);
    }

    // The same file under an output's name (a hard link in --out to the truth): refused by inode.
    void hardLinkedInputIsNotReplaced()
    {
        const QString d = caseDir();
        const QString out = d + QStringLiteral("/out");
        QVERIFY(QDir().mkpath(out));
        QVERIFY(::link(QFile::encodeName(d + QStringLiteral("/gps.csv")).constData(),
                    QFile::encodeName(out + QStringLiteral("/points.csv")).constData())
            == 0);
        const Run r = runSkytrace(runArgs(d + QStringLiteral("/p.skytrace.json"), out));
        QCOMPARE(r.exitCode, 3);
        checkOneLine(r, out + QStringLiteral("/points.csv"), QStringLiteral("same file"));
        QCOMPARE(readFileBytes(d + QStringLiteral("/gps.csv")), truthCsv());
    }

    // Files and folders that look like outputs but that this run does not write are not touched; a
    // folder with the name of an output the run writes refuses the run before any work.
    void lookalikesAreKept()
    {
        const QString d = caseDir();
        const QString out = d + QStringLiteral("/out");
        QVERIFY(QDir().mkpath(out + QStringLiteral("/segments-2.png/inner")));
        writeFile(out + QStringLiteral("/segments-2.png/inner/keep.txt"), "mine\n");
        const QStringList files { QStringLiteral("trajectory.png"), QStringLiteral("speed.pdf"),
            QStringLiteral("segments-7.svg"), QStringLiteral(".skytrace-staging-notes") };
        for (const QString &name : files)
            writeFile(out + QLatin1Char('/') + name, name.toUtf8());
        const Run r
            = runSkytrace(runArgs(d + QStringLiteral("/p.skytrace.json"), out, QStringLiteral("none")));
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        for (const QString &name : files)
            QCOMPARE(readFileBytes(out + QLatin1Char('/') + name), name.toUtf8());
        QCOMPARE(readFileBytes(out + QStringLiteral("/segments-2.png/inner/keep.txt")), QByteArray("mine\n"));
        QVERIFY(QFile::exists(out + QStringLiteral("/report.json")));

        // A folder called report.json: the run stops before the analysis and the folder stays.
        const QString other = d + QStringLiteral("/other");
        QVERIFY(QDir().mkpath(other + QStringLiteral("/report.json")));
        writeFile(other + QStringLiteral("/report.json/data.txt"), "mine\n");
        const Run refused = runSkytrace(runArgs(d + QStringLiteral("/p.skytrace.json"), other));
        QCOMPARE(refused.exitCode, 3);
        checkOneLine(refused, other + QStringLiteral("/report.json"), QStringLiteral("not replaced"));
        QCOMPARE(readFileBytes(other + QStringLiteral("/report.json/data.txt")), QByteArray("mine\n"));
        QCOMPARE(entries(other), QStringList { QStringLiteral("report.json") });
    }

    // The outputs of the previous run that this run no longer writes are removed — the manifest's
    // files, unchanged since — while one the user edited since stays (with a warning).
    void staleOutputsOfThisProgramOnly()
    {
        const QString d = caseDir();
        const QString out = d + QStringLiteral("/out");
        const QString project = d + QStringLiteral("/p.skytrace.json");
        Run r = runSkytrace(runArgs(project, out, QStringLiteral("svg,pdf")));
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(QFile::exists(out + QStringLiteral("/trajectory.svg")));
        QVERIFY(QFile::exists(out + QStringLiteral("/speed.pdf")));
        QThread::msleep(20);
        writeFile(out + QStringLiteral("/speed.pdf"), "edited by hand\n");
        r = runSkytrace(runArgs(project, out, QStringLiteral("png")));
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(!QFile::exists(out + QStringLiteral("/trajectory.svg")));
        QVERIFY(!QFile::exists(out + QStringLiteral("/cdf.pdf")));
        QVERIFY(QFile::exists(out + QStringLiteral("/trajectory.png")));
        QCOMPARE(readFileBytes(out + QStringLiteral("/speed.pdf")), QByteArray("edited by hand\n"));
        QVERIFY2(r.err.contains(QStringLiteral("changed since and are kept")), qPrintable(r.err));
    }

    // Files another program writes into --out while a run puts its outputs in place are all still
    // there afterwards (10 runs, 3,000 files present, a writer creating files throughout).
    void concurrentWriterLosesNothing()
    {
        const QString d = caseDir();
        const QString out = d + QStringLiteral("/out");
        QVERIFY(QDir().mkpath(out));
        for (int i = 0; i < 3000; ++i)
            writeFile(out + QStringLiteral("/present-%1.dat").arg(i), QByteArray::number(i));
        int written = 0;
        for (int trial = 0; trial < 10; ++trial) {
            std::atomic<bool> stop = false;
            std::vector<QString> created;
            std::thread writer([&] {
                for (int i = 0; !stop; ++i) {
                    const QString path = out + QStringLiteral("/writer-%1-%2.dat").arg(trial).arg(i);
                    QFile f(path);
                    if (f.open(QIODevice::WriteOnly) && f.write("x") == 1 && f.flush())
                        created.push_back(path);
                    if (i % 64 == 0)
                        std::this_thread::yield();
                }
            });
            const Run r
                = runSkytrace(runArgs(d + QStringLiteral("/p.skytrace.json"), out, QStringLiteral("none")));
            stop = true;
            writer.join();
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
            int lost = 0;
            for (const QString &path : created)
                lost += QFile::exists(path) ? 0 : 1;
            QCOMPARE(lost, 0);
            written += int(created.size());
        }
        for (int i = 0; i < 3000; ++i)
            QVERIFY(QFile::exists(out + QStringLiteral("/present-%1.dat").arg(i)));
        qInfo("10 runs: the writer created %d files during them, none lost", written);
        QVERIFY(written > 0);
    }

    // The output folder is the same folder afterwards: owner, group, mode (set-group-id), an extended
    // attribute and its inode are kept.
    void folderOwnerAndModeKept()
    {
        if (::geteuid() != 0)
            QSKIP("changing a folder's owner needs root");
        const QString d = caseDir();
        const QString out = d + QStringLiteral("/out");
        QVERIFY(QDir().mkpath(out));
        const QByteArray path = QFile::encodeName(out);
        QVERIFY(::chown(path.constData(), 65534, 65534) == 0);
        QVERIFY(::chmod(path.constData(), 02775) == 0);
        const bool xattrs = ::setxattr(path.constData(), "user.skytrace-test", "kept", 4, 0) == 0;
        struct stat before
        { };
        QVERIFY(::stat(path.constData(), &before) == 0);
        for (int run = 0; run < 2; ++run) {
            const Run r = runSkytrace(runArgs(d + QStringLiteral("/p.skytrace.json"), out));
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        }
        struct stat after
        { };
        QVERIFY(::stat(path.constData(), &after) == 0);
        QCOMPARE(after.st_ino, before.st_ino);
        QCOMPARE(after.st_uid, uid_t(65534));
        QCOMPARE(after.st_gid, gid_t(65534));
        QCOMPARE(after.st_mode & 07777, mode_t(02775));
        if (xattrs) {
            char value[8] = {};
            QCOMPARE(::getxattr(path.constData(), "user.skytrace-test", value, sizeof value), ssize_t(4));
            QCOMPARE(QByteArray(value), QByteArray("kept"));
        }
        QVERIFY(QFile::exists(out + QStringLiteral("/report.json")));
    }

    // SIGTERM, SIGINT or SIGHUP at moments spread over a run: no staging folder is left, in --out or
    // beside it, and --out is as it was (absent for a new one).
    void terminatedRunLeavesNoStagingFolder()
    {
        const QString d = caseDir();
        const QString project = d + QStringLiteral("/p.skytrace.json");
        QElapsedTimer timer;
        timer.start();
        const Run reference = runSkytrace(runArgs(project, d + QStringLiteral("/reference")));
        QVERIFY2(reference.exitCode == 0, qPrintable(reference.err));
        const qint64 runMs = timer.elapsed();
        QRandomGenerator random(29);
        const int kSignals[] = { SIGTERM, SIGINT, SIGHUP };
        int interrupted = 0, staged = 0;
        for (int trial = 0; trial < 24; ++trial) {
            const QString parent = d + QStringLiteral("/t%1").arg(trial);
            const QString out = parent + QStringLiteral("/out");
            const bool existing = trial % 2 == 1;
            QVERIFY(QDir().mkpath(existing ? out : parent));
            if (existing)
                writeFile(out + QStringLiteral("/mine.txt"), "mine\n");
            QProcess p;
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
            p.setProcessEnvironment(env);
            p.start(kBinary, runArgs(project, out));
            QVERIFY(p.waitForStarted());
            // Every third run is signalled as soon as its staging folder exists (the handler's
            // case for certain), the others at a random moment.
            const bool whenStaged = trial % 3 == 2;
            if (whenStaged) {
                QElapsedTimer waited;
                waited.start();
                while (stagingFolders(existing ? out : parent).isEmpty() && waited.elapsed() < 30000
                    && p.state() == QProcess::Running)
                    QThread::usleep(500);
                QVERIFY2(!stagingFolders(existing ? out : parent).isEmpty(), "no staging folder was seen");
                ++staged;
            }
            const int delay = whenStaged ? 0 : int(random.bounded(double(runMs) * 1.1));
            if (whenStaged || !p.waitForFinished(delay)) {
                ::kill(pid_t(p.processId()), kSignals[trial % 3]);
                QVERIFY(p.waitForFinished(30000));
            }
            if (p.exitStatus() == QProcess::CrashExit)
                ++interrupted;
            QCOMPARE(stagingFolders(parent), QStringList());
            if (QFileInfo::exists(out))
                QCOMPARE(stagingFolders(out), QStringList());
            if (existing)
                QCOMPARE(readFileBytes(out + QStringLiteral("/mine.txt")), QByteArray("mine\n"));
        }
        qInfo("24 runs: %d ended by the signal, %d of them signalled while staging", interrupted, staged);
        QVERIFY(interrupted > 0);
    }

    // A staging folder whose run was killed (its process is gone) is removed by the next run into the
    // same --out; one that holds more than files, or whose run is alive, is left.
    void staleStagingFolderRemoved()
    {
        const QString d = caseDir();
        const QString out = d + QStringLiteral("/out");
        const QString dead = QStringLiteral("%1/.skytrace-staging-%2-abcDEF").arg(out).arg(unusedPid());
        const QString beside = QStringLiteral("%1/.out.skytrace-staging-%2-ghiJKL").arg(d).arg(unusedPid());
        const QString deep = QStringLiteral("%1/.skytrace-staging-%2-mnoPQR").arg(out).arg(unusedPid());
        const QString alive = QStringLiteral("%1/.skytrace-staging-%2-stuVWX").arg(out).arg(::getpid());
        for (const QString &folder : { dead, beside, alive })
            QVERIFY(QDir().mkpath(folder));
        QVERIFY(QDir().mkpath(deep + QStringLiteral("/sub")));
        writeFile(dead + QStringLiteral("/report.json"), "{}\n");
        writeFile(beside + QStringLiteral("/points.csv"), "x\n");
        const Run r = runSkytrace(runArgs(d + QStringLiteral("/p.skytrace.json"), out));
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(dead));
        QVERIFY(!QFileInfo::exists(beside));
        QVERIFY(QFileInfo::exists(deep + QStringLiteral("/sub")));
        QVERIFY(QFileInfo::exists(alive));
        QVERIFY2(r.err.contains(QStringLiteral("removed the staging folder of an interrupted run")),
            qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("not removed")), qPrintable(r.err));
    }

    // A symbolic link as --out: dangling or a loop is refused at once (exit 3, before the analysis);
    // one to a folder is followed and said.
    void symbolicLinkOut()
    {
        const QString d = caseDir();
        const QString project = d + QStringLiteral("/p.skytrace.json");
        const auto link = [](const QString &target, const QString &at) {
            return ::symlink(QFile::encodeName(target).constData(), QFile::encodeName(at).constData()) == 0;
        };
        QVERIFY(link(d + QStringLiteral("/nowhere"), d + QStringLiteral("/dangling")));
        Run r = runSkytrace(runArgs(project, d + QStringLiteral("/dangling")));
        QCOMPARE(r.exitCode, 3);
        checkOneLine(r, d + QStringLiteral("/dangling"), QStringLiteral("does not exist"));
        QVERIFY(!QFileInfo::exists(d + QStringLiteral("/nowhere")));

        QVERIFY(link(d + QStringLiteral("/loop-b"), d + QStringLiteral("/loop-a")));
        QVERIFY(link(d + QStringLiteral("/loop-a"), d + QStringLiteral("/loop-b")));
        r = runSkytrace(runArgs(project, d + QStringLiteral("/loop-a")));
        QCOMPARE(r.exitCode, 3);
        checkOneLine(r, d + QStringLiteral("/loop-a"), QStringLiteral("loop"));
        r = runSkytrace(runArgs(project, d + QStringLiteral("/loop-a/out")));
        QCOMPARE(r.exitCode, 3);
        checkOneLine(r, d + QStringLiteral("/loop-a/out"), QStringLiteral("loop"));

        QVERIFY(QDir().mkpath(d + QStringLiteral("/real")));
        QVERIFY(link(d + QStringLiteral("/real"), d + QStringLiteral("/via")));
        r = runSkytrace(runArgs(project, d + QStringLiteral("/via")));
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(QFileInfo(d + QStringLiteral("/via")).isSymLink());
        QVERIFY(QFile::exists(d + QStringLiteral("/real/report.json")));
        QVERIFY2(r.err.contains(QStringLiteral("is a symbolic link: the outputs go to %1/real").arg(d)),
            qPrintable(r.err));
    }

    // A new --out on a read-only file system: the line says why.
    void readOnlyMountSaysWhy()
    {
        const SmallTmpfs mountPoint("size=128k");
        if (!mountPoint.mounted())
            QSKIP("cannot mount a tmpfs here (needs root)");
        QVERIFY(::mount("tmpfs", QFile::encodeName(mountPoint.path()).constData(), "tmpfs",
                    MS_REMOUNT | MS_RDONLY, "size=128k")
            == 0);
        const QString d = caseDir();
        // Its parent is missing too (the case that named no reason), or only --out.
        for (const QString &out :
            { mountPoint.path() + QStringLiteral("/new/out"), mountPoint.path() + QStringLiteral("/out") }) {
            const Run r = runSkytrace(runArgs(d + QStringLiteral("/p.skytrace.json"), out));
            QCOMPARE(r.exitCode, 3);
            checkOneLine(r, out, QString::fromLocal8Bit(strerror(EROFS)));
        }
    }

    // Figure size × dpi too large for a PNG page: a usage error before any work.
    void impossibleFigureSizeIsAUsageError()
    {
        const QString d = caseDir();
        QStringList args = runArgs(
            d + QStringLiteral("/p.skytrace.json"), d + QStringLiteral("/out"), QStringLiteral("png"));
        args << QStringLiteral("--dpi") << QStringLiteral("2400") << QStringLiteral("--size")
             << QStringLiteral("40x40");
        const Run r = runSkytrace(args);
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(
            r.err.startsWith(QStringLiteral("skytrace: --size 40x40 at --dpi 2400 would make 96000 × 96000")),
            qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(d + QStringLiteral("/out")));
        // Without PNG the same size is fine (vector pages have no pixels).
        args[6] = QStringLiteral("svg");
        args.replace(args.indexOf(QStringLiteral("40x40")), QStringLiteral("10x8"));
        const Run svg = runSkytrace(args);
        QVERIFY2(svg.exitCode == 0, qPrintable(svg.err));
    }
};

QTEST_GUILESS_MAIN(TestOutputSafety)
#include "tst_outputsafety.moc"
