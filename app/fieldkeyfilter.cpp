#include "fieldkeyfilter.h"

#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QSpinBox>

namespace skytrace {

namespace {

// The spin box a widget belongs to: itself, or the spin box whose line edit it is.
QAbstractSpinBox *spinBoxOf(QWidget *widget)
{
    if (auto *spin = qobject_cast<QAbstractSpinBox *>(widget))
        return spin;
    if (qobject_cast<QLineEdit *>(widget))
        return qobject_cast<QAbstractSpinBox *>(widget->parentWidget());
    return nullptr;
}

bool insideItemView(const QWidget *widget)
{
    for (const QWidget *w = widget; w; w = w->parentWidget())
        if (qobject_cast<const QAbstractItemView *>(w))
            return true;
    return false;
}

bool hasUncommittedTyping(QAbstractSpinBox *spin)
{
    const auto *edit = spin->findChild<QLineEdit *>();
    return edit && edit->isModified();
}

// Shows the committed value again (setValue() rewrites the text even when the value is the same).
void revertTyping(QAbstractSpinBox *spin)
{
    if (auto *d = qobject_cast<QDoubleSpinBox *>(spin))
        d->setValue(d->value());
    else if (auto *i = qobject_cast<QSpinBox *>(spin))
        i->setValue(i->value());
}

} // namespace

FieldKeyFilter::FieldKeyFilter(QWidget *window)
    : QObject(window)
    , m_window(window)
{
    qApp->installEventFilter(this);
}

bool FieldKeyFilter::shortcutOverride(QWidget *field, QEvent *event)
{
    auto *key = static_cast<QKeyEvent *>(event);
    if (!(key->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)))
        return false;
    const QKeySequence pressed(key->keyCombination());
    bool windowHasIt = false;
    for (const QAction *action : m_window->findChildren<QAction *>())
        if (action->isEnabled() && action->shortcuts().contains(pressed)) {
            windowHasIt = true;
            break;
        }
    if (!windowHasIt)
        return false;
    if (QAbstractSpinBox *spin = spinBoxOf(field)) {
        if (key->matches(QKeySequence::Undo) && hasUncommittedTyping(spin)) {
            revertTyping(spin);
            return true; // consumed: the typing was this Ctrl+Z's to undo
        }
        spin->interpretText(); // what was typed counts before the shortcut acts (saves, exports)
    } else if (auto *edit = qobject_cast<QLineEdit *>(field);
               edit && edit->isModified() && key->matches(QKeySequence::Undo)) {
        return false; // a table editor undoes its own typing first
    }
    key->ignore(); // not overridden: the shortcut map hands the key to the window's action
    return true;
}

bool FieldKeyFilter::eventFilter(QObject *watched, QEvent *event)
{
    switch (event->type()) {
    case QEvent::Polish:
        // Fields take the focus by click or Tab only, never by a passing wheel.
        if (auto *w = qobject_cast<QWidget *>(watched); w
            && (qobject_cast<QAbstractSpinBox *>(w) || qobject_cast<QComboBox *>(w))
            && w->focusPolicy() == Qt::WheelFocus)
            w->setFocusPolicy(Qt::StrongFocus);
        break;
    case QEvent::Wheel: {
        auto *w = qobject_cast<QWidget *>(watched);
        if (w && (qobject_cast<QAbstractSpinBox *>(w) || qobject_cast<QComboBox *>(w)) && !w->hasFocus()) {
            event->ignore(); // passed on to the parent (the scrolled panel)
            return true;
        }
        break;
    }
    case QEvent::ShortcutOverride: {
        auto *w = qobject_cast<QWidget *>(watched);
        if (w && w->window() == m_window && shortcutOverride(w, event))
            return true;
        break;
    }
    case QEvent::KeyPress: {
        auto *w = qobject_cast<QWidget *>(watched);
        if (!w || w->window() != m_window || static_cast<QKeyEvent *>(event)->key() != Qt::Key_Escape
            || insideItemView(w))
            break;
        QWidget *field = spinBoxOf(w);
        if (!field && qobject_cast<QComboBox *>(w))
            field = w;
        if (!field)
            break;
        if (auto *spin = qobject_cast<QAbstractSpinBox *>(field))
            revertTyping(spin);
        field->clearFocus();
        return true;
    }
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace skytrace
