#pragma once

// LogSpinBox: a QDoubleSpinBox for values that span decades (process-noise intensities, variances):
// each step multiplies or divides by a fixed factor (10^(1/10) by default, ten steps a decade), and
// the text shows significant digits rather than a fixed number of decimals.

#include <QDoubleSpinBox>

namespace skytrace {

class LogSpinBox : public QDoubleSpinBox
{
    Q_OBJECT

public:
    explicit LogSpinBox(QWidget *parent = nullptr);

    void stepBy(int steps) override;
    QString textFromValue(double value) const override;
    double valueFromText(const QString &text) const override;
    QValidator::State validate(QString &text, int &pos) const override;

private:
    double m_stepFactor;
};

} // namespace skytrace
