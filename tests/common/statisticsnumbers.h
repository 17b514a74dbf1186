#pragma once

// Every number of a statistics table, to compare two states exactly (undo, reload, a cancelled load).

#include "tablemodels/statisticsmodel.h"

#include <cmath>
#include <vector>

namespace skytrace::test {

// Row by row, every numeric column of the table (exact values, compared with ==).
inline std::vector<double> statisticsNumbers(const StatisticsModel &model)
{
    std::vector<double> values;
    for (int row = 0; row < model.rowCount(); ++row)
        for (int column = StatisticsModel::NColumn; column < StatisticsModel::ColumnCount; ++column)
            values.push_back(model.value(row, column));
    return values;
}

// Equal element by element, NaN equal to NaN.
inline bool sameNumbers(const std::vector<double> &a, const std::vector<double> &b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))))
            return false;
    return true;
}

} // namespace skytrace::test
