#include "tablemodels/statisticsmodel.h"

#include <cmath>
#include <limits>

namespace skytrace {

namespace {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// Which statistic a column shows and whether it is the RF (true) or EKF (false) half of a pair.
struct ColumnInfo
{
    double ErrorStatistics::*member = nullptr;
    bool rf = true;
};

ColumnInfo columnInfo(int column)
{
    switch (column) {
    case StatisticsModel::RfMinColumn:
        return { &ErrorStatistics::min, true };
    case StatisticsModel::EkfMinColumn:
        return { &ErrorStatistics::min, false };
    case StatisticsModel::RfMaxColumn:
        return { &ErrorStatistics::max, true };
    case StatisticsModel::EkfMaxColumn:
        return { &ErrorStatistics::max, false };
    case StatisticsModel::RfMeanColumn:
        return { &ErrorStatistics::mean, true };
    case StatisticsModel::EkfMeanColumn:
        return { &ErrorStatistics::mean, false };
    case StatisticsModel::RfStdColumn:
        return { &ErrorStatistics::std, true };
    case StatisticsModel::EkfStdColumn:
        return { &ErrorStatistics::std, false };
    case StatisticsModel::RfRmseColumn:
        return { &ErrorStatistics::rmse, true };
    case StatisticsModel::EkfRmseColumn:
        return { &ErrorStatistics::rmse, false };
    default:
        return {};
    }
}

double statValue(const ErrorStatistics &s, double ErrorStatistics::*member)
{
    return s.n > 0 ? s.*member : kNoValue;
}

} // namespace

StatisticsModel::StatisticsModel(QObject *parent)
    : QAbstractTableModel(parent)
{ }

void StatisticsModel::setResult(std::shared_ptr<const AnalysisResult> result)
{
    m_result = std::move(result);
    std::vector<Row> rows = buildRows();
    bool sameShape = rows.size() == m_rows.size();
    for (std::size_t i = 0; i < rows.size() && sameShape; ++i)
        sameShape = rows[i].name == m_rows[i].name;
    if (sameShape) {
        // Update in place: a live rerun keeps the view's selection and scroll position.
        m_rows = std::move(rows);
        if (!m_rows.empty())
            emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
        return;
    }
    beginResetModel();
    m_rows = std::move(rows);
    endResetModel();
}

namespace {

QString runVerdict(const QString &run, const RunConsistency &c)
{
    if (!c.ran)
        return StatisticsModel::tr("%1 run: not filtered").arg(run);
    const QString nis = std::isfinite(c.nisMean)
        ? StatisticsModel::tr("mean NIS %1, %2 % outside the 95 % bounds")
              .arg(c.nisMean, 0, 'f', 2)
              .arg(100.0 * c.nisOutside95, 0, 'f', 0)
        : StatisticsModel::tr("no NIS");
    const QString outliers = StatisticsModel::tr("%n outlier(s)", nullptr, c.outliers);
    if (c.lost())
        return StatisticsModel::tr("%1 run: LOST TRACK — %2 (%3; %4)")
            .arg(run, c.lostTrack.description(), nis, outliers);
    if (c.inconsistent)
        return StatisticsModel::tr("%1 run: inconsistent — %2 (%3; %4)")
            .arg(run, c.inconsistent.description(), nis, outliers);
    return StatisticsModel::tr("%1 run: consistent (%2; %3)").arg(run, nis, outliers);
}

} // namespace

std::vector<StatisticsModel::Row> StatisticsModel::buildRows() const
{
    std::vector<Row> rows;
    if (!m_result)
        return rows;
    for (std::size_t i = 0; i < m_result->segments.size(); ++i) {
        const SegmentResult &sr = m_result->segments[i];
        if (sr.model == SegmentModel::Excluded || sr.n == 0)
            continue;
        // The row shows the clean run: its loss of track is the one that qualifies these numbers.
        const Divergence mark = sr.consistencyClean.lost() ? Divergence::ShownRun
            : sr.consistencyRaw.lost()                     ? Divergence::OtherRun
                                                           : Divergence::None;
        Row row { sr.segment.name, segmentModelName(sr.model), int(i), sr.rfClean,
            sr.statistics(Estimator::EkfClean), mark,
            runVerdict(tr("Raw"), sr.consistencyRaw) + QLatin1Char('\n')
                + runVerdict(tr("Clean"), sr.consistencyClean) };
        rows.push_back(std::move(row));
    }
    // One Overall row per estimator the project runs, each against RF over that estimator's points:
    // the paper's EKF rows first (clean, raw, gated), then the others in the estimator table's order
    // (RTS, IMM). The "filter" columns hold the row's estimator.
    const auto overall = [&](Estimator e, const QString &name, int diverged) {
        const Comparison *c = m_result->comparison(e);
        if (!c)
            return;
        Row row { name, QString(), -1, c->rf, c->estimator,
            diverged > 0 ? Divergence::ShownRun : Divergence::None,
            tr("RF and %1 over the same %n point(s)", nullptr, c->n()).arg(estimatorLabel(e)) };
        if (diverged > 0) {
            row.toolTip += QLatin1Char('\n') + tr("%n segment(s) lost track in this run", nullptr, diverged);
        }
        rows.push_back(std::move(row));
    };
    overall(Estimator::EkfClean, tr("Overall (clean)"), m_result->divergedClean);
    overall(Estimator::EkfRaw, tr("Overall (raw)"), m_result->divergedRaw);
    overall(Estimator::EkfGated, tr("Overall (gated)"), 0);
    for (const EstimatorInfo &info : estimators())
        if (info.method != EstimatorMethod::Ekf && info.method != EstimatorMethod::GatedEkf)
            overall(info.id, tr("Overall (%1)").arg(estimatorLabel(info.id)), 0);
    rows.push_back(
        { tr("RF only, all paired (clean)"), QString(), -1, m_result->rfClean, {}, Divergence::None,
            tr("The paper's RF-only figure: every paired point with error ≤ %1 m, inside segments or not; "
               "not comparable with an EKF row")
                .arg(m_result->maxErrorM) });
    rows.push_back({ tr("RF only, all paired (raw)"), QString(), -1, m_result->rfRaw, {}, Divergence::None,
        tr("The paper's RF-only figure: every paired point, inside segments or not; not comparable with an "
           "EKF row") });
    return rows;
}

int StatisticsModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

int StatisticsModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

double StatisticsModel::value(int row, int column) const
{
    if (row < 0 || std::size_t(row) >= m_rows.size())
        return kNoValue;
    const Row &r = m_rows[std::size_t(row)];
    if (column == NColumn)
        return r.ekf.n > 0 ? r.ekf.n : r.rf.n;
    const ColumnInfo info = columnInfo(column);
    if (!info.member)
        return kNoValue;
    return statValue(info.rf ? r.rf : r.ekf, info.member);
}

QVariant StatisticsModel::data(const QModelIndex &index, int role) const
{
    if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return {};
    const Row &r = m_rows[std::size_t(index.row())];
    const int column = index.column();
    switch (role) {
    case SegmentIndexRole:
        return r.segmentIndex;
    case OverallRowRole:
        return r.segmentIndex < 0;
    case DivergedRole:
        return int(r.diverged);
    case Qt::ToolTipRole:
        return r.toolTip.isEmpty() ? QVariant() : QVariant(r.toolTip);
    case Qt::TextAlignmentRole:
        return column >= NColumn ? QVariant(int(Qt::AlignRight | Qt::AlignVCenter)) : QVariant();
    case BetterRole: {
        const ColumnInfo info = columnInfo(column);
        if (!info.member)
            return false;
        const double rf = statValue(r.rf, info.member);
        const double ekf = statValue(r.ekf, info.member);
        if (std::isnan(rf) || std::isnan(ekf))
            return false;
        return info.rf ? rf < ekf : ekf < rf;
    }
    case Qt::DisplayRole:
        if (column == SegmentColumn)
            return r.name;
        if (column == ModelColumn)
            return r.model;
        if (column == NColumn)
            return int(value(index.row(), column));
        {
            const double v = value(index.row(), column);
            return std::isnan(v) ? QStringLiteral("–") : QString::number(v, 'f', 2);
        }
    default:
        return {};
    }
}

QVariant StatisticsModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    const bool filterColumn = section == EkfMinColumn || section == EkfMaxColumn || section == EkfMeanColumn
        || section == EkfStdColumn || section == EkfRmseColumn;
    if (role == Qt::ToolTipRole && orientation == Qt::Horizontal && filterColumn)
        return tr("The filter's errors: the EKF on the clean points in a segment's row, the row's estimator "
                  "in an Overall row");
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return section + 1;
    switch (section) {
    case SegmentColumn:
        return tr("Segment");
    case ModelColumn:
        return tr("Model");
    case NColumn:
        return tr("n");
    case RfMinColumn:
        return tr("RF min");
    case EkfMinColumn:
        return tr("Filter min");
    case RfMaxColumn:
        return tr("RF max");
    case EkfMaxColumn:
        return tr("Filter max");
    case RfMeanColumn:
        return tr("RF mean");
    case EkfMeanColumn:
        return tr("Filter mean");
    case RfStdColumn:
        return tr("RF std");
    case EkfStdColumn:
        return tr("Filter std");
    case RfRmseColumn:
        return tr("RF RMSE");
    case EkfRmseColumn:
        return tr("Filter RMSE");
    default:
        return {};
    }
}

} // namespace skytrace
