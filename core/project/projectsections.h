#pragma once

// The sections of the project file (DESIGN §8): per section one table of its keys (projectkeys.h)
// and the read/write pair of the section next to it, in projectsections.cpp. A new key is one row
// of its section's table (its default a member initialiser of the section's struct); a new section
// is a table, its pair and one row of the top-level table.

#include "project/project.h"
#include "project/projectkeys.h"

#include <QDir>
#include <QJsonObject>

namespace skytrace::projectfile {

// Reads every section of the file's root object into `project`; failures go to `r`, relative paths
// resolve against `base`. The "skytrace" version is checked before (parseProject).
void readProject(Reader &r, const QJsonObject &root, const QDir &base, Project &project);
// The file's root object, paths relative to `base`.
QJsonObject writeProject(const Project &project, const QDir &base);

} // namespace skytrace::projectfile
