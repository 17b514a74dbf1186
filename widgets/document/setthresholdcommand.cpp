#include "document/setthresholdcommand.h"

#include "document/commandids.h"
#include "document/document.h"

#include <QCoreApplication>

namespace skytrace {

SetThresholdCommand::SetThresholdCommand(Document *document, double maxErrorM, QUndoCommand *parent)
    : QUndoCommand(QCoreApplication::translate("SetThresholdCommand", "Change glitch threshold"), parent)
    , m_document(document)
    , m_before(document->project().maxErrorM)
    , m_after(maxErrorM)
{ }

void SetThresholdCommand::undo() { m_document->setMaxError(m_before); }

void SetThresholdCommand::redo() { m_document->setMaxError(m_after); }

int SetThresholdCommand::id() const { return SetThresholdCommandId; }

bool SetThresholdCommand::mergeWith(const QUndoCommand *other)
{
    m_after = static_cast<const SetThresholdCommand *>(other)->m_after;
    setObsolete(m_after == m_before);
    return true;
}

} // namespace skytrace
