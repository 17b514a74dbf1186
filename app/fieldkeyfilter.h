#pragma once

// FieldKeyFilter: how text fields behave inside the main window (installed on the application, acts
// on the window's widgets only; the wheel rule on every window's):
//   - the window's shortcuts work while a field has the focus. Qt's line edits (alone or inside a
//     spin box) claim Ctrl+Z (their own text undo), Ctrl+Shift+Z and, with X11 key bindings, Ctrl+E
//     (end of line) through ShortcutOverride; here the key goes to the window's QAction instead
//     whenever one has that shortcut, after the spin box has committed what was typed (one undo
//     step, as Enter would). Only Ctrl+Z over typing not yet committed stays in the field and
//     reverts that typing: the document's undo is the next Ctrl+Z;
//   - Escape in a spin box or combo box (not in a table's editor, which has its own Escape) throws
//     the typing away and leaves the field;
//   - a wheel over a spin box or combo box that does not have the focus changes nothing (it scrolls
//     what is under it instead), and such fields take the focus by click or Tab only.
// Owned by the window; removes itself from the application when destroyed.

#include <QObject>

class QWidget;

namespace skytrace {

class FieldKeyFilter : public QObject
{
    Q_OBJECT

public:
    explicit FieldKeyFilter(QWidget *window);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    bool shortcutOverride(QWidget *field, QEvent *event);

    QWidget *m_window;
};

} // namespace skytrace
