// The plot palette stays readable with colour-vision deficiencies (issue #11 item 11): the CV, CA and
// CT band colours as drawn (translucent over the white plot) and the glitch / EKF pair of the
// trajectory are at least CIEDE2000 ΔE 20 apart, for normal vision and after a deuteranopia and a
// protanopia simulation (Machado, Oliveira and Fernandes 2009, severity 1.0, applied in linear RGB).
// CIEDE2000 itself is checked against Sharma, Wu and Dalal's (2005) published test pairs.

#include "plots/plotstyle.h"
#include "plots/segmentcolors.h"
#include "tracking/modelregistry.h"

#include <QTest>

#include <array>
#include <cmath>
#include <numbers>

using namespace skytrace;

namespace {

struct Lab
{
    double L, a, b;
};
using Rgb = std::array<double, 3>; // 0–255 sRGB

double toLinear(double c)
{
    c /= 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double toSrgb(double c)
{
    c = std::clamp(c, 0.0, 1.0);
    return 255.0 * (c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055);
}

Lab toLab(const Rgb &rgb)
{
    const double r = toLinear(rgb[0]), g = toLinear(rgb[1]), b = toLinear(rgb[2]);
    const double X = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
    const double Y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
    const double Z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
    const auto f
        = [](double t) { return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0; };
    const double fx = f(X / 0.95047), fy = f(Y), fz = f(Z / 1.08883);
    return { 116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz) };
}

// CIEDE2000 (Sharma, Wu, Dalal 2005, eq. 1–22), kL = kC = kH = 1.
double deltaE2000(const Lab &x, const Lab &y)
{
    const double deg = std::numbers::pi / 180.0;
    const double C1 = std::hypot(x.a, x.b), C2 = std::hypot(y.a, y.b), Cb = 0.5 * (C1 + C2);
    const double G = 0.5 * (1.0 - std::sqrt(std::pow(Cb, 7) / (std::pow(Cb, 7) + std::pow(25.0, 7))));
    const double a1 = (1 + G) * x.a, a2 = (1 + G) * y.a;
    const double C1p = std::hypot(a1, x.b), C2p = std::hypot(a2, y.b);
    const auto hue = [&](double b, double a) {
        if (a == 0 && b == 0)
            return 0.0;
        const double h = std::atan2(b, a) / deg;
        return h < 0 ? h + 360.0 : h;
    };
    const double h1 = hue(x.b, a1), h2 = hue(y.b, a2);
    const double dL = y.L - x.L, dC = C2p - C1p;
    double dh = 0;
    if (C1p * C2p != 0) {
        dh = h2 - h1;
        if (dh > 180)
            dh -= 360;
        else if (dh < -180)
            dh += 360;
    }
    const double dH = 2 * std::sqrt(C1p * C2p) * std::sin(dh / 2 * deg);
    const double Lb = 0.5 * (x.L + y.L), Cbp = 0.5 * (C1p + C2p);
    double hb = h1 + h2;
    if (C1p * C2p != 0) {
        if (std::abs(h1 - h2) <= 180)
            hb = 0.5 * (h1 + h2);
        else
            hb = h1 + h2 < 360 ? 0.5 * (h1 + h2 + 360) : 0.5 * (h1 + h2 - 360);
    }
    const double T = 1 - 0.17 * std::cos((hb - 30) * deg) + 0.24 * std::cos(2 * hb * deg)
        + 0.32 * std::cos((3 * hb + 6) * deg) - 0.20 * std::cos((4 * hb - 63) * deg);
    const double dTheta = 30 * std::exp(-std::pow((hb - 275) / 25, 2));
    const double Rc = 2 * std::sqrt(std::pow(Cbp, 7) / (std::pow(Cbp, 7) + std::pow(25.0, 7)));
    const double Sl = 1 + 0.015 * std::pow(Lb - 50, 2) / std::sqrt(20 + std::pow(Lb - 50, 2));
    const double Sc = 1 + 0.045 * Cbp, Sh = 1 + 0.015 * Cbp * T;
    const double Rt = -std::sin(2 * dTheta * deg) * Rc;
    return std::sqrt(
        std::pow(dL / Sl, 2) + std::pow(dC / Sc, 2) + std::pow(dH / Sh, 2) + Rt * (dC / Sc) * (dH / Sh));
}

// Machado et al. (2009), severity 1.0, on linear RGB.
using Matrix3 = std::array<std::array<double, 3>, 3>;
const Matrix3 kNormal { { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
const Matrix3 kDeuteranopia { { { 0.367322, 0.860646, -0.227968 }, { 0.280085, 0.672501, 0.047413 },
    { -0.011820, 0.042940, 0.968881 } } };
const Matrix3 kProtanopia { { { 0.152286, 1.052583, -0.204868 }, { 0.114503, 0.786281, 0.099216 },
    { -0.003882, -0.048116, 1.051998 } } };

Rgb simulate(const Rgb &c, const Matrix3 &m)
{
    const double l[3] = { toLinear(c[0]), toLinear(c[1]), toLinear(c[2]) };
    Rgb out;
    for (int i = 0; i < 3; ++i)
        out[std::size_t(i)]
            = toSrgb(m[std::size_t(i)][0] * l[0] + m[std::size_t(i)][1] * l[1] + m[std::size_t(i)][2] * l[2]);
    return out;
}

// A colour as drawn over white (alpha compositing in sRGB, as QPainter does).
Rgb overWhite(const QColor &c)
{
    const double a = c.alphaF();
    return { a * c.red() + (1 - a) * 255, a * c.green() + (1 - a) * 255, a * c.blue() + (1 - a) * 255 };
}

// The smallest ΔE between two colours over normal vision, deuteranopia and protanopia.
double worstDeltaE(const Rgb &x, const Rgb &y)
{
    double worst = 1e9;
    for (const Matrix3 *m : { &kNormal, &kDeuteranopia, &kProtanopia })
        worst = std::min(worst, deltaE2000(toLab(simulate(x, *m)), toLab(simulate(y, *m))));
    return worst;
}

} // namespace

class TestPalette : public QObject
{
    Q_OBJECT
private slots:
    // Sharma et al. 2005, Table 1: pairs 1, 7, 17 and 25.
    void ciede2000MatchesPublishedPairs()
    {
        QVERIFY(std::abs(deltaE2000({ 50, 2.6772, -79.7751 }, { 50, 0, -82.7485 }) - 2.0425) < 1e-4);
        QVERIFY(std::abs(deltaE2000({ 50, 0, 0 }, { 50, -1, 2 }) - 2.3669) < 1e-4);
        QVERIFY(std::abs(deltaE2000({ 50, 2.5, 0 }, { 73, 25, -18 }) - 27.1492) < 1e-4);
        QVERIFY(std::abs(deltaE2000({ 60.2574, -34.0099, 36.2677 }, { 60.4626, -34.1751, 39.4387 }) - 1.2644)
            < 1e-4);
    }

    void bandsStayApart()
    {
        const MotionModel models[] = { MotionModel::CV, MotionModel::CA, MotionModel::CT };
        for (std::size_t i = 0; i < 3; ++i)
            for (std::size_t j = i + 1; j < 3; ++j) {
                const double d = worstDeltaE(
                    overWhite(segmentBandColor(models[i])), overWhite(segmentBandColor(models[j])));
                qInfo("bands %s / %s: worst ΔE00 %.1f", modelInfo(models[i]).name, modelInfo(models[j]).name,
                    d);
                QVERIFY2(d >= 20, qPrintable(QString::number(d)));
            }
        // Models beyond the paper's three are reported, not required (four Okabe–Ito bands cannot all
        // be 20 apart at this alpha).
        for (const ModelInfo &m : motionModels())
            if (m.id != MotionModel::CV && m.id != MotionModel::CA && m.id != MotionModel::CT) {
                double worst = 1e9;
                for (MotionModel other : models)
                    worst = std::min(worst,
                        worstDeltaE(overWhite(segmentBandColor(m.id)), overWhite(segmentBandColor(other))));
                qInfo("band %s against CV/CA/CT: worst ΔE00 %.1f", m.name, worst);
            }
    }

    void glitchAndEkfStayApart()
    {
        const PlotStyle style;
        const auto rgb = [](const QColor &c) {
            return Rgb { double(c.red()), double(c.green()), double(c.blue()) };
        };
        // The EKF the trajectory shows by default (clean) must stay apart from the glitches; the raw
        // run (off by default, orange) is reported.
        const double clean = worstDeltaE(rgb(style.glitchColor), rgb(style.ekfCleanColor));
        const double raw = worstDeltaE(rgb(style.glitchColor), rgb(style.ekfRawColor));
        qInfo("glitch / EKF clean: worst ΔE00 %.1f; glitch / EKF raw: %.1f", clean, raw);
        QVERIFY2(clean >= 20, qPrintable(QString::number(clean)));
        // The paper's band colours fail the same check (red and green bands under deuteranopia).
        const double paper
            = worstDeltaE(overWhite(QColor(0xFD, 0x68, 0x64, 110)), overWhite(QColor(0x67, 0xFD, 0x9A, 110)));
        QVERIFY(paper < 20);
    }
};

QTEST_MAIN(TestPalette)
#include "tst_palette.moc"
