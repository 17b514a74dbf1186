#include "export/reportjson.h"

#include "skytrace_version.h"
#include "tracking/modelregistry.h"

#include <QJsonArray>

#include <cmath>

namespace skytrace {

namespace {

// A segment boundary to the microsecond, so that it is written as the short decimal it stands for
// (65.1, not the 65.10000000000001 that 65.101 − 1 ms leaves in a double); the truth is sampled far
// more coarsely than that. Times too large for a microsecond grid in a double are written as they are.
double boundarySeconds(double s) { return std::abs(s) < 1e9 ? std::round(s * 1e6) / 1e6 : s; }
QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

QJsonObject readReportJson(const QString &path, const ReadReport &r)
{
    QJsonObject o { { QStringLiteral("path"), path }, { QStringLiteral("preset"), r.preset },
        { QStringLiteral("time_format"), r.timeFormat }, { QStringLiteral("time_anchor"), r.timeAnchor },
        // The zone its local times were read in; null when its times are absolute (epoch, with a
        // zone of their own).
        { QStringLiteral("timezone"),
            r.timezone.isEmpty() ? QJsonValue(QJsonValue::Null) : QJsonValue(r.timezone) },
        { QStringLiteral("rows_read"), double(r.rowsRead) },
        { QStringLiteral("rows_kept"), double(r.rowsKept) },
        { QStringLiteral("rows_skipped"), double(r.rowsSkipped) },
        { QStringLiteral("no_fix_dropped"), double(r.noFixDropped) },
        { QStringLiteral("duplicates_dropped"), double(r.duplicatesDropped) },
        { QStringLiteral("sorted"), r.wasSorted } };
    QJsonObject reasons;
    for (auto it = r.skippedByReason.begin(); it != r.skippedByReason.end(); ++it)
        reasons.insert(it.key(), double(it.value()));
    o.insert(QStringLiteral("skipped_by_reason"), reasons);
    o.insert(QStringLiteral("warnings"), QJsonArray::fromStringList(r.warnings + r.messages));
    return o;
}

// segments[i].consistency.raw / .clean: the run's three findings (consistency.h); first_k, reason and
// detail of the primary one (lost track, else inconsistent); null fields where the run does not exist.
// "diverged" is the retired verdict, kept equal to lost_track for one version.
QJsonObject consistencyToJson(const RunConsistency &c)
{
    const auto orNull = [&](QJsonValue v) { return c.ran ? v : QJsonValue(QJsonValue::Null); };
    const ConsistencyFinding &f = c.primary();
    return { { QStringLiteral("nis_mean"), orNull(number(c.nisMean)) },
        { QStringLiteral("nis_outside_95"), orNull(number(c.nisOutside95)) },
        { QStringLiteral("outliers"), orNull(c.outliers) },
        { QStringLiteral("inconsistent"), orNull(bool(c.inconsistent)) },
        { QStringLiteral("lost_track"), orNull(c.lost()) }, { QStringLiteral("diverged"), orNull(c.lost()) },
        { QStringLiteral("reason"),
            f ? QJsonValue(divergenceReasonKey(f.reason)) : QJsonValue(QJsonValue::Null) },
        { QStringLiteral("first_k"), f.firstK > 0 ? QJsonValue(f.firstK) : QJsonValue(QJsonValue::Null) },
        { QStringLiteral("detail"), f ? QJsonValue(f.description()) : QJsonValue(QJsonValue::Null) },
        { QStringLiteral("reinitializations"), orNull(c.reinitializations) } };
}
} // namespace

QJsonObject statisticsToJson(const ErrorStatistics &s)
{
    return { { QStringLiteral("n"), s.n }, { QStringLiteral("min"), number(s.min) },
        { QStringLiteral("max"), number(s.max) }, { QStringLiteral("mean"), number(s.mean) },
        { QStringLiteral("std"), number(s.std) }, { QStringLiteral("median"), number(s.median) },
        { QStringLiteral("p90"), number(s.p90) }, { QStringLiteral("rmse"), number(s.rmse) } };
}

QJsonObject buildReportJson(const Project &project, const Experiment &experiment, const PreparedData &data,
    const AnalysisResult &result, std::span<const SegmentTuning> tuning)
{
    QJsonObject root;
    root.insert(QStringLiteral("skytrace_version"), QStringLiteral(SKYTRACE_VERSION));
    root.insert(QStringLiteral("project"), project.filePath);

    QJsonObject inputs;
    inputs.insert(
        QStringLiteral("truth"), readReportJson(experiment.truth.sourcePath, experiment.truthReport));
    inputs.insert(QStringLiteral("estimates"),
        readReportJson(experiment.estimates.sourcePath, experiment.estimatesReport));
    QJsonObject sensors = project.sensorsInline
        ? QJsonObject { { QStringLiteral("inline"), true } }
        : readReportJson(project.sensorsFile.path, experiment.sensorsReport);
    QJsonArray sensorList;
    for (std::size_t i = 0; i < data.sensorsLocal.size(); ++i)
        sensorList.append(QJsonObject { { QStringLiteral("name"), data.sensorNames[i] },
            { QStringLiteral("lat"), experiment.sensors[i].lat },
            { QStringLiteral("lon"), experiment.sensors[i].lon },
            { QStringLiteral("x_m"), data.sensorsLocal[i].x() },
            { QStringLiteral("y_m"), data.sensorsLocal[i].y() } });
    sensors.insert(QStringLiteral("sensors"), sensorList);
    inputs.insert(QStringLiteral("sensors"), sensors);
    root.insert(QStringLiteral("inputs"), inputs);

    QJsonObject counts { { QStringLiteral("truth_samples"), result.truthSamples },
        { QStringLiteral("estimates"), result.estimates }, { QStringLiteral("paired"), result.paired },
        { QStringLiteral("unpaired"), result.unpaired },
        { QStringLiteral("unpaired_outside_truth"), data.alignment.outsideTruthSpan },
        { QStringLiteral("cleaned_away"), result.cleanedAway },
        { QStringLiteral("gated"), result.gatedCount },
        { QStringLiteral("sensors"), int(data.sensorsLocal.size()) } };
    // The geometry rule's own count (issue #27), beside the error rule's: only when the rule is on.
    if (result.maxPredictedSigmaM)
        counts.insert(QStringLiteral("cleaned_by_geometry"), result.cleanedByGeometry);
    root.insert(QStringLiteral("counts"), counts);
    root.insert(QStringLiteral("frame"),
        QJsonObject { { QStringLiteral("description"), data.frame->description() },
            { QStringLiteral("definition"), data.frame->definition() },
            { QStringLiteral("origin_lat"), data.frame->origin().lat },
            { QStringLiteral("origin_lon"), data.frame->origin().lon },
            { QStringLiteral("t0_utc"), formatUtcMs(data.t0) } });
    QJsonObject alignment { { QStringLiteral("mode"), alignmentModeName(project.alignment.mode) },
        { QStringLiteral("tolerance_s"), project.alignment.toleranceS },
        { QStringLiteral("max_gap_s"), project.alignment.maxGapS },
        { QStringLiteral("offset_s"), data.offsetS } };
    if (const auto &estimate = data.offsetEstimate) {
        // The applied (estimated) offset above; how well it is determined beside it.
        alignment.insert(QStringLiteral("offset_auto"), true);
        alignment.insert(QStringLiteral("search_s"), project.alignment.searchS);
        alignment.insert(QStringLiteral("offset_confidence_s"), number(estimate->confidenceS));
        alignment.insert(QStringLiteral("offset_interval_s"),
            QJsonArray { number(estimate->lowS), number(estimate->highS) });
        alignment.insert(QStringLiteral("offset_median_error_m"), number(estimate->medianErrorM));
    }
    root.insert(QStringLiteral("alignment"), alignment);
    QJsonObject cleaning { { QStringLiteral("max_error_m"), project.maxErrorM } };
    if (project.maxPredictedSigmaM)
        cleaning.insert(QStringLiteral("max_predicted_sigma_m"), *project.maxPredictedSigmaM);
    if (project.maxPredictedSigmaM || project.timingSigmaNs)
        cleaning.insert(QStringLiteral("timing_sigma_ns"), project.timingSigmaNsOrDefault());
    root.insert(QStringLiteral("cleaning"), cleaning);
    root.insert(QStringLiteral("filter"),
        QJsonObject { { QStringLiteral("noise"), noiseConventionName(project.filter.noise) },
            { QStringLiteral("gating"), project.filter.gating.enabled },
            { QStringLiteral("smoother"), project.filter.smoother },
            { QStringLiteral("imm"), project.filter.imm.enabled },
            { QStringLiteral("r_default"), measurementNoisePresetName(project.filter.rDefault) },
            { QStringLiteral("bounds"),
                QJsonObject { { QStringLiteral("max_speed_mps"), project.filter.divergence.maxSpeedMps },
                    { QStringLiteral("max_turn_rate_radps"), project.filter.divergence.maxTurnRateRadps } } },
            { QStringLiteral("divergence"),
                QJsonObject { { QStringLiteral("nis_window"), project.filter.divergence.nisWindow },
                    { QStringLiteral("nis_probability"), project.filter.divergence.nisProbability },
                    { QStringLiteral("false_alarm"), project.filter.divergence.falseAlarm },
                    { QStringLiteral("reinitialize"), project.filter.divergence.reinitialize } } } });

    QJsonObject overall { { QStringLiteral("rf_raw"), statisticsToJson(result.rfRaw) },
        { QStringLiteral("rf_clean"), statisticsToJson(result.rfClean) } };
    for (const RunOutput &run : result.runs)
        if (run.enabled)
            overall.insert(QLatin1String(estimatorInfo(run.estimator).key), statisticsToJson(run.stats));
    if (project.filter.imm.enabled) {
        QJsonObject q;
        for (const ModelInfo &m : motionModels()) {
            if (!m.inImm)
                continue;
            const ProcessNoise &n = result.immQ[std::size_t(m.id)];
            QJsonObject o { { QStringLiteral("x"), n.qx }, { QStringLiteral("y"), n.qy } };
            if (m.third)
                o.insert(QLatin1String(m.third->key), n.third);
            q.insert(QLatin1String(m.name), o);
        }
        root.insert(QStringLiteral("imm"),
            QJsonObject { { QStringLiteral("p_stay"), project.filter.imm.pStay }, { QStringLiteral("q"), q },
                { QStringLiteral("r"),
                    QJsonObject { { QStringLiteral("x"), result.immR.rx },
                        { QStringLiteral("y"), result.immR.ry } } } });
    }
    // RF vs each estimator over exactly the same points (rf_raw / rf_clean above are over every
    // paired point, the paper's RF-only figures, and are not comparable with the estimators' rows).
    QJsonObject compared;
    for (const Comparison &c : result.compared)
        compared.insert(c.key,
            QJsonObject { { QStringLiteral("n"), c.n() }, { QStringLiteral("points"), c.pointsKey },
                { QStringLiteral("rf"), statisticsToJson(c.rf) },
                { c.estimatorKey, statisticsToJson(c.estimator) } });
    overall.insert(QStringLiteral("compared"), compared);
    // Segments whose run lost track; inconsistent ones (that did not); the raw runs' outliers.
    // "diverged_segments" is the retired name of lost_track_segments, kept for one version.
    const QJsonObject lost { { QStringLiteral("raw"), result.divergedRaw },
        { QStringLiteral("clean"), result.divergedClean } };
    overall.insert(QStringLiteral("lost_track_segments"), lost);
    overall.insert(QStringLiteral("diverged_segments"), lost);
    overall.insert(QStringLiteral("inconsistent_segments"),
        QJsonObject { { QStringLiteral("raw"), result.inconsistentRaw },
            { QStringLiteral("clean"), result.inconsistentClean } });
    overall.insert(QStringLiteral("outliers_raw"), result.outliersRaw);
    root.insert(QStringLiteral("overall"), overall);

    QJsonArray segments;
    for (const SegmentResult &s : result.segments) {
        QJsonObject o { { QStringLiteral("name"), s.segment.name },
            { QStringLiteral("model"), segmentModelName(s.model) },
            { QStringLiteral("start_s"), boundarySeconds(s.segment.startS) },
            { QStringLiteral("end_s"), boundarySeconds(s.segment.endS) },
            { QStringLiteral("k_first"), s.firstPoint >= 0 ? QJsonValue(s.firstPoint + 1) : QJsonValue() },
            { QStringLiteral("k_last"), s.lastPoint >= 0 ? QJsonValue(s.lastPoint + 1) : QJsonValue() },
            { QStringLiteral("n"), s.n }, { QStringLiteral("n_clean"), s.nClean },
            { QStringLiteral("rf"), statisticsToJson(s.rfClean) },
            { QStringLiteral("rf_raw"), statisticsToJson(s.rfRaw) },
            { QStringLiteral("speed_mean_mps"), s.meanSpeed },
            { QStringLiteral("speed_std_mps"), s.stdSpeed } };
        if (s.model != SegmentModel::Excluded) {
            QJsonObject q { { QStringLiteral("x"), s.q.qx }, { QStringLiteral("y"), s.q.qy } };
            if (const ModelParameter *third = thirdParameter(s.model))
                q.insert(QLatin1String(third->key), s.q.third);
            q.insert(QStringLiteral("from_data"), s.qFromData);
            o.insert(QStringLiteral("q"), q);
            o.insert(QStringLiteral("r"),
                QJsonObject { { QStringLiteral("x"), s.r.rx }, { QStringLiteral("y"), s.r.ry },
                    { QStringLiteral("from_data"), s.rFromData } });
            if (s.rAdapted)
                o.insert(QStringLiteral("r_adapted"),
                    QJsonObject {
                        { QStringLiteral("x"), s.rAdapted->rx }, { QStringLiteral("y"), s.rAdapted->ry } });
        }
        // The enabled estimators that segments report, under their segment keys ("ekf": the EKF
        // clean of the paper's Tables III/IV).
        for (const RunOutput &run : result.runs)
            if (const char *key = estimatorInfo(run.estimator).segmentKey; run.enabled && key)
                o.insert(QLatin1String(key), statisticsToJson(s.statistics(run.estimator)));
        if (s.model != SegmentModel::Excluded)
            o.insert(QStringLiteral("consistency"),
                QJsonObject { { QStringLiteral("raw"), consistencyToJson(s.consistencyRaw) },
                    { QStringLiteral("clean"), consistencyToJson(s.consistencyClean) } });
        if (!s.warning.isEmpty())
            o.insert(QStringLiteral("warning"), s.warning);
        segments.append(o);
    }
    root.insert(QStringLiteral("segments"), segments);
    if (project.tuning) {
        // Per segment: the objective at the start values and at the fitted ones (metres for the
        // oracle, nats for the likelihood) and the values the segment ran with (q, r), or why it
        // was not tuned.
        QJsonArray fits;
        for (const SegmentTuning &fit : tuning) {
            QJsonObject o { { QStringLiteral("name"), project.segments[std::size_t(fit.segment)].name },
                { QStringLiteral("tuned"), fit.tuned() } };
            if (fit.tuned()) {
                o.insert(QStringLiteral("before"), number(fit.before));
                o.insert(QStringLiteral("after"), number(fit.after));
                o.insert(QStringLiteral("evaluations"), fit.evaluations);
                QJsonObject q { { QStringLiteral("x"), fit.q.qx }, { QStringLiteral("y"), fit.q.qy } };
                if (const ModelParameter *third
                    = thirdParameter(project.segments[std::size_t(fit.segment)].model))
                    q.insert(QLatin1String(third->key), fit.q.third);
                o.insert(QStringLiteral("q"), q);
                o.insert(QStringLiteral("r"),
                    QJsonObject { { QStringLiteral("x"), fit.r.rx }, { QStringLiteral("y"), fit.r.ry } });
            } else {
                o.insert(QStringLiteral("problem"), fit.problem);
            }
            fits.append(o);
        }
        root.insert(QStringLiteral("tuning"),
            QJsonObject { { QStringLiteral("objective"), tuningObjectiveName(project.tuning->objective) },
                { QStringLiteral("r"), project.tuning->tuneR },
                { QStringLiteral("range_decades"), project.tuning->rangeDecades },
                { QStringLiteral("segments"), fits } });
    }
    root.insert(QStringLiteral("warnings"), QJsonArray::fromStringList(result.warnings));
    return root;
}

} // namespace skytrace
