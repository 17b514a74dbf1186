#include "panels/segmentmodeldelegate.h"

#include "project/project.h"
#include "tracking/modelregistry.h"

#include <QComboBox>

namespace skytrace {

QWidget *SegmentModelDelegate::createEditor(
    QWidget *parent, const QStyleOptionViewItem &, const QModelIndex &) const
{
    auto *combo = new QComboBox(parent);
    for (SegmentModel model : segmentModelChoices())
        combo->addItem(segmentModelName(model));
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
    combo->setCurrentIndex(std::max(0, combo->findText(index.data(Qt::EditRole).toString())));
}

void SegmentModelDelegate::setModelData(
    QWidget *editor, QAbstractItemModel *model, const QModelIndex &index) const
{
    model->setData(index, static_cast<QComboBox *>(editor)->currentText(), Qt::EditRole);
}

} // namespace skytrace
