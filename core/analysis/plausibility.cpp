#include "analysis/plausibility.h"

#include "io/inputquality.h"

#include <QFile>
#include <QFileInfo>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#ifdef Q_OS_UNIX
#include <sys/stat.h>
#endif

namespace skytrace {

namespace {

constexpr double kEarthRadiusM = 6'371'008.8; // mean radius (IUGG)
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180.0;

double wrap180(double degrees) { return std::remainder(degrees, 360.0); } // [-180, 180]

// The middle element (upper median); NaN counts as infinitely far.
double medianOf(std::vector<double> v)
{
    if (v.empty())
        return kInf;
    for (double &x : v)
        if (std::isnan(x))
            x = kInf;
    const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

QString formatDistance(double metres)
{
    if (!std::isfinite(metres))
        return QStringLiteral("more than 20000 km");
    return metres < 1000.0 ? QStringLiteral("%1 m").arg(metres, 0, 'f', 1)
                           : QStringLiteral("%1 km").arg(metres / 1000.0, 0, 'f', 1);
}

// The truth's box in latitude and in longitude east of its first fix (across ±180° alike).
struct GeoExtent
{
    double minLat = kInf, maxLat = -kInf;
    double refLon = 0.0;
    double minEast = kInf, maxEast = -kInf; // degrees east of refLon, in [-180, 180]

    explicit GeoExtent(const std::vector<GeoFix> &fixes)
    {
        if (fixes.empty())
            return;
        refLon = fixes.front().lon;
        for (const GeoFix &f : fixes) {
            minLat = std::min(minLat, f.lat);
            maxLat = std::max(maxLat, f.lat);
            const double east = wrap180(f.lon - refLon);
            minEast = std::min(minEast, east);
            maxEast = std::max(maxEast, east);
        }
    }
    bool empty() const { return !(minLat <= maxLat); }
    // From a point to the nearest point of the box (0 inside it).
    double distanceM(double lat, double lon) const
    {
        const double nearestLat = std::clamp(lat, minLat, maxLat);
        const double nearestEast = std::clamp(wrap180(lon - refLon), minEast, maxEast);
        return greatCircleDistanceM(lat, lon, nearestLat, refLon + nearestEast);
    }
};

// What may have gone wrong with an estimate's coordinates: each is tested for the hint.
enum class Hypothesis
{
    AsRead,
    Swapped,
    NegatedLon,
    NegatedLat
};

// The fix's lat/lon under a hypothesis; false when it gives no position (a longitude > 90° as lat).
bool positionUnder(Hypothesis h, const GeoFix &f, double &lat, double &lon)
{
    lat = f.lat;
    lon = f.lon;
    switch (h) {
    case Hypothesis::AsRead:
        break;
    case Hypothesis::Swapped:
        std::swap(lat, lon);
        break;
    case Hypothesis::NegatedLon:
        lon = -lon;
        break;
    case Hypothesis::NegatedLat:
        lat = -lat;
        break;
    }
    return std::abs(lat) <= 90.0 && std::abs(lon) <= 180.0;
}

// At most this many estimates are looked at (evenly spread): the median of 10,000 is exact enough for
// a limit of kilometres, and the check costs nothing on a long flight.
constexpr std::size_t kMaxSamples = 10'001;

std::size_t strideFor(std::size_t n) { return std::max<std::size_t>(1, (n + kMaxSamples - 1) / kMaxSamples); }

// The median distance from the estimates to the truth: at the pairs' times (the truth fix nearest
// each pair's time: at GPS rates within a metre of the interpolated truth), or, without pairs,
// between the median positions of the two.
class TruthDistance
{
public:
    TruthDistance(const Experiment &experiment, const std::vector<PairedPoint> &pairs)
        : m_truth(experiment.truth.fixes)
        , m_estimates(experiment.estimates.fixes)
        , m_pairs(pairs)
        , m_refLon(m_truth.front().lon)
    {
        if (m_pairs.empty()) {
            std::vector<double> lats, easts;
            for (std::size_t i = 0; i < m_truth.size(); i += strideFor(m_truth.size())) {
                lats.push_back(m_truth[i].lat);
                easts.push_back(wrap180(m_truth[i].lon - m_refLon));
            }
            m_truthLat = medianOf(std::move(lats));
            m_truthLon = m_refLon + medianOf(std::move(easts));
        }
    }

    double operator()(Hypothesis h) const
    {
        double lat = 0.0, lon = 0.0;
        if (!m_pairs.empty()) {
            std::vector<double> d;
            for (std::size_t i = 0; i < m_pairs.size(); i += strideFor(m_pairs.size())) {
                const PairedPoint &p = m_pairs[i];
                if (!positionUnder(h, m_estimates[std::size_t(p.estimateIndex)], lat, lon)) {
                    d.push_back(kInf);
                    continue;
                }
                const GeoFix &truth = nearestTruth(p.t);
                d.push_back(greatCircleDistanceM(lat, lon, truth.lat, truth.lon));
            }
            return medianOf(std::move(d));
        }
        std::vector<double> lats, easts;
        std::size_t seen = 0;
        for (std::size_t i = 0; i < m_estimates.size(); i += strideFor(m_estimates.size()), ++seen) {
            if (!positionUnder(h, m_estimates[i], lat, lon))
                continue;
            lats.push_back(lat);
            easts.push_back(wrap180(lon - m_refLon));
        }
        if (lats.size() * 2 < seen)
            return kInf; // most give no position under this hypothesis
        return greatCircleDistanceM(
            medianOf(std::move(lats)), m_refLon + medianOf(std::move(easts)), m_truthLat, m_truthLon);
    }

private:
    const GeoFix &nearestTruth(TimeNs t) const
    {
        const auto after = std::lower_bound(
            m_truth.begin(), m_truth.end(), t, [](const GeoFix &f, TimeNs v) { return f.t < v; });
        if (after == m_truth.begin())
            return *after;
        if (after == m_truth.end())
            return m_truth.back();
        const auto before = after - 1;
        return t - before->t <= after->t - t ? *before : *after;
    }

    const std::vector<GeoFix> &m_truth;
    const std::vector<GeoFix> &m_estimates;
    const std::vector<PairedPoint> &m_pairs;
    double m_refLon;
    double m_truthLat = 0.0, m_truthLon = 0.0;
};

// Why estimates are far from the truth, as far as the data tells.
QString likelyCause(const Experiment &experiment, const TruthDistance &distance)
{
    struct Candidate
    {
        Hypothesis hypothesis;
        const char *what;
    };
    const Candidate candidates[] = {
        { Hypothesis::Swapped, "lat and lon look swapped (swapped back" },
        { Hypothesis::NegatedLon, "the longitude's sign looks wrong (negated" },
        { Hypothesis::NegatedLat, "the latitude's sign looks wrong (negated" },
    };
    const Candidate *best = nullptr;
    double bestM = kInf;
    for (const Candidate &c : candidates) {
        const double d = distance(c.hypothesis);
        if (d <= kMaxMedianEstimateDistanceM && d < bestM) {
            best = &c;
            bestM = d;
        }
    }
    if (best)
        return QStringLiteral("%1, they are %2 from it)")
            .arg(QLatin1String(best->what), formatDistance(bestM));

    const std::vector<GeoFix> &fixes = experiment.estimates.fixes;
    std::size_t equal = 0, nearNull = 0, seen = 0;
    for (std::size_t i = 0; i < fixes.size(); i += strideFor(fixes.size()), ++seen) {
        equal += fixes[i].lat == fixes[i].lon;
        nearNull += std::abs(fixes[i].lat) < 1.0 && std::abs(fixes[i].lon) < 1.0;
    }
    if (equal * 100 >= seen * 99)
        return QStringLiteral("lat equals lon in every row: one column mapped to both? check \"columns\"");
    if (nearNull * 2 > seen)
        return QStringLiteral("they lie near 0°, 0°: degrees read as metres? check the file's CRS");
    return QStringLiteral("check the columns or the CRS");
}

} // namespace

double greatCircleDistanceM(double lat1, double lon1, double lat2, double lon2)
{
    // Haversine: well conditioned for small and for large distances alike.
    const double sLat = std::sin(0.5 * (lat2 - lat1) * kDeg);
    const double sLon = std::sin(0.5 * (lon2 - lon1) * kDeg);
    const double h = sLat * sLat + std::cos(lat1 * kDeg) * std::cos(lat2 * kDeg) * sLon * sLon;
    return 2.0 * kEarthRadiusM * std::asin(std::min(1.0, std::sqrt(h)));
}

bool isSameFile(const QString &a, const QString &b)
{
    if (a.isEmpty() || b.isEmpty())
        return false;
    const QFileInfo fa(a), fb(b);
    if (!fa.exists() || !fb.exists())
        return false;
    if (fa.canonicalFilePath() == fb.canonicalFilePath())
        return true;
#ifdef Q_OS_UNIX
    // A hard link has a path of its own.
    struct stat sa = {}, sb = {};
    return ::stat(QFile::encodeName(a).constData(), &sa) == 0
        && ::stat(QFile::encodeName(b).constData(), &sb) == 0 && sa.st_dev == sb.st_dev
        && sa.st_ino == sb.st_ino;
#else
    return false;
#endif
}

std::optional<QString> estimatesAreTruthFileProblem(const QString &truthPath, const QString &estimatesPath)
{
    if (!isSameFile(truthPath, estimatesPath))
        return std::nullopt;
    return QStringLiteral("the estimates are the truth file itself (\"truth\" names the same file): "
                          "every error would be 0; point \"estimates\" at the RF estimates");
}

std::optional<QString> gpsLikeEstimatesWarning(const Track &estimates)
{
    double intervalS = 0.0;
    if (!looksLikeGpsTrack(estimates, &intervalS))
        return std::nullopt;
    return QStringLiteral("%1: the estimates look like a GPS track (%2 Hz, sub-metre smooth): is this "
                          "the flight log? RF estimates come at ~1 Hz with errors of metres")
        .arg(estimates.sourcePath)
        .arg(1.0 / intervalS, 0, 'g', 3);
}

int dropImplausibleSensors(
    std::vector<Sensor> &sensors, const Track &truth, const QString &source, ReadReport &report)
{
    const GeoExtent extent(truth.fixes);
    QStringList dropped;
    int count = 0;
    const auto implausible = [&](const Sensor &s) {
        QString why;
        if (s.lat == 0.0 && s.lon == 0.0) {
            why = QStringLiteral("at 0, 0 (no fix)");
        } else if (!extent.empty()) {
            const double d = extent.distanceM(s.lat, s.lon);
            if (!(d <= kMaxSensorDistanceM))
                why = QStringLiteral("%1 from the flight").arg(formatDistance(d));
        }
        if (why.isEmpty())
            return false;
        ++count;
        if (dropped.size() < 4)
            dropped << QStringLiteral("\"%1\" %2").arg(oneLine(s.name, 40), why);
        else if (dropped.size() == 4)
            dropped << QStringLiteral("…");
        return true;
    };
    std::erase_if(sensors, implausible);
    if (count == 0)
        return 0;
    report.warnings << (count == 1 ? QStringLiteral("%1: sensor %2: dropped").arg(source, dropped.front())
                                   : QStringLiteral("%1: %2 sensors dropped: %3")
                                         .arg(source)
                                         .arg(count)
                                         .arg(dropped.join(QStringLiteral(", "))));
    return count;
}

std::optional<Error> checkEstimatesAgainstTruth(
    const Experiment &experiment, const std::vector<PairedPoint> &pairs)
{
    if (experiment.estimates.fixes.empty() || experiment.truth.fixes.empty())
        return std::nullopt;
    const QString &file = experiment.estimates.sourcePath;
    const TruthDistance distance(experiment, pairs);
    const double median = distance(Hypothesis::AsRead);
    if (!(median <= kMaxMedianEstimateDistanceM)) {
        const QString what = pairs.empty()
            ? QStringLiteral("the estimates lie %1 from the truth (median positions) and pair with none of "
                             "it in time")
            : QStringLiteral("the estimates are a median %1 from the truth at the same times");
        return makeError(QStringLiteral("%1: not estimates of this flight; %2")
                             .arg(what.arg(formatDistance(median)), likelyCause(experiment, distance)),
            file);
    }
    if (pairs.size() < 3)
        return std::nullopt;
    std::vector<double> errors;
    errors.reserve(pairs.size());
    std::size_t coincident = 0;
    for (const PairedPoint &p : pairs) {
        errors.push_back((p.estimate - p.truth).norm());
        coincident += errors.back() < kCoincidentErrorM;
    }
    if (double(coincident) < kCoincidentShare * double(pairs.size()))
        return std::nullopt;
    return makeError(QStringLiteral("the estimates coincide with the truth (%1 of %2 paired points within "
                                    "%3 cm, median error %4 m): a copy of the GPS log, not RF estimates")
                         .arg(coincident)
                         .arg(pairs.size())
                         .arg(kCoincidentErrorM * 100.0, 0, 'g', 3)
                         .arg(medianOf(std::move(errors)), 0, 'f', 3),
        file);
}

} // namespace skytrace
