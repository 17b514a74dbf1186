#pragma once

// Actions: the application-wide QActions of the main window (file handling, undo/redo, quit, help) with
// their standard shortcuts, and the recent-files menu kept in QSettings. The window connects the
// file actions to its handlers; undo/redo come from the document's QUndoStack. Views and panels
// own their own actions (CONVENTIONS: thin MainWindow, LabPlot's ActionsManager).

#include <QObject>
#include <QStringList>

class QAction;
class QMenu;
class QUndoStack;
class QWidget;

namespace skytrace {

class Actions : public QObject
{
    Q_OBJECT

public:
    static constexpr int kMaxRecentFiles = 8;

    Actions(QUndoStack *undoStack, QWidget *parent);

    QAction *importData;
    QAction *open;
    QAction *openDemo;
    QAction *save;
    QAction *saveAs;
    QAction *exportFiles;
    QAction *simulateRf; // Tools ▸ Simulate RF estimates… (SimulateRfDialog)
    QAction *segmentAutomatically; // Segments ▸ Segment Automatically… (AutoSegmentDialog)
    QAction *quit;
    QAction *undo;
    QAction *redo;
    QAction *keyboardShortcuts;
    QAction *about;
    QMenu *recentMenu;

    void addRecentFile(const QString &path);
    QStringList recentFiles() const;

signals:
    void recentFileTriggered(const QString &path);

private:
    void rebuildRecentMenu();
};

} // namespace skytrace
