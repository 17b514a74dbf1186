#include "headlessrunner.h"

#include "analysis/analysisrun.h"
#include "demolocator.h"
#include "export/atomicwrite.h"
#include "export/pointscsv.h"
#include "export/reportjson.h"
#include "export/tableexport.h"
#include "export/trackexport.h"
#ifdef SKYTRACE_WITH_GUI
#include "figures/figureexporter.h"
#endif

#include <QDir>
#include <QJsonDocument>

namespace skytrace {

int runHeadless(const CommandLine &options, QTextStream &out, QTextStream &err)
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

    QDir dir(options.outDir);
    if (!dir.mkpath(QStringLiteral("."))) {
        err << options.outDir << ": cannot create the output folder\n";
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

    for (const QString &w : r.result.warnings)
        err << "warning: " << w << '\n';
    out << "Skytrace: " << r.project.displayName() << ": K = " << r.result.paired << " paired points ("
        << r.result.unpaired << " unpaired, " << r.result.cleanedAway << " over " << r.project.maxErrorM
        << " m), " << r.result.segments.size() << " segments\n";
    if (!r.project.hasEstimates()) { // truth only: no errors to print
        out << "  truth only: no RF estimates (trajectory, speed and segment figures)\n";
        out << "  wrote " << written.join(QStringLiteral(", ")) << " to " << dir.absolutePath() << '\n';
        return ExitOk;
    }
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

} // namespace skytrace
