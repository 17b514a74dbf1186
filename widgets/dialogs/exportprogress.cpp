#include "dialogs/exportprogress.h"

#include <QDir>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolButton>

namespace skytrace {

ExportProgress::ExportProgress(QStatusBar *statusBar)
    : QWidget(statusBar)
    , m_statusBar(statusBar)
    , m_label(new QLabel(this))
    , m_bar(new QProgressBar(this))
    , m_cancel(new QToolButton(this))
{
    setObjectName(QStringLiteral("exportProgress"));
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_bar->setMaximumWidth(160);
    m_bar->setTextVisible(false);
    m_cancel->setText(tr("Cancel"));
    m_cancel->setToolTip(tr("Stop the export after the file being written; the files written stay"));
    layout->addWidget(m_label);
    layout->addWidget(m_bar);
    layout->addWidget(m_cancel);
    connect(m_cancel, &QToolButton::clicked, this, [this] {
        if (m_job) {
            m_job->cancel();
            m_label->setText(tr("Cancelling the export…"));
            m_cancel->setEnabled(false);
        }
    });
    statusBar->addPermanentWidget(this);
    hide();
}

bool ExportProgress::start(std::shared_ptr<const AnalysisRun> run, const ExportRequest &request)
{
    if (m_job) {
        m_statusBar->showMessage(tr("An export is still running: wait for it or cancel it"), 8000);
        return false;
    }
    m_job = new ExportJob(std::move(run), request, this);
    const QString folder = QDir::toNativeSeparators(request.folder);
    m_bar->setRange(0, std::max(1, m_job->fileCount()));
    m_bar->setValue(0);
    m_label->setText(tr("Exporting to %1…").arg(folder));
    m_cancel->setEnabled(true);
    show();
    connect(m_job, &ExportJob::progress, this, [this](int done, int total, const QString &file) {
        m_bar->setValue(done);
        if (m_cancel->isEnabled())
            m_label->setText(tr("Exporting %1 of %2: %3").arg(done).arg(total).arg(file));
    });
    connect(m_job, &ExportJob::finished, this, [this, folder](const QStringList &written) {
        finish(tr("Exported %n file(s) to %1", nullptr, int(written.size())).arg(folder), written);
    });
    connect(m_job, &ExportJob::cancelled, this, [this, folder](const QStringList &written) {
        finish(tr("Export cancelled: %n file(s) written to %1", nullptr, int(written.size())).arg(folder),
            written);
    });
    connect(m_job, &ExportJob::failed, this, [this](const Error &error, const QStringList &written) {
        const QString message = tr("Export failed: %1").arg(error.toString());
        finish(message, written);
        emit failed(message);
    });
    m_job->start();
    return true;
}

void ExportProgress::finish(const QString &message, const QStringList &written)
{
    hide();
    m_job->deleteLater();
    m_job = nullptr;
    m_statusBar->showMessage(message, 15000);
    emit done(written);
}

} // namespace skytrace
