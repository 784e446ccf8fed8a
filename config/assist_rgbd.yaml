# Parameters of bringup/assist_rgbd.yaml's nodes, ROS 2 params-file layout (/**/<node> keys, so
# that they still apply under namespace:=/robot). The model, the recordings folder, the detector
# file and the pace are launch arguments.
/**/recording_source:
  ros__parameters:
    # Frames start once `skeleton` has its readers: segmentation, features and perception
    # (bringup/assist_rgbd.yaml sets it from its launch argument skeleton_readers, default 3).
    wait_for_subscribers: 3
    publish_object_tracks: false   # the perception stage writes object_tracks
    # At rate 0 ("as fast as it goes") frames go out at most 40 ahead of the object tracks
    # perception has made: more than its delay bound (max_delay_frames: 30, or the source would
    # wait for output that waits for input), fewer than its image queue.
    pace_topic: object_tracks
    max_frames_ahead: 40   # each frame ahead holds its images (1.5 MB) in perception's queue
    # PNG pairs decoded this many frames ahead on a thread of their own (the second core).
    decode_ahead: 8
/**/perception:
  ros__parameters:
    detection_interval: 10   # frames between detection frames
    max_delay_frames: 30     # a frame's objects are final 1 s (at 30 Hz) after it
    use_detection: true
    use_tracking: true
    # The fast particle filter: on the simulated tracking table (afford perception-eval, 4 videos)
    # as accurate as the paper's settings at 3x the frame rate (afford_perception README).
    tracker: fast
    # A frame's images may come this many skeleton frames (and seconds) after its skeleton: the
    # paced source runs max_frames_ahead frames ahead on the reliable skeleton topic while the
    # best-effort images wait behind the frame being perceived, so at rate 0 no frame is given
    # up for the count alone (max_frames_ahead); an image is given up at once when a later one of
    # its topic has come (lost). At 5 frames / 0.5 s a loaded 2-core machine paired a quarter of
    # the frames without their depth image; at 16 frames, with the source decoding ahead, 11
    # frames of 2341 in a run.
    image_wait_frames: 40
    image_wait: 2.0
    video_timeout: 10.0
    image_queue_depth: 64    # holds the paced source's max_frames_ahead frames while one is perceived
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
