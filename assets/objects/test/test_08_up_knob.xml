<mujoco model="test_08_up_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.55 0.38 0.24 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.86 0.8 0.7 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.33 0.228 0.144 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22265 0.22025 0.69235" size="0.20035 0.009 0.19215" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22265 -0.22025 0.69235" size="0.20035 0.009 0.19215" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22265 0 0.5092" size="0.20035 0.21125 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22265 0 0.8755" size="0.20035 0.21125 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.414 0 0.69235" size="0.009 0.21125 0.17415" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.438 0 0.7" size="0.015 0.57925 0.7" />
    <body name="obj_part" pos="0.0193 0 0.8845">
      <inertial pos="-0.012033 0.000974 -0.196016" mass="0.8878" fullinertia="0.025236 0.010654 0.014812 0.000035 -0.000137 0.000056" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 1 0" range="0 1.3735" damping="0.2314" frictionloss="0.297" stiffness="0.075" springref="-0.0072" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00965 0 -0.19215" size="0.00965 0.22925 0.19215" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0193 0.0173 -0.2608 -0.04895 0.0173 -0.2608" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.04895 0.0173 -0.2608 -0.06205 0.0173 -0.2608" size="0.02025" />
    </body>
  </worldbody>
</mujoco>
