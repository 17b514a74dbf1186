#include "document/setalignmentcommand.h"

#include "document/commandids.h"
#include "document/document.h"

#include <QCoreApplication>

namespace skytrace {

SetAlignmentCommand::SetAlignmentCommand(
    Document *document, const AlignmentSettings &after, int mergeKey, QUndoCommand *parent)
    : QUndoCommand(QCoreApplication::translate("SetAlignmentCommand", "Change alignment"), parent)
    , m_document(document)
    , m_before(document->project().alignment)
    , m_after(after)
    , m_mergeKey(mergeKey)
{ }

void SetAlignmentCommand::undo() { m_document->setAlignment(m_before); }

void SetAlignmentCommand::redo() { m_document->setAlignment(m_after); }

int SetAlignmentCommand::id() const { return m_mergeKey >= 0 ? SetAlignmentCommandId : -1; }

bool SetAlignmentCommand::mergeWith(const QUndoCommand *other)
{
    const auto *next = static_cast<const SetAlignmentCommand *>(other);
    if (next->m_mergeKey != m_mergeKey)
        return false;
    m_after = next->m_after;
    return true;
}

} // namespace skytrace
