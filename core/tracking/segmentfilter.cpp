#include "tracking/segmentfilter.h"

#include "tracking/modelregistry.h"

namespace skytrace {

void runSegmentFilter(std::span<const Measurement> measurements, const FilterSettings &settings,
    std::vector<FilterPoint> &filtered, std::vector<FilterPoint> *smoothed) noexcept
{
    modelInfo(settings.model).run(measurements, settings, filtered, smoothed);
}

} // namespace skytrace
