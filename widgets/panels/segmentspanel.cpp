#include "panels/segmentspanel.h"

#include "document/document.h"
#include "document/editsegmentcommand.h"
#include "document/mergesegmentscommand.h"
#include "document/removesegmentcommand.h"
#include "document/renumbersegmentscommand.h"
#include "panels/segmentmodeldelegate.h"
#include "tablemodels/segmentsmodel.h"

#include <QAction>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QKeyEvent>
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
    // A double-click or F2 renames or edits; a stray letter does not (Delete deletes, Escape
    // clears the selection: see eventFilter()).
    m_view->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_view->installEventFilter(this);
    m_view->verticalHeader()->setDefaultSectionSize(m_view->fontMetrics().height() + 6);
    m_view->verticalHeader()->hide();
    m_view->horizontalHeader()->setStretchLastSection(true);

    auto *toolBar = new QToolBar(this);
    toolBar->setIconSize(QSize(16, 16));
    QAction *remove = toolBar->addAction(tr("Delete"));
    remove->setToolTip(tr("Delete the selected segment (its points are no longer filtered) · Delete key"));
    QAction *merge = toolBar->addAction(tr("Merge with next"));
    m_renumber = toolBar->addAction(tr("Renumber"));
    m_renumber->setToolTip(tr("Rename S… segments to S1, S2, … in time order (named ones such as "
                              "\"take-off\" stay as they are)"));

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

    connect(remove, &QAction::triggered, this, &SegmentsPanel::deleteCurrent);
    connect(m_renumber, &QAction::triggered, this,
        [this] { m_document->undoStack()->push(new RenumberSegmentsCommand(m_document)); });
    connect(merge, &QAction::triggered, this, [this] {
        const int row = m_document->selection()->segment();
        if (row >= 0 && std::size_t(row) + 1 < m_document->project().segments.size())
            m_document->undoStack()->push(new MergeSegmentsCommand(m_document, row));
    });
    connect(m_view->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
        [this](const QModelIndex &current) {
            if (m_syncing)
                return; // the row follows the selection, not the other way round
            // The row's segment as the table shows it (its identity, not its row number).
            const int row = current.isValid() ? current.row() : -1;
            const auto &segments = m_model->segments();
            if (row < 0 || std::size_t(row) >= segments.size()) {
                m_document->selection()->setSegmentId(0);
                return;
            }
            m_document->selection()->setSegmentId(segments[std::size_t(row)].id);
            m_document->selection()->setSpan(
                segments[std::size_t(row)].startS, segments[std::size_t(row)].endS);
        });
    connect(document, &Document::segmentsChanged, this, &SegmentsPanel::syncFromDocument);
    connect(document, &Document::analysisUpdated, this, &SegmentsPanel::syncFromDocument);
    connect(document->selection(), &LinkedSelection::segmentChanged, this, &SegmentsPanel::selectCurrentRow);
    syncFromDocument();
}

void SegmentsPanel::deleteCurrent()
{
    const int row = m_document->selection()->segment();
    if (row >= 0 && std::size_t(row) < m_document->project().segments.size())
        m_document->undoStack()->push(new RemoveSegmentCommand(m_document, row));
}

bool SegmentsPanel::eventFilter(QObject *watched, QEvent *event)
{
    // While a cell is edited its editor has the keys; these reach the table only outside editing.
    if (watched == m_view && event->type() == QEvent::KeyPress) {
        const auto *key = static_cast<QKeyEvent *>(event);
        if (key->modifiers() == Qt::NoModifier && key->key() == Qt::Key_Delete) {
            deleteCurrent();
            return true;
        }
        if (key->modifiers() == Qt::NoModifier && key->key() == Qt::Key_Escape) {
            m_document->selection()->setSegmentId(0);
            m_document->selection()->clearSpan();
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

void SegmentsPanel::syncFromDocument()
{
    setEnabled(m_document->hasProject()); // nothing to edit without an experiment
    const auto run = m_document->run();
    // The model shares the result of the run (aliasing shared_ptr): no copy per rerun.
    std::shared_ptr<const AnalysisResult> result
        = run ? std::shared_ptr<const AnalysisResult>(run, &run->result) : nullptr;
    const int rowsBefore = m_model->rowCount();
    m_model->setAnalysis(m_document->project().segments, std::move(result));
    // (QTableView::sizeHintForColumn is protected; the base class's is the same virtual.)
    const QAbstractItemView *view = m_view;
    QHeaderView *header = m_view->horizontalHeader();
    const int last = m_model->columnCount() - 1;
    if (rowsBefore != m_model->rowCount())
        m_view->resizeColumnsToContents(); // every row (the header's precision)
    // After an edit or a rerun a column whose contents grew (a longer name, more digits) widens to
    // them instead of eliding to "…"; columns never shrink here, so a column the user made wider
    // stays. Only the rows in view are measured: over all of them this was ~10 ms a rerun on a
    // one-hour flight (bench_gui_latency), and a row scrolled into view is checked on the next rerun.
    const int precision = header->resizeContentsPrecision();
    header->setResizeContentsPrecision(0);
    for (int c = 0; c < last; ++c)
        if (!m_view->isColumnHidden(c))
            if (const int hint = view->sizeHintForColumn(c); hint > m_view->columnWidth(c))
                m_view->setColumnWidth(c, hint);
    // The last column (r) stretches to the table's edge while its contents fit there; when they do
    // not, it takes their width and the table scrolls sideways rather than eliding the values.
    if (last >= 0) {
        int others = 0;
        for (int c = 0; c < last; ++c)
            others += m_view->isColumnHidden(c) ? 0 : m_view->columnWidth(c);
        const int hint = view->sizeHintForColumn(last);
        const bool fits = hint <= m_view->viewport()->width() - others;
        header->setStretchLastSection(fits);
        if (!fits && hint > m_view->columnWidth(last))
            m_view->setColumnWidth(last, hint);
    }
    header->setResizeContentsPrecision(precision);
    m_renumber->setEnabled(RenumberSegmentsCommand::changesAnything(m_model->segments()));
    selectCurrentRow();
}

void SegmentsPanel::selectCurrentRow()
{
    // The row of the selected segment's identity in the rows the table shows now.
    const quint64 id = m_document->selection()->segmentId();
    const auto &segments = m_model->segments();
    const auto it
        = std::find_if(segments.begin(), segments.end(), [id](const Segment &s) { return s.id == id; });
    const int row = id != 0 && it != segments.end() ? int(it - segments.begin()) : -1;
    if (m_view->currentIndex().row() == row && (row < 0 || m_view->selectionModel()->isRowSelected(row)))
        return;
    m_syncing = true;
    if (row < 0) {
        m_view->selectionModel()->clear();
    } else {
        m_view->selectRow(row);
    }
    m_syncing = false;
}

} // namespace skytrace
