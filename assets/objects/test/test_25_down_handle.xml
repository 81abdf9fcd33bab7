<mujoco model="test_25_down_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.62 0.7 0.66 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.58 0.64 0.5 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.372 0.42 0.396 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2162 0.29345 0.3572" size="0.1919 0.009 0.206" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2162 -0.29345 0.3572" size="0.1919 0.009 0.206" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2162 0 0.1602" size="0.1919 0.28445 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2162 0 0.5542" size="0.1919 0.28445 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3991 0 0.3572" size="0.009 0.28445 0.188" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2312 0 0.0756" size="0.1569 0.28245 0.0756" />
    <body name="obj_part" pos="0.0213 0 0.1512">
      <inertial pos="-0.014452 0.008577 0.214477" mass="1.0419" fullinertia="0.044923 0.014744 0.030649 0.000409 0.000404 -0.000911" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="0 1.3093" damping="0.0781" frictionloss="0.2082" stiffness="2.9859" springref="-0.1084" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.01065 0 0.206" size="0.01065 0.30245 0.206" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0695 0.1117 0.3164" size="0.0063 0.0618 0.0088" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0454 0.055 0.3164" size="0.0241 0.0051 0.0088" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0454 0.1684 0.3164" size="0.0241 0.0051 0.0088" />
    </body>
  </worldbody>
</mujoco>
