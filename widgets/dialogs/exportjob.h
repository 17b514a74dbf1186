#pragma once

// ExportJob: writes what the export dialog selected (ExportRequest) without freezing the window
// (issue #11 item 13). The figures need widgets (QCustomPlot), so they are built and rendered from the
// GUI thread one step at a time — one page built, then one file per format — from zero-timeouts, and
// the event loop runs between steps (a PNG step paints on a thread of Qt's global pool while the GUI
// thread waits: figureexporter.cpp, renderPng); report.json, points.csv, the tables and the tracks
// (export/outputfiles.h: pure core functions of the shared, immutable AnalysisRun) are written meanwhile by a
// background job (document/backgroundwork.h: QtConcurrent, its Status delivered by a QFutureWatcher).
// progress() tells each file written; cancel() stops after the step in progress (both sides check between
// files). Files already written stay (each one is written atomically, so none is left half written); the
// first failure stops the rest and is reported once both sides have stopped. The destructor cancels
// and waits for the table job. runNow() does the same work synchronously (tests, scripts).

#include "analysis/analysisrun.h"
#include "export/figurenames.h"
#include "plots/plotstyle.h"
#include "util/expected.h"

#include <QFutureWatcher>
#include <QObject>
#include <QSizeF>
#include <QStringList>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>

class QCustomPlot;

namespace skytrace {

struct ExportRequest
{
    QString folder; // created if missing
    QList<FigureKind> figures;
    QList<FigureFormat> formats;
    QSizeF sizeInches { 7.16, 4.5 };
    int dpi = 300;
    SegmentPalette palette = SegmentPalette::OkabeIto; // the figures' segment colours
    bool tablesAndTracks
        = true; // report.json, points.csv, tables (CSV, Markdown, LaTeX), tracks (GPX, KML, GeoJSON)
};

class ExportJob : public QObject
{
    Q_OBJECT

public:
    ExportJob(std::shared_ptr<const AnalysisRun> run, ExportRequest request, QObject *parent = nullptr);
    ~ExportJob() override;

    // The file names (in the folder) the request writes, figures first, in the order written.
    static QStringList plannedFiles(const AnalysisRun &run, const ExportRequest &request);

    const ExportRequest &request() const { return m_request; }
    int fileCount() const { return int(m_planned.size()); }
    bool isRunning() const { return m_running; }
    QStringList written() const;

    // Starts in the background and returns at once; the outcome is one of finished(), failed() or
    // cancelled(). Creating the folder is the first thing done (a failure is reported the same way).
    void start();
    // Stops after the step in progress; cancelled() follows (unless everything was already done).
    void cancel();
    // All of it now, on this thread: the files written, or the first error.
    Expected<QStringList> runNow();

signals:
    void progress(int filesDone, int fileCount, const QString &lastFile);
    void finished(const QStringList &written);
    void failed(const Error &error, const QStringList &written);
    void cancelled(const QStringList &written);

private:
    struct Page
    {
        FigureKind kind;
        int page;
    };

    Status createFolder() const;
    // One GUI-thread step of the figures: builds the next page or writes its next format.
    // Returns false when no figure work is left (or it failed: m_figureError is set).
    bool figureStep();
    // Writes the tables and tracks, checking *cancel between files; reports each through report.
    static Status writeTables(const AnalysisRun &run, const QString &dir, const std::atomic<bool> &cancel,
        const std::function<void(const QString &)> &report);
    void scheduleFigureStep();
    void tableFileWritten(const QString &name);
    void tablesDone(const Status &status);
    void fileDone();
    void finishIfDone();

    std::shared_ptr<const AnalysisRun> m_run;
    ExportRequest m_request;
    QStringList m_planned;
    QList<Page> m_pages;
    int m_nextPage = 0;
    int m_nextFormat = 0;
    std::unique_ptr<QCustomPlot> m_pagePlot; // the page being written
    QSizeF m_pageSize;
    QStringList m_figuresWritten;
    QStringList m_tablesWritten;
    std::optional<Error> m_error;
    bool m_running = false;
    bool m_figuresDone = false;
    bool m_tablesDone = false;
    std::atomic<bool> m_cancel { false };
    QFutureWatcher<Status> m_tables; // the table job, once started
};

} // namespace skytrace
