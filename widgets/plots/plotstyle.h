#pragma once

// How a plot looks, independent of what it shows: fonts, line widths and marker sizes for the screen
// (the GUI views) or for print (exported figures, sized for a column width in inches). The plot
// builders read it; they never keep it. Colours of the series and of the segment bands are fixed
// here so the GUI and the paper figures use the same ones.

#include <QColor>
#include <QFont>
#include <QString>

namespace skytrace {

// The segment (model) colours of the figures: Okabe–Ito (colour-blind safe, the default) or the
// paper's CT red / CA green / CV yellow (issue #11 item 11), for figures that must match it.
enum class SegmentPalette
{
    OkabeIto,
    Paper
};

struct PlotStyle
{
    QString fontFamily = QStringLiteral("DejaVu Sans");
    double fontPt = 9.0; // tick labels, legend
    double labelPt = 9.0; // axis labels
    double titlePt = 9.0; // panel titles (segment grid)
    double smallPt = 7.0; // annotations (speed mean ± std)
    double lineWidth = 1.5; // main series, in pixels of the target device at 96 dpi
    double thinWidth = 1.0; // truth, grid, bands
    double markerSize = 5.0; // scatter markers
    bool print = false; // white background, no antialias-hostile effects, tighter margins

    SegmentPalette segmentPalette = SegmentPalette::OkabeIto; // bands, grid panels, IMM curves
    QColor truthColor { 0x1f, 0x1f, 0x1f };
    // Okabe–Ito: glitch and EKF stay apart (CIEDE2000 ΔE ≥ 20) also under deuteranopia and protanopia
    // (tests/widgets/tst_palette.cpp).
    QColor rfColor { 0x56, 0xb4, 0xe9 }; // RF estimates (clean): sky blue
    QColor glitchColor { 0xd5, 0x5e, 0x00 }; // RF estimates over the max error: vermillion
    QColor ekfRawColor { 0xe6, 0x9f, 0x00 }; // EKF on the raw data (off by default): orange
    QColor ekfCleanColor { 0xcc, 0x79,
        0xa7 }; // EKF on the clean data: reddish purple (not the CT band's blue)
    QColor sensorColor { Qt::black };
    QColor cdfRawColor { 0xd5, 0x5e, 0x00 }; // error CDF: raw data (RF solid, EKF dashed)
    QColor cdfCleanColor { 0x00, 0x72, 0xb2 }; // error CDF: clean data
    QColor cdfGatedColor { 0xcc, 0x79, 0xa7 }; // error CDF: the NIS-gated run on the raw data

    QFont font(double pt) const;
    QFont tickFont() const { return font(fontPt); }
    QFont labelFont() const { return font(labelPt); }
    QFont titleFont() const { return font(titlePt); }
    QFont smallFont() const { return font(smallPt); }

    // The GUI views: 9 pt text, 1.5 px lines.
    static PlotStyle screen();
    // Exported figures: 8 pt text at 3.5 in (IEEE single column) growing gently with the width,
    // lines ~0.75 pt. The figure is drawn at 96 logical dpi and scaled to the output DPI, so point
    // sizes here are the printed sizes.
    static PlotStyle printStyle(double widthInches);
};

} // namespace skytrace
