#include "headlessrunner.h"

#include "analysis/analysisrun.h"
#include "demolocator.h"
#include "export/atomicwrite.h"
#include "export/pointscsv.h"
#include "export/reportjson.h"
#include "export/tableexport.h"
#include "export/trackexport.h"
#include "geo/basemap.h"
#include "util/oneline.h"
#ifdef SKYTRACE_WITH_GUI
#include "figures/figureexporter.h"
#endif

#include <QDir>
#include <QJsonDocument>

#include <new>
#include <stdexcept>

namespace skytrace {

namespace {

// One warning line per input file that had skipped rows, then the reader's own notes (sorted,
// duplicates dropped, rows without fix): the run succeeds, but the user sees what was left out.
void printReadWarnings(const ReadReport &report, const QString &path, QTextStream &err)
{
    if (report.rowsSkipped > 0) {
        QStringList reasons;
        for (auto it = report.skippedByReason.begin(); it != report.skippedByReason.end(); ++it)
            reasons << QStringLiteral("%1: %2").arg(it.key()).arg(it.value());
        const Error e = makeError(QStringLiteral("%1 of %2 rows skipped (%3); the first: %4")
                                      .arg(report.rowsSkipped)
                                      .arg(report.rowsRead)
                                      .arg(reasons.join(QStringLiteral(", ")), report.messages.value(0)),
            path);
        err << "warning: " << e.toString() << '\n';
    }
    for (const QString &w : report.warnings)
        err << "warning: " << oneLine(w) << '\n';
}

int runHeadlessUnguarded(const CommandLine &options, QTextStream &out, QTextStream &err)
{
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
    auto run = runAnalysis(*project);
    if (!run) {
        err << run.error().toString() << '\n';
        return ExitBadInput;
    }
    // A basemap that cannot be read is bad input like any other file (the figures would only
    // show it as red text): checked before anything is written.
    if (run->project.basemap && run->data.frame) {
        if (Expected<Basemap> map = loadBasemap(run->project.basemap->path, *run->data.frame); !map) {
            Error e = map.error();
            e.message = QStringLiteral("basemap: ") + e.message;
            err << e.toString() << '\n';
            return ExitBadInput;
        }
    }

    QDir dir(options.outDir);
    if (!dir.mkpath(QStringLiteral("."))) {
        err << makeError(QStringLiteral("cannot create the output folder"), options.outDir).toString()
            << '\n';
        return ExitCannotWrite;
    }
    QStringList written;
    const auto write = [&](const QString &name, const QByteArray &data) {
        const QString path = dir.absoluteFilePath(name);
        const Status s = writeFileAtomically(path, data);
        if (s)
            written << name;
        return s;
    };
    const AnalysisRun &r = *run;
    const QJsonObject report = buildReportJson(r.project, r.experiment, r.data, r.result);
    for (const auto &[name, data] : std::initializer_list<std::pair<QString, QByteArray>> {
             { QStringLiteral("report.json"), QJsonDocument(report).toJson(QJsonDocument::Indented) },
             { QStringLiteral("points.csv"), pointsCsv(r.result) },
             { QStringLiteral("segments.csv"), segmentsCsv(r.result) },
             { QStringLiteral("overall.csv"), overallCsv(r.result) },
             { QStringLiteral("segments.md"), segmentsMarkdown(r.result) },
             { QStringLiteral("segments.tex"), segmentsLatex(r.result) } }) {
        const Status s = write(name, data);
        if (!s) {
            err << s.error().toString() << '\n';
            return ExitCannotWrite;
        }
    }
    // Tracks back in WGS84 (GPX, KML, GeoJSON) and the figures in every requested format.
    if (const Status s = exportAllTracks(r, dir.absolutePath(), &written); !s) {
        err << s.error().toString() << '\n';
        return ExitCannotWrite;
    }
#ifdef SKYTRACE_WITH_GUI
    if (const Status s = FigureExporter::exportAllFigures(
            r, dir.absolutePath(), options.formats, options.sizeInches, options.dpi, &written);
        !s) {
        err << s.error().toString() << '\n';
        return ExitCannotWrite;
    }
#endif

    printReadWarnings(r.experiment.truthReport, r.project.truth.path, err);
    printReadWarnings(r.experiment.estimatesReport, r.project.estimates.path, err);
    if (!r.project.sensorsInline)
        printReadWarnings(r.experiment.sensorsReport, r.project.sensorsFile.path, err);
    for (const QString &w : r.result.warnings)
        err << "warning: " << oneLine(w) << '\n';
    out << "Skytrace: " << r.project.displayName() << ": K = " << r.result.paired << " paired points ("
        << r.result.unpaired << " unpaired, " << r.result.cleanedAway << " over " << r.project.maxErrorM
        << " m), " << r.result.segments.size() << " segments\n";
    out << QStringLiteral("  RF raw   mean %1 m, p90 %2 m, max %3 m\n")
               .arg(r.result.rfRaw.mean, 0, 'f', 2)
               .arg(r.result.rfRaw.p90, 0, 'f', 2)
               .arg(r.result.rfRaw.max, 0, 'f', 2);
    out << QStringLiteral("  RF clean mean %1 m, p90 %2 m; EKF clean mean %3 m, p90 %4 m\n")
               .arg(r.result.rfClean.mean, 0, 'f', 2)
               .arg(r.result.rfClean.p90, 0, 'f', 2)
               .arg(r.result.ekfClean.mean, 0, 'f', 2)
               .arg(r.result.ekfClean.p90, 0, 'f', 2);
    out << "  wrote " << written.join(QStringLiteral(", ")) << " to " << dir.absolutePath() << '\n';
    return ExitOk;
}

} // namespace

int runHeadless(const CommandLine &options, QTextStream &out, QTextStream &err)
{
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
