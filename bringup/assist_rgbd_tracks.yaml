# The RGB-D path with the recordings' own object tracks (the paper's ground-truth-tracks setting,
# until a perception stage exists): RecordingSource plays a CAD-120-format recording folder as
# camera, skeleton and object-track topics; Segmentation cuts the skeleton stream online
# (graph-based, k = 500); Features bins each segment's six feature maps with the thresholds
# stored beside the model; Labeling labels each video online (`labels`, LabelUpdate).
# Prepare (from the repository root; the thresholds and the model must come from the same
# features folder, here fold 1 = test subject 1):
#   afford simulate sim --activities cereal,microwaving_food --videos-per-pair 2
#   afford segment sim -o sim_seg --method m1 --k 500
#   afford featurize sim sim_seg -o sim_feat --test-subject 1
#   afford train sim_feat --fold 1 --folds sim/folds -o sim_feat/full_fold1.model --max-iterations 100
# (one video per subject and activity leaves the activity SVM's cvfold lists empty: train refuses)
# Run: afford launch bringup/assist_rgbd_tracks.yaml   (then e.g. afford topic echo /labels)
# The consumers come up first; the source starts once `skeleton` has its subscribers.
# Checked with afford launch after exactly these commands (16 videos, 8570 frames): all four load
# from the component index, 16 videos segmented, featurized and labeled final, nothing dropped;
# the look-ahead bound of 300 frames forced 3 cuts (those videos may differ from offline;
# max_lookahead 0 makes every video exactly offline, at the cost of an unbounded wait).
launch:
  - container:
      name: assist_rgbd_container
      executor: multi
      components:
        - {package: afford_components, plugin: afford_components::Labeling, name: labeling, parameters: [config/assist_rgbd_tracks.yaml]}
        - {package: afford_components, plugin: afford_components::Features, name: features, parameters: [config/assist_rgbd_tracks.yaml]}
        - {package: afford_components, plugin: afford_components::Segmentation, name: segmentation, parameters: [config/assist_rgbd_tracks.yaml]}
        - {package: afford_components, plugin: afford_components::RecordingSource, name: recording_source, parameters: [config/assist_rgbd_tracks.yaml]}
  - lifecycle_manager:
      name: assist_rgbd_manager
      node_names: [labeling, features, segmentation, recording_source]
      autostart: true
