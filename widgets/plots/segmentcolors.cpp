#include "plots/segmentcolors.h"

#include "tracking/modelregistry.h"

#include <QJsonObject>
#include <QJsonValue>

namespace skytrace {

// The registry's plot colour of the model (Okabe–Ito) or its table colour (the paper's), white for
// excluded segments.
QColor segmentModelColor(SegmentModel model, SegmentPalette palette)
{
    const ModelInfo *info = modelInfo(model);
    if (!info)
        return QColor(Qt::white);
    return QColor(QRgb(palette == SegmentPalette::Paper ? info->colour : info->plotColour));
}

QColor segmentBandColor(SegmentModel model, SegmentPalette palette)
{
    QColor c = segmentModelColor(model, palette);
    c.setAlpha(model == SegmentModel::Excluded ? 255 : kSegmentBandAlpha);
    return c;
}

QString segmentPaletteKey(SegmentPalette palette)
{
    return palette == SegmentPalette::Paper ? QStringLiteral("paper") : QStringLiteral("okabe-ito");
}

SegmentPalette segmentPaletteFor(const Project &project)
{
    return project.exportSettings && project.exportSettings->paperColours() ? SegmentPalette::Paper
                                                                            : SegmentPalette::OkabeIto;
}

} // namespace skytrace
