#pragma once

// ColumnMatcher finds the columns (or attribute fields) of each role in a header (DESIGN §2):
// names are compared case-insensitively, without a unit suffix in parentheses and without
// surrounding spaces (" xSpeed(mph)" → "xspeed", unit "mph"). It detects the preset — generic,
// DJI AirData, Keysight N6854A geolocation, estimates, sensors, and for a file without a header the
// AERPAW vehicle log by the shape of its first row — and honours an explicit role → column mapping,
// by name or by index, which always wins over detection. Failures name the missing role and list
// the header's columns; the caller adds the file and line.

#include "io/readoptions.h"
#include "util/expected.h"

#include <QHash>
#include <QString>
#include <QStringList>

#include <optional>

namespace skytrace {

struct ColumnLayout
{
    // generic | dji-airdata | keysight-n6854a | estimates | sensors | aerpaw-vehicle | headerless
    QString preset;
    int time = -1; // column indices, -1 = absent
    int lat = -1;
    int lon = -1;
    int alt = -1;
    int sigma = -1;
    int name = -1;
    int validSensors = -1; // Keysight "Valid Sensors": kept per estimate (FixDetail)
    int sensorNames = -1; // Keysight "Sensor Names"
    int djiDateTime = -1; // DJI: datetime(utc), read from the first row with a GPS fix only
    bool djiTime = false; // time = first row's datetime(utc) + time(millisecond)
    bool djiNoFixRows = false; // rows at lat = lon = 0 are "no fix yet", dropped and counted
    double altScale = 1.0; // to metres (metresPerUnit: feet columns 0.3048)
    double sigmaScale = 1.0; // to a σ in metres (sigmaPerValue: a CEP column 1 / kCepPerSigma)
    // The zone of the format's times without a zone of their own (the AERPAW vehicle log's are the
    // testbed's local time); empty = UTC. ReadOptions::timezone "auto" takes it.
    QString timezone;
    int maxIndex() const;
};

// The top of a CSV file as the matcher sees it.
struct CsvHead
{
    QStringList header; // the column names; for a file without a header ColumnMatcher::indexName(i)
    bool headerless = false; // the first row is data
    QStringList firstRow; // the first data row's cells, for the shape of a file without a header
};

class ColumnMatcher
{
public:
    // Lower-case name without the "(unit)" suffix and spaces; the unit (lower case) to *unit.
    static QString normalize(const QString &header, QString *unit = nullptr);

    static Expected<ColumnLayout> match(const CsvHead &head, InputRole role,
        const QHash<QString, QString> &explicitColumns, const QHash<QString, int> &explicitIndices = {});
    // A file with this header (no index mapping).
    static Expected<ColumnLayout> match(
        const QStringList &header, InputRole role, const QHash<QString, QString> &explicitColumns);

    // The role names accepted in explicit mappings.
    static QStringList roleNames();
    // The layout's column of one of them (-1 = none, or not a role).
    static int roleColumn(const ColumnLayout &layout, const QString &role);

    // The zone of a preset's times without one of their own (ColumnLayout::timezone): America/New_York
    // for aerpaw-vehicle, UTC for keysight-n6854a, empty (UTC unless configured) for the others.
    static QString presetTimezone(const QString &preset);

    // "column 2": the name of column i (0-based) of a file without a header, as messages and the
    // import dialog show it.
    static QString indexName(int index);

    // Whether a first row is data rather than a header: every cell empty, a number, a date or time,
    // or a parenthesised tuple "(0,0,0)", and at least one a number. Names never are.
    static bool looksLikeData(const QStringList &cells);

    // An explicit mapping that gives one column (the same text, or the same index) to two roles, or one
    // role twice (keys equal but for case and blanks, by name or by index), or a negative index:
    // "column "lat" is given for both lat and lon; …", else nullopt. match() refuses these too, and
    // also a column that one role is given and another found by its name; this is the check of the
    // mapping alone (the project file's "columns").
    static std::optional<QString> mappingProblem(
        const QHash<QString, QString> &explicitColumns, const QHash<QString, int> &explicitIndices = {});
};

} // namespace skytrace
