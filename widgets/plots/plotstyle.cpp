#include "plots/plotstyle.h"

#include <algorithm>

namespace skytrace {

QFont PlotStyle::font(double pt) const
{
    QFont f(fontFamily);
    f.setPointSizeF(pt);
    f.setStyleHint(QFont::SansSerif);
    return f;
}

PlotStyle PlotStyle::screen() { return PlotStyle {}; }

PlotStyle PlotStyle::printStyle(double widthInches)
{
    PlotStyle s;
    s.print = true;
    // 8 pt at a single column (3.5 in), 9 pt at a double column (7.16 in) and beyond.
    const double t = std::clamp((widthInches - 3.5) / (7.16 - 3.5), 0.0, 1.0);
    s.fontPt = 8.0 + t;
    s.labelPt = s.fontPt;
    s.titlePt = s.fontPt;
    s.smallPt = 6.5 + 0.5 * t;
    // Logical pixels are 1/96 in: 1.0 px = 0.75 pt.
    s.lineWidth = 1.2;
    s.thinWidth = 0.8;
    s.markerSize = 3.5 + t;
    return s;
}

} // namespace skytrace
