# The RGB-D path's stages without a source (segmentation -> features -> labeling, the parameters
# of bringup/assist_rgbd_tracks.yaml), for test_cyclone_rgbd: a Cyclone DDS participant publishes
# the skeleton, object tracks, video ends and images itself.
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
        - {package: afford_components, plugin: afford_components::Labeling, name: labeling,
           parameters: ["$(var config)", {model: "$(var model)"}]}
        - {package: afford_components, plugin: afford_components::Features, name: features,
           parameters: ["$(var config)", {stumps_folder: "$(var stumps)", calibration_folder: "$(var calibration)"}]}
        - {package: afford_components, plugin: afford_components::Segmentation, name: segmentation,
           parameters: ["$(var config)"]}
  - lifecycle_manager:
      name: rgbd_stages_manager
      namespace: $(var namespace)
      node_names: [labeling, features, segmentation]
      autostart: true
