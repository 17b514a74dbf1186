#pragma once

// The main window's dock panels in one table (issue #12; Tiled's Editor::dockWidgets() is the
// model): the window makes a dock for each row, in the table's order, and places it as the row says;
// the View menu's toggles, the saved dock layout and the tests reach the panels through it. Adding a
// panel is its widget in widgets/panels/ and one row in panelregistry.cpp — the main window does not
// name it. A panel with a `message(QString)` signal has its messages shown in the status bar.

#include <QString>
#include <Qt>

#include <span>

class QWidget;

namespace skytrace {

class Document;

struct PanelInfo
{
    // Where the dock goes relative to an earlier row's (`relativeTo`), or alone in its area.
    enum class Place
    {
        Alone,
        RightOf,
        Below,
        TabbedWith
    };

    const char *id; // the dock's object name is id + "Dock" (saved layouts refer to it)
    const char *title; // translatable, context "Panels"
    Qt::DockWidgetArea area;
    Place place;
    const char *relativeTo; // the id of an earlier row; nullptr for Alone
    bool scrolls; // a form of fixed height: scrolls inside its dock instead of being squeezed
    bool raised; // the tab shown first among the docks tabbed with it
    QWidget *(*create)(Document *document, QWidget *parent);
};

std::span<const PanelInfo> panelRegistry();
QString panelTitle(const PanelInfo &panel);
inline QString panelDockName(const PanelInfo &panel)
{
    return QLatin1String(panel.id) + QStringLiteral("Dock");
}

} // namespace skytrace
