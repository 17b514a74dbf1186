#pragma once

// MergeSegmentsCommand: joins segment `index` with the next one (timeline context menu "Merge with
// next"). The result keeps the first segment's name, model and parameters and ends where the second
// ended; undo restores both exactly.

#include "project/project.h"

#include <QUndoCommand>

namespace skytrace {

class Document;

class MergeSegmentsCommand : public QUndoCommand
{
public:
    MergeSegmentsCommand(Document *document, int index, QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;

private:
    Document *m_document;
    int m_index;
    Segment m_first;
    Segment m_second;
};

} // namespace skytrace
