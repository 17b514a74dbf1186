#pragma once

// RenumberSegmentsCommand: renames the segments that carry generated names ("S3", "S3.1", "S3.2.1")
// to S1, S2, … in time order, one undo step; segments the user named ("take-off", "turn 1") keep
// their names and are not counted. Identities, times and settings stay as they are.

#include "project/project.h"

#include <QUndoCommand>

#include <vector>

namespace skytrace {

class Document;

class RenumberSegmentsCommand : public QUndoCommand
{
public:
    explicit RenumberSegmentsCommand(Document *document, QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;

    // The names renumbering would give (same order as `segments`).
    static std::vector<QString> renumbered(const std::vector<Segment> &segments);
    // Whether renumbering would change any name.
    static bool changesAnything(const std::vector<Segment> &segments);

private:
    void apply(const std::vector<QString> &names);

    Document *m_document;
    std::vector<QString> m_before;
    std::vector<QString> m_after;
};

} // namespace skytrace
