#include "document/mergesegmentscommand.h"

#include "document/document.h"

#include <QCoreApplication>

namespace skytrace {

MergeSegmentsCommand::MergeSegmentsCommand(Document *document, int index, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_document(document)
    , m_index(index)
    , m_first(document->project().segments.at(std::size_t(index)))
    , m_second(document->project().segments.at(std::size_t(index + 1)))
{
    setText(QCoreApplication::translate("MergeSegmentsCommand", "Merge %1 with %2")
                .arg(m_first.name, m_second.name));
}

void MergeSegmentsCommand::undo() { m_document->spliceSegments(m_index, 1, { m_first, m_second }); }

void MergeSegmentsCommand::redo()
{
    Segment merged = m_first;
    merged.endS = m_second.endS;
    m_document->spliceSegments(m_index, 2, { merged });
}

} // namespace skytrace
