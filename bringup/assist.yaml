# The assistive pipeline (issue 12): the feature source replays one held-out subject's videos
# segment by segment -> labeling (MRF + SSVM, exact MAP over the video so far) -> activity (the
# high-level SVM on the labels so far) -> planner (the paper's assistive responses), in one
# container under one lifecycle manager with bonds; `afford assist report` collects the run and,
# when the stream is over, prints the summary and ends the launch (on_exit: shutdown) with its
# exit status (0 = every video complete).
#
#   afford train ../shared/cad120/features/groundtruth --fold 1 -o results/models/fold1 --if-missing
#   afford launch bringup/assist.yaml model:=results/models/fold1 subject:=1
#
# The model (a model folder of afford train, or a model file) must leave the subject out (--fold K gives it): fold K holds out
# subject 1, 3, 4 or 5 for K = 1..4. data:=DIR names the CAD-120 folder (default ../shared/cad120
# from the repository root), segmentation:=m1_100 another features folder. rate:=1 replays at the recording's pace (default 0: as fast
# as the labeling stage takes the segments); videos:="[id, id]" plays those videos instead of the
# subject's 31; namespace:=/robot puts every node and topic under /robot; features_readers:=3 waits
# for one more reader of `features` than labeling and the summary (an `afford assist report` on
# another host, as test/network does) before the first segment.
launch:
  - arg: {name: model, description: "model folder (afford train -o DIR) or model file, the same for labeling and activity"}
  - arg: {name: subject, default: "1", description: "held-out CAD-120 subject whose videos are replayed (1, 3, 4, 5)"}
  - arg: {name: data, default: ../shared/cad120, description: "the CAD-120 folder (features, folds, annotations), relative to where afford launch runs"}
  - arg: {name: segmentation, default: groundtruth, description: "features/<segmentation>/CAD120.mat is replayed"}
  - arg: {name: rate, default: "0", description: "times the recording's pace; 0 = as fast as taken"}
  - arg: {name: videos, default: "[]", description: "video ids to play instead of the subject's"}
  - arg: {name: namespace, default: /, description: "namespace of every node and topic"}
  - arg: {name: timeout, default: "1800", description: "seconds after which the report gives up"}
  - arg: {name: features_readers, default: "2", description: "subscribers of features the source waits for: labeling and the summary, one more per observer elsewhere (afford assist report on another host)"}
  - container:
      name: assist_container
      namespace: $(var namespace)
      executor: single
      # No MemoryKeeper here: its trims every 5 s (the container's default, for streams of camera
      # frames) made the labeling stage fault its freed pages in again, and this pipeline carries
      # a few kB a segment. `afford bench pipeline` (fold 1 model, subject 1, rate 10, 2026-12-18,
      # quiet machine, alternated): labels p99 17.7 / 14.8 ms with the keeper, 9.1 / 12.0 without.
      arguments: ["--keep-memory", "0"]
      components:
        - package: afford_components
          plugin: afford_components::FeatureSource
          name: feature_source
          parameters:
            - config/assist.yaml
            - {subject: $(var subject), rate: $(var rate), videos: $(var videos),
               features_folder: "$(var data)/features/$(var segmentation)", folds_folder: "$(var data)/folds",
               annotations_folder: "$(var data)/annotations", wait_for_subscribers: $(var features_readers)}
        - package: afford_components
          plugin: afford_components::Labeling
          name: labeling
          parameters: [config/assist.yaml, {model: "$(var model)"}]
        - package: afford_components
          plugin: afford_components::Activity
          name: activity
          parameters: [config/assist.yaml, {model: "$(var model)"}]
        - package: afford_components
          plugin: afford_components::Planner
          name: planner
          parameters: [config/assist.yaml]
  # Consumers are activated before the source, so that no segment is published before the stage
  # that reads it is Active (a lifecycle manager activates node_names in order).
  - lifecycle_manager:
      name: assist_manager
      namespace: $(var namespace)
      node_names: [planner, activity, labeling, feature_source]
      autostart: true
      bond_timeout: 4.0
  - process:
      name: assist_report
      cmd: [afford, assist, report, --namespace, "$(var namespace)", --timeout, "$(var timeout)"]
      on_exit: shutdown
