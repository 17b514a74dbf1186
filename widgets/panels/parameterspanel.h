#pragma once

// ParametersPanel: the filter parameters of the current segment (q_x, q_y, q_ω, r_x, r_y with units,
// log-scale spin boxes; "from data" switches; "Estimate from truth") and the project-wide analysis
// settings (max error, time offset with "Estimate" — the clock offset from the data as one
// undo step, analysis/offsetestimator.h —, alignment mode, NIS gating, RTS smoother, IMM). Every change is
// an undo command; consecutive spins of one box merge into one step. The boxes are refreshed from the
// document after every rerun with their signals blocked, so showing a value never creates an edit.
// A typed value a field refuses (out of range, not a number) is told right under it and in message()
// (RangeNotice) until the next valid edit. A field without a value (no experiment, no segment selected, an
// excluded segment, a rerun still pending) shows nothing; without an experiment the whole panel is disabled.

#include "analysis/offsetestimator.h"
#include "analysis/tuning.h"

#include <QFutureWatcher>
#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace skytrace {

class Document;
class LogSpinBox;
class RangeNotice;
class TuneJob;

class ParametersPanel : public QWidget
{
    Q_OBJECT

public:
    enum Field
    {
        Qx,
        Qy,
        Third, // the model's third q parameter (registry), hidden for models without one
        Rx,
        Ry
    };

    explicit ParametersPanel(Document *document, QWidget *parent = nullptr);

    QDoubleSpinBox *spinBox(Field field) const;
    QDoubleSpinBox *maxErrorSpinBox() const { return m_maxError; }
    QPushButton *estimateButton() const { return m_estimate; }
    QPushButton *estimateOffsetButton() const { return m_estimateOffset; }
    QPushButton *tuneSegmentButton() const { return m_tuneSegment; }
    QPushButton *tuneAllButton() const { return m_tuneAll; }
    QPushButton *cancelTuneButton() const { return m_cancelTune; }
    QProgressBar *tuneProgressBar() const { return m_tuneProgress; }
    bool isTuning() const { return m_tuneJob != nullptr; }
    bool isEstimatingOffset() const { return m_estimatingOffset; }
    QComboBox *tuneObjectiveBox() const { return m_tuneObjective; }
    QDoubleSpinBox *offsetSpinBox() const { return m_offset; }

signals:
    // A line for the status bar (the clock-offset estimate: its value and confidence, or why none).
    void message(const QString &text);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void syncFromDocument();
    void editField(Field field, double value);
    void setFromData(bool q, bool fromData);
    void estimateFromTruth();
    void estimateClockOffset();
    // q and r of the selected segment / of every filtered segment fitted (analysis/tuning.h) by the
    // chosen objective in the background (document/tunejob.h: progress and Cancel under the buttons),
    // then applied as one undo step unless an edit came meanwhile; the status bar says by how much the
    // objective fell.
    void tune(bool all);
    void applyTuning(const TuneJob &job, const std::vector<SegmentTuning> &fits, bool all, int index);
    void tuneEnded();
    // The clock-offset estimate's result, computed in the background (estimateClockOffset).
    void applyClockOffset(const OffsetEstimate &estimate);
    int currentSegment() const;

    Document *m_document;
    QGroupBox *m_segmentBox;
    LogSpinBox *m_spins[5];
    QLabel *m_thirdLabel;
    QCheckBox *m_qFromData;
    QCheckBox *m_rFromData;
    QPushButton *m_estimate;
    QComboBox *m_tuneObjective;
    QPushButton *m_tuneSegment;
    QPushButton *m_tuneAll;
    QProgressBar *m_tuneProgress;
    QPushButton *m_cancelTune;
    TuneJob *m_tuneJob = nullptr; // the tuning running, if any (a child: deleted with the panel)
    QFutureWatcher<OffsetEstimate> m_offsetWatcher; // the clock-offset estimate running, if any
    quint64 m_offsetDataGeneration = 0; // the data it was started on
    bool m_estimatingOffset = false; // until its result is handled
    QDoubleSpinBox *m_maxError;
    QDoubleSpinBox *m_offset;
    QPushButton *m_estimateOffset;
    QComboBox *m_alignmentMode;
    QCheckBox *m_gating;
    QCheckBox *m_smoother;
    QCheckBox *m_adaptiveR;
    QCheckBox *m_imm;
    QComboBox *m_noise;
    std::vector<RangeNotice *> m_notices; // one under each numeric field
};

} // namespace skytrace
