#pragma once

// The undo commands that set one value of the project through one Document setter (after Tiled's
// ChangeValue<T>): ChangeValueCommand<T, Setter> holds the value before and after, and consecutive
// commands with the same merge key (the field being edited, e.g. the offset spin box) merge into one
// undo step, which disappears when the edits bring the value back to where it started. Each value
// has its own id in CommandId (commandids.h), so QUndoStack never merges two kinds. Structural edits
// (split, merge, move, remove, renumber, replace) are commands of their own.

#include "document/commandids.h"
#include "document/document.h"

#include <QCoreApplication>
#include <QUndoCommand>

#include <concepts>
#include <functional>

namespace skytrace {

// Merge keys: a command with NoMerge never merges; commands with the same key merge.
inline constexpr int NoMerge = -1;

template<typename T, auto Setter>
class ChangeValueCommand : public QUndoCommand
{
public:
    ChangeValueCommand(Document *document, CommandId id, T before, T after, const QString &text,
        int mergeKey = NoMerge, QUndoCommand *parent = nullptr)
        : QUndoCommand(text, parent)
        , m_document(document)
        , m_id(id)
        , m_before(std::move(before))
        , m_after(std::move(after))
        , m_mergeKey(mergeKey)
    { }

    void undo() override { std::invoke(Setter, m_document, m_before); }
    void redo() override { std::invoke(Setter, m_document, m_after); }
    int id() const override { return m_mergeKey == NoMerge ? -1 : int(m_id); }
    bool mergeWith(const QUndoCommand *other) override
    {
        // Same id: the same T and Setter (one id per value).
        const auto *next = static_cast<const ChangeValueCommand *>(other);
        if (next->m_mergeKey != m_mergeKey)
            return false;
        m_after = next->m_after;
        if constexpr (std::equality_comparable<T>)
            setObsolete(m_after == m_before); // edited back to where it started: no step at all
        return true;
    }

    const T &before() const { return m_before; }
    const T &after() const { return m_after; }

private:
    Document *m_document;
    CommandId m_id;
    T m_before;
    T m_after;
    int m_mergeKey;
};

// The max error (cleaning.max_error_m; RF errors above it are glitches) (DESIGN §4); spinning the box is one
// undo step.
class SetMaxErrorCommand : public ChangeValueCommand<double, &Document::setMaxError>
{
public:
    SetMaxErrorCommand(Document *document, double maxErrorM, QUndoCommand *parent = nullptr)
        : ChangeValueCommand(document, SetMaxErrorCommandId, document->project().maxErrorM, maxErrorM,
            QCoreApplication::translate("SetMaxErrorCommand", "Change max error"), 0, parent)
    { }
};

// How estimates are paired with the truth (mode, tolerance, max gap, time offset; DESIGN §4): the
// document re-pairs the data and reruns. mergeKey identifies the field.
class SetAlignmentCommand : public ChangeValueCommand<AlignmentSettings, &Document::setAlignment>
{
public:
    SetAlignmentCommand(Document *document, const AlignmentSettings &after, int mergeKey = NoMerge,
        QUndoCommand *parent = nullptr)
        : ChangeValueCommand(document, SetAlignmentCommandId, document->project().alignment, after,
            QCoreApplication::translate("SetAlignmentCommand", "Change alignment"), mergeKey, parent)
    { }
};

// The project-wide filter options (noise convention, initial uncertainties, gating, smoother, IMM).
class SetFilterConfigCommand : public ChangeValueCommand<FilterConfig, &Document::setFilterConfig>
{
public:
    SetFilterConfigCommand(Document *document, FilterConfig after, const QString &text,
        int mergeKey = NoMerge, QUndoCommand *parent = nullptr)
        : ChangeValueCommand(document, SetFilterConfigCommandId, document->project().filter, std::move(after),
            text, mergeKey, parent)
    { }
};

// The basemap under the trajectory, or none.
class SetBasemapCommand : public ChangeValueCommand<std::optional<BasemapSpec>, &Document::setBasemap>
{
public:
    SetBasemapCommand(Document *document, std::optional<BasemapSpec> basemap, QUndoCommand *parent = nullptr)
        : ChangeValueCommand(document, SetBasemapCommandId, document->project().basemap, basemap,
            basemap ? QCoreApplication::translate("SetBasemapCommand", "Set basemap")
                    : QCoreApplication::translate("SetBasemapCommand", "Remove basemap"),
            NoMerge, parent)
    { }
};

// The experiment's RF side — estimates and sensors, as inputs of the project and as read — in one
// step ("Simulate RF estimates…"); undo puts back what was there (nothing, for a truth-only
// experiment). Both states are held in memory, so undo and redo never read files.
class SetRfInputsCommand : public ChangeValueCommand<RfInputs, &Document::setRfInputs>
{
public:
    SetRfInputsCommand(
        Document *document, RfInputs after, const QString &text, QUndoCommand *parent = nullptr)
        : ChangeValueCommand(
            document, SetRfInputsCommandId, document->rfInputs(), std::move(after), text, NoMerge, parent)
    { }
};

// The input files' paths, pointed at copies of the same files (Save copying simulated inputs out of
// the temporary folder, Document::saveAs); undo points back at the originals.
class SetInputPathsCommand : public ChangeValueCommand<InputPaths, &Document::setInputPaths>
{
public:
    SetInputPathsCommand(Document *document, InputPaths after, QUndoCommand *parent = nullptr)
        : ChangeValueCommand(document, SetInputPathsCommandId, document->inputPaths(), std::move(after),
            QCoreApplication::translate("SetInputPathsCommand", "Copy simulated inputs beside the project"),
            NoMerge, parent)
    { }
};

} // namespace skytrace
