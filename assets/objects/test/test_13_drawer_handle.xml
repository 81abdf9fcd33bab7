<mujoco model="test_13_drawer_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.35 0.36 0.38 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.58 0.64 0.5 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.21 0.216 0.228 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2144 0.283 0.52785" size="0.1907 0.009 0.45755" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2144 -0.283 0.52785" size="0.1907 0.009 0.45755" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2144 0 0.0793" size="0.1907 0.274 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2144 0 0.9764" size="0.1907 0.274 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3961 0 0.52785" size="0.009 0.274 0.43955" />
    <geom name="obj_divider_low" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2054 0 0.2251" size="0.1817 0.274 0.009" />
    <geom name="obj_divider_high" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2054 0 0.3735" size="0.1817 0.274 0.009" />
    <geom name="obj_face_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.01035 0.28135 0.52785" size="0.01035 0.01065 0.45755" />
    <geom name="obj_face_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.01035 -0.28135 0.52785" size="0.01035 0.01065 0.45755" />
    <geom name="obj_face_low" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.01035 0 0.1447" size="0.01035 0.2707 0.0744" />
    <geom name="obj_face_high" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.01035 0 0.68245" size="0.01035 0.2707 0.30295" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2294 0 0.03515" size="0.1557 0.272 0.03515" />
    <body name="obj_part" pos="0.0207 0 0.2993">
      <inertial pos="0.123152 0 -0.017615" mass="2.4644" fullinertia="0.078289 0.051335 0.120395 0 0.002806 0" />
      <joint name="obj_joint" type="slide" pos="0 0 0" axis="-1 0 0" range="0 0.2614" damping="2.7909" frictionloss="3.5971" stiffness="3.9523" springref="-0.0146" armature="0.05" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.01035 0 0" size="0.01035 0.2677 0.0772" />
      <geom name="obj_tray_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1732 0 -0.0562" size="0.1732 0.2677 0.005" />
      <geom name="obj_tray_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1732 0.2627 0.005" size="0.1732 0.005 0.0562" />
      <geom name="obj_tray_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1732 -0.2627 0.005" size="0.1732 0.005 0.0562" />
      <geom name="obj_tray_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3414 0 0.005" size="0.005 0.2577 0.0562" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0637 0 0.0472" size="0.0073 0.06915 0.00755" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0422 -0.06395 0.0472" size="0.0215 0.0052 0.00755" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0422 0.06395 0.0472" size="0.0215 0.0052 0.00755" />
    </body>
  </worldbody>
</mujoco>
