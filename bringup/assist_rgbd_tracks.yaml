# The RGB-D path with the recordings' own object tracks (the paper's ground-truth-tracks setting,
# until a perception stage exists), through to the assistive response: RecordingSource plays a
# CAD-120-format recording folder as camera, skeleton and object-track topics; Segmentation cuts
# the skeleton stream online (graph-based, k = 500); Features bins each segment's six feature
# maps with the thresholds stored beside the model; Labeling labels each video online (`labels`,
# LabelUpdate); Activity estimates the high-level activity (`activity`); Planner chooses the
# assistive task (`assist`). `afford assist report --truth <recordings>` scores the run against
# the recordings' own annotations (each streamed segment labeled from its frames) and, once the
# stream is over, prints the summary and ends the launch with its status (0 = every video complete).
# Prepare (from the repository root; the thresholds and the model must come from the same
# features folder, here fold 1 = test subject 1, trained on subjects 3, 4, 5):
#   afford simulate sim --activities cereal,microwaving_food --videos-per-pair 2
#   afford segment sim -o sim_seg --method m1 --k 500
#   afford featurize sim sim_seg -o sim_feat --test-subject 1
#   afford train sim_feat --fold 1 --folds sim/folds -o sim_feat/full_fold1.model --max-iterations 100
# (one video per subject and activity leaves the activity SVM's cvfold lists empty: train refuses)
# Run: afford launch bringup/assist_rgbd_tracks.yaml videos:="[...subject 1's ids...]"
# Arguments: recordings (sim), stumps (sim_feat: binStumps*.txt), model (sim_feat/full_fold1.model),
# videos ([] = all, sorted by id; the model's own training subjects score higher than they should),
# rate (4 x the recording's pace; 0 = as fast as taken), namespace (/), timeout (600 s, the report's).
# The consumers come up first; the source starts once `skeleton` has its subscribers
# (segmentation and features) and `features` has features_readers (labeling and the report: a
# report that came up after the first segments would miss them, volatile QoS).
# Checked with afford launch after exactly these commands (16 videos, 8570 frames): all four load
# from the component index, 16 videos segmented, featurized and labeled final, nothing dropped;
# the look-ahead bound of 300 frames forced 3 cuts (those videos may differ from offline;
# max_lookahead 0 makes every video exactly offline, at the cost of an unbounded wait).
launch:
  - arg: {name: recordings, default: sim, description: "recording tree (afford simulate OUT), relative to where afford launch runs"}
  - arg: {name: stumps, default: sim_feat, description: "folder with the binStumps*.txt the model was trained with"}
  - arg: {name: model, default: sim_feat/full_fold1.model, description: "model file or folder (afford train), for labeling and activity"}
  - arg: {name: videos, default: "[]", description: "video ids to play; [] = all"}
  - arg: {name: rate, default: "4.0", description: "times the recording's pace; 0 = as fast as taken"}
  - arg: {name: namespace, default: /, description: "namespace of every node and topic"}
  - arg: {name: timeout, default: "600", description: "seconds after which the report gives up"}
  - arg: {name: features_readers, default: "2", description: "subscribers of features the source waits for: labeling and the report, one more per observer elsewhere (afford assist report on another host)"}
  - container:
      name: assist_rgbd_container
      namespace: $(var namespace)
      executor: multi
      components:
        - {package: afford_components, plugin: afford_components::Planner, name: planner, parameters: [config/assist_rgbd_tracks.yaml]}
        - {package: afford_components, plugin: afford_components::Activity, name: activity,
           parameters: [config/assist_rgbd_tracks.yaml, {model: "$(var model)"}]}
        - {package: afford_components, plugin: afford_components::Labeling, name: labeling,
           parameters: [config/assist_rgbd_tracks.yaml, {model: "$(var model)"}]}
        - {package: afford_components, plugin: afford_components::Features, name: features,
           parameters: [config/assist_rgbd_tracks.yaml, {stumps_folder: "$(var stumps)", calibration_folder: "$(var recordings)"}]}
        - {package: afford_components, plugin: afford_components::Segmentation, name: segmentation, parameters: [config/assist_rgbd_tracks.yaml]}
        - {package: afford_components, plugin: afford_components::RecordingSource, name: recording_source,
           parameters: [config/assist_rgbd_tracks.yaml, {recordings_folder: "$(var recordings)", videos: $(var videos), rate: $(var rate),
                        wait_for_topic: features, wait_for_topic_subscribers: $(var features_readers)}]}
  - lifecycle_manager:
      name: assist_rgbd_manager
      namespace: $(var namespace)
      node_names: [planner, activity, labeling, features, segmentation, recording_source]
      autostart: true
      bond_timeout: 4.0
  - process:
      name: assist_report
      cmd: [afford, assist, report, --namespace, "$(var namespace)", --truth, "$(var recordings)", --timeout, "$(var timeout)"]
      on_exit: shutdown
