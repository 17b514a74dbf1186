#include "dialogs/simulaterfdialog.h"

#include "document/document.h"
#include "document/valuecommands.h"
#include "io/trackreader.h"
#include "plots/qcpinclude.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

namespace skytrace {

namespace {

enum LayoutChoice
{
    SquareLayout = 0,
    ProjectSensors = 1
};

} // namespace

SimulateRfDialog::SimulateRfDialog(Document *document, QWidget *parent)
    : QDialog(parent)
    , m_document(document)
    , m_layout(new QComboBox(this))
    , m_side(new QDoubleSpinBox(this))
    , m_seed(new QSpinBox(this))
    , m_glitchRate(new QDoubleSpinBox(this))
    , m_timingSigma(new QDoubleSpinBox(this))
    , m_rate(new QDoubleSpinBox(this))
    , m_sensorTable(new QTableWidget(this))
    , m_map(new QCustomPlot(this))
    , m_output(new QLabel(this))
{
    setWindowTitle(tr("Simulate RF Estimates"));
    m_layout->setObjectName(QStringLiteral("layout"));
    m_layout->addItem(tr("Square around the flight"));
    m_layout->addItem(tr("The project's sensors"));
    const auto run = document->run();
    const bool haveSensors = run && run->experiment->sensors.size() >= 3;
    if (!haveSensors) // disable the second entry
        m_layout->setItemData(ProjectSensors, 0, Qt::UserRole - 1);
    m_side->setObjectName(QStringLiteral("side"));
    m_side->setRange(10.0, 100000.0);
    m_side->setDecimals(0);
    m_side->setSingleStep(50.0);
    m_side->setSuffix(tr(" m"));
    m_side->setValue(300.0);
    m_seed->setObjectName(QStringLiteral("seed"));
    m_seed->setRange(0, 999999);
    m_seed->setValue(1);
    m_glitchRate->setObjectName(QStringLiteral("glitchRate"));
    m_glitchRate->setRange(0.0, 1.0);
    m_glitchRate->setSingleStep(0.05);
    m_glitchRate->setValue(0.1);
    m_timingSigma->setObjectName(QStringLiteral("timingSigma"));
    m_timingSigma->setRange(0.0, 1000.0);
    m_timingSigma->setDecimals(1);
    m_timingSigma->setSuffix(tr(" ns"));
    m_timingSigma->setValue(15.0);
    m_rate->setObjectName(QStringLiteral("rate"));
    m_rate->setRange(0.1, 20.0);
    m_rate->setDecimals(1);
    m_rate->setSuffix(tr(" Hz"));
    m_rate->setValue(1.0);

    auto *form = new QFormLayout;
    auto *layoutRow = new QHBoxLayout;
    layoutRow->addWidget(m_layout, 1);
    layoutRow->addWidget(new QLabel(tr("side"), this));
    layoutRow->addWidget(m_side);
    form->addRow(tr("Sensor layout:"), layoutRow);
    form->addRow(tr("Seed:"), m_seed);
    form->addRow(tr("Glitch rate:"), m_glitchRate);
    form->addRow(tr("Timing σ per sensor:"), m_timingSigma);
    form->addRow(tr("Estimate rate:"), m_rate);

    m_sensorTable->setObjectName(QStringLiteral("sensorTable"));
    m_sensorTable->setColumnCount(3);
    m_sensorTable->setHorizontalHeaderLabels({ tr("Sensor"), tr("Latitude"), tr("Longitude") });
    m_sensorTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_sensorTable->verticalHeader()->hide();
    m_sensorTable->horizontalHeader()->setStretchLastSection(true);
    m_map->setObjectName(QStringLiteral("layoutMap"));
    m_map->setMinimumSize(320, 260);
    m_map->xAxis->setLabel(tr("east (m)"));
    m_map->yAxis->setLabel(tr("north (m)"));
    m_output->setWordWrap(true);
    m_output->setText(tr("Files are written to %1").arg(QDir::toNativeSeparators(outputDirectory())));

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Simulate"));
    buttons->button(QDialogButtonBox::Ok)->setEnabled(bool(run));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto *sensorsRow = new QHBoxLayout;
    sensorsRow->addWidget(m_sensorTable, 2);
    sensorsRow->addWidget(m_map, 3);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(sensorsRow, 1);
    layout->addWidget(m_output);
    layout->addWidget(buttons);

    connect(m_layout, &QComboBox::currentIndexChanged, this, &SimulateRfDialog::updateLayout);
    connect(m_side, &QDoubleSpinBox::valueChanged, this, &SimulateRfDialog::updateLayout);
    updateLayout();
    resize(760, 520);
}

sim::TruthRfSettings SimulateRfDialog::settings() const
{
    sim::TruthRfSettings s;
    s.seed = quint64(m_seed->value());
    s.glitchRate = m_glitchRate->value();
    s.timingSigmaNs = m_timingSigma->value();
    s.rateHz = m_rate->value();
    return s;
}

bool SimulateRfDialog::usesProjectSensors() const { return m_layout->currentIndex() == ProjectSensors; }

std::vector<Sensor> SimulateRfDialog::sensors() const
{
    const auto run = m_document->run();
    if (!run)
        return {};
    if (usesProjectSensors())
        return run->experiment->sensors;
    return sim::squareLayout(run->experiment->truth, m_side->value());
}

QString SimulateRfDialog::outputDirectory() const
{
    const QString project = m_document->filePath();
    if (!project.isEmpty())
        return QFileInfo(project).absolutePath();
    return sim::temporarySimulationFolder(); // copied beside the project when it is saved
}

void SimulateRfDialog::updateLayout()
{
    m_side->setEnabled(!usesProjectSensors());
    const std::vector<Sensor> list = sensors();
    m_sensorTable->setRowCount(int(list.size()));
    for (int i = 0; i < int(list.size()); ++i) {
        const Sensor &s = list[std::size_t(i)];
        m_sensorTable->setItem(i, 0, new QTableWidgetItem(s.name));
        m_sensorTable->setItem(i, 1, new QTableWidgetItem(QString::number(s.lat, 'f', 6)));
        m_sensorTable->setItem(i, 2, new QTableWidgetItem(QString::number(s.lon, 'f', 6)));
    }
    m_sensorTable->resizeColumnsToContents();

    // The flight (grey) and the sensors (black squares) in the experiment's frame.
    m_map->clearGraphs();
    m_map->clearPlottables();
    const auto run = m_document->run();
    if (!run || !run->data->frame)
        return;
    auto *flight = new QCPCurve(m_map->xAxis, m_map->yAxis);
    flight->setPen(QPen(QColor(0x80, 0x80, 0x80), 1.0));
    flight->setData(QVector<double>(run->data->truthX.begin(), run->data->truthX.end()),
        QVector<double>(run->data->truthY.begin(), run->data->truthY.end()));
    auto *sensorGraph = m_map->addGraph();
    sensorGraph->setLineStyle(QCPGraph::lsNone);
    sensorGraph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, Qt::black, Qt::black, 8));
    for (const Sensor &s : list) {
        const Eigen::Vector2d p = run->data->frame->toLocal(s.lat, s.lon);
        sensorGraph->addData(p.x(), p.y());
    }
    m_map->rescaleAxes();
    const double span = std::max(m_map->xAxis->range().size(), m_map->yAxis->range().size()) * 0.55 + 10.0;
    m_map->xAxis->setRange(m_map->xAxis->range().center(), 2.0 * span, Qt::AlignCenter);
    m_map->yAxis->setRange(m_map->yAxis->range().center(), 2.0 * span, Qt::AlignCenter);
    m_map->replot(QCustomPlot::rpQueuedReplot);
}

Status SimulateRfDialog::apply()
{
    const auto run = m_document->run();
    if (!run)
        return makeError(tr("open or import a flight first"));
    const std::vector<Sensor> sensorList = sensors();
    Expected<sim::SimulationResult> result
        = sim::simulateRfForTruth(run->experiment->truth, sensorList, settings());
    if (!result)
        return result.error();

    const QString stem = m_document->project().suggestedName();
    const sim::RfSimulationFiles files = sim::rfSimulationFiles(outputDirectory(), stem, true);
    if (Status written = sim::writeRfSimulation(*result, files); !written)
        return written;

    // Read back as any input is read, so that the experiment is what saving and reopening gives.
    RfInputs inputs;
    inputs.estimates.path = files.estimates;
    Expected<Track> estimates = readTrack(
        files.estimates, InputRole::Estimates, readOptionsFor(inputs.estimates), &inputs.estimatesReport);
    if (!estimates)
        return estimates.error();
    inputs.estimatesTrack = std::move(*estimates);
    if (usesProjectSensors()) {
        const Project &project = m_document->project();
        inputs.sensorsFile = project.sensorsFile;
        inputs.inlineSensors = project.inlineSensors;
        inputs.inlineSensorsExtra = project.inlineSensorsExtra;
        inputs.sensorsInline = project.sensorsInline;
        inputs.sensors = run->experiment->sensors;
        inputs.sensorsReport = run->experiment->sensorsReport;
    } else {
        inputs.sensorsFile.path = files.sensors;
        Expected<std::vector<Sensor>> sensorsRead
            = readSensors(files.sensors, readOptionsFor(inputs.sensorsFile), &inputs.sensorsReport);
        if (!sensorsRead)
            return sensorsRead.error();
        inputs.sensors = std::move(*sensorsRead);
    }

    // They must pair with the truth before they become an undo step.
    Project check = m_document->project();
    check.estimates = inputs.estimates;
    check.sensorsFile = inputs.sensorsFile;
    check.inlineSensors = inputs.inlineSensors;
    check.inlineSensorsExtra = inputs.inlineSensorsExtra;
    check.sensorsInline = inputs.sensorsInline;
    Experiment experiment = *run->experiment;
    experiment.estimates = inputs.estimatesTrack;
    experiment.sensors = inputs.sensors;
    if (Expected<PreparedData> data = prepareData(experiment, check); !data)
        return data.error();

    m_document->undoStack()->push(new SetRfInputsCommand(m_document, std::move(inputs),
        tr("Simulate RF estimates (seed %1, %2 sensors)").arg(m_seed->value()).arg(sensorList.size())));
    return Ok {};
}

} // namespace skytrace
