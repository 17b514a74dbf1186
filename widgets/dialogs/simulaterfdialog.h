#pragma once

// SimulateRfDialog: "Simulate RF estimates…" for the open experiment (truth only, or any). The user
// picks the sensor layout (a square of a given side around the flight, or the project's own
// sensors), the seed, the glitch rate, the timing noise and the estimate rate; the sensors are
// listed and drawn over the flight. apply() simulates the RF network for the experiment's truth
// (sim::simulateRfForTruth: TDoA detections solved by multilateration), writes the estimates and
// sensors CSV next to the project (a temporary folder for an untitled one), reads them back as any
// input is read and pushes ONE undo step (SetRfInputsCommand) that installs them; undo removes them.
// On failure apply() returns the Error (naming the file) and changes nothing.

#include "project/project.h"
#include "sim/truthrfsimulation.h"
#include "util/expected.h"

#include <QDialog>

#include <vector>

class QComboBox;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QTableWidget;

namespace skytrace {

class Document;

class SimulateRfDialog : public QDialog
{
    Q_OBJECT

public:
    explicit SimulateRfDialog(Document *document, QWidget *parent = nullptr);

    sim::TruthRfSettings settings() const;
    // The sensors the simulation will use (empty when the layout cannot be made).
    std::vector<Sensor> sensors() const;
    bool usesProjectSensors() const;
    // Where the files go: the project's folder, or a temporary folder for an untitled project.
    QString outputDirectory() const;

    Status apply();

private:
    void updateLayout();

    Document *m_document;
    QComboBox *m_layout;
    QDoubleSpinBox *m_side;
    QSpinBox *m_seed;
    QDoubleSpinBox *m_glitchRate;
    QDoubleSpinBox *m_timingSigma;
    QDoubleSpinBox *m_rate;
    QTableWidget *m_sensorTable;
    QCustomPlot *m_map;
    QLabel *m_output;
};

} // namespace skytrace
