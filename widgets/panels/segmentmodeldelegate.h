#pragma once

// SegmentModelDelegate: edits the Model column of the segment table with a combo box (CV, CA, CT,
// excluded) instead of free text, committing as soon as a choice is made; shows the model in the UI
// language ("excluded" translated, displaynames.h) while the model keeps the key.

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
    QString displayText(const QVariant &value, const QLocale &locale) const override;
};

} // namespace skytrace
