#include "document/spanedits.h"

#include "document/document.h"
#include "document/editsegmentcommand.h"
#include "document/splitsegmentcommand.h"

#include <QCoreApplication>
#include <QUndoStack>

namespace skytrace {

namespace {

int segmentAt(const std::vector<Segment> &segments, double timeS)
{
    for (std::size_t i = 0; i < segments.size(); ++i)
        if (segments[i].contains(timeS))
            return int(i);
    return -1;
}

// Pushes the splits at the span's ends that are possible; returns how many.
int pushSpanSplits(Document *document, double fromS, double toS)
{
    int pushed = 0;
    // The later end first: splitting there leaves the segment holding the earlier end where it is.
    for (const double t : { toS, fromS }) {
        const int index = segmentAt(document->project().segments, t);
        if (index < 0 || !SplitSegmentCommand::canSplit(document->project().segments[std::size_t(index)], t))
            continue;
        document->undoStack()->push(new SplitSegmentCommand(document, index, t));
        ++pushed;
    }
    return pushed;
}

} // namespace

int possibleSpanSplits(const std::vector<Segment> &segments, double fromS, double toS)
{
    int n = 0;
    for (const double t : { fromS, toS })
        for (const Segment &seg : segments)
            if (seg.contains(t) && SplitSegmentCommand::canSplit(seg, t))
                ++n;
    return n;
}

bool insideSpan(const Segment &segment, double fromS, double toS)
{
    const double middle = 0.5 * (segment.startS + segment.endS);
    return middle >= fromS && middle <= toS;
}

int splitAtSpanEnds(Document *document, double fromS, double toS)
{
    if (possibleSpanSplits(document->project().segments, fromS, toS) == 0)
        return 0;
    QUndoStack *stack = document->undoStack();
    stack->beginMacro(QCoreApplication::translate("SpanEdits", "Split at %1 s and %2 s")
                          .arg(fromS, 0, 'f', 1)
                          .arg(toS, 0, 'f', 1));
    const int splits = pushSpanSplits(document, fromS, toS);
    stack->endMacro();
    return splits;
}

int setModelForSpan(Document *document, double fromS, double toS, SegmentModel model)
{
    // Anything to change? A segment overlapping the span with another model.
    bool any = false;
    for (const Segment &seg : document->project().segments)
        any = any || (seg.startS < toS && seg.endS > fromS && seg.model != model);
    if (!any)
        return -1;
    QUndoStack *stack = document->undoStack();
    stack->beginMacro(QCoreApplication::translate("SpanEdits", "Set %1 to %2 s to %3")
                          .arg(fromS, 0, 'f', 1)
                          .arg(toS, 0, 'f', 1)
                          .arg(segmentModelName(model)));
    pushSpanSplits(document, fromS, toS);
    int changed = 0;
    for (std::size_t i = 0; i < document->project().segments.size(); ++i) {
        const Segment &seg = document->project().segments[i];
        if (!insideSpan(seg, fromS, toS) || seg.model == model)
            continue;
        Segment edited = seg;
        edited.model = model;
        stack->push(new EditSegmentCommand(document, int(i), edited,
            QCoreApplication::translate("SpanEdits", "Set %1 to %2").arg(seg.name, segmentModelName(model))));
        ++changed;
    }
    stack->endMacro();
    return changed;
}

} // namespace skytrace
