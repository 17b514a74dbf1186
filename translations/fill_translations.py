#!/usr/bin/env python3
"""Fills translations/skytrace_<lang>.ts from the dictionaries below (the translators' source of
truth until a translator works in Qt Linguist). Run after `cmake --build build --target
update_translations`; strings not listed stay "unfinished" and show in English."""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

DE = {
    'Merge %1 with %2': '%1 mit %2 zusammenführen',
    'Move start of %1': 'Anfang von %1 verschieben',
    'Move end of %1': 'Ende von %1 verschieben',
    'Demo': 'Demo',
    'The demo experiment is not installed.': 'Das Demo-Experiment ist nicht installiert.',
    'Truth (UAV GPS)': 'Referenz (UAV-GPS)',
    'RF estimates': 'RF-Schätzungen',
    'Sensors': 'Sensoren',
    'Delete %1': '%1 löschen',
    'Change alignment': 'Zeitzuordnung ändern',
    'Change glitch threshold': 'Ausreißerschwelle ändern',
    'Split %1 at %2 s': '%1 bei %2 s teilen',
    '&Import Data…': 'Daten &importieren…',
    '&Open…': 'Ö&ffnen…',
    'Open &Demo': '&Demo öffnen',
    '&Save': '&Speichern',
    'Save &As…': 'Speichern &unter…',
    '&Export Figures and Tables…': 'Abbildungen und Tabellen &exportieren…',
    '&Quit': '&Beenden',
    '&Undo': '&Rückgängig',
    '&Redo': '&Wiederholen',
    'Open &Recent': '&Zuletzt geöffnet',
    'Logarithmic error axis': 'Logarithmische Fehlerachse',
    'the project has no file name yet; use Save As': 'das Projekt hat noch keinen Dateinamen; bitte „Speichern unter“ verwenden',
    'Export Figures and Tables': 'Abbildungen und Tabellen exportieren',
    'Figures': 'Abbildungen',
    'Formats': 'Formate',
    'Custom': 'Benutzerdefiniert',
    'Size': 'Größe',
    ' in': ' in',
    'Width × height': 'Breite × Höhe',
    ' dpi': ' dpi',
    'PNG resolution': 'PNG-Auflösung',
    'Browse…': 'Durchsuchen…',
    'Export to': 'Exportieren nach',
    'Folder': 'Ordner',
    'Also tables (CSV, Markdown, LaTeX), points.csv and tracks (GPX, KML, GeoJSON)':
        'Auch Tabellen (CSV, Markdown, LaTeX), points.csv und Tracks (GPX, KML, GeoJSON)',
    '&Export': '&Exportieren',
    'Nothing to export: open a project or the demo first.': 'Nichts zu exportieren: zuerst ein Projekt oder die Demo öffnen.',
    'Export failed: %1': 'Export fehlgeschlagen: %1',
    'nothing to export': 'nichts zu exportieren',
    'cannot create the folder': 'der Ordner kann nicht angelegt werden',
    'Wrote %n file(s) to %1: %2': ['%n Datei nach %1 geschrieben: %2', '%n Dateien nach %1 geschrieben: %2'],
    'k': 'k',
    't [s]': 't [s]',
    'RF error [m]': 'RF-Fehler [m]',
    'NIS': 'NIS',
    'Why': 'Grund',
    'over %1 m': 'über %1 m',
    'gated': 'verworfen',
    '%n point(s) over the threshold or gated': ['%n Punkt über der Schwelle oder verworfen', '%n Punkte über der Schwelle oder verworfen'],
    'Import Experiment': 'Experiment importieren',
    'Columns:': 'Spalten:',
    'Tracks (*.csv *.tsv *.txt *.gpx *.kml *.geojson *.json *.gpkg *.shp);;All files (*)':
        'Tracks (*.csv *.tsv *.txt *.gpx *.kml *.geojson *.json *.gpkg *.shp);;Alle Dateien (*)',
    'Choose a file.': 'Eine Datei wählen.',
    '%1: no such file': '%1: Datei nicht gefunden',
    'Format: %1 (read on import)': 'Format: %1 (wird beim Import gelesen)',
    'Detected preset: %1 · time format: %2 · delimiter: %3': 'Erkannte Vorlage: %1 · Zeitformat: %2 · Trennzeichen: %3',
    'none': 'keine',
    'unknown': 'unbekannt',
    'auto: %1': 'automatisch: %1',
    'Click a point in the trajectory or the timeline.': 'Einen Punkt in der Trajektorie oder der Zeitleiste anklicken.',
    'time': 'Zeit',
    'UTC': 'UTC',
    'segment': 'Segment',
    'truth': 'Referenz',
    'RF': 'RF',
    'RF error': 'RF-Fehler',
    ' (glitch)': ' (Ausreißer)',
    'EKF raw error': 'EKF-Fehler (Rohdaten)',
    'EKF clean error': 'EKF-Fehler (bereinigt)',
    'NIS raw / clean': 'NIS roh / bereinigt',
    'NEES': 'NEES',
    'IMM raw / clean error': 'IMM-Fehler roh / bereinigt',
    'IMM P(CV / CA / CT)': 'IMM P(CV / CA / CT)',
    'EKF gated error': 'EKF-Fehler (mit Gating)',
    'yes: the gate rejected it': 'ja: vom Gate verworfen',
    'no': 'nein',
    'Loading': 'Laden',
    'Cancel': 'Abbrechen',
    'Loading %1…': '%1 wird geladen…',
    'Segments': 'Segmente',
    'Statistics': 'Statistik',
    'Parameters': 'Parameter',
    'Point': 'Punkt',
    'Glitches': 'Ausreißer',
    '&File': '&Datei',
    '&Edit': '&Bearbeiten',
    '&View': '&Ansicht',
    'Cannot open project': 'Projekt kann nicht geöffnet werden',
    'Opened %1': '%1 geöffnet',
    'Open Project': 'Projekt öffnen',
    'Cannot save': 'Speichern nicht möglich',
    'Saved %1': '%1 gespeichert',
    'Save Project As': 'Projekt speichern unter',
    'Unsaved changes': 'Ungespeicherte Änderungen',
    'Save the changes to %1?': 'Änderungen an %1 speichern?',
    'Cannot import': 'Import nicht möglich',
    'Recover unsaved work': 'Ungespeicherte Arbeit wiederherstellen',
    'Skytrace did not exit cleanly last time. Restore the unsaved changes of %1?':
        'Skytrace wurde zuletzt nicht ordnungsgemäß beendet. Die ungespeicherten Änderungen an %1 wiederherstellen?',
    'Cannot recover': 'Wiederherstellung nicht möglich',
    'Segment': 'Segment',
    'q ω': 'q ω',
    'q from truth (default)': 'q aus der Referenz (Standard)',
    'r from clean errors (default)': 'r aus bereinigten Fehlern (Standard)',
    'Estimate from truth': 'Aus der Referenz schätzen',
    'NIS gating (χ², p = 0.99)': 'NIS-Gating (χ², p = 0,99)',
    'RTS smoother': 'RTS-Glätter',
    'IMM over CV/CA/CT (whole flight)': 'IMM über CV/CA/CT (ganzer Flug)',
    'q x': 'q x',
    'q y': 'q y',
    'r x': 'r x',
    'r y': 'r y',
    'Set q from the truth inside the segment and r from its clean RF errors (DESIGN §6) as explicit values':
        'q aus der Referenz im Segment und r aus dessen bereinigten RF-Fehlern (DESIGN §6) als feste Werte setzen',
    'Analysis': 'Analyse',
    'RF errors above this are glitches: not in the clean set': 'RF-Fehler darüber sind Ausreißer: nicht in den bereinigten Daten',
    'Added to every estimate time before pairing with the truth': 'Wird vor der Zuordnung zur Referenz zu jeder Schätzzeit addiert',
    'Glitch threshold': 'Ausreißerschwelle',
    'Time offset': 'Zeitversatz',
    'Pairing': 'Zuordnung',
    'Process noise': 'Prozessrauschen',
    'An interacting multiple model filter over the whole flight, without segmentation: its CDF curves and mode probabilities on the timeline':
        'Ein Interacting-Multiple-Model-Filter über den ganzen Flug, ohne Segmentierung: seine Verteilungskurven und Modus-Wahrscheinlichkeiten in der Zeitleiste',
    'Change noise convention': 'Rauschkonvention ändern',
    'Enable gating': 'Gating einschalten',
    'Disable gating': 'Gating ausschalten',
    'Enable smoother': 'Glätter einschalten',
    'Disable smoother': 'Glätter ausschalten',
    'Enable IMM': 'IMM einschalten',
    'Disable IMM': 'IMM ausschalten',
    'Segment (select one)': 'Segment (eines auswählen)',
    'Segment %1 · %2': 'Segment %1 · %2',
    'Change %1 of %2': '%1 von %2 ändern',
    'q of %1 from data': 'q von %1 aus den Daten',
    'r of %1 from data': 'r von %1 aus den Daten',
    'Estimate %1 from truth': '%1 aus der Referenz schätzen',
    'Delete': 'Löschen',
    'Delete the selected segment (its points are no longer filtered)': 'Das gewählte Segment löschen (seine Punkte werden nicht mehr gefiltert)',
    'Merge with next': 'Mit nächstem zusammenführen',
    'Edit segment %1': 'Segment %1 bearbeiten',
    'Copy as LaTeX': 'Als LaTeX kopieren',
    'Copy as Markdown': 'Als Markdown kopieren',
    'No experiment open': 'Kein Experiment geöffnet',
    'K = %1 paired · %2 cleaned away (> %3 m) · %4 unpaired': 'K = %1 zugeordnet · %2 entfernt (> %3 m) · %4 ohne Partner',
    ' · %1 gated': ' · %1 verworfen',
    ' · last rerun %1 ms': ' · letzter Lauf %1 ms',
    ' · rerunning…': ' · rechnet…',
    'Click: split the segment · Ctrl+click: select the nearest point · drag a boundary: move it · drag: select a time span · right-click: model, merge, delete · wheel: zoom · Shift+drag: pan':
        'Klick: Segment teilen · Strg+Klick: nächsten Punkt wählen · Grenze ziehen: verschieben · Ziehen: Zeitspanne wählen · Rechtsklick: Modell, zusammenführen, löschen · Mausrad: zoomen · Umschalt+Ziehen: verschieben',
    'Set %1 to %2': '%1 auf %2 setzen',
    'Constant velocity (CV)': 'Konstante Geschwindigkeit (CV)',
    'Constant acceleration (CA)': 'Konstante Beschleunigung (CA)',
    'Coordinated turn (CT)': 'Koordinierte Kurve (CT)',
    'Exclude': 'Ausschließen',
    'Split here': 'Hier teilen',
    'Delete segment': 'Segment löschen',
    'No segment here': 'Hier ist kein Segment',
    'Show whole flight': 'Ganzen Flug zeigen',
    'EKF on raw data': 'EKF auf Rohdaten',
    'EKF on clean data': 'EKF auf bereinigten Daten',
    'Colour truth by segment': 'Referenz nach Segment einfärben',
    'Fit trajectory': 'Trajektorie einpassen',
    'Basemap…': 'Hintergrundkarte…',
    'Basemap': 'Hintergrundkarte',
    'Remove Basemap': 'Hintergrundkarte entfernen',
    'Set basemap': 'Hintergrundkarte setzen',
    'Remove basemap': 'Hintergrundkarte entfernen',
    'Draw a georeferenced raster (GeoTIFF, any CRS) under the trajectory':
        'Ein georeferenziertes Rasterbild (GeoTIFF, beliebiges KBS) unter der Trajektorie zeichnen',
    'Georeferenced rasters (*.tif *.tiff *.jp2 *.png *.jpg *.vrt *.img);;All files (*)':
        'Georeferenzierte Rasterbilder (*.tif *.tiff *.jp2 *.png *.jpg *.vrt *.img);;Alle Dateien (*)',
    # Workbench gestures (issue #11)
    'Click: select the segment and the nearest point · double-click or S: split there · drag a boundary: move it · drag: select a time span · right-click: model, split, merge, delete · wheel or Ctrl+drag: zoom time · Shift+drag: pan · Home: whole flight':
        'Klick: Segment und nächsten Punkt wählen · Doppelklick oder S: dort teilen · Grenze ziehen: verschieben · Ziehen: Zeitspanne wählen · Rechtsklick: Modell, teilen, zusammenführen, löschen · Mausrad oder Strg+Ziehen: Zeit zoomen · Umschalt+Ziehen: verschieben · Pos1: ganzer Flug',
    'No segment at %1 s to split': 'Bei %1 s ist kein Segment zum Teilen',
    'Cannot split %1 at %2 s: both parts must be at least 0.5 s long': '%1 kann bei %2 s nicht geteilt werden: beide Teile müssen mindestens 0,5 s lang sein',
    'Split %1 at %2 s: new segment %3 — Ctrl+Z to undo': '%1 bei %2 s geteilt: neues Segment %3 — Strg+Z macht es rückgängig',
    'Point at a segment (or select a point) to split there': 'Auf ein Segment zeigen (oder einen Punkt wählen), um dort zu teilen',
    'Renumber segments': 'Segmente neu nummerieren',
    'Renumber': 'Neu nummerieren',
    'Rename S… segments to S1, S2, … in time order (named ones such as "take-off" stay as they are)':
        'S…-Segmente in zeitlicher Reihenfolge in S1, S2, … umbenennen (benannte wie „take-off“ bleiben)',
    'Delete the selected segment (its points are no longer filtered) · Delete key':
        'Das gewählte Segment löschen (seine Punkte werden nicht mehr gefiltert) · Entf-Taste',
    'Wheel or Ctrl+drag: zoom the error axis · drag: pan · Home or double-click: whole range':
        'Mausrad oder Strg+Ziehen: Fehlerachse zoomen · Ziehen: verschieben · Pos1 oder Doppelklick: ganzer Bereich',
    'Click: select the nearest RF estimate · wheel or Ctrl+drag: zoom · drag: pan · Home or double-click on empty space: fit the trajectory':
        'Klick: nächste RF-Schätzung wählen · Mausrad oder Strg+Ziehen: zoomen · Ziehen: verschieben · Pos1 oder Doppelklick auf leere Fläche: Trajektorie einpassen',
    '&Help': '&Hilfe',
    '&Keyboard Shortcuts': '&Tastenkürzel',
    '&About Skytrace': '&Über Skytrace',
    'Opened %1 as an untitled copy: Save asks where to keep it': '%1 als unbenannte Kopie geöffnet: Speichern fragt nach dem Ablageort',
    '<h2>No experiment open</h2>': '<h2>Kein Experiment geöffnet</h2>',
    'Open a project, import a truth log, RF estimates and sensor positions, or look at the demo flight. Files can also be dropped on the window.':
        'Ein Projekt öffnen, ein Referenz-Log, RF-Schätzungen und Sensorpositionen importieren oder den Demo-Flug ansehen. Dateien können auch auf das Fenster gezogen werden.',
    '<b>Recent files</b>': '<b>Zuletzt geöffnet</b>',
    'Keyboard Shortcuts': 'Tastenkürzel',
    'About Skytrace': 'Über Skytrace',
    '<h3>Application</h3>': '<h3>Programm</h3>',
    '<h3>Timeline</h3>': '<h3>Zeitleiste</h3>',
    '<h3>Plots (trajectory, timeline, CDF)</h3>': '<h3>Diagramme (Trajektorie, Zeitleiste, CDF)</h3>',
    '<h3>Fields and tables</h3>': '<h3>Felder und Tabellen</h3>',
    'Click': 'Klick',
    'Select the segment and the nearest point': 'Segment und nächsten Punkt wählen',
    'Double-click, S': 'Doppelklick, S',
    'Split the segment at the pointer': 'Das Segment am Mauszeiger teilen',
    'Drag a boundary': 'Grenze ziehen',
    'Move it': 'Verschieben',
    'Drag': 'Ziehen',
    'Select a time span': 'Zeitspanne wählen',
    'Right-click': 'Rechtsklick',
    'Model, exclude, split, merge, delete, renumber': 'Modell, ausschließen, teilen, zusammenführen, löschen, neu nummerieren',
    'Wheel': 'Mausrad',
    'Zoom (the timeline along time, the CDF along the error)': 'Zoomen (die Zeitleiste entlang der Zeit, die CDF entlang des Fehlers)',
    'Ctrl+drag': 'Strg+Ziehen',
    'Zoom to a box': 'Auf ein Rechteck zoomen',
    'Drag, Shift+drag on the timeline': 'Ziehen, Umschalt+Ziehen in der Zeitleiste',
    'Pan': 'Verschieben',
    'Home, double-click on empty space': 'Pos1, Doppelklick auf leere Fläche',
    'Show everything': 'Alles zeigen',
    'Enter, Tab': 'Eingabe, Tab',
    'Commit the field (one undo step)': 'Feld übernehmen (ein Rückgängig-Schritt)',
    'Escape': 'Esc',
    'Discard the typing and leave the field': 'Eingabe verwerfen und Feld verlassen',
    'F2, double-click': 'F2, Doppelklick',
    "Edit a segment's cell": 'Eine Zelle des Segments bearbeiten',
    'Delete the selected segment': 'Das gewählte Segment löschen',
    'Escape (Segments table)': 'Esc (Segmenttabelle)',
    'Clear the selection': 'Auswahl aufheben',
    '<h3>Skytrace %1</h3><p>A workbench for passive-RF UAV localization experiments: truth against RF estimates in a local metric frame, cleaning, a per-segment EKF and the figures and tables of a paper.</p><p>If it helps your research, cite U. Bhattacherjee et al., <i>Experimental Study of Outdoor UAV Localization and Tracking using Passive RF Sensing</i>, and "Skytrace: a workbench for passive-RF UAV localization experiments, version %1".</p>':
        '<h3>Skytrace %1</h3><p>Eine Werkbank für Experimente zur passiven RF-Ortung von UAVs: Referenz gegen RF-Schätzungen in einem lokalen metrischen System, Bereinigung, ein EKF je Segment und die Abbildungen und Tabellen einer Veröffentlichung.</p><p>Wenn es Ihrer Forschung hilft, zitieren Sie U. Bhattacherjee et al., <i>Experimental Study of Outdoor UAV Localization and Tracking using Passive RF Sensing</i>, und „Skytrace: a workbench for passive-RF UAV localization experiments, version %1“.</p>',
}

# Simplified Chinese: the menus, actions and panel titles (the rest shows in English).
ZH_CN = {
    '&File': '文件(&F)',
    '&Edit': '编辑(&E)',
    '&View': '视图(&V)',
    '&Import Data…': '导入数据(&I)…',
    '&Open…': '打开(&O)…',
    'Open &Demo': '打开演示(&D)',
    '&Save': '保存(&S)',
    'Save &As…': '另存为(&A)…',
    '&Export Figures and Tables…': '导出图表(&E)…',
    '&Quit': '退出(&Q)',
    '&Undo': '撤销(&U)',
    '&Redo': '重做(&R)',
    'Open &Recent': '最近打开(&R)',
    'Segments': '航段',
    'Statistics': '统计',
    'Parameters': '参数',
    'Point': '点',
    'Glitches': '异常点',
    'Cancel': '取消',
    'Delete': '删除',
    'Merge with next': '与下一段合并',
    'Split here': '在此拆分',
    'Delete segment': '删除航段',
    'Exclude': '排除',
    'Copy as LaTeX': '复制为 LaTeX',
    'Copy as Markdown': '复制为 Markdown',
    'Open Project': '打开项目',
    'Save Project As': '项目另存为',
    'Unsaved changes': '未保存的更改',
    'Glitch threshold': '异常阈值',
    'Time offset': '时间偏移',
    'Process noise': '过程噪声',
    'Analysis': '分析',
    'No experiment open': '未打开实验',
}


def fill(path, table):
    tree = ET.parse(path)
    done = 0
    for message in tree.getroot().iter('message'):
        source = message.find('source').text
        translation = message.find('translation')
        value = table.get(source)
        if value is None:
            continue
        for child in list(translation):
            translation.remove(child)
        translation.text = None
        translation.attrib.pop('type', None)
        if message.get('numerus') == 'yes':
            forms = value if isinstance(value, list) else [value]
            for form in forms:
                ET.SubElement(translation, 'numerusform').text = form
        else:
            translation.text = value
        done += 1
    tree.write(path, encoding='utf-8', xml_declaration=True)
    # ElementTree drops the DOCTYPE that Qt's tools write; put it back.
    text = Path(path).read_text(encoding='utf-8')
    if '<!DOCTYPE TS>' not in text:
        text = text.replace("?>\n", "?>\n<!DOCTYPE TS>\n", 1)
    Path(path).write_text(text, encoding='utf-8')
    return done


if __name__ == '__main__':
    here = Path(sys.argv[0]).resolve().parent
    for lang, table in (('de', DE), ('zh_CN', ZH_CN)):
        ts = here / f'skytrace_{lang}.ts'
        print(f'{ts.name}: {fill(ts, table)} translated')
