#include "document/autosaver.h"

#include "document/document.h"
#include "export/atomicwrite.h"

#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QTimer>

namespace skytrace {

namespace {

QString copyPath() { return Autosaver::folder() + QStringLiteral("/autosave.skytrace.json"); }

QString originPath() { return copyPath() + QStringLiteral(".origin"); }

} // namespace

Autosaver::Autosaver(Document *document, QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_timer(new QTimer(this))
{
    m_timer->setInterval(30000);
    connect(m_timer, &QTimer::timeout, this, &Autosaver::saveNow);
    connect(document, &Document::modifiedChanged, this, [this](bool modified) {
        if (!modified)
            discardRecovery();
    });
    m_timer->start();
}

QString Autosaver::folder()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave");
}

void Autosaver::setIntervalMs(int ms) { m_timer->setInterval(ms); }

void Autosaver::saveNow()
{
    if (!m_document->hasProject() || !m_document->isModified())
        return;
    const QString origin = m_document->filePath().isEmpty() ? copyPath() : m_document->filePath();
    // Atomic writes: a crash or a full disk while autosaving never leaves a half-written copy, and
    // a failed write keeps the previous one.
    Status status = QDir().mkpath(folder())
        ? writeFileAtomically(originPath(), origin.toUtf8())
        : Status(makeError(tr("cannot create the autosave folder"), folder()));
    if (status)
        status = writeFileAtomically(copyPath(), serializeProject(m_document->project(), origin));
    if (!status) {
        const QString message = status.error().toString();
        if (message != m_lastError) { // told once, not every interval
            m_lastError = message;
            emit failed(m_lastError);
        }
    } else if (!m_lastError.isEmpty()) {
        m_lastError.clear();
        emit recovered();
    }
}

std::optional<Expected<Project>> Autosaver::pendingRecovery()
{
    QFile copy(copyPath());
    QFile originFile(originPath());
    if (!copy.exists() || !copy.open(QIODevice::ReadOnly) || !originFile.open(QIODevice::ReadOnly))
        return std::nullopt;
    const QString origin = QString::fromUtf8(originFile.readAll()).trimmed();
    Expected<Project> project = parseProject(copy.readAll(), origin);
    if (project && origin == copyPath())
        project->filePath.clear(); // it was never saved: Save asks for a name
    return project;
}

void Autosaver::discardRecovery()
{
    QFile::remove(copyPath());
    QFile::remove(originPath());
}

} // namespace skytrace
