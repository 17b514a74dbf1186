#pragma once

// ReplaceSegmentsCommand: replaces the whole segmentation at once (Segments ▸ Segment Automatically…
// accepts the proposal as one undo step). Undo restores the previous segments exactly, their ids
// included, so the selection follows them back.

#include "project/project.h"

#include <QUndoCommand>

#include <vector>

namespace skytrace {

class Document;

class ReplaceSegmentsCommand : public QUndoCommand
{
public:
    ReplaceSegmentsCommand(Document *document, std::vector<Segment> segments, const QString &text,
        QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;
    int id() const override;

private:
    Document *m_document;
    std::vector<Segment> m_before;
    std::vector<Segment> m_after;
};

} // namespace skytrace
