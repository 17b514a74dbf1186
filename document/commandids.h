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

} // namespace skytrace
