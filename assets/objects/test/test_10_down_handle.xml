<mujoco model="test_10_down_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.55 0.38 0.24 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.5 0.3 0.28 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.33 0.228 0.144 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17585 0.19295 0.64735" size="0.15455 0.009 0.19195" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17585 -0.19295 0.64735" size="0.15455 0.009 0.19195" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17585 0 0.4644" size="0.15455 0.18395 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17585 0 0.8303" size="0.15455 0.18395 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3214 0 0.64735" size="0.009 0.18395 0.17395" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3454 0 0.7" size="0.015 0.55195 0.7" />
    <body name="obj_part" pos="0.0183 0 0.4554">
      <inertial pos="-0.012762 0 0.202753" mass="0.9697" fullinertia="0.024438 0.012371 0.012433 0 0.000421 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="0 1.4226" damping="0.0615" frictionloss="0.2905" stiffness="2.7376" springref="-0.0961" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00915 0 0.19195" size="0.00915 0.20195 0.19195" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0636 0 0.3229" size="0.0055 0.05925 0.0096" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.04095 -0.05285 0.3229" size="0.02265 0.0064 0.0096" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.04095 0.05285 0.3229" size="0.02265 0.0064 0.0096" />
    </body>
  </worldbody>
</mujoco>
