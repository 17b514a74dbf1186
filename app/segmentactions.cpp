#include "segmentactions.h"

#include "document/document.h"
#include "document/editsegmentcommand.h"
#include "document/mergesegmentscommand.h"
#include "tracking/modelregistry.h"
#include "views/timelineview.h"

#include <QAction>
#include <QActionGroup>
#include <QMenu>
#include <QUndoStack>
#include <QWidget>

namespace skytrace {

SegmentActions::SegmentActions(Document *document, TimelineView *timeline, QWidget *window)
    : QObject(window)
    , m_document(document)
    , m_timeline(timeline)
    , m_split(new QAction(tr("&Split Segment"), window))
    , m_merge(new QAction(tr("&Merge with Next"), window))
    , m_modelGroup(new QActionGroup(this))
{
    m_split->setObjectName(QStringLiteral("splitSegment"));
    m_split->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    m_split->setStatusTip(tr("Split the selected segment at the selected point, or in its middle"));
    connect(m_split, &QAction::triggered, this, &SegmentActions::splitSelected);
    m_merge->setObjectName(QStringLiteral("mergeSegment"));
    m_merge->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_J));
    m_merge->setStatusTip(tr("Merge the selected segment with the next one"));
    connect(m_merge, &QAction::triggered, this, &SegmentActions::mergeSelected);
    int digit = 1;
    for (const SegmentModel m : segmentModelChoices()) {
        auto *action = new QAction(segmentModelTitle(m), window);
        action->setObjectName(QStringLiteral("setModel:") + segmentModelName(m));
        action->setCheckable(true);
        action->setActionGroup(m_modelGroup);
        const int key = m == SegmentModel::Excluded ? Qt::Key_0 : Qt::Key_0 + digit++;
        if (key <= Qt::Key_9)
            action->setShortcut(QKeySequence(Qt::CTRL | Qt::Key(key)));
        connect(action, &QAction::triggered, this, [this, model = m.index()] { setModel(model); });
        m_models.push_back(action);
    }
    connect(document, &Document::segmentsChanged, this, &SegmentActions::update);
    connect(document, &Document::projectReplaced, this, &SegmentActions::update);
    connect(document->selection(), &LinkedSelection::segmentChanged, this, &SegmentActions::update);
    update();
}

void SegmentActions::addTo(QMenu *menu) const
{
    menu->addAction(m_split);
    menu->addAction(m_merge);
    QMenu *models = menu->addMenu(tr("Set &Model"));
    models->setObjectName(QStringLiteral("setModelMenu"));
    for (QAction *action : m_models)
        models->addAction(action);
}

void SegmentActions::update()
{
    const int index = m_document->selection()->segment();
    const auto &segments = m_document->project().segments;
    const bool selected = index >= 0 && std::size_t(index) < segments.size();
    m_split->setEnabled(selected);
    m_merge->setEnabled(selected && std::size_t(index) + 1 < segments.size());
    const std::vector<SegmentModel> choices = segmentModelChoices();
    for (std::size_t i = 0; i < m_models.size(); ++i) {
        m_models[i]->setEnabled(selected);
        m_models[i]->setChecked(selected && segments[std::size_t(index)].model == choices[i]);
    }
}

void SegmentActions::splitSelected()
{
    const int index = m_document->selection()->segment();
    const auto run = m_document->run();
    if (index < 0 || std::size_t(index) >= m_document->project().segments.size())
        return;
    const Segment &segment = m_document->project().segments[std::size_t(index)];
    double at = 0.5 * (segment.startS + segment.endS);
    const int point = m_document->selection()->point();
    if (run && point >= 0 && std::size_t(point) < run->result.points.size()
        && segment.contains(run->result.points[std::size_t(point)].tS))
        at = run->result.points[std::size_t(point)].tS;
    m_timeline->splitAt(at); // its message says what it did, or why not
}

void SegmentActions::mergeSelected()
{
    const int index = m_document->selection()->segment();
    const auto &segments = m_document->project().segments;
    if (index < 0 || std::size_t(index) + 1 >= segments.size())
        return;
    const QString first = segments[std::size_t(index)].name, second = segments[std::size_t(index) + 1].name;
    m_document->undoStack()->push(new MergeSegmentsCommand(m_document, index));
    emit message(tr("Merged %1 with %2 — Ctrl+Z to undo").arg(first, second));
}

void SegmentActions::setModel(int model)
{
    const int index = m_document->selection()->segment();
    if (index < 0 || std::size_t(index) >= m_document->project().segments.size())
        return;
    Segment seg = m_document->project().segments[std::size_t(index)];
    const SegmentModel target = SegmentModel::fromIndex(model);
    if (seg.model == target) {
        update();
        return;
    }
    seg.model = target;
    m_document->undoStack()->push(new EditSegmentCommand(
        m_document, index, seg, tr("Set %1 to %2").arg(seg.name, segmentModelName(seg.model))));
    emit message(tr("%1 set to %2 — Ctrl+Z to undo").arg(seg.name, segmentModelName(seg.model)));
}

} // namespace skytrace
