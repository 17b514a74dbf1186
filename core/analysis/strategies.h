#pragma once

// The side-by-side of localisation strategies (issue #15, docs/strategies.md): the paper's method
// and the alternatives Skytrace offers, each run over the same prepared data and compared over the
// SAME points — the paired points that every strategy estimates (the clean points inside a filtered
// segment of each segmentation) — with mean / p90 / max error, plus, for the strategies that find
// the glitches without the truth, the precision and recall of their rejections against the oracle
// threshold (an RF error above max_error_m).
//
//   paper        the project's segments, oracle cleaning, EKF (the paper's Tables III/IV)
//   gating       the project's segments, the NIS gate instead of the oracle (filter.gating)
//   imm          no segments: the IMM over the whole flight on the clean points
//   auto_truth   segments from the truth (autoSegment), oracle cleaning, EKF
//   auto_rf      segments from the RF estimates (autoSegmentFromRf), q and r per segment fitted by
//                the innovation likelihood on the estimates its outlier screen kept (starting from
//                the IMM's q and the segmenter's R), the NIS gate: nothing from the truth at all
//                (the field case)
//   smoother     the project's segments, oracle cleaning, RTS smoother
//   tuned        the project's segments, q fitted against the truth per segment (oracle tuning)
//   online       causal and truth-free: the IMM (FixedTurns) over the whole flight on every estimate,
//                gated on its mixture's NIS with restarts, its R adapted online (robustly, from a
//                prior of σ = kOnlinePriorSigmaM): no smoother, no future point, nothing from the truth
// Pure computation: the project is not changed.

#include "analysis/errorstatistics.h"
#include "analysis/prepareddata.h"
#include "project/project.h"

#include <QString>

#include <optional>
#include <span>
#include <vector>

namespace skytrace {

enum class Strategy
{
    Paper,
    Gating,
    Imm,
    AutoTruth,
    AutoRf,
    Smoother,
    Tuned,
    Online,
};

// The online strategy's IMM (docs/strategies.md, chosen by a grid on three simulated flights, not on
// the demo): R = σ² per axis until half its adaptive window (60 innovations) is filled, the IMM's
// default q scaled by 0.3, p_stay 0.95, turn modes at ±0.1, ±0.3, ±0.6 rad/s, the gate at 0.999.
inline constexpr double kOnlinePriorSigmaM = 10.0;
inline constexpr double kOnlineQScale = 0.3;
inline constexpr double kOnlinePStay = 0.95;
inline constexpr int kOnlineRWindow = 60;
inline constexpr double kOnlineGateProbability = 0.999;

struct StrategyInfo
{
    Strategy id;
    const char *key; // "auto_rf": strategies.csv
    const char *label; // "RF-only segments + gating": tables (translated in context "Strategy")
    const char *truthUse; // what it takes from the truth: "segments, q, r, glitches", … "nothing"
    bool findsGlitches; // rejects glitches without the truth (precision / recall reported)
};

std::span<const StrategyInfo> strategies() noexcept;
QString strategyLabel(Strategy s); // translated
QString strategyTruthUse(Strategy s); // translated

struct StrategyRow
{
    Strategy strategy = Strategy::Paper;
    ErrorStatistics stats; // over the common points
    int segments = 0; // filtered segments of its segmentation (0 for the IMM)
    // Glitch detection against the oracle over the common segments' paired points (findsGlitches
    // strategies only): rejected = refused by the gate.
    std::optional<double> glitchPrecision, glitchRecall;
    int rejected = 0;
    QString problem; // why it has no numbers (no point in common, a run that failed); empty if fine
};

struct StrategyComparison
{
    std::vector<StrategyRow> rows; // in strategies() order
    int paired = 0; // paired points of the flight
    int common = 0; // points every strategy estimates: the statistics are over these (a strategy
                    // that estimates no point at all has a problem and does not count)
    int glitches = 0; // oracle glitches among the paired points
    double maxErrorM = 0.0;
};

// The tables of it are written by export/strategytables.h.
StrategyComparison compareStrategies(const PreparedData &data, const Project &project);

} // namespace skytrace
