#include "geo/basemap.h"

#include "io/inputfile.h"
#include "util/gdalhandles.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace skytrace {

namespace {

struct SourceImage
{
    int width = 0, height = 0;
    std::vector<std::array<std::uint8_t, 4>> rgba;
};

// Reads the bands at the requested size (GDAL averages down), as RGBA.
Expected<SourceImage> readRgba(GDALDatasetH ds, int width, int height, const QString &path)
{
    const int bands = GDALGetRasterCount(ds);
    SourceImage img;
    img.width = width;
    img.height = height;
    img.rgba.assign(std::size_t(width) * std::size_t(height), { 0, 0, 0, 255 });
    std::vector<std::uint8_t> buffer(std::size_t(width) * std::size_t(height));
    // 8-bit bands are read as they are; wider ones (16-bit orthophotos, floats) are stretched linearly
    // from the smallest to the largest value over all bands, which GDAL would otherwise clamp to 255.
    bool stretch = false;
    double lo = 0, hi = 255;
    if (bands >= 1 && GDALGetRasterDataType(GDALGetRasterBand(ds, 1)) != GDT_Byte) {
        stretch = true;
        lo = std::numeric_limits<double>::infinity();
        hi = -lo;
        for (int band = 1; band <= std::min(bands, 3); ++band) {
            double minMax[2] = { 0, 0 };
            if (GDALComputeRasterMinMax(GDALGetRasterBand(ds, band), TRUE, minMax) == CE_None) {
                lo = std::min(lo, minMax[0]);
                hi = std::max(hi, minMax[1]);
            }
        }
        if (!(hi > lo))
            hi = lo + 1;
    }
    std::vector<double> wide(stretch ? buffer.size() : 0);
    const auto readBand = [&](int band) -> bool {
        GDALRasterBandH h = GDALGetRasterBand(ds, band);
        if (!h)
            return false;
        if (!stretch)
            return GDALRasterIO(h, GF_Read, 0, 0, GDALGetRasterXSize(ds), GDALGetRasterYSize(ds),
                       buffer.data(), width, height, GDT_Byte, 0, 0)
                == CE_None;
        if (GDALRasterIO(h, GF_Read, 0, 0, GDALGetRasterXSize(ds), GDALGetRasterYSize(ds), wide.data(), width,
                height, GDT_Float64, 0, 0)
            != CE_None)
            return false;
        // An alpha band keeps its own range (0 … its maximum).
        const bool alpha = GDALGetRasterColorInterpretation(h) == GCI_AlphaBand;
        double bandHi = hi, bandLo = lo;
        if (alpha) {
            double minMax[2] = { 0, 1 };
            GDALComputeRasterMinMax(h, TRUE, minMax);
            bandLo = 0;
            bandHi = minMax[1] > 0 ? minMax[1] : 1;
        }
        for (std::size_t i = 0; i < buffer.size(); ++i)
            buffer[i] = std::uint8_t(
                std::clamp(std::lround((wide[i] - bandLo) / (bandHi - bandLo) * 255.0), 0L, 255L));
        return true;
    };
    GDALRasterBandH first = GDALGetRasterBand(ds, 1);
    GDALColorTableH palette = first ? GDALGetRasterColorTable(first) : nullptr;
    if (bands == 1 && palette) {
        if (!readBand(1))
            return makeError(QStringLiteral("cannot read the raster: %1").arg(gdal::lastGdalMessage()), path);
        for (std::size_t i = 0; i < buffer.size(); ++i) {
            const GDALColorEntry *e = GDALGetColorEntry(palette, buffer[i]);
            if (e)
                img.rgba[i]
                    = { std::uint8_t(e->c1), std::uint8_t(e->c2), std::uint8_t(e->c3), std::uint8_t(e->c4) };
        }
        return img;
    }
    if (bands != 1 && bands != 3 && bands != 4)
        return makeError(
            QStringLiteral("a basemap needs 1 (grey), 3 (RGB) or 4 (RGBA) bands, this raster has %1")
                .arg(bands),
            path);
    for (int band = 1; band <= bands; ++band) {
        if (!readBand(band))
            return makeError(
                QStringLiteral("cannot read band %1: %2").arg(band).arg(gdal::lastGdalMessage()), path);
        for (std::size_t i = 0; i < buffer.size(); ++i) {
            if (bands == 1)
                img.rgba[i][0] = img.rgba[i][1] = img.rgba[i][2] = buffer[i];
            else
                img.rgba[i][std::size_t(band - 1)] = buffer[i];
        }
    }
    return img;
}

// The raster formats a basemap may be in: self-contained image files that GDAL decodes itself and
// that can name no other file, folder or URL (unlike VRT, whose sources can be any path — /etc/passwd
// as raw pixels — or /vsicurl/ URLs, and unlike WMS/WMTS/TileDB/…, which are network or folder
// datasets). GeoTIFF is the usual basemap; PNG and JPEG carry their georeferencing in a world file
// and .aux.xml beside them, which GDAL still finds by name with GDAL_DISABLE_READDIR_ON_OPEN.
constexpr const char *kBasemapDrivers[] = { "GTiff", "PNG", "JPEG", nullptr };

} // namespace

Expected<Basemap> loadBasemap(const QString &path, const LocalFrame &frame, int maxPixels)
{
    // GDAL's virtual file systems (/vsicurl/ makes HTTP requests, /vsizip/ reads inside archives,
    // /vsistdin/ blocks…) are refused before any check touches the path.
    if (path.startsWith(QLatin1String("/vsi")))
        return makeError(
            QStringLiteral("GDAL virtual file systems (/vsi…) are not accepted: give a local file"), path);
    if (Status s = checkInputFile(path); !s)
        return s.error();
    gdal::ensureGdalRegistered();
    gdal::QuietGdalErrors quiet;
    const QByteArray nativePath = path.toUtf8();
    gdal::DatasetPtr ds(GDALOpenEx(
        nativePath.constData(), GDAL_OF_RASTER | GDAL_OF_READONLY, kBasemapDrivers, nullptr, nullptr));
    if (!ds) {
        const QString gdalMessage = gdal::lastGdalMessage();
        if (GDALDriverH other
            = GDALIdentifyDriverEx(nativePath.constData(), GDAL_OF_RASTER, nullptr, nullptr))
            return makeError(
                QStringLiteral("%1 rasters are not accepted as basemaps (only GeoTIFF, PNG, JPEG)")
                    .arg(QString::fromUtf8(GDALGetDriverShortName(other))),
                path);
        return makeError(QStringLiteral("not a GeoTIFF, PNG or JPEG raster GDAL can read%1")
                             .arg(gdalMessage.isEmpty() ? QString() : QStringLiteral(": ") + gdalMessage),
            path);
    }
    const int rasterW = GDALGetRasterXSize(ds.get());
    const int rasterH = GDALGetRasterYSize(ds.get());
    // A header can declare any size (2^31 × 2^31 in a few bytes): decoding it would take hours and
    // gigabytes even when read reduced, so the declared size is bounded before any pixel is read.
    if (rasterW < 1 || rasterH < 1 || rasterW > kMaxBasemapSide || rasterH > kMaxBasemapSide
        || double(rasterW) * double(rasterH) > double(kMaxBasemapPixels))
        return makeError(QStringLiteral("the raster declares %1 x %2 pixels; a basemap may have at most %3 "
                                        "megapixels and %4 pixels on a side")
                             .arg(rasterW)
                             .arg(rasterH)
                             .arg(kMaxBasemapPixels / 1000000)
                             .arg(kMaxBasemapSide),
            path);
    std::array<double, 6> gt {};
    const char *wkt = GDALGetProjectionRef(ds.get());
    if (GDALGetGeoTransform(ds.get(), gt.data()) != CE_None || !wkt || !*wkt)
        return makeError(QStringLiteral("the raster has no georeferencing (geotransform and CRS)"), path);

    // Raster CRS → WGS84 lat/lon, traditional GIS order (lon, lat).
    gdal::SrsPtr source(OSRNewSpatialReference(wkt));
    gdal::SrsPtr wgs84(OSRNewSpatialReference(nullptr));
    if (!source || OSRSetFromUserInput(wgs84.get(), "EPSG:4326") != OGRERR_NONE)
        return makeError(QStringLiteral("cannot read the raster's CRS"), path);
    OSRSetAxisMappingStrategy(source.get(), OAMS_TRADITIONAL_GIS_ORDER);
    OSRSetAxisMappingStrategy(wgs84.get(), OAMS_TRADITIONAL_GIS_ORDER);
    gdal::TransformPtr toWgs84(OCTNewCoordinateTransformation(source.get(), wgs84.get()));
    if (!toWgs84)
        return makeError(
            QStringLiteral("cannot transform the raster's CRS to WGS84: %1").arg(gdal::lastGdalMessage()),
            path);

    // Exact transform of a 9 × 9 grid of raster pixel positions into the frame, then a least-squares
    // affine (u, v) → (x, y).
    constexpr int kGrid = 9;
    Eigen::MatrixXd a(kGrid * kGrid, 3);
    Eigen::MatrixXd b(kGrid * kGrid, 2);
    int row = 0;
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
            const double u = rasterW * double(j) / (kGrid - 1);
            const double v = rasterH * double(i) / (kGrid - 1);
            double gx = gt[0] + u * gt[1] + v * gt[2];
            double gy = gt[3] + u * gt[4] + v * gt[5];
            if (!OCTTransform(toWgs84.get(), 1, &gx, &gy, nullptr))
                return makeError(
                    QStringLiteral("the raster's corner or edge points cannot be transformed to WGS84"),
                    path);
            const Eigen::Vector2d p = frame.toLocal(gy, gx);
            if (!p.allFinite())
                return makeError(
                    QStringLiteral("the raster lies outside what the local frame can hold"), path);
            a.row(row) << u, v, 1.0;
            b.row(row) << p.x(), p.y();
            ++row;
        }
    const Eigen::MatrixXd coef = a.colPivHouseholderQr().solve(b); // 3 × 2: x = c00 u + c10 v + c20
    const Eigen::MatrixXd residual = a * coef - b;
    Basemap map;
    map.sourcePath = path;
    map.maxResidualM = residual.rowwise().norm().maxCoeff();
    map.xMin = b.col(0).minCoeff();
    map.xMax = b.col(0).maxCoeff();
    map.yMin = b.col(1).minCoeff();
    map.yMax = b.col(1).maxCoeff();
    Eigen::Matrix2d m;
    m << coef(0, 0), coef(1, 0), coef(0, 1), coef(1, 1);
    const Eigen::Vector2d offset(coef(2, 0), coef(2, 1));
    if (std::abs(m.determinant()) < 1e-12)
        return makeError(QStringLiteral("the raster's georeferencing is degenerate"), path);
    const Eigen::Matrix2d inverse = m.inverse();

    // Read the raster at most maxPixels on its long side; the output keeps its pixel count.
    const double scale = std::min(1.0, double(maxPixels) / double(std::max(rasterW, rasterH)));
    const int srcW = std::max(1, int(std::lround(rasterW * scale)));
    const int srcH = std::max(1, int(std::lround(rasterH * scale)));
    Expected<SourceImage> src = readRgba(ds.get(), srcW, srcH, path);
    if (!src)
        return src.error();

    // Output: north-up, square pixels of the size of the source's.
    const double pixelM = std::sqrt(std::abs(m.determinant())) / scale;
    map.width = std::clamp(int(std::ceil((map.xMax - map.xMin) / pixelM)), 1, 2 * maxPixels);
    map.height = std::clamp(int(std::ceil((map.yMax - map.yMin) / pixelM)), 1, 2 * maxPixels);
    map.argb.assign(std::size_t(map.width) * std::size_t(map.height), 0u);
    const double dx = (map.xMax - map.xMin) / map.width;
    const double dy = (map.yMax - map.yMin) / map.height;
    const auto sample = [&](double su, double sv, int channel) {
        // Bilinear in the source, su/sv in source pixel units (centres at +0.5).
        const double fu = std::clamp(su - 0.5, 0.0, double(srcW - 1));
        const double fv = std::clamp(sv - 0.5, 0.0, double(srcH - 1));
        const int u0 = int(fu), v0 = int(fv);
        const int u1 = std::min(u0 + 1, srcW - 1), v1 = std::min(v0 + 1, srcH - 1);
        const double wu = fu - u0, wv = fv - v0;
        const auto at = [&](int u, int v) {
            return double(
                src->rgba[std::size_t(v) * std::size_t(srcW) + std::size_t(u)][std::size_t(channel)]);
        };
        return (1 - wv) * ((1 - wu) * at(u0, v0) + wu * at(u1, v0))
            + wv * ((1 - wu) * at(u0, v1) + wu * at(u1, v1));
    };
    for (int r = 0; r < map.height; ++r) {
        const double y = map.yMax - (r + 0.5) * dy;
        for (int c = 0; c < map.width; ++c) {
            const double x = map.xMin + (c + 0.5) * dx;
            const Eigen::Vector2d uv = inverse * (Eigen::Vector2d(x, y) - offset); // full-resolution pixels
            if (uv.x() < 0 || uv.y() < 0 || uv.x() > rasterW || uv.y() > rasterH)
                continue; // outside the raster: transparent
            const double su = uv.x() * scale, sv = uv.y() * scale;
            std::uint32_t px = 0;
            for (int ch = 0; ch < 4; ++ch) {
                const auto value = std::uint32_t(std::clamp(std::lround(sample(su, sv, ch)), 0L, 255L));
                px |= value << (ch == 3 ? 24 : 16 - 8 * ch);
            }
            map.argb[std::size_t(r) * std::size_t(map.width) + std::size_t(c)] = px;
        }
    }
    return map;
}

} // namespace skytrace
