#include "views/pointtooltip.h"

#include "analysis/analysisrun.h"
#include "tracking/modelregistry.h"

#include <QCoreApplication>
#include <QHelpEvent>
#include <QToolTip>

#include <cmath>

namespace skytrace {

namespace {

QString metres(double v) { return std::isfinite(v) ? QStringLiteral("%1 m").arg(v, 0, 'f', 1) : QString(); }

QString meanOf(const ErrorStatistics &e) { return e.n > 0 ? metres(e.mean) : QStringLiteral("—"); }

QString row(const QString &label, const QString &value)
{
    return QStringLiteral("<tr><td>%1</td><td align=\"right\">%2</td></tr>")
        .arg(label.toHtmlEscaped(), value);
}

} // namespace

QString pointToolTip(const AnalysisRun &run, int index)
{
    const auto &points = run.result.points;
    if (index < 0 || std::size_t(index) >= points.size())
        return {};
    const PointResult &p = points[std::size_t(index)];
    QString segment = QCoreApplication::translate("PointToolTip", "no segment");
    if (p.segment >= 0 && std::size_t(p.segment) < run.result.segments.size()) {
        const SegmentResult &s = run.result.segments[std::size_t(p.segment)];
        segment = QStringLiteral("%1 (%2)").arg(s.segment.name, segmentModelTitle(s.model));
    }
    QString html = QStringLiteral("<b>k = %1</b> · t = %2 s · %3<table>")
                       .arg(p.k)
                       .arg(p.tS, 0, 'f', 1)
                       .arg(segment.toHtmlEscaped());
    html += row(p.clean ? QCoreApplication::translate("PointToolTip", "RF error")
                        : QCoreApplication::translate("PointToolTip", "RF error (glitch)"),
        metres(p.rfError));
    // What the estimates file says about the estimate (a Keysight N6854A's CEP and sensors).
    const EstimateAttributes input = estimateAttributes(*run.experiment, p.estimateIndex);
    if (std::isfinite(input.sigmaM))
        html
            += row(QCoreApplication::translate("PointToolTip", "RF σ (from the file)"), metres(input.sigmaM));
    if (input.validSensors >= 0)
        html += row(QCoreApplication::translate("PointToolTip", "valid sensors"),
            QString::number(input.validSensors));
    if (!input.sensorNames.isEmpty())
        html
            += row(QCoreApplication::translate("PointToolTip", "sensors"), input.sensorNames.toHtmlEscaped());
    for (const EstimatorInfo &e : estimators())
        if (const double error = p.error(e.id); std::isfinite(error))
            html += row(estimatorLabel(e.id), metres(error));
    if (p.gated)
        html += row(QCoreApplication::translate("PointToolTip", "NIS gate"),
            QCoreApplication::translate("PointToolTip", "rejected"));
    return html + QStringLiteral("</table>");
}

QString segmentToolTip(const AnalysisRun &run, int index)
{
    const auto &segments = run.result.segments;
    if (index < 0 || std::size_t(index) >= segments.size())
        return {};
    const SegmentResult &s = segments[std::size_t(index)];
    QString html = QStringLiteral("<b>%1</b> · %2 · %3–%4 s<table>")
                       .arg(s.segment.name.toHtmlEscaped(), segmentModelTitle(s.model).toHtmlEscaped())
                       .arg(s.segment.startS, 0, 'f', 1)
                       .arg(s.segment.endS, 0, 'f', 1);
    html += row(QCoreApplication::translate("PointToolTip", "points (clean)"),
        QStringLiteral("%1 (%2)").arg(s.n).arg(s.nClean));
    if (std::isfinite(s.meanSpeed))
        html += row(QCoreApplication::translate("PointToolTip", "speed"),
            QStringLiteral("%1 ± %2 m/s").arg(s.meanSpeed, 0, 'f', 1).arg(s.stdSpeed, 0, 'f', 1));
    html += row(QCoreApplication::translate("PointToolTip", "RF mean error (clean)"), meanOf(s.rfClean));
    html += row(QCoreApplication::translate("PointToolTip", "EKF mean error (clean)"),
        meanOf(s.statistics(Estimator::EkfClean)));
    if (s.lostTrack())
        html += row(QCoreApplication::translate("PointToolTip", "filter"),
            QCoreApplication::translate("PointToolTip", "lost track"));
    else if (s.inconsistent())
        html += row(QCoreApplication::translate("PointToolTip", "filter"),
            QCoreApplication::translate("PointToolTip", "inconsistent (NIS)"));
    if (const int outliers = s.consistencyRaw.outliers; outliers > 0)
        html += row(
            QCoreApplication::translate("PointToolTip", "outliers (raw run)"), QString::number(outliers));
    return html + QStringLiteral("</table>");
}

bool handleToolTipEvent(QWidget *widget, QEvent *event, const std::function<QString(const QPoint &)> &textAt)
{
    if (event->type() != QEvent::ToolTip)
        return false;
    const auto *help = static_cast<QHelpEvent *>(event);
    const QString text = textAt(help->pos());
    if (text.isEmpty())
        QToolTip::hideText();
    else
        QToolTip::showText(help->globalPos(), text, widget);
    return true;
}

} // namespace skytrace
