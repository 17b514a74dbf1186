#pragma once

// AutoSegmentDialog: Segments ▸ Segment Automatically…. Proposes a segmentation of the open flight
// from its truth (analysis/autosegmenter.h) with the penalty and the minimum duration as live
// controls: every change recomputes the proposal, lists it (name, start, end, duration, model),
// counts it, shows it on a speed-over-time preview with the timeline's bands, and states the EKF's
// clean mean error with it beside the current segmentation's. apply() pushes ONE undo step
// (ReplaceSegmentsCommand) that installs the proposal; undo brings the previous segments back.

#include "project/project.h"

#include <QDialog>

#include <vector>

class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QTableWidget;

namespace skytrace {

class Document;

class AutoSegmentDialog : public QDialog
{
    Q_OBJECT

public:
    explicit AutoSegmentDialog(Document *document, QWidget *parent = nullptr);

    QDoubleSpinBox *penaltySpinBox() const { return m_penalty; }
    QDoubleSpinBox *minDurationSpinBox() const { return m_minDuration; }
    QTableWidget *table() const { return m_table; }
    const std::vector<Segment> &proposal() const { return m_proposal; }

    // Installs the proposal as one undo step; false (nothing pushed) when there is none.
    bool apply();

private:
    void propose();

    Document *m_document;
    QDoubleSpinBox *m_penalty;
    QDoubleSpinBox *m_minDuration;
    QTableWidget *m_table;
    QLabel *m_summary;
    QCustomPlot *m_preview;
    std::vector<Segment> m_proposal;
};

} // namespace skytrace
