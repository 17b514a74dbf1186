#pragma once

// The per-segment tables of the paper (Tables III/IV): RF vs EKF over each segment's clean points,
// rows min/max/mean/std, in CSV, Markdown and a LaTeX fragment to `\input` into a paper (needs only
// booktabs and xcolor[table]; multirow is not used, so TeX installs without it compile it too). In each
// RF/EKF pair the lower value is bold. The Markdown and LaTeX tables are split into parts that each fit
// one column of a two-column paper unedited: the fragment is set in 8 pt Computer Modern, whose
// character widths give each part's natural width before TeX sets it, so a part takes as many segments
// as fit kSegmentsColumnWidthPt (and at most `maxSegmentsPerTable` when that is > 0), and the parts are
// then made as even as the widths allow (the demo's eleven segments: 3 + 3 + 3 + 2). Segment names come
// from user files: they are escaped for LaTeX and Markdown and neutralised in CSV; a name too long for
// a column's share wraps.

#include "analysis/analysisresult.h"

#include <QByteArray>
#include <QString>

namespace skytrace {

// The narrowest \columnwidth the LaTeX parts must fit: \documentclass[a4paper,twocolumn]{article}'s
// (letter paper: 229.5 pt; IEEEtran: 252 pt).
inline constexpr double kSegmentsColumnWidthPt = 221.0;

QString latexEscape(const QString &text);
// Text in a Markdown table cell: one line, emphasis, code, links, HTML and cell ends escaped.
QString markdownEscape(const QString &text);

QByteArray segmentsCsv(const AnalysisResult &result);
QByteArray overallCsv(const AnalysisResult &result);
// Both split the same way; maxSegmentsPerTable <= 0: as many as fit the column.
QByteArray segmentsMarkdown(const AnalysisResult &result, int maxSegmentsPerTable = 0);
QByteArray segmentsLatex(const AnalysisResult &result, int maxSegmentsPerTable = 0);

} // namespace skytrace
