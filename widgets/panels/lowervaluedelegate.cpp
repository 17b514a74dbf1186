#include "panels/lowervaluedelegate.h"

#include "tablemodels/statisticsmodel.h"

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
    // A diverged filter run (StatisticsModel::DivergedRole): a warning mark after the name, in the
    // warning colour when the row's own numbers come from that run, grey "⚠ raw" when only the
    // segment's raw run (not shown in the row) did; the tooltip gives the verdicts.
    if (index.column() == StatisticsModel::SegmentColumn) {
        const auto mark = StatisticsModel::Divergence(index.data(StatisticsModel::DivergedRole).toInt());
        if (mark == StatisticsModel::Divergence::ShownRun) {
            option->text += QStringLiteral(" \u26A0");
            option->palette.setColor(QPalette::Text, QColor(0xb3, 0x3c, 0x00));
        } else if (mark == StatisticsModel::Divergence::OtherRun) {
            option->text += tr(" \u26A0 raw");
        }
    }
}

} // namespace skytrace
