# retrieval_viz defaults (README "Parameters").
output_dir: /tmp/retrieval_viz       # every picture goes inside this folder
width: 1280
height: 720
supersample: 1                       # 2: anti-aliased, about 3x the drawing time
view: front                          # front | top | camera
fov_deg: 40.0                        # front and top views
front_azimuth_deg: -30.0
front_elevation_deg: 55.0
background: [1.0, 1.0, 1.0]
font: /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf   # "" draws no labels
geometry: visual                     # or collision: which URDF elements draw the robot
world_frame: world
camera_frame: camera_depth_optical_frame
marker_topics: [/retrieval/markers]
draw_map: true                       # fusion's map and objects from /octomap_binary + /detected_objects
map_unobserved_stride: 4
auto_snapshot: false                 # a stage strip per /retrieve_object goal
snapshot_delay: 0.3                  # s between a stage change and its picture (markers published with it arrive)
action_ns: /retrieve_object
montage_columns: 4
montage_tile_width: 480
