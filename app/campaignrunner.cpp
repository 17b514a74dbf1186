#include "campaignrunner.h"

#include "analysis/campaign.h"
#include "export/campaigntables.h"
#include "headlessrunner.h"
#include "outputstage.h"
#include "util/atomicwrite.h"
#include "util/oneline.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QThread>
#include <QThreadPool>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <new>
#include <stdexcept>

namespace skytrace {

namespace {

// What a pool thread hands back: the flight's analysis or why it failed.
struct Analysed
{
    std::size_t index = 0;
    std::optional<HeadlessAnalysis> analysis;
    QString error;
};

// The finished analyses, in the order they finished, for the writing thread.
class Mailbox
{
public:
    void post(Analysed a)
    {
        {
            const std::lock_guard lock(m_mutex);
            m_done.push_back(std::move(a));
        }
        m_ready.notify_one();
    }
    Analysed take()
    {
        std::unique_lock lock(m_mutex);
        m_ready.wait(lock, [this] { return !m_done.empty(); });
        Analysed a = std::move(m_done.front());
        m_done.pop_front();
        return a;
    }

private:
    std::mutex m_mutex;
    std::condition_variable m_ready;
    std::deque<Analysed> m_done;
};

Analysed analyse(std::size_t index, Project project, bool strategies)
{
    Analysed a;
    a.index = index;
    try {
        auto analysis = analyseForHeadless(std::move(project), strategies);
        if (analysis)
            a.analysis = std::move(analysis).value();
        else
            a.error = analysis.error().toString();
    } catch (const std::bad_alloc &) {
        a.error = QStringLiteral("not enough memory to analyse this flight");
    } catch (const std::length_error &) {
        a.error = QStringLiteral("not enough memory to analyse this flight");
    }
    return a;
}

QString progressLine(std::size_t done, std::size_t total, const FlightSummary &s)
{
    const QString head = QStringLiteral("[%1/%2] %3: ").arg(done).arg(total).arg(oneLine(s.name, 80));
    if (!s.ok())
        return head + QStringLiteral("failed: ") + s.error;
    if (!s.hasEstimates)
        return head + QStringLiteral("truth only (no RF estimates)");
    if (s.ekfClean.n == 0)
        return head + QStringLiteral("K = %1, no filtered clean points").arg(s.k);
    return head
        + QStringLiteral("K = %1; clean, same %2 points: RF mean %3 m, EKF mean %4 m")
              .arg(s.k)
              .arg(s.ekfClean.n)
              .arg(s.rfClean.mean, 0, 'f', 2)
              .arg(s.ekfClean.mean, 0, 'f', 2);
}

int runCampaignUnguarded(const CommandLine &options, QTextStream &out, QTextStream &err)
{
    auto campaign = loadCampaign(options.campaign);
    if (!campaign) {
        err << campaign.error().toString() << '\n';
        return ExitBadInput;
    }
    for (const QString &w : campaign->warnings)
        err << "warning: " << oneLine(w) << '\n';
    const std::size_t total = campaign->flights.size();

    // Every flight's project (cheap: its file, or the folder's listing) and every output folder
    // checked before any work, as a single run checks its --out.
    const QString outDir = QDir::cleanPath(QFileInfo(options.outDir).absoluteFilePath());
    std::vector<std::optional<Project>> projects(total);
    std::vector<FlightSummary> summaries(total);
    QStringList notes;
    std::vector<OutputStage::Input> campaignInputs;
    if (!campaign->filePath.isEmpty())
        campaignInputs.push_back({ QStringLiteral("campaign"), campaign->filePath });
    for (std::size_t i = 0; i < total; ++i) {
        const CampaignFlight &flight = campaign->flights[i];
        auto project = flightProject(flight);
        if (!project) {
            summaries[i] = failedFlight(flight.name, project.error().toString());
            continue;
        }
        OutputStage stage(outDir + QLatin1Char('/') + flight.name);
        if (const Status s = stage.prepare(headlessRunInputs(*project, flight.path)); !s) {
            err << s.error().toString() << '\n';
            return ExitCannotWrite;
        }
        if (!flight.isFolder)
            campaignInputs.push_back({ QStringLiteral("project"), flight.path });
        projects[i] = std::move(project).value();
    }
    OutputStage campaignStage(outDir);
    if (const Status s = campaignStage.prepare(campaignInputs, &notes); !s) {
        err << s.error().toString() << '\n';
        return ExitCannotWrite;
    }

    // The pool analyses; this thread writes each flight as it arrives. A flight is started only when
    // fewer than `jobs` are alive (analysing, or analysed and waiting here).
    const int jobs = options.jobs > 0 ? options.jobs : std::max(1, QThread::idealThreadCount());
    QThreadPool pool;
    pool.setMaxThreadCount(jobs);
    Mailbox mailbox;
    std::size_t next = 0, done = 0;
    int alive = 0;
    std::optional<Error> writeError;
    const auto report = [&](std::size_t i) {
        err << progressLine(++done, total, summaries[i]) << '\n';
        err.flush();
    };
    while (done < total) {
        while (!writeError && alive < jobs && next < total) {
            const std::size_t i = next++;
            if (!projects[i]) {
                report(i);
                continue;
            }
            ++alive;
            pool.start(
                [&mailbox, i, project = std::move(*projects[i]), strategies = options.strategies]() mutable {
                    mailbox.post(analyse(i, std::move(project), strategies));
                });
            projects[i].reset();
        }
        if (alive == 0)
            break; // every flight reported (or a write failed and nothing is out)
        Analysed a = mailbox.take();
        const CampaignFlight &flight = campaign->flights[a.index];
        if (!a.analysis) {
            summaries[a.index] = failedFlight(flight.name, a.error);
        } else if (!writeError) {
            const AnalysisRun &run = *a.analysis->run;
            OutputStage stage(outDir + QLatin1Char('/') + flight.name);
            QStringList written, warnings;
            Status s = stage.prepare(headlessRunInputs(run.project, flight.path));
            if (s)
                s = stage.open(&warnings);
            if (s)
                s = writeHeadlessOutputs(*a.analysis, options, stage, &written);
            if (s)
                s = stage.commit(written, &warnings);
            if (!s) {
                writeError = s.error();
            } else {
                summaries[a.index] = summarizeFlight(flight.name, run.result);
                for (const QString &w : flight.warnings)
                    err << "warning: " << oneLine(w) << '\n';
                for (const QString &w : inputWarnings(*run.experiment, run.project))
                    err << "warning: " << oneLine(flight.name, 80) << ": " << w << '\n';
                for (const QString &w : run.result.warnings)
                    err << "warning: " << oneLine(flight.name, 80) << ": " << oneLine(w) << '\n';
                for (const QString &w : warnings)
                    err << "warning: " << oneLine(w) << '\n';
            }
        }
        a.analysis.reset(); // the flight's run is released before the next one starts
        --alive;
        if (!writeError)
            report(a.index);
    }
    pool.waitForDone();
    if (writeError) {
        err << writeError->toString() << '\n';
        return ExitCannotWrite;
    }

    const CampaignSummary summary = summarizeCampaign(campaign->name, std::move(summaries));
    if (const Status s = campaignStage.open(&notes); !s) {
        err << s.error().toString() << '\n';
        return ExitCannotWrite;
    }
    const QDir dir(campaignStage.path());
    const std::pair<QString, QByteArray> files[] = {
        { QStringLiteral("campaign.csv"), campaignCsv(summary) },
        { QStringLiteral("campaign.md"), campaignMarkdown(summary) },
        { QStringLiteral("campaign.tex"), campaignLatex(summary) },
        { QStringLiteral("campaign.json"),
            QJsonDocument(campaignJson(summary)).toJson(QJsonDocument::Indented) },
    };
    QStringList written;
    for (const auto &[name, bytes] : files) {
        if (const Status s = writeFileAtomically(dir.absoluteFilePath(name), bytes); !s) {
            err << campaignStage.named(s.error()).toString() << '\n';
            return ExitCannotWrite;
        }
        written << name;
    }
    QStringList warnings;
    if (const Status s = campaignStage.commit(written, &warnings); !s) {
        err << s.error().toString() << '\n';
        return ExitCannotWrite;
    }
    for (const QString &w : warnings)
        err << "warning: " << oneLine(w) << '\n';
    for (const QString &note : notes)
        err << "note: " << oneLine(note) << '\n';

    out << "Skytrace campaign " << summary.name << ": " << total << " flights, " << summary.failed
        << " failed, K = " << summary.pooled.k << " paired points\n";
    if (summary.pooled.ekfClean.n > 0)
        out << QStringLiteral(
            "  pooled clean, same %1 points: RF mean %2 m, p90 %3 m; EKF mean %4 m, p90 %5 m\n")
                   .arg(summary.pooled.ekfClean.n)
                   .arg(summary.pooled.rfClean.mean, 0, 'f', 2)
                   .arg(summary.pooled.rfClean.p90, 0, 'f', 2)
                   .arg(summary.pooled.ekfClean.mean, 0, 'f', 2)
                   .arg(summary.pooled.ekfClean.p90, 0, 'f', 2);
    out << "  wrote " << written.join(QStringLiteral(", ")) << " and a folder per flight to "
        << campaignStage.outPath() << '\n';
    return summary.failed > 0 ? ExitSomeFlightsFailed : ExitOk;
}

} // namespace

int runCampaign(const CommandLine &options, QTextStream &out, QTextStream &err)
{
    try {
        return runCampaignUnguarded(options, out, err);
    } catch (const std::bad_alloc &) {
    } catch (const std::length_error &) { }
    err << makeError(QStringLiteral("not enough memory to run this campaign"), options.campaign).toString()
        << '\n';
    return ExitBadInput;
}

} // namespace skytrace
