#pragma once

// The headless run (DESIGN §9): project → analysis → report.json, points.csv, tables and figures in
// the output folder. Returns the process exit code; one line on `err` for bad input (naming the file,
// line and problem) or an output that cannot be written.

#include "analysis/analysisrun.h"
#include "analysis/strategies.h"
#include "commandline.h"
#include "outputstage.h"

#include <QStringList>
#include <QTextStream>

#include <memory>
#include <optional>
#include <vector>

namespace skytrace {

int runHeadless(const CommandLine &options, QTextStream &out, QTextStream &err);

// The parts of the run that a campaign (campaignrunner.h) runs for each of its flights.
class StageTimes; // --timings (headlessrunner.cpp)

// One experiment analysed as the headless run does it, releasing what the outputs do not read (the
// truth's fixes, the pairs): the run and, with --strategies, the comparison.
struct HeadlessAnalysis
{
    std::shared_ptr<const AnalysisRun> run;
    std::optional<StrategyComparison> strategies;
};
// loadExperiment … makeAnalysisRun, and the checks a run makes before it writes (basemap, track
// tolerance). An Error is bad input (exit 2). Safe on any thread.
Expected<HeadlessAnalysis> analyseForHeadless(Project project, bool strategies, StageTimes *times = nullptr);
// Writes the run's outputs (report.json, points.csv, the tables, the tracks, the figures of
// options.formats) into the open stage and lists their names in *written. An Error (exit 3) names
// the file as it will be in --out. On the GUI thread (the figures).
Status writeHeadlessOutputs(const HeadlessAnalysis &analysis, const CommandLine &options,
    const OutputStage &stage, QStringList *written, StageTimes *times = nullptr);
// The files a run reads: none of them may be replaced by one of its outputs.
std::vector<OutputStage::Input> headlessRunInputs(const Project &project, const QString &projectPath);

// The written files as the run's "wrote …" line lists them: the pages of a figure written as several
// files ("segments.png", "segments.pdf", …, "segments-72.svg", in order) become one entry
// "segments.png … segments-72.svg (72 pages)", so that a long flight's line stays readable; every
// other name is listed as it is.
QString summarizeFileNames(const QStringList &names);

} // namespace skytrace
