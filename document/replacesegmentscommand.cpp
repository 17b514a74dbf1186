#include "document/replacesegmentscommand.h"

#include "document/commandids.h"
#include "document/document.h"

namespace skytrace {

ReplaceSegmentsCommand::ReplaceSegmentsCommand(
    Document *document, std::vector<Segment> segments, const QString &text, QUndoCommand *parent)
    : QUndoCommand(text, parent)
    , m_document(document)
    , m_before(document->project().segments)
    , m_after(std::move(segments))
{ }

void ReplaceSegmentsCommand::undo()
{
    m_document->spliceSegments(0, int(m_document->project().segments.size()), m_before);
}

void ReplaceSegmentsCommand::redo()
{
    m_document->spliceSegments(0, int(m_document->project().segments.size()), m_after);
    // Keep the ids the document gave the new segments, so that undo/redo do not renumber them.
    m_after = m_document->project().segments;
}

// Never merges (two accepted proposals are two steps); the id only marks the command type.
int ReplaceSegmentsCommand::id() const { return ReplaceSegmentsCommandId; }

} // namespace skytrace
