#include "dialogs/exportjob.h"

#include "export/outputfiles.h"
#include "figures/figureexporter.h"
#include "util/atomicwrite.h"

#include "document/backgroundwork.h"
#include "plots/qcpinclude.h"
#include <QDir>
#include <QMetaObject>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

namespace skytrace {

ExportJob::ExportJob(std::shared_ptr<const AnalysisRun> run, ExportRequest request, QObject *parent)
    : QObject(parent)
    , m_run(std::move(run))
    , m_request(std::move(request))
{
    if (m_run) {
        m_planned = plannedFiles(*m_run, m_request);
        for (FigureKind kind : m_request.figures)
            for (int page = 0; page < FigureExporter::pageCount(kind, *m_run); ++page)
                m_pages.append({ kind, page });
    }
    if (m_request.formats.isEmpty())
        m_pages.clear();
}

ExportJob::~ExportJob()
{
    m_cancel = true;
    m_tables.disconnect(this);
    if (m_running && !m_tablesDone) // the table job is out
        m_tables.waitForFinished();
}

QStringList ExportJob::plannedFiles(const AnalysisRun &run, const ExportRequest &request)
{
    QStringList names;
    for (FigureKind kind : request.figures)
        for (int page = 0; page < FigureExporter::pageCount(kind, run); ++page)
            for (FigureFormat format : request.formats)
                names << FigureExporter::fileName(kind, format, page);
    if (request.tablesAndTracks)
        names << outputFileNames({ .run = run });
    return names;
}

QStringList ExportJob::written() const { return m_figuresWritten + m_tablesWritten; }

Status ExportJob::createFolder() const
{
    if (!m_run)
        return makeError(tr("nothing to export"));
    const QString folder = m_request.folder.trimmed();
    if (folder.isEmpty() || !QDir(folder).mkpath(QStringLiteral(".")))
        return makeError(tr("cannot create the folder"), m_request.folder);
    return Ok {};
}

bool ExportJob::figureStep()
{
    if (m_cancel || m_error || m_nextPage >= m_pages.size())
        return false;
    const Page &page = m_pages[m_nextPage];
    const QDir dir(m_request.folder.trimmed());
    if (!m_pagePlot) {
        m_pageSize = FigureExporter::figureSize(page.kind, *m_run, m_request.sizeInches, page.page);
        auto plot = FigureExporter::buildPage(page.kind, *m_run, m_pageSize, m_request.dpi, page.page,
            m_request.formats, FigureExporter::kAutomaticResolution, m_request.palette);
        if (!plot) {
            Error e = plot.error();
            e.file = dir.absoluteFilePath(e.file);
            m_error = e;
            return false;
        }
        m_pagePlot = std::move(plot).value();
        m_nextFormat = 0;
        return true;
    }
    const FigureFormat format = m_request.formats[m_nextFormat];
    const QString name = FigureExporter::fileName(page.kind, format, page.page);
    if (Status s = FigureExporter::writePage(m_pagePlot.get(), page.kind, *m_run, format, m_pageSize,
            m_request.dpi, dir.absoluteFilePath(name));
        !s) {
        m_error = s.error();
        return false;
    }
    m_figuresWritten << name;
    if (++m_nextFormat >= m_request.formats.size()) {
        m_pagePlot.reset();
        ++m_nextPage;
    }
    emit progress(int(written().size()), fileCount(), name);
    return m_nextPage < m_pages.size();
}

Status ExportJob::writeTables(const AnalysisRun &run, const QString &dir, const std::atomic<bool> &cancel,
    const std::function<void(const QString &)> &report)
{
    // The output-file table (export/outputfiles.h), as the headless run writes it: report.json,
    // points.csv, the tables and the tracks (no strategy tables: the GUI shows those in its panel).
    const OutputSources sources { .run = run };
    const QDir out(dir);
    for (const OutputFile &file : outputFiles()) {
        if (!file.always() && !file.applies(sources))
            continue;
        if (cancel)
            return cancelledError();
        if (Status s = file.write(sources, out); !s)
            return s;
        for (const char *name : file.names)
            report(QString::fromLatin1(name));
    }
    return Ok {};
}

void ExportJob::start()
{
    if (m_running)
        return;
    m_running = true;
    if (Status s = createFolder(); !s) {
        m_error = s.error();
        m_figuresDone = m_tablesDone = true;
        QTimer::singleShot(0, this, &ExportJob::finishIfDone);
        return;
    }
    m_tablesDone = !m_request.tablesAndTracks;
    if (m_request.tablesAndTracks) {
        // Each file written is posted to this thread as it goes; the Status comes through the watcher
        // (after those posts: both are events in this thread's queue, in order).
        connect(&m_tables, &QFutureWatcherBase::finished, this, [this] { tablesDone(m_tables.result()); });
        m_tables.setFuture(
            QtConcurrent::run(backgroundPool(), [this, run = m_run, dir = m_request.folder.trimmed()] {
                return writeTables(*run, dir, m_cancel, [this](const QString &name) {
                    QMetaObject::invokeMethod(
                        this, [this, name] { tableFileWritten(name); }, Qt::QueuedConnection);
                });
            }));
    }
    scheduleFigureStep();
}

void ExportJob::scheduleFigureStep()
{
    // A zero-timeout: the events that queued up during the step (paint, input, timers) run first.
    QTimer::singleShot(0, this, [this] {
        if (figureStep()) {
            scheduleFigureStep();
            return;
        }
        m_pagePlot.reset();
        m_figuresDone = true;
        if (m_error)
            m_cancel = true; // the tables stop too
        finishIfDone();
    });
}

void ExportJob::tableFileWritten(const QString &name)
{
    m_tablesWritten << name;
    emit progress(int(written().size()), fileCount(), name);
}

void ExportJob::tablesDone(const Status &status)
{
    m_tablesDone = true;
    if (!status && !isCancelled(status.error()) && !m_error) {
        m_error = status.error();
        m_cancel = true; // the figures stop too
    }
    finishIfDone();
}

void ExportJob::finishIfDone()
{
    if (!m_running || !m_figuresDone || !m_tablesDone)
        return;
    m_running = false;
    if (m_error)
        emit failed(*m_error, written());
    else if (written().size() < fileCount())
        emit cancelled(written());
    else
        emit finished(written());
}

void ExportJob::cancel() { m_cancel = true; }

Expected<QStringList> ExportJob::runNow()
{
    if (Status s = createFolder(); !s)
        return s.error();
    while (figureStep()) { }
    m_pagePlot.reset();
    if (m_error)
        return *m_error;
    if (m_request.tablesAndTracks) {
        const std::atomic<bool> never { false };
        if (Status s = writeTables(*m_run, m_request.folder.trimmed(), never,
                [this](const QString &name) { m_tablesWritten << name; });
            !s)
            return s.error();
    }
    return written();
}

} // namespace skytrace
