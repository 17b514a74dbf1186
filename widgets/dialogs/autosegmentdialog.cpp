#include "dialogs/autosegmentdialog.h"

#include "analysis/autosegmenter.h"
#include "document/document.h"
#include "document/replacesegmentscommand.h"
#include "plots/plotdecimation.h"
#include "plots/qcpinclude.h"
#include "plots/speedplot.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>

namespace skytrace {

AutoSegmentDialog::AutoSegmentDialog(Document *document, QWidget *parent)
    : QDialog(parent)
    , m_document(document)
    , m_penalty(new QDoubleSpinBox(this))
    , m_minDuration(new QDoubleSpinBox(this))
    , m_table(new QTableWidget(this))
    , m_summary(new QLabel(this))
    , m_preview(new QCustomPlot(this))
{
    setWindowTitle(tr("Segment Automatically"));
    const AutoSegmentSettings defaults = document->project().segmentation.settings;
    m_penalty->setObjectName(QStringLiteral("penalty"));
    m_penalty->setRange(0.05, 100.0);
    m_penalty->setDecimals(2);
    m_penalty->setSingleStep(0.25);
    m_penalty->setValue(defaults.penalty);
    m_penalty->setToolTip(tr("Multiplier of the BIC-like penalty per segment: larger values give fewer "
                             "segments"));
    m_minDuration->setObjectName(QStringLiteral("minDuration"));
    m_minDuration->setRange(0.5, 600.0);
    m_minDuration->setDecimals(1);
    m_minDuration->setSuffix(QStringLiteral(" s"));
    m_minDuration->setValue(defaults.minDurationS);
    m_minDuration->setToolTip(tr("No proposed segment is shorter (gaps in the truth excepted)"));

    m_table->setObjectName(QStringLiteral("proposal"));
    m_table->setColumnCount(5);
    m_table->setHorizontalHeaderLabels(
        { tr("Name"), tr("Start (s)"), tr("End (s)"), tr("Duration (s)"), tr("Model") });
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_summary->setObjectName(QStringLiteral("summary"));
    m_summary->setWordWrap(true);
    m_preview->setObjectName(QStringLiteral("preview"));
    m_preview->setMinimumHeight(180);

    auto *form = new QFormLayout;
    form->addRow(tr("Penalty"), m_penalty);
    form->addRow(tr("Minimum duration"), m_minDuration);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Apply Segmentation"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_preview, 1);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_summary);
    layout->addWidget(buttons);
    resize(760, 640);

    connect(m_penalty, &QDoubleSpinBox::valueChanged, this, &AutoSegmentDialog::propose);
    connect(m_minDuration, &QDoubleSpinBox::valueChanged, this, &AutoSegmentDialog::propose);
    propose();
}

void AutoSegmentDialog::propose()
{
    m_proposal.clear();
    m_table->setRowCount(0);
    const std::shared_ptr<const AnalysisRun> current = m_document->run();
    if (!current) {
        m_summary->setText(tr("Open an experiment first."));
        return;
    }
    AutoSegmentSettings settings = m_document->project().segmentation.settings;
    settings.penalty = m_penalty->value();
    settings.minDurationS = m_minDuration->value();
    m_proposal = autoSegment(current->data->truthT, current->data->truthX, current->data->truthY, settings);

    m_table->setRowCount(int(m_proposal.size()));
    int excluded = 0;
    for (int row = 0; row < int(m_proposal.size()); ++row) {
        const Segment &s = m_proposal[std::size_t(row)];
        excluded += s.model == SegmentModel::Excluded ? 1 : 0;
        const QStringList cells { s.name, QString::number(s.startS, 'f', 1), QString::number(s.endS, 'f', 1),
            QString::number(s.endS - s.startS, 'f', 1), segmentModelName(s.model) };
        for (int c = 0; c < cells.size(); ++c)
            m_table->setItem(row, c, new QTableWidgetItem(cells[c]));
    }

    // The preview: the proposal analysed like the document's segmentation, drawn like the timeline.
    AnalysisRun preview = *current;
    preview.project.segments = m_proposal;
    preview.result = analyze(*preview.data, preview.project);
    SpeedPlotOptions options;
    options.showAnnotations = false;
    options.showImm = false;
    // Not zoomable; twice the screen resolution, as the dialog may grow after this build.
    options.resolution = 2 * screenDecimationResolution(m_preview);
    buildSpeedPlot(m_preview, preview, PlotStyle::screen(), options);
    m_preview->replot();

    const auto mean = [](const ErrorStatistics &s) {
        return s.n > 0 ? QString::number(s.mean, 'f', 2) : QStringLiteral("–");
    };
    m_summary->setText(tr("%n segment(s), %1 of them excluded. EKF clean mean error: %2 m with this "
                          "segmentation, %3 m with the current one.",
        nullptr, int(m_proposal.size()))
                           .arg(excluded)
                           .arg(mean(preview.result.run(Estimator::EkfClean).stats),
                               mean(current->result.run(Estimator::EkfClean).stats)));
}

bool AutoSegmentDialog::apply()
{
    if (m_proposal.empty())
        return false;
    m_document->undoStack()->push(new ReplaceSegmentsCommand(m_document, m_proposal,
        tr("Segment automatically (%n segment(s))", nullptr, int(m_proposal.size()))));
    return true;
}

} // namespace skytrace
