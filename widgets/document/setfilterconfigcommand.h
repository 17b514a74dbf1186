#pragma once

// SetFilterConfigCommand: changes the project-wide filter options (noise convention, initial
// uncertainties, NIS gating, RTS smoother). Consecutive edits of the same field merge (mergeKey).

#include "project/project.h"

#include <QUndoCommand>

namespace skytrace {

class Document;

class SetFilterConfigCommand : public QUndoCommand
{
public:
    SetFilterConfigCommand(Document *document, FilterConfig after, const QString &text, int mergeKey = -1,
        QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    Document *m_document;
    FilterConfig m_before;
    FilterConfig m_after;
    int m_mergeKey;
};

} // namespace skytrace
