#include "figures/pngencoder.h"

#include <QImage>
#include <QtEndian>

#include <libdeflate.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <vector>

namespace skytrace {

namespace {

constexpr int kLevel = 2; // libdeflate's; see pngencoder.h
// A thread keeps its scratch buffers between pages (the ten-hour segment grid writes 72 pages of
// 21 MB rows: fresh buffers each time cost page faults), but not beyond this.
constexpr std::size_t kKeptScratch = std::size_t(48) << 20;

struct CompressorDeleter
{
    void operator()(libdeflate_compressor *c) const { libdeflate_free_compressor(c); }
};

struct Scratch
{
    std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor;
    std::vector<std::uint8_t> rows; // filter byte + RGB, row after row
    std::vector<std::uint8_t> deflated;

    void trim()
    {
        if (rows.capacity() + deflated.capacity() > kKeptScratch) {
            std::vector<std::uint8_t>().swap(rows);
            std::vector<std::uint8_t>().swap(deflated);
        }
    }
};

Scratch &scratch()
{
    thread_local Scratch s;
    return s;
}

void appendChunk(QByteArray &png, const char type[4], const std::uint8_t *data, std::size_t size)
{
    std::uint8_t length[4];
    qToBigEndian(quint32(size), length);
    png.append(reinterpret_cast<const char *>(length), 4);
    const qsizetype typeAt = png.size();
    png.append(type, 4);
    if (size)
        png.append(reinterpret_cast<const char *>(data), qsizetype(size));
    // The CRC covers the type and the data.
    const std::uint32_t crc = libdeflate_crc32(0, png.constData() + typeAt, std::size_t(png.size() - typeAt));
    std::uint8_t crcBytes[4];
    qToBigEndian(quint32(crc), crcBytes);
    png.append(reinterpret_cast<const char *>(crcBytes), 4);
}

// The rows of 32-bit words 0xAARRGGBB as PNG scanlines: filter byte 0 (none), then R, G, B.
void fillRows(const QImage &words, std::uint8_t *out)
{
    const int w = words.width();
    for (int y = 0; y < words.height(); ++y) {
        const auto *in = reinterpret_cast<const std::uint32_t *>(words.constScanLine(y));
        *out++ = 0;
        for (int x = 0; x < w; ++x) {
            const std::uint32_t p = in[x];
            out[0] = std::uint8_t(p >> 16);
            out[1] = std::uint8_t(p >> 8);
            out[2] = std::uint8_t(p);
            out += 3;
        }
    }
}

} // namespace

Expected<QByteArray> encodePng(const QImage &image, int dpi)
{
    if (image.isNull() || image.width() <= 0 || image.height() <= 0)
        return makeError(QStringLiteral("PNG encoding failed: empty image"));
    // The figures are painted on opaque white, so their premultiplied pixels are the colours: those
    // formats are encoded as they are (no converted copy of a 14 MB page); others are converted.
    const bool direct = image.format() == QImage::Format_RGB32 || image.format() == QImage::Format_ARGB32
        || image.format() == QImage::Format_ARGB32_Premultiplied;
    const QImage words = direct ? image : image.convertToFormat(QImage::Format_RGB32);
    if (words.isNull())
        return makeError(QStringLiteral("not enough memory to encode the PNG image"));
    const std::size_t rowBytes = 1 + 3 * std::size_t(words.width());
    const std::size_t rawSize = rowBytes * std::size_t(words.height());
    Scratch &s = scratch();
    QByteArray png;
    try {
        if (!s.compressor)
            s.compressor.reset(libdeflate_alloc_compressor(kLevel));
        if (!s.compressor)
            return makeError(QStringLiteral("cannot start the PNG encoder"));
        s.rows.resize(rawSize);
        s.deflated.resize(libdeflate_zlib_compress_bound(s.compressor.get(), rawSize));
        fillRows(words, s.rows.data());
        const std::size_t deflated = libdeflate_zlib_compress(
            s.compressor.get(), s.rows.data(), rawSize, s.deflated.data(), s.deflated.size());
        if (deflated == 0)
            return makeError(QStringLiteral("PNG encoding failed: the compressed image does not fit"));

        png.reserve(qsizetype(deflated + 128));
        png.append("\x89PNG\r\n\x1a\n", 8);
        std::uint8_t ihdr[13];
        qToBigEndian(quint32(words.width()), ihdr);
        qToBigEndian(quint32(words.height()), ihdr + 4);
        ihdr[8] = 8; // bits per sample
        ihdr[9] = 2; // colour type: RGB
        ihdr[10] = 0; // deflate
        ihdr[11] = 0; // adaptive filtering (every row says "none")
        ihdr[12] = 0; // not interlaced
        appendChunk(png, "IHDR", ihdr, sizeof ihdr);
        std::uint8_t phys[9];
        const auto dpm = quint32(std::lround(dpi / 0.0254));
        qToBigEndian(dpm, phys);
        qToBigEndian(dpm, phys + 4);
        phys[8] = 1; // pixels per metre
        appendChunk(png, "pHYs", phys, sizeof phys);
        // One IDAT chunk is allowed up to 2^31 - 1 bytes; split at 1 GiB to stay far from it.
        constexpr std::size_t kMaxChunk = std::size_t(1) << 30;
        for (std::size_t at = 0; at < deflated; at += kMaxChunk)
            appendChunk(png, "IDAT", s.deflated.data() + at, std::min(kMaxChunk, deflated - at));
        appendChunk(png, "IEND", nullptr, 0);
    } catch (const std::bad_alloc &) {
        s.trim();
        return makeError(QStringLiteral("not enough memory to encode the PNG image"));
    }
    s.trim();
    return png;
}

} // namespace skytrace
