<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.skytrace.Skytrace</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>Skytrace</name>
  <summary>Workbench for passive-RF drone localization experiments</summary>
  <developer_name>The Skytrace developers</developer_name>
  <description>
    <p>
      Skytrace lines up a drone's GPS log with the position estimates of a passive RF sensor
      network, measures the localization error, and runs an extended Kalman filter per flight
      segment with a constant-velocity, constant-acceleration or constant-turn motion model.
    </p>
    <p>
      It produces paper-ready figures and tables and runs the same analysis headless for batches.
    </p>
  </description>
  <launchable type="desktop-id">io.github.skytrace.Skytrace.desktop</launchable>
  <url type="homepage">https://github.com/skytrace/skytrace</url>
  <provides>
    <binary>skytrace</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-14"/>
  </releases>
</component>
