# Defaults of the /retrieve_object action server (retrieval_server, private parameters). A goal's
# non-zero call_budget / time_limit / seed override these. Nonsense values refuse to start.
call_budget: 30.0       # s per planner call and per f_orp (the paper's 30 s)
time_limit: 300.0       # s of a whole run (sensing + planning, captures included)
seed: 1                 # planner and viewpoint seed
ompl_seed: 1            # OMPL's global RNG, set once at start (0 = OMPL's own random seed)
max_sas_views: 8        # SAS views (f_orp after each) while the unknown cells of the swept volumes shrink
max_views: 10           # view cap of each IAS / DIAS / pi_rs call
speed_scale: 0.5        # of the UR5e velocity limits, for every trajectory sent to the driver
view_plan_time: 12.0    # s of motion planning per route to a view or to a plan's start
settle_time: 0.1        # s the arm stands still before a capture (tf at the cloud's stamp must be the still pose)
start_from_home: true   # each goal first moves the arm to the start configuration (runs independent of the last)
max_partial_rounds: 3   # executing goals: partial plans (relocations clear of unknown space) run before sensing again
system_timeout: 30.0    # s a goal waits for the driver, fusion and viewpoint selection to be up (and for the scene loaded last to reach them)
place_time: 30.0        # s of motion planning of a /place_object goal (0 in the goal)
max_tree_nodes: 100000  # nodes of an MCTS planner's search tree per call (memory bound)
fusion_timeout: 10.0    # s to wait for fusion's verdict on a capture (and for its new map)
capture_attempts: 3     # captures tried until fusion inserts one
resolution: 0.01        # m, grid the /octomap_binary tree is sampled into
sim_ns: /sim            # driver services: capture, grasp, release
fusion_ns: /octomap_fusion
arm_action: /arm/follow_joint_trajectory
viewpoint_service: /viewpoint_selection/select_viewpoint  # the viewpoint_selection nodelet chooses every view
camera_resolution_scale: 0.25  # the driver's ~resolution_scale: the view frustums on the markers
