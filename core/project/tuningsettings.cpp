#include "project/tuningsettings.h"

namespace skytrace {

QString tuningObjectiveName(TuningObjective objective)
{
    return objective == TuningObjective::Oracle ? QStringLiteral("oracle") : QStringLiteral("likelihood");
}

std::optional<TuningObjective> parseTuningObjective(const QString &text)
{
    const QString t = text.trimmed().toLower();
    if (t == QLatin1String("oracle"))
        return TuningObjective::Oracle;
    if (t == QLatin1String("likelihood"))
        return TuningObjective::InnovationLikelihood;
    return std::nullopt;
}

} // namespace skytrace
