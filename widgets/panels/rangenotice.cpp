#include "panels/rangenotice.h"

#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QLocale>

namespace skytrace {

RangeNotice::RangeNotice(QDoubleSpinBox *spin, std::function<QString()> fieldName, QWidget *parent)
    : QLabel(parent)
    , m_spin(spin)
    , m_fieldName(std::move(fieldName))
{
    setObjectName(spin->objectName() + QStringLiteral("Notice"));
    setWordWrap(true);
    setTextFormat(Qt::PlainText);
    // A dark orange: reads as a warning on light and dark backgrounds without the alarm of red.
    setStyleSheet(QStringLiteral("color: #b8420f;"));
    setVisible(false);
    spin->installEventFilter(this);
    if (auto *edit = spin->findChild<QLineEdit *>())
        connect(edit, &QLineEdit::inputRejected, this, [this] { refuse({}, true); });
    // A value that is accepted (typed, stepped, wheeled) ends the notice; values the panel shows are
    // set with the box's signals blocked, so they do not.
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this] { setVisible(false); });
}

QString RangeNotice::rangeText() const
{
    const auto number = [](double v) { return QLocale().toString(v, 'g', 6); };
    return tr("%1 to %2%3").arg(number(m_spin->minimum()), number(m_spin->maximum()), m_spin->suffix());
}

void RangeNotice::refuse(const QString &typed, bool keyRejected)
{
    QString value = typed;
    value.remove(m_spin->suffix());
    value = value.trimmed();
    const QString kept = m_spin->textFromValue(m_spin->value()) + m_spin->suffix();
    const QString field = m_fieldName ? m_fieldName() : QString();
    QString text;
    bool number = false;
    m_spin->locale().toDouble(value, &number);
    if (keyRejected)
        text = tr("%1: only values from %2 are accepted").arg(field, rangeText());
    else if (value.isEmpty())
        text = tr("%1: a value is needed (valid range %2) — kept %3").arg(field, rangeText(), kept);
    else if (number)
        text = tr("%1: %2 is outside the valid range %3 — kept %4").arg(field, value, rangeText(), kept);
    else
        text = tr("%1: “%2” is not a number (valid range %3) — kept %4").arg(field, value, rangeText(), kept);
    setText(text);
    setVisible(true);
    emit refused(text);
}

bool RangeNotice::eventFilter(QObject *watched, QEvent *event)
{
    if (watched != m_spin)
        return QLabel::eventFilter(watched, event);
    // Seen before the box interprets the text (and snaps an unacceptable one back).
    bool commit = event->type() == QEvent::FocusOut;
    if (event->type() == QEvent::KeyPress) {
        const int key = static_cast<QKeyEvent *>(event)->key();
        commit = key == Qt::Key_Return || key == Qt::Key_Enter;
    }
    if (commit) {
        const auto *edit = m_spin->findChild<QLineEdit *>();
        if (edit && edit->isModified() && m_spin->isEnabled()) {
            if (!m_spin->hasAcceptableInput())
                refuse(edit->text());
            else
                setVisible(false);
        }
    }
    return QLabel::eventFilter(watched, event);
}

} // namespace skytrace
