#pragma once

// The files of one run's output folder other than the figures (those are export/figurenames.h's), in
// one table: the headless run (app/headlessrunner.cpp), the GUI's Export dialog
// (widgets/dialogs/exportjob.cpp) and the output staging (app/outputstage.cpp) all read it, so an
// output file is one row in outputfiles.cpp (docs/ARCHITECTURE.md, "Where to add…"). A row writes
// one or several files (the three track formats share the features they are made of); each file is
// written atomically and, for the long ones (points.csv), streamed.

#include "analysis/analysisrun.h"
#include "analysis/strategies.h"
#include "util/expected.h"

#include <QDir>
#include <QJsonObject>
#include <QStringList>

#include <span>

namespace skytrace {

// What the rows are made of.
struct OutputSources
{
    const AnalysisRun &run;
    // report.json as the caller built it (the headless run writes it again with its timings); null:
    // built by the row.
    const QJsonObject *report = nullptr;
    const StrategyComparison *strategies = nullptr; // --strategies; null: no strategy tables
};

enum class OutputGroup
{
    Tables, // report.json, points.csv and the tables
    Tracks, // the tracks in WGS84
};

struct OutputFile
{
    std::span<const char *const> names; // the files the row writes, in the order written
    OutputGroup group;
    // Whether the run writes the row at all: null = always.
    bool (*applies)(const OutputSources &) = nullptr;
    // Writes the files into dir; an Error names the file.
    Status (*write)(const OutputSources &, const QDir &dir) = nullptr;
    // Whether every run writes it (a folder of such a name in --out is refused before any work).
    bool always() const { return applies == nullptr; }
};

// Every row, in the order a run writes them.
std::span<const OutputFile> outputFiles();

// The names the rows that apply to these sources write, in order.
QStringList outputFileNames(const OutputSources &sources);
// Every name any row can write (whatever applies).
QStringList allOutputFileNames();
// The names of the rows every run writes.
QStringList alwaysOutputFileNames();

} // namespace skytrace
