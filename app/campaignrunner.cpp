#include "campaignrunner.h"

#include "analysis/campaign.h"
#include "analysis/leaveoneflightout.h"
#include "export/campaignshard.h"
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

// Leave-one-flight-out (analysis/leaveoneflightout.h): every flight prepared once on the pool (its
// segments' runs kept, its in-sample numbers computed), then each flight's fits on the others; its
// project becomes the held-out one (the fitted values as explicit q and r) that the run analyses.
struct HeldOut
{
    TuningOptions options;
    std::vector<std::shared_ptr<const FlightSummary>> inSample; // per flight
    std::vector<std::vector<ModelFit>> fits, inSampleFits;
};

HeldOut tuneLeaveOneFlightOut(const Campaign &campaign, std::vector<std::optional<Project>> &projects,
    std::vector<FlightSummary> &summaries, int jobs, QTextStream &err)
{
    const std::size_t total = projects.size();
    HeldOut out;
    out.inSample.resize(total);
    out.fits.resize(total);
    out.inSampleFits.resize(total);
    std::vector<std::optional<TuningFlight>> prepared(total);
    std::vector<QString> errors(total);
    {
        QThreadPool pool;
        pool.setMaxThreadCount(jobs);
        for (std::size_t i = 0; i < total; ++i) {
            if (!projects[i])
                continue;
            pool.start([&, i] {
                try {
                    auto flight = prepareTuningFlight(campaign.flights[i].name, *projects[i]);
                    if (flight)
                        prepared[i] = std::move(flight).value();
                    else
                        errors[i] = flight.error().toString();
                } catch (const std::bad_alloc &) {
                    errors[i] = QStringLiteral("not enough memory to analyse this flight");
                } catch (const std::length_error &) {
                    errors[i] = QStringLiteral("not enough memory to analyse this flight");
                }
            });
        }
        pool.waitForDone();
    }
    // One q per model over all the flights needs one objective: every flight's "tuning" alike.
    std::vector<std::size_t> ok;
    for (std::size_t i = 0; i < total; ++i) {
        if (prepared[i] && !ok.empty() && !(prepared[i]->options == prepared[ok.front()]->options))
            errors[i] = makeError(QStringLiteral("its \"tuning\" settings differ from those of %1: "
                                                 "leave_one_flight_out fits every flight alike")
                                      .arg(campaign.flights[ok.front()].name),
                campaign.flights[i].path)
                            .toString();
        if (!errors[i].isEmpty()) {
            summaries[i] = failedFlight(campaign.flights[i].name, errors[i]);
            projects[i].reset();
            prepared[i].reset();
        } else if (prepared[i]) {
            ok.push_back(i);
        }
    }
    if (!ok.empty())
        out.options = prepared[ok.front()]->options;
    std::vector<const TuningFlight *> training;
    for (std::size_t i : ok)
        training.push_back(&*prepared[i]);
    {
        QThreadPool pool;
        pool.setMaxThreadCount(jobs);
        for (std::size_t n = 0; n < ok.size(); ++n)
            pool.start([&, n] { out.fits[ok[n]] = heldOutFits(training, n, out.options); });
        pool.waitForDone();
    }
    for (std::size_t i : ok) {
        TuningFlight &flight = *prepared[i];
        projects[i] = withModelFits(std::move(flight.project), out.fits[i], out.options.tuneR);
        int fitted = 0;
        for (const ModelFit &fit : out.fits[i])
            fitted += fit.fit.fitted ? 1 : 0;
        err << "[tuning] " << oneLine(campaign.flights[i].name, 80) << ": "
            << QStringLiteral("%1 filtered segments; held out: %2 of %3 models fitted on %4 other flights")
                   .arg(flight.series.size())
                   .arg(fitted)
                   .arg(out.fits[i].size())
                   .arg(ok.size() - 1)
            << '\n';
        out.inSample[i] = std::make_shared<const FlightSummary>(std::move(flight.inSample));
        out.inSampleFits[i] = std::move(flight.inSampleFits);
        prepared[i].reset(); // its runs are not needed any more
    }
    err.flush();
    return out;
}

// Writes `files` into the open stage and commits them; an Error (exit 3) names the file.
Status writeCampaignFiles(OutputStage &stage, const std::vector<std::pair<QString, QByteArray>> &files,
    QStringList *written, QStringList *warnings)
{
    const QDir dir(stage.path());
    for (const auto &[name, bytes] : files) {
        if (const Status s = writeFileAtomically(dir.absoluteFilePath(name), bytes); !s)
            return stage.named(s.error());
        *written << name;
    }
    return stage.commit(*written, warnings);
}

std::vector<std::pair<QString, QByteArray>> campaignTables(const CampaignSummary &summary)
{
    return {
        { QStringLiteral("campaign.csv"), campaignCsv(summary) },
        { QStringLiteral("campaign.md"), campaignMarkdown(summary) },
        { QStringLiteral("campaign.tex"), campaignLatex(summary) },
        { QStringLiteral("campaign.json"),
            QJsonDocument(campaignJson(summary)).toJson(QJsonDocument::Indented) },
    };
}

// The pooled line of stdout.
void printPooled(const CampaignSummary &summary, std::size_t total, QTextStream &out)
{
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
}

int runCampaignUnguarded(const CommandLine &options, QTextStream &out, QTextStream &err)
{
    auto campaign = loadCampaign(options.campaign);
    if (!campaign) {
        err << campaign.error().toString() << '\n';
        return ExitBadInput;
    }
    const bool sharded = options.shardCount > 0;
    if (sharded && campaign->protocol == TuningProtocol::LeaveOneFlightOut) {
        err << makeError(QStringLiteral("leave_one_flight_out fits every flight on all the others: a shard "
                                        "does not have them; run the campaign without --shard"),
            campaign->filePath)
                   .toString()
            << '\n';
        return ExitBadInput;
    }
    for (const QString &w : campaign->warnings)
        err << "warning: " << oneLine(w) << '\n';
    // A shard: every N-th flight from the i-th; the others are neither analysed nor checked.
    std::vector<CampaignFlight> everyFlight = campaign->flights;
    if (sharded) {
        std::vector<CampaignFlight> mine;
        for (std::size_t k :
            CampaignShard::positions(everyFlight.size(), options.shardIndex, options.shardCount))
            mine.push_back(everyFlight[k]);
        campaign->flights = std::move(mine);
    }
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
    const bool leaveOneFlightOut = campaign->protocol == TuningProtocol::LeaveOneFlightOut;
    HeldOut heldOut;
    if (leaveOneFlightOut)
        heldOut = tuneLeaveOneFlightOut(*campaign, projects, summaries, jobs, err);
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
                if (leaveOneFlightOut) {
                    summaries[a.index].inSample = heldOut.inSample[a.index];
                    summaries[a.index].heldOutFits = heldOut.fits[a.index];
                    summaries[a.index].inSampleFits = heldOut.inSampleFits[a.index];
                }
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

    if (const Status s = campaignStage.open(&notes); !s) {
        err << s.error().toString() << '\n';
        return ExitCannotWrite;
    }
    QStringList written, warnings;
    std::optional<CampaignSummary> summary;
    std::vector<std::pair<QString, QByteArray>> files;
    int failed = 0;
    if (sharded) {
        CampaignShard shard;
        shard.campaign = campaign->name;
        shard.digest = campaign->digest;
        for (const CampaignFlight &f : everyFlight)
            shard.flights << f.name;
        shard.index = options.shardIndex;
        shard.count = options.shardCount;
        for (const FlightSummary &f : summaries)
            failed += f.ok() ? 0 : 1;
        shard.summaries = std::move(summaries);
        files.push_back({ campaignShardFileName(), campaignShardJson(shard) });
    } else {
        summary
            = summarizeCampaign(campaign->name, std::move(summaries), campaign->protocol, heldOut.options);
        failed = summary->failed;
        files = campaignTables(*summary);
    }
    if (const Status s = writeCampaignFiles(campaignStage, files, &written, &warnings); !s) {
        err << s.error().toString() << '\n';
        return ExitCannotWrite;
    }
    for (const QString &w : warnings)
        err << "warning: " << oneLine(w) << '\n';
    for (const QString &note : notes)
        err << "note: " << oneLine(note) << '\n';

    if (summary) {
        printPooled(*summary, total, out);
        out << "  wrote " << written.join(QStringLiteral(", ")) << " and a folder per flight to "
            << campaignStage.outPath() << '\n';
    } else {
        out << "Skytrace campaign " << campaign->name << ", shard " << options.shardIndex << '/'
            << options.shardCount << ": " << total << " of " << everyFlight.size() << " flights, " << failed
            << " failed\n  wrote " << written.join(QStringLiteral(", ")) << " and a folder per flight to "
            << campaignStage.outPath() << " (merge the shards with --merge-campaign)\n";
    }
    return failed > 0 ? ExitSomeFlightsFailed : ExitOk;
}

// The shard file of a --merge-campaign argument: a shard's output folder, or the file itself.
QString shardFile(const QString &given)
{
    const QFileInfo info(given);
    if (info.isDir())
        return QDir::cleanPath(QDir(info.absoluteFilePath()).filePath(campaignShardFileName()));
    return QDir::cleanPath(info.absoluteFilePath());
}

QString shardName(const CampaignShard &s) { return QStringLiteral("shard %1/%2").arg(s.index).arg(s.count); }

int mergeCampaignUnguarded(const CommandLine &options, QTextStream &out, QTextStream &err)
{
    const auto fail = [&err](const Error &e) {
        err << e.toString() << '\n';
        return ExitBadInput;
    };
    std::vector<CampaignShard> shards;
    QStringList paths;
    for (const QString &given : options.mergeCampaign) {
        const QString path = shardFile(given);
        QFile file(path);
        if (!file.exists())
            return fail(makeError(
                QStringLiteral("no %1: not the output folder of a --shard run").arg(campaignShardFileName()),
                QFileInfo(given).isDir() ? path : given));
        if (file.size() > (qint64(1) << 31) || !file.open(QIODevice::ReadOnly))
            return fail(
                makeError(QStringLiteral("cannot read the shard file: %1").arg(file.errorString()), path));
        auto shard = parseCampaignShard(file.readAll(), path);
        if (!shard)
            return fail(shard.error());
        // One campaign, cut one way, each shard once.
        if (!shards.empty()) {
            const CampaignShard &first = shards.front();
            if (shard->digest != first.digest || shard->flights != first.flights)
                return fail(
                    makeError(QStringLiteral("a shard of another campaign (\"%1\", %2 flights) than %3 "
                                             "(\"%4\", %5 flights)")
                                  .arg(shard->campaign)
                                  .arg(shard->flights.size())
                                  .arg(paths.front(), first.campaign)
                                  .arg(first.flights.size()),
                        path));
            if (shard->count != first.count)
                return fail(makeError(QStringLiteral("%1 of a campaign cut into %2 shards, %3 into %4")
                                          .arg(shardName(*shard))
                                          .arg(shard->count)
                                          .arg(paths.front())
                                          .arg(first.count),
                    path));
            for (std::size_t i = 0; i < shards.size(); ++i)
                if (shards[i].index == shard->index)
                    return fail(makeError(
                        QStringLiteral("%1 twice: it is %2 too").arg(shardName(*shard), paths[qsizetype(i)]),
                        path));
        }
        // Its flights: exactly every N-th from the i-th.
        const std::vector<std::size_t> positions
            = CampaignShard::positions(std::size_t(shard->flights.size()), shard->index, shard->count);
        for (std::size_t n = 0; n < std::max(positions.size(), shard->summaries.size()); ++n) {
            if (n >= positions.size())
                return fail(
                    makeError(QStringLiteral("%1 holds flight \"%2\", which is not one of its flights")
                                  .arg(shardName(*shard), shard->summaries[n].name),
                        path));
            const QString &expected = shard->flights[qsizetype(positions[n])];
            if (n >= shard->summaries.size())
                return fail(
                    makeError(QStringLiteral("%1 lacks flight \"%2\" (a shard run that did not finish?)")
                                  .arg(shardName(*shard), expected),
                        path));
            if (shard->summaries[n].name != expected)
                return fail(makeError(QStringLiteral("%1 holds flight \"%2\" where flight \"%3\" should be")
                                          .arg(shardName(*shard), shard->summaries[n].name, expected),
                    path));
        }
        paths << path;
        shards.push_back(std::move(shard).value());
    }
    const CampaignShard &first = shards.front();
    for (int i = 1; i <= first.count; ++i)
        if (std::none_of(shards.begin(), shards.end(), [i](const CampaignShard &s) { return s.index == i; }))
            return fail(makeError(QStringLiteral("shard %1/%2 of campaign \"%3\" is missing: give the output "
                                                 "folders of all %2 shards")
                                      .arg(i)
                                      .arg(first.count)
                                      .arg(first.campaign),
                paths.front()));

    // The summaries in the campaign's order, as one run holds them.
    std::vector<FlightSummary> summaries(std::size_t(first.flights.size()));
    for (CampaignShard &shard : shards) {
        const std::vector<std::size_t> positions
            = CampaignShard::positions(summaries.size(), shard.index, shard.count);
        for (std::size_t n = 0; n < positions.size(); ++n)
            summaries[positions[n]] = std::move(shard.summaries[n]);
    }
    const std::size_t total = summaries.size();
    const CampaignSummary summary = summarizeCampaign(first.campaign, std::move(summaries));

    OutputStage stage(QDir::cleanPath(QFileInfo(options.outDir).absoluteFilePath()));
    std::vector<OutputStage::Input> inputs;
    for (const QString &p : paths)
        inputs.push_back({ QStringLiteral("shard"), p });
    QStringList notes, written, warnings;
    Status s = stage.prepare(inputs, &notes);
    if (s)
        s = stage.open(&notes);
    if (s)
        s = writeCampaignFiles(stage, campaignTables(summary), &written, &warnings);
    if (!s) {
        err << s.error().toString() << '\n';
        return ExitCannotWrite;
    }
    for (const QString &w : warnings)
        err << "warning: " << oneLine(w) << '\n';
    for (const QString &note : notes)
        err << "note: " << oneLine(note) << '\n';
    printPooled(summary, total, out);
    out << "  merged " << shards.size() << " shards; wrote " << written.join(QStringLiteral(", ")) << " to "
        << stage.outPath() << '\n';
    return summary.failed > 0 ? ExitSomeFlightsFailed : ExitOk;
}

// `run`, with running out of memory one line naming `file` (exit 2) instead of an abort.
int guarded(int (*run)(const CommandLine &, QTextStream &, QTextStream &), const char *what,
    const QString &file, const CommandLine &options, QTextStream &out, QTextStream &err)
{
    try {
        return run(options, out, err);
    } catch (const std::bad_alloc &) {
    } catch (const std::length_error &) { }
    err << makeError(QStringLiteral("not enough memory to %1").arg(QLatin1String(what)), file).toString()
        << '\n';
    return ExitBadInput;
}

} // namespace

int runMergeCampaign(const CommandLine &options, QTextStream &out, QTextStream &err)
{
    return guarded(mergeCampaignUnguarded, "merge these shards", options.outDir, options, out, err);
}

int runCampaign(const CommandLine &options, QTextStream &out, QTextStream &err)
{
    return guarded(runCampaignUnguarded, "run this campaign", options.campaign, options, out, err);
}

} // namespace skytrace
