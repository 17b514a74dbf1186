#pragma once

// StatusSummary: the permanent status-bar text of a document — K paired points, how many the
// max error removed, gated points, and how long the last rerun took.

#include <QLabel>

namespace skytrace {

class Document;

class StatusSummary : public QLabel
{
    Q_OBJECT

public:
    explicit StatusSummary(Document *document, QWidget *parent = nullptr);

private:
    void update();

    Document *m_document;
};

} // namespace skytrace
