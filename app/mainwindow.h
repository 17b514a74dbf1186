#pragma once

// MainWindow: the workbench window. Thin on purpose (CONVENTIONS): it owns the Document, places the
// views (trajectory; timeline and CDF) and the panels (segments, statistics, parameters, glitches,
// inspector) in docks, and handles the file life cycle — open, save, save as, recent files, import,
// drag-and-drop, dirty marker, autosave and recovery. Everything else lives in the views and panels.
// A file that cannot be opened shows a message naming file, line and problem; the open work stays.
// What the user opens (menu, recent files, demo, import, drop) loads in the background with a
// progress dialog (LoadProgress); openProject() and the recovery load synchronously.

#include <QMainWindow>

namespace skytrace {

class Actions;
class Autosaver;
class CdfView;
class Document;
class GlitchesPanel;
class InspectorPanel;
class ParametersPanel;
class SegmentsPanel;
class StatisticsPanel;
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
    SegmentsPanel *segmentsPanel() const { return m_segments; }
    StatisticsPanel *statisticsPanel() const { return m_statistics; }
    ParametersPanel *parametersPanel() const { return m_parameters; }
    GlitchesPanel *glitchesPanel() const { return m_glitches; }
    InspectorPanel *inspectorPanel() const { return m_inspector; }
    Autosaver *autosaver() const { return m_autosaver; }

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
    void openInBackground(const QString &path);
    void projectOpened(const QString &path);
    // previous: the inputs of a failed import, to show again (no unsaved-changes question then).
    void importFiles(const QStringList &files = {}, const Project *previous = nullptr);
    void showError(const QString &title, const QString &message);

    Document *m_document;
    Actions *m_actions;
    Autosaver *m_autosaver;
    TrajectoryView *m_trajectory;
    TimelineView *m_timeline;
    CdfView *m_cdf;
    SegmentsPanel *m_segments = nullptr;
    StatisticsPanel *m_statistics = nullptr;
    ParametersPanel *m_parameters = nullptr;
    GlitchesPanel *m_glitches = nullptr;
    InspectorPanel *m_inspector = nullptr;
    QString m_lastError;
};

} // namespace skytrace
