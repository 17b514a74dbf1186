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
    QDir().mkpath(folder());
    const QString origin = m_document->filePath().isEmpty() ? copyPath() : m_document->filePath();
    // Atomic writes: a crash while autosaving never leaves a half-written copy to recover.
    if (writeFileAtomically(originPath(), origin.toUtf8()))
        writeFileAtomically(copyPath(), serializeProject(m_document->project(), origin));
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
