#pragma once

// EditSegmentCommand: replaces one segment's settings (name, times, model, q, r) by new ones. Used by
// the Segments table, the Parameters spin boxes, the timeline's context menu and "estimate from
// truth". With a merge key (commandids.h: a Parameters field, one drag of an end), consecutive edits
// of the same key of the same segment merge into one undo step, so spinning a value is undone at
// once; SegmentEditMerge::None never merges.

#include "document/commandids.h"
#include "project/project.h"

#include <QUndoCommand>

namespace skytrace {

class Document;

class EditSegmentCommand : public QUndoCommand
{
public:
    EditSegmentCommand(Document *document, int index, Segment after, const QString &text,
        SegmentMergeKey mergeKey = {}, QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    Document *m_document;
    int m_index;
    Segment m_before;
    Segment m_after;
    SegmentMergeKey m_mergeKey;
};

} // namespace skytrace
