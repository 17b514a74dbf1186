#include "panels/displaynames.h"

#include "tracking/modelregistry.h"

#include <QCoreApplication>

namespace skytrace {

QString alignmentModeTitle(AlignmentMode mode)
{
    switch (mode) {
    case AlignmentMode::Exact:
        return QCoreApplication::translate("DisplayNames", "exact");
    case AlignmentMode::Nearest:
        return QCoreApplication::translate("DisplayNames", "nearest");
    case AlignmentMode::Interpolate:
        return QCoreApplication::translate("DisplayNames", "interpolate");
    }
    return alignmentModeName(mode);
}

QString noiseConventionTitle(NoiseConvention convention)
{
    switch (convention) {
    case NoiseConvention::Continuous:
        return QCoreApplication::translate("DisplayNames", "continuous");
    case NoiseConvention::Discrete:
        return QCoreApplication::translate("DisplayNames", "discrete");
    }
    return noiseConventionName(convention);
}

QString segmentModelLabel(SegmentModel model)
{
    if (model == SegmentModel::Excluded)
        return QCoreApplication::translate("DisplayNames", "excluded");
    return segmentModelName(model);
}

QString segmentModelLabel(const QString &key)
{
    const auto model = parseSegmentModel(key);
    return model ? segmentModelLabel(*model) : key;
}

} // namespace skytrace
