#pragma once

// Autosaver: writes the document's project to the application data folder ("autosave/") every
// interval while it has unsaved changes, and removes that copy when the document is saved, closed
// cleanly or replaced. A copy left behind means the program did not exit cleanly: the next start
// finds it with pendingRecovery() and can load it. The copy is the project JSON with input paths
// relative to the original project file (or to the copy itself for an unsaved project) and a
// sidecar "<copy>.origin" holding that path, so the inputs resolve as before.

#include "util/expected.h"

#include <QObject>
#include <QString>

#include <optional>

class QTimer;

namespace skytrace {

class Document;
struct Project;

class Autosaver : public QObject
{
    Q_OBJECT

public:
    explicit Autosaver(Document *document, QObject *parent = nullptr);

    // Folder of the autosave copies (created on demand).
    static QString folder();
    // A copy left by a session that did not end cleanly, as a project ready for Document::load().
    static std::optional<Expected<Project>> pendingRecovery();
    static void discardRecovery();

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
    QString m_lastError;
};

} // namespace skytrace
