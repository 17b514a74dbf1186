#include "windowlayout.h"

#include <QDockWidget>
#include <QEvent>
#include <QGuiApplication>
#include <QMainWindow>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>

#include <algorithm>

namespace skytrace {

namespace {

const char *const kGeometryKey = "window/geometry";
const char *const kStateKey = "window/state";

bool persistent() { return !QStandardPaths::isTestModeEnabled(); }

QList<QDockWidget *> docksIn(QMainWindow *window, Qt::DockWidgetArea area)
{
    QList<QDockWidget *> out;
    for (QDockWidget *dock : window->findChildren<QDockWidget *>())
        if (window->dockWidgetArea(dock) == area && !dock->isFloating() && dock->isVisibleTo(window))
            out << dock;
    return out;
}

} // namespace

WindowLayout::WindowLayout(QMainWindow *window)
    : QObject(window)
    , m_window(window)
    , m_defaultState(window->saveState())
{
    window->installEventFilter(this);
}

bool WindowLayout::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_window && event->type() == QEvent::Show && m_fitOnShow) {
        m_fitOnShow = false;
        fitDocks();
    }
    return QObject::eventFilter(watched, event);
}

QSize WindowLayout::initialSize(const QSize &available)
{
    if (!available.isValid() || available.isEmpty())
        return { 1600, 1000 };
    return { std::min(1600, int(available.width() * 0.94)), std::min(1000, int(available.height() * 0.94)) };
}

void WindowLayout::restore()
{
    if (persistent()) {
        QSettings settings;
        const QByteArray geometry = settings.value(QLatin1String(kGeometryKey)).toByteArray();
        const QByteArray state = settings.value(QLatin1String(kStateKey)).toByteArray();
        if (!geometry.isEmpty() && m_window->restoreGeometry(geometry) && m_window->restoreState(state))
            return;
    }
    reset();
}

void WindowLayout::save() const
{
    if (!persistent())
        return;
    QSettings settings;
    settings.setValue(QLatin1String(kGeometryKey), m_window->saveGeometry());
    settings.setValue(QLatin1String(kStateKey), m_window->saveState());
}

void WindowLayout::reset()
{
    m_window->restoreState(m_defaultState);
    const QScreen *screen = m_window->screen() ? m_window->screen() : QGuiApplication::primaryScreen();
    if (!m_window->isMaximized() && !m_window->isFullScreen())
        m_window->resize(initialSize(screen ? screen->availableGeometry().size() : QSize()));
    fitDocks();
    m_fitOnShow = !m_window->isVisible();
}

void WindowLayout::fitDocks()
{
    const QSize size = m_window->size();
    const QList<QDockWidget *> bottom = docksIn(m_window, Qt::BottomDockWidgetArea);
    const QList<QDockWidget *> right = docksIn(m_window, Qt::RightDockWidgetArea);
    if (!bottom.isEmpty()) {
        const int height = std::clamp(int(size.height() * 0.30), 160, 360);
        m_window->resizeDocks({ bottom.first() }, { height }, Qt::Vertical);
        if (bottom.size() >= 2) {
            // Side by side: the segment table a little narrower than the statistics.
            const int width
                = size.width() - (right.isEmpty() ? 0 : std::clamp(int(size.width() * 0.22), 260, 360));
            QList<int> widths;
            for (qsizetype i = 0; i < bottom.size(); ++i)
                widths << (i == 0 ? int(width * 0.45) : int(width * 0.55 / double(bottom.size() - 1)));
            m_window->resizeDocks(bottom, widths, Qt::Horizontal);
        }
    }
    if (!right.isEmpty())
        m_window->resizeDocks(
            { right.first() }, { std::clamp(int(size.width() * 0.22), 260, 360) }, Qt::Horizontal);
}

} // namespace skytrace
