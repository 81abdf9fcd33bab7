<mujoco model="test_22_up_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.9 0.88 0.84 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.58 0.64 0.5 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.54 0.528 0.504 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2576 0.17225 0.80655" size="0.2311 0.009 0.23915" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2576 -0.17225 0.80655" size="0.2311 0.009 0.23915" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2576 0 0.5764" size="0.2311 0.16325 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2576 0 1.0367" size="0.2311 0.16325 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4797 0 0.80655" size="0.009 0.16325 0.22115" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.5037 0 0.7" size="0.015 0.53125 0.7" />
    <body name="obj_part" pos="0.0235 0 1.0457">
      <inertial pos="-0.016131 0 -0.255718" mass="0.9259" fullinertia="0.028314 0.019058 0.009741 0 -0.000711 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 1 0" range="0 1.8283" damping="0.1529" frictionloss="0.1712" stiffness="0.0777" springref="-0.0397" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.01175 0 -0.23915" size="0.01175 0.18125 0.23915" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0708 0 -0.4309" size="0.0059 0.07495 0.00825" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.04715 -0.06985 -0.4309" size="0.02365 0.0051 0.00825" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.04715 0.06985 -0.4309" size="0.02365 0.0051 0.00825" />
    </body>
  </worldbody>
</mujoco>
