#pragma once

// SplitSegmentCommand: cuts segment `index` at time t into two (the timeline's double-click, S key
// and context menu). The first part keeps the name, identity, model and parameters and ends 1 ms
// before t; the second starts at t, is named "<name>.1" (the first free number: splitting S2.1 gives
// S2.2) and takes the same model; its q/r are left to the data defaults.

#include "project/project.h"

#include <QUndoCommand>

namespace skytrace {

class Document;

class SplitSegmentCommand : public QUndoCommand
{
public:
    static constexpr double kGapS = 0.001;

    SplitSegmentCommand(Document *document, int index, double atS, QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;

    static QString nameForSecondPart(const QString &name, const std::vector<Segment> &segments);
    QString secondName() const { return m_second.name; }

    // Whether a split at t leaves two parts of at least minLengthS each.
    static bool canSplit(const Segment &segment, double atS, double minLengthS = 0.5);

private:
    Document *m_document;
    int m_index;
    Segment m_original;
    Segment m_first;
    Segment m_second;
};

} // namespace skytrace
