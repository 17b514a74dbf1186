#include "panels/glitchespanel.h"

#include "document/document.h"

#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace skytrace {

GlitchesPanel::GlitchesPanel(Document *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_table(new QTableWidget(this))
    , m_summary(new QLabel(this))
{
    m_table->setObjectName(QStringLiteral("glitchesTable"));
    m_table->setColumnCount(5);
    m_table->setHorizontalHeaderLabels({ tr("k"), tr("t [s]"), tr("RF error [m]"), tr("NIS"), tr("Why") });
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_table->horizontalHeader()->setStretchLastSection(true);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_summary);
    layout->addWidget(m_table);

    connect(document, &Document::analysisUpdated, this, &GlitchesPanel::rebuild);
    connect(m_table, &QTableWidget::itemSelectionChanged, this, [this] {
        const auto rows = m_table->selectionModel()->selectedRows();
        if (rows.isEmpty())
            return;
        const int point = m_table->item(rows.first().row(), 0)->data(Qt::UserRole).toInt();
        m_document->selection()->centreOn(point);
    });
}

void GlitchesPanel::rebuild()
{
    const auto run = m_document->run();
    const QSignalBlocker blocker(m_table);
    m_table->setRowCount(0);
    if (!run)
        return;
    const auto &points = run->result.points;
    int row = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const PointResult &p = points[i];
        if (p.clean && !p.gated && !p.outlierRaw)
            continue;
        m_table->insertRow(row);
        auto *k = new QTableWidgetItem(QString::number(p.k));
        k->setData(Qt::UserRole, int(i));
        m_table->setItem(row, 0, k);
        m_table->setItem(row, 1, new QTableWidgetItem(QString::number(p.tS, 'f', 1)));
        m_table->setItem(row, 2, new QTableWidgetItem(QString::number(p.rfError, 'f', 1)));
        m_table->setItem(row, 3,
            new QTableWidgetItem(std::isnan(p.nisRaw) ? QString() : QString::number(p.nisRaw, 'f', 1)));
        QStringList why;
        if (!p.clean)
            why << tr("over %1 m").arg(run->result.maxErrorM);
        if (p.gated)
            why << tr("gated");
        if (p.outlierRaw)
            why << tr("NIS outlier (raw run)");
        m_table->setItem(row, 4, new QTableWidgetItem(why.join(QStringLiteral(", "))));
        ++row;
    }
    m_summary->setText(tr("%n point(s) over the max error, gated or NIS outliers", nullptr, row));
}

} // namespace skytrace
