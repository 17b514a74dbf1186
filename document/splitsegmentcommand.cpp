#include "document/splitsegmentcommand.h"

#include "data/timestamp.h"
#include "document/document.h"

#include <QCoreApplication>
#include <QRegularExpression>

#include <algorithm>

namespace skytrace {

bool SplitSegmentCommand::canSplit(const Segment &segment, double atS, double minLengthS)
{
    return atS - kGapS - segment.startS >= minLengthS && segment.endS - atS >= minLengthS;
}

QString SplitSegmentCommand::nameForSecondPart(const QString &name, const std::vector<Segment> &segments)
{
    // "S2" -> "S2.1", "S2.1" -> "S2.2" (not "S2.1.1"): the first free number after the base name.
    static const QRegularExpression numbered(QStringLiteral("^(.*)\\.(\\d+)$"));
    const QRegularExpressionMatch match = numbered.match(name);
    const QString base = match.hasMatch() ? match.captured(1) : name;
    for (int n = 1;; ++n) {
        const QString candidate = QStringLiteral("%1.%2").arg(base).arg(n);
        if (std::none_of(
                segments.begin(), segments.end(), [&](const Segment &s) { return s.name == candidate; }))
            return candidate;
    }
}

SplitSegmentCommand::SplitSegmentCommand(Document *document, int index, double atS, QUndoCommand *parent)
    : QUndoCommand(parent)
    , m_document(document)
    , m_index(index)
    , m_original(document->project().segments.at(std::size_t(index)))
{
    m_first = m_original;
    m_first.endS = roundedToNs(atS - kGapS); // the decimal: 74.599, not 74.59899999999999
    m_second = m_original;
    m_second.startS = atS;
    m_second.name = nameForSecondPart(m_original.name, document->project().segments);
    m_second.id = document->newSegmentId(); // the same new segment on every redo
    m_second.q.reset();
    m_second.r.reset();
    m_second.extra = {};
    setText(QCoreApplication::translate("SplitSegmentCommand", "Split %1 at %2 s")
                .arg(m_original.name, QString::number(atS, 'f', 1)));
}

void SplitSegmentCommand::undo() { m_document->spliceSegments(m_index, 2, { m_original }); }

void SplitSegmentCommand::redo() { m_document->spliceSegments(m_index, 1, { m_first, m_second }); }

} // namespace skytrace
