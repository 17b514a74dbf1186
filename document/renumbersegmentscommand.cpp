#include "document/renumbersegmentscommand.h"

#include "document/document.h"

#include <QCoreApplication>
#include <QRegularExpression>

namespace skytrace {

std::vector<QString> RenumberSegmentsCommand::renumbered(const std::vector<Segment> &segments)
{
    static const QRegularExpression generated(QStringLiteral("^S\\d+(\\.\\d+)*$"));
    std::vector<QString> names;
    names.reserve(segments.size());
    int n = 0;
    for (const Segment &segment : segments)
        names.push_back(
            generated.match(segment.name).hasMatch() ? QStringLiteral("S%1").arg(++n) : segment.name);
    return names;
}

bool RenumberSegmentsCommand::changesAnything(const std::vector<Segment> &segments)
{
    const std::vector<QString> names = renumbered(segments);
    for (std::size_t i = 0; i < segments.size(); ++i)
        if (names[i] != segments[i].name)
            return true;
    return false;
}

RenumberSegmentsCommand::RenumberSegmentsCommand(Document *document, QUndoCommand *parent)
    : QUndoCommand(QCoreApplication::translate("RenumberSegmentsCommand", "Renumber segments"), parent)
    , m_document(document)
    , m_after(renumbered(document->project().segments))
{
    for (const Segment &segment : document->project().segments)
        m_before.push_back(segment.name);
}

void RenumberSegmentsCommand::undo() { apply(m_before); }

void RenumberSegmentsCommand::redo() { apply(m_after); }

void RenumberSegmentsCommand::apply(const std::vector<QString> &names)
{
    const std::vector<Segment> &segments = m_document->project().segments;
    std::vector<std::pair<int, Segment>> changes;
    for (std::size_t i = 0; i < segments.size() && i < names.size(); ++i) {
        if (segments[i].name == names[i])
            continue;
        Segment renamed = segments[i];
        renamed.name = names[i];
        changes.emplace_back(int(i), std::move(renamed));
    }
    if (!changes.empty())
        m_document->setSegments(changes);
}

} // namespace skytrace
