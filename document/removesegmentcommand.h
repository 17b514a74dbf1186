#pragma once

// RemoveSegmentCommand: deletes one segment (its points become unsegmented, i.e. not filtered);
// undo puts it back unchanged.

#include "project/project.h"

#include <QUndoCommand>

namespace skytrace {

class Document;

class RemoveSegmentCommand : public QUndoCommand
{
public:
    RemoveSegmentCommand(Document *document, int index, QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;

private:
    Document *m_document;
    int m_index;
    Segment m_segment;
};

} // namespace skytrace
