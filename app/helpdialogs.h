#pragma once

// The Help menu's windows: About (version, what it is, how to cite) and the list of keyboard
// shortcuts and mouse gestures, built from the window's actions (so it cannot drift from them)
// plus the gestures the views handle themselves.

#include <QString>

class QWidget;

namespace skytrace {

// Rich text: one table row per shortcut or gesture.
QString keyboardShortcutsText(const QWidget *window);
void showKeyboardShortcuts(QWidget *window);
void showAbout(QWidget *window);

} // namespace skytrace
