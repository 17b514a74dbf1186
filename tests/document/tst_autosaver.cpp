// Autosave copies are per running instance (issue #12): two instances write two copies, neither
// offers or removes the other's while it runs, a clean close removes only its own, and the copy of
// an instance that dies (a real child process killed with SIGKILL) is the one offered next time. A
// write that fails is reported (failed(), then recovered()). No widgets: a QCoreApplication.

#include "document/autosaver.h"
#include "document/document.h"
#include "document/valuecommands.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QUndoStack>

#include <csignal>
#include <cstdio>
#include <memory>

#include <unistd.h>

using namespace skytrace;

namespace {

const char *const kCrashVariable = "SKYTRACE_TST_AUTOSAVER_CRASH";

QString demoProject() { return QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"); }

void setUp()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setApplicationName(QStringLiteral("skytrace-tst-autosaver"));
}

// The child: an instance with unsaved work (threshold 44 m) that autosaves, says where, and dies
// without any cleanup, as a crash would.
int crashingInstance()
{
    setUp();
    Document document;
    if (!document.open(demoProject()))
        return 2;
    document.undoStack()->push(new SetMaxErrorCommand(&document, 44.0));
    Autosaver autosaver(&document);
    autosaver.saveNow();
    std::printf("%s\n", qPrintable(autosaver.copyPath()));
    std::fflush(stdout);
    ::kill(::getpid(), SIGKILL);
    return 3;
}

} // namespace

class TestAutosaver : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        setUp();
        Autosaver::discardOrphans();
    }

    void copiesArePerInstance()
    {
        Document a;
        Document b;
        QVERIFY(a.open(demoProject()));
        QVERIFY(b.open(demoProject()));
        auto autosaverA = std::make_unique<Autosaver>(&a);
        auto autosaverB = std::make_unique<Autosaver>(&b);
        QVERIFY(autosaverA->copyPath() != autosaverB->copyPath());
        a.undoStack()->push(new SetMaxErrorCommand(&a, 12.5)); // an edit: unsaved work
        b.undoStack()->push(new SetMaxErrorCommand(&b, 33.0));
        autosaverA->saveNow();
        autosaverB->saveNow();
        const auto copyA = Autosaver::readCopy(autosaverA->copyPath());
        const auto copyB = Autosaver::readCopy(autosaverB->copyPath());
        QVERIFY(copyA && copyB);
        QCOMPARE(copyA->maxErrorM, 12.5);
        QCOMPARE(copyB->maxErrorM, 33.0);

        // Both instances run: nothing to recover, and their copies are not anybody's to remove.
        QVERIFY(!Autosaver::pendingRecovery());
        Autosaver::discardOrphans();
        QVERIFY(QFile::exists(autosaverA->copyPath()));
        QVERIFY(QFile::exists(autosaverB->copyPath()));

        // A clean close (or a save) of A removes A's copy only.
        autosaverA->discard();
        QVERIFY(!QFile::exists(autosaverA->copyPath()));
        QVERIFY(QFile::exists(autosaverB->copyPath()));

        // B's instance ends with unsaved work: its copy is offered, with B's edit.
        const QString copyPathB = autosaverB->copyPath();
        autosaverB.reset();
        const auto orphan = Autosaver::pendingRecovery();
        QVERIFY(orphan);
        QCOMPARE(orphan->copyPath, copyPathB);
        QVERIFY(orphan->project);
        QCOMPARE(orphan->project->maxErrorM, 33.0);
        Autosaver::discardCopy(orphan->copyPath);
        QVERIFY(!Autosaver::pendingRecovery());
    }

    // A write that fails (here the copy's place is taken by a folder: refused even to root, unlike a
    // read-only folder) is reported through failed() with the reason and the file, once, and the
    // next write that works says recovered() (the main window shows both: app/mainwindow.cpp).
    void aFailedWriteIsReported()
    {
        Document document;
        QVERIFY(document.open(demoProject()));
        Autosaver autosaver(&document);
        document.undoStack()->push(new SetMaxErrorCommand(&document, 12.5));
        QSignalSpy failed(&autosaver, &Autosaver::failed);
        QSignalSpy recovered(&autosaver, &Autosaver::recovered);
        QVERIFY(QDir().mkpath(autosaver.copyPath()));
        autosaver.saveNow();
        autosaver.saveNow();
        QCOMPARE(failed.count(), 1); // told once, not every interval
        const QString message = failed.at(0).at(0).toString();
        QVERIFY2(message.contains(QFileInfo(autosaver.copyPath()).fileName()), qPrintable(message));
        QCOMPARE(autosaver.lastError(), message);
        QCOMPARE(recovered.count(), 0);

        QVERIFY(QDir(autosaver.copyPath()).removeRecursively());
        autosaver.saveNow();
        QCOMPARE(recovered.count(), 1);
        QCOMPARE(failed.count(), 1);
        QVERIFY(autosaver.lastError().isEmpty());
        const auto copy = Autosaver::readCopy(autosaver.copyPath());
        QVERIFY(copy);
        QCOMPARE(copy->maxErrorM, 12.5);
        autosaver.discard();
    }

    void killedInstanceLeavesItsCopyToTheNext()
    {
        Document running;
        QVERIFY(running.open(demoProject()));
        Autosaver runningAutosaver(&running);
        running.undoStack()->push(new SetMaxErrorCommand(&running, 21.0));
        runningAutosaver.saveNow();

        QProcess child;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QString::fromLatin1(kCrashVariable), QStringLiteral("1"));
        child.setProcessEnvironment(env);
        child.start(QCoreApplication::applicationFilePath(), {});
        QVERIFY(child.waitForFinished(60000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        const QString childCopy = QString::fromLocal8Bit(child.readAllStandardOutput()).trimmed();
        QVERIFY2(QFile::exists(childCopy), qPrintable(childCopy));
        QVERIFY(QFile::exists(childCopy + QStringLiteral(".lock"))); // left behind by the kill

        // The dead instance's copy is offered; this instance's own is not.
        const auto orphan = Autosaver::pendingRecovery();
        QVERIFY(orphan);
        QCOMPARE(orphan->copyPath, childCopy);
        QVERIFY(orphan->project);
        QCOMPARE(orphan->project->maxErrorM, 44.0);
        Autosaver::discardOrphans();
        QVERIFY(!QFile::exists(childCopy));
        QVERIFY(QFile::exists(runningAutosaver.copyPath()));
        runningAutosaver.discard();
    }
};

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv); // no GUI: the document library needs none
    if (qEnvironmentVariableIsSet(kCrashVariable))
        return crashingInstance();
    TestAutosaver test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_autosaver.moc"
