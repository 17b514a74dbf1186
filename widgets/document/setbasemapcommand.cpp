#include "document/setbasemapcommand.h"

#include "document/document.h"

#include <QCoreApplication>

namespace skytrace {

SetBasemapCommand::SetBasemapCommand(
    Document *document, std::optional<BasemapSpec> basemap, QUndoCommand *parent)
    : QUndoCommand(basemap ? QCoreApplication::translate("SetBasemapCommand", "Set basemap")
                           : QCoreApplication::translate("SetBasemapCommand", "Remove basemap"),
        parent)
    , m_document(document)
    , m_before(document->project().basemap)
    , m_after(std::move(basemap))
{ }

void SetBasemapCommand::undo() { m_document->setBasemap(m_before); }

void SetBasemapCommand::redo() { m_document->setBasemap(m_after); }

} // namespace skytrace
