#pragma once

// SetBasemapCommand: sets, replaces or removes the project's basemap raster (the trajectory's
// background). One undo step each.

#include "project/project.h"

#include <QUndoCommand>

#include <optional>

namespace skytrace {

class Document;

class SetBasemapCommand : public QUndoCommand
{
public:
    SetBasemapCommand(Document *document, std::optional<BasemapSpec> basemap, QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;

private:
    Document *m_document;
    std::optional<BasemapSpec> m_before;
    std::optional<BasemapSpec> m_after;
};

} // namespace skytrace
