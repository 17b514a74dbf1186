#pragma once

// SetAlignmentCommand: changes how estimates are paired with the truth (mode, tolerance, max gap,
// time offset; DESIGN §4). The document re-pairs the data (prepareData) and reruns. Consecutive edits
// of the same field merge (mergeKey identifies the field; -1 never merges).

#include "data/alignment.h"

#include <QUndoCommand>

namespace skytrace {

class Document;

class SetAlignmentCommand : public QUndoCommand
{
public:
    SetAlignmentCommand(Document *document, const AlignmentSettings &after, int mergeKey = -1,
        QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    Document *m_document;
    AlignmentSettings m_before;
    AlignmentSettings m_after;
    int m_mergeKey;
};

} // namespace skytrace
