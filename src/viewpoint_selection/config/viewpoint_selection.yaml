# Defaults of the viewpoint_selection nodelet / node (private parameters).
candidates: 300              # feasible candidate views scored per request
max_attempts: 3000           # raw poses sampled at most per request
refine_best: 8               # the best candidates refined by local perturbation (0: off)
refine_samples: 16           # perturbed poses tried round each of them
refine_sigma: 0.04           # m, Gaussian step of a perturbation, per axis
refused_radius: 0.10         # m, candidates this close to a view the client could not reach are skipped
ray_cols: 64                 # ray grid over the camera image (subsampled real intrinsics)
ray_rows: 36
camera_resolution_scale: 0.25  # CameraIntrinsics::wristCamera(scale), as the simulator renders
seed: 1                      # same seed + same requests on the same map = same answers
threads: 2
collision_margin: 0.01       # m, clearance of every link shape from walls and non-free cells
min_frontier_cluster: 5      # cells; smaller frontier clusters are not used as foci
resolution: 0.01             # m, grid the /octomap_binary tree is sampled into
map_wait: 5.0                # s a request naming a map (map_stamp) waits for it
world_frame: world
