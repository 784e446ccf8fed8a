# bringup/assist_rgbd_tracks.yaml without its recording source and summary: segmentation ->
# features -> labeling -> activity -> planner with the parameters of config/assist_rgbd_tracks.yaml,
# under a namespace, for test_recorded_rgbd: a bag of the source's topics (skeleton, object tracks,
# video ends, images, camera info, stream_end) is played into it with `afford bag play`.
launch:
  - arg: {name: stumps}
  - arg: {name: calibration}
  - arg: {name: model}
  - arg: {name: namespace, default: /}
  - arg: {name: config, description: "config/assist_rgbd_tracks.yaml of the repository, by its full path"}
  - container:
      name: rgbd_stages_container
      namespace: $(var namespace)
      executor: multi
      components:
        - {package: afford_components, plugin: afford_components::Planner, name: planner,
           parameters: ["$(var config)"]}
        - {package: afford_components, plugin: afford_components::Activity, name: activity,
           parameters: ["$(var config)", {model: "$(var model)"}]}
        - {package: afford_components, plugin: afford_components::Labeling, name: labeling,
           parameters: ["$(var config)", {model: "$(var model)"}]}
        - {package: afford_components, plugin: afford_components::Features, name: features,
           parameters: ["$(var config)", {stumps_folder: "$(var stumps)", calibration_folder: "$(var calibration)"}]}
        - {package: afford_components, plugin: afford_components::Segmentation, name: segmentation,
           parameters: ["$(var config)"]}
  - lifecycle_manager:
      name: rgbd_stages_manager
      namespace: $(var namespace)
      node_names: [planner, activity, labeling, features, segmentation]
      autostart: true
