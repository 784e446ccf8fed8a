# Parameters of bringup/assist_rgbd_tracks.yaml: play the simulated recordings of `afford
# simulate sim` at 4x their pace, segment them online as `afford segment --method m1 --k 500`
# does, featurize with the fold-1 thresholds of `afford featurize --test-subject 1` and label with
# the fold-1 model trained on those features. Paths are relative to the repository root, where
# `afford launch` runs.
recording_source:
  ros__parameters:
    recordings_folder: sim
    rate: 4.0
    wait_for_subscribers: 2     # segmentation and features
segmentation:
  ros__parameters:
    method: graph
    graph_method: 1
    k: 500.0
    max_lookahead: 300
features:
  ros__parameters:
    stumps_folder: sim_feat
    calibration_folder: sim
labeling:
  ros__parameters:
    model: sim_feat/full_fold1.model
    engine: exact
    window: 0
    video_timeout: 60.0
