<?xml version="1.0" encoding="utf-8"?>
<mujoco model="tidybot-motor-choice">
  <!-- Written by isocaster export: the physical model's bodies, hinges, rotor ties and actuators. Open scene.xml, which adds the floor. -->
  <compiler angle="radian" inertiafromgeom="false"/>
  <option gravity="0 0 -9.81"/>
  <worldbody>
    <body name="chassis" pos="0 0 0">
      <freejoint name="chassis"/>
      <inertial pos="0 0 0.2" mass="44" diaginertia="0.76725 0.76725 1.5345"/>
      <geom name="chassis_com" type="sphere" size="0.02" pos="0 0 0.2" contype="0" conaffinity="0" rgba="0.3 0.4 0.8 0.6"/>
      <body name="caster1_drive_rotor" pos="-0.19014796323802227 0.17014810512148446 0.08">
        <joint name="caster1_drive_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="2.94e-5 1e-14 2.94e-5"/>
      </body>
      <body name="caster1_steer_rotor" pos="-0.19014796323802227 0.17014810512148446 0.08">
        <joint name="caster1_steer_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="2.68e-5 1e-14 2.68e-5"/>
      </body>
      <body name="caster1_fork" pos="-0.19014796323802227 0.17014810512148446 0.04" quat="0.934133476549549 0 0 -0.35692386861829956">
        <joint name="caster1_steer" type="hinge" axis="0 0 -1" damping="0.01"/>
        <inertial pos="0 0 0" mass="0.8" diaginertia="0.0007733333333333334 0.0007733333333333334 0.0007733333333333334"/>
        <geom name="caster1_fork" type="capsule" fromto="0 0 0.04 -0.05 0 0" size="0.004" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>
        <body name="caster1_wheel" pos="-0.05 0 0">
          <joint name="caster1_wheel" type="hinge" axis="0 1 0" damping="0.01"/>
          <inertial pos="0 0 0" mass="0.3" diaginertia="0.00014249999999999997 0.00024 0.00014249999999999997"/>
          <geom name="caster1_wheel" type="cylinder" size="0.04 0.015" zaxis="0 1 0" friction="0.8 0.005 0.0001" rgba="0.15 0.15 0.15 1"/>
          <site name="caster1_contact" pos="0 0 -0.04" size="0.004"/>
        </body>
      </body>
      <body name="caster2_drive_rotor" pos="0.19014796323802227 0.17014810512148448 0.08">
        <joint name="caster2_drive_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="2.94e-5 1e-14 2.94e-5"/>
      </body>
      <body name="caster2_steer_rotor" pos="0.19014796323802227 0.17014810512148448 0.08">
        <joint name="caster2_steer_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="2.68e-5 1e-14 2.68e-5"/>
      </body>
      <body name="caster2_fork" pos="0.19014796323802227 0.17014810512148448 0.04" quat="0.35692386861829956 0 0 -0.934133476549549">
        <joint name="caster2_steer" type="hinge" axis="0 0 -1" damping="0.01"/>
        <inertial pos="0 0 0" mass="0.8" diaginertia="0.0007733333333333334 0.0007733333333333334 0.0007733333333333334"/>
        <geom name="caster2_fork" type="capsule" fromto="0 0 0.04 -0.05 0 0" size="0.004" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>
        <body name="caster2_wheel" pos="-0.05 0 0">
          <joint name="caster2_wheel" type="hinge" axis="0 1 0" damping="0.01"/>
          <inertial pos="0 0 0" mass="0.3" diaginertia="0.00014249999999999997 0.00024 0.00014249999999999997"/>
          <geom name="caster2_wheel" type="cylinder" size="0.04 0.015" zaxis="0 1 0" friction="0.8 0.005 0.0001" rgba="0.15 0.15 0.15 1"/>
          <site name="caster2_contact" pos="0 0 -0.04" size="0.004"/>
        </body>
      </body>
      <body name="caster3_drive_rotor" pos="0.19014796323802233 -0.17014810512148443 0.08">
        <joint name="caster3_drive_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="2.94e-5 1e-14 2.94e-5"/>
      </body>
      <body name="caster3_steer_rotor" pos="0.19014796323802233 -0.17014810512148443 0.08">
        <joint name="caster3_steer_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="2.68e-5 1e-14 2.68e-5"/>
      </body>
      <body name="caster3_fork" pos="0.19014796323802233 -0.17014810512148443 0.04" quat="-0.35692386861829944 0 0 -0.934133476549549">
        <joint name="caster3_steer" type="hinge" axis="0 0 -1" damping="0.01"/>
        <inertial pos="0 0 0" mass="0.8" diaginertia="0.0007733333333333334 0.0007733333333333334 0.0007733333333333334"/>
        <geom name="caster3_fork" type="capsule" fromto="0 0 0.04 -0.05 0 0" size="0.004" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>
        <body name="caster3_wheel" pos="-0.05 0 0">
          <joint name="caster3_wheel" type="hinge" axis="0 1 0" damping="0.01"/>
          <inertial pos="0 0 0" mass="0.3" diaginertia="0.00014249999999999997 0.00024 0.00014249999999999997"/>
          <geom name="caster3_wheel" type="cylinder" size="0.04 0.015" zaxis="0 1 0" friction="0.8 0.005 0.0001" rgba="0.15 0.15 0.15 1"/>
          <site name="caster3_contact" pos="0 0 -0.04" size="0.004"/>
        </body>
      </body>
      <body name="caster4_drive_rotor" pos="-0.19014796323802233 -0.1701481051214844 0.08">
        <joint name="caster4_drive_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="2.94e-5 1e-14 2.94e-5"/>
      </body>
      <body name="caster4_steer_rotor" pos="-0.19014796323802233 -0.1701481051214844 0.08">
        <joint name="caster4_steer_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="2.68e-5 1e-14 2.68e-5"/>
      </body>
      <body name="caster4_fork" pos="-0.19014796323802233 -0.1701481051214844 0.04" quat="-0.934133476549549 0 0 -0.3569238686182994">
        <joint name="caster4_steer" type="hinge" axis="0 0 -1" damping="0.01"/>
        <inertial pos="0 0 0" mass="0.8" diaginertia="0.0007733333333333334 0.0007733333333333334 0.0007733333333333334"/>
        <geom name="caster4_fork" type="capsule" fromto="0 0 0.04 -0.05 0 0" size="0.004" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>
        <body name="caster4_wheel" pos="-0.05 0 0">
          <joint name="caster4_wheel" type="hinge" axis="0 1 0" damping="0.01"/>
          <inertial pos="0 0 0" mass="0.3" diaginertia="0.00014249999999999997 0.00024 0.00014249999999999997"/>
          <geom name="caster4_wheel" type="cylinder" size="0.04 0.015" zaxis="0 1 0" friction="0.8 0.005 0.0001" rgba="0.15 0.15 0.15 1"/>
          <site name="caster4_contact" pos="0 0 -0.04" size="0.004"/>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="caster1_drive_rotor">
      <joint joint="caster1_drive_rotor" coef="1"/>
      <joint joint="caster1_steer" coef="3.571"/>
      <joint joint="caster1_wheel" coef="-8.14"/>
    </fixed>
    <fixed name="caster1_steer_rotor">
      <joint joint="caster1_steer_rotor" coef="1"/>
      <joint joint="caster1_steer" coef="-12.8"/>
    </fixed>
    <fixed name="caster1_drive">
      <joint joint="caster1_wheel" coef="8.14"/>
      <joint joint="caster1_steer" coef="-3.571"/>
    </fixed>
    <fixed name="caster2_drive_rotor">
      <joint joint="caster2_drive_rotor" coef="1"/>
      <joint joint="caster2_steer" coef="3.571"/>
      <joint joint="caster2_wheel" coef="-8.14"/>
    </fixed>
    <fixed name="caster2_steer_rotor">
      <joint joint="caster2_steer_rotor" coef="1"/>
      <joint joint="caster2_steer" coef="-12.8"/>
    </fixed>
    <fixed name="caster2_drive">
      <joint joint="caster2_wheel" coef="8.14"/>
      <joint joint="caster2_steer" coef="-3.571"/>
    </fixed>
    <fixed name="caster3_drive_rotor">
      <joint joint="caster3_drive_rotor" coef="1"/>
      <joint joint="caster3_steer" coef="3.571"/>
      <joint joint="caster3_wheel" coef="-8.14"/>
    </fixed>
    <fixed name="caster3_steer_rotor">
      <joint joint="caster3_steer_rotor" coef="1"/>
      <joint joint="caster3_steer" coef="-12.8"/>
    </fixed>
    <fixed name="caster3_drive">
      <joint joint="caster3_wheel" coef="8.14"/>
      <joint joint="caster3_steer" coef="-3.571"/>
    </fixed>
    <fixed name="caster4_drive_rotor">
      <joint joint="caster4_drive_rotor" coef="1"/>
      <joint joint="caster4_steer" coef="3.571"/>
      <joint joint="caster4_wheel" coef="-8.14"/>
    </fixed>
    <fixed name="caster4_steer_rotor">
      <joint joint="caster4_steer_rotor" coef="1"/>
      <joint joint="caster4_steer" coef="-12.8"/>
    </fixed>
    <fixed name="caster4_drive">
      <joint joint="caster4_wheel" coef="8.14"/>
      <joint joint="caster4_steer" coef="-3.571"/>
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
    <motor name="caster1_drive" tendon="caster1_drive" gear="1" ctrllimited="true" ctrlrange="-0.11108968177434908 0.11108968177434908"/>
    <motor name="caster1_steer" joint="caster1_steer" gear="12.8" ctrllimited="true" ctrlrange="-0.7063772954924876 0.7063772954924876"/>
    <motor name="caster2_drive" tendon="caster2_drive" gear="1" ctrllimited="true" ctrlrange="-0.11108968177434908 0.11108968177434908"/>
    <motor name="caster2_steer" joint="caster2_steer" gear="12.8" ctrllimited="true" ctrlrange="-0.7063772954924876 0.7063772954924876"/>
    <motor name="caster3_drive" tendon="caster3_drive" gear="1" ctrllimited="true" ctrlrange="-0.11108968177434908 0.11108968177434908"/>
    <motor name="caster3_steer" joint="caster3_steer" gear="12.8" ctrllimited="true" ctrlrange="-0.7063772954924876 0.7063772954924876"/>
    <motor name="caster4_drive" tendon="caster4_drive" gear="1" ctrllimited="true" ctrlrange="-0.11108968177434908 0.11108968177434908"/>
    <motor name="caster4_steer" joint="caster4_steer" gear="12.8" ctrllimited="true" ctrlrange="-0.7063772954924876 0.7063772954924876"/>
  </actuator>
</mujoco>
