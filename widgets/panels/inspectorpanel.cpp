#include "panels/inspectorpanel.h"

#include "analysis/analysis.h"
#include "document/document.h"
#include "panels/displaynames.h"
#include "tracking/modelregistry.h"

#include <QDateTime>
#include <QLabel>
#include <QTimeZone>
#include <QVBoxLayout>

#include <cmath>

namespace skytrace {

namespace {

QString metres(double v)
{
    return std::isnan(v) ? QStringLiteral("–") : QString::number(v, 'f', 2) + QStringLiteral(" m");
}

QString position(const Eigen::Vector2d &p)
{
    return QStringLiteral("(%1, %2)").arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1);
}

} // namespace

InspectorPanel::InspectorPanel(Document *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_label(new QLabel(this))
{
    m_label->setObjectName(QStringLiteral("inspectorText"));
    m_label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_label->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    m_label->setWordWrap(true);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_label);
    connect(document->selection(), &LinkedSelection::pointChanged, this, &InspectorPanel::update);
    connect(document, &Document::analysisUpdated, this, &InspectorPanel::update);
    update();
}

QString InspectorPanel::text() const { return m_label->text(); }

void InspectorPanel::update()
{
    const auto run = m_document->run();
    const int index = m_document->selection()->point();
    if (!run || index < 0 || std::size_t(index) >= run->result.points.size()) {
        m_label->setText(tr("Click a point in the trajectory or the timeline."));
        return;
    }
    const PointResult &p = run->result.points[std::size_t(index)];
    QString segment = tr("none");
    if (p.segment >= 0 && std::size_t(p.segment) < run->result.segments.size()) {
        const SegmentResult &sr = run->result.segments[std::size_t(p.segment)];
        segment = sr.segment.name + QStringLiteral(" (") + segmentModelLabel(sr.model) + QLatin1Char(')');
    }
    const QString utc = QDateTime::fromMSecsSinceEpoch(p.t / 1000000, QTimeZone::utc())
                            .toString(QStringLiteral("yyyy-MM-dd hh:mm:ss.zzz 'UTC'"));
    QString html = QStringLiteral("<table>");
    auto row = [&html](const QString &key, const QString &value) {
        html
            += QStringLiteral("<tr><td><b>%1</b>&nbsp;</td><td>%2</td></tr>").arg(key, value.toHtmlEscaped());
    };
    row(tr("k"), QString::number(p.k));
    row(tr("time"), QString::number(p.tS, 'f', 3) + QStringLiteral(" s"));
    row(tr("UTC"), utc);
    row(tr("segment"), segment);
    row(tr("truth"), position(p.truth));
    row(tr("RF"), position(p.rf));
    row(tr("RF error"),
        metres(p.rfError) + (p.rfError <= run->result.maxErrorM ? QString() : tr(" (glitch)")));
    // What the estimates file says about it: its σ (sigma_m, or a CEP / 1.1774) and the sensors of a
    // Keysight N6854A geolocation.
    const EstimateAttributes input = estimateAttributes(*run->experiment, p.estimateIndex);
    if (std::isfinite(input.sigmaM))
        row(tr("RF σ (from the file)"), metres(input.sigmaM));
    if (input.validSensors >= 0)
        row(tr("valid sensors"), QString::number(input.validSensors));
    if (!input.sensorNames.isEmpty())
        row(tr("sensors"), input.sensorNames);
    // The σ the sensor geometry predicts at the estimate (issue #27), whether or not the geometry
    // rule (cleaning.max_predicted_sigma_m) is on; the rule's verdict beside it when it is.
    if (const PredictedSigma predicted(*run->data, run->project.timingSigmaNsOrDefault());
        predicted.available()) {
        const double sigma = predicted.at(p.rf, p.tS);
        QString value = std::isinf(sigma) ? tr("unbounded (singular geometry)") : metres(sigma);
        if (run->result.maxPredictedSigmaM && p.overPredictedSigma)
            value += tr(" (over the limit of %1 m: cleaned away)").arg(*run->result.maxPredictedSigmaM);
        row(tr("predicted σ"), value);
    }
    // Every estimator the run has (estimator.h), in its order.
    for (const Estimator e : run->result.enabledEstimators())
        row(tr("%1 error").arg(estimatorLabel(e)), metres(p.error(e)));
    row(tr("NIS raw / clean"),
        (std::isnan(p.nisRaw) ? QStringLiteral("–") : QString::number(p.nisRaw, 'f', 2))
            + QStringLiteral(" / ")
            + (std::isnan(p.nisClean) ? QStringLiteral("–") : QString::number(p.nisClean, 'f', 2)));
    row(tr("NEES"), std::isnan(p.neesClean) ? QStringLiteral("–") : QString::number(p.neesClean, 'f', 2));
    if (std::isfinite(p.immProbability[0])) {
        QStringList names, values;
        for (const ModelInfo &m : motionModels()) {
            if (!m.inImm)
                continue;
            names << QLatin1String(m.name);
            values << QString::number(p.immProbability[std::size_t(m.id)], 'f', 2);
        }
        row(tr("IMM P(%1)").arg(names.join(QStringLiteral(" / "))), values.join(QStringLiteral(" / ")));
    }
    if (p.output(Estimator::EkfGated))
        row(tr("gated"), p.gated ? tr("yes: the gate rejected it") : tr("no"));
    html += QStringLiteral("</table>");
    m_label->setText(html);
}

} // namespace skytrace
