#include "outputstage.h"

#include "export/figurenames.h"
#include "export/outputfiles.h"
#include "util/atomicwrite.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace skytrace {

namespace {

QString reason(int error) { return QString::fromLocal8Bit(std::strerror(error)); }
QString lastError() { return reason(errno); }
QByteArray encoded(const QString &path) { return QFile::encodeName(path); }

// Best effort: makes renames durable (the files themselves were fsync'ed when written).
void syncFolder(const QString &folder)
{
    const int fd = ::open(encoded(folder).constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

bool lstatPath(const QString &path, struct stat *st) { return ::lstat(encoded(path).constData(), st) == 0; }

OutputStage::Identity identityOf(const struct stat &st)
{
    return { st.st_dev, st.st_ino, st.st_size,
        qint64(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec };
}

// --- The staging folder a signal removes (async-signal-safe: open, getdents64, unlinkat, rmdir).

char g_stagePath[4096];
volatile std::sig_atomic_t g_armed = 0;
constexpr int kSignals[] = { SIGTERM, SIGINT, SIGHUP };
struct sigaction g_previous[std::size(kSignals)];

void removeStageFromSignal()
{
    // Pool threads may still be writing pages into it: a few passes until it is gone.
    for (int pass = 0; pass < 64; ++pass) {
        const int fd = ::open(g_stagePath, O_RDONLY | O_DIRECTORY | O_CLOEXEC | O_NOFOLLOW);
        if (fd < 0)
            return;
        alignas(8) char buffer[8192];
        for (;;) {
            const ssize_t n = ::getdents64(fd, buffer, sizeof buffer);
            if (n <= 0)
                break;
            for (ssize_t offset = 0; offset < n;) {
                const auto *entry = reinterpret_cast<const struct dirent64 *>(buffer + offset);
                const char *name = entry->d_name;
                if (!(name[0] == '.' && (name[1] == 0 || (name[1] == '.' && name[2] == 0))))
                    ::unlinkat(fd, name, 0);
                offset += entry->d_reclen;
            }
        }
        ::close(fd);
        if (::rmdir(g_stagePath) == 0 || errno == ENOENT)
            return;
    }
}

extern "C" void onTerminatingSignal(int signal)
{
    if (g_armed)
        removeStageFromSignal();
    g_armed = 0;
    ::signal(signal, SIG_DFL);
    ::raise(signal); // ends the process as the signal would have
}

void disarmSignals()
{
    if (!g_armed)
        return;
    g_armed = 0;
    for (std::size_t i = 0; i < std::size(kSignals); ++i)
        ::sigaction(kSignals[i], &g_previous[i], nullptr);
}

// Makes the staging folder from `pattern` (mkdtemp's XXXXXX) with the handlers already in place, so
// that no signal can come between its creation and its handler: the name is generated in the very
// buffer the handler reads. Returns the folder, or an empty string with errno set.
QString makeStagingFolder(const QString &pattern)
{
    const QByteArray path = encoded(pattern);
    if (std::size_t(path.size()) >= sizeof g_stagePath) {
        errno = ENAMETOOLONG;
        return {};
    }
    std::memcpy(g_stagePath, path.constData(), std::size_t(path.size()) + 1);
    struct sigaction action
    { };
    action.sa_handler = onTerminatingSignal;
    sigemptyset(&action.sa_mask);
    for (std::size_t i = 0; i < std::size(kSignals); ++i)
        ::sigaction(kSignals[i], &action, &g_previous[i]);
    g_armed = 1;
    if (!::mkdtemp(g_stagePath)) {
        const int e = errno;
        disarmSignals();
        errno = e;
        return {};
    }
    return QFile::decodeName(g_stagePath);
}

// Creates `parent`'s missing folders; an Error with the system's reason.
Status makeFolders(const QString &folder)
{
    if (QFileInfo(folder).isDir())
        return Ok {};
    if (const Status s = makeFolders(QFileInfo(folder).absolutePath()); !s)
        return s;
    if (::mkdir(encoded(folder).constData(), 0777) != 0 && errno != EEXIST)
        return makeError(QStringLiteral("cannot create the output folder: %1").arg(lastError()), folder);
    return Ok {};
}

// ".skytrace-staging-<pid>-XXXXXX" (inside --out) or ".<out>.skytrace-staging-<pid>-XXXXXX" (beside).
const QString kStaging = QStringLiteral(".skytrace-staging-");

} // namespace

OutputStage::OutputStage(const QString &outDir)
    : m_given(outDir)
    , m_out(QDir::cleanPath(QFileInfo(outDir).absoluteFilePath()))
{ }

OutputStage::~OutputStage()
{
    disarm();
    if (!m_stage.isEmpty())
        QDir(m_stage).removeRecursively();
}

void OutputStage::disarm() { disarmSignals(); }

QString OutputStage::manifestName() { return QStringLiteral(".skytrace-outputs.json"); }

bool OutputStage::isRunOutputName(const QString &name)
{
    // The output-file table's and the figures' names (core: a build without the GUI writes no figures
    // yet must still recognise them).
    static const QStringList kFiles = allOutputFileNames();
    return kFiles.contains(name) || isFigureFileName(name);
}

Status OutputStage::prepare(const std::vector<Input> &inputs, QStringList *notes)
{
    // The nearest part of --out that exists: a symbolic link there that leads nowhere (dangling, or
    // a loop) is refused now rather than when the outputs are put in place.
    for (QString p = m_out;;) {
        struct stat st
        { };
        if (::lstat(encoded(p).constData(), &st) == 0) {
            if (::stat(encoded(p).constData(), &st) != 0) {
                if (errno == ELOOP)
                    return makeError(
                        QStringLiteral("cannot use the output folder: the symbolic link %1 is part of a loop")
                            .arg(p),
                        m_out);
                return makeError(QStringLiteral("cannot use the output folder: %1 is a symbolic link to %2, "
                                                "which does not exist")
                                     .arg(p, QFileInfo(p).symLinkTarget()),
                    m_out);
            }
            break;
        }
        if (errno == ELOOP)
            return makeError(
                QStringLiteral("cannot use the output folder: its path has a loop of symbolic links"), m_out);
        const QString up = QFileInfo(p).absolutePath();
        if (up == p)
            break;
        p = up;
    }
    const QFileInfo given(m_out);
    if (given.exists()) {
        const QString real = given.canonicalFilePath();
        if (given.isSymLink() && notes)
            *notes << QStringLiteral("%1 is a symbolic link: the outputs go to %2").arg(m_out, real);
        m_out = real;
    } else if (const QFileInfo parent(given.absolutePath()); parent.isDir()) {
        m_out = QDir(parent.canonicalFilePath()).filePath(given.fileName());
    }
    const QFileInfo out(m_out);
    if (out.exists() && !out.isDir())
        return makeError(
            QStringLiteral("cannot create the output folder: a file of that name exists"), m_out);

    // An input inside --out with the name of an output (a truth file called points.csv), or a file
    // of --out with an output's name that is an input under another name (a hard link).
    m_inputs.clear();
    for (const Input &input : inputs) {
        struct stat st
        { };
        if (input.path.isEmpty() || ::stat(encoded(input.path).constData(), &st) != 0)
            continue;
        m_inputs.push_back({ input.role, input.path, st.st_dev, st.st_ino });
        const QFileInfo info(input.path);
        if (info.canonicalPath() == m_out
            && (isRunOutputName(info.fileName()) || info.fileName() == manifestName()))
            return makeError(QStringLiteral("an output of this run has the name of its %1 input (%2): "
                                            "choose another --out")
                                 .arg(input.role, input.path),
                m_out + QLatin1Char('/') + info.fileName());
    }
    // Of the outputs, those every run writes: a folder of such a name is refused before any work.
    if (out.isDir())
        return checkTargets(alwaysOutputFileNames());
    return Ok {};
}

// Names of this run's outputs that must not be replaced: a folder, or one of the run's inputs.
// Entries of --out that are no output name are not looked at.
Status OutputStage::checkTargets(const QStringList &names) const
{
    for (const QString &name : names) {
        if (!isRunOutputName(name))
            continue;
        const QString target = m_out + QLatin1Char('/') + name;
        struct stat st
        { };
        if (!lstatPath(target, &st))
            continue;
        if (S_ISDIR(st.st_mode))
            return makeError(
                QStringLiteral("an output of this run has the name of this folder: it is not replaced; "
                               "move it or choose another --out"),
                target);
        for (const InputId &input : m_inputs)
            if (input.dev == st.st_dev && input.ino == st.st_ino)
                return makeError(QStringLiteral("an output of this run would replace its %1 input (%2, the "
                                                "same file): choose another --out")
                                     .arg(input.role, input.path),
                    target);
    }
    return Ok {};
}

void OutputStage::removeStaleStagingFolders(QStringList *notes) const
{
    // In --out, and beside it (a killed run into a new --out).
    const QString parent = QFileInfo(m_out).absolutePath();
    const QString beside = QLatin1Char('.') + QFileInfo(m_out).fileName() + kStaging;
    static const QRegularExpression kPid(QStringLiteral("^([0-9]+)-[A-Za-z0-9]{6}$"));
    const auto sweep = [&](const QString &folder, const QString &prefix) {
        const QStringList found = QDir(folder).entryList(
            { prefix + QLatin1Char('*') }, QDir::Dirs | QDir::Hidden | QDir::NoSymLinks);
        for (const QString &name : found) {
            const QRegularExpressionMatch m = kPid.match(name.mid(prefix.size()));
            if (!m.hasMatch())
                continue; // not ours, or an older version's (which may hold a user's folder)
            const pid_t pid = pid_t(m.captured(1).toLongLong());
            if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH)
                continue; // a run still going on
            const QString path = folder + QLatin1Char('/') + name;
            // Only what a run stages: regular files. Anything else is reported, not removed.
            const QFileInfoList inside = QDir(path).entryInfoList(
                QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot);
            const bool onlyFiles = std::all_of(inside.begin(), inside.end(),
                [](const QFileInfo &f) { return f.isFile() && !f.isSymLink(); });
            if (onlyFiles && QDir(path).removeRecursively()) {
                if (notes)
                    *notes
                        << QStringLiteral("%1: removed the staging folder of an interrupted run").arg(path);
            } else if (notes) {
                *notes << QStringLiteral("%1: the staging folder of an interrupted run holds more than its "
                                         "outputs: not removed")
                              .arg(path);
            }
        }
    };
    if (QFileInfo(m_out).isDir())
        sweep(m_out, kStaging);
    sweep(parent, beside);
}

Status OutputStage::open(QStringList *notes)
{
    const QFileInfo out(m_out);
    if (out.exists() && !out.isDir())
        return makeError(
            QStringLiteral("cannot create the output folder: a file of that name exists"), m_out);
    m_fresh = !out.exists();
    const QString parent = out.absolutePath();
    if (m_fresh) {
        if (const Status s = makeFolders(parent); !s)
            return makeError(s.error().message, m_out);
    }
    removeStaleStagingFolders(notes);
    const QString pid = QString::number(::getpid());
    const QString pattern = m_fresh
        ? parent + QStringLiteral("/.") + out.fileName() + kStaging + pid + QStringLiteral("-XXXXXX")
        : m_out + QLatin1Char('/') + kStaging + pid + QStringLiteral("-XXXXXX");
    m_stage = makeStagingFolder(pattern);
    if (m_stage.isEmpty())
        return makeError(QStringLiteral("cannot create the output folder: %1").arg(lastError()), m_out);
    if (m_fresh) {
        // mkdtemp makes it 0700; the folder it becomes gets what mkdir would give it.
        const mode_t mask = ::umask(0);
        ::umask(mask);
        ::chmod(encoded(m_stage).constData(), 0777 & ~mask);
    }
    return Ok {};
}

Error OutputStage::named(Error e) const
{
    if (!m_stage.isEmpty() && e.file.startsWith(m_stage))
        e.file = m_out + e.file.mid(m_stage.size());
    return e;
}

std::vector<OutputStage::Entry> OutputStage::readManifest() const
{
    std::vector<Entry> entries;
    QFile f(m_out + QLatin1Char('/') + manifestName());
    if (f.size() > (1 << 22) || !f.open(QIODevice::ReadOnly))
        return entries;
    const QJsonArray files
        = QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("files")).toArray();
    for (const QJsonValue &v : files) {
        const QJsonObject o = v.toObject();
        const QString name = o.value(QStringLiteral("name")).toString();
        // Only plain output names: a forged manifest cannot point anywhere else.
        if (!isRunOutputName(name))
            continue;
        Entry e { name, {} };
        e.id.dev = dev_t(o.value(QStringLiteral("dev")).toString().toULongLong());
        e.id.ino = ino_t(o.value(QStringLiteral("ino")).toString().toULongLong());
        e.id.size = off_t(o.value(QStringLiteral("size")).toString().toLongLong());
        e.id.mtimeNs = o.value(QStringLiteral("mtime_ns")).toString().toLongLong();
        entries.push_back(e);
    }
    return entries;
}

Status OutputStage::writeManifest(const QString &folder, const std::vector<Entry> &entries) const
{
    QJsonArray files;
    for (const Entry &e : entries)
        files.append(QJsonObject { { QStringLiteral("name"), e.name },
            { QStringLiteral("dev"), QString::number(qulonglong(e.id.dev)) },
            { QStringLiteral("ino"), QString::number(qulonglong(e.id.ino)) },
            { QStringLiteral("size"), QString::number(qlonglong(e.id.size)) },
            { QStringLiteral("mtime_ns"), QString::number(e.id.mtimeNs) } });
    const QJsonObject root { { QStringLiteral("about"),
                                 QStringLiteral("The files Skytrace wrote here in its last run: a later run "
                                                "removes only these, and only while unchanged.") },
        { QStringLiteral("files"), files } };
    return writeFileAtomically(
        folder + QLatin1Char('/') + manifestName(), QJsonDocument(root).toJson(QJsonDocument::Indented));
}

Status OutputStage::commit(const QStringList &names, QStringList *warnings)
{
    std::vector<Entry> staged;
    for (const QString &name : names) {
        struct stat st
        { };
        if (!lstatPath(m_stage + QLatin1Char('/') + name, &st))
            return makeError(QStringLiteral("cannot move into place: %1").arg(lastError()),
                m_out + QLatin1Char('/') + name);
        staged.push_back({ name, identityOf(st) });
    }
    if (m_fresh) {
        if (const Status s = writeManifest(m_stage, staged); !s)
            return named(s.error());
        const QByteArray from = encoded(m_stage), to = encoded(m_out);
        if (::renameat2(AT_FDCWD, from.constData(), AT_FDCWD, to.constData(), RENAME_NOREPLACE) == 0) {
            disarm();
            m_stage.clear();
            syncFolder(QFileInfo(m_out).absolutePath());
            return Ok {};
        }
        if (errno != EEXIST && errno != ENOTEMPTY)
            return makeError(
                QStringLiteral("cannot move the outputs into place: %1").arg(lastError()), m_out);
        // Somebody made --out meanwhile: its files are theirs; ours go in one by one.
        QFile::remove(m_stage + QLatin1Char('/') + manifestName());
    }
    return commitInto(names, warnings);
}

Status OutputStage::commitInto(const QStringList &names, QStringList *warnings)
{
    if (const Status s = checkTargets(names); !s)
        return s;
    const std::vector<Entry> previous = readManifest();
    std::vector<Entry> staged;
    for (const QString &name : names) {
        struct stat st
        { };
        if (!lstatPath(m_stage + QLatin1Char('/') + name, &st))
            return makeError(QStringLiteral("cannot move into place: %1").arg(lastError()),
                m_out + QLatin1Char('/') + name);
        staged.push_back({ name, identityOf(st) });
    }
    // First the manifest of both runs' files, so that a kill during the renames leaves none of
    // ours unlisted; then the renames; then the stale files; then the manifest of this run alone.
    std::vector<Entry> both = staged;
    for (const Entry &e : previous)
        if (!names.contains(e.name))
            both.push_back(e);
    if (const Status s = writeManifest(m_out, both); !s)
        return s;
    for (const QString &name : names) {
        const QByteArray from = encoded(m_stage + QLatin1Char('/') + name);
        const QByteArray to = encoded(m_out + QLatin1Char('/') + name);
        if (::rename(from.constData(), to.constData()) != 0)
            return makeError(QStringLiteral("cannot move into place: %1").arg(lastError()),
                m_out + QLatin1Char('/') + name);
    }
    int kept = 0;
    for (const Entry &e : previous) {
        if (names.contains(e.name))
            continue;
        const QString path = m_out + QLatin1Char('/') + e.name;
        struct stat st
        { };
        if (!lstatPath(path, &st))
            continue; // gone already
        if (S_ISREG(st.st_mode) && identityOf(st) == e.id)
            ::unlink(encoded(path).constData());
        else
            ++kept;
    }
    if (kept > 0 && warnings)
        *warnings << QStringLiteral("%1: %2 output(s) of the previous run were changed since and are kept")
                         .arg(m_out)
                         .arg(kept);
    if (const Status s = writeManifest(m_out, staged); !s)
        return s;
    disarm();
    QDir(m_stage).removeRecursively();
    m_stage.clear();
    syncFolder(m_out);
    return Ok {};
}

} // namespace skytrace
