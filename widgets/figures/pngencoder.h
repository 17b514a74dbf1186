#pragma once

// PNG encoding of exported figures, through libpng directly (issue #13).
//
// Qt's PNG writer lets libpng try all five row filters on every row (its adaptive heuristic) and
// offers no way to choose; on a figure — large flat areas, thin antialiased lines — that buys
// nothing: on a 2148 × 1626 segment-grid page it took 117 ms for 310 KB, against 21 ms for 315 KB
// with no filter at zlib level 3 (tests/bench/bench_headless BM_FigureFormat; the trade-off table is
// in the commit that added this file). The pixels are the same: lossless, 8-bit RGB, no alpha (the
// figures are painted on white), with the resolution in the pHYs chunk as Qt writes it.

#include "util/expected.h"

#include <QByteArray>

class QImage;

namespace skytrace {

// The image as a PNG file's bytes (8-bit RGB); dpi goes into pHYs. Alpha is dropped: an RGB32,
// ARGB32 or premultiplied ARGB32 image (the figures, painted on opaque white) is written from its own
// rows, any other format through a converted copy. An empty or invalid image, or a libpng failure
// (memory), is an error.
Expected<QByteArray> encodePng(const QImage &image, int dpi);

} // namespace skytrace
