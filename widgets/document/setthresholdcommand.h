#pragma once

// SetThresholdCommand: changes the cleaning threshold max_error_m (DESIGN §4). Consecutive changes
// (spinning the threshold box) merge into one undo step.

#include <QUndoCommand>

namespace skytrace {

class Document;

class SetThresholdCommand : public QUndoCommand
{
public:
    SetThresholdCommand(Document *document, double maxErrorM, QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    Document *m_document;
    double m_before;
    double m_after;
};

} // namespace skytrace
