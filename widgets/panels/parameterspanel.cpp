#include "panels/parameterspanel.h"

#include "analysis/analysis.h"
#include "analysis/offsetestimator.h"
#include "analysis/tuning.h"
#include "document/backgroundwork.h"
#include "document/document.h"
#include "document/editsegmentcommand.h"
#include "document/replacesegmentscommand.h"
#include "document/tunejob.h"
#include "document/valuecommands.h"
#include "panels/displaynames.h"
#include "panels/logspinbox.h"
#include "panels/rangenotice.h"
#include "tracking/modelregistry.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStringList>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <iterator>

namespace skytrace {

namespace {

// Merge keys of the project-wide settings (per command type).
enum SettingKey
{
    OffsetKey = 1
};

// The unit suffix of q.x / q.y (third = false) or of the model's third parameter, from the registry.
QString processNoiseUnit(SegmentModel model, NoiseConvention noise, bool third)
{
    const ModelInfo *info = modelInfo(model);
    if (!info)
        return {};
    const QString unit = third ? info->thirdUnit(noise) : info->qUnit(noise);
    return unit.isEmpty() ? QString() : QLatin1Char(' ') + unit;
}

// An empty field: no value at all (not the minimum, not "0"), and no unit either.
// QAbstractSpinBox::clear() would keep the suffix, and so would the spin box's validator on the
// line edit (it adds prefix and suffix back), so it is taken off while the text goes. The line
// edit's signals are blocked so that the box does not think the user typed.
void showNothing(QAbstractSpinBox *spin)
{
    if (auto *edit = spin->findChild<QLineEdit *>()) {
        const QSignalBlocker blocker(edit);
        const QValidator *validator = edit->validator();
        edit->setValidator(nullptr);
        edit->clear();
        edit->setValidator(validator);
        edit->setModified(false);
    }
}

// The field's tooltip: what it is, then its valid range with the unit (issue #11 item 13: typed
// values outside it are not accepted, and the user must be able to see why).
void describeField(QDoubleSpinBox *spin, const QString &what)
{
    const auto number = [](double v) { return QLocale().toString(v, 'g', 6); };
    spin->setToolTip(QCoreApplication::translate("ParametersPanel", "%1\nValid range: %2 to %3%4")
                         .arg(what, number(spin->minimum()), number(spin->maximum()), spin->suffix()));
}

// Why a segment was not tuned, worded for the user: too few points from the numbers, anything else
// (an invalid start, the optimiser) as the core says it.
QString notTunedReason(const SegmentTuning &fit)
{
    if (fit.tooFewPoints())
        return QCoreApplication::translate("ParametersPanel", "%1 clean points, %2 needed to fit %3 values")
            .arg(fit.points)
            .arg(minimumTuningPoints(fit.parameters))
            .arg(fit.parameters);
    return fit.problem;
}

// The filtered segments a tuning left alone, with their reasons ("S3: 10 clean points, 12 needed to
// fit 2 values; …"), the first few of them; empty when it tuned every filtered segment.
QString notTunedList(const std::vector<SegmentTuning> &fits, const std::vector<Segment> &segments)
{
    constexpr int kListed = 4;
    QStringList listed;
    int count = 0;
    for (const SegmentTuning &fit : fits) {
        if (fit.tuned() || !toMotionModel(segments[std::size_t(fit.segment)].model))
            continue; // tuned, or excluded (nothing to tune)
        if (++count <= kListed)
            listed << QCoreApplication::translate("ParametersPanel", "%1: %2")
                          .arg(segments[std::size_t(fit.segment)].name, notTunedReason(fit));
    }
    if (count > kListed)
        listed << QCoreApplication::translate("ParametersPanel", "%n more", nullptr, count - kListed);
    return listed.join(QStringLiteral("; "));
}

} // namespace

ParametersPanel::ParametersPanel(Document *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_segmentBox(new QGroupBox(tr("Segment"), this))
    , m_thirdLabel(new QLabel(this))
    , m_qFromData(new QCheckBox(tr("q from truth (default)"), this))
    , m_rFromData(new QCheckBox(tr("r from clean errors (default)"), this))
    , m_estimate(new QPushButton(tr("Estimate from truth"), this))
    , m_tuneObjective(new QComboBox(this))
    , m_tuneSegment(new QPushButton(tr("Tune this segment"), this))
    , m_tuneAll(new QPushButton(tr("Tune all"), this))
    , m_tuneProgress(new QProgressBar(this))
    , m_cancelTune(new QPushButton(tr("Cancel"), this))
    , m_maxError(new QDoubleSpinBox(this))
    , m_offset(new QDoubleSpinBox(this))
    , m_estimateOffset(new QPushButton(tr("Estimate"), this))
    , m_alignmentMode(new QComboBox(this))
    , m_gating(new QCheckBox(tr("NIS gating (χ², p = 0.99)"), this))
    , m_smoother(new QCheckBox(tr("RTS smoother"), this))
    , m_adaptiveR(new QCheckBox(tr("Adaptive R (innovations)"), this))
    , m_imm(new QCheckBox(tr("IMM over CV/CA/CT (whole flight)"), this))
    , m_noise(new QComboBox(this))
{
    const char *names[] = { "qx", "qy", "qThird", "rx", "ry" };
    for (int i = 0; i < 5; ++i) {
        m_spins[i] = new LogSpinBox(this);
        m_spins[i]->setObjectName(QString::fromLatin1(names[i]));
        m_spins[i]->setRange(i >= Rx ? 1e-2 : 1e-6, i >= Rx ? 1e6 : 1e4);
        connect(m_spins[i], &QDoubleSpinBox::valueChanged, this,
            [this, i](double value) { editField(Field(i), value); });
    }
    // The wheel edits only a field the user has clicked or tabbed into (the main window's
    // FieldKeyFilter ignores it over the others); scrolling the panel must not change parameters.
    for (QWidget *w : std::initializer_list<QWidget *> { m_spins[0], m_spins[1], m_spins[2], m_spins[3],
             m_spins[4], m_maxError, m_offset, m_alignmentMode, m_noise })
        w->setFocusPolicy(Qt::StrongFocus);
    m_spins[Rx]->setSuffix(QStringLiteral(" m²"));
    m_spins[Ry]->setSuffix(QStringLiteral(" m²"));

    // Each field with its inline message right under it (hidden until a typed value is refused).
    const auto addNotice = [this](QFormLayout *form, QDoubleSpinBox *spin, std::function<QString()> name) {
        auto *notice = new RangeNotice(spin, std::move(name), this);
        form->addRow(notice);
        connect(notice, &RangeNotice::refused, this, &ParametersPanel::message);
        m_notices.push_back(notice);
    };
    const auto fixedName = [](const QString &name) { return [name] { return name; }; };
    auto *segmentForm = new QFormLayout(m_segmentBox);
    segmentForm->addRow(tr("q x"), m_spins[Qx]);
    addNotice(segmentForm, m_spins[Qx], fixedName(tr("q x")));
    segmentForm->addRow(tr("q y"), m_spins[Qy]);
    addNotice(segmentForm, m_spins[Qy], fixedName(tr("q y")));
    segmentForm->addRow(m_thirdLabel, m_spins[Third]);
    addNotice(segmentForm, m_spins[Third], [this] { return m_thirdLabel->text(); });
    segmentForm->addRow(m_qFromData);
    segmentForm->addRow(tr("r x"), m_spins[Rx]);
    addNotice(segmentForm, m_spins[Rx], fixedName(tr("r x")));
    segmentForm->addRow(tr("r y"), m_spins[Ry]);
    addNotice(segmentForm, m_spins[Ry], fixedName(tr("r y")));
    segmentForm->addRow(m_rFromData);
    segmentForm->addRow(m_estimate);
    m_estimate->setToolTip(tr("Set q from the truth inside the segment and r from its clean RF errors "
                              "(DESIGN §6) as explicit values"));
    m_tuneObjective->setObjectName(QStringLiteral("tuneObjective"));
    m_tuneObjective->addItem(tr("against the truth"), int(TuningObjective::Oracle));
    m_tuneObjective->addItem(tr("by RF innovations (no truth)"), int(TuningObjective::InnovationLikelihood));
    m_tuneObjective->setToolTip(tr("What tuning minimises: the EKF clean run's mean error against the truth, "
                                   "or the negative log-likelihood of its innovations (docs/tuning.md)"));
    m_tuneSegment->setObjectName(QStringLiteral("tuneSegment"));
    m_tuneAll->setObjectName(QStringLiteral("tuneAll"));
    m_tuneSegment->setToolTip(
        tr("Fit q (against the truth) or q and r (by RF innovations) of this segment (NLopt BOBYQA, "
           "within 3 decades of the current values) and set them as explicit values; one undo step. "
           "A segment needs 2 + 5 clean points per fitted value (12 for CV's q, 22 with r)"));
    m_tuneAll->setToolTip(tr("Fit q (and r by RF innovations) of every filtered segment with enough "
                             "clean points; one undo step"));
    auto *tuneRow = new QHBoxLayout;
    tuneRow->addWidget(m_tuneSegment);
    tuneRow->addWidget(m_tuneAll);
    segmentForm->addRow(tr("Tune"), m_tuneObjective);
    segmentForm->addRow(tuneRow);
    // While tuning runs in the background: which segment, how many of how many, and Cancel.
    m_tuneProgress->setObjectName(QStringLiteral("tuneProgress"));
    m_cancelTune->setObjectName(QStringLiteral("cancelTune"));
    m_cancelTune->setToolTip(tr("Stop tuning after the segment being fitted; nothing is changed"));
    auto *progressRow = new QHBoxLayout;
    progressRow->addWidget(m_tuneProgress, 1);
    progressRow->addWidget(m_cancelTune);
    m_tuneProgress->setVisible(false);
    m_cancelTune->setVisible(false);
    segmentForm->addRow(progressRow);

    auto *analysisBox = new QGroupBox(tr("Analysis"), this);
    auto *analysisForm = new QFormLayout(analysisBox);
    m_maxError->setObjectName(QStringLiteral("maxError"));
    m_maxError->setRange(1.0, 10000.0);
    m_maxError->setDecimals(1);
    m_maxError->setSuffix(QStringLiteral(" m"));
    m_maxError->setKeyboardTracking(false);
    describeField(m_maxError, tr("RF errors above this are glitches: not in the clean set"));
    m_offset->setObjectName(QStringLiteral("offset"));
    m_offset->setRange(-3600.0, 3600.0);
    m_offset->setDecimals(3);
    m_offset->setSingleStep(0.1);
    m_offset->setSuffix(QStringLiteral(" s"));
    m_offset->setKeyboardTracking(false);
    describeField(m_offset, tr("Added to every estimate time before pairing with the truth"));
    m_alignmentMode->setObjectName(QStringLiteral("pairing"));
    m_noise->setObjectName(QStringLiteral("noise"));
    for (AlignmentMode mode : { AlignmentMode::Exact, AlignmentMode::Nearest, AlignmentMode::Interpolate })
        m_alignmentMode->addItem(alignmentModeTitle(mode), int(mode));
    for (NoiseConvention n : { NoiseConvention::Continuous, NoiseConvention::Discrete })
        m_noise->addItem(noiseConventionTitle(n), int(n));
    analysisForm->addRow(tr("Max error"), m_maxError);
    addNotice(analysisForm, m_maxError, fixedName(tr("Max error")));
    m_estimateOffset->setObjectName(QStringLiteral("estimateOffset"));
    m_estimateOffset->setToolTip(tr("Find the offset within ±5 s that minimises the (glitch-robust) pairing "
                                    "error and apply it"));
    auto *offsetRow = new QHBoxLayout;
    offsetRow->addWidget(m_offset, 1);
    offsetRow->addWidget(m_estimateOffset);
    analysisForm->addRow(tr("Time offset"), offsetRow);
    addNotice(analysisForm, m_offset, fixedName(tr("Time offset")));
    analysisForm->addRow(tr("Pairing"), m_alignmentMode);
    analysisForm->addRow(tr("Process noise"), m_noise);
    analysisForm->addRow(m_gating);
    analysisForm->addRow(m_smoother);
    m_adaptiveR->setObjectName(QStringLiteral("adaptiveR"));
    m_adaptiveR->setToolTip(tr("Every segment filter re-estimates R from its last innovations (windowed "
                               "covariance matching, docs/adaptive-r.md), starting from the segment's r"));
    analysisForm->addRow(m_adaptiveR);
    m_imm->setToolTip(tr("An interacting multiple model filter over the whole flight, without "
                         "segmentation: its CDF curves and mode probabilities on the timeline"));
    analysisForm->addRow(m_imm);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_segmentBox);
    layout->addWidget(analysisBox);
    layout->addStretch(1);

    connect(m_qFromData, &QCheckBox::toggled, this, [this](bool on) { setFromData(true, on); });
    connect(m_rFromData, &QCheckBox::toggled, this, [this](bool on) { setFromData(false, on); });
    connect(m_estimate, &QPushButton::clicked, this, &ParametersPanel::estimateFromTruth);
    connect(m_tuneSegment, &QPushButton::clicked, this, [this] { tune(false); });
    connect(m_tuneAll, &QPushButton::clicked, this, [this] { tune(true); });
    connect(m_cancelTune, &QPushButton::clicked, this, [this] {
        if (m_tuneJob)
            m_tuneJob->cancel();
    });
    connect(&m_offsetWatcher, &QFutureWatcherBase::finished, this, [this] {
        m_estimatingOffset = false;
        m_estimateOffset->setText(tr("Estimate"));
        syncFromDocument();
        if (m_document->stages()[Stage::Data] != m_offsetDataGeneration) {
            emit message(tr("The data changed while the clock offset was estimated: nothing applied"));
            return;
        }
        applyClockOffset(m_offsetWatcher.result());
    });
    connect(m_maxError, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        if (value != m_document->project().maxErrorM)
            m_document->undoStack()->push(new SetMaxErrorCommand(m_document, value));
    });
    connect(m_offset, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        AlignmentSettings alignment = m_document->project().alignment;
        alignment.offsetS = value;
        alignment.offsetAuto = false; // a typed offset replaces "auto"
        m_document->undoStack()->push(new SetAlignmentCommand(m_document, alignment, OffsetKey));
    });
    connect(m_estimateOffset, &QPushButton::clicked, this, &ParametersPanel::estimateClockOffset);
    connect(m_alignmentMode, &QComboBox::activated, this, [this] {
        AlignmentSettings alignment = m_document->project().alignment;
        alignment.mode = AlignmentMode(m_alignmentMode->currentData().toInt());
        m_document->undoStack()->push(new SetAlignmentCommand(m_document, alignment));
    });
    connect(m_noise, &QComboBox::activated, this, [this] {
        FilterConfig filter = m_document->project().filter;
        filter.noise = NoiseConvention(m_noise->currentData().toInt());
        m_document->undoStack()->push(
            new SetFilterConfigCommand(m_document, filter, tr("Change noise convention")));
    });
    connect(m_gating, &QCheckBox::toggled, this, [this](bool on) {
        FilterConfig filter = m_document->project().filter;
        filter.gating.enabled = on;
        m_document->undoStack()->push(
            new SetFilterConfigCommand(m_document, filter, on ? tr("Enable gating") : tr("Disable gating")));
    });
    connect(m_smoother, &QCheckBox::toggled, this, [this](bool on) {
        FilterConfig filter = m_document->project().filter;
        filter.smoother = on;
        m_document->undoStack()->push(new SetFilterConfigCommand(
            m_document, filter, on ? tr("Enable smoother") : tr("Disable smoother")));
    });
    connect(m_adaptiveR, &QCheckBox::toggled, this, [this](bool on) {
        FilterConfig filter = m_document->project().filter;
        filter.adaptiveR.enabled = on;
        m_document->undoStack()->push(new SetFilterConfigCommand(
            m_document, filter, on ? tr("Enable adaptive R") : tr("Disable adaptive R")));
    });
    connect(m_imm, &QCheckBox::toggled, this, [this](bool on) {
        FilterConfig filter = m_document->project().filter;
        filter.imm.enabled = on;
        m_document->undoStack()->push(
            new SetFilterConfigCommand(m_document, filter, on ? tr("Enable IMM") : tr("Disable IMM")));
    });
    connect(document, &Document::analysisUpdated, this, &ParametersPanel::syncFromDocument);
    connect(document, &Document::projectChanged, this, &ParametersPanel::syncFromDocument);
    connect(
        document->selection(), &LinkedSelection::segmentChanged, this, &ParametersPanel::syncFromDocument);
    // A refusal is about the segment it was typed for.
    connect(document->selection(), &LinkedSelection::segmentChanged, this, [this] {
        for (RangeNotice *notice : m_notices)
            if (notice->spinBox() != m_maxError && notice->spinBox() != m_offset)
                notice->hide();
    });
    connect(document, &Document::projectReplaced, this, [this] {
        for (RangeNotice *notice : m_notices)
            notice->hide();
    });
    syncFromDocument();
}

void ParametersPanel::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    // A spin box that is shown writes its value back into its text: empty fields must stay empty.
    syncFromDocument();
}

QDoubleSpinBox *ParametersPanel::spinBox(Field field) const { return m_spins[field]; }

int ParametersPanel::currentSegment() const
{
    const int index = m_document->selection()->segment();
    return index >= 0 && std::size_t(index) < m_document->project().segments.size() ? index : -1;
}

void ParametersPanel::syncFromDocument()
{
    std::vector<QSignalBlocker> blockers;
    for (QWidget *w : std::initializer_list<QWidget *> { m_spins[0], m_spins[1], m_spins[2], m_spins[3],
             m_spins[4], m_qFromData, m_rFromData, m_maxError, m_offset, m_alignmentMode, m_gating,
             m_smoother, m_adaptiveR, m_imm, m_noise })
        blockers.emplace_back(w);
    const Project &project = m_document->project();
    // Nothing to edit without an experiment; its fields show nothing rather than defaults.
    setEnabled(m_document->hasProject());
    if (!m_document->hasProject()) {
        for (QAbstractSpinBox *spin : std::initializer_list<QAbstractSpinBox *> {
                 m_spins[0], m_spins[1], m_spins[2], m_spins[3], m_spins[4], m_maxError, m_offset })
            showNothing(spin);
        m_alignmentMode->setCurrentIndex(-1);
        m_noise->setCurrentIndex(-1);
        for (QCheckBox *box : { m_qFromData, m_rFromData, m_gating, m_smoother, m_adaptiveR, m_imm })
            box->setChecked(false);
        m_segmentBox->setTitle(tr("Segment"));
        return;
    }
    m_maxError->setValue(project.maxErrorM);
    // With "offset_s": "auto" the offset in use is the run's estimate.
    const auto run = m_document->run();
    m_offset->setValue(project.alignment.offsetAuto && run ? run->data->offsetS : project.alignment.offsetS);
    m_estimateOffset->setEnabled(run && !run->data->estimatesLocal.empty() && !m_estimatingOffset);
    m_alignmentMode->setCurrentIndex(m_alignmentMode->findData(int(project.alignment.mode)));
    m_noise->setCurrentIndex(m_noise->findData(int(project.filter.noise)));
    m_gating->setChecked(project.filter.gating.enabled);
    m_smoother->setChecked(project.filter.smoother);
    m_adaptiveR->setChecked(project.filter.adaptiveR.enabled);
    m_imm->setChecked(project.filter.imm.enabled);

    const int index = currentSegment();
    const bool enabled = index >= 0 && project.segments[std::size_t(index)].model != SegmentModel::Excluded;
    m_segmentBox->setEnabled(enabled);
    m_tuneSegment->setEnabled(!m_tuneJob); // one tuning at a time
    m_tuneAll->setEnabled(!m_tuneJob);
    if (index < 0) {
        m_segmentBox->setTitle(tr("Segment (select one)"));
        for (LogSpinBox *spin : m_spins)
            showNothing(spin);
        m_qFromData->setChecked(false);
        m_rFromData->setChecked(false);
        m_spins[Third]->setVisible(false); // which parameter it is depends on the segment's model
        m_thirdLabel->setVisible(false);
        return;
    }
    const Segment &seg = project.segments[std::size_t(index)];
    m_segmentBox->setTitle(tr("Segment %1 · %2").arg(seg.name, segmentModelLabel(seg.model)));
    const SegmentResult *sr = nullptr;
    if (run && std::size_t(index) < run->result.segments.size()
        && run->result.segments[std::size_t(index)].segment == seg)
        sr = &run->result.segments[std::size_t(index)];
    // The values the filter used: explicit ones, else the data defaults of the last run. An excluded
    // segment has none, nor has a segment whose rerun is still pending: the fields show nothing.
    const bool filtered = seg.model != SegmentModel::Excluded;
    const bool fromRun = sr && filtered;
    const ProcessNoise q = seg.q ? *seg.q : (fromRun ? sr->q : ProcessNoise {});
    const MeasurementNoise r = seg.r ? *seg.r : (fromRun ? sr->r : MeasurementNoise {});
    const bool hasQ = seg.q || fromRun;
    const bool hasR = seg.r || fromRun;
    for (Field f : { Qx, Qy })
        m_spins[f]->setSuffix(processNoiseUnit(seg.model, project.filter.noise, false));
    m_spins[Third]->setSuffix(processNoiseUnit(seg.model, project.filter.noise, true));
    // The model's third q parameter (CT's q ω, …), its label and range from the registry.
    const ModelParameter *third = thirdParameter(seg.model);
    m_spins[Third]->setVisible(third);
    m_thirdLabel->setVisible(third);
    if (third) {
        m_thirdLabel->setText(QCoreApplication::translate("MotionModel", third->label));
        QSignalBlocker block(m_spins[Third]);
        m_spins[Third]->setRange(third->minimum > 0 ? third->minimum : 1e-6, third->maximum);
    }
    describeField(m_spins[Qx], tr("Process-noise intensity along x (east) of the segment's model"));
    describeField(m_spins[Qy], tr("Process-noise intensity along y (north) of the segment's model"));
    if (third)
        describeField(m_spins[Third], QCoreApplication::translate("MotionModel", third->label));
    describeField(m_spins[Rx], tr("Measurement-noise variance of the RF estimates along x"));
    describeField(m_spins[Ry], tr("Measurement-noise variance of the RF estimates along y"));
    if (hasQ) {
        m_spins[Qx]->setValue(q.qx);
        m_spins[Qy]->setValue(q.qy);
        m_spins[Third]->setValue(q.third);
    } else {
        for (Field f : { Qx, Qy, Third })
            showNothing(m_spins[f]);
    }
    if (hasR) {
        m_spins[Rx]->setValue(r.rx);
        m_spins[Ry]->setValue(r.ry);
    } else {
        for (Field f : { Rx, Ry })
            showNothing(m_spins[f]);
    }
    m_qFromData->setChecked(!seg.q);
    m_rFromData->setChecked(!seg.r);
}

void ParametersPanel::editField(Field field, double value)
{
    const int index = currentSegment();
    if (index < 0)
        return;
    Segment seg = m_document->project().segments[std::size_t(index)];
    // The box shows the effective value: an edit turns the defaults into explicit numbers.
    ProcessNoise q { m_spins[Qx]->value(), m_spins[Qy]->value(), m_spins[Third]->value() };
    MeasurementNoise r { m_spins[Rx]->value(), m_spins[Ry]->value() };
    const ModelParameter *third = thirdParameter(seg.model);
    const QString labels[] = { QStringLiteral("q x"), QStringLiteral("q y"),
        third ? QCoreApplication::translate("MotionModel", third->label) : QString(), QStringLiteral("r x"),
        QStringLiteral("r y") };
    switch (field) {
    case Qx:
        q.qx = value;
        seg.q = q;
        break;
    case Qy:
        q.qy = value;
        seg.q = q;
        break;
    case Third:
        q.third = value;
        seg.q = q;
        break;
    case Rx:
        r.rx = value;
        seg.r = r;
        break;
    case Ry:
        r.ry = value;
        seg.r = r;
        break;
    }
    // One undo step while one field of one segment is spun or typed (commandids.h).
    static constexpr SegmentEditMerge kMerge[] = { SegmentEditMerge::Qx, SegmentEditMerge::Qy,
        SegmentEditMerge::QThird, SegmentEditMerge::Rx, SegmentEditMerge::Ry };
    static_assert(std::size(kMerge) == Ry + 1);
    m_document->undoStack()->push(new EditSegmentCommand(m_document, index, seg,
        tr("Change %1 of %2").arg(labels[field], seg.name), SegmentMergeKey { .kind = kMerge[field] }));
}

void ParametersPanel::setFromData(bool q, bool fromData)
{
    const int index = currentSegment();
    if (index < 0)
        return;
    Segment seg = m_document->project().segments[std::size_t(index)];
    if (q)
        seg.q = fromData ? std::nullopt
                         : std::optional<ProcessNoise>(
                             { m_spins[Qx]->value(), m_spins[Qy]->value(), m_spins[Third]->value() });
    else
        seg.r = fromData ? std::nullopt
                         : std::optional<MeasurementNoise>({ m_spins[Rx]->value(), m_spins[Ry]->value() });
    m_document->undoStack()->push(new EditSegmentCommand(m_document, index, seg,
        q ? tr("q of %1 from data").arg(seg.name) : tr("r of %1 from data").arg(seg.name)));
}

void ParametersPanel::estimateFromTruth()
{
    const int index = currentSegment();
    const auto data = m_document->preparedData();
    if (index < 0 || !data)
        return;
    Segment seg = m_document->project().segments[std::size_t(index)];
    seg.q = defaultProcessNoiseFor(*data, seg);
    seg.r = defaultMeasurementNoiseFor(*data, m_document->project(), seg);
    m_document->undoStack()->push(
        new EditSegmentCommand(m_document, index, seg, tr("Estimate %1 from truth").arg(seg.name)));
}

void ParametersPanel::tune(bool all)
{
    const auto data = m_document->preparedData();
    const int index = currentSegment();
    if (m_tuneJob || !data || (!all && index < 0))
        return;
    const Project &project = m_document->project();
    TuningOptions options;
    options.objective = TuningObjective(m_tuneObjective->currentData().toInt());
    // The truth judges the filtered positions, which q and r move (but for the start) only through
    // their ratio, the gain: fitted together against it they slide along that ratio to wherever the
    // optimiser stops (the demo before: r 0.09 m² on S10, 3,090 m² on S7; simulated CV, 300 seeds:
    // q 100× up or r 100× down in ~30 % of the fits, on 4 points as on 40). So the truth fits q, the
    // innovations (whose spread is r's) q and r.
    options.tuneR = options.objective == TuningObjective::InnovationLikelihood;
    std::vector<int> segments;
    if (all)
        for (int i = 0; i < int(project.segments.size()); ++i)
            segments.push_back(i);
    else
        segments.push_back(index);
    auto *job = new TuneJob(data, project, m_document->stages(), segments, options, this);
    m_tuneJob = job;
    m_tuneProgress->setRange(0, int(segments.size()));
    m_tuneProgress->setValue(0);
    m_tuneProgress->setFormat(tr("Tuning…"));
    m_tuneProgress->setVisible(true);
    m_cancelTune->setVisible(true);
    m_cancelTune->setEnabled(true);
    syncFromDocument(); // the tune buttons off while it runs
    connect(job, &TuneJob::progress, this, [this](int done, int total, const QString &name) {
        m_tuneProgress->setValue(done);
        m_tuneProgress->setFormat(tr("Tuned %1 (%2 of %3)").arg(name).arg(done).arg(total));
    });
    connect(job, &TuneJob::finished, this, [this, job, all, index](const std::vector<SegmentTuning> &fits) {
        if (job->isStale(m_document->stages()))
            emit message(tr("The project changed while tuning: nothing applied (tune again)"));
        else
            applyTuning(*job, fits, all, index);
        tuneEnded();
    });
    connect(job, &TuneJob::cancelled, this, [this] {
        emit message(tr("Tuning cancelled: nothing changed"));
        tuneEnded();
    });
    job->start();
}

void ParametersPanel::tuneEnded()
{
    if (m_tuneJob)
        m_tuneJob->deleteLater();
    m_tuneJob = nullptr;
    m_tuneProgress->setVisible(false);
    m_cancelTune->setVisible(false);
    syncFromDocument();
}

void ParametersPanel::applyTuning(
    const TuneJob &job, const std::vector<SegmentTuning> &fits, bool all, int index)
{
    const Project &project = job.project();
    const TuningOptions &options = job.options();
    const bool oracle = options.objective == TuningObjective::Oracle;
    const auto value
        = [oracle](double v) { return oracle ? tr("%1 m").arg(v, 0, 'f', 2) : QString::number(v, 'f', 1); };
    std::vector<Segment> segments = project.segments;
    int tuned = 0;
    double before = 0.0, after = 0.0;
    for (const SegmentTuning &fit : fits) {
        if (!fit.tuned())
            continue;
        Segment &seg = segments[std::size_t(fit.segment)];
        seg = fit.apply(seg, options.tuneR);
        ++tuned;
        before += fit.before;
        after += fit.after;
    }
    const QString notTuned = notTunedList(fits, project.segments);
    if (tuned == 0) {
        if (fits.size() == 1)
            emit message(tr("%1 was not tuned: %2")
                             .arg(project.segments[std::size_t(index)].name, notTunedReason(fits.front())));
        else if (notTuned.isEmpty())
            emit message(tr("No segment could be tuned"));
        else
            emit message(tr("No segment could be tuned: %1").arg(notTuned));
        return;
    }
    const QString what = oracle ? tr("mean error") : tr("innovation −log-likelihood");
    if (!all) {
        m_document->undoStack()->push(new EditSegmentCommand(m_document, index, segments[std::size_t(index)],
            tr("Tune %1").arg(segments[std::size_t(index)].name)));
        emit message(tr("Tuned %1: %2 %3 → %4 — Ctrl+Z to undo")
                         .arg(segments[std::size_t(index)].name, what, value(before), value(after)));
        return;
    }
    m_document->undoStack()->push(new ReplaceSegmentsCommand(m_document, segments, tr("Tune all segments")));
    const QString done
        = tr("Tuned %n segment(s): %1 summed over them %2 → %3 — Ctrl+Z to undo", nullptr, tuned)
              .arg(what, value(before), value(after));
    emit message(notTuned.isEmpty() ? done : tr("%1 · Not tuned: %2").arg(done, notTuned));
}

void ParametersPanel::estimateClockOffset()
{
    const auto run = m_document->run();
    if (!run || m_estimatingOffset)
        return;
    m_estimatingOffset = true;
    AlignmentSettings alignment = m_document->project().alignment;
    OffsetSearchSettings search;
    search.searchS = alignment.searchS;
    // In the background (backgroundwork.h): the run's data is immutable and shared.
    m_offsetDataGeneration = m_document->stages()[Stage::Data];
    m_offsetWatcher.setFuture(QtConcurrent::run(backgroundPool(), [data = run->data, alignment, search] {
        return skytrace::estimateClockOffset(data->truthSeries(), data->estimatesLocal, alignment, search);
    }));
    m_estimateOffset->setText(tr("Estimating…"));
    syncFromDocument();
}

void ParametersPanel::applyClockOffset(const OffsetEstimate &estimate)
{
    AlignmentSettings alignment = m_document->project().alignment;
    if (!estimate.clear) {
        emit message(tr("No clear clock offset: %1").arg(estimate.reason));
        return;
    }
    // An estimate whose 95 % interval holds 0 does not tell the clocks apart (issue #28: −0.059 s
    // was applied though its own interval contained 0): the clocks agree, the offset is 0.
    if (estimate.lowS <= 0.0 && estimate.highS >= 0.0) {
        const QString why
            = tr("No significant clock offset: %1 s ± %2 s, its 95 % bootstrap interval %3 … %4 s "
                 "contains 0")
                  .arg(estimate.offsetS, 0, 'f', 3)
                  .arg(estimate.confidenceS, 0, 'f', 3)
                  .arg(estimate.lowS, 0, 'f', 3)
                  .arg(estimate.highS, 0, 'f', 3);
        if (alignment.offsetS == 0.0 && !alignment.offsetAuto) {
            emit message(tr("%1; the offset stays 0 s").arg(why));
            return;
        }
        alignment.offsetS = 0.0;
        alignment.offsetAuto = false;
        m_document->undoStack()->push(new SetAlignmentCommand(m_document, alignment));
        emit message(tr("%1: offset set to 0 s").arg(why));
        return;
    }
    alignment.offsetS = std::round(estimate.offsetS * 1000.0) / 1000.0; // the box's 3 decimals
    alignment.offsetAuto = false;
    // Not merged with typed offsets (-1): the estimate is a step of its own.
    m_document->undoStack()->push(new SetAlignmentCommand(m_document, alignment));
    emit message(tr("Clock offset %1 s ± %2 s (95 % bootstrap interval %3 … %4 s), median pairing error "
                    "%5 m: applied")
                     .arg(estimate.offsetS, 0, 'f', 3)
                     .arg(estimate.confidenceS, 0, 'f', 3)
                     .arg(estimate.lowS, 0, 'f', 3)
                     .arg(estimate.highS, 0, 'f', 3)
                     .arg(estimate.medianErrorM, 0, 'f', 2));
}

} // namespace skytrace
