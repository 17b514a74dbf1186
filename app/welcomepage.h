#pragma once

// WelcomePage: what the central area shows while no experiment is open, instead of three empty
// plots: how to start (Open…, Import Data…, Open Demo) and the recent files, as buttons bound to
// the window's actions (Actions), so they do exactly what the File menu does.

#include <QWidget>

class QVBoxLayout;

namespace skytrace {

class Actions;

class WelcomePage : public QWidget
{
    Q_OBJECT

public:
    WelcomePage(Actions *actions, QWidget *parent = nullptr);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void rebuildRecent();

    Actions *m_actions;
    QVBoxLayout *m_recent;
};

} // namespace skytrace
