#pragma once

// GlitchesPanel: the points whose RF error is over the max error or that the NIS gate
// rejected, with time, k, error and why they are listed. Selecting one selects it in every view and
// centres the views on it. Rebuilt after every rerun (a few hundred rows at most).

#include <QWidget>

class QTableWidget;
class QLabel;

namespace skytrace {

class Document;

class GlitchesPanel : public QWidget
{
    Q_OBJECT

public:
    explicit GlitchesPanel(Document *document, QWidget *parent = nullptr);

    QTableWidget *table() const { return m_table; }

private:
    void rebuild();

    Document *m_document;
    QTableWidget *m_table;
    QLabel *m_summary;
};

} // namespace skytrace
