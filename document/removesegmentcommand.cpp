#include "document/removesegmentcommand.h"

#include "document/document.h"

#include <QCoreApplication>

namespace skytrace {

RemoveSegmentCommand::RemoveSegmentCommand(Document *document, int index, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_document(document)
    , m_index(index)
    , m_segment(document->project().segments.at(std::size_t(index)))
{
    setText(QCoreApplication::translate("RemoveSegmentCommand", "Delete %1").arg(m_segment.name));
}

void RemoveSegmentCommand::undo() { m_document->insertSegment(m_index, m_segment); }

void RemoveSegmentCommand::redo() { m_document->removeSegment(m_index); }

} // namespace skytrace
