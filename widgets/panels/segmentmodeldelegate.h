#pragma once

// SegmentModelDelegate: edits the Model column of the segment table with a combo box (CV, CA, CT,
// excluded) instead of free text, committing as soon as a choice is made.

#include <QStyledItemDelegate>

namespace skytrace {

class SegmentModelDelegate : public QStyledItemDelegate
{
    Q_OBJECT

public:
    using QStyledItemDelegate::QStyledItemDelegate;

    QWidget *createEditor(
        QWidget *parent, const QStyleOptionViewItem &option, const QModelIndex &index) const override;
    void setEditorData(QWidget *editor, const QModelIndex &index) const override;
    void setModelData(QWidget *editor, QAbstractItemModel *model, const QModelIndex &index) const override;
};

} // namespace skytrace
