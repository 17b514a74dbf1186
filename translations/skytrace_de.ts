<?xml version='1.0' encoding='utf-8'?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>DisplayNames</name>
    <message>
        <source>exact</source>
        <translation>exakt</translation>
    </message>
    <message>
        <source>nearest</source>
        <translation>nächster</translation>
    </message>
    <message>
        <source>interpolate</source>
        <translation>interpoliert</translation>
    </message>
    <message>
        <source>continuous</source>
        <translation>kontinuierlich</translation>
    </message>
    <message>
        <source>discrete</source>
        <translation>diskret</translation>
    </message>
    <message>
        <source>excluded</source>
        <translation>ausgeschlossen</translation>
    </message>
</context>
<context>
    <name>Estimator</name>
    <message>
        <source>EKF raw</source>
        <translation>EKF roh</translation>
    </message>
    <message>
        <source>EKF clean</source>
        <translation>EKF bereinigt</translation>
    </message>
    <message>
        <source>EKF gated</source>
        <translation>EKF mit Gating</translation>
    </message>
    <message>
        <source>RTS raw</source>
        <translation>RTS roh</translation>
    </message>
    <message>
        <source>RTS clean</source>
        <translation>RTS bereinigt</translation>
    </message>
    <message>
        <source>IMM raw</source>
        <translation>IMM roh</translation>
    </message>
    <message>
        <source>IMM clean</source>
        <translation>IMM bereinigt</translation>
    </message>
</context>
<context>
    <name>Figures</name>
    <message>
        <source>Trajectory</source>
        <translation>Trajektorie</translation>
    </message>
    <message>
        <source>Speed and segments</source>
        <translation>Geschwindigkeit und Segmente</translation>
    </message>
    <message>
        <source>Error CDF</source>
        <translation>Fehler-CDF</translation>
    </message>
    <message>
        <source>Segment grid</source>
        <translation>Segmentraster</translation>
    </message>
    <message>
        <source>NIS per segment</source>
        <translation>NIS je Segment</translation>
    </message>
</context>
<context>
    <name>HelpDialogs</name>
    <message>
        <source>&lt;h3&gt;Application&lt;/h3&gt;</source>
        <translation>&lt;h3&gt;Programm&lt;/h3&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Timeline&lt;/h3&gt;</source>
        <translation>&lt;h3&gt;Zeitleiste&lt;/h3&gt;</translation>
    </message>
    <message>
        <source>Click</source>
        <translation>Klick</translation>
    </message>
    <message>
        <source>Select the segment and the nearest point</source>
        <translation>Segment und nächsten Punkt wählen</translation>
    </message>
    <message>
        <source>Double-click, S</source>
        <translation>Doppelklick, S</translation>
    </message>
    <message>
        <source>Split the segment at the pointer</source>
        <translation>Das Segment am Mauszeiger teilen</translation>
    </message>
    <message>
        <source>Drag a boundary</source>
        <translation>Grenze ziehen</translation>
    </message>
    <message>
        <source>Move it</source>
        <translation>Verschieben</translation>
    </message>
    <message>
        <source>Drag</source>
        <translation>Ziehen</translation>
    </message>
    <message>
        <source>Select a time span</source>
        <translation>Zeitspanne wählen</translation>
    </message>
    <message>
        <source>Right-click</source>
        <translation>Rechtsklick</translation>
    </message>
    <message>
        <source>Model, exclude, split, merge, delete, renumber</source>
        <translation>Modell, ausschließen, teilen, zusammenführen, löschen, neu nummerieren</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Plots (trajectory, timeline, CDF)&lt;/h3&gt;</source>
        <translation>&lt;h3&gt;Diagramme (Trajektorie, Zeitleiste, CDF)&lt;/h3&gt;</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>Mausrad</translation>
    </message>
    <message>
        <source>Zoom (the timeline along time, the CDF along the error)</source>
        <translation>Zoomen (die Zeitleiste entlang der Zeit, die CDF entlang des Fehlers)</translation>
    </message>
    <message>
        <source>Ctrl+drag</source>
        <translation>Strg+Ziehen</translation>
    </message>
    <message>
        <source>Zoom to a box</source>
        <translation>Auf ein Rechteck zoomen</translation>
    </message>
    <message>
        <source>Drag, Shift+drag on the timeline</source>
        <translation>Ziehen, Umschalt+Ziehen in der Zeitleiste</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>Verschieben</translation>
    </message>
    <message>
        <source>Home, double-click on empty space</source>
        <translation>Pos1, Doppelklick auf leere Fläche</translation>
    </message>
    <message>
        <source>Show everything</source>
        <translation>Alles zeigen</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Fields and tables&lt;/h3&gt;</source>
        <translation>&lt;h3&gt;Felder und Tabellen&lt;/h3&gt;</translation>
    </message>
    <message>
        <source>Enter, Tab</source>
        <translation>Eingabe, Tab</translation>
    </message>
    <message>
        <source>Commit the field (one undo step)</source>
        <translation>Feld übernehmen (ein Rückgängig-Schritt)</translation>
    </message>
    <message>
        <source>Escape</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>Discard the typing and leave the field</source>
        <translation>Eingabe verwerfen und Feld verlassen</translation>
    </message>
    <message>
        <source>F2, double-click</source>
        <translation>F2, Doppelklick</translation>
    </message>
    <message>
        <source>Edit a segment's cell</source>
        <translation>Eine Zelle des Segments bearbeiten</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Delete the selected segment</source>
        <translation>Das gewählte Segment löschen</translation>
    </message>
    <message>
        <source>Escape (Segments table)</source>
        <translation>Esc (Segmenttabelle)</translation>
    </message>
    <message>
        <source>Clear the selection</source>
        <translation>Auswahl aufheben</translation>
    </message>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>About Skytrace</source>
        <translation>Über Skytrace</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Skytrace %1&lt;/h3&gt;&lt;p&gt;A workbench for passive-RF UAV localization experiments: truth against RF estimates in a local metric frame, cleaning, a per-segment EKF and the figures and tables of a paper.&lt;/p&gt;&lt;p&gt;If it helps your research, cite U. Bhattacherjee et al., &lt;i&gt;Experimental Study of Outdoor UAV Localization and Tracking using Passive RF Sensing&lt;/i&gt;, and "Skytrace: a workbench for passive-RF UAV localization experiments, version %1".&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Skytrace %1&lt;/h3&gt;&lt;p&gt;Eine Werkbank für Experimente zur passiven RF-Ortung von UAVs: Referenz gegen RF-Schätzungen in einem lokalen metrischen System, Bereinigung, ein EKF je Segment und die Abbildungen und Tabellen einer Veröffentlichung.&lt;/p&gt;&lt;p&gt;Wenn es Ihrer Forschung hilft, zitieren Sie U. Bhattacherjee et al., &lt;i&gt;Experimental Study of Outdoor UAV Localization and Tracking using Passive RF Sensing&lt;/i&gt;, und „Skytrace: a workbench for passive-RF UAV localization experiments, version %1“.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>MergeSegmentsCommand</name>
    <message>
        <source>Merge %1 with %2</source>
        <translation>%1 mit %2 zusammenführen</translation>
    </message>
</context>
<context>
    <name>MotionModel</name>
    <message>
        <source>Constant velocity (CV)</source>
        <translation>Konstante Geschwindigkeit (CV)</translation>
    </message>
    <message>
        <source>Constant acceleration (CA)</source>
        <translation>Konstante Beschleunigung (CA)</translation>
    </message>
    <message>
        <source>Coordinated turn (CT)</source>
        <translation>Koordinierte Kurve (CT)</translation>
    </message>
    <message>
        <source>q ω</source>
        <translation>q ω</translation>
    </message>
    <message>
        <source>Exclude</source>
        <translation>Ausschließen</translation>
    </message>
    <message>
        <source>Singer acceleration (Singer)</source>
        <translation>Singer-Beschleunigung (Singer)</translation>
    </message>
    <message>
        <source>τ (manoeuvre time)</source>
        <translation>τ (Manöverzeit)</translation>
    </message>
</context>
<context>
    <name>MoveBoundaryCommand</name>
    <message>
        <source>Move start of %1</source>
        <translation>Anfang von %1 verschieben</translation>
    </message>
</context>
<context>
    <name>Panels</name>
    <message>
        <source>Segments</source>
        <translation>Segmente</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Statistik</translation>
    </message>
    <message>
        <source>Strategies</source>
        <translation>Strategien</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Point</source>
        <translation>Punkt</translation>
    </message>
    <message>
        <source>Glitches</source>
        <translation>Ausreißer</translation>
    </message>
</context>
<context>
    <name>ParametersPanel</name>
    <message>
        <source>%1
Valid range: %2 to %3%4</source>
        <translation>%1
Gültiger Bereich: %2 bis %3%4</translation>
    </message>
    <message>
        <source>%1 clean points, %2 needed to fit %3 values</source>
        <translation>%1 bereinigte Punkte, %2 nötig, um %3 Werte anzupassen</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message numerus="yes">
        <source>%n more</source>
        <translation><numerusform>%n weiteres</numerusform><numerusform>%n weitere</numerusform></translation>
    </message>
</context>
<context>
    <name>PointToolTip</name>
    <message>
        <source>no segment</source>
        <translation>kein Segment</translation>
    </message>
    <message>
        <source>RF error</source>
        <translation>RF-Fehler</translation>
    </message>
    <message>
        <source>RF error (glitch)</source>
        <translation>RF-Fehler (Ausreißer)</translation>
    </message>
    <message>
        <source>NIS gate</source>
        <translation>NIS-Tor</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>verworfen</translation>
    </message>
    <message>
        <source>points (clean)</source>
        <translation>Punkte (bereinigt)</translation>
    </message>
    <message>
        <source>speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>RF mean error (clean)</source>
        <translation>mittlerer RF-Fehler (bereinigt)</translation>
    </message>
    <message>
        <source>EKF mean error (clean)</source>
        <translation>mittlerer EKF-Fehler (bereinigt)</translation>
    </message>
    <message>
        <source>filter</source>
        <translation>Filter</translation>
    </message>
    <message>
        <source>lost track</source>
        <translation>Spur verloren</translation>
    </message>
    <message>
        <source>inconsistent (NIS)</source>
        <translation>inkonsistent (NIS)</translation>
    </message>
    <message>
        <source>outliers (raw run)</source>
        <translation>Ausreißer (Rohlauf)</translation>
    </message>
    <message>
        <source>RF σ (from the file)</source>
        <translation>RF-σ (aus der Datei)</translation>
    </message>
    <message>
        <source>valid sensors</source>
        <translation>gültige Sensoren</translation>
    </message>
    <message>
        <source>sensors</source>
        <translation>Sensoren</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Truth (UAV GPS)</source>
        <translation>Referenz (UAV-GPS)</translation>
    </message>
    <message>
        <source>RF estimates</source>
        <translation>RF-Schätzungen</translation>
    </message>
    <message>
        <source>Sensors</source>
        <translation>Sensoren</translation>
    </message>
    <message>
        <source>%1 — required</source>
        <translation>%1 — erforderlich</translation>
    </message>
    <message>
        <source>%1 — optional</source>
        <translation>%1 — optional</translation>
    </message>
    <message>
        <source>Tracks (%1)</source>
        <translation>Tracks (%1)</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>Alle Dateien (*)</translation>
    </message>
    <message>
        <source>%1 of %2 rows invalid (%3 %, more than the %4 % allowed)</source>
        <translation>%1 von %2 Zeilen ungültig (%3 %, mehr als die erlaubten %4 %)</translation>
    </message>
    <message>
        <source>%1 rows, %2 kept</source>
        <translation>%1 Zeilen, %2 behalten</translation>
    </message>
    <message>
        <source>%1 invalid (%2 %, max %3 %)</source>
        <translation>%1 ungültig (%2 %, max. %3 %)</translation>
    </message>
    <message>
        <source>%1 rows without GPS fix dropped</source>
        <translation>%1 Zeilen ohne GPS-Fix verworfen</translation>
    </message>
    <message>
        <source>start %1 UTC</source>
        <translation>Beginn %1 UTC</translation>
    </message>
    <message>
        <source>span %1 s</source>
        <translation>Dauer %1 s</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>preset %1</source>
        <translation>Vorlage %1</translation>
    </message>
    <message>
        <source>time base/format %1</source>
        <translation>Zeitbasis/-format %1</translation>
    </message>
    <message>
        <source>local times in %1</source>
        <translation>Ortszeiten in %1</translation>
    </message>
    <message>
        <source>%1 and %2 do not overlap in time; they would after shifting the estimates by %3 h: set the clock offset to %4 s</source>
        <translation>%1 und %2 überschneiden sich zeitlich nicht; sie täten es, wenn die Schätzungen um %3 h verschoben würden: den Uhrenversatz auf %4 s setzen</translation>
    </message>
    <message>
        <source>%1 and %2 do not overlap in time; they would after shifting the truth by %3 h: its times were read in %4; set its time zone to %5</source>
        <translation>%1 und %2 überschneiden sich zeitlich nicht; sie täten es, wenn die Wahrheit um %3 h verschoben würde: ihre Zeiten wurden in %4 gelesen; ihre Zeitzone auf %5 setzen</translation>
    </message>
    <message>
        <source>%1 and %2 do not overlap in time; they would after shifting the estimates by %3 h: their times were read in %4; set their time zone to %5</source>
        <translation>%1 und %2 überschneiden sich zeitlich nicht; sie täten es, wenn die Schätzungen um %3 h verschoben würden: ihre Zeiten wurden in %4 gelesen; ihre Zeitzone auf %5 setzen</translation>
    </message>
    <message>
        <source>the estimates (%1 – %2 UTC) do not overlap the truth (%3 – %4 UTC) in time; check the time zone or the files</source>
        <translation>die Schätzungen (%1 – %2 UTC) überschneiden sich zeitlich nicht mit der Wahrheit (%3 – %4 UTC); Zeitzone oder Dateien prüfen</translation>
    </message>
</context>
<context>
    <name>Readers</name>
    <message>
        <source>CSV / TSV text</source>
        <translation>CSV-/TSV-Text</translation>
    </message>
    <message>
        <source>GPX</source>
        <translation>GPX</translation>
    </message>
    <message>
        <source>KML (gx:Track, timed placemarks)</source>
        <translation>KML (gx:Track, Ortsmarken mit Zeit)</translation>
    </message>
    <message>
        <source>GeoJSON</source>
        <translation>GeoJSON</translation>
    </message>
    <message>
        <source>GeoPackage</source>
        <translation>GeoPackage</translation>
    </message>
    <message>
        <source>Shapefile</source>
        <translation>Shapefile</translation>
    </message>
    <message>
        <source>PX4 ULog flight log</source>
        <translation>PX4-ULog-Fluglog</translation>
    </message>
    <message>
        <source>ArduPilot DataFlash log</source>
        <translation>ArduPilot-DataFlash-Log</translation>
    </message>
    <message>
        <source>MAVLink telemetry log</source>
        <translation>MAVLink-Telemetrielog</translation>
    </message>
</context>
<context>
    <name>RemoveSegmentCommand</name>
    <message>
        <source>Delete %1</source>
        <translation>%1 löschen</translation>
    </message>
</context>
<context>
    <name>RenumberSegmentsCommand</name>
    <message>
        <source>Renumber segments</source>
        <translation>Segmente neu nummerieren</translation>
    </message>
</context>
<context>
    <name>SetAlignmentCommand</name>
    <message>
        <source>Change alignment</source>
        <translation>Zeitzuordnung ändern</translation>
    </message>
</context>
<context>
    <name>SetBasemapCommand</name>
    <message>
        <source>Set basemap</source>
        <translation>Hintergrundkarte setzen</translation>
    </message>
    <message>
        <source>Remove basemap</source>
        <translation>Hintergrundkarte entfernen</translation>
    </message>
</context>
<context>
    <name>SetInputPathsCommand</name>
    <message>
        <source>Copy simulated inputs beside the project</source>
        <translation>Simulierte Eingaben neben das Projekt kopieren</translation>
    </message>
</context>
<context>
    <name>SetMaxErrorCommand</name>
    <message>
        <source>Change max error</source>
        <translation>Max. Fehler ändern</translation>
    </message>
</context>
<context>
    <name>SpanEdits</name>
    <message>
        <source>Split at %1 s and %2 s</source>
        <translation>Teilen bei %1 s und %2 s</translation>
    </message>
    <message>
        <source>Set %1 to %2 s to %3</source>
        <translation>%1 bis %2 s auf %3 setzen</translation>
    </message>
    <message>
        <source>Set %1 to %2</source>
        <translation>%1 auf %2 setzen</translation>
    </message>
</context>
<context>
    <name>SplitSegmentCommand</name>
    <message>
        <source>Split %1 at %2 s</source>
        <translation>%1 bei %2 s teilen</translation>
    </message>
</context>
<context>
    <name>Strategy</name>
    <message>
        <source>Paper: manual segments, oracle cleaning</source>
        <translation>Artikel: manuelle Segmente, Orakel-Bereinigung</translation>
    </message>
    <message>
        <source>segments, q, r, glitches</source>
        <translation>Segmente, q, r, Ausreißer</translation>
    </message>
    <message>
        <source>Manual segments, NIS gating</source>
        <translation>Manuelle Segmente, NIS-Gating</translation>
    </message>
    <message>
        <source>segments, q, r</source>
        <translation>Segmente, q, r</translation>
    </message>
    <message>
        <source>IMM, no segments, oracle cleaning</source>
        <translation>IMM, ohne Segmente, Orakel-Bereinigung</translation>
    </message>
    <message>
        <source>r, glitches</source>
        <translation>r, Ausreißer</translation>
    </message>
    <message>
        <source>Segments from the truth, oracle cleaning</source>
        <translation>Segmente aus der Wahrheit, Orakel-Bereinigung</translation>
    </message>
    <message>
        <source>Segments from the RF estimates, NIS gating</source>
        <translation>Segmente aus den RF-Schätzungen, NIS-Gating</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <source>Manual segments, RTS smoother</source>
        <translation>Manuelle Segmente, RTS-Glätter</translation>
    </message>
    <message>
        <source>Manual segments, q tuned against the truth</source>
        <translation>Manuelle Segmente, q gegen die Wahrheit abgestimmt</translation>
    </message>
    <message>
        <source>Online IMM: NIS gating, adaptive R, no truth</source>
        <translation>Online-IMM: NIS-Tor, adaptives R, ohne Wahrheit</translation>
    </message>
</context>
<context>
    <name>skytrace::Actions</name>
    <message>
        <source>&amp;Import Data…</source>
        <translation>Daten &amp;importieren…</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open &amp;Demo</source>
        <translation>&amp;Demo öffnen</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <source>&amp;Export Figures and Tables…</source>
        <translation>Abbildungen und Tabellen &amp;exportieren…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>Simulate RF &amp;Estimates…</source>
        <translation>RF-Schätzungen &amp;simulieren…</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <source>&amp;About Skytrace</source>
        <translation>&amp;Über Skytrace</translation>
    </message>
    <message>
        <source>Segment &amp;Automatically…</source>
        <translation>&amp;Automatisch segmentieren…</translation>
    </message>
</context>
<context>
    <name>skytrace::AutoSegmentDialog</name>
    <message>
        <source>Segment Automatically</source>
        <translation>Automatisch segmentieren</translation>
    </message>
    <message>
        <source>Multiplier of the BIC-like penalty per segment: larger values give fewer segments</source>
        <translation>Faktor der BIC-artigen Strafe je Segment: größere Werte ergeben weniger Segmente</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation>Beginn (s)</translation>
    </message>
    <message>
        <source>End (s)</source>
        <translation>Ende (s)</translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation>Dauer (s)</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>Penalty</source>
        <translation>Strafe</translation>
    </message>
    <message>
        <source>Minimum duration</source>
        <translation>Mindestdauer</translation>
    </message>
    <message>
        <source>Apply Segmentation</source>
        <translation>Segmentierung übernehmen</translation>
    </message>
    <message>
        <source>Open an experiment first.</source>
        <translation>Öffnen Sie zuerst ein Experiment.</translation>
    </message>
    <message numerus="yes">
        <source>%n segment(s), %1 of them excluded. EKF clean mean error: %2 m with this segmentation, %3 m with the current one.</source>
        <translation><numerusform>%n Segment, davon %1 ausgeschlossen. Mittlerer EKF-Fehler (bereinigt): %2 m mit dieser Segmentierung, %3 m mit der aktuellen.</numerusform><numerusform>%n Segmente, davon %1 ausgeschlossen. Mittlerer EKF-Fehler (bereinigt): %2 m mit dieser Segmentierung, %3 m mit der aktuellen.</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>Segment automatically (%n segment(s))</source>
        <translation><numerusform>Automatisch segmentieren (%n Segment)</numerusform><numerusform>Automatisch segmentieren (%n Segmente)</numerusform></translation>
    </message>
    <message>
        <source>Truth track (the UAV's GPS log)</source>
        <translation>Wahrheit (das GPS-Protokoll des UAV)</translation>
    </message>
    <message>
        <source>RF estimates only (no truth: the field case)</source>
        <translation>Nur RF-Schätzungen (ohne Wahrheit: der Feldeinsatz)</translation>
    </message>
    <message>
        <source>What the segmentation reads: the 10 Hz truth, or only the RF estimates through the IMM's mode probabilities</source>
        <translation>Was die Segmentierung liest: die 10-Hz-Wahrheit oder nur die RF-Schätzungen über die Modus-Wahrscheinlichkeiten des IMM</translation>
    </message>
    <message>
        <source>Another mode takes over only when its smoothed probability leads the current mode's by this much: larger values give fewer segments</source>
        <translation>Ein anderer Modus übernimmt erst, wenn seine geglättete Wahrscheinlichkeit die des aktuellen um so viel übertrifft: größere Werte ergeben weniger Segmente</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>Hysteresis</source>
        <translation>Hysterese</translation>
    </message>
    <message>
        <source>Smoothing</source>
        <translation>Glättung</translation>
    </message>
    <message numerus="yes">
        <source> %n estimate(s) screened out as glitches; R estimated at (%1 m)². Against the truth-based proposal: %2 % of its boundaries within 3 s, the same model %3 % of the time.</source>
        <translation><numerusform> %n Schätzung als Ausreißer aussortiert; R geschätzt zu (%1 m)². Gegenüber dem Vorschlag aus der Wahrheit: %2 % seiner Grenzen innerhalb von 3 s, dasselbe Modell während %3 % der Zeit.</numerusform><numerusform> %n Schätzungen als Ausreißer aussortiert; R geschätzt zu (%1 m)². Gegenüber dem Vorschlag aus der Wahrheit: %2 % seiner Grenzen innerhalb von 3 s, dasselbe Modell während %3 % der Zeit.</numerusform></translation>
    </message>
    <message>
        <source>Width of the moving average over the mode probabilities</source>
        <translation>Breite des gleitenden Mittels über die Modus-Wahrscheinlichkeiten</translation>
    </message>
    <message>
        <source>Proposing segments…</source>
        <translation>Segmente werden vorgeschlagen …</translation>
    </message>
    <message>
        <source>No proposed segment is shorter (gaps in the truth excepted); raised where the RF estimates are too sparse for a segment to be tuned</source>
        <translation>Kein vorgeschlagenes Segment ist kürzer (Lücken der Referenz ausgenommen); erhöht, wo die RF-Schätzungen für die Abstimmung eines Segments zu spärlich sind</translation>
    </message>
    <message>
        <source> Minimum duration %1 s, not %2 s: the time in which the RF estimates give %3, the fewest a segment is tuned on.</source>
        <translation> Mindestdauer %1 s statt %2 s: die Zeit, in der die RF-Schätzungen %3 liefern, die wenigsten, auf denen ein Segment abgestimmt wird.</translation>
    </message>
</context>
<context>
    <name>skytrace::Autosaver</name>
    <message>
        <source>cannot create the autosave folder</source>
        <translation>der Ordner für automatische Sicherungen kann nicht angelegt werden</translation>
    </message>
</context>
<context>
    <name>skytrace::CdfView</name>
    <message>
        <source>Logarithmic error axis</source>
        <translation>Logarithmische Fehlerachse</translation>
    </message>
    <message>
        <source>No RF estimate could be paired with the truth: no error CDF.</source>
        <translation>Keine RF-Schätzung ließ sich der Referenz zuordnen: keine Fehler-CDF.</translation>
    </message>
    <message>
        <source>No RF estimates in this experiment (truth only).
Import estimates, or use Tools ▸ Simulate RF Estimates…, to see the error CDFs.</source>
        <translation>Dieses Experiment enthält keine RF-Schätzungen (nur Referenz).
Importieren Sie Schätzungen oder verwenden Sie Werkzeuge ▸ RF-Schätzungen simulieren…, um die Fehler-CDFs zu sehen.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Error %1 m&lt;/b&gt;&lt;table&gt;</source>
        <translation>&lt;b&gt;Fehler %1 m&lt;/b&gt;&lt;table&gt;</translation>
    </message>
    <message>
        <source>Wheel or Ctrl+drag: zoom the error axis · drag: pan · Home or double-click: the clean region up to 1.5 × the max error (zoom out for the rest)</source>
        <translation>Mausrad oder Strg+Ziehen: Fehlerachse zoomen · Ziehen: verschieben · Pos1 oder Doppelklick: der bereinigte Bereich bis 1,5 × max. Fehler (für den Rest herauszoomen)</translation>
    </message>
</context>
<context>
    <name>skytrace::DistanceMeasure</name>
    <message>
        <source>%1 m (Δx %2 m, Δy %3 m)</source>
        <translation>%1 m (Δx %2 m, Δy %3 m)</translation>
    </message>
</context>
<context>
    <name>skytrace::Document</name>
    <message>
        <source>the project has no file name yet; use Save As</source>
        <translation>das Projekt hat noch keinen Dateinamen; bitte „Speichern unter“ verwenden</translation>
    </message>
    <message>
        <source>cannot create the folder for the simulated inputs</source>
        <translation>der Ordner für die simulierten Eingaben kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>cannot copy %1 beside the project</source>
        <translation>%1 kann nicht neben das Projekt kopiert werden</translation>
    </message>
    <message>
        <source>Whole flight as S1</source>
        <translation>Ganzer Flug als S1</translation>
    </message>
</context>
<context>
    <name>skytrace::ExportDialog</name>
    <message>
        <source>Export Figures and Tables</source>
        <translation>Abbildungen und Tabellen exportieren</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Abbildungen</translation>
    </message>
    <message>
        <source>Formats</source>
        <translation>Formate</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>Benutzerdefiniert</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source> in</source>
        <translation> in</translation>
    </message>
    <message>
        <source>Width × height</source>
        <translation>Breite × Höhe</translation>
    </message>
    <message>
        <source> dpi</source>
        <translation> dpi</translation>
    </message>
    <message>
        <source>PNG resolution</source>
        <translation>PNG-Auflösung</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Export to</source>
        <translation>Exportieren nach</translation>
    </message>
    <message>
        <source>Folder</source>
        <translation>Ordner</translation>
    </message>
    <message>
        <source>Also tables (CSV, Markdown, LaTeX), points.csv and tracks (GPX, KML, GeoJSON)</source>
        <translation>Auch Tabellen (CSV, Markdown, LaTeX), points.csv und Tracks (GPX, KML, GeoJSON)</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportieren</translation>
    </message>
    <message>
        <source>Nothing to export: open a project or the demo first.</source>
        <translation>Nichts zu exportieren: zuerst ein Projekt oder die Demo öffnen.</translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>Export fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>cannot create the folder</source>
        <translation>der Ordner kann nicht angelegt werden</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n file(s) to %1: %2</source>
        <translation><numerusform>%n Datei nach %1 geschrieben: %2</numerusform><numerusform>%n Dateien nach %1 geschrieben: %2</numerusform></translation>
    </message>
    <message>
        <source>Okabe–Ito (colour-blind safe)</source>
        <translation>Okabe–Ito (farbenblind-sicher)</translation>
    </message>
    <message>
        <source>Paper (CT red, CA green, CV yellow)</source>
        <translation>Wie im Paper (CT rot, CA grün, CV gelb)</translation>
    </message>
    <message>
        <source>The colours of the segment bands and panels in the figures. The paper's red and green look alike to many readers with a colour-vision deficiency.</source>
        <translation>Die Farben der Segmentbänder und -felder in den Abbildungen. Rot und Grün des Papers sehen für viele Leser mit Farbsehschwäche gleich aus.</translation>
    </message>
    <message>
        <source>Segment colours</source>
        <translation>Segmentfarben</translation>
    </message>
    <message>
        <source>Figures and tables are labelled in English, whatever the language of the workbench.</source>
        <translation>Abbildungen und Tabellen werden auf Englisch beschriftet, unabhängig von der Sprache der Oberfläche.</translation>
    </message>
    <message>
        <source>Nothing selected: choose at least one figure and format, or the tables.</source>
        <translation>Nichts ausgewählt: mindestens eine Abbildung und ein Format oder die Tabellen wählen.</translation>
    </message>
    <message numerus="yes">
        <source>and %n more</source>
        <translation><numerusform>und %n weitere</numerusform><numerusform>und %n weitere</numerusform></translation>
    </message>
    <message>
        <source>Replace files?</source>
        <translation>Dateien ersetzen?</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) in %1 would be replaced: %2.</source>
        <translation><numerusform>%n Datei in %1 würde ersetzt: %2.</numerusform><numerusform>%n Dateien in %1 würden ersetzt: %2.</numerusform></translation>
    </message>
    <message>
        <source>&amp;Replace</source>
        <translation>&amp;Ersetzen</translation>
    </message>
    <message>
        <source>Nothing exported: choose another folder or replace the files.</source>
        <translation>Nichts exportiert: einen anderen Ordner wählen oder die Dateien ersetzen.</translation>
    </message>
</context>
<context>
    <name>skytrace::ExportJob</name>
    <message>
        <source>nothing to export</source>
        <translation>nichts zu exportieren</translation>
    </message>
    <message>
        <source>cannot create the folder</source>
        <translation>der Ordner kann nicht angelegt werden</translation>
    </message>
</context>
<context>
    <name>skytrace::ExportProgress</name>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stop the export after the file being written; the files written stay</source>
        <translation>Den Export nach der gerade geschriebenen Datei beenden; geschriebene Dateien bleiben erhalten</translation>
    </message>
    <message>
        <source>Cancelling the export…</source>
        <translation>Export wird abgebrochen…</translation>
    </message>
    <message>
        <source>An export is still running: wait for it or cancel it</source>
        <translation>Ein Export läuft noch: abwarten oder abbrechen</translation>
    </message>
    <message>
        <source>Exporting to %1…</source>
        <translation>Export nach %1…</translation>
    </message>
    <message>
        <source>Exporting %1 of %2: %3</source>
        <translation>Export %1 von %2: %3</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n file(s) to %1</source>
        <translation><numerusform>%n Datei nach %1 exportiert</numerusform><numerusform>%n Dateien nach %1 exportiert</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>Export cancelled: %n file(s) written to %1</source>
        <translation><numerusform>Export abgebrochen: %n Datei nach %1 geschrieben</numerusform><numerusform>Export abgebrochen: %n Dateien nach %1 geschrieben</numerusform></translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>Export fehlgeschlagen: %1</translation>
    </message>
</context>
<context>
    <name>skytrace::GlitchesPanel</name>
    <message>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <source>t [s]</source>
        <translation>t [s]</translation>
    </message>
    <message>
        <source>RF error [m]</source>
        <translation>RF-Fehler [m]</translation>
    </message>
    <message>
        <source>NIS</source>
        <translation>NIS</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Grund</translation>
    </message>
    <message>
        <source>over %1 m</source>
        <translation>über %1 m</translation>
    </message>
    <message>
        <source>gated</source>
        <translation>verworfen</translation>
    </message>
    <message>
        <source>NIS outlier (raw run)</source>
        <translation>NIS-Ausreißer (Rohlauf)</translation>
    </message>
    <message numerus="yes">
        <source>%n point(s) over the max error, gated or NIS outliers</source>
        <translation><numerusform>%n Punkt über dem max. Fehler, verworfen oder NIS-Ausreißer</numerusform><numerusform>%n Punkte über dem max. Fehler, verworfen oder NIS-Ausreißer</numerusform></translation>
    </message>
</context>
<context>
    <name>skytrace::ImportDialog</name>
    <message>
        <source>Import Experiment</source>
        <translation>Experiment importieren</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Columns:</source>
        <translation>Spalten:</translation>
    </message>
    <message>
        <source>Choose a file.</source>
        <translation>Eine Datei wählen.</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1: Datei nicht gefunden</translation>
    </message>
    <message>
        <source>Format: %1 (read on import)</source>
        <translation>Format: %1 (wird beim Import gelesen)</translation>
    </message>
    <message>
        <source>Detected preset: %1 · time format: %2 · delimiter: %3</source>
        <translation>Erkannte Vorlage: %1 · Zeitformat: %2 · Trennzeichen: %3</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>auto: %1</source>
        <translation>automatisch: %1</translation>
    </message>
    <message>
        <source>max_bad_rows: the share of invalid rows that makes the file unusable</source>
        <translation>max_bad_rows: der Anteil ungültiger Zeilen, ab dem die Datei unbrauchbar ist</translation>
    </message>
    <message>
        <source>required</source>
        <translation>erforderlich</translation>
    </message>
    <message>
        <source>optional — leave empty for an experiment without %1</source>
        <translation>optional — leer lassen für ein Experiment ohne %1</translation>
    </message>
    <message>
        <source>Max. invalid rows:</source>
        <translation>Max. ungültige Zeilen:</translation>
    </message>
    <message>
        <source>No file: a truth-only experiment (simulate or add RF estimates later).</source>
        <translation>Keine Datei: ein Experiment nur mit Referenz (RF-Schätzungen später simulieren oder hinzufügen).</translation>
    </message>
    <message>
        <source>No file: the frame origin is the first truth fix.</source>
        <translation>Keine Datei: der Ursprung des Bezugssystems ist der erste Referenz-Fix.</translation>
    </message>
    <message>
        <source>the estimates are the truth file itself</source>
        <translation>die Schätzungen sind die Referenzdatei selbst</translation>
    </message>
    <message>
        <source>The RF estimates look like a GPS track (%1 Hz, sub-metre smooth): is this the flight log? RF estimates come at ~1 Hz with errors of metres.</source>
        <translation>Die RF-Schätzungen sehen wie eine GPS-Spur aus (%1 Hz, glatt im Submeterbereich): ist das das Flugprotokoll? RF-Schätzungen kommen mit ~1 Hz und Fehlern von Metern.</translation>
    </message>
    <message>
        <source>Cannot import yet — %1</source>
        <translation>Import noch nicht möglich — %1</translation>
    </message>
    <message>
        <source>Ready: a truth-only experiment.</source>
        <translation>Bereit: ein Experiment nur mit Referenz.</translation>
    </message>
    <message>
        <source>Ready to import.</source>
        <translation>Bereit zum Import.</translation>
    </message>
    <message>
        <source>not readable</source>
        <translation>nicht lesbar</translation>
    </message>
    <message>
        <source>timezone: the zone of local times without one of their own (UTC, an offset like -04:00 or a name like America/New_York); auto = the format's own (America/New_York for the AERPAW vehicle log), else UTC</source>
        <translation>timezone: die Zeitzone von Ortszeiten ohne eigene Zone (UTC, ein Versatz wie -04:00 oder ein Name wie America/New_York); auto = die des Formats (America/New_York für das AERPAW-Fahrzeugprotokoll), sonst UTC</translation>
    </message>
    <message>
        <source>Time zone:</source>
        <translation>Zeitzone:</translation>
    </message>
    <message>
        <source> · local times in %1</source>
        <translation> · Ortszeiten in %1</translation>
    </message>
    <message>
        <source> · no header: columns by position (0 = the first)</source>
        <translation> · keine Kopfzeile: Spalten nach Position (0 = die erste)</translation>
    </message>
    <message>
        <source>Set the truth's time zone to %1</source>
        <translation>Zeitzone der Wahrheit auf %1 setzen</translation>
    </message>
    <message>
        <source>Set the estimates' time zone to %1</source>
        <translation>Zeitzone der Schätzungen auf %1 setzen</translation>
    </message>
</context>
<context>
    <name>skytrace::InspectorPanel</name>
    <message>
        <source>Click a point in the trajectory or the timeline.</source>
        <translation>Einen Punkt in der Trajektorie oder der Zeitleiste anklicken.</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <source>time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>UTC</source>
        <translation>UTC</translation>
    </message>
    <message>
        <source>segment</source>
        <translation>Segment</translation>
    </message>
    <message>
        <source>truth</source>
        <translation>Referenz</translation>
    </message>
    <message>
        <source>RF</source>
        <translation>RF</translation>
    </message>
    <message>
        <source>RF error</source>
        <translation>RF-Fehler</translation>
    </message>
    <message>
        <source> (glitch)</source>
        <translation> (Ausreißer)</translation>
    </message>
    <message>
        <source>NIS raw / clean</source>
        <translation>NIS roh / bereinigt</translation>
    </message>
    <message>
        <source>NEES</source>
        <translation>NEES</translation>
    </message>
    <message>
        <source>gated</source>
        <translation>verworfen</translation>
    </message>
    <message>
        <source>yes: the gate rejected it</source>
        <translation>ja: vom Gate verworfen</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>IMM P(%1)</source>
        <translation>IMM P(%1)</translation>
    </message>
    <message>
        <source>%1 error</source>
        <translation>Fehler %1</translation>
    </message>
    <message>
        <source>unbounded (singular geometry)</source>
        <translation>unbeschränkt (singuläre Geometrie)</translation>
    </message>
    <message>
        <source> (over the limit of %1 m: cleaned away)</source>
        <translation> (über der Grenze von %1 m: aussortiert)</translation>
    </message>
    <message>
        <source>predicted σ</source>
        <translation>vorhergesagtes σ</translation>
    </message>
    <message>
        <source>RF σ (from the file)</source>
        <translation>RF-σ (aus der Datei)</translation>
    </message>
    <message>
        <source>valid sensors</source>
        <translation>gültige Sensoren</translation>
    </message>
    <message>
        <source>sensors</source>
        <translation>Sensoren</translation>
    </message>
</context>
<context>
    <name>skytrace::LoadProgress</name>
    <message>
        <source>Loading</source>
        <translation>Laden</translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation>%1 wird geladen…</translation>
    </message>
</context>
<context>
    <name>skytrace::LowerValueDelegate</name>
    <message>
        <source> ⚠ raw</source>
        <translation> ⚠ roh</translation>
    </message>
</context>
<context>
    <name>skytrace::MainWindow</name>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>Demo</source>
        <translation>Demo</translation>
    </message>
    <message>
        <source>The demo experiment is not installed.</source>
        <translation>Das Demo-Experiment ist nicht installiert.</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation>Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Open Project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>Speichern nicht möglich</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Save Project As</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>Save the changes to %1?</source>
        <translation>Änderungen an %1 speichern?</translation>
    </message>
    <message>
        <source>Cannot import</source>
        <translation>Import nicht möglich</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>Ungespeicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <source>Skytrace did not exit cleanly last time. Restore the unsaved changes of %1?</source>
        <translation>Skytrace wurde zuletzt nicht ordnungsgemäß beendet. Die ungespeicherten Änderungen an %1 wiederherstellen?</translation>
    </message>
    <message>
        <source>Cannot recover</source>
        <translation>Wiederherstellung nicht möglich</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>Simulate RF estimates</source>
        <translation>RF-Schätzungen simulieren</translation>
    </message>
    <message>
        <source>Open or import a flight first.</source>
        <translation>Öffnen oder importieren Sie zuerst einen Flug.</translation>
    </message>
    <message>
        <source>Cannot simulate RF estimates</source>
        <translation>RF-Schätzungen können nicht simuliert werden</translation>
    </message>
    <message>
        <source>Opened %1 as an untitled copy: Save asks where to keep it</source>
        <translation>%1 als unbenannte Kopie geöffnet: Speichern fragt nach dem Ablageort</translation>
    </message>
    <message>
        <source>Reset &amp;Layout</source>
        <translation>&amp;Layout zurücksetzen</translation>
    </message>
    <message>
        <source>&amp;Segments</source>
        <translation>&amp;Segmente</translation>
    </message>
    <message>
        <source>Segment automatically</source>
        <translation>Automatisch segmentieren</translation>
    </message>
    <message>
        <source>Autosave failed</source>
        <translation>Automatische Sicherung fehlgeschlagen</translation>
    </message>
    <message>
        <source>Your unsaved changes could not be backed up: %1. Save the project to another place.</source>
        <translation>Ihre ungespeicherten Änderungen konnten nicht gesichert werden: %1. Speichern Sie das Projekt an einem anderen Ort.</translation>
    </message>
    <message>
        <source>Autosave works again</source>
        <translation>Die automatische Sicherung funktioniert wieder</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
</context>
<context>
    <name>skytrace::MessageBar</name>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
</context>
<context>
    <name>skytrace::ParametersPanel</name>
    <message>
        <source>Segment</source>
        <translation>Segment</translation>
    </message>
    <message>
        <source>q from truth (default)</source>
        <translation>q aus der Referenz (Standard)</translation>
    </message>
    <message>
        <source>r from clean errors (default)</source>
        <translation>r aus bereinigten Fehlern (Standard)</translation>
    </message>
    <message>
        <source>Estimate from truth</source>
        <translation>Aus der Referenz schätzen</translation>
    </message>
    <message>
        <source>NIS gating (χ², p = 0.99)</source>
        <translation>NIS-Gating (χ², p = 0,99)</translation>
    </message>
    <message>
        <source>RTS smoother</source>
        <translation>RTS-Glätter</translation>
    </message>
    <message>
        <source>IMM over CV/CA/CT (whole flight)</source>
        <translation>IMM über CV/CA/CT (ganzer Flug)</translation>
    </message>
    <message>
        <source>q x</source>
        <translation>q x</translation>
    </message>
    <message>
        <source>q y</source>
        <translation>q y</translation>
    </message>
    <message>
        <source>r x</source>
        <translation>r x</translation>
    </message>
    <message>
        <source>r y</source>
        <translation>r y</translation>
    </message>
    <message>
        <source>Set q from the truth inside the segment and r from its clean RF errors (DESIGN §6) as explicit values</source>
        <translation>q aus der Referenz im Segment und r aus dessen bereinigten RF-Fehlern (DESIGN §6) als feste Werte setzen</translation>
    </message>
    <message>
        <source>Analysis</source>
        <translation>Analyse</translation>
    </message>
    <message>
        <source>RF errors above this are glitches: not in the clean set</source>
        <translation>RF-Fehler darüber sind Ausreißer: nicht in den bereinigten Daten</translation>
    </message>
    <message>
        <source>Added to every estimate time before pairing with the truth</source>
        <translation>Wird vor der Zuordnung zur Referenz zu jeder Schätzzeit addiert</translation>
    </message>
    <message>
        <source>Time offset</source>
        <translation>Zeitversatz</translation>
    </message>
    <message>
        <source>Pairing</source>
        <translation>Zuordnung</translation>
    </message>
    <message>
        <source>Process noise</source>
        <translation>Prozessrauschen</translation>
    </message>
    <message>
        <source>An interacting multiple model filter over the whole flight, without segmentation: its CDF curves and mode probabilities on the timeline</source>
        <translation>Ein Interacting-Multiple-Model-Filter über den ganzen Flug, ohne Segmentierung: seine Verteilungskurven und Modus-Wahrscheinlichkeiten in der Zeitleiste</translation>
    </message>
    <message>
        <source>Change noise convention</source>
        <translation>Rauschkonvention ändern</translation>
    </message>
    <message>
        <source>Enable gating</source>
        <translation>Gating einschalten</translation>
    </message>
    <message>
        <source>Disable gating</source>
        <translation>Gating ausschalten</translation>
    </message>
    <message>
        <source>Enable smoother</source>
        <translation>Glätter einschalten</translation>
    </message>
    <message>
        <source>Disable smoother</source>
        <translation>Glätter ausschalten</translation>
    </message>
    <message>
        <source>Enable IMM</source>
        <translation>IMM einschalten</translation>
    </message>
    <message>
        <source>Disable IMM</source>
        <translation>IMM ausschalten</translation>
    </message>
    <message>
        <source>Segment (select one)</source>
        <translation>Segment (eines auswählen)</translation>
    </message>
    <message>
        <source>Segment %1 · %2</source>
        <translation>Segment %1 · %2</translation>
    </message>
    <message>
        <source>Change %1 of %2</source>
        <translation>%1 von %2 ändern</translation>
    </message>
    <message>
        <source>q of %1 from data</source>
        <translation>q von %1 aus den Daten</translation>
    </message>
    <message>
        <source>r of %1 from data</source>
        <translation>r von %1 aus den Daten</translation>
    </message>
    <message>
        <source>Estimate %1 from truth</source>
        <translation>%1 aus der Referenz schätzen</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>Schätzen</translation>
    </message>
    <message>
        <source>Find the offset within ±5 s that minimises the (glitch-robust) pairing error and apply it</source>
        <translation>Den Versatz innerhalb von ±5 s suchen, der den Paarungsfehler minimiert, und übernehmen</translation>
    </message>
    <message>
        <source>No clear clock offset: %1</source>
        <translation>Kein eindeutiger Uhrenversatz: %1</translation>
    </message>
    <message>
        <source>Clock offset %1 s ± %2 s (95 % bootstrap interval %3 … %4 s), median pairing error %5 m: applied</source>
        <translation>Uhrenversatz %1 s ± %2 s (95-%-Bootstrap-Intervall %3 … %4 s), Median des Paarungsfehlers %5 m: übernommen</translation>
    </message>
    <message>
        <source>Process-noise intensity along x (east) of the segment's model</source>
        <translation>Prozessrauschintensität entlang x (Ost) des Segmentmodells</translation>
    </message>
    <message>
        <source>Process-noise intensity along y (north) of the segment's model</source>
        <translation>Prozessrauschintensität entlang y (Nord) des Segmentmodells</translation>
    </message>
    <message>
        <source>Measurement-noise variance of the RF estimates along x</source>
        <translation>Messrauschvarianz der RF-Schätzungen entlang x</translation>
    </message>
    <message>
        <source>Measurement-noise variance of the RF estimates along y</source>
        <translation>Messrauschvarianz der RF-Schätzungen entlang y</translation>
    </message>
    <message>
        <source>Tune this segment</source>
        <translation>Dieses Segment abstimmen</translation>
    </message>
    <message>
        <source>Tune all</source>
        <translation>Alle abstimmen</translation>
    </message>
    <message>
        <source>against the truth</source>
        <translation>gegen die Wahrheit</translation>
    </message>
    <message>
        <source>by RF innovations (no truth)</source>
        <translation>nach RF-Innovationen (ohne Wahrheit)</translation>
    </message>
    <message>
        <source>What tuning minimises: the EKF clean run's mean error against the truth, or the negative log-likelihood of its innovations (docs/tuning.md)</source>
        <translation>Was die Abstimmung minimiert: den mittleren Fehler des bereinigten EKF-Laufs gegen die Wahrheit oder die negative Log-Likelihood seiner Innovationen (docs/tuning.md)</translation>
    </message>
    <message>
        <source>Tune</source>
        <translation>Abstimmen</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>%1 was not tuned: %2</source>
        <translation>%1 wurde nicht abgestimmt: %2</translation>
    </message>
    <message>
        <source>No segment could be tuned</source>
        <translation>Kein Segment konnte abgestimmt werden</translation>
    </message>
    <message>
        <source>mean error</source>
        <translation>mittlerer Fehler</translation>
    </message>
    <message>
        <source>innovation −log-likelihood</source>
        <translation>negative Log-Likelihood der Innovationen</translation>
    </message>
    <message>
        <source>Tune %1</source>
        <translation>%1 abstimmen</translation>
    </message>
    <message>
        <source>Tuned %1: %2 %3 → %4 — Ctrl+Z to undo</source>
        <translation>%1 abgestimmt: %2 %3 → %4 — Strg+Z macht es rückgängig</translation>
    </message>
    <message>
        <source>Tune all segments</source>
        <translation>Alle Segmente abstimmen</translation>
    </message>
    <message numerus="yes">
        <source>Tuned %n segment(s): %1 summed over them %2 → %3 — Ctrl+Z to undo</source>
        <translation><numerusform>%n Segment abgestimmt: %1 %2 → %3 — Strg+Z macht es rückgängig</numerusform><numerusform>%n Segmente abgestimmt: %1 summiert %2 → %3 — Strg+Z macht es rückgängig</numerusform></translation>
    </message>
    <message>
        <source>Adaptive R (innovations)</source>
        <translation>Adaptives R (Innovationen)</translation>
    </message>
    <message>
        <source>Every segment filter re-estimates R from its last innovations (windowed covariance matching, docs/adaptive-r.md), starting from the segment's r</source>
        <translation>Jeder Segmentfilter schätzt R aus seinen letzten Innovationen neu (gefensterte Kovarianzanpassung, docs/adaptive-r.md), ausgehend vom r des Segments</translation>
    </message>
    <message>
        <source>Enable adaptive R</source>
        <translation>Adaptives R einschalten</translation>
    </message>
    <message>
        <source>Disable adaptive R</source>
        <translation>Adaptives R ausschalten</translation>
    </message>
    <message>
        <source>Max error</source>
        <translation>Max. Fehler</translation>
    </message>
    <message>
        <source>Fit q (against the truth) or q and r (by RF innovations) of this segment (NLopt BOBYQA, within 3 decades of the current values) and set them as explicit values; one undo step. A segment needs 2 + 5 clean points per fitted value (12 for CV's q, 22 with r)</source>
        <translation>q (gegen die Wahrheit) oder q und r (nach RF-Innovationen) dieses Segments anpassen (NLopt BOBYQA, innerhalb von 3 Dekaden um die aktuellen Werte) und als explizite Werte setzen; ein Rückgängig-Schritt. Ein Segment braucht 2 + 5 bereinigte Punkte je angepasstem Wert (12 für das q von CV, 22 mit r)</translation>
    </message>
    <message>
        <source>Fit q (and r by RF innovations) of every filtered segment with enough clean points; one undo step</source>
        <translation>q (und nach RF-Innovationen r) aller gefilterten Segmente mit genug bereinigten Punkten anpassen; ein Rückgängig-Schritt</translation>
    </message>
    <message>
        <source>No segment could be tuned: %1</source>
        <translation>Kein Segment konnte abgestimmt werden: %1</translation>
    </message>
    <message>
        <source>%1 · Not tuned: %2</source>
        <translation>%1 · Nicht abgestimmt: %2</translation>
    </message>
    <message>
        <source>No significant clock offset: %1 s ± %2 s, its 95 % bootstrap interval %3 … %4 s contains 0</source>
        <translation>Kein signifikanter Uhrenversatz: %1 s ± %2 s, sein 95-%-Bootstrap-Intervall %3 … %4 s enthält 0</translation>
    </message>
    <message>
        <source>%1; the offset stays 0 s</source>
        <translation>%1; der Versatz bleibt 0 s</translation>
    </message>
    <message>
        <source>%1: offset set to 0 s</source>
        <translation>%1: Versatz auf 0 s gesetzt</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stop tuning after the segment being fitted; nothing is changed</source>
        <translation>Die Abstimmung nach dem laufenden Segment beenden; nichts wird geändert</translation>
    </message>
    <message>
        <source>The data changed while the clock offset was estimated: nothing applied</source>
        <translation>Die Daten haben sich während der Schätzung des Uhrenversatzes geändert: nichts übernommen</translation>
    </message>
    <message>
        <source>Tuning…</source>
        <translation>Abstimmung …</translation>
    </message>
    <message>
        <source>Tuned %1 (%2 of %3)</source>
        <translation>%1 abgestimmt (%2 von %3)</translation>
    </message>
    <message>
        <source>The project changed while tuning: nothing applied (tune again)</source>
        <translation>Das Projekt hat sich während der Abstimmung geändert: nichts übernommen (erneut abstimmen)</translation>
    </message>
    <message>
        <source>Tuning cancelled: nothing changed</source>
        <translation>Abstimmung abgebrochen: nichts geändert</translation>
    </message>
    <message>
        <source>Estimating…</source>
        <translation>Schätze …</translation>
    </message>
</context>
<context>
    <name>skytrace::RangeNotice</name>
    <message>
        <source>%1 to %2%3</source>
        <translation>%1 bis %2%3</translation>
    </message>
    <message>
        <source>%1: only values from %2 are accepted</source>
        <translation>%1: nur Werte von %2 werden angenommen</translation>
    </message>
    <message>
        <source>%1: a value is needed (valid range %2) — kept %3</source>
        <translation>%1: ein Wert wird benötigt (gültiger Bereich %2) — %3 beibehalten</translation>
    </message>
    <message>
        <source>%1: %2 is outside the valid range %3 — kept %4</source>
        <translation>%1: %2 liegt außerhalb des gültigen Bereichs %3 — %4 beibehalten</translation>
    </message>
    <message>
        <source>%1: “%2” is not a number (valid range %3) — kept %4</source>
        <translation>%1: „%2“ ist keine Zahl (gültiger Bereich %3) — %4 beibehalten</translation>
    </message>
</context>
<context>
    <name>skytrace::SegmentActions</name>
    <message>
        <source>&amp;Split Segment</source>
        <translation>Segment &amp;teilen</translation>
    </message>
    <message>
        <source>&amp;Merge with Next</source>
        <translation>Mit nächstem &amp;zusammenführen</translation>
    </message>
    <message>
        <source>Split the selected segment at the selected point, or in its middle</source>
        <translation>Das ausgewählte Segment am ausgewählten Punkt teilen, sonst in seiner Mitte</translation>
    </message>
    <message>
        <source>Merge the selected segment with the next one</source>
        <translation>Das ausgewählte Segment mit dem nächsten zusammenführen</translation>
    </message>
    <message>
        <source>Set &amp;Model</source>
        <translation>&amp;Modell setzen</translation>
    </message>
    <message>
        <source>Merged %1 with %2 — Ctrl+Z to undo</source>
        <translation>%1 mit %2 zusammengeführt — Strg+Z macht es rückgängig</translation>
    </message>
    <message>
        <source>Set %1 to %2</source>
        <translation>%1 auf %2 setzen</translation>
    </message>
    <message>
        <source>%1 set to %2 — Ctrl+Z to undo</source>
        <translation>%1 auf %2 gesetzt — Strg+Z macht es rückgängig</translation>
    </message>
</context>
<context>
    <name>skytrace::SegmentsModel</name>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Start [s]</source>
        <translation>Beginn [s]</translation>
    </message>
    <message>
        <source>End [s]</source>
        <translation>Ende [s]</translation>
    </message>
    <message>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>q</source>
        <translation>q</translation>
    </message>
    <message>
        <source>r [m²]</source>
        <translation>r [m²]</translation>
    </message>
</context>
<context>
    <name>skytrace::SegmentsPanel</name>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Merge with next</source>
        <translation>Mit nächstem zusammenführen</translation>
    </message>
    <message>
        <source>Edit segment %1</source>
        <translation>Segment %1 bearbeiten</translation>
    </message>
    <message>
        <source>Delete the selected segment (its points are no longer filtered) · Delete key</source>
        <translation>Das gewählte Segment löschen (seine Punkte werden nicht mehr gefiltert) · Entf-Taste</translation>
    </message>
    <message>
        <source>Renumber</source>
        <translation>Neu nummerieren</translation>
    </message>
    <message>
        <source>Rename S… segments to S1, S2, … in time order (named ones such as "take-off" stay as they are)</source>
        <translation>S…-Segmente in zeitlicher Reihenfolge in S1, S2, … umbenennen (benannte wie „take-off“ bleiben)</translation>
    </message>
</context>
<context>
    <name>skytrace::SimulateRfDialog</name>
    <message>
        <source>Simulate RF Estimates</source>
        <translation>RF-Schätzungen simulieren</translation>
    </message>
    <message>
        <source>Square around the flight</source>
        <translation>Quadrat um den Flug</translation>
    </message>
    <message>
        <source>The project's sensors</source>
        <translation>Die Sensoren des Projekts</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source> ns</source>
        <translation> ns</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>side</source>
        <translation>Seitenlänge</translation>
    </message>
    <message>
        <source>Sensor layout:</source>
        <translation>Sensoranordnung:</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Startwert:</translation>
    </message>
    <message>
        <source>Glitch rate:</source>
        <translation>Ausreißerrate:</translation>
    </message>
    <message>
        <source>Timing σ per sensor:</source>
        <translation>Zeit-σ je Sensor:</translation>
    </message>
    <message>
        <source>Estimate rate:</source>
        <translation>Schätzrate:</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>Breite</translation>
    </message>
    <message>
        <source>Longitude</source>
        <translation>Länge</translation>
    </message>
    <message>
        <source>east (m)</source>
        <translation>Ost (m)</translation>
    </message>
    <message>
        <source>north (m)</source>
        <translation>Nord (m)</translation>
    </message>
    <message>
        <source>Files are written to %1</source>
        <translation>Die Dateien werden nach %1 geschrieben</translation>
    </message>
    <message>
        <source>Simulate</source>
        <translation>Simulieren</translation>
    </message>
    <message>
        <source>open or import a flight first</source>
        <translation>zuerst einen Flug öffnen oder importieren</translation>
    </message>
    <message>
        <source>Simulate RF estimates (seed %1, %2 sensors)</source>
        <translation>RF-Schätzungen simulieren (Startwert %1, %2 Sensoren)</translation>
    </message>
</context>
<context>
    <name>skytrace::StatisticsModel</name>
    <message>
        <source>%1 run: not filtered</source>
        <translation>%1-Lauf: nicht gefiltert</translation>
    </message>
    <message>
        <source>mean NIS %1, %2 % outside the 95 % bounds</source>
        <translation>mittlerer NIS %1, %2 % außerhalb der 95-%-Grenzen</translation>
    </message>
    <message>
        <source>no NIS</source>
        <translation>kein NIS</translation>
    </message>
    <message>
        <source>Raw</source>
        <translation>Roh</translation>
    </message>
    <message>
        <source>Clean</source>
        <translation>Bereinigt</translation>
    </message>
    <message>
        <source>Overall (clean)</source>
        <translation>Gesamt (bereinigt)</translation>
    </message>
    <message>
        <source>Overall (raw)</source>
        <translation>Gesamt (roh)</translation>
    </message>
    <message>
        <source>Overall (gated)</source>
        <translation>Gesamt (NIS-Tor)</translation>
    </message>
    <message>
        <source>RF only, all paired (clean)</source>
        <translation>nur RF, alle gepaarten (bereinigt)</translation>
    </message>
    <message>
        <source>The paper's RF-only figure: every paired point with error ≤ %1 m, inside segments or not; not comparable with an EKF row</source>
        <translation>Die reine RF-Zahl des Papers: jeder gepaarte Punkt mit Fehler ≤ %1 m, in Segmenten oder nicht; nicht mit einer EKF-Zeile vergleichbar</translation>
    </message>
    <message>
        <source>RF only, all paired (raw)</source>
        <translation>nur RF, alle gepaarten (roh)</translation>
    </message>
    <message>
        <source>The paper's RF-only figure: every paired point, inside segments or not; not comparable with an EKF row</source>
        <translation>Die reine RF-Zahl des Papers: jeder gepaarte Punkt, in Segmenten oder nicht; nicht mit einer EKF-Zeile vergleichbar</translation>
    </message>
    <message>
        <source>Segment</source>
        <translation>Segment</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>RF min</source>
        <translation>RF min</translation>
    </message>
    <message>
        <source>RF max</source>
        <translation>RF max</translation>
    </message>
    <message>
        <source>RF mean</source>
        <translation>RF Mittel</translation>
    </message>
    <message>
        <source>RF std</source>
        <translation>RF Std</translation>
    </message>
    <message>
        <source>RF RMSE</source>
        <translation>RF RMSE</translation>
    </message>
    <message numerus="yes">
        <source>RF and %1 over the same %n point(s)</source>
        <translation><numerusform>RF und %1 über denselben %n Punkt</numerusform><numerusform>RF und %1 über dieselben %n Punkte</numerusform></translation>
    </message>
    <message>
        <source>Overall (%1)</source>
        <translation>Gesamt (%1)</translation>
    </message>
    <message>
        <source>The filter's errors: the EKF on the clean points in a segment's row, the row's estimator in an Overall row</source>
        <translation>Die Fehler des Filters: der EKF auf den bereinigten Punkten in einer Segmentzeile, der Schätzer der Zeile in einer Gesamtzeile</translation>
    </message>
    <message>
        <source>Filter min</source>
        <translation>Filter min</translation>
    </message>
    <message>
        <source>Filter max</source>
        <translation>Filter max</translation>
    </message>
    <message>
        <source>Filter mean</source>
        <translation>Filter Mittel</translation>
    </message>
    <message>
        <source>Filter std</source>
        <translation>Filter Std</translation>
    </message>
    <message>
        <source>Filter RMSE</source>
        <translation>Filter RMSE</translation>
    </message>
    <message numerus="yes">
        <source>%n outlier(s)</source>
        <translation><numerusform>%n Ausreißer</numerusform><numerusform>%n Ausreißer</numerusform></translation>
    </message>
    <message>
        <source>%1 run: LOST TRACK — %2 (%3; %4)</source>
        <translation>%1-Lauf: SPUR VERLOREN — %2 (%3; %4)</translation>
    </message>
    <message>
        <source>%1 run: inconsistent — %2 (%3; %4)</source>
        <translation>%1-Lauf: inkonsistent — %2 (%3; %4)</translation>
    </message>
    <message>
        <source>%1 run: consistent (%2; %3)</source>
        <translation>%1-Lauf: konsistent (%2; %3)</translation>
    </message>
    <message numerus="yes">
        <source>%n segment(s) lost track in this run</source>
        <translation><numerusform>%n Segment hat in diesem Lauf die Spur verloren</numerusform><numerusform>%n Segmente haben in diesem Lauf die Spur verloren</numerusform></translation>
    </message>
</context>
<context>
    <name>skytrace::StatisticsPanel</name>
    <message>
        <source>Copy as LaTeX</source>
        <translation>Als LaTeX kopieren</translation>
    </message>
    <message>
        <source>Copy as Markdown</source>
        <translation>Als Markdown kopieren</translation>
    </message>
</context>
<context>
    <name>skytrace::StatusSummary</name>
    <message>
        <source>No experiment open</source>
        <translation>Kein Experiment geöffnet</translation>
    </message>
    <message>
        <source>K = %1 paired · %2 cleaned away (&gt; %3 m) · %4 unpaired</source>
        <translation>K = %1 zugeordnet · %2 entfernt (&gt; %3 m) · %4 ohne Partner</translation>
    </message>
    <message>
        <source> · %1 gated</source>
        <translation> · %1 verworfen</translation>
    </message>
    <message>
        <source> · last rerun %1 ms</source>
        <translation> · letzter Lauf %1 ms</translation>
    </message>
    <message>
        <source> · rerunning…</source>
        <translation> · rechnet…</translation>
    </message>
    <message>
        <source>⚠ alignment not applied, showing the previous pairing · </source>
        <translation>⚠ Zuordnung nicht übernommen, die vorige wird gezeigt · </translation>
    </message>
    <message>
        <source>The alignment settings pair nothing usable: %1</source>
        <translation>Mit diesen Zuordnungseinstellungen lässt sich nichts zuordnen: %1</translation>
    </message>
    <message numerus="yes">
        <source>⚠ %n input warning(s) (hover for details) · </source>
        <translation><numerusform>⚠ %n Eingabewarnung (Details im Tooltip) · </numerusform><numerusform>⚠ %n Eingabewarnungen (Details im Tooltip) · </numerusform></translation>
    </message>
</context>
<context>
    <name>skytrace::StrategiesPanel</name>
    <message>
        <source>Compare</source>
        <translation>Vergleichen</translation>
    </message>
    <message>
        <source>Strategy</source>
        <translation>Strategie</translation>
    </message>
    <message>
        <source>Uses the truth for</source>
        <translation>Nutzt die Wahrheit für</translation>
    </message>
    <message>
        <source>Segments</source>
        <translation>Segmente</translation>
    </message>
    <message>
        <source>Mean [m]</source>
        <translation>Mittel [m]</translation>
    </message>
    <message>
        <source>p90 [m]</source>
        <translation>p90 [m]</translation>
    </message>
    <message>
        <source>Max [m]</source>
        <translation>Max [m]</translation>
    </message>
    <message>
        <source>Glitch precision</source>
        <translation>Ausreißer-Präzision</translation>
    </message>
    <message>
        <source>Glitch recall</source>
        <translation>Ausreißer-Trefferquote</translation>
    </message>
    <message>
        <source>Rerun the analysis with each strategy and compare them over the points they all estimate</source>
        <translation>Die Analyse mit jeder Strategie wiederholen und sie über die Punkte vergleichen, die alle schätzen</translation>
    </message>
    <message>
        <source>Compare the paper's method with the alternatives over the same points.</source>
        <translation>Die Methode des Artikels mit den Alternativen über dieselben Punkte vergleichen.</translation>
    </message>
    <message>
        <source>Open an experiment with RF estimates first.</source>
        <translation>Öffnen Sie zuerst ein Experiment mit RF-Schätzungen.</translation>
    </message>
    <message>
        <source>Over the %1 of %2 paired points that every strategy estimates; glitches: RF error over %3 m (%4). Computed in %5 ms.</source>
        <translation>Über die %1 von %2 gepaarten Punkten, die jede Strategie schätzt; Ausreißer: RF-Fehler über %3 m (%4). Berechnet in %5 ms.</translation>
    </message>
    <message>
        <source>The experiment changed since this comparison: Compare again to update it.</source>
        <translation>Das Experiment hat sich seit diesem Vergleich geändert: erneut vergleichen, um ihn zu aktualisieren.</translation>
    </message>
    <message>
        <source>Comparing the strategies…</source>
        <translation>Die Strategien werden verglichen …</translation>
    </message>
</context>
<context>
    <name>skytrace::TimelineView</name>
    <message>
        <source>Move end of %1</source>
        <translation>Ende von %1 verschieben</translation>
    </message>
    <message>
        <source>Set %1 to %2</source>
        <translation>%1 auf %2 setzen</translation>
    </message>
    <message>
        <source>Split here</source>
        <translation>Hier teilen</translation>
    </message>
    <message>
        <source>Merge with next</source>
        <translation>Mit nächstem zusammenführen</translation>
    </message>
    <message>
        <source>Delete segment</source>
        <translation>Segment löschen</translation>
    </message>
    <message>
        <source>No segment here</source>
        <translation>Hier ist kein Segment</translation>
    </message>
    <message>
        <source>Show whole flight</source>
        <translation>Ganzen Flug zeigen</translation>
    </message>
    <message>
        <source>Click: select the segment and the nearest point · double-click or S: split there · drag a boundary: move it · drag: select a time span · right-click: model, split, merge, delete · wheel or Ctrl+drag: zoom time · Shift+drag: pan · Home: whole flight</source>
        <translation>Klick: Segment und nächsten Punkt wählen · Doppelklick oder S: dort teilen · Grenze ziehen: verschieben · Ziehen: Zeitspanne wählen · Rechtsklick: Modell, teilen, zusammenführen, löschen · Mausrad oder Strg+Ziehen: Zeit zoomen · Umschalt+Ziehen: verschieben · Pos1: ganzer Flug</translation>
    </message>
    <message>
        <source>No segment at %1 s to split</source>
        <translation>Bei %1 s ist kein Segment zum Teilen</translation>
    </message>
    <message>
        <source>Cannot split %1 at %2 s: both parts must be at least 0.5 s long</source>
        <translation>%1 kann bei %2 s nicht geteilt werden: beide Teile müssen mindestens 0,5 s lang sein</translation>
    </message>
    <message>
        <source>Split %1 at %2 s: new segment %3 — Ctrl+Z to undo</source>
        <translation>%1 bei %2 s geteilt: neues Segment %3 — Strg+Z macht es rückgängig</translation>
    </message>
    <message>
        <source>Point at a segment (or select a point) to split there</source>
        <translation>Auf ein Segment zeigen (oder einen Punkt wählen), um dort zu teilen</translation>
    </message>
    <message>
        <source>Renumber segments</source>
        <translation>Segmente neu nummerieren</translation>
    </message>
    <message>
        <source>Span %1–%2 s</source>
        <translation>Bereich %1–%2 s</translation>
    </message>
    <message>
        <source>Zoom to span</source>
        <translation>Auf Bereich zoomen</translation>
    </message>
    <message>
        <source>Split at both ends</source>
        <translation>An beiden Enden teilen</translation>
    </message>
    <message>
        <source>Set model for the span</source>
        <translation>Modell für den Bereich setzen</translation>
    </message>
    <message>
        <source>Nothing to split: the span's ends are not inside segments, or too close to their boundaries</source>
        <translation>Nichts zu teilen: die Enden des Bereichs liegen nicht in Segmenten oder zu nah an deren Grenzen</translation>
    </message>
    <message numerus="yes">
        <source>Split at %1 s and %2 s (%n split(s)) — Ctrl+Z to undo</source>
        <translation><numerusform>Geteilt bei %1 s und %2 s (%n Teilung) — Strg+Z macht es rückgängig</numerusform><numerusform>Geteilt bei %1 s und %2 s (%n Teilungen) — Strg+Z macht es rückgängig</numerusform></translation>
    </message>
    <message>
        <source>Nothing to change: no segment in %1–%2 s, or all are %3 already</source>
        <translation>Nichts zu ändern: kein Segment in %1–%2 s, oder alle sind schon %3</translation>
    </message>
    <message numerus="yes">
        <source>%n segment(s) in %1–%2 s set to %3 — Ctrl+Z to undo</source>
        <translation><numerusform>%n Segment in %1–%2 s auf %3 gesetzt — Strg+Z macht es rückgängig</numerusform><numerusform>%n Segmente in %1–%2 s auf %3 gesetzt — Strg+Z macht es rückgängig</numerusform></translation>
    </message>
    <message>
        <source>Span %1–%2 s: right-click inside it to zoom to it, split at both ends or set a model for it</source>
        <translation>Bereich %1–%2 s: Rechtsklick darin, um ihn zu zoomen, an beiden Enden zu teilen oder ein Modell für ihn zu setzen</translation>
    </message>
</context>
<context>
    <name>skytrace::TrajectoryView</name>
    <message>
        <source>EKF on raw data</source>
        <translation>EKF auf Rohdaten</translation>
    </message>
    <message>
        <source>EKF on clean data</source>
        <translation>EKF auf bereinigten Daten</translation>
    </message>
    <message>
        <source>Colour truth by segment</source>
        <translation>Referenz nach Segment einfärben</translation>
    </message>
    <message>
        <source>Fit trajectory</source>
        <translation>Trajektorie einpassen</translation>
    </message>
    <message>
        <source>Basemap…</source>
        <translation>Hintergrundkarte…</translation>
    </message>
    <message>
        <source>Draw a georeferenced raster (GeoTIFF, any CRS) under the trajectory</source>
        <translation>Ein georeferenziertes Rasterbild (GeoTIFF, beliebiges KBS) unter der Trajektorie zeichnen</translation>
    </message>
    <message>
        <source>Basemap</source>
        <translation>Hintergrundkarte</translation>
    </message>
    <message>
        <source>Georeferenced rasters (*.tif *.tiff *.jp2 *.png *.jpg *.vrt *.img);;All files (*)</source>
        <translation>Georeferenzierte Rasterbilder (*.tif *.tiff *.jp2 *.png *.jpg *.vrt *.img);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Remove Basemap</source>
        <translation>Hintergrundkarte entfernen</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>The basemap cannot be drawn: %1</source>
        <translation>Die Hintergrundkarte kann nicht gezeichnet werden: %1</translation>
    </message>
    <message>
        <source>Click: select the nearest RF estimate · wheel or Ctrl+drag: zoom · drag: pan · Shift+drag: measure a distance (Escape clears) · Home or double-click on empty space: fit the trajectory</source>
        <translation>Klick: nächste RF-Schätzung auswählen · Mausrad oder Strg+Ziehen: zoomen · Ziehen: verschieben · Umschalt+Ziehen: Entfernung messen (Esc löscht) · Pos1 oder Doppelklick auf leere Fläche: Trajektorie einpassen</translation>
    </message>
    <message>
        <source>Reading the basemap %1…</source>
        <translation>Hintergrundkarte %1 wird gelesen …</translation>
    </message>
</context>
<context>
    <name>skytrace::WelcomePage</name>
    <message>
        <source>&lt;h2&gt;No experiment open&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Kein Experiment geöffnet&lt;/h2&gt;</translation>
    </message>
    <message>
        <source>Open a project, import a truth log, RF estimates and sensor positions, or look at the demo flight. Files can also be dropped on the window.</source>
        <translation>Ein Projekt öffnen, ein Referenz-Log, RF-Schätzungen und Sensorpositionen importieren oder den Demo-Flug ansehen. Dateien können auch auf das Fenster gezogen werden.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Recent files&lt;/b&gt;</source>
        <translation>&lt;b&gt;Zuletzt geöffnet&lt;/b&gt;</translation>
    </message>
</context>
</TS>