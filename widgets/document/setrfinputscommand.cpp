#include "document/setrfinputscommand.h"

namespace skytrace {

SetRfInputsCommand::SetRfInputsCommand(
    Document *document, RfInputs after, const QString &text, QUndoCommand *parent)
    : QUndoCommand(text, parent)
    , m_document(document)
    , m_before(document->rfInputs())
    , m_after(std::move(after))
{ }

void SetRfInputsCommand::undo() { m_document->setRfInputs(m_before); }

void SetRfInputsCommand::redo() { m_document->setRfInputs(m_after); }

} // namespace skytrace
