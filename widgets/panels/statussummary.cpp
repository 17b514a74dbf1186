#include "panels/statussummary.h"

#include "analysis/experiment.h"
#include "document/document.h"

namespace skytrace {

StatusSummary::StatusSummary(Document *document, QWidget *parent)
    : QLabel(parent)
    , m_document(document)
{
    setObjectName(QStringLiteral("statusSummary"));
    connect(document, &Document::analysisUpdated, this, &StatusSummary::update);
    connect(document, &Document::projectChanged, this, &StatusSummary::update);
    connect(document, &Document::preparationProblemChanged, this, &StatusSummary::update);
    update();
}

void StatusSummary::update()
{
    const auto run = m_document->run();
    if (!run) {
        setText(tr("No experiment open"));
        return;
    }
    const AnalysisResult &r = run->result;
    QString text = tr("K = %1 paired · %2 cleaned away (> %3 m) · %4 unpaired")
                       .arg(r.paired)
                       .arg(r.cleanedAway)
                       .arg(r.maxErrorM)
                       .arg(r.unpaired);
    if (run->project.filter.gating.enabled)
        text += tr(" · %1 gated").arg(r.gatedCount);
    text += tr(" · last rerun %1 ms").arg(m_document->lastRerunMs(), 0, 'f', 1);
    if (m_document->isRerunPending())
        text += tr(" · rerunning…");
    // What reading the inputs left out (skipped rows, a sensor without fix, …): counted here, listed
    // in the tooltip, as the headless run prints them.
    QStringList tips = inputWarnings(*run->experiment, run->project);
    if (!tips.isEmpty())
        text = tr("⚠ %n input warning(s) (hover for details) · ", nullptr, int(tips.size())) + text;
    tips += r.warnings;
    if (const auto &problem = m_document->preparationProblem()) {
        // The settings say one alignment, the numbers are of the previous one: never silently.
        text = tr("⚠ alignment not applied, showing the previous pairing · ") + text;
        tips.prepend(tr("The alignment settings pair nothing usable: %1").arg(problem->message));
    }
    setToolTip(tips.join(QLatin1Char('\n')));
    setText(text);
}

} // namespace skytrace
