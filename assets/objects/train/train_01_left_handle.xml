<mujoco model="train_01_left_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.62 0.7 0.66 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.7 0.52 0.34 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.372 0.42 0.396 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18255 0.15975 0.4183" size="0.15985 0.009 0.3537" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18255 -0.15975 0.4183" size="0.15985 0.009 0.3537" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18255 0 0.0736" size="0.15985 0.15075 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18255 0 0.763" size="0.15985 0.15075 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3334 0 0.4183" size="0.009 0.15075 0.3357" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19755 0 0.0323" size="0.12485 0.14875 0.0323" />
    <body name="obj_part" pos="0.0197 0.16875 0.4183">
      <inertial pos="-0.012554 -0.176273 0.015931" mass="1.3016" fullinertia="0.06883 0.056305 0.012922 -0.000404 0.000856 0.002382" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.7151" damping="0.3696" frictionloss="0.3377" stiffness="0.1802" springref="-0.0361" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00985 -0.16875 0" size="0.00985 0.16875 0.3537" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0622 -0.29115 0.2592" size="0.0073 0.00995 0.05395" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.04095 -0.29115 0.21125" size="0.02125 0.00995 0.006" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.04095 -0.29115 0.30715" size="0.02125 0.00995 0.006" />
    </body>
  </worldbody>
</mujoco>
