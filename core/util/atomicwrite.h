#pragma once

// Every output file (projects, autosave, headless outputs, exports) is written atomically: the bytes
// go to a new temporary file beside the target, every write() is checked, the file is fsync'ed and
// its size compared with what was meant to be written, and only then is it renamed over the target
// and the folder fsync'ed. On any failure the temporary is removed, the target is left exactly as it
// was (a good file is never replaced by a short or empty one) and the Error names the target and the
// system's reason ("No space left on device").
// Not QSaveFile: on Qt 6.4 it buffers writes under 16 KiB and commit() does not see an ENOSPC of the
// final flush, so a full disk turned a good project into an empty file while reporting success.
//
// AtomicFile streams a large output (the track files) through a fixed buffer with the same checks:
// append() never fails by itself — the first failing write() is remembered and commit() reports it —
// so a writer can append without testing each call; commit() flushes, checks the size and renames.
// writeFileAtomically is one append() and commit().

#include "util/expected.h"

#include <QByteArray>
#include <QString>

#include <memory>
#include <string_view>

namespace skytrace {

class AtomicFile
{
public:
    explicit AtomicFile(const QString &path);
    ~AtomicFile(); // removes the temporary unless committed
    AtomicFile(const AtomicFile &) = delete;
    AtomicFile &operator=(const AtomicFile &) = delete;

    // Creates the temporary beside the target (keeping an existing target's permissions).
    Status open();
    // Buffered (1 MiB); a failure is reported by commit(). Does nothing before open() or after a failure.
    void append(const char *data, qsizetype size);
    void append(std::string_view text) { append(text.data(), qsizetype(text.size())); }
    void append(char c) { append(&c, 1); }
    qint64 size() const noexcept; // bytes appended so far
    // Flush, fsync, size check, close, rename over the target, folder fsync.
    Status commit();

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

Status writeFileAtomically(const QString &path, const QByteArray &data);

} // namespace skytrace
