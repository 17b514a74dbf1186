#include "export/csvtext.h"

#include <cmath>

namespace skytrace {

QString csvText(const QString &text)
{
    QString t = text;
    if (!t.isEmpty()) {
        const QChar c = t.front();
        if (c == QLatin1Char('=') || c == QLatin1Char('+') || c == QLatin1Char('-') || c == QLatin1Char('@')
            || c == QLatin1Char('\t') || c == QLatin1Char('\r'))
            t.prepend(QLatin1Char('\''));
    }
    if (t.contains(QLatin1Char(',')) || t.contains(QLatin1Char('"')) || t.contains(QLatin1Char('\n'))
        || t.contains(QLatin1Char('\r')) || t.contains(QLatin1Char(';'))) {
        t.replace(QLatin1String("\""), QLatin1String("\"\""));
        t = QLatin1Char('"') + t + QLatin1Char('"');
    }
    return t;
}

QString csvNumber(double value, int decimals)
{
    if (!std::isfinite(value))
        return {};
    QString s = QString::number(value, 'f', decimals);
    if (s.startsWith(QLatin1Char('-')) && s.toDouble() == 0.0)
        s.remove(0, 1); // no "-0.000"
    return s;
}

} // namespace skytrace
