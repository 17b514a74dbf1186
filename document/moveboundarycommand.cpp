#include "document/moveboundarycommand.h"

#include "data/timestamp.h"
#include "document/commandids.h"
#include "document/document.h"

#include <QCoreApplication>

#include <algorithm>

namespace skytrace {

namespace {

bool adjacentToPrevious(const Project &project, int index)
{
    if (index <= 0)
        return false;
    const Segment &prev = project.segments[std::size_t(index - 1)];
    const Segment &seg = project.segments[std::size_t(index)];
    return seg.startS - prev.endS <= MoveBoundaryCommand::kAdjacentS;
}

} // namespace

double MoveBoundaryCommand::clampedStart(const Project &project, int index, double wantedS)
{
    const Segment &seg = project.segments.at(std::size_t(index));
    double lo = -1e12;
    if (index > 0) {
        const Segment &prev = project.segments[std::size_t(index - 1)];
        lo = adjacentToPrevious(project, index) ? prev.startS + kMinLengthS : prev.endS + 0.001;
    }
    const double hi = seg.endS - kMinLengthS;
    return std::clamp(wantedS, std::min(lo, hi), hi);
}

MoveBoundaryCommand::MoveBoundaryCommand(
    Document *document, int index, double newStartS, int dragId, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_document(document)
    , m_index(index)
    , m_dragId(dragId)
{
    const Project &project = document->project();
    const Segment &seg = project.segments.at(std::size_t(index));
    m_oldStart = seg.startS;
    // At a nanosecond, as its decimal (a drag's time comes from a pixel): no float noise in the file.
    m_newStart = roundedToNs(clampedStart(project, index, newStartS));
    m_movesPrevious = adjacentToPrevious(project, index);
    if (m_movesPrevious) {
        m_oldPreviousEnd = project.segments[std::size_t(index - 1)].endS;
        m_gap = m_oldStart - m_oldPreviousEnd;
    }
    setText(QCoreApplication::translate("MoveBoundaryCommand", "Move start of %1").arg(seg.name));
}

void MoveBoundaryCommand::undo() { apply(m_oldStart, m_oldPreviousEnd); }

// The gap as the decimal it was (48.5 − 48.499 is 0.000999999999997669 in doubles: the end would be
// 49.599000000000004 after a drag to 49.6; issue #28).
void MoveBoundaryCommand::redo() { apply(m_newStart, roundedToNs(m_newStart - m_gap)); }

void MoveBoundaryCommand::apply(double startS, double previousEndS)
{
    const Project &project = m_document->project();
    Segment seg = project.segments.at(std::size_t(m_index));
    seg.startS = startS;
    std::vector<std::pair<int, Segment>> changes { { m_index, seg } };
    if (m_movesPrevious) {
        Segment prev = project.segments.at(std::size_t(m_index - 1));
        prev.endS = previousEndS;
        changes.emplace_back(m_index - 1, prev);
    }
    m_document->setSegments(changes);
}

int MoveBoundaryCommand::id() const { return m_dragId >= 0 ? MoveBoundaryCommandId : -1; }

bool MoveBoundaryCommand::mergeWith(const QUndoCommand *other)
{
    const auto *next = static_cast<const MoveBoundaryCommand *>(other);
    if (next->m_index != m_index || next->m_dragId != m_dragId)
        return false;
    m_newStart = next->m_newStart;
    return true;
}

} // namespace skytrace
