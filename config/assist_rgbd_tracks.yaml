# Parameters of bringup/assist_rgbd_tracks.yaml: play the simulated recordings of `afford
# simulate sim`, segment them online as `afford segment --method m1 --k 500` does, featurize with
# the fold-1 thresholds of `afford featurize --test-subject 1`, label with the fold-1 model
# trained on those features, estimate the activity and plan. The folders, the model and the pace
# are launch arguments (recordings:=, stumps:=, model:=, rate:=); paths are relative to where
# `afford launch` runs. Keys are /**/<node> so that they still apply under namespace:=/robot.
/**/recording_source:
  ros__parameters:
    wait_for_subscribers: 2     # `skeleton`: segmentation and features
/**/segmentation:
  ros__parameters:
    method: graph
    graph_method: 1
    k: 500.0
    max_lookahead: 300
/**/labeling:
  ros__parameters:
    engine: exact
    window: 0
    video_timeout: 60.0
/**/activity:
  ros__parameters:
    max_videos: 256
