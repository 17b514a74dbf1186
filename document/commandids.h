#pragma once

// The QUndoCommand::id() values of the commands (consecutive edits of one value merge into one undo
// step; QUndoStack merges only commands with equal ids). One list so that two command types never
// share an id: every ChangeValueCommand (valuecommands.h) has its own.

namespace skytrace {

enum CommandId
{
    EditSegmentCommandId = 1,
    MoveBoundaryCommandId,
    SetMaxErrorCommandId,
    SetAlignmentCommandId,
    SetFilterConfigCommandId,
    ReplaceSegmentsCommandId, // does not merge: the id identifies the command type (tests, macros)
    SetBasemapCommandId, // never merges (NoMerge); the id keeps the value kinds apart
    SetRfInputsCommandId,
    SetInputPathsCommandId, // never merges
};

// Which consecutive EditSegmentCommands of one segment merge into one undo step: the edits of one
// Parameters panel field while its spin box is dragged or typed, the moves of one drag of a band's
// end in the timeline. Other edits (None) never merge.
enum class SegmentEditMerge
{
    None,
    Qx, // the Parameters panel's fields
    Qy,
    QThird,
    Rx,
    Ry,
    EndDrag, // a drag of a segment's end; `drag` tells one drag from the next
};
struct SegmentMergeKey
{
    SegmentEditMerge kind = SegmentEditMerge::None;
    int drag = 0; // EndDrag: the drag's number (TimelineView counts them)
    friend bool operator==(const SegmentMergeKey &, const SegmentMergeKey &) = default;
};

} // namespace skytrace
