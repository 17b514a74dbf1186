#pragma once

// EditSegmentCommand: replaces one segment's settings (name, times, model, q, r) by new ones. Used by
// the Segments table, the Parameters spin boxes, the timeline's context menu and "estimate from
// truth". With a merge key (e.g. "q.x"), consecutive edits of the same key of the same segment merge
// into one undo step, so spinning a value is undone at once; -1 never merges.

#include "project/project.h"

#include <QUndoCommand>

namespace skytrace {

class Document;

class EditSegmentCommand : public QUndoCommand
{
public:
    EditSegmentCommand(Document *document, int index, Segment after, const QString &text, int mergeKey = -1,
        QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    Document *m_document;
    int m_index;
    Segment m_before;
    Segment m_after;
    int m_mergeKey;
};

} // namespace skytrace
