#pragma once

// Options and report of the input readers (DESIGN §2, project keys of §8). Plain values: the
// caller owns them; readers fill a ReadReport when given one and never keep pointers to either
// (nor to ReadOptions::progress, which must outlive the read).

#include <QDate>
#include <QDateTime>
#include <QHash>
#include <QMap>
#include <QString>
#include <QStringList>

#include <optional>

namespace skytrace {

class ProgressReporter;

enum class InputRole
{
    Truth,
    Estimates,
    Sensors
};

QString inputRoleName(InputRole role); // "truth", "estimates", "sensors"

struct ReadOptions
{
    QString format = QStringLiteral("auto"); // auto|csv|gpx|kml|geojson|gpkg|shp
    // Explicit column (or field) per role, overriding detection. Roles: time, lat, lon, alt, sigma, name,
    // valid_sensors, sensor_names (ColumnMatcher::roleNames()).
    QHash<QString, QString> columns;
    // The same by position, 0 = the first column (or field): how a file without a header is mapped.
    // A role is given by name or by index, not both.
    QHash<QString, int> columnIndices;
    // CSV: whether the first row is a header. nullopt = detect: a first row of numbers, times and
    // "(…)" tuples only is data, and the columns are then known by index alone.
    std::optional<bool> header;
    QString timeFormat = QStringLiteral("auto"); // auto|iso|datetime|epoch_s|epoch_ms|hms|relative
    // For times without a zone: UTC, +02:00, Europe/Berlin; "auto" = the format's own (America/New_York
    // for the AERPAW vehicle log, whose times are the testbed's local time), else UTC.
    QString timezone = QStringLiteral("auto");
    QDate date; // for hms times; also the base of relative times
    QDateTime timeBase; // base of relative times (overrides `date`)
    QString delimiter; // CSV: empty = detect among , ; TAB |
    double maxBadRowFraction = 0.05; // more invalid rows than this is a file error
    // Optional, caller-owned: told the fraction of the file read (per CSV block, per few thousand
    // features or KML elements); when cancelled the read ends with cancelledError().
    ProgressReporter *progress = nullptr;
};

// What a reader did. `messages` holds the first kMaxMessages row problems as "file:line: problem";
// `warnings` the file-level notes ("file: 116 rows without GPS fix dropped", "... sorted by time").
struct ReadReport
{
    static constexpr int kMaxMessages = 20;

    // generic | dji-airdata | keysight-n6854a | aerpaw-vehicle | estimates | sensors | headerless (CSV),
    // gpx | ogr | kml
    QString preset;
    QString timeFormat; // the format used (detected or given)
    // The zone the times without one of their own were read in ("America/New_York"); empty when the
    // times are absolute (epoch, relative, with a zone, DJI AirData's UTC) or the reader does not say.
    QString timezone;
    QString timeAnchor; // what absolute time was anchored on, where a format needs one (DJI AirData)
    QChar delimiter; // CSV only
    qint64 rowsRead = 0; // data rows (or features / track points) seen
    qint64 rowsKept = 0; // fixes (or sensors) returned
    qint64 rowsSkipped = 0; // invalid rows, counted per reason in skippedByReason
    qint64 noFixDropped = 0; // DJI rows at lat=lon=0 (not counted as invalid)
    qint64 duplicatesDropped = 0; // later rows with an already seen timestamp
    bool wasSorted = false; // the input was not in time order and was sorted (stable)
    QMap<QString, qint64> skippedByReason;
    QStringList messages;
    QStringList warnings;
};

} // namespace skytrace
