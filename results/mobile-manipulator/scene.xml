<?xml version="1.0" encoding="utf-8"?>
<mujoco model="scene">
  <!-- The base on a floor whose friction is the tyre-floor coefficient mu. Open with: python -m mujoco.viewer with this file as its mjcf. -->
  <include file="mobile_manipulator.xml"/>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="0 0 0.05" friction="0.8 0.005 0.0001" rgba="0.8 0.8 0.75 1"/>
  </worldbody>
</mujoco>
