#include "export/campaigntables.h"

#include "export/csvtext.h"
#include "export/tableexport.h"
#include "skytrace_version.h"
#include "tracking/modelregistry.h"

#include <QJsonArray>
#include <QStringList>

#include <cmath>

namespace skytrace {

namespace {

QString note(const FlightSummary &f)
{
    if (!f.ok())
        return f.error;
    if (!f.hasEstimates)
        return QStringLiteral("no RF estimates");
    return {};
}

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

// The columns of the Markdown and LaTeX tables (the CSV and JSON have them all); leave-one-flight-out
// adds the in-sample clean EKF beside the held-out one.
std::vector<const char *> paperColumns(const CampaignSummary &c)
{
    std::vector<const char *> keys { "k", "rf_raw_mean_m", "ekf_raw_mean_m", "improvement_raw_pct", "n_clean",
        "rf_clean_mean_m", "rf_clean_p90_m", "ekf_clean_mean_m", "ekf_clean_p90_m", "improvement_clean_pct" };
    if (c.leaveOneFlightOut())
        keys.insert(keys.end(), { "ekf_insample_clean_mean_m", "improvement_insample_clean_pct" });
    return keys;
}

// The column of `key` and its index in c.columns() (and c.across).
std::pair<const CampaignColumn *, std::size_t> column(const CampaignSummary &c, const char *key)
{
    const std::vector<CampaignColumn> &columns = c.columns();
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (qstrcmp(columns[i].key, key) == 0)
            return { &columns[i], i };
    Q_UNREACHABLE();
}

QString cell(double v, bool count)
{
    if (!std::isfinite(v))
        return QStringLiteral("–");
    return count ? QString::number(qint64(v)) : QString::number(v, 'f', 2);
}

QString meanCell(const AcrossFlights &a, bool count, const QString &open, const QString &close)
{
    if (count || a.n == 0)
        return count ? QString() : QStringLiteral("–");
    return QStringLiteral("%1 %2%3, %4%5")
        .arg(cell(a.mean, false), open, cell(a.low, false), cell(a.high, false), close);
}

QString summaryLine(const CampaignSummary &c)
{
    QString line = QStringLiteral("%1 flight(s), %2 failed; raw: the filtered segments' points, clean: their "
                                  "clean points (RF and EKF over the same points); improvement = 100 × (RF − "
                                  "EKF) / RF of the means; mean: across flights, with its 95 % "
                                  "percentile-bootstrap interval over flights (%3 resamples) in brackets")
                       .arg(c.flights.size())
                       .arg(c.failed)
                       .arg(kBootstrapResamples);
    if (c.leaveOneFlightOut())
        line += QStringLiteral("; leave-one-flight-out tuning (%1%2): EKF with q%3 per motion model fitted "
                               "on the other flights (held out), EKF in-sample with them fitted on the "
                               "flight itself")
                    .arg(tuningObjectiveName(c.tuning.objective),
                        c.tuning.tuneR ? QStringLiteral(", with r") : QString(),
                        c.tuning.tuneR ? QStringLiteral(" and r") : QString());
    return line;
}

QJsonObject side(const ErrorStatistics &s)
{
    return { { QStringLiteral("mean"), number(s.mean) }, { QStringLiteral("p90"), number(s.p90) },
        { QStringLiteral("max"), number(s.max) } };
}

QJsonObject runJson(const ErrorStatistics &rf, const ErrorStatistics &ekf)
{
    return { { QStringLiteral("n"), ekf.n }, { QStringLiteral("rf"), side(rf) },
        { QStringLiteral("ekf"), side(ekf) },
        { QStringLiteral("improvement_pct"), number(improvementPercent(rf, ekf)) } };
}

QJsonArray fitsJson(const std::vector<ModelFit> &fits, bool tuneR)
{
    QJsonArray out;
    for (const ModelFit &m : fits) {
        const SegmentTuning &fit = m.fit;
        QJsonObject o { { QStringLiteral("model"), QLatin1String(modelInfo(m.model).name) },
            { QStringLiteral("flights"), m.flights }, { QStringLiteral("segments"), fit.series },
            { QStringLiteral("points"), fit.points }, { QStringLiteral("fitted"), fit.fitted } };
        if (fit.fitted) {
            QJsonObject q { { QStringLiteral("x"), fit.q.qx }, { QStringLiteral("y"), fit.q.qy } };
            if (fit.parameters - (tuneR ? 2 : 0) > 2)
                q.insert(QStringLiteral("third"), fit.q.third);
            o.insert(QStringLiteral("q"), q);
            if (tuneR)
                o.insert(QStringLiteral("r"),
                    QJsonObject { { QStringLiteral("x"), fit.r.rx }, { QStringLiteral("y"), fit.r.ry } });
        }
        if (fit.tuned()) {
            o.insert(QStringLiteral("objective_before"), number(fit.before));
            o.insert(QStringLiteral("objective_after"), number(fit.after));
            o.insert(QStringLiteral("evaluations"), fit.evaluations);
        } else {
            o.insert(QStringLiteral("problem"), fit.problem);
        }
        out.append(o);
    }
    return out;
}

QJsonObject flightJson(const FlightSummary &f, const CampaignSummary &c)
{
    QJsonObject o { { QStringLiteral("flight"), f.name } };
    if (!f.ok()) {
        o.insert(QStringLiteral("status"), QStringLiteral("failed"));
        o.insert(QStringLiteral("error"), f.error);
        return o;
    }
    o.insert(QStringLiteral("status"), f.hasEstimates ? QStringLiteral("ok") : QStringLiteral("truth_only"));
    o.insert(QStringLiteral("k"), f.k);
    o.insert(QStringLiteral("raw"), runJson(f.rfRaw, f.ekfRaw));
    o.insert(QStringLiteral("clean"), runJson(f.rfClean, f.ekfClean));
    if (c.leaveOneFlightOut() && f.inSample) {
        o.insert(QStringLiteral("in_sample"),
            QJsonObject { { QStringLiteral("raw"), runJson(f.inSample->rfRaw, f.inSample->ekfRaw) },
                { QStringLiteral("clean"), runJson(f.inSample->rfClean, f.inSample->ekfClean) } });
        o.insert(QStringLiteral("tuning"),
            QJsonObject { { QStringLiteral("held_out"), fitsJson(f.heldOutFits, c.tuning.tuneR) },
                { QStringLiteral("in_sample"), fitsJson(f.inSampleFits, c.tuning.tuneR) } });
    }
    return o;
}

} // namespace

QByteArray campaignCsv(const CampaignSummary &c)
{
    QStringList header { QStringLiteral("flight") };
    for (const CampaignColumn &col : c.columns())
        header << QLatin1String(col.key);
    header << QStringLiteral("note");
    QStringList lines { header.join(QLatin1Char(',')) };
    const auto row = [&lines, &c](const FlightSummary &f, const QString &name, const QString &noteText) {
        QStringList cells { csvText(name) };
        for (const CampaignColumn &col : c.columns())
            cells << (col.count
                    ? (std::isfinite(col.value(f)) ? QString::number(qint64(col.value(f))) : QString())
                    : csvNumber(col.value(f), 3));
        cells << csvText(noteText);
        lines << cells.join(QLatin1Char(','));
    };
    for (const FlightSummary &f : c.flights)
        row(f, f.name, note(f));
    row(c.pooled, QStringLiteral("(pooled)"), QString());
    const auto summary = [&](const QString &name, double AcrossFlights::*member) {
        QStringList cells { name };
        for (std::size_t i = 0; i < c.columns().size(); ++i)
            cells << (c.columns()[i].count ? QString() : csvNumber(c.across[i].*member, 3));
        cells << QString();
        lines << cells.join(QLatin1Char(','));
    };
    summary(QStringLiteral("(mean)"), &AcrossFlights::mean);
    summary(QStringLiteral("(mean_ci95_low)"), &AcrossFlights::low);
    summary(QStringLiteral("(mean_ci95_high)"), &AcrossFlights::high);
    return (lines.join(QLatin1Char('\n')) + QLatin1Char('\n')).toUtf8();
}

QByteArray campaignMarkdown(const CampaignSummary &c)
{
    QString md = QStringLiteral("Campaign %1: errors per flight (m). %2.\n\n")
                     .arg(markdownEscape(c.name), markdownEscape(summaryLine(c)));
    QStringList header { QStringLiteral("flight") };
    QStringList align { QStringLiteral(":--") };
    const std::vector<const char *> keys = paperColumns(c);
    for (const char *key : keys) {
        header << QLatin1String(column(c, key).first->title);
        align << QStringLiteral("--:");
    }
    md += QLatin1String("| ") + header.join(QLatin1String(" | ")) + QLatin1String(" |\n");
    md += QLatin1String("|") + align.join(QLatin1String("|")) + QLatin1String("|\n");
    const auto row = [&](const QString &name, const FlightSummary &f) {
        QStringList cells { name };
        for (const char *key : keys) {
            const CampaignColumn &col = *column(c, key).first;
            cells << cell(col.value(f), col.count);
        }
        md += QLatin1String("| ") + cells.join(QLatin1String(" | ")) + QLatin1String(" |\n");
    };
    QStringList notes;
    for (const FlightSummary &f : c.flights) {
        row(markdownEscape(f.name), f);
        if (!note(f).isEmpty())
            notes << QStringLiteral("- %1: %2\n").arg(markdownEscape(f.name), markdownEscape(note(f)));
    }
    row(QStringLiteral("**pooled**"), c.pooled);
    QStringList cells { QStringLiteral("**mean** [95 % CI]") };
    for (const char *key : keys) {
        const auto [col, i] = column(c, key);
        cells << meanCell(c.across[i], col->count, QStringLiteral("["), QStringLiteral("]"));
    }
    md += QLatin1String("| ") + cells.join(QLatin1String(" | ")) + QLatin1String(" |\n");
    if (!notes.isEmpty())
        md += QStringLiteral("\nNotes:\n\n") + notes.join(QString());
    return md.toUtf8();
}

QByteArray campaignLatex(const CampaignSummary &c)
{
    const std::vector<const char *> keys = paperColumns(c);
    QString tex = QStringLiteral("%% Generated by Skytrace. Needs \\usepackage{booktabs}.\n"
                                 "\\begin{table*}[!t]\n\\centering\n\\caption{%1: errors per flight (m); "
                                 "RF and EKF over the same points; mean across flights with its 95\\,\\% "
                                 "bootstrap interval.}\n\\label{tab:skytrace-campaign}\n"
                                 "\\begin{tabular}{l%2}\n\\toprule\n")
                      .arg(latexEscape(c.name), QString(QLatin1Char('r')).repeated(int(keys.size())));
    QStringList header { QStringLiteral("Flight") };
    for (const char *key : keys)
        header << latexEscape(QLatin1String(column(c, key).first->title));
    tex += header.join(QLatin1String(" & ")) + QStringLiteral(" \\\\\n\\midrule\n");
    const auto row = [&](const QString &name, const FlightSummary &f) {
        QStringList cells { name };
        for (const char *key : keys) {
            const CampaignColumn &col = *column(c, key).first;
            const double v = col.value(f);
            cells << (std::isfinite(v) ? cell(v, col.count) : QStringLiteral("--"));
        }
        tex += cells.join(QLatin1String(" & ")) + QStringLiteral(" \\\\\n");
    };
    for (const FlightSummary &f : c.flights)
        row(latexEscape(f.name) + (f.ok() ? QString() : QStringLiteral(" (failed)")), f);
    tex += QStringLiteral("\\midrule\n");
    row(QStringLiteral("Pooled"), c.pooled);
    QStringList cells { QStringLiteral("Mean [95\\,\\% CI]") };
    for (const char *key : keys) {
        const auto [col, i] = column(c, key);
        const QString m = meanCell(c.across[i], col->count, QStringLiteral("["), QStringLiteral("]"));
        cells << (m == QStringLiteral("–") ? QStringLiteral("--") : m);
    }
    tex += cells.join(QLatin1String(" & "))
        + QStringLiteral(" \\\\\n\\bottomrule\n\\end{tabular}\n\\end{table*}\n");
    return tex.toUtf8();
}

QJsonObject campaignJson(const CampaignSummary &c)
{
    QJsonArray flights;
    for (const FlightSummary &f : c.flights) {
        QJsonObject o = flightJson(f, c);
        o.insert(QStringLiteral("output"), f.name + QLatin1Char('/'));
        flights.append(o);
    }
    QJsonObject pooled { { QStringLiteral("k"), c.pooled.k },
        { QStringLiteral("raw"), runJson(c.pooled.rfRaw, c.pooled.ekfRaw) },
        { QStringLiteral("clean"), runJson(c.pooled.rfClean, c.pooled.ekfClean) } };
    if (c.leaveOneFlightOut() && c.pooled.inSample)
        pooled.insert(QStringLiteral("in_sample"),
            QJsonObject {
                { QStringLiteral("raw"), runJson(c.pooled.inSample->rfRaw, c.pooled.inSample->ekfRaw) },
                { QStringLiteral("clean"),
                    runJson(c.pooled.inSample->rfClean, c.pooled.inSample->ekfClean) } });
    QJsonObject across;
    for (std::size_t i = 0; i < c.columns().size(); ++i) {
        const CampaignColumn &col = c.columns()[i];
        if (col.count)
            continue;
        const AcrossFlights &a = c.across[i];
        across.insert(QLatin1String(col.key),
            QJsonObject { { QStringLiteral("n"), a.n }, { QStringLiteral("mean"), number(a.mean) },
                { QStringLiteral("ci95"), QJsonArray { number(a.low), number(a.high) } } });
    }
    QJsonObject tuning { { QStringLiteral("protocol"),
        c.leaveOneFlightOut() ? QStringLiteral("leave_one_flight_out") : QStringLiteral("in_sample") } };
    if (c.leaveOneFlightOut()) {
        tuning.insert(QStringLiteral("objective"), tuningObjectiveName(c.tuning.objective));
        tuning.insert(QStringLiteral("r"), c.tuning.tuneR);
        tuning.insert(QStringLiteral("range_decades"), c.tuning.rangeDecades);
    }
    return { { QStringLiteral("skytrace_version"), QStringLiteral(SKYTRACE_VERSION) },
        { QStringLiteral("campaign"), c.name }, { QStringLiteral("tuning"), tuning },
        { QStringLiteral("flights"), flights }, { QStringLiteral("failed"), c.failed },
        { QStringLiteral("pooled"), pooled }, { QStringLiteral("across_flights"), across },
        { QStringLiteral("bootstrap"),
            QJsonObject { { QStringLiteral("method"), QStringLiteral("percentile") },
                { QStringLiteral("level"), 0.95 }, { QStringLiteral("resamples"), kBootstrapResamples },
                { QStringLiteral("seed"), qint64(kBootstrapSeed) },
                { QStringLiteral("over"), QStringLiteral("flights") } } } };
}

} // namespace skytrace
