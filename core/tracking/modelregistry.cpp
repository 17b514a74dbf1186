#include "tracking/modelregistry.h"

#include "tracking/camodel.h"
#include "tracking/ctmodel.h"
#include "tracking/cvmodel.h"
#include "tracking/immmode.h"
#include "tracking/segmentfilterimpl.h"
#include "tracking/singermodel.h"

#include <QCoreApplication>
#include <QStringList>

#include <algorithm>
#include <array>

namespace skytrace {

namespace {

template<typename Model>
std::unique_ptr<ImmMode> makeMode(
    const ProcessNoise &q, NoiseConvention noise, const MeasurementNoise &r, const FilterInit &init)
{
    return std::make_unique<ImmModeFor<Model>>(q, noise, r, init);
}

// The parts of an entry that come from the model's type.
template<typename Model>
constexpr std::span<const int> commonIndexOf() noexcept
{
    return { Model::kCommonIndex.data(), Model::kCommonIndex.size() };
}

// One entry per model, in MotionModel order (checked below). Colours: the paper's table cells for
// the LaTeX tables; Okabe–Ito for plots (CV yellow, CA bluish green, CT blue: CIEDE2000 ΔE ≥ 20 between
// each pair as bands, also under deuteranopia and protanopia; tests/widgets/tst_palette.cpp).
constexpr std::array<ModelInfo, kMotionModelCount> kModels { {
    { .id = MotionModel::CV,
        .name = "CV",
        .title = QT_TRANSLATE_NOOP("MotionModel", "Constant velocity (CV)"),
        .commonIndex = commonIndexOf<tracking::CvModel>(),
        .qUnitContinuous = "m²/s³",
        .qUnitDiscrete = "m²/s⁴",
        .third = std::nullopt,
        .usesSigmaA = false,
        .usesSigmaOmega = false,
        .truthNoise = TruthNoise::VelocityVariance,
        .colour = 0xFFFE65,
        .plotColour = 0xF0E442,
        .immQ = ProcessNoise { 0.01, 0.01, 0.0 },
        .inImm = true,
        .run = &tracking::runModel<tracking::CvModel>,
        .makeImmMode = &makeMode<tracking::CvModel> },
    { .id = MotionModel::CA,
        .name = "CA",
        .title = QT_TRANSLATE_NOOP("MotionModel", "Constant acceleration (CA)"),
        .commonIndex = commonIndexOf<tracking::CaModel>(),
        .qUnitContinuous = "m²/s⁵",
        .qUnitDiscrete = "m²/s⁶",
        .third = std::nullopt,
        .usesSigmaA = true,
        .usesSigmaOmega = false,
        .truthNoise = TruthNoise::AccelerationVariance,
        .colour = 0x67FD9A,
        .plotColour = 0x009E73,
        .immQ = ProcessNoise { 10.0, 10.0, 0.0 },
        .inImm = true,
        .run = &tracking::runModel<tracking::CaModel>,
        .makeImmMode = &makeMode<tracking::CaModel> },
    { .id = MotionModel::CT,
        .name = "CT",
        .title = QT_TRANSLATE_NOOP("MotionModel", "Coordinated turn (CT)"),
        .commonIndex = commonIndexOf<tracking::CtModel>(),
        .qUnitContinuous = "m²/s³",
        .qUnitDiscrete = "m²/s⁴",
        .third = ModelParameter { .key = "omega",
            .label = QT_TRANSLATE_NOOP("MotionModel", "q ω"),
            .unitContinuous = "rad²/s³",
            .unitDiscrete = "rad²/s⁴",
            .defaultValue = 0.01,
            .minimum = 1e-6,
            .maximum = 1e4,
            .decimals = 6,
            .fromTruthTurnRate = true },
        .usesSigmaA = false,
        .usesSigmaOmega = true,
        .truthNoise = TruthNoise::VelocityVariance,
        .colour = 0xFD6864,
        .plotColour = 0x0072B2,
        .immQ = ProcessNoise { 0.001, 0.001, 0.001 },
        .inImm = true,
        .run = &tracking::runModel<tracking::CtModel>,
        .makeImmMode = &makeMode<tracking::CtModel> },
    // q = σ_m² (the acceleration's variance, from the truth like CA's q), third = τ. Not an IMM mode
    // by default: it nests CA and CV, and a fourth mode would change the IMM's published numbers.
    { .id = MotionModel::Singer,
        .name = "Singer",
        .title = QT_TRANSLATE_NOOP("MotionModel", "Singer acceleration (Singer)"),
        .commonIndex = commonIndexOf<tracking::SingerModel>(),
        .qUnitContinuous = "m²/s⁴",
        .qUnitDiscrete = "m²/s⁴",
        .third = ModelParameter { .key = "tau",
            .label = QT_TRANSLATE_NOOP("MotionModel", "τ (manoeuvre time)"),
            .unitContinuous = "s",
            .unitDiscrete = "s",
            .defaultValue = 20.0,
            .minimum = 0.1,
            .maximum = 1e4,
            .decimals = 2,
            .fromTruthTurnRate = false,
            .lowest = tracking::SingerModel::kMinTau,
            .highest = tracking::SingerModel::kMaxTau },
        .usesSigmaA = true,
        .usesSigmaOmega = false,
        .truthNoise = TruthNoise::AccelerationVariance,
        .colour = 0x9DC3E6,
        .plotColour = 0xD55E00,
        .immQ = ProcessNoise { 1.0, 1.0, 20.0 },
        .inImm = false,
        .run = &tracking::runModel<tracking::SingerModel>,
        .makeImmMode = &makeMode<tracking::SingerModel> },
} };

constexpr bool inOrder()
{
    for (int i = 0; i < kMotionModelCount; ++i)
        if (int(kModels[std::size_t(i)].id) != i)
            return false;
    return true;
}
static_assert(inOrder(), "kModels must list the models in MotionModel order");

} // namespace

bool ModelInfo::has(CommonComponent component) const noexcept
{
    return std::find(commonIndex.begin(), commonIndex.end(), int(component)) != commonIndex.end();
}

QString ModelInfo::qUnit(NoiseConvention convention) const
{
    return QString::fromUtf8(convention == NoiseConvention::Continuous ? qUnitContinuous : qUnitDiscrete);
}

QString ModelInfo::thirdUnit(NoiseConvention convention) const
{
    if (!third)
        return {};
    return QString::fromUtf8(
        convention == NoiseConvention::Continuous ? third->unitContinuous : third->unitDiscrete);
}

std::span<const ModelInfo> motionModels() noexcept
{
    static_assert(std::size(kModels) == std::size_t(kMotionModelCount));
    return kModels;
}

const ModelInfo &modelInfo(MotionModel model) noexcept
{
    const int i = std::clamp(int(model), 0, kMotionModelCount - 1);
    return kModels[std::size_t(i)];
}

const ModelInfo *modelInfo(SegmentModel model) noexcept
{
    const auto m = model.motion();
    return m ? &modelInfo(*m) : nullptr;
}

const ModelParameter *thirdParameter(SegmentModel model) noexcept
{
    const ModelInfo *info = modelInfo(model);
    return info && info->third ? &*info->third : nullptr;
}

QString motionModelNames()
{
    QStringList names;
    for (const ModelInfo &m : kModels)
        names << QLatin1String(m.name);
    return names.join(QStringLiteral(", "));
}

std::vector<SegmentModel> segmentModelChoices()
{
    std::vector<SegmentModel> out;
    for (const ModelInfo &m : kModels)
        out.push_back(m.id);
    out.push_back(SegmentModel::Excluded);
    return out;
}

QString segmentModelTitle(SegmentModel model)
{
    const ModelInfo *info = modelInfo(model);
    return QCoreApplication::translate(
        "MotionModel", info ? info->title : QT_TRANSLATE_NOOP("MotionModel", "Exclude"));
}

} // namespace skytrace
