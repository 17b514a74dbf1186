#pragma once

// The segment colours of the plots: the registry's plotColour (Okabe–Ito: CV yellow, CA bluish green,
// CT blue), excluded white. bandColor() is the translucent fill for time bands behind a curve (alpha
// kSegmentBandAlpha: opaque enough that the bands stay apart under colour-vision deficiencies);
// modelColor() the solid colour for lines and legend swatches. The LaTeX tables keep the paper's, and
// so do figures drawn with SegmentPalette::Paper (the registry's table colour: CT red, CA green, CV
// yellow). The project's "export": {"segment_colours": "paper"} picks it for the headless figures and
// as the export dialog's default (segmentPaletteFor; checked when the project is read, anything but
// "okabe-ito" or "paper" refused there).

#include "plots/plotstyle.h"
#include "project/project.h"

#include <QColor>

namespace skytrace {

inline constexpr int kSegmentBandAlpha = 170;

QColor segmentModelColor(SegmentModel model, SegmentPalette palette = SegmentPalette::OkabeIto);
// modelColor with alpha for bands behind data
QColor segmentBandColor(SegmentModel model, SegmentPalette palette = SegmentPalette::OkabeIto);

SegmentPalette segmentPaletteFor(const Project &project);
QString segmentPaletteKey(SegmentPalette palette); // "okabe-ito", "paper"

} // namespace skytrace
