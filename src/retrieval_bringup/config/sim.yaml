# Defaults of the simulator driver `sim` (ur5e_bullet_sim_node); loaded into its private namespace.
# (scene_file, size, seed and time_scale are launch args of launch/sim.launch.)
resolution_scale: 0.25    # camera resolution: 1280x720 (fx = fy = 910) scaled; 0.25 -> 320x180
joint_state_rate: 100.0   # Hz: /joint_states and trajectory control, 50..1000
start_tolerance: 0.01     # rad: a first point at t = 0 must be this close to the current state
path_resolution: 0.005    # m: max motion of any arm point between two collision checks of a goal
camera_threads: 2         # threads of the ray-cast camera (the image is the same for any count)
