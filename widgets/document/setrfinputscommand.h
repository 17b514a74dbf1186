#pragma once

// SetRfInputsCommand: replaces the experiment's RF side — estimates and sensors, as inputs of the
// project and as read — in one undo step ("Simulate RF estimates…"); undo puts back what was there
// (nothing, for a truth-only experiment). Both states are held in memory, so undo and redo never
// read files; the files only matter when the project is saved.

#include "document/document.h"

#include <QUndoCommand>

namespace skytrace {

class SetRfInputsCommand : public QUndoCommand
{
public:
    SetRfInputsCommand(
        Document *document, RfInputs after, const QString &text, QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;

private:
    Document *m_document;
    RfInputs m_before;
    RfInputs m_after;
};

} // namespace skytrace
