#pragma once

// The QUndoCommand::id() values of the commands that merge (consecutive edits of one value become
// one undo step). One list so that two command types never share an id.

namespace skytrace {

enum CommandId
{
    EditSegmentCommandId = 1,
    MoveBoundaryCommandId,
    SetThresholdCommandId,
    SetAlignmentCommandId,
    SetFilterConfigCommandId,
    ReplaceSegmentsCommandId, // does not merge: the id identifies the command type (tests, macros)
};

} // namespace skytrace
