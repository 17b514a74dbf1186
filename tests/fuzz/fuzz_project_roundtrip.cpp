// parseProject on any bytes: never a crash or undefined behaviour, an error is one line; a project
// that parses saves to JSON that parses again, and saving that gives the same bytes (parse → save →
// parse is a fixed point: nothing the file said is lost or changed by a second save).

#include "fuzzcommon.h"
#include "project/project.h"

using namespace skytrace;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 65536)
        return 0;
    const QString path = QStringLiteral("/nonexistent/exp/p.skytrace.json");
    const QByteArray json(reinterpret_cast<const char *>(data), qsizetype(size));
    const Expected<Project> project = parseProject(json, path);
    if (!project) {
        fuzz::checkError(project.error());
        return 0;
    }
    const QByteArray saved = serializeProject(*project, path);
    const Expected<Project> again = parseProject(saved, path);
    if (!again)
        fuzz::fail("a saved project does not load:", again.error().toString());
    const QByteArray savedAgain = serializeProject(*again, path);
    fuzz::check(saved == savedAgain, "save → load → save changes the file",
        QString::fromUtf8(saved.left(300)) + QStringLiteral(" // ")
            + QString::fromUtf8(savedAgain.left(300)));
    // Saved next to another folder: paths stay valid (relative to the new file).
    const QString other = QStringLiteral("/nonexistent/elsewhere/deep/q.skytrace.json");
    const Expected<Project> moved = parseProject(serializeProject(*project, other), other);
    if (!moved)
        fuzz::fail("a project saved to another folder does not load:", moved.error().toString());
    fuzz::check(moved->truth.path == project->truth.path && moved->estimates.path == project->estimates.path,
        "Save As to another folder changes the input paths",
        moved->truth.path + QStringLiteral(" vs ") + project->truth.path);
    return 0;
}
