<mujoco model="test_01_left_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.62 0.7 0.66 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.5 0.3 0.28 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.372 0.42 0.396 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.28815 0.27945 0.4917" size="0.26965 0.009 0.4135" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.28815 -0.27945 0.4917" size="0.26965 0.009 0.4135" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.28815 0 0.0872" size="0.26965 0.27045 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.28815 0 0.8962" size="0.26965 0.27045 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.5488 0 0.4917" size="0.009 0.27045 0.3955" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.30315 0 0.0391" size="0.23465 0.26845 0.0391" />
    <body name="obj_part" pos="0.0155 0.28845 0.4917">
      <inertial pos="-0.01093 -0.299532 0.01989" mass="1.1853" fullinertia="0.102458 0.07 0.032877 -0.000577 0.001036 0.00361" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.9555" damping="0.3229" frictionloss="0.7121" stiffness="0.2328" springref="-0.0592" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00775 -0.28845 0" size="0.00775 0.28845 0.4135" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0667 -0.45265 0.2947" size="0.00425 0.0069 0.08265" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0411 -0.45265 0.21795" size="0.0256 0.0069 0.0059" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0411 -0.45265 0.37145" size="0.0256 0.0069 0.0059" />
    </body>
  </worldbody>
</mujoco>
