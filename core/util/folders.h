#pragma once

// Where a file lives, for the checks that keep a saved project from depending on files the system
// may delete (issue #28): whether a path is inside a folder (both made absolute and, where they
// exist, canonical, so that a symbolic link such as macOS's /tmp → /private/tmp does not hide it),
// and which of the system's temporary folders holds it.

#include <QString>
#include <QStringList>

#include <optional>

namespace skytrace {

// The system's temporary folders: QDir::tempPath() and QStandardPaths' TempLocation (usually one
// and the same), canonical where they exist, without duplicates.
QStringList temporaryFolders();

// Whether `path` is `folder` or inside it. False for an empty path or folder.
bool isInsideFolder(const QString &path, const QString &folder);

// The temporary folder (temporaryFolders()) that holds `path`; nullopt when none does.
std::optional<QString> temporaryFolderHolding(const QString &path);

} // namespace skytrace
