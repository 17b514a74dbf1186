#include "plots/segmentcolors.h"

#include "tracking/modelregistry.h"

namespace skytrace {

// The registry's colour of the model (the paper's table cells), white for excluded segments.
QColor segmentModelColor(SegmentModel model)
{
    const ModelInfo *info = modelInfo(model);
    return info ? QColor(QRgb(info->colour)) : QColor(Qt::white);
}

QColor segmentBandColor(SegmentModel model)
{
    QColor c = segmentModelColor(model);
    c.setAlpha(model == SegmentModel::Excluded ? 255 : 110);
    return c;
}

} // namespace skytrace
