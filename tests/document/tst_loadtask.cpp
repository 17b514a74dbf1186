// LoadTask as a background job, on real files in a temporary folder: a load of the demo succeeds,
// hands its result to the installer on the GUI thread and reports progress in [0, 1] that never
// decreases and ends at 1; cancel() says cancelled() at once, the job stops and nothing is
// installed; a project whose truth file is missing and one whose alignment pairs nothing
// (prepareData() fails) end in failed() with a message naming the problem, never in silence.

#include "document/loadtask.h"

#include "demofiles.h"

#include <QPointer>
#include <QSemaphore>
#include <QSignalSpy>
#include <QThread>
#include <QtTest>

#include <atomic>

using namespace skytrace;

class TestLoadTask : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_project;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_project = test::copyDemo(m_dir);
        QVERIFY(!m_project.isEmpty());
    }

    void cleanup() { LoadTask::setStageHookForTesting({}); }

    void aLoadSucceeds()
    {
        std::optional<LoadTask::Result> installed;
        bool installedOnGuiThread = false;
        QPointer<LoadTask> task = new LoadTask(m_project, [&](LoadTask::Result &&result) {
            installedOnGuiThread = QThread::currentThread() == QCoreApplication::instance()->thread();
            installed = std::move(result);
        });
        QCOMPARE(task->name(), QStringLiteral("demo.skytrace.json"));
        QList<double> fractions;
        connect(task, &LoadTask::progress, this, [&](double f, const QString &) { fractions << f; });
        QSignalSpy succeeded(task, &LoadTask::succeeded);
        QSignalSpy failed(task, &LoadTask::failed);
        QSignalSpy cancelled(task, &LoadTask::cancelled);
        task->start();
        QVERIFY(!task->isFinished());
        QTRY_COMPARE_WITH_TIMEOUT(succeeded.count(), 1, 30000);
        QCOMPARE(failed.count(), 0);
        QCOMPARE(cancelled.count(), 0);
        QVERIFY(installed);
        QVERIFY(installedOnGuiThread);
        QVERIFY(installed->run && installed->experiment && installed->data);
        QCOMPARE(installed->run->data, installed->data);
        QVERIFY(installed->run->result.paired > 0);
        QVERIFY(!installed->project.segments.empty());
        QCOMPARE(installed->project.filePath, m_project);
        QVERIFY(!fractions.isEmpty());
        for (int i = 0; i < fractions.size(); ++i) {
            QVERIFY(fractions[i] >= 0.0 && fractions[i] <= 1.0);
            if (i > 0)
                QVERIFY(fractions[i] >= fractions[i - 1]);
        }
        QCOMPARE(fractions.last(), 1.0);
        QTRY_VERIFY(task.isNull()); // it deletes itself once its outcome is out
    }

    // The job is held at its first progress report until the test has cancelled.
    void aCancelledLoadInstallsNothing()
    {
        QSemaphore reached, go;
        std::atomic<bool> held { false };
        LoadTask::setStageHookForTesting([&](const QString &) {
            if (!held.exchange(true)) {
                reached.release();
                go.acquire();
            }
        });
        bool installed = false;
        QPointer<LoadTask> task = new LoadTask(m_project, [&](LoadTask::Result &&) { installed = true; });
        QSignalSpy succeeded(task, &LoadTask::succeeded);
        QSignalSpy failed(task, &LoadTask::failed);
        QSignalSpy cancelled(task, &LoadTask::cancelled);
        QSignalSpy progress(task, &LoadTask::progress);
        task->start();
        QVERIFY(reached.tryAcquire(1, 30000));
        task->cancel();
        QCOMPARE(cancelled.count(), 1); // at once, while the job is still held
        QVERIFY(task->isFinished());
        const int progressAtCancel = progress.count();
        go.release();
        QTRY_VERIFY_WITH_TIMEOUT(task.isNull(), 30000); // the job stopped and the task went away
        QVERIFY(!installed);
        QCOMPARE(succeeded.count(), 0);
        QCOMPARE(failed.count(), 0);
        QCOMPARE(cancelled.count(), 1);
        QCOMPARE(progress.count(), progressAtCancel); // nothing after the outcome
    }

    // Cancelled before it started: cancelled() at once and the task goes away.
    void aTaskCancelledBeforeItsStart()
    {
        QPointer<LoadTask> task = new LoadTask(m_project, [](LoadTask::Result &&) { QFAIL("installed"); });
        QSignalSpy cancelled(task, &LoadTask::cancelled);
        task->cancel();
        QCOMPARE(cancelled.count(), 1);
        QTRY_VERIFY(task.isNull());
    }

    void failures_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("expected"); // in the error's toString()
        QTest::newRow("missing truth file")
            << QStringLiteral("missing.skytrace.json") << QStringLiteral("no_such_truth.csv");
        QTest::newRow("prepareData pairs nothing") << QStringLiteral("late.skytrace.json") << QString();
        QTest::newRow("missing project file")
            << QStringLiteral("absent.skytrace.json") << QStringLiteral("absent.skytrace.json");
    }

    void failures()
    {
        QFETCH(QString, name);
        QFETCH(QString, expected);
        QString path = m_dir.filePath(name);
        if (name == QStringLiteral("missing.skytrace.json")) {
            path = test::writeProject(m_dir, name,
                test::demoJson({ { QStringLiteral("truth"),
                    QJsonObject { { QStringLiteral("path"), QStringLiteral("no_such_truth.csv") } } } }));
        } else if (name == QStringLiteral("late.skytrace.json")) {
            QJsonObject json = test::demoJson();
            QJsonObject alignment = json[QStringLiteral("alignment")].toObject();
            alignment[QStringLiteral("offset_s")] = 86400; // a day late: no estimate overlaps the truth
            json[QStringLiteral("alignment")] = alignment;
            path = test::writeProject(m_dir, name, json);
        }
        QVERIFY(!path.isEmpty());
        QPointer<LoadTask> task = new LoadTask(path, [](LoadTask::Result &&) { QFAIL("installed"); });
        QList<Error> failed;
        connect(task, &LoadTask::failed, this, [&failed](const Error &e) { failed << e; });
        QSignalSpy succeeded(task, &LoadTask::succeeded);
        QSignalSpy cancelled(task, &LoadTask::cancelled);
        task->start();
        QTRY_COMPARE_WITH_TIMEOUT(failed.size(), 1, 30000);
        QCOMPARE(succeeded.count(), 0);
        QCOMPARE(cancelled.count(), 0);
        const Error error = failed.first();
        QVERIFY(!error.cancelled);
        QVERIFY(!error.message.isEmpty());
        if (!expected.isEmpty())
            QVERIFY2(error.toString().contains(expected), qPrintable(error.toString()));
        QTRY_VERIFY(task.isNull());
    }
};

QTEST_GUILESS_MAIN(TestLoadTask)
#include "tst_loadtask.moc"
