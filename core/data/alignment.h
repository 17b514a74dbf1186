#pragma once

// Pairs RF estimates with truth by time (DESIGN §4). Both inputs are in the local frame already and
// sorted by time. Unpaired estimates are counted, never silently lost.

#include "data/timestamp.h"

#include <Eigen/Core>
#include <QString>

#include <optional>
#include <vector>

namespace skytrace {

enum class AlignmentMode
{
    Exact,
    Nearest,
    Interpolate
};

QString alignmentModeName(AlignmentMode mode);
std::optional<AlignmentMode> parseAlignmentMode(const QString &name);

struct AlignmentSettings
{
    AlignmentMode mode = AlignmentMode::Interpolate;
    double toleranceS = 0.05; // nearest: max |Δt|
    double maxGapS = 0.5; // interpolate: max spacing of the bracketing truth samples
    double offsetS = 0.0; // added to every estimate time before pairing
    // "offset_s": "auto" — prepareData estimates the offset (analysis/offsetestimator.h) within
    // ±searchS and pairs with it; offsetS is then only the value shown before the estimate.
    bool offsetAuto = false;
    double searchS = 5.0;
};

// A local-frame sample: time and east/north position in metres.
struct LocalSample
{
    TimeNs t = 0;
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
};

struct PairedPoint
{
    int estimateIndex = -1; // index into the estimate series
    TimeNs t = 0; // estimate time after the offset
    Eigen::Vector2d truth; // truth position at t
    Eigen::Vector2d estimate;
};

// The truth as the alignment reads it: times (UTC ns) and local positions, structure of arrays.
// PreparedData's own vectors are viewed without a copy (a long flight's truth is the largest thing
// in memory: issue #14 asks for <= 100 bytes a truth row end to end); a vector of LocalSamples (tests,
// simulations) is copied into the series.
class TruthSeries
{
public:
    TruthSeries() noexcept = default; // no truth
    TruthSeries(const TimeNs *t, const double *x, const double *y, std::size_t n) noexcept
        : m_t(t)
        , m_x(x)
        , m_y(y)
        , m_n(n)
    { }
    TruthSeries(const std::vector<LocalSample> &samples); // NOLINT(google-explicit-constructor): a copy
    TruthSeries(const TruthSeries &) = delete;
    TruthSeries &operator=(const TruthSeries &) = delete;

    std::size_t size() const noexcept { return m_n; }
    bool empty() const noexcept { return m_n == 0; }
    const TimeNs *times() const noexcept { return m_t; }
    TimeNs t(std::size_t i) const noexcept { return m_t[i]; }
    Eigen::Vector2d p(std::size_t i) const noexcept { return { m_x[i], m_y[i] }; }

private:
    std::vector<TimeNs> m_ownT;
    std::vector<double> m_ownX, m_ownY;
    const TimeNs *m_t = nullptr;
    const double *m_x = nullptr;
    const double *m_y = nullptr;
    std::size_t m_n = 0;
};

struct AlignmentResult
{
    std::vector<PairedPoint> pairs;
    int unpaired = 0; // estimates that found no truth partner
    int outsideTruthSpan = 0; // of those, how many lie before the first or after the last truth sample
};

// Truth and estimates must each be sorted by time (the readers guarantee it).
AlignmentResult alignEstimatesToTruth(
    const TruthSeries &truth, const std::vector<LocalSample> &estimates, const AlignmentSettings &settings);

} // namespace skytrace
