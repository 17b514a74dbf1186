#pragma once

// ColumnMatcher finds the columns (or attribute fields) of each role in a header (DESIGN §2):
// names are compared case-insensitively, without a unit suffix in parentheses and without
// surrounding spaces (" xSpeed(mph)" → "xspeed", unit "mph"). It detects the preset — generic,
// DJI AirData, estimates, sensors — and honours an explicit role → column mapping, which always
// wins over detection. Failures name the missing role and list the header's columns; the caller
// adds the file and line.

#include "io/readoptions.h"
#include "util/expected.h"

#include <QHash>
#include <QString>
#include <QStringList>

#include <optional>

namespace skytrace {

struct ColumnLayout
{
    QString preset; // generic | dji-airdata | estimates | sensors
    int time = -1; // column indices, -1 = absent
    int lat = -1;
    int lon = -1;
    int alt = -1;
    int sigma = -1;
    int name = -1;
    int djiDateTime = -1; // DJI: datetime(utc), read from the first row with a GPS fix only
    bool djiTime = false; // time = first row's datetime(utc) + time(millisecond)
    bool djiNoFixRows = false; // rows at lat = lon = 0 are "no fix yet", dropped and counted
    double altScale = 1.0; // to metres (feet columns: 0.3048)
    double sigmaScale = 1.0;
    int maxIndex() const;
};

class ColumnMatcher
{
public:
    // Lower-case name without the "(unit)" suffix and spaces; the unit (lower case) to *unit.
    static QString normalize(const QString &header, QString *unit = nullptr);

    static Expected<ColumnLayout> match(
        const QStringList &header, InputRole role, const QHash<QString, QString> &explicitColumns);

    // The role names accepted in explicit mappings.
    static QStringList roleNames();

    // An explicit mapping that gives one column (the same text) to two roles, or one role twice
    // (keys equal but for case and blanks): "column "lat" is given for both lat and lon; …", else
    // nullopt. match() refuses these too, and also a column that one role is given and another found
    // by its name; this is the check of the mapping alone (the project file's "columns").
    static std::optional<QString> mappingProblem(const QHash<QString, QString> &explicitColumns);
};

} // namespace skytrace
