#include "figures/pngencoder.h"

#include <QImage>

#include <png.h>

#include <algorithm>
#include <cmath>
#include <new>

namespace skytrace {

namespace {

struct Output
{
    QByteArray *bytes;
    const char *failure = nullptr; // set before png_error: the reason reported
};

void writeBytes(png_structp png, png_bytep data, png_size_t size)
{
    auto *out = static_cast<Output *>(png_get_io_ptr(png));
    try {
        out->bytes->append(reinterpret_cast<const char *>(data), qsizetype(size));
        return;
    } catch (const std::bad_alloc &) {
        out->failure = "not enough memory for the PNG file";
    }
    // Outside the handler: longjmp must not leave a catch block (the exception would never end).
    png_error(png, out->failure); // longjmps to encodeRows' setjmp
}

void flushBytes(png_structp) { }

void onError(png_structp png, png_const_charp message)
{
    auto *out = static_cast<Output *>(png_get_error_ptr(png));
    if (out && !out->failure)
        out->failure = message;
    png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) { }

// The libpng part, with nothing but plain data in its frame (longjmp skips destructors). Returns
// nullptr or the reason of the failure.
const char *encodeRows(const QImage &image, int dpi, Output &out)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &out, onError, onWarning);
    if (!png)
        return "cannot start the PNG encoder";
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        return "cannot start the PNG encoder";
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return out.failure ? out.failure : "PNG encoding failed";
    }
    png_set_write_fn(png, &out, writeBytes, flushBytes);
    png_set_IHDR(png, info, png_uint_32(image.width()), png_uint_32(image.height()), 8, PNG_COLOR_TYPE_RGB,
        PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    const auto dpm = png_uint_32(std::lround(dpi / 0.0254));
    png_set_pHYs(png, info, dpm, dpm, PNG_RESOLUTION_METER);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_set_compression_level(png, 3);
    png_write_info(png, info);
    // The rows are 32-bit words 0xAARRGGBB: libpng drops the alpha byte and orders the colours.
#if Q_BYTE_ORDER == Q_LITTLE_ENDIAN
    png_set_bgr(png);
    png_set_filler(png, 0, PNG_FILLER_AFTER);
#else
    png_set_filler(png, 0, PNG_FILLER_BEFORE);
#endif
    for (int y = 0; y < image.height(); ++y)
        png_write_row(png, image.constScanLine(y));
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return nullptr;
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
    QByteArray bytes;
    try {
        // Figures compress to a few percent of their raw size.
        bytes.reserve(qsizetype(std::min<qint64>(qint64(words.sizeInBytes()) / 10 + 4096, 64 << 20)));
    } catch (const std::bad_alloc &) {
        return makeError(QStringLiteral("not enough memory to encode the PNG image"));
    }
    Output out { &bytes };
    if (const char *failure = encodeRows(words, dpi, out))
        return makeError(QString::fromLatin1(failure));
    return bytes;
}

} // namespace skytrace
