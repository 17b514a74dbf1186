#include "panels/logspinbox.h"

#include <cmath>

namespace skytrace {

LogSpinBox::LogSpinBox(QWidget *parent)
    : QDoubleSpinBox(parent)
    , m_stepFactor(std::pow(10.0, 0.1))
{
    setDecimals(8);
    setKeyboardTracking(false);
    setAccelerated(true);
}

void LogSpinBox::stepBy(int steps)
{
    const double v = value() > 0 ? value() : minimum();
    setValue(std::clamp(v * std::pow(m_stepFactor, steps), minimum(), maximum()));
}

QString LogSpinBox::textFromValue(double value) const { return locale().toString(value, 'g', 4); }

double LogSpinBox::valueFromText(const QString &text) const
{
    QString t = text;
    t.remove(suffix());
    bool ok = false;
    const double v = locale().toDouble(t.trimmed(), &ok);
    return ok ? v : value();
}

QValidator::State LogSpinBox::validate(QString &text, int &) const
{
    QString t = text;
    t.remove(suffix());
    t = t.trimmed();
    if (t.isEmpty())
        return QValidator::Intermediate;
    bool ok = false;
    const double v = locale().toDouble(t, &ok);
    if (!ok)
        return QValidator::Intermediate;
    return v >= minimum() && v <= maximum() ? QValidator::Acceptable : QValidator::Intermediate;
}

} // namespace skytrace
