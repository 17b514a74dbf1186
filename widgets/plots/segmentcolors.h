#pragma once

// The segment colours of the plots: the registry's plotColour (Okabe–Ito: CV yellow, CA bluish green,
// CT blue), excluded white. bandColor() is the translucent fill for time bands behind a curve (alpha
// kSegmentBandAlpha: opaque enough that the bands stay apart under colour-vision deficiencies);
// modelColor() the solid colour for lines and legend swatches. The LaTeX tables keep the paper's.

#include "project/project.h"

#include <QColor>

namespace skytrace {

inline constexpr int kSegmentBandAlpha = 170;

QColor segmentModelColor(SegmentModel model);
QColor segmentBandColor(SegmentModel model); // modelColor with alpha for bands behind data

} // namespace skytrace
