#pragma once

// InspectorPanel: everything known about the selected point — k, time (s and UTC), segment and
// model, truth/RF/EKF positions, RF and EKF errors, the σ predicted from the sensor geometry (with
// sensors), NIS and NEES, clean/gated flags.

#include <QWidget>

class QLabel;

namespace skytrace {

class Document;

class InspectorPanel : public QWidget
{
    Q_OBJECT

public:
    explicit InspectorPanel(Document *document, QWidget *parent = nullptr);

    QString text() const;

private:
    void update();

    Document *m_document;
    QLabel *m_label;
};

} // namespace skytrace
