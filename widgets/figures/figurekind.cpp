#include "figures/figurekind.h"

#include <cmath>

namespace skytrace {

QList<FigureKind> allFigureKinds()
{
    return { FigureKind::Trajectory, FigureKind::Speed, FigureKind::Cdf, FigureKind::Segments };
}

QString figureKindName(FigureKind kind)
{
    switch (kind) {
    case FigureKind::Trajectory:
        return QStringLiteral("trajectory");
    case FigureKind::Speed:
        return QStringLiteral("speed");
    case FigureKind::Cdf:
        return QStringLiteral("cdf");
    case FigureKind::Segments:
        return QStringLiteral("segments");
    }
    return {};
}

QString figureKindTitle(FigureKind kind)
{
    switch (kind) {
    case FigureKind::Trajectory:
        return QStringLiteral("Trajectory");
    case FigureKind::Speed:
        return QStringLiteral("Speed and segments");
    case FigureKind::Cdf:
        return QStringLiteral("Error CDF");
    case FigureKind::Segments:
        return QStringLiteral("Segment grid");
    }
    return {};
}

std::optional<FigureKind> parseFigureKind(const QString &name)
{
    for (FigureKind k : allFigureKinds())
        if (name.compare(figureKindName(k), Qt::CaseInsensitive) == 0)
            return k;
    return std::nullopt;
}

QString figureFormatSuffix(FigureFormat format)
{
    switch (format) {
    case FigureFormat::Png:
        return QStringLiteral("png");
    case FigureFormat::Pdf:
        return QStringLiteral("pdf");
    case FigureFormat::Svg:
        return QStringLiteral("svg");
    }
    return {};
}

std::optional<FigureFormat> parseFigureFormat(const QString &name)
{
    for (FigureFormat f : { FigureFormat::Png, FigureFormat::Pdf, FigureFormat::Svg })
        if (name.trimmed().compare(figureFormatSuffix(f), Qt::CaseInsensitive) == 0)
            return f;
    return std::nullopt;
}

QList<FigureSizePreset> figureSizePresets()
{
    return { { QStringLiteral("IEEE single column (3.5 in)"), QSizeF(3.5, 2.6) },
        { QStringLiteral("IEEE double column (7.16 in)"), QSizeF(7.16, 3.6) } };
}

QSizeF defaultFigureSize(FigureKind kind, double widthInches)
{
    switch (kind) {
    case FigureKind::Trajectory:
        return { widthInches, std::min(widthInches * 0.8, 5.0) };
    case FigureKind::Speed:
        return { widthInches, widthInches > 5 ? widthInches * 0.42 : widthInches * 0.72 };
    case FigureKind::Cdf:
        return { widthInches, widthInches * (widthInches > 5 ? 0.45 : 0.72) };
    case FigureKind::Segments: {
        // Panels about as tall as wide, 4 columns at a double column, 2 at a single one.
        return { widthInches, widthInches > 5 ? widthInches * 0.78 : widthInches * 1.6 };
    }
    }
    return { widthInches, widthInches * 0.6 };
}

} // namespace skytrace
