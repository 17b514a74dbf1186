#pragma once

// The per-segment tables of the paper (Tables III/IV): RF vs EKF over each segment's clean points,
// rows min/max/mean/std, in CSV, Markdown and a LaTeX fragment to `\input` into a paper (needs only
// booktabs and xcolor[table]; multirow is not used, so TeX installs without it compile it too). In each
// RF/EKF pair the lower value is bold. Long tables are split into several tables of at most
// `segmentsPerTable` segments, as the paper splits its eleven into 6 + 5. Segment names come from user files:
// they are escaped for LaTeX and neutralised in CSV.

#include "analysis/analysisresult.h"

#include <QByteArray>
#include <QString>

namespace skytrace {

QString latexEscape(const QString &text);
// Text in a Markdown table cell: one line, emphasis, code, links, HTML and cell ends escaped.
QString markdownEscape(const QString &text);

QByteArray segmentsCsv(const AnalysisResult &result);
QByteArray overallCsv(const AnalysisResult &result);
QByteArray segmentsMarkdown(const AnalysisResult &result);
QByteArray segmentsLatex(const AnalysisResult &result, int segmentsPerTable = 6);

} // namespace skytrace
