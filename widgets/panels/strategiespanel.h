#pragma once

// StrategiesPanel: the side-by-side of localisation strategies (analysis/strategies.h) for the open
// experiment — the paper's method against gating, the IMM, automatic segments from the truth and
// from the RF estimates alone, the smoother and oracle tuning — with mean / p90 / max over the same
// points and the glitch precision and recall of the truth-free ones. Computed on request ("Compare",
// it reruns the analysis seven ways); after an edit the table says that it shows the experiment as
// it was, until compared again.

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

    QTableWidget *table() const { return m_table; }
    QPushButton *compareButton() const { return m_compare; }
    QLabel *summary() const { return m_summary; }

    // Runs the comparison on the document's current analysis; false when nothing is open.
    bool compare();

private:
    void markStale();

    Document *m_document;
    QTableWidget *m_table;
    QPushButton *m_compare;
    QLabel *m_summary;
    bool m_shown = false; // the table holds a comparison
};

} // namespace skytrace
