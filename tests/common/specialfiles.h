#pragma once

// Helpers for tests that hand a reader something that is not a regular file: a FIFO (which blocks
// a reader forever when nobody writes) and a bounded wait that unblocks such a reader if the code
// under test does open it, so that a regression fails in seconds instead of hanging the suite.

#include <QByteArray>
#include <QFile>
#include <QString>

#include <chrono>
#include <future>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace skytrace::test {

inline bool makeFifo(const QString &path) { return ::mkfifo(QFile::encodeName(path).constData(), 0600) == 0; }

// Runs f() on a thread; true if it returned within `seconds`. Otherwise feeds the FIFO a line and
// closes it (the blocked reader then sees data and the end), waits for f to return and gives false.
template<typename F>
bool finishesWithin(F f, int seconds, const QString &fifo)
{
    auto done = std::async(std::launch::async, std::move(f));
    if (done.wait_for(std::chrono::seconds(seconds)) == std::future_status::ready)
        return true;
    const int fd = ::open(QFile::encodeName(fifo).constData(), O_WRONLY | O_NONBLOCK);
    if (fd >= 0) {
        const char line[] = "time,lat,lon\n";
        [[maybe_unused]] const auto n = ::write(fd, line, sizeof line - 1);
        ::close(fd);
    }
    done.wait();
    return false;
}

} // namespace skytrace::test
