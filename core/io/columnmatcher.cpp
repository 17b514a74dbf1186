#include "io/columnmatcher.h"

#include "util/oneline.h"

#include <algorithm>
#include <initializer_list>
#include <iterator>
#include <utility>

namespace skytrace {

namespace {

struct Normalized
{
    QString name;
    QString unit;
};

double unitScale(const QString &unit)
{
    if (unit == QLatin1String("feet") || unit == QLatin1String("ft") || unit == QLatin1String("foot"))
        return 0.3048;
    if (unit == QLatin1String("km"))
        return 1000.0;
    return 1.0;
}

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

} // namespace

int ColumnLayout::maxIndex() const { return std::max({ time, lat, lon, alt, sigma, name, djiDateTime }); }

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

std::optional<QString> ColumnMatcher::mappingProblem(const QHash<QString, QString> &explicitColumns)
{
    // Sorted: a QHash's order changes from run to run, the message must not.
    QStringList keys = explicitColumns.keys();
    keys.sort();
    for (qsizetype i = 0; i < keys.size(); ++i) {
        const QString role = keys[i].trimmed().toLower();
        const QString column = explicitColumns.value(keys[i]);
        if (column.trimmed().isEmpty()) // no mapping (match() skips it)
            continue;
        for (qsizetype j = i + 1; j < keys.size(); ++j) {
            const QString other = explicitColumns.value(keys[j]);
            if (other.trimmed().isEmpty())
                continue;
            if (keys[j].trimmed().toLower() == role)
                return QStringLiteral("role %1 is given twice (\"%2\" and \"%3\"); give each role one column")
                    .arg(excerpt(role), excerpt(keys[i]), excerpt(keys[j]));
            if (other == column)
                return QStringLiteral(
                    "column \"%1\" is given for both %2 and %3; each role needs a column of "
                    "its own")
                    .arg(excerpt(column), excerpt(role), excerpt(keys[j].trimmed().toLower()));
        }
    }
    return std::nullopt;
}

QStringList ColumnMatcher::roleNames()
{
    return { QStringLiteral("time"), QStringLiteral("lat"), QStringLiteral("lon"), QStringLiteral("alt"),
        QStringLiteral("sigma"), QStringLiteral("name") };
}

Expected<ColumnLayout> ColumnMatcher::match(
    const QStringList &header, InputRole role, const QHash<QString, QString> &explicitColumns)
{
    std::vector<Normalized> columns;
    columns.reserve(size_t(header.size()));
    for (const QString &h : header) {
        Normalized n;
        n.name = normalize(h, &n.unit);
        columns.push_back(n);
    }

    ColumnLayout layout;
    const bool dji = findColumnWithUnit(columns, "time", "millisecond") >= 0
        && findColumnWithUnit(columns, "datetime", "utc") >= 0 && findColumn(columns, { "latitude" }) >= 0
        && findColumn(columns, { "longitude" }) >= 0;
    if (dji && role != InputRole::Sensors) {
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
    } else {
        if (role == InputRole::Sensors) {
            layout.preset = QStringLiteral("sensors");
            layout.name = findColumn(columns, kNameAliases);
        } else {
            layout.time = findColumn(columns, kTimeAliases);
            layout.sigma = findColumn(columns, kSigmaAliases);
            layout.preset = role == InputRole::Estimates || layout.sigma >= 0 ? QStringLiteral("estimates")
                                                                              : QStringLiteral("generic");
        }
        layout.lat = findColumn(columns, kLatAliases);
        layout.lon = findColumn(columns, kLonAliases);
        layout.alt = findColumn(columns, kAltAliases);
    }

    if (const auto problem = mappingProblem(explicitColumns))
        return makeError(*problem);
    // Explicit mapping: raw header text first, then the normalized name.
    QStringList givenRoles;
    for (auto it = explicitColumns.cbegin(); it != explicitColumns.cend(); ++it) {
        const QString roleName = it.key().trimmed().toLower();
        const QString wanted = it.value();
        if (wanted.trimmed().isEmpty())
            continue;
        int index = int(header.indexOf(wanted));
        if (index < 0) {
            const QString n = normalize(wanted);
            for (size_t i = 0; i < columns.size() && index < 0; ++i)
                if (columns[i].name == n
                    || header[qsizetype(i)].trimmed().compare(wanted.trimmed(), Qt::CaseInsensitive) == 0)
                    index = int(i);
        }
        if (index < 0)
            return makeError(QStringLiteral("column \"%1\" given for %2 is not in the header (columns: %3)")
                                 .arg(excerpt(wanted), roleName, headerList(header)));
        if (roleName == QLatin1String("time")) {
            layout.time = index;
            layout.djiTime = false;
            layout.djiDateTime = -1;
        } else if (roleName == QLatin1String("lat")) {
            layout.lat = index;
        } else if (roleName == QLatin1String("lon")) {
            layout.lon = index;
        } else if (roleName == QLatin1String("alt")) {
            layout.alt = index;
        } else if (roleName == QLatin1String("sigma")) {
            layout.sigma = index;
        } else if (roleName == QLatin1String("name")) {
            layout.name = index;
        } else {
            return makeError(QStringLiteral("unknown column role \"%1\" (use %2)")
                                 .arg(excerpt(it.key()), roleNames().join(QStringLiteral(", "))));
        }
        givenRoles << roleName;
    }
    // One column, one role: two roles on a column (two spellings of its name, or one given and one
    // found by its name) read lat and lon from one column and printed a track along a diagonal.
    const std::pair<const char *, int> roles[] = { { "time", layout.time }, { "lat", layout.lat },
        { "lon", layout.lon }, { "alt", layout.alt }, { "sigma", layout.sigma }, { "name", layout.name } };
    for (std::size_t i = 0; i < std::size(roles); ++i) {
        for (std::size_t j = i + 1; j < std::size(roles); ++j) {
            if (roles[i].second < 0 || roles[i].second != roles[j].second)
                continue;
            const QString a = QLatin1String(roles[i].first), b = QLatin1String(roles[j].first);
            const QString column = excerpt(header.value(roles[i].second));
            const bool aGiven = givenRoles.contains(a), bGiven = givenRoles.contains(b);
            if (aGiven == bGiven)
                return makeError(QStringLiteral("column \"%1\" is given for both %2 and %3; each role needs "
                                                "a column of its own")
                                     .arg(column, a, b));
            const QString &given = aGiven ? a : b, &found = aGiven ? b : a;
            return makeError(
                QStringLiteral("column \"%1\" is given for %2 but is the %3 column (found by its "
                               "name); each role needs a column of its own: map %3 too")
                    .arg(column, given, found));
        }
    }
    if (layout.alt >= 0)
        layout.altScale = unitScale(columns[size_t(layout.alt)].unit);
    if (layout.sigma >= 0)
        layout.sigmaScale = unitScale(columns[size_t(layout.sigma)].unit);

    auto missing = [&](const char *what, const char *roleKey, std::initializer_list<const char *> aliases) {
        return makeError(
            QStringLiteral("no %1 column (expected one of: %2; or map role \"%3\" explicitly); "
                           "the header has: %4")
                .arg(QLatin1String(what), aliasList(aliases), QLatin1String(roleKey), headerList(header)));
    };
    if (layout.lat < 0)
        return missing("latitude", "lat", kLatAliases);
    if (layout.lon < 0)
        return missing("longitude", "lon", kLonAliases);
    if (role != InputRole::Sensors && layout.time < 0)
        return missing("time", "time", kTimeAliases);
    return layout;
}

} // namespace skytrace
