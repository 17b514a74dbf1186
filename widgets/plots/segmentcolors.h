#pragma once

// The segment colour table of the paper's velocity figure: CT red, CA green, CV yellow, excluded
// white. bandColor() is the translucent fill for time bands behind a curve; modelColor() the solid
// colour for lines and legend swatches.

#include "project/project.h"

#include <QColor>

namespace skytrace {

QColor segmentModelColor(SegmentModel model);
QColor segmentBandColor(SegmentModel model); // modelColor with alpha for bands behind data

} // namespace skytrace
