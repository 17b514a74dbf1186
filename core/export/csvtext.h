#pragma once

// Cell formatting for the CSV files Skytrace writes. Text cells are quoted per RFC 4180 when needed
// and neutralised against spreadsheet formula injection (a leading = + - @ TAB CR gets a ' prefix);
// numbers are written plainly and never altered.

#include <QString>

namespace skytrace {

QString csvText(const QString &text);
QString csvNumber(double value, int decimals); // empty for NaN/inf

} // namespace skytrace
