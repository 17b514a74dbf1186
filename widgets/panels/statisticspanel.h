#pragma once

// StatisticsPanel: the per-segment RF vs EKF table (the paper's Tables III/IV) and the overall rows,
// on a StatisticsModel; the lower value of each RF/EKF pair is bold. Buttons copy the table as LaTeX
// or Markdown (the same text the headless run writes). Clicking a segment row selects that segment.

#include <QWidget>

class QTableView;

namespace skytrace {

class Document;
class StatisticsModel;

class StatisticsPanel : public QWidget
{
    Q_OBJECT

public:
    explicit StatisticsPanel(Document *document, QWidget *parent = nullptr);

    QTableView *view() const { return m_view; }
    StatisticsModel *model() const { return m_model; }

private:
    Document *m_document;
    StatisticsModel *m_model;
    QTableView *m_view;
};

} // namespace skytrace
