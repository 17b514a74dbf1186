#include "export/campaignshard.h"

#include "skytrace_version.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

#include <cmath>
#include <limits>

namespace skytrace {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

QJsonObject statisticsJson(const ErrorStatistics &s)
{
    return { { QStringLiteral("n"), s.n }, { QStringLiteral("min"), number(s.min) },
        { QStringLiteral("max"), number(s.max) }, { QStringLiteral("mean"), number(s.mean) },
        { QStringLiteral("std"), number(s.std) }, { QStringLiteral("median"), number(s.median) },
        { QStringLiteral("p90"), number(s.p90) }, { QStringLiteral("rmse"), number(s.rmse) } };
}

QJsonArray errorsJson(const std::vector<double> &errors)
{
    QJsonArray a;
    for (double e : errors)
        a.append(number(e));
    return a;
}

// Reading: a problem is remembered with the key it is about; the first one is the file's error.
class Reader
{
public:
    double real(const QJsonObject &o, const char *key, const QString &where)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isNull())
            return kNaN;
        if (!v.isDouble())
            fail(QStringLiteral("\"%1.%2\" must be a number or null").arg(where, QLatin1String(key)));
        return v.toDouble(kNaN);
    }
    int integer(const QJsonObject &o, const char *key, const QString &where, int lo, int hi)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        const double d = v.toDouble(kNaN);
        if (!v.isDouble() || d != std::floor(d) || d < lo || d > hi) {
            fail(QStringLiteral("\"%1.%2\" must be an integer from %3 to %4")
                     .arg(where, QLatin1String(key))
                     .arg(lo)
                     .arg(hi));
            return lo;
        }
        return int(d);
    }
    ErrorStatistics statistics(const QJsonObject &o, const char *key, const QString &where)
    {
        const QString at = where + QLatin1Char('.') + QLatin1String(key);
        const QJsonObject s = o.value(QLatin1String(key)).toObject();
        ErrorStatistics out;
        out.n = integer(s, "n", at, 0, std::numeric_limits<int>::max());
        out.min = real(s, "min", at);
        out.max = real(s, "max", at);
        out.mean = real(s, "mean", at);
        out.std = real(s, "std", at);
        out.median = real(s, "median", at);
        out.p90 = real(s, "p90", at);
        out.rmse = real(s, "rmse", at);
        return out;
    }
    std::vector<double> errors(const QJsonObject &o, const char *key, const QString &where)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (!v.isArray()) {
            fail(QStringLiteral("\"%1.%2\" must be an array of numbers").arg(where, QLatin1String(key)));
            return {};
        }
        std::vector<double> out;
        const QJsonArray a = v.toArray();
        out.reserve(std::size_t(a.size()));
        for (const QJsonValue &e : a) {
            if (!e.isDouble() && !e.isNull())
                fail(QStringLiteral("\"%1.%2\" must be an array of numbers").arg(where, QLatin1String(key)));
            out.push_back(e.isNull() ? kNaN : e.toDouble());
        }
        return out;
    }
    void fail(const QString &message)
    {
        if (m_error.isEmpty())
            m_error = message;
    }
    const QString &error() const { return m_error; }

private:
    QString m_error;
};

} // namespace

std::vector<std::size_t> CampaignShard::positions(std::size_t flights, int index, int count)
{
    std::vector<std::size_t> out;
    for (std::size_t k = std::size_t(index - 1); count > 0 && index >= 1 && k < flights;
         k += std::size_t(count))
        out.push_back(k);
    return out;
}

QString campaignShardFileName() { return QStringLiteral("campaign-shard.json"); }

QByteArray campaignShardJson(const CampaignShard &shard)
{
    QJsonArray summaries;
    for (const FlightSummary &f : shard.summaries) {
        QJsonObject o { { QStringLiteral("flight"), f.name } };
        if (!f.ok()) {
            o.insert(QStringLiteral("error"), f.error);
        } else {
            o.insert(QStringLiteral("has_estimates"), f.hasEstimates);
            o.insert(QStringLiteral("k"), f.k);
            o.insert(QStringLiteral("rf_raw"), statisticsJson(f.rfRaw));
            o.insert(QStringLiteral("ekf_raw"), statisticsJson(f.ekfRaw));
            o.insert(QStringLiteral("rf_clean"), statisticsJson(f.rfClean));
            o.insert(QStringLiteral("ekf_clean"), statisticsJson(f.ekfClean));
            o.insert(QStringLiteral("rf_raw_errors"), errorsJson(f.rfRawErrors));
            o.insert(QStringLiteral("ekf_raw_errors"), errorsJson(f.ekfRawErrors));
            o.insert(QStringLiteral("rf_clean_errors"), errorsJson(f.rfCleanErrors));
            o.insert(QStringLiteral("ekf_clean_errors"), errorsJson(f.ekfCleanErrors));
        }
        summaries.append(o);
    }
    const QJsonObject root { { QStringLiteral("skytrace_campaign_shard"), kCampaignShardVersion },
        { QStringLiteral("skytrace_version"), QStringLiteral(SKYTRACE_VERSION) },
        { QStringLiteral("campaign"), shard.campaign }, { QStringLiteral("digest"), shard.digest },
        { QStringLiteral("flights"), QJsonArray::fromStringList(shard.flights) },
        { QStringLiteral("shard"),
            QJsonObject {
                { QStringLiteral("index"), shard.index }, { QStringLiteral("count"), shard.count } } },
        { QStringLiteral("summaries"), summaries } };
    return QJsonDocument(root).toJson(QJsonDocument::Compact) + '\n';
}

Expected<CampaignShard> parseCampaignShard(const QByteArray &json, const QString &path)
{
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError || !doc.isObject())
        return makeError(QStringLiteral("not a campaign shard file: not a JSON object"), path);
    const QJsonObject root = doc.object();
    const QJsonValue version = root.value(QStringLiteral("skytrace_campaign_shard"));
    if (!version.isDouble())
        return makeError(
            QStringLiteral("not a campaign shard file: \"skytrace_campaign_shard\" is missing"), path);
    if (version.toDouble() != kCampaignShardVersion)
        return makeError(QStringLiteral("campaign shard file version %1: this Skytrace reads version %2")
                             .arg(version.toDouble())
                             .arg(kCampaignShardVersion),
            path);
    if (root.value(QStringLiteral("skytrace_version")).toString() != QLatin1String(SKYTRACE_VERSION))
        return makeError(QStringLiteral("written by Skytrace %1, not this %2: the tables would not be those "
                                        "of one run; run every shard with one version")
                             .arg(root.value(QStringLiteral("skytrace_version")).toString(),
                                 QStringLiteral(SKYTRACE_VERSION)),
            path);
    Reader in;
    CampaignShard shard;
    shard.campaign = root.value(QStringLiteral("campaign")).toString();
    shard.digest = root.value(QStringLiteral("digest")).toString();
    for (const QJsonValue &v : root.value(QStringLiteral("flights")).toArray())
        shard.flights << v.toString();
    if (shard.flights.isEmpty() || shard.digest.isEmpty())
        in.fail(QStringLiteral("\"flights\" and \"digest\" are missing"));
    const QJsonObject where = root.value(QStringLiteral("shard")).toObject();
    shard.count = in.integer(
        where, "count", QStringLiteral("shard"), 1, int(std::max<qsizetype>(1, shard.flights.size())));
    shard.index = in.integer(where, "index", QStringLiteral("shard"), 1, shard.count);
    const QJsonArray summaries = root.value(QStringLiteral("summaries")).toArray();
    for (qsizetype i = 0; i < summaries.size() && in.error().isEmpty(); ++i) {
        const QJsonObject o = summaries[i].toObject();
        const QString at = QStringLiteral("summaries[%1]").arg(i);
        const QString name = o.value(QStringLiteral("flight")).toString();
        if (o.contains(QStringLiteral("error"))) {
            shard.summaries.push_back(failedFlight(name, o.value(QStringLiteral("error")).toString()));
            continue;
        }
        FlightSummary f;
        f.name = name;
        f.hasEstimates = o.value(QStringLiteral("has_estimates")).toBool(true);
        f.k = in.integer(o, "k", at, 0, std::numeric_limits<int>::max());
        f.rfRaw = in.statistics(o, "rf_raw", at);
        f.ekfRaw = in.statistics(o, "ekf_raw", at);
        f.rfClean = in.statistics(o, "rf_clean", at);
        f.ekfClean = in.statistics(o, "ekf_clean", at);
        f.rfRawErrors = in.errors(o, "rf_raw_errors", at);
        f.ekfRawErrors = in.errors(o, "ekf_raw_errors", at);
        f.rfCleanErrors = in.errors(o, "rf_clean_errors", at);
        f.ekfCleanErrors = in.errors(o, "ekf_clean_errors", at);
        if (f.rfRawErrors.size() != f.ekfRawErrors.size()
            || f.rfCleanErrors.size() != f.ekfCleanErrors.size())
            in.fail(QStringLiteral("\"%1\": the RF and EKF errors must be as many").arg(at));
        shard.summaries.push_back(std::move(f));
    }
    if (!in.error().isEmpty())
        return makeError(QStringLiteral("not a campaign shard file: %1").arg(in.error()), path);
    return shard;
}

} // namespace skytrace
