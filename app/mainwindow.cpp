#include "mainwindow.h"

#include "actions.h"
#include "demolocator.h"
#include "dialogs/autosegmentdialog.h"
#include "dialogs/exportdialog.h"
#include "dialogs/exportprogress.h"
#include "dialogs/importdialog.h"
#include "dialogs/loadprogress.h"
#include "dialogs/simulaterfdialog.h"
#include "document/autosaver.h"
#include "document/document.h"
#include "fieldkeyfilter.h"
#include "helpdialogs.h"
#include "panels/panelregistry.h"
#include "panels/statussummary.h"
#include "segmentactions.h"
#include "views/cdfview.h"
#include "views/timelineview.h"
#include "views/trajectoryview.h"
#include "welcomepage.h"
#include "windowlayout.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHash>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

namespace skytrace {

namespace {

const QString kProjectFilter = QStringLiteral("Skytrace projects (*.skytrace.json *.json)");

bool isProjectFile(const QString &path)
{
    return path.endsWith(QStringLiteral(".skytrace.json"), Qt::CaseInsensitive)
        || path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive);
}

} // namespace

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_document(new Document(this))
    , m_actions(new Actions(m_document->undoStack(), this))
    , m_autosaver(new Autosaver(m_document, this))
    , m_trajectory(new TrajectoryView(m_document, this))
    , m_timeline(new TimelineView(m_document, this))
    , m_cdf(new CdfView(m_document, this))
    , m_segmentActions(new SegmentActions(m_document, m_timeline, this))
{
    setObjectName(QStringLiteral("mainWindow"));
    setAcceptDrops(true);
    auto *right = new QSplitter(Qt::Vertical);
    right->addWidget(m_timeline);
    right->addWidget(m_cdf);
    auto *central = new QSplitter(Qt::Horizontal);
    central->addWidget(m_trajectory);
    central->addWidget(right);
    central->setStretchFactor(0, 5);
    central->setStretchFactor(1, 6);
    m_welcome = new WelcomePage(m_actions, this);
    m_central = new QStackedWidget(this);
    m_central->addWidget(m_welcome);
    m_central->addWidget(central);
    setCentralWidget(m_central);
    new FieldKeyFilter(this);

    createDocks();
    createMenus();
    statusBar()->addPermanentWidget(new StatusSummary(m_document, this));
    m_exportProgress = new ExportProgress(statusBar());
    connect(m_exportProgress, &ExportProgress::failed, this,
        [this](const QString &message) { showError(tr("Export failed"), message); });
    new LoadProgress(m_document, this);

    connect(m_document, &Document::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_document, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_document, &Document::projectReplaced, this, &MainWindow::updateEmptyState);
    connect(m_timeline, &TimelineView::message, this,
        [this](const QString &text) { statusBar()->showMessage(text, 8000); });
    connect(m_segmentActions, &SegmentActions::message, this,
        [this](const QString &text) { statusBar()->showMessage(text, 8000); });
    // A failed autosave is told once (the previous copy is kept); the status bar says when it works again.
    connect(m_autosaver, &Autosaver::failed, this, [this](const QString &message) {
        showError(tr("Autosave failed"),
            tr("Your unsaved changes could not be backed up: %1. Save the project to another place.")
                .arg(message));
    });
    connect(m_autosaver, &Autosaver::recovered, this,
        [this] { statusBar()->showMessage(tr("Autosave works again"), 8000); });
    connect(m_actions, &Actions::recentFileTriggered, this, [this](const QString &path) {
        if (maybeSave())
            openInBackground(path);
    });
    updateTitle();
    updateEmptyState();
    m_layout->restore();
}

void MainWindow::updateEmptyState()
{
    const bool open = m_document->hasProject();
    m_central->setCurrentIndex(open ? 1 : 0);
    m_actions->exportFiles->setEnabled(open);
}

QString MainWindow::startFolder() const
{
    if (!m_document->filePath().isEmpty())
        return QFileInfo(m_document->filePath()).absolutePath();
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    return documents.isEmpty() ? QDir::homePath() : documents;
}

MainWindow::~MainWindow()
{
    // A field with focus commits its text on focus-out. Left to ~QWidget, which closes the window,
    // that commit would run after this object has stopped being a MainWindow, and the edit's signals
    // would reach its slots on a half-destroyed object (UBSan: "downcast … which does not point to an
    // object of type MainWindow", tst_workbenchfeedback under the sanitizer job). Let it commit now,
    // then take this window's slots off the document.
    for (QWidget *w = QApplication::focusWidget(); w; w = w->parentWidget())
        if (w == this) {
            QApplication::focusWidget()->clearFocus();
            break;
        }
    disconnect(m_document, nullptr, this, nullptr);
}

void MainWindow::createDocks()
{
    // Panels of a fixed form (Parameters, Point) scroll inside their dock rather than being squeezed
    // until their rows overlap (1366×768).
    auto addDock = [this](QWidget *widget, const QString &title, const QString &name, Qt::DockWidgetArea area,
                       bool scroll) {
        auto *dock = new QDockWidget(title, this);
        dock->setObjectName(name);
        if (scroll) {
            auto *area = new QScrollArea(dock);
            area->setObjectName(name + QStringLiteral("Scroll"));
            area->setWidget(widget);
            area->setWidgetResizable(true);
            area->setFrameShape(QFrame::NoFrame);
            area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
            // Never narrower than the form: without a horizontal scroll bar the fields' right
            // edge would be cut off (seen at 1366×768).
            area->setMinimumWidth(
                widget->minimumSizeHint().width() + area->verticalScrollBar()->sizeHint().width());
            dock->setWidget(area);
        } else {
            dock->setWidget(widget);
        }
        addDockWidget(area, dock);
        return dock;
    };
    QHash<QString, QDockWidget *> docks;
    QList<QDockWidget *> raised;
    for (const PanelInfo &info : panelRegistry()) {
        QWidget *panel = info.create(m_document, this);
        m_panels << panel;
        if (panel->metaObject()->indexOfSignal("message(QString)") >= 0)
            connect(panel, SIGNAL(message(QString)), this, SLOT(showPanelMessage(QString)));
        QDockWidget *dock = addDock(panel, panelTitle(info), panelDockName(info), info.area, info.scrolls);
        docks.insert(QLatin1String(info.id), dock);
        if (QDockWidget *other = info.relativeTo ? docks.value(QLatin1String(info.relativeTo)) : nullptr) {
            switch (info.place) {
            case PanelInfo::Place::RightOf:
                splitDockWidget(other, dock, Qt::Horizontal);
                break;
            case PanelInfo::Place::Below:
                splitDockWidget(other, dock, Qt::Vertical);
                break;
            case PanelInfo::Place::TabbedWith:
                tabifyDockWidget(other, dock);
                break;
            case PanelInfo::Place::Alone:
                break;
            }
        }
        if (info.raised)
            raised << dock;
    }
    for (QDockWidget *dock : raised)
        dock->raise();
    m_layout = new WindowLayout(this); // sizes the docks in proportion to the window
}

void MainWindow::showPanelMessage(const QString &text) { statusBar()->showMessage(text, 10000); }

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(m_actions->importData);
    file->addAction(m_actions->open);
    file->addMenu(m_actions->recentMenu);
    file->addAction(m_actions->openDemo);
    file->addSeparator();
    file->addAction(m_actions->save);
    file->addAction(m_actions->saveAs);
    file->addAction(m_actions->exportFiles);
    file->addSeparator();
    file->addAction(m_actions->quit);
    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(m_actions->undo);
    edit->addAction(m_actions->redo);
    QMenu *segments = menuBar()->addMenu(tr("&Segments"));
    segments->setObjectName(QStringLiteral("segmentsMenu"));
    segments->addAction(m_actions->segmentAutomatically);
    segments->addSeparator();
    m_segmentActions->addTo(segments);
    QMenu *tools = menuBar()->addMenu(tr("&Tools"));
    tools->addAction(m_actions->simulateRf);
    QMenu *view = menuBar()->addMenu(tr("&View"));
    view->addActions(m_trajectory->viewActions());
    view->addAction(m_cdf->logScaleAction());
    view->addSeparator();
    for (QDockWidget *dock : findChildren<QDockWidget *>())
        view->addAction(dock->toggleViewAction());
    view->addSeparator();
    QAction *resetLayout = view->addAction(tr("Reset &Layout"), m_layout, &WindowLayout::reset);
    resetLayout->setObjectName(QStringLiteral("resetLayout"));
    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(m_actions->keyboardShortcuts);
    help->addAction(m_actions->about);
    connect(m_actions->keyboardShortcuts, &QAction::triggered, this, [this] { showKeyboardShortcuts(this); });
    connect(m_actions->about, &QAction::triggered, this, [this] { showAbout(this); });

    connect(m_actions->importData, &QAction::triggered, this, [this] { importFiles(); });
    connect(m_actions->open, &QAction::triggered, this, &MainWindow::openDialog);
    connect(m_actions->openDemo, &QAction::triggered, this, [this] {
        if (maybeSave())
            openDemo();
    });
    connect(m_actions->save, &QAction::triggered, this, &MainWindow::save);
    connect(m_actions->saveAs, &QAction::triggered, this, &MainWindow::saveAs);
    connect(m_actions->exportFiles, &QAction::triggered, this, [this] {
        if (!m_document->run())
            return;
        ExportDialog dialog(m_document->run(), this);
        if (dialog.exec() == QDialog::Accepted)
            m_exportProgress->start(dialog.run(), dialog.request());
    });
    connect(m_actions->segmentAutomatically, &QAction::triggered, this, [this] {
        if (!m_document->run()) {
            showError(tr("Segment automatically"), tr("Open or import a flight first."));
            return;
        }
        AutoSegmentDialog dialog(m_document, this);
        if (dialog.exec() == QDialog::Accepted)
            dialog.apply();
    });
    connect(m_actions->simulateRf, &QAction::triggered, this, [this] {
        if (!m_document->hasProject()) {
            showError(tr("Simulate RF estimates"), tr("Open or import a flight first."));
            return;
        }
        SimulateRfDialog dialog(m_document, this);
        if (dialog.exec() != QDialog::Accepted)
            return;
        if (const Status status = dialog.apply(); !status)
            showError(tr("Cannot simulate RF estimates"), status.error().toString());
    });
    connect(m_actions->quit, &QAction::triggered, this, &QWidget::close);
}

void MainWindow::updateTitle()
{
    setWindowTitle(QStringLiteral("%1[*] — Skytrace").arg(m_document->displayName()));
    setWindowModified(m_document->isModified());
    m_actions->save->setEnabled(m_document->hasProject());
    m_actions->saveAs->setEnabled(m_document->hasProject());
    m_actions->exportFiles->setEnabled(m_document->hasProject());
}

void MainWindow::showError(const QString &title, const QString &message)
{
    m_lastError = message;
    statusBar()->showMessage(message, 10000);
    if (!qEnvironmentVariableIsSet("SKYTRACE_NO_DIALOGS"))
        QMessageBox::warning(this, title, message);
}

bool MainWindow::openProject(const QString &path, bool quiet)
{
    const Status status = m_document->open(path);
    if (!status) {
        if (!quiet)
            showError(tr("Cannot open project"), status.error().toString());
        else
            m_lastError = status.error().toString();
        return false;
    }
    projectOpened(path);
    return true;
}

void MainWindow::openDemo()
{
    const QString demo = findDemoProject();
    if (demo.isEmpty())
        showError(tr("Demo"), tr("The demo experiment is not installed."));
    else
        openInBackground(demo, true);
}

void MainWindow::openInBackground(const QString &path, bool asUntitledCopy)
{
    LoadTask *task = nullptr;
    if (asUntitledCopy) {
        // Read the project file here (small), forget its name, load its inputs in the background:
        // the document never knows the shipped file, so nothing can save over it.
        Expected<Project> project = loadProject(path);
        if (!project) {
            showError(tr("Cannot open project"), project.error().toString());
            return;
        }
        project->filePath.clear();
        task = m_document->loadAsync(std::move(*project));
    } else {
        task = m_document->openAsync(path);
    }
    connect(task, &LoadTask::succeeded, this, [this, path, asUntitledCopy] {
        if (asUntitledCopy)
            statusBar()->showMessage(tr("Opened %1 as an untitled copy: Save asks where to keep it")
                                         .arg(QFileInfo(path).fileName()),
                8000);
        else
            projectOpened(path);
    });
    connect(task, &LoadTask::failed, this,
        [this](const Error &error) { showError(tr("Cannot open project"), error.toString()); });
}

void MainWindow::projectOpened(const QString &path)
{
    m_actions->addRecentFile(path);
    statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 5000);
}

void MainWindow::openDialog()
{
    if (!maybeSave())
        return;
    const QString path
        = QFileDialog::getOpenFileName(this, tr("Open Project"), startFolder(), kProjectFilter);
    if (!path.isEmpty())
        openInBackground(path);
}

bool MainWindow::save()
{
    if (m_document->filePath().isEmpty())
        return saveAs();
    const Status status = m_document->save();
    if (!status) {
        showError(tr("Cannot save"), status.error().toString());
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(m_document->filePath()), 5000);
    return true;
}

bool MainWindow::saveAs()
{
    const QString suggested = m_document->filePath().isEmpty()
        ? QDir(startFolder())
              .filePath(m_document->project().suggestedName() + QStringLiteral(".skytrace.json"))
        : m_document->filePath();
    QString path = m_savePathProvider
        ? m_savePathProvider(suggested)
        : QFileDialog::getSaveFileName(this, tr("Save Project As"), suggested, kProjectFilter);
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive))
        path += QStringLiteral(".skytrace.json");
    const Status status = m_document->saveAs(path);
    if (!status) {
        showError(tr("Cannot save"), status.error().toString());
        return false;
    }
    m_actions->addRecentFile(path);
    return true;
}

bool MainWindow::maybeSave()
{
    if (!m_document->isModified())
        return true;
    const auto answer = QMessageBox::question(this, tr("Unsaved changes"),
        tr("Save the changes to %1?").arg(m_document->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::importFiles(const QStringList &files, const Project *previous)
{
    if (!previous && !maybeSave())
        return;
    ImportDialog dialog(this);
    if (previous)
        dialog.setInputs(*previous);
    else
        dialog.setFiles(files);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const Project project = dialog.project();
    // The document starts a new experiment as one CV segment over the whole flight (undoable).
    LoadTask *task = m_document->importAsync(project);
    connect(task, &LoadTask::failed, this, [this, project](const Error &error) {
        showError(tr("Cannot import"), error.toString());
        // Back to the dialog with the inputs as they were, to fix what the message names.
        QTimer::singleShot(0, this, [this, project] { importFiles({}, &project); });
    });
}

void MainWindow::offerRecovery()
{
    const auto orphan = Autosaver::pendingRecovery();
    if (!orphan)
        return;
    if (!orphan->project) {
        Autosaver::discardCopy(orphan->copyPath);
        return;
    }
    Project project = orphan->project.value();
    const auto answer = QMessageBox::question(this, tr("Recover unsaved work"),
        tr("Skytrace did not exit cleanly last time. Restore the unsaved changes of %1?")
            .arg(project.displayName()));
    if (answer == QMessageBox::Yes) {
        const Status status = m_document->load(std::move(project), true);
        if (!status) {
            showError(tr("Cannot recover"), status.error().toString());
            return; // the copy stays for another try
        }
        m_autosaver->saveNow(); // this instance's copy holds the work now
    }
    Autosaver::discardCopy(orphan->copyPath);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    m_autosaver->discard();
    m_layout->save();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    QStringList files;
    for (const QUrl &url : event->mimeData()->urls())
        if (url.isLocalFile())
            files << url.toLocalFile();
    if (files.isEmpty())
        return;
    event->acceptProposedAction();
    if (files.size() == 1 && isProjectFile(files.first())) {
        if (maybeSave())
            openInBackground(files.first());
        return;
    }
    importFiles(files);
}

} // namespace skytrace
