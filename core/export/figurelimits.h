#pragma once

// The largest PNG page the export paints (width × height in pixels at the chosen dpi): a 40 × 40 in
// figure at 2400 dpi would need 37 GB of image memory. The command line refuses such a size and dpi
// before any work (app/commandline.cpp); the exporter checks every page again.

namespace skytrace {

inline constexpr long long kMaxFigurePixels = 200'000'000;

} // namespace skytrace
