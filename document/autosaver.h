#pragma once

// Autosaver: writes the document's project to the application data folder ("autosave/") every
// interval while it has unsaved changes, and removes that copy when the document is saved, closed
// cleanly or replaced. Each running instance has its own copy ("autosave-<id>.skytrace.json") and
// holds a lock beside it ("<copy>.lock", QLockFile) for as long as it lives, so two instances never
// write or offer each other's work. A copy whose lock is free — its instance crashed or was killed
// (QLockFile sees the process gone) — is an orphan: the next start finds it with pendingRecovery()
// and can load it. The copy is the project JSON with input paths relative to the original project
// file (or to the copy itself for an unsaved project) and a sidecar "<copy>.origin" holding that
// path, so the inputs resolve as before.

#include "project/project.h"
#include "util/expected.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

class QLockFile;
class QTimer;

namespace skytrace {

class Document;

class Autosaver : public QObject
{
    Q_OBJECT

public:
    explicit Autosaver(Document *document, QObject *parent = nullptr);
    // Releases the lock; a copy still there (unsaved changes) becomes an orphan, as after a crash.
    ~Autosaver() override;

    // Folder of the autosave copies (created on demand).
    static QString folder();

    // A copy left by an instance that is no longer running.
    struct Recovery
    {
        QString copyPath;
        Expected<Project> project; // ready for Document::load(), or why the copy cannot be read
    };
    // The newest orphaned copy (the lock of every copy that is still in use is left alone), or
    // none. Older orphans stay and are offered at the next start.
    static std::optional<Recovery> pendingRecovery();
    // A copy as a project (this instance's own too: what a crash now would leave).
    static Expected<Project> readCopy(const QString &copyPath);
    // Removes a copy and its sidecar files.
    static void discardCopy(const QString &copyPath);
    // Removes every orphaned copy (tests start from an empty folder).
    static void discardOrphans();

    // This instance's copy (written or not).
    QString copyPath() const { return m_copyPath; }
    // Removes this instance's copy (a clean close, a save).
    void discard();

    void setIntervalMs(int ms);
    // Writes the copy now if the document has unsaved changes; removes it otherwise. A write that
    // fails (a full disk, a folder that cannot be written) leaves the previous copy as it was and
    // emits failed() with the reason (once, until the reason changes); the next success emits
    // recovered().
    void saveNow();
    // The reason of the last failed autosave, empty after a success.
    QString lastError() const { return m_lastError; }

signals:
    void failed(const QString &message);
    void recovered();

private:
    Document *m_document;
    QTimer *m_timer;
    QString m_copyPath;
    std::unique_ptr<QLockFile> m_lock;
    QString m_lastError;
};

} // namespace skytrace
