#include "export/outputfiles.h"

#include "export/pointscsv.h"
#include "export/reportjson.h"
#include "export/strategytables.h"
#include "export/tableexport.h"
#include "export/trackexport.h"
#include "util/atomicwrite.h"

#include <QJsonDocument>

#include <array>

namespace skytrace {

namespace {

Status writeBytes(const QDir &dir, const char *name, const QByteArray &bytes)
{
    return writeFileAtomically(dir.absoluteFilePath(QString::fromLatin1(name)), bytes);
}

constexpr const char *kReport[] = { "report.json" };
Status writeReport(const OutputSources &s, const QDir &dir)
{
    const AnalysisRun &r = s.run;
    const QJsonObject report
        = s.report ? *s.report : buildReportJson(r.project, *r.experiment, *r.data, r.result, r.tuning);
    return writeBytes(dir, kReport[0], QJsonDocument(report).toJson(QJsonDocument::Indented));
}

constexpr const char *kPoints[] = { "points.csv" };
Status writePoints(const OutputSources &s, const QDir &dir)
{
    // With the inputs: the estimates' own σ and sensors follow the computed columns.
    return writePointsCsv(
        s.run.result, dir.absoluteFilePath(QString::fromLatin1(kPoints[0])), s.run.experiment.get());
}

constexpr const char *kSegmentsCsv[] = { "segments.csv" };
Status writeSegmentsCsv(const OutputSources &s, const QDir &dir)
{
    return writeBytes(dir, kSegmentsCsv[0], segmentsCsv(s.run.result));
}

constexpr const char *kOverallCsv[] = { "overall.csv" };
Status writeOverallCsv(const OutputSources &s, const QDir &dir)
{
    return writeBytes(dir, kOverallCsv[0], overallCsv(s.run.result));
}

constexpr const char *kSegmentsMd[] = { "segments.md" };
Status writeSegmentsMd(const OutputSources &s, const QDir &dir)
{
    return writeBytes(dir, kSegmentsMd[0], segmentsMarkdown(s.run.result));
}

constexpr const char *kSegmentsTex[] = { "segments.tex" };
Status writeSegmentsTex(const OutputSources &s, const QDir &dir)
{
    return writeBytes(dir, kSegmentsTex[0], segmentsLatex(s.run.result));
}

bool withStrategies(const OutputSources &s) { return s.strategies != nullptr; }

constexpr const char *kStrategiesCsv[] = { "strategies.csv" };
Status writeStrategiesCsv(const OutputSources &s, const QDir &dir)
{
    return writeBytes(dir, kStrategiesCsv[0], strategiesCsv(*s.strategies));
}

constexpr const char *kStrategiesMd[] = { "strategies.md" };
Status writeStrategiesMd(const OutputSources &s, const QDir &dir)
{
    return writeBytes(dir, kStrategiesMd[0], strategiesMarkdown(*s.strategies));
}

constexpr const char *kStrategiesTex[] = { "strategies.tex" };
Status writeStrategiesTex(const OutputSources &s, const QDir &dir)
{
    return writeBytes(dir, kStrategiesTex[0], strategiesLatex(*s.strategies));
}

// The order is exportAllTracks'.
constexpr const char *kTracks[] = { "tracks.gpx", "tracks.kml", "tracks.geojson" };
Status writeTracks(const OutputSources &s, const QDir &dir)
{
    return exportAllTracks(s.run, dir.absolutePath());
}

constexpr std::array kOutputFiles {
    OutputFile { .names = kReport, .group = OutputGroup::Tables, .write = writeReport },
    OutputFile { .names = kPoints, .group = OutputGroup::Tables, .write = writePoints },
    OutputFile { .names = kSegmentsCsv, .group = OutputGroup::Tables, .write = writeSegmentsCsv },
    OutputFile { .names = kOverallCsv, .group = OutputGroup::Tables, .write = writeOverallCsv },
    OutputFile { .names = kSegmentsMd, .group = OutputGroup::Tables, .write = writeSegmentsMd },
    OutputFile { .names = kSegmentsTex, .group = OutputGroup::Tables, .write = writeSegmentsTex },
    OutputFile { .names = kStrategiesCsv,
        .group = OutputGroup::Tables,
        .applies = withStrategies,
        .write = writeStrategiesCsv },
    OutputFile { .names = kStrategiesMd,
        .group = OutputGroup::Tables,
        .applies = withStrategies,
        .write = writeStrategiesMd },
    OutputFile { .names = kStrategiesTex,
        .group = OutputGroup::Tables,
        .applies = withStrategies,
        .write = writeStrategiesTex },
    OutputFile { .names = kTracks, .group = OutputGroup::Tracks, .write = writeTracks },
};

QStringList namesOf(bool (*keep)(const OutputFile &, const OutputSources *), const OutputSources *sources)
{
    QStringList names;
    for (const OutputFile &row : kOutputFiles)
        if (keep(row, sources))
            for (const char *name : row.names)
                names << QString::fromLatin1(name);
    return names;
}

} // namespace

std::span<const OutputFile> outputFiles() { return kOutputFiles; }

QStringList outputFileNames(const OutputSources &sources)
{
    return namesOf(
        [](const OutputFile &row, const OutputSources *s) { return row.always() || row.applies(*s); },
        &sources);
}

QStringList allOutputFileNames()
{
    return namesOf([](const OutputFile &, const OutputSources *) { return true; }, nullptr);
}

QStringList alwaysOutputFileNames()
{
    return namesOf([](const OutputFile &row, const OutputSources *) { return row.always(); }, nullptr);
}

} // namespace skytrace
