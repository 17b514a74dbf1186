#pragma once

// The figures Skytrace exports (DESIGN §9) by name, and the figure file formats: what the headless
// run, the output staging and the command line need to know of a figure without building one. Each
// figure is one row here (its kind, file stem and title) and one row of the figure registry in
// widgets/figures/figureregistry.cpp (how it is built): docs/ARCHITECTURE.md, "Where to add…".

#include <QList>
#include <QString>

#include <optional>
#include <span>

namespace skytrace {

enum class FigureKind
{
    Trajectory,
    Speed,
    Cdf,
    Segments,
    Nis
};
enum class FigureFormat
{
    Png,
    Pdf,
    Svg
};

struct FigureName
{
    FigureKind kind;
    const char *name; // the file stem and the command-line spelling: "trajectory"
    const char *title; // for menus and PDF titles, QT_TRANSLATE_NOOP("Figures", …)
};

// Every figure, in the order they are exported and listed.
std::span<const FigureName> figureNames();
QList<FigureKind> allFigureKinds();
QString figureKindName(FigureKind kind); // "trajectory"
QString figureKindTitle(FigureKind kind); // "Trajectory" (English; translate with context "Figures")
std::optional<FigureKind> parseFigureKind(const QString &name);

QList<FigureFormat> allFigureFormats();
QString figureFormatSuffix(FigureFormat format); // "png"
std::optional<FigureFormat> parseFigureFormat(const QString &name);

// The file name of a page: "segments.png" for the first, "segments-2.png", "segments-3.png", …
QString figureFileName(FigureKind kind, FigureFormat format, int page = 0);
// Whether a name is one figureFileName can make (any figure, format and page).
bool isFigureFileName(const QString &name);

} // namespace skytrace
