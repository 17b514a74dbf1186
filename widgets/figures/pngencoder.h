#pragma once

// PNG encoding of exported figures (issue #13): the file written here, the pixels compressed by
// libdeflate.
//
// Qt's PNG writer lets libpng try all five row filters on every row (its adaptive heuristic) and
// offers no way to choose; on a figure — large flat areas, thin antialiased lines — that buys
// nothing: on a 2148 × 1626 segment-grid page it took 117 ms for 310 KB, against 21 ms for 315 KB
// with no filter at zlib level 3. Then libpng + zlib at level 3 was half of a segment-grid page's time
// (perf on the ten-hour headless run). libdeflate compresses the whole image in one call: on a
// 2148 × 3252 page (21 MB of rows) level 2 took 30 ms for 656 kB against zlib's 36 ms for 687 kB
// (level 3) in the same process, and in the ten-hour run the 72 PNG-only grid pages went from 3.5 to
// 2.7 s. No row filter still ("none" on every row): Sub or Up made the files larger at no gain in
// time. The pixels are the same: lossless, 8-bit RGB, no alpha (the figures are painted on white),
// with the resolution in the pHYs chunk as Qt writes it. A thread keeps its compressor and scratch
// buffers (up to 48 MB) for its next image.

#include "util/expected.h"

#include <QByteArray>

class QImage;

namespace skytrace {

// The image as a PNG file's bytes (8-bit RGB); dpi goes into pHYs. Alpha is dropped: an RGB32,
// ARGB32 or premultiplied ARGB32 image (the figures, painted on opaque white) is written from its own
// rows, any other format through a converted copy. An empty or invalid image, or a lack of memory,
// is an error.
Expected<QByteArray> encodePng(const QImage &image, int dpi);

} // namespace skytrace
