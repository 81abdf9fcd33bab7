<mujoco model="train_04_right_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.35 0.36 0.38 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.86 0.8 0.7 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.21 0.216 0.228 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22505 0.15485 0.3793" size="0.20605 0.009 0.2821" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22505 -0.15485 0.3793" size="0.20605 0.009 0.2821" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22505 0 0.1062" size="0.20605 0.14585 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22505 0 0.6524" size="0.20605 0.14585 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4221 0 0.3793" size="0.009 0.14585 0.2641" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.24005 0 0.0486" size="0.17105 0.14385 0.0486" />
    <body name="obj_part" pos="0.016 -0.16385 0.3793">
      <inertial pos="-0.009545 0.167216 0.004827" mass="2.2556" fullinertia="0.079517 0.059559 0.020374 0.000319 0.000457 -0.000997" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.4627" damping="0.3149" frictionloss="0.8981" stiffness="0.3898" springref="-0.0816" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.008 0.16385 0" size="0.008 0.16385 0.2821" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0609 0.25875 0.1361" size="0.0051 0.00765 0.06925" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.03845 0.25875 0.07245" size="0.02245 0.00765 0.0056" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.03845 0.25875 0.19975" size="0.02245 0.00765 0.0056" />
    </body>
  </worldbody>
</mujoco>
