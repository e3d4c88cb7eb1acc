# octomap_fusion's counters since start (or since ~reset): what came in, what was used, what was
# refused and why. A refused cloud leaves the map unchanged.
Header header
time cabinet_stamp               # header.stamp of the /cabinet the map is of (the driver stamps each scene load)
uint64 clouds_received
uint64 clouds_inserted
uint64 refused_no_cabinet        # arrived before /cabinet
uint64 refused_empty             # no points
uint64 refused_size_mismatch     # data size vs row_step * height, row_step vs width * point_step
uint64 refused_missing_fields    # no float32 x, y, z fields (or fields beyond point_step)
uint64 refused_label_type        # a label field that is not a 32-bit integer
uint64 refused_unknown_frame     # empty frame id, or no transform into the cabinet frame
uint64 refused_stale             # older than max_cloud_age, or older than the tf buffer
uint64 refused_too_large         # more points than max_cloud_points
uint64 refused_no_valid_points   # every point non-finite, out of range or away from the cabinet
uint64 points_non_finite         # NaN/inf points filtered out of accepted clouds
float64 coverage                 # of the whole cabinet after the last update
uint32 objects                   # objects reported
string last_refusal              # why the last refused cloud was refused (frames, stamps, limits named)
time last_refusal_stamp          # that cloud's stamp
string waiting_for               # while tf2's filter holds a cloud: the transform it waits for ("" when none)
