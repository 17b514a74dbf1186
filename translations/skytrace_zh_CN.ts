<?xml version='1.0' encoding='utf-8'?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>DisplayNames</name>
    <message>
        <source>exact</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>nearest</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>interpolate</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>continuous</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>discrete</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>excluded</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>Estimator</name>
    <message>
        <source>EKF raw</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>EKF clean</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>EKF gated</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RTS raw</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RTS clean</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>IMM raw</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>IMM clean</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>Figures</name>
    <message>
        <source>Trajectory</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Speed and segments</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Error CDF</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Segment grid</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>NIS per segment</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>HelpDialogs</name>
    <message>
        <source>&lt;h3&gt;Application&lt;/h3&gt;</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&lt;h3&gt;Timeline&lt;/h3&gt;</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Click</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Select the segment and the nearest point</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Double-click, S</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Split the segment at the pointer</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Drag a boundary</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Move it</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Drag</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Select a time span</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Right-click</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Model, exclude, split, merge, delete, renumber</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&lt;h3&gt;Plots (trajectory, timeline, CDF)&lt;/h3&gt;</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Wheel</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Zoom (the timeline along time, the CDF along the error)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Ctrl+drag</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Zoom to a box</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Drag, Shift+drag on the timeline</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Pan</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Home, double-click on empty space</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Show everything</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&lt;h3&gt;Fields and tables&lt;/h3&gt;</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Enter, Tab</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Commit the field (one undo step)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Escape</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Discard the typing and leave the field</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>F2, double-click</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Edit a segment's cell</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>Delete the selected segment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Escape (Segments table)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Clear the selection</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>About Skytrace</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&lt;h3&gt;Skytrace %1&lt;/h3&gt;&lt;p&gt;A workbench for passive-RF UAV localization experiments: truth against RF estimates in a local metric frame, cleaning, a per-segment EKF and the figures and tables of a paper.&lt;/p&gt;&lt;p&gt;If it helps your research, cite U. Bhattacherjee et al., &lt;i&gt;Experimental Study of Outdoor UAV Localization and Tracking using Passive RF Sensing&lt;/i&gt;, and "Skytrace: a workbench for passive-RF UAV localization experiments, version %1".&lt;/p&gt;</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>MergeSegmentsCommand</name>
    <message>
        <source>Merge %1 with %2</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>MotionModel</name>
    <message>
        <source>Constant velocity (CV)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Constant acceleration (CA)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Coordinated turn (CT)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>q ω</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Exclude</source>
        <translation>排除</translation>
    </message>
    <message>
        <source>Singer acceleration (Singer)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>τ (manoeuvre time)</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>MoveBoundaryCommand</name>
    <message>
        <source>Move start of %1</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>Panels</name>
    <message>
        <source>Segments</source>
        <translation>航段</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>统计</translation>
    </message>
    <message>
        <source>Strategies</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Point</source>
        <translation>点</translation>
    </message>
    <message>
        <source>Glitches</source>
        <translation>异常点</translation>
    </message>
</context>
<context>
    <name>ParametersPanel</name>
    <message>
        <source>%1
Valid range: %2 to %3%4</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 clean points, %2 needed to fit %3 values</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%n more</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
</context>
<context>
    <name>PointToolTip</name>
    <message>
        <source>no segment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF error</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF error (glitch)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>NIS gate</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>rejected</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>points (clean)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>speed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF mean error (clean)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>EKF mean error (clean)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>filter</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>lost track</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>inconsistent (NIS)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>outliers (raw run)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF σ (from the file)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>valid sensors</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>sensors</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Truth (UAV GPS)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF estimates</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Sensors</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 — required</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 — optional</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Tracks (%1)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>All files (*)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 of %2 rows invalid (%3 %, more than the %4 % allowed)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 rows, %2 kept</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 invalid (%2 %, max %3 %)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 rows without GPS fix dropped</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>start %1 UTC</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>span %1 s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 Hz</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>preset %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>time base/format %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>local times in %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 and %2 do not overlap in time; they would after shifting the estimates by %3 h: set the clock offset to %4 s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 and %2 do not overlap in time; they would after shifting the truth by %3 h: its times were read in %4; set its time zone to %5</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 and %2 do not overlap in time; they would after shifting the estimates by %3 h: their times were read in %4; set their time zone to %5</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>the estimates (%1 – %2 UTC) do not overlap the truth (%3 – %4 UTC) in time; check the time zone or the files</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>Readers</name>
    <message>
        <source>CSV / TSV text</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>GPX</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>KML (gx:Track, timed placemarks)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>GeoJSON</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>GeoPackage</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Shapefile</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>PX4 ULog flight log</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>ArduPilot DataFlash log</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>MAVLink telemetry log</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>RemoveSegmentCommand</name>
    <message>
        <source>Delete %1</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>RenumberSegmentsCommand</name>
    <message>
        <source>Renumber segments</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>SetAlignmentCommand</name>
    <message>
        <source>Change alignment</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>SetBasemapCommand</name>
    <message>
        <source>Set basemap</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Remove basemap</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>SetInputPathsCommand</name>
    <message>
        <source>Copy simulated inputs beside the project</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>SetMaxErrorCommand</name>
    <message>
        <source>Change max error</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>SpanEdits</name>
    <message>
        <source>Split at %1 s and %2 s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Set %1 to %2 s to %3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Set %1 to %2</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>SplitSegmentCommand</name>
    <message>
        <source>Split %1 at %2 s</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>Strategy</name>
    <message>
        <source>Paper: manual segments, oracle cleaning</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>segments, q, r, glitches</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Manual segments, NIS gating</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>segments, q, r</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>IMM, no segments, oracle cleaning</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>r, glitches</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Segments from the truth, oracle cleaning</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Segments from the RF estimates, NIS gating</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>nothing</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Manual segments, RTS smoother</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Manual segments, q tuned against the truth</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Online IMM: NIS gating, adaptive R, no truth</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::Actions</name>
    <message>
        <source>&amp;Import Data…</source>
        <translation>导入数据(&amp;I)…</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <source>Open &amp;Demo</source>
        <translation>打开演示(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>另存为(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Export Figures and Tables…</source>
        <translation>导出图表(&amp;E)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>Simulate RF &amp;Estimates…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;About Skytrace</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Segment &amp;Automatically…</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::AutoSegmentDialog</name>
    <message>
        <source>Segment Automatically</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Multiplier of the BIC-like penalty per segment: larger values give fewer segments</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Start (s)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>End (s)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Duration (s)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Penalty</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Minimum duration</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Apply Segmentation</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open an experiment first.</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%n segment(s), %1 of them excluded. EKF clean mean error: %2 m with this segmentation, %3 m with the current one.</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
    <message numerus="yes">
        <source>Segment automatically (%n segment(s))</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
    <message>
        <source>Truth track (the UAV's GPS log)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF estimates only (no truth: the field case)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>What the segmentation reads: the 10 Hz truth, or only the RF estimates through the IMM's mode probabilities</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Another mode takes over only when its smoothed probability leads the current mode's by this much: larger values give fewer segments</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Source</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Hysteresis</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Smoothing</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source> %n estimate(s) screened out as glitches; R estimated at (%1 m)². Against the truth-based proposal: %2 % of its boundaries within 3 s, the same model %3 % of the time.</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
    <message>
        <source>Width of the moving average over the mode probabilities</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Proposing segments…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No proposed segment is shorter (gaps in the truth excepted); raised where the RF estimates are too sparse for a segment to be tuned</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> Minimum duration %1 s, not %2 s: the time in which the RF estimates give %3, the fewest a segment is tuned on.</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::Autosaver</name>
    <message>
        <source>cannot create the autosave folder</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::CdfView</name>
    <message>
        <source>Logarithmic error axis</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No RF estimate could be paired with the truth: no error CDF.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No RF estimates in this experiment (truth only).
Import estimates, or use Tools ▸ Simulate RF Estimates…, to see the error CDFs.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&lt;b&gt;Error %1 m&lt;/b&gt;&lt;table&gt;</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Wheel or Ctrl+drag: zoom the error axis · drag: pan · Home or double-click: the clean region up to 1.5 × the max error (zoom out for the rest)</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::DistanceMeasure</name>
    <message>
        <source>%1 m (Δx %2 m, Δy %3 m)</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::Document</name>
    <message>
        <source>the project has no file name yet; use Save As</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>cannot create the folder for the simulated inputs</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>cannot copy %1 beside the project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Whole flight as S1</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::ExportDialog</name>
    <message>
        <source>Export Figures and Tables</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Figures</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Formats</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Custom</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Size</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> in</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Width × height</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> dpi</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>PNG resolution</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export to</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Folder</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Also tables (CSV, Markdown, LaTeX), points.csv and tracks (GPX, KML, GeoJSON)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Export</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Nothing to export: open a project or the demo first.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>cannot create the folder</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Wrote %n file(s) to %1: %2</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
    <message>
        <source>Okabe–Ito (colour-blind safe)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Paper (CT red, CA green, CV yellow)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The colours of the segment bands and panels in the figures. The paper's red and green look alike to many readers with a colour-vision deficiency.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Segment colours</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Figures and tables are labelled in English, whatever the language of the workbench.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Nothing selected: choose at least one figure and format, or the tables.</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>and %n more</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
    <message>
        <source>Replace files?</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%n file(s) in %1 would be replaced: %2.</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
    <message>
        <source>&amp;Replace</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Nothing exported: choose another folder or replace the files.</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::ExportJob</name>
    <message>
        <source>nothing to export</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>cannot create the folder</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::ExportProgress</name>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Stop the export after the file being written; the files written stay</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cancelling the export…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>An export is still running: wait for it or cancel it</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Exporting to %1…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Exporting %1 of %2: %3</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Exported %n file(s) to %1</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
    <message numerus="yes">
        <source>Export cancelled: %n file(s) written to %1</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::GlitchesPanel</name>
    <message>
        <source>k</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>t [s]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF error [m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>NIS</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Why</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>over %1 m</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>gated</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>NIS outlier (raw run)</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%n point(s) over the max error, gated or NIS outliers</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
</context>
<context>
    <name>skytrace::ImportDialog</name>
    <message>
        <source>Import Experiment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Columns:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Choose a file.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1: no such file</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Format: %1 (read on import)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Detected preset: %1 · time format: %2 · delimiter: %3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>auto: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>max_bad_rows: the share of invalid rows that makes the file unusable</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>required</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>optional — leave empty for an experiment without %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Max. invalid rows:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No file: a truth-only experiment (simulate or add RF estimates later).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No file: the frame origin is the first truth fix.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>the estimates are the truth file itself</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The RF estimates look like a GPS track (%1 Hz, sub-metre smooth): is this the flight log? RF estimates come at ~1 Hz with errors of metres.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot import yet — %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Ready: a truth-only experiment.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Ready to import.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>not readable</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>timezone: the zone of local times without one of their own (UTC, an offset like -04:00 or a name like America/New_York); auto = the format's own (America/New_York for the AERPAW vehicle log), else UTC</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Time zone:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> · local times in %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> · no header: columns by position (0 = the first)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Set the truth's time zone to %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Set the estimates' time zone to %1</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::InspectorPanel</name>
    <message>
        <source>Click a point in the trajectory or the timeline.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>k</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>time</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>UTC</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>segment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>truth</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF error</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> (glitch)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>NIS raw / clean</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>NEES</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>gated</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>yes: the gate rejected it</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>no</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>IMM P(%1)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 error</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>unbounded (singular geometry)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> (over the limit of %1 m: cleaned away)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>predicted σ</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF σ (from the file)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>valid sensors</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>sensors</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::LoadProgress</name>
    <message>
        <source>Loading</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Loading %1…</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::LowerValueDelegate</name>
    <message>
        <source> ⚠ raw</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::MainWindow</name>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>Demo</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The demo experiment is not installed.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot open project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Opened %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open Project</source>
        <translation>打开项目</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Save Project As</source>
        <translation>项目另存为</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <source>Save the changes to %1?</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot import</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Skytrace did not exit cleanly last time. Restore the unsaved changes of %1?</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot recover</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Simulate RF estimates</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open or import a flight first.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot simulate RF estimates</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Opened %1 as an untitled copy: Save asks where to keep it</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Reset &amp;Layout</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Segments</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Segment automatically</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Autosave failed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Your unsaved changes could not be backed up: %1. Save the project to another place.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Autosave works again</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export failed</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::MessageBar</name>
    <message>
        <source>Close</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::ParametersPanel</name>
    <message>
        <source>Segment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>q from truth (default)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>r from clean errors (default)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Estimate from truth</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>NIS gating (χ², p = 0.99)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RTS smoother</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>IMM over CV/CA/CT (whole flight)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>q x</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>q y</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>r x</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>r y</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Set q from the truth inside the segment and r from its clean RF errors (DESIGN §6) as explicit values</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Analysis</source>
        <translation>分析</translation>
    </message>
    <message>
        <source>RF errors above this are glitches: not in the clean set</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Added to every estimate time before pairing with the truth</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Time offset</source>
        <translation>时间偏移</translation>
    </message>
    <message>
        <source>Pairing</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Process noise</source>
        <translation>过程噪声</translation>
    </message>
    <message>
        <source>An interacting multiple model filter over the whole flight, without segmentation: its CDF curves and mode probabilities on the timeline</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Change noise convention</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Enable gating</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Disable gating</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Enable smoother</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Disable smoother</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Enable IMM</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Disable IMM</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Segment (select one)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Segment %1 · %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Change %1 of %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>q of %1 from data</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>r of %1 from data</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Estimate %1 from truth</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Estimate</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Find the offset within ±5 s that minimises the (glitch-robust) pairing error and apply it</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No clear clock offset: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Clock offset %1 s ± %2 s (95 % bootstrap interval %3 … %4 s), median pairing error %5 m: applied</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Process-noise intensity along x (east) of the segment's model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Process-noise intensity along y (north) of the segment's model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Measurement-noise variance of the RF estimates along x</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Measurement-noise variance of the RF estimates along y</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Tune this segment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Tune all</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>against the truth</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>by RF innovations (no truth)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>What tuning minimises: the EKF clean run's mean error against the truth, or the negative log-likelihood of its innovations (docs/tuning.md)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Tune</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 was not tuned: %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No segment could be tuned</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>mean error</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>innovation −log-likelihood</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Tune %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Tuned %1: %2 %3 → %4 — Ctrl+Z to undo</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Tune all segments</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Tuned %n segment(s): %1 summed over them %2 → %3 — Ctrl+Z to undo</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
    <message>
        <source>Adaptive R (innovations)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Every segment filter re-estimates R from its last innovations (windowed covariance matching, docs/adaptive-r.md), starting from the segment's r</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Enable adaptive R</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Disable adaptive R</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Max error</source>
        <translation>最大误差</translation>
    </message>
    <message>
        <source>Fit q (against the truth) or q and r (by RF innovations) of this segment (NLopt BOBYQA, within 3 decades of the current values) and set them as explicit values; one undo step. A segment needs 2 + 5 clean points per fitted value (12 for CV's q, 22 with r)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fit q (and r by RF innovations) of every filtered segment with enough clean points; one undo step</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No segment could be tuned: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 · Not tuned: %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No significant clock offset: %1 s ± %2 s, its 95 % bootstrap interval %3 … %4 s contains 0</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1; the offset stays 0 s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1: offset set to 0 s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Stop tuning after the segment being fitted; nothing is changed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The data changed while the clock offset was estimated: nothing applied</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Tuning…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Tuned %1 (%2 of %3)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The project changed while tuning: nothing applied (tune again)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Tuning cancelled: nothing changed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Estimating…</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::RangeNotice</name>
    <message>
        <source>%1 to %2%3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1: only values from %2 are accepted</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1: a value is needed (valid range %2) — kept %3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1: %2 is outside the valid range %3 — kept %4</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1: “%2” is not a number (valid range %3) — kept %4</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::SegmentActions</name>
    <message>
        <source>&amp;Split Segment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Merge with Next</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Split the selected segment at the selected point, or in its middle</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Merge the selected segment with the next one</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Set &amp;Model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Merged %1 with %2 — Ctrl+Z to undo</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Set %1 to %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 set to %2 — Ctrl+Z to undo</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::SegmentsModel</name>
    <message>
        <source>Name</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Start [s]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>End [s]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>k</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>n</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>q</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>r [m²]</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::SegmentsPanel</name>
    <message>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>Merge with next</source>
        <translation>与下一段合并</translation>
    </message>
    <message>
        <source>Edit segment %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Delete the selected segment (its points are no longer filtered) · Delete key</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Renumber</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Rename S… segments to S1, S2, … in time order (named ones such as "take-off" stay as they are)</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::SimulateRfDialog</name>
    <message>
        <source>Simulate RF Estimates</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Square around the flight</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The project's sensors</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> m</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> ns</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> Hz</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>side</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Sensor layout:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Seed:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Glitch rate:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Timing σ per sensor:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Estimate rate:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Sensor</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Latitude</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Longitude</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>east (m)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>north (m)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Files are written to %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Simulate</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>open or import a flight first</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Simulate RF estimates (seed %1, %2 sensors)</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::StatisticsModel</name>
    <message>
        <source>%1 run: not filtered</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>mean NIS %1, %2 % outside the 95 % bounds</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>no NIS</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Raw</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Clean</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Overall (clean)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Overall (raw)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Overall (gated)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF only, all paired (clean)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The paper's RF-only figure: every paired point with error ≤ %1 m, inside segments or not; not comparable with an EKF row</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF only, all paired (raw)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The paper's RF-only figure: every paired point, inside segments or not; not comparable with an EKF row</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Segment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>n</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF min</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF max</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF mean</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF std</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RF RMSE</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>RF and %1 over the same %n point(s)</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
    <message>
        <source>Overall (%1)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The filter's errors: the EKF on the clean points in a segment's row, the row's estimator in an Overall row</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Filter min</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Filter max</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Filter mean</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Filter std</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Filter RMSE</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%n outlier(s)</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
    <message>
        <source>%1 run: LOST TRACK — %2 (%3; %4)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 run: inconsistent — %2 (%3; %4)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 run: consistent (%2; %3)</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%n segment(s) lost track in this run</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
</context>
<context>
    <name>skytrace::StatisticsPanel</name>
    <message>
        <source>Copy as LaTeX</source>
        <translation>复制为 LaTeX</translation>
    </message>
    <message>
        <source>Copy as Markdown</source>
        <translation>复制为 Markdown</translation>
    </message>
</context>
<context>
    <name>skytrace::StatusSummary</name>
    <message>
        <source>No experiment open</source>
        <translation>未打开实验</translation>
    </message>
    <message>
        <source>K = %1 paired · %2 cleaned away (&gt; %3 m) · %4 unpaired</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> · %1 gated</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> · last rerun %1 ms</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> · rerunning…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>⚠ alignment not applied, showing the previous pairing · </source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The alignment settings pair nothing usable: %1</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>⚠ %n input warning(s) (hover for details) · </source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
</context>
<context>
    <name>skytrace::StrategiesPanel</name>
    <message>
        <source>Compare</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Strategy</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Uses the truth for</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Segments</source>
        <translation>航段</translation>
    </message>
    <message>
        <source>Mean [m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>p90 [m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Max [m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Glitch precision</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Glitch recall</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Rerun the analysis with each strategy and compare them over the points they all estimate</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Compare the paper's method with the alternatives over the same points.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open an experiment with RF estimates first.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Over the %1 of %2 paired points that every strategy estimates; glitches: RF error over %3 m (%4). Computed in %5 ms.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The experiment changed since this comparison: Compare again to update it.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Comparing the strategies…</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::TimelineView</name>
    <message>
        <source>Move end of %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Set %1 to %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Split here</source>
        <translation>在此拆分</translation>
    </message>
    <message>
        <source>Merge with next</source>
        <translation>与下一段合并</translation>
    </message>
    <message>
        <source>Delete segment</source>
        <translation>删除航段</translation>
    </message>
    <message>
        <source>No segment here</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Show whole flight</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Click: select the segment and the nearest point · double-click or S: split there · drag a boundary: move it · drag: select a time span · right-click: model, split, merge, delete · wheel or Ctrl+drag: zoom time · Shift+drag: pan · Home: whole flight</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No segment at %1 s to split</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot split %1 at %2 s: both parts must be at least 0.5 s long</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Split %1 at %2 s: new segment %3 — Ctrl+Z to undo</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Point at a segment (or select a point) to split there</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Renumber segments</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Span %1–%2 s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Zoom to span</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Split at both ends</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Set model for the span</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Nothing to split: the span's ends are not inside segments, or too close to their boundaries</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Split at %1 s and %2 s (%n split(s)) — Ctrl+Z to undo</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
    <message>
        <source>Nothing to change: no segment in %1–%2 s, or all are %3 already</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%n segment(s) in %1–%2 s set to %3 — Ctrl+Z to undo</source>
        <translation type="unfinished">
            <numerusform />
        </translation>
    </message>
    <message>
        <source>Span %1–%2 s: right-click inside it to zoom to it, split at both ends or set a model for it</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::TrajectoryView</name>
    <message>
        <source>EKF on raw data</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>EKF on clean data</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Colour truth by segment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fit trajectory</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Basemap…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Draw a georeferenced raster (GeoTIFF, any CRS) under the trajectory</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Basemap</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Georeferenced rasters (*.tif *.tiff *.jp2 *.png *.jpg *.vrt *.img);;All files (*)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Remove Basemap</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The basemap cannot be drawn: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Click: select the nearest RF estimate · wheel or Ctrl+drag: zoom · drag: pan · Shift+drag: measure a distance (Escape clears) · Home or double-click on empty space: fit the trajectory</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Reading the basemap %1…</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>skytrace::WelcomePage</name>
    <message>
        <source>&lt;h2&gt;No experiment open&lt;/h2&gt;</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open a project, import a truth log, RF estimates and sensor positions, or look at the demo flight. Files can also be dropped on the window.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&lt;b&gt;Recent files&lt;/b&gt;</source>
        <translation type="unfinished" />
    </message>
</context>
</TS>