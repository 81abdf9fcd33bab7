<mujoco model="train_22_up_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.8 0.74 0.62 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.86 0.8 0.7 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.48 0.444 0.372 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.21745 0.32875 0.743" size="0.19845 0.009 0.1813" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.21745 -0.32875 0.743" size="0.19845 0.009 0.1813" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.21745 0 0.5707" size="0.19845 0.31975 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.21745 0 0.9153" size="0.19845 0.31975 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4069 0 0.743" size="0.009 0.31975 0.1633" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4309 0 0.7" size="0.015 0.68775 0.7" />
    <body name="obj_part" pos="0.016 0 0.9243">
      <inertial pos="-0.013018 0 -0.193917" mass="0.7298" fullinertia="0.03301 0.008246 0.025126 0 -0.000375 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 1 0" range="0 1.5713" damping="0.2388" frictionloss="0.2011" stiffness="0.2137" springref="-0.0478" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.008 0 -0.1813" size="0.008 0.33775 0.1813" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0635 0 -0.2964" size="0.0054 0.07365 0.00815" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.03975 -0.06785 -0.2964" size="0.02375 0.0058 0.00815" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.03975 0.06785 -0.2964" size="0.02375 0.0058 0.00815" />
    </body>
  </worldbody>
</mujoco>
