<?xml version="1.0"?>
<!--
  Mitsubishi PA-10 (PA10-7C), 7 degrees of freedom, with a Barrett hand, for
  dmptk's simulated throwing worlds. No meshes and no collision geometry; the
  masses, torque limits and joint friction serve throw-sim's dynamic world
  (throw-sim with physics mujoco); the kinematic world reads only the joints.

  Written for dmptk from the published kinematics of the PA-10:
    joints S1 (yaw), S2 (pitch), S3 (roll), E1 (pitch), E2 (roll), W1 (pitch),
    W2 (roll); base to shoulder (S2 axis) 0.317 m, shoulder to elbow (E1 axis)
    0.45 m, elbow to wrist (W1 axis) 0.48 m, wrist to tool flange 0.07 m
    (the dimensions quoted for the PA-10 in the robotics literature and in
    dmptk's doc/design.md §7). In the zero posture the arm points straight up;
    positive pitch leans it towards +x.
  Barrett hand: the grasp point, where the ball sits, is 0.13 m past the
    flange (BH8 hand: palm about 0.08 m, ball held in the fingers' first
    phalanges; doc/design.md §7 gives 0.12-0.15 m).
  Joint position limits: S1 +-177 deg, S2 +-91 deg, S3 +-174 deg,
    E1 +-137 deg, E2 +-255 deg, W1 +-165 deg, W2 +-255 deg, as commonly quoted
    from the PA-10 specification (we could not consult the catalogue itself).
  Joint velocity limits: the catalogue values usually quoted are S1, S2
    1 rad/s (57 deg/s); S3, E1 2 rad/s (114 deg/s); E2, W1, W2 2 pi rad/s
    (360 deg/s). With those, the hand of a straight arm reaches at most about
    1.1 + 1.4 = 2.5 m/s, but a 3.5 m throw from this mounting needs about
    5 m/s at release. We therefore raise S2 and E1, the two joints that throw,
    to 3.5 rad/s (a planned 3.5 m throw uses about 2.8 rad/s); the other
    joints keep the catalogue values. This is a deliberate departure from the
    real robot, needed for the paper's throwing targets, and documented in
    throw-sim(1).
  Dynamics (for the dynamic world; the kinematic world ignores them):
    Link masses m1..m7 = 9.78, 8.41, 3.51, 4.31, 3.45, 1.46, 0.24 kg and the
    torque limits 232, 232, 100, 100, 14.5, 14.5, 14.5 N m (S1..W2) are the
    values given for the PA-10 7C in C. Bompos, P. Artemiadis,
    A. Oikonomopoulos, K. Kyriakopoulos, "Modeling, full identification and
    control of the Mitsubishi PA-10 robot arm", IEEE/ASME AIM 2007, as quoted
    from memory while writing this file: the paper itself could not be
    consulted here, so treat them as literature values to be checked. The
    arm's total, 31.4 kg, is consistent with the catalogue's quoted robot
    mass of about 35 kg with its base.
    Checked on 2026-12-17 (issue 15): a search of the stored public web
    pages, documentation, GitHub code and issue threads for the PA-10
    catalogue, Bompos et al. 2007, Kennedy and Desai's PA-10 model, other
    PA-10 identification papers and open-source PA-10 models (e.g.
    OpenRAVE's mitsubishi-pa10.zae, which is referenced but not stored)
    found no page that gives the PA-10's link masses or torque limits: a
    page titled after Bompos et al. exists in the store, but only its first
    lines, without the tables. So these masses and limits remain UNVERIFIED
    recollections; nothing here was changed by the check.
    Centres of mass and inertia tensors are ESTIMATES, not identified
    values: every link a solid cylinder along its own z axis, of the link's
    length and a radius of 0.10 m (shoulder housings), 0.07 m (upper arm),
    0.06 m (forearm) and 0.045 m (wrist), Izz = m r^2 / 2,
    Ixx = Iyy = m (3 r^2 + L^2) / 12, the centre of mass halfway along it.
    Barrett BH8 hand: 1.2 kg (the mass usually quoted for the BH8-series
    hand), a cylinder of radius 0.045 m from the flange to 0.16 m past it.
    Joint damping and Coulomb friction are ESTIMATES of the order of
    harmonic-drive joints (no identified values at hand): 3, 3, 1.5, 1.5,
    0.2, 0.2, 0.2 N m s/rad and 4, 4, 2, 2, 0.5, 0.5, 0.5 N m.
    The velocity limits above stay those of the throwing world (s2 and e1
    raised, as explained); the dynamic world enforces the torque limits and
    position limits, and reports the velocities it reaches.
  Mounting: the base stands on a 0.5 m pedestal; the world frame is on the
    floor below the base, x forward, z up. The floor (z = 0) is throw-sim's
    default target plane.
-->
<robot name="pa10">
  <link name="world"/>
  <link name="base_link"/>
  <link name="s1_link">
    <inertial>
      <origin xyz="0 0 -0.1585" rpy="0 0 0"/><mass value="9.78"/>
      <inertia ixx="0.1063" ixy="0" ixz="0" iyy="0.1063" iyz="0" izz="0.0489"/>
    </inertial>
  </link>
  <link name="s2_link">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="8.41"/>
      <inertia ixx="0.04906" ixy="0" ixz="0" iyy="0.04906" iyz="0" izz="0.04205"/>
    </inertial>
  </link>
  <link name="s3_link">
    <inertial>
      <origin xyz="0 0 0.325" rpy="0 0 0"/><mass value="3.51"/>
      <inertia ixx="0.02258" ixy="0" ixz="0" iyy="0.02258" iyz="0" izz="0.0086"/>
    </inertial>
  </link>
  <link name="e1_link">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="4.31"/>
      <inertia ixx="0.01965" ixy="0" ixz="0" iyy="0.01965" iyz="0" izz="0.01056"/>
    </inertial>
  </link>
  <link name="e2_link">
    <inertial>
      <origin xyz="0 0 0.34" rpy="0 0 0"/><mass value="3.45"/>
      <inertia ixx="0.02565" ixy="0" ixz="0" iyy="0.02565" iyz="0" izz="0.00621"/>
    </inertial>
  </link>
  <link name="w1_link">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/><mass value="1.46"/>
      <inertia ixx="0.001335" ixy="0" ixz="0" iyy="0.001335" iyz="0" izz="0.001478"/>
    </inertial>
  </link>
  <link name="w2_link">
    <inertial>
      <origin xyz="0 0 0.08" rpy="0 0 0"/><mass value="0.24"/>
      <inertia ixx="0.0001295" ixy="0" ixz="0" iyy="0.0001295" iyz="0" izz="0.000243"/>
    </inertial>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/><mass value="1.2"/>
      <inertia ixx="0.003168" ixy="0" ixz="0" iyy="0.003168" iyz="0" izz="0.001215"/>
    </inertial>
  </link>

  <joint name="pedestal" type="fixed">
    <parent link="world"/><child link="base_link"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
  <joint name="s1" type="revolute">
    <parent link="base_link"/><child link="s1_link"/>
    <origin xyz="0 0 0.317" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0892" upper="3.0892" velocity="1.0" effort="232"/>
    <dynamics damping="3" friction="4"/>
  </joint>
  <joint name="s2" type="revolute">
    <parent link="s1_link"/><child link="s2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.5882" upper="1.5882" velocity="3.5" effort="232"/>
    <dynamics damping="3" friction="4"/>
  </joint>
  <joint name="s3" type="revolute">
    <parent link="s2_link"/><child link="s3_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0369" upper="3.0369" velocity="2.0" effort="100"/>
    <dynamics damping="1.5" friction="2"/>
  </joint>
  <joint name="e1" type="revolute">
    <parent link="s3_link"/><child link="e1_link"/>
    <origin xyz="0 0 0.45" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.3911" upper="2.3911" velocity="3.5" effort="100"/>
    <dynamics damping="1.5" friction="2"/>
  </joint>
  <joint name="e2" type="revolute">
    <parent link="e1_link"/><child link="e2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-4.4506" upper="4.4506" velocity="6.2832" effort="14.5"/>
    <dynamics damping="0.2" friction="0.5"/>
  </joint>
  <joint name="w1" type="revolute">
    <parent link="e2_link"/><child link="w1_link"/>
    <origin xyz="0 0 0.48" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.8798" upper="2.8798" velocity="6.2832" effort="14.5"/>
    <dynamics damping="0.2" friction="0.5"/>
  </joint>
  <joint name="w2" type="revolute">
    <parent link="w1_link"/><child link="w2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-4.4506" upper="4.4506" velocity="6.2832" effort="14.5"/>
    <dynamics damping="0.2" friction="0.5"/>
  </joint>
  <joint name="grasp" type="fixed">
    <parent link="w2_link"/><child link="palm"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
  </joint>
</robot>
