# octomap_fusion defaults (private parameters of the node / nodelet). octomap_server's names where
# they apply. Every value is validated at start: nonsense refuses to start with a message.
resolution: 0.01
sensor_model:
  hit: 0.7
  miss: 0.4
  min: 0.12            # clamping
  max: 0.97
  min_range: 0.05      # m
  max_range: -1.0      # m; <= 0 unlimited (longer rays only clear space)
occupancy_thres: 0.5
filter:
  crop_margin: 0.05    # m around the cabinet box
  voxel_leaf: 0.0      # m; 0 = no downsampling
  surface_tolerance: 0.004  # m; returns this close to the walls/floor are the cabinet itself
insert:
  dedupe_subdivision: 1     # one ray per end cell (0 = every ray; 2 = per half cell)
  threads: 1                # ray traversal threads (same map for any count)
objects:
  target: ""                # name or class of the object sought
  target_seen_fraction: 0.3
  min_points: 30
  point_lattice: 0.002
  association_margin: 0.02
  min_box_extent: 0.02      # m; a box thinner than this was seen from one face: depth guessed behind it
  max_box_depth: 0.15       # m; the guess is the face's width, at most this, never into known-free space
  cluster_tolerance: 0.012
  cluster_min_points: 30
  floor_margin: 0.008
  class_shapes: {}          # e.g. {soup_can: cylinder, cracker_box: box}; others fitted both ways
cabinet_frame: cabinet      # until /cabinet names its frame
max_cloud_age: 10.0         # s; older clouds are refused (0 = no limit)
tf_queue_size: 5
marker_rate: 1.0            # Hz; 0 = no markers
markers:
  unobserved_stride: 4
warn_period: 5.0            # s between repeated warnings of one kind
