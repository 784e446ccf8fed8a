# Parameters of the assistive pipeline's nodes (bringup/assist.yaml), ROS 2 params-file layout.
# The model, the held-out subject, the data folder and the pace are launch arguments of
# bringup/assist.yaml (model:=FILE subject:=K data:=DIR rate:=R); the rest is here. Keys are
# /**/<node> (ROS 2's wildcard) so that they still apply under namespace:=/robot, where the nodes
# are /robot/<node> and a plain <node> key would not match.
/**/feature_source:
  ros__parameters:
    # features_folder, folds_folder, annotations_folder: from the launch argument data:=DIR.
    # Segments start once `features` has this many subscribers: the labeling stage and the
    # summary (afford assist report), so that the summary sees every segment's ground truth.
    # bringup/assist.yaml sets it from its launch argument features_readers (default 2).
    wait_for_subscribers: 2
/**/labeling:
  ros__parameters:
    engine: exact
    window: 0            # exact MAP over the whole video so far
    video_timeout: 60.0  # s without a segment before an unfinished video is dropped
/**/activity:
  ros__parameters:
    max_videos: 256
