#pragma once

// Hover read-outs of the views (issue #11 item 10): what a pointer over a point, a segment or a CDF
// curve shows, as rich text for QToolTip. Pure functions of the run, tested without a view.

#include <QString>

#include <functional>

class QEvent;
class QPoint;
class QWidget;

namespace skytrace {

struct AnalysisRun;

// Point `index` (into result.points): k, time, segment and model, the RF error (glitch or clean) and
// the error of each estimator that has the point.
QString pointToolTip(const AnalysisRun &run, int index);

// Segment `index` (into result.segments): name, model, time span, points, mean speed and the clean
// mean errors of RF and EKF.
QString segmentToolTip(const AnalysisRun &run, int index);

// For a view's event filter: on a QEvent::ToolTip over `widget`, shows textAt(pointer) (or hides the
// tooltip when it is empty) and returns true; other events return false.
bool handleToolTipEvent(QWidget *widget, QEvent *event, const std::function<QString(const QPoint &)> &textAt);

} // namespace skytrace
