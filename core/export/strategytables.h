#pragma once

// The strategy comparison (analysis/strategies.h) as strategies.csv, strategies.md and a LaTeX
// fragment strategies.tex (booktabs; the lowest mean, p90 and max in bold). docs/strategies.md has
// the columns.

#include "analysis/strategies.h"

#include <QByteArray>

namespace skytrace {

QByteArray strategiesCsv(const StrategyComparison &c);
QByteArray strategiesMarkdown(const StrategyComparison &c);
QByteArray strategiesLatex(const StrategyComparison &c);

} // namespace skytrace
