#include "panels/segmentspanel.h"

#include "document/document.h"
#include "document/editsegmentcommand.h"
#include "document/mergesegmentscommand.h"
#include "document/removesegmentcommand.h"
#include "models/segmentsmodel.h"
#include "panels/segmentmodeldelegate.h"

#include <QAction>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QTableView>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

namespace skytrace {

SegmentsPanel::SegmentsPanel(Document *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_model(new SegmentsModel(this))
    , m_view(new QTableView(this))
{
    m_view->setObjectName(QStringLiteral("segmentsTable"));
    m_view->setModel(m_model);
    m_view->setItemDelegateForColumn(SegmentsModel::ModelColumn, new SegmentModelDelegate(this));
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed
        | QAbstractItemView::AnyKeyPressed);
    m_view->verticalHeader()->setDefaultSectionSize(m_view->fontMetrics().height() + 6);
    m_view->verticalHeader()->hide();
    m_view->horizontalHeader()->setStretchLastSection(true);

    auto *toolBar = new QToolBar(this);
    toolBar->setIconSize(QSize(16, 16));
    QAction *remove = toolBar->addAction(tr("Delete"));
    remove->setToolTip(tr("Delete the selected segment (its points are no longer filtered)"));
    QAction *merge = toolBar->addAction(tr("Merge with next"));

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(toolBar);
    layout->addWidget(m_view);

    m_model->setEditHandler([this](int row, const Segment &segment) {
        Segment candidate = segment;
        // Times must stay sorted and disjoint: check on a copy of the project before pushing.
        Project trial = m_document->project();
        trial.segments.at(std::size_t(row)) = candidate;
        if (trial.validateSegments())
            return false;
        m_document->undoStack()->push(
            new EditSegmentCommand(m_document, row, candidate, tr("Edit segment %1").arg(candidate.name)));
        return true;
    });

    connect(remove, &QAction::triggered, this, [this] {
        const int row = m_document->selection()->segment();
        if (row >= 0 && std::size_t(row) < m_document->project().segments.size())
            m_document->undoStack()->push(new RemoveSegmentCommand(m_document, row));
    });
    connect(merge, &QAction::triggered, this, [this] {
        const int row = m_document->selection()->segment();
        if (row >= 0 && std::size_t(row) + 1 < m_document->project().segments.size())
            m_document->undoStack()->push(new MergeSegmentsCommand(m_document, row));
    });
    connect(m_view->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
        [this](const QModelIndex &current) {
            const int row = current.isValid() ? current.row() : -1;
            m_document->selection()->setSegment(row);
            if (row >= 0 && std::size_t(row) < m_document->project().segments.size()) {
                const Segment &seg = m_document->project().segments[std::size_t(row)];
                m_document->selection()->setSpan(seg.startS, seg.endS);
            }
        });
    connect(document, &Document::segmentsChanged, this, &SegmentsPanel::syncFromDocument);
    connect(document, &Document::analysisUpdated, this, &SegmentsPanel::syncFromDocument);
    connect(document->selection(), &LinkedSelection::segmentChanged, this, &SegmentsPanel::selectCurrentRow);
}

void SegmentsPanel::syncFromDocument()
{
    const auto run = m_document->run();
    // The model shares the result of the run (aliasing shared_ptr): no copy per rerun.
    std::shared_ptr<const AnalysisResult> result
        = run ? std::shared_ptr<const AnalysisResult>(run, &run->result) : nullptr;
    const int rowsBefore = m_model->rowCount();
    m_model->setAnalysis(m_document->project().segments, std::move(result));
    if (rowsBefore != m_model->rowCount())
        m_view->resizeColumnsToContents();
    selectCurrentRow();
}

void SegmentsPanel::selectCurrentRow()
{
    const int row = m_document->selection()->segment();
    if (row < 0 || row >= m_model->rowCount() || m_view->currentIndex().row() == row)
        return;
    m_view->selectRow(row);
}

} // namespace skytrace
