#pragma once

// The one way Skytrace runs work off the GUI thread (docs/ARCHITECTURE.md, "Background work"): a
// job is a function of immutable inputs started with QtConcurrent::run(backgroundPool(), …), its
// QFuture watched by a QFutureWatcher owned by the object that started it; the result arrives on
// the GUI thread through the watcher's finished() (no polling, no shared result slot). Read it with
// result(), not takeResult(): that resets the future, and a later waitForFinished() never returns.
// Progress, when a job has any, is posted to the owner with a queued call; cancelling is a flag the
// job polls. The owner's destructor waits for its running job (waitForFinished(), only while one is
// out), so a job never outlives what it points at, and a watcher destroyed with its owner emits
// nothing afterwards.

class QThreadPool;

namespace skytrace {

// The pool of the background jobs (loads, reruns, strategy comparisons, table exports). Not Qt's
// global pool, whose idealThreadCount() threads (2 on a two-core laptop) would let a long load and a
// comparison hold back a rerun: each of those had a thread of its own before, and may still run side
// by side (threads are made on demand and end when idle).
QThreadPool *backgroundPool();

} // namespace skytrace
