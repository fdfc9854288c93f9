<!--
  Training sled of the Ice House and Oval experiments (Poirier 2011, ch. 5): the frame of a
  real bobsleigh, no cowling, no crew, with a cylindrical plastic box in its centre that
  holds weight plates under a constant cross-section (p. 116).

  Sled frame: x forward, y left, z up; origin on the ice midway between the axles.
  Sources and assumptions (docs/sled.md):
    * mass 123 kg, 56 % of it on the rear runners (p. 66, fig. 3.10; p. 116): the box
      body is moved along x by models.sled.build_sled_spec to put the centre of mass there;
    * runner rocker 34 m and cross-sectional radius 4.75 mm (p. 116);
    * added mass 0, 30, 60 or 70 kg in the box (p. 116, pp. 129-130), placed at the
      sled's centre of mass so that the weight distribution does not change (assumption);
    * axle distance 1.69 m and gauge 0.67 m as the race sled (it is the frame of a real
      bobsleigh; assumption); mass split between parts is an assumption.
-->
<mujoco model="sled_training">
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <option timestep="0.001" gravity="0 0 -9.81" integrator="Euler">
    <flag energy="enable"/>
  </option>

  <default>
    <default class="sled">
      <joint damping="0"/>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2" density="0"/>
      </default>
      <default class="collision">
        <geom contype="1" conaffinity="1" condim="1" group="3" density="0"/>
      </default>
      <default class="runner_site">
        <site type="box" size="0.08 0.02 0.02" group="4"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="sled" childclass="sled" pos="0 0 0">
      <freejoint name="root"/>
      <!-- rear frame -->
      <inertial pos="-0.45 0 0.20" mass="33" diaginertia="1.9 5.2 6.0"/>
      <geom name="frame_rear" class="visual" type="box" size="0.60 0.36 0.03" pos="-0.45 0 0.20" rgba="0.4 0.4 0.45 1"/>

      <body name="box" pos="-0.10 0 0.30">
        <inertial pos="0 0 0" mass="15" diaginertia="0.40 0.40 0.40"/>
        <geom name="box_shell" class="visual" type="cylinder" size="0.20 0.15" rgba="0.9 0.9 0.9 1"/>
        <body name="added_mass" pos="0 0 0">
          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
        </body>
      </body>

      <body name="rear_axle" pos="-0.845 0 0">
        <inertial pos="0 0 0.08" mass="25" diaginertia="2.8 1.3 4.1"/>
        <geom name="axle_rear" class="visual" type="box" size="0.04 0.36 0.03" pos="0 0 0.12" rgba="0.3 0.3 0.3 1"/>
        <geom name="blade_RL" class="visual" type="box" size="0.40 0.004 0.04" pos="0 0.335 0.045" rgba="0.7 0.7 0.75 1"/>
        <geom name="blade_RR" class="visual" type="box" size="0.40 0.004 0.04" pos="0 -0.335 0.045" rgba="0.7 0.7 0.75 1"/>
        <geom name="runner_RL" class="collision" type="capsule" size="0.00475 0.05" pos="0 0.335 0.00475" euler="0 1.5707963267948966 0"/>
        <geom name="runner_RR" class="collision" type="capsule" size="0.00475 0.05" pos="0 -0.335 0.00475" euler="0 1.5707963267948966 0"/>
        <site name="site_RL" class="runner_site" pos="0 0.335 0.00475"/>
        <site name="site_RR" class="runner_site" pos="0 -0.335 0.00475"/>
      </body>

      <body name="front" pos="0.55 0 0.20">
        <!-- longitudinal roll articulation between the front and rear halves -->
        <joint name="roll" type="hinge" axis="1 0 0" damping="20"/>
        <inertial pos="0.05 0 0.0" mass="25" diaginertia="0.9 0.9 1.5"/>
        <geom name="frame_front" class="visual" type="box" size="0.35 0.36 0.03" pos="0.05 0 0" rgba="0.4 0.4 0.45 1"/>

        <body name="front_axle" pos="0.295 0 -0.20">
          <!-- steering hinge, held straight by a stiff spring on straights -->
          <joint name="steer" type="hinge" axis="0 0 1" stiffness="5000" damping="200"/>
          <inertial pos="0 0 0.08" mass="25" diaginertia="2.8 1.3 4.1"/>
          <geom name="axle_front" class="visual" type="box" size="0.04 0.36 0.03" pos="0 0 0.12" rgba="0.3 0.3 0.3 1"/>
          <geom name="blade_FL" class="visual" type="box" size="0.40 0.004 0.04" pos="0 0.335 0.045" rgba="0.7 0.7 0.75 1"/>
          <geom name="blade_FR" class="visual" type="box" size="0.40 0.004 0.04" pos="0 -0.335 0.045" rgba="0.7 0.7 0.75 1"/>
          <geom name="runner_FL" class="collision" type="capsule" size="0.00475 0.05" pos="0 0.335 0.00475" euler="0 1.5707963267948966 0"/>
          <geom name="runner_FR" class="collision" type="capsule" size="0.00475 0.05" pos="0 -0.335 0.00475" euler="0 1.5707963267948966 0"/>
          <site name="site_FL" class="runner_site" pos="0 0.335 0.00475"/>
          <site name="site_FR" class="runner_site" pos="0 -0.335 0.00475"/>
        </body>
      </body>
    </body>
  </worldbody>

  <keyframe>
    <key name="home" qpos="0 0 0 1 0 0 0 0 0"/>
  </keyframe>
</mujoco>
