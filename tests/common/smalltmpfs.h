#pragma once

// A small tmpfs mounted for the lifetime of the object (root only; mounted() is false otherwise, and
// the tests that need one skip): a real file system that runs out of space, for the full-disk tests
// of issue #14 (Save, autosave, the atomic writer, a headless run).

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QString>
#include <QTemporaryDir>

#include <sys/mount.h>

namespace skytrace::test {

class SmallTmpfs
{
public:
    // Mounts a tmpfs with `options` ("size=64k") on `folder` (created), or on a new temporary folder.
    explicit SmallTmpfs(const char *options = "size=64k", const QString &folder = {})
        : m_path(folder.isEmpty() ? m_dir.path() : folder)
    {
        if ((folder.isEmpty() && !m_dir.isValid()) || !QDir().mkpath(m_path))
            return;
        m_mounted = ::mount("tmpfs", QFile::encodeName(m_path).constData(), "tmpfs", 0, options) == 0;
    }
    ~SmallTmpfs()
    {
        if (m_mounted)
            ::umount2(QFile::encodeName(m_path).constData(), MNT_DETACH);
    }
    SmallTmpfs(const SmallTmpfs &) = delete;
    SmallTmpfs &operator=(const SmallTmpfs &) = delete;

    bool mounted() const { return m_mounted; }
    QString path() const { return m_path; }
    // Writes a filler file until the file system is full.
    void fill() const
    {
        QFile filler(m_path + QStringLiteral("/filler"));
        if (!filler.open(QIODevice::WriteOnly | QIODevice::Unbuffered))
            return;
        const QByteArray block(512, 'x');
        while (filler.write(block) == block.size()) { }
    }

private:
    QTemporaryDir m_dir;
    QString m_path;
    bool m_mounted = false;
};

} // namespace skytrace::test
