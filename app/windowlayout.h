#pragma once

// The main window's layout (issue #11 item 8): a first size that fits the screen, dock sizes in
// proportion to the window instead of fixed pixels, the geometry and dock state kept across sessions
// (QSettings "window/geometry" and "window/state"; not in QStandardPaths' test mode, so tests start
// from the defaults), and View ▸ Reset Layout. Kept out of MainWindow, which only calls it.

#include <QByteArray>
#include <QObject>
#include <QSize>

class QDockWidget;
class QMainWindow;

namespace skytrace {

class WindowLayout : public QObject
{
    Q_OBJECT
public:
    // Call after the docks exist: remembers their arrangement as the default.
    explicit WindowLayout(QMainWindow *window);

    // At most 1600×1000 and 94 % of the available screen area in each direction.
    static QSize initialSize(const QSize &available);

    // The saved geometry and dock state if any (and still on a screen), else the defaults.
    void restore();
    void save() const;
    // The default arrangement at a size that fits the window's screen.
    void reset();
    // Dock sizes for the current window size: bottom docks ~30 % of the height, the right docks
    // ~22 % of the width (within sensible minimum and maximum sizes).
    void fitDocks();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    QMainWindow *m_window;
    QByteArray m_defaultState;
    bool m_fitOnShow = false; // the defaults were applied before the window had its final size
};

} // namespace skytrace
