#pragma once

// AutoSegmentDialog: Segments ▸ Segment Automatically…. Proposes a segmentation of the open flight
// from one of two sources: its truth (analysis/autosegmenter.h; the penalty and the minimum duration
// as live controls) or its RF estimates alone (analysis/rfsegmenter.h, the field case; hysteresis,
// smoothing and the minimum duration). Every change recomputes the proposal, lists it (name, start,
// end, duration, model), counts it, shows it on a speed-over-time preview with the timeline's bands,
// and states the EKF's clean mean error with it beside the current segmentation's; an RF proposal is
// also compared with the truth-based one (boundaries within 3 s, time with the same model). apply()
// pushes ONE undo step (ReplaceSegmentsCommand) that installs the proposal; undo brings the previous
// segments back. The proposal is computed in the background (document/backgroundwork.h): a change
// while one is computed cancels it and starts over; "Apply" waits for the current one.

#include "project/project.h"

#include <QDialog>
#include <QFutureWatcher>

#include <memory>
#include <vector>

class QComboBox;
class QCustomPlot;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QPushButton;
class QTableWidget;

namespace skytrace {

class Document;
class ProgressReporter;
struct AutoSegmentProposal;

class AutoSegmentDialog : public QDialog
{
    Q_OBJECT

public:
    explicit AutoSegmentDialog(Document *document, QWidget *parent = nullptr);
    ~AutoSegmentDialog() override; // cancels and waits for a proposal being computed

    QComboBox *sourceComboBox() const { return m_source; } // 0 = truth, 1 = RF estimates
    QDoubleSpinBox *penaltySpinBox() const { return m_penalty; }
    QDoubleSpinBox *hysteresisSpinBox() const { return m_hysteresis; }
    QDoubleSpinBox *smoothingSpinBox() const { return m_smoothing; }
    QDoubleSpinBox *minDurationSpinBox() const { return m_minDuration; }
    QTableWidget *table() const { return m_table; }
    const std::vector<Segment> &proposal() const { return m_proposal; }
    // True while a proposal is being computed (the table shows the previous one, Apply is off).
    bool isProposing() const;

    // Installs the proposal as one undo step; false (nothing pushed) when there is none.
    bool apply();

signals:
    void proposalReady(); // the table, preview and summary show the newest settings' proposal

private:
    void propose();
    void startProposal();
    void showProposal(const AutoSegmentProposal &proposal);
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
    QPushButton *m_apply = nullptr;
    std::vector<Segment> m_proposal;
    QFutureWatcher<std::shared_ptr<const AutoSegmentProposal>> *m_watcher;
    std::shared_ptr<ProgressReporter> m_progress; // the running job's cancel flag
    bool m_busy = false; // a job was started and its outcome not yet taken
    bool m_restart = false; // the settings changed while a job ran: start again when it ends
};

} // namespace skytrace
