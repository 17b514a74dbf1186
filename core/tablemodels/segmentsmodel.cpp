#include "tablemodels/segmentsmodel.h"

#include "tracking/modelregistry.h"

#include <QRegularExpression>

#include <cmath>

namespace skytrace {

namespace {

QString number(double value) { return QString::number(value, 'g', 4); }

} // namespace

SegmentsModel::SegmentsModel(QObject *parent)
    : QAbstractTableModel(parent)
{ }

void SegmentsModel::setEditHandler(EditHandler handler) { m_editHandler = std::move(handler); }

void SegmentsModel::setAnalysis(std::vector<Segment> segments, std::shared_ptr<const AnalysisResult> result)
{
    // Same row count: update in place so that selection and editors survive a live rerun.
    if (segments.size() == m_segments.size()) {
        m_segments = std::move(segments);
        m_result = std::move(result);
        if (!m_segments.empty())
            emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
        return;
    }
    beginResetModel();
    m_segments = std::move(segments);
    m_result = std::move(result);
    endResetModel();
}

int SegmentsModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_segments.size());
}

int SegmentsModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

const SegmentResult *SegmentsModel::resultFor(int row) const
{
    if (!m_result || row < 0 || std::size_t(row) >= m_result->segments.size()
        || m_result->segments.size() != m_segments.size())
        return nullptr;
    const SegmentResult &sr = m_result->segments[std::size_t(row)];
    return sr.segment == m_segments[std::size_t(row)] ? &sr : nullptr;
}

QString SegmentsModel::processNoiseText(const ProcessNoise &q, SegmentModel model)
{
    QString text = number(q.qx) + QStringLiteral(", ") + number(q.qy);
    if (thirdParameter(model))
        text += QStringLiteral(", ") + number(q.third);
    return text;
}

QString SegmentsModel::measurementNoiseText(const MeasurementNoise &r)
{
    return number(r.rx) + QStringLiteral(", ") + number(r.ry);
}

std::optional<std::vector<double>> SegmentsModel::parseNoiseText(const QString &text)
{
    static const QRegularExpression separators(QStringLiteral("[,;\\s]+"));
    std::vector<double> values;
    const QStringList parts = text.trimmed().split(separators, Qt::SkipEmptyParts);
    for (const QString &part : parts) {
        bool ok = false;
        const double v = part.toDouble(&ok);
        if (!ok || !std::isfinite(v) || v <= 0.0)
            return std::nullopt;
        values.push_back(v);
    }
    if (values.size() > 3)
        return std::nullopt;
    return values;
}

QVariant SegmentsModel::data(const QModelIndex &index, int role) const
{
    if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return {};
    const Segment &seg = m_segments[std::size_t(index.row())];
    const SegmentResult *sr = resultFor(index.row());
    if (role == Qt::ToolTipRole)
        return sr && !sr->warning.isEmpty() ? QVariant(sr->warning) : QVariant();
    if (role == Qt::TextAlignmentRole) {
        if (index.column() == NameColumn || index.column() == ModelColumn)
            return {};
        return int(Qt::AlignRight | Qt::AlignVCenter);
    }
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    const bool edit = role == Qt::EditRole;
    switch (index.column()) {
    case NameColumn:
        return seg.name;
    case StartColumn:
        return edit ? QVariant(seg.startS) : QVariant(QString::number(seg.startS, 'f', 2));
    case EndColumn:
        return edit ? QVariant(seg.endS) : QVariant(QString::number(seg.endS, 'f', 2));
    case KRangeColumn:
        if (!sr || sr->firstPoint < 0 || !m_result)
            return QString();
        return QStringLiteral("%1–%2")
            .arg(m_result->points[std::size_t(sr->firstPoint)].k)
            .arg(m_result->points[std::size_t(sr->lastPoint)].k);
    case ModelColumn:
        return segmentModelName(seg.model);
    case NColumn:
        return sr ? QVariant(sr->n) : QVariant(QString());
    case QColumn:
        if (edit)
            return seg.q ? processNoiseText(*seg.q, seg.model) : QString();
        if (seg.model == SegmentModel::Excluded)
            return QString();
        if (seg.q)
            return processNoiseText(*seg.q, seg.model);
        return sr ? processNoiseText(sr->q, seg.model) + QStringLiteral(" (data)") : QStringLiteral("(data)");
    case RColumn:
        if (edit)
            return seg.r ? measurementNoiseText(*seg.r) : QString();
        if (seg.model == SegmentModel::Excluded)
            return QString();
        if (seg.r)
            return measurementNoiseText(*seg.r);
        return sr ? measurementNoiseText(sr->r) + QStringLiteral(" (data)") : QStringLiteral("(data)");
    default:
        return {};
    }
}

QVariant SegmentsModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return section + 1;
    switch (section) {
    case NameColumn:
        return tr("Name");
    case StartColumn:
        return tr("Start [s]");
    case EndColumn:
        return tr("End [s]");
    case KRangeColumn:
        return tr("k");
    case ModelColumn:
        return tr("Model");
    case NColumn:
        return tr("n");
    case QColumn:
        return tr("q");
    case RColumn:
        return tr("r [m²]");
    default:
        return {};
    }
}

Qt::ItemFlags SegmentsModel::flags(const QModelIndex &index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemNeverHasChildren;
    switch (index.column()) {
    case KRangeColumn:
    case NColumn:
        return f;
    default:
        return f | Qt::ItemIsEditable;
    }
}

bool SegmentsModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (role != Qt::EditRole
        || !checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return false;
    Segment seg = m_segments[std::size_t(index.row())];
    bool ok = true;
    switch (index.column()) {
    case NameColumn: {
        const QString name = value.toString().trimmed();
        if (name.isEmpty())
            return false;
        seg.name = name;
        break;
    }
    case StartColumn:
        seg.startS = value.toDouble(&ok);
        if (!ok || !std::isfinite(seg.startS) || seg.startS > seg.endS)
            return false;
        break;
    case EndColumn:
        seg.endS = value.toDouble(&ok);
        if (!ok || !std::isfinite(seg.endS) || seg.endS < seg.startS)
            return false;
        break;
    case ModelColumn: {
        const auto model = parseSegmentModel(value.toString());
        if (!model)
            return false;
        seg.model = *model;
        break;
    }
    case QColumn: {
        const auto values = parseNoiseText(value.toString());
        if (!values || values->size() == 1)
            return false;
        if (values->empty()) {
            seg.q.reset();
        } else {
            ProcessNoise q = seg.q.value_or(ProcessNoise {});
            q.qx = (*values)[0];
            q.qy = (*values)[1];
            if (values->size() == 3)
                q.third = (*values)[2];
            seg.q = q;
        }
        break;
    }
    case RColumn: {
        const auto values = parseNoiseText(value.toString());
        if (!values || values->size() == 1 || values->size() == 3)
            return false;
        if (values->empty())
            seg.r.reset();
        else
            seg.r = MeasurementNoise { (*values)[0], (*values)[1] };
        break;
    }
    default:
        return false;
    }
    if (seg == m_segments[std::size_t(index.row())])
        return true;
    if (m_editHandler)
        return m_editHandler(index.row(), seg);
    m_segments[std::size_t(index.row())] = seg;
    emit dataChanged(this->index(index.row(), 0), this->index(index.row(), ColumnCount - 1));
    return true;
}

} // namespace skytrace
