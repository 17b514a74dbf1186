#include "panels/statisticspanel.h"

#include "document/document.h"
#include "export/tableexport.h"
#include "panels/lowervaluedelegate.h"
#include "tablemodels/statisticsmodel.h"

#include <QAction>
#include <QClipboard>
#include <QGuiApplication>
#include <QHeaderView>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>

namespace skytrace {

StatisticsPanel::StatisticsPanel(Document *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_model(new StatisticsModel(this))
    , m_view(new QTableView(this))
{
    m_view->setObjectName(QStringLiteral("statisticsTable"));
    m_view->setModel(m_model);
    m_view->setItemDelegate(new LowerValueDelegate(this));
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->verticalHeader()->hide();
    m_view->verticalHeader()->setDefaultSectionSize(m_view->fontMetrics().height() + 6);

    auto *toolBar = new QToolBar(this);
    QAction *latex = toolBar->addAction(tr("Copy as LaTeX"));
    QAction *markdown = toolBar->addAction(tr("Copy as Markdown"));
    connect(latex, &QAction::triggered, this, [this] {
        if (const auto run = m_document->run())
            QGuiApplication::clipboard()->setText(QString::fromUtf8(segmentsLatex(run->result)));
    });
    connect(markdown, &QAction::triggered, this, [this] {
        if (const auto run = m_document->run())
            QGuiApplication::clipboard()->setText(QString::fromUtf8(segmentsMarkdown(run->result)));
    });

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(toolBar);
    layout->addWidget(m_view);

    connect(document, &Document::analysisUpdated, this, [this] {
        const auto run = m_document->run();
        const int rowsBefore = m_model->rowCount();
        m_model->setResult(run ? std::shared_ptr<const AnalysisResult>(run, &run->result) : nullptr);
        if (rowsBefore != m_model->rowCount())
            m_view->resizeColumnsToContents();
    });
    connect(m_view, &QTableView::clicked, this, [this](const QModelIndex &index) {
        const int segment = index.data(StatisticsModel::SegmentIndexRole).toInt();
        if (segment >= 0)
            m_document->selection()->setSegment(segment);
    });
}

} // namespace skytrace
