#include "analysis/strategies.h"

#include "analysis/analysis.h"
#include "analysis/autosegmenter.h"
#include "analysis/rfsegmenter.h"
#include "analysis/tuning.h"
#include "tracking/immfilter.h"
#include "tracking/modelregistry.h"

#include <QCoreApplication>

#include <array>
#include <cmath>

namespace skytrace {

namespace {

constexpr StrategyInfo kStrategies[] = {
    { .id = Strategy::Paper,
        .key = "paper",
        .label = QT_TRANSLATE_NOOP("Strategy", "Paper: manual segments, oracle cleaning"),
        .truthUse = QT_TRANSLATE_NOOP("Strategy", "segments, q, r, glitches"),
        .findsGlitches = false },
    { .id = Strategy::Gating,
        .key = "gating",
        .label = QT_TRANSLATE_NOOP("Strategy", "Manual segments, NIS gating"),
        .truthUse = QT_TRANSLATE_NOOP("Strategy", "segments, q, r"),
        .findsGlitches = true },
    { .id = Strategy::Imm,
        .key = "imm",
        .label = QT_TRANSLATE_NOOP("Strategy", "IMM, no segments, oracle cleaning"),
        .truthUse = QT_TRANSLATE_NOOP("Strategy", "r, glitches"),
        .findsGlitches = false },
    { .id = Strategy::AutoTruth,
        .key = "auto_truth",
        .label = QT_TRANSLATE_NOOP("Strategy", "Segments from the truth, oracle cleaning"),
        .truthUse = QT_TRANSLATE_NOOP("Strategy", "segments, q, r, glitches"),
        .findsGlitches = false },
    { .id = Strategy::AutoRf,
        .key = "auto_rf",
        .label = QT_TRANSLATE_NOOP("Strategy", "Segments from the RF estimates, NIS gating"),
        .truthUse = QT_TRANSLATE_NOOP("Strategy", "nothing"),
        .findsGlitches = true },
    { .id = Strategy::Smoother,
        .key = "smoother",
        .label = QT_TRANSLATE_NOOP("Strategy", "Manual segments, RTS smoother"),
        .truthUse = QT_TRANSLATE_NOOP("Strategy", "segments, q, r, glitches"),
        .findsGlitches = false },
    { .id = Strategy::Tuned,
        .key = "tuned",
        .label = QT_TRANSLATE_NOOP("Strategy", "Manual segments, q tuned against the truth"),
        .truthUse = QT_TRANSLATE_NOOP("Strategy", "segments, q, r, glitches"),
        .findsGlitches = false },
    { .id = Strategy::Online,
        .key = "online",
        .label = QT_TRANSLATE_NOOP("Strategy", "Online IMM: NIS gating, adaptive R, no truth"),
        .truthUse = QT_TRANSLATE_NOOP("Strategy", "nothing"),
        .findsGlitches = true },
};
static_assert(std::size(kStrategies) == std::size_t(Strategy::Online) + 1);

// One strategy's analysis: the project variant, and the estimator whose errors count.
struct Variant
{
    Strategy strategy;
    Project project;
    Estimator estimator;
};

// The online strategy over the paper variant's points: the gated, R-adaptive IMM on every paired
// estimate in time order, its positions as the ImmRaw outputs, its refusals as `gated`.
AnalysisResult runOnline(const AnalysisResult &paper, const Project &project)
{
    AnalysisResult out = paper;
    ImmSettings settings;
    settings.noise = project.filter.noise;
    settings.init = project.filter.init;
    settings.pStay = kOnlinePStay;
    for (ProcessNoise &q : settings.q) {
        q.qx *= kOnlineQScale;
        q.qy *= kOnlineQScale;
    }
    settings.turnRates = { 0.1, 0.3, 0.6 };
    settings.r = { kOnlinePriorSigmaM * kOnlinePriorSigmaM, kOnlinePriorSigmaM * kOnlinePriorSigmaM };
    settings.gating.enabled = true;
    settings.gating.probability = kOnlineGateProbability;
    settings.gating.maxConsecutive = project.filter.gating.maxConsecutive;
    settings.adaptiveR.enabled = true;
    settings.adaptiveR.window = kOnlineRWindow;
    std::vector<Measurement> in;
    in.reserve(out.points.size());
    for (PointResult &p : out.points) {
        in.push_back({ p.tS, p.rf });
        p.gated = false;
        p.outputs[index(Estimator::ImmRaw)].reset();
    }
    if (in.size() < 2 || validate(settings))
        return out;
    std::vector<ImmPoint> imm;
    runImm(in, settings, imm);
    for (std::size_t i = 0; i < imm.size(); ++i) {
        if (!imm[i].state.allFinite())
            break; // the points from a non-finite estimate have none
        out.points[i].setOutput(Estimator::ImmRaw, imm[i].position());
        out.points[i].gated = imm[i].gated;
    }
    return out;
}

} // namespace

std::span<const StrategyInfo> strategies() noexcept { return kStrategies; }

QString strategyLabel(Strategy s)
{
    return QCoreApplication::translate("Strategy", kStrategies[std::size_t(s)].label);
}

QString strategyTruthUse(Strategy s)
{
    return QCoreApplication::translate("Strategy", kStrategies[std::size_t(s)].truthUse);
}

StrategyComparison compareStrategies(const PreparedData &data, const Project &project)
{
    StrategyComparison out;
    out.maxErrorM = project.maxErrorM;

    // Every variant starts from the project with the optional runs off (each turns on its own) and
    // without automatic segmentation or tuning (the project's own segments are "manual" here).
    Project base = project;
    base.segmentation.automatic = false;
    base.tuning.reset();
    base.filter.gating.enabled = false;
    base.filter.smoother = false;
    base.filter.imm.enabled = false;

    std::vector<Variant> variants;
    variants.push_back({ Strategy::Paper, base, Estimator::EkfClean });
    Project gating = base;
    gating.filter.gating.enabled = true;
    variants.push_back({ Strategy::Gating, gating, Estimator::EkfGated });
    Project imm = base;
    imm.filter.imm.enabled = true;
    variants.push_back({ Strategy::Imm, imm, Estimator::ImmClean });
    Project autoTruth = base;
    autoTruth.segments = autoSegment(data.truthT, data.truthX, data.truthY, project.segmentation.settings);
    variants.push_back({ Strategy::AutoTruth, autoTruth, Estimator::EkfClean });
    // The field case: segments, q and r without the truth. Per segment, q and r are fitted by the
    // innovation likelihood on the estimates the segmenter's screen kept, from the IMM's q for the
    // model and the segmenter's R.
    Project autoRf = gating;
    const std::vector<Measurement> measurements = rfMeasurements(data);
    const RfSegmentation rf = autoSegmentFromRf(measurements, project.segmentation.rf);
    autoRf.segments = rf.segments;
    TuningOptions likelihood;
    likelihood.objective = TuningObjective::InnovationLikelihood;
    likelihood.tuneR = true;
    for (Segment &s : autoRf.segments) {
        const ModelInfo *m = modelInfo(s.model);
        if (!m)
            continue;
        std::vector<Measurement> z;
        for (std::size_t i = 0; i < measurements.size(); ++i)
            if (!rf.outlier[i] && s.contains(measurements[i].t))
                z.push_back(measurements[i]);
        const SegmentTuning fit
            = tuneFilter(z, {}, segmentFilterSettings(autoRf, m->id, m->immQ, rf.r), likelihood);
        s.q = fit.q;
        s.r = fit.r;
    }
    variants.push_back({ Strategy::AutoRf, autoRf, Estimator::EkfGated });
    Project smoother = base;
    smoother.filter.smoother = true;
    variants.push_back({ Strategy::Smoother, smoother, Estimator::SmoothClean });
    Project tuned = base;
    const std::vector<SegmentTuning> fits = tuneSegments(data, base, TuningOptions {});
    for (const SegmentTuning &fit : fits)
        if (fit.tuned())
            tuned.segments[std::size_t(fit.segment)]
                = fit.apply(tuned.segments[std::size_t(fit.segment)], false);
    variants.push_back({ Strategy::Tuned, tuned, Estimator::EkfClean });
    variants.push_back({ Strategy::Online, base, Estimator::ImmRaw });

    std::vector<AnalysisResult> results;
    results.reserve(variants.size());
    for (const Variant &v : variants)
        results.push_back(
            v.strategy == Strategy::Online ? runOnline(results.front(), project) : analyze(data, v.project));

    // The common points: every strategy that estimates anything has an estimate there (one that
    // estimates nothing — the project's own segments when it has none — is reported, not counted).
    const std::size_t n = results.front().points.size();
    out.paired = int(n);
    std::vector<char> estimates(variants.size(), 0);
    for (std::size_t v = 0; v < variants.size(); ++v)
        for (std::size_t i = 0; i < n && !estimates[v]; ++i)
            estimates[v] = results[v].points[i].output(variants[v].estimator) ? 1 : 0;
    std::vector<char> common(n, 1);
    for (std::size_t i = 0; i < n; ++i) {
        out.glitches += results.front().points[i].clean ? 0 : 1;
        for (std::size_t v = 0; v < variants.size(); ++v)
            if (estimates[v] && !results[v].points[i].output(variants[v].estimator))
                common[i] = 0;
    }
    for (std::size_t i = 0; i < n; ++i)
        out.common += common[i];

    for (std::size_t v = 0; v < variants.size(); ++v) {
        StrategyRow row;
        row.strategy = variants[v].strategy;
        const AnalysisResult &r = results[v];
        // The IMMs run over the whole flight, without segments.
        if (row.strategy != Strategy::Imm && row.strategy != Strategy::Online)
            for (const SegmentResult &s : r.segments)
                row.segments += s.filtered() ? 1 : 0;
        if (!estimates[v]) {
            row.problem = variants[v].project.segments.empty()
                ? QStringLiteral("no estimate: the project has no segments")
                : QStringLiteral("no estimate: no segment could be filtered");
            out.rows.push_back(row);
            continue;
        }
        std::vector<double> errors;
        errors.reserve(std::size_t(out.common));
        for (std::size_t i = 0; i < n; ++i)
            if (common[i])
                errors.push_back(r.points[i].error(variants[v].estimator));
        row.stats = computeErrorStatistics(errors);
        if (out.common == 0)
            row.problem = QStringLiteral("no point that every strategy estimates");
        if (kStrategies[std::size_t(row.strategy)].findsGlitches) {
            // Over the points the gate saw (those inside a filtered segment), the oracle as the truth.
            int truePositive = 0, rejected = 0, glitches = 0;
            for (const PointResult &p : r.points) {
                if (!p.output(variants[v].estimator))
                    continue;
                rejected += p.gated ? 1 : 0;
                glitches += p.clean ? 0 : 1;
                truePositive += p.gated && !p.clean ? 1 : 0;
            }
            row.rejected = rejected;
            if (rejected > 0)
                row.glitchPrecision = double(truePositive) / rejected;
            if (glitches > 0)
                row.glitchRecall = double(truePositive) / glitches;
        }
        out.rows.push_back(row);
    }
    return out;
}

} // namespace skytrace
