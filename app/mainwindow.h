#pragma once

// MainWindow: the workbench window. Thin on purpose (CONVENTIONS): it owns the Document, places the
// views (trajectory; timeline and CDF) and, in docks, the panels of widgets/panels/panelregistry.h
// (which it does not name), and handles the file life cycle — open, save, save as, recent files, import,
// drag-and-drop, dirty marker, autosave and recovery. Everything else lives in the views and panels.
// A file that cannot be opened shows a message naming file, line and problem; the open work stays.
// What the user opens (menu, recent files, demo, import, drop) loads in the background with a
// progress dialog (LoadProgress); openProject() and the recovery load synchronously. The demo opens
// as an untitled copy (Save asks where to keep it; the shipped files are never written). File
// dialogs start in the project's folder, else the user's documents folder. While nothing is open
// the central area shows how to start (WelcomePage) and the edit and export actions are disabled.

#include <QMainWindow>

#include <functional>

class QStackedWidget;

namespace skytrace {

class Actions;
class Autosaver;
class WelcomePage;
class WindowLayout;
class CdfView;
class ExportProgress;
class Document;
class SegmentActions;
class TimelineView;
class TrajectoryView;
struct Project;

class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    Document *document() const { return m_document; }
    TrajectoryView *trajectoryView() const { return m_trajectory; }
    TimelineView *timelineView() const { return m_timeline; }
    CdfView *cdfView() const { return m_cdf; }
    // The registry's panels, in its order, and the one of a type (nullptr if there is none).
    const QList<QWidget *> &panels() const { return m_panels; }
    template<typename Panel>
    Panel *panel() const
    {
        for (QWidget *p : m_panels)
            if (auto *typed = qobject_cast<Panel *>(p))
                return typed;
        return nullptr;
    }
    Autosaver *autosaver() const { return m_autosaver; }
    Actions *actions() const { return m_actions; }
    SegmentActions *segmentActions() const { return m_segmentActions; } // the Segments menu's edits
    WelcomePage *welcomePage() const { return m_welcome; }
    ExportProgress *exportProgress() const { return m_exportProgress; }

    // The folder file dialogs start in: the open project's, else the user's documents folder.
    QString startFolder() const;
    // Opens the shipped demo experiment as an untitled copy, in the background.
    void openDemo();
    // Replaces the Save As file dialog (tests): gets the suggested path, returns the chosen one or
    // an empty string for Cancel.
    void setSavePathProvider(std::function<QString(const QString &suggested)> provider)
    {
        m_savePathProvider = std::move(provider);
    }

    // Opens a project file; on failure shows the error (unless quiet) and keeps the current work.
    bool openProject(const QString &path, bool quiet = false);
    // Offers to restore the copy a crashed session left behind.
    void offerRecovery();
    // The last error shown to the user (for tests).
    QString lastError() const { return m_lastError; }

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void createMenus();
    void createDocks();
    void updateTitle();
    bool maybeSave();
    bool save();
    bool saveAs();
    void openDialog();
    // The user's ways to open a project: in the background, with progress and Cancel.
    // asUntitledCopy: the project is installed without its file name (the demo).
    void openInBackground(const QString &path, bool asUntitledCopy = false);
    void projectOpened(const QString &path);
    void updateEmptyState();
    // previous: the inputs of a failed import, to show again (no unsaved-changes question then).
    void importFiles(const QStringList &files = {}, const Project *previous = nullptr);
    void showError(const QString &title, const QString &message);

private slots:
    // A panel's `message(QString)` (connected by name: the window does not know the panels' types).
    void showPanelMessage(const QString &text);

private:
    Document *m_document;
    Actions *m_actions;
    Autosaver *m_autosaver;
    TrajectoryView *m_trajectory;
    TimelineView *m_timeline;
    CdfView *m_cdf;
    SegmentActions *m_segmentActions;
    QList<QWidget *> m_panels;
    WelcomePage *m_welcome = nullptr;
    ExportProgress *m_exportProgress = nullptr;
    QStackedWidget *m_central = nullptr;
    WindowLayout *m_layout = nullptr;
    std::function<QString(const QString &)> m_savePathProvider;
    QString m_lastError;
};

} // namespace skytrace
