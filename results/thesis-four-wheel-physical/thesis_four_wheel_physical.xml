<?xml version="1.0" encoding="utf-8"?>
<mujoco model="thesis-four-wheel-physical">
  <!-- Written by isocaster export: the physical model's bodies, hinges, rotor ties and actuators. Open scene.xml, which adds the floor. -->
  <compiler angle="radian" inertiafromgeom="false"/>
  <option gravity="0 0 -9.8"/>
  <worldbody>
    <body name="chassis" pos="0 0 0">
      <freejoint name="chassis"/>
      <inertial pos="0 0 0.3" mass="300" diaginertia="6.2447915 6.2447915 12.489583"/>
      <geom name="chassis_com" type="sphere" size="0.02291831180523357" pos="0 0 0.3" contype="0" conaffinity="0" rgba="0.3 0.4 0.8 0.6"/>
      <body name="caster1_steer_rotor" pos="-0.325 0 0.09167324722093428">
        <joint name="caster1_steer_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="1.8e-5 1e-14 1.8e-5"/>
      </body>
      <body name="caster1_fork" pos="-0.325 0 0.04583662361046714" quat="1 0 0 -0">
        <joint name="caster1_steer" type="hinge" axis="0 0 -1" damping="0.01"/>
        <inertial pos="0 0 0" mass="3" diaginertia="0.01052524901600191 0.01052524901600191 0.01052524901600191"/>
        <geom name="caster1_fork" type="capsule" fromto="0 0 0.04583662361046714 -0.1 0 0" size="0.004583662361046715" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>
        <body name="caster1_drive_rotor" pos="0 0 0.02291831180523357">
          <joint name="caster1_drive_rotor" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="1e-14" diaginertia="0.00012 0.00012 1e-14"/>
        </body>
        <body name="caster1_wheel" pos="-0.1 0 0">
          <joint name="caster1_wheel" type="hinge" axis="0 1 0" damping="0.01"/>
          <inertial pos="0 0 0" mass="1" diaginertia="0.0006002490160019084 0.0010504980320038169 0.0006002490160019084"/>
          <geom name="caster1_wheel" type="cylinder" size="0.04583662361046714 0.015" zaxis="0 1 0" friction="0.8 0.005 0.0001" rgba="0.15 0.15 0.15 1"/>
          <site name="caster1_contact" pos="0 0 -0.04583662361046714" size="0.004583662361046715"/>
        </body>
      </body>
      <body name="caster2_steer_rotor" pos="-1.9900510486144492e-17 0.325 0.09167324722093428">
        <joint name="caster2_steer_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="1.8e-5 1e-14 1.8e-5"/>
      </body>
      <body name="caster2_fork" pos="-1.9900510486144492e-17 0.325 0.04583662361046714" quat="0.7071067811865476 0 0 -0.7071067811865475">
        <joint name="caster2_steer" type="hinge" axis="0 0 -1" damping="0.01"/>
        <inertial pos="0 0 0" mass="3" diaginertia="0.01052524901600191 0.01052524901600191 0.01052524901600191"/>
        <geom name="caster2_fork" type="capsule" fromto="0 0 0.04583662361046714 -0.1 0 0" size="0.004583662361046715" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>
        <body name="caster2_drive_rotor" pos="0 0 0.02291831180523357">
          <joint name="caster2_drive_rotor" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="1e-14" diaginertia="0.00012 0.00012 1e-14"/>
        </body>
        <body name="caster2_wheel" pos="-0.1 0 0">
          <joint name="caster2_wheel" type="hinge" axis="0 1 0" damping="0.01"/>
          <inertial pos="0 0 0" mass="1" diaginertia="0.0006002490160019084 0.0010504980320038169 0.0006002490160019084"/>
          <geom name="caster2_wheel" type="cylinder" size="0.04583662361046714 0.015" zaxis="0 1 0" friction="0.8 0.005 0.0001" rgba="0.15 0.15 0.15 1"/>
          <site name="caster2_contact" pos="0 0 -0.04583662361046714" size="0.004583662361046715"/>
        </body>
      </body>
      <body name="caster3_steer_rotor" pos="0.325 3.9801020972288984e-17 0.09167324722093428">
        <joint name="caster3_steer_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="1.8e-5 1e-14 1.8e-5"/>
      </body>
      <body name="caster3_fork" pos="0.325 3.9801020972288984e-17 0.04583662361046714" quat="6.123233995736766e-17 0 0 -1">
        <joint name="caster3_steer" type="hinge" axis="0 0 -1" damping="0.01"/>
        <inertial pos="0 0 0" mass="3" diaginertia="0.01052524901600191 0.01052524901600191 0.01052524901600191"/>
        <geom name="caster3_fork" type="capsule" fromto="0 0 0.04583662361046714 -0.1 0 0" size="0.004583662361046715" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>
        <body name="caster3_drive_rotor" pos="0 0 0.02291831180523357">
          <joint name="caster3_drive_rotor" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="1e-14" diaginertia="0.00012 0.00012 1e-14"/>
        </body>
        <body name="caster3_wheel" pos="-0.1 0 0">
          <joint name="caster3_wheel" type="hinge" axis="0 1 0" damping="0.01"/>
          <inertial pos="0 0 0" mass="1" diaginertia="0.0006002490160019084 0.0010504980320038169 0.0006002490160019084"/>
          <geom name="caster3_wheel" type="cylinder" size="0.04583662361046714 0.015" zaxis="0 1 0" friction="0.8 0.005 0.0001" rgba="0.15 0.15 0.15 1"/>
          <site name="caster3_contact" pos="0 0 -0.04583662361046714" size="0.004583662361046715"/>
        </body>
      </body>
      <body name="caster4_steer_rotor" pos="5.970153145843347e-17 -0.325 0.09167324722093428">
        <joint name="caster4_steer_rotor" type="hinge" axis="0 0 1"/>
        <inertial pos="0 0 0" mass="1e-14" diaginertia="1.8e-5 1e-14 1.8e-5"/>
      </body>
      <body name="caster4_fork" pos="5.970153145843347e-17 -0.325 0.04583662361046714" quat="-0.7071067811865475 0 0 -0.7071067811865476">
        <joint name="caster4_steer" type="hinge" axis="0 0 -1" damping="0.01"/>
        <inertial pos="0 0 0" mass="3" diaginertia="0.01052524901600191 0.01052524901600191 0.01052524901600191"/>
        <geom name="caster4_fork" type="capsule" fromto="0 0 0.04583662361046714 -0.1 0 0" size="0.004583662361046715" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>
        <body name="caster4_drive_rotor" pos="0 0 0.02291831180523357">
          <joint name="caster4_drive_rotor" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="1e-14" diaginertia="0.00012 0.00012 1e-14"/>
        </body>
        <body name="caster4_wheel" pos="-0.1 0 0">
          <joint name="caster4_wheel" type="hinge" axis="0 1 0" damping="0.01"/>
          <inertial pos="0 0 0" mass="1" diaginertia="0.0006002490160019084 0.0010504980320038169 0.0006002490160019084"/>
          <geom name="caster4_wheel" type="cylinder" size="0.04583662361046714 0.015" zaxis="0 1 0" friction="0.8 0.005 0.0001" rgba="0.15 0.15 0.15 1"/>
          <site name="caster4_contact" pos="0 0 -0.04583662361046714" size="0.004583662361046715"/>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="caster1_drive_rotor">
      <joint joint="caster1_drive_rotor" coef="1"/>
      <joint joint="caster1_wheel" coef="-12"/>
    </fixed>
    <fixed name="caster1_steer_rotor">
      <joint joint="caster1_steer_rotor" coef="1"/>
      <joint joint="caster1_steer" coef="-75"/>
    </fixed>
    <fixed name="caster2_drive_rotor">
      <joint joint="caster2_drive_rotor" coef="1"/>
      <joint joint="caster2_wheel" coef="-12"/>
    </fixed>
    <fixed name="caster2_steer_rotor">
      <joint joint="caster2_steer_rotor" coef="1"/>
      <joint joint="caster2_steer" coef="-75"/>
    </fixed>
    <fixed name="caster3_drive_rotor">
      <joint joint="caster3_drive_rotor" coef="1"/>
      <joint joint="caster3_wheel" coef="-12"/>
    </fixed>
    <fixed name="caster3_steer_rotor">
      <joint joint="caster3_steer_rotor" coef="1"/>
      <joint joint="caster3_steer" coef="-75"/>
    </fixed>
    <fixed name="caster4_drive_rotor">
      <joint joint="caster4_drive_rotor" coef="1"/>
      <joint joint="caster4_wheel" coef="-12"/>
    </fixed>
    <fixed name="caster4_steer_rotor">
      <joint joint="caster4_steer_rotor" coef="1"/>
      <joint joint="caster4_steer" coef="-75"/>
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
    <motor name="caster1_drive" joint="caster1_wheel" gear="12" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="caster1_steer" joint="caster1_steer" gear="75" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="caster2_drive" joint="caster2_wheel" gear="12" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="caster2_steer" joint="caster2_steer" gear="75" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="caster3_drive" joint="caster3_wheel" gear="12" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="caster3_steer" joint="caster3_steer" gear="75" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="caster4_drive" joint="caster4_wheel" gear="12" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="caster4_steer" joint="caster4_steer" gear="75" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
