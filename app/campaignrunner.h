#pragma once

// The headless campaign (issue #26, docs/campaigns.md): `skytrace --headless --campaign FILE|DIR --out
// D [--jobs N]`. Every flight is analysed as a single headless run would (headlessrunner.h) on a pool
// of N threads; its outputs go to D/<flight>/ through an OutputStage of its own, written on this
// thread (the figures need it, and one stage is armed against signals at a time) as soon as the
// flight is analysed. At most N flights are alive at once — analysed, or waiting to be written — so
// memory is bounded by N flights, whatever the campaign's length; what outlives a flight is its
// summary (the errors behind the pooled rows). At the end D/campaign.csv, .md, .tex and .json (an
// OutputStage of D: only those four names are written there, nothing else in D is touched).
// A flight that fails is a row with its one-line reason; the others go on. stderr: one progress line
// per finished flight, warnings prefixed with the flight. Exit 0 when every flight ran, 4 when some
// failed (the tables are written), 2 for a campaign that cannot be read, 3 when an output cannot be
// written (the run stops). With --shard i/N only every N-th flight from the i-th is analysed, and D
// gets campaign-shard.json (export/campaignshard.h) instead of the tables.

#include "commandline.h"

#include <QTextStream>

namespace skytrace {

int runCampaign(const CommandLine &options, QTextStream &out, QTextStream &err);

// `skytrace --merge-campaign D1 D2 … --out D` (docs/campaigns.md): the shard files of all the
// `--shard i/N` runs of one campaign → D/campaign.csv, .md, .tex, .json, the very bytes one run of
// the whole campaign writes. Bad input (a missing shard file or shard, shards of other campaigns or
// cuts, a flight in the wrong shard) is one line naming the file, exit 2; exit 3 when D cannot be
// written; 4 when some flights failed (as the run).
int runMergeCampaign(const CommandLine &options, QTextStream &out, QTextStream &err);

} // namespace skytrace
