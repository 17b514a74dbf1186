#pragma once

// Display names of settings values in the UI language (issue #11 item 14: the German UI showed
// "nearest", "continuous" and "excluded"). The files keep the stable keys (alignmentModeName,
// noiseConventionName, segmentModelName); these are only what the user reads. Motion-model
// abbreviations (CV, CA, CT, …) stay as they are in every language; "excluded" is translated.

#include "data/alignment.h"
#include "project/project.h"
#include "tracking/filtersettings.h"

#include <QString>

namespace skytrace {

QString alignmentModeTitle(AlignmentMode mode);
QString noiseConventionTitle(NoiseConvention convention);
QString segmentModelLabel(SegmentModel model);
// The label of a model key as the Segments table stores it ("CV", "excluded"); unknown keys as they are.
QString segmentModelLabel(const QString &key);

} // namespace skytrace
