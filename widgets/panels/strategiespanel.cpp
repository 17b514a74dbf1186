#include "panels/strategiespanel.h"

#include "analysis/strategies.h"
#include "document/backgroundwork.h"
#include "document/document.h"

#include <QDateTime>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <limits>

namespace skytrace {

StrategiesPanel::StrategiesPanel(Document *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_table(new QTableWidget(this))
    , m_compare(new QPushButton(tr("Compare"), this))
    , m_summary(new QLabel(this))
{
    m_table->setObjectName(QStringLiteral("strategiesTable"));
    m_table->setColumnCount(8);
    // The numbers first: at laptop size the panel shows the strategy and its errors without scrolling.
    m_table->setHorizontalHeaderLabels({ tr("Strategy"), tr("Mean [m]"), tr("p90 [m]"), tr("Max [m]"),
        tr("Glitch precision"), tr("Glitch recall"), tr("Segments"), tr("Uses the truth for") });
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_compare->setObjectName(QStringLiteral("compareStrategies"));
    m_compare->setToolTip(
        tr("Rerun the analysis with each strategy and compare them over the points they all "
           "estimate"));
    m_summary->setObjectName(QStringLiteral("strategiesSummary"));
    m_summary->setWordWrap(true);
    m_summary->setText(tr("Compare the paper's method with the alternatives over the same points."));

    auto *top = new QHBoxLayout;
    top->addWidget(m_summary, 1);
    top->addWidget(m_compare);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(top);
    layout->addWidget(m_table);

    connect(m_compare, &QPushButton::clicked, this, &StrategiesPanel::compare);
    connect(&m_watcher, &QFutureWatcherBase::finished, this, [this] {
        const StrategyComparison comparison = m_watcher.result();
        m_comparing = false;
        m_compare->setEnabled(true);
        if (!m_dropResult)
            showComparison(comparison, QDateTime::currentMSecsSinceEpoch() - m_startedMs);
        m_dropResult = false;
        emit comparisonFinished();
    });
    connect(document, &Document::projectChanged, this, &StrategiesPanel::markStale);
    connect(document, &Document::projectReplaced, this, [this] {
        m_dropResult = m_comparing; // a comparison still running is of the previous experiment
        m_table->setRowCount(0);
        m_shown = false;
        m_summary->setText(tr("Compare the paper's method with the alternatives over the same points."));
    });
}

StrategiesPanel::~StrategiesPanel()
{
    m_watcher.disconnect(this);
    if (m_comparing)
        m_watcher.waitForFinished();
}

bool StrategiesPanel::compare()
{
    const std::shared_ptr<const AnalysisRun> run = m_document->run();
    if (!run || !run->data || !run->project.hasEstimates()) {
        m_summary->setText(tr("Open an experiment with RF estimates first."));
        return false;
    }
    if (m_comparing)
        return false;
    m_comparing = true;
    m_dropResult = false;
    m_compare->setEnabled(false);
    m_editedSince = false;
    m_summary->setText(tr("Comparing the strategies…"));
    m_startedMs = QDateTime::currentMSecsSinceEpoch();
    // The run is immutable and shared: the job reads it while the user goes on editing.
    m_watcher.setFuture(
        QtConcurrent::run(backgroundPool(), [run] { return compareStrategies(*run->data, run->project); }));
    return true;
}

void StrategiesPanel::showComparison(const StrategyComparison &c, qint64 ms)
{
    m_table->setRowCount(int(c.rows.size()));
    double best = std::numeric_limits<double>::infinity();
    for (const StrategyRow &row : c.rows)
        if (row.stats.n > 0)
            best = std::min(best, row.stats.mean);
    const auto number = [](double v, int decimals) { return QString::number(v, 'f', decimals); };
    const auto percent = [](const std::optional<double> &v) {
        return v ? QStringLiteral("%1 %").arg(100.0 * *v, 0, 'f', 1) : QString();
    };
    for (int r = 0; r < int(c.rows.size()); ++r) {
        const StrategyRow &row = c.rows[std::size_t(r)];
        const bool ok = row.stats.n > 0 && row.problem.isEmpty();
        const QStringList cells { strategyLabel(row.strategy),
            ok ? number(row.stats.mean, 2) : QStringLiteral("–"),
            ok ? number(row.stats.p90, 2) : QStringLiteral("–"),
            ok ? number(row.stats.max, 2) : QStringLiteral("–"), percent(row.glitchPrecision),
            percent(row.glitchRecall), QString::number(row.segments), strategyTruthUse(row.strategy) };
        for (int col = 0; col < cells.size(); ++col) {
            auto *item = new QTableWidgetItem(cells[col]);
            if (col >= 1 && col <= 6)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            if (col == 1 && ok && row.stats.mean == best) {
                QFont bold = item->font();
                bold.setBold(true);
                item->setFont(bold);
            }
            if (!row.problem.isEmpty())
                item->setToolTip(row.problem);
            m_table->setItem(r, col, item);
        }
    }
    m_table->resizeColumnsToContents();
    m_shown = true;
    m_summary->setText(tr("Over the %1 of %2 paired points that every strategy estimates; glitches: RF error "
                          "over %3 m (%4). Computed in %5 ms.")
                           .arg(c.common)
                           .arg(c.paired)
                           .arg(c.maxErrorM, 0, 'g', 6)
                           .arg(c.glitches)
                           .arg(ms));
    if (m_editedSince)
        markStale();
}

void StrategiesPanel::markStale()
{
    if (m_comparing)
        m_editedSince = true;
    if (m_shown && !m_summary->text().startsWith(QLatin1String("⚠")))
        m_summary->setText(QStringLiteral("⚠ ")
            + tr("The experiment changed since this comparison: Compare again to update it."));
}

} // namespace skytrace
