#include "export/figurenames.h"

#include <QCoreApplication>

#include <array>

namespace skytrace {

namespace {

constexpr std::array kFigures {
    FigureName { .kind = FigureKind::Trajectory,
        .name = "trajectory",
        .title = QT_TRANSLATE_NOOP("Figures", "Trajectory") },
    FigureName { .kind = FigureKind::Speed,
        .name = "speed",
        .title = QT_TRANSLATE_NOOP("Figures", "Speed and segments") },
    FigureName { .kind = FigureKind::Cdf, .name = "cdf", .title = QT_TRANSLATE_NOOP("Figures", "Error CDF") },
    FigureName { .kind = FigureKind::Segments,
        .name = "segments",
        .title = QT_TRANSLATE_NOOP("Figures", "Segment grid") },
    FigureName {
        .kind = FigureKind::Nis, .name = "nis", .title = QT_TRANSLATE_NOOP("Figures", "NIS per segment") },
};

constexpr std::array kFormats { std::pair { FigureFormat::Png, "png" },
    std::pair { FigureFormat::Pdf, "pdf" }, std::pair { FigureFormat::Svg, "svg" } };

const FigureName *rowOf(FigureKind kind)
{
    for (const FigureName &row : kFigures)
        if (row.kind == kind)
            return &row;
    return nullptr;
}

} // namespace

std::span<const FigureName> figureNames() { return kFigures; }

QList<FigureKind> allFigureKinds()
{
    QList<FigureKind> kinds;
    for (const FigureName &row : kFigures)
        kinds << row.kind;
    return kinds;
}

QString figureKindName(FigureKind kind)
{
    const FigureName *row = rowOf(kind);
    return row ? QString::fromLatin1(row->name) : QString();
}

QString figureKindTitle(FigureKind kind)
{
    const FigureName *row = rowOf(kind);
    return row ? QString::fromUtf8(row->title) : QString();
}

std::optional<FigureKind> parseFigureKind(const QString &name)
{
    for (const FigureName &row : kFigures)
        if (name.trimmed().compare(QLatin1String(row.name), Qt::CaseInsensitive) == 0)
            return row.kind;
    return std::nullopt;
}

QList<FigureFormat> allFigureFormats()
{
    QList<FigureFormat> formats;
    for (const auto &[format, suffix] : kFormats)
        formats << format;
    return formats;
}

QString figureFormatSuffix(FigureFormat format)
{
    for (const auto &[f, suffix] : kFormats)
        if (f == format)
            return QString::fromLatin1(suffix);
    return {};
}

std::optional<FigureFormat> parseFigureFormat(const QString &name)
{
    for (const auto &[format, suffix] : kFormats)
        if (name.trimmed().compare(QLatin1String(suffix), Qt::CaseInsensitive) == 0)
            return format;
    return std::nullopt;
}

QString figureFileName(FigureKind kind, FigureFormat format, int page)
{
    const QString stem
        = page > 0 ? QStringLiteral("%1-%2").arg(figureKindName(kind)).arg(page + 1) : figureKindName(kind);
    return stem + QLatin1Char('.') + figureFormatSuffix(format);
}

bool isFigureFileName(const QString &name)
{
    // <stem>[-<page>].<suffix>, page ≥ 2 without leading zeros (as figureFileName writes it).
    const qsizetype dot = name.lastIndexOf(QLatin1Char('.'));
    if (dot <= 0)
        return false;
    const QString suffix = name.mid(dot + 1);
    if (!parseFigureFormat(suffix) || suffix != suffix.trimmed().toLower())
        return false;
    QString stem = name.left(dot);
    for (const FigureName &row : kFigures) {
        const QLatin1String rowName(row.name);
        if (stem == rowName)
            return true;
        if (!stem.startsWith(rowName + QLatin1Char('-')))
            continue;
        const QString page = stem.mid(rowName.size() + 1);
        bool ok = false;
        const int n = page.toInt(&ok);
        if (ok && n >= 2 && page == QString::number(n))
            return true;
    }
    return false;
}

} // namespace skytrace
