#pragma once

// ExportProgress: the status-bar side of an export in the background (issue #11 item 13). It runs
// one ExportJob at a time and shows, as a permanent status-bar widget while the job runs, what is
// being written ("Exporting 3 of 14: speed.pdf"), a progress bar and Cancel. At the end the status
// bar names the folder ("Exported 14 files to …"); a cancelled export says how many files it wrote;
// a failure is passed on through failed() for the window to show. The window keeps working meanwhile
// (the job exports the AnalysisRun it was given, whatever is edited after). Owned by the status bar.

#include "dialogs/exportjob.h"

#include <QWidget>

class QLabel;
class QProgressBar;
class QStatusBar;
class QToolButton;

namespace skytrace {

class ExportProgress : public QWidget
{
    Q_OBJECT

public:
    explicit ExportProgress(QStatusBar *statusBar);

    // Starts the export unless one is running (then returns false and says so in the status bar).
    bool start(std::shared_ptr<const AnalysisRun> run, const ExportRequest &request);
    bool isRunning() const { return m_job != nullptr; }
    ExportJob *job() const { return m_job; }
    QProgressBar *progressBar() const { return m_bar; }
    QToolButton *cancelButton() const { return m_cancel; }

signals:
    void failed(const QString &message);
    // After the status message: the files written (all of them, or as many as got done).
    void done(const QStringList &written);

private:
    void finish(const QString &message, const QStringList &written);

    QStatusBar *m_statusBar;
    QLabel *m_label;
    QProgressBar *m_bar;
    QToolButton *m_cancel;
    ExportJob *m_job = nullptr;
};

} // namespace skytrace
