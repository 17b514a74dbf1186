#pragma once

// MoveBoundaryCommand: moves the start of segment `index` to a new time, dragging the end of the
// previous segment along when the two are adjacent (the demo's segments touch with a 1 ms gap), so a
// boundary drag on the timeline moves the cut between them. Consecutive moves of one boundary within
// one drag merge into one undo step. The new time is clamped so that neither segment collapses.

#include "project/project.h"

#include <QUndoCommand>

namespace skytrace {

class Document;

class MoveBoundaryCommand : public QUndoCommand
{
public:
    // Adjacent: the previous segment's end is within this many seconds of the start.
    static constexpr double kAdjacentS = 0.01;
    static constexpr double kMinLengthS = 0.5;

    MoveBoundaryCommand(
        Document *document, int index, double newStartS, int dragId = -1, QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

    // The start a drag to `wantedS` would give (after clamping), for the view's live feedback.
    static double clampedStart(const Project &project, int index, double wantedS);

private:
    void apply(double startS, double previousEndS);

    Document *m_document;
    int m_index;
    int m_dragId;
    double m_oldStart, m_newStart;
    bool m_movesPrevious = false;
    double m_gap = 0.0; // previous end = start − gap
    double m_oldPreviousEnd = 0.0;
};

} // namespace skytrace
