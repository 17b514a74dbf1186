#pragma once

// Typed change events (issue #12): what an edit changes, named as the stages of the pipeline it
// feeds, each with a generation number that the edit bumps. The Document classifies every mutation
// in one place (its mutators, which every undo command calls) and hands out with each run it
// publishes the generations of the project and data that run was computed from
// (Document::runStages()). A view remembers those of the run it drew and redraws a layer only when
// a stage that layer depends on has a new number, instead of comparing the contents of two runs.
// The numbers come from one process-wide counter: they never repeat across loads or documents.

#include <QtGlobal>

#include <array>
#include <initializer_list>

namespace skytrace {

enum class Stage
{
    Data, // the inputs as read and prepared: truth, estimates, sensors, frame, pairing (alignment)
    Segments, // the segmentation: bounds, models, names
    SegmentNoise, // a segment's q or r
    MaxError, // the max error (cleaning.max_error_m): RF errors above it are glitches
    Filter, // the filter's options (gating, smoother, IMM, initialisation, …)
    Basemap,
};
inline constexpr int kStageCount = int(Stage::Basemap) + 1;

class StageGenerations
{
public:
    // Every stage with a new number (a newly loaded experiment).
    static StageGenerations fresh();

    void bump(Stage stage);
    quint64 operator[](Stage stage) const { return m_of[std::size_t(stage)]; }
    // Whether these and `other` agree on every stage listed.
    bool sameAs(const StageGenerations &other, std::initializer_list<Stage> stages) const;
    bool operator==(const StageGenerations &) const = default;

private:
    std::array<quint64, kStageCount> m_of {};
};

} // namespace skytrace
