#include "document/splitsegmentcommand.h"

#include "document/document.h"

#include <QCoreApplication>

namespace skytrace {

bool SplitSegmentCommand::canSplit(const Segment &segment, double atS, double minLengthS)
{
    return atS - kGapS - segment.startS >= minLengthS && segment.endS - atS >= minLengthS;
}

SplitSegmentCommand::SplitSegmentCommand(Document *document, int index, double atS, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_document(document)
    , m_index(index)
    , m_original(document->project().segments.at(std::size_t(index)))
{
    m_first = m_original;
    m_first.endS = atS - kGapS;
    m_second = m_original;
    m_second.startS = atS;
    m_second.name = m_original.name + QStringLiteral("b");
    m_second.q.reset();
    m_second.r.reset();
    m_second.extra = {};
    setText(QCoreApplication::translate("SplitSegmentCommand", "Split %1 at %2 s")
                .arg(m_original.name, QString::number(atS, 'f', 1)));
}

void SplitSegmentCommand::undo() { m_document->spliceSegments(m_index, 2, { m_original }); }

void SplitSegmentCommand::redo() { m_document->spliceSegments(m_index, 1, { m_first, m_second }); }

} // namespace skytrace
