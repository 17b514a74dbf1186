#pragma once

// SegmentsModel: the segmentation of a project as a table (name, start, end, k range, model, n, q, r)
// for the Segments panel. It holds a copy of the configured segments and a shared, read-only analysis
// result for the derived columns (k range, n, q/r actually used). Edits through setData() build the
// changed Segment and hand it to the edit handler (the GUI's document turns it into an undo command
// and later calls setAnalysis() with the new state); without a handler the model edits its own copy.
// Invalid input (text that is not a number, end before start, unknown model) makes setData() fail.

#include "analysis/analysisresult.h"

#include <QAbstractTableModel>

#include <functional>
#include <memory>
#include <vector>

namespace skytrace {

class SegmentsModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column
    {
        NameColumn,
        StartColumn,
        EndColumn,
        KRangeColumn,
        ModelColumn,
        NColumn,
        QColumn,
        RColumn,
        ColumnCount
    };
    // Returns true if the edit was accepted.
    using EditHandler = std::function<bool(int row, const Segment &segment)>;

    explicit SegmentsModel(QObject *parent = nullptr);

    void setEditHandler(EditHandler handler);
    // The configured segments and (optionally) the result of analysing them. A result whose segments
    // do not match `segments` (a rerun still pending) only leaves the derived columns empty.
    void setAnalysis(std::vector<Segment> segments, std::shared_ptr<const AnalysisResult> result);
    const std::vector<Segment> &segments() const { return m_segments; }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;

    // "0.52, 0.48" (plus ", ω 0.010" for CT); parsed back by parseNoiseText.
    static QString processNoiseText(const ProcessNoise &q, SegmentModel model);
    static QString measurementNoiseText(const MeasurementNoise &r);
    // Two or three numbers separated by commas, semicolons or blanks; empty text = default from data.
    static std::optional<std::vector<double>> parseNoiseText(const QString &text);

private:
    const SegmentResult *resultFor(int row) const;

    std::vector<Segment> m_segments;
    std::shared_ptr<const AnalysisResult> m_result;
    EditHandler m_editHandler;
};

} // namespace skytrace
