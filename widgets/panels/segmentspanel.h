#pragma once

// SegmentsPanel: the editable segment table (name, start, end, k range, model, n, q, r) on a
// SegmentsModel. Edits become EditSegmentCommands on the document's undo stack; the model column
// edits with a combo box. Selecting a row makes its segment (by identity) the current one and selects
// its time span in every view; the row follows the current segment through edits, undo and redo.
// The toolbar deletes (also the Delete key) or merges the current segment and renumbers; Escape
// clears the selection; F2 or a double-click edits a cell (a stray letter does not).

#include <QWidget>

class QAction;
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

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void syncFromDocument();
    void selectCurrentRow();
    void deleteCurrent();

    Document *m_document;
    SegmentsModel *m_model;
    QTableView *m_view;
    QAction *m_renumber = nullptr;
    bool m_syncing = false;
};

} // namespace skytrace
