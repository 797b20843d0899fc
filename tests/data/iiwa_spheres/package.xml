<?xml version="1.0"?>
<package format="2">
  <name>iiwa_spheres</name>
  <version>0.1.0</version>
  <description>A test robot for ajar, written the way public arm descriptions are.</description>
  <maintainer email="ajar@example.org">ajar</maintainer>
  <license>BSD-3-Clause</license>
</package>
