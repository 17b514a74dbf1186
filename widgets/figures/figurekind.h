#pragma once

// The figures Skytrace exports (DESIGN §9) and the file formats, with their file-name stems and
// command-line spellings ("trajectory", "speed", "cdf", "segments"; "png", "pdf", "svg").

#include <QList>
#include <QSizeF>
#include <QString>

#include <optional>

namespace skytrace {

enum class FigureKind
{
    Trajectory,
    Speed,
    Cdf,
    Segments
};
enum class FigureFormat
{
    Png,
    Pdf,
    Svg
};

QList<FigureKind> allFigureKinds();
QString figureKindName(FigureKind kind); // file stem: "trajectory"
QString figureKindTitle(FigureKind kind); // for menus: "Trajectory"
std::optional<FigureKind> parseFigureKind(const QString &name);
QString figureFormatSuffix(FigureFormat format); // "png"
std::optional<FigureFormat> parseFigureFormat(const QString &name);

// Size presets of the export dialog.
struct FigureSizePreset
{
    QString name; // "IEEE single column (3.5 in)"
    QSizeF inches; // width × height
};
QList<FigureSizePreset> figureSizePresets(); // single column, double column (custom = any size)
// The default height for a figure kind at a width (the segment grid is taller).
QSizeF defaultFigureSize(FigureKind kind, double widthInches);

} // namespace skytrace
