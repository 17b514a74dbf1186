#pragma once

// The edits of a time span (issue #11 item 14: a drag across the timeline selects one), in the
// document so that the timeline's context menu, the panels and the tests share them (issue #30):
// split the segments at both ends of the span, and set one model for everything inside it. Each is
// one undo step (a macro of the splits and edits); nothing is pushed when there is nothing to do.

#include "project/project.h"

#include <vector>

namespace skytrace {

class Document;

// How many of the span's ends can be split: inside a segment, both parts long enough.
int possibleSpanSplits(const std::vector<Segment> &segments, double fromS, double toS);

// A segment belongs to the span once it is split at the span's ends: its middle is inside. (An end
// too close to a boundary to split there leaves that boundary as the span's end.)
bool insideSpan(const Segment &segment, double fromS, double toS);

// Splits at the span's ends that can be split, as one undo step "Split at a s and b s". Returns the
// splits made; 0: nothing was possible and nothing was pushed.
int splitAtSpanEnds(Document *document, double fromS, double toS);

// Splits at the span's ends, then sets every segment inside the span to `model`, as one undo step
// "Set a to b s to M". Returns the segments changed; -1: no segment overlapping the span has another
// model, and nothing was pushed.
int setModelForSpan(Document *document, double fromS, double toS, SegmentModel model);

} // namespace skytrace
