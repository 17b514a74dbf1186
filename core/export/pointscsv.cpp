#include "export/pointscsv.h"

#include "export/csvtext.h"
#include "util/atomicwrite.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <utility>

namespace skytrace {

namespace {

// The estimators with the three columns of DESIGN §9, in that order; every other enabled estimator
// follows after "gated" with the same three columns.
constexpr Estimator kDesignColumns[] = { Estimator::EkfRaw, Estimator::EkfClean };

bool isDesignColumn(Estimator e)
{
    return std::find(std::begin(kDesignColumns), std::end(kDesignColumns), e) != std::end(kDesignColumns);
}

std::vector<Estimator> extraEstimators(const AnalysisResult &result)
{
    std::vector<Estimator> out;
    for (const Estimator e : result.enabledEstimators())
        if (!isDesignColumn(e))
            out.push_back(e);
    return out;
}

void addColumns(QStringList &columns, Estimator e)
{
    const QString key = QLatin1String(estimatorInfo(e).key);
    columns << key + QStringLiteral("_x_m") << key + QStringLiteral("_y_m") << key + QStringLiteral("_err_m");
}

// Which of the estimates' own attributes some paired estimate has (its column is written then).
struct InputColumns
{
    bool sigma = false;
    bool validSensors = false;
    bool sensorNames = false;
};

InputColumns inputColumns(const AnalysisResult &result, const Experiment *inputs)
{
    InputColumns out;
    if (!inputs)
        return out;
    const std::vector<GeoFix> &fixes = inputs->estimates.fixes;
    for (const PointResult &p : result.points) {
        if (p.estimateIndex < 0 || std::size_t(p.estimateIndex) >= fixes.size())
            continue;
        out.sigma = out.sigma || std::isfinite(fixes[std::size_t(p.estimateIndex)].sigma);
        if (out.sigma && inputs->estimates.details.empty())
            break;
    }
    for (const FixDetail &d : inputs->estimates.details) {
        out.validSensors = out.validSensors || d.validSensors >= 0;
        out.sensorNames = out.sensorNames || !d.sensorNames.isEmpty();
    }
    return out;
}

} // namespace

QStringList pointsCsvColumns(const AnalysisResult &result, const Experiment *inputs)
{
    QStringList columns { QStringLiteral("k"), QStringLiteral("t_s"), QStringLiteral("time_utc"),
        QStringLiteral("segment"), QStringLiteral("model"), QStringLiteral("gps_x_m"),
        QStringLiteral("gps_y_m"), QStringLiteral("rf_x_m"), QStringLiteral("rf_y_m"),
        QStringLiteral("rf_err_m"), QStringLiteral("clean") };
    for (const Estimator e : kDesignColumns)
        addColumns(columns, e);
    columns << QStringLiteral("gated");
    for (const Estimator e : extraEstimators(result))
        addColumns(columns, e);
    const InputColumns input = inputColumns(result, inputs);
    if (input.sigma)
        columns << QStringLiteral("rf_sigma_m");
    if (input.validSensors)
        columns << QStringLiteral("rf_valid_sensors");
    if (input.sensorNames)
        columns << QStringLiteral("rf_sensor_names");
    return columns;
}

namespace {

QByteArray header(const AnalysisResult &result, const Experiment *inputs)
{
    return pointsCsvColumns(result, inputs).join(QLatin1Char(',')).toUtf8() + '\n';
}

// Rows written straight into bytes (std::to_chars, no QString per cell: a long flight has millions):
// the same text as csvNumber / formatUtcMs / csvText give, which tst_tableexport checks.
class RowWriter
{
public:
    RowWriter(const AnalysisResult &result, const Experiment *inputs)
        : m_extra(extraEstimators(result))
        , m_inputs(inputs)
        , m_inputColumns(inputColumns(result, inputs))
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
        for (const Estimator e : kDesignColumns)
            estimator(p, e);
        m_row += p.gated ? ",1" : ",0";
        for (const Estimator e : m_extra)
            estimator(p, e);
        if (m_inputs && (m_inputColumns.sigma || m_inputColumns.validSensors || m_inputColumns.sensorNames)) {
            const EstimateAttributes a = estimateAttributes(*m_inputs, p.estimateIndex);
            if (m_inputColumns.sigma) {
                m_row += ',';
                number(a.sigmaM);
            }
            if (m_inputColumns.validSensors) {
                m_row += ',';
                if (a.validSensors >= 0)
                    integer(a.validSensors);
            }
            if (m_inputColumns.sensorNames) {
                m_row += ',';
                m_row += csvText(a.sensorNames).toUtf8();
            }
        }
        m_row += '\n';
        return m_row;
    }

private:
    // x, y, error; three empty cells where the estimator has no output.
    void estimator(const PointResult &p, Estimator e)
    {
        const OptionalPoint &position = p.output(e);
        for (int i = 0; i < 3; ++i) {
            m_row += ',';
            if (position)
                number(i == 0 ? position->x() : i == 1 ? position->y() : p.error(e));
        }
    }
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

    std::vector<Estimator> m_extra;
    const Experiment *m_inputs;
    InputColumns m_inputColumns;
    std::vector<std::pair<QByteArray, QByteArray>> m_segments;
    QByteArray m_row;
};

} // namespace

QByteArray pointsCsv(const AnalysisResult &result, const Experiment *inputs)
{
    QByteArray out = header(result, inputs);
    out.reserve(out.size() + qsizetype(result.points.size()) * 200);
    RowWriter writer(result, inputs);
    for (const PointResult &p : result.points)
        out += writer.row(p);
    return out;
}

Status writePointsCsv(const AnalysisResult &result, const QString &path, const Experiment *inputs)
{
    AtomicFile file(path);
    if (Status s = file.open(); !s)
        return s;
    const QByteArray head = header(result, inputs);
    file.append(head.constData(), head.size());
    RowWriter writer(result, inputs);
    for (const PointResult &p : result.points) {
        const QByteArray &line = writer.row(p);
        file.append(line.constData(), line.size());
    }
    return file.commit();
}

} // namespace skytrace
