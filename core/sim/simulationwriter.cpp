#include "sim/simulationwriter.h"

#include <QDateTime>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QTimeZone>

#include <cmath>

namespace skytrace::sim {

namespace {

QByteArray number(double value, int decimals)
{
    if (!std::isfinite(value))
        return {};
    QByteArray text = QByteArray::number(value, 'f', decimals);
    if (text.startsWith('-') && text.count('0') == text.size() - 2) // "-0.00" → "0.00"
        text.remove(0, 1);
    return text;
}

Status writeFile(const QString &path, const QByteArray &bytes)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return makeError(QStringLiteral("cannot write: %1").arg(file.errorString()), path);
    if (file.write(bytes) != bytes.size() || !file.commit())
        return makeError(QStringLiteral("cannot write: %1").arg(file.errorString()), path);
    return Ok {};
}

} // namespace

QString SimulationWriter::isoTime(TimeNs t)
{
    const qint64 ms = t >= 0 ? t / kNsPerMs : -((-t + kNsPerMs - 1) / kNsPerMs);
    const QDateTime dt = QDateTime::fromMSecsSinceEpoch(ms, QTimeZone::utc());
    const QDate d = dt.date();
    const QTime tm = dt.time();
    return QString::asprintf("%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", d.year(), d.month(), d.day(), tm.hour(),
        tm.minute(), tm.second(), tm.msec());
}

QByteArray SimulationWriter::truthCsv(const SimulationResult &result)
{
    QByteArray out = "time,lat,lon,alt\n";
    out.reserve(int(result.truth.fixes.size()) * 48 + 32);
    for (const GeoFix &fix : result.truth.fixes) {
        out += isoTime(fix.t).toLatin1() + ',' + number(fix.lat, 8) + ',' + number(fix.lon, 8) + ','
            + number(fix.alt, 2) + '\n';
    }
    return out;
}

QByteArray SimulationWriter::estimatesCsv(const SimulationResult &result)
{
    QByteArray out = "time,lat,lon,sigma_m\n";
    out.reserve(int(result.estimates.size()) * 52 + 32);
    for (const SimulatedEstimate &e : result.estimates) {
        out += isoTime(e.fix.t).toLatin1() + ',' + number(e.fix.lat, 8) + ',' + number(e.fix.lon, 8) + ','
            + number(e.fix.sigma, 2) + '\n';
    }
    return out;
}

QByteArray SimulationWriter::sensorsCsv(const SimulationResult &result)
{
    QByteArray out = "name,lat,lon,alt\n";
    for (const Sensor &s : result.sensors)
        out += s.name.toUtf8() + ',' + number(s.lat, 8) + ',' + number(s.lon, 8) + ',' + number(s.alt, 2)
            + '\n';
    return out;
}

QByteArray SimulationWriter::projectJson(const SimulationResult &result, const SimulationFileNames &names)
{
    QJsonArray segments;
    for (const SimulatedSegment &s : result.segments) {
        segments.append(
            QJsonObject { { QStringLiteral("name"), s.name }, { QStringLiteral("start_s"), s.startS },
                { QStringLiteral("end_s"), s.endS }, { QStringLiteral("model"), s.model } });
    }
    const QJsonObject root {
        { QStringLiteral("skytrace"), 1 },
        { QStringLiteral("truth"),
            QJsonObject { { QStringLiteral("path"), names.truth },
                { QStringLiteral("format"), QStringLiteral("auto") },
                { QStringLiteral("columns"), QJsonObject {} },
                { QStringLiteral("time_format"), QStringLiteral("auto") },
                { QStringLiteral("timezone"), QStringLiteral("UTC") } } },
        { QStringLiteral("estimates"), QJsonObject { { QStringLiteral("path"), names.estimates } } },
        { QStringLiteral("sensors"), QJsonObject { { QStringLiteral("path"), names.sensors } } },
        { QStringLiteral("frame"),
            QJsonObject { { QStringLiteral("type"), QStringLiteral("enu") },
                { QStringLiteral("origin"), QStringLiteral("sensors") } } },
        { QStringLiteral("alignment"),
            QJsonObject { { QStringLiteral("mode"), QStringLiteral("interpolate") },
                { QStringLiteral("tolerance_s"), 0.05 }, { QStringLiteral("max_gap_s"), 0.5 },
                { QStringLiteral("offset_s"), 0 } } },
        { QStringLiteral("cleaning"), QJsonObject { { QStringLiteral("max_error_m"), 60 } } },
        { QStringLiteral("filter"),
            QJsonObject { { QStringLiteral("noise"), QStringLiteral("continuous") },
                { QStringLiteral("init"),
                    QJsonObject { { QStringLiteral("sigma_v"), 10 }, { QStringLiteral("sigma_a"), 3 },
                        { QStringLiteral("sigma_omega"), 0.3 } } },
                { QStringLiteral("gating"),
                    QJsonObject { { QStringLiteral("enabled"), false },
                        { QStringLiteral("probability"), 0.99 }, { QStringLiteral("max_consecutive"), 3 } } },
                { QStringLiteral("smoother"), false } } },
        { QStringLiteral("segments"), segments },
    };
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Status SimulationWriter::writeAll(
    const SimulationResult &result, const QString &directory, const SimulationFileNames &names)
{
    QDir dir(directory);
    if (!dir.mkpath(QStringLiteral(".")))
        return makeError(QStringLiteral("cannot create the output directory"), directory);
    const std::pair<QString, QByteArray> files[] = {
        { names.truth, truthCsv(result) },
        { names.estimates, estimatesCsv(result) },
        { names.sensors, sensorsCsv(result) },
        { names.project, projectJson(result, names) },
    };
    for (const auto &[name, bytes] : files) {
        Status status = writeFile(dir.filePath(name), bytes);
        if (!status)
            return status;
    }
    return Ok {};
}

} // namespace skytrace::sim
