#pragma once

// "tuning" in the project file (issue #15, docs/tuning.md): fit each filtered segment's q (and
// optionally r) when the experiment is analysed (analysis/tuning.h does it), as if the values had
// been typed in. Absent = no tuning. Plain values; project.cpp reads and writes them.

#include <QString>

#include <optional>

namespace skytrace {

enum class TuningObjective
{
    Oracle, // the mean error of the filtered positions against the truth
    InnovationLikelihood // the negative log-likelihood of the RF estimates' innovations (no truth)
};

QString tuningObjectiveName(TuningObjective objective); // "oracle", "likelihood"
std::optional<TuningObjective> parseTuningObjective(const QString &text);

struct TuningOptions
{
    TuningObjective objective = TuningObjective::Oracle;
    bool tuneR = false; // also fit r.x, r.y ("r": true)
    double rangeDecades = 3.0; // each parameter within start × 10^±rangeDecades ("range_decades")
    int maxEvaluations = 400;
    double relativeTolerance = 1e-4; // on the log-parameters
    friend bool operator==(const TuningOptions &, const TuningOptions &) = default;
};

} // namespace skytrace
