// writeFileAtomically and the streaming AtomicFile on a disk that runs out of space: the write fails
// with the system's reason, the previous file keeps its bytes and no temporary is left behind. Two ways to
// run out of space: a per-process file size limit (RLIMIT_FSIZE: write() fails with EFBIG; needs no
// privileges) and a real, full 64 KiB tmpfs (needs root to mount; skipped otherwise).

#include "project/project.h"
#include "util/atomicwrite.h"

#include "smalltmpfs.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>

#include <sys/resource.h>
#include <sys/stat.h>

using namespace skytrace;
using skytrace::test::SmallTmpfs;

namespace {

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<unreadable>");
}

QStringList entries(const QString &folder)
{
    return QDir(folder).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

// Limits the size of every file this process writes for as long as it lives; SIGXFSZ is ignored so
// that write() fails with EFBIG instead of the process being killed.
class FileSizeLimit
{
public:
    explicit FileSizeLimit(rlim_t bytes)
    {
        getrlimit(RLIMIT_FSIZE, &m_old);
        m_oldHandler = std::signal(SIGXFSZ, SIG_IGN);
        rlimit limit = m_old;
        limit.rlim_cur = bytes;
        m_ok = setrlimit(RLIMIT_FSIZE, &limit) == 0;
    }
    ~FileSizeLimit()
    {
        setrlimit(RLIMIT_FSIZE, &m_old);
        std::signal(SIGXFSZ, m_oldHandler);
    }
    bool ok() const { return m_ok; }

private:
    rlimit m_old {};
    void (*m_oldHandler)(int) = nullptr;
    bool m_ok = false;
};

} // namespace

class TestAtomicWrite : public QObject
{
    Q_OBJECT
private slots:
    void writesNewAndReplacesOld()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("out.txt"));
        QVERIFY(writeFileAtomically(path, "first"));
        QCOMPARE(readAll(path), QByteArray("first"));
        QVERIFY(QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner | QFile::ReadGroup));
        QVERIFY(writeFileAtomically(path, "second, longer"));
        QCOMPARE(readAll(path), QByteArray("second, longer"));
        struct stat st;
        QCOMPARE(::stat(QFile::encodeName(path).constData(), &st), 0);
        QCOMPARE(st.st_mode & 0777, mode_t(0640));
        QVERIFY(writeFileAtomically(path, QByteArray()));
        QCOMPARE(readAll(path), QByteArray());
        QCOMPARE(entries(dir.path()), QStringList { QStringLiteral("out.txt") });
    }

    void refusesAFolderAsTarget()
    {
        QTemporaryDir dir;
        const Status s = writeFileAtomically(dir.path(), "x");
        QVERIFY(!s);
        QVERIFY(s.error().toString().contains(dir.path()));
    }

    void missingFolderIsAnError()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("no/such/folder/out.txt"));
        const Status s = writeFileAtomically(path, "x");
        QVERIFY(!s);
        QVERIFY2(s.error().toString().startsWith(path), qPrintable(s.error().toString()));
    }

    // Below 16 KiB QSaveFile only buffered the bytes and its commit() missed the failing flush.
    void fileSizeLimitKeepsTheOldFile_data()
    {
        QTest::addColumn<int>("size");
        QTest::newRow("2 KiB (buffered by QSaveFile)") << 2048;
        QTest::newRow("15 KiB (buffered by QSaveFile)") << 15 * 1024;
        QTest::newRow("200 KiB") << 200 * 1024;
    }
    void fileSizeLimitKeepsTheOldFile()
    {
        QFETCH(int, size);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("project.skytrace.json"));
        QVERIFY(writeFileAtomically(path, "the good old file"));
        Status s = Ok {};
        {
            FileSizeLimit limit(1024);
            QVERIFY(limit.ok());
            s = writeFileAtomically(path, QByteArray(size, 'n'));
        }
        QVERIFY2(!s, "a write beyond the file size limit was reported as done");
        const QString message = s.error().toString();
        QVERIFY2(message.startsWith(path + QStringLiteral(": cannot write: ")), qPrintable(message));
        QVERIFY2(message.contains(QString::fromLocal8Bit(strerror(EFBIG))), qPrintable(message));
        QCOMPARE(readAll(path), QByteArray("the good old file"));
        QCOMPARE(entries(dir.path()), QStringList { QStringLiteral("project.skytrace.json") });
    }

    // AtomicFile: many small appends (buffered) and large ones (written through) give the same bytes
    // as one write; a failing flush in the middle or at the end is reported by commit().
    void streamedWriteIsExact()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("tracks.gpx"));
        QByteArray expected;
        AtomicFile file(path);
        QVERIFY(file.open());
        for (int i = 0; i < 300'000; ++i) { // ~2.4 MiB in 8-byte pieces: the 1 MiB buffer fills twice
            const QByteArray piece = QByteArray::number(i).rightJustified(7, '0') + '\n';
            file.append(piece.constData(), piece.size());
            expected += piece;
        }
        const QByteArray big(3 << 20, 'b'); // a block larger than the buffer
        file.append(big.constData(), big.size());
        expected += big;
        file.append(std::string_view("end\n"));
        expected += "end\n";
        QCOMPARE(file.size(), qint64(expected.size()));
        QCOMPARE(entries(dir.path()).size(), 1); // only the temporary so far
        QVERIFY(!QFile::exists(path));
        QVERIFY(file.commit());
        QCOMPARE(readAll(path), expected);
        QCOMPARE(entries(dir.path()), QStringList { QStringLiteral("tracks.gpx") });
        QVERIFY(!file.commit()); // committed once
    }

    void streamedWriteOverTheLimitKeepsTheOldFile_data()
    {
        QTest::addColumn<int>("pieces");
        QTest::newRow("under the limit: written") << 100; // 800 B, within the 1 KiB limit
        QTest::newRow("fails at commit's flush") << 1000; // 8 KiB, all in the buffer until commit
        QTest::newRow("fails in a flush midway") << 200'000; // 1.6 MiB: the first flush fails
    }
    void streamedWriteOverTheLimitKeepsTheOldFile()
    {
        QFETCH(int, pieces);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("tracks.kml"));
        QVERIFY(writeFileAtomically(path, "old"));
        Status s = Ok {};
        {
            FileSizeLimit limit(1024);
            QVERIFY(limit.ok());
            AtomicFile file(path);
            QVERIFY(file.open());
            for (int i = 0; i < pieces; ++i)
                file.append(std::string_view("12345678"));
            s = file.commit();
        }
        if (pieces * 8 <= 1024) {
            QVERIFY2(s, s ? "" : qPrintable(s.error().toString()));
            QCOMPARE(readAll(path).size(), pieces * 8);
            return;
        }
        QVERIFY2(!s, "a streamed write beyond the file size limit was reported as done");
        QVERIFY2(s.error().toString().contains(QString::fromLocal8Bit(strerror(EFBIG))),
            qPrintable(s.error().toString()));
        QCOMPARE(readAll(path), QByteArray("old"));
        QCOMPARE(entries(dir.path()), QStringList { QStringLiteral("tracks.kml") });
    }

    void fullTmpfsKeepsTheOldFile_data()
    {
        QTest::addColumn<int>("size");
        QTest::newRow("300 B") << 300;
        QTest::newRow("10 KiB") << 10 * 1024;
        QTest::newRow("100 KiB") << 100 * 1024;
    }
    void fullTmpfsKeepsTheOldFile()
    {
        QFETCH(int, size);
        SmallTmpfs fs;
        if (!fs.mounted())
            QSKIP("cannot mount a tmpfs here (needs root); the RLIMIT_FSIZE test covers the same path");
        const QString path = fs.path() + QStringLiteral("/out.csv");
        QVERIFY(writeFileAtomically(path, "good"));
        fs.fill();
        const Status s = writeFileAtomically(path, QByteArray(size, 'n'));
        QVERIFY2(!s, "a write onto a full disk was reported as done");
        QVERIFY2(s.error().toString().contains(QString::fromLocal8Bit(strerror(ENOSPC))),
            qPrintable(s.error().toString()));
        QCOMPARE(readAll(path), QByteArray("good"));
        QCOMPARE(entries(fs.path()), QStringList({ QStringLiteral("filler"), QStringLiteral("out.csv") }));
    }

    void projectSaveOnAFullDiskKeepsTheProject()
    {
        SmallTmpfs fs;
        if (!fs.mounted())
            QSKIP("cannot mount a tmpfs here (needs root)");
        const QString path = fs.path() + QStringLiteral("/p.skytrace.json");
        Project p;
        p.truth.path = fs.path() + QStringLiteral("/gps.csv");
        p.estimates.path = fs.path() + QStringLiteral("/rf.csv");
        QVERIFY(saveProject(p, path));
        const QByteArray saved = readAll(path);
        QVERIFY(loadProject(path));
        fs.fill();
        p.segments.push_back({ QStringLiteral("S1"), 0, 10, MotionModel::CV, {}, {}, {} });
        const Status s = saveProject(p, path);
        QVERIFY2(!s, "Save onto a full disk reported success");
        QCOMPARE(readAll(path), saved);
        QVERIFY(loadProject(path));
    }
};

QTEST_GUILESS_MAIN(TestAtomicWrite)
#include "tst_atomicwrite.moc"
