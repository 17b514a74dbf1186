#pragma once

// An inline message strip above a view (issue #11 item 13), in the manner of KDE's KMessageWidget
// and the QGIS message bar: an icon, one line of text (wrapped when long), a few action buttons and a
// close button. Used for problems that concern one view and must not block the user (a basemap
// that cannot be read): no modal box, no text painted into the plot.

#include <QFrame>

class QAction;
class QHBoxLayout;
class QLabel;

namespace skytrace {

class MessageBar : public QFrame
{
    Q_OBJECT
public:
    explicit MessageBar(QWidget *parent = nullptr);

    // Shows `text` with a button per action (the actions stay owned by the caller).
    void showMessage(const QString &text, const QList<QAction *> &actions = {});
    void clear(); // hides the bar
    QString text() const;

private:
    QLabel *m_icon;
    QLabel *m_text;
    QHBoxLayout *m_buttons;
};

} // namespace skytrace
