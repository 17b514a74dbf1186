#include "panels/segmentmodeldelegate.h"

#include "panels/displaynames.h"
#include "project/project.h"
#include "tracking/modelregistry.h"

#include <QComboBox>

namespace skytrace {

QWidget *SegmentModelDelegate::createEditor(
    QWidget *parent, const QStyleOptionViewItem &, const QModelIndex &) const
{
    auto *combo = new QComboBox(parent);
    for (SegmentModel model : segmentModelChoices())
        combo->addItem(segmentModelLabel(model), segmentModelName(model)); // shown, stored
    connect(combo, &QComboBox::activated, this, [this, combo] {
        auto *self = const_cast<SegmentModelDelegate *>(this);
        emit self->commitData(combo);
        emit self->closeEditor(combo);
    });
    return combo;
}

void SegmentModelDelegate::setEditorData(QWidget *editor, const QModelIndex &index) const
{
    auto *combo = static_cast<QComboBox *>(editor);
    combo->setCurrentIndex(std::max(0, combo->findData(index.data(Qt::EditRole).toString())));
}

void SegmentModelDelegate::setModelData(
    QWidget *editor, QAbstractItemModel *model, const QModelIndex &index) const
{
    model->setData(index, static_cast<QComboBox *>(editor)->currentData(), Qt::EditRole);
}

QString SegmentModelDelegate::displayText(const QVariant &value, const QLocale &locale) const
{
    if (value.typeId() == QMetaType::QString)
        return segmentModelLabel(value.toString());
    return QStyledItemDelegate::displayText(value, locale);
}

} // namespace skytrace
