#include "plots/segmentcolors.h"

namespace skytrace {

// The paper's table cell colours (FD6864, 67FD9A, FFFE65), also used by tableexport's LaTeX.
QColor segmentModelColor(SegmentModel model)
{
    switch (model) {
    case SegmentModel::CT:
        return QColor(0xFD, 0x68, 0x64);
    case SegmentModel::CA:
        return QColor(0x67, 0xFD, 0x9A);
    case SegmentModel::CV:
        return QColor(0xFF, 0xFE, 0x65);
    case SegmentModel::Excluded:
        break;
    }
    return QColor(Qt::white);
}

QColor segmentBandColor(SegmentModel model)
{
    QColor c = segmentModelColor(model);
    c.setAlpha(model == SegmentModel::Excluded ? 255 : 110);
    return c;
}

} // namespace skytrace
