// RerunWorker on the demo experiment's real inputs: the newest request wins (one job runs, one
// waits, a newer request replaces the waiting one before it starts, so its generation never comes
// back), results arrive on the GUI thread tagged with their generation and carry their own job's
// project, and destroying the worker with a job running neither crashes nor emits afterwards.

#include "document/loadtask.h"
#include "document/rerunworker.h"

#include <QSignalSpy>
#include <QThread>
#include <QtTest>

#include <memory>

using namespace skytrace;

namespace {

struct Delivered
{
    quint64 generation;
    double maxErrorM;
    bool onGuiThread;
};

} // namespace

class TestRerunWorker : public QObject
{
    Q_OBJECT
    std::optional<LoadTask::Result> m_demo;

    RerunWorker::Job job(quint64 generation, double maxErrorM) const
    {
        RerunWorker::Job j { m_demo->experiment, m_demo->data, nullptr, m_demo->project, generation };
        j.project.maxErrorM = maxErrorM;
        return j;
    }

    static void record(RerunWorker *worker, QList<Delivered> *out)
    {
        QObject::connect(worker, &RerunWorker::finished, worker,
            [out](std::shared_ptr<const AnalysisRun> run, quint64 generation, double ms) {
                QVERIFY(run);
                QVERIFY(ms >= 0.0);
                out->append({ generation, run->result.maxErrorM,
                    QThread::currentThread() == QCoreApplication::instance()->thread() });
            });
    }

private slots:
    void initTestCase()
    {
        ProgressReporter none;
        auto loaded = LoadTask::run(
            QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"), {}, false, none);
        QVERIFY2(loaded, loaded ? "" : qPrintable(loaded.error().toString()));
        m_demo = std::move(*loaded);
    }

    void oneJobIsDelivered()
    {
        RerunWorker worker;
        QList<Delivered> delivered;
        record(&worker, &delivered);
        QVERIFY(!worker.isBusy());
        worker.request(job(7, 33.0));
        QVERIFY(worker.isBusy());
        QTRY_VERIFY(!worker.isBusy());
        QCOMPARE(delivered.size(), 1);
        QCOMPARE(delivered[0].generation, quint64(7));
        QCOMPARE(delivered[0].maxErrorM, 33.0);
        QVERIFY(delivered[0].onGuiThread);
    }

    // Requests 1, 2, 3 before the event loop runs: 1 is running, 2 waits and is replaced by 3.
    void theNewestRequestWins()
    {
        RerunWorker worker;
        QList<Delivered> delivered;
        record(&worker, &delivered);
        worker.request(job(1, 50.0));
        worker.request(job(2, 45.0));
        worker.request(job(3, 40.0));
        QTRY_VERIFY(!worker.isBusy());
        QTest::qWait(50); // a result still on its way would arrive now
        QCOMPARE(delivered.size(), 2);
        QCOMPARE(delivered[0].generation, quint64(1));
        QCOMPARE(delivered[0].maxErrorM, 50.0);
        QCOMPARE(delivered[1].generation, quint64(3)); // 2 never ran
        QCOMPARE(delivered[1].maxErrorM, 40.0);
        QVERIFY(delivered[0].onGuiThread && delivered[1].onGuiThread);
    }

    // A request after a result came back starts a new job (the worker is not stuck after a
    // replacement).
    void aRequestAfterAResultRunsAgain()
    {
        RerunWorker worker;
        QList<Delivered> delivered;
        record(&worker, &delivered);
        worker.request(job(1, 50.0));
        worker.request(job(2, 45.0));
        QTRY_COMPARE(delivered.size(), 2);
        worker.request(job(3, 30.0));
        QTRY_COMPARE(delivered.size(), 3);
        QCOMPARE(delivered[2].generation, quint64(3));
        QCOMPARE(delivered[2].maxErrorM, 30.0);
    }

    // Destroyed with one job running and one waiting: the destructor waits for the running one, the
    // waiting one never runs and nothing is emitted afterwards (the receiver outlives the worker).
    void destroyedWithAJobRunning()
    {
        QObject receiver;
        int emitted = 0;
        std::weak_ptr<const PreparedData> data = m_demo->data;
        const long usersBefore = data.use_count();
        {
            auto worker = std::make_unique<RerunWorker>();
            connect(worker.get(), &RerunWorker::finished, &receiver, [&emitted] { ++emitted; });
            worker->request(job(1, 50.0));
            worker->request(job(2, 45.0));
            QVERIFY(worker->isBusy());
            QVERIFY(data.use_count() > usersBefore); // the jobs hold the inputs
        }
        // The running job has ended (it no longer holds the inputs, give or take its runnable being
        // freed on the pool thread) and the waiting one was dropped with the worker.
        QTRY_COMPARE(data.use_count(), usersBefore);
        QTest::qWait(100);
        QCOMPARE(emitted, 0);
    }
};

QTEST_GUILESS_MAIN(TestRerunWorker)
#include "tst_rerunworker.moc"
