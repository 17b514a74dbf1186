#include "analysis/estimator.h"

#include "project/project.h"

#include <QCoreApplication>

namespace skytrace {

namespace {

// In Estimator order: the order of the comparisons, the report, the CSV columns and the legends.
constexpr EstimatorInfo kEstimators[] = {
    { Estimator::EkfRaw, "ekf_raw", "ekf_raw", "ekfRaw", QT_TRANSLATE_NOOP("Estimator", "EKF raw"), "raw",
        "ekf", "filtered_raw", EstimatorInput::Raw, EstimatorMethod::Ekf, true },
    { Estimator::EkfClean, "ekf_clean", "ekf", "ekfClean", QT_TRANSLATE_NOOP("Estimator", "EKF clean"),
        "clean", "ekf", "filtered_clean", EstimatorInput::Clean, EstimatorMethod::Ekf, true },
    { Estimator::EkfGated, "ekf_gated", "ekf_gated", "ekfGated", QT_TRANSLATE_NOOP("Estimator", "EKF gated"),
        "gated", "ekf", "filtered_raw", EstimatorInput::Raw, EstimatorMethod::GatedEkf, true },
    { Estimator::SmoothRaw, "smoother_raw", nullptr, "smoothRaw", QT_TRANSLATE_NOOP("Estimator", "RTS raw"),
        "smoother_raw", "smoother", "filtered_raw", EstimatorInput::Raw, EstimatorMethod::Smoother, true },
    { Estimator::SmoothClean, "smoother_clean", "smoother", "smoothClean",
        QT_TRANSLATE_NOOP("Estimator", "RTS clean"), "smoother_clean", "smoother", "filtered_clean",
        EstimatorInput::Clean, EstimatorMethod::Smoother, true },
    { Estimator::ImmRaw, "imm_raw", nullptr, "immRaw", QT_TRANSLATE_NOOP("Estimator", "IMM raw"), "imm_raw",
        "imm", "all_raw", EstimatorInput::Raw, EstimatorMethod::Imm, false },
    { Estimator::ImmClean, "imm_clean", nullptr, "immClean", QT_TRANSLATE_NOOP("Estimator", "IMM clean"),
        "imm_clean", "imm", "all_clean", EstimatorInput::Clean, EstimatorMethod::Imm, false },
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
