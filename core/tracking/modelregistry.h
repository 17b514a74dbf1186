#pragma once

// The motion-model registry: one ModelInfo per MotionModel, filled from the model's own type
// (tracking/<name>model.h) by modelregistry.cpp. Everything outside the models reads a model's
// properties from here — the project file (names, the third q parameter's key), validation, the
// default noise from truth, the per-segment filter, the NEES, the IMM's modes, the Parameters panel's
// fields and units, the menus, the band colours and the table export — so that adding a model is its
// file, an enumerator in tracking/motionmodel.h, one line in modelregistry.cpp and its test.

#include "tracking/commonstate.h"
#include "tracking/filtersettings.h"
#include "tracking/segmentfilter.h"

#include <QString>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace skytrace {

class ImmMode; // tracking/immmode.h

// A process-noise parameter beyond q.x and q.y, held in ProcessNoise::third.
struct ModelParameter
{
    const char *key = nullptr; // project-file key under "q" ("omega")
    const char *label = nullptr; // UI label, translated in context "MotionModel" ("q ω")
    const char *unitContinuous = nullptr; // by noise convention
    const char *unitDiscrete = nullptr;
    double defaultValue = 0.01; // when a segment's q omits it
    double minimum = 0.0, maximum = 0.0; // the Parameters panel's range
    int decimals = 4;
    // True: the default from truth is var ω of the truth track (DESIGN §6); false: defaultValue.
    bool fromTruthTurnRate = false;
    // The values validate() and the project file accept: those on which the model's F and Q are
    // finite (see the model's header), within what the parameter can mean (a variance: the q range of
    // filtersettings.h).
    double lowest = kMinProcessNoise, highest = kMaxProcessNoise;
};

// What DESIGN §6 derives a model's default q.x, q.y from.
enum class TruthNoise
{
    VelocityVariance, // var of the first differences (CV, CT)
    AccelerationVariance // var of the second differences (CA)
};

struct ModelInfo
{
    MotionModel id;
    const char *name; // "CV": project file, tables, reports (never translated)
    const char *title; // "Constant velocity (CV)": menus, translated in context "MotionModel"
    std::span<const int> commonIndex; // the model's state components, as CommonState indices
    const char *qUnitContinuous; // units of q.x, q.y by noise convention
    const char *qUnitDiscrete;
    std::optional<ModelParameter> third;
    bool usesSigmaA; // the initial covariance uses init.sigma_a / init.sigma_omega
    bool usesSigmaOmega;
    TruthNoise truthNoise;
    std::uint32_t colour; // 0xRRGGBB: the LaTeX table's cell colour (the paper's for CV, CA, CT)
    std::uint32_t plotColour; // 0xRRGGBB: timeline bands and legends (Okabe–Ito, colour-blind safe)
    ProcessNoise immQ; // the IMM's default q for this mode (docs/imm.md)
    bool inImm; // one of the modes of the IMM over the whole flight

    // runSegmentFilter for this model (see segmentfilter.h for the contract).
    void (*run)(std::span<const Measurement>, const FilterSettings &, std::vector<FilterPoint> &,
        std::vector<FilterPoint> *) noexcept;
    // A fresh IMM mode running this model's EKF.
    std::unique_ptr<ImmMode> (*makeImmMode)(
        const ProcessNoise &, NoiseConvention, const MeasurementNoise &, const FilterInit &);

    int stateSize() const noexcept { return int(commonIndex.size()); }
    bool has(CommonComponent component) const noexcept;
    QString qUnit(NoiseConvention convention) const;
    QString thirdUnit(NoiseConvention convention) const; // empty without a third parameter
};

// Every model, in MotionModel order.
std::span<const ModelInfo> motionModels() noexcept;
const ModelInfo &modelInfo(MotionModel model) noexcept;
// nullptr for SegmentModel::Excluded.
const ModelInfo *modelInfo(SegmentModel model) noexcept;
// The model's third q parameter, nullptr if it has none or is Excluded.
const ModelParameter *thirdParameter(SegmentModel model) noexcept;
// "CV, CA, CT" (for messages listing the valid names).
QString motionModelNames();
// What a segment can be set to: every model, then Excluded (menus, combo boxes).
std::vector<SegmentModel> segmentModelChoices();
// The translated title ("Constant velocity (CV)", …, "Exclude") for menus.
QString segmentModelTitle(SegmentModel model);

} // namespace skytrace
