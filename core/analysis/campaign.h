#pragma once

// A campaign (issue #26, docs/campaigns.md): many flights analysed alike and reported together. A
// campaign is a `*.skytrace-campaign.json` file or a folder in the AERPAW dataset's layout
// (`<root>/<flight>/` holding `*vehicleOut*.txt`, `AADM*.csv`, …). Each flight is a project file or
// a flight folder; a flight folder becomes a project here (its vehicle log the truth, its Keysight
// CSV the estimates, no sensors, segments from the truth) through the project file's own reader, so
// that every setting is read, checked and named exactly as in a project file.
//
// The summaries are what the campaign tables show: per flight the RF and EKF errors over the same
// points (report.json overall.compared.raw / .clean), pooled over every flight's points, and the
// across-flight mean with a percentile-bootstrap interval (fixed seed: the same numbers every run).

#include "analysis/analysisresult.h"
#include "analysis/errorstatistics.h"
#include "analysis/tuning.h"
#include "project/project.h"
#include "util/expected.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

namespace skytrace {

inline constexpr int kCampaignVersion = 1; // "skytrace_campaign"
inline constexpr int kBootstrapResamples = 10000;
inline constexpr unsigned long long kBootstrapSeed = 26;

struct CampaignFlight
{
    QString name; // the folder's or the project's name (the row's `flight`, the output folder)
    QString path; // absolute: the project file or the flight folder
    bool isFolder = false;
    QString truthPath, estimatesPath; // a flight folder's files (estimates empty: none)
    QJsonObject settings; // the campaign's shared settings with this flight's overrides merged in
    QStringList warnings; // which of several files was picked
    std::optional<Error> problem; // a listed folder that cannot be a flight: its row fails
};

// "settings.tuning.protocol": how a campaign's q and r are fitted (docs/campaigns.md).
enum class TuningProtocol
{
    InSample, // each flight tuned on itself, as its project's "tuning" does (the default)
    LeaveOneFlightOut // q (and r) per model fitted on the other flights (analysis/leaveoneflightout.h)
};

struct Campaign
{
    QString filePath; // the campaign file; empty when a folder was given
    QString name;
    TuningProtocol protocol = TuningProtocol::InSample;
    // SHA-256 (hex) of the campaign file's bytes, or of a folder's path and its flights': what tells
    // the shards of one campaign from another's (--merge-campaign).
    QString digest;
    std::vector<CampaignFlight> flights; // in the campaign's order (a root's sub-folders by name)
    QStringList warnings; // sub-folders that are no flights
};

// The campaign file or folder. Errors (no flights, a key it does not know, two flights of one name)
// are one line naming the file.
Expected<Campaign> loadCampaign(const QString &fileOrFolder);

// The flight as a project: a project file with the campaign's settings over its own sections, or a
// flight folder's project (truth, estimates, automatic segments, the settings). Errors name the file.
Expected<Project> flightProject(const CampaignFlight &flight);

// Whether a folder is a flight in the dataset layout: it holds a `*vehicleOut*.txt`.
bool isFlightFolder(const QString &folder);

// One motion model's q (and r) fitted over the segments of one or more flights (tuneSeries).
struct ModelFit
{
    MotionModel model = MotionModel::CV;
    SegmentTuning fit; // fit.series: the segments, fit.points: their clean points
    int flights = 0; // the flights those segments are of
};

// One flight's numbers: RF and EKF over the same points, the raw run's (filtered segments) and the
// clean run's (their clean points), and the errors behind them for the pooled rows.
struct FlightSummary
{
    QString name;
    QString error; // set: the flight failed (one line), every number is absent
    bool hasEstimates = true;
    int k = 0; // paired points
    ErrorStatistics rfRaw, ekfRaw, rfClean, ekfClean;
    std::vector<double> rfRawErrors, ekfRawErrors, rfCleanErrors, ekfCleanErrors;
    // Leave-one-flight-out: the numbers above are the held-out run's (q, r fitted on the other
    // flights: heldOutFits); inSample the same flight with them fitted on itself (inSampleFits).
    std::shared_ptr<const FlightSummary> inSample;
    std::vector<ModelFit> heldOutFits, inSampleFits;
    bool ok() const { return error.isEmpty(); }
};

FlightSummary summarizeFlight(const QString &name, const AnalysisResult &result);
FlightSummary failedFlight(const QString &name, const QString &reason);

// 100 × (RF mean − EKF mean) / RF mean; NaN without both.
double improvementPercent(const ErrorStatistics &rf, const ErrorStatistics &estimator);

// One number of a row: its column name and how it is read from a summary (NaN where absent).
struct CampaignColumn
{
    const char *key; // "rf_clean_mean_m"
    const char *title; // "RF clean mean (m)"
    bool count; // k and n: summed in the pooled row, not averaged across flights
    double (*value)(const FlightSummary &);
};
// The columns of every campaign; with leave-one-flight-out tuning followed by the in-sample EKF's
// (`ekf_insample_raw_mean_m`, …, `improvement_insample_clean_pct`), the others being held out.
const std::vector<CampaignColumn> &campaignColumns(bool leaveOneFlightOut = false);

// The mean across flights of one column with its 95 % percentile-bootstrap interval (flights drawn
// with replacement, kBootstrapResamples times, std::mt19937_64 seeded with kBootstrapSeed).
struct AcrossFlights
{
    int n = 0; // flights with a value
    double mean = 0, low = 0, high = 0; // NaN for n = 0
};
AcrossFlights acrossFlights(std::vector<double> values);

struct CampaignSummary
{
    QString name;
    TuningProtocol protocol = TuningProtocol::InSample;
    TuningOptions tuning; // leave-one-flight-out: the fits' settings
    std::vector<FlightSummary> flights; // in the campaign's order
    FlightSummary pooled; // every point of every flight that did not fail
    std::vector<AcrossFlights> across; // per columns() entry (counts: n = 0)
    int failed = 0;
    bool leaveOneFlightOut() const { return protocol == TuningProtocol::LeaveOneFlightOut; }
    const std::vector<CampaignColumn> &columns() const { return campaignColumns(leaveOneFlightOut()); }
};
// Pooled and across-flight rows; with leave-one-flight-out the flights' inSample pooled likewise
// (pooled.inSample).
CampaignSummary summarizeCampaign(QString name, std::vector<FlightSummary> flights,
    TuningProtocol protocol = TuningProtocol::InSample, const TuningOptions &tuning = {});

} // namespace skytrace
