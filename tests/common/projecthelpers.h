#pragma once

// Helpers shared by the test programs that edit a project's segments.

#include "project/project.h"

namespace skytrace::test {

// The index of the first segment that is filtered (not excluded), -1 if none is.
inline int firstFilteredSegment(const Project &project)
{
    for (std::size_t i = 0; i < project.segments.size(); ++i)
        if (project.segments[i].model != SegmentModel::Excluded)
            return int(i);
    return -1;
}

} // namespace skytrace::test
