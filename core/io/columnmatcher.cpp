#include "io/columnmatcher.h"

#include "data/timeparser.h"
#include "io/numberparser.h"
#include "io/trackassembler.h"
#include "util/oneline.h"

#include <algorithm>
#include <initializer_list>
#include <iterator>
#include <tuple>
#include <utility>

namespace skytrace {

namespace {

struct Normalized
{
    QString name;
    QString unit;
};

// First column whose normalized name is one of the aliases, in alias order (earlier alias wins).
int findColumn(const std::vector<Normalized> &columns, std::initializer_list<const char *> aliases)
{
    for (const char *alias : aliases) {
        const QLatin1String a(alias);
        for (size_t i = 0; i < columns.size(); ++i)
            if (columns[i].name == a)
                return int(i);
    }
    return -1;
}

int findColumnWithUnit(const std::vector<Normalized> &columns, const char *name, const char *unit)
{
    for (size_t i = 0; i < columns.size(); ++i)
        if (columns[i].name == QLatin1String(name) && columns[i].unit == QLatin1String(unit))
            return int(i);
    return -1;
}

QString aliasList(std::initializer_list<const char *> aliases)
{
    QStringList out;
    for (const char *a : aliases)
        out << QLatin1String(a);
    return out.join(QStringLiteral(", "));
}

QString headerList(const QStringList &header) { return excerptList(header); }

constexpr std::initializer_list<const char *> kTimeAliases = { "time", "timestamp", "datetime", "t" };
constexpr std::initializer_list<const char *> kLatAliases = { "lat", "latitude" };
constexpr std::initializer_list<const char *> kLonAliases = { "lon", "lng", "long", "longitude" };
constexpr std::initializer_list<const char *> kAltAliases
    = { "alt", "altitude", "height", "ele", "elevation" };
constexpr std::initializer_list<const char *> kSigmaAliases = { "sigma_m", "cep_m", "sigma", "cep" };
constexpr std::initializer_list<const char *> kNameAliases
    = { "name", "id", "sensor", "sensor_name", "sensor_id" };
constexpr std::initializer_list<const char *> kValidSensorsAliases = { "valid sensors", "valid_sensors" };
constexpr std::initializer_list<const char *> kSensorNamesAliases = { "sensor names", "sensor_names" };

// The AERPAW vehicle log (`*vehicleOut*.txt`, no header): sample, lon, lat, alt, "(r,p,y)", "(vx,vy,vz)",
// battery, local time, two integers.
constexpr int kVehicleFields = 10;
constexpr int kVehicleLon = 1, kVehicleLat = 2, kVehicleAlt = 3, kVehicleTime = 7;
constexpr int kVehicleAttitude = 4, kVehicleVelocity = 5;
constexpr const char *kVehicleZone = "America/New_York"; // the testbed's (Raleigh, NC)

bool isTuple(const QString &cell)
{
    const QString c = cell.trimmed();
    return c.size() >= 2 && c.startsWith(QLatin1Char('(')) && c.endsWith(QLatin1Char(')'));
}

bool isNumber(const QString &cell)
{
    const QByteArray utf8 = cell.toUtf8();
    double value = 0;
    return parseNumber(std::string_view(utf8.constData(), size_t(utf8.size())), false, value)
        == NumberStatus::Ok;
}

bool isTime(const QString &cell)
{
    const QByteArray utf8 = cell.trimmed().toUtf8();
    const std::string_view text(utf8.constData(), size_t(utf8.size()));
    TimeParser::CivilTime civil;
    return !text.empty() && (TimeParser::parseIsoLike(text, civil) || TimeParser::parseHms(text, civil));
}

bool isVehicleLog(const CsvHead &head)
{
    return head.headerless && head.firstRow.size() == kVehicleFields
        && isTuple(head.firstRow[kVehicleAttitude]) && isTuple(head.firstRow[kVehicleVelocity]);
}

// The roles of an explicit mapping and the layout's column of each, in the order of roleNames() and
// of the one-column-one-role check.
struct RoleColumn
{
    const char *role;
    int ColumnLayout::*column;
};
constexpr RoleColumn kRoleColumns[]
    = { { "time", &ColumnLayout::time }, { "lat", &ColumnLayout::lat }, { "lon", &ColumnLayout::lon },
          { "alt", &ColumnLayout::alt }, { "sigma", &ColumnLayout::sigma }, { "name", &ColumnLayout::name },
          { "valid_sensors", &ColumnLayout::validSensors }, { "sensor_names", &ColumnLayout::sensorNames } };

std::vector<Normalized> normalizedColumns(const CsvHead &head)
{
    std::vector<Normalized> columns;
    columns.reserve(size_t(head.header.size()));
    for (const QString &h : head.header) {
        Normalized n;
        if (!head.headerless) // "column 2" is no name to detect a role by
            n.name = ColumnMatcher::normalize(h, &n.unit);
        columns.push_back(n);
    }
    return columns;
}

bool hasColumns(const std::vector<Normalized> &columns, std::initializer_list<const char *> names)
{
    return std::all_of(
        names.begin(), names.end(), [&](const char *n) { return findColumn(columns, { n }) >= 0; });
}

bool isDjiAirData(const std::vector<Normalized> &columns)
{
    return findColumnWithUnit(columns, "time", "millisecond") >= 0
        && findColumnWithUnit(columns, "datetime", "utc") >= 0
        && hasColumns(columns, { "latitude", "longitude" });
}

void djiLayout(const std::vector<Normalized> &columns, ColumnLayout &layout)
{
    layout.preset = QStringLiteral("dji-airdata");
    layout.time = findColumnWithUnit(columns, "time", "millisecond");
    layout.djiDateTime = findColumnWithUnit(columns, "datetime", "utc");
    layout.djiTime = true;
    layout.djiNoFixRows = true;
    layout.lat = findColumn(columns, { "latitude" });
    layout.lon = findColumn(columns, { "longitude" });
    layout.alt = findColumn(columns, { "altitude_above_sealevel" });
    if (layout.alt < 0)
        layout.alt = findColumn(columns, { "height_above_takeoff" });
}

// Keysight N6854A geolocation export: "Meas ID,Algorithm,…,Latitude,Longitude,Elevation,RHO,CEP,
// Total Sensors,Valid Sensors,Overloaded Sensors,Sensor Names,Time,Comment", Time in UTC.
void keysightLayout(const std::vector<Normalized> &columns, ColumnLayout &layout)
{
    layout.preset = QStringLiteral("keysight-n6854a");
    layout.time = findColumn(columns, { "time" });
    layout.lat = findColumn(columns, { "latitude" });
    layout.lon = findColumn(columns, { "longitude" });
    layout.alt = findColumn(columns, { "elevation" });
    layout.sigma = findColumn(columns, { "cep" });
    layout.validSensors = findColumn(columns, kValidSensorsAliases);
    layout.sensorNames = findColumn(columns, kSensorNamesAliases);
}

void genericLayout(const std::vector<Normalized> &columns, InputRole role, ColumnLayout &layout)
{
    if (role == InputRole::Sensors) {
        layout.preset = QStringLiteral("sensors");
        layout.name = findColumn(columns, kNameAliases);
    } else {
        layout.time = findColumn(columns, kTimeAliases);
        layout.sigma = findColumn(columns, kSigmaAliases);
        if (role == InputRole::Estimates) {
            layout.validSensors = findColumn(columns, kValidSensorsAliases);
            layout.sensorNames = findColumn(columns, kSensorNamesAliases);
        }
        layout.preset = role == InputRole::Estimates || layout.sigma >= 0 ? QStringLiteral("estimates")
                                                                          : QStringLiteral("generic");
    }
    layout.lat = findColumn(columns, kLatAliases);
    layout.lon = findColumn(columns, kLonAliases);
    layout.alt = findColumn(columns, kAltAliases);
}

// The preset and the columns found by name (or, for the AERPAW vehicle log, by position).
ColumnLayout detectedLayout(const std::vector<Normalized> &columns, const CsvHead &head, InputRole role)
{
    ColumnLayout layout;
    const bool tracks = role != InputRole::Sensors;
    if (isVehicleLog(head) && tracks) {
        layout.preset = QStringLiteral("aerpaw-vehicle");
        layout.lon = kVehicleLon;
        layout.lat = kVehicleLat;
        layout.alt = kVehicleAlt;
        layout.time = kVehicleTime;
    } else if (head.headerless) {
        layout.preset = QStringLiteral("headerless");
    } else if (isDjiAirData(columns) && tracks) {
        djiLayout(columns, layout);
    } else if (hasColumns(columns, { "meas id", "cep", "latitude", "longitude", "time" }) && tracks) {
        keysightLayout(columns, layout);
    } else {
        genericLayout(columns, role, layout);
    }
    return layout;
}

// An explicit mapping: the role key as given and its column.
struct Wanted
{
    QString role;
    int index;
};

// The column of a mapping by name: the raw header text first, then the normalized name.
int columnNamed(const QStringList &header, const std::vector<Normalized> &columns, const QString &name)
{
    const int index = int(header.indexOf(name));
    if (index >= 0)
        return index;
    const QString n = ColumnMatcher::normalize(name);
    for (size_t i = 0; i < columns.size(); ++i)
        if ((!columns[i].name.isEmpty() && columns[i].name == n)
            || header[qsizetype(i)].trimmed().compare(name.trimmed(), Qt::CaseInsensitive) == 0)
            return int(i);
    return -1;
}

// The explicit mapping, by index, or by name; an Error for a column the file does not have.
Expected<std::vector<Wanted>> wantedColumns(const QStringList &header, const std::vector<Normalized> &columns,
    const QHash<QString, QString> &explicitColumns, const QHash<QString, int> &explicitIndices)
{
    std::vector<Wanted> wanted;
    for (auto it = explicitIndices.cbegin(); it != explicitIndices.cend(); ++it) {
        if (it.value() >= int(header.size()))
            return makeError(QStringLiteral("column index %1 given for %2 is not in the file (it has %3 "
                                            "columns, 0 to %4)")
                                 .arg(it.value())
                                 .arg(excerpt(it.key().trimmed().toLower()))
                                 .arg(header.size())
                                 .arg(header.size() - 1));
        wanted.push_back({ it.key(), it.value() });
    }
    for (auto it = explicitColumns.cbegin(); it != explicitColumns.cend(); ++it) {
        if (it.value().trimmed().isEmpty())
            continue;
        const int index = columnNamed(header, columns, it.value());
        if (index < 0)
            return makeError(QStringLiteral("column \"%1\" given for %2 is not in the header (columns: %3)")
                                 .arg(excerpt(it.value()), it.key().trimmed().toLower(), headerList(header)));
        wanted.push_back({ it.key(), index });
    }
    return wanted;
}

// The mapping over the detected layout; the roles it gave, or an Error for an unknown role.
Expected<QStringList> applyWanted(const std::vector<Wanted> &wanted, ColumnLayout &layout)
{
    QStringList givenRoles;
    for (const Wanted &w : wanted) {
        const QString roleName = w.role.trimmed().toLower();
        const auto role = std::find_if(std::begin(kRoleColumns), std::end(kRoleColumns),
            [&](const RoleColumn &r) { return roleName == QLatin1String(r.role); });
        if (role == std::end(kRoleColumns))
            return makeError(
                QStringLiteral("unknown column role \"%1\" (use %2)")
                    .arg(excerpt(w.role), ColumnMatcher::roleNames().join(QStringLiteral(", "))));
        layout.*(role->column) = w.index;
        if (role->column == &ColumnLayout::time) { // a time given is read as it is, not as DJI's
            layout.djiTime = false;
            layout.djiDateTime = -1;
        }
        givenRoles << roleName;
    }
    return givenRoles;
}

// One column, one role: two roles on a column (two spellings of its name, or one given and one
// found by its name) read lat and lon from one column and printed a track along a diagonal.
std::optional<Error> sharedColumnProblem(
    const ColumnLayout &layout, const QStringList &header, const QStringList &givenRoles)
{
    for (auto a = std::begin(kRoleColumns); a != std::end(kRoleColumns); ++a) {
        const int index = layout.*(a->column);
        for (auto b = a + 1; index >= 0 && b != std::end(kRoleColumns); ++b) {
            if (index != layout.*(b->column))
                continue;
            const QString ra = QLatin1String(a->role), rb = QLatin1String(b->role);
            const QString column = excerpt(header.value(index));
            const bool aGiven = givenRoles.contains(ra), bGiven = givenRoles.contains(rb);
            if (aGiven == bGiven)
                return makeError(QStringLiteral("column \"%1\" is given for both %2 and %3; each role needs "
                                                "a column of its own")
                                     .arg(column, ra, rb));
            return makeError(
                QStringLiteral("column \"%1\" is given for %2 but is the %3 column (found by its "
                               "name); each role needs a column of its own: map %3 too")
                    .arg(column, aGiven ? ra : rb, aGiven ? rb : ra));
        }
    }
    return std::nullopt;
}

// A role the layout still lacks: a file without a header needs each by index, one with a header by
// name or mapping.
std::optional<Error> missingRoleProblem(const ColumnLayout &layout, const CsvHead &head, InputRole role)
{
    const bool needsTime = role != InputRole::Sensors && layout.time < 0;
    if (head.headerless) {
        const char *missing = needsTime ? "time" : layout.lat < 0 ? "lat" : layout.lon < 0 ? "lon" : nullptr;
        if (!missing)
            return std::nullopt;
        return makeError(QStringLiteral("the file has no header (its first row is data: %1), so its "
                                        "columns are known by position only: map role \"%2\" by "
                                        "index, e.g. \"columns\": {\"time\": 0, \"lat\": 1, \"lon\": "
                                        "2} (0 is the first column)")
                             .arg(excerptList(head.firstRow), QLatin1String(missing)));
    }
    auto missing = [&](const char *what, const char *roleKey, std::initializer_list<const char *> aliases) {
        return makeError(QStringLiteral("no %1 column (expected one of: %2; or map role \"%3\" explicitly); "
                                        "the header has: %4")
                             .arg(QLatin1String(what), aliasList(aliases), QLatin1String(roleKey),
                                 headerList(head.header)));
    };
    if (layout.lat < 0)
        return missing("latitude", "lat", kLatAliases);
    if (layout.lon < 0)
        return missing("longitude", "lon", kLonAliases);
    if (needsTime)
        return missing("time", "time", kTimeAliases);
    return std::nullopt;
}

} // namespace

int ColumnLayout::maxIndex() const
{
    return std::max({ time, lat, lon, alt, sigma, name, validSensors, sensorNames, djiDateTime });
}

QString ColumnMatcher::normalize(const QString &header, QString *unit)
{
    QString name = header.trimmed();
    QString u;
    if (name.endsWith(QLatin1Char(')'))) {
        const qsizetype open = name.lastIndexOf(QLatin1Char('('));
        if (open > 0) {
            u = name.mid(open + 1, name.size() - open - 2).trimmed().toLower();
            name = name.left(open).trimmed();
        }
    }
    if (unit)
        *unit = u;
    return name.toLower();
}

QString ColumnMatcher::presetTimezone(const QString &preset)
{
    if (preset == QLatin1String("aerpaw-vehicle"))
        return QLatin1String(kVehicleZone);
    if (preset == QLatin1String("keysight-n6854a"))
        return QStringLiteral("UTC"); // the N6854A writes UTC
    return {};
}

QString ColumnMatcher::indexName(int index) { return QStringLiteral("column %1").arg(index); }

bool ColumnMatcher::looksLikeData(const QStringList &cells)
{
    bool number = false;
    for (const QString &cell : cells) {
        if (cell.trimmed().isEmpty() || isTuple(cell) || isTime(cell))
            continue;
        if (!isNumber(cell))
            return false;
        number = true;
    }
    return number;
}

std::optional<QString> ColumnMatcher::mappingProblem(
    const QHash<QString, QString> &explicitColumns, const QHash<QString, int> &explicitIndices)
{
    // One list of (role key, column) with the index mappings spelled as "column N": sorted, since a
    // QHash's order changes from run to run and the message must not.
    struct Given
    {
        QString key;
        QString column;
        bool byIndex = false;
    };
    std::vector<Given> given;
    for (auto it = explicitColumns.cbegin(); it != explicitColumns.cend(); ++it)
        if (!it.value().trimmed().isEmpty()) // no mapping (match() skips it)
            given.push_back({ it.key(), it.value(), false });
    for (auto it = explicitIndices.cbegin(); it != explicitIndices.cend(); ++it) {
        if (it.value() < 0)
            return QStringLiteral("the column index %1 given for %2 is negative (0 is the first column)")
                .arg(it.value())
                .arg(excerpt(it.key().trimmed().toLower()));
        given.push_back({ it.key(), indexName(it.value()), true });
    }
    std::sort(given.begin(), given.end(), [](const Given &a, const Given &b) {
        return std::tie(a.key, a.byIndex, a.column) < std::tie(b.key, b.byIndex, b.column);
    });
    for (std::size_t i = 0; i < given.size(); ++i) {
        const QString role = given[i].key.trimmed().toLower();
        for (std::size_t j = i + 1; j < given.size(); ++j) {
            if (given[j].key.trimmed().toLower() == role)
                return QStringLiteral("role %1 is given twice (\"%2\" and \"%3\"); give each role one column")
                    .arg(excerpt(role), excerpt(given[i].key), excerpt(given[j].key));
            if (given[j].column == given[i].column && given[j].byIndex == given[i].byIndex)
                return QStringLiteral("%1 is given for both %2 and %3; each role needs a column of its own")
                    .arg(given[i].byIndex ? given[i].column
                                          : QStringLiteral("column \"%1\"").arg(excerpt(given[i].column)),
                        excerpt(role), excerpt(given[j].key.trimmed().toLower()));
        }
    }
    return std::nullopt;
}

QStringList ColumnMatcher::roleNames()
{
    QStringList names;
    for (const RoleColumn &r : kRoleColumns)
        names << QLatin1String(r.role);
    return names;
}

int ColumnMatcher::roleColumn(const ColumnLayout &layout, const QString &role)
{
    for (const RoleColumn &r : kRoleColumns)
        if (role == QLatin1String(r.role))
            return layout.*(r.column);
    return -1;
}

Expected<ColumnLayout> ColumnMatcher::match(
    const QStringList &header, InputRole role, const QHash<QString, QString> &explicitColumns)
{
    return match(CsvHead { header, false, {} }, role, explicitColumns, {});
}

Expected<ColumnLayout> ColumnMatcher::match(const CsvHead &head, InputRole role,
    const QHash<QString, QString> &explicitColumns, const QHash<QString, int> &explicitIndices)
{
    const std::vector<Normalized> columns = normalizedColumns(head);
    ColumnLayout layout = detectedLayout(columns, head, role);
    if (const auto problem = mappingProblem(explicitColumns, explicitIndices))
        return makeError(*problem);
    const auto wanted = wantedColumns(head.header, columns, explicitColumns, explicitIndices);
    if (!wanted)
        return wanted.error();
    const auto givenRoles = applyWanted(*wanted, layout);
    if (!givenRoles)
        return givenRoles.error();
    if (auto problem = sharedColumnProblem(layout, head.header, *givenRoles))
        return *problem;
    layout.timezone = presetTimezone(layout.preset);
    if (layout.alt >= 0)
        layout.altScale = metresPerUnit(columns[size_t(layout.alt)].unit);
    if (layout.sigma >= 0)
        layout.sigmaScale
            = sigmaPerValue(columns[size_t(layout.sigma)].name, columns[size_t(layout.sigma)].unit);
    if (auto problem = missingRoleProblem(layout, head, role))
        return *problem;
    return layout;
}

} // namespace skytrace
