#include "export/pointscsv.h"

#include "export/csvtext.h"

namespace skytrace {

QStringList pointsCsvColumns()
{
    return { QStringLiteral("k"), QStringLiteral("t_s"), QStringLiteral("time_utc"),
        QStringLiteral("segment"), QStringLiteral("model"), QStringLiteral("gps_x_m"),
        QStringLiteral("gps_y_m"), QStringLiteral("rf_x_m"), QStringLiteral("rf_y_m"),
        QStringLiteral("rf_err_m"), QStringLiteral("clean"), QStringLiteral("ekf_raw_x_m"),
        QStringLiteral("ekf_raw_y_m"), QStringLiteral("ekf_raw_err_m"), QStringLiteral("ekf_clean_x_m"),
        QStringLiteral("ekf_clean_y_m"), QStringLiteral("ekf_clean_err_m"), QStringLiteral("gated") };
}

QByteArray pointsCsv(const AnalysisResult &result)
{
    QByteArray out = pointsCsvColumns().join(QLatin1Char(',')).toUtf8() + '\n';
    out.reserve(out.size() + qsizetype(result.points.size()) * 200);
    const auto num = [](double v, int decimals) { return csvNumber(v, decimals); };
    for (const PointResult &p : result.points) {
        const SegmentResult *seg = p.segment >= 0 ? &result.segments[std::size_t(p.segment)] : nullptr;
        QStringList row;
        row << QString::number(p.k) << num(p.tS, 3) << formatUtcMs(p.t)
            << (seg ? csvText(seg->segment.name) : QString())
            << (seg ? segmentModelName(seg->model) : QString()) << num(p.truth.x(), 3) << num(p.truth.y(), 3)
            << num(p.rf.x(), 3) << num(p.rf.y(), 3) << num(p.rfError, 3) << QString::number(p.clean ? 1 : 0);
        row << (p.ekfRaw ? num(p.ekfRaw->x(), 3) : QString())
            << (p.ekfRaw ? num(p.ekfRaw->y(), 3) : QString())
            << (p.ekfRaw ? num(p.ekfRawError, 3) : QString());
        row << (p.ekfClean ? num(p.ekfClean->x(), 3) : QString())
            << (p.ekfClean ? num(p.ekfClean->y(), 3) : QString())
            << (p.ekfClean ? num(p.ekfCleanError, 3) : QString());
        row << QString::number(p.gated ? 1 : 0);
        out += row.join(QLatin1Char(',')).toUtf8();
        out += '\n';
    }
    return out;
}

} // namespace skytrace
