// Where a file lives (util/folders.h, issue #28): inside a folder or not, through a symbolic link,
// never by a shared name prefix; the system's temporary folders found as the paths name them.

#include "util/folders.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace skytrace;

class TestFolders : public QObject
{
    Q_OBJECT

private slots:
    void insideOrNot()
    {
        QVERIFY(isInsideFolder(QStringLiteral("/data/a/b.csv"), QStringLiteral("/data/a")));
        QVERIFY(isInsideFolder(QStringLiteral("/data/a/b.csv"), QStringLiteral("/data/a/")));
        QVERIFY(isInsideFolder(QStringLiteral("/data/a"), QStringLiteral("/data/a")));
        QVERIFY(isInsideFolder(QStringLiteral("/data/a/x/../b.csv"), QStringLiteral("/data/a")));
        QVERIFY(
            !isInsideFolder(QStringLiteral("/data/ab/b.csv"), QStringLiteral("/data/a"))); // a prefix only
        QVERIFY(!isInsideFolder(QStringLiteral("/data/a/../b.csv"), QStringLiteral("/data/a")));
        QVERIFY(!isInsideFolder(QString(), QStringLiteral("/data/a")));
        QVERIFY(!isInsideFolder(QStringLiteral("/data/a/b.csv"), QString()));
    }

    // A file reached through a link to the folder is inside it (macOS's /tmp is /private/tmp).
    void throughALink()
    {
        QTemporaryDir dir(QStringLiteral(SKYTRACE_BINARY_DIR "/tst_folders-XXXXXX"));
        QVERIFY(dir.isValid());
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("real")));
        const QString file = dir.filePath(QStringLiteral("real/f.csv"));
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.close();
        QVERIFY(QFile::link(dir.filePath(QStringLiteral("real")), dir.filePath(QStringLiteral("link"))));
        QVERIFY(
            isInsideFolder(dir.filePath(QStringLiteral("link/f.csv")), dir.filePath(QStringLiteral("real"))));
        QVERIFY(isInsideFolder(file, dir.filePath(QStringLiteral("link"))));
    }

    void temporaryFoldersHoldTheirFiles()
    {
        QVERIFY(!temporaryFolders().isEmpty());
        const QString inTemp = QDir(QDir::tempPath()).filePath(QStringLiteral("skytrace-simulated/x.csv"));
        QVERIFY(temporaryFolderHolding(inTemp));
        QVERIFY(isInsideFolder(inTemp, *temporaryFolderHolding(inTemp)));
        // The build tree is no temporary folder (unless it is built in one).
        const QString built = QStringLiteral(SKYTRACE_BINARY_DIR "/x.csv");
        if (!isInsideFolder(built, QDir::tempPath()))
            QVERIFY(!temporaryFolderHolding(built));
    }
};

QTEST_GUILESS_MAIN(TestFolders)
#include "tst_folders.moc"
