#include "analysis/estimator.h"

#include "project/project.h"

#include <QCoreApplication>

namespace skytrace {

namespace {

// In Estimator order: the order of the comparisons, the report, the CSV columns and the legends.
constexpr EstimatorInfo kEstimators[] = {
    { .id = Estimator::EkfRaw,
        .key = "ekf_raw",
        .segmentKey = "ekf_raw",
        .curveName = "ekfRaw",
        .label = QT_TRANSLATE_NOOP("Estimator", "EKF raw"),
        .comparisonKey = "raw",
        .methodKey = "ekf",
        .pointsKey = "filtered_raw",
        .input = EstimatorInput::Raw,
        .method = EstimatorMethod::Ekf,
        .segmentwise = true },
    { .id = Estimator::EkfClean,
        .key = "ekf_clean",
        .segmentKey = "ekf",
        .curveName = "ekfClean",
        .label = QT_TRANSLATE_NOOP("Estimator", "EKF clean"),
        .comparisonKey = "clean",
        .methodKey = "ekf",
        .pointsKey = "filtered_clean",
        .input = EstimatorInput::Clean,
        .method = EstimatorMethod::Ekf,
        .segmentwise = true },
    { .id = Estimator::EkfGated,
        .key = "ekf_gated",
        .segmentKey = "ekf_gated",
        .curveName = "ekfGated",
        .label = QT_TRANSLATE_NOOP("Estimator", "EKF gated"),
        .comparisonKey = "gated",
        .methodKey = "ekf",
        .pointsKey = "filtered_raw",
        .input = EstimatorInput::Raw,
        .method = EstimatorMethod::GatedEkf,
        .segmentwise = true },
    { .id = Estimator::SmoothRaw,
        .key = "smoother_raw",
        .segmentKey = nullptr,
        .curveName = "smoothRaw",
        .label = QT_TRANSLATE_NOOP("Estimator", "RTS raw"),
        .comparisonKey = "smoother_raw",
        .methodKey = "smoother",
        .pointsKey = "filtered_raw",
        .input = EstimatorInput::Raw,
        .method = EstimatorMethod::Smoother,
        .segmentwise = true },
    { .id = Estimator::SmoothClean,
        .key = "smoother_clean",
        .segmentKey = "smoother",
        .curveName = "smoothClean",
        .label = QT_TRANSLATE_NOOP("Estimator", "RTS clean"),
        .comparisonKey = "smoother_clean",
        .methodKey = "smoother",
        .pointsKey = "filtered_clean",
        .input = EstimatorInput::Clean,
        .method = EstimatorMethod::Smoother,
        .segmentwise = true },
    { .id = Estimator::ImmRaw,
        .key = "imm_raw",
        .segmentKey = nullptr,
        .curveName = "immRaw",
        .label = QT_TRANSLATE_NOOP("Estimator", "IMM raw"),
        .comparisonKey = "imm_raw",
        .methodKey = "imm",
        .pointsKey = "all_raw",
        .input = EstimatorInput::Raw,
        .method = EstimatorMethod::Imm,
        .segmentwise = false },
    { .id = Estimator::ImmClean,
        .key = "imm_clean",
        .segmentKey = nullptr,
        .curveName = "immClean",
        .label = QT_TRANSLATE_NOOP("Estimator", "IMM clean"),
        .comparisonKey = "imm_clean",
        .methodKey = "imm",
        .pointsKey = "all_clean",
        .input = EstimatorInput::Clean,
        .method = EstimatorMethod::Imm,
        .segmentwise = false },
};
static_assert(std::size(kEstimators) == std::size_t(kEstimatorCount));

constexpr bool inOrder()
{
    for (std::size_t i = 0; i < std::size(kEstimators); ++i)
        if (index(kEstimators[i].id) != i)
            return false;
    return true;
}
static_assert(inOrder(), "kEstimators must list the estimators in enumerator order");

// Per method, in units of the pen width (QPen::setDashPattern).
constexpr double kEkfDash[] = { 4, 2.5 };
constexpr double kGatedDash[] = { 5, 2, 1, 2 };
constexpr double kSmootherDash[] = { 1, 2 };
constexpr double kImmDash[] = { 6, 2, 1, 2, 1, 2 };

} // namespace

std::span<const EstimatorInfo> estimators() { return kEstimators; }

const EstimatorInfo &estimatorInfo(Estimator id) { return kEstimators[index(id)]; }

bool estimatorEnabled(Estimator id, const FilterConfig &filter)
{
    switch (estimatorInfo(id).method) {
    case EstimatorMethod::Ekf:
        return true;
    case EstimatorMethod::GatedEkf:
        return filter.gating.enabled;
    case EstimatorMethod::Smoother:
        return filter.smoother;
    case EstimatorMethod::Imm:
        return filter.imm.enabled;
    }
    return false;
}

std::vector<Estimator> enabledEstimators(const FilterConfig &filter)
{
    std::vector<Estimator> out;
    for (const EstimatorInfo &e : kEstimators)
        if (estimatorEnabled(e.id, filter))
            out.push_back(e.id);
    return out;
}

QString estimatorLabel(Estimator id)
{
    return QCoreApplication::translate("Estimator", estimatorInfo(id).label);
}

std::span<const double> estimatorDashPattern(Estimator id)
{
    switch (estimatorInfo(id).method) {
    case EstimatorMethod::Ekf:
        return kEkfDash;
    case EstimatorMethod::GatedEkf:
        return kGatedDash;
    case EstimatorMethod::Smoother:
        return kSmootherDash;
    case EstimatorMethod::Imm:
        return kImmDash;
    }
    return {};
}

} // namespace skytrace
