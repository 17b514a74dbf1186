#pragma once

// The campaign's tables (issue #26, docs/campaigns.md): one row per flight, the pooled row over every
// point of every flight, and the across-flight mean with its 95 % bootstrap interval.
// - campaign.csv: every column of campaignColumns() (`flight`, `k`, `n_raw`, `rf_raw_mean_m`, …,
//   `improvement_clean_pct`) and `note` (why a flight failed; "no RF estimates"); the summary rows are
//   named "(pooled)", "(mean)", "(mean_ci95_low)", "(mean_ci95_high)".
// - campaign.md, campaign.tex: the columns a paper shows (k, the raw and clean means, the clean p90,
//   the improvements), the mean with its interval in brackets, failed flights as notes.
// - campaign.json: every number at full precision, per flight, pooled and across flights.
// Flight names come from folders and files: escaped for LaTeX and Markdown, neutralised in CSV.

#include "analysis/campaign.h"

#include <QByteArray>
#include <QJsonObject>

namespace skytrace {

QByteArray campaignCsv(const CampaignSummary &campaign);
QByteArray campaignMarkdown(const CampaignSummary &campaign);
QByteArray campaignLatex(const CampaignSummary &campaign);
QJsonObject campaignJson(const CampaignSummary &campaign);

} // namespace skytrace
