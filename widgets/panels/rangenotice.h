#pragma once

// RangeNotice: the inline message under a spin box that refused what was typed (issue #11 item 13).
// A value outside the box's range (or not a number) typed and committed with Enter or by leaving the
// field snaps back to the previous value; a key the box's validator rejects is not entered at all.
// Either way this label shows, right under the field, what was refused and the valid range with its
// unit ("q x: 1e9 is outside 1e-06 to 10000 m²/s³ — kept 0.5"), and refused() carries the same line
// for the status bar. It disappears on the next valid edit of that field (a typed value that is
// accepted, a step, the wheel) and when the panel shows another segment (clear()). Watches the box
// through an event filter; owned by the panel, never owns the box.

#include <QLabel>

#include <functional>

class QDoubleSpinBox;

namespace skytrace {

class RangeNotice : public QLabel
{
    Q_OBJECT

public:
    // fieldName: the field's name as its label shows it, asked at the moment of refusal (it can change
    // with the segment's model).
    RangeNotice(QDoubleSpinBox *spin, std::function<QString()> fieldName, QWidget *parent = nullptr);

    QDoubleSpinBox *spinBox() const { return m_spin; }

signals:
    void refused(const QString &message);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    // keyRejected: the validator refused a key (the text shown is not what was meant).
    void refuse(const QString &typed, bool keyRejected = false);
    QString rangeText() const;

    QDoubleSpinBox *m_spin;
    std::function<QString()> m_fieldName;
};

} // namespace skytrace
