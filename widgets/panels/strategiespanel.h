#pragma once

// StrategiesPanel: the side-by-side of localisation strategies (analysis/strategies.h) for the open
// experiment — the paper's method against gating, the IMM, automatic segments from the truth and
// from the RF estimates alone, the smoother and oracle tuning — with mean / p90 / max over the same
// points and the glitch precision and recall of the truth-free ones. Computed on request ("Compare",
// it reruns the analysis seven ways: 17 ms on the demo, ~0.4 s on a one-hour flight) as a background
// job (document/backgroundwork.h), from the immutable run it was asked on, while the window stays
// live; after an
// edit the table says that it shows the experiment as it was, until compared again.

#include "analysis/strategies.h"

#include <QFutureWatcher>
#include <QWidget>

class QLabel;
class QPushButton;
class QTableWidget;

namespace skytrace {

class Document;

class StrategiesPanel : public QWidget
{
    Q_OBJECT

public:
    explicit StrategiesPanel(Document *document, QWidget *parent = nullptr);
    ~StrategiesPanel() override; // waits for a comparison in progress

    QTableWidget *table() const { return m_table; }
    QPushButton *compareButton() const { return m_compare; }
    QLabel *summary() const { return m_summary; }

    // Starts the comparison of the document's current analysis on a worker; false when nothing is
    // open or one is already running. The table fills when it is done (comparisonFinished).
    bool compare();
    bool isComparing() const { return m_comparing; }

signals:
    void comparisonFinished();

private:
    void markStale();
    void showComparison(const StrategyComparison &c, qint64 ms);

    Document *m_document;
    QTableWidget *m_table;
    QPushButton *m_compare;
    QLabel *m_summary;
    bool m_shown = false; // the table holds a comparison
    bool m_editedSince = false; // the project changed while the comparison ran
    QFutureWatcher<StrategyComparison> m_watcher; // the comparison running, if any
    bool m_comparing = false;
    bool m_dropResult = false; // the experiment was replaced while it ran
    qint64 m_startedMs = 0;
};

} // namespace skytrace
