# The assistive pipeline from the camera: RecordingSource plays a CAD-120-format recording folder
# (`afford simulate OUT --rgbd png`, or the dataset's raw format) as colour, depth, camera_info and
# skeleton topics -> Perception (tabletop segmentation, detectors, particle-filter tracking and the
# paper's detection-track graph) makes the object tracks -> Segmentation (graph-based, online) ->
# Features (the six binned feature maps, thresholds from the model folder) -> Labeling -> Activity
# -> Planner, in one container under one lifecycle manager with bonds; `afford assist report
# --truth <recordings>` scores each streamed segment against the recordings' own annotations (the
# simulator's truth for `afford simulate` trees), prints the summary once the stream is over and
# ends the launch.
#
#   afford launch bringup/assist_rgbd.yaml model:=MODEL_DIR recordings:=sim detector:=DETECTOR_FILE
#
# The recording source does not publish the recording's own object tracks here
# (publish_object_tracks: false): `object_tracks` is the one topic Features reads, and it has one
# writer, the perception stage. bringup/assist_rgbd_tracks.yaml is the same path with the
# annotation tracks instead of perception. See bringup/README.md for the preparation.
launch:
  - arg: {name: model, description: "model folder of afford train (model, binStumps*.txt, activity classifier)"}
  - arg: {name: recordings, default: sim, description: "recordings folder (afford simulate OUT --rgbd png)"}
  - arg: {name: detector, default: "", description: "detector file; empty = tabletop segmentation and tracking only"}
  - arg: {name: rate, default: "0", description: "times the recording's pace; 0 = as fast as the perception stage takes frames (paced on its object_tracks; a rate > 0 it cannot follow loses best-effort images, counted)"}
  - arg: {name: videos, default: "[]", description: "video ids to play; [] = all"}
  - arg: {name: namespace, default: /, description: "namespace of every node and topic"}
  - arg: {name: timeout, default: "1800", description: "seconds after which the report gives up"}
  - arg: {name: skeleton_readers, default: "3", description: "subscribers of skeleton the source waits for: segmentation, features and perception, one more per observer elsewhere (afford bench pipeline)"}
  - arg: {name: features_readers, default: "2", description: "subscribers of features the source waits for: labeling and the report, one more per observer elsewhere (afford assist report on another host)"}
  - container:
      name: assist_rgbd_container
      namespace: $(var namespace)
      executor: multi
      components:
        - package: afford_components
          plugin: afford_components::Planner
          name: planner
          parameters: [config/assist_rgbd.yaml]
        - package: afford_components
          plugin: afford_components::Activity
          name: activity
          parameters: [config/assist_rgbd.yaml, {model: "$(var model)"}]
        - package: afford_components
          plugin: afford_components::Labeling
          name: labeling
          parameters: [config/assist_rgbd.yaml, {model: "$(var model)"}]
        - package: afford_components
          plugin: afford_components::Features
          name: features
          parameters: [config/assist_rgbd.yaml, {stumps_folder: "$(var model)", calibration_folder: "$(var recordings)"}]
        - package: afford_components
          plugin: afford_components::Segmentation
          name: segmentation
          parameters: [config/assist_rgbd.yaml]
        - package: afford_components
          plugin: afford_components::Perception
          name: perception
          parameters: [config/assist_rgbd.yaml, {detector_model: "$(var detector)", calibration_folder: "$(var recordings)"}]
        - package: afford_components
          plugin: afford_components::RecordingSource
          name: recording_source
          parameters: [config/assist_rgbd.yaml, {recordings_folder: "$(var recordings)", rate: $(var rate), videos: $(var videos),
                        wait_for_subscribers: $(var skeleton_readers),
                        wait_for_topic: features, wait_for_topic_subscribers: $(var features_readers)}]
  # Consumers first, the source last: no frame is published before the stages that read it are
  # Active (a lifecycle manager activates node_names in order).
  - lifecycle_manager:
      name: assist_rgbd_manager
      namespace: $(var namespace)
      node_names: [planner, activity, labeling, features, segmentation, perception, recording_source]
      autostart: true
      bond_timeout: 4.0
  - process:
      name: assist_report
      cmd: [afford, assist, report, --namespace, "$(var namespace)", --truth, "$(var recordings)", --timeout, "$(var timeout)"]
      on_exit: shutdown
