#include "document/editsegmentcommand.h"

#include "data/timestamp.h"
#include "document/commandids.h"
#include "document/document.h"

namespace skytrace {

EditSegmentCommand::EditSegmentCommand(Document *document, int index, Segment after, const QString &text,
    SegmentMergeKey mergeKey, QUndoCommand *parent)
    : QUndoCommand(text, parent)
    , m_document(document)
    , m_index(index)
    , m_before(document->project().segments.at(std::size_t(index)))
    , m_after(std::move(after))
    , m_mergeKey(mergeKey)
{
    // A time this edit sets (a dragged end, a typed one) at the nanosecond, as its decimal: no float
    // noise such as 49.599000000000004 for a drag up to the next start less 1 ms (issue #28). Times
    // it keeps stay exactly as they were (a sample's time: which points the segment holds).
    if (m_after.startS != m_before.startS)
        m_after.startS = roundedToNs(m_after.startS);
    if (m_after.endS != m_before.endS)
        m_after.endS = roundedToNs(m_after.endS);
}

void EditSegmentCommand::undo() { m_document->setSegment(m_index, m_before); }

void EditSegmentCommand::redo() { m_document->setSegment(m_index, m_after); }

int EditSegmentCommand::id() const
{
    return m_mergeKey.kind != SegmentEditMerge::None ? EditSegmentCommandId : -1;
}

bool EditSegmentCommand::mergeWith(const QUndoCommand *other)
{
    const auto *next = static_cast<const EditSegmentCommand *>(other);
    if (next->m_index != m_index || next->m_mergeKey != m_mergeKey)
        return false;
    m_after = next->m_after;
    setObsolete(m_after == m_before);
    return true;
}

} // namespace skytrace
