#pragma once

// A georeferenced raster (GeoTIFF or anything GDAL reads) brought into a project's local frame as a
// north-up RGBA image for the trajectory plot (DESIGN §10: "optional GeoTIFF basemap (GDAL raster →
// QCPItemPixmap)"). Over the few kilometres of an experiment the map from raster pixels to local
// metres is affine to well under a metre, so the raster is resampled once through a least-squares
// affine fitted to a 9 × 9 grid of points transformed exactly (raster CRS → WGS84 → frame); the
// largest residual of that fit is reported. No widgets: pixels are plain 0xAARRGGBB words.

#include "geo/localframe.h"
#include "util/expected.h"

#include <QString>

#include <cstdint>
#include <vector>

namespace skytrace {

struct Basemap
{
    int width = 0;
    int height = 0;
    std::vector<std::uint32_t> argb; // row-major, top row = north, 0xAARRGGBB (premultiplication: none)
    // The image covers [xMin, xMax] × [yMin, yMax] metres of the local frame (x east, y north).
    double xMin = 0, xMax = 0, yMin = 0, yMax = 0;
    double maxResidualM = 0; // of the affine fit, at the fit points
    QString sourcePath;

    std::uint32_t pixel(int column, int row) const
    {
        return argb[std::size_t(row) * std::size_t(width) + std::size_t(column)];
    }
};

// The largest raster a basemap may declare: a 20000 × 20000 orthophoto, 65536 pixels on a side.
inline constexpr int kMaxBasemapSide = 65536;
inline constexpr qint64 kMaxBasemapPixels = 400000000;

// Only a regular local GeoTIFF, PNG or JPEG file is read (no /vsi… path, no VRT or other format that
// can point at other files or URLs; GDAL's network access is off, see gdal::ensureGdalRegistered).
// Reads the raster's first 1 (grey), 3 (RGB) or 4 (RGBA) bands (a palette band is expanded), at most
// maxPixels on its long side, and resamples it (bilinear) into the frame. Errors name the file: not a
// raster, no georeferencing, a CRS that cannot be transformed, an extent the frame cannot hold.
Expected<Basemap> loadBasemap(const QString &path, const LocalFrame &frame, int maxPixels = 2048);

} // namespace skytrace
