#include "views/distancemeasure.h"

#include "plots/qcpinclude.h"
#include <QKeyEvent>
#include <QLocale>
#include <QMouseEvent>

#include <cmath>

namespace skytrace {

namespace {

const QString kLineItem = QStringLiteral("measure:line");
const QString kLabelItem = QStringLiteral("measure:label");
constexpr int kClickPixels = 4;

template<typename Item>
Item *findItem(QCustomPlot *plot, const QString &name)
{
    for (int i = 0; i < plot->itemCount(); ++i)
        if (plot->item(i)->objectName() == name)
            return qobject_cast<Item *>(plot->item(i));
    return nullptr;
}

} // namespace

DistanceMeasure::DistanceMeasure(QCustomPlot *plot)
    : QObject(plot)
    , m_plot(plot)
{
    plot->installEventFilter(this);
}

std::optional<std::pair<QPointF, QPointF>> DistanceMeasure::measurement() const
{
    if (!m_from || !m_to)
        return std::nullopt;
    return std::make_pair(*m_from, *m_to);
}

double DistanceMeasure::lengthM() const
{
    if (!m_from || !m_to)
        return 0.0;
    return std::hypot(m_to->x() - m_from->x(), m_to->y() - m_from->y());
}

QString DistanceMeasure::labelText() const
{
    if (!m_from || !m_to)
        return {};
    const double dx = m_to->x() - m_from->x(), dy = m_to->y() - m_from->y();
    const QLocale locale;
    return tr("%1 m (Δx %2 m, Δy %3 m)")
        .arg(locale.toString(lengthM(), 'f', 1), locale.toString(dx, 'f', 1), locale.toString(dy, 'f', 1));
}

QPointF DistanceMeasure::coordsAt(const QPointF &pixel) const
{
    return { m_plot->xAxis->pixelToCoord(pixel.x()), m_plot->yAxis->pixelToCoord(pixel.y()) };
}

void DistanceMeasure::clear()
{
    const bool had = m_from.has_value();
    m_from.reset();
    m_to.reset();
    m_dragging = false;
    for (const QString &name : { kLineItem, kLabelItem })
        if (QCPAbstractItem *item = findItem<QCPAbstractItem>(m_plot, name))
            m_plot->removeItem(item);
    if (had)
        m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void DistanceMeasure::restore() { show(false); }

void DistanceMeasure::show(bool replot)
{
    if (!m_from || !m_to)
        return;
    auto *line = findItem<QCPItemLine>(m_plot, kLineItem);
    if (!line) {
        line = new QCPItemLine(m_plot);
        line->setObjectName(kLineItem);
        line->setPen(QPen(QColor(0x20, 0x20, 0x20), 1.5, Qt::DashLine));
        line->setHead(QCPLineEnding(QCPLineEnding::esBar, 8));
        line->setTail(QCPLineEnding(QCPLineEnding::esBar, 8));
        line->setSelectable(false);
    }
    auto *label = findItem<QCPItemText>(m_plot, kLabelItem);
    if (!label) {
        label = new QCPItemText(m_plot);
        label->setObjectName(kLabelItem);
        label->setBrush(QColor(255, 255, 255, 220));
        label->setPen(QPen(QColor(0x20, 0x20, 0x20), 0.5));
        label->setPadding(QMargins(3, 1, 3, 1));
        label->setSelectable(false);
    }
    // The label beside the end point, on the side that keeps it inside the plot.
    const QPointF endPixel(m_plot->xAxis->coordToPixel(m_to->x()), m_plot->yAxis->coordToPixel(m_to->y()));
    const QPointF centre = m_plot->axisRect()->rect().center();
    label->setPositionAlignment((endPixel.x() > centre.x() ? Qt::AlignRight : Qt::AlignLeft)
        | (endPixel.y() < centre.y() ? Qt::AlignTop : Qt::AlignBottom));
    line->start->setCoords(*m_from);
    line->end->setCoords(*m_to);
    label->position->setCoords(*m_to);
    label->setText(labelText());
    if (replot)
        m_plot->replot(QCustomPlot::rpQueuedReplot);
}

bool DistanceMeasure::eventFilter(QObject *watched, QEvent *event)
{
    if (watched != m_plot)
        return QObject::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        const auto *mouse = static_cast<QMouseEvent *>(event);
        if (mouse->button() != Qt::LeftButton)
            break;
        m_pressPixel = mouse->position();
        if (mouse->modifiers() == Qt::ShiftModifier && m_plot->axisRect()
            && m_plot->axisRect()->rect().contains(mouse->position().toPoint())) {
            m_dragging = true;
            m_from = coordsAt(mouse->position());
            m_to = m_from;
            show();
            return true; // not a pan
        }
        break;
    }
    case QEvent::MouseMove:
        if (m_dragging) {
            m_to = coordsAt(static_cast<QMouseEvent *>(event)->position());
            show();
            return true;
        }
        break;
    case QEvent::MouseButtonRelease: {
        const auto *mouse = static_cast<QMouseEvent *>(event);
        if (m_dragging) {
            m_dragging = false;
            m_to = coordsAt(mouse->position());
            if ((mouse->position() - m_pressPixel).manhattanLength() < kClickPixels)
                clear(); // a Shift+click measures nothing
            else
                show();
            return true;
        }
        // A plain click clears the measurement (and goes on to pick a point).
        if (m_from && mouse->button() == Qt::LeftButton
            && (mouse->position() - m_pressPixel).manhattanLength() < kClickPixels)
            clear();
        break;
    }
    case QEvent::KeyPress:
        if (static_cast<QKeyEvent *>(event)->key() == Qt::Key_Escape && m_from) {
            clear();
            return true;
        }
        break;
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace skytrace
