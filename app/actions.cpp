#include "actions.h"

#include <QAction>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>
#include <QUndoStack>
#include <QWidget>

namespace skytrace {

namespace {

const QString kRecentKey = QStringLiteral("recentFiles");

} // namespace

Actions::Actions(QUndoStack *undoStack, QWidget *parent)
    : QObject(parent)
    , importData(new QAction(tr("&Import Data…"), this))
    , open(new QAction(tr("&Open…"), this))
    , openDemo(new QAction(tr("Open &Demo"), this))
    , save(new QAction(tr("&Save"), this))
    , saveAs(new QAction(tr("Save &As…"), this))
    , exportFiles(new QAction(tr("&Export Figures and Tables…"), this))
    , simulateRf(new QAction(tr("Simulate RF &Estimates…"), this))
    , segmentAutomatically(new QAction(tr("Segment &Automatically…"), this))
    , quit(new QAction(tr("&Quit"), this))
    , undo(undoStack->createUndoAction(this, tr("&Undo")))
    , redo(undoStack->createRedoAction(this, tr("&Redo")))
    , keyboardShortcuts(new QAction(tr("&Keyboard Shortcuts"), this))
    , about(new QAction(tr("&About Skytrace"), this))
    , recentMenu(new QMenu(tr("Open &Recent"), parent))
{
    simulateRf->setObjectName(QStringLiteral("simulateRfAction"));
    segmentAutomatically->setObjectName(QStringLiteral("segmentAutomatically"));
    importData->setShortcut(QKeySequence::New);
    open->setShortcut(QKeySequence::Open);
    save->setShortcut(QKeySequence::Save);
    saveAs->setShortcut(QKeySequence::SaveAs);
    exportFiles->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    quit->setShortcut(QKeySequence::Quit);
    undo->setShortcut(QKeySequence::Undo);
    redo->setShortcut(QKeySequence::Redo);
    keyboardShortcuts->setShortcut(QKeySequence::HelpContents);
    about->setMenuRole(QAction::AboutRole);
    // Shortcuts must work wherever the focus is (a table or a plot), so the actions live on the window.
    for (QAction *a : { importData, open, save, saveAs, exportFiles, quit, undo, redo, keyboardShortcuts })
        parent->addAction(a);
    rebuildRecentMenu();
}

QStringList Actions::recentFiles() const { return QSettings().value(kRecentKey).toStringList(); }

void Actions::addRecentFile(const QString &path)
{
    QStringList files = recentFiles();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    QSettings().setValue(kRecentKey, files);
    rebuildRecentMenu();
}

void Actions::rebuildRecentMenu()
{
    recentMenu->clear();
    const QStringList files = recentFiles();
    for (const QString &file : files) {
        QAction *action = recentMenu->addAction(QFileInfo(file).fileName());
        action->setToolTip(file);
        connect(action, &QAction::triggered, this, [this, file] { emit recentFileTriggered(file); });
    }
    recentMenu->setEnabled(!files.isEmpty());
}

} // namespace skytrace
