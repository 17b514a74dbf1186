#include "plots/segmentcolors.h"

#include "tracking/modelregistry.h"

namespace skytrace {

// The registry's plot colour of the model (Okabe–Ito), white for excluded segments.
QColor segmentModelColor(SegmentModel model)
{
    const ModelInfo *info = modelInfo(model);
    return info ? QColor(QRgb(info->plotColour)) : QColor(Qt::white);
}

QColor segmentBandColor(SegmentModel model)
{
    QColor c = segmentModelColor(model);
    c.setAlpha(model == SegmentModel::Excluded ? 255 : kSegmentBandAlpha);
    return c;
}

} // namespace skytrace
