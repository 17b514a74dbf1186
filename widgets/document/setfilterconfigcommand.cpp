#include "document/setfilterconfigcommand.h"

#include "document/commandids.h"
#include "document/document.h"

namespace skytrace {

SetFilterConfigCommand::SetFilterConfigCommand(
    Document *document, FilterConfig after, const QString &text, int mergeKey, QUndoCommand *parent)
    : QUndoCommand(text, parent)
    , m_document(document)
    , m_before(document->project().filter)
    , m_after(std::move(after))
    , m_mergeKey(mergeKey)
{ }

void SetFilterConfigCommand::undo() { m_document->setFilterConfig(m_before); }

void SetFilterConfigCommand::redo() { m_document->setFilterConfig(m_after); }

int SetFilterConfigCommand::id() const { return m_mergeKey >= 0 ? SetFilterConfigCommandId : -1; }

bool SetFilterConfigCommand::mergeWith(const QUndoCommand *other)
{
    const auto *next = static_cast<const SetFilterConfigCommand *>(other);
    if (next->m_mergeKey != m_mergeKey)
        return false;
    m_after = next->m_after;
    return true;
}

} // namespace skytrace
