#pragma once

// SegmentsPanel: the editable segment table (name, start, end, k range, model, n, q, r) on a
// SegmentsModel. Edits become EditSegmentCommands on the document's undo stack; the model column
// edits with a combo box. Selecting a row makes it the current segment and selects its time span in
// every view; the panel's toolbar deletes or merges the current segment.

#include <QWidget>

class QTableView;

namespace skytrace {

class Document;
class SegmentsModel;

class SegmentsPanel : public QWidget
{
    Q_OBJECT

public:
    explicit SegmentsPanel(Document *document, QWidget *parent = nullptr);

    QTableView *view() const { return m_view; }
    SegmentsModel *model() const { return m_model; }

private:
    void syncFromDocument();
    void selectCurrentRow();

    Document *m_document;
    SegmentsModel *m_model;
    QTableView *m_view;
};

} // namespace skytrace
