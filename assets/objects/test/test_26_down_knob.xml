<mujoco model="test_26_down_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.55 0.38 0.24 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.58 0.64 0.5 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.33 0.228 0.144 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22205 0.20085 0.40685" size="0.19915 0.009 0.20615" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22205 -0.20085 0.40685" size="0.19915 0.009 0.20615" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22205 0 0.2097" size="0.19915 0.19185 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22205 0 0.604" size="0.19915 0.19185 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4122 0 0.40685" size="0.009 0.19185 0.18815" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23705 0 0.10035" size="0.16415 0.18985 0.10035" />
    <body name="obj_part" pos="0.0199 0 0.2007">
      <inertial pos="-0.012184 0.002546 0.209956" mass="1.1765" fullinertia="0.033065 0.016527 0.016893 0.000151 0.000225 -0.000257" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="0 1.4124" damping="0.1654" frictionloss="0.2365" stiffness="2.8557" springref="-0.1077" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00995 0 0.20615" size="0.00995 0.20985 0.20615" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0199 0.0599 0.2957 -0.0633 0.0599 0.2957" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0633 0.0599 0.2957 -0.0733 0.0599 0.2957" size="0.0238" />
    </body>
  </worldbody>
</mujoco>
