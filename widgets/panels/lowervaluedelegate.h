#pragma once

// LowerValueDelegate: draws a cell bold when the model marks it as the lower (better) value of its
// RF/EKF pair (StatisticsModel::BetterRole), and overall rows on a light background.

#include <QStyledItemDelegate>

namespace skytrace {

class LowerValueDelegate : public QStyledItemDelegate
{
    Q_OBJECT

public:
    using QStyledItemDelegate::QStyledItemDelegate;

protected:
    void initStyleOption(QStyleOptionViewItem *option, const QModelIndex &index) const override;
};

} // namespace skytrace
