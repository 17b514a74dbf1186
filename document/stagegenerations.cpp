#include "document/stagegenerations.h"

#include <atomic>

namespace skytrace {

namespace {

quint64 nextGeneration()
{
    static std::atomic<quint64> counter { 0 };
    return ++counter;
}

} // namespace

StageGenerations StageGenerations::fresh()
{
    StageGenerations g;
    for (quint64 &n : g.m_of)
        n = nextGeneration();
    return g;
}

void StageGenerations::bump(Stage stage) { m_of[std::size_t(stage)] = nextGeneration(); }

bool StageGenerations::sameAs(const StageGenerations &other, std::initializer_list<Stage> stages) const
{
    for (const Stage stage : stages)
        if ((*this)[stage] != other[stage])
            return false;
    return true;
}

} // namespace skytrace
