# bringup/assist.yaml without its feature source and summary: labeling -> activity -> planner with
# the parameters of config/assist.yaml, under a namespace, for test_recorded_features: a bag of
# the source's topics (`features`, `stream_end`) is played into it with `afford bag play`.
launch:
  - arg: {name: model}
  - arg: {name: namespace, default: /}
  - arg: {name: config, description: "config/assist.yaml of the repository, by its full path"}
  - container:
      name: stages_container
      namespace: $(var namespace)
      executor: single
      components:
        - {package: afford_components, plugin: afford_components::Labeling, name: labeling,
           parameters: ["$(var config)", {model: "$(var model)"}]}
        - {package: afford_components, plugin: afford_components::Activity, name: activity,
           parameters: ["$(var config)", {model: "$(var model)"}]}
        - {package: afford_components, plugin: afford_components::Planner, name: planner,
           parameters: ["$(var config)"]}
  - lifecycle_manager:
      name: stages_manager
      namespace: $(var namespace)
      node_names: [planner, activity, labeling]
      autostart: true
