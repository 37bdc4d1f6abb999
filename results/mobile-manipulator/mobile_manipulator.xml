<?xml version="1.0" encoding="utf-8"?>
<mujoco model="mobile-manipulator">
  <!-- Written by isocaster export: the physical model's bodies, hinges, rotor ties and actuators. Open scene.xml, which adds the floor. -->
  <compiler angle="radian" inertiafromgeom="false"/>
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <body name="chassis" pos="0 0 0">
      <freejoint name="chassis"/>
      <inertial pos="0 0 0.325" mass="60" diaginertia="1.425 1.425 2.85"/>
      <geom name="chassis_com" type="sphere" size="0.03650141648860489" pos="0 0 0.325" contype="0" conaffinity="0" rgba="0.3 0.4 0.8 0.6"/>
      <body name="caster1_steer_rotor" pos="-0.20079529235867885 0.20079529235867882 0.14600566595441955">
        <joint name="caster1_steer_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="5.8e-5 1e-14 5.8e-5"/>
      </body>
      <body name="caster1_fork" pos="-0.20079529235867885 0.20079529235867882 0.07300283297720978" quat="0.9238795325112867 0 0 -0.3826834323650898">
        <joint name="caster1_steer" type="hinge" axis="0 0 -1" damping="0.01"/>
        <inertial pos="0 0 0" mass="0.9" diaginertia="0.000519706021702379 0.000519706021702379 0.000519706021702379"/>
        <geom name="caster1_fork" type="capsule" fromto="0 0 0.07300283297720978 -0.02 0 0" size="0.0073002832977209775" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>
        <body name="caster1_drive_rotor" pos="0 0 0.03650141648860489">
          <joint name="caster1_drive_rotor" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="1e-14" diaginertia="5.8e-5 5.8e-5 1e-14"/>
        </body>
        <body name="caster1_wheel" pos="-0.02 0 0">
          <joint name="caster1_wheel" type="hinge" axis="0 1 0" damping="0.01"/>
          <inertial pos="0 0 0" mass="0.6" diaginertia="0.0008444120434047582 0.0015988240868095162 0.0008444120434047582"/>
          <geom name="caster1_wheel" type="cylinder" size="0.07300283297720978 0.015" zaxis="0 1 0" friction="0.8 0.005 0.0001" rgba="0.15 0.15 0.15 1"/>
          <site name="caster1_contact" pos="0 0 -0.07300283297720978" size="0.0073002832977209775"/>
        </body>
      </body>
      <body name="caster2_steer_rotor" pos="0.20079529235867882 0.20079529235867885 0.14600566595441955">
        <joint name="caster2_steer_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="5.8e-5 1e-14 5.8e-5"/>
      </body>
      <body name="caster2_fork" pos="0.20079529235867882 0.20079529235867885 0.07300283297720978" quat="0.38268343236508984 0 0 -0.9238795325112867">
        <joint name="caster2_steer" type="hinge" axis="0 0 -1" damping="0.01"/>
        <inertial pos="0 0 0" mass="0.9" diaginertia="0.000519706021702379 0.000519706021702379 0.000519706021702379"/>
        <geom name="caster2_fork" type="capsule" fromto="0 0 0.07300283297720978 -0.02 0 0" size="0.0073002832977209775" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>
        <body name="caster2_drive_rotor" pos="0 0 0.03650141648860489">
          <joint name="caster2_drive_rotor" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="1e-14" diaginertia="5.8e-5 5.8e-5 1e-14"/>
        </body>
        <body name="caster2_wheel" pos="-0.02 0 0">
          <joint name="caster2_wheel" type="hinge" axis="0 1 0" damping="0.01"/>
          <inertial pos="0 0 0" mass="0.6" diaginertia="0.0008444120434047582 0.0015988240868095162 0.0008444120434047582"/>
          <geom name="caster2_wheel" type="cylinder" size="0.07300283297720978 0.015" zaxis="0 1 0" friction="0.8 0.005 0.0001" rgba="0.15 0.15 0.15 1"/>
          <site name="caster2_contact" pos="0 0 -0.07300283297720978" size="0.0073002832977209775"/>
        </body>
      </body>
      <body name="caster3_steer_rotor" pos="0.2007952923586789 -0.20079529235867882 0.14600566595441955">
        <joint name="caster3_steer_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="5.8e-5 1e-14 5.8e-5"/>
      </body>
      <body name="caster3_fork" pos="0.2007952923586789 -0.20079529235867882 0.07300283297720978" quat="-0.3826834323650897 0 0 -0.9238795325112867">
        <joint name="caster3_steer" type="hinge" axis="0 0 -1" damping="0.01"/>
        <inertial pos="0 0 0" mass="0.9" diaginertia="0.000519706021702379 0.000519706021702379 0.000519706021702379"/>
        <geom name="caster3_fork" type="capsule" fromto="0 0 0.07300283297720978 -0.02 0 0" size="0.0073002832977209775" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>
        <body name="caster3_drive_rotor" pos="0 0 0.03650141648860489">
          <joint name="caster3_drive_rotor" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="1e-14" diaginertia="5.8e-5 5.8e-5 1e-14"/>
        </body>
        <body name="caster3_wheel" pos="-0.02 0 0">
          <joint name="caster3_wheel" type="hinge" axis="0 1 0" damping="0.01"/>
          <inertial pos="0 0 0" mass="0.6" diaginertia="0.0008444120434047582 0.0015988240868095162 0.0008444120434047582"/>
          <geom name="caster3_wheel" type="cylinder" size="0.07300283297720978 0.015" zaxis="0 1 0" friction="0.8 0.005 0.0001" rgba="0.15 0.15 0.15 1"/>
          <site name="caster3_contact" pos="0 0 -0.07300283297720978" size="0.0073002832977209775"/>
        </body>
      </body>
      <body name="caster4_steer_rotor" pos="-0.2007952923586788 -0.2007952923586789 0.14600566595441955">
        <joint name="caster4_steer_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="5.8e-5 1e-14 5.8e-5"/>
      </body>
      <body name="caster4_fork" pos="-0.2007952923586788 -0.2007952923586789 0.07300283297720978" quat="-0.9238795325112867 0 0 -0.3826834323650899">
        <joint name="caster4_steer" type="hinge" axis="0 0 -1" damping="0.01"/>
        <inertial pos="0 0 0" mass="0.9" diaginertia="0.000519706021702379 0.000519706021702379 0.000519706021702379"/>
        <geom name="caster4_fork" type="capsule" fromto="0 0 0.07300283297720978 -0.02 0 0" size="0.0073002832977209775" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>
        <body name="caster4_drive_rotor" pos="0 0 0.03650141648860489">
          <joint name="caster4_drive_rotor" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="1e-14" diaginertia="5.8e-5 5.8e-5 1e-14"/>
        </body>
        <body name="caster4_wheel" pos="-0.02 0 0">
          <joint name="caster4_wheel" type="hinge" axis="0 1 0" damping="0.01"/>
          <inertial pos="0 0 0" mass="0.6" diaginertia="0.0008444120434047582 0.0015988240868095162 0.0008444120434047582"/>
          <geom name="caster4_wheel" type="cylinder" size="0.07300283297720978 0.015" zaxis="0 1 0" friction="0.8 0.005 0.0001" rgba="0.15 0.15 0.15 1"/>
          <site name="caster4_contact" pos="0 0 -0.07300283297720978" size="0.0073002832977209775"/>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="caster1_drive_rotor">
      <joint joint="caster1_drive_rotor" coef="1"/>
      <joint joint="caster1_wheel" coef="-34.902150878444296"/>
    </fixed>
    <fixed name="caster1_steer_rotor">
      <joint joint="caster1_steer_rotor" coef="1"/>
      <joint joint="caster1_steer" coef="-7.176981583277554"/>
    </fixed>
    <fixed name="caster2_drive_rotor">
      <joint joint="caster2_drive_rotor" coef="1"/>
      <joint joint="caster2_wheel" coef="-34.902150878444296"/>
    </fixed>
    <fixed name="caster2_steer_rotor">
      <joint joint="caster2_steer_rotor" coef="1"/>
      <joint joint="caster2_steer" coef="-7.176981583277554"/>
    </fixed>
    <fixed name="caster3_drive_rotor">
      <joint joint="caster3_drive_rotor" coef="1"/>
      <joint joint="caster3_wheel" coef="-34.902150878444296"/>
    </fixed>
    <fixed name="caster3_steer_rotor">
      <joint joint="caster3_steer_rotor" coef="1"/>
      <joint joint="caster3_steer" coef="-7.176981583277554"/>
    </fixed>
    <fixed name="caster4_drive_rotor">
      <joint joint="caster4_drive_rotor" coef="1"/>
      <joint joint="caster4_wheel" coef="-34.902150878444296"/>
    </fixed>
    <fixed name="caster4_steer_rotor">
      <joint joint="caster4_steer_rotor" coef="1"/>
      <joint joint="caster4_steer" coef="-7.176981583277554"/>
    </fixed>
  </tendon>
  <equality>
    <tendon name="caster1_drive_rotor" tendon1="caster1_drive_rotor" polycoef="0 0 0 0 0"/>
    <tendon name="caster1_steer_rotor" tendon1="caster1_steer_rotor" polycoef="0 0 0 0 0"/>
    <tendon name="caster2_drive_rotor" tendon1="caster2_drive_rotor" polycoef="0 0 0 0 0"/>
    <tendon name="caster2_steer_rotor" tendon1="caster2_steer_rotor" polycoef="0 0 0 0 0"/>
    <tendon name="caster3_drive_rotor" tendon1="caster3_drive_rotor" polycoef="0 0 0 0 0"/>
    <tendon name="caster3_steer_rotor" tendon1="caster3_steer_rotor" polycoef="0 0 0 0 0"/>
    <tendon name="caster4_drive_rotor" tendon1="caster4_drive_rotor" polycoef="0 0 0 0 0"/>
    <tendon name="caster4_steer_rotor" tendon1="caster4_steer_rotor" polycoef="0 0 0 0 0"/>
  </equality>
  <actuator>
    <motor name="caster1_drive" joint="caster1_wheel" gear="34.902150878444296" ctrllimited="true" ctrlrange="-0.7402494802494801 0.7402494802494801"/>
    <motor name="caster1_steer" joint="caster1_steer" gear="7.176981583277554" ctrllimited="true" ctrlrange="-0.7401648351648351 0.7401648351648351"/>
    <motor name="caster2_drive" joint="caster2_wheel" gear="34.902150878444296" ctrllimited="true" ctrlrange="-0.7402494802494801 0.7402494802494801"/>
    <motor name="caster2_steer" joint="caster2_steer" gear="7.176981583277554" ctrllimited="true" ctrlrange="-0.7401648351648351 0.7401648351648351"/>
    <motor name="caster3_drive" joint="caster3_wheel" gear="34.902150878444296" ctrllimited="true" ctrlrange="-0.7402494802494801 0.7402494802494801"/>
    <motor name="caster3_steer" joint="caster3_steer" gear="7.176981583277554" ctrllimited="true" ctrlrange="-0.7401648351648351 0.7401648351648351"/>
    <motor name="caster4_drive" joint="caster4_wheel" gear="34.902150878444296" ctrllimited="true" ctrlrange="-0.7402494802494801 0.7402494802494801"/>
    <motor name="caster4_steer" joint="caster4_steer" gear="7.176981583277554" ctrllimited="true" ctrlrange="-0.7401648351648351 0.7401648351648351"/>
  </actuator>
</mujoco>
