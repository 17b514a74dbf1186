#include "document/linkedselection.h"

#include "project/project.h"

#include <algorithm>

namespace skytrace {

LinkedSelection::LinkedSelection(const std::vector<Segment> *segments, QObject *parent)
    : QObject(parent)
    , m_segments(segments)
{ }

int LinkedSelection::segment() const
{
    if (m_segmentId == 0)
        return -1;
    const auto it = std::find_if(
        m_segments->begin(), m_segments->end(), [this](const Segment &s) { return s.id == m_segmentId; });
    return it == m_segments->end() ? -1 : int(it - m_segments->begin());
}

void LinkedSelection::setPoint(int pointIndex)
{
    if (pointIndex == m_point)
        return;
    m_point = pointIndex;
    emit pointChanged(m_point);
}

void LinkedSelection::setSpan(double startS, double endS)
{
    const std::pair<double, double> span { std::min(startS, endS), std::max(startS, endS) };
    if (m_span && *m_span == span)
        return;
    m_span = span;
    emit spanChanged();
}

void LinkedSelection::clearSpan()
{
    if (!m_span)
        return;
    m_span.reset();
    emit spanChanged();
}

void LinkedSelection::setSegment(int segmentIndex)
{
    const bool valid = segmentIndex >= 0 && std::size_t(segmentIndex) < m_segments->size();
    setSegmentId(valid ? (*m_segments)[std::size_t(segmentIndex)].id : 0);
}

void LinkedSelection::setSegmentId(quint64 id)
{
    const quint64 before = m_segmentId;
    m_segmentId = id;
    const int index = segment();
    if (index < 0)
        m_segmentId = 0;
    else
        m_segmentMiddleS
            = ((*m_segments)[std::size_t(index)].startS + (*m_segments)[std::size_t(index)].endS) / 2;
    if (m_segmentId != before)
        emit segmentChanged(index);
}

void LinkedSelection::segmentsEdited()
{
    if (m_segmentId == 0)
        return;
    if (const int index = segment(); index >= 0) {
        const Segment &s = (*m_segments)[std::size_t(index)];
        m_segmentMiddleS = (s.startS + s.endS) / 2;
        return;
    }
    const auto it = std::find_if(m_segments->begin(), m_segments->end(),
        [this](const Segment &s) { return s.contains(m_segmentMiddleS); });
    setSegmentId(it == m_segments->end() ? 0 : it->id);
}

void LinkedSelection::centreOn(int pointIndex)
{
    setPoint(pointIndex);
    emit centreRequested(pointIndex);
}

void LinkedSelection::clear()
{
    setPoint(-1);
    clearSpan();
    setSegmentId(0);
}

} // namespace skytrace
