#include "headlessrunner.h"

#include "analysis/analysisrun.h"
#include "analysis/strategies.h"
#include "campaignrunner.h"
#include "demolocator.h"
#include "export/outputfiles.h"
#include "export/reportjson.h"
#include "export/trackexport.h"
#include "geo/basemap.h"
#include "outputstage.h"
#include "util/atomicwrite.h"
#include "util/oneline.h"
#ifdef SKYTRACE_WITH_GUI
#include "figures/figureexporter.h"
#endif

#include <QDir>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <functional>
#include <new>
#include <stdexcept>

namespace skytrace {

// Wall-clock time of each stage of the run (--timings), in order: on stdout as one line and in
// report.json as "timings": {"read_ms": …, …, "total_ms": …}. A stage can carry parts that ran side
// by side on several threads (the figures): their times follow it in the line, in parentheses, and
// are keys of their own in the JSON (e.g. "figure_speed_ms"); they may add up to more than it.
class StageTimes
{
public:
    StageTimes()
    {
        m_total.start();
        m_lap.start();
    }
    // Ends the stage that started at the previous lap.
    void lap(const QString &stage)
    {
        m_stages.append({ { stage, double(m_lap.nsecsElapsed()) / 1e6 }, std::exchange(m_parts, {}) });
        m_lap.restart();
    }
    // A part of the stage the next lap() ends.
    void addPart(const QString &part, double ms) { m_parts.append({ part, ms }); }

    QJsonObject json() const
    {
        QJsonObject o;
        const auto insert = [&o](const Part &p) {
            o.insert(QString(p.name).replace(QLatin1Char(' '), QLatin1Char('_')) + QStringLiteral("_ms"),
                rounded(p.ms));
        };
        for (const Stage &stage : m_stages) {
            insert(stage);
            for (const Part &part : stage.parts)
                insert(part);
        }
        o.insert(QStringLiteral("total_ms"), rounded(totalMs()));
        return o;
    }
    QString line() const
    {
        const auto text
            = [](const Part &p) { return QStringLiteral("%1 %2").arg(p.name).arg(p.ms, 0, 'f', 1); };
        QStringList parts;
        for (const Stage &stage : m_stages) {
            QStringList sub;
            for (const Part &part : stage.parts)
                sub << text(part);
            parts << (sub.isEmpty() ? text(stage)
                                    : text(stage) + QStringLiteral(" (on all threads: ")
                        + sub.join(QStringLiteral(", ")) + QLatin1Char(')'));
        }
        parts << QStringLiteral("total %1").arg(totalMs(), 0, 'f', 1);
        return QStringLiteral("  timings (ms): ") + parts.join(QStringLiteral(", "));
    }

private:
    double totalMs() const { return double(m_total.nsecsElapsed()) / 1e6; }
    static double rounded(double ms) { return std::round(ms * 1000.0) / 1000.0; }

    struct Part
    {
        QString name;
        double ms = 0;
    };
    struct Stage : Part
    {
        QList<Part> parts;
    };

    QElapsedTimer m_total, m_lap;
    QList<Stage> m_stages;
    QList<Part> m_parts;
};

std::vector<OutputStage::Input> headlessRunInputs(const Project &project, const QString &projectPath)
{
    std::vector<OutputStage::Input> inputs { { QStringLiteral("project"), projectPath },
        { QStringLiteral("truth"), project.truth.path },
        { QStringLiteral("estimates"), project.estimates.path } };
    if (!project.sensorsInline)
        inputs.push_back({ QStringLiteral("sensors"), project.sensorsFile.path });
    if (project.basemap)
        inputs.push_back({ QStringLiteral("basemap"), project.basemap->path });
    return inputs;
}

Expected<HeadlessAnalysis> analyseForHeadless(Project project, bool strategies, StageTimes *times)
{
    const auto lap = [times](const char *stage) {
        if (times)
            times->lap(QLatin1String(stage));
    };
    // runAnalysis, stage by stage.
    auto experiment = loadExperiment(project);
    if (!experiment)
        return experiment.error();
    lap("read");
    auto data = prepareData(*experiment, project);
    if (!data)
        return data.error();
    lap("prepare");
    Project analysed = std::move(project);
    // The run's inputs are const once shared; this run shares them with nobody, and releases parts
    // of them through its own mutable handles.
    const auto inputs = std::make_shared<Experiment>(std::move(experiment).value());
    const auto prepared = std::make_shared<PreparedData>(std::move(data).value());
    // Once in the frame the truth's fixes are not read again (the prepared data holds its times,
    // positions and altitudes): released, they are half of a long flight's memory. The track export
    // then converts the thinned truth line back from the frame (to 1e-9°, DESIGN §9).
    std::vector<GeoFix>().swap(inputs->truth.fixes); // (= {} would keep the capacity)
    // A basemap that cannot be read is bad input like any other file (the figures would only show it
    // as red text): checked before anything is written.
    std::shared_ptr<const RunBasemap> basemap = loadRunBasemap(analysed, *prepared);
    if (basemap && basemap->error) {
        Error e = *basemap->error;
        e.message = QStringLiteral("basemap: ") + e.message;
        return e;
    }
    if (basemap)
        lap("basemap");
    std::vector<SegmentTuning> tuning
        = completeProject(analysed, *prepared); // automatic segments, tuned noise
    HeadlessAnalysis out;
    out.run = std::make_shared<const AnalysisRun>(
        makeAnalysisRun(inputs, prepared, std::move(basemap), analysed, std::move(tuning)));
    lap("analyze");
    // The strategy comparison reruns the analysis several ways: it needs the pairs still.
    if (strategies && out.run->project.hasEstimates()) {
        out.strategies = compareStrategies(*prepared, out.run->project);
        lap("strategies");
    }
    // The pairs live on in result.points; nothing after analyze() reads them (a GUI rerun would).
    std::vector<PairedPoint>().swap(prepared->alignment.pairs);

    // So is an invalid track tolerance ("export" section of the project).
    if (const Expected<TrackExportOptions> tracks = trackExportOptions(out.run->project); !tracks)
        return tracks.error();
    return out;
}

namespace {

// The --timings stage of an output group.
QString groupStage(OutputGroup group)
{
    return group == OutputGroup::Tables ? QStringLiteral("tables") : QStringLiteral("tracks");
}

} // namespace

Status writeHeadlessOutputs(const HeadlessAnalysis &analysis, const CommandLine &options,
    const OutputStage &stage, QStringList *written, StageTimes *times)
{
    const auto lap = [times](const QString &stageName) {
        if (times)
            times->lap(stageName);
    };
    const QDir dir(stage.path());
    const AnalysisRun &r = *analysis.run;
    const QJsonObject report = buildReportJson(r.project, *r.experiment, *r.data, r.result, r.tuning);
    // The output-file table (export/outputfiles.h), one file at a time, each made when it is written
    // (points.csv streamed): a long flight's tables are never all in memory together.
    const OutputSources sources {
        .run = r, .report = &report, .strategies = analysis.strategies ? &*analysis.strategies : nullptr
    };
    std::optional<OutputGroup> group;
    for (const OutputFile &file : outputFiles()) {
        if (!file.always() && !file.applies(sources))
            continue;
        if (group && *group != file.group)
            lap(groupStage(*group));
        group = file.group;
        if (const Status s = file.write(sources, dir); !s)
            return stage.named(s.error());
        for (const char *name : file.names)
            *written << QString::fromLatin1(name);
    }
    if (group)
        lap(groupStage(*group));
#ifdef SKYTRACE_WITH_GUI
    QList<std::pair<FigureKind, double>> figureMs;
    if (const Status s = FigureExporter::exportAllFigures(
            r, dir.absolutePath(), options.formats, options.sizeInches, options.dpi, written, &figureMs);
        !s)
        return stage.named(s.error());
    if (times) {
        for (const auto &[kind, ms] : figureMs)
            times->addPart(QStringLiteral("figure ") + figureKindName(kind), ms);
        if (!figureMs.isEmpty())
            times->lap(QStringLiteral("figures"));
    }
#endif
    // Asked for: report.json again, now with the times of every stage so far.
    if (options.timings && times) {
        QJsonObject timed = report;
        timed.insert(QStringLiteral("timings"), times->json());
        if (const Status s = writeFileAtomically(dir.absoluteFilePath(QStringLiteral("report.json")),
                QJsonDocument(timed).toJson(QJsonDocument::Indented));
            !s)
            return stage.named(s.error());
        times->lap(QStringLiteral("timed report"));
    }
    return Ok {};
}

namespace {

int runHeadlessUnguarded(const CommandLine &options, QTextStream &out, QTextStream &err)
{
    StageTimes times;
    QString projectPath = options.project;
    if (options.demo) {
        projectPath = findDemoProject();
        if (projectPath.isEmpty()) {
            err << "skytrace: the demo experiment was not found (set SKYTRACE_DEMO_DIR)\n";
            return ExitBadInput;
        }
    }
    auto project = loadProject(projectPath);
    if (!project) {
        err << project.error().toString() << '\n';
        return ExitBadInput;
    }
    // --out checked before any work: where it leads, and that no output would replace an input.
    OutputStage stage(options.outDir);
    QStringList outNotes;
    if (const Status s = stage.prepare(headlessRunInputs(*project, projectPath), &outNotes); !s) {
        err << s.error().toString() << '\n';
        return ExitCannotWrite;
    }
    auto analysis = analyseForHeadless(std::move(project).value(), options.strategies, &times);
    if (!analysis) {
        err << analysis.error().toString() << '\n';
        return ExitBadInput;
    }
    if (const Status s = stage.open(&outNotes); !s) {
        err << s.error().toString() << '\n';
        return ExitCannotWrite;
    }
    QStringList written;
    if (const Status s = writeHeadlessOutputs(*analysis, options, stage, &written, &times); !s) {
        err << s.error().toString() << '\n';
        return ExitCannotWrite;
    }
    QStringList commitWarnings;
    if (const Status s = stage.commit(written, &commitWarnings); !s) {
        err << s.error().toString() << '\n';
        return ExitCannotWrite;
    }
    for (const QString &w : commitWarnings)
        err << "warning: " << oneLine(w) << '\n';
    for (const QString &note : outNotes)
        err << "note: " << oneLine(note) << '\n';
    times.lap(QStringLiteral("commit"));

    const AnalysisRun &r = *analysis->run;
    for (const QString &w : inputWarnings(*r.experiment, r.project))
        err << "warning: " << w << '\n';
    for (const QString &w : r.result.warnings)
        err << "warning: " << oneLine(w) << '\n';
    out << "Skytrace: " << r.project.displayName() << ": K = " << r.result.paired << " paired points ("
        << r.result.unpaired << " unpaired, " << r.result.cleanedAway << " over " << r.project.maxErrorM
        << " m";
    if (r.result.maxPredictedSigmaM)
        out << ", " << r.result.cleanedByGeometry << QStringLiteral(" over the predicted-σ limit of ")
            << *r.result.maxPredictedSigmaM << " m";
    out << "), " << r.result.segments.size() << " segments\n";
    if (!r.project.hasEstimates()) { // truth only: no errors to print
        out << "  truth only: no RF estimates (trajectory, speed and segment figures)\n";
        out << "  wrote " << summarizeFileNames(written) << " to " << stage.outPath() << '\n';
        if (options.timings)
            out << times.line() << '\n';
        return ExitOk;
    }
    out << QStringLiteral("  RF raw   mean %1 m, p90 %2 m, max %3 m (all %4 paired points)\n")
               .arg(r.result.rfRaw.mean, 0, 'f', 2)
               .arg(r.result.rfRaw.p90, 0, 'f', 2)
               .arg(r.result.rfRaw.max, 0, 'f', 2)
               .arg(r.result.rfRaw.n);
    // RF against the EKF only over the same points (the clean points of the filtered segments).
    if (const Comparison *clean = r.result.comparison(Estimator::EkfClean); clean && clean->n() > 0)
        out << QStringLiteral("  clean, same %1 points: RF mean %2 m, p90 %3 m; EKF mean %4 m, p90 %5 m\n")
                   .arg(clean->n())
                   .arg(clean->rf.mean, 0, 'f', 2)
                   .arg(clean->rf.p90, 0, 'f', 2)
                   .arg(clean->estimator.mean, 0, 'f', 2)
                   .arg(clean->estimator.p90, 0, 'f', 2);
    out << "  wrote " << summarizeFileNames(written) << " to " << stage.outPath() << '\n';
    if (options.timings)
        out << times.line() << '\n';
    return ExitOk;
}

} // namespace

QString summarizeFileNames(const QStringList &names)
{
    static const QRegularExpression laterPage(QStringLiteral("^(.+)-([0-9]+)\\.[^.]+$"));
    const auto stemOf = [](const QString &name) {
        const qsizetype dot = name.lastIndexOf(QLatin1Char('.'));
        return dot < 0 ? name : name.left(dot);
    };
    QStringList parts;
    for (qsizetype i = 0; i < names.size();) {
        // names[i] and what follows it with its stem (other formats) or as a later page of it.
        const QString stem = stemOf(names[i]);
        qsizetype end = i + 1;
        int pages = 1;
        for (; end < names.size(); ++end) {
            if (stemOf(names[end]) == stem)
                continue;
            const QRegularExpressionMatch m = laterPage.match(names[end]);
            if (!m.hasMatch() || m.captured(1) != stem)
                break;
            pages = std::max(pages, m.captured(2).toInt());
        }
        if (pages > 1) {
            parts << QStringLiteral("%1 … %2 (%3 pages)").arg(names[i], names[end - 1]).arg(pages);
        } else {
            for (qsizetype k = i; k < end; ++k)
                parts << names[k];
        }
        i = end;
    }
    return parts.join(QStringLiteral(", "));
}

int runHeadless(const CommandLine &options, QTextStream &out, QTextStream &err)
{
    if (!options.campaign.isEmpty())
        return runCampaign(options, out, err);
    // The run's edge: an input too large for this machine's memory ends the run with one line,
    // never with std::terminate (a reservation the size of a forged count used to abort).
    try {
        return runHeadlessUnguarded(options, out, err);
    } catch (const std::bad_alloc &) {
    } catch (const std::length_error &) { }
    err << makeError(QStringLiteral("not enough memory to analyse this experiment (are the input files "
                                    "far larger than expected?)"),
        options.demo ? QStringLiteral("demo") : options.project)
               .toString()
        << '\n';
    return ExitBadInput;
}

} // namespace skytrace
