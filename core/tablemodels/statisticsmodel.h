#pragma once

// StatisticsModel: the paper's per-segment table (Tables III/IV) as a Qt model — one row per filtered
// segment, RF vs EKF min/max/mean/std/RMSE over the segment's clean points, then the overall rows
// (clean, raw, gated when enabled), each RF vs EKF over exactly the same points (AnalysisResult::
// compared), and last the paper's RF-only rows over every paired point (no EKF side: they are not
// comparable with it). Read-only; it shares the analysis result it shows. BetterRole tells which of an
// RF/EKF pair is the lower (the view draws it bold; core has no fonts). A segment whose raw or clean
// run diverged has DivergedRole ≠ None (ShownRun: the run whose numbers the row shows — a segment row
// shows the clean run —, OtherRun: only the raw run) and the verdicts in its tooltip.

#include "analysis/analysisresult.h"

#include <QAbstractTableModel>

#include <memory>

namespace skytrace {

class StatisticsModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column
    {
        SegmentColumn,
        ModelColumn,
        NColumn,
        RfMinColumn,
        EkfMinColumn,
        RfMaxColumn,
        EkfMaxColumn,
        RfMeanColumn,
        EkfMeanColumn,
        RfStdColumn,
        EkfStdColumn,
        RfRmseColumn,
        EkfRmseColumn,
        ColumnCount
    };
    enum Role
    {
        BetterRole = Qt::UserRole + 1,
        SegmentIndexRole,
        OverallRowRole,
        DivergedRole
    };

    // DivergedRole: which of the row's runs diverged.
    enum class Divergence
    {
        None = 0,
        OtherRun = 1, // the raw run of a segment row (its numbers are not in the row)
        ShownRun = 2 // the run the row's EKF numbers come from
    };

    explicit StatisticsModel(QObject *parent = nullptr);

    void setResult(std::shared_ptr<const AnalysisResult> result);

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    // The number shown in a cell, NaN for text cells or missing values (used by tests and copy).
    double value(int row, int column) const;

private:
    struct Row
    {
        QString name;
        QString model;
        int segmentIndex = -1; // -1 for the overall rows
        ErrorStatistics rf, ekf;
        Divergence diverged = Divergence::None;
        QString toolTip;
    };
    std::vector<Row> buildRows() const;

    std::shared_ptr<const AnalysisResult> m_result;
    std::vector<Row> m_rows;
};

} // namespace skytrace
