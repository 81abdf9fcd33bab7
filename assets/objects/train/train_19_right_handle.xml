<mujoco model="train_19_right_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.8 0.74 0.62 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.5 0.3 0.28 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.48 0.444 0.372 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18035 0.1877 0.422" size="0.16005 0.009 0.3493" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18035 -0.1877 0.422" size="0.16005 0.009 0.3493" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18035 0 0.0817" size="0.16005 0.1787 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18035 0 0.7623" size="0.16005 0.1787 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3314 0 0.422" size="0.009 0.1787 0.3313" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19535 0 0.03635" size="0.12505 0.1767 0.03635" />
    <body name="obj_part" pos="0.0173 -0.1967 0.422">
      <inertial pos="-0.010258 0.202665 0.008889" mass="2.0573" fullinertia="0.111957 0.084839 0.027507 0.000488 0.000727 -0.002696" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.5344" damping="0.0742" frictionloss="0.86" stiffness="0.2597" springref="-0.091" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00865 0.1967 0" size="0.00865 0.1967 0.3493" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0584 0.3501 0.2286" size="0.00585 0.0084 0.07025" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.03785 0.3501 0.16525" size="0.02055 0.0084 0.0069" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.03785 0.3501 0.29195" size="0.02055 0.0084 0.0069" />
    </body>
  </worldbody>
</mujoco>
