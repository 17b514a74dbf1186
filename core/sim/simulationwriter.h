#pragma once

// SimulationWriter writes a SimulationResult as the files an analyst would bring: truth CSV
// (time,lat,lon,alt), estimates CSV (time,lat,lon,sigma_m), sensors CSV (name,lat,lon,alt) and a
// version-1 project file (DESIGN §8) that points at them and lists the segments. Times are ISO 8601
// UTC with milliseconds and Z, lat/lon with 8 decimals, LF line endings: the bytes depend only on the
// result, so a fixed seed reproduces the files exactly. Files are written atomically (QSaveFile);
// failure is an Error naming the file.

#include "sim/experimentsimulator.h"
#include "util/expected.h"

#include <QByteArray>
#include <QString>

namespace skytrace::sim {

struct SimulationFileNames
{
    QString truth = QStringLiteral("truth.csv");
    QString estimates = QStringLiteral("estimates.csv");
    QString sensors = QStringLiteral("sensors.csv");
    QString project = QStringLiteral("demo.skytrace.json");
};

class SimulationWriter
{
public:
    static QByteArray truthCsv(const SimulationResult &result);
    static QByteArray estimatesCsv(const SimulationResult &result);
    static QByteArray sensorsCsv(const SimulationResult &result);
    // The project JSON; input paths are the (relative) file names.
    static QByteArray projectJson(const SimulationResult &result, const SimulationFileNames &names = {});

    // Writes all four files into directory (created if missing).
    static Status writeAll(
        const SimulationResult &result, const QString &directory, const SimulationFileNames &names = {});

    // "2024-05-14T14:03:07.120Z" (UTC, milliseconds; sub-millisecond digits are truncated).
    static QString isoTime(TimeNs t);
};

} // namespace skytrace::sim
