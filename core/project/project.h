#pragma once

// The project: everything a user sets up for one experiment, as stored in a `*.skytrace.json` file
// (DESIGN §8, version 1). A plain value type: the GUI's document owns one and edits it through undo
// commands; the analysis pipeline reads it. Input paths are held absolute in memory and written
// relative to the project file on save, so Save As to another folder keeps them valid.
// Unknown keys of the file are kept (in `extra` members) and written back on save.

#include "data/alignment.h"
#include "data/track.h"
#include "geo/localframe.h"
#include "project/segmentationsettings.h"
#include "project/tuningsettings.h"
#include "tracking/filtersettings.h"
#include "tracking/noisedefaults.h"
#include "util/expected.h"

#include <QDate>
#include <QHash>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace skytrace {

// Limits of the values the project accepts (others are refused with the key named): beyond them the
// filter's covariances overflow to inf and its output turns to NaN, or a value means nothing. The
// ranges of q, r and a model's third parameter are tracking's (filtersettings.h, the registry).
inline constexpr double kMaxNoiseValue = kMaxProcessNoise; // a segment's q (per axis, and q_omega) and r (m²)
static_assert(kMaxProcessNoise == kMaxMeasurementNoise);
inline constexpr double kMaxInitSigma = 1e6; // filter.init sigma_v (m/s), sigma_a (m/s²), sigma_omega (rad/s)
inline constexpr double kMinInitSigma = 1e-6; // the same, from below: a σ of 1e-300 squares to 0
inline constexpr double kMaxAltitudeM = 1e5; // |alt| of an inline sensor (m)
// cleaning.max_error_m (m): 10,000 km, more than any error in a frame (1.5 × it is the CDF's axis).
inline constexpr double kMaxErrorM = 1e7;
// cleaning.timing_sigma_ns: the arrival-time σ per sensor behind the predicted σ of an estimate
// (issue #27); the default is the RF simulator's (sim::TruthRfSettings), the upper bound its range.
inline constexpr double kDefaultTimingSigmaNs = 15.0;
inline constexpr double kMaxCleaningTimingSigmaNs = 1000.0;

// One input file and how to read it.
struct InputSpec
{
    QString path; // absolute (resolved against the project file's folder)
    QString format = QStringLiteral("auto");
    QHash<QString, QString> columns; // role ("time", "lat", ...) -> column name
    QHash<QString, int> columnIndices; // role -> column index (0 = the first): files without a header
    std::optional<bool> header; // "header": false = the first row is data; absent = detect
    QString timeFormat = QStringLiteral("auto");
    // "auto": the format's own zone (America/New_York for the AERPAW vehicle log), else UTC.
    QString timezone = QStringLiteral("auto");
    QDate date; // for hh:mm:ss times
    double maxBadRows = 0.05; // fraction of invalid rows that makes the file an error
    QJsonObject extra; // unknown keys, kept on save
};

// The registry's name ("CV", …) or "excluded".
QString segmentModelName(SegmentModel model);
std::optional<SegmentModel> parseSegmentModel(const QString &text);
inline std::optional<MotionModel> toMotionModel(SegmentModel model) { return model.motion(); }

struct Segment
{
    QString name;
    double startS = 0.0; // seconds from t0, inclusive
    double endS = 0.0; // inclusive
    SegmentModel model = MotionModel::CV;
    std::optional<ProcessNoise> q; // nullopt: default from the truth in the segment (§6)
    std::optional<MeasurementNoise> r; // nullopt: default from the segment's clean errors (§6)
    QJsonObject extra;
    QJsonObject qExtra = {}, rExtra = {}; // unknown keys of its "q" and "r" objects
    // Identity within one open document (the GUI's selection follows it across splits, renames and
    // undo); 0 = not assigned yet. Not saved and not part of operator==: it is not a setting.
    quint64 id = 0;

    bool contains(double t) const { return t >= startS && t <= endS; }
    friend bool operator==(const Segment &a, const Segment &b)
    {
        auto sameQ = [](const std::optional<ProcessNoise> &x, const std::optional<ProcessNoise> &y) {
            return x.has_value() == y.has_value()
                && (!x || (x->qx == y->qx && x->qy == y->qy && x->third == y->third));
        };
        auto sameR = [](const std::optional<MeasurementNoise> &x, const std::optional<MeasurementNoise> &y) {
            return x.has_value() == y.has_value() && (!x || (x->rx == y->rx && x->ry == y->ry));
        };
        return a.name == b.name && a.startS == b.startS && a.endS == b.endS && a.model == b.model
            && sameQ(a.q, b.q) && sameR(a.r, b.r);
    }
};

enum class FrameOrigin
{
    Sensors,
    Truth,
    Explicit
};

struct FrameSettings
{
    FrameSpec spec;
    FrameOrigin origin = FrameOrigin::Sensors;
    double originLat = 0.0; // for Explicit
    double originLon = 0.0;
    QJsonObject extra;
    QJsonObject originExtra; // unknown keys of an explicit "origin": {"lat", "lon", …}
};

// "filter.imm": an IMM over {CV, CA, CT} on the whole flight, beside the segmented EKF (DESIGN §7).
// Its q per mode and its r come from the data over the whole flight (as a segment's do).
struct ImmOptions
{
    bool enabled = false;
    double pStay = 0.95;
    friend bool operator==(const ImmOptions &, const ImmOptions &) = default;
};

struct FilterConfig
{
    NoiseConvention noise = NoiseConvention::Continuous;
    FilterInit init;
    GatingOptions gating;
    bool smoother = false;
    AdaptiveR adaptiveR; // "filter.adaptive_r": innovation-adaptive R in every segment filter
    ImmOptions imm;
    // "filter.bounds" (physical bounds) and "filter.divergence" (NIS window, re-initialisation).
    DivergenceCriteria divergence;
    MeasurementNoisePreset rDefault = MeasurementNoisePreset::MeanSquare;
    QJsonObject extra;
    // Unknown keys of the sub-sections ("init", "gating", "adaptive_r", "imm", "bounds",
    // "divergence"), by name: the structs of core/tracking stay free of file-format members.
    QHash<QString, QJsonObject> sectionExtra = {};
};

// "basemap": a georeferenced raster drawn under the trajectory (path relative to the project file).
struct BasemapSpec
{
    QString path; // absolute once loaded
    double opacity = 0.8; // 0…1
    QJsonObject extra = {}; // unknown keys, kept on save
    friend bool operator==(const BasemapSpec &, const BasemapSpec &) = default;
};

// "export": how the outputs look (issue #30: read and checked at load like every other section, no
// longer taken from the unknown keys by the exporters). Absent keys keep the defaults and are not
// written back.
inline constexpr double kDefaultTrackToleranceM = 0.1;
inline constexpr double kMaxTrackToleranceM = 1000.0;
struct ExportSettings
{
    // "track_tolerance_m": the GPS truth line of tracks.* thinned to this many metres (Douglas–Peucker;
    // 0 = every sample), 0 … kMaxTrackToleranceM.
    std::optional<double> trackToleranceM;
    // "segment_colours": "okabe-ito" (colour-blind safe, the default) or "paper" (CT red, CA green,
    // CV yellow): the headless figures' and the Export dialog's default segment colours.
    std::optional<QString> segmentColours;
    QJsonObject extra = {}; // unknown keys, kept on save
    double trackToleranceOrDefault() const { return trackToleranceM.value_or(kDefaultTrackToleranceM); }
    bool paperColours() const { return segmentColours == QStringLiteral("paper"); }
};

struct Project
{
    static constexpr int kVersion = 1;

    QString filePath; // where it was loaded from / last saved to; empty for a new project

    InputSpec truth;
    InputSpec estimates; // path empty: a truth-only experiment (no RF estimates yet)
    InputSpec sensorsFile; // used when inlineSensors is empty
    std::vector<Sensor> inlineSensors; // "sensors": [ {name, lat, lon}, ... ]
    // The unknown keys of each inline sensor's object, by index (core's Sensor, which the readers
    // fill too, stays free of file-format members); missing entries have none.
    std::vector<QJsonObject> inlineSensorsExtra;
    bool sensorsInline = false;

    FrameSettings frame;
    AlignmentSettings alignment;
    double maxErrorM = 60.0; // cleaning.max_error_m: RF errors above it are glitches
    // cleaning.max_predicted_sigma_m (issue #27, off when absent): estimates whose σ predicted from the
    // sensor geometry at their own position (analysis.h, PredictedSigma) exceeds it are cleaned away
    // too. Needs the sensors' positions (prepareData refuses it without).
    std::optional<double> maxPredictedSigmaM;
    // cleaning.timing_sigma_ns: the arrival-time σ of that prediction; absent = kDefaultTimingSigmaNs
    // (written back only when set).
    std::optional<double> timingSigmaNs;
    double timingSigmaNsOrDefault() const { return timingSigmaNs.value_or(kDefaultTimingSigmaNs); }
    std::optional<BasemapSpec> basemap;
    std::optional<ExportSettings> exportSettings; // "export"; absent: the defaults
    FilterConfig filter;
    std::vector<Segment> segments;
    SegmentationSettings segmentation; // "segmentation": manual, or auto (segments from the truth)
    QJsonObject segmentationExtra;
    std::optional<TuningOptions> tuning; // "tuning": fit each segment's q (and r) at analysis; absent = none
    QJsonObject tuningExtra;

    QJsonObject extra; // unknown top-level keys
    QJsonObject alignmentExtra; // unknown keys of "alignment"
    QJsonObject cleaningExtra; // unknown keys of "cleaning"

    bool hasEstimates() const { return !estimates.path.isEmpty(); }

    // Display name: the file name without ".skytrace.json", or "Untitled".
    QString displayName() const;
    // The name to save it under: displayName() once it has a file, before that the flight's (the
    // truth file's base name: "dji-air2s-airdata" for dji-air2s-airdata.csv), else "Untitled".
    QString suggestedName() const;

    // Segments sorted, non-overlapping, valid times and noise values: nullopt if fine, else a message
    // naming the segment ("segments[2] \"S3\": end_s 10 is before start_s 12").
    std::optional<QString> validateSegments() const;
};

// Reads and validates a project file. Errors name the file and, for JSON syntax errors, the line.
Expected<Project> loadProject(const QString &path);
// Parses project JSON as if it had been read from `path` (relative paths resolve against its folder).
Expected<Project> parseProject(const QByteArray &json, const QString &path);
// The JSON of a project as it would be saved to `path` (input paths relative to that file's folder).
QByteArray serializeProject(const Project &project, const QString &path);
// Atomic save (QSaveFile): the old file stays intact if anything fails.
Status saveProject(const Project &project, const QString &path);

} // namespace skytrace
