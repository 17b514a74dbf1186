#pragma once

// The shard file of `skytrace --headless --campaign X --shard i/N` (docs/campaigns.md):
// D/campaign-shard.json, which `skytrace --merge-campaign D1 D2 …` reads to write exactly the tables
// one run of the whole campaign would have. It holds the campaign's identity (its name, the digest
// of its file, every flight's name in order, i and N) and each of the shard's flights' summaries in
// full: the statistics of its report (every field of ErrorStatistics) and the errors behind the
// pooled rows, each number as JSON writes a double (the shortest text that reads back to the same
// bits), so that the pooled rows and the bootstrap are recomputed exactly. Errors name the file.

#include "analysis/campaign.h"
#include "util/expected.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <vector>

namespace skytrace {

inline constexpr int kCampaignShardVersion = 1; // "skytrace_campaign_shard"

struct CampaignShard
{
    QString campaign; // its name
    QString digest; // Campaign::digest
    QStringList flights; // every flight of the campaign, in its order
    int index = 1, count = 1; // shard i of N (1-based)
    std::vector<FlightSummary> summaries; // the shard's flights (flights[k] with k % N == i − 1), in order

    // The campaign's flight positions that shard i of N analyses: every N-th from i − 1.
    static std::vector<std::size_t> positions(std::size_t flights, int index, int count);
};

QString campaignShardFileName(); // "campaign-shard.json"
QByteArray campaignShardJson(const CampaignShard &shard);
Expected<CampaignShard> parseCampaignShard(const QByteArray &json, const QString &path);

} // namespace skytrace
