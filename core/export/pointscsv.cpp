#include "export/pointscsv.h"

#include "export/atomicwrite.h"
#include "export/csvtext.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <utility>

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

namespace {

QByteArray header() { return pointsCsvColumns().join(QLatin1Char(',')).toUtf8() + '\n'; }

// Rows written straight into bytes (std::to_chars, no QString per cell: a long flight has millions):
// the same text as csvNumber / formatUtcMs / csvText give, which tst_tableexport checks.
class RowWriter
{
public:
    explicit RowWriter(const AnalysisResult &result)
    {
        for (const SegmentResult &s : result.segments)
            m_segments.push_back({ csvText(s.segment.name).toUtf8(), segmentModelName(s.model).toUtf8() });
    }

    const QByteArray &row(const PointResult &p)
    {
        m_row.clear();
        integer(p.k);
        m_row += ',';
        number(p.tS);
        m_row += ',';
        char time[24];
        const std::size_t n = formatUtcMs(p.t, time);
        if (n > 0)
            m_row.append(time, qsizetype(n));
        else
            m_row += formatUtcMs(p.t).toLatin1();
        m_row += ',';
        if (p.segment >= 0 && std::size_t(p.segment) < m_segments.size()) {
            m_row += m_segments[std::size_t(p.segment)].first;
            m_row += ',';
            m_row += m_segments[std::size_t(p.segment)].second;
        } else {
            m_row += ',';
        }
        for (const double v : { p.truth.x(), p.truth.y(), p.rf.x(), p.rf.y(), p.rfError }) {
            m_row += ',';
            number(v);
        }
        m_row += p.clean ? ",1" : ",0";
        for (const auto &[position, error] :
            { std::pair { &p.ekfRaw, p.ekfRawError }, std::pair { &p.ekfClean, p.ekfCleanError } }) {
            for (int i = 0; i < 3; ++i) {
                m_row += ',';
                if (*position)
                    number(i == 0 ? (*position)->x() : i == 1 ? (*position)->y() : error);
            }
        }
        m_row += p.gated ? ",1\n" : ",0\n";
        return m_row;
    }

private:
    void integer(int v)
    {
        char buf[16];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        m_row.append(buf, qsizetype(r.ptr - buf));
    }
    // csvNumber(v, 3): empty when not finite, no "-0.000".
    void number(double v)
    {
        if (!std::isfinite(v))
            return;
        char buf[64];
        const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
        const char *begin = buf;
        if (*begin == '-' && std::all_of(buf + 1, r.ptr, [](char c) { return c == '0' || c == '.'; }))
            ++begin;
        m_row.append(begin, qsizetype(r.ptr - begin));
    }

    std::vector<std::pair<QByteArray, QByteArray>> m_segments;
    QByteArray m_row;
};

} // namespace

QByteArray pointsCsv(const AnalysisResult &result)
{
    QByteArray out = header();
    out.reserve(out.size() + qsizetype(result.points.size()) * 200);
    RowWriter writer(result);
    for (const PointResult &p : result.points)
        out += writer.row(p);
    return out;
}

Status writePointsCsv(const AnalysisResult &result, const QString &path)
{
    AtomicFile file(path);
    if (Status s = file.open(); !s)
        return s;
    const QByteArray head = header();
    file.append(head.constData(), head.size());
    RowWriter writer(result);
    for (const PointResult &p : result.points) {
        const QByteArray &line = writer.row(p);
        file.append(line.constData(), line.size());
    }
    return file.commit();
}

} // namespace skytrace
