<mujoco model="train_34_right_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.8 0.74 0.62 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.5 0.3 0.28 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.48 0.444 0.372 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19055 0.14875 0.4737" size="0.16565 0.009 0.3631" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19055 -0.14875 0.4737" size="0.16565 0.009 0.3631" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19055 0 0.1196" size="0.16565 0.13975 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19055 0 0.8278" size="0.16565 0.13975 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3472 0 0.4737" size="0.009 0.13975 0.3451" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.20555 0 0.0553" size="0.13065 0.13775 0.0553" />
    <body name="obj_part" pos="0.0219 -0.15775 0.4737">
      <inertial pos="-0.014312 0.164116 0.01511" mass="1.2114" fullinertia="0.063967 0.054141 0.010338 0.000367 0.00087 -0.001648" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.4439" damping="0.1321" frictionloss="0.8308" stiffness="0.4815" springref="-0.0455" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.01095 0.15775 0" size="0.01095 0.15775 0.3631" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0706 0.25415 0.2288" size="0.00585 0.00985 0.07725" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.04625 0.25415 0.15675" size="0.02435 0.00985 0.0052" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.04625 0.25415 0.30085" size="0.02435 0.00985 0.0052" />
    </body>
  </worldbody>
</mujoco>
