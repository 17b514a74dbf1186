#include "welcomepage.h"

#include "actions.h"

#include <QAction>
#include <QLabel>
#include <QMenu>
#include <QToolButton>
#include <QVBoxLayout>

namespace skytrace {

namespace {

QToolButton *actionButton(QAction *action, QWidget *parent)
{
    auto *button = new QToolButton(parent);
    button->setDefaultAction(action);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    button->setAutoRaise(true);
    button->setMinimumWidth(260);
    return button;
}

} // namespace

WelcomePage::WelcomePage(Actions *actions, QWidget *parent)
    : QWidget(parent)
    , m_actions(actions)
    , m_recent(new QVBoxLayout)
{
    setObjectName(QStringLiteral("welcomePage"));
    auto *title = new QLabel(tr("<h2>No experiment open</h2>"), this);
    auto *hint = new QLabel(tr("Open a project, import a truth log, RF estimates and sensor positions, "
                               "or look at the demo flight. Files can also be dropped on the window."),
        this);
    hint->setWordWrap(true);
    hint->setMaximumWidth(420);

    auto *column = new QVBoxLayout;
    column->addWidget(title);
    column->addWidget(hint);
    column->addSpacing(12);
    for (QAction *action : { actions->open, actions->importData, actions->openDemo })
        column->addWidget(actionButton(action, this));
    column->addSpacing(12);
    auto *recentTitle = new QLabel(tr("<b>Recent files</b>"), this);
    recentTitle->setObjectName(QStringLiteral("recentTitle"));
    column->addWidget(recentTitle);
    column->addLayout(m_recent);

    auto *outer = new QVBoxLayout(this);
    outer->addStretch(1);
    auto *row = new QHBoxLayout;
    row->addStretch(1);
    row->addLayout(column);
    row->addStretch(1);
    outer->addLayout(row);
    outer->addStretch(2);
    rebuildRecent();
}

void WelcomePage::showEvent(QShowEvent *event)
{
    rebuildRecent(); // the list may have changed while the page was hidden
    QWidget::showEvent(event);
}

void WelcomePage::rebuildRecent()
{
    while (QLayoutItem *item = m_recent->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    const QList<QAction *> recent = m_actions->recentMenu->actions();
    if (QWidget *title = findChild<QWidget *>(QStringLiteral("recentTitle")))
        title->setVisible(!recent.isEmpty());
    for (QAction *action : recent)
        m_recent->addWidget(actionButton(action, this));
}

} // namespace skytrace
