#include "document/autosaver.h"

#include "document/document.h"
#include "util/atomicwrite.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QStandardPaths>
#include <QTimer>
#include <QUuid>

namespace skytrace {

namespace {

const QString kLegacyCopy = QStringLiteral("autosave.skytrace.json"); // before copies were per instance

QString originPath(const QString &copy) { return copy + QStringLiteral(".origin"); }

QString lockPath(const QString &copy) { return copy + QStringLiteral(".lock"); }

// A name no other instance uses: the process id and a random part.
QString newCopyPath()
{
    return Autosaver::folder()
        + QStringLiteral("/autosave-%1-%2.skytrace.json")
              .arg(QCoreApplication::applicationPid())
              .arg(QUuid::createUuid().toString(QUuid::Id128).left(8));
}

// The copies in the folder, newest first.
QFileInfoList copies()
{
    return QDir(Autosaver::folder())
        .entryInfoList({ QStringLiteral("autosave-*.skytrace.json"), kLegacyCopy }, QDir::Files, QDir::Time);
}

// Calls f(copy) for each copy whose lock this process could take (its owner is gone), holding the
// lock meanwhile; stops when f returns false.
template<typename F>
void forEachOrphan(F f)
{
    for (const QFileInfo &info : copies()) {
        const QString copy = info.absoluteFilePath();
        QLockFile lock(lockPath(copy));
        // Stale only when its owner is gone (QLockFile checks the process); a long-running
        // instance's lock is old, not stale.
        lock.setStaleLockTime(0);
        if (!lock.tryLock(0))
            continue; // its instance runs: not ours to offer or remove
        if (!f(copy))
            return;
    }
}

} // namespace

Autosaver::Autosaver(Document *document, QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_timer(new QTimer(this))
    , m_copyPath(newCopyPath())
{
    if (QDir().mkpath(folder())) {
        m_lock = std::make_unique<QLockFile>(lockPath(m_copyPath));
        if (!m_lock->tryLock(0))
            m_lock.reset();
    }
    m_timer->setInterval(30000);
    connect(m_timer, &QTimer::timeout, this, &Autosaver::saveNow);
    connect(document, &Document::modifiedChanged, this, [this](bool modified) {
        if (!modified)
            discard();
    });
    m_timer->start();
}

Autosaver::~Autosaver() = default;

QString Autosaver::folder()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave");
}

void Autosaver::setIntervalMs(int ms) { m_timer->setInterval(ms); }

void Autosaver::saveNow()
{
    if (!m_document->hasProject() || !m_document->isModified())
        return;
    const QString origin = m_document->filePath().isEmpty() ? m_copyPath : m_document->filePath();
    // Atomic writes: a crash or a full disk while autosaving never leaves a half-written copy, and
    // a failed write keeps the previous one.
    Status status = QDir().mkpath(folder())
        ? writeFileAtomically(originPath(m_copyPath), origin.toUtf8())
        : Status(makeError(tr("cannot create the autosave folder"), folder()));
    if (status)
        status = writeFileAtomically(m_copyPath, serializeProject(m_document->project(), origin));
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

Expected<Project> Autosaver::readCopy(const QString &copyPath)
{
    QFile copy(copyPath);
    QFile originFile(originPath(copyPath));
    if (!copy.open(QIODevice::ReadOnly))
        return makeError(copy.errorString(), copyPath);
    if (!originFile.open(QIODevice::ReadOnly))
        return makeError(originFile.errorString(), originFile.fileName());
    const QString origin = QString::fromUtf8(originFile.readAll()).trimmed();
    Expected<Project> project = parseProject(copy.readAll(), origin);
    if (project && origin == copyPath)
        project->filePath.clear(); // it was never saved: Save asks for a name
    return project;
}

std::optional<Autosaver::Recovery> Autosaver::pendingRecovery()
{
    std::optional<Recovery> found;
    forEachOrphan([&found](const QString &copy) {
        found = Recovery { copy, readCopy(copy) };
        return false;
    });
    return found;
}

void Autosaver::discardCopy(const QString &copyPath)
{
    QFile::remove(copyPath);
    QFile::remove(originPath(copyPath));
}

void Autosaver::discardOrphans()
{
    forEachOrphan([](const QString &copy) {
        discardCopy(copy);
        return true;
    });
}

void Autosaver::discard() { discardCopy(m_copyPath); }

} // namespace skytrace
