#pragma once

// Comparing rendered figures pixel by pixel (tst_decimatedplots, tst_figurereference): a pixel
// "matches" when the other image has a pixel of about the same colour within `radius` pixels, so
// that a line drawn half a pixel elsewhere or an antialiased fringe blended a little differently
// does not count, and a missing or moved feature does.

#include <QImage>

#include <cstdlib>
#include <utility>

namespace skytrace::test {

// Pixels of a that have no pixel within `radius` in b of about the same colour, and the other way.
inline qint64 unmatchedPixels(const QImage &a, const QImage &b, int radius = 1, int tolerance = 48)
{
    const auto close = [tolerance](QRgb p, QRgb q) {
        return std::abs(qRed(p) - qRed(q)) <= tolerance && std::abs(qGreen(p) - qGreen(q)) <= tolerance
            && std::abs(qBlue(p) - qBlue(q)) <= tolerance;
    };
    qint64 unmatched = 0;
    for (const auto &[from, to] : { std::pair { &a, &b }, std::pair { &b, &a } })
        for (int y = 0; y < from->height(); ++y)
            for (int x = 0; x < from->width(); ++x) {
                const QRgb p = from->pixel(x, y);
                if (close(p, to->pixel(x, y)))
                    continue;
                bool found = false;
                for (int dy = -radius; dy <= radius && !found; ++dy)
                    for (int dx = -radius; dx <= radius && !found; ++dx) {
                        const int qx = x + dx, qy = y + dy;
                        found = qx >= 0 && qy >= 0 && qx < to->width() && qy < to->height()
                            && close(p, to->pixel(qx, qy));
                    }
                unmatched += found ? 0 : 1;
            }
    return unmatched;
}

// Pixels that are not exactly equal (the images have the same size).
inline qint64 differingPixels(const QImage &a, const QImage &b)
{
    qint64 n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            n += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
    return n;
}

} // namespace skytrace::test
