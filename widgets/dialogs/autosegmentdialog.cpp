#include "dialogs/autosegmentdialog.h"

#include "analysis/autosegmenter.h"
#include "analysis/rfsegmenter.h"
#include "document/backgroundwork.h"
#include "document/document.h"
#include "document/replacesegmentscommand.h"
#include "plots/plotdecimation.h"
#include "plots/qcpinclude.h"
#include "plots/speedplot.h"
#include "util/progress.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace skytrace {

// What one background job proposes, with the preview's analysis and the numbers the summary shows.
struct AutoSegmentProposal
{
    std::shared_ptr<const AnalysisRun> current; // the run it was computed from
    std::vector<Segment> segments;
    AnalysisResult preview; // the current run's data analysed with the proposal
    bool fromRf = false;
    int outliers = 0;
    double rSigmaM = 0.0;
    SegmentationAgreement agreement;
    // The minimum duration used when the dialog's (asked) was too short for `points` clean
    // estimates (else 0).
    double raisedMinDurationS = 0.0;
    double askedMinDurationS = 0.0;
    int points = 0;
};

namespace {

struct ProposalRequest
{
    std::shared_ptr<const AnalysisRun> current;
    AutoSegmentSettings truth;
    bool fromRf = false;
    RfSegmentSettings rf;
    double raisedMinDurationS = 0.0; // see AutoSegmentProposal
    double askedMinDurationS = 0.0;
    int points = 0;
};

// The job: a function of its inputs (null when cancelled).
std::shared_ptr<const AutoSegmentProposal> computeProposal(
    const ProposalRequest &request, ProgressReporter *progress)
{
    auto out = std::make_shared<AutoSegmentProposal>();
    const AnalysisRun &current = *request.current;
    out->current = request.current;
    out->fromRf = request.fromRf;
    out->raisedMinDurationS = request.raisedMinDurationS;
    out->askedMinDurationS = request.askedMinDurationS;
    out->points = request.points;
    AutoSegmentSearch search;
    search.progress = progress;
    const auto fromTruth = [&] {
        return autoSegment(
            current.data->truthT, current.data->truthX, current.data->truthY, request.truth, search);
    };
    if (request.fromRf) {
        const RfSegmentation found = autoSegmentFromRf(rfMeasurements(*current.data), request.rf);
        out->segments = found.segments;
        for (char o : found.outlier)
            out->outliers += o;
        out->rSigmaM = std::sqrt(0.5 * (found.r.rx + found.r.ry));
        const std::vector<Segment> truth = fromTruth();
        if (ProgressReporter::isCancelled(progress))
            return nullptr;
        out->agreement = compareSegmentations(truth, out->segments, 3.0);
    } else {
        out->segments = fromTruth();
    }
    if (ProgressReporter::isCancelled(progress))
        return nullptr;
    Project project = current.project;
    project.segments = out->segments;
    out->preview = analyze(*current.data, project);
    return out;
}

} // namespace

AutoSegmentDialog::AutoSegmentDialog(Document *document, QWidget *parent)
    : QDialog(parent)
    , m_document(document)
    , m_source(new QComboBox(this))
    , m_penalty(new QDoubleSpinBox(this))
    , m_hysteresis(new QDoubleSpinBox(this))
    , m_smoothing(new QDoubleSpinBox(this))
    , m_form(new QFormLayout)
    , m_truthMinDurationS(document->project().segmentation.settings.minDurationS)
    , m_rfMinDurationS(document->project().segmentation.rf.minDurationS)
    , m_minDuration(new QDoubleSpinBox(this))
    , m_table(new QTableWidget(this))
    , m_summary(new QLabel(this))
    , m_preview(new QCustomPlot(this))
{
    setWindowTitle(tr("Segment Automatically"));
    const AutoSegmentSettings defaults = document->project().segmentation.settings;
    const RfSegmentSettings rfDefaults = document->project().segmentation.rf;
    m_source->setObjectName(QStringLiteral("source"));
    m_source->addItem(tr("Truth track (the UAV's GPS log)"));
    m_source->addItem(tr("RF estimates only (no truth: the field case)"));
    m_source->setToolTip(
        tr("What the segmentation reads: the 10 Hz truth, or only the RF estimates through the "
           "IMM's mode probabilities"));
    if (document->project().segmentation.source == SegmentationSource::Rf)
        m_source->setCurrentIndex(1);
    m_hysteresis->setObjectName(QStringLiteral("hysteresis"));
    m_hysteresis->setRange(0.0, 1.0);
    m_hysteresis->setDecimals(2);
    m_hysteresis->setSingleStep(0.05);
    m_hysteresis->setValue(rfDefaults.hysteresis);
    m_hysteresis->setToolTip(
        tr("Another mode takes over only when its smoothed probability leads the current "
           "mode's by this much: larger values give fewer segments"));
    m_smoothing->setObjectName(QStringLiteral("smoothing"));
    m_smoothing->setRange(0.0, 120.0);
    m_smoothing->setDecimals(1);
    m_smoothing->setSuffix(QStringLiteral(" s"));
    m_smoothing->setValue(rfDefaults.smoothingS);
    m_smoothing->setToolTip(tr("Width of the moving average over the mode probabilities"));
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
    m_minDuration->setValue(fromRf() ? m_rfMinDurationS : m_truthMinDurationS);
    m_minDuration->setToolTip(tr("No proposed segment is shorter (gaps in the truth excepted); raised "
                                 "where the RF estimates are too sparse for a segment to be tuned"));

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

    m_form->addRow(tr("Source"), m_source);
    m_form->addRow(tr("Penalty"), m_penalty);
    m_form->addRow(tr("Hysteresis"), m_hysteresis);
    m_form->addRow(tr("Smoothing"), m_smoothing);
    m_form->addRow(tr("Minimum duration"), m_minDuration);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_apply = buttons->button(QDialogButtonBox::Ok);
    m_apply->setText(tr("Apply Segmentation"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(m_form);
    layout->addWidget(m_preview, 1);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_summary);
    layout->addWidget(buttons);
    resize(760, 640);

    connect(m_penalty, &QDoubleSpinBox::valueChanged, this, &AutoSegmentDialog::propose);
    connect(m_hysteresis, &QDoubleSpinBox::valueChanged, this, &AutoSegmentDialog::propose);
    connect(m_smoothing, &QDoubleSpinBox::valueChanged, this, &AutoSegmentDialog::propose);
    connect(m_minDuration, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        (fromRf() ? m_rfMinDurationS : m_truthMinDurationS) = v;
        propose();
    });
    connect(m_source, &QComboBox::currentIndexChanged, this, &AutoSegmentDialog::sourceChanged);
    m_watcher = new QFutureWatcher<std::shared_ptr<const AutoSegmentProposal>>(this);
    connect(m_watcher, &QFutureWatcherBase::finished, this, [this] {
        const std::shared_ptr<const AutoSegmentProposal> done = m_watcher->result();
        m_progress.reset();
        m_busy = false;
        if (m_restart) { // settings changed meanwhile: this one is stale
            startProposal();
            return;
        }
        if (done)
            showProposal(*done);
    });
    sourceChanged();
}

AutoSegmentDialog::~AutoSegmentDialog()
{
    if (m_progress)
        m_progress->cancel();
    if (m_watcher->isRunning())
        m_watcher->waitForFinished();
}

bool AutoSegmentDialog::isProposing() const { return m_busy; }

bool AutoSegmentDialog::fromRf() const { return m_source->currentIndex() == 1; }

// Each source keeps its own minimum duration (3 s suits the 10 Hz truth, 5 s the 1 Hz estimates)
// and shows only its own controls.
void AutoSegmentDialog::sourceChanged()
{
    const bool rf = fromRf();
    m_form->setRowVisible(m_penalty, !rf);
    m_form->setRowVisible(m_hysteresis, rf);
    m_form->setRowVisible(m_smoothing, rf);
    {
        const QSignalBlocker blocker(m_minDuration);
        m_minDuration->setValue(rf ? m_rfMinDurationS : m_truthMinDurationS);
    }
    propose();
}

void AutoSegmentDialog::propose()
{
    if (m_busy) {
        // The running job is for settings that are gone: stopped at its next poll, then restarted.
        m_restart = true;
        if (m_progress)
            m_progress->cancel();
        return;
    }
    startProposal();
}

void AutoSegmentDialog::startProposal()
{
    m_restart = false;
    const std::shared_ptr<const AnalysisRun> current = m_document->run();
    if (!current) {
        m_proposal.clear();
        m_table->setRowCount(0);
        m_summary->setText(tr("Open an experiment first."));
        m_apply->setEnabled(false);
        emit proposalReady();
        return;
    }
    ProposalRequest request;
    request.current = current;
    request.truth = m_document->project().segmentation.settings;
    request.truth.penalty = m_penalty->value();
    request.truth.minDurationS = m_truthMinDurationS;
    request.fromRf = fromRf();
    request.rf = m_document->project().segmentation.rf;
    request.rf.hysteresis = m_hysteresis->value();
    request.rf.smoothingS = m_smoothing->value();
    request.rf.minDurationS = m_rfMinDurationS;
    // Never segments too short to tune (issue #28): at least the time the clean estimates take to
    // give what tuning needs, as the project's own automatic segmentation does.
    request.points = minimumAutoSegmentPoints(current->project);
    SegmentationSettings asked;
    asked.settings = request.truth;
    asked.rf = request.rf;
    const SegmentationSettings raised
        = withMinimumPoints(asked, *current->data, current->project.maxErrorM, request.points);
    request.truth = raised.settings;
    request.rf = raised.rf;
    request.askedMinDurationS = request.fromRf ? asked.rf.minDurationS : asked.settings.minDurationS;
    const double used = request.fromRf ? raised.rf.minDurationS : raised.settings.minDurationS;
    if (used > request.askedMinDurationS)
        request.raisedMinDurationS = used;
    m_apply->setEnabled(false);
    m_summary->setText(tr("Proposing segments…"));
    m_busy = true;
    m_progress = std::make_shared<ProgressReporter>();
    m_watcher->setFuture(QtConcurrent::run(backgroundPool(),
        [request, progress = m_progress] { return computeProposal(request, progress.get()); }));
}

void AutoSegmentDialog::showProposal(const AutoSegmentProposal &found)
{
    m_proposal = found.segments;
    m_table->setRowCount(0);
    const std::shared_ptr<const AnalysisRun> &current = found.current;
    QString agreement;
    if (found.raisedMinDurationS > 0.0)
        agreement += tr(" Minimum duration %1 s, not %2 s: the time in which the RF estimates give "
                        "%3, the fewest a segment is tuned on.")
                         .arg(found.raisedMinDurationS, 0, 'f', 1)
                         .arg(found.askedMinDurationS, 0, 'f', 1)
                         .arg(found.points);
    if (found.fromRf)
        agreement
            += tr(" %n estimate(s) screened out as glitches; R estimated at (%1 m)². Against the "
                  "truth-based proposal: %2 % of its boundaries within 3 s, the same model %3 % of the time.",
                nullptr, found.outliers)
                   .arg(found.rSigmaM, 0, 'f', 1)
                   .arg(100.0 * found.agreement.boundaryRecall, 0, 'f', 0)
                   .arg(100.0 * found.agreement.labelAgreement, 0, 'f', 0);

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
    preview.result = found.preview;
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
                               mean(current->result.run(Estimator::EkfClean).stats))
        + agreement);
    m_apply->setEnabled(!m_proposal.empty());
    emit proposalReady();
}

bool AutoSegmentDialog::apply()
{
    if (m_proposal.empty() || isProposing())
        return false;
    m_document->undoStack()->push(new ReplaceSegmentsCommand(m_document, m_proposal,
        tr("Segment automatically (%n segment(s))", nullptr, int(m_proposal.size()))));
    return true;
}

} // namespace skytrace
