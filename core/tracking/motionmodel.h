#pragma once

// The motion models' identities (DESIGN §6). Everything else Skytrace knows about a model — its name,
// state, parameters, units, colour, filter, NEES and IMM mode — is in its registry entry
// (tracking/modelregistry.h), filled from the model's own file. Adding a model: its file, one
// enumerator here, one line in modelregistry.cpp, its test (docs/ARCHITECTURE.md "Where to add…").

#include <optional>

namespace skytrace {

enum class MotionModel
{
    CV,
    CA,
    CT,
    Singer,
};
inline constexpr int kMotionModelCount = int(MotionModel::Singer) + 1;

// A segment's model: one of the registry's motion models (tracking/modelregistry.h), or Excluded (the
// segment is not filtered). Converts implicitly from MotionModel, so `seg.model = MotionModel::CT`
// and `seg.model == MotionModel::CT` read as they should.
class SegmentModel
{
public:
    constexpr SegmentModel(MotionModel model) noexcept // NOLINT(google-explicit-constructor)
        : m_index(int(model))
    { }
    static const SegmentModel Excluded;

    constexpr bool isExcluded() const noexcept { return m_index < 0; }
    constexpr std::optional<MotionModel> motion() const noexcept
    {
        return isExcluded() ? std::nullopt : std::optional<MotionModel>(MotionModel(m_index));
    }
    // int(MotionModel), or −1 for Excluded: for menus and combo boxes.
    constexpr int index() const noexcept { return m_index; }
    // The inverse of index(); anything out of range is Excluded.
    static constexpr SegmentModel fromIndex(int index) noexcept
    {
        return index >= 0 && index < kMotionModelCount ? SegmentModel(MotionModel(index)) : SegmentModel(-1);
    }
    friend constexpr bool operator==(SegmentModel a, SegmentModel b) noexcept = default;

private:
    constexpr explicit SegmentModel(int index) noexcept
        : m_index(index)
    { }
    int m_index;
};
inline constexpr SegmentModel SegmentModel::Excluded { -1 };

} // namespace skytrace
