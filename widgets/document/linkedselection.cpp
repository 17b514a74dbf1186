#include "document/linkedselection.h"

#include <algorithm>

namespace skytrace {

LinkedSelection::LinkedSelection(QObject *parent)
    : QObject(parent)
{ }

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
    if (segmentIndex == m_segment)
        return;
    m_segment = segmentIndex;
    emit segmentChanged(m_segment);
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
    setSegment(-1);
}

} // namespace skytrace
