#pragma once

// LinkedSelection: what the user has selected, shared by every view and panel of one document
// (DESIGN §10 "linked selection"): a point (index into AnalysisResult::points) and/or a time span in
// seconds from t0. Views write it when the user clicks or drags and redraw their highlight when it
// changes; nobody owns the views' highlight items but the views themselves.

#include <QObject>

#include <optional>
#include <utility>

namespace skytrace {

class LinkedSelection : public QObject
{
    Q_OBJECT

public:
    explicit LinkedSelection(QObject *parent = nullptr);

    int point() const { return m_point; } // -1 = none
    int segment() const { return m_segment; } // current segment (Parameters panel), -1 = none
    std::optional<std::pair<double, double>> span() const { return m_span; }

    void setPoint(int pointIndex);
    void setSpan(double startS, double endS);
    void clearSpan();
    void setSegment(int segmentIndex);
    // Select the point and ask every view to bring it into sight (the Glitches panel does this).
    void centreOn(int pointIndex);
    void clear();

signals:
    void pointChanged(int pointIndex);
    void spanChanged();
    void segmentChanged(int segmentIndex);
    void centreRequested(int pointIndex);

private:
    int m_point = -1;
    int m_segment = -1;
    std::optional<std::pair<double, double>> m_span;
};

} // namespace skytrace
