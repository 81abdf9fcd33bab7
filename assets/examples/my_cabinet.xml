<!-- A hand-written object: a base cabinet whose door opens to the right (hinge on the
     robot's right), with a vertical bar handle. See docs/objects.md. -->
<mujoco model="my_cabinet">
  <compiler angle="radian" autolimits="true"/>
  <asset>
    <material name="my_wood" rgba="0.7 0.55 0.4 1"/>
    <material name="my_steel" rgba="0.2 0.2 0.22 1"/>
  </asset>
  <worldbody>
    <!-- The carcass: open-front box 0.4 m deep behind the door (x from 0.023 to 0.423). -->
    <geom name="my_side_l" type="box" pos="0.223 0.191 0.55" size="0.2 0.009 0.25" material="my_wood" contype="2" conaffinity="3"/>
    <geom name="my_side_r" type="box" pos="0.223 -0.191 0.55" size="0.2 0.009 0.25" material="my_wood" contype="2" conaffinity="3"/>
    <geom name="my_top" type="box" pos="0.223 0 0.791" size="0.2 0.182 0.009" material="my_wood" contype="2" conaffinity="3"/>
    <geom name="my_bottom" type="box" pos="0.223 0 0.309" size="0.2 0.182 0.009" material="my_wood" contype="2" conaffinity="3"/>
    <geom name="my_back" type="box" pos="0.414 0 0.55" size="0.009 0.182 0.232" material="my_wood" contype="2" conaffinity="3"/>
    <geom name="my_plinth" type="box" pos="0.24 0 0.15" size="0.16 0.18 0.15" material="my_wood" contype="2" conaffinity="3"/>
    <!-- The door: hinge along the panel's back right edge (x = 0.02, y = -0.2), axis +z. -->
    <body name="my_door" pos="0.02 -0.2 0.55">
      <inertial pos="-0.01 0.2 0" mass="1.5" diaginertia="0.05125 0.0313 0.02005"/>
      <joint name="my_hinge" type="hinge" axis="0 0 1" range="0 1.6" damping="0.2" frictionloss="0.4"
             stiffness="0.2" springref="-0.05" armature="0.01"/>
      <geom name="my_panel" type="box" pos="-0.01 0.2 0" size="0.01 0.2 0.25" material="my_wood" contype="2" conaffinity="3"/>
      <geom name="handle_bar" type="cylinder" fromto="-0.065 0.35 -0.1 -0.065 0.35 0.1" size="0.01" material="my_steel" contype="2" conaffinity="3"/>
      <geom name="handle_post_low" type="cylinder" fromto="-0.02 0.35 -0.07 -0.065 0.35 -0.07" size="0.006" material="my_steel" contype="2" conaffinity="3"/>
      <geom name="handle_post_high" type="cylinder" fromto="-0.02 0.35 0.07 -0.065 0.35 0.07" size="0.006" material="my_steel" contype="2" conaffinity="3"/>
    </body>
  </worldbody>
</mujoco>
