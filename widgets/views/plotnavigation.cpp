#include "views/plotnavigation.h"

#include "plots/qcpinclude.h"

#include <QKeyEvent>
#include <QMouseEvent>

namespace skytrace {

namespace {

constexpr int kMinBoxPixels = 4; // smaller boxes are clicks

} // namespace

PlotNavigation::PlotNavigation(QCustomPlot *plot, Qt::Orientations zoom, std::function<void()> reset)
    : QObject(plot)
    , m_plot(plot)
    , m_zoom(zoom)
    , m_reset(std::move(reset))
{
    // Home needs the keyboard focus; a click on the plot gives it.
    m_plot->setFocusPolicy(Qt::StrongFocus);
    m_plot->setSelectionRectMode(QCP::srmNone);
    connect(m_plot->selectionRect(), &QCPSelectionRect::accepted, this, [this](const QRect &rect) {
        m_plot->setSelectionRectMode(QCP::srmNone);
        zoomToBox(rect);
    });
    connect(m_plot->selectionRect(), &QCPSelectionRect::canceled, this,
        [this] { m_plot->setSelectionRectMode(QCP::srmNone); });
    m_plot->installEventFilter(this);
    apply();
}

void PlotNavigation::apply()
{
    if (QCPAxisRect *rect = m_plot->axisRect()) {
        rect->setRangeZoom(m_zoom);
        rect->setRangeDrag(m_zoom);
        rect->setRangeZoomAxes(m_plot->xAxis, m_plot->yAxis);
        rect->setRangeDragAxes(m_plot->xAxis, m_plot->yAxis);
    }
}

void PlotNavigation::resetView()
{
    if (m_reset)
        m_reset();
}

void PlotNavigation::zoomToBox(const QRect &rect)
{
    QCPAxisRect *axisRect = m_plot->axisRect();
    if (!axisRect)
        return;
    QList<QCPAxis *> axes;
    if ((m_zoom & Qt::Horizontal) && rect.width() >= kMinBoxPixels)
        axes << m_plot->xAxis;
    if ((m_zoom & Qt::Vertical) && rect.height() >= kMinBoxPixels)
        axes << m_plot->yAxis;
    if (axes.isEmpty())
        return;
    axisRect->zoom(QRectF(rect), axes);
    m_plot->replot();
}

bool PlotNavigation::eventFilter(QObject *watched, QEvent *event)
{
    if (watched != m_plot)
        return QObject::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        const auto *mouse = static_cast<QMouseEvent *>(event);
        // Ctrl+drag draws the zoom box (QCustomPlot's selection rect, handled as a custom one so
        // that it zooms only along this view's axes).
        const bool box = mouse->button() == Qt::LeftButton && (mouse->modifiers() & Qt::ControlModifier);
        m_plot->setSelectionRectMode(box ? QCP::srmCustom : QCP::srmNone);
        break;
    }
    case QEvent::MouseButtonDblClick: {
        const auto *mouse = static_cast<QMouseEvent *>(event);
        const QPoint pos = mouse->position().toPoint();
        if (mouse->button() == Qt::LeftButton && !(m_occupied && m_occupied(pos))) {
            resetView();
            return true;
        }
        break;
    }
    case QEvent::KeyPress: {
        const auto *key = static_cast<QKeyEvent *>(event);
        if (key->key() == Qt::Key_Home && key->modifiers() == Qt::NoModifier) {
            resetView();
            return true;
        }
        break;
    }
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace skytrace
