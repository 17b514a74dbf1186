#include "panels/lowervaluedelegate.h"

#include "models/statisticsmodel.h"

namespace skytrace {

void LowerValueDelegate::initStyleOption(QStyleOptionViewItem *option, const QModelIndex &index) const
{
    QStyledItemDelegate::initStyleOption(option, index);
    if (index.data(StatisticsModel::BetterRole).toBool())
        option->font.setBold(true);
    if (index.data(StatisticsModel::OverallRowRole).toBool()) {
        option->backgroundBrush = QColor(0xee, 0xf2, 0xf7);
        if (index.column() == StatisticsModel::SegmentColumn)
            option->font.setItalic(true);
    }
}

} // namespace skytrace
