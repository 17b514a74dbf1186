#pragma once

// Leave-one-flight-out tuning of a campaign (issue #26, docs/campaigns.md): for each flight, q (and r
// when the tuning settings fit r) of each motion model fitted on the segments of all the *other*
// flights pooled (tuneSeries: one objective summed over them), then applied to that flight's
// segments of the model; beside it the same fit on the flight's own segments (in-sample), so that the
// two differ only in what the fit saw.
//
// A flight is prepared once (prepareTuningFlight: read, prepared, segmented, its segments' clean runs
// kept — 40 bytes a point — and its in-sample numbers computed while its data is at hand); every fit
// of the campaign then reuses those runs. The held-out flight is then analysed as any flight, with
// the fitted values as its segments' explicit q (and r). Pure computation; errors are values.

#include "analysis/campaign.h"
#include "analysis/tuning.h"

#include <span>
#include <vector>

namespace skytrace {

struct TuningFlight
{
    // The flight's project completed: automatic segments computed and written as its segments
    // ("segmentation" manual from here on, so that the held-out run keeps them), "tuning" removed.
    Project project;
    TuningOptions options; // the flight's "tuning"
    std::vector<TuningSeries> series; // its filtered segments' clean runs, in segment order
    FlightSummary inSample; // its numbers with q (and r) per model fitted on its own segments
    std::vector<ModelFit> inSampleFits;
};

// Reads, prepares and segments the flight, keeps its runs and computes its in-sample numbers. The
// project must have "tuning". Errors name the file (as a single run's).
Expected<TuningFlight> prepareTuningFlight(const QString &name, Project project);

// Per motion model of the registry that any of `training` has a filtered segment of: one fit over
// all those segments (every model the registry has, in its order; a model none of them has is left
// out). `flights` in each fit counts the flights that gave it a segment.
std::vector<ModelFit> fitModels(std::span<const TuningFlight *const> training, const TuningOptions &options);

// The held-out fits of flight `heldOut`: fitModels over every other flight.
std::vector<ModelFit> heldOutFits(
    std::span<const TuningFlight *const> flights, std::size_t heldOut, const TuningOptions &options);

// The project with each filtered segment of a fitted model given the fit's q (and r with tuneR) as
// explicit values; the segments of models without a fit keep theirs (their defaults).
Project withModelFits(Project project, std::span<const ModelFit> fits, bool tuneR);

} // namespace skytrace
