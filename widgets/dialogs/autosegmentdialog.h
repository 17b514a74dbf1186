#pragma once

// AutoSegmentDialog: Segments ▸ Segment Automatically…. Proposes a segmentation of the open flight
// from one of two sources: its truth (analysis/autosegmenter.h; the penalty and the minimum duration
// as live controls) or its RF estimates alone (analysis/rfsegmenter.h, the field case; hysteresis,
// smoothing and the minimum duration). Every change recomputes the proposal, lists it (name, start,
// end, duration, model), counts it, shows it on a speed-over-time preview with the timeline's bands,
// and states the EKF's clean mean error with it beside the current segmentation's; an RF proposal is
// also compared with the truth-based one (boundaries within 3 s, time with the same model). apply()
// pushes ONE undo step (ReplaceSegmentsCommand) that installs the proposal; undo brings the previous
// segments back.

#include "project/project.h"

#include <QDialog>

#include <vector>

class QComboBox;
class QCustomPlot;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QTableWidget;

namespace skytrace {

class Document;

class AutoSegmentDialog : public QDialog
{
    Q_OBJECT

public:
    explicit AutoSegmentDialog(Document *document, QWidget *parent = nullptr);

    QComboBox *sourceComboBox() const { return m_source; } // 0 = truth, 1 = RF estimates
    QDoubleSpinBox *penaltySpinBox() const { return m_penalty; }
    QDoubleSpinBox *hysteresisSpinBox() const { return m_hysteresis; }
    QDoubleSpinBox *smoothingSpinBox() const { return m_smoothing; }
    QDoubleSpinBox *minDurationSpinBox() const { return m_minDuration; }
    QTableWidget *table() const { return m_table; }
    const std::vector<Segment> &proposal() const { return m_proposal; }

    // Installs the proposal as one undo step; false (nothing pushed) when there is none.
    bool apply();

private:
    void propose();
    void sourceChanged();
    bool fromRf() const;

    Document *m_document;
    QComboBox *m_source;
    QDoubleSpinBox *m_penalty;
    QDoubleSpinBox *m_hysteresis;
    QDoubleSpinBox *m_smoothing;
    QFormLayout *m_form;
    double m_truthMinDurationS;
    double m_rfMinDurationS;
    QDoubleSpinBox *m_minDuration;
    QTableWidget *m_table;
    QLabel *m_summary;
    QCustomPlot *m_preview;
    std::vector<Segment> m_proposal;
};

} // namespace skytrace
