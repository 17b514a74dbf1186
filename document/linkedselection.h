#pragma once

// LinkedSelection: what the user has selected, shared by every view and panel of one document
// (DESIGN §10 "linked selection"): a point (index into AnalysisResult::points), a time span in
// seconds from t0 and the current segment. The segment is held by identity (Segment::id), not by
// row: it stays the same segment when segments are inserted or removed before it, renamed, or an
// undo/redo puts them back. If the selected segment goes away (undo of the split that made it, a
// merge, a delete), the segment now covering its middle takes over, else nothing is selected.
// Views write it when the user clicks or drags and redraw their highlight when it changes; nobody
// owns the views' highlight items but the views themselves. The segments it resolves against belong
// to the document (it reads them, never changes them).

#include <QObject>

#include <optional>
#include <utility>
#include <vector>

namespace skytrace {

struct Segment;

class LinkedSelection : public QObject
{
    Q_OBJECT

public:
    // `segments`: the document's segment list (outlives the selection).
    explicit LinkedSelection(const std::vector<Segment> *segments, QObject *parent = nullptr);

    int point() const { return m_point; } // -1 = none
    // The current segment's index in the document's segments (Parameters panel), -1 = none.
    int segment() const;
    quint64 segmentId() const { return m_segmentId; } // 0 = none
    std::optional<std::pair<double, double>> span() const { return m_span; }

    void setPoint(int pointIndex);
    void setSpan(double startS, double endS);
    void clearSpan();
    // Selects the segment at this index of the document's segments now (-1: none).
    void setSegment(int segmentIndex);
    void setSegmentId(quint64 id);
    // Select the point and ask every view to bring it into sight (the Glitches panel does this).
    void centreOn(int pointIndex);
    void clear();
    // Called by the document after its segments changed: follows the selected segment (see above).
    void segmentsEdited();

signals:
    void pointChanged(int pointIndex);
    void spanChanged();
    // A different segment is current (its index now, -1 = none).
    void segmentChanged(int segmentIndex);
    void centreRequested(int pointIndex);

private:
    const std::vector<Segment> *m_segments;
    int m_point = -1;
    quint64 m_segmentId = 0;
    double m_segmentMiddleS = 0.0; // where the selected segment was, for when it goes away
    std::optional<std::pair<double, double>> m_span;
};

} // namespace skytrace
